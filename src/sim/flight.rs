//! The result of one simulation: time series, events and outcome.

use crate::format::{format_number, format_significant};
use crate::summary::Summary;
use std::fmt;

/// The rocket's state and forces at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time since ignition, s.
    pub t_s: f64,
    /// Height above the pad, m.
    pub altitude_m: f64,
    /// Vertical velocity, m/s, positive upward.
    pub velocity_m_s: f64,
    /// Vertical acceleration, m/s², positive upward (0 while held by the pad).
    pub acceleration_m_s2: f64,
    /// Total mass, kg.
    pub mass_kg: f64,
    /// Thrust, N.
    pub thrust_n: f64,
    /// Magnitude of the drag force, N (it acts against the velocity).
    pub drag_n: f64,
    /// Mach number: speed over the local speed of sound.
    pub mach: f64,
    /// Dynamic pressure ½ρv², Pa.
    pub dynamic_pressure_pa: f64,
}

impl Sample {
    /// Names of [`Sample::values`], unit-suffixed, in order (the CSV header's columns).
    pub const VALUE_NAMES: [&'static str; 9] = [
        "t_s",
        "altitude_m",
        "velocity_m_s",
        "acceleration_m_s2",
        "mass_kg",
        "thrust_n",
        "drag_n",
        "mach",
        "dynamic_pressure_pa",
    ];

    /// Every number the sample carries, in the order of [`Sample::VALUE_NAMES`].
    pub fn values(&self) -> [f64; 9] {
        [
            self.t_s,
            self.altitude_m,
            self.velocity_m_s,
            self.acceleration_m_s2,
            self.mass_kg,
            self.thrust_n,
            self.drag_n,
            self.mach,
            self.dynamic_pressure_pa,
        ]
    }
}

/// Where the rocket is over the ground at one instant, and how fast it moves along its path:
/// what a flight in three dimensions adds to its [`Sample`] (whose components are vertical).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Track {
    /// Distance east of the pad, m.
    pub east_m: f64,
    /// Distance north of the pad, m.
    pub north_m: f64,
    /// Speed along the path (magnitude of the velocity over the ground), m/s.
    pub speed_m_s: f64,
    /// The angle between the rocket's axis and its velocity through the air, degrees (0 for
    /// a rocket without a shape, which turns into the wind at once).
    pub angle_of_attack_deg: f64,
    /// The rocket's axis, nose-wards (east, north, up; a unit vector).
    pub axis: [f64; 3],
}

impl Track {
    /// The track of a vertical flight's `sample`: over the pad, at its vertical speed.
    pub fn over_the_pad(sample: &Sample) -> Track {
        Track {
            east_m: 0.0,
            north_m: 0.0,
            speed_m_s: sample.velocity_m_s.abs(),
            angle_of_attack_deg: 0.0,
            axis: [0.0, 0.0, 1.0],
        }
    }

    /// Horizontal distance from the pad, m.
    pub fn distance_m(&self) -> f64 {
        // Not `hypot`, whose last bits differ between platforms.
        (self.east_m * self.east_m + self.north_m * self.north_m).sqrt()
    }

    /// Bearing from the pad, degrees clockwise from north in [0, 360); `None` at the pad.
    pub fn bearing_deg(&self) -> Option<f64> {
        if self.east_m == 0.0 && self.north_m == 0.0 {
            return None;
        }
        let degrees = crate::angles::atan2_deg(self.east_m, self.north_m);
        Some(if degrees < 0.0 { degrees + 360.0 } else { degrees })
    }
}

/// The kinds of discrete change in a flight.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EventKind {
    /// Thrust first exceeds weight and the rocket leaves the pad.
    Liftoff,
    /// The rocket leaves the launch rail's end.
    RailExit,
    /// A stage's fuel is gone.
    Burnout,
    /// The spent stage below is dropped.
    Separation,
    /// A stage's motor starts (the first at t = 0 is not logged).
    Ignition,
    /// Highest point: the velocity turns from up to down.
    Apogee,
    /// The parachute opens.
    Deployment,
    /// Back at pad height.
    Landing,
}

impl EventKind {
    /// A name for people.
    pub fn label(self) -> &'static str {
        match self {
            EventKind::Liftoff => "Liftoff",
            EventKind::RailExit => "Rail exit",
            EventKind::Burnout => "Burnout",
            EventKind::Separation => "Separation",
            EventKind::Ignition => "Ignition",
            EventKind::Apogee => "Apogee",
            EventKind::Deployment => "Deployment",
            EventKind::Landing => "Landing",
        }
    }
}

/// A located event and the state at that instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// What happened.
    pub kind: EventKind,
    /// The stage it concerns (0 = the first, bottom stage), for burnout, separation and
    /// ignition; the active stage otherwise.
    pub stage: usize,
    /// The state when it happened.
    pub at: Sample,
    /// Where it happened over the ground, and the speed along the path.
    pub track: Track,
}

/// How the flight ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The rocket flew and came back to the ground.
    Landed,
    /// Thrust never exceeded weight while the first stage burnt.
    NoLiftoff {
        /// Thrust where it came closest to the weight (the constant thrust, or a thrust
        /// curve's value at one of its points), N.
        thrust_n: f64,
        /// Weight at that instant, N: on a tilted rail its share along the rail, m g cos θ.
        weight_n: f64,
        /// That instant, s: `None` at burnout, with all the fuel burnt.
        at_s: Option<f64>,
        /// What the two figures are.
        compared: Compared,
    },
    /// There was no fuel, so no thrust.
    NoFuel,
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Outcome::Landed => write!(f, "Flew and landed"),
            Outcome::NoLiftoff { thrust_n, weight_n, at_s, compared } => {
                let newtons = |value, digits| format!("{} N", format_significant(value, digits));
                let [thrust, weight] = distinct_figures([*thrust_n, *weight_n], &newtons);
                f.write_str(&no_liftoff_sentence(&thrust, &weight, *compared, *at_s))
            }
            Outcome::NoFuel => write!(f, "Does not lift off: there is no fuel to burn"),
        }
    }
}

/// What a rocket that does not lift off compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Compared {
    /// Its thrust and its weight (a vertical launch).
    Weight,
    /// Its thrust and its weight's share along a tilted rail, m g cos θ.
    WeightAlongRail,
    /// The upward part of its thrust, T cos θ, and its weight: tilted with no rail, nothing
    /// guides it, so it leaves the pad only once it can climb.
    UpwardThrust,
}

/// "Does not lift off: thrust 4 000 N is less than its weight 4 905 N, even with all its fuel
/// burnt", with the figures as written and what they compare.
pub fn no_liftoff_sentence(
    thrust: &str,
    weight: &str,
    compared: Compared,
    at_s: Option<f64>,
) -> String {
    let when = no_liftoff_when(at_s);
    match compared {
        Compared::Weight => {
            format!("Does not lift off: thrust {thrust} is less than its weight {weight}{when}")
        }
        Compared::WeightAlongRail => format!(
            "Does not lift off: thrust {thrust} is less than its weight along the rail {weight}{when}"
        ),
        Compared::UpwardThrust => format!(
            "Does not lift off: with no rail, the upward part of its thrust {thrust} is less than its weight {weight}{when}"
        ),
    }
}

/// How [`Outcome::NoLiftoff`] ends, after its figures: when they were taken.
pub fn no_liftoff_when(at_s: Option<f64>) -> String {
    match at_s {
        None => ", even with all its fuel burnt".to_string(),
        Some(t_s) => format!(" at t = {} s, where its thrust comes closest", format_number(t_s)),
    }
}

/// Two figures written by `format(value, significant digits)` with as few digits as tell them
/// apart (at least 4): two different figures never read the same.
pub fn distinct_figures(values: [f64; 2], format: &dyn Fn(f64, u32) -> String) -> [String; 2] {
    let written = |digits: u32| values.map(|value| format(value, digits));
    let distinct = |texts: &[String; 2]| texts[0] != texts[1] || values[0] == values[1];
    (4..=17).map(written).find(distinct).unwrap_or_else(|| written(17))
}

/// One simulated flight.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// The time series: every step's end, plus every event (twice where the acceleration jumps).
    pub samples: Vec<Sample>,
    /// Where each sample is over the ground, for a flight that leaves the vertical (tilted or
    /// in wind); empty for a vertical flight, which stays over the pad.
    pub track: Vec<Track>,
    /// The events in time order.
    pub events: Vec<Event>,
    /// How it ended.
    pub outcome: Outcome,
    /// The figures of merit.
    pub summary: Summary,
}

impl Flight {
    /// The first event of `kind`, if it happened.
    pub fn event(&self, kind: EventKind) -> Option<&Event> {
        self.events.iter().find(|event| event.kind == kind)
    }
}

/// The value `of` sample index at `t_s`: linear between the samples on either side (the later
/// value at an event's jump, the last one at the last sample's time), `None` outside them.
pub fn interpolated(samples: &[Sample], t_s: f64, of: impl Fn(usize) -> f64) -> Option<f64> {
    let (first, last) = (samples.first()?, samples.last()?);
    if !(first.t_s..=last.t_s).contains(&t_s) {
        return None;
    }
    let after = samples.partition_point(|s| s.t_s <= t_s);
    if after == samples.len() {
        return Some(of(samples.len() - 1));
    }
    let (a, b) = (&samples[after - 1], &samples[after]);
    let fraction = (t_s - a.t_s) / (b.t_s - a.t_s);
    Some(of(after - 1) + fraction * (of(after) - of(after - 1)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_figures_get_the_digits_that_tell_them_apart() {
        let format = |value: f64, digits| format_significant(value, digits);
        assert_eq!(distinct_figures([14.0912, 14.0949], &format), ["14.091", "14.095"]);
        assert_eq!(distinct_figures([4000.0, 4905.0], &format), ["4 000", "4 905"]);
        assert_eq!(distinct_figures([2.0, 2.0], &format), ["2", "2"], "equal values read equal");
    }
}
