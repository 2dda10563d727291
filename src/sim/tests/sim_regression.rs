//! The report's example as a regression, and one test per defect of the report's model
//! (`shared/reference/physics.md` §1) showing that it is fixed.
//!
//! The pinned figures of the report's example were read from the simulator and are checked
//! here against an independent computation: the powered ascent integrated by a few lines of
//! RK4 written in this file (mass as a known function of time, not a state), then the coast and
//! the fall in closed form (physics.md §2).

mod common;

use common::*;
use rocket_sim_core::{
    format_number, simulate, Compared, EventKind, Inputs, Integrator, Outcome, Sample, GRAVITY_M_S2,
};

/// Report example, RK4, dt = 0.1 s. Pinned to ten significant figures.
const REPORT_APOGEE_M: f64 = 40_070.381_48;
const REPORT_APOGEE_S: f64 = 130.165_639_8;
const REPORT_IMPACT_M_S: f64 = 282.979_271_2;
const REPORT_FLIGHT_S: f64 = 291.758_282_9;
/// RK4's error on the report example at dt = 0.1 s, measured against dt = 0.001 s: 6e-12
/// relative on the apogee, 3e-12 on the flight time (whose event is located to 1e-9 s), 1e-14
/// on the impact speed. 1e-9 is ~100× that and covers the ten pinned figures.
const RK4_REPORT_DT: Tol = Tol::Rel(1e-9);
/// The brief's "within 1e-6 s" for event times that have an exact reference.
const EVENT_TIME: Tol = Tol::Abs(1e-6);

/// The powered ascent of `inputs` (lifting off at t = 0), integrated independently of src/sim:
/// RK4 on (h, v) with m(t) = m0 − ṁ t in closed form, `steps` equal steps to burnout.
fn independent_burnout(inputs: &Inputs, steps: u32) -> (f64, f64) {
    let k = drag_factor_kg_m(inputs);
    let burn_s = inputs.fuel_mass_kg / inputs.burn_rate_kg_s;
    let accel = |t: f64, v: f64| {
        let m = inputs.initial_mass_kg - inputs.burn_rate_kg_s * t;
        (inputs.thrust_n - k * v * v.abs()) / m - GRAVITY_M_S2
    };
    let dt = burn_s / f64::from(steps);
    let (mut h, mut v) = (0.0, 0.0);
    for i in 0..steps {
        let t = f64::from(i) * dt;
        let k1 = accel(t, v);
        let k2 = accel(t + 0.5 * dt, v + 0.5 * dt * k1);
        let k3 = accel(t + 0.5 * dt, v + 0.5 * dt * k2);
        let k4 = accel(t + dt, v + dt * k3);
        // h' = v: the stage velocities are v + c·dt·k.
        h += dt / 6.0 * (6.0 * v + dt * (k1 + k2 + k3));
        v += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    (v, h)
}

#[test]
fn regress_report_example() {
    let inputs = Inputs::default();
    assert_eq!((inputs.integrator, inputs.dt_s), (Integrator::Rk4, 0.1));
    let flight = landed(&inputs);
    assert_eq!(event_at(&flight, EventKind::Liftoff).t_s, 0.0, "thrust exceeds weight at once");
    assert_eq!(event_at(&flight, EventKind::Burnout).t_s, 100.0, "500 kg / 5 kg/s");
    let apogee = event_at(&flight, EventKind::Apogee);
    let landing = event_at(&flight, EventKind::Landing);
    let s = &flight.summary;
    assert_close(s.apogee_m, REPORT_APOGEE_M, RK4_REPORT_DT, "apogee");
    assert_close(apogee.altitude_m, REPORT_APOGEE_M, RK4_REPORT_DT, "apogee event");
    assert_close(apogee.t_s, REPORT_APOGEE_S, RK4_REPORT_DT, "apogee time");
    assert_close(s.apogee_time_s.unwrap(), REPORT_APOGEE_S, RK4_REPORT_DT, "summary time");
    assert_close(-landing.velocity_m_s, REPORT_IMPACT_M_S, RK4_REPORT_DT, "impact");
    assert_close(s.impact_speed_m_s.unwrap(), REPORT_IMPACT_M_S, RK4_REPORT_DT, "summary impact");
    assert_close(s.flight_time_s.unwrap(), REPORT_FLIGHT_S, RK4_REPORT_DT, "flight time");

    // A step ten times smaller agrees: the pinned figures are converged, not step artefacts.
    let fine = landed(&Inputs { dt_s: 0.01, ..inputs });
    let fine_s = &fine.summary;
    assert_close(fine_s.apogee_m, REPORT_APOGEE_M, RK4_REPORT_DT, "apogee at dt 0.01");
    let fine_apogee_s = fine_s.apogee_time_s.unwrap();
    assert_close(fine_apogee_s, REPORT_APOGEE_S, RK4_REPORT_DT, "apogee time at dt 0.01");
    let fine_impact = fine_s.impact_speed_m_s.unwrap();
    assert_close(fine_impact, REPORT_IMPACT_M_S, RK4_REPORT_DT, "impact at dt 0.01");
    let fine_flight_s = fine_s.flight_time_s.unwrap();
    assert_close(fine_flight_s, REPORT_FLIGHT_S, RK4_REPORT_DT, "flight time at dt 0.01");
}

#[test]
fn regress_report_example_pinned_figures_are_independent() {
    // The pinned figures from an independent computation: burn by the RK4 above at 20 000
    // steps (dt = 0.005 s, error ~1e-16 relative), coast and fall in closed form at dry mass.
    let inputs = Inputs::default();
    let (m, k) = (inputs.dry_mass_kg(), drag_factor_kg_m(&inputs));
    let (v_bo, h_bo) = independent_burnout(&inputs, 20_000);
    let apogee_m = h_bo + coast_height_m(m, k, v_bo);
    let apogee_s = 100.0 + coast_time_s(m, k, v_bo);
    let flight_s = apogee_s + fall_time_s(m, k, apogee_m);
    let impact = fall_speed_after_drop_m_s(m, k, apogee_m);
    assert_close(apogee_m, REPORT_APOGEE_M, RK4_REPORT_DT, "independent apogee");
    assert_close(apogee_s, REPORT_APOGEE_S, RK4_REPORT_DT, "independent apogee time");
    assert_close(impact, REPORT_IMPACT_M_S, RK4_REPORT_DT, "independent impact");
    assert_close(flight_s, REPORT_FLIGHT_S, RK4_REPORT_DT, "independent flight time");
    // And the simulator's burnout state itself.
    let burnout = event_at(&landed(&inputs), EventKind::Burnout);
    assert_close(burnout.velocity_m_s, v_bo, RK4_REPORT_DT, "v_bo");
    assert_close(burnout.altitude_m, h_bo, RK4_REPORT_DT, "h_bo");
}

#[test]
fn regress_vacuum_euler_matches_physics_md() {
    // physics.md: explicit Euler on the small vacuum rocket gives 1597.5 m (dt 0.1 s) and
    // 1621.75 m (dt 0.01 s), each known to half its last quoted digit.
    let rocket = small_vacuum_rocket(0.1, Integrator::Euler);
    for (dt_s, apogee_m, tol) in [(0.1, 1597.5, Tol::Abs(0.05)), (0.01, 1621.75, Tol::Abs(0.005))] {
        let flight = landed(&Inputs { dt_s, ..rocket });
        let what = format!("Euler apogee at dt {dt_s}");
        assert_close(event_at(&flight, EventKind::Apogee).altitude_m, apogee_m, tol, &what);
    }
}

#[test]
fn defect_drag_direction_fixed() {
    // The report's drag always pointed down, so the fall sped up without bound (~31 km/s at
    // impact). Against the velocity, the fall tends to the dry rocket's terminal speed.
    let inputs = Inputs::default();
    let flight = landed(&inputs);
    let (m, k) = (inputs.dry_mass_kg(), drag_factor_kg_m(&inputs));
    let v_t = terminal_speed_m_s(m, k);
    let impact = flight.summary.impact_speed_m_s.unwrap();
    assert!(impact < v_t, "impact {impact} m/s above the terminal speed {v_t} m/s");
    // After a 40 km fall the remaining gap is v_t · exp(−2gH/v_t²)/2 ≈ 3e-5 relative.
    assert_close(impact, v_t, Tol::Rel(1e-4), "impact vs terminal speed");
    let apogee_s = event_at(&flight, EventKind::Apogee).t_s;
    let burnout_s = event_at(&flight, EventKind::Burnout).t_s;
    for s in flight.samples.iter().filter(|s| s.t_s > apogee_s && s.velocity_m_s < 0.0) {
        // Falling: drag pushes up, so a = −g + D/m lies in (−g, 0].
        assert!(
            s.acceleration_m_s2 > -GRAVITY_M_S2,
            "descent at t = {}: a = {}",
            s.t_s,
            s.acceleration_m_s2
        );
        assert!(
            s.acceleration_m_s2 <= 0.0,
            "descent at t = {}: a = {}",
            s.t_s,
            s.acceleration_m_s2
        );
        // Near terminal speed the two terms cancel: the round-off scale is g, not a.
        let expected = -GRAVITY_M_S2 + s.drag_n / s.mass_kg;
        let tol = Tol::Abs(1e-12 * GRAVITY_M_S2);
        assert_close(s.acceleration_m_s2, expected, tol, "descent a = −g + D/m");
    }
    for s in flight.samples.iter().filter(|s| s.t_s > burnout_s && s.t_s < apogee_s) {
        // Coasting up: drag and weight both pull down.
        let expected = -GRAVITY_M_S2 - s.drag_n / s.mass_kg;
        assert_close(s.acceleration_m_s2, expected, Tol::Rel(1e-12), "ascent a = −g − D/m");
    }
    for s in &flight.samples {
        assert_close(s.drag_n, k * s.velocity_m_s * s.velocity_m_s, Tol::Rel(1e-12), "D = k v²");
    }
}

/// Every altitude is 0 and the rocket never moved.
fn assert_on_pad(samples: &[Sample], what: &str) {
    for s in samples {
        assert_eq!((s.altitude_m, s.velocity_m_s), (0.0, 0.0), "{what}: t = {} s", s.t_s);
        assert_eq!(s.acceleration_m_s2, 0.0, "{what}: held by the pad at t = {} s", s.t_s);
    }
}

#[test]
fn defect_no_pad_fixed_rocket_waits_until_thrust_equals_weight() {
    // 7 000 N lifts the dry 500 kg (4 905 N) but not the full 1 000 kg (9 810 N): the report's
    // rocket sank below the pad on the first step. Here it waits, burning, until m g = T.
    let inputs = Inputs { thrust_n: 7000.0, ..Inputs::default() };
    let flight = landed(&inputs);
    let liftoff_s =
        (inputs.initial_mass_kg - inputs.thrust_n / GRAVITY_M_S2) / inputs.burn_rate_kg_s;
    let liftoff = event_at(&flight, EventKind::Liftoff);
    assert_close(liftoff.t_s, liftoff_s, EVENT_TIME, "liftoff time (m0 − T/g)/ṁ");
    let on_pad: Vec<Sample> =
        flight.samples.iter().copied().filter(|s| s.t_s < liftoff.t_s).collect();
    // One sample per step from t = 0 until liftoff at 57.29 s: 573 at dt = 0.1 s.
    let steps_on_pad = (liftoff_s / inputs.dt_s).floor() as usize + 1;
    assert_eq!(on_pad.len(), steps_on_pad, "samples on the pad");
    assert_on_pad(&on_pad, "before liftoff");
    assert!(flight.samples.iter().all(|s| s.altitude_m >= 0.0), "below the pad");
    assert!(flight.summary.apogee_m > 1000.0, "it flies once lifted off");
    assert_close(flight.summary.liftoff_time_s.unwrap(), liftoff_s, EVENT_TIME, "summary liftoff");
}

#[test]
fn defect_no_pad_fixed_thrust_below_dry_weight_never_lifts_off() {
    for thrust_n in [4000.0, 0.0] {
        let inputs = Inputs { thrust_n, ..Inputs::default() };
        let flight = simulate(&inputs).expect("valid inputs");
        let weight_n = inputs.dry_mass_kg() * GRAVITY_M_S2;
        assert_eq!(
            flight.outcome,
            Outcome::NoLiftoff { thrust_n, weight_n, at_s: None, compared: Compared::Weight }
        );
        let message = flight.outcome.to_string();
        assert!(message.to_lowercase().contains("does not lift off"), "{message}");
        assert!(message.contains(&format_number(thrust_n)), "{message} names the thrust");
        assert_on_pad(&flight.samples, &format!("thrust {thrust_n} N"));
        assert!(flight.event(EventKind::Liftoff).is_none());
        assert_eq!(flight.summary.apogee_m, 0.0);
    }
}

#[test]
fn defect_no_pad_fixed_thrust_equal_to_initial_weight() {
    // T = m0 g: from the first instant the burning rocket weighs less than its thrust, so it
    // lifts off at (m0 − T/g)/ṁ = 0 s. The liftoff event function m g − T starts at exactly 0,
    // not above it, so the crossing is never seen and the rocket sits out the whole burn.
    let inputs = Inputs { thrust_n: 9810.0, ..Inputs::default() };
    assert_eq!(inputs.initial_mass_kg * GRAVITY_M_S2, inputs.thrust_n);
    let flight = simulate(&inputs).expect("valid inputs");
    assert_eq!(flight.outcome, Outcome::Landed, "{}", flight.outcome);
    assert_close(event_at(&flight, EventKind::Liftoff).t_s, 0.0, EVENT_TIME, "liftoff time");
}

#[test]
fn defect_no_pad_fixed_rocket_lifting_off_at_burnout() {
    // The landing event function is the altitude, and a crossing needs it positive at the start
    // of a step. Three ways to start the coast at exactly h = 0 (each case is the report rocket
    // unless stated): the thrust equals the dry weight (the liftoff function m g − T reaches 0
    // at the burnout instant, where liftoff is then located, so the rocket coasts from h = 0,
    // v = 0); the thrust barely exceeds the dry weight with Euler (liftoff within the last
    // step, whose Euler update uses v = 0 and a = (T − m g)/m = 0, so the rocket does not move
    // before burnout); a burn too short for the climb to be representable. Expected: no error,
    // never below the pad, over within a couple of steps of burnout. Today: Err(TooManySteps)
    // after 1e6 steps, ~100 000 simulated seconds of falling through the ground.
    let base = Inputs::default();
    let cases = [
        ("T = dry weight, RK4, dt 0.1", Inputs { thrust_n: 4905.0, ..base }),
        ("T = dry weight, RK4, dt 1", Inputs { thrust_n: 4905.0, dt_s: 1.0, ..base }),
        ("T = 4 906 N, Euler", Inputs { thrust_n: 4906.0, integrator: Integrator::Euler, ..base }),
        ("burn rate 100 000 kg/s (the largest accepted)", Inputs { burn_rate_kg_s: 1e5, ..base }),
        ("fuel 1e-300 kg", Inputs { fuel_mass_kg: 1e-300, ..base }),
    ];
    for (what, inputs) in cases {
        let flight = match simulate(&inputs) {
            Ok(flight) => flight,
            Err(e) => panic!("{what}: {e}"),
        };
        assert!(flight.samples.iter().all(|s| s.altitude_m >= 0.0), "{what}: below the pad");
        let burn_s = inputs.fuel_mass_kg / inputs.burn_rate_kg_s;
        let end_s = flight.samples.last().unwrap().t_s;
        assert!(end_s <= burn_s + 2.0 * inputs.dt_s, "{what}: ends at {end_s} s");
    }
}

/// Samples strictly before burnout for a burn of `burn_s` at `dt_s`: ⌈burn/dt⌉ steps, the last
/// one shortened to end at burnout; when dt divides the burn in decimal arithmetic (0.1 into
/// 100) the binary quotient is within a few ulps of an integer, which is the step count.
fn burn_steps(burn_s: f64, dt_s: f64) -> usize {
    let quotient = burn_s / dt_s;
    let nearest = quotient.round();
    let count =
        if (quotient - nearest).abs() <= 1e-9 * nearest { nearest } else { quotient.ceil() };
    count as usize
}

#[test]
fn defect_fuel_overshoot_fixed() {
    // The report's fuel −= ṁ dt overshot on the last step (mass below dry mass) and rounding
    // made the step count depend on dt (100 001 steps at dt = 0.001 s for the 100 s burn).
    let dts_s = [0.1, 0.01, 0.001, 0.3, 0.7, 0.07, 0.015, 3.0, 7.0, 0.123];
    // The fixed-step methods, whose step count is ⌈burn/dt⌉.
    for integrator in [Integrator::Euler, Integrator::Rk4] {
        for dt_s in dts_s {
            let inputs = Inputs { dt_s, integrator, ..Inputs::default() };
            let flight = landed(&inputs);
            let what = format!("{integrator:?} dt {dt_s}");
            let dry_kg = inputs.dry_mass_kg();
            let burnout = event_at(&flight, EventKind::Burnout);
            assert_eq!(burnout.t_s, inputs.fuel_mass_kg / inputs.burn_rate_kg_s, "{what}");
            assert_eq!(burnout.mass_kg, dry_kg, "{what}: burnout mass");
            for s in &flight.samples {
                assert!(s.mass_kg >= dry_kg, "{what}: mass {} kg at t = {} s", s.mass_kg, s.t_s);
                if s.t_s >= burnout.t_s {
                    assert_eq!(s.mass_kg, dry_kg, "{what}: mass after burnout at t = {} s", s.t_s);
                }
            }
            let before: Vec<&Sample> =
                flight.samples.iter().filter(|s| s.t_s < burnout.t_s).collect();
            assert_eq!(before.len(), burn_steps(burnout.t_s, dt_s), "{what}: steps in the burn");
            let last_step_s = burnout.t_s - before.last().unwrap().t_s;
            assert!(
                last_step_s > 1e-6 * dt_s && last_step_s <= dt_s * (1.0 + 1e-9),
                "{what}: last burn step {last_step_s:e} s (no sliver, no overlong step)"
            );
        }
    }
    let flight = landed(&Inputs { dt_s: 0.001, ..Inputs::default() });
    let steps = flight.samples.iter().filter(|s| s.t_s < 100.0).count();
    assert_eq!(steps, 100_000, "the 100 s burn at dt = 0.001 s");
}

#[test]
fn defect_landing_located_fixed() {
    // The report stopped at the first sample below ground. The landing must be located: no
    // sample below ground, the last sample exactly at 0 and at the landing time.
    let vacuum = Inputs { drag_coefficient: 0.0, ..Inputs::default() };
    for inputs in [Inputs::default(), vacuum, Inputs { integrator: Integrator::Euler, ..vacuum }] {
        let what = format!("Cd {} {:?}", inputs.drag_coefficient, inputs.integrator);
        let flight = landed(&inputs);
        assert!(flight.samples.iter().all(|s| s.altitude_m >= 0.0), "{what}: below ground");
        let last = *flight.samples.last().unwrap();
        assert_eq!(last.altitude_m, 0.0, "{what}: last sample at the ground");
        assert_eq!(flight.events.last().map(|e| (e.kind, e.at)), Some((EventKind::Landing, last)));
        assert!(last.velocity_m_s < 0.0, "{what}: lands moving down");
        // Where the landing should be, from the sample before it: Euler's step is linear, so the
        // ground is −h/v after it; in vacuum RK4 is exact on the parabola from the apogee.
        let before = flight.samples[flight.samples.len() - 2];
        let expected_s = if inputs.integrator == Integrator::Euler {
            before.t_s - before.altitude_m / before.velocity_m_s
        } else if inputs.drag_coefficient == 0.0 {
            let apogee = event_at(&flight, EventKind::Apogee);
            apogee.t_s + (2.0 * apogee.altitude_m / GRAVITY_M_S2).sqrt()
        } else {
            let fine = landed(&Inputs { dt_s: 0.001, ..inputs });
            event_at(&fine, EventKind::Landing).t_s
        };
        assert_close(last.t_s, expected_s, EVENT_TIME, &format!("{what}: landing time"));
        assert!(last.t_s - before.t_s <= inputs.dt_s * (1.0 + 1e-12), "{what}: landing step");
    }
}

#[test]
fn defect_time_lag_fixed() {
    // The report stored the time before the step with the state after it. Here the first sample
    // is the state at t = 0, and during the burn the mass, m0 − ṁ t, dates each sample: one
    // step of lag would be ṁ dt = 0.5 kg off.
    for inputs in [Inputs::default(), Inputs { thrust_n: 7000.0, dt_s: 0.3, ..Inputs::default() }] {
        let flight = landed(&inputs);
        let first = flight.samples[0];
        assert_eq!((first.t_s, first.altitude_m, first.velocity_m_s), (0.0, 0.0, 0.0));
        assert_eq!(first.mass_kg, inputs.initial_mass_kg);
        let burnout_s = event_at(&flight, EventKind::Burnout).t_s;
        for s in flight.samples.iter().filter(|s| s.t_s < burnout_s) {
            let mass_kg = inputs.initial_mass_kg - inputs.burn_rate_kg_s * s.t_s;
            assert_close(s.mass_kg, mass_kg, Tol::Rel(1e-12), &format!("mass at t = {} s", s.t_s));
        }
        let event_times: Vec<f64> = flight.events.iter().map(|e| e.at.t_s).collect();
        for pair in flight.samples.windows(2) {
            let (a, b) = (pair[0].t_s, pair[1].t_s);
            let duplicate_event = a == b && event_times.contains(&a);
            assert!(b > a || duplicate_event, "time goes from {a} s to {b} s");
        }
    }
}

/// With the sustainer lit 4 s after the booster burns out, the two-stage
/// example turns over twice; the summary's apogee is the higher one, at its own time.
#[test]
fn regress_two_apogees_the_summary_gives_the_highest_at_its_time() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/two-stage.json"
    ))
    .expect("example file");
    let mut scenario = rocket_sim_core::Scenario::from_json(&text).expect("parses");
    scenario.stages[1].ignition_delay_s = 4.0;
    let flight = rocket_sim_core::simulate_scenario(&scenario).expect("flies");
    let apogees: Vec<_> = flight.events.iter().filter(|e| e.kind == EventKind::Apogee).collect();
    assert_eq!(apogees.len(), 2, "{apogees:?}");
    let highest =
        apogees.iter().max_by(|a, b| a.at.altitude_m.total_cmp(&b.at.altitude_m)).unwrap();
    assert_eq!(flight.summary.apogee_time_s, Some(highest.at.t_s));
    let (first, second) = (apogees[0].at, apogees[1].at);
    assert!(
        second.altitude_m > first.altitude_m,
        "the sustainer climbs higher: {first:?} {second:?}"
    );
    assert!(highest.at.t_s > first.t_s, "the second apogee, at {} s", highest.at.t_s);
    let top = flight.samples.iter().map(|s| s.altitude_m).fold(0.0, f64::max);
    assert_close(flight.summary.apogee_m, top, Tol::Rel(1e-12), "apogee");
    assert!(highest.at.altitude_m >= top * (1.0 - 1e-12), "the apogee event is the top");
}

/// A thrust curve that never lifts its rocket: the sentence states the thrust and weight of
/// the instant where they came closest (the curve's peak), the thrust below the weight, and
/// never two figures that read the same.
#[test]
fn regress_no_liftoff_states_the_figures_that_decided() {
    let text = include_str!("../../../scenarios/too-heavy.json");
    let mut scenario = rocket_sim_core::Scenario::from_json(text).expect("the example reads");
    // The C6's 14.09 N peak lifts 14.09 / 9.81 = 1.43629 kg, 0.02166 kg of it the motor then:
    // the last two airframes leave the peak's thrust and weight a hair apart.
    for dry_mass_kg in [1.5, 1.4147, 1.41465] {
        scenario.stages[0].dry_mass_kg = dry_mass_kg;
        let flight = rocket_sim_core::simulate_scenario(&scenario).expect("it flies or stays");
        let Outcome::NoLiftoff { thrust_n, weight_n, at_s, .. } = flight.outcome else {
            panic!("{dry_mass_kg} kg lifted off: {}", flight.outcome);
        };
        assert!(thrust_n < weight_n, "{dry_mass_kg} kg: {}", flight.outcome);
        let c6 = rocket_sim_core::motor::builtin_motor("C6").expect("built in");
        assert_eq!(thrust_n, c6.curve.peak_thrust_n(), "{dry_mass_kg} kg: the peak's figures");
        assert!(at_s.is_some_and(|t_s| t_s > 0.0 && t_s < 1.0), "{}", flight.outcome);
        let message = flight.outcome.to_string();
        let figures: Vec<&str> =
            message.split(' ').filter(|w| w.starts_with(|c: char| c.is_ascii_digit())).collect();
        assert_ne!(figures[0], figures[1], "{message}");
    }
}

/// A falling upper stage lit just above the ground turns up 0.9 mm below it between two
/// Dormand–Prince step ends above it: a landing, for every method, not a flight that touches
/// the ground and flies on (to 430 m).
#[test]
fn regress_a_landing_between_two_step_ends_above_the_ground_is_found() {
    use rocket_sim_core::{IntegratorSettings, MotorSpec, Scenario, Stage};
    let constant = |thrust_n, fuel_mass_kg, burn_rate_kg_s| MotorSpec::Constant {
        thrust_n,
        fuel_mass_kg,
        burn_rate_kg_s,
    };
    let booster =
        Stage { dry_mass_kg: 1.0, motor: constant(60.0, 0.5, 0.5), ignition_delay_s: 0.0 };
    let upper = Stage {
        dry_mass_kg: 1.0,
        motor: constant(25.0, 1.0, 0.1),
        ignition_delay_s: 1.5099188897736897,
    };
    for method in Integrator::ALL {
        let scenario = Scenario {
            stages: vec![booster.clone(), upper.clone()],
            area_m2: 0.001,
            drag: rocket_sim_core::drag::DragModel::Constant { cd: 0.5 },
            integrator: IntegratorSettings { method, dt_s: 0.01, rtol: 1e-9, atol: 1e-9 },
            ..Scenario::default()
        };
        let flight = rocket_sim_core::simulate_scenario(&scenario).expect("it flies");
        let lowest = flight.samples.iter().map(|s| s.altitude_m).fold(f64::INFINITY, f64::min);
        assert!(lowest >= 0.0, "{method:?}: a sample {lowest} m below the pad");
        let landing = event_at(&flight, EventKind::Landing);
        assert!(landing.t_s < 5.0, "{method:?}: landed at {} s, after flying on", landing.t_s);
    }
}
