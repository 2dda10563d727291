//! Adaptive Dormand–Prince at tight tolerances against RK4 at a small step (`adaptive_*`), on
//! the report's example, the built-in thrust-curve rockets and the standard atmosphere with
//! inverse-square gravity.

mod common;

use common::scenarios::*;
use common::{assert_close, Tol};
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::gravity::GravityModel;
use rocket_sim_core::{Integrator, IntegratorSettings, MotorSpec, Scenario};

/// The brief's agreement between adaptive Dormand–Prince and RK4 at dt = 0.001 s.
const ADAPTIVE_VS_RK4: Tol = Tol::Rel(1e-6);

/// Dormand–Prince at rtol = atol = 1e-10, sampled every `dt_s`.
fn assert_adaptive_agrees_with_rk4(name: &str, scenario: impl Fn(IntegratorSettings) -> Scenario) {
    let adaptive = fly(&scenario(tight_dopri5(0.1)));
    let fixed = fly(&scenario(settings(Integrator::Rk4, 0.001)));
    let (a, f) = (&adaptive.summary, &fixed.summary);
    assert_close(a.apogee_m, f.apogee_m, ADAPTIVE_VS_RK4, &format!("{name}: apogee"));
    let impact = |s: &rocket_sim_core::Summary| s.impact_speed_m_s.unwrap_or(f64::NAN);
    assert_close(impact(a), impact(f), ADAPTIVE_VS_RK4, &format!("{name}: impact speed"));
    let apogee_s = |s: &rocket_sim_core::Summary| s.apogee_time_s.unwrap_or(f64::NAN);
    assert_close(apogee_s(a), apogee_s(f), ADAPTIVE_VS_RK4, &format!("{name}: apogee time"));
}

#[test]
fn adaptive_dopri5_agrees_with_fine_rk4_on_the_report_example() {
    assert_adaptive_agrees_with_rk4("report", report);
}

#[test]
fn adaptive_dopri5_agrees_with_fine_rk4_on_thrust_curve_rockets() {
    for (name, dry_mass_kg, area_m2) in [("H242T", 1.5, 0.0013), ("C6", 0.05, 3.3e-4)] {
        let motor = MotorSpec::Builtin { name: name.into() };
        assert_adaptive_agrees_with_rk4(name, |integrator| {
            single(stage(dry_mass_kg, motor.clone()), 0.5, area_m2, integrator)
        });
    }
}

#[test]
fn adaptive_dopri5_agrees_with_fine_rk4_in_us1976_with_inverse_square_gravity() {
    assert_adaptive_agrees_with_rk4("report, US1976, inverse-square", |integrator| Scenario {
        atmosphere: AtmosphereModel::Us1976,
        gravity: GravityModel::InverseSquare,
        drag: DragModel::transonic_example(),
        ..report(integrator)
    });
}
