//! The example rockets the page offers, embedded from `scenarios/` (the same files the
//! command line runs and the tests fly: one source). An example may open a teaching tool on
//! an input, as the tilted launch opens the What if… sweep of the rail's tilt.

use crate::analysis::sweep::SweepInput;
use crate::sim::{MotorSpec, Scenario};
use std::sync::OnceLock;

/// An example rocket: an identifier, its scenario file's text and the What if… sweep it opens.
struct Source {
    id: &'static str,
    text: &'static str,
    what_if: Option<SweepInput>,
}

const fn source(id: &'static str, text: &'static str) -> Source {
    Source { id, text, what_if: None }
}

/// The example files, in the order the page lists them.
const SOURCES: [Source; 10] = [
    source("report-example", include_str!("../scenarios/report-example.json")),
    source("estes-c6-parachute", include_str!("../scenarios/estes-c6-parachute.json")),
    source("model-rocket-breeze", include_str!("../scenarios/model-rocket-breeze.json")),
    Source {
        what_if: Some(SweepInput::RailTilt),
        ..source("tilted-launch", include_str!("../scenarios/tilted-launch.json"))
    },
    Source {
        what_if: Some(SweepInput::FinSpan),
        ..source("unstable-small-fins", include_str!("../scenarios/unstable-small-fins.json"))
    },
    source("two-stage", include_str!("../scenarios/two-stage.json")),
    source("transonic-h242", include_str!("../scenarios/transonic-h242.json")),
    source("sounding-m1670", include_str!("../scenarios/sounding-m1670.json")),
    source("hpr-crosswind", include_str!("../scenarios/hpr-crosswind.json")),
    source("too-heavy", include_str!("../scenarios/too-heavy.json")),
];

/// An example rocket.
#[derive(Clone, Debug, PartialEq)]
pub struct Preset {
    /// Its identifier: the file name in `scenarios/` without `.json`.
    pub id: &'static str,
    /// Its scenario (with a name and a description).
    pub scenario: Scenario,
    /// The input the What if… tool opens on when the example is chosen, if any.
    pub what_if: Option<SweepInput>,
}

/// The example rockets, parsed on first use. A file that does not parse is left out (the
/// native tests fail on it first).
pub fn presets() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    PRESETS.get_or_init(|| {
        SOURCES
            .iter()
            .filter_map(|s| {
                let scenario = Scenario::from_json(s.text).ok()?;
                Some(Preset { id: s.id, scenario, what_if: s.what_if })
            })
            .collect()
    })
}

/// The example rocket `id`.
pub fn preset(id: &str) -> Option<&'static Preset> {
    presets().iter().find(|p| p.id == id)
}

/// The number of example files (whether or not they parse).
pub fn source_count() -> usize {
    SOURCES.len()
}

/// The first example rocket that flies on the built-in motor `name` and lifts off with it.
pub fn for_motor(name: &str) -> Option<&'static Preset> {
    presets().iter().find(|p| {
        let first = p.scenario.stages.first().map(|s| &s.motor);
        let flies = p.scenario.liftoff_mass_kg()
            < first.and_then(MotorSpec::figures).map_or(0.0, |f| f.lifts_at_most_kg());
        matches!(first, Some(MotorSpec::Builtin { name: n }) if n.eq_ignore_ascii_case(name))
            && flies
    })
}

/// The example rocket `scenario` is, names and descriptions aside.
pub fn matching(scenario: &Scenario) -> Option<&'static Preset> {
    presets().iter().find(|p| same_rocket(&p.scenario, scenario))
}

/// The name and the description the page shows for `scenario` (empty where it has none): its
/// example's while it is that example; once it is not, its own, except a name or description
/// it kept from the example it was made from, which no longer describes it.
pub fn shown_texts(scenario: &Scenario) -> (&str, &str) {
    if let Some(example) = matching(scenario) {
        return (&example.scenario.name, &example.scenario.description);
    }
    let kept = |text: &str, of: fn(&Scenario) -> &String| {
        presets().iter().any(|p| of(&p.scenario) == text)
    };
    let name = if kept(&scenario.name, |s| &s.name) { "" } else { &scenario.name };
    let description =
        if kept(&scenario.description, |s| &s.description) { "" } else { &scenario.description };
    (name, description)
}

/// Whether two scenarios fly the same rocket the same way (their names and descriptions aside).
fn same_rocket(a: &Scenario, b: &Scenario) -> bool {
    a.version == b.version
        && a.stages == b.stages
        && a.area_m2 == b.area_m2
        && a.drag == b.drag
        && a.atmosphere == b.atmosphere
        && a.gravity == b.gravity
        && a.parachute == b.parachute
        && a.launch == b.launch
        && a.wind == b.wind
        && a.integrator == b.integrator
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulate_scenario;

    /// The example's flight, which must validate and land away from the pad.
    fn lands_off_the_pad(id: &str) -> crate::sim::Summary {
        let example = &preset(id).unwrap().scenario;
        example.validate().unwrap();
        assert!(!example.flies_vertically(), "{id} flies vertically");
        let flight = simulate_scenario(example).unwrap();
        assert_eq!(flight.outcome, crate::sim::Outcome::Landed, "{id}");
        let summary = flight.summary;
        assert!(summary.landing_distance_m.unwrap() > 100.0, "{id}: {summary:?}");
        summary
    }

    #[test]
    fn the_model_rocket_in_a_breeze_drifts_downwind_from_its_rod() {
        let breeze = &preset("model-rocket-breeze").unwrap();
        let still = &preset("estes-c6-parachute").unwrap().scenario;
        assert_eq!(breeze.scenario.stages, still.stages, "the C6 model rocket");
        assert_eq!(breeze.scenario.launch.rail_length_m, 1.0);
        assert_eq!((breeze.scenario.wind.speed_m_s, breeze.scenario.wind.from_deg), (5.0, 270.0));
        assert!(still.flies_vertically(), "the C6 example itself stays vertical and still");
        let summary = lands_off_the_pad("model-rocket-breeze");
        // From the west: the parachute carries it east.
        assert!(summary.landing_east_m.unwrap() > 100.0, "{summary:?}");
        assert_eq!(breeze.what_if, None);
        // Not taken for the C6 example, which flies the same rocket straight up.
        assert_eq!(matching(&breeze.scenario).map(|p| p.id), Some("model-rocket-breeze"));
    }

    #[test]
    fn the_tilted_launch_lands_along_its_tilt_and_opens_the_sweep_of_tilt() {
        let tilted = preset("tilted-launch").unwrap();
        assert_eq!(tilted.scenario.launch.angle_deg, 30.0);
        assert!(tilted.scenario.launch.rail_length_m >= 1.0);
        let summary = lands_off_the_pad("tilted-launch");
        assert!(
            (summary.landing_bearing_deg.unwrap() - tilted.scenario.launch.azimuth_deg).abs() < 1.0
        );
        assert_eq!(tilted.what_if, Some(SweepInput::RailTilt));
        assert!(SweepInput::RailTilt.value(&tilted.scenario).is_some(), "the sweep has its input");
        assert_eq!(matching(&tilted.scenario).map(|p| p.id), Some("tilted-launch"));
    }

    #[test]
    fn an_example_changed_is_no_longer_described_as_the_example() {
        let example = &preset("estes-c6-parachute").unwrap().scenario;
        let mut changed = example.clone();
        assert_eq!(shown_texts(&changed), (example.name.as_str(), example.description.as_str()));
        changed.stages[0].motor = MotorSpec::Builtin { name: "B6-0".into() };
        assert_eq!(shown_texts(&changed), ("", ""), "a B6-0 rocket is not the C6 example");
        // A file's own name and description stay the rocket's.
        changed.name = "Alpha III on a B6".into();
        changed.description = "Our club's rocket.".into();
        assert_eq!(shown_texts(&changed), ("Alpha III on a B6", "Our club's rocket."));
    }
}
