//! The events a chart marks: every located event of the flight (each stage's burnout,
//! separation and ignition, each apogee, the parachute's deployment, the landing, a liftoff
//! after a wait on the pad) and the instant of maximum dynamic pressure; and the rows their
//! labels go in so that labels of close events do not overlap.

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
            let label = match (staged && several_stages, e.kind) {
                (true, EventKind::Separation) => format!("Separation {}", e.stage + 1),
                (true, _) => format!("{} {}", e.kind.label(), e.stage + 1),
                (false, _) => e.kind.label().to_string(),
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

/// Where a marker's label goes: its text row (0 at the top) and the time its text starts at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LabelPlace {
    /// Text row from the top.
    pub row: usize,
    /// Time at which the text starts, s.
    pub start_s: f64,
}

/// Where each marker's label goes, for labels `time_per_char_s` wide a character on a chart
/// that ends at `end_s`: right of its marker, or left of it where it would run past the end;
/// in the first row where it does not reach into another label. Markers in time order.
pub fn label_places(markers: &[Marker], time_per_char_s: f64, end_s: f64) -> Vec<LabelPlace> {
    // Where each row is free from, in time.
    let mut free_from_s: Vec<f64> = Vec::new();
    markers
        .iter()
        .map(|marker| {
            // One character of space before the label, one after.
            let width_s = (marker.label.chars().count() + 2) as f64 * time_per_char_s;
            let start_s =
                if marker.t_s + width_s > end_s { marker.t_s - width_s } else { marker.t_s };
            let end_of_label_s = start_s + width_s;
            let row = match free_from_s.iter().position(|&free_s| start_s >= free_s) {
                Some(row) => {
                    free_from_s[row] = end_of_label_s;
                    row
                }
                None => {
                    free_from_s.push(end_of_label_s);
                    free_from_s.len() - 1
                }
            };
            LabelPlace { row, start_s }
        })
        .collect()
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

    #[test]
    fn close_labels_go_in_rows_of_their_own_and_far_ones_share_the_top_row() {
        let at =
            |t_s: f64, label: &str| Marker { t_s, label: label.into(), kind: MarkerKind::MaxQ };
        let markers =
            [at(0.0, "Burnout"), at(0.1, "Separation"), at(0.2, "Ignition"), at(5.0, "Apogee")];
        let rows = |per_char, end| -> Vec<usize> {
            label_places(&markers, per_char, end).iter().map(|p| p.row).collect()
        };
        assert_eq!(rows(0.05, 100.0), [0, 1, 2, 0]);
        assert_eq!(rows(0.001, 100.0), [0, 0, 0, 0]);
        // At the chart's right end a label goes left of its marker.
        let last = label_places(&markers, 0.05, 5.1)[3];
        assert!((last.start_s - (5.0 - 8.0 * 0.05)).abs() < 1e-12, "{last:?}");
    }
}
