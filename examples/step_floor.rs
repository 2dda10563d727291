//! The floor under a fine-stepped flight (issue 11): the report's example at dt = 0.001 s
//! integrated by bare loops of the core's arithmetic for its phases (constant air and
//! gravity, constant thrust until the burnout at 100 s and none after it, quadratic drag
//! against the velocity; the same operations in the same order as `Equations::forces` with
//! `ReportLaws` and as the integrators' `advanced` chains), with nothing else: no pad hold,
//! no events located, no peaks followed, no stability checks, no samples formed or stored. It
//! stops at the first step that ends at or below the ground. What the core adds to a flight
//! is the difference between its time and these.
//!
//! A step of RK4 evaluates the acceleration four times, each from the velocity of the stage
//! before (a multiply, a multiply and a subtraction after a multiply and an addition), so a
//! step is a serial chain of about twenty floating-point operations whatever else is saved;
//! Euler's step is one evaluation. Run by `scripts/bench`.
use std::hint::black_box;
use std::io::Write;
use std::time::{Duration, Instant};

/// The report's example (scenarios/report-example.json) and the core's constants
/// (`constants::GRAVITY_M_S2`, `constants::AIR_DENSITY_KG_M3`), read through `black_box` so
/// that the compiler cannot fold them into the loops, which the core's cannot either.
#[derive(Clone, Copy)]
struct Rocket {
    dry_mass_kg: f64,
    fuel_kg: f64,
    thrust_n: f64,
    burn_rate_kg_s: f64,
    /// Cd · A, m².
    drag_area_m2: f64,
    gravity_m_s2: f64,
    air_density_kg_m3: f64,
    dt_s: f64,
}

impl Rocket {
    fn report_example() -> Rocket {
        black_box(Rocket {
            dry_mass_kg: 500.0,
            fuel_kg: 500.0,
            thrust_n: 20_000.0,
            burn_rate_kg_s: 5.0,
            drag_area_m2: 0.2 * 0.5,
            gravity_m_s2: 9.81,
            air_density_kg_m3: 1.225,
            dt_s: 0.001,
        })
    }

    /// The steps of the burn: its 100 s on the grid of dt.
    fn burn_steps(&self) -> u32 {
        (self.fuel_kg / self.burn_rate_kg_s / self.dt_s).round() as u32
    }

    /// The acceleration at `t_s` and `v_m_s` under `thrust_n`, m/s², as `Equations::forces`
    /// forms it (the fuel as `vehicle::fuel_left_kg`).
    #[inline(always)]
    fn acceleration_m_s2(&self, thrust_n: f64, t_s: f64, v_m_s: f64) -> f64 {
        let left_kg = self.fuel_kg - self.burn_rate_kg_s * t_s;
        let fuel_kg = if left_kg > 0.0 { left_kg } else { 0.0 };
        let drag_factor_kg_m = 0.5 * self.air_density_kg_m3 * self.drag_area_m2;
        let mass_kg = self.dry_mass_kg + fuel_kg;
        let weight_n = mass_kg * self.gravity_m_s2;
        let inverse_mass_per_kg = 1.0 / mass_kg;
        let push_m_s2 = (thrust_n - weight_n) * inverse_mass_per_kg;
        push_m_s2 - (drag_factor_kg_m * inverse_mass_per_kg * v_m_s) * v_m_s.abs()
    }
}

/// A method's step: from `(t_s, h_m, v_m_s)` under `thrust_n` to the next `(h_m, v_m_s)`.
type Method = fn(&Rocket, f64, f64, f64, f64) -> (f64, f64);

/// Euler's step.
#[inline(always)]
fn euler_step(r: &Rocket, thrust_n: f64, t_s: f64, h_m: f64, v_m_s: f64) -> (f64, f64) {
    let a_m_s2 = r.acceleration_m_s2(thrust_n, t_s, v_m_s);
    (h_m + r.dt_s * v_m_s, v_m_s + r.dt_s * a_m_s2)
}

/// The classical Runge–Kutta step, with the core's order of operations.
#[inline(always)]
fn rk4_step(r: &Rocket, thrust_n: f64, t_s: f64, h_m: f64, v_m_s: f64) -> (f64, f64) {
    let (dt_s, half_s) = (r.dt_s, 0.5 * r.dt_s);
    let a1 = r.acceleration_m_s2(thrust_n, t_s, v_m_s);
    // The stages' altitudes are not needed: the air and gravity are constant.
    let v2 = v_m_s + half_s * a1;
    let a2 = r.acceleration_m_s2(thrust_n, t_s + half_s, v2);
    let v3 = v_m_s + half_s * a2;
    let a3 = r.acceleration_m_s2(thrust_n, t_s + half_s, v3);
    let v4 = v_m_s + dt_s * a3;
    let a4 = r.acceleration_m_s2(thrust_n, t_s + dt_s, v4);
    let h = h_m + dt_s / 6.0 * v_m_s;
    let (h, v) = (h + dt_s / 3.0 * v2, v_m_s + dt_s / 6.0 * a1);
    let (h, v) = (h + dt_s / 3.0 * v3, v + dt_s / 3.0 * a2);
    let (h, v) = (h + dt_s / 6.0 * v4, v + dt_s / 3.0 * a3);
    (h, v + dt_s / 6.0 * a4)
}

/// Flies the report's example with `step`: the burn, then the coast to the ground. Returns
/// the steps taken and the last altitude.
#[inline(always)]
fn fly(step: Method) -> (u32, f64) {
    let r = Rocket::report_example();
    let (mut h_m, mut v_m_s) = (0.0, 0.0);
    let burn_steps = r.burn_steps();
    for n in 0..burn_steps {
        (h_m, v_m_s) = step(&r, r.thrust_n, f64::from(n) * r.dt_s, h_m, v_m_s);
    }
    let mut steps = burn_steps;
    while h_m > 0.0 {
        (h_m, v_m_s) = step(&r, 0.0, f64::from(steps) * r.dt_s, h_m, v_m_s);
        steps += 1;
    }
    (steps, h_m)
}

/// The median time of `step`'s flight over at least 1.5 s, after a warm-up flight.
fn median_of(step: Method) -> (Duration, u32) {
    let (steps, _) = black_box(fly(step));
    let mut times = Vec::new();
    let started = Instant::now();
    while started.elapsed() < Duration::from_millis(1500) || times.len() < 5 {
        let t0 = Instant::now();
        black_box(fly(step));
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
    let report = |id: &str, name: &str, (median, steps): (Duration, u32)| {
        println!("| {name} | {steps} | {:.3} ms |", median.as_secs_f64() * 1e3);
        note(&format!("bare_{id}_ms_0.001"), median);
    };
    report("rk4", "RK4", median_of(rk4_step));
    report("euler", "Euler", median_of(euler_step));
}
