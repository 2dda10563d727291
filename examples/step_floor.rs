//! The floor under a fine-stepped flight (issue 11): the report's example at dt = 0.001 s
//! integrated by bare loops of the same equations as the core's (constant air and gravity,
//! constant thrust while fuel lasts, quadratic drag against the velocity), with nothing else:
//! no pad hold, no events located, no peaks followed, no samples stored. It stops at the
//! first step that ends below the ground. What the core adds to a flight is the difference
//! between its time and these.
//!
//! A step of RK4 evaluates the acceleration four times, each from the velocity of the stage
//! before (a multiply, a multiply and a subtraction after a multiply and an addition), so a
//! step is a serial chain of about twenty floating-point operations whatever else is saved;
//! Euler's step is one evaluation. Run by `scripts/bench`.
use std::hint::black_box;
use std::io::Write;
use std::time::{Duration, Instant};

/// The report's example (scenarios/report-example.json) in the core's constants.
const DRY_MASS_KG: f64 = 500.0;
const FUEL_KG: f64 = 500.0;
const THRUST_N: f64 = 20_000.0;
const BURN_RATE_KG_S: f64 = 5.0;
const DRAG_AREA_M2: f64 = 0.2 * 0.5;
/// `constants::GRAVITY_M_S2` and `constants::AIR_DENSITY_KG_M3`.
const GRAVITY_M_S2: f64 = 9.81;
const AIR_DENSITY_KG_M3: f64 = 1.225;
const DT_S: f64 = 0.001;

/// The acceleration at `t_s` and velocity `v`, m/s², as `Equations::forces` forms it.
#[inline(always)]
fn acceleration_m_s2(t_s: f64, v: f64) -> f64 {
    let fuel_kg = (FUEL_KG - BURN_RATE_KG_S * t_s).max(0.0);
    let thrust_n = if fuel_kg > 0.0 { THRUST_N } else { 0.0 };
    let mass_kg = DRY_MASS_KG + fuel_kg;
    let inverse_mass_per_kg = 1.0 / mass_kg;
    let drag_factor_kg_m = 0.5 * AIR_DENSITY_KG_M3 * DRAG_AREA_M2;
    let push_m_s2 = (thrust_n - mass_kg * GRAVITY_M_S2) * inverse_mass_per_kg;
    push_m_s2 - (drag_factor_kg_m * inverse_mass_per_kg * v) * v.abs()
}

/// Flies with Euler's method; returns the steps and the last altitude.
fn euler() -> (u32, f64) {
    let (mut t_s, mut h, mut v, mut steps) = (0.0, 0.0, 0.0, 0);
    loop {
        let a = acceleration_m_s2(t_s, v);
        (h, v) = (h + DT_S * v, v + DT_S * a);
        steps += 1;
        t_s = f64::from(steps) * DT_S;
        if h < 0.0 && steps > 1 {
            return (steps, h);
        }
    }
}

/// Flies with the classical Runge–Kutta method; returns the steps and the last altitude.
fn rk4() -> (u32, f64) {
    let (mut t_s, mut h, mut v, mut steps) = (0.0, 0.0, 0.0, 0);
    let half_s = 0.5 * DT_S;
    loop {
        let a1 = acceleration_m_s2(t_s, v);
        let v2 = v + half_s * a1;
        let a2 = acceleration_m_s2(t_s + half_s, v2);
        let v3 = v + half_s * a2;
        let a3 = acceleration_m_s2(t_s + half_s, v3);
        let v4 = v + DT_S * a3;
        let a4 = acceleration_m_s2(t_s + DT_S, v4);
        h += DT_S / 6.0 * v + DT_S / 3.0 * v2 + DT_S / 3.0 * v3 + DT_S / 6.0 * v4;
        v += DT_S / 6.0 * a1 + DT_S / 3.0 * a2 + DT_S / 3.0 * a3 + DT_S / 6.0 * a4;
        steps += 1;
        t_s = f64::from(steps) * DT_S;
        if h < 0.0 && steps > 1 {
            return (steps, h);
        }
    }
}

/// The median time of `run` over at least 1.5 s, after a warm-up run.
fn median_of(run: fn() -> (u32, f64)) -> (Duration, u32) {
    let (steps, _) = black_box(run());
    let mut times = Vec::new();
    let started = Instant::now();
    while started.elapsed() < Duration::from_millis(1500) || times.len() < 5 {
        let t0 = Instant::now();
        black_box(run());
        times.push(t0.elapsed());
    }
    times.sort();
    (times[times.len() / 2], steps)
}

/// Appends `key=value` to the file named by `BENCH_SUMMARY`, if any (`scripts/bench`'s
/// summary table).
fn note(key: &str, value: Duration) {
    let Some(path) = std::env::var_os("BENCH_SUMMARY") else { return };
    let mut file = std::fs::OpenOptions::new().append(true).create(true).open(path).unwrap();
    writeln!(file, "{key}={}", value.as_secs_f64() * 1e3).unwrap();
}

fn main() {
    println!("| bare loop, report's example, dt 0.001 s | steps | median per flight |");
    println!("|---|---|---|");
    for (id, name, run) in [("rk4", "RK4", rk4 as fn() -> (u32, f64)), ("euler", "Euler", euler)] {
        let (median, steps) = median_of(run);
        println!("| {name} | {steps} | {:.3} ms |", median.as_secs_f64() * 1e3);
        note(&format!("bare_{id}_ms_0.001"), median);
    }
}
