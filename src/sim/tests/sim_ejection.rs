//! The parachute's opening against apogee, for the scenario's delay and each delay its motor
//! is sold with (issue 25, §1): against the vacuum parabola in closed form, and against the
//! flight with the parachute itself.

mod common;

use common::scenarios::{constant_motor, fly, settings, single, stage};
use rocket_sim_core::ejection::delay_advice;
use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::{
    EventKind, Integrator, MotorSpec, Scenario, Warning, GRAVITY_M_S2, SAFE_DEPLOYMENT_SPEED_M_S,
};

/// An Estes C6 on a 35 g rocket with no drag, its parachute at burnout plus `delay_s`.
fn c6_in_vacuum(delay_s: f64) -> Scenario {
    let motor = MotorSpec::Builtin { name: "C6".to_string() };
    let mut scenario = single(stage(0.035, motor), 0.0, 0.000483, settings(Integrator::Rk4, 0.01));
    scenario.parachute =
        Some(Parachute { cd: 0.75, diameter_m: 0.3, deploy: Deployment::Burnout { delay_s } });
    scenario
}

/// After burnout the vacuum flight is a parabola: RK4 integrates a constant acceleration
/// exactly, the apogee is located on it and speeds are read linearly between samples, which a
/// linear velocity makes exact; so only rounding is left (1e-9 s and m/s).
#[test]
fn in_vacuum_each_delay_opens_where_the_parabola_puts_it() {
    let scenario = c6_in_vacuum(5.0);
    let advice = delay_advice(&scenario).unwrap().expect("a deployment at burnout");
    let ballistic = fly(&Scenario { parachute: None, ..scenario });
    let burnout = ballistic.events.iter().rev().find(|e| e.kind == EventKind::Burnout).unwrap();
    let (t_b, v_b) = (burnout.at.t_s, burnout.at.velocity_m_s);
    let coast_s = v_b / GRAVITY_M_S2;
    let delays: Vec<f64> = advice.offered.iter().map(|o| o.delay_s).collect();
    assert_eq!(delays, [3.0, 5.0, 7.0], "the C6's delays for a parachute (its 0 is a booster's)");
    for opening in advice.offered.iter().chain([&advice.chosen]) {
        let d = opening.delay_s;
        assert!((opening.at_s - (t_b + d)).abs() < 1e-9, "{opening:?}");
        assert!((opening.after_apogee_s - (d - coast_s)).abs() < 1e-9, "{opening:?} {coast_s}");
        let speed = opening.speed_m_s.unwrap();
        assert!((speed - (v_b - GRAVITY_M_S2 * d).abs()).abs() < 1e-9, "{opening:?}");
    }
    assert_eq!(advice.chosen.delay_s, 5.0);
    // About 16 s of coast: every delay opens before apogee, the longest nearest to it.
    assert!(coast_s > 7.0, "{coast_s}");
    assert_eq!(advice.nearest.unwrap().delay_s, 7.0);
}

#[test]
fn the_chosen_delay_opens_where_the_flight_with_its_parachute_does() {
    let scenario: Scenario =
        serde_json::from_str(include_str!("../../../scenarios/estes-c6-parachute.json")).unwrap();
    let advice = delay_advice(&scenario).unwrap().unwrap();
    let flight = fly(&scenario);
    let deployment = flight.event(EventKind::Deployment).unwrap();
    assert!((advice.chosen.at_s - deployment.at.t_s).abs() < 1e-12, "{advice:?}");
    // Read between kept samples (the flight's own is located): within 1 %.
    let speed = advice.chosen.speed_m_s.unwrap();
    let expected = deployment.track.speed_m_s.max(deployment.at.velocity_m_s.abs());
    assert!((speed - expected).abs() <= 0.01 * expected, "{speed} against {expected}");
    let apogee = flight.event(EventKind::Apogee).unwrap().at.t_s;
    if deployment.at.t_s > apogee {
        assert!((advice.chosen.after_apogee_s - (deployment.at.t_s - apogee)).abs() < 1e-9);
    }
    let nearest = advice.nearest.unwrap();
    for opening in &advice.offered {
        assert!(nearest.after_apogee_s.abs() <= opening.after_apogee_s.abs(), "{advice:?}");
    }
}

/// A motor of 10 N for half a second, sold with 2, 4 and 30 s delays.
const SHORT_HOP_ENG: &str = "T10 18 70 2-4-30 0.005 0.015 Test\n0.01 10.0\n0.5 10.0\n0.51 0.0\n";

#[test]
fn a_delay_past_the_landing_opens_nothing_and_is_not_advised() {
    let mut scenario = c6_in_vacuum(2.0);
    let motor = MotorSpec::Eng { file_text: SHORT_HOP_ENG.to_string(), motor: None };
    scenario.stages[0] = stage(0.1, motor);
    let advice = delay_advice(&scenario).unwrap().unwrap();
    let delays: Vec<f64> = advice.offered.iter().map(|o| o.delay_s).collect();
    assert_eq!(delays, [2.0, 4.0, 30.0]);
    let landing_s = fly(&Scenario { parachute: None, ..scenario }).summary.flight_time_s.unwrap();
    assert!(landing_s < 30.0, "{landing_s}");
    assert_eq!(advice.offered[2].speed_m_s, None, "{advice:?}");
    assert!(advice.nearest.unwrap().speed_m_s.is_some());
}

#[test]
fn only_a_deployment_at_burnout_has_delays_and_only_a_listed_motor_offers_them() {
    let mut scenario = c6_in_vacuum(5.0);
    scenario.parachute.as_mut().unwrap().deploy = Deployment::Apogee { delay_s: 1.0 };
    assert_eq!(delay_advice(&scenario).unwrap(), None);
    let mut constant = c6_in_vacuum(2.0);
    constant.stages[0] = stage(0.5, constant_motor(30.0, 0.5, 0.1));
    let advice = delay_advice(&constant).unwrap().unwrap();
    assert!(advice.offered.is_empty() && advice.nearest.is_none(), "{advice:?}");
    assert_eq!(advice.chosen.delay_s, 2.0);
}

#[test]
fn a_parachute_opened_fast_is_warned_of_and_one_opened_near_apogee_is_not() {
    let example: Scenario =
        serde_json::from_str(include_str!("../../../scenarios/estes-c6-parachute.json")).unwrap();
    let with_delay = |delay_s| {
        let mut scenario = example.clone();
        scenario.parachute.as_mut().unwrap().deploy = Deployment::Burnout { delay_s };
        fly(&scenario).summary
    };
    let early = with_delay(3.0);
    let speed_m_s = early.deployment_speed_m_s.unwrap();
    assert!(speed_m_s > SAFE_DEPLOYMENT_SPEED_M_S, "{speed_m_s}");
    assert_eq!(early.warnings, [Warning::FastDeployment { speed_m_s, after_burnout: true }]);
    let sentence = early.warnings[0].to_string();
    assert!(sentence.contains("faster than 20 m/s") && sentence.contains("A delay"), "{sentence}");
    let near_apogee = with_delay(7.0);
    assert!(near_apogee.deployment_speed_m_s.unwrap() < SAFE_DEPLOYMENT_SPEED_M_S);
    assert!(near_apogee.warnings.is_empty(), "{:?}", near_apogee.warnings);
}
