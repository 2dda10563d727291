//! The command line, parsed by hand: what to do and where the output goes.

use std::ffi::OsString;
use std::path::PathBuf;

/// The usage text printed by `--help` and after a usage error.
pub const USAGE: &str = "\
Usage: rocket-sim [--json] [--csv FILE] SCENARIO.json
       rocket-sim --example
       rocket-sim --help | --version

Simulates the vertical flight described by a scenario file (format: docs/scenario-format.md)
and prints its summary and events. SCENARIO.json may be `-` to read the scenario from stdin.

Options:
  --json        print the summary and events as JSON (unit-suffixed names) instead of text
  --csv FILE    write the time series as CSV to FILE; `--csv -` writes it to stdout instead
                of the summary (so it cannot be combined with --json)
  --example     print the example scenario (the report's rocket) and exit
  -h, --help    print this help and exit
  -V, --version print the version and exit

Exit status: 0 after a simulation (whatever its outcome), 1 if the scenario cannot be read or
simulated, 2 for a usage error.";

/// What the command line asks for.
#[derive(Debug, PartialEq)]
pub enum Command {
    /// Print [`USAGE`].
    Help,
    /// Print the version.
    Version,
    /// Print the example scenario.
    Example,
    /// Simulate a scenario file.
    Simulate(Options),
}

/// What to simulate and what to write.
#[derive(Debug, PartialEq)]
pub struct Options {
    /// The scenario file; `-` for stdin.
    pub scenario: PathBuf,
    /// Print JSON instead of text.
    pub json: bool,
    /// Where to write the CSV time series (`-` for stdout), if anywhere.
    pub csv: Option<PathBuf>,
}

/// The path that stands for stdin or stdout.
pub fn is_std_stream(path: &std::path::Path) -> bool {
    path.as_os_str() == "-"
}

/// Parses the arguments after the program name; errors are usage errors, said in a sentence.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Command, String> {
    let mut args = args.into_iter();
    let (mut json, mut csv, mut example) = (false, None, false);
    let mut files: Vec<PathBuf> = Vec::new();
    let mut options_done = false;
    while let Some(arg) = args.next() {
        let text = arg.to_str().filter(|s| !options_done && s.starts_with('-') && *s != "-");
        let Some(option) = text else {
            files.push(PathBuf::from(arg));
            continue;
        };
        match option {
            "--" => options_done = true,
            "-h" | "--help" => return Ok(Command::Help),
            "-V" | "--version" => return Ok(Command::Version),
            "--json" => json = true,
            "--example" => example = true,
            "--csv" => match args.next() {
                Some(file) if csv.is_none() => csv = Some(PathBuf::from(file)),
                Some(_) => return Err("--csv is given more than once".into()),
                None => return Err("--csv needs a file name (or `-` for stdout)".into()),
            },
            _ => match option.strip_prefix("--csv=") {
                Some(file) if csv.is_none() && !file.is_empty() => csv = Some(file.into()),
                Some("") => return Err("--csv needs a file name (or `-` for stdout)".into()),
                Some(_) => return Err("--csv is given more than once".into()),
                None => return Err(format!("unknown option {option}")),
            },
        }
    }
    finish(json, csv, example, files)
}

/// Checks that the options fit together.
fn finish(
    json: bool,
    csv: Option<PathBuf>,
    example: bool,
    mut files: Vec<PathBuf>,
) -> Result<Command, String> {
    if example {
        return match (json, &csv, files.is_empty()) {
            (false, None, true) => Ok(Command::Example),
            _ => Err("--example takes no other arguments".into()),
        };
    }
    if json && csv.as_deref().is_some_and(is_std_stream) {
        return Err("--json and --csv - both write to stdout: give --csv a file name".into());
    }
    match files.len() {
        0 => Err("no scenario file given".into()),
        1 => Ok(Command::Simulate(Options { scenario: files.remove(0), json, csv })),
        n => Err(format!("one scenario file at a time, not {n}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_strs(args: &[&str]) -> Result<Command, String> {
        parse(args.iter().map(OsString::from))
    }

    #[test]
    fn reads_a_file_and_its_options() {
        let expected = Options { scenario: "a.json".into(), json: true, csv: Some("-".into()) };
        assert_eq!(parse_strs(&["--csv", "-", "a.json"]).map(|_| ()), Ok(()));
        assert_eq!(
            parse_strs(&["--json", "--csv=-", "a.json"]),
            Err("--json and --csv - both write to stdout: give --csv a file name".into())
        );
        let csv_file = Options { csv: Some("out.csv".into()), ..expected };
        assert_eq!(
            parse_strs(&["a.json", "--json", "--csv", "out.csv"]),
            Ok(Command::Simulate(csv_file))
        );
        assert!(matches!(parse_strs(&["--", "-x.json"]), Ok(Command::Simulate(_))));
    }

    #[test]
    fn usage_errors_say_what_is_wrong() {
        assert_eq!(parse_strs(&[]), Err("no scenario file given".into()));
        assert_eq!(parse_strs(&["--fast", "a.json"]), Err("unknown option --fast".into()));
        assert!(parse_strs(&["a.json", "--csv"]).unwrap_err().contains("needs a file name"));
        assert!(parse_strs(&["a.json", "b.json"]).unwrap_err().contains("not 2"));
        assert!(parse_strs(&["--example", "a.json"]).is_err());
        assert_eq!(parse_strs(&["a.json", "--help"]), Ok(Command::Help));
    }
}
