//! The events a chart marks: every located event of the flight (each stage's burnout,
//! separation and ignition, each apogee, the parachute's deployment, the landing, a liftoff
//! after a wait on the pad) and the instant of maximum dynamic pressure. Where their labels go
//! is [`super::labels`]'s.

use crate::sim::{EventKind, Flight};

/// What a marker stands for (it sets its colour).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkerKind {
    /// A located event.
    Event(EventKind),
    /// The maximum dynamic pressure.
    MaxQ,
}

/// A vertical marker at an instant of the flight.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// When, s.
    pub t_s: f64,
    /// The label drawn beside it ("Burnout 2", "Max Q").
    pub label: String,
    /// What it marks.
    pub kind: MarkerKind,
}

/// The markers of `flight`, in time order. Stage events carry the stage's number when the
/// rocket has several stages; a liftoff at t = 0 is not marked (it is the chart's left edge).
pub fn markers(flight: &Flight) -> Vec<Marker> {
    let several_stages = flight.summary.stage_burnouts.len() > 1;
    let mut all: Vec<Marker> = flight
        .events
        .iter()
        .filter(|e| !(e.kind == EventKind::Liftoff && e.at.t_s == 0.0))
        .map(|e| {
            let staged =
                matches!(e.kind, EventKind::Burnout | EventKind::Separation | EventKind::Ignition);
            let label = if staged && several_stages {
                format!("{} {}", e.kind.label(), e.stage + 1)
            } else {
                e.kind.label().to_string()
            };
            Marker { t_s: e.at.t_s, label, kind: MarkerKind::Event(e.kind) }
        })
        .collect();
    if flight.summary.max_dynamic_pressure_pa > 0.0 {
        let t_s = flight.summary.max_dynamic_pressure_time_s;
        // Into its place among the events, which are in time order.
        let at = all.partition_point(|m| m.t_s <= t_s);
        all.insert(at, Marker { t_s, label: "Max Q".into(), kind: MarkerKind::MaxQ });
    }
    all
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate_scenario, Scenario};

    fn two_stage() -> Flight {
        let scenario = Scenario::from_json(include_str!("../../scenarios/two-stage.json"));
        simulate_scenario(&scenario.expect("parses")).expect("flies")
    }

    #[test]
    fn every_event_of_the_two_stage_example_and_max_q_is_marked() {
        let labels: Vec<String> = markers(&two_stage()).into_iter().map(|m| m.label).collect();
        // The B6-0's thrust rises from 0: the rocket waits on the pad a few milliseconds.
        let expected = [
            "Liftoff",
            "Burnout 1",
            "Separation 1",
            "Ignition 2",
            "Max Q",
            "Burnout 2",
            "Apogee",
            "Deployment",
            "Landing",
        ];
        assert_eq!(labels, expected);
    }
}
