//! The core's U.S. Standard Atmosphere 1976 (physics.md §3) against the standard's tables, and
//! a flight through it: Mach number and dynamic pressure follow the standard, and the report's
//! rocket stays finite far above 86 km.
//!
//! Test names: `us1976_*` (the standard's tables).

mod common;

use common::scenarios::*;
use common::{assert_close, Tol};
use rocket_sim_core::atmosphere::AtmosphereModel;
use rocket_sim_core::{Flight, Scenario};

/// physics.md §3 prints base pressures to 7 digits and R = 287.053 (the core uses the
/// unrounded R*/M0 = 287.0531): up to ~4e-7 relative in ρ and 1.25e-7 in a (measured
/// 4.5e-7 at worst). 2e-6 covers both; a wrong layer or lapse rate is off by percents.
const US1976_TABLE: Tol = Tol::Rel(2e-6);

/// A value the core reports against the same value recomputed from its own model: round-off.
const SAME_MODEL: Tol = Tol::Rel(1e-12);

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
        assert_close(air.density_kg_m3, rho, US1976_TABLE, &format!("rho at {z_m} m"));
        assert_close(air.speed_of_sound_m_s, a, US1976_TABLE, &format!("a at {z_m} m"));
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
