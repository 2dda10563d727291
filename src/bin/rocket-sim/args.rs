//! The command line, parsed with clap: what to do and where the output goes.

use clap::{Args, Parser, Subcommand};
use std::ffi::OsString;
use std::path::PathBuf;

/// The help's layout: usage first, as `rocket-sim --help` always printed it.
const HELP_TEMPLATE: &str = "\
{usage-heading} {usage}

{about}

{all-args}{after-help}";

/// Said after the options of every help.
const AFTER_HELP: &str = "\
SCENARIO.json may be `-` to read the scenario from stdin (format: docs/scenario-format.md).
Exit status: 0 after a simulation (whatever its outcome), 1 if the scenario cannot be read or
simulated, 2 for a usage error.";

/// Simulates the vertical flight described by a scenario file and prints its summary and
/// events; `sweep` and `dispersion` fly it many times.
#[derive(Debug, Parser, PartialEq)]
#[command(
    name = "rocket-sim",
    version,
    help_template = HELP_TEMPLATE,
    after_help = AFTER_HELP,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct Cli {
    /// What to run other than a single flight.
    #[command(subcommand)]
    pub tool: Option<Tool>,
    /// Print the example scenario (the starting rocket of the original report) and exit.
    #[arg(long, conflicts_with_all = ["json", "csv", "scenario"])]
    pub example: bool,
    /// Print the summary and events as JSON (unit-suffixed names) instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write the time series as CSV to FILE; `-` writes it to stdout instead of the summary.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// The scenario file (`-`: stdin).
    // A list only so that two files get a clear message of their own.
    #[arg(value_name = "SCENARIO.json", required_unless_present = "example")]
    pub scenario: Vec<PathBuf>,
}

/// The tools that fly a scenario many times.
#[derive(Debug, Subcommand, PartialEq)]
pub enum Tool {
    /// Fly the scenario at evenly spaced values of one input and print each flight's figures.
    #[command(help_template = HELP_TEMPLATE, after_help = AFTER_HELP)]
    Sweep(SweepArgs),
    /// Fly the scenario many times with its thrust, burn time, masses and drag drawn at random
    /// around their values, and print the spread of apogee and flight time.
    #[command(help_template = HELP_TEMPLATE, after_help = AFTER_HELP)]
    Dispersion(DispersionArgs),
}

/// What the outputs of a tool are.
#[derive(Args, Debug, PartialEq)]
pub struct Output {
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write the flights as CSV to FILE (`-`: to stdout instead of the summary).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
}

/// `rocket-sim sweep`.
#[derive(Args, Debug, PartialEq)]
pub struct SweepArgs {
    /// The input varied: initial-mass, fuel-mass, thrust, burn-rate, drag-coefficient,
    /// cross-sectional-area, time-step, parachute-diameter, stage-2-ignition-delay,
    /// rail-tilt-from-vertical, wind-speed, fin-height or balance-point.
    #[arg(long, value_parser = sweep_input)]
    pub input: String,
    /// The first value, in the input's SI unit (default: half the scenario's value).
    #[arg(long, value_parser = finite)]
    pub from: Option<f64>,
    /// The last value, SI (default: one and a half times the scenario's value).
    #[arg(long, value_parser = finite)]
    pub to: Option<f64>,
    /// How many values, 2 to 1 001.
    #[arg(long, default_value_t = 101, value_parser = clap::value_parser!(u64).range(2..=1001))]
    pub points: u64,
    /// Fly each point with Dormand–Prince at a tolerance of 1e-6 instead of the scenario's method.
    #[arg(long)]
    pub fast: bool,
    /// Where the results go.
    #[command(flatten)]
    pub output: Output,
    /// The scenario file (`-`: stdin).
    #[arg(value_name = "SCENARIO.json")]
    pub scenario: PathBuf,
}

/// `rocket-sim dispersion`.
#[derive(Args, Debug, PartialEq)]
pub struct DispersionArgs {
    /// How many flights, 1 to 1 000 000.
    #[arg(long, default_value_t = 1000, value_parser = clap::value_parser!(u64).range(1..=1_000_000))]
    pub flights: u64,
    /// The seed: the same seed and count give the same numbers.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Thrust uncertainty, one standard deviation in percent (a thrust curve: every point alike).
    #[arg(long, default_value_t = 3.0, value_parser = finite)]
    pub thrust_pct: f64,
    /// Burn time uncertainty, percent (a thrust curve: stretched in time).
    #[arg(long, default_value_t = 3.0, value_parser = finite)]
    pub burn_time_pct: f64,
    /// Dry mass uncertainty of every stage, percent.
    #[arg(long, default_value_t = 2.0, value_parser = finite)]
    pub mass_pct: f64,
    /// Drag coefficient uncertainty, percent.
    #[arg(long, default_value_t = 5.0, value_parser = finite)]
    pub cd_pct: f64,
    /// Parachute drag coefficient uncertainty, percent.
    #[arg(long, default_value_t = 10.0, value_parser = finite)]
    pub chute_cd_pct: f64,
    /// Wind speed uncertainty, percent.
    #[arg(long, default_value_t = 20.0, value_parser = finite)]
    pub wind_speed_pct: f64,
    /// Wind direction uncertainty, one standard deviation in degrees.
    #[arg(long, default_value_t = 15.0, value_parser = finite)]
    pub wind_direction_deg: f64,
    /// Rail tilt uncertainty, one standard deviation in degrees.
    #[arg(long, default_value_t = 0.0, value_parser = finite)]
    pub tilt_deg: f64,
    /// A field's radius, m: prints the share of the landings within it of the pad.
    #[arg(long, value_parser = finite)]
    pub field_radius: Option<f64>,
    /// A target apogee, m: prints the share of flights within the tolerance of it.
    #[arg(long, value_parser = finite)]
    pub target: Option<f64>,
    /// The tolerance around the target, m.
    #[arg(long, default_value_t = 10.0, requires = "target", value_parser = finite)]
    pub tolerance: f64,
    /// Where the results go.
    #[command(flatten)]
    pub output: Output,
    /// The scenario file (`-`: stdin).
    #[arg(value_name = "SCENARIO.json")]
    pub scenario: PathBuf,
}

/// The path that stands for stdin or stdout.
pub fn is_std_stream(path: &std::path::Path) -> bool {
    path.as_os_str() == "-"
}

/// What parsing gave: a command to run, or text to print and exit 0 (help, version).
#[derive(Debug)]
pub enum Parsed {
    /// Run this (boxed: a command line is large beside a text).
    Run(Box<Cli>),
    /// Print this to stdout and exit 0.
    Print(String),
}

/// Parses the arguments after the program name; errors are usage errors, with clap's message
/// and the usage.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Parsed, String> {
    let program = std::iter::once(OsString::from("rocket-sim"));
    match Cli::try_parse_from(program.chain(args)) {
        Ok(cli) => check(cli).map(|cli| Parsed::Run(Box::new(cli))),
        Err(error) => match error.kind() {
            clap::error::ErrorKind::DisplayHelp | clap::error::ErrorKind::DisplayVersion => {
                Ok(Parsed::Print(error.to_string()))
            }
            _ => Err(with_usage(error.render().to_string())),
        },
    }
}

/// A number given on the command line: finite (`nan`, `inf` and `1e400` are refused).
fn finite(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        Ok(_) => Err(format!("must be a finite number, not {text}")),
        Err(_) => Err(format!("not a number: {text}")),
    }
}

/// An input a sweep can vary, by its name.
fn sweep_input(text: &str) -> Result<String, String> {
    use rocket_sim::analysis::sweep::SweepInput;
    match SweepInput::from_id(text) {
        Some(_) => Ok(text.to_string()),
        None => Err(format!(
            "not an input a sweep can vary ({})",
            SweepInput::ALL.map(SweepInput::id).join(", ")
        )),
    }
}

/// A usage error of `rocket-sim sweep`, as clap words its own: "error: …" and its usage.
pub fn sweep_usage_error(what: &str) -> String {
    format!(
        "error: {what}\n\nUsage: rocket-sim sweep [OPTIONS] --input <INPUT> <SCENARIO.json> \
         (rocket-sim sweep --help)"
    )
}

/// A usage error's message, ending with the usage (clap leaves it out of some messages).
fn with_usage(message: String) -> String {
    if message.contains("Usage: rocket-sim") {
        return message;
    }
    format!(
        "{}\n\nUsage: rocket-sim [OPTIONS] <SCENARIO.json> (rocket-sim --help)",
        message.trim_end()
    )
}

/// What clap cannot say: two outputs on stdout.
fn check(cli: Cli) -> Result<Cli, String> {
    let outputs = match &cli.tool {
        Some(Tool::Sweep(a)) => (a.output.json, a.output.csv.as_deref()),
        Some(Tool::Dispersion(a)) => (a.output.json, a.output.csv.as_deref()),
        None => (cli.json, cli.csv.as_deref()),
    };
    if outputs.0 && outputs.1.is_some_and(is_std_stream) {
        let message = "error: --json and --csv - both write to stdout: give --csv a file name";
        return Err(with_usage(message.into()));
    }
    if cli.scenario.len() > 1 {
        let message = format!("error: one scenario file at a time, not {}", cli.scenario.len());
        return Err(with_usage(message));
    }
    Ok(cli)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_strs(args: &[&str]) -> Result<Parsed, String> {
        parse(args.iter().map(OsString::from))
    }

    fn cli(args: &[&str]) -> Cli {
        match parse_strs(args) {
            Ok(Parsed::Run(cli)) => *cli,
            other => panic!("{args:?}: {other:?}"),
        }
    }

    #[test]
    fn reads_a_file_and_its_options() {
        let parsed = cli(&["a.json", "--json", "--csv", "out.csv"]);
        assert_eq!(parsed.scenario, [PathBuf::from("a.json")]);
        assert!(parsed.json && parsed.csv == Some("out.csv".into()) && parsed.tool.is_none());
        assert!(cli(&["--csv=-", "a.json"]).csv == Some("-".into()));
        assert_eq!(cli(&["--", "-x.json"]).scenario, [PathBuf::from("-x.json")]);
        assert!(cli(&["--example"]).example);
        let sweep = cli(&["sweep", "--input", "thrust", "--points", "11", "--fast", "a.json"]);
        let Some(Tool::Sweep(args)) = sweep.tool else { panic!("not a sweep") };
        assert_eq!((args.input.as_str(), args.points, args.fast), ("thrust", 11, true));
        let dispersion = cli(&["dispersion", "--flights", "500", "--target", "250", "a.json"]);
        let Some(Tool::Dispersion(args)) = dispersion.tool else { panic!("not a dispersion") };
        assert_eq!(
            (args.flights, args.seed, args.target, args.tolerance),
            (500, 1, Some(250.0), 10.0)
        );
    }

    #[test]
    fn usage_errors_say_what_is_wrong() {
        let error = |args: &[&str]| parse_strs(args).unwrap_err();
        assert!(error(&[]).contains("SCENARIO.json"));
        assert!(error(&["--fast", "a.json"]).contains("--fast"));
        assert!(error(&["a.json", "--csv"]).contains("--csv"));
        assert!(error(&["a.json", "b.json"]).contains("one scenario file at a time, not 2"));
        assert!(error(&["--example", "a.json"]).contains("cannot be used with"));
        assert!(error(&["--json", "--csv", "-", "a.json"]).contains("both write to stdout"));
        assert!(
            error(&["sweep", "--points", "1", "--input", "thrust", "a.json"]).contains("--points")
        );
        assert!(error(&["dispersion", "--tolerance", "5", "a.json"]).contains("--target"));
        assert!(
            matches!(parse_strs(&["a.json", "--help"]), Ok(Parsed::Print(text)) if text.starts_with("Usage: rocket-sim"))
        );
    }
}
