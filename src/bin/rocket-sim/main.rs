//! `rocket-sim`: simulates a scenario file from the command line (native only).
//!
//! `rocket-sim SCENARIO.json` prints the outcome, the figures of merit and the events;
//! `--json` prints them as JSON, `--csv FILE` writes the time series. The scenario format is
//! documented in `docs/scenario-format.md`. Errors go to stderr: exit status 1 for a scenario,
//! file or simulation problem, 2 for a usage error; nothing panics on any input.

#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod input;
#[cfg(not(target_arch = "wasm32"))]
mod json;
#[cfg(not(target_arch = "wasm32"))]
mod text;
#[cfg(not(target_arch = "wasm32"))]
mod tools;

#[cfg(target_arch = "wasm32")]
fn main() {
    println!("rocket-sim is a native command-line tool: build it for your machine, not wasm32.");
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    let arguments = std::env::args_os().skip(1);
    match run(arguments) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}

/// Why the program stops early.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Debug)]
enum Failure {
    /// The command line is wrong: exit status 2, with a pointer to `--help`.
    Usage(String),
    /// The scenario or a file cannot be read, written or simulated: exit status 1.
    Run(String),
    /// Stdout was closed by its reader (`rocket-sim … | head`): stop quietly.
    BrokenPipe,
}

#[cfg(not(target_arch = "wasm32"))]
impl Failure {
    /// Says what went wrong on stderr (ignoring a failing stderr) and gives the exit status.
    fn report(self) -> std::process::ExitCode {
        use std::io::Write;
        let mut stderr = std::io::stderr().lock();
        let code = match self {
            Failure::Usage(message) => {
                let _ = writeln!(stderr, "{}", message.trim_end());
                2
            }
            Failure::Run(message) => {
                let _ = writeln!(stderr, "rocket-sim: {message}");
                1
            }
            Failure::BrokenPipe => 0,
        };
        std::process::ExitCode::from(code)
    }

    /// A failure to write to stdout.
    fn stdout(error: std::io::Error) -> Failure {
        match error.kind() {
            std::io::ErrorKind::BrokenPipe => Failure::BrokenPipe,
            _ => Failure::Run(format!("cannot write to stdout: {error}")),
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn run(arguments: impl IntoIterator<Item = std::ffi::OsString>) -> Result<(), Failure> {
    use args::{Parsed, Tool};
    use rocket_sim::sim::Scenario;
    let cli = match args::parse(arguments).map_err(Failure::Usage)? {
        Parsed::Print(text) => return print(text.trim_end()),
        Parsed::Run(cli) => cli,
    };
    if cli.example {
        let report = rocket_sim::presets::preset("report-example");
        return print(&report.map_or_else(Scenario::default, |p| p.scenario.clone()).to_json());
    }
    let path = match &cli.tool {
        Some(Tool::Sweep(a)) => a.scenario.clone(),
        Some(Tool::Dispersion(a)) => a.scenario.clone(),
        None => cli.scenario.first().cloned().unwrap_or_default(),
    };
    let (source, scenario) = input::read_scenario(&path).map_err(Failure::Run)?;
    let in_file = |e: String| Failure::Run(format!("{source}: {e}"));
    if cli.tool.is_some() {
        // A tool flies the scenario many times: one that cannot fly is refused as a plain run
        // refuses it, not counted as many refused flights.
        scenario.validate().map_err(|e| in_file(e.to_string()))?;
    }
    match &cli.tool {
        Some(Tool::Sweep(a)) => {
            let usage = |e: String| Failure::Usage(args::sweep_usage_error(&e));
            let report =
                tools::run_sweep(tools::sweep_spec(a, &scenario).map_err(usage)?, &scenario);
            print(&tools::emit(&report, &a.output, &path).map_err(Failure::Run)?)
        }
        Some(Tool::Dispersion(a)) => {
            let report = tools::run_dispersion(a, &scenario).map_err(in_file)?;
            print(&tools::emit(&report, &a.output, &path).map_err(Failure::Run)?)
        }
        None => simulate(&cli, &path, &source, &scenario),
    }
}

/// Reads, simulates and reports one scenario. The CSV file is written before the summary is
/// printed, so that a failure leaves nothing on stdout.
#[cfg(not(target_arch = "wasm32"))]
fn simulate(
    options: &args::Cli,
    path: &std::path::Path,
    source: &str,
    scenario: &rocket_sim::sim::Scenario,
) -> Result<(), Failure> {
    let flight = rocket_sim::sim::simulate_scenario(scenario)
        .map_err(|e| Failure::Run(format!("{source}: {e}")))?;
    if let Some(csv) = &options.csv {
        if args::is_std_stream(csv) {
            let mut stdout = std::io::BufWriter::new(std::io::stdout().lock());
            let units = scenario.units;
            return rocket_sim::csv::write(&mut stdout, &flight, units).map_err(Failure::stdout);
        }
        input::write_csv(csv, path, &flight, scenario.units).map_err(Failure::Run)?;
    }
    if options.json {
        print(&json::report(source, scenario, &flight))
    } else {
        print(text::report(source, scenario, &flight).trim_end())
    }
}

/// Prints `text` and a newline to stdout (without `println!`, which panics on a closed pipe).
#[cfg(not(target_arch = "wasm32"))]
fn print(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    writeln!(stdout, "{text}").and_then(|()| stdout.flush()).map_err(Failure::stdout)
}
