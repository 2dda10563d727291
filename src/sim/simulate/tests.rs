//! The quiet loop against stepping one by one: the same flights, bit for bit.

use super::watch::{lands_where_it_is, may_happen, Watch, Watched};
use super::{fly, Stepping};
use crate::drag::DragModel;
use crate::dynamics::{Model, Phase};
use crate::recovery::Deployment;
use crate::state::State;
use crate::vehicle::Vehicle;
use crate::{Integrator, Outcome, Scenario};

/// An example file's scenario without its shape, if it has one: the quiet runs are the
/// vertical model's, a point mass.
fn example(text: &str) -> Scenario {
    let scenario = Scenario::from_json(text).expect("example scenario parses");
    Scenario { rocket: None, ..scenario }
}

/// Flights that pass every kind of event and phase: the report's example with each fixed
/// method and step (held on the pad first, and not lifting off at all), and the example
/// files (thrust curves with knots, a parachute, two stages, a Cd–Mach table, the standard
/// atmosphere).
fn scenarios() -> Vec<Scenario> {
    let mut all = Vec::new();
    for method in [Integrator::Rk4, Integrator::Euler] {
        for dt_s in [0.5, 0.1, 0.01, 0.001] {
            let mut report = Scenario::default();
            (report.integrator.method, report.integrator.dt_s) = (method, dt_s);
            all.push(report);
        }
    }
    let mut held = Scenario::default();
    held.stages[0].dry_mass_kg = 1600.0;
    all.push(held.clone());
    held.drag = DragModel::Constant { cd: 0.0 };
    held.stages[0].dry_mass_kg = 3000.0;
    all.push(held);
    // The parachute opening at an altitude on the way down: its own set of watched events.
    for dt_s in [0.05, 0.001] {
        let mut by_altitude = example(include_str!("../../../scenarios/estes-c6-parachute.json"));
        if let Some(chute) = by_altitude.parachute.as_mut() {
            chute.deploy = Deployment::Altitude { altitude_m: 150.0 };
        }
        (by_altitude.integrator.method, by_altitude.integrator.dt_s) = (Integrator::Rk4, dt_s);
        all.push(by_altitude);
    }
    // A falling upper stage lit just above the ground, turning up inside a step: without and
    // with a parachute to open on the way down.
    for (dt_s, chute) in [(0.01, false), (0.001, false), (0.01, true)] {
        for method in [Integrator::Rk4, Integrator::Euler] {
            all.push(relit_near_the_ground(method, dt_s, chute));
        }
    }
    for text in [
        include_str!("../../../scenarios/estes-c6-parachute.json"),
        include_str!("../../../scenarios/two-stage.json"),
        include_str!("../../../scenarios/transonic-h242.json"),
        include_str!("../../../scenarios/report-example.json"),
    ] {
        for dt_s in [0.05, 0.001] {
            let mut scenario = example(text);
            (scenario.integrator.method, scenario.integrator.dt_s) = (Integrator::Rk4, dt_s);
            all.push(scenario);
        }
    }
    all
}

/// The booster of a two-stage rocket falls back, and its upper stage is lit 1.5 s after its
/// burnout, a hair above the ground: it turns up inside a step.
fn relit_near_the_ground(method: Integrator, dt_s: f64, chute: bool) -> Scenario {
    let constant = |thrust_n, fuel_mass_kg, burn_rate_kg_s| crate::MotorSpec::Constant {
        thrust_n,
        fuel_mass_kg,
        burn_rate_kg_s,
    };
    let booster =
        crate::Stage { dry_mass_kg: 1.0, motor: constant(60.0, 0.5, 0.5), ignition_delay_s: 0.0 };
    let upper = crate::Stage {
        dry_mass_kg: 1.0,
        motor: constant(25.0, 1.0, 0.1),
        ignition_delay_s: 1.5099188897736897,
    };
    let parachute = chute.then_some(crate::recovery::Parachute {
        cd: 0.75,
        diameter_m: 0.3,
        deploy: Deployment::Altitude { altitude_m: 1.0 },
    });
    let mut scenario = Scenario {
        stages: vec![booster, upper],
        area_m2: 0.001,
        drag: DragModel::Constant { cd: 0.5 },
        parachute,
        ..Scenario::default()
    };
    (scenario.integrator.method, scenario.integrator.dt_s) = (method, dt_s);
    scenario
}

#[test]
fn quiet_runs_give_the_same_flight_as_one_step_at_a_time() {
    let (mut held_then_flew, mut stayed, mut opened_at_altitude) = (false, false, false);
    for (i, scenario) in scenarios().iter().enumerate() {
        for keep in [None, Some(500)] {
            let quiet = fly(scenario, keep, Stepping::QuietRuns);
            let reference = fly(scenario, keep, Stepping::OneByOne);
            assert_eq!(quiet, reference, "scenario {i}, keeping {keep:?}");
            let flight = quiet.expect("every scenario here flies or stays");
            held_then_flew |= flight.summary.liftoff_time_s.is_some_and(|t_s| t_s > 1.0);
            opened_at_altitude |=
                matches!(scenario.parachute.map(|c| c.deploy), Some(Deployment::Altitude { .. }))
                    && flight.summary.deployment_speed_m_s.is_some();
            stayed |= matches!(flight.outcome, Outcome::NoLiftoff { .. });
        }
    }
    assert!(held_then_flew && stayed, "the set must include both pad phases");
    assert!(opened_at_altitude, "the set must include a parachute opened at an altitude");
}

#[test]
fn quiet_runs_stop_at_the_step_budget_as_one_step_at_a_time() {
    let mut scenario = Scenario::default();
    scenario.integrator.dt_s = 1e-4;
    let quiet = fly(&scenario, Some(100), Stepping::QuietRuns);
    assert!(quiet.is_err(), "{quiet:?}");
    assert_eq!(quiet, fly(&scenario, Some(100), Stepping::OneByOne));
}

#[test]
fn a_step_from_at_or_just_below_the_pad_and_going_down_lands_where_it_is() {
    for start_m in [0.0, -0.0, -4.9e-24, -1e-300] {
        assert!(lands_where_it_is(Watched::Landing, start_m, -1e-3), "from {start_m} m");
        assert!(!lands_where_it_is(Watched::Landing, start_m, 1e-3), "rising from {start_m} m");
    }
    assert!(!lands_where_it_is(Watched::Landing, 1.0, -1.0), "a crossing, located as such");
    assert!(!lands_where_it_is(Watched::Apogee, 0.0, -1.0));
}

#[test]
fn each_watch_crossed_answers_as_its_events_functions_do() {
    let scenario = Scenario::default();
    let vehicle = Vehicle::resolve(&scenario).expect("the example resolves");
    let model = Model::new(vehicle, &scenario);
    let airborne = Phase { held: false, ..model.on_the_pad() };
    // Each side of zero and of the parachute's altitude (100 m), by a little and by one ulp,
    // and, as a step's start, the non-finite values a thrown step may reach.
    let (below_m, above_m) =
        (f64::from_bits(100f64.to_bits() - 1), f64::from_bits(100f64.to_bits() + 1));
    let values = [
        f64::NEG_INFINITY,
        -1.0,
        -1e-300,
        -0.0,
        0.0,
        1e-300,
        1.0,
        99.999,
        below_m,
        100.0,
        above_m,
        100.001,
        5e3,
        f64::INFINITY,
        f64::NAN,
    ];
    // Every (altitude, velocity) state, as a step's start and as its end.
    let states: Vec<State> = values
        .iter()
        .flat_map(|&h| values.map(move |v| State { altitude_m: h, velocity_m_s: v }))
        .collect();
    // On the pad the liftoff's function is the weight excess, which changes sign in time:
    // the report's rocket made heavy enough to be held until 30 s into its burn.
    let mut heavy = scenario.clone();
    heavy.stages[0].dry_mass_kg = 1600.0;
    let vehicle = Vehicle::resolve(&heavy).expect("the heavy rocket resolves");
    let held_model = Model::new(vehicle, &heavy);
    let held = held_model.on_the_pad();
    let watches = [
        (Watch::Airborne, &model, airborne, vec![0.0]),
        (Watch::ToDeploy { altitude_m: 100.0 }, &model, airborne, vec![0.0]),
        (Watch::OnThePad, &held_model, held, vec![0.0, 10.0, 20.0, 30.0, 40.0, 60.0, 99.9]),
    ];
    let (mut crossings, mut tested) = (0, 0);
    for (watch, model, phase, times_s) in watches {
        // A step's end that is not finite ends the quiet loop whatever the answer.
        let ends = states.iter().filter(|y| y.altitude_m.is_finite() && y.velocity_m_s.is_finite());
        for (y0, y1) in states.iter().flat_map(|y0| ends.clone().map(move |y1| (y0, y1))) {
            for pair in times_s.windows(2).chain([[0.0, 0.1].as_slice()]) {
                let (t0_s, t1_s) = (pair[0], pair[1]);
                let crossed = watch.crossed(model, &phase, (t0_s, y0), (t1_s, y1));
                let by_functions = watch.events().iter().any(|&kind| {
                    let g_start = watch.function(kind, model, &phase, t0_s, y0);
                    let g_end = watch.function(kind, model, &phase, t1_s, y1);
                    may_happen(kind, (g_start, g_end), y0, y1)
                });
                assert_eq!(crossed, by_functions, "{watch:?} {t0_s}..{t1_s} s: {y0:?} → {y1:?}");
                crossings += usize::from(crossed);
                tested += 1;
            }
        }
    }
    assert!(crossings > 0 && crossings < tested, "both answers occur");
}

/// The largest relative difference between two summaries' figures (of every figure both have).
fn largest_relative_difference(a: &crate::Summary, b: &crate::Summary) -> f64 {
    let figures = |s: &crate::Summary| {
        let mut all = vec![
            s.apogee_m,
            s.max_speed_m_s,
            s.max_acceleration_m_s2,
            s.max_deceleration_m_s2,
            s.max_mach,
            s.max_dynamic_pressure_pa,
        ];
        all.extend([s.apogee_time_s, s.flight_time_s, s.impact_speed_m_s].into_iter().flatten());
        all.extend([s.deployment_speed_m_s, s.descent_rate_m_s].into_iter().flatten());
        all.extend(s.stage_burnouts.iter().flat_map(|b| [b.t_s, b.altitude_m, b.velocity_m_s]));
        all
    };
    let (fa, fb) = (figures(a), figures(b));
    assert_eq!(fa.len(), fb.len(), "the same figures");
    fa.iter()
        .zip(&fb)
        .map(|(x, y)| (x - y).abs() / x.abs().max(y.abs()).max(1e-300))
        .fold(0.0, f64::max)
}

/// The flight in three dimensions, vertical in still air, is the vertical flight: the same
/// equations in another order of operations (the thrust and drag per kilogram as vectors),
/// so the same figures to the rounding carried through the flight.
#[test]
fn the_flight_in_three_dimensions_reduces_to_the_vertical_one() {
    use super::fly_as;
    use crate::spatial::Spatial;
    let mut largest = [0.0_f64; 3];
    for text in [
        include_str!("../../../scenarios/estes-c6-parachute.json"),
        include_str!("../../../scenarios/two-stage.json"),
        include_str!("../../../scenarios/transonic-h242.json"),
        include_str!("../../../scenarios/report-example.json"),
        include_str!("../../../scenarios/sounding-m1670.json"),
    ] {
        for method in Integrator::ALL {
            for dt_s in [0.1, 0.01] {
                let mut scenario = example(text);
                (scenario.integrator.method, scenario.integrator.dt_s) = (method, dt_s);
                let model = || Model::new(Vehicle::resolve(&scenario).unwrap(), &scenario);
                let fly = |spatial: bool| {
                    if spatial {
                        fly_as::<Spatial>(model(), &scenario, None, Stepping::QuietRuns)
                    } else {
                        fly_as::<State>(model(), &scenario, None, Stepping::QuietRuns)
                    }
                };
                let (vertical, spatial) = (fly(false), fly(true));
                let what = format!("{}, {method:?} at {dt_s} s", scenario.name);
                let (Ok(vertical), Ok(spatial)) = (vertical, spatial) else { continue };
                assert_eq!(vertical.events.len(), spatial.events.len(), "{what}");
                assert!(spatial.track.iter().all(|t| t.east_m == 0.0 && t.north_m == 0.0));
                let difference = largest_relative_difference(&vertical.summary, &spatial.summary);
                let index = method as usize;
                largest[index] = largest[index].max(difference);
                // Fixed steps: the rounding of each step's arithmetic (a few ulps), carried
                // through up to tens of thousands of steps and the located maxima's searches
                // (measured: at most 7.5e-12). Dormand–Prince: its step sizes, chosen from
                // error estimates whose last bits differ, are not the same, so two flights
                // agree only to their global errors, which exceed the per-step tolerance
                // (1e-9) by what accumulates over the steps (measured: at most 2.4e-8, the
                // sounding rocket's thousands of steps through a Cd–Mach table).
                let tolerance =
                    if method.is_adaptive() { 100.0 * scenario.integrator.rtol } else { 1e-10 };
                assert!(difference < tolerance, "{what}: {difference:e}");
            }
        }
    }
    eprintln!("largest relative differences (Euler, RK4, Dormand–Prince): {largest:?}");
}
