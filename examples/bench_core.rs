//! Core benchmark: time per simulation of the report's example at dt = 0.1, 0.01, 0.001 s.
//!
//! Run by `scripts/bench` (`cargo run --profile bench-native --example bench_core`), beside the
//! report's own Python algorithm (`scripts/report_algorithm.py`) on the same machine.
use rocket_sim::sim::{simulate, Inputs, Integrator};
use std::time::{Duration, Instant};

/// Runs `simulate` repeatedly for at least this long per case, after one warm-up run.
const MIN_TOTAL: Duration = Duration::from_millis(1500);

fn main() {
    println!("| integrator | dt (s) | samples | median per simulation | runs |");
    println!("|---|---|---|---|---|");
    for integrator in [Integrator::Rk4, Integrator::Euler] {
        for dt_s in [0.1, 0.01, 0.001] {
            let inputs = Inputs { dt_s, integrator, ..Inputs::default() };
            let steps = simulate(&inputs).map(|f| f.samples.len()).unwrap_or(0);
            let mut times = Vec::new();
            let started = Instant::now();
            while started.elapsed() < MIN_TOTAL || times.len() < 5 {
                let t0 = Instant::now();
                let flight = simulate(&inputs).expect("the report's example is valid");
                times.push(t0.elapsed());
                std::hint::black_box(flight);
            }
            times.sort();
            let median = times[times.len() / 2];
            println!(
                "| {} | {dt_s} | {steps} | {:.3} ms | {} |",
                integrator.label(),
                median.as_secs_f64() * 1e3,
                times.len()
            );
        }
    }
}
