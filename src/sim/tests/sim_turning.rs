//! The rocket that turns (`shared/reference/physics.md` §7): against RocketPy's 6-DOF flights of
//! the reference rocket, in its limits (a rocket that turns at once flies §6's flight; a
//! stable rocket in still air has no angle of attack; an unstable one tumbles and still lands),
//! and in the convergence orders of its methods.

mod common;

use common::scenarios::reference_rocket;
use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::{
    simulate_scenario, EventKind, Flight, Integrator, Launch, Outcome, Problem, Scenario, Warning,
};

fn fly(scenario: &Scenario) -> Flight {
    common::scenarios::fly(scenario)
}

/// How far `value` is from `reference`, relative.
fn off(value: f64, reference: f64) -> f64 {
    (value / reference - 1.0).abs()
}

/// RocketPy 1.13.0's 6-DOF flights of the same rocket (tests/reference/rocketpy_reference.py,
/// LSODA at rtol 1e-6; its results.json): apogee, its time, the largest angle of attack (at
/// the rail's end) and the rail exit speed, in still air and in 10 and 5 m/s from the west.
/// RocketPy's drag acts along the axis and its gravity is 9.806 65 m/s² against our 9.81: the
/// tolerances below are the agreement measured, with a margin, not what either model promises.
#[test]
fn the_reference_rocket_flies_as_rocketpys_6dof_does() {
    let still = fly(&reference_rocket(0.0)).summary;
    assert!(off(still.apogee_m, 2852.82) < 1e-3, "{}", still.apogee_m);
    assert!(off(still.apogee_time_s.unwrap(), 23.684) < 1e-3);
    assert!(off(still.rail_exit_speed_m_s.unwrap(), 13.385) < 1e-3);
    for (wind_m_s, apogee_m, angle_deg, landing_east_m) in
        [(10.0, 2623.05, 36.766, -2031.76), (5.0, 2794.71, 20.484, -1077.46)]
    {
        let s = fly(&reference_rocket(wind_m_s)).summary;
        assert!(off(s.apogee_m, apogee_m) < 0.03, "{wind_m_s} m/s: apogee {}", s.apogee_m);
        let angle = s.max_angle_of_attack_deg.unwrap();
        assert!((angle - angle_deg).abs() < 0.05, "{wind_m_s} m/s: angle {angle}");
        // Upwind, as RocketPy's, within a fifth of its distance (RocketPy's axial drag turns
        // the rocket a little harder into the wind).
        let east_m = s.landing_east_m.unwrap();
        assert!(off(east_m, landing_east_m) < 0.2, "{wind_m_s} m/s: lands {east_m} m east");
    }
}

/// The instant-turning model of §6 flies the same rocket into the wind far harder: it lands
/// more than twice as far upwind and well below the 6-DOF apogee (the motivation).
#[test]
fn turning_at_its_own_rate_climbs_higher_and_drifts_less_than_turning_at_once() {
    let shaped = fly(&reference_rocket(10.0)).summary;
    let at_once = fly(&Scenario { rocket: None, ..reference_rocket(10.0) }).summary;
    assert!(
        at_once.apogee_m < 0.7 * shaped.apogee_m,
        "{} vs {}",
        at_once.apogee_m,
        shaped.apogee_m
    );
    let (far_m, near_m) = (at_once.landing_distance_m.unwrap(), shaped.landing_distance_m.unwrap());
    assert!(far_m > 2.0 * near_m, "{far_m} vs {near_m}");
    assert_eq!(at_once.max_angle_of_attack_deg, None);
}

/// Off a tilted rail in still air the rocket leaves along its velocity, and gravity turns its
/// path slowly: a rocket that turns at once (its inertia a hundredth of the reference's, so its
/// swing is ten times faster) flies §6's flight. What remains is the lag of a damped turn,
/// α ≈ (rate of the path's turn) × l/v with l the fins' lever, a fraction of a degree: measured
/// 0.15 % in apogee and 1.4 % in its distance; the tolerances are twice that.
#[test]
fn a_rocket_that_turns_at_once_flies_the_point_mass_flight() {
    let tilted = |mut s: Scenario| {
        s.wind.speed_m_s = 0.0;
        s.launch = Launch { rail_length_m: 3.0, angle_deg: 10.0, azimuth_deg: 90.0 };
        s
    };
    let mut quick = tilted(reference_rocket(0.0));
    let shape = quick.rocket.as_mut().unwrap();
    shape.inertia_kg_m2 = shape.inertia_kg_m2.map(|i| i / 100.0);
    shape.inertia_burnout_kg_m2 = shape.inertia_burnout_kg_m2.map(|i| i / 100.0);
    let shaped = fly(&quick).summary;
    let point = fly(&Scenario { rocket: None, ..tilted(reference_rocket(0.0)) }).summary;
    assert!(
        off(shaped.apogee_m, point.apogee_m) < 0.003,
        "{} vs {}",
        shaped.apogee_m,
        point.apogee_m
    );
    let distance = |s: &rocket_sim_core::Summary| s.apogee_distance_m.unwrap();
    assert!(off(distance(&shaped), distance(&point)) < 0.03);
    assert!(shaped.max_angle_of_attack_deg.unwrap() < 1.0);
}

/// In still air off a vertical rail nothing turns a stable rocket: no angle of attack on the
/// way up, no distance from the pad, and the vertical model's flight to the last digits the
/// two ways of writing the same arithmetic share. Without a parachute it falls back tail first
/// (nothing tips it over, as in RocketPy): 180° on the way down, which the summary's largest
/// angle, taken on the way up, leaves out.
#[test]
fn a_stable_rocket_in_still_air_flies_straight_up_without_an_angle_of_attack() {
    let ballistic = fly(&reference_rocket(0.0));
    let climbing =
        ballistic.samples.iter().zip(&ballistic.track).filter(|(s, _)| s.velocity_m_s > 0.0);
    assert!(climbing.clone().count() > 100);
    assert!(climbing.clone().all(|(_, t)| t.angle_of_attack_deg == 0.0));
    assert_eq!(ballistic.summary.max_angle_of_attack_deg, Some(0.0));
    assert_eq!(ballistic.track.last().unwrap().angle_of_attack_deg, 180.0);
    let mut scenario = reference_rocket(0.0);
    let deploy = Deployment::Apogee { delay_s: 0.0 };
    scenario.parachute = Some(Parachute { cd: 0.8, diameter_m: 2.0, deploy });
    let flight = fly(&scenario);
    assert!(flight.track.iter().all(|t| t.angle_of_attack_deg == 0.0));
    assert!(flight.track.iter().all(|t| t.east_m == 0.0 && t.north_m == 0.0));
    assert_eq!(flight.summary.max_angle_of_attack_deg, Some(0.0));
    let vertical = fly(&Scenario { rocket: None, ..scenario.clone() }).summary;
    assert!(off(flight.summary.apogee_m, vertical.apogee_m) < 1e-9);
    assert!(off(flight.summary.flight_time_s.unwrap(), vertical.flight_time_s.unwrap()) < 1e-9);
}

/// Fins far too small and the balance point behind the centre of pressure: the rocket is
/// unstable, says so, turns past 90° (it tumbles, then flies tail first) in a light wind, and
/// still comes down with every figure finite.
#[test]
fn an_unstable_rocket_tumbles_and_still_lands() {
    let mut scenario = reference_rocket(3.0);
    let shape = scenario.rocket.as_mut().unwrap();
    shape.fins.span_m = 0.02;
    shape.cg_m = 2.0;
    shape.cg_burnout_m = 2.0;
    let flight = fly(&scenario);
    let summary = &flight.summary;
    assert!(summary.max_angle_of_attack_deg.unwrap() > 90.0, "{summary:?}");
    assert!(matches!(summary.warnings[0], Warning::Unstable { margin_cal } if margin_cal < 0.0));
    assert!(summary.is_finite() && flight.event(EventKind::Landing).is_some());
    assert_eq!(flight.outcome, Outcome::Landed);
}

/// A margin under one caliber is marginal, and the warning says so.
#[test]
fn a_marginal_rocket_is_warned_about() {
    let mut scenario = reference_rocket(0.0);
    let shape = scenario.rocket.as_mut().unwrap();
    (shape.cg_m, shape.cg_burnout_m) = (1.95, 1.9);
    let summary = fly(&scenario).summary;
    assert!(matches!(summary.warnings[0], Warning::Marginal { margin_cal } if margin_cal < 1.0));
}

/// The fixed-step methods keep their orders with the turning body: where it lands in a 5 m/s
/// wind (the figure the turning sets most) against Dormand–Prince at a tight tolerance, at
/// three steps halving. RK4's error falls 16 times (measured 18.1, 16.2, 15.8 from 0.04 s),
/// Euler's 2 times (1.98, 2.00, 2.00 from 0.004 s) per halving.
#[test]
fn the_turning_flight_converges_at_each_methods_order() {
    let reference = |method: Integrator, dt_s: f64| {
        let mut scenario = reference_rocket(5.0);
        scenario.integrator.method = method;
        scenario.integrator.dt_s = dt_s;
        (scenario.integrator.rtol, scenario.integrator.atol) = (1e-12, 1e-12);
        fly(&scenario).summary.landing_east_m.unwrap()
    };
    let exact_m = reference(Integrator::Dopri5, 0.05);
    for (method, steps, band) in [
        (Integrator::Rk4, [0.04, 0.02, 0.01], 14.0..19.0),
        (Integrator::Euler, [0.002, 0.001, 0.0005], 1.9..2.1),
    ] {
        let errors = steps.map(|dt_s| (reference(method, dt_s) - exact_m).abs());
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!(band.contains(&ratio), "{method:?}: errors {errors:?}, ratio {ratio}");
        }
    }
}

/// A step too long for the rocket's swing is refused with the swing's period and a step that
/// flies, and that step flies.
#[test]
fn a_step_longer_than_the_swing_allows_is_refused_with_one_that_flies() {
    let mut scenario = reference_rocket(5.0);
    scenario.integrator.method = Integrator::Rk4;
    scenario.integrator.dt_s = 0.2;
    let error = simulate_scenario(&scenario).unwrap_err();
    let Problem::SwingsTooFast { largest_step_s, period_s, .. } = error.problem else {
        panic!("{error}");
    };
    assert!(period_s > 0.1 && period_s < 2.0, "{error}");
    assert!(error.to_string().contains("swings into the wind and back"), "{error}");
    scenario.integrator.dt_s = largest_step_s;
    fly(&scenario);
}
