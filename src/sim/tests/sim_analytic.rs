//! The simulator against the closed-form solutions of `shared/reference/physics.md` §2.
//!
//! Each flight is compared twice where physics.md quotes a number: with the formula evaluated
//! here (tight: only the integrator's error) and with the quoted digits (loose: the last digit).
//! Drag closed forms need constant mass, so they are compared from a state the flight itself
//! reached: the coast from the burnout state, the fall from the apogee state.

mod common;

use common::scenarios::{at, constant_motor, fly, settings, single, stage, vacuum_rocket_scenario};
use common::*;
use rocket_sim_core::{
    EventKind, Inputs, Integrator, IntegratorSettings, AIR_DENSITY_KG_M3, GRAVITY_M_S2,
};

/// A value physics.md quotes with three decimals is known to half a unit of the last one.
const QUOTED_3_DECIMALS: Tol = Tol::Abs(5e-4);
/// The same for the values quoted with two decimals (the report rocket's apogee).
const QUOTED_2_DECIMALS: Tol = Tol::Abs(5e-3);
/// And for four decimals (t_apex of the coast example).
const QUOTED_4_DECIMALS: Tol = Tol::Abs(5e-5);
/// The simulator locates every event to within this time (its documented event tolerance).
const EVENT_LOCATION_S: f64 = 1e-9;
/// RK4 at dt = 0.01 s on the vacuum burn, which is a quadrature of T/m(t) (RK4 is Simpson's
/// rule there): error ≤ (dt⁴/180) t_b max|f⁗| ≈ 6e-10 m/s, 4e-12 relative; measured 1.5e-13
/// (round-off). Events end steps exactly, so nothing else adds error.
const RK4_VACUUM_FINE: Tol = Tol::Rel(1e-10);
/// RK4 at the report's dt = 0.1 s on the report rocket's 100 s vacuum burn: the same bound is
/// 5e-10 m/s, 3e-13 relative; measured 6e-14. 1e-10 is far below the quoted digits (2e-9).
const RK4_VACUUM_REPORT: Tol = Tol::Rel(1e-10);
/// RK4 with steps that do not divide the 5 s burn, up to dt = 0.3 s: measured 4.6e-8 relative on
/// the apogee at 0.3 s and 1.8e-9 at 0.13 s (ratio 26 ≈ (0.3/0.13)⁴ = 28: integration error, not
/// an event offset). An integrator stepping over burnout would be ~1 % off (physics.md).
const RK4_VACUUM_COARSE: Tol = Tol::Rel(1e-6);
/// Dormand–Prince at the tolerances `simulate` gives it (rtol = atol = 1e-9 per step): the
/// global error may exceed the per-step tolerance as errors accumulate over the ~100 steps;
/// measured 2e-11 to 5e-10 relative on the figures below.
const DOPRI5_DEFAULT_TOLERANCE: Tol = Tol::Rel(1e-8);
/// RK4 at dt = 0.01 s on a drag coast or fall of time scale v_t/g ≈ 5.8 s: (dt · g/v_t)⁴ ≈ 1e-11;
/// measured at most 4e-12 relative on the events and 7e-12 on the samples.
const RK4_DRAG_FINE: Tol = Tol::Rel(1e-9);

/// physics.md's drag rocket: 1 kg dry, Cd 0.5, 0.01 m². A 1 s burn of 0.1 kg at 130 N
/// gives about 100 m/s at burnout, physics.md's v0.
fn small_drag_rocket(dt_s: f64) -> Inputs {
    Inputs {
        initial_mass_kg: 1.1,
        fuel_mass_kg: 0.1,
        thrust_n: 130.0,
        burn_rate_kg_s: 0.1,
        drag_coefficient: 0.5,
        area_m2: 0.01,
        dt_s,
        integrator: Integrator::Rk4,
    }
}

#[test]
fn analytic_oracles_reproduce_physics_md_examples() {
    // Checks the formulas as transcribed in tests/common against the numbers physics.md quotes,
    // so that the comparisons below test the simulator, not a typo.
    let vac = small_vacuum_rocket(0.01, Integrator::Rk4);
    let (v_bo, h_bo) = vacuum_burn(&vac, 5.0);
    assert_close(v_bo, 158.894, QUOTED_3_DECIMALS, "vacuum v_bo");
    assert_close(h_bo, 337.654, QUOTED_3_DECIMALS, "vacuum h_bo");
    let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
    assert_close(apogee_m, 1624.471, QUOTED_3_DECIMALS, "vacuum apogee");
    assert_close(5.0 + v_bo / GRAVITY_M_S2, 21.197, QUOTED_3_DECIMALS, "vacuum t_apogee");

    let report = Inputs { drag_coefficient: 0.0, ..Inputs::default() };
    let (v_bo, h_bo) = vacuum_burn(&report, 100.0);
    assert_close(v_bo, 1791.589, QUOTED_3_DECIMALS, "report v_bo");
    let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
    assert_close(apogee_m, 237_288.99, QUOTED_2_DECIMALS, "report apogee");
    assert_close(100.0 + v_bo / GRAVITY_M_S2, 282.629, QUOTED_3_DECIMALS, "report t_apogee");

    let (m, k) = (1.0, drag_factor_kg_m(&small_drag_rocket(0.01)));
    assert_close(terminal_speed_m_s(m, k), 56.597, QUOTED_3_DECIMALS, "v_t");
    assert_close(coast_height_m(m, k, 100.0), 231.232, QUOTED_3_DECIMALS, "h_max");
    assert_close(coast_time_s(m, k, 100.0), 6.0911, QUOTED_4_DECIMALS, "t_apex");
    assert_close(coast_velocity_m_s(m, k, 100.0, 6.0911), 0.0, Tol::Abs(1e-3), "v(t_apex)");
    assert_close(return_speed_m_s(m, k, 100.0), 49.256, QUOTED_3_DECIMALS, "return speed");
    let h_max = coast_height_m(m, k, 100.0);
    let via_fall = fall_speed_after_drop_m_s(m, k, h_max);
    assert_close(via_fall, 49.256, QUOTED_3_DECIMALS, "return speed via the fall");
    assert_close(fall_speed_m_s(m, k, 10.0), 53.170, QUOTED_3_DECIMALS, "fall v(10 s)");
    assert_close(fall_drop_m(m, k, 10.0), 349.680, QUOTED_3_DECIMALS, "fall drop(10 s)");
    assert_close(fall_time_s(m, k, 349.680), 10.0, Tol::Abs(1e-5), "fall time for the drop");

    let (v_bo, h_bo) = constant_thrust_burn(m, k, 30.0, 3.0);
    assert_close(v_bo, 51.376, QUOTED_3_DECIMALS, "constant-thrust v_bo");
    let apogee_m = h_bo + coast_height_m(m, k, v_bo);
    assert_close(apogee_m, 181.627, QUOTED_3_DECIMALS, "constant-thrust apogee");
}

#[test]
fn analytic_vacuum_small_rocket_burnout_and_apogee() {
    // "Vacuum" either way: no drag coefficient, or no area.
    let no_cd = small_vacuum_rocket(0.01, Integrator::Rk4);
    let no_area = Inputs { drag_coefficient: 0.5, area_m2: 0.0, ..no_cd };
    let cd_only = Inputs { drag_coefficient: 0.0, area_m2: 0.01, ..no_cd };
    for inputs in [no_cd, no_area, cd_only] {
        let flight = landed(&inputs);
        let burnout = event_at(&flight, EventKind::Burnout);
        let apogee = event_at(&flight, EventKind::Apogee);
        let (v_bo, h_bo) = vacuum_burn(&inputs, 5.0);
        let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
        let apogee_s = 5.0 + v_bo / GRAVITY_M_S2;

        assert_eq!(burnout.t_s, 5.0, "burnout at fuel / burn rate");
        assert_close(burnout.velocity_m_s, v_bo, RK4_VACUUM_FINE, "v_bo vs formula");
        assert_close(burnout.altitude_m, h_bo, RK4_VACUUM_FINE, "h_bo vs formula");
        assert_close(apogee.altitude_m, apogee_m, RK4_VACUUM_FINE, "apogee vs formula");
        assert_close(apogee.t_s, apogee_s, RK4_VACUUM_FINE, "t_apogee vs formula");
        assert_close(burnout.velocity_m_s, 158.894, QUOTED_3_DECIMALS, "v_bo vs physics.md");
        assert_close(burnout.altitude_m, 337.654, QUOTED_3_DECIMALS, "h_bo vs physics.md");
        assert_close(apogee.altitude_m, 1624.471, QUOTED_3_DECIMALS, "apogee vs physics.md");
        assert_close(apogee.t_s, 21.197, QUOTED_3_DECIMALS, "t_apogee vs physics.md");
        assert_close(flight.summary.apogee_m, apogee_m, RK4_VACUUM_FINE, "summary apogee");
    }
}

#[test]
fn analytic_vacuum_small_rocket_trajectory() {
    // Every sample, not only the events: the powered samples follow v(t), h(t) of the burn, the
    // coast samples the parabola from the flight's own burnout state.
    let inputs = small_vacuum_rocket(0.01, Integrator::Rk4);
    let flight = landed(&inputs);
    let burnout = event_at(&flight, EventKind::Burnout);
    for sample in &flight.samples {
        let t = sample.t_s;
        let (v, h) = if t < burnout.t_s {
            vacuum_burn(&inputs, t)
        } else {
            let tau = t - burnout.t_s;
            let v = burnout.velocity_m_s - GRAVITY_M_S2 * tau;
            (v, burnout.altitude_m + burnout.velocity_m_s * tau - 0.5 * GRAVITY_M_S2 * tau * tau)
        };
        let what = format!("t = {t} s");
        // The errors scale with the flight (~200 m/s, ~2000 m), not with the value near v = 0 or
        // h = 0. An event sample may sit up to EVENT_LOCATION_S from the oracle's root, where
        // the oracle has moved by |v| · EVENT_LOCATION_S (the landing: ~2e-7 m).
        let v_tol = Tol::Abs(RK4_VACUUM_FINE.bound(200.0) + GRAVITY_M_S2 * EVENT_LOCATION_S);
        let h_tol = Tol::Abs(RK4_VACUUM_FINE.bound(2000.0) + v.abs() * EVENT_LOCATION_S);
        assert_close(sample.velocity_m_s, v, v_tol, &format!("{what}: velocity"));
        assert_close(sample.altitude_m, h, h_tol, &format!("{what}: altitude"));
        let mass_kg = if t < burnout.t_s { 1.0 - 0.1 * t } else { 0.5 };
        assert_close(sample.mass_kg, mass_kg, Tol::Rel(1e-12), &format!("{what}: mass"));
    }
}

#[test]
fn analytic_vacuum_report_rocket() {
    // physics.md: the report example with no drag, at the report's own dt = 0.1 s.
    let inputs = Inputs { drag_coefficient: 0.0, ..Inputs::default() };
    let flight = landed(&inputs);
    let burnout = event_at(&flight, EventKind::Burnout);
    let apogee = event_at(&flight, EventKind::Apogee);
    let (v_bo, h_bo) = vacuum_burn(&inputs, 100.0);
    let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
    let apogee_s = 100.0 + v_bo / GRAVITY_M_S2;

    assert_eq!(burnout.t_s, 100.0, "burnout at fuel / burn rate");
    assert_close(burnout.velocity_m_s, v_bo, RK4_VACUUM_REPORT, "v_bo vs formula");
    assert_close(burnout.altitude_m, h_bo, RK4_VACUUM_REPORT, "h_bo vs formula");
    assert_close(apogee.altitude_m, apogee_m, RK4_VACUUM_REPORT, "apogee vs formula");
    assert_close(apogee.t_s, apogee_s, RK4_VACUUM_REPORT, "t_apogee vs formula");
    assert_close(burnout.velocity_m_s, 1791.589, QUOTED_3_DECIMALS, "v_bo vs physics.md");
    assert_close(apogee.altitude_m, 237_288.99, QUOTED_2_DECIMALS, "apogee vs physics.md");
    assert_close(apogee.t_s, 282.629, QUOTED_3_DECIMALS, "t_apogee vs physics.md");
    // The fall is ballistic too and RK4 is exact on it: from rest at the apogee the ground is
    // √(2 h / g) away. Only the location of the two events (each to EVENT_LOCATION_S) and the
    // round-off of t over ~2 900 steps (~1e-10 s) separate the flight from the formula.
    let landing = event_at(&flight, EventKind::Landing);
    let fall_s = (2.0 * apogee.altitude_m / GRAVITY_M_S2).sqrt();
    let time_tol = Tol::Abs(3.0 * EVENT_LOCATION_S);
    assert_close(landing.t_s, apogee.t_s + fall_s, time_tol, "landing time");
    let impact = GRAVITY_M_S2 * fall_s;
    let speed_tol = Tol::Abs(GRAVITY_M_S2 * 3.0 * EVENT_LOCATION_S);
    assert_close(-landing.velocity_m_s, impact, speed_tol, "impact speed");
}

#[test]
fn analytic_vacuum_burnout_located_when_dt_does_not_divide_burn() {
    // physics.md: a step straddling burnout puts the apogee ~1 % high (1640.7 m at dt = 0.1 s).
    // With burnout located, steps that do not divide the 5 s burn stay at RK4 accuracy.
    for dt_s in [0.3, 0.07, 0.13, 0.011] {
        let inputs = small_vacuum_rocket(dt_s, Integrator::Rk4);
        let flight = landed(&inputs);
        let (v_bo, h_bo) = vacuum_burn(&inputs, 5.0);
        let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
        let burnout = event_at(&flight, EventKind::Burnout);
        assert_eq!(burnout.t_s, 5.0, "dt {dt_s}: burnout time");
        let apogee = event_at(&flight, EventKind::Apogee);
        let what = format!("dt {dt_s}: apogee");
        assert_close(apogee.altitude_m, apogee_m, RK4_VACUUM_COARSE, &what);
    }
}

#[test]
fn analytic_drag_coast_from_burnout_state() {
    // After burnout the mass is the dry mass: the coast is physics.md's "quadratic-drag coast
    // from upward speed v0", started from the burnout state the simulator itself reached, for
    // each method at the step (or tolerance) that meets its bound.
    let methods = [
        (Integrator::Euler, 1e-4, EULER_DRAG_DT_1E4),
        (Integrator::Rk4, 0.01, RK4_DRAG_FINE),
        (Integrator::Dopri5, 0.01, DOPRI5_DEFAULT_TOLERANCE),
    ];
    for (integrator, dt_s, tol) in methods {
        let inputs = Inputs { integrator, ..small_drag_rocket(dt_s) };
        let flight = landed(&inputs);
        let (m, k) = (inputs.dry_mass_kg(), drag_factor_kg_m(&inputs));
        let burnout = event_at(&flight, EventKind::Burnout);
        let apogee = event_at(&flight, EventKind::Apogee);
        let v0 = burnout.velocity_m_s;
        assert!((90.0..110.0).contains(&v0), "v0 = {v0} m/s should be near physics.md's 100 m/s");

        let what = format!("{integrator:?}");
        let rise_m = coast_height_m(m, k, v0);
        let rise_s = coast_time_s(m, k, v0);
        assert_close(apogee.altitude_m - burnout.altitude_m, rise_m, tol, &format!("{what} h_max"));
        assert_close(apogee.t_s - burnout.t_s, rise_s, tol, &format!("{what} t_apex"));
        for sample in flight.samples.iter().filter(|s| s.t_s > burnout.t_s && s.t_s < apogee.t_s) {
            let v = coast_velocity_m_s(m, k, v0, sample.t_s - burnout.t_s);
            let at = format!("{what} coast velocity at t = {} s", sample.t_s);
            assert_close(sample.velocity_m_s, v, Tol::Abs(tol.bound(v0)), &at);
        }
    }
}

#[test]
fn analytic_drag_fall_from_apogee() {
    // From the apogee the rocket falls from rest: v = −v_t tanh(g τ/v_t) and the drop is
    // (v_t²/g) ln cosh(g τ/v_t), τ the time since apogee; it lands after falling the apogee
    // height, at v_t √(1 − exp(−2 g H/v_t²)) (physics.md's return speed, for H = h_max).
    let inputs = small_drag_rocket(0.01);
    let flight = landed(&inputs);
    let (m, k) = (inputs.dry_mass_kg(), drag_factor_kg_m(&inputs));
    let apogee = event_at(&flight, EventKind::Apogee);
    let landing = event_at(&flight, EventKind::Landing);
    let v_t = terminal_speed_m_s(m, k);
    for sample in flight.samples.iter().filter(|s| s.t_s > apogee.t_s) {
        let tau = sample.t_s - apogee.t_s;
        let what = format!("fall at τ = {tau:.4} s");
        // The fall's clock starts at the located apogee, up to EVENT_LOCATION_S from the root:
        // the oracle moves by g · EVENT_LOCATION_S in speed and v_t · EVENT_LOCATION_S in drop.
        let speed_tol = Tol::Abs(RK4_DRAG_FINE.bound(v_t) + GRAVITY_M_S2 * EVENT_LOCATION_S);
        let speed = fall_speed_m_s(m, k, tau);
        assert_close(-sample.velocity_m_s, speed, speed_tol, &format!("{what}: speed"));
        let drop_tol = Tol::Abs(RK4_DRAG_FINE.bound(apogee.altitude_m) + v_t * EVENT_LOCATION_S);
        let drop_m = fall_drop_m(m, k, tau);
        let actual_drop_m = apogee.altitude_m - sample.altitude_m;
        assert_close(actual_drop_m, drop_m, drop_tol, &format!("{what}: drop"));
    }
    let fall_s = fall_time_s(m, k, apogee.altitude_m);
    assert_close(landing.t_s - apogee.t_s, fall_s, RK4_DRAG_FINE, "fall time");
    let impact = fall_speed_after_drop_m_s(m, k, apogee.altitude_m);
    assert_close(-landing.velocity_m_s, impact, RK4_DRAG_FINE, "impact speed");
    assert!(impact < v_t, "a fall from rest stays below the terminal speed");
}

#[test]
fn analytic_constant_thrust_with_drag() {
    // physics.md's constant-mass burn (1 kg, 30 N, 3 s, Cd 0.5, 0.01 m²) cannot be entered as
    // such: burning always loses mass. A burn rate of 2⁻³⁰ kg/s (1e-9) with 3 · 2⁻³⁰ kg of fuel
    // burns exactly 3 s and changes the mass by 2.8e-9 of itself. The true solution lies between
    // the constant-mass solutions at the initial and at the dry mass (a heavier rocket is
    // slower at every instant); that bracket, ~1e-9 relative wide, is the tolerance, plus RK4.
    // RK4 error, relative: 4.5e-9 measured at dt = 0.1 s (the flight falls outside the bracket
    // there), so ~5e-13 at dt = 0.01 s; at 0.01 s the flight sits 0.52 (v) and 0.32 (h) of the
    // way across the bracket.
    const RK4_ON_BURN: f64 = 1e-11;
    let burn_rate_kg_s = 2f64.powi(-30);
    let fuel_kg = 3.0 * burn_rate_kg_s;
    let inputs = Inputs {
        initial_mass_kg: 1.0 + fuel_kg,
        fuel_mass_kg: fuel_kg,
        thrust_n: 30.0,
        burn_rate_kg_s,
        drag_coefficient: 0.5,
        area_m2: 0.01,
        dt_s: 0.01,
        integrator: Integrator::Rk4,
    };
    assert_eq!(inputs.dry_mass_kg(), 1.0);
    assert_eq!(inputs.fuel_mass_kg / inputs.burn_rate_kg_s, 3.0);
    let flight = landed(&inputs);
    let k = drag_factor_kg_m(&inputs);
    let burnout = event_at(&flight, EventKind::Burnout);
    let apogee = event_at(&flight, EventKind::Apogee);
    assert_eq!(burnout.t_s, 3.0);

    let heavy = constant_thrust_burn(inputs.initial_mass_kg, k, 30.0, 3.0);
    let light = constant_thrust_burn(1.0, k, 30.0, 3.0);
    let apogee_of = |(v, h): (f64, f64)| h + coast_height_m(1.0, k, v);
    let brackets = [
        ("v_bo", burnout.velocity_m_s, heavy.0, light.0),
        ("h_bo", burnout.altitude_m, heavy.1, light.1),
        ("apogee", apogee.altitude_m, apogee_of(heavy), apogee_of(light)),
    ];
    for (what, actual, low, high) in brackets {
        let slack = RK4_ON_BURN * high;
        assert!(
            low - slack <= actual && actual <= high + slack,
            "{what}: {actual} outside [{low}, {high}] ± {slack:e}"
        );
        assert!((high - low) / high < 1e-8, "{what}: bracket {low}..{high} is not tight");
    }
    assert_close(burnout.velocity_m_s, 51.376, QUOTED_3_DECIMALS, "v_bo vs physics.md");
    assert_close(apogee.altitude_m, 181.627, QUOTED_3_DECIMALS, "apogee vs physics.md");
}

#[test]
fn analytic_dopri5_meets_its_tolerance() {
    // The adaptive method chooses its own steps; dt only spaces the output samples, so the
    // events must not depend on it. Vacuum: the formulas; drag: the coast from the burnout
    // state and the fall from the apogee state, as above.
    let mut apogees_m = Vec::new();
    for dt_s in [0.01, 0.1, 1.0] {
        let inputs = small_vacuum_rocket(dt_s, Integrator::Dopri5);
        let flight = landed(&inputs);
        let (v_bo, h_bo) = vacuum_burn(&inputs, 5.0);
        let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
        let burnout = event_at(&flight, EventKind::Burnout);
        let apogee = event_at(&flight, EventKind::Apogee);
        let what = format!("Dopri5 dt {dt_s}");
        assert_eq!(burnout.t_s, 5.0, "{what}: burnout time");
        let tol = DOPRI5_DEFAULT_TOLERANCE;
        assert_close(burnout.velocity_m_s, v_bo, tol, &format!("{what}: v_bo"));
        assert_close(burnout.altitude_m, h_bo, tol, &format!("{what}: h_bo"));
        assert_close(apogee.altitude_m, apogee_m, tol, &format!("{what}: apogee"));
        apogees_m.push(apogee.altitude_m);
    }
    for apogee_m in &apogees_m {
        assert_close(*apogee_m, apogees_m[0], Tol::Rel(1e-12), "Dopri5 apogee for any dt");
    }

    let inputs = Inputs { integrator: Integrator::Dopri5, ..small_drag_rocket(0.1) };
    let flight = landed(&inputs);
    let (m, k) = (inputs.dry_mass_kg(), drag_factor_kg_m(&inputs));
    let burnout = event_at(&flight, EventKind::Burnout);
    let apogee = event_at(&flight, EventKind::Apogee);
    let landing = event_at(&flight, EventKind::Landing);
    let tol = DOPRI5_DEFAULT_TOLERANCE;
    let rise_m = coast_height_m(m, k, burnout.velocity_m_s);
    assert_close(apogee.altitude_m - burnout.altitude_m, rise_m, tol, "Dopri5 h_max");
    let rise_s = coast_time_s(m, k, burnout.velocity_m_s);
    assert_close(apogee.t_s - burnout.t_s, rise_s, tol, "Dopri5 t_apex");
    let fall_s = fall_time_s(m, k, apogee.altitude_m);
    assert_close(landing.t_s - apogee.t_s, fall_s, tol, "Dopri5 fall time");
    let impact = fall_speed_after_drop_m_s(m, k, apogee.altitude_m);
    assert_close(-landing.velocity_m_s, impact, tol, "Dopri5 impact speed");
}

// Closed forms through `simulate_scenario`, every method.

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

/// Euler at dt = 1e-4 s on a drag coast of time scale v_t / g ≈ 5.8 s: first order, error ~ dt g / v_t ≈ 2e-5.
const EULER_DRAG_DT_1E4: Tol = Tol::Rel(2e-4);

/// A scheduled event (burnout, staging, timed deployment) ends a step exactly; only the
/// rounding of a sum of a few times separates it from the exact value.
const SCHEDULED_TIME_S: f64 = 1e-12;

/// The three methods at the settings each needs to meet its tolerance here.
fn every_method() -> [(IntegratorSettings, Tol); 3] {
    [
        (settings(Integrator::Euler, 1e-4), EULER_VACUUM_DT_1E4),
        (settings(Integrator::Rk4, 0.01), RK4_VACUUM),
        (settings(Integrator::Dopri5, 0.01), DOPRI5_VACUUM),
    ]
}

#[test]
fn analytic_vacuum_apogee_every_integrator() {
    let (v_bo, h_bo) = vacuum_burn_from_rest(1.0, 30.0, 0.1, 5.0);
    let apogee_m = h_bo + v_bo * v_bo / (2.0 * GRAVITY_M_S2);
    let apogee_s = 5.0 + v_bo / GRAVITY_M_S2;
    assert_close(apogee_m, 1624.471, Tol::Abs(5e-4), "closed form vs physics.md");
    for (integrator, tol) in every_method() {
        let flight = fly(&vacuum_rocket_scenario(integrator));
        let what = format!("{:?}", integrator.method);
        let apogee = at(&flight, EventKind::Apogee);
        assert_close(flight.summary.apogee_m, apogee_m, tol, &format!("{what} apogee"));
        assert_close(apogee.t_s, apogee_s, tol, &format!("{what} apogee time"));
        assert_eq!(at(&flight, EventKind::Burnout).t_s, 5.0, "{what}: burnout = fuel / rate");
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
        (settings(Integrator::Rk4, 0.01), RK4_DRAG_FINE),
        (settings(Integrator::Dopri5, 0.01), RK4_DRAG_FINE),
    ];
    for (integrator, tol) in methods {
        let flight = fly(&single(stage(mass_kg, motor.clone()), 0.5, 0.01, integrator));
        let what = format!("{:?}", integrator.method);
        let burnout = at(&flight, EventKind::Burnout);
        assert_close(
            burnout.t_s,
            burn_s,
            Tol::Abs(SCHEDULED_TIME_S),
            &format!("{what} burnout time"),
        );
        assert_close(burnout.velocity_m_s, v_bo, tol, &format!("{what} v_bo"));
        assert_close(burnout.altitude_m, h_bo, tol, &format!("{what} h_bo"));
        assert_close(flight.summary.apogee_m, apogee_m, tol, &format!("{what} apogee"));
    }
}
