//! Observed order of accuracy: halving dt must divide the global error by 2^order
//! (physics.md §2: ~2× for Euler, ~16× for RK4 once events are located exactly).
//!
//! The observed order between two runs is log₂(e(dt) / e(dt/2)). Every step size below divides
//! the burn time, so each run ends a step exactly at burnout and the error constant is the same
//! across the halvings. The step sizes were chosen (by printing the errors while writing the
//! test) so that the finest error stays several orders above round-off and above the error of
//! the reference.

mod common;

use common::*;
use rocket_sim_core::{simulate, EventKind, Inputs, Integrator, GRAVITY_M_S2};

/// Accepted observed order: the method's order ± 10 % (Euler 0.9–1.1, RK4 3.6–4.4). Measured:
/// Euler 0.98–1.02, RK4 3.99–4.08 on every quantity below.
const ORDER_BAND: f64 = 0.1;

/// The finest error compared must exceed the reference's own error by this factor: an error ε
/// in the reference shifts an observed order by at most ~ε/(e ln 2), here 0.015.
const REFERENCE_MARGIN: f64 = 100.0;

/// The quantities whose convergence is measured.
#[derive(Clone, Copy, Debug)]
struct Figures {
    apogee_m: f64,
    burnout_velocity_m_s: f64,
    landing_time_s: f64,
}

/// A named figure of a flight.
type Pick = (&'static str, fn(&Figures) -> f64);

fn figures(inputs: &Inputs) -> Figures {
    let flight = simulate(inputs).expect("valid inputs");
    Figures {
        apogee_m: event_at(&flight, EventKind::Apogee).altitude_m,
        burnout_velocity_m_s: event_at(&flight, EventKind::Burnout).velocity_m_s,
        landing_time_s: event_at(&flight, EventKind::Landing).t_s,
    }
}

/// `coarsest_dt_s`, then `halvings` successive halvings.
fn step_sizes(coarsest_dt_s: f64, halvings: i32) -> Vec<f64> {
    (0..=halvings).map(|n| coarsest_dt_s / 2f64.powi(n)).collect()
}

/// Asserts the observed order of `integrator` on each figure against `reference`, and that the
/// finest error is at least [`REFERENCE_MARGIN`] times `reference_error`.
fn assert_order(
    base: &Inputs,
    integrator: Integrator,
    dts_s: &[f64],
    reference: Figures,
    reference_error: Figures,
    picks: &[Pick],
) {
    let expected = f64::from(integrator.order());
    let runs: Vec<Figures> =
        dts_s.iter().map(|&dt_s| figures(&Inputs { dt_s, integrator, ..*base })).collect();
    for (name, pick) in picks {
        let errors: Vec<f64> =
            runs.iter().map(|run| (pick(run) - pick(&reference)).abs()).collect();
        let finest = errors[errors.len() - 1];
        let floor = REFERENCE_MARGIN * pick(&reference_error).abs();
        assert!(
            finest > floor,
            "{integrator:?} {name}: finest error {finest:e} too close to the reference's {floor:e}"
        );
        for (pair, dts) in errors.windows(2).zip(dts_s.windows(2)) {
            let order = (pair[0] / pair[1]).log2();
            assert!(
                (order - expected).abs() <= ORDER_BAND * expected,
                "{integrator:?} {name}: observed order {order:.3} from dt {} → {} (errors {:e} → \
                 {:e}), expected {expected} ± {:.0} %",
                dts[0],
                dts[1],
                pair[0],
                pair[1],
                ORDER_BAND * 100.0
            );
        }
    }
}

/// The closed form of the vacuum flight (physics.md §2), with no error of its own worth the name.
fn vacuum_exact() -> (Figures, Figures) {
    let inputs = small_vacuum_rocket(0.1, Integrator::Rk4);
    let (v_bo, h_bo) = vacuum_burn(&inputs, 5.0);
    let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
    let apogee_s = 5.0 + v_bo / GRAVITY_M_S2;
    let landing_time_s = apogee_s + (2.0 * apogee_m / GRAVITY_M_S2).sqrt();
    let exact = Figures { apogee_m, burnout_velocity_m_s: v_bo, landing_time_s };
    // Round-off of the formulas: a few hundred ulps at most.
    let ulps = Figures {
        apogee_m: 1e-13 * apogee_m,
        burnout_velocity_m_s: 1e-13 * v_bo,
        landing_time_s: 1e-13 * landing_time_s,
    };
    (exact, ulps)
}

/// The drag case: the report's example. No closed form: the reference is RK4 at dt = 1/64 s,
/// whose error is estimated by comparing with dt = 1/128 s (measured: 5e-10 m on the apogee,
/// against 5e-7 m for the finest run compared).
fn drag_reference() -> (Figures, Figures) {
    let fine = figures(&Inputs { dt_s: 1.0 / 64.0, ..Inputs::default() });
    let finer = figures(&Inputs { dt_s: 1.0 / 128.0, ..Inputs::default() });
    let error = Figures {
        apogee_m: fine.apogee_m - finer.apogee_m,
        burnout_velocity_m_s: fine.burnout_velocity_m_s - finer.burnout_velocity_m_s,
        landing_time_s: fine.landing_time_s - finer.landing_time_s,
    };
    (fine, error)
}

const APOGEE: Pick = ("apogee", |f| f.apogee_m);
const BURNOUT_VELOCITY: Pick = ("v_bo", |f| f.burnout_velocity_m_s);
const LANDING_TIME: Pick = ("landing time", |f| f.landing_time_s);

#[test]
fn convergence_rk4_vacuum_is_fourth_order() {
    // dt 0.5 → 0.0625 s: apogee errors 6.5e-4 → 1.6e-7 m (round-off ~1e-11 m). Not the landing
    // time: at dt = 0.0625 s its error (2.4e-9 s) is within a few event tolerances (1e-9 s), so
    // the event location rather than the integrator can set the ratio.
    let (exact, ulps) = vacuum_exact();
    let dts = step_sizes(0.5, 3);
    let picks = [APOGEE, BURNOUT_VELOCITY];
    assert_order(
        &small_vacuum_rocket(0.1, Integrator::Rk4),
        Integrator::Rk4,
        &dts,
        exact,
        ulps,
        &picks,
    );
}

#[test]
fn convergence_euler_vacuum_is_first_order() {
    // dt 0.125 → 0.015625 s: apogee errors 34 → 4.2 m. The landing time is also first order
    // (Euler's h += v dt is not exact on the parabola).
    let (exact, ulps) = vacuum_exact();
    let dts = step_sizes(0.125, 3);
    let picks = [APOGEE, BURNOUT_VELOCITY, LANDING_TIME];
    assert_order(
        &small_vacuum_rocket(0.1, Integrator::Rk4),
        Integrator::Euler,
        &dts,
        exact,
        ulps,
        &picks,
    );
}

#[test]
fn convergence_rk4_with_drag_is_fourth_order() {
    // The report's example, dt 1 → 0.125 s: apogee errors 2.5e-3 → 5.5e-7 m, v_bo 1.8e-6 →
    // 4.2e-10 m/s. The landing time is left out as in the vacuum case (1.9e-9 s at 0.125 s).
    let (reference, reference_error) = drag_reference();
    let dts = step_sizes(1.0, 3);
    let picks = [APOGEE, BURNOUT_VELOCITY];
    let base = Inputs::default();
    assert_order(&base, Integrator::Rk4, &dts, reference, reference_error, &picks);
}

#[test]
fn convergence_euler_with_drag_is_first_order() {
    // The report's example, dt 0.5 → 0.0625 s: apogee errors 63 → 7.8 m, landing time 0.47 →
    // 0.058 s (the landing event converges with the integrator: it is located, not sampled).
    let (reference, reference_error) = drag_reference();
    let dts = step_sizes(0.5, 3);
    let picks = [APOGEE, BURNOUT_VELOCITY, LANDING_TIME];
    let base = Inputs::default();
    assert_order(&base, Integrator::Euler, &dts, reference, reference_error, &picks);
}
