//! Scenario files: JSON round trips, malformed files, unsupported versions and fuzzed `.eng`
//! texts inside a scenario.
//!
//! A malformed file must never panic and must give an error that says where (serde_json's
//! "at line L column C"); an unsupported version must be named as such by `simulate_scenario`.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use proptest::test_runner::Config;
use proptest::test_runner::RngSeed;
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::gravity::GravityModel;
use rocket_sim_core::member::StageMember;
use rocket_sim_core::motor::builtin_motor;
use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::scenario::SCENARIO_VERSION;
use rocket_sim_core::{
    simulate_scenario, DispersionOutcome, DispersionRecord, Integrator, IntegratorSettings, Member,
    MotorSpec, Problem, ReadError, Scenario, Spread, Stage, Units,
};
use std::panic::{catch_unwind, AssertUnwindSafe};

fn config(cases: u32) -> Config {
    // No regression files: this test may create only itself.
    // A fixed seed keeps CI reproducible; set PROPTEST_RNG_SEED to explore other cases.
    let explore = std::env::var_os("PROPTEST_RNG_SEED").is_some();
    let rng_seed = if explore { Config::default().rng_seed } else { RngSeed::Fixed(0x0c0f_fee5) };
    Config { cases, failure_persistence: None, rng_seed, ..Config::default() }
}

// ---------------------------------------------------------------------------------------------
// Random valid scenarios
// ---------------------------------------------------------------------------------------------

/// A number with at most 15 significant digits (a multiple of 1e-6 below 1e9): its shortest
/// decimal form parses back exactly with any correctly rounding reader, serde_json's default
/// fast path included (arbitrary doubles have their own round-trip test).
fn decimal(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    (lo..hi).prop_map(|v| (v * 1e6).round() / 1e6)
}

/// Any finite double, from subnormals to `f64::MAX`.
fn any_finite() -> impl Strategy<Value = f64> + Clone {
    use proptest::num::f64::{NEGATIVE, NORMAL, POSITIVE, SUBNORMAL, ZERO};
    POSITIVE | NEGATIVE | NORMAL | SUBNORMAL | ZERO
}

/// Text with the characters JSON must escape: quotes, backslashes, control characters,
/// CR/LF, non-ASCII.
fn awkward_text() -> impl Strategy<Value = String> {
    prop_oneof!["[ -~]{0,30}", "[\"\\\\\r\n\t;]{0,10}", "\\PC{0,20}", Just(String::new())]
}

fn motor_spec<S: Strategy<Value = f64> + Clone>(number: S) -> impl Strategy<Value = MotorSpec> {
    let constant = (number.clone(), number.clone(), number).prop_map(
        |(thrust_n, fuel_mass_kg, burn_rate_kg_s)| MotorSpec::Constant {
            thrust_n,
            fuel_mass_kg,
            burn_rate_kg_s,
        },
    );
    let builtin = awkward_text().prop_map(|name| MotorSpec::Builtin { name });
    let eng = (awkward_text(), prop::option::of(awkward_text()))
        .prop_map(|(file_text, motor)| MotorSpec::Eng { file_text, motor });
    prop_oneof![constant, builtin, eng]
}

/// A scenario whose every number comes from `number`; values need not make physical sense,
/// only be representable in JSON (finite).
fn scenario_with<S: Strategy<Value = f64> + Clone + 'static>(
    number: S,
) -> impl Strategy<Value = Scenario> {
    let n = || number.clone();
    let stage = (n(), motor_spec(n()), n()).prop_map(|(dry_mass_kg, motor, ignition_delay_s)| {
        Stage { dry_mass_kg, motor, ignition_delay_s }
    });
    let drag = prop_oneof![
        n().prop_map(|cd| DragModel::Constant { cd }),
        prop::collection::vec((n(), n()), 0..5).prop_map(|points| DragModel::MachTable { points }),
    ];
    let deploy = prop_oneof![
        n().prop_map(|delay_s| Deployment::Apogee { delay_s }),
        n().prop_map(|altitude_m| Deployment::Altitude { altitude_m }),
    ];
    let parachute =
        prop::option::of((n(), n(), deploy).prop_map(|(cd, diameter_m, deploy)| Parachute {
            cd,
            diameter_m,
            deploy,
        }));
    let integrator = (prop::sample::select(Integrator::ALL.to_vec()), n(), n(), n())
        .prop_map(|(method, dt_s, rtol, atol)| IntegratorSettings { method, dt_s, rtol, atol });
    let models = (
        drag,
        prop::sample::select(AtmosphereModel::ALL.to_vec()),
        prop::sample::select(GravityModel::ALL.to_vec()),
        parachute,
        integrator,
    );
    let head = (any::<u32>(), awkward_text(), prop::collection::vec(stage, 0..4), n());
    let view = (0..3usize, any::<bool>());
    (head, models, view).prop_map(
        |(
            (version, name, stages, area_m2),
            (drag, atmosphere, gravity, parachute, integrator),
            (pins, us),
        )| {
            let flight = Scenario {
                version,
                name: name.clone(),
                description: name,
                stages,
                area_m2,
                drag,
                atmosphere,
                gravity,
                parachute,
                launch: Default::default(),
                wind: Default::default(),
                integrator,
                pinned: Vec::new(),
                units: Units::Si,
                rocket: None,
                dispersion: None,
            };
            // Pinned flights are scenarios too: here, copies of this one; and a dispersion
            // with a result, its numbers the scenario's own.
            let units = if us { Units::UsCustomary } else { Units::Si };
            let dispersion = (pins == 1).then(|| dispersion_record(area_m2));
            Scenario { pinned: vec![flight.clone(); pins], units, dispersion, ..flight }
        },
    )
}

/// A dispersion record with a result, made of `x` (any double the scenario holds).
fn dispersion_record(x: f64) -> DispersionRecord {
    let spread = Spread {
        count: 3,
        mean: x,
        std_dev: x / 3.0,
        p5: x,
        p95: 2.0 * x,
        min: x,
        max: 3.0 * x,
        histogram: vec![1, 0, 2],
    };
    DispersionRecord {
        thrust_pct: x,
        burn_time_pct: 3.0,
        mass_pct: 2.0,
        cd_pct: 5.0,
        chute_cd_pct: 10.0,
        wind_speed_pct: 20.0,
        wind_direction_deg: x / 7.0,
        tilt_deg: 1.0,
        flights: 1000,
        seed: u64::MAX,
        target_apogee_m: 250.0,
        tolerance_m: 10.0,
        field_radius_m: x,
        result: Some(DispersionOutcome {
            refused: 1,
            elapsed_s: 0.25,
            apogee_m: spread.clone(),
            flight_time_s: Some(spread),
            share_within_target: Some(0.5),
            landing: Some(rocket_sim_core::LandingSpread {
                count: 3,
                mean_east_m: x,
                mean_north_m: -x / 3.0,
                ellipse_major_m: 2.0 * x,
                ellipse_minor_m: x,
                ellipse_bearing_deg: 90.0,
                share_in_ellipse: 1.0,
                farthest_m: 3.0 * x,
                share_within_field: Some(0.25),
            }),
        }),
    }
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn roundtrip_random_scenarios_with_decimal_numbers(
        scenario in scenario_with(decimal(0.0, 1e9))
    ) {
        let json = scenario.to_json();
        let back = Scenario::from_json(&json);
        prop_assert!(back.is_ok(), "{:?} for\n{json}", back.err());
        prop_assert_eq!(back.unwrap(), scenario);
    }
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn roundtrip_random_scenarios_with_any_finite_numbers(
        scenario in scenario_with(any_finite())
    ) {
        let json = scenario.to_json();
        let back = Scenario::from_json(&json);
        prop_assert!(back.is_ok(), "{:?} for\n{json}", back.err());
        prop_assert_eq!(back.unwrap(), scenario);
    }
}

#[test]
fn roundtrip_default_scenario_and_its_layout() {
    let scenario = Scenario::default();
    let json = scenario.to_json();
    assert_eq!(Scenario::from_json(&json).unwrap(), scenario);
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(value["version"], SCENARIO_VERSION);
    assert_eq!(value["stages"][0]["motor"]["kind"], "constant");
    assert_eq!(value["stages"][0]["motor"]["thrust_n"], 20_000.0);
    assert_eq!(value["integrator"]["method"], "rk4");
    // Optional members left out take the report's model.
    let minimal = r#"{"version": 1, "area_m2": 0.5, "stages": [{"dry_mass_kg": 500,
        "motor": {"kind": "constant", "thrust_n": 20000, "fuel_mass_kg": 500,
        "burn_rate_kg_s": 5}}]}"#;
    assert_eq!(Scenario::from_json(minimal).unwrap(), scenario);
}

#[test]
fn roundtrip_builtin_and_eng_motors_fly_the_same() {
    // The C6 written out as `.eng` text inside a scenario flies exactly as the built-in one.
    let c6 = builtin_motor("C6").unwrap();
    let mut text = format!(
        "; C6\r\nC6 18 70 0-3-5-7 {} {} Estes\r\n",
        c6.propellant_mass_kg, c6.total_mass_kg
    );
    for &(t_s, f_n) in &c6.curve.points()[1..] {
        text.push_str(&format!("   {t_s} {f_n}\r\n"));
    }
    let stage = |motor| Stage { dry_mass_kg: 0.05, motor, ignition_delay_s: 0.0 };
    let builtin = Scenario {
        stages: vec![stage(MotorSpec::Builtin { name: "C6".into() })],
        area_m2: 3.3e-4,
        ..Scenario::default()
    };
    let eng = Scenario {
        stages: vec![stage(MotorSpec::Eng { file_text: text, motor: Some("c6".into()) })],
        ..builtin.clone()
    };
    let eng = Scenario::from_json(&eng.to_json()).unwrap();
    assert_eq!(simulate_scenario(&eng).unwrap(), simulate_scenario(&builtin).unwrap());
}

// ---------------------------------------------------------------------------------------------
// Malformed files
// ---------------------------------------------------------------------------------------------

/// Reads `text`, catching a panic; an error must say where, as serde_json does.
fn read(text: &str) -> Result<Result<Scenario, String>, TestCaseError> {
    let result = catch_unwind(AssertUnwindSafe(|| Scenario::from_json(text)));
    let Ok(result) = result else {
        return Err(TestCaseError::fail(format!("from_json panicked on\n{text}")));
    };
    match result {
        Ok(scenario) => Ok(Ok(scenario)),
        Err(error) => {
            let message = error.to_string();
            // A text that does not start with a brace is no scenario at all: its message says
            // what a scenario is instead of a place (its first character would say nothing).
            let located = match error {
                ReadError::NotAScenario => message.starts_with("not a scenario file"),
                _ => {
                    let place = format!("line {} column {}", error.line(), error.column());
                    message.contains(&place) && error.line() >= 1
                }
            };
            prop_assert!(located, "no position in \"{message}\"");
            prop_assert!(message.len() < 500, "message too long: {message}");
            Ok(Err(message))
        }
    }
}

/// A valid file to damage: the default scenario or one with a parachute and two stages.
fn valid_file() -> impl Strategy<Value = String> {
    let mut staged = Scenario::default();
    staged.stages.push(Stage {
        dry_mass_kg: 10.0,
        motor: MotorSpec::Builtin { name: "H242T".into() },
        ignition_delay_s: 1.0,
    });
    staged.parachute =
        Some(Parachute { cd: 0.75, diameter_m: 1.0, deploy: Deployment::Apogee { delay_s: 1.0 } });
    prop::sample::select(vec![Scenario::default().to_json(), staged.to_json()])
}

/// Byte offsets of the occurrences of any of `chars` in `text`.
fn offsets(text: &str, chars: &[char]) -> Vec<usize> {
    text.char_indices().filter(|(_, c)| chars.contains(c)).map(|(i, _)| i).collect()
}

/// `text` with the `pick`-th (mod count) occurrence of `chars` replaced by `with`.
fn replace_nth(text: &str, chars: &[char], pick: usize, with: &str) -> String {
    let found = offsets(text, chars);
    let at = found[pick % found.len()];
    format!("{}{with}{}", &text[..at], &text[at + 1..])
}

/// The value after the `pick`-th `": "` replaced by `with` (a value of another type).
fn replace_nth_value(text: &str, pick: usize, with: &str) -> String {
    let colons: Vec<usize> = text.match_indices(": ").map(|(i, _)| i + 2).collect();
    let start = colons[pick % colons.len()];
    let rest = &text[start..];
    // A scalar value ends at the comma or line end; an object or array is left alone by
    // replacing only its opening bracket's line, which still breaks the structure.
    let end = rest.find([',', '\n']).unwrap_or(rest.len());
    // A string where a string is expected may be valid: put a number there instead.
    let with = if rest.starts_with('"') && with.starts_with('"') { "1" } else { with };
    format!("{}{with}{}", &text[..start], &rest[end..])
}

proptest! {
    #![proptest_config(config(500))]

    #[test]
    fn malformed_truncated_files_are_located_errors(file in valid_file(), cut in 0usize..10_000) {
        let cut = cut % file.len();
        prop_assert!(read(&file[..cut])?.is_err(), "prefix of {cut} bytes was accepted");
    }

    #[test]
    fn malformed_files_without_a_brace_are_located_errors(
        file in valid_file(),
        pick in any::<usize>(),
    ) {
        let damaged = replace_nth(&file, &['{', '}', '[', ']'], pick, "");
        prop_assert!(read(&damaged)?.is_err(), "accepted:\n{damaged}");
    }

    #[test]
    fn malformed_values_of_the_wrong_type_are_located_errors(
        file in valid_file(),
        pick in any::<usize>(),
        with in prop::sample::select(vec!["\"text\"", "true", "null", "[]", "{}", "-", "1e999x"]),
    ) {
        let damaged = replace_nth_value(&file, pick, with);
        prop_assert!(read(&damaged)?.is_err(), "accepted:\n{damaged}");
    }

    #[test]
    fn malformed_unknown_members_of_checked_objects_are_located_errors(
        file in valid_file(),
        pick in 0usize..3,
    ) {
        // The top level, a stage and the integrator reject members they do not know.
        let anchor = ["{\n", "{\n      \"dry_mass_kg\"", "\"integrator\": {"][pick];
        let at = file.find(anchor).unwrap() + anchor.find('{').unwrap() + 1;
        let damaged = format!("{}\"bogus_member\": 1,{}", &file[..at], &file[at..]);
        let message = read(&damaged)?.err();
        prop_assert!(message.as_deref().is_some_and(|m| m.contains("bogus_member")), "{message:?}");
    }

    #[test]
    fn malformed_random_edits_never_panic(
        file in valid_file(),
        edits in prop::collection::vec((any::<usize>(), "[ -~]{0,3}", 0usize..4), 1..6),
    ) {
        let mut text = file;
        for (at, insert, delete) in edits {
            let at = at % (text.len() + 1);
            let end = (at + delete).min(text.len());
            text = format!("{}{insert}{}", &text[..at], &text[end..]);
        }
        if let Ok(scenario) = read(&text)? {
            let result = catch_unwind(AssertUnwindSafe(|| simulate_scenario(&scenario)));
            prop_assert!(result.is_ok(), "simulate_scenario panicked on\n{text}");
        }
    }

    #[test]
    fn unsupported_versions_are_named_by_simulate_scenario(version in any::<u32>()) {
        prop_assume!(version != SCENARIO_VERSION);
        let json = Scenario::default().to_json();
        let file = json.replace("\"version\": 1", &format!("\"version\": {version}"));
        let scenario = Scenario::from_json(&file).unwrap();
        let expected = Err(Problem::UnsupportedVersion { found: version }.at(Member::Version));
        prop_assert_eq!(simulate_scenario(&scenario), expected);
    }
}

#[test]
fn unsupported_version_2_is_named_and_explained() {
    let file = Scenario::default().to_json().replace("\"version\": 1", "\"version\": 2");
    let error = simulate_scenario(&Scenario::from_json(&file).unwrap()).unwrap_err();
    assert_eq!(error, Problem::UnsupportedVersion { found: 2 }.at(Member::Version));
    let message = error.to_string();
    assert_eq!(message, "version: must be 1, the scenario version this program reads, not 2");
    // A version that is not a u32 is a located parse error.
    let negative = Scenario::default().to_json().replace("\"version\": 1", "\"version\": -1");
    let parse = Scenario::from_json(&negative).unwrap_err();
    assert_eq!((parse.line(), parse.to_string().contains("line 2")), (2, true), "{parse}");
}

#[test]
fn malformed_unknown_members_of_tagged_objects_are_errors() {
    let mut staged = Scenario::default();
    let deploy = Deployment::Apogee { delay_s: 1.0 };
    staged.parachute = Some(Parachute { cd: 0.75, diameter_m: 1.0, deploy });
    let file = staged.to_json();
    for tag in ["\"kind\": \"constant\",", "\"at\": \"apogee\","] {
        for (at, _) in file.match_indices(tag) {
            let at = at + tag.len();
            let damaged = format!("{} \"bogus_member\": 1,{}", &file[..at], &file[at..]);
            assert!(Scenario::from_json(&damaged).is_err(), "accepted:\n{damaged}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// `.eng` texts through MotorSpec::Eng
// ---------------------------------------------------------------------------------------------

/// The C6 as `.eng` text, to mutate.
fn c6_text() -> String {
    let c6 = builtin_motor("C6").unwrap();
    let mut text =
        format!("C6 18 70 0-3-5-7 {} {} Estes\n", c6.propellant_mass_kg, c6.total_mass_kg);
    for &(t_s, f_n) in &c6.curve.points()[1..] {
        text.push_str(&format!("{t_s} {f_n}\n"));
    }
    text
}

/// Flies `file_text` on a light rocket, catching a panic.
fn fly_eng(file_text: String) -> Result<(), TestCaseError> {
    let stage = Stage {
        dry_mass_kg: 0.05,
        motor: MotorSpec::Eng { file_text, motor: None },
        ignition_delay_s: 0.0,
    };
    let integrator = IntegratorSettings { dt_s: 0.01, ..IntegratorSettings::default() };
    let scenario =
        Scenario { stages: vec![stage], area_m2: 3.3e-4, integrator, ..Scenario::default() };
    let result = catch_unwind(AssertUnwindSafe(|| simulate_scenario(&scenario)));
    prop_assert!(result.is_ok(), "panicked on {scenario:#?}");
    if let Ok(Err(error)) = result {
        let motor = |m: &Member| matches!(m, Member::Stage(0, StageMember::Motor(_)));
        let integration = matches!(error.member, Member::Integrator(_));
        prop_assert!(motor(&error.member) || integration, "{error}");
        prop_assert!(!error.problem.to_string().is_empty());
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(500))]

    #[test]
    fn eng_any_text_never_panics(text in "\\PC{0,200}") {
        fly_eng(text)?;
    }

    #[test]
    fn eng_mutated_c6_never_panics(
        edits in prop::collection::vec(
            (any::<usize>(), "[-0-9eE.;+ \r\nA-Za-z]{0,4}", 0usize..6),
            1..8,
        ),
    ) {
        let mut text = c6_text();
        for (at, insert, delete) in edits {
            let at = at % (text.len() + 1);
            let end = (at + delete).min(text.len());
            text = format!("{}{insert}{}", &text[..at], &text[end..]);
        }
        fly_eng(text)?;
    }

    #[test]
    fn eng_random_numbers_never_panic(
        header in prop::collection::vec(prop::num::f64::ANY, 4),
        points in prop::collection::vec((prop::num::f64::ANY, prop::num::f64::ANY), 0..8),
    ) {
        let [diameter, length, propellant, total] = [header[0], header[1], header[2], header[3]];
        let mut text = format!("X1 {diameter} {length} 0 {propellant} {total} Fuzz\n");
        for (t, f) in points {
            text.push_str(&format!("{t} {f}\n"));
        }
        fly_eng(text)?;
    }
}
