//! Pinned flights: each keeps its simulation and the look of its line (colour and dashes)
//! while it stays pinned, so that pinning one more simulates that one only and removing
//! another repaints none; a newly pinned flight takes the lowest look no other has. Also the
//! pin button's words and how the legend and the comparison table name each pinned flight.

use crate::chart::LineLook;
use crate::compare::legend_name;
use crate::controls::error_message;
use crate::sim::ejection::DelayAdvice;
use crate::sim::{Flight, Scenario, ScenarioError, Summary, Units, MAX_PINNED};
use std::sync::Arc;

/// A simulated flight shared between the summary and the charts without copying. Two values
/// are equal only when they are the same simulation, so comparing is O(1).
#[derive(Clone, Debug)]
pub struct SharedFlight {
    /// The flight.
    pub flight: Arc<Flight>,
    /// How long the simulation took where it ran, ms (the page shows it to the benchmark).
    pub simulate_ms: f64,
    /// When its parachute opens against apogee, for the current flight of a parachute fired
    /// at burnout plus a delay (none for a pinned flight).
    pub delay_advice: Option<Arc<DelayAdvice>>,
}

impl PartialEq for SharedFlight {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.flight, &other.flight)
    }
}

/// A pinned flight: its scenario, its simulation (a pinned scenario from a file or a link
/// may not fly; the legend says why), and the look of its line.
#[derive(Clone, Debug)]
pub struct PinnedFlight {
    /// The pinned scenario.
    pub scenario: Arc<Scenario>,
    /// Its flight, or why it has none.
    pub flight: Result<SharedFlight, ScenarioError>,
    /// Which of the pinned looks (colour and dashes) its line has: kept while it stays
    /// pinned, so that removing another does not repaint it.
    pub look: usize,
}

impl PartialEq for PinnedFlight {
    /// The same pinned flight: the same scenario object and simulation (O(1), where comparing
    /// scenarios would compare their `.eng` texts on every tick).
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.scenario, &other.scenario)
            && self.flight == other.flight
            && self.look == other.look
    }
}

/// Whether `before` holds exactly the scenarios of `list`, in order.
pub fn same_list(before: &[PinnedFlight], list: &[Scenario]) -> bool {
    before.len() == list.len() && before.iter().zip(list).all(|(p, s)| *p.scenario == *s)
}

/// The pinned flights of `list`, reusing the simulations and looks of `previous` for
/// scenarios it has; the others are flown by `fly` and take the lowest look no other has.
pub fn pinned_flights(
    list: &[Scenario],
    previous: &[PinnedFlight],
    fly: impl Fn(&Scenario) -> Result<SharedFlight, ScenarioError>,
) -> Vec<PinnedFlight> {
    let mut taken: Vec<Option<&PinnedFlight>> =
        list.iter().map(|s| previous.iter().find(|old| *old.scenario == *s)).collect();
    // One old flight per scenario (two equal pins get two lines).
    for i in 0..taken.len() {
        if let Some(old) = taken[i] {
            if taken[..i].iter().flatten().any(|o| std::ptr::eq(*o, old)) {
                taken[i] = None;
            }
        }
    }
    let mut used: Vec<usize> = taken.iter().flatten().map(|p| p.look).collect();
    list.iter()
        .zip(taken)
        .map(|(scenario, known)| match known {
            Some(old) => old.clone(),
            None => {
                let look = (0..).find(|l| !used.contains(l)).unwrap_or(0);
                used.push(look);
                PinnedFlight { scenario: Arc::new(scenario.clone()), flight: fly(scenario), look }
            }
        })
        .collect()
}

/// The pin button's words for `count` flights pinned.
pub fn pin_label(count: usize) -> String {
    match count {
        MAX_PINNED => {
            format!("Pin this flight ({MAX_PINNED} of {MAX_PINNED} pinned: remove one first)")
        }
        0 => "Pin this flight to compare".to_string(),
        n => format!("Pin this flight ({n} of {MAX_PINNED} pinned)"),
    }
}

/// One pinned flight as the legend and the comparison table show it.
#[derive(Clone, Debug, PartialEq)]
pub struct Named {
    /// Its place in the list (what removing it takes).
    pub index: usize,
    /// Its line's look.
    pub look: LineLook,
    /// The legend's name for it.
    pub name: String,
    /// Its summary, or why it does not fly.
    pub summary: Result<Summary, String>,
}

/// The legend's name of each pinned flight beside `current`, and its summary if it flies, or
/// why not (naming the control that would set the member at fault, in `units`).
pub fn named(current: &Scenario, pinned: &[PinnedFlight], units: Units) -> Vec<Named> {
    pinned
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let name = legend_name(current, &p.scenario, units);
            let summary = match &p.flight {
                Ok(shared) => Ok(shared.flight.summary.clone()),
                Err(error) => {
                    Err(format!("does not fly: {}", error_message(error, None, &p.scenario, units)))
                }
            };
            Named { index: i, look: LineLook::Pinned(p.look), name, summary }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulate_scenario;
    use std::cell::Cell;

    fn fly(scenario: &Scenario) -> Result<SharedFlight, ScenarioError> {
        let flight = simulate_scenario(scenario)?;
        Ok(SharedFlight { flight: Arc::new(flight), simulate_ms: 0.0, delay_advice: None })
    }

    fn with_thrust(thrust_n: f64) -> Scenario {
        let mut scenario = Scenario::default();
        crate::controls::Field::Thrust.write(&mut scenario, thrust_n);
        scenario
    }

    fn looks(pinned: &[PinnedFlight]) -> Vec<usize> {
        pinned.iter().map(|p| p.look).collect()
    }

    #[test]
    fn a_pinned_flight_keeps_its_look_and_simulation_while_others_come_and_go() {
        let (a, b, c) = (with_thrust(15_000.0), with_thrust(18_000.0), with_thrust(22_000.0));
        let first = pinned_flights(&[a.clone(), b.clone(), c.clone()], &[], fly);
        assert_eq!(looks(&first), [0, 1, 2]);
        // Removing b repaints neither a nor c, and flies neither again.
        let flown = Cell::new(0);
        let counting = |s: &Scenario| {
            flown.set(flown.get() + 1);
            fly(s)
        };
        let without_b = pinned_flights(&[a.clone(), c.clone()], &first, counting);
        assert_eq!(looks(&without_b), [0, 2]);
        assert_eq!(flown.get(), 0, "kept flights are not simulated again");
        assert_eq!(without_b[1], first[2], "the same simulation, not an equal one");
        // A new pin takes the lowest free look: b's.
        let d = with_thrust(25_000.0);
        let with_d = pinned_flights(&[a, c, d], &without_b, counting);
        assert_eq!(looks(&with_d), [0, 2, 1]);
        assert_eq!(flown.get(), 1, "only the new pin is simulated");
    }

    #[test]
    fn two_equal_pins_get_two_lines() {
        let a = with_thrust(15_000.0);
        let both = pinned_flights(&[a.clone(), a.clone()], &[], fly);
        assert_eq!(looks(&both), [0, 1]);
        let again = pinned_flights(&[a.clone(), a], &both, fly);
        assert_eq!(again[0], both[0]);
        assert_eq!(looks(&again), [0, 1]);
        assert!(same_list(&again, &[with_thrust(15_000.0), with_thrust(15_000.0)]));
        assert!(!same_list(&again, &[with_thrust(15_000.0)]));
    }

    #[test]
    fn the_pin_button_says_how_many_are_pinned() {
        assert_eq!(pin_label(0), "Pin this flight to compare");
        assert_eq!(pin_label(2), format!("Pin this flight (2 of {MAX_PINNED} pinned)"));
        assert_eq!(
            pin_label(MAX_PINNED),
            format!("Pin this flight ({MAX_PINNED} of {MAX_PINNED} pinned: remove one first)")
        );
    }

    #[test]
    fn a_pinned_flight_that_does_not_fly_names_the_control_not_the_member() {
        let mut broken = Scenario::default();
        broken.integrator.dt_s = 20.0;
        let pinned = pinned_flights(&[broken], &[], fly);
        let in_si = named(&Scenario::default(), &pinned, Units::Si);
        assert_eq!(
            in_si[0].summary,
            Err("does not fly: Time step: must be between 0.000 001 and 10 s, not 20 s".into())
        );
        assert_eq!(in_si[0].look, LineLook::Pinned(0));
        // In the page's units, which a pinned scenario does not carry.
        let mut loud = Scenario::default();
        crate::controls::Field::Thrust.write(&mut loud, 1e9);
        let pinned = pinned_flights(&[loud.to_pin()], &[], fly);
        let in_us = named(&Scenario::default(), &pinned, Units::UsCustomary);
        let said = in_us[0].summary.clone().unwrap_err();
        assert!(said.starts_with("does not fly: Thrust: must be between 0 and "), "{said}");
        assert!(said.ends_with(" lbf"), "{said}");
    }
}
