//! The values each member of a scenario accepts: wide enough for real rockets from a 10 g
//! model to a Saturn V, narrow enough that every force, mass and time the simulation forms
//! stays a finite, meaningful double. Checked once, in
//! [`Scenario::validate`](crate::Scenario::validate), member by member before any relation
//! between members, so that an error names the member whose value is out of range.
//!
//! Reference figures for the upper ends: Saturn V at liftoff 2 950 t, first-stage thrust
//! 35.1 MN, propellant flow ~13 t/s, diameter 10.1 m (80 m²) (NASA, *Saturn V Flight Manual
//! SA-503*, MSFC-MAN-503, 1968, §1 and §2). Lower ends: an Estes C6 motor burns 10.8 g of
//! propellant at about 6 g/s (the built-in `Estes_C6.eng`).

use crate::format::{format_number, format_with_unit};
use std::fmt;

/// A closed (or, at its lower end, open) interval of accepted values, with their unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest accepted value (excluded when `min_excluded`).
    pub min: f64,
    /// Whether `min` itself is refused (the value must be more than it).
    pub min_excluded: bool,
    /// Largest accepted value.
    pub max: f64,
    /// The unit, as shown after numbers ("kg", "m²"; empty for pure numbers).
    pub unit: &'static str,
}

impl Range {
    /// `[min, max]` in `unit`.
    pub const fn closed(min: f64, max: f64, unit: &'static str) -> Range {
        Range { min, min_excluded: false, max, unit }
    }

    /// `(min, max]` in `unit`.
    pub const fn above(min: f64, max: f64, unit: &'static str) -> Range {
        Range { min, min_excluded: true, max, unit }
    }

    /// Whether `value` is accepted (never for NaN).
    pub fn contains(&self, value: f64) -> bool {
        let above_min = if self.min_excluded { value > self.min } else { value >= self.min };
        above_min && value <= self.max
    }

    /// `value` followed by the unit, as messages show it: "1 500 kg".
    pub fn with_unit(&self, value: f64) -> String {
        format_with_unit(value, self.unit)
    }
}

impl fmt::Display for Range {
    /// "between 0 and 100 000 000 N", "more than 0 and at most 1 000 000 m".
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (min, max) = (format_number(self.min), self.with_unit(self.max));
        if self.min_excluded {
            write!(f, "more than {min} and at most {max}")
        } else {
            write!(f, "between {min} and {max}")
        }
    }
}

/// A stage's dry mass: from 0.1 g (the body of the smallest model rocket, without its motor)
/// to 10 000 t (over three times a Saturn V at liftoff).
pub const DRY_MASS: Range = Range::closed(1e-4, 1e7, "kg");
/// A constant motor's fuel: none, up to 10 000 t.
pub const FUEL_MASS: Range = Range::closed(0.0, 1e7, "kg");
/// A constant motor's thrust: none, up to 100 MN (about three Saturn V first stages).
pub const THRUST: Range = Range::closed(0.0, 1e8, "N");
/// A constant motor's burn rate: up to 100 t/s (about eight Saturn V first stages).
pub const BURN_RATE: Range = Range::closed(0.0, 1e5, "kg/s");
/// The reference area: up to 100 m² (a body of 11 m diameter).
pub const AREA: Range = Range::closed(0.0, 100.0, "m²");
/// A drag coefficient (the rocket's, a Cd–Mach table's, a canopy's): up to 5, past a flat
/// plate (1.28) or a hemispherical cup (1.42) (Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3).
pub const DRAG_COEFFICIENT: Range = Range::closed(0.0, 5.0, "");
/// A Mach number in a Cd–Mach table: up to Mach 50, past any rocket in the atmosphere.
pub const MACH: Range = Range::closed(0.0, 50.0, "");
/// Most points of a Cd–Mach table: published tables have tens; this bounds the work of
/// checking one and refuses only damaged or generated files.
pub const MAX_TABLE_POINTS: usize = 1_000;
/// A parachute's nominal diameter: up to 100 m (the largest canopies flown are about 40 m).
pub const CHUTE_DIAMETER: Range = Range::closed(0.0, 100.0, "m");
/// A delay (stage ignition after the burnout below, parachute opening): up to an hour.
pub const DELAY: Range = Range::closed(0.0, 3600.0, "s");
/// An opening altitude on the way down: above the pad, up to 1 000 km.
pub const DEPLOY_ALTITUDE: Range = Range::above(0.0, 1e6, "m");
/// The time step (or output interval): from 1 µs to 10 s. Below 1 µs no flight fits the step
/// budget; steps of seconds show the report's Euler at its worst, which is worth seeing.
pub const TIME_STEP: Range = Range::closed(1e-6, 10.0, "s");
/// Dormand–Prince tolerances: from 1e-14 (a few hundred ulps of the largest values, about
/// where error control stops making sense in doubles) to 0.01 (looser and the adaptive steps
/// miss the flight's shape).
pub const TOLERANCE: Range = Range::closed(1e-14, 1e-2, "");
/// A launch rail's length: none, up to 100 m (club rails are 1–6 m; a sounding rocket's
/// tower some tens).
pub const RAIL_LENGTH: Range = Range::closed(0.0, 100.0, "m");
/// A rail's tilt from the vertical: up to 85° (a launch nearly along the ground is not a
/// launch; safety codes allow 20° or 30°, NAR Model Rocket Safety Code §8).
pub const RAIL_TILT: Range = Range::closed(0.0, 85.0, "°");
/// A bearing, degrees clockwise from north.
pub const BEARING: Range = Range::closed(0.0, 360.0, "°");
/// A wind's speed: up to 100 m/s (past any wind a rocket is launched in; a hurricane's).
pub const WIND_SPEED: Range = Range::closed(0.0, 100.0, "m/s");
/// A power law's reference height: above the ground, up to 1 000 m.
pub const WIND_REFERENCE_HEIGHT: Range = Range::above(0.0, 1000.0, "m");
/// A power law's exponent: from 0 (constant) to 1 (wind proportional to height); measured
/// values lie between about 0.06 and 0.6 (Peterson & Hennessey 1978).
pub const WIND_EXPONENT: Range = Range::closed(0.0, 1.0, "");
/// A rocket's length: more than 0, up to 200 m (a Saturn V is
/// 110.6 m, NASA MSFC-MAN-503).
pub const ROCKET_LENGTH: Range = Range::above(0.0, 200.0, "m");
/// A station along the rocket from the nose tip (fins, centre of gravity): up to 200 m.
pub const STATION: Range = Range::closed(0.0, 200.0, "m");
/// A nose's length: more than 0, up to 50 m.
pub const NOSE_LENGTH: Range = Range::above(0.0, 50.0, "m");
/// A fin's root chord or span: more than 0, up to 50 m.
pub const FIN_SIZE: Range = Range::above(0.0, 50.0, "m");
/// A fin's tip chord or its leading edge's sweep: none, up to 50 m.
pub const FIN_OFFSET: Range = Range::closed(0.0, 50.0, "m");
/// A moment of inertia about the CG: more than 0, up to 10¹⁰ kg m² (a Saturn V as a uniform
/// rod, m L²/12, is about 3·10⁹).
pub const INERTIA: Range = Range::above(0.0, 1e10, "kg m²");
/// How many fins a shape may have besides none: fewer than three cannot steer a rocket in
/// every plane, and eight is the most the scenario takes (the fins' slope is summed linearly
/// in their number, as physics.md §7 writes Barrowman's; TR-11 gives small corrections for
/// five, seven and eight, not applied).
pub const FIN_COUNTS: std::ops::RangeInclusive<u32> = 3..=8;

/// A dispersion's uncertainty, one standard deviation: up to 30 % (cut at three, a draw is then
/// at most 90 % off, and still positive).
pub const UNCERTAINTY: Range = Range::closed(0.0, 30.0, "%");
/// A dispersion's uncertainty of the wind's direction, one standard deviation: up to 90°
/// (a wind that veers by a quarter turn; three of them, cut, turn it right round).
pub const DIRECTION_UNCERTAINTY: Range = Range::closed(0.0, 90.0, "°");
/// A dispersion's uncertainty of the rail's tilt: up to 10° (a rail set up by eye is within a
/// few degrees of its mark).
pub const TILT_UNCERTAINTY: Range = Range::closed(0.0, 10.0, "°");
/// A dispersion's number of flights: up to a million (about a minute natively on two cores).
pub const DISPERSION_FLIGHTS: Range = Range::closed(1.0, 1e6, "");
/// A dispersion's target apogee and its tolerance: up to 10 000 km.
pub const TARGET: Range = Range::closed(0.0, 1e7, "m");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_say_their_ends_as_the_page_shows_numbers() {
        assert_eq!(TIME_STEP.to_string(), "between 0.000 001 and 10 s");
        assert_eq!(THRUST.to_string(), "between 0 and 100 000 000 N");
        assert_eq!(DEPLOY_ALTITUDE.to_string(), "more than 0 and at most 1 000 000 m");
        assert_eq!(DRAG_COEFFICIENT.to_string(), "between 0 and 5");
    }

    #[test]
    fn ranges_refuse_nan_and_their_open_end() {
        assert!(!THRUST.contains(f64::NAN));
        assert!(!DEPLOY_ALTITUDE.contains(0.0));
        assert!(DEPLOY_ALTITUDE.contains(1e6));
        assert!(!THRUST.contains(f64::INFINITY));
        assert!(THRUST.contains(0.0) && THRUST.contains(1e8) && !THRUST.contains(1.0000001e8));
    }
}
