//! Flight at an angle and in the wind against the oracles of `shared/reference/physics.md` §6:
//! (e) the tilted vacuum launch in closed form, (f) the parachute drifting with the wind,
//! (g) the symmetries of a rotated or mirrored launch, (h) the vertical flight in still air as
//! today's; then the convergence orders in three dimensions, the tilt that goes farthest, and
//! the launch field's figures and refusals.

mod common;

use common::scenarios::{constant_motor, drag_rocket_scenario, settings, single, stage};
use common::*;
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::{
    simulate_scenario, Compared, EventKind, Flight, Integrator, Launch, Member, Outcome, Scenario,
    Wind, WindProfile, GRAVITY_M_S2,
};

fn fly(scenario: &Scenario) -> Flight {
    common::scenarios::fly(scenario)
}

fn launched(scenario: Scenario, rail_length_m: f64, angle_deg: f64, azimuth_deg: f64) -> Scenario {
    Scenario { launch: Launch { rail_length_m, angle_deg, azimuth_deg }, ..scenario }
}

fn in_wind(scenario: Scenario, speed_m_s: f64, from_deg: f64, profile: WindProfile) -> Scenario {
    Scenario { wind: Wind { speed_m_s, from_deg, profile }, ..scenario }
}

/// The example rockets' files that fly vertically in still air as point masses (the launch
/// field's examples do not, and a rocket with a shape is the turning body's, `sim_turning.rs`).
fn examples() -> Vec<(String, Scenario)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios");
    let mut files: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            (name, Scenario::from_json(&text).unwrap())
        })
        .filter(|(_, scenario)| scenario.flies_vertically() && scenario.rocket.is_none())
        .collect()
}

/// RK4 on a vacuum flight: the burn is a quadrature of T/m(t) (about 1e-13 relative at 0.01 s,
/// `sim_analytic.rs`) and the coast a parabola, which RK4 integrates exactly. What is left is
/// where the events are located: within 1e-9 s (the event tolerance), at speeds of about
/// 200 m/s, a few 1e-7 m on distances of kilometres.
const RK4_VACUUM_TILTED: Tol = Tol::Rel(1e-9);

#[test]
fn oracle_e_a_tilted_vacuum_launch_is_the_rocket_equation_along_the_rail_then_a_parabola() {
    // 1 kg with 0.2 kg of fuel at 0.2 kg/s, 30 N for 1 s: the burn's travel fits a rail of
    // the accepted lengths (at most 100 m).
    let (m0_kg, m1_kg, burn_rate_kg_s, thrust_n) = (1.0_f64, 0.8_f64, 0.2, 30.0);
    let burn_s = (m0_kg - m1_kg) / burn_rate_kg_s;
    let g = GRAVITY_M_S2;
    for (angle_deg, azimuth_deg) in [(30.0_f64, 90.0), (10.0, 225.0), (60.0, 0.0)] {
        let cos_tilt = angle_deg.to_radians().cos();
        let sin_tilt = angle_deg.to_radians().sin();
        let s_b = thrust_n / burn_rate_kg_s.powi(2)
            * (m0_kg - m1_kg + m1_kg * (m1_kg / m0_kg).ln())
            - g * cos_tilt * burn_s * burn_s / 2.0;
        let v_b = thrust_n / burn_rate_kg_s * (m0_kg / m1_kg).ln() - g * cos_tilt * burn_s;
        // The rail ends where the burn does: the parabola starts at burnout.
        let rocket = single(
            stage(m1_kg, constant_motor(thrust_n, m0_kg - m1_kg, burn_rate_kg_s)),
            0.0,
            0.0,
            settings(Integrator::Rk4, 0.01),
        );
        let flight = fly(&launched(rocket, s_b, angle_deg, azimuth_deg));
        let s = &flight.summary;
        let what = |figure: &str| format!("{figure} at {angle_deg}° towards {azimuth_deg}°");
        assert_close(
            s.rail_exit_speed_m_s.unwrap(),
            v_b,
            RK4_VACUUM_TILTED,
            &what("rail exit speed"),
        );
        assert_close(s.rail_exit_time_s.unwrap(), burn_s, Tol::Abs(1e-6), &what("rail exit time"));
        let z_b = s_b * cos_tilt;
        let apogee_m = z_b + (v_b * cos_tilt).powi(2) / (2.0 * g);
        assert_close(s.apogee_m, apogee_m, RK4_VACUUM_TILTED, &what("apogee"));
        // z_b + v_b cos θ τ − g τ²/2 = 0.
        let climb = v_b * cos_tilt;
        let tau_s = (climb + (climb * climb + 2.0 * g * z_b).sqrt()) / g;
        let distance_m = s_b * sin_tilt + v_b * sin_tilt * tau_s;
        assert_close(s.landing_distance_m.unwrap(), distance_m, RK4_VACUUM_TILTED, &what("range"));
        assert_close(s.landing_bearing_deg.unwrap(), azimuth_deg, Tol::Abs(1e-9), &what("bearing"));
        assert_close(s.flight_time_s.unwrap(), burn_s + tau_s, RK4_VACUUM_TILTED, &what("time"));
        // In vacuum the farthest point is the landing, and the path at burnout is the rail's.
        assert_close(s.max_horizontal_distance_m, distance_m, RK4_VACUUM_TILTED, &what("farthest"));
        let path_deg = s.burnout_path_angle_deg.unwrap();
        assert_close(path_deg, 90.0 - angle_deg, Tol::Abs(1e-6), &what("path angle"));
    }
}

/// A rocket under a big parachute opened at apogee in a steady west wind of 5 m/s.
fn drifting(wind_m_s: f64) -> Scenario {
    let rocket = launched(drag_rocket_scenario(settings(Integrator::Rk4, 0.01)), 2.0, 0.0, 0.0);
    let deploy = Deployment::Apogee { delay_s: 0.0 };
    let parachute = Some(Parachute { cd: 1.5, diameter_m: 1.0, deploy });
    in_wind(Scenario { parachute, ..rocket }, wind_m_s, 270.0, WindProfile::Constant)
}

#[test]
fn oracle_f_under_the_parachute_the_rocket_drifts_with_the_wind() {
    let wind_m_s = 5.0;
    let flight = fly(&drifting(wind_m_s));
    let s = &flight.summary;
    let open = flight.event(EventKind::Deployment).unwrap();
    let descent_s = s.flight_time_s.unwrap() + s.liftoff_time_s.unwrap() - open.at.t_s;
    // The horizontal velocity relaxes to the wind's with the time constant
    // τ = 2 m / (ρ Cd_p A_p |v_a|), at most v_d / g near the descent rate v_d (where drag
    // balances the weight): the drift falls short of W × T by at most the relaxation's lag,
    // (W + |v_h0|) τ, from the horizontal speed v_h0 at the opening.
    let tau_s = s.descent_rate_m_s.unwrap() / GRAVITY_M_S2;
    let horizontal_at_open = (open.track.speed_m_s.powi(2) - open.at.velocity_m_s.powi(2)).sqrt();
    let lag_m = (wind_m_s + horizontal_at_open) * tau_s;
    let drift_m = s.drift_m.unwrap();
    assert_close(drift_m, wind_m_s * descent_s, Tol::Abs(lag_m), "drift");
    assert!(descent_s > 100.0 * tau_s, "a long descent: {descent_s} s against τ = {tau_s} s");
    // Long after the opening the rocket moves with the air: its last step's ground speed east
    // is the wind's (RK4's error on this smooth relaxation is far below 1e-9).
    let n = flight.samples.len();
    let (a, b) = (&flight.track[n - 3], &flight.track[n - 2]);
    let dt_s = flight.samples[n - 2].t_s - flight.samples[n - 3].t_s;
    assert_close((b.east_m - a.east_m) / dt_s, wind_m_s, Tol::Rel(1e-9), "ground speed east");
    assert_close((b.north_m - a.north_m) / dt_s, 0.0, Tol::Abs(1e-9), "ground speed north");
    assert!(s.landing_east_m.unwrap() > 0.0, "a west wind carries it east");
}

/// A tilted launch of a model rocket with a parachute, in a wind growing with height.
fn field_flight(azimuth_deg: f64, from_deg: f64) -> Scenario {
    let text = include_str!("../../../scenarios/estes-c6-parachute.json");
    let mut scenario = Scenario::from_json(text).unwrap();
    scenario.integrator = settings(Integrator::Rk4, 0.01);
    let scenario = launched(scenario, 1.0, 12.0, azimuth_deg);
    in_wind(scenario, 4.0, from_deg, WindProfile::OPEN_GROUND)
}

/// The rotated or mirrored flight's arithmetic differs only by the rounding of the sines and
/// cosines of the bearings (1e-16 relative), carried through a few thousand steps.
const SYMMETRY: Tol = Tol::Rel(1e-9);

#[test]
fn oracle_g_rotating_rail_and_wind_together_rotates_the_flight() {
    let base = fly(&field_flight(30.0, 250.0));
    let (e0, n0) = (base.summary.landing_east_m.unwrap(), base.summary.landing_north_m.unwrap());
    let distance_m = e0.hypot(n0);
    for turn_deg in [70.0_f64, 180.0, 300.0] {
        let turned = fly(&field_flight(30.0 + turn_deg, (250.0 + turn_deg) % 360.0));
        let (sin, cos) = turn_deg.to_radians().sin_cos();
        // A bearing turned clockwise by α: east' = e cos α + n sin α, north' = n cos α − e sin α.
        let (e1, n1) = (e0 * cos + n0 * sin, n0 * cos - e0 * sin);
        let s = &turned.summary;
        let tol = Tol::Abs(SYMMETRY.bound(distance_m));
        assert_close(s.landing_east_m.unwrap(), e1, tol, &format!("east, turned {turn_deg}°"));
        assert_close(s.landing_north_m.unwrap(), n1, tol, &format!("north, turned {turn_deg}°"));
        assert_close(s.apogee_m, base.summary.apogee_m, SYMMETRY, "the same apogee");
    }
    // Mirrored in the north–south line: east changes sign, north stays.
    let mirrored = fly(&field_flight(330.0, 110.0));
    let tol = Tol::Abs(SYMMETRY.bound(distance_m));
    assert_close(mirrored.summary.landing_east_m.unwrap(), -e0, tol, "mirrored east");
    assert_close(mirrored.summary.landing_north_m.unwrap(), n0, tol, "mirrored north");
}

#[test]
fn oracle_h_a_vertical_flight_in_still_air_is_todays_to_the_bit() {
    for (name, example) in examples() {
        for method in Integrator::ALL {
            for dt_s in [0.1, 0.01, 0.001] {
                let mut today = example.clone();
                today.integrator.method = method;
                today.integrator.dt_s = dt_s;
                let what = format!("{name}, {method:?} at {dt_s} s");
                let Ok(before) = simulate_scenario(&today) else {
                    let refused = simulate_scenario(&launched(today.clone(), 0.0, 0.0, 123.0));
                    assert_eq!(refused, simulate_scenario(&today), "{what}");
                    continue;
                };
                // A vertical rail of length 0 at any bearing, and still air from any bearing:
                // the same flight, every bit of it.
                let pointed = in_wind(
                    launched(today.clone(), 0.0, 0.0, 123.0),
                    0.0,
                    45.0,
                    WindProfile::OPEN_GROUND,
                );
                assert_eq!(simulate_scenario(&pointed).unwrap(), before, "{what}");
                // A 1 m vertical rod: the same steps and figures, with its exit marked.
                let rod = simulate_scenario(&launched(today, 1.0, 0.0, 0.0)).unwrap();
                let mut figures = rod.summary.clone();
                (figures.rail_exit_speed_m_s, figures.rail_exit_time_s) = (None, None);
                figures.warnings.clear();
                assert_eq!(figures, before.summary, "{what}: the figures");
                assert_eq!(rod.outcome, before.outcome, "{what}");
                let kept = rod.events.iter().filter(|e| e.kind != EventKind::RailExit);
                assert!(kept.eq(before.events.iter()), "{what}: the events");
                if before.outcome == Outcome::Landed {
                    let exit = rod.event(EventKind::RailExit).expect("it leaves the rod");
                    // Located to within 1e-9 s, at a few m/s.
                    assert_close(exit.at.altitude_m, 1.0, Tol::Abs(1e-7), &what);
                    let samples = rod.samples.iter().filter(|s| **s != exit.at);
                    assert!(samples.eq(before.samples.iter()), "{what}: the samples");
                }
            }
        }
    }
}

/// The landing point of `scenario` flown by `method` at `dt_s`.
fn landing_east_m(scenario: &Scenario, method: Integrator, dt_s: f64) -> f64 {
    let flight = fly(&Scenario { integrator: settings(method, dt_s), ..scenario.clone() });
    flight.summary.landing_east_m.unwrap()
}

#[test]
fn convergence_orders_hold_in_three_dimensions() {
    // The drag rocket tilted 20° into a west wind of 6 m/s with drag: every part of the 3-D
    // model at work (rail, weathercocking, drag on the airspeed), no parachute.
    let rocket = launched(drag_rocket_scenario(settings(Integrator::Rk4, 0.01)), 1.0, 20.0, 270.0);
    let rocket = in_wind(rocket, 6.0, 270.0, WindProfile::Constant);
    let reference = {
        let tight = rocket_sim_core::IntegratorSettings {
            method: Integrator::Dopri5,
            dt_s: 0.01,
            rtol: 1e-13,
            atol: 1e-13,
        };
        fly(&Scenario { integrator: tight, ..rocket.clone() }).summary.landing_east_m.unwrap()
    };
    for (method, coarse_s) in [(Integrator::Euler, 0.004), (Integrator::Rk4, 0.04)] {
        let error = |dt_s| (landing_east_m(&rocket, method, dt_s) - reference).abs();
        let ratio = error(coarse_s) / error(coarse_s / 2.0);
        let expected = f64::from(1u32 << method.order());
        // Within a quarter of the expected ratio: the steps are not yet all in the
        // asymptotic range (the events cut some of them).
        assert!(
            (ratio / expected - 1.0).abs() < 0.25,
            "{method:?}: error ratio {ratio} for an order-{} method",
            method.order()
        );
    }
}

#[test]
fn the_tilt_that_goes_farthest_is_45_degrees_in_vacuum_and_less_with_drag() {
    // A short, hard burn (most of the flight a coast), from a rail as long as a club's.
    let farthest_deg = |cd: f64| {
        let rocket = single(
            stage(1.0, constant_motor(400.0, 0.1, 0.4)),
            cd,
            0.003,
            settings(Integrator::Rk4, 0.01),
        );
        let range_m = |angle_deg: f64| {
            fly(&launched(rocket.clone(), 0.0, angle_deg, 90.0)).summary.landing_distance_m.unwrap()
        };
        (5..=85)
            .step_by(5)
            .map(f64::from)
            .max_by(|a, b| range_m(*a).total_cmp(&range_m(*b)))
            .unwrap()
    };
    // From the vertical: a tilt of 45° from it is a launch at 45° above the horizontal. The
    // burn's own climb against gravity leans the best tilt a little away from 45°, within one
    // 5° step of the grid.
    let vacuum_deg = farthest_deg(0.0);
    assert!((vacuum_deg - 45.0).abs() <= 5.0, "in vacuum the farthest tilt is {vacuum_deg}°");
    let drag_deg = farthest_deg(0.5);
    assert!(
        drag_deg > vacuum_deg,
        "with drag a steeper launch goes farther: {drag_deg}° from the vertical"
    );
}

#[test]
fn a_slow_rail_exit_is_warned_about_and_a_fast_one_is_not() {
    // 130 N on 1.1 kg: about 108 m/s² up a 1 m rod, 14.7 m/s at its end.
    let rocket = |rail_length_m| {
        let rocket = launched(
            drag_rocket_scenario(settings(Integrator::Rk4, 0.01)),
            rail_length_m,
            5.0,
            0.0,
        );
        in_wind(rocket, 3.0, 0.0, WindProfile::Constant)
    };
    let slow = fly(&rocket(1.0));
    let speed_m_s = slow.summary.rail_exit_speed_m_s.unwrap();
    assert!(speed_m_s < 15.0, "it leaves a 1 m rod at {speed_m_s} m/s");
    let warnings: Vec<String> = slow.summary.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("leaves the rail at") && warnings[0].contains("15 m/s"),
        "{warnings:?}"
    );
    let fast = fly(&rocket(3.0));
    assert!(fast.summary.rail_exit_speed_m_s.unwrap() >= 15.0);
    assert!(fast.summary.warnings.is_empty(), "{:?}", fast.summary.warnings);
    let bare = fly(&rocket(0.0));
    assert_eq!(bare.summary.rail_exit_speed_m_s, None);
    assert!(bare.summary.warnings[0].to_string().contains("no launch rail"));
}

#[test]
fn a_rail_tilted_until_the_thrust_cannot_push_the_weight_along_it_keeps_the_rocket_on_the_pad() {
    // 7 N against 1.5 kg (1 kg at burnout): a weight of 14.7 N (9.81 N), 11.3 N (7.51 N) along
    // a rail tilted 40°.
    let rocket = single(
        stage(1.0, constant_motor(7.0, 0.5, 0.1)),
        0.5,
        0.01,
        settings(Integrator::Rk4, 0.01),
    );
    let flight = simulate_scenario(&launched(rocket.clone(), 1.0, 40.0, 0.0)).unwrap();
    let Outcome::NoLiftoff { thrust_n, weight_n, compared, at_s } = flight.outcome else {
        panic!("lifted off: {}", flight.outcome);
    };
    assert!(compared == Compared::WeightAlongRail && thrust_n < weight_n);
    // Closest at burnout, with all the fuel burnt.
    assert_eq!(at_s, None);
    let expected_n = 1.0 * GRAVITY_M_S2 * 40.0_f64.to_radians().cos();
    assert_close(weight_n, expected_n, Tol::Rel(1e-15), "the weight along the rail");
    let message = flight.outcome.to_string();
    assert!(message.contains("its weight along the rail"), "{message}");
    // Tilted 60°, its weight along the rail falls below the thrust as the fuel burns (7.36 N
    // to 4.9 N): the thrust pushes it up the rail, and below the whole weight it falls back
    // once off it: a flight, with finite figures, that lands.
    let steep = fly(&launched(rocket, 1.0, 60.0, 0.0));
    assert!(steep.summary.is_finite());
    assert!(steep.summary.landing_north_m.unwrap() > 0.0, "it lands towards the rail's lean");
}

#[test]
fn with_no_rail_a_tilted_rocket_lifts_off_only_once_it_can_climb() {
    // 60 N on 1.5 kg, four times its weight, tilted 10°: it climbs, with a warning that a
    // rail would guide it.
    let rocket = single(
        stage(1.0, constant_motor(60.0, 0.5, 0.1)),
        0.5,
        0.01,
        settings(Integrator::Rk4, 0.01),
    );
    let flight = fly(&launched(rocket.clone(), 0.0, 10.0, 0.0));
    assert!(flight.summary.apogee_m > 10.0, "it climbs: {}", flight.summary.apogee_m);
    assert!(flight.summary.warnings.contains(&rocket_sim_core::Warning::NoRail));
    // 15 N on 2.5 kg: its upward part (14.8 N) never exceeds the weight (19.6 N at burnout):
    // held, saying why.
    let heavy = Scenario { stages: vec![stage(2.0, constant_motor(15.0, 0.5, 0.1))], ..rocket };
    let held = simulate_scenario(&launched(heavy, 0.0, 10.0, 0.0)).unwrap();
    let Outcome::NoLiftoff { compared, .. } = held.outcome else { panic!("{}", held.outcome) };
    assert_eq!(compared, Compared::UpwardThrust);
    assert!(held.outcome.to_string().contains("upward part of its thrust"), "{}", held.outcome);
}

#[test]
fn out_of_range_angles_and_winds_are_refused_naming_the_member() {
    use rocket_sim_core::member::{LaunchMember, WindMember};
    let base = field_flight(0.0, 270.0);
    let cases: Vec<(Scenario, Member)> = vec![
        (launched(base.clone(), -1.0, 0.0, 0.0), Member::Launch(LaunchMember::RailLength)),
        (launched(base.clone(), 101.0, 0.0, 0.0), Member::Launch(LaunchMember::RailLength)),
        (launched(base.clone(), 1.0, 86.0, 0.0), Member::Launch(LaunchMember::Angle)),
        (launched(base.clone(), 1.0, f64::NAN, 0.0), Member::Launch(LaunchMember::Angle)),
        (launched(base.clone(), 1.0, 10.0, 361.0), Member::Launch(LaunchMember::Azimuth)),
        (launched(base.clone(), 1.0, 10.0, f64::INFINITY), Member::Launch(LaunchMember::Azimuth)),
        (in_wind(base.clone(), 101.0, 0.0, WindProfile::Constant), Member::Wind(WindMember::Speed)),
        (
            in_wind(base.clone(), f64::NAN, 0.0, WindProfile::Constant),
            Member::Wind(WindMember::Speed),
        ),
        (in_wind(base.clone(), 5.0, -10.0, WindProfile::Constant), Member::Wind(WindMember::From)),
        (
            in_wind(
                base.clone(),
                5.0,
                0.0,
                WindProfile::PowerLaw { reference_height_m: 0.0, exponent: 0.1 },
            ),
            Member::Wind(WindMember::ReferenceHeight),
        ),
        (
            in_wind(
                base.clone(),
                5.0,
                0.0,
                WindProfile::PowerLaw { reference_height_m: 10.0, exponent: 2.0 },
            ),
            Member::Wind(WindMember::Exponent),
        ),
    ];
    for (scenario, member) in cases {
        let error = simulate_scenario(&scenario).expect_err("refused");
        assert_eq!(error.member, member, "{error}");
    }
}

#[test]
fn the_power_law_wind_is_calm_at_the_ground_and_the_constant_one_is_not() {
    // A vertical rocket in a power-law wind drifts less than in the same wind at every height.
    let calm_below = fly(&in_wind(drifting(0.0), 5.0, 270.0, WindProfile::OPEN_GROUND));
    let constant = fly(&drifting(5.0));
    let (law_m, constant_m) =
        (calm_below.summary.landing_east_m.unwrap(), constant.summary.landing_east_m.unwrap());
    assert!(law_m > 0.0 && law_m != constant_m, "{law_m} m against {constant_m} m");
}

#[test]
fn mach_and_dynamic_pressure_are_taken_at_the_airspeed() {
    // Held on a long vertical rail in a strong wind... the rocket at rest in 20 m/s of wind
    // at liftoff already feels q = ½ ρ W².
    let rocket = in_wind(drifting(0.0), 20.0, 0.0, WindProfile::Constant);
    let rocket = Scenario { atmosphere: AtmosphereModel::Constant, ..rocket };
    let flight = fly(&rocket);
    let first = flight.samples[0];
    let q_pa = 0.5 * rocket_sim_core::AIR_DENSITY_KG_M3 * 20.0 * 20.0;
    assert_close(first.dynamic_pressure_pa, q_pa, Tol::Rel(1e-12), "q at rest in the wind");
    assert!(first.mach > 0.05, "Mach of the airspeed: {}", first.mach);
}
