//! Scenarios the core's tests fly: physics.md's small rockets, the report's example with any
//! integrator, and builders for stages, motors, parachutes and two-stage rockets.

use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::gravity::GravityModel;
use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::{
    simulate_scenario, EventKind, Flight, Integrator, IntegratorSettings, MotorSpec, Outcome,
    Sample, Scenario, Stage, GRAVITY_M_S2,
};

pub fn constant_motor(thrust_n: f64, fuel_mass_kg: f64, burn_rate_kg_s: f64) -> MotorSpec {
    MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s }
}

pub fn stage(dry_mass_kg: f64, motor: MotorSpec) -> Stage {
    Stage { dry_mass_kg, motor, ignition_delay_s: 0.0 }
}

pub fn settings(method: Integrator, dt_s: f64) -> IntegratorSettings {
    IntegratorSettings { method, dt_s, rtol: 1e-10, atol: 1e-10 }
}

/// A single-stage rocket with constant Cd, constant air and gravity, no parachute.
pub fn single(stage: Stage, cd: f64, area_m2: f64, integrator: IntegratorSettings) -> Scenario {
    Scenario {
        stages: vec![stage],
        area_m2,
        drag: DragModel::Constant { cd },
        atmosphere: AtmosphereModel::Constant,
        gravity: GravityModel::Constant,
        parachute: None,
        integrator,
        ..Scenario::default()
    }
}

/// physics.md's small vacuum rocket: dry 0.5 kg + fuel 0.5 kg, 30 N, 0.1 kg/s (5 s burn).
pub fn vacuum_rocket_scenario(integrator: IntegratorSettings) -> Scenario {
    single(stage(0.5, constant_motor(30.0, 0.5, 0.1)), 0.0, 0.0, integrator)
}

/// physics.md's drag rocket (1 kg, Cd 0.5, 0.01 m²) boosted to about 100 m/s by a 1 s burn.
pub fn drag_rocket_scenario(integrator: IntegratorSettings) -> Scenario {
    single(stage(1.0, constant_motor(130.0, 0.1, 0.1)), 0.5, 0.01, integrator)
}

/// The report's example with another integrator.
pub fn report(integrator: IntegratorSettings) -> Scenario {
    Scenario { integrator, ..Scenario::default() }
}

pub fn fly(scenario: &Scenario) -> Flight {
    let flight = simulate_scenario(scenario).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(flight.outcome, Outcome::Landed, "{}", flight.outcome);
    flight
}

#[track_caller]
pub fn at(flight: &Flight, kind: EventKind) -> Sample {
    flight.event(kind).unwrap_or_else(|| panic!("no {kind:?}: {}", flight.outcome)).at
}

/// Two constant-thrust stages: 20 kN for 50 s each, the second after `delay_s`.
pub fn two_stage(delay_s: f64, cd: f64, integrator: IntegratorSettings) -> Scenario {
    let upper =
        Stage { ignition_delay_s: delay_s, ..stage(250.0, constant_motor(20e3, 250.0, 5.0)) };
    Scenario {
        stages: vec![stage(250.0, constant_motor(20e3, 250.0, 5.0)), upper],
        ..single(stage(1.0, constant_motor(0.0, 0.0, 0.0)), cd, 0.5, integrator)
    }
}

pub fn with_chute(scenario: Scenario, deploy: Deployment) -> Scenario {
    Scenario { parachute: Some(Parachute { cd: 0.75, diameter_m: 0.6, deploy }), ..scenario }
}

/// A motor from `.eng` text.
pub fn eng_motor(file_text: &str) -> MotorSpec {
    MotorSpec::Eng { file_text: file_text.into(), motor: None }
}

/// Dormand–Prince at the tight tolerances of [`settings`], sampled every `dt_s`.
pub fn tight_dopri5(dt_s: f64) -> IntegratorSettings {
    settings(Integrator::Dopri5, dt_s)
}

/// Exact impulse of a piecewise-linear curve through `points` (after an implied (0, 0)).
pub fn trapezoid_n_s(points: &[(f64, f64)]) -> f64 {
    points.windows(2).map(|w| (w[1].0 - w[0].0) * 0.5 * (w[0].1 + w[1].1)).sum()
}

/// The points of a curve with the implied (0, 0) put in front when the first is later.
pub fn with_origin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut all = Vec::with_capacity(points.len() + 1);
    if points[0].0 > 0.0 {
        all.push((0.0, 0.0));
    }
    all.extend_from_slice(points);
    all
}

/// When thrust first reaches the weight g·m(t) of a rocket of `dry_kg` plus a motor of
/// `loaded_kg` burning `propellant_kg` in proportion to impulse. Within a segment the thrust is
/// f0 + s x and the impulse I0 + f0 x + s x²/2, so thrust = weight is a quadratic in x.
pub fn analytic_liftoff_s(points: &[(f64, f64)], dry_kg: f64, loaded_kg: f64, prop_kg: f64) -> f64 {
    let points = with_origin(points);
    let total_n_s = trapezoid_n_s(&points);
    let c = GRAVITY_M_S2 * prop_kg / total_n_s;
    let mut impulse_n_s = 0.0;
    for w in points.windows(2) {
        let ((t0, f0), (t1, f1)) = (w[0], w[1]);
        let s = (f1 - f0) / (t1 - t0);
        let (a, b) = (0.5 * c * s, s + c * f0);
        let c0 = f0 - GRAVITY_M_S2 * (dry_kg + loaded_kg) + c * impulse_n_s;
        // Numerically stable roots q/a and c0/q of a x² + b x + c0.
        let q = -0.5 * (b + b.signum() * (b * b - 4.0 * a * c0).max(0.0).sqrt());
        let roots = [c0 / q, q / a];
        if let Some(x) = roots.into_iter().filter(|x| (0.0..=t1 - t0).contains(x)).reduce(f64::min)
        {
            return t0 + x;
        }
        impulse_n_s += (t1 - t0) * 0.5 * (f0 + f1);
    }
    f64::NAN
}

/// physics.md §7's reference rocket as a scenario: RocketPy's kept one (a 5 in body of
/// 14.426 kg on a Cesaroni M1670, von Kármán nose, four swept fins) on a 1 m rail, vertical, in
/// a constant wind of `wind_m_s` from the west, US 1976 air, constant Cd 0.5, Dormand–Prince.
pub fn reference_rocket(wind_m_s: f64) -> Scenario {
    let text = format!(
        r#"{{
        "version": 1,
        "stages": [{{"dry_mass_kg": 14.426, "motor": {{"kind": "builtin", "name": "M1670-BS"}}}}],
        "area_m2": 0.012667686977437443,
        "drag": {{"kind": "constant", "cd": 0.5}},
        "atmosphere": "us1976",
        "launch": {{"rail_length_m": 1.0, "angle_deg": 0.0, "azimuth_deg": 0.0}},
        "wind": {{"speed_m_s": {wind_m_s}, "from_deg": 270.0}},
        "rocket": {{"length_m": 2.5, "nose": {{"shape": "von_karman", "length_m": 0.6}},
            "fins": {{"count": 4, "root_chord_m": 0.3, "tip_chord_m": 0.15, "span_m": 0.15,
                "sweep_m": 0.15, "position_m": 2.2}},
            "cg_m": 1.475, "cg_burnout_m": 1.3, "inertia_kg_m2": 11.22,
            "inertia_burnout_kg_m2": 8.35}},
        "integrator": {{"method": "dopri5", "dt_s": 0.05, "rtol": 1e-9, "atol": 1e-9}}
    }}"#
    );
    Scenario::from_json(&text).expect("the reference rocket reads")
}
