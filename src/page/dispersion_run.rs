//! A dispersion's run on the page and its result: what the last run keeps so that a new
//! target is read without flying again, when a result is kept, what its histograms show, and
//! what a run whose every flight was refused says. Its settings are [`super::dispersion`].

use super::dispersion::same_flights;
use crate::analysis::dispersion::bins_of;
use crate::sim::{format_number, DispersionOutcome, DispersionRecord, Scenario, Spread};
use crate::units::Dimension;

/// The last run's apogees and what they are of, so that a new target is read from them
/// without flying again.
#[derive(Clone, Debug, PartialEq)]
pub struct LastRun {
    /// The rocket flown ([`Scenario::to_pin`]).
    pub rocket: Scenario,
    /// The settings run.
    pub settings: DispersionRecord,
    /// The apogees of the flights that flew, m.
    pub apogees_m: Vec<f64>,
    /// Where the flights that landed landed (east, north), m.
    pub landings_m: Vec<[f64; 2]>,
}

/// Keeps `outcome` of `run` in `scenario`'s record, only if neither the rocket nor the
/// settings that decide the flights changed while it ran.
pub fn keep_result(scenario: &mut Scenario, run: &LastRun, outcome: Option<DispersionOutcome>) {
    let same_rocket = scenario.to_pin() == run.rocket;
    if let Some(record) =
        scenario.dispersion.as_mut().filter(|r| same_rocket && same_flights(r, &run.settings))
    {
        record.result = outcome;
    }
}

/// What a run of `flights` flights that all were refused says.
pub fn all_refused(flights: usize) -> String {
    format!(
        "All {} flights were refused: the drawn rockets do not fly.",
        format_number(flights as f64)
    )
}

/// Which of a result's two histograms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Histogram {
    /// The apogees.
    Apogee,
    /// The flight times.
    FlightTime,
}

/// What one histogram draws: its bins (SI edges), its quantity and the values it marks.
#[derive(Clone, Debug, PartialEq)]
pub struct HistogramView {
    /// (lower edge, upper edge, count) of each bin.
    pub bins: Vec<(f64, f64, usize)>,
    /// The quantity's name.
    pub label: &'static str,
    /// Its dimension.
    pub dimension: Dimension,
    /// The mean, the 5th and 95th percentiles and, on the apogees', a target.
    pub marks: Vec<(f64, &'static str)>,
}

/// Histogram `which` of `outcome`, run with `settings` (`None`: no flight landed).
pub fn histogram(
    outcome: &DispersionOutcome,
    settings: &DispersionRecord,
    which: Histogram,
) -> Option<HistogramView> {
    let (spread, label, dimension): (Option<&Spread>, _, _) = match which {
        Histogram::Apogee => (Some(&outcome.apogee_m), "Apogee", Dimension::Length),
        Histogram::FlightTime => (outcome.flight_time_s.as_ref(), "Flight time", Dimension::Time),
    };
    let spread = spread?;
    let mut marks = vec![(spread.mean, "mean"), (spread.p5, "5 %"), (spread.p95, "95 %")];
    if which == Histogram::Apogee && settings.target_apogee_m > 0.0 {
        marks.push((settings.target_apogee_m, "target"));
    }
    Some(HistogramView { bins: bins_of(spread), label, dimension, marks })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::analysis::dispersion::{fly, outcome_of, spec_of, Collected};
    use crate::page::dispersion::{default_record, Setting};

    /// A run of 40 flights of the report's rocket, and its record with the result kept.
    pub(crate) fn run(target_apogee_m: f64) -> (LastRun, DispersionRecord) {
        let rocket = Scenario::default().to_pin();
        let settings = DispersionRecord {
            flights: 40,
            target_apogee_m,
            tolerance_m: 1000.0,
            ..default_record()
        };
        let spec = spec_of(&settings).unwrap();
        let mut collected = Collected::default();
        collected.add(&fly(&rocket, &spec, 0..spec.flights));
        let outcome = outcome_of(&collected, &settings, 0.1);
        let record = DispersionRecord { result: outcome, ..settings.clone() };
        let (apogees_m, landings_m) = (collected.apogees_m, collected.landings_m);
        (LastRun { rocket, settings, apogees_m, landings_m }, record)
    }

    #[test]
    fn a_result_is_kept_only_for_the_rocket_and_flights_it_ran() {
        let (last, record) = run(40_000.0);
        let outcome = record.result.clone();
        let fresh = || Scenario { dispersion: Some(last.settings.clone()), ..Scenario::default() };
        let mut same = fresh();
        keep_result(&mut same, &last, outcome.clone());
        assert_eq!(same.dispersion.unwrap().result, outcome);
        let mut retargeted = fresh();
        Setting::Target.set(retargeted.dispersion.as_mut().unwrap(), 30_000.0);
        keep_result(&mut retargeted, &last, outcome.clone());
        assert_eq!(retargeted.dispersion.unwrap().result, outcome, "a target changes no flight");
        let mut moved = fresh();
        moved.area_m2 = 0.4;
        keep_result(&mut moved, &last, outcome.clone());
        assert_eq!(moved.dispersion.unwrap().result, None);
        let mut more = fresh();
        Setting::Flights.set(more.dispersion.as_mut().unwrap(), 41.0);
        keep_result(&mut more, &last, outcome);
        assert_eq!(more.dispersion.unwrap().result, None);
    }

    #[test]
    fn a_run_whose_every_flight_was_refused_says_so() {
        let said = all_refused(1000);
        assert_eq!(said, "All 1 000 flights were refused: the drawn rockets do not fly.");
    }

    #[test]
    fn the_histograms_mark_the_mean_the_percentiles_and_the_target() {
        let (_, record) = run(40_000.0);
        let outcome = record.result.clone().unwrap();
        let apogee = histogram(&outcome, &record, Histogram::Apogee).unwrap();
        let spread = &outcome.apogee_m;
        assert_eq!(apogee.bins.iter().map(|b| b.2).sum::<usize>(), 40);
        assert_eq!((apogee.bins[0].0, apogee.bins.last().unwrap().1), (spread.min, spread.max));
        let names: Vec<&str> = apogee.marks.iter().map(|m| m.1).collect();
        assert_eq!(names, ["mean", "5 %", "95 %", "target"]);
        assert_eq!(apogee.marks[3].0, 40_000.0);
        let time = histogram(&outcome, &record, Histogram::FlightTime).unwrap();
        assert_eq!(
            (time.label, time.dimension, time.marks.len()),
            ("Flight time", Dimension::Time, 3)
        );
        let no_landing = DispersionOutcome { flight_time_s: None, ..outcome };
        assert_eq!(histogram(&no_landing, &record, Histogram::FlightTime), None);
    }
}
