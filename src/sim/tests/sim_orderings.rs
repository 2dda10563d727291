//! Which of two flights goes higher or lands softer (`ordering_*`): less drag, a parachute,
//! inverse-square gravity, the standard atmosphere, two stages against one.

mod common;

use common::scenarios::*;
use common::{assert_close, Tol};
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::gravity::GravityModel;
use rocket_sim_core::recovery::Deployment;
use rocket_sim_core::{Integrator, Scenario, AIR_DENSITY_KG_M3, GRAVITY_M_S2};

/// A value the core reports against the same value recomputed from its own model: round-off.
const SAME_MODEL: Tol = Tol::Rel(1e-12);

fn apogee_m(scenario: &Scenario) -> f64 {
    fly(scenario).summary.apogee_m
}

#[test]
fn ordering_less_drag_goes_higher() {
    let apogees: Vec<f64> = [0.8, 0.4, 0.2, 0.1, 0.0]
        .into_iter()
        .map(|cd| apogee_m(&Scenario { drag: DragModel::Constant { cd }, ..Scenario::default() }))
        .collect();
    let message = format!("apogees for Cd 0.8, 0.4, 0.2, 0.1, 0 must rise: {apogees:?} m");
    assert!(apogees.windows(2).all(|w| w[0] < w[1]), "{message}");
}

#[test]
fn ordering_a_parachute_lands_slower_at_about_its_descent_rate() {
    // Deployed at apogee ~290 m up, the canopy's time constant v_t/g ≈ 0.9 s is far shorter
    // than the ~30 s descent, so the landing speed is the steady rate √(2 m g / (ρ ΣCdA)).
    const STEADY_DESCENT: Tol = Tol::Rel(0.02);
    let free = fly(&drag_rocket_scenario(settings(Integrator::Rk4, 0.01)));
    let scenario = drag_rocket_scenario(settings(Integrator::Rk4, 0.01));
    let chuted = fly(&with_chute(scenario, Deployment::Apogee { delay_s: 0.0 }));
    let free_m_s = free.summary.impact_speed_m_s.unwrap();
    let chuted_m_s = chuted.summary.impact_speed_m_s.unwrap();
    let drag_area_m2 = 0.5 * 0.01 + 0.75 * std::f64::consts::PI * 0.3 * 0.3;
    let rate_m_s = (2.0 * 1.0 * GRAVITY_M_S2 / (AIR_DENSITY_KG_M3 * drag_area_m2)).sqrt();
    assert!(
        chuted_m_s < 0.5 * free_m_s,
        "impact {chuted_m_s:.4} m/s under the canopy must be under half of {free_m_s:.4} m/s free"
    );
    let summary_rate_m_s = chuted.summary.descent_rate_m_s.unwrap_or(f64::NAN);
    assert_close(summary_rate_m_s, rate_m_s, SAME_MODEL, "summary descent rate");
    assert_close(chuted_m_s, rate_m_s, STEADY_DESCENT, "landing speed vs descent rate");
    assert_eq!(free.summary.descent_rate_m_s, None);
}

#[test]
fn ordering_inverse_square_gravity_goes_higher_than_constant() {
    for cd in [0.0, 0.2] {
        let base = Scenario { drag: DragModel::Constant { cd }, ..Scenario::default() };
        let constant = apogee_m(&base);
        let inverse = apogee_m(&Scenario { gravity: GravityModel::InverseSquare, ..base });
        assert!(
            inverse > constant,
            "Cd {cd}: apogee {inverse:.3} m with inverse-square gravity, not above {constant:.3} m"
        );
    }
}

#[test]
fn ordering_us1976_goes_higher_than_constant_density() {
    let constant = apogee_m(&Scenario::default());
    let us1976 = apogee_m(&Scenario { atmosphere: AtmosphereModel::Us1976, ..Scenario::default() });
    assert!(
        us1976 > 2.0 * constant,
        "apogee {us1976:.3} m in US 1976 air, not twice {constant:.3} m in constant air"
    );
}

#[test]
fn ordering_two_stages_differ_from_one_with_the_same_propellant() {
    // Same 1000 kg, 500 kg of propellant, 20 kN at 5 kg/s: dropping 250 kg of spent structure
    // halfway makes the upper stage's burn more effective (Tsiolkovsky), so it goes higher.
    let integrator = settings(Integrator::Rk4, 0.1);
    for cd in [0.0, 0.2] {
        let one = single(stage(500.0, constant_motor(20e3, 500.0, 5.0)), cd, 0.5, integrator);
        let (one_m, two_m) = (apogee_m(&one), apogee_m(&two_stage(0.0, cd, integrator)));
        assert!(
            two_m > one_m,
            "Cd {cd}: apogee {two_m:.3} m on two stages, not above {one_m:.3} m on one"
        );
    }
}
