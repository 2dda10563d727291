//! The costliest flights the step budget allows, timed natively: what one input event in the
//! page can cost at most (scripts/bench measures the same in the page).
use rocket_sim::sim::{simulate_scenario, Scenario};
use std::time::Instant;

fn main() {
    let names = ["budget-fixed-step.json", "budget-adaptive.json", "budget-adaptive-us1976.json"];
    for name in names {
        let path = format!("tests/scenarios/{name}");
        let text = std::fs::read_to_string(&path).expect("scenario file");
        let scenario = Scenario::from_json(&text).expect("valid scenario");
        let started = Instant::now();
        let result = simulate_scenario(&scenario);
        let elapsed = started.elapsed();
        let outcome = match result {
            Ok(flight) => format!("flew, {} samples", flight.samples.len()),
            Err(error) => error.to_string(),
        };
        println!("| {name} | {:.0} ms | {outcome} |", elapsed.as_secs_f64() * 1e3);
    }
}
