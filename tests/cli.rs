//! Integration tests of the `rocket-sim` command-line tool: the built binary is run on the
//! example scenarios in `scenarios/` and on broken files, and its stdout, stderr and exit
//! status are checked. Physics is tested in `tests/sim_*.rs`; here only what the tool adds.

#![cfg(not(target_arch = "wasm32"))]

use rocket_sim::sim::Scenario;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The example scenarios the repository ships.
/// The example files that fly and land (`too-heavy.json` stays on the pad).
const EXAMPLES: [&str; 5] = [
    "report-example.json",
    "estes-c6-parachute.json",
    "two-stage.json",
    "transonic-h242.json",
    "sounding-m1670.json",
];

/// Runs the binary from the repository root; checks that it never panics.
fn run(args: &[&str]) -> Output {
    let output = Command::new(env!("CARGO_BIN_EXE_rocket-sim"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs");
    assert!(!stderr(&output).contains("panicked"), "panic for {args:?}: {}", stderr(&output));
    output
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn example(name: &str) -> String {
    format!("scenarios/{name}")
}

/// Writes `bytes` to a file of its own in the test scratch directory.
fn scratch_file(name: &str, bytes: &[u8]) -> PathBuf {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    std::fs::write(&path, bytes).expect("scratch file written");
    path
}

/// The report's example scenario with `from` replaced by `to` in its JSON text.
fn edited_example(from: &str, to: &str) -> String {
    let text = Scenario::default().to_json();
    assert!(text.contains(from), "{from} not in the example");
    text.replacen(from, to, 1)
}

/// The report's example scenario changed by `edit`, as JSON text.
fn example_with(edit: impl FnOnce(&mut Value)) -> String {
    let mut value: Value = serde_json::from_str(&Scenario::default().to_json()).expect("JSON");
    edit(&mut value);
    value.to_string()
}

/// The `--json` report of an example scenario.
fn json_report(name: &str) -> Value {
    let output = run(&["--json", &example(name)]);
    assert!(output.status.success(), "{name}: {}", stderr(&output));
    serde_json::from_str(&stdout(&output)).expect("--json prints JSON")
}

fn event_kinds(report: &Value) -> Vec<String> {
    let events = report["events"].as_array().expect("events is an array");
    events.iter().map(|e| e["kind"].as_str().unwrap_or_default().to_string()).collect()
}

#[test]
fn every_example_scenario_runs_and_prints_a_summary() {
    for name in EXAMPLES {
        let output = run(&[&example(name)]);
        assert_eq!(output.status.code(), Some(0), "{name}: {}", stderr(&output));
        let text = stdout(&output);
        for expected in ["Flew and landed", "Apogee", "Max Mach", "Impact speed", "Events"] {
            assert!(text.contains(expected), "{name}: no {expected:?} in\n{text}");
        }
        assert!(stderr(&output).is_empty(), "{name}: {}", stderr(&output));
    }
}

#[test]
fn example_flag_prints_the_report_example_file() {
    let output = run(&["--example"]);
    assert!(output.status.success());
    let printed = Scenario::from_json(&stdout(&output)).expect("--example prints a scenario");
    let file = std::fs::read_to_string(example("report-example.json")).expect("file exists");
    assert_eq!(printed, Scenario::from_json(&file).expect("the file parses"));
    let unnamed = Scenario { name: String::new(), description: String::new(), ..printed };
    assert_eq!(unnamed, Scenario::default());
}

#[test]
fn regress_json_report_of_the_report_example() {
    let report = json_report("report-example.json");
    let keys = [
        "outcome",
        "outcome_message",
        "apogee_m",
        "apogee_time_s",
        "max_speed_m_s",
        "max_speed_time_s",
        "max_acceleration_m_s2",
        "max_acceleration_time_s",
        "max_deceleration_m_s2",
        "max_deceleration_time_s",
        "max_mach",
        "max_mach_time_s",
        "max_dynamic_pressure_pa",
        "max_dynamic_pressure_time_s",
        "stage_burnouts",
        "descent_rate_m_s",
        "flight_time_s",
        "impact_speed_m_s",
        "events",
    ];
    for key in keys {
        assert!(report.get(key).is_some(), "no {key} in {report}");
    }
    assert_eq!(report["outcome"], "landed");
    let apogee_m = report["apogee_m"].as_f64().expect("apogee is a number");
    assert!((apogee_m - 40_070.0).abs() < 5.0, "apogee {apogee_m} m, expected ≈ 40 070 m");
    assert_eq!(event_kinds(&report), ["liftoff", "burnout", "apogee", "landing"]);
    let burnout = &report["events"][1];
    assert_eq!((burnout["stage"].as_u64(), burnout["t_s"].as_f64()), (Some(1), Some(100.0)));
    assert!(report["descent_rate_m_s"].is_null(), "no parachute, no descent rate");
}

#[test]
fn examples_with_parachutes_and_stages_report_them() {
    let c6 = json_report("estes-c6-parachute.json");
    let (apogee_m, descent_m_s) = (c6["apogee_m"].as_f64(), c6["descent_rate_m_s"].as_f64());
    assert!(apogee_m.is_some_and(|a| (200.0..600.0).contains(&a)), "C6 apogee {apogee_m:?}");
    assert!(descent_m_s.is_some_and(|v| (3.0..6.0).contains(&v)), "descent {descent_m_s:?}");
    let two_stage = json_report("two-stage.json");
    let kinds = event_kinds(&two_stage);
    for kind in ["burnout", "separation", "ignition", "deployment", "landing"] {
        assert!(kinds.iter().any(|k| k == kind), "two-stage: no {kind} in {kinds:?}");
    }
    assert_eq!(two_stage["stage_burnouts"].as_array().map(Vec::len), Some(2));
    let transonic = json_report("transonic-h242.json");
    let max_mach = transonic["max_mach"].as_f64().unwrap_or_default();
    assert!((1.0..1.3).contains(&max_mach), "H242T max Mach {max_mach}");
}

#[test]
fn csv_to_stdout_has_units_one_row_per_sample_and_events() {
    let samples = json_report("report-example.json")["sample_count"].as_u64();
    let output = run(&["--csv", "-", &example("report-example.json")]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let mut lines = text.lines();
    let header = "t_s,altitude_m,velocity_m_s,acceleration_m_s2,mass_kg,thrust_n,drag_n,mach,\
                  dynamic_pressure_pa,event";
    assert_eq!(lines.next(), Some(header));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(Some(rows.len() as u64), samples);
    assert!(rows.iter().all(|row| row.split(',').count() == 10));
    let events: Vec<&str> = rows.iter().filter_map(|row| row.rsplit(',').next()).collect();
    let named: Vec<&str> = events.into_iter().filter(|e| !e.is_empty()).collect();
    assert_eq!(named, ["liftoff", "burnout", "apogee", "landing"]);
    assert!(rows.last().is_some_and(|row| row.starts_with("291.7") && row.ends_with(",landing")));
}

/// Times are computed, not accumulated. At dt = 0.1 s every time from ignition
/// to the apogee (burnout falls on 100 s) is a one-decimal number as written, 0.3 and not
/// 0.30000000000000004; after the apogee, t = t_apogee + n·dt exactly.
#[test]
fn csv_times_are_computed_not_accumulated() {
    let output = run(&["--csv", "-", &example("report-example.json")]);
    let text = stdout(&output);
    let rows: Vec<Vec<&str>> = text.lines().skip(1).map(|row| row.split(',').collect()).collect();
    let apogee = rows.iter().position(|row| row[9] == "apogee").expect("an apogee row");
    for row in &rows[..apogee] {
        let decimals = row[0].split_once('.').map_or(0, |(_, fraction)| fraction.len());
        assert!(decimals <= 1, "t = {} before the apogee", row[0]);
    }
    let apogee_s: f64 = rows[apogee][0].parse().unwrap();
    for (n, row) in rows[apogee + 1..rows.len() - 1].iter().enumerate() {
        let t_s: f64 = row[0].parse().unwrap();
        assert_eq!(t_s, apogee_s + (n + 1) as f64 / 10.0, "row {n} after the apogee");
    }
}

#[test]
fn csv_to_a_file_keeps_the_summary_on_stdout() {
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-two-stage.csv");
    let csv_path = path.to_str().expect("UTF-8 path");
    let output = run(&[&example("two-stage.json"), "--csv", csv_path]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stdout(&output).contains("Stage 2 burnout"));
    let csv = std::fs::read_to_string(&path).expect("the CSV file is written");
    assert!(csv.contains(",separation ignition\n"), "both events on one row");
    let directory = std::fs::read_dir(env!("CARGO_TARGET_TMPDIR")).expect("scratch directory");
    let leftovers: Vec<_> = directory
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with("cli-two-stage.csv."))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

#[test]
fn csv_never_overwrites_the_scenario_it_reads() {
    let text = std::fs::read_to_string(example("report-example.json")).expect("example");
    let scenario = scratch_file("own-input.json", text.as_bytes());
    let path = scenario.to_str().expect("UTF-8 path");
    for csv in [
        path.to_string(),
        format!(
            "{}/./{}",
            scenario.parent().unwrap().display(),
            scenario.file_name().unwrap().to_string_lossy()
        ),
    ] {
        let output = run(&[path, "--csv", &csv]);
        assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
        assert!(stderr(&output).contains("is the scenario file itself"), "{}", stderr(&output));
        assert!(output.stdout.is_empty());
        assert_eq!(std::fs::read_to_string(&scenario).expect("still there"), text, "overwritten");
    }
}

/// Runs the tool on `bytes` as a scenario file; expects exit status 1, nothing on stdout, and
/// every one of `expected` in the message.
fn assert_rejected(case: &str, bytes: &[u8], expected: &[&str]) {
    let path = scratch_file(&format!("{case}.json"), bytes);
    let output = run(&[path.to_str().expect("UTF-8 path")]);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(1), "{case}: {message}");
    assert!(output.stdout.is_empty(), "{case}: stdout {}", stdout(&output));
    assert!(message.contains(&format!("cli-{case}.json")), "{case}: no file name in {message}");
    for part in expected {
        assert!(message.contains(part), "{case}: no {part:?} in {message}");
    }
}

#[test]
fn broken_scenarios_are_explained_on_stderr() {
    assert_rejected("malformed", b"{\n  \"version\": 1,\n", &["invalid JSON", ":3:"]);
    let unknown = example_with(|v| v["area_m3"] = 0.5.into());
    assert_rejected("unknown-field", unknown.as_bytes(), &["unknown field `area_m3`", "area_m2"]);
    let version = example_with(|v| v["version"] = 2.into());
    assert_rejected("version", version.as_bytes(), &["version: must be 1", "not 2"]);
    let negative = example_with(|v| v["stages"][0]["dry_mass_kg"] = (-5.0).into());
    assert_rejected("negative-mass", negative.as_bytes(), &["stages[0].dry_mass_kg", "-5"]);
    let motor =
        example_with(|v| v["stages"][0]["motor"] = json!({"kind": "builtin", "name": "Z9"}));
    assert_rejected("unknown-motor", motor.as_bytes(), &["stages[0].motor.name", "Z9"]);
    let tiny = edited_example("\"area_m2\": 0.5", "\"area_m2\": 1e-400");
    assert_rejected(
        "tiny-number",
        tiny.as_bytes(),
        &["1e-400 is too small", ":15:14: not a valid scenario"],
    );
    let huge = edited_example("\"thrust_n\": 20000.0", "\"thrust_n\": 1e400");
    assert_rejected("huge-number", huge.as_bytes(), &["number out of range"]);
    let infinite = edited_example("\"thrust_n\": 20000.0", "\"thrust_n\": 1e308");
    let expected = ["stages[0].motor.thrust_n", "between 0 and 100 000 000 N"];
    assert_rejected("infinite-flight", infinite.as_bytes(), &expected);
    assert_rejected("not-utf8", b"{\"name\": \"\xff\"}", &["not UTF-8"]);
    assert_rejected("empty", b"", &["empty"]);
    let not_a_scenario =
        ["json: not a scenario file: a scenario is a JSON file", "{\"version\": 1, …}"];
    assert_rejected("array", b"[1, 2]", &not_a_scenario);
    assert_rejected("altimeter-csv", b"time_s,altitude_m\n0,0\n0.1,1.2\n", &not_a_scenario);
}

#[test]
fn unreadable_files_are_explained_on_stderr() {
    for (path, expected) in [("no/such/file.json", "No such file"), ("scenarios", "directory")] {
        let output = run(&[path]);
        assert_eq!(output.status.code(), Some(1), "{path}");
        assert!(output.stdout.is_empty(), "{path}");
        let message = stderr(&output);
        assert!(message.contains(path) && message.contains(expected), "{path}: {message}");
    }
    let unwritable = run(&[&example("report-example.json"), "--csv", "no/such/dir/out.csv"]);
    assert_eq!(unwritable.status.code(), Some(1));
    assert!(unwritable.stdout.is_empty() && stderr(&unwritable).contains("no/such/dir/out.csv"));
}

#[test]
fn usage_errors_exit_with_status_2_and_help_does_not() {
    let report = example("report-example.json");
    let cases: [&[&str]; 5] = [
        &[],
        &["--fast", &report],
        &["--json", "--csv", "-", &report],
        &[&report, &report],
        &[&report, "--csv"],
    ];
    for args in cases {
        let output = run(args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(output.stdout.is_empty(), "{args:?}");
        assert!(stderr(&output).contains("Usage: rocket-sim"), "{args:?}");
    }
    let help = run(&["--help"]);
    assert_eq!(help.status.code(), Some(0));
    assert!(stdout(&help).starts_with("Usage: rocket-sim"));
}

#[test]
fn docs_examples_are_the_example_files() {
    let docs =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/scenario-format.md"))
            .expect("docs/scenario-format.md exists");
    let blocks: Vec<&str> =
        docs.split("```json\n").skip(1).filter_map(|b| b.split("```").next()).collect();
    assert_eq!(blocks.len(), 2, "two complete examples");
    for (block, file) in blocks.into_iter().zip(["report-example.json", "transonic-h242.json"]) {
        let documented = Scenario::from_json(block).expect("the documented example parses");
        let text = std::fs::read_to_string(example(file)).expect("example file exists");
        assert_eq!(documented, Scenario::from_json(&text).expect("file parses"), "{file}");
    }
}

/// The row of `member` in the documentation's tables.
fn documented_row<'a>(docs: &'a str, member: &str) -> &'a str {
    let key = format!("| `{member}` |");
    docs.lines()
        .find(|line| line.starts_with(&key))
        .unwrap_or_else(|| panic!("no row for {member}"))
}

#[test]
fn docs_give_the_codes_defaults_and_ranges() {
    use rocket_sim::sim::format_number;
    use rocket_sim::sim::limits::{self, Range};
    use rocket_sim::sim::scenario::{DEFAULT_ATOL, DEFAULT_DT_S, DEFAULT_RTOL};
    let docs =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/scenario-format.md"))
            .expect("docs/scenario-format.md exists");
    let default = |member: &str, value: f64| {
        let row = documented_row(&docs, member);
        let shown = if value < 1e-3 { format!("`{value:e}`") } else { format!("`{value}`") };
        assert!(row.contains(&shown), "{member}: default {shown} not in {row}");
    };
    default("dt_s", DEFAULT_DT_S);
    default("rtol", DEFAULT_RTOL);
    default("atol", DEFAULT_ATOL);
    let ranged: [(&str, Range); 8] = [
        ("dry_mass_kg", limits::DRY_MASS),
        ("thrust_n", limits::THRUST),
        ("fuel_mass_kg", limits::FUEL_MASS),
        ("burn_rate_kg_s", limits::BURN_RATE),
        ("area_m2", limits::AREA),
        ("ignition_delay_s", limits::DELAY),
        ("diameter_m", limits::CHUTE_DIAMETER),
        ("dt_s", limits::TIME_STEP),
    ];
    for (member, range) in ranged {
        let row = documented_row(&docs, member);
        let shown = format!("{} to {}", format_number(range.min), format_number(range.max));
        assert!(row.contains(&shown), "{member}: {shown} not in {row}");
    }
    let deploy = documented_row(&docs, "deploy");
    for form in ["\"at\": \"apogee\"", "\"at\": \"burnout\"", "\"at\": \"altitude\""] {
        assert!(deploy.contains(form), "{form} not documented");
    }
}

#[test]
fn a_sweep_point_is_the_single_flight_at_that_value() {
    let report = example("report-example.json");
    let output = run(&[
        "sweep", "--input", "thrust", "--from", "10000", "--to", "30000", "--points", "5",
        "--json", &report,
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let sweep: serde_json::Value = serde_json::from_str(&stdout(&output)).unwrap();
    let middle = &sweep["points"][2];
    assert_eq!(middle["value"], 20000.0);
    let single = run(&["--json", &report]);
    let flight: serde_json::Value = serde_json::from_str(&stdout(&single)).unwrap();
    assert_eq!(
        middle["apogee_m"], flight["apogee_m"],
        "the sweep's 20 kN point is the example's flight"
    );
    assert_eq!(sweep["best_apogee"]["value"], 30000.0);
    let text = stdout(&run(&["sweep", "--input", "thrust", "--points", "3", &report]));
    assert!(text.starts_with("Apogee is highest at thrust 30 000 N"), "{text}");
    let unknown = run(&["sweep", "--input", "colour", &report]);
    assert_eq!(unknown.status.code(), Some(2), "a usage error");
    assert!(stderr(&unknown).contains("time-step"), "names the inputs: {}", stderr(&unknown));
}

#[test]
fn a_dispersion_is_reproducible_for_a_seed_and_writes_every_flight() {
    let report = example("report-example.json");
    let args = |seed: &'static str| {
        [
            "dispersion",
            "--flights",
            "300",
            "--seed",
            seed,
            "--json",
            "--target",
            "40000",
            "--tolerance",
            "2000",
        ]
    };
    let once = stdout(&run(&[&args("7")[..], &[report.as_str()]].concat()));
    let again = stdout(&run(&[&args("7")[..], &[report.as_str()]].concat()));
    let other = stdout(&run(&[&args("8")[..], &[report.as_str()]].concat()));
    assert_eq!(once, again);
    assert_ne!(once, other);
    let json: serde_json::Value = serde_json::from_str(&once).unwrap();
    assert_eq!(json["flights"], 300);
    let mean = json["apogee_m"]["mean"].as_f64().unwrap();
    assert!((mean - 40_070.0).abs() < 1_000.0, "{mean}");
    let share = json["target"]["share"].as_f64().unwrap();
    assert!(share > 0.3 && share < 1.0, "{share}");
    let csv = stdout(&run(&["dispersion", "--flights", "50", "--csv", "-", &report]));
    assert_eq!(csv.lines().count(), 51);
    assert!(csv.starts_with("flight,apogee_m,flight_time_s,landing_east_m,landing_north_m\n"));
    // Straight up in still air, every flight lands on the pad.
    assert!(csv.lines().skip(1).all(|row| row.ends_with(",0,0")), "{csv}");
}

/// In wind, the dispersion's flights land apart: each row has its landing point, and the
/// report gives the ellipse and the share within the field.
#[test]
fn a_windy_dispersion_writes_each_landing_point_and_the_field_it_needs() {
    let text = std::fs::read_to_string(example("estes-c6-parachute.json")).unwrap();
    let mut scenario: serde_json::Value = serde_json::from_str(&text).unwrap();
    scenario["launch"] =
        serde_json::json!({"rail_length_m": 1.0, "angle_deg": 0.0, "azimuth_deg": 0.0});
    scenario["wind"] =
        serde_json::json!({"speed_m_s": 5.0, "from_deg": 270.0, "profile": "constant"});
    let path = std::env::temp_dir().join(format!("windy-{}.json", std::process::id()));
    std::fs::write(&path, scenario.to_string()).unwrap();
    let path = path.to_string_lossy().into_owned();
    let csv = stdout(&run(&["dispersion", "--flights", "40", "--csv", "-", &path]));
    let easts: Vec<f64> =
        csv.lines().skip(1).map(|row| row.split(',').nth(3).unwrap().parse().unwrap()).collect();
    assert_eq!(easts.len(), 40);
    assert!(easts.iter().all(|&e| e > 0.0), "a west wind carries every flight east: {easts:?}");
    let json =
        stdout(&run(&["dispersion", "--flights", "40", "--field-radius", "300", "--json", &path]));
    let json: serde_json::Value = serde_json::from_str(&json).unwrap();
    let landing = &json["landing"];
    assert_eq!(landing["count"], 40);
    assert!(landing["ellipse_major_m"].as_f64().unwrap() > 0.0, "{landing}");
    let share = landing["share_within_field"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&share), "{landing}");
    let _ = std::fs::remove_file(&path);
}

/// A tool asked to vary what the rocket does not have, or given a number that is not one, is
/// a usage error with its reason: never a run of identical or NaN rows that exits 0.
#[test]
fn tools_that_would_succeed_at_nothing_are_usage_errors() {
    let curve = example("estes-c6-parachute.json");
    let report = example("report-example.json");
    let cases: [(&[&str], &str); 7] = [
        (&["sweep", "--input", "thrust", &curve], "has no thrust to vary"),
        (&["sweep", "--input", "thrust", "--from", "1", "--to", "2", &curve], "a thrust curve"),
        (&["sweep", "--input", "parachute-diameter", &report], "it has no parachute"),
        (&["sweep", "--input", "stage-2-ignition-delay", &report], "no second stage"),
        (&["sweep", "--input", "thrust", "--from", "nan", &report], "finite number, not nan"),
        (&["sweep", "--input", "thrust", "--to", "1e400", &report], "finite number, not 1e400"),
        (&["dispersion", "--target", "inf", &report], "finite number, not inf"),
    ];
    for (args, reason) in cases {
        let output = run(args);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {}", stderr(&output));
        assert!(stderr(&output).contains(reason), "{args:?}: {}", stderr(&output));
        assert!(stdout(&output).is_empty(), "{args:?}: {}", stdout(&output));
    }
}

/// A tool given a scenario that cannot fly refuses it as a plain run does, naming the member.
#[test]
fn tools_refuse_an_invalid_scenario_as_a_plain_run_does() {
    let bad = edited_example("\"dry_mass_kg\": 500.0", "\"dry_mass_kg\": -5.0");
    let path = scratch_file("invalid-for-tools.json", bad.as_bytes());
    let path = path.to_str().expect("a UTF-8 path");
    let plain = run(&[path]);
    assert_eq!(plain.status.code(), Some(1));
    for args in
        [vec!["dispersion", "--flights", "5", path], vec!["sweep", "--input", "thrust", path]]
    {
        let output = run(&args);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {}", stdout(&output));
        assert_eq!(stderr(&output), stderr(&plain), "{args:?}");
        assert!(stderr(&output).contains("stages[0].dry_mass_kg"), "{}", stderr(&output));
    }
}

/// `--csv` writes into what is not a regular file (a named pipe here; a device alike) and
/// through a symbolic link, never replacing either by a regular file.
#[cfg(unix)]
#[test]
fn csv_writes_into_devices_pipes_and_links_without_replacing_them() {
    use std::os::unix::fs::FileTypeExt;
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-csv-targets");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    // A named pipe: the tool waits for a reader to open it. One that replaced it by a file
    // would end at once, so it is given a while to end before the pipe is read.
    let pipe = dir.join("pipe.csv");
    let made = Command::new("mkfifo").arg(&pipe).status().expect("mkfifo runs");
    assert!(made.success());
    let mut tool = Command::new(env!("CARGO_BIN_EXE_rocket-sim"))
        .args(["--csv", pipe.to_str().unwrap(), &example("report-example.json")])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    let started = std::time::Instant::now();
    while tool.try_wait().expect("the tool's status").is_none()
        && started.elapsed() < std::time::Duration::from_secs(2)
    {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(std::fs::metadata(&pipe).unwrap().file_type().is_fifo(), "the pipe was replaced");
    let through_pipe = std::fs::read_to_string(&pipe).expect("the pipe reads");
    assert!(tool.wait().expect("the tool ends").success());
    assert!(through_pipe.starts_with("t_s,altitude_m"), "{:?}", through_pipe.get(..40));
    // A symbolic link: its target gets the CSV, the link stays.
    let target = dir.join("target.csv");
    std::fs::write(&target, "old").unwrap();
    let link = dir.join("link.csv");
    std::os::unix::fs::symlink(&target, &link).expect("a symbolic link");
    let output = run(&["--csv", link.to_str().unwrap(), &example("report-example.json")]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink(), "link replaced");
    assert!(std::fs::read_to_string(&target).unwrap().starts_with("t_s,"), "target not written");
    // A link to a file not there yet: the file is made where it points, the link stays.
    let dangling = dir.join("dangling.csv");
    std::os::unix::fs::symlink("made-through-the-link.csv", &dangling).expect("a link");
    let output = run(&["--csv", dangling.to_str().unwrap(), &example("report-example.json")]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(std::fs::symlink_metadata(&dangling).unwrap().file_type().is_symlink());
    let made = std::fs::read_to_string(dir.join("made-through-the-link.csv")).unwrap();
    assert!(made.starts_with("t_s,"), "the link's target is the CSV");
    // (Not tried on a device such as /dev/null: a regression would replace the machine's.)
}
