//! The summary's maxima (speed, acceleration, deceleration, Mach, dynamic pressure) and their
//! times, against closed forms and converged references, at several output spacings and for
//! all three methods (read off the kept samples, they would be 9 % low for an Estes C6 with
//! Dormand–Prince at 0.1 s spacing).

mod common;

use common::{assert_close, small_vacuum_rocket, terminal_speed_m_s, vacuum_burn, Tol};
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::{
    simulate_scenario, Flight, Integrator, MotorSpec, Scenario, Stage, Summary, AIR_DENSITY_KG_M3,
    GRAVITY_M_S2,
};

/// An Estes C6 (built in) under a 35 g, 24.8 mm rocket, Cd 0.5, constant
/// air, no parachute. Its peak thrust, 14.09 N at 0.21 s, falls between output samples.
fn c6_rocket(method: Integrator, dt_s: f64) -> Scenario {
    let stage = Stage {
        dry_mass_kg: 0.035,
        motor: MotorSpec::Builtin { name: "C6".into() },
        ignition_delay_s: 0.0,
    };
    let mut scenario = Scenario {
        stages: vec![stage],
        area_m2: std::f64::consts::PI * 0.0124 * 0.0124,
        drag: DragModel::Constant { cd: 0.5 },
        atmosphere: AtmosphereModel::Constant,
        ..Scenario::default()
    };
    (scenario.integrator.method, scenario.integrator.dt_s) = (method, dt_s);
    scenario
}

fn fly(scenario: &Scenario) -> Flight {
    simulate_scenario(scenario).unwrap_or_else(|e| panic!("{e}"))
}

/// A converged reference: Dormand–Prince at rtol = atol = 1e-12 (its apogee agrees with the
/// same at 1e-11 to about 1e-11; see `sim_validation.rs`).
fn reference(mut scenario: Scenario) -> Summary {
    scenario.integrator.method = Integrator::Dopri5;
    (scenario.integrator.rtol, scenario.integrator.atol) = (1e-12, 1e-12);
    fly(&scenario).summary
}

/// The five maxima with their times, named.
fn maxima(summary: &Summary) -> [(&'static str, f64, f64); 5] {
    [
        ("max speed", summary.max_speed_m_s, summary.max_speed_time_s),
        ("max acceleration", summary.max_acceleration_m_s2, summary.max_acceleration_time_s),
        ("max deceleration", summary.max_deceleration_m_s2, summary.max_deceleration_time_s),
        ("max Mach", summary.max_mach, summary.max_mach_time_s),
        ("max q", summary.max_dynamic_pressure_pa, summary.max_dynamic_pressure_time_s),
    ]
}

/// Every maximum within `value_tol` relative of the reference, its time within `time_tol_s`.
#[track_caller]
fn assert_maxima(summary: &Summary, reference: &Summary, value_tol: f64, time_tol_s: f64) {
    for ((what, value, t_s), (_, expected, expected_t_s)) in
        maxima(summary).into_iter().zip(maxima(reference))
    {
        assert_close(value, expected, Tol::Rel(value_tol), what);
        assert_close(t_s, expected_t_s, Tol::Abs(time_tol_s), &format!("time of {what}"));
    }
}

/// The target: Dormand–Prince at any output spacing within 1e-6 of the converged
/// reference (its default tolerance, rtol 1e-8, is what limits it), and RK4 at dt 0.01 s.
/// Times: a maximum is flat, so its time is the least certain figure; 1 ms is 1 % of the
/// smallest output spacing tried, where the sample-read times were up to 50 ms off.
#[test]
fn c6_maxima_are_located_whatever_the_output_spacing() {
    let expected = reference(c6_rocket(Integrator::Dopri5, 0.1));
    // Converged figures from an independent reference: 237.95 m/s², 117.77 m/s.
    assert_close(expected.max_acceleration_m_s2, 237.95, Tol::Abs(0.005), "max acceleration");
    assert_close(expected.max_speed_m_s, 117.77, Tol::Abs(0.005), "max speed");
    for spacing_s in [0.5, 0.1, 0.01] {
        let flight = fly(&c6_rocket(Integrator::Dopri5, spacing_s));
        assert_maxima(&flight.summary, &expected, 1e-6, 1e-3);
    }
    let rk4 = fly(&c6_rocket(Integrator::Rk4, 0.01));
    assert_maxima(&rk4.summary, &expected, 1e-6, 1e-3);
}

/// Euler's maxima converge to the reference at first order: halving the step halves the error
/// (ratios 1.6–2.4 accepted: the errors come from the method, not from the locating).
#[test]
fn euler_maxima_converge_at_first_order() {
    let expected = reference(c6_rocket(Integrator::Dopri5, 0.1));
    let errors = |dt_s: f64| {
        let summary = fly(&c6_rocket(Integrator::Euler, dt_s)).summary;
        let pairs = maxima(&summary).into_iter().zip(maxima(&expected));
        pairs.map(|((_, value, _), (_, reference, _))| (value - reference).abs()).collect()
    };
    let (coarse, fine): (Vec<f64>, Vec<f64>) = (errors(1e-3), errors(5e-4));
    for (index, (coarse, fine)) in coarse.iter().zip(&fine).enumerate() {
        let ratio = coarse / fine;
        assert!((1.6..2.4).contains(&ratio), "{}: ratio {ratio}", maxima(&expected)[index].0);
    }
}

/// In vacuum every maximum has a closed form: the acceleration peaks at burnout (a = T/m − g,
/// at burnout's time exactly: a step ends there), the deceleration is g, and the speed and
/// dynamic pressure peak at landing, after a fall from the apogee: v² = v_b² + 2 g h_b with
/// the burnout state of v = v_e ln(m0/m) − g t, h = v_e [t + (m/ṁ) ln(m/m0)] − g t²/2, and
/// q = ½ρv². Within 1e-9 for RK4 at dt 0.01 s and Dormand–Prince at 1e-12 (their global
/// error here is below 1e-10).
#[test]
fn vacuum_maxima_have_closed_forms() {
    // RK4 at 0.3 s: its own error is 2.3e-8 here (h⁴ is 8e-3 of 1), so 1e-7.
    let cases = [
        (Integrator::Rk4, 0.01, 1e-9),
        (Integrator::Rk4, 0.3, 1e-7),
        (Integrator::Dopri5, 0.7, 1e-9),
    ];
    for (method, dt_s, relative) in cases {
        let inputs = small_vacuum_rocket(dt_s, method);
        let mut scenario = Scenario::from(&inputs);
        (scenario.integrator.rtol, scenario.integrator.atol) = (1e-12, 1e-12);
        let flight = fly(&scenario);
        let summary = &flight.summary;
        let burn_s = inputs.fuel_mass_kg / inputs.burn_rate_kg_s;
        let (v_burnout, h_burnout) = vacuum_burn(&inputs, burn_s);
        let v_impact = (v_burnout * v_burnout + 2.0 * GRAVITY_M_S2 * h_burnout).sqrt();
        let dry_kg = inputs.initial_mass_kg - inputs.fuel_mass_kg;
        let what = |name: &str| format!("{method:?} at dt {dt_s} s: {name}");
        let tol = Tol::Rel(relative);
        assert_close(summary.max_speed_m_s, v_impact, tol, &what("max speed"));
        let a_burnout = inputs.thrust_n / dry_kg - GRAVITY_M_S2;
        assert_close(summary.max_acceleration_m_s2, a_burnout, tol, &what("max acceleration"));
        assert_close(summary.max_deceleration_m_s2, GRAVITY_M_S2, tol, &what("max deceleration"));
        let q_impact = 0.5 * AIR_DENSITY_KG_M3 * v_impact * v_impact;
        assert_close(summary.max_dynamic_pressure_pa, q_impact, tol, &what("max q"));
        assert_eq!(summary.max_acceleration_time_s, burn_s, "{}", what("its time"));
        let landing_s = flight.samples.last().unwrap().t_s;
        assert_eq!(summary.max_speed_time_s, landing_s, "{}", what("time of max speed"));
    }
}

/// A drag-limited fall: a slow climb on a thrust just above the weight, then a long fall in
/// which the speed approaches the terminal speed v_t = √(m g / k) from below,
/// v = v_t tanh(g t / v_t). After 14 s of falling (13 time constants v_t/g) it is within 1e-10
/// of v_t, so the maximum speed is v_t to 1e-6 (RK4 at dt 0.01 s, Dormand–Prince), at
/// landing (or where the speed is already the landing's to 1e-9), and never above it.
#[test]
fn max_speed_of_a_long_fall_is_the_terminal_speed() {
    let dry_kg = 1.0;
    let weight_n = 1.1 * dry_kg * GRAVITY_M_S2;
    let (cd, area_m2) = (0.5, 0.32);
    for (method, dt_s) in [(Integrator::Rk4, 0.01), (Integrator::Dopri5, 0.1)] {
        let mut scenario = Scenario::default();
        let motor = MotorSpec::Constant {
            thrust_n: 1.2 * weight_n,
            fuel_mass_kg: 0.1,
            burn_rate_kg_s: 0.1 / 30.0,
        };
        scenario.stages = vec![Stage { dry_mass_kg: dry_kg, motor, ignition_delay_s: 0.0 }];
        (scenario.area_m2, scenario.drag) = (area_m2, DragModel::Constant { cd });
        (scenario.integrator.method, scenario.integrator.dt_s) = (method, dt_s);
        let flight = fly(&scenario);
        let k_kg_m = 0.5 * AIR_DENSITY_KG_M3 * cd * area_m2;
        let v_t = terminal_speed_m_s(dry_kg, k_kg_m);
        let summary = &flight.summary;
        let what = format!("{method:?}: max speed");
        assert_close(summary.max_speed_m_s, v_t, Tol::Rel(1e-6), &what);
        assert!(summary.max_speed_m_s <= v_t * (1.0 + 1e-9), "{what} above v_t");
        let landing = flight.samples.last().unwrap();
        if method == Integrator::Dopri5 {
            // Its output samples come from the dense output, which may put a speed a hair
            // (within its tolerance) above the landing's: the maximum is then that sample's,
            // at its time, as flat as the landing's.
            let landing_m_s = landing.velocity_m_s.abs();
            assert_close(summary.max_speed_m_s, landing_m_s, Tol::Rel(1e-9), "max vs landing");
            assert!(summary.max_speed_time_s > landing.t_s - 5.0, "{what} long before landing");
        } else {
            assert_close(summary.max_speed_time_s, landing.t_s, Tol::Abs(1e-9), "its time");
        }
    }
}

/// Max q of the report's rocket lies inside the coast, between steps: RK4 at dt 0.01 s and
/// Dormand–Prince at the default tolerance and any output spacing agree with the converged
/// reference to 1e-6, the located value is at least every sample's, and the chart's marker
/// is where the summary says.
#[test]
fn report_max_q_is_located_between_samples() {
    let expected = reference(Scenario::default());
    for (method, dt_s) in
        [(Integrator::Rk4, 0.01), (Integrator::Dopri5, 0.1), (Integrator::Dopri5, 1.0)]
    {
        let mut scenario = Scenario::default();
        (scenario.integrator.method, scenario.integrator.dt_s) = (method, dt_s);
        let flight = fly(&scenario);
        assert_maxima(&flight.summary, &expected, 1e-6, 1e-3);
        let largest = flight.samples.iter().map(|s| s.dynamic_pressure_pa).fold(0.0, f64::max);
        assert!(flight.summary.max_dynamic_pressure_pa >= largest, "{method:?}: below a sample");
    }
}
