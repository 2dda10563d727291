//! Thrust-curve motors against integrals computed here (`motor_*`): the built-ins' total
//! impulse, the burnout velocity in vacuum as the integral of thrust over mass, and a late start
//! that a big step must not step over.

mod common;

use common::scenarios::*;
use common::{assert_close, Tol};
use rocket_sim_core::motor::{builtin_motor, builtin_motors};
use rocket_sim_core::{EventKind, Integrator, MotorSpec, GRAVITY_M_S2};

/// The simulator's documented event tolerance is 1e-9 s; the brief asks for ≤ 1e-6 s.
const EVENT_TIME_S: f64 = 1e-6;

/// A scheduled event (burnout, staging, timed deployment) ends a step exactly; only the
/// rounding of a sum of a few times separates it from the exact value.
const SCHEDULED_TIME_S: f64 = 1e-12;

/// A value the core reports against the same value recomputed from its own model: round-off.
const SAME_MODEL: Tol = Tol::Rel(1e-12);

#[test]
fn motor_builtin_total_impulse_equals_the_trapezoid_of_its_curve() {
    assert_eq!(builtin_motors().len(), 5);
    for motor in builtin_motors() {
        let points = motor.curve.points();
        assert_eq!(points[0], (0.0, 0.0), "{}: the curve starts at (0, 0)", motor.name);
        let expected_n_s = trapezoid_n_s(points);
        let what = format!("{}: total impulse", motor.name);
        assert_close(motor.curve.total_impulse_n_s(), expected_n_s, SAME_MODEL, &what);
        let last = points[points.len() - 1];
        assert_eq!(motor.curve.burn_time_s(), last.0, "{}: burn time = last time", motor.name);
    }
    // physics.md §4: the Estes C6 delivers about 8.8 N·s in 1.86 s.
    let c6 = builtin_motor("C6").unwrap();
    assert_close(c6.curve.total_impulse_n_s(), 8.8, Tol::Abs(0.05), "C6 vs physics.md");
}

/// Composite Simpson's rule with `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n).map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum();
    h / 3.0 * (f(a) + inner + f(b))
}

#[test]
fn motor_burnout_velocity_in_vacuum_is_the_integral_of_thrust_over_mass() {
    // Momentum through the core: with no drag, v_bo = ∫ (T(t)/m(t) − g) dt from liftoff to
    // burnout, m(t) = dry + the motor's mass (propellant burnt in proportion to impulse).
    // Simpson on each segment of the curve (where T/m is smooth) with 2000 intervals: its
    // error is ~1e-13 of the integral. RK4 at 1 ms ends steps on the knots: ~1e-12.
    const MOMENTUM: Tol = Tol::Rel(1e-8);
    for (name, dry_kg) in [("C6", 0.05), ("H242T", 1.2), ("M1670-BS", 20.0)] {
        let motor = builtin_motor(name).unwrap();
        let spec = MotorSpec::Builtin { name: name.into() };
        let flight = fly(&single(stage(dry_kg, spec), 0.0, 0.0, settings(Integrator::Rk4, 1e-3)));
        let liftoff_s = at(&flight, EventKind::Liftoff).t_s;
        let points = motor.curve.points();
        let expected_s =
            analytic_liftoff_s(&points[1..], dry_kg, motor.total_mass_kg, motor.propellant_mass_kg);
        assert_close(liftoff_s, expected_s, Tol::Abs(EVENT_TIME_S), &format!("{name}: liftoff"));
        let accel =
            |t: f64| motor.curve.thrust_at_n(t) / (dry_kg + motor.mass_kg(t)) - GRAVITY_M_S2;
        let mut v_m_s = 0.0;
        for w in points.windows(2) {
            let (a, b) = (w[0].0.max(liftoff_s), w[1].0);
            if b > a {
                v_m_s += simpson(accel, a, b, 2000);
            }
        }
        let burnout = at(&flight, EventKind::Burnout);
        assert_close(burnout.velocity_m_s, v_m_s, MOMENTUM, &format!("{name}: v_bo"));
    }
}

/// A late, stepped-over-prone curve: nothing until 0.3 s, a 0.1 s ramp to 50 N, 50 N to 1 s,
/// down to 0 at 1.2 s. 0.1 kg of propellant in a 0.2 kg motor.
const LATE_ENG: &str = "LATE 29 100 0 0.1 0.2 Test\r\n0.3 0\r\n0.4 50\r\n1.0 50\r\n1.2 0\r\n";

#[test]
fn motor_late_start_is_not_stepped_over_by_a_big_step() {
    // With dt = 0.5 s a step from 0 to 0.5 s would see the thrust only at its ends: steps end
    // at every knot instead, so liftoff is at the analytic crossing, burnout at the curve's
    // last time, and the apogee close to a 1 ms step. RK4 and Dormand–Prince at 0.5 s are
    // within APOGEE_DT_05 of RK4 at 1 ms (measured 1.1e-5 and 6e-12 for LATE, 1.3e-7 and
    // 7e-12 for the M1670; a skipped start would cost far more). Euler's first-order error at
    // 0.5 s over a ~10 s coast is 8–12 %, so Euler is checked for its events only.
    const APOGEE_DT_05: Tol = Tol::Rel(1e-3);
    let m1670 = builtin_motor("Cesaroni_M1670").unwrap();
    let late_points = [(0.3, 0.0), (0.4, 50.0), (1.0, 50.0), (1.2, 0.0)];
    let cases = [
        ("LATE", eng_motor(LATE_ENG), 0.5, late_points.to_vec(), 0.2, 0.1),
        (
            "M1670",
            MotorSpec::Builtin { name: "Cesaroni_M1670".into() },
            20.0,
            m1670.curve.points()[1..].to_vec(),
            m1670.total_mass_kg,
            m1670.propellant_mass_kg,
        ),
    ];
    for (name, spec, dry_kg, points, loaded_kg, propellant_kg) in cases {
        let liftoff_s = analytic_liftoff_s(&points, dry_kg, loaded_kg, propellant_kg);
        let burn_s = points[points.len() - 1].0;
        let scenario = |integrator| single(stage(dry_kg, spec.clone()), 0.5, 1e-3, integrator);
        let reference = fly(&scenario(settings(Integrator::Rk4, 1e-3)));
        for method in Integrator::ALL {
            let flight = fly(&scenario(settings(method, 0.5)));
            let what = format!("{name} {method:?} dt 0.5");
            let liftoff = at(&flight, EventKind::Liftoff).t_s;
            assert_close(liftoff, liftoff_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: liftoff"));
            let burnout = at(&flight, EventKind::Burnout).t_s;
            assert_close(burnout, burn_s, Tol::Abs(SCHEDULED_TIME_S), &format!("{what}: burnout"));
            let (apogee_m, reference_m) = (flight.summary.apogee_m, reference.summary.apogee_m);
            let what = format!("{what}: apogee");
            if method == Integrator::Euler {
                eprintln!("{what}: {apogee_m:.3} vs {reference_m:.3} m (not checked)");
            } else {
                assert_close(apogee_m, reference_m, APOGEE_DT_05, &what);
            }
        }
    }
}
