//! Core benchmarks, run by `scripts/bench`:
//! 1. time per simulation of the report's example at dt = 0.1, 0.01, 0.001 s (every sample
//!    kept, as the CLI does), beside the report's own Python algorithm, and the CLI's CSV of
//!    every sample written to memory;
//! 2. Dormand–Prince against RK4 at equal accuracy: apogee and impact-speed errors against a
//!    tight reference, and the time each takes.
use rocket_sim::sim::{simulate_scenario, Flight, Integrator, Scenario, Units};
use std::io::Write;
use std::time::{Duration, Instant};

/// Runs a case repeatedly for at least this long, after one warm-up run.
const MIN_TOTAL: Duration = Duration::from_millis(1500);

fn scenario(method: Integrator, dt_s: f64, tolerance: f64) -> Scenario {
    let mut scenario = Scenario::default();
    scenario.integrator.method = method;
    scenario.integrator.dt_s = dt_s;
    (scenario.integrator.rtol, scenario.integrator.atol) = (tolerance, tolerance);
    scenario
}

/// The median time of one simulation, and the flight.
fn time(scenario: &Scenario) -> (Duration, Flight) {
    let flight = simulate_scenario(scenario).expect("valid scenario");
    let median = median_of(|| {
        std::hint::black_box(simulate_scenario(scenario).expect("valid scenario"));
    });
    (median, flight)
}

/// The median time of `run`, repeated for at least [`MIN_TOTAL`] after a warm-up.
fn median_of(mut run: impl FnMut()) -> Duration {
    run();
    let mut times = Vec::new();
    let started = Instant::now();
    while started.elapsed() < MIN_TOTAL || times.len() < 5 {
        let t0 = Instant::now();
        run();
        times.push(t0.elapsed());
    }
    times.sort();
    times[times.len() / 2]
}

/// Appends `key=value` to the file named by `BENCH_SUMMARY`, if any (`scripts/bench`'s
/// summary table).
fn note(key: &str, value: Duration) {
    let Some(path) = std::env::var_os("BENCH_SUMMARY") else { return };
    let mut file = std::fs::OpenOptions::new().append(true).create(true).open(path).unwrap();
    writeln!(file, "{key}={}", value.as_secs_f64() * 1e3).unwrap();
}

fn ms(duration: Duration) -> String {
    format!("{:.3} ms", duration.as_secs_f64() * 1e3)
}

fn main() {
    println!("| integrator | dt (s) | samples | median per simulation |");
    println!("|---|---|---|---|");
    for method in [Integrator::Rk4, Integrator::Euler] {
        for dt_s in [0.1, 0.01, 0.001] {
            let (median, flight) = time(&scenario(method, dt_s, 1e-9));
            println!("| {} | {dt_s} | {} | {} |", method.label(), flight.samples.len(), ms(median));
            note(&format!("native_{}_ms_{dt_s}", method.id()), median);
        }
    }
    csv_of_every_sample();
    equal_accuracy();
}

/// The CLI's `--csv`: the fine-stepped flight's every sample as CSV text, in memory.
fn csv_of_every_sample() {
    let flight = simulate_scenario(&scenario(Integrator::Rk4, 0.001, 1e-9)).expect("valid");
    let mut bytes = 0;
    let median = median_of(|| {
        let mut out = Vec::with_capacity(48 << 20);
        rocket_sim::csv::write(&mut out, &flight, Units::Si).expect("finite flight");
        bytes = out.len();
    });
    println!();
    println!(
        "| CSV of every sample (RK4, dt 0.001 s, {} rows) | size | median |",
        flight.samples.len()
    );
    println!("|---|---|---|");
    println!("| written to memory | {:.1} MB | {} |", bytes as f64 / 1e6, ms(median));
    note("native_csv_ms_0.001", median);
}

fn equal_accuracy() {
    let reference = simulate_scenario(&scenario(Integrator::Dopri5, 1.0, 1e-13)).expect("valid");
    let (apogee_m, impact_m_s) =
        (reference.summary.apogee_m, reference.summary.impact_speed_m_s.unwrap_or(0.0));
    let error = |f: &Flight| {
        let apogee = (f.summary.apogee_m - apogee_m).abs() / apogee_m;
        let impact = (f.summary.impact_speed_m_s.unwrap_or(0.0) - impact_m_s).abs() / impact_m_s;
        apogee.max(impact)
    };
    println!();
    println!("Equal accuracy on the report's example (relative error of apogee and impact speed,");
    println!("the larger of the two, against Dormand–Prince at rtol = atol = 1e-13):");
    println!();
    println!("| method | setting | relative error | median per simulation |");
    println!("|---|---|---|---|");
    for dt_s in [0.5, 0.2, 0.1, 0.05] {
        let (median, flight) = time(&scenario(Integrator::Rk4, dt_s, 1e-9));
        println!("| RK4 | dt = {dt_s} s | {:.1e} | {} |", error(&flight), ms(median));
    }
    for tolerance in [1e-6, 1e-8, 1e-10] {
        // dt = 1 s: output samples only, the steps are chosen by error control.
        let (median, flight) = time(&scenario(Integrator::Dopri5, 1.0, tolerance));
        println!(
            "| Dormand–Prince | rtol = atol = {tolerance:.0e} | {:.1e} | {} |",
            error(&flight),
            ms(median)
        );
    }
}
