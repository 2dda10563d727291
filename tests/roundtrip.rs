//! Every valid scenario survives every way the page and the command line carry it: its file
//! (read and saved again), the page's stored entry, and a shared link give back the same
//! scenario. Over every file in `scenarios/` and a generated set covering what the page's
//! controls cannot build by themselves: `.eng` motors naming a later motor of their file,
//! three stages, Cd–Mach tables, each parachute deployment, each integrator with its
//! tolerances. The example rockets fly as documented.
//!
//! The generated set is also written to `target/roundtrip-scenarios/`, where the end-to-end
//! test loads each file into the built page and compares its flight with `rocket-sim`'s.
#![cfg(not(target_arch = "wasm32"))]

use rocket_sim::presets::{presets, source_count};
use rocket_sim::share::{from_fragment, from_stored, to_fragment, to_stored};
use rocket_sim::sim::drag::DragModel;
use rocket_sim::sim::recovery::{Deployment, Parachute};
use rocket_sim::sim::{
    simulate_scenario, EventKind, Integrator, IntegratorSettings, Launch, MotorSpec, Outcome,
    Scenario, Stage, Wind, WindProfile,
};
use std::path::{Path, PathBuf};

/// Two motors in one `.eng` file: the second (B2, 0.9 s) is not the first (A1, 0.5 s).
const TWO_MOTORS: &str = "; two motors\nA1 18 70 0 0.004 0.012 Test\n 0.1 6\n 0.5 0\n;\n\
                          B2 18 70 0 0.006 0.015 Test\n 0.1 12\n 0.6 8\n 0.9 0\n";

fn repository(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn model_rocket(motor: MotorSpec) -> Scenario {
    Scenario {
        stages: vec![Stage { dry_mass_kg: 0.03, motor, ignition_delay_s: 0.0 }],
        area_m2: 0.000483,
        drag: DragModel::Constant { cd: 0.5 },
        integrator: IntegratorSettings { dt_s: 0.01, ..IntegratorSettings::default() },
        ..Scenario::default()
    }
}

fn chute(deploy: Deployment) -> Option<Parachute> {
    Some(Parachute { cd: 0.75, diameter_m: 0.3, deploy })
}

/// The generated scenarios, by file name.
fn generated() -> Vec<(&'static str, Scenario)> {
    let builtin = |name: &str| MotorSpec::Builtin { name: name.into() };
    let second_motor = MotorSpec::Eng { file_text: TWO_MOTORS.into(), motor: Some("B2".into()) };
    let mut three_stages = model_rocket(builtin("B6-0"));
    three_stages.stages.push(Stage {
        dry_mass_kg: 0.02,
        motor: MotorSpec::Eng { file_text: TWO_MOTORS.into(), motor: Some("b2 ".into()) },
        ignition_delay_s: 0.1,
    });
    three_stages.stages.push(Stage {
        dry_mass_kg: 0.015,
        motor: MotorSpec::Constant { thrust_n: 4.0, fuel_mass_kg: 0.004, burn_rate_kg_s: 0.005 },
        ignition_delay_s: 0.3,
    });
    three_stages.parachute = chute(Deployment::Apogee { delay_s: 0.5 });
    let table =
        DragModel::MachTable { points: vec![(0.0, 0.4), (0.9, 0.45), (1.1, 0.7), (3.0, 0.5)] };
    let mut transonic = model_rocket(builtin("F50T"));
    (transonic.drag, transonic.stages[0].dry_mass_kg) = (table, 0.15);
    let with_chute = |deploy| Scenario { parachute: chute(deploy), ..model_rocket(builtin("C6")) };
    let mut tilted_windy = with_chute(Deployment::Burnout { delay_s: 5.0 });
    tilted_windy.launch = Launch { rail_length_m: 1.0, angle_deg: 8.0, azimuth_deg: 300.0 };
    tilted_windy.wind = Wind { speed_m_s: 4.5, from_deg: 250.0, profile: WindProfile::OPEN_GROUND };
    let with_method = |method, rtol, atol| {
        let mut scenario = model_rocket(builtin("C6"));
        scenario.integrator = IntegratorSettings { method, dt_s: 0.02, rtol, atol };
        scenario
    };
    vec![
        ("eng-second-motor", model_rocket(second_motor)),
        ("three-stages", three_stages),
        ("cd-mach-table", transonic),
        ("deploy-apogee", with_chute(Deployment::Apogee { delay_s: 1.0 })),
        ("deploy-burnout", with_chute(Deployment::Burnout { delay_s: 5.0 })),
        ("deploy-altitude", with_chute(Deployment::Altitude { altitude_m: 120.0 })),
        ("integrator-euler", with_method(Integrator::Euler, 1e-9, 1e-9)),
        ("integrator-rk4", with_method(Integrator::Rk4, 1e-9, 1e-9)),
        ("integrator-dopri5", with_method(Integrator::Dopri5, 1e-7, 1e-8)),
        ("tilted-windy", tilted_windy),
    ]
}

/// Asserts that `scenario` reads back the same from its file, its stored entry and its link.
#[track_caller]
fn assert_round_trips(name: &str, scenario: &Scenario) {
    let saved = Scenario::from_json(&scenario.to_json()).expect("saved file reads");
    assert_eq!(&saved, scenario, "{name}: saved file");
    assert_eq!(from_stored(&to_stored(scenario)).as_ref(), Ok(scenario), "{name}: stored");
    assert_eq!(from_fragment(&to_fragment(scenario)).as_ref(), Ok(scenario), "{name}: link");
}

#[test]
fn every_example_file_round_trips_and_is_an_example_rocket() {
    let mut files = 0;
    for entry in std::fs::read_dir(repository("scenarios")).expect("scenarios/") {
        let path = entry.expect("entry").path();
        let text = std::fs::read_to_string(&path).expect("readable");
        let scenario = Scenario::from_json(&text).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        let name = path.file_stem().and_then(|s| s.to_str()).expect("file name");
        assert_round_trips(name, &scenario);
        let preset = presets().iter().find(|p| p.id == name);
        assert_eq!(preset.map(|p| &p.scenario), Some(&scenario), "{name} is not offered");
        files += 1;
    }
    assert_eq!((files, presets().len()), (source_count(), source_count()));
}

#[test]
fn generated_scenarios_round_trip_and_are_written_for_the_browser_test() {
    let directory = repository("target/roundtrip-scenarios");
    std::fs::create_dir_all(&directory).expect("target/ is writable");
    for (name, scenario) in generated() {
        assert_round_trips(name, &scenario);
        let flight = simulate_scenario(&scenario).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(flight.outcome, Outcome::Landed, "{name}");
        std::fs::write(directory.join(format!("{name}.json")), scenario.to_json()).expect("write");
    }
}

#[test]
fn an_eng_file_flies_the_motor_its_scenario_names() {
    // The page once dropped the motor name: a scenario naming the second motor flew the first.
    let first = MotorSpec::Eng { file_text: TWO_MOTORS.into(), motor: None };
    let second = MotorSpec::Eng { file_text: TWO_MOTORS.into(), motor: Some("B2".into()) };
    let burnout = |motor| {
        let flight = simulate_scenario(&model_rocket(motor)).expect("flies");
        flight.event(EventKind::Burnout).expect("burns out").at.t_s
    };
    assert_eq!(burnout(first), 0.5);
    assert_eq!(burnout(second), 0.9);
}

#[test]
fn every_example_rocket_flies_as_its_description_says() {
    for preset in presets() {
        let scenario = &preset.scenario;
        assert!(!scenario.name.is_empty(), "{}: no name", preset.id);
        let sentence = scenario.description.trim_end_matches('.');
        assert!(!sentence.is_empty() && !sentence.contains(". "), "{}: one sentence", preset.id);
        let flight = simulate_scenario(scenario).unwrap_or_else(|e| panic!("{}: {e}", preset.id));
        let expected = if preset.id == "too-heavy" { "does not lift off" } else { "landed" };
        let landed = flight.outcome == Outcome::Landed;
        assert_eq!(landed, expected == "landed", "{}: {}", preset.id, flight.outcome);
    }
}

/// The core's random scenarios, shared with its property tests.
#[path = "../src/sim/tests/common/mod.rs"]
mod common;

mod links_of_random_scenarios {
    use super::common::strategies::{scenario, valid_scenario, NASTY};
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngSeed};
    use rocket_sim::share::{from_fragment, to_fragment};
    use rocket_sim::sim::Scenario;

    fn config(cases: u32) -> Config {
        // A fixed seed keeps CI reproducible; set PROPTEST_RNG_SEED to explore other cases.
        let explore = std::env::var_os("PROPTEST_RNG_SEED").is_some();
        let rng_seed =
            if explore { Config::default().rng_seed } else { RngSeed::Fixed(0x0c0f_fee5) };
        Config { cases, failure_persistence: None, rng_seed, ..Config::default() }
    }

    /// Link → scenario → link gives back the same scenario and the same link.
    fn round_trips(scenario: &Scenario) -> Result<(), TestCaseError> {
        let fragment = to_fragment(scenario);
        let read = from_fragment(&fragment);
        prop_assert_eq!(read.as_ref(), Ok(scenario), "{}", fragment);
        prop_assert_eq!(to_fragment(&read.unwrap()), fragment);
        Ok(())
    }

    proptest! {
        #![proptest_config(config(3000))]

        /// Every scenario the core accepts, in a link, reads back as itself.
        #[test]
        fn every_accepted_scenario_round_trips_through_a_link(scenario in scenario(NASTY)) {
            if scenario.validate().is_ok() {
                round_trips(&scenario)?;
            }
        }

        /// The same for plausible scenarios, every one valid (upper stages lit 0.01 to 5 s
        /// after the one below, tolerances of every size).
        #[test]
        fn every_valid_scenario_round_trips_through_a_link(scenario in valid_scenario()) {
            prop_assert!(scenario.validate().is_ok(), "{:?}", scenario.validate());
            round_trips(&scenario)?;
        }
    }
}
