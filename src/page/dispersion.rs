//! The dispersion panel's settings: how each is shown, read and written, which only change
//! how a result is read, and the message that names the setting at fault. The run and its
//! result are [`super::dispersion_run`].

use super::dispersion_run::LastRun;
use crate::analysis::dispersion::{record_of, DispersionSpec};
use crate::analysis::landing::landing_spread;
use crate::analysis::stats::share_within;
use crate::controls::in_shown_units;
use crate::sim::member::{DispersionMember, Member};
use crate::sim::{DispersionRecord, Problem, Scenario, ScenarioError, Units};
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
    /// The wind speed's uncertainty, percent.
    WindSpeed,
    /// The wind direction's uncertainty, degrees.
    WindDirection,
    /// The rail tilt's uncertainty, degrees.
    Tilt,
    /// How many flights.
    Flights,
    /// The seed.
    Seed,
    /// The target apogee (0: none).
    Target,
    /// The tolerance around the target.
    Tolerance,
    /// The field's radius: the share of the landings within it (0: none).
    FieldRadius,
}

impl Setting {
    /// The rocket's uncertainties, in the order of the panel's first row.
    pub const UNCERTAINTIES: [Setting; 5] =
        [Setting::Thrust, Setting::BurnTime, Setting::Mass, Setting::Cd, Setting::ChuteCd];
    /// The launch field's uncertainties and the field's size, the panel's second row.
    pub const FIELD: [Setting; 4] =
        [Setting::WindSpeed, Setting::WindDirection, Setting::Tilt, Setting::FieldRadius];
    /// The run's settings, in the order of the panel's third row.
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
            Setting::WindSpeed => "Wind speed ± ",
            Setting::WindDirection => "Wind direction ± ",
            Setting::Tilt => "Rail tilt ± ",
            Setting::FieldRadius => "Field radius ",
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
            Setting::WindSpeed => "dispersion-wind-speed",
            Setting::WindDirection => "dispersion-wind-direction",
            Setting::Tilt => "dispersion-tilt",
            Setting::FieldRadius => "dispersion-field-radius",
            Setting::Flights => "dispersion-flights",
            Setting::Seed => "dispersion-seed",
            Setting::Target => "dispersion-target",
            Setting::Tolerance => "dispersion-tolerance",
        }
    }

    /// What kind of quantity it is (the target and tolerance are lengths).
    pub fn dimension(self) -> Dimension {
        match self {
            Setting::Target | Setting::Tolerance | Setting::FieldRadius => Dimension::Length,
            _ => Dimension::Dimensionless,
        }
    }

    /// The unit after its box in `units` ("%", none for counts).
    pub fn unit(self, units: Units) -> &'static str {
        match self {
            Setting::Flights | Setting::Seed => "",
            Setting::WindDirection | Setting::Tilt => "°",
            Setting::Target | Setting::Tolerance | Setting::FieldRadius => {
                self.dimension().unit(units)
            }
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
            Setting::WindSpeed => record.wind_speed_pct,
            Setting::WindDirection => record.wind_direction_deg,
            Setting::Tilt => record.tilt_deg,
            Setting::FieldRadius => record.field_radius_m,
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
            Setting::WindSpeed => record.wind_speed_pct = value,
            Setting::WindDirection => record.wind_direction_deg = value,
            Setting::Tilt => record.tilt_deg = value,
            Setting::FieldRadius => record.field_radius_m = value,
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

    /// Whether it only changes how a result is read (the target, the field), not the flights.
    pub fn only_reads_the_result(self) -> bool {
        matches!(self, Setting::Target | Setting::Tolerance | Setting::FieldRadius)
    }

    /// The setting of a dispersion's member.
    pub fn of(member: DispersionMember) -> Setting {
        match member {
            DispersionMember::ThrustPct => Setting::Thrust,
            DispersionMember::BurnTimePct => Setting::BurnTime,
            DispersionMember::MassPct => Setting::Mass,
            DispersionMember::CdPct => Setting::Cd,
            DispersionMember::ChuteCdPct => Setting::ChuteCd,
            DispersionMember::WindSpeedPct => Setting::WindSpeed,
            DispersionMember::WindDirection => Setting::WindDirection,
            DispersionMember::Tilt => Setting::Tilt,
            DispersionMember::FieldRadius => Setting::FieldRadius,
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
        let run = last.filter(|run| run.rocket == *rocket && same_flights(&run.settings, record));
        let target = (record.target_apogee_m > 0.0).then_some(record.target_apogee_m);
        let (tolerance_m, field_radius_m) = (record.tolerance_m, record.field_radius_m);
        if let Some(result) = record.result.as_mut() {
            result.share_within_target =
                run.and_then(|run| target.map(|t| share_within(&run.apogees_m, t, tolerance_m)));
            result.landing = run.and_then(|run| landing_spread(&run.landings_m, field_radius_m));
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

/// Whether two records fly the same flights (all but target, tolerance, field and result
/// equal).
pub fn same_flights(a: &DispersionRecord, b: &DispersionRecord) -> bool {
    let strip = |r: &DispersionRecord| DispersionRecord {
        target_apogee_m: 0.0,
        tolerance_m: 0.0,
        field_radius_m: 0.0,
        result: None,
        ..r.clone()
    };
    strip(a) == strip(b)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::dispersion::spec_of;
    use crate::page::dispersion_run::tests::run;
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
    }
}
