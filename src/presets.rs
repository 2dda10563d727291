//! The example rockets the page offers, embedded from `scenarios/` (the same files the
//! command line runs and the tests fly: one source).

use crate::sim::{MotorSpec, Scenario};
use std::sync::OnceLock;

/// An example rocket: an identifier and its scenario file's text.
struct Source {
    id: &'static str,
    text: &'static str,
}

/// The example files, in the order the page lists them.
const SOURCES: [Source; 6] = [
    Source { id: "report-example", text: include_str!("../scenarios/report-example.json") },
    Source { id: "estes-c6-parachute", text: include_str!("../scenarios/estes-c6-parachute.json") },
    Source { id: "two-stage", text: include_str!("../scenarios/two-stage.json") },
    Source { id: "transonic-h242", text: include_str!("../scenarios/transonic-h242.json") },
    Source { id: "sounding-m1670", text: include_str!("../scenarios/sounding-m1670.json") },
    Source { id: "too-heavy", text: include_str!("../scenarios/too-heavy.json") },
];

/// An example rocket.
#[derive(Clone, Debug, PartialEq)]
pub struct Preset {
    /// Its identifier: the file name in `scenarios/` without `.json`.
    pub id: &'static str,
    /// Its scenario (with a name and a description).
    pub scenario: Scenario,
}

/// The example rockets, parsed on first use. A file that does not parse is left out (the
/// native tests fail on it first).
pub fn presets() -> &'static [Preset] {
    static PRESETS: OnceLock<Vec<Preset>> = OnceLock::new();
    PRESETS.get_or_init(|| {
        SOURCES
            .iter()
            .filter_map(|s| Some(Preset { id: s.id, scenario: Scenario::from_json(s.text).ok()? }))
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
        && a.integrator == b.integrator
}

#[cfg(test)]
mod tests {
    use super::*;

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
