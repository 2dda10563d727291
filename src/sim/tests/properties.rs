//! Property tests of `simulate_scenario` over random scenarios, most of them nonsensical: every
//! numeric member may be NaN, ±∞, negative, zero, 1e-300 or 1e300; 0 to 4 stages; constant,
//! built-in (known or not) and random `.eng` motors; unsorted or empty drag tables; random
//! parachutes; every integrator; time steps from 1e-4 s to 10 s and beyond.
//!
//! Whatever the input, the core must not panic, must finish quickly (its work is bounded by
//! `MAX_STEPS`), and must return either an error or a flight whose samples are finite, in time
//! order, never below the pad and never massless.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::strategies::{scenario, valid_scenario, INVALID_OR_ZERO, NASTY};
use proptest::prelude::*;
use proptest::test_runner::Config;
use proptest::test_runner::RngSeed;
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::gravity::GravityModel;
use rocket_sim_core::member::{MotorMember, StageMember};
use rocket_sim_core::{
    simulate_scenario, EventKind, Flight, Integrator, IntegratorSettings, Member, MotorSpec,
    Outcome, Problem, Sample, Scenario, ScenarioError, Stage, MAX_STEPS,
};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// Each simulation must finish within this, or within [`REFERENCE_FACTOR`] times the core's
/// own worst case, whichever is longer. The core bounds its work by `MAX_STEPS` steps; in a
/// debug build a flight that uses them all (RK4, U.S. 1976 air above 86 km, where each air
/// evaluation walks every layer) takes ~1.5 s on an idle machine and twice that on a busy one,
/// so a fixed 2 s alone would be flaky, while unbounded work (a loop that never ends, samples
/// without limit) still fails at once.
const CASE_BUDGET: Duration = Duration::from_secs(2);
/// Allowance over the worst-case reference run, measured in the same process and conditions.
const REFERENCE_FACTOR: u32 = 3;

/// The costliest bounded flight: a 1 kg rocket on 31 kN climbing out of the atmosphere until
/// the step budget runs out (RK4, 1.2 ms steps, U.S. 1976, inverse-square gravity, Mach table).
fn worst_case_reference() -> Scenario {
    let motor =
        MotorSpec::Constant { thrust_n: 31_131.0, fuel_mass_kg: 1.0, burn_rate_kg_s: 0.166 };
    Scenario {
        stages: vec![Stage { dry_mass_kg: 1.0, motor, ignition_delay_s: 0.0 }],
        area_m2: 1e-4,
        drag: DragModel::transonic_example(),
        atmosphere: AtmosphereModel::Us1976,
        gravity: GravityModel::InverseSquare,
        integrator: IntegratorSettings {
            method: Integrator::Rk4,
            dt_s: 0.0012,
            ..Default::default()
        },
        ..Scenario::default()
    }
}

/// The same flight tilted into a wind growing with height: the flight in three dimensions,
/// whose every step goes through the driver (no quiet loop) and evaluates the wind's power law.
fn worst_case_reference_off_the_vertical() -> Scenario {
    Scenario {
        launch: rocket_sim_core::Launch { rail_length_m: 1.0, angle_deg: 5.0, azimuth_deg: 45.0 },
        wind: rocket_sim_core::Wind {
            speed_m_s: 8.0,
            from_deg: 225.0,
            profile: rocket_sim_core::WindProfile::OPEN_GROUND,
        },
        ..worst_case_reference()
    }
}

/// The time each case may take: measured once per process, the slower of the two references.
fn budget() -> Duration {
    static BUDGET: OnceLock<Duration> = OnceLock::new();
    *BUDGET.get_or_init(|| {
        let timed = |scenario: &Scenario| {
            let start = Instant::now();
            let result = simulate_scenario(scenario);
            let reference = start.elapsed();
            assert!(
                matches!(&result, Err(e) if matches!(e.problem, Problem::TooManySteps { .. })),
                "{result:?}"
            );
            reference
        };
        let vertical = timed(&worst_case_reference());
        let tilted = timed(&worst_case_reference_off_the_vertical());
        eprintln!(
            "worst-case references (MAX_STEPS steps): {vertical:?} vertical, {tilted:?} tilted"
        );
        CASE_BUDGET.max(vertical.max(tilted) * REFERENCE_FACTOR)
    })
}

/// Altitudes may undershoot the pad by round-off at a located landing.
const GROUND_SLACK_M: f64 = -1e-9;

/// The invariants every result must keep: samples (at least the first) in time order, each
/// after the one before except where an event changes what a sample shows (a burnout, a
/// separation, a parachute opening): then a second sample at the same time, which differs.
fn check_ordered(flight: &Flight) -> Result<(), TestCaseError> {
    prop_assert!(!flight.samples.is_empty(), "a flight has at least its first sample");
    prop_assert!(flight.samples.iter().all(|s| s.t_s.is_finite()), "a time is not finite");
    for (i, pair) in flight.samples.windows(2).enumerate() {
        let (before, after) = (&pair[0], &pair[1]);
        prop_assert!(
            after.t_s > before.t_s || (after.t_s == before.t_s && after != before),
            "sample {}: {after:?} after {before:?}",
            i + 1
        );
    }
    let mut previous_s = f64::NEG_INFINITY;
    for event in &flight.events {
        prop_assert!(event.at.t_s >= previous_s, "events out of order: {:?}", flight.events);
        previous_s = event.at.t_s;
    }
    Ok(())
}

/// The invariants of a flight: finite samples in time order, above the pad, with mass.
fn check_flight(flight: &Flight) -> Result<(), TestCaseError> {
    check_ordered(flight)?;
    for (i, s) in flight.samples.iter().enumerate() {
        prop_assert!(s.values().iter().all(|v| v.is_finite()), "sample {i}: {s:?}");
        prop_assert!(s.altitude_m >= GROUND_SLACK_M, "sample {i}: below the pad: {s:?}");
        prop_assert!(s.mass_kg > 0.0, "sample {i}: mass {}", s.mass_kg);
    }
    prop_assert!(flight.samples.len() <= MAX_STEPS, "{} samples", flight.samples.len());
    let summary = &flight.summary;
    let figures = [
        summary.apogee_m,
        summary.max_speed_m_s,
        summary.max_acceleration_m_s2,
        summary.max_deceleration_m_s2,
        summary.max_mach,
        summary.max_dynamic_pressure_pa,
    ];
    prop_assert!(figures.iter().all(|v| v.is_finite()), "{summary:?}");
    check_apogee(flight)
}

/// A landed flight that rose above the pad has at least one apogee event, and the summary's
/// apogee is the highest of them, at its time, and above every sample. (A burn too short to
/// move the rocket lands where it is, with no apogee.)
fn check_apogee(flight: &Flight) -> Result<(), TestCaseError> {
    let rose = flight.samples.iter().any(|s| s.altitude_m > 0.0);
    if flight.outcome != Outcome::Landed || !rose {
        return Ok(());
    }
    let apogees = flight.events.iter().filter(|e| e.kind == EventKind::Apogee);
    let highest = apogees.max_by(|a, b| a.at.altitude_m.total_cmp(&b.at.altitude_m));
    let Some(highest) = highest else {
        return Err(TestCaseError::fail(format!("landed without an apogee: {:?}", flight.events)));
    };
    let summary = &flight.summary;
    // The highest apogee event, or a sample above it (a dense output's hair above the turn).
    let at_sample = flight
        .samples
        .iter()
        .any(|s| Some(s.t_s) == summary.apogee_time_s && s.altitude_m == summary.apogee_m);
    prop_assert!(
        summary.apogee_time_s == Some(highest.at.t_s) || at_sample,
        "apogee {} m at {:?} s is neither the highest apogee event nor a sample",
        summary.apogee_m,
        summary.apogee_time_s
    );
    let top = flight.samples.iter().map(|s| s.altitude_m).fold(0.0, f64::max);
    prop_assert!(summary.apogee_m >= top, "apogee {} below a sample at {top}", summary.apogee_m);
    Ok(())
}

/// Runs one scenario, catching a panic and timing it.
fn run(scenario: &Scenario) -> Result<Result<Flight, ScenarioError>, TestCaseError> {
    let budget = budget();
    let start = Instant::now();
    let result = catch_unwind(AssertUnwindSafe(|| simulate_scenario(scenario)));
    let elapsed = start.elapsed();
    let Ok(result) = result else {
        return Err(TestCaseError::fail(format!("panicked on {scenario:#?}")));
    };
    prop_assert!(elapsed < budget, "took {elapsed:?} (budget {budget:?}): {scenario:#?}");
    Ok(result)
}

fn config(cases: u32) -> Config {
    // No regression files: this test may create only itself.
    // A fixed seed keeps CI reproducible; set PROPTEST_RNG_SEED to explore other cases.
    let explore = std::env::var_os("PROPTEST_RNG_SEED").is_some();
    let rng_seed = if explore { Config::default().rng_seed } else { RngSeed::Fixed(0x0c0f_fee5) };
    Config { cases, failure_persistence: None, rng_seed, ..Config::default() }
}

proptest! {
    #![proptest_config(config(1500))]

    /// Any input, extremes included: no panic, bounded time, samples in time order.
    #[test]
    fn never_panics_and_work_is_bounded_for_any_input(scenario in scenario(NASTY)) {
        if let Ok(flight) = run(&scenario)? {
            check_ordered(&flight)?;
        }
    }

    /// Invalid values and zeros anywhere, plausible values elsewhere: every flight returned is
    /// finite, in time order, above the pad and has mass.
    #[test]
    fn flights_are_finite_and_above_the_pad_for_invalid_or_zero_members(
        scenario in scenario(INVALID_OR_ZERO)
    ) {
        if let Ok(flight) = run(&scenario)? {
            check_flight(&flight)?;
        }
    }
}

proptest! {
    #![proptest_config(config(1500))]

    /// The full property with valid extremes too; the `extreme_*` tests below keep the cases
    /// it has found.
    #[test]
    fn flights_are_finite_and_above_the_pad_for_any_input(scenario in scenario(NASTY)) {
        if let Ok(flight) = run(&scenario)? {
            check_flight(&flight)?;
        }
    }
}

/// The first sample that is not finite or is below the pad, if any.
fn first_bad_sample(flight: &Flight) -> Option<(usize, Sample)> {
    let bad =
        |s: &Sample| !s.values().iter().all(|v| v.is_finite()) || s.altitude_m < GROUND_SLACK_M;
    flight.samples.iter().position(bad).map(|i| (i, flight.samples[i]))
}

/// Either an error, or a flight with only finite samples above the pad.
#[track_caller]
fn assert_err_or_sound(scenario: &Scenario) {
    if let Ok(flight) = simulate_scenario(scenario) {
        assert_eq!(first_bad_sample(&flight), None, "outcome {:?}", flight.outcome);
    }
}

/// Euler with cd = 1e300 once landed Ok with v = 8e290 m/s and acceleration −∞ (v² overflows
/// while v does not).
#[test]
fn extreme_drag_coefficient_with_euler_is_an_error_or_finite() {
    let mut scenario = Scenario { drag: DragModel::Constant { cd: 1e300 }, ..Scenario::default() };
    scenario.integrator.method = Integrator::Euler;
    assert_err_or_sound(&scenario);
}

#[test]
fn extreme_fuel_masses_that_overflow_their_sum_are_an_error() {
    let mut scenario = Scenario::default();
    let motor = MotorSpec::Constant { thrust_n: 1e3, fuel_mass_kg: f64::MAX, burn_rate_kg_s: 1.0 };
    let upper = Stage { dry_mass_kg: 1.0, motor, ignition_delay_s: 1.0 };
    scenario.stages.extend([upper.clone(), upper]);
    let error = simulate_scenario(&scenario).expect_err("fuel of f64::MAX is out of range");
    let fuel = Member::Stage(1, StageMember::Motor(MotorMember::FuelMass));
    assert_eq!(error.member, fuel, "{error}");
}

/// Dormand–Prince with rtol = 10 or 1e300 once flew the report rocket 133 m below the pad.
#[test]
fn extreme_relative_tolerance_is_rejected_or_sound() {
    for rtol in [10.0, 1e300] {
        let mut scenario = Scenario::default();
        scenario.integrator =
            IntegratorSettings { method: Integrator::Dopri5, rtol, ..scenario.integrator };
        assert_err_or_sound(&scenario);
    }
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn valid_scenarios_are_never_rejected_as_invalid(scenario in valid_scenario()) {
        match run(&scenario)? {
            Ok(flight) => check_flight(&flight)?,
            Err(error) if !error.problem.arises_in_flight() => {
                prop_assert!(false, "{error} for {scenario:#?}");
            }
            // A huge step on a stiff drag problem may diverge; a long descent may need more
            // steps than the budget. Both are reported, not hidden.
            Err(_) => {}
        }
    }
}

/// A summary's maximum, its time, and the same quantity of a sample.
type Maximum = (f64, f64, fn(&Sample) -> f64);

/// The summary's invariants on every accepted flight, beyond [`check_flight`]: every summary
/// figure finite and every maximum at least the largest sample's, for every method (they are
/// located between steps, and never below a recorded sample), at a time within the flight; a flight that rose and landed has an apogee
/// and any later one follows a burn since the one before; the highest apogee is above every
/// sample (`check_apogee`).
fn check_summary_invariants(flight: &Flight) -> Result<(), TestCaseError> {
    check_flight(flight)?;
    let summary = &flight.summary;
    let end_s = flight.samples.last().map_or(0.0, |s| s.t_s);
    let maxima: [Maximum; 5] = [
        (summary.max_speed_m_s, summary.max_speed_time_s, |s: &Sample| s.velocity_m_s.abs()),
        (summary.max_acceleration_m_s2, summary.max_acceleration_time_s, |s: &Sample| {
            s.acceleration_m_s2
        }),
        (summary.max_deceleration_m_s2, summary.max_deceleration_time_s, |s: &Sample| {
            -s.acceleration_m_s2
        }),
        (summary.max_mach, summary.max_mach_time_s, |s: &Sample| s.mach),
        (summary.max_dynamic_pressure_pa, summary.max_dynamic_pressure_time_s, |s: &Sample| {
            s.dynamic_pressure_pa
        }),
    ];
    for (index, (value, t_s, of)) in maxima.into_iter().enumerate() {
        prop_assert!(value.is_finite() && t_s.is_finite(), "maximum {index}: {summary:?}");
        prop_assert!((0.0..=end_s).contains(&t_s), "maximum {index} at {t_s} s of {end_s} s");
        let largest = flight.samples.iter().map(of).fold(0.0, f64::max);
        prop_assert!(value >= largest, "maximum {index}: {value} below a sample's {largest}");
    }
    // Off the vertical: the speed along the path and the distance from the pad, likewise.
    prop_assert!(flight.track.is_empty() || flight.track.len() == flight.samples.len());
    let path = [
        (summary.max_speed_m_s, flight.track.iter().map(|t| t.speed_m_s).fold(0.0, f64::max)),
        (
            summary.max_horizontal_distance_m,
            flight.track.iter().map(|t| t.distance_m()).fold(0.0, f64::max),
        ),
    ];
    for (value, largest) in path {
        prop_assert!(value >= largest, "{value} below a sample's {largest}: {summary:?}");
    }
    let t_s = summary.max_horizontal_distance_time_s;
    prop_assert!((0.0..=end_s).contains(&t_s), "the farthest point at {t_s} s of {end_s} s");
    let rose = flight.samples.iter().any(|s| s.altitude_m > 0.0);
    if flight.outcome == Outcome::Landed && rose {
        // A later apogee needs a motor burning since the one before (a thrust curve that
        // dips below the weight, an upper stage lit): a coasting rocket turns over once.
        let (mut apogees, mut burning, mut burned_since) = (0, true, true);
        for event in &flight.events {
            match event.kind {
                EventKind::Burnout => burning = false,
                EventKind::Ignition => (burning, burned_since) = (true, true),
                EventKind::Apogee => {
                    let events = &flight.events;
                    prop_assert!(burned_since, "a second apogee without a burn: {events:?}");
                    (apogees, burned_since) = (apogees + 1, burning);
                }
                _ => {}
            }
        }
        prop_assert!(apogees >= 1, "landed without an apogee: {:?}", flight.events);
    }
    Ok(())
}

/// How many of the summary property's scenarios flew (checked at the end of the run).
static ACCEPTED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Scenarios for the summary property: the valid ones, and one in four with an invalid or zero
/// member somewhere (refused, or flown and checked).
fn summary_scenario() -> impl Strategy<Value = Scenario> {
    let coarse = |mut scenario: Scenario| {
        // Steps of 10 ms and more, so that 20 000 flights fit in CI's time in a debug build.
        if scenario.integrator.dt_s < 0.01 {
            scenario.integrator.dt_s = 0.01;
        }
        scenario
    };
    prop_oneof![3 => valid_scenario(), 1 => scenario(INVALID_OR_ZERO).prop_map(coarse)]
}

/// At least 20 000 random scenarios (fixed seed), with the invariants of
/// [`check_summary_invariants`] on every accepted flight.
#[test]
fn twenty_thousand_scenarios_keep_every_invariant() {
    // PROPERTY_CASES runs more (with PROPTEST_RNG_SEED, other) scenarios than CI's.
    let cases: u32 =
        std::env::var("PROPERTY_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(20_000);
    let mut runner = proptest::test_runner::TestRunner::new(config(cases));
    let result = runner.run(&summary_scenario(), |scenario| {
        if let Ok(flight) = run(&scenario)? {
            ACCEPTED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            check_summary_invariants(&flight)?;
        }
        Ok(())
    });
    if let Err(error) = result {
        panic!("{error}");
    }
    let accepted = ACCEPTED.load(std::sync::atomic::Ordering::Relaxed);
    eprintln!("{cases} scenarios, {accepted} flown and checked");
    assert!(accepted >= cases as usize / 2, "only {accepted} of {cases} flew");
}

/// A first stage burning for 2e-300 s leaves the rocket airborne at exactly h = 0; with Euler
/// it once sank to −2.5 mm (the landing event needs h > 0 at a step's start).
#[test]
fn extreme_instant_first_stage_never_sinks_below_the_pad() {
    let motor = MotorSpec::Constant { thrust_n: 1e4, fuel_mass_kg: 1e-300, burn_rate_kg_s: 0.5 };
    let upper = Stage {
        dry_mass_kg: 0.03,
        motor: MotorSpec::Builtin { name: "F50T".into() },
        ignition_delay_s: 0.0,
    };
    let scenario = Scenario {
        stages: vec![Stage { dry_mass_kg: 40.0, motor, ignition_delay_s: 0.0 }, upper],
        area_m2: 0.02,
        integrator: IntegratorSettings {
            method: Integrator::Euler,
            dt_s: 0.2,
            ..Default::default()
        },
        ..Scenario::default()
    };
    assert_err_or_sound(&scenario);
}

#[test]
fn extreme_area_on_the_pad_gives_finite_samples() {
    let motor = MotorSpec::Constant { thrust_n: 1.0, fuel_mass_kg: 1.0, burn_rate_kg_s: 1.0 };
    let scenario = Scenario {
        stages: vec![Stage { dry_mass_kg: 100.0, motor, ignition_delay_s: 0.0 }],
        area_m2: f64::MAX,
        drag: DragModel::Constant { cd: 1.5 },
        ..Scenario::default()
    };
    assert_err_or_sound(&scenario);
}
