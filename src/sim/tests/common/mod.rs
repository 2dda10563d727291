//! Helpers shared by the integration tests of the simulation core: a tolerance comparison and
//! the closed-form oracles of `shared/reference/physics.md` §2, written once so that every test
//! file evaluates the same formulas.
//!
//! Notation as in physics.md: k = ½ ρ Cd A (kg/m), v_t = √(m g / k), v_e = T / ṁ.

// Each test crate includes this module and uses only part of it.
#![allow(dead_code)]

pub mod scenarios;
#[cfg(not(target_arch = "wasm32"))]
pub mod strategies;

use rocket_sim_core::recovery::{Deployment, Parachute};
use rocket_sim_core::{
    simulate, EventKind, Flight, Inputs, Integrator, MotorSpec, Outcome, Sample, Scenario, Stage,
    AIR_DENSITY_KG_M3, GRAVITY_M_S2,
};

/// physics.md's small vacuum rocket: dry 0.5 kg + fuel 0.5 kg, 30 N, 0.1 kg/s (5 s burn).
pub fn small_vacuum_rocket(dt_s: f64, integrator: Integrator) -> Inputs {
    Inputs {
        initial_mass_kg: 1.0,
        fuel_mass_kg: 0.5,
        thrust_n: 30.0,
        burn_rate_kg_s: 0.1,
        drag_coefficient: 0.0,
        area_m2: 0.0,
        dt_s,
        integrator,
    }
}

/// A scenario with a number in every member the page has a control for: the report's rocket
/// with a second stage on a constant motor (100 kg, 50 kg of fuel) and a 20 m parachute.
pub fn full_scenario() -> Scenario {
    let mut scenario = Scenario::default();
    let upper = Stage {
        dry_mass_kg: 100.0,
        motor: MotorSpec::Constant { thrust_n: 5000.0, fuel_mass_kg: 50.0, burn_rate_kg_s: 1.0 },
        ignition_delay_s: 1.0,
    };
    scenario.stages.push(upper);
    let deploy = Deployment::Apogee { delay_s: 1.0 };
    scenario.parachute = Some(Parachute { cd: 0.75, diameter_m: 20.0, deploy });
    scenario
}

/// The flight of `inputs`, which must be valid and land.
#[track_caller]
pub fn landed(inputs: &Inputs) -> Flight {
    let flight = simulate(inputs).expect("valid inputs");
    assert_eq!(flight.outcome, Outcome::Landed, "{}", flight.outcome);
    flight
}

/// How far `actual` may be from `expected`.
#[derive(Clone, Copy, Debug)]
pub enum Tol {
    /// |actual − expected| ≤ tol · |expected|.
    Rel(f64),
    /// |actual − expected| ≤ tol, in the quantity's own unit.
    Abs(f64),
}

impl Tol {
    /// The largest accepted |actual − expected|.
    pub fn bound(self, expected: f64) -> f64 {
        match self {
            Tol::Rel(rel) => rel * expected.abs(),
            Tol::Abs(abs) => abs,
        }
    }
}

/// Panics (at the caller's line) unless `actual` is within `tol` of `expected`; NaN never is.
/// Returns the absolute error so tests can report it.
#[track_caller]
pub fn assert_close(actual: f64, expected: f64, tol: Tol, what: &str) -> f64 {
    let error = (actual - expected).abs();
    let bound = tol.bound(expected);
    assert!(
        error <= bound,
        "{what}: got {actual:.12e}, expected {expected:.12e}; error {error:.3e} exceeds {tol:?} \
         (bound {bound:.3e})"
    );
    error
}

/// The sample recorded at the first event of `kind`; panics if the flight has none.
#[track_caller]
pub fn event_at(flight: &Flight, kind: EventKind) -> Sample {
    match flight.event(kind) {
        Some(event) => event.at,
        None => panic!("no {kind:?} event; outcome: {}", flight.outcome),
    }
}

/// ½ ρ Cd A of `inputs`, kg/m.
pub fn drag_factor_kg_m(inputs: &Inputs) -> f64 {
    0.5 * AIR_DENSITY_KG_M3 * inputs.drag_coefficient * inputs.area_m2
}

/// Terminal speed √(m g / k), m/s.
pub fn terminal_speed_m_s(mass_kg: f64, k_kg_m: f64) -> f64 {
    (mass_kg * GRAVITY_M_S2 / k_kg_m).sqrt()
}

/// Vacuum powered flight from rest on the pad: (velocity m/s, altitude m) at `t_s` into the burn,
/// v = v_e ln(m0/m) − g t and h = v_e [t + (m/ṁ) ln(m/m0)] − g t²/2, with v_e = T/ṁ and
/// m = m0 − ṁ t.
pub fn vacuum_burn_from_rest(m0_kg: f64, thrust_n: f64, mdot_kg_s: f64, t_s: f64) -> (f64, f64) {
    let (v_e, m) = (thrust_n / mdot_kg_s, m0_kg - mdot_kg_s * t_s);
    let v = v_e * (m0_kg / m).ln() - GRAVITY_M_S2 * t_s;
    let h = v_e * (t_s + m / mdot_kg_s * (m / m0_kg).ln()) - 0.5 * GRAVITY_M_S2 * t_s * t_s;
    (v, h)
}

/// [`vacuum_burn_from_rest`] for the report's inputs.
pub fn vacuum_burn(inputs: &Inputs, t_s: f64) -> (f64, f64) {
    vacuum_burn_from_rest(inputs.initial_mass_kg, inputs.thrust_n, inputs.burn_rate_kg_s, t_s)
}

/// Height gained coasting up with quadratic drag from `v0_m_s`: (m/2k) ln(1 + k v0²/(m g)).
pub fn coast_height_m(mass_kg: f64, k_kg_m: f64, v0_m_s: f64) -> f64 {
    mass_kg / (2.0 * k_kg_m) * (k_kg_m * v0_m_s * v0_m_s / (mass_kg * GRAVITY_M_S2)).ln_1p()
}

/// Time to the apex of that coast: (v_t/g) arctan(v0/v_t).
pub fn coast_time_s(mass_kg: f64, k_kg_m: f64, v0_m_s: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v_t / GRAVITY_M_S2 * (v0_m_s / v_t).atan()
}

/// Upward velocity `t_s` into that coast. From dv/dt = −g (1 + v²/v_t²):
/// arctan(v/v_t) = arctan(v0/v_t) − g t/v_t, whose zero is [`coast_time_s`].
pub fn coast_velocity_m_s(mass_kg: f64, k_kg_m: f64, v0_m_s: f64, t_s: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v_t * ((v0_m_s / v_t).atan() - GRAVITY_M_S2 * t_s / v_t).tan()
}

/// Speed on return to the coast's start height: v0 v_t / √(v0² + v_t²).
pub fn return_speed_m_s(mass_kg: f64, k_kg_m: f64, v0_m_s: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v0_m_s * v_t / (v0_m_s * v0_m_s + v_t * v_t).sqrt()
}

/// Speed `t_s` into a fall from rest with quadratic drag: v_t tanh(g t / v_t).
pub fn fall_speed_m_s(mass_kg: f64, k_kg_m: f64, t_s: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v_t * (GRAVITY_M_S2 * t_s / v_t).tanh()
}

/// Distance fallen from rest in `t_s`: (v_t²/g) ln cosh(g t / v_t).
pub fn fall_drop_m(mass_kg: f64, k_kg_m: f64, t_s: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v_t * v_t / GRAVITY_M_S2 * (GRAVITY_M_S2 * t_s / v_t).cosh().ln()
}

/// Time to fall `drop_m` from rest: the inverse of [`fall_drop_m`],
/// (v_t/g) arcosh(exp(g H / v_t²)).
pub fn fall_time_s(mass_kg: f64, k_kg_m: f64, drop_m: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v_t / GRAVITY_M_S2 * (GRAVITY_M_S2 * drop_m / (v_t * v_t)).exp().acosh()
}

/// Speed after falling `drop_m` from rest: v_t √(1 − exp(−2 g H / v_t²)) (from v dv/dH =
/// g (1 − v²/v_t²); at H = [`coast_height_m`] it is [`return_speed_m_s`]).
pub fn fall_speed_after_drop_m_s(mass_kg: f64, k_kg_m: f64, drop_m: f64) -> f64 {
    let v_t = terminal_speed_m_s(mass_kg, k_kg_m);
    v_t * (-(-2.0 * GRAVITY_M_S2 * drop_m / (v_t * v_t)).exp_m1()).sqrt()
}

/// Constant thrust, constant mass, with drag, from rest: (burnout velocity m/s, burnout
/// altitude m) after `burn_s`: q = √((T − m g)/k), v = q tanh(k q t / m),
/// h = (m/2k) ln((T − m g)/(T − m g − k v²)).
pub fn constant_thrust_burn(mass_kg: f64, k_kg_m: f64, thrust_n: f64, burn_s: f64) -> (f64, f64) {
    let excess_n = thrust_n - mass_kg * GRAVITY_M_S2;
    let q = (excess_n / k_kg_m).sqrt();
    let v = q * (k_kg_m * q * burn_s / mass_kg).tanh();
    let h = mass_kg / (2.0 * k_kg_m) * (excess_n / (excess_n - k_kg_m * v * v)).ln();
    (v, h)
}
