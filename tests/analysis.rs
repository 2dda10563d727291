//! The teaching tools against answers known in advance: a dispersion of a vacuum flight, whose
//! apogee follows from the rocket equation for each drawn thrust, agrees with the mean and
//! spread that the thrust's distribution gives by quadrature, within its own confidence bounds.
#![cfg(not(target_arch = "wasm32"))]

/// The core's closed-form oracles and scenarios, shared with its own tests.
#[path = "../src/sim/tests/common/mod.rs"]
mod common;

use common::vacuum_burn;
use rocket_sim::analysis::dispersion::{fly, Collected, DispersionSpec, Uncertainties};
use rocket_sim::analysis::stats::Stats;
use rocket_sim::sim::{Inputs, Scenario, GRAVITY_M_S2};

/// The vacuum rocket: the report's without drag.
fn vacuum() -> Inputs {
    Inputs { drag_coefficient: 0.0, ..Inputs::default() }
}

/// Apogee of the vacuum rocket with thrust `thrust_n`: the burn's end state, then a coast
/// under constant gravity, h_b + v_b²/(2g).
fn vacuum_apogee_m(thrust_n: f64) -> f64 {
    let inputs = Inputs { thrust_n, ..vacuum() };
    let burn_s = inputs.fuel_mass_kg / inputs.burn_rate_kg_s;
    let (v, h) = vacuum_burn(&inputs, burn_s);
    h + v * v / (2.0 * GRAVITY_M_S2)
}

/// E[f(z)] and the standard deviation of f(z) for z standard normal cut at ±3 (as the
/// dispersion draws it), by Simpson's rule on 3 000 intervals.
fn truncated_normal_moments(f: impl Fn(f64) -> f64) -> (f64, f64) {
    let n = 3000;
    let h = 6.0 / n as f64;
    let density = |z: f64| (-0.5 * z * z).exp();
    let (mut mass, mut first, mut second) = (0.0, 0.0, 0.0);
    for i in 0..=n {
        let z = -3.0 + i as f64 * h;
        let weight = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let (p, y) = (weight * density(z), f(z));
        (mass, first, second) = (mass + p, first + p * y, second + p * y * y);
    }
    let mean = first / mass;
    (mean, (second / mass - mean * mean).sqrt())
}

#[test]
fn a_vacuum_dispersion_agrees_with_the_rocket_equation_within_its_confidence_bounds() {
    let scenario = Scenario::from(&vacuum());
    let only_thrust = Uncertainties {
        thrust_pct: 5.0,
        burn_time_pct: 0.0,
        mass_pct: 0.0,
        cd_pct: 0.0,
        chute_cd_pct: 0.0,
        wind_speed_pct: 0.0,
        wind_direction_deg: 0.0,
        tilt_deg: 0.0,
    };
    let spec = DispersionSpec { uncertainties: only_thrust, flights: 2000, seed: 2026 };
    let mut collected = Collected::default();
    collected.add(&fly(&scenario, &spec, 0..spec.flights));
    assert_eq!((collected.flights(), collected.refused), (2000, 0));
    let stats = Stats::of(&collected.apogees_m).unwrap();
    let thrust_n = vacuum().thrust_n;
    let (mean, std_dev) =
        truncated_normal_moments(|z| vacuum_apogee_m(thrust_n * (1.0 + 0.05 * z)));
    // Four standard errors: a correct dispersion fails this once in about 16 000 seeds; RK4's
    // own error on this flight (1e-9 relative) is far below it.
    let bound = 4.0 * stats.standard_error();
    assert!((stats.mean - mean).abs() < bound, "mean {} against {mean} ± {bound}", stats.mean);
    // A standard deviation's standard error is about σ/√(2n): 1.6 % here; four of them.
    let relative = 4.0 / (2.0 * spec.flights as f64).sqrt();
    assert!(
        (stats.std_dev / std_dev - 1.0).abs() < relative,
        "σ {} against {std_dev}",
        stats.std_dev
    );
    eprintln!(
        "vacuum dispersion: mean {} m (exact {mean}), σ {} m (exact {std_dev})",
        stats.mean, stats.std_dev
    );
    // The same seed gives the same numbers.
    let mut again = Collected::default();
    again.add(&fly(&scenario, &spec, 0..spec.flights));
    assert_eq!(again, collected);
}
