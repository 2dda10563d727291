//! Times one What if… sweep (101 fast points) of the report's rocket natively.
use rocket_sim::analysis::sweep::{sweep, SweepAccuracy, SweepInput, SweepSpec};
use rocket_sim::controls::Field;
use rocket_sim::sim::Scenario;
use std::time::Instant;

fn main() {
    for dt_s in [0.1, 0.001] {
        let mut scenario = Scenario::default();
        scenario.integrator.dt_s = dt_s;
        let spec = SweepSpec {
            input: SweepInput::Field(Field::FuelMass),
            from: 250.0,
            to: 750.0,
            points: 101,
            accuracy: SweepAccuracy::Fast,
        };
        let mut times = Vec::new();
        for _ in 0..21 {
            let t0 = Instant::now();
            std::hint::black_box(sweep(&scenario, &spec));
            times.push(t0.elapsed().as_secs_f64() * 1e3);
        }
        times.sort_by(f64::total_cmp);
        println!("| {dt_s} | {:.2} ms |", times[times.len() / 2]);
    }
}
