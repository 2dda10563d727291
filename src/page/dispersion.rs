//! The dispersion panel's rules: its settings (how each is shown, read and written, which
//! only change how a result is read), when a result still belongs to the rocket and the
//! settings, what its histograms show, and its messages, which name the setting at fault.

use crate::analysis::dispersion::{bins_of, record_of, DispersionSpec};
use crate::analysis::stats::share_within;
use crate::controls::in_shown_units;
use crate::sim::member::{DispersionMember, Member};
use crate::sim::{format_number, DispersionOutcome, DispersionRecord, Problem, Scenario};
use crate::sim::{ScenarioError, Spread, Units};
use crate::units::Dimension;

/// Largest seed the page takes: 2^53, below which every whole number has a double of its own,
/// so that the box shows the seed that runs.
const MAX_SEED: f64 = 9_007_199_254_740_992.0;

/// One setting of a dispersion, as the panel shows it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Setting {
    /// The thrust's uncertainty, percent.
    Thrust,
    /// The burn time's uncertainty, percent.
    BurnTime,
    /// The dry mass's uncertainty, percent.
    Mass,
    /// The drag coefficient's uncertainty, percent.
    Cd,
    /// The parachute's drag coefficient's uncertainty, percent.
    ChuteCd,
    /// How many flights.
    Flights,
    /// The seed.
    Seed,
    /// The target apogee (0: none).
    Target,
    /// The tolerance around the target.
    Tolerance,
}

impl Setting {
    /// The uncertainties, in the order of the panel's first row.
    pub const UNCERTAINTIES: [Setting; 5] =
        [Setting::Thrust, Setting::BurnTime, Setting::Mass, Setting::Cd, Setting::ChuteCd];
    /// The run's settings, in the order of the panel's second row.
    pub const RUN: [Setting; 4] =
        [Setting::Flights, Setting::Seed, Setting::Target, Setting::Tolerance];

    /// The label before its box ("Thrust ± ").
    pub fn label(self) -> &'static str {
        match self {
            Setting::Thrust => "Thrust ± ",
            Setting::BurnTime => "Burn time ± ",
            Setting::Mass => "Dry mass ± ",
            Setting::Cd => "Drag coefficient ± ",
            Setting::ChuteCd => "Parachute Cd ± ",
            Setting::Flights => "Flights ",
            Setting::Seed => "Seed ",
            Setting::Target => "Target apogee ",
            Setting::Tolerance => "± ",
        }
    }

    /// Its name in a message (the tolerance's label alone would not say which "±").
    pub fn name(self) -> &'static str {
        match self {
            Setting::Tolerance => "Target apogee ±",
            setting => setting.label().trim_end(),
        }
    }

    /// Its box's test id.
    pub fn test_id(self) -> &'static str {
        match self {
            Setting::Thrust => "dispersion-thrust",
            Setting::BurnTime => "dispersion-burn-time",
            Setting::Mass => "dispersion-mass",
            Setting::Cd => "dispersion-cd",
            Setting::ChuteCd => "dispersion-chute-cd",
            Setting::Flights => "dispersion-flights",
            Setting::Seed => "dispersion-seed",
            Setting::Target => "dispersion-target",
            Setting::Tolerance => "dispersion-tolerance",
        }
    }

    /// What kind of quantity it is (the target and tolerance are lengths).
    pub fn dimension(self) -> Dimension {
        match self {
            Setting::Target | Setting::Tolerance => Dimension::Length,
            _ => Dimension::Dimensionless,
        }
    }

    /// The unit after its box in `units` ("%", none for counts).
    pub fn unit(self, units: Units) -> &'static str {
        match self {
            Setting::Flights | Setting::Seed => "",
            Setting::Target | Setting::Tolerance => self.dimension().unit(units),
            _ => "%",
        }
    }

    /// Its value in `record`, SI.
    pub fn get(self, record: &DispersionRecord) -> f64 {
        match self {
            Setting::Thrust => record.thrust_pct,
            Setting::BurnTime => record.burn_time_pct,
            Setting::Mass => record.mass_pct,
            Setting::Cd => record.cd_pct,
            Setting::ChuteCd => record.chute_cd_pct,
            Setting::Flights => f64::from(record.flights),
            Setting::Seed => record.seed as f64,
            Setting::Target => record.target_apogee_m,
            Setting::Tolerance => record.tolerance_m,
        }
    }

    /// Writes `value` (SI) into `record`: a count of flights rounded to a whole number; a seed
    /// only if it is a whole number the box can show exactly ([`seed_of`]).
    pub fn set(self, record: &mut DispersionRecord, value: f64) {
        match self {
            Setting::Thrust => record.thrust_pct = value,
            Setting::BurnTime => record.burn_time_pct = value,
            Setting::Mass => record.mass_pct = value,
            Setting::Cd => record.cd_pct = value,
            Setting::ChuteCd => record.chute_cd_pct = value,
            Setting::Flights => {
                record.flights = value.round().clamp(0.0, f64::from(u32::MAX)) as u32;
            }
            Setting::Seed => {
                if let Some(seed) = seed_of(value) {
                    record.seed = seed;
                }
            }
            Setting::Target => record.target_apogee_m = value,
            Setting::Tolerance => record.tolerance_m = value,
        }
    }

    /// Whether it only changes how a result is read (the target), not the flights.
    pub fn only_reads_the_result(self) -> bool {
        matches!(self, Setting::Target | Setting::Tolerance)
    }

    /// The setting of a dispersion's member.
    pub fn of(member: DispersionMember) -> Setting {
        match member {
            DispersionMember::ThrustPct => Setting::Thrust,
            DispersionMember::BurnTimePct => Setting::BurnTime,
            DispersionMember::MassPct => Setting::Mass,
            DispersionMember::CdPct => Setting::Cd,
            DispersionMember::ChuteCdPct => Setting::ChuteCd,
            DispersionMember::Flights => Setting::Flights,
            DispersionMember::TargetApogee => Setting::Target,
            DispersionMember::Tolerance => Setting::Tolerance,
        }
    }

    /// Sets `value` (SI) in `record`, which is of `rocket`. A change of the flights clears the
    /// result; a new target is read from `last`'s apogees if they are of this rocket and these
    /// settings, else its share is unknown until the next run.
    pub fn apply(
        self,
        record: &mut DispersionRecord,
        value: f64,
        rocket: &Scenario,
        last: Option<&LastRun>,
    ) {
        self.set(record, value);
        if !self.only_reads_the_result() {
            record.result = None;
            return;
        }
        let apogees = last
            .filter(|run| run.rocket == *rocket && same_flights(&run.settings, record))
            .map(|run| &run.apogees_m);
        let target = (record.target_apogee_m > 0.0).then_some(record.target_apogee_m);
        let tolerance_m = record.tolerance_m;
        if let Some(result) = record.result.as_mut() {
            result.share_within_target =
                apogees.and_then(|v| target.map(|t| share_within(v, t, tolerance_m)));
        }
    }
}

/// The seed a box's number is: a whole number from 0 to below 2^53 (a larger one would not be
/// the number the box shows), `None` for any other.
pub fn seed_of(value: f64) -> Option<u64> {
    (value >= 0.0 && value.fract() == 0.0 && value < MAX_SEED).then_some(value as u64)
}

/// The settings a scenario without any starts from: the defaults, no target, ±10 m.
pub fn default_record() -> DispersionRecord {
    record_of(&DispersionSpec::default(), 0.0, 10.0)
}

/// Whether two records fly the same flights (all but target, tolerance and result equal).
pub fn same_flights(a: &DispersionRecord, b: &DispersionRecord) -> bool {
    let strip = |r: &DispersionRecord| DispersionRecord {
        target_apogee_m: 0.0,
        tolerance_m: 0.0,
        result: None,
        ..r.clone()
    };
    strip(a) == strip(b)
}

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

/// Why a dispersion cannot run, naming the setting at fault in `units`.
pub fn problem_message(error: &ScenarioError, units: Units) -> String {
    match error.member {
        Member::Dispersion(member) => {
            let setting = Setting::of(member);
            match error.problem {
                Problem::OutOfRange { value, range } => {
                    let problem = Problem::OutOfRange { value, range };
                    let shown = in_shown_units(problem, setting.dimension(), units);
                    format!("{}: {shown}", setting.name())
                }
                ref problem => format!("{}: {problem}", setting.name()),
            }
        }
        _ => format!("This dispersion's {error}"),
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
mod tests {
    use super::*;
    use crate::analysis::dispersion::{fly, outcome_of, spec_of, Collected};
    use crate::sim::limits;

    const ALL: [Setting; 9] = [
        Setting::Thrust,
        Setting::BurnTime,
        Setting::Mass,
        Setting::Cd,
        Setting::ChuteCd,
        Setting::Flights,
        Setting::Seed,
        Setting::Target,
        Setting::Tolerance,
    ];

    /// A run of 40 flights of the report's rocket, and its record with the result kept.
    fn run(target_apogee_m: f64) -> (LastRun, DispersionRecord) {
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
        (LastRun { rocket, settings, apogees_m: collected.apogees_m }, record)
    }

    #[test]
    fn each_setting_reads_back_what_it_writes_and_has_its_own_box() {
        let ids: Vec<&str> = ALL.iter().map(|s| s.test_id()).collect();
        for (i, id) in ids.iter().enumerate() {
            assert!(!ids[..i].contains(id), "{id} twice");
        }
        assert_eq!([&Setting::UNCERTAINTIES[..], &Setting::RUN[..]].concat(), ALL);
        for (i, setting) in ALL.into_iter().enumerate() {
            let mut record = default_record();
            let value = 7.0 + i as f64;
            setting.set(&mut record, value);
            assert_eq!(setting.get(&record), value, "{setting:?}");
            let mut others = ALL.iter().filter(|s| **s != setting);
            assert!(others.all(|s| s.get(&record) == s.get(&default_record())), "{setting:?}");
        }
    }

    #[test]
    fn the_seed_is_a_whole_number_below_two_to_the_53() {
        assert_eq!(seed_of(0.0), Some(0));
        assert_eq!(seed_of(42.0), Some(42));
        assert_eq!(seed_of(MAX_SEED - 1.0), Some(9_007_199_254_740_991));
        for refused in [MAX_SEED, 1e300, -1.0, 2.5, f64::NAN, f64::INFINITY] {
            assert_eq!(seed_of(refused), None, "{refused}");
        }
        let mut record = default_record();
        Setting::Seed.set(&mut record, 2.5);
        assert_eq!(record.seed, default_record().seed, "a refused seed leaves the seed as it was");
        Setting::Flights.set(&mut record, 299.6);
        assert_eq!(record.flights, 300);
        Setting::Flights.set(&mut record, -5.0);
        assert_eq!(record.flights, 0);
    }

    #[test]
    fn only_the_target_and_its_tolerance_keep_a_result() {
        let reads: Vec<Setting> = ALL.into_iter().filter(|s| s.only_reads_the_result()).collect();
        assert_eq!(reads, [Setting::Target, Setting::Tolerance]);
        let (last, record) = run(0.0);
        for setting in ALL {
            let mut changed = record.clone();
            setting.apply(&mut changed, 3.0, &last.rocket, Some(&last));
            assert_eq!(
                changed.result.is_some(),
                setting.only_reads_the_result(),
                "{setting:?} changes the flights, or only how they are read"
            );
        }
    }

    #[test]
    fn a_new_target_is_read_from_the_last_runs_apogees() {
        let (last, record) = run(0.0);
        assert_eq!(record.result.as_ref().unwrap().share_within_target, None);
        let mut targeted = record.clone();
        Setting::Target.apply(&mut targeted, 40_000.0, &last.rocket, Some(&last));
        let share = targeted.result.as_ref().unwrap().share_within_target;
        assert_eq!(share, Some(share_within(&last.apogees_m, 40_000.0, 1000.0)));
        assert!(share.unwrap() > 0.0, "{share:?}");
        // Of another rocket, or without the last run's apogees, the share is unknown.
        let other = Scenario { area_m2: 0.4, ..last.rocket.clone() };
        let mut elsewhere = record.clone();
        Setting::Target.apply(&mut elsewhere, 40_000.0, &other, Some(&last));
        assert_eq!(elsewhere.result.as_ref().unwrap().share_within_target, None);
        let mut forgotten = record.clone();
        Setting::Target.apply(&mut forgotten, 40_000.0, &last.rocket, None);
        assert_eq!(forgotten.result.unwrap().share_within_target, None);
        // A target of 0 is none.
        Setting::Target.apply(&mut targeted, 0.0, &last.rocket, Some(&last));
        assert_eq!(targeted.result.unwrap().share_within_target, None);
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
    fn a_dispersions_problem_names_the_setting_in_the_pages_units() {
        let wild = DispersionRecord { cd_pct: 50.0, ..default_record() };
        let error = spec_of(&wild).unwrap_err();
        assert_eq!(
            problem_message(&error, Units::Si),
            "Drag coefficient ±: must be between 0 and 30 %, not 50 %"
        );
        let far = DispersionRecord { tolerance_m: 2e7, ..default_record() };
        let error = spec_of(&far).unwrap_err();
        assert_eq!(
            problem_message(&error, Units::Si),
            "Target apogee ±: must be between 0 and 10 000 000 m, not 20 000 000 m"
        );
        assert_eq!(
            problem_message(&error, Units::UsCustomary),
            "Target apogee ±: must be between 0 and 32 808 399 ft, not 65 616 798 ft"
        );
        assert_eq!(limits::TARGET.max, 1e7);
        let none = DispersionRecord { flights: 0, ..default_record() };
        let error = spec_of(&none).unwrap_err();
        assert_eq!(
            problem_message(&error, Units::Si),
            "Flights: must be between 1 and 1 000 000, not 0"
        );
        assert_eq!(
            all_refused(1000),
            "All 1 000 flights were refused: the drawn rockets do not fly."
        );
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
