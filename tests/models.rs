//! The generalised core (`simulate_scenario`) against closed forms, the U.S. Standard
//! Atmosphere 1976, adaptive and fine-step references, thrust-curve integrals and orderings.
//!
//! Test names say which truth they use: `analytic_*` (closed forms of physics.md §2),
//! `us1976_*` (the standard's tables, physics.md §3), `adaptive_*` (Dormand–Prince at tight
//! tolerances against RK4 at a small step), `event_*` (event times against exact or much finer
//! references), `motor_*` (thrust-curve integrals computed here), `ordering_*` (which of two
//! flights goes higher or lands softer). Every tolerance is a named constant with its reason.

mod common;

use common::{assert_close, coast_height_m, coast_time_s, fall_speed_after_drop_m_s, Tol};
use rocket_sim::sim::atmosphere::AtmosphereModel;
use rocket_sim::sim::drag::DragModel;
use rocket_sim::sim::gravity::GravityModel;
use rocket_sim::sim::motor::{builtin_motor, builtin_motors};
use rocket_sim::sim::recovery::{Deployment, Parachute};
use rocket_sim::sim::{
    simulate_scenario, EventKind, Flight, Integrator, IntegratorSettings, MotorSpec, Outcome,
    Sample, Scenario, Stage, AIR_DENSITY_KG_M3, GRAVITY_M_S2,
};

// ---------------------------------------------------------------------------------------------
// Tolerances
// ---------------------------------------------------------------------------------------------

/// The vacuum burn is a quadrature of T/m(t) and the coast a parabola: RK4 (Simpson's rule on
/// the burn, exact on the parabola) at dt = 0.01 s leaves ~1e-12 relative; events end steps.
const RK4_VACUUM: Tol = Tol::Rel(1e-9);
/// Dormand–Prince at rtol = atol = 1e-10 on the same flight: the local error is held to
/// ~1e-10 of the state, accumulated over a few dozen steps.
const DOPRI5_VACUUM: Tol = Tol::Rel(1e-8);
/// Explicit Euler is first order: physics.md quotes 1597.5 / 1621.75 m at dt = 0.1 / 0.01 s
/// (errors 27 / 2.7 m, i.e. ~270 m per second of step). At dt = 1e-4 s that is ~0.027 m,
/// 1.7e-5 relative; 5e-5 leaves room for the constant, not for a missed event (~1 %).
const EULER_VACUUM_DT_1E4: Tol = Tol::Rel(5e-5);
/// Euler at dt = 1e-3 s on the two-stage report-sized vacuum flight (100 s burn, ~300 s
/// coast): first order, ~1.5e-5 relative measured; 1e-4 still rejects a missed staging.
const EULER_TWO_STAGE_DT_1E3: Tol = Tol::Rel(1e-4);
/// RK4 at dt = 0.01 s on a drag coast of time scale v_t / g ≈ 5.8 s: (dt g / v_t)⁴ ≈ 1e-11.
const RK4_DRAG: Tol = Tol::Rel(1e-8);
/// Euler at dt = 1e-4 s on the same coast: first order, error ~ dt g / v_t ≈ 2e-5.
const EULER_DRAG_DT_1E4: Tol = Tol::Rel(2e-4);
/// The simulator's documented event tolerance is 1e-9 s; the brief asks for ≤ 1e-6 s.
const EVENT_TIME_S: f64 = 1e-6;
/// A scheduled event (burnout, staging, timed deployment) ends a step exactly; only the
/// rounding of a sum of a few times separates it from the exact value.
const SCHEDULED_TIME_S: f64 = 1e-12;
/// The brief's agreement between adaptive Dormand–Prince and RK4 at dt = 0.001 s.
const ADAPTIVE_VS_RK4: Tol = Tol::Rel(1e-6);
/// physics.md §3 prints base pressures to 7 digits and R = 287.053 (the core uses the
/// unrounded R*/M0 = 287.0531): up to ~4e-7 relative in ρ and 1.25e-7 in a (measured
/// 4.5e-7 at worst). 2e-6 covers both; a wrong layer or lapse rate is off by percents.
const US1976_TABLE: Tol = Tol::Rel(2e-6);
/// A value the core reports against the same value recomputed from its own model: round-off.
const SAME_MODEL: Tol = Tol::Rel(1e-12);

// ---------------------------------------------------------------------------------------------
// Scenario builders
// ---------------------------------------------------------------------------------------------

fn constant_motor(thrust_n: f64, fuel_mass_kg: f64, burn_rate_kg_s: f64) -> MotorSpec {
    MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s }
}

fn stage(dry_mass_kg: f64, motor: MotorSpec) -> Stage {
    Stage { dry_mass_kg, motor, ignition_delay_s: 0.0 }
}

fn settings(method: Integrator, dt_s: f64) -> IntegratorSettings {
    IntegratorSettings { method, dt_s, rtol: 1e-10, atol: 1e-10 }
}

/// A single-stage rocket with constant Cd, constant air and gravity, no parachute.
fn single(stage: Stage, cd: f64, area_m2: f64, integrator: IntegratorSettings) -> Scenario {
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
fn small_vacuum_rocket(integrator: IntegratorSettings) -> Scenario {
    single(stage(0.5, constant_motor(30.0, 0.5, 0.1)), 0.0, 0.0, integrator)
}

/// physics.md's drag rocket (1 kg, Cd 0.5, 0.01 m²) boosted to about 100 m/s by a 1 s burn.
fn small_drag_rocket(integrator: IntegratorSettings) -> Scenario {
    single(stage(1.0, constant_motor(130.0, 0.1, 0.1)), 0.5, 0.01, integrator)
}

/// The report's example with another integrator.
fn report(integrator: IntegratorSettings) -> Scenario {
    Scenario { integrator, ..Scenario::default() }
}

/// Asserts like [`assert_close`] and prints the measured value, the reference and the error.
#[track_caller]
fn check(actual: f64, expected: f64, tol: Tol, what: &str) {
    let relative = (actual - expected).abs() / expected.abs();
    eprintln!("{what}: {actual:.12e} vs {expected:.12e} (relative error {relative:.2e})");
    assert_close(actual, expected, tol, what);
}

fn fly(scenario: &Scenario) -> Flight {
    let flight = simulate_scenario(scenario).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(flight.outcome, Outcome::Landed, "{}", flight.outcome);
    flight
}

#[track_caller]
fn at(flight: &Flight, kind: EventKind) -> Sample {
    flight.event(kind).unwrap_or_else(|| panic!("no {kind:?}: {}", flight.outcome)).at
}

/// The three methods at the settings each needs to meet its tolerance here.
fn every_method() -> [(IntegratorSettings, Tol); 3] {
    [
        (settings(Integrator::Euler, 1e-4), EULER_VACUUM_DT_1E4),
        (settings(Integrator::Rk4, 0.01), RK4_VACUUM),
        (settings(Integrator::Dopri5, 0.01), DOPRI5_VACUUM),
    ]
}

// ---------------------------------------------------------------------------------------------
// Closed forms through the core
// ---------------------------------------------------------------------------------------------

/// Vacuum burn from rest (physics.md §2): (v, h) at `t_s` with v_e = T/ṁ, m = m0 − ṁ t.
fn vacuum_burn(m0_kg: f64, thrust_n: f64, mdot_kg_s: f64, t_s: f64) -> (f64, f64) {
    let (g, v_e, m) = (GRAVITY_M_S2, thrust_n / mdot_kg_s, m0_kg - mdot_kg_s * t_s);
    let v = v_e * (m0_kg / m).ln() - g * t_s;
    (v, v_e * (t_s + m / mdot_kg_s * (m / m0_kg).ln()) - 0.5 * g * t_s * t_s)
}

#[test]
fn analytic_vacuum_apogee_every_integrator() {
    let (v_bo, h_bo) = vacuum_burn(1.0, 30.0, 0.1, 5.0);
    let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
    let apogee_s = 5.0 + v_bo / GRAVITY_M_S2;
    assert_close(apogee_m, 1624.471, Tol::Abs(5e-4), "closed form vs physics.md");
    for (integrator, tol) in every_method() {
        let flight = fly(&small_vacuum_rocket(integrator));
        let what = format!("{:?}", integrator.method);
        let apogee = at(&flight, EventKind::Apogee);
        check(flight.summary.apogee_m, apogee_m, tol, &format!("{what} apogee"));
        check(apogee.t_s, apogee_s, tol, &format!("{what} apogee time"));
        assert_eq!(at(&flight, EventKind::Burnout).t_s, 5.0, "{what}: burnout = fuel / rate");
    }
}

#[test]
fn analytic_quadratic_drag_coast_from_burnout_state() {
    // After burnout the mass is constant, so physics.md's coast formulas hold from the flight's
    // own burnout state: apogee h_bo + (m/2k) ln(1 + k v²/(m g)) at t_bo + (v_t/g) atan(v/v_t),
    // and the fall from the apogee lands at v_t √(1 − exp(−2 g H / v_t²)).
    let (mass_kg, k_kg_m) = (1.0, 0.5 * AIR_DENSITY_KG_M3 * 0.5 * 0.01);
    let methods = [
        (settings(Integrator::Euler, 1e-4), EULER_DRAG_DT_1E4),
        (settings(Integrator::Rk4, 0.01), RK4_DRAG),
        (settings(Integrator::Dopri5, 0.01), RK4_DRAG),
    ];
    for (integrator, tol) in methods {
        let flight = fly(&small_drag_rocket(integrator));
        let what = format!("{:?}", integrator.method);
        let burnout = at(&flight, EventKind::Burnout);
        let v0 = burnout.velocity_m_s;
        let apogee_m = burnout.altitude_m + coast_height_m(mass_kg, k_kg_m, v0);
        let apogee_s = burnout.t_s + coast_time_s(mass_kg, k_kg_m, v0);
        let impact_m_s = fall_speed_after_drop_m_s(mass_kg, k_kg_m, apogee_m);
        let apogee = at(&flight, EventKind::Apogee);
        let impact = flight.summary.impact_speed_m_s.unwrap_or(f64::NAN);
        check(apogee.altitude_m, apogee_m, tol, &format!("{what} apogee"));
        check(apogee.t_s, apogee_s, tol, &format!("{what} apogee time"));
        check(impact, impact_m_s, tol, &format!("{what} impact speed"));
    }
}

#[test]
fn analytic_constant_thrust_constant_mass_with_drag() {
    // physics.md §2: 1 kg, Cd 0.5, 0.01 m², T = 30 N for 3 s at constant mass → v_bo 51.376 m/s,
    // apogee 181.627 m. A fuel load of 1e-12 kg burnt in 3 s keeps the mass constant to 1e-12.
    let k_kg_m = 0.5 * AIR_DENSITY_KG_M3 * 0.5 * 0.01;
    let (mass_kg, thrust_n, burn_s) = (1.0, 30.0, 3.0);
    let excess_n = thrust_n - mass_kg * GRAVITY_M_S2;
    let q = (excess_n / k_kg_m).sqrt();
    let v_bo = q * (k_kg_m * q * burn_s / mass_kg).tanh();
    let h_bo = mass_kg / (2.0 * k_kg_m) * (excess_n / (excess_n - k_kg_m * v_bo * v_bo)).ln();
    let apogee_m = h_bo + coast_height_m(mass_kg, k_kg_m, v_bo);
    assert_close(v_bo, 51.376, Tol::Abs(5e-4), "closed form v_bo vs physics.md");
    assert_close(apogee_m, 181.627, Tol::Abs(5e-4), "closed form apogee vs physics.md");
    let motor = constant_motor(thrust_n, 1e-12, 1e-12 / burn_s);
    let methods = [
        (settings(Integrator::Euler, 1e-4), EULER_DRAG_DT_1E4),
        (settings(Integrator::Rk4, 0.01), RK4_DRAG),
        (settings(Integrator::Dopri5, 0.01), RK4_DRAG),
    ];
    for (integrator, tol) in methods {
        let flight = fly(&single(stage(mass_kg, motor.clone()), 0.5, 0.01, integrator));
        let what = format!("{:?}", integrator.method);
        let burnout = at(&flight, EventKind::Burnout);
        check(burnout.t_s, burn_s, Tol::Abs(SCHEDULED_TIME_S), &format!("{what} burnout time"));
        check(burnout.velocity_m_s, v_bo, tol, &format!("{what} v_bo"));
        check(burnout.altitude_m, h_bo, tol, &format!("{what} h_bo"));
        check(flight.summary.apogee_m, apogee_m, tol, &format!("{what} apogee"));
    }
}

// ---------------------------------------------------------------------------------------------
// U.S. Standard Atmosphere 1976
// ---------------------------------------------------------------------------------------------

/// physics.md §3, recomputed here from its table (not from the core): (ρ kg/m³, a m/s) at
/// geometric altitude `z_m` ≤ 86 km. Geopotential H = r0 z / (r0 + z); T linear in H per
/// layer; p from the layer's base pressure, hydrostatic; ρ = p / (R T); a = √(1.4 R T).
fn us1976_reference(z_m: f64) -> (f64, f64) {
    const R0_M: f64 = 6_356_766.0;
    const G0: f64 = 9.806_65;
    const R: f64 = 287.053;
    // (H_b m, T_b K, lapse K/m, P_b Pa)
    const LAYERS: [(f64, f64, f64, f64); 7] = [
        (0.0, 288.15, -6.5e-3, 101_325.0),
        (11_000.0, 216.65, 0.0, 22_632.06),
        (20_000.0, 216.65, 1.0e-3, 5_474.889),
        (32_000.0, 228.65, 2.8e-3, 868.0187),
        (47_000.0, 270.65, 0.0, 110.9063),
        (51_000.0, 270.65, -2.8e-3, 66.938_87),
        (71_000.0, 214.65, -2.0e-3, 3.956_420),
    ];
    let h_m = R0_M * z_m / (R0_M + z_m);
    let &(h_b, t_b, lapse, p_b) = LAYERS.iter().rev().find(|layer| layer.0 <= h_m).unwrap();
    let t_k = t_b + lapse * (h_m - h_b);
    let p_pa = if lapse == 0.0 {
        p_b * (-G0 * (h_m - h_b) / (R * t_b)).exp()
    } else {
        p_b * (t_b / t_k).powf(G0 / (R * lapse))
    };
    (p_pa / (R * t_k), (1.4 * R * t_k).sqrt())
}

#[test]
fn us1976_reference_reproduces_physics_md_check_values() {
    // Guards the transcription above: physics.md's check values (at geopotential altitudes).
    // Its densities are printed to 7 digits and R is rounded to 287.053: 1e-6 relative.
    let geometric = |h_m: f64| 6_356_766.0 * h_m / (6_356_766.0 - h_m);
    const CHECK_VALUE: Tol = Tol::Rel(1e-6);
    let rho = |h_m: f64| us1976_reference(geometric(h_m)).0;
    assert_close(rho(0.0), 1.224_999, CHECK_VALUE, "rho 0 km");
    assert_close(rho(11_000.0), 0.363_917_8, CHECK_VALUE, "rho 11 km");
    assert_close(rho(20_000.0), 0.088_034_8, CHECK_VALUE, "rho 20 km");
    assert_close(rho(32_000.0), 0.013_225, CHECK_VALUE, "rho 32 km");
    assert_close(us1976_reference(0.0).1, 340.294, Tol::Abs(5e-4), "a 0 km");
    assert_close(us1976_reference(geometric(11_000.0)).1, 295.07, Tol::Abs(5e-3), "a 11 km");
}

#[test]
fn us1976_air_at_matches_the_table_in_every_layer() {
    // Two altitudes per layer (geometric), compared with the reference recomputed above.
    let altitudes_m = [0.0, 1e3, 5e3, 11.5e3, 15e3, 25e3, 31e3, 40e3, 46e3, 49e3, 60e3, 80e3, 85e3];
    for z_m in altitudes_m {
        let air = AtmosphereModel::Us1976.air_at(z_m);
        let (rho, a) = us1976_reference(z_m);
        check(air.density_kg_m3, rho, US1976_TABLE, &format!("rho at {z_m} m"));
        check(air.speed_of_sound_m_s, a, US1976_TABLE, &format!("a at {z_m} m"));
    }
}

/// The report rocket in the standard atmosphere (RK4 at its dt = 0.1 s).
fn report_us1976() -> Flight {
    let scenario = Scenario { atmosphere: AtmosphereModel::Us1976, ..Scenario::default() };
    fly(&scenario)
}

#[test]
fn us1976_samples_mach_and_dynamic_pressure_follow_the_standard() {
    let flight = report_us1976();
    let (mut checked_below_86_km, mut worst) = (0, 0.0f64);
    for sample in flight.samples.iter().step_by(23) {
        let (v, h) = (sample.velocity_m_s, sample.altitude_m);
        let air = AtmosphereModel::Us1976.air_at(h);
        let what = format!("t {:.3} s, h {h:.0} m", sample.t_s);
        assert_close(sample.mach, v.abs() / air.speed_of_sound_m_s, SAME_MODEL, &what);
        let q_pa = 0.5 * air.density_kg_m3 * v * v;
        assert_close(sample.dynamic_pressure_pa, q_pa, SAME_MODEL, &what);
        if (0.0..=86_000.0).contains(&h) && v.abs() > 1.0 {
            let (rho, a) = us1976_reference(h);
            let mach_error = (sample.mach * a / v.abs() - 1.0).abs();
            worst = worst
                .max(mach_error)
                .max((sample.dynamic_pressure_pa / (0.5 * rho * v * v) - 1.0).abs());
            assert_close(sample.mach, v.abs() / a, US1976_TABLE, &format!("{what}: Mach"));
            let q_ref_pa = 0.5 * rho * v * v;
            assert_close(sample.dynamic_pressure_pa, q_ref_pa, US1976_TABLE, &format!("{what}: q"));
            checked_below_86_km += 1;
        }
    }
    eprintln!("{checked_below_86_km} samples below 86 km: worst relative error {worst:.2e}");
    assert!(checked_below_86_km > 10, "too few samples below 86 km: {checked_below_86_km}");
}

#[test]
fn us1976_report_rocket_climbs_far_above_86_km_and_stays_finite() {
    let flight = report_us1976();
    let apogee_m = flight.summary.apogee_m;
    // Drag only slows the rocket: below the vacuum apogee 237 288.99 m (physics.md §2).
    eprintln!("US1976 report apogee {apogee_m:.3} m, max Mach {:.3}", flight.summary.max_mach);
    assert!(apogee_m > 150_000.0 && apogee_m < 237_288.99, "apogee {apogee_m} m");
    for s in &flight.samples {
        let values = [s.t_s, s.altitude_m, s.velocity_m_s, s.acceleration_m_s2, s.mass_kg];
        let rest = [s.thrust_n, s.drag_n, s.mach, s.dynamic_pressure_pa];
        assert!(values.iter().chain(&rest).all(|v| v.is_finite()), "{s:?}");
    }
    let air = AtmosphereModel::Us1976.air_at(apogee_m);
    assert!(air.density_kg_m3 > 0.0 && air.density_kg_m3 < 7e-6, "{air:?}");
}

// ---------------------------------------------------------------------------------------------
// Adaptive Dormand–Prince against RK4 at a small step
// ---------------------------------------------------------------------------------------------

/// Dormand–Prince at rtol = atol = 1e-10, sampled every `dt_s`.
fn tight_dopri5(dt_s: f64) -> IntegratorSettings {
    settings(Integrator::Dopri5, dt_s)
}

fn assert_adaptive_agrees_with_rk4(name: &str, scenario: impl Fn(IntegratorSettings) -> Scenario) {
    let adaptive = fly(&scenario(tight_dopri5(0.1)));
    let fixed = fly(&scenario(settings(Integrator::Rk4, 0.001)));
    let (a, f) = (&adaptive.summary, &fixed.summary);
    check(a.apogee_m, f.apogee_m, ADAPTIVE_VS_RK4, &format!("{name}: apogee"));
    let impact = |s: &rocket_sim::sim::Summary| s.impact_speed_m_s.unwrap_or(f64::NAN);
    check(impact(a), impact(f), ADAPTIVE_VS_RK4, &format!("{name}: impact speed"));
    let apogee_s = |s: &rocket_sim::sim::Summary| s.apogee_time_s.unwrap_or(f64::NAN);
    check(apogee_s(a), apogee_s(f), ADAPTIVE_VS_RK4, &format!("{name}: apogee time"));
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

// ---------------------------------------------------------------------------------------------
// Events
// ---------------------------------------------------------------------------------------------

/// A motor from `.eng` text.
fn eng_motor(file_text: &str) -> MotorSpec {
    MotorSpec::Eng { file_text: file_text.into(), motor: None }
}

/// Exact impulse of a piecewise-linear curve through `points` (after an implied (0, 0)).
fn trapezoid_n_s(points: &[(f64, f64)]) -> f64 {
    points.windows(2).map(|w| (w[1].0 - w[0].0) * 0.5 * (w[0].1 + w[1].1)).sum()
}

/// The points of a curve with the implied (0, 0) put in front when the first is later.
fn with_origin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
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
fn analytic_liftoff_s(points: &[(f64, f64)], dry_kg: f64, loaded_kg: f64, prop_kg: f64) -> f64 {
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

/// A 2 s triangle peaking at 100 N at 1 s; 0.5 kg of propellant in a 1 kg motor.
const RAMP_ENG: &str = "; test motor\nRAMP 29 100 0 0.5 1.0 Test\n1.0 100\n2.0 0\n";

#[test]
fn event_liftoff_mid_step_at_the_analytic_thrust_weight_crossing() {
    // With 1 kg dry: 100 t = g (2 − 0.25 t²) at t ≈ 0.195 s, inside the first step of every dt.
    let points = [(1.0, 100.0), (2.0, 0.0)];
    let expected_s = analytic_liftoff_s(&points, 1.0, 1.0, 0.5);
    let quadratic_s = (-100.0 + (100.0f64.powi(2) + 2.0 * GRAVITY_M_S2 * GRAVITY_M_S2).sqrt())
        / (0.5 * GRAVITY_M_S2);
    assert_close(expected_s, quadratic_s, Tol::Abs(1e-12), "segment solver vs hand quadratic");
    for method in Integrator::ALL {
        for dt_s in [0.5, 0.3, 0.07] {
            let flight =
                fly(&single(stage(1.0, eng_motor(RAMP_ENG)), 0.5, 0.001, settings(method, dt_s)));
            let liftoff = at(&flight, EventKind::Liftoff);
            let what = format!("{method:?} dt {dt_s}: liftoff time");
            check(liftoff.t_s, expected_s, Tol::Abs(EVENT_TIME_S), &what);
            assert_eq!((liftoff.altitude_m, liftoff.velocity_m_s), (0.0, 0.0), "{what}");
            assert_eq!(flight.summary.liftoff_time_s, Some(liftoff.t_s));
        }
    }
}

#[test]
fn event_burnout_at_exactly_the_curve_burn_time() {
    for name in ["C6", "H242T", "M1670-BS"] {
        let motor = builtin_motor(name).unwrap();
        let burn_s = motor.curve.burn_time_s();
        let dry_kg = 2.0 * motor.total_mass_kg;
        for method in Integrator::ALL {
            for dt_s in [0.5, 0.07] {
                let spec = MotorSpec::Builtin { name: name.into() };
                let flight = fly(&single(stage(dry_kg, spec), 0.5, 1e-3, settings(method, dt_s)));
                let burnout = at(&flight, EventKind::Burnout);
                let what = format!("{name} {method:?} dt {dt_s}: burnout");
                assert_close(burnout.t_s, burn_s, Tol::Abs(SCHEDULED_TIME_S), &what);
                let burnout_mass_kg = dry_kg + motor.burnout_mass_kg();
                let after = flight.samples.iter().find(|s| s.t_s >= burn_s && s.thrust_n == 0.0);
                let after_kg = after.map_or(f64::NAN, |s| s.mass_kg);
                assert_close(after_kg, burnout_mass_kg, SAME_MODEL, &format!("{what} mass"));
            }
        }
    }
}

/// Two constant-thrust stages: 20 kN for 50 s each, the second after `delay_s`.
fn two_stage(delay_s: f64, cd: f64, integrator: IntegratorSettings) -> Scenario {
    let upper =
        Stage { ignition_delay_s: delay_s, ..stage(250.0, constant_motor(20e3, 250.0, 5.0)) };
    Scenario {
        stages: vec![stage(250.0, constant_motor(20e3, 250.0, 5.0)), upper],
        ..single(stage(1.0, constant_motor(0.0, 0.0, 0.0)), cd, 0.5, integrator)
    }
}

/// Staging of [`two_stage`] at `delay_s`: times of burnouts, separation and ignition, and the
/// mass before and after the spent stage is dropped.
fn assert_staging(method: Integrator, delay_s: f64) {
    let flight = fly(&two_stage(delay_s, 0.2, settings(method, 0.3)));
    let what = format!("{method:?} delay {delay_s}");
    let kinds: Vec<EventKind> = flight.events.iter().map(|e| e.kind).collect();
    use EventKind::{Apogee, Burnout, Ignition, Landing, Liftoff, Separation};
    assert_eq!(kinds, [Liftoff, Burnout, Separation, Ignition, Burnout, Apogee, Landing]);
    let separation = flight.event(Separation).unwrap();
    assert_eq!((separation.stage, flight.event(Ignition).unwrap().stage), (0, 1), "{what}");
    let burnouts = &flight.summary.stage_burnouts;
    assert_close(burnouts[0].t_s, 50.0, Tol::Abs(SCHEDULED_TIME_S), &what);
    let staging_s = 50.0 + delay_s;
    assert_close(separation.at.t_s, staging_s, Tol::Abs(SCHEDULED_TIME_S), &what);
    assert_close(burnouts[1].t_s, staging_s + 50.0, Tol::Abs(SCHEDULED_TIME_S), &what);
    // Before: the spent lower stage (its fuel gone) and the full upper stage.
    assert_close(separation.at.mass_kg, 250.0 + 500.0, SAME_MODEL, &what);
    let mut at_staging = flight.samples.iter().filter(|s| s.t_s == separation.at.t_s);
    let after_kg = at_staging.next_back().map_or(f64::NAN, |s| s.mass_kg);
    assert_close(after_kg, 500.0, SAME_MODEL, &format!("{what}: upper stage only"));
}

#[test]
fn event_staging_at_burnout_plus_delay_and_separation_drops_the_spent_stage() {
    for method in Integrator::ALL {
        assert_staging(method, 1.3);
    }
    for method in [Integrator::Euler, Integrator::Rk4] {
        assert_staging(method, 0.0);
    }
}

#[test]
fn event_staging_with_no_delay_dopri5() {
    assert_staging(Integrator::Dopri5, 0.0);
}

/// Seconds to reach the ground from `h_m` going up at `v_m_s` in vacuum (constant g).
fn ballistic_landing_s(h_m: f64, v_m_s: f64) -> f64 {
    (v_m_s + (v_m_s * v_m_s + 2.0 * GRAVITY_M_S2 * h_m).sqrt()) / GRAVITY_M_S2
}

#[test]
fn event_apogee_and_landing_located_on_the_methods_own_solution_in_vacuum() {
    // In the vacuum coast v is linear in t for every method, so the apogee is t_bo + v_bo/g
    // from the flight's own burnout state. RK4 and Dormand–Prince are exact on the parabola, so
    // the landing is the parabola's root; Euler's last step is a straight line from its start.
    for method in Integrator::ALL {
        for dt_s in [0.3, 0.07] {
            let flight = fly(&small_vacuum_rocket(settings(method, dt_s)));
            let what = format!("{method:?} dt {dt_s}");
            let burnout = at(&flight, EventKind::Burnout);
            let apogee_s = burnout.t_s + burnout.velocity_m_s / GRAVITY_M_S2;
            let apogee = at(&flight, EventKind::Apogee);
            check(apogee.t_s, apogee_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: apogee"));
            let landing_s = if method == Integrator::Euler {
                let before = flight.samples[flight.samples.len() - 2];
                before.t_s + before.altitude_m / -before.velocity_m_s
            } else {
                burnout.t_s + ballistic_landing_s(burnout.altitude_m, burnout.velocity_m_s)
            };
            let landing = at(&flight, EventKind::Landing);
            check(landing.t_s, landing_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: landing"));
            assert_eq!(landing.altitude_m, 0.0, "{what}: landing altitude");
        }
    }
}

#[test]
fn event_apogee_and_landing_with_drag_match_the_closed_form_from_the_flights_state() {
    // Constant mass after burnout: the apogee is t_bo + (v_t/g) atan(v_bo/v_t) and the landing
    // t_apogee + (v_t/g) arcosh(exp(g H / v_t²)). RK4 at 0.01 s and Dormand–Prince at 1e-10
    // are accurate to ~1e-10 s there; Euler's O(dt) error is not, so it is left out.
    let (mass_kg, k_kg_m) = (1.0, 0.5 * AIR_DENSITY_KG_M3 * 0.5 * 0.01);
    for integrator in [settings(Integrator::Rk4, 0.01), tight_dopri5(0.5)] {
        let flight = fly(&small_drag_rocket(integrator));
        let what = format!("{:?}", integrator.method);
        let burnout = at(&flight, EventKind::Burnout);
        let apogee_s = burnout.t_s + coast_time_s(mass_kg, k_kg_m, burnout.velocity_m_s);
        let apogee = at(&flight, EventKind::Apogee);
        check(apogee.t_s, apogee_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: apogee"));
        let fall_s = common::fall_time_s(mass_kg, k_kg_m, apogee.altitude_m);
        let landing = at(&flight, EventKind::Landing);
        check(
            landing.t_s,
            apogee.t_s + fall_s,
            Tol::Abs(EVENT_TIME_S),
            &format!("{what}: landing"),
        );
    }
}

fn with_chute(scenario: Scenario, deploy: Deployment) -> Scenario {
    Scenario { parachute: Some(Parachute { cd: 0.75, diameter_m: 0.6, deploy }), ..scenario }
}

#[test]
fn event_deployment_at_apogee_plus_delay_exactly() {
    for method in Integrator::ALL {
        let scenario = small_drag_rocket(settings(method, 0.3));
        let flight = fly(&with_chute(scenario, Deployment::Apogee { delay_s: 1.7 }));
        let apogee_s = at(&flight, EventKind::Apogee).t_s;
        let deployed = at(&flight, EventKind::Deployment);
        let what = format!("{method:?}: deployment");
        assert_close(deployed.t_s, apogee_s + 1.7, Tol::Abs(SCHEDULED_TIME_S), &what);
        let speed = flight.summary.deployment_speed_m_s.unwrap_or(f64::NAN);
        assert_eq!(speed, deployed.velocity_m_s.abs(), "{what}: speed");
    }
}

#[test]
fn event_deployment_at_the_chosen_altitude_on_the_way_down() {
    // Steps of at most 0.1 s: the open canopy (k ≈ 0.13 kg/m on 1 kg) met at ~50 m/s makes
    // explicit Euler unstable above dt ≈ m / (k |v|) ≈ 0.15 s, which the core reports.
    for method in Integrator::ALL {
        for dt_s in [0.1, 0.01] {
            let scenario = small_drag_rocket(settings(method, dt_s));
            let flight = fly(&with_chute(scenario, Deployment::Altitude { altitude_m: 150.0 }));
            let deployed = at(&flight, EventKind::Deployment);
            let what = format!("{method:?} dt {dt_s}: deployment altitude");
            // Located to 1e-6 s, during which the rocket moves 1e-6·|v| metres.
            let tol = Tol::Abs(EVENT_TIME_S * deployed.velocity_m_s.abs());
            check(deployed.altitude_m, 150.0, tol, &what);
            assert!(deployed.velocity_m_s < 0.0, "{what}: on the way down");
            assert!(deployed.t_s > at(&flight, EventKind::Apogee).t_s, "{what}: after apogee");
        }
    }
}

#[test]
fn event_deployment_altitude_above_apogee_opens_at_apogee() {
    let scenario = small_drag_rocket(settings(Integrator::Rk4, 0.01));
    let flight = fly(&with_chute(scenario, Deployment::Altitude { altitude_m: 10_000.0 }));
    let (apogee, deployed) = (at(&flight, EventKind::Apogee), at(&flight, EventKind::Deployment));
    assert_eq!(apogee.t_s, deployed.t_s);
}

#[test]
fn analytic_two_stage_vacuum_apogee() {
    // Vacuum, no delay: the lower stage burns 1000 → 750 kg in 50 s, drops 250 kg, and the upper
    // burns 500 → 250 kg; each burn is the closed form from the state the previous one left.
    let (v1, h1) = vacuum_burn(1000.0, 20e3, 5.0, 50.0);
    let (dv2, dh2) = vacuum_burn(500.0, 20e3, 5.0, 50.0);
    let (v2, h2) = (v1 + dv2, h1 + v1 * 50.0 + dh2);
    let apogee_m = h2 + v2 * v2 / (2.0 * GRAVITY_M_S2);
    let apogee_s = 100.0 + v2 / GRAVITY_M_S2;
    for (integrator, tol) in [
        (settings(Integrator::Rk4, 0.1), RK4_VACUUM),
        (settings(Integrator::Euler, 1e-3), EULER_TWO_STAGE_DT_1E3),
        (tight_dopri5(1.0), DOPRI5_VACUUM),
    ] {
        // Dormand–Prince cannot stage with no delay (see event_staging_with_no_delay_dopri5):
        // a delay of 1e-9 s moves the apogee by ~v 1e-9 ≈ 4e-6 m, 1e-10 relative.
        let delay_s = if integrator.method == Integrator::Dopri5 { 1e-9 } else { 0.0 };
        let flight = fly(&two_stage(delay_s, 0.0, integrator));
        let what = format!("{:?}", integrator.method);
        check(flight.summary.apogee_m, apogee_m, tol, &format!("{what}: two-stage apogee"));
        let t_s = at(&flight, EventKind::Apogee).t_s;
        check(t_s, apogee_s + delay_s, tol, &format!("{what}: two-stage apogee time"));
    }
}

// ---------------------------------------------------------------------------------------------
// Motors
// ---------------------------------------------------------------------------------------------

#[test]
fn motor_builtin_total_impulse_equals_the_trapezoid_of_its_curve() {
    assert_eq!(builtin_motors().len(), 5);
    for motor in builtin_motors() {
        let points = motor.curve.points();
        assert_eq!(points[0], (0.0, 0.0), "{}: the curve starts at (0, 0)", motor.name);
        let expected_n_s = trapezoid_n_s(points);
        let what = format!("{}: total impulse", motor.name);
        check(motor.curve.total_impulse_n_s(), expected_n_s, SAME_MODEL, &what);
        let last = points[points.len() - 1];
        assert_eq!(motor.curve.burn_time_s(), last.0, "{}: burn time = last time", motor.name);
    }
    // physics.md §4: the Estes C6 delivers about 8.8 N·s in 1.86 s.
    let c6 = builtin_motor("C6").unwrap();
    assert_close(c6.curve.total_impulse_n_s(), 8.8, Tol::Abs(0.05), "C6 vs physics.md");
}

/// Composite Simpson's rule with `n` (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n).map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 }).sum();
    h / 3.0 * (f(a) + inner + f(b))
}

#[test]
fn motor_burnout_velocity_in_vacuum_is_the_integral_of_thrust_over_mass() {
    // Momentum through the core: with no drag, v_bo = ∫ (T(t)/m(t) − g) dt from liftoff to
    // burnout, m(t) = dry + the motor's mass (propellant burnt in proportion to impulse).
    // Simpson on each segment of the curve (where T/m is smooth) with 2000 intervals: its
    // error is ~1e-13 of the integral. RK4 at 1 ms ends steps on the knots: ~1e-12.
    const MOMENTUM: Tol = Tol::Rel(1e-8);
    for (name, dry_kg) in [("C6", 0.05), ("H242T", 1.2), ("M1670-BS", 20.0)] {
        let motor = builtin_motor(name).unwrap();
        let spec = MotorSpec::Builtin { name: name.into() };
        let flight = fly(&single(stage(dry_kg, spec), 0.0, 0.0, settings(Integrator::Rk4, 1e-3)));
        let liftoff_s = at(&flight, EventKind::Liftoff).t_s;
        let points = motor.curve.points();
        let expected_s =
            analytic_liftoff_s(&points[1..], dry_kg, motor.total_mass_kg, motor.propellant_mass_kg);
        check(liftoff_s, expected_s, Tol::Abs(EVENT_TIME_S), &format!("{name}: liftoff"));
        let accel =
            |t: f64| motor.curve.thrust_at_n(t) / (dry_kg + motor.mass_kg(t)) - GRAVITY_M_S2;
        let mut v_m_s = 0.0;
        for w in points.windows(2) {
            let (a, b) = (w[0].0.max(liftoff_s), w[1].0);
            if b > a {
                v_m_s += simpson(accel, a, b, 2000);
            }
        }
        let burnout = at(&flight, EventKind::Burnout);
        check(burnout.velocity_m_s, v_m_s, MOMENTUM, &format!("{name}: v_bo"));
    }
}

/// A late, stepped-over-prone curve: nothing until 0.3 s, a 0.1 s ramp to 50 N, 50 N to 1 s,
/// down to 0 at 1.2 s. 0.1 kg of propellant in a 0.2 kg motor.
const LATE_ENG: &str = "LATE 29 100 0 0.1 0.2 Test\r\n0.3 0\r\n0.4 50\r\n1.0 50\r\n1.2 0\r\n";

#[test]
fn motor_late_start_is_not_stepped_over_by_a_big_step() {
    // With dt = 0.5 s a step from 0 to 0.5 s would see the thrust only at its ends: steps end
    // at every knot instead, so liftoff is at the analytic crossing, burnout at the curve's
    // last time, and the apogee close to a 1 ms step. RK4 and Dormand–Prince at 0.5 s are
    // within APOGEE_DT_05 of RK4 at 1 ms (measured 1.1e-5 and 6e-12 for LATE, 1.3e-7 and
    // 7e-12 for the M1670; a skipped start would cost far more). Euler's first-order error at
    // 0.5 s over a ~10 s coast is 8–12 %, so Euler is checked for its events only.
    const APOGEE_DT_05: Tol = Tol::Rel(1e-3);
    let m1670 = builtin_motor("Cesaroni_M1670").unwrap();
    let late_points = [(0.3, 0.0), (0.4, 50.0), (1.0, 50.0), (1.2, 0.0)];
    let cases = [
        ("LATE", eng_motor(LATE_ENG), 0.5, late_points.to_vec(), 0.2, 0.1),
        (
            "M1670",
            MotorSpec::Builtin { name: "Cesaroni_M1670".into() },
            20.0,
            m1670.curve.points()[1..].to_vec(),
            m1670.total_mass_kg,
            m1670.propellant_mass_kg,
        ),
    ];
    for (name, spec, dry_kg, points, loaded_kg, propellant_kg) in cases {
        let liftoff_s = analytic_liftoff_s(&points, dry_kg, loaded_kg, propellant_kg);
        let burn_s = points[points.len() - 1].0;
        let scenario = |integrator| single(stage(dry_kg, spec.clone()), 0.5, 1e-3, integrator);
        let reference = fly(&scenario(settings(Integrator::Rk4, 1e-3)));
        for method in Integrator::ALL {
            let flight = fly(&scenario(settings(method, 0.5)));
            let what = format!("{name} {method:?} dt 0.5");
            let liftoff = at(&flight, EventKind::Liftoff).t_s;
            check(liftoff, liftoff_s, Tol::Abs(EVENT_TIME_S), &format!("{what}: liftoff"));
            let burnout = at(&flight, EventKind::Burnout).t_s;
            assert_close(burnout, burn_s, Tol::Abs(SCHEDULED_TIME_S), &format!("{what}: burnout"));
            let (apogee_m, reference_m) = (flight.summary.apogee_m, reference.summary.apogee_m);
            let what = format!("{what}: apogee");
            if method == Integrator::Euler {
                eprintln!("{what}: {apogee_m:.3} vs {reference_m:.3} m (not checked)");
            } else {
                check(apogee_m, reference_m, APOGEE_DT_05, &what);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Orderings
// ---------------------------------------------------------------------------------------------

fn apogee_m(scenario: &Scenario) -> f64 {
    fly(scenario).summary.apogee_m
}

#[test]
fn ordering_less_drag_goes_higher() {
    let apogees: Vec<f64> = [0.8, 0.4, 0.2, 0.1, 0.0]
        .into_iter()
        .map(|cd| apogee_m(&Scenario { drag: DragModel::Constant { cd }, ..Scenario::default() }))
        .collect();
    eprintln!("report apogee for Cd 0.8, 0.4, 0.2, 0.1, 0: {apogees:?}");
    assert!(apogees.windows(2).all(|w| w[0] < w[1]), "{apogees:?}");
}

#[test]
fn ordering_a_parachute_lands_slower_at_about_its_descent_rate() {
    // Deployed at apogee ~290 m up, the canopy's time constant v_t/g ≈ 0.9 s is far shorter
    // than the ~30 s descent, so the landing speed is the steady rate √(2 m g / (ρ ΣCdA)).
    const STEADY_DESCENT: Tol = Tol::Rel(0.02);
    let free = fly(&small_drag_rocket(settings(Integrator::Rk4, 0.01)));
    let scenario = small_drag_rocket(settings(Integrator::Rk4, 0.01));
    let chuted = fly(&with_chute(scenario, Deployment::Apogee { delay_s: 0.0 }));
    let free_m_s = free.summary.impact_speed_m_s.unwrap();
    let chuted_m_s = chuted.summary.impact_speed_m_s.unwrap();
    let drag_area_m2 = 0.5 * 0.01 + 0.75 * std::f64::consts::PI * 0.3 * 0.3;
    let rate_m_s = (2.0 * 1.0 * GRAVITY_M_S2 / (AIR_DENSITY_KG_M3 * drag_area_m2)).sqrt();
    eprintln!(
        "impact {free_m_s:.4} m/s free, {chuted_m_s:.4} m/s under canopy (rate {rate_m_s:.4})"
    );
    assert!(chuted_m_s < 0.5 * free_m_s, "{chuted_m_s} vs {free_m_s}");
    let summary_rate_m_s = chuted.summary.descent_rate_m_s.unwrap_or(f64::NAN);
    check(summary_rate_m_s, rate_m_s, SAME_MODEL, "summary descent rate");
    check(chuted_m_s, rate_m_s, STEADY_DESCENT, "landing speed vs descent rate");
    assert_eq!(free.summary.descent_rate_m_s, None);
}

#[test]
fn ordering_inverse_square_gravity_goes_higher_than_constant() {
    for cd in [0.0, 0.2] {
        let base = Scenario { drag: DragModel::Constant { cd }, ..Scenario::default() };
        let constant = apogee_m(&base);
        let inverse = apogee_m(&Scenario { gravity: GravityModel::InverseSquare, ..base });
        eprintln!("Cd {cd}: apogee {constant:.3} m constant g, {inverse:.3} m inverse-square");
        assert!(inverse > constant, "Cd {cd}: {inverse} vs {constant}");
    }
}

#[test]
fn ordering_us1976_goes_higher_than_constant_density() {
    let constant = apogee_m(&Scenario::default());
    let us1976 = apogee_m(&Scenario { atmosphere: AtmosphereModel::Us1976, ..Scenario::default() });
    eprintln!("report apogee {constant:.3} m constant air, {us1976:.3} m US1976");
    assert!(us1976 > 2.0 * constant, "{us1976} vs {constant}");
}

#[test]
fn ordering_two_stages_differ_from_one_with_the_same_propellant() {
    // Same 1000 kg, 500 kg of propellant, 20 kN at 5 kg/s: dropping 250 kg of spent structure
    // halfway makes the upper stage's burn more effective (Tsiolkovsky), so it goes higher.
    let integrator = settings(Integrator::Rk4, 0.1);
    for cd in [0.0, 0.2] {
        let one = single(stage(500.0, constant_motor(20e3, 500.0, 5.0)), cd, 0.5, integrator);
        let (one_m, two_m) = (apogee_m(&one), apogee_m(&two_stage(0.0, cd, integrator)));
        eprintln!("Cd {cd}: apogee {one_m:.3} m one stage, {two_m:.3} m two stages");
        assert!(two_m > one_m, "Cd {cd}: {two_m} vs {one_m}");
    }
}
