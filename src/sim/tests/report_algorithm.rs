//! The report's own algorithm in Rust against the report's Python (`scripts/report_algorithm.py`,
//! its loop verbatim): every sample of the report's example at dt = 0.1, 0.01 and 0.001 s.
#![cfg(not(target_arch = "wasm32"))]

use rocket_sim_core::report_algorithm::report_algorithm;
use rocket_sim_core::Inputs;
use std::process::Command;

/// How closely each number must agree: the same operations in the same order on IEEE doubles
/// give the same bits, and CPython's `x ** 2` is C's correctly rounded pow(x, 2.0), which is
/// x * x; 1e-12 relative leaves room for nothing more.
const SAME: f64 = 1e-12;

fn python_samples(dt_s: f64) -> Vec<[f64; 4]> {
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scripts/report_algorithm.py");
    let output = Command::new("python3")
        .args([script, "--samples", &dt_s.to_string()])
        .output()
        .expect("python3 runs (the report's own language; Debian has it)");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout)
        .unwrap()
        .lines()
        .map(|line| {
            let numbers: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            [numbers[0], numbers[1], numbers[2], numbers[3]]
        })
        .collect()
}

fn agree(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= SAME * a.abs().max(b.abs())
}

#[test]
fn the_rust_port_gives_the_reports_python_samples() {
    for dt_s in [0.1, 0.01, 0.001] {
        let python = python_samples(dt_s);
        let rust = report_algorithm(&Inputs { dt_s, ..Inputs::default() });
        assert!(!rust.stopped_early);
        assert_eq!(rust.samples.len(), python.len(), "dt {dt_s}: sample counts");
        let mut exact = 0;
        for (i, (r, p)) in rust.samples.iter().zip(&python).enumerate() {
            let ours = [r.t_s, r.altitude_m, r.velocity_m_s, r.acceleration_m_s2];
            for (k, (a, b)) in ours.iter().zip(p).enumerate() {
                assert!(agree(*a, *b), "dt {dt_s}, sample {i}, column {k}: {a} against {b}");
                exact += usize::from(a == b);
            }
        }
        eprintln!(
            "dt {dt_s}: {} samples, {exact} of {} numbers equal to the bit",
            python.len(),
            4 * python.len()
        );
    }
}
