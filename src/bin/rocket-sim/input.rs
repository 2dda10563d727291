//! Files in and out: reading a scenario (with messages that name the file, the line and the
//! problem) and writing the CSV time series.

use rocket_sim::sim::{Flight, ReadError, Scenario, Units};
use std::fs::File;
use std::io::{self, BufWriter, Read};
use std::path::Path;

/// Largest scenario file read, bytes: far more than any scenario (even with `.eng` text
/// inside), small enough that a wrong file (a disk image, /dev/zero) is refused quickly.
const MAX_SCENARIO_BYTES: u64 = 16 * 1024 * 1024;

/// Reads and parses the scenario at `path` (`-`: stdin). Returns the name to show for it
/// and the scenario, or a message naming the file and the problem.
pub fn read_scenario(path: &Path) -> Result<(String, Scenario), String> {
    let source = if super::args::is_std_stream(path) { "<stdin>".to_string() } else { shown(path) };
    let bytes = read_bytes(path).map_err(|e| format!("cannot read {source}: {e}"))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = 1 + valid.iter().filter(|&&b| b == b'\n').count();
        format!("{source}: line {line}: the file is not UTF-8 text ({})", e.utf8_error())
    })?;
    let scenario = parse(&text).map_err(|problem| format!("{source}{problem}"))?;
    Ok((source, scenario))
}

/// Parses scenario text; the error is the message to append to the file name.
fn parse(text: &str) -> Result<Scenario, String> {
    // Some editors start UTF-8 files with a byte-order mark, which JSON does not allow.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let start = text.trim_start();
    if start.is_empty() {
        return Err(": the file is empty; `rocket-sim --example` prints a scenario".into());
    }
    Scenario::from_json(text).map_err(|e| json_message(&e))
}

/// The path as shown in messages.
fn shown(path: &Path) -> String {
    path.display().to_string()
}

fn read_bytes(path: &Path) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    if super::args::is_std_stream(path) {
        io::stdin().lock().take(MAX_SCENARIO_BYTES + 1).read_to_end(&mut bytes)?;
    } else {
        let file = File::open(path)?;
        if file.metadata()?.is_dir() {
            return Err(io::Error::other("it is a directory, not a scenario file"));
        }
        file.take(MAX_SCENARIO_BYTES + 1).read_to_end(&mut bytes)?;
    }
    if bytes.len() as u64 > MAX_SCENARIO_BYTES {
        let limit_mib = MAX_SCENARIO_BYTES / (1024 * 1024);
        return Err(io::Error::other(format!("it is larger than {limit_mib} MiB")));
    }
    Ok(bytes)
}

/// `:line:column: problem` for a JSON error (serde_json puts the place at the end); for a
/// text that is no scenario at all (a CSV, a JSON array), what a scenario is.
fn json_message(error: &ReadError) -> String {
    if let ReadError::NotAScenario = error {
        return format!(": {error}");
    }
    let (line, column) = (error.line(), error.column());
    let text = error.to_string();
    let suffix = format!(" at line {line} column {column}");
    let problem = text.strip_suffix(&suffix).unwrap_or(&text);
    let kind = if error.is_syntax() { "invalid JSON" } else { "not a valid scenario" };
    if line == 0 {
        format!(": {kind}: {problem}")
    } else {
        format!(":{line}:{column}: {kind}: {problem}")
    }
}

/// Writes the CSV time series of `flight` to the file at `path`, never over `input` (the
/// scenario read), and through a temporary file beside it renamed at the end, so that a
/// failure leaves no half-written file (and an existing one as it was).
pub fn write_csv(path: &Path, input: &Path, flight: &Flight, units: Units) -> Result<(), String> {
    write_file(path, input, |out| rocket_sim::csv::write(out, flight, units))
}

/// Writes `text` to the file at `path` as [`write_csv`] does.
pub fn write_text(path: &Path, input: &Path, text: &str) -> Result<(), String> {
    use std::io::Write;
    write_file(path, input, |out| out.write_all(text.as_bytes()).and_then(|()| out.flush()))
}

/// Where the symbolic link at `path` points (relative to the link's folder), or `path` itself
/// for anything else.
fn link_target(path: &Path) -> std::path::PathBuf {
    match std::fs::read_link(path) {
        Ok(target) => path.parent().map_or(target.clone(), |folder| folder.join(&target)),
        Err(_) => path.to_path_buf(),
    }
}

fn write_file(
    path: &Path,
    input: &Path,
    write: impl FnOnce(&mut BufWriter<File>) -> io::Result<()>,
) -> Result<(), String> {
    let name = shown(path);
    let same_file = match (std::fs::canonicalize(path), std::fs::canonicalize(input)) {
        (Ok(out), Ok(read)) => out == read,
        _ => false,
    };
    if same_file {
        return Err(format!("--csv {name} is the scenario file itself: give another file name"));
    }
    let writing = |file: File| {
        write(&mut BufWriter::new(file)).map_err(|e| format!("cannot write CSV file {name}: {e}"))
    };
    // Through a symbolic link, its target is written (the link stays a link), also a target
    // that does not exist yet.
    let target = std::fs::canonicalize(path).unwrap_or_else(|_| link_target(path));
    match std::fs::metadata(&target) {
        // A device, a named pipe or a socket is written to as it is, never replaced.
        Ok(metadata) if !metadata.is_file() => {
            let file = File::options()
                .write(true)
                .open(&target)
                .map_err(|e| format!("cannot open {name} for the CSV: {e}"))?;
            writing(file)
        }
        // A regular file (or none yet) is replaced whole once the CSV is complete, so that a
        // failure leaves the file as it was.
        _ => {
            let mut temporary = target.as_os_str().to_owned();
            temporary.push(format!(".{}.tmp", std::process::id()));
            let temporary = std::path::PathBuf::from(temporary);
            let written = File::create(&temporary)
                .map_err(|e| format!("cannot create CSV file {name}: {e}"))
                .and_then(writing)
                .and_then(|()| {
                    std::fs::rename(&temporary, &target)
                        .map_err(|e| format!("cannot write CSV file {name}: {e}"))
                });
            if written.is_err() {
                let _ = std::fs::remove_file(&temporary);
            }
            written
        }
    }
}
