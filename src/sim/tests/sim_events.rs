//! Events against exact or much finer references (`event_*`): liftoff where thrust first
//! exceeds weight, burnout at the end of the curve, staging at burnout plus the delay, apogee
//! and landing on the method's own solution, and each parachute deployment; and the two-stage
//! vacuum apogee against its closed form (`analytic_*`).

mod common;

use common::scenarios::*;
use common::{assert_close, coast_time_s, vacuum_burn_from_rest, Tol};
use rocket_sim_core::motor::builtin_motor;
use rocket_sim_core::recovery::Deployment;
use rocket_sim_core::{EventKind, Integrator, MotorSpec, AIR_DENSITY_KG_M3, GRAVITY_M_S2};

/// The vacuum burn is a quadrature of T/m(t) and the coast a parabola: RK4 (Simpson's rule on
/// the burn, exact on the parabola) at dt = 0.01 s leaves ~1e-12 relative; events end steps.
const RK4_VACUUM: Tol = Tol::Rel(1e-9);

/// Dormand–Prince at rtol = atol = 1e-10 on the same flight: the local error is held to
/// ~1e-10 of the state, accumulated over a few dozen steps.
const DOPRI5_VACUUM: Tol = Tol::Rel(1e-8);

/// Euler at dt = 1e-3 s on the two-stage report-sized vacuum flight (100 s burn, ~300 s
/// coast): first order, ~1.5e-5 relative measured; 1e-4 still rejects a missed staging.
const EULER_TWO_STAGE_DT_1E3: Tol = Tol::Rel(1e-4);

/// The simulator's documented event tolerance is 1e-9 s; the brief asks for ≤ 1e-6 s.
const EVENT_TIME_S: f64 = 1e-6;

/// A scheduled event (burnout, staging, timed deployment) ends a step exactly; only the
/// rounding of a sum of a few times separates it from the exact value.
const SCHEDULED_TIME_S: f64 = 1e-12;

/// A value the core reports against the same value recomputed from its own model: round-off.
const SAME_MODEL: Tol = Tol::Rel(1e-12);

/// A 2 s triangle peaking at 100 N at 1 s; 0.5 kg of propellant in a 1 kg motor.
const RAMP_ENG: &str = "; test motor\nRAMP 29 100 0 0.5 1.0 Test\n1.0 100\n2.0 0\n";

#[test]
fn event_liftoff_mid_step_at_the_analytic_thrust_weight_crossing() {
    // With 1 kg dry: 100 t = g (2 − 0.25 t²) at t ≈ 0.195 s, inside the first step of every dt.
    let points = [(1.0, 100.0), (2.0, 0.0)];
    let expected_s = analytic_liftoff_s(&points, 1.0, 1.0, 0.5);
    let quadratic_s = (-100.0 + (100.0f64.powi(2) + 2.0 * GRAVITY_M_S2 * GRAVITY_M_S2).sqrt())
        / (0.5 * GRAVITY_M_S2);
    assert_close(expected_s, quadratic_s, Tol::Abs(1e-12), "segment solver vs hand quadratic");
    for method in Integrator::ALL {
        for dt_s in [0.5, 0.3, 0.07] {
            let flight =
                fly(&single(stage(1.0, eng_motor(RAMP_ENG)), 0.5, 0.001, settings(method, dt_s)));
            let liftoff = at(&flight, EventKind::Liftoff);
            let what = format!("{method:?} dt {dt_s}: liftoff time");
            assert_close(liftoff.t_s, expected_s, Tol::Abs(EVENT_TIME_S), &what);
            assert_eq!((liftoff.altitude_m, liftoff.velocity_m_s), (0.0, 0.0), "{what}");
            assert_eq!(flight.summary.liftoff_time_s, Some(liftoff.t_s));
        }
    }
}

#[test]
fn event_burnout_at_exactly_the_curve_burn_time() {
    for name in ["C6", "H242T", "M1670-BS"] {
        let motor = builtin_motor(name).unwrap();
        let burn_s = motor.curve.burn_time_s();
        let dry_kg = 2.0 * motor.total_mass_kg;
        for method in Integrator::ALL {
            for dt_s in [0.5, 0.07] {
                let spec = MotorSpec::Builtin { name: name.into() };
                let flight = fly(&single(stage(dry_kg, spec), 0.5, 1e-3, settings(method, dt_s)));
                let burnout = at(&flight, EventKind::Burnout);
                let what = format!("{name} {method:?} dt {dt_s}: burnout");
                assert_close(burnout.t_s, burn_s, Tol::Abs(SCHEDULED_TIME_S), &what);
                let burnout_mass_kg = dry_kg + motor.burnout_mass_kg();
                let after = flight.samples.iter().find(|s| s.t_s >= burn_s && s.thrust_n == 0.0);
                let after_kg = after.map_or(f64::NAN, |s| s.mass_kg);
                assert_close(after_kg, burnout_mass_kg, SAME_MODEL, &format!("{what} mass"));
            }
        }
    }
}

/// Staging of [`two_stage`] at `delay_s`: times of burnouts, separation and ignition, and the
/// mass before and after the spent stage is dropped.
fn assert_staging(method: Integrator, delay_s: f64) {
    let flight = fly(&two_stage(delay_s, 0.2, settings(method, 0.3)));
    let what = format!("{method:?} delay {delay_s}");
    let kinds: Vec<EventKind> = flight.events.iter().map(|e| e.kind).collect();
    use EventKind::{Apogee, Burnout, Ignition, Landing, Liftoff, Separation};
    assert_eq!(kinds, [Liftoff, Burnout, Separation, Ignition, Burnout, Apogee, Landing]);
    let separation = flight.event(Separation).unwrap();
    assert_eq!((separation.stage, flight.event(Ignition).unwrap().stage), (0, 1), "{what}");
    let burnouts = &flight.summary.stage_burnouts;
    assert_close(burnouts[0].t_s, 50.0, Tol::Abs(SCHEDULED_TIME_S), &what);
    let staging_s = 50.0 + delay_s;
    assert_close(separation.at.t_s, staging_s, Tol::Abs(SCHEDULED_TIME_S), &what);
    assert_close(burnouts[1].t_s, staging_s + 50.0, Tol::Abs(SCHEDULED_TIME_S), &what);
    // Before: the spent lower stage (its fuel gone) and the full upper stage.
    assert_close(separation.at.mass_kg, 250.0 + 500.0, SAME_MODEL, &what);
    let mut at_staging = flight.samples.iter().filter(|s| s.t_s == separation.at.t_s);
    let after_kg = at_staging.next_back().map_or(f64::NAN, |s| s.mass_kg);
    assert_close(after_kg, 500.0, SAME_MODEL, &format!("{what}: upper stage only"));
}

#[test]
fn event_staging_at_burnout_plus_delay_and_separation_drops_the_spent_stage() {
    for method in Integrator::ALL {
        assert_staging(method, 1.3);
    }
    for method in [Integrator::Euler, Integrator::Rk4] {
        assert_staging(method, 0.0);
    }
}

#[test]
fn event_staging_with_no_delay_dopri5() {
    assert_staging(Integrator::Dopri5, 0.0);
}

/// Seconds to reach the ground from `h_m` going up at `v_m_s` in vacuum (constant g).
fn ballistic_landing_s(h_m: f64, v_m_s: f64) -> f64 {
    (v_m_s + (v_m_s * v_m_s + 2.0 * GRAVITY_M_S2 * h_m).sqrt()) / GRAVITY_M_S2
}

#[test]
fn event_apogee_and_landing_located_on_the_methods_own_solution_in_vacuum() {
    // In the vacuum coast v is linear in t for every method, so the apogee is t_bo + v_bo/g
    // from the flight's own burnout state. RK4 and Dormand–Prince are exact on the parabola, so
    // the landing is the parabola's root; Euler's last step is a straight line from its start.
    for method in Integrator::ALL {
        for dt_s in [0.3, 0.07] {
            let flight = fly(&vacuum_rocket_scenario(settings(method, dt_s)));
            let what = format!("{method:?} dt {dt_s}");
            let burnout = at(&flight, EventKind::Burnout);
            let apogee_s = burnout.t_s + burnout.velocity_m_s / GRAVITY_M_S2;
            let apogee = at(&flight, EventKind::Apogee);
            assert_close(apogee.t_s, apogee_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: apogee"));
            let landing_s = if method == Integrator::Euler {
                let before = flight.samples[flight.samples.len() - 2];
                before.t_s + before.altitude_m / -before.velocity_m_s
            } else {
                burnout.t_s + ballistic_landing_s(burnout.altitude_m, burnout.velocity_m_s)
            };
            let landing = at(&flight, EventKind::Landing);
            assert_close(
                landing.t_s,
                landing_s,
                Tol::Abs(EVENT_TIME_S),
                &format!("{what}: landing"),
            );
            assert_eq!(landing.altitude_m, 0.0, "{what}: landing altitude");
        }
    }
}

#[test]
fn event_apogee_and_landing_with_drag_match_the_closed_form_from_the_flights_state() {
    // Constant mass after burnout: the apogee is t_bo + (v_t/g) atan(v_bo/v_t) and the landing
    // t_apogee + (v_t/g) arcosh(exp(g H / v_t²)). RK4 at 0.01 s and Dormand–Prince at 1e-10
    // are accurate to ~1e-10 s there; Euler's O(dt) error is not, so it is left out.
    let (mass_kg, k_kg_m) = (1.0, 0.5 * AIR_DENSITY_KG_M3 * 0.5 * 0.01);
    for integrator in [settings(Integrator::Rk4, 0.01), tight_dopri5(0.5)] {
        let flight = fly(&drag_rocket_scenario(integrator));
        let what = format!("{:?}", integrator.method);
        let burnout = at(&flight, EventKind::Burnout);
        let apogee_s = burnout.t_s + coast_time_s(mass_kg, k_kg_m, burnout.velocity_m_s);
        let apogee = at(&flight, EventKind::Apogee);
        assert_close(apogee.t_s, apogee_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: apogee"));
        let fall_s = common::fall_time_s(mass_kg, k_kg_m, apogee.altitude_m);
        let landing = at(&flight, EventKind::Landing);
        assert_close(
            landing.t_s,
            apogee.t_s + fall_s,
            Tol::Abs(EVENT_TIME_S),
            &format!("{what}: landing"),
        );
    }
}

#[test]
fn event_deployment_at_apogee_plus_delay_exactly() {
    for method in Integrator::ALL {
        let scenario = drag_rocket_scenario(settings(method, 0.3));
        let flight = fly(&with_chute(scenario, Deployment::Apogee { delay_s: 1.7 }));
        let apogee_s = at(&flight, EventKind::Apogee).t_s;
        let deployed = at(&flight, EventKind::Deployment);
        let what = format!("{method:?}: deployment");
        assert_close(deployed.t_s, apogee_s + 1.7, Tol::Abs(SCHEDULED_TIME_S), &what);
        let speed = flight.summary.deployment_speed_m_s.unwrap_or(f64::NAN);
        assert_eq!(speed, deployed.velocity_m_s.abs(), "{what}: speed");
    }
}

#[test]
fn event_deployment_at_the_chosen_altitude_on_the_way_down() {
    // Steps of at most 0.1 s: the open canopy (k ≈ 0.13 kg/m on 1 kg) met at ~50 m/s makes
    // explicit Euler unstable above dt ≈ m / (k |v|) ≈ 0.15 s, which the core reports.
    for method in Integrator::ALL {
        for dt_s in [0.1, 0.01] {
            let scenario = drag_rocket_scenario(settings(method, dt_s));
            let flight = fly(&with_chute(scenario, Deployment::Altitude { altitude_m: 150.0 }));
            let deployed = at(&flight, EventKind::Deployment);
            let what = format!("{method:?} dt {dt_s}: deployment altitude");
            // Located to 1e-6 s, during which the rocket moves 1e-6·|v| metres.
            let tol = Tol::Abs(EVENT_TIME_S * deployed.velocity_m_s.abs());
            assert_close(deployed.altitude_m, 150.0, tol, &what);
            assert!(deployed.velocity_m_s < 0.0, "{what}: on the way down");
            assert!(deployed.t_s > at(&flight, EventKind::Apogee).t_s, "{what}: after apogee");
        }
    }
}

#[test]
fn event_deployment_altitude_above_apogee_opens_at_apogee() {
    let scenario = drag_rocket_scenario(settings(Integrator::Rk4, 0.01));
    let flight = fly(&with_chute(scenario, Deployment::Altitude { altitude_m: 10_000.0 }));
    let (apogee, deployed) = (at(&flight, EventKind::Apogee), at(&flight, EventKind::Deployment));
    assert_eq!(apogee.t_s, deployed.t_s);
}

#[test]
fn analytic_two_stage_vacuum_apogee() {
    // Vacuum, no delay: the lower stage burns 1000 → 750 kg in 50 s, drops 250 kg, and the upper
    // burns 500 → 250 kg; each burn is the closed form from the state the previous one left.
    let (v1, h1) = vacuum_burn_from_rest(1000.0, 20e3, 5.0, 50.0);
    let (dv2, dh2) = vacuum_burn_from_rest(500.0, 20e3, 5.0, 50.0);
    let (v2, h2) = (v1 + dv2, h1 + v1 * 50.0 + dh2);
    let apogee_m = h2 + v2 * v2 / (2.0 * GRAVITY_M_S2);
    let apogee_s = 100.0 + v2 / GRAVITY_M_S2;
    for (integrator, tol) in [
        (settings(Integrator::Rk4, 0.1), RK4_VACUUM),
        (settings(Integrator::Euler, 1e-3), EULER_TWO_STAGE_DT_1E3),
        (tight_dopri5(1.0), DOPRI5_VACUUM),
    ] {
        // Dormand–Prince cannot stage with no delay (see event_staging_with_no_delay_dopri5):
        // a delay of 1e-9 s moves the apogee by ~v 1e-9 ≈ 4e-6 m, 1e-10 relative.
        let delay_s = if integrator.method == Integrator::Dopri5 { 1e-9 } else { 0.0 };
        let flight = fly(&two_stage(delay_s, 0.0, integrator));
        let what = format!("{:?}", integrator.method);
        assert_close(flight.summary.apogee_m, apogee_m, tol, &format!("{what}: two-stage apogee"));
        let t_s = at(&flight, EventKind::Apogee).t_s;
        assert_close(t_s, apogee_s + delay_s, tol, &format!("{what}: two-stage apogee time"));
    }
}
