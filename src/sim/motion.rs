//! What the flight driver needs of a kind of motion: its state, the equations of a phase, what
//! it records at an instant, and the vertical motion the events watch (altitude, climb). The
//! driver is written once over this, for the vertical flight of `state.rs` and the flight in
//! three dimensions of `spatial.rs`.

use crate::dopri5::ErrorNorm;
use crate::dynamics::{Model, Phase};
use crate::flight::{Sample, Track};
use crate::launch::Rail;
use crate::ode::System;
use crate::turning::Swing;
use std::fmt::Debug;

/// A kind of motion the driver can fly.
pub(crate) trait Motion: ErrorNorm<Rate: Default> + Default + PartialEq + Debug {
    /// What is recorded at an instant: the sample, and what this motion adds to it.
    type Record: Copy + PartialEq + Debug;
    /// The equations of motion of one phase, by value.
    type Equations<'m>: System<Self> + Copy;

    /// The state at rest on the pad of a flight of `model`.
    fn on_the_pad(_model: &Model) -> Self {
        Self::default()
    }
    /// Height above the pad, m.
    fn altitude_m(&self) -> f64;
    /// Vertical velocity, m/s, positive upward.
    fn climb_m_s(&self) -> f64;
    /// Whether leaving the rail changes this motion's equations (so that the step is cut
    /// there), or only marks a point of the flight (the vertical flight's rail is its path).
    fn rail_exit_changes_equations(&self) -> bool;
    /// Distance travelled along `rail` from the pad, m.
    fn rail_travel_m(&self, rail: &Rail) -> f64;
    /// The state at an apogee located here: not climbing.
    fn at_apogee(self) -> Self;
    /// The state at a landing located here: at the pad's height.
    fn on_the_ground(self) -> Self;
    /// Whether the fixed step of `dt_s` from this state, whose rate is `rate`, to `end` is
    /// beyond `limit`, the method's stability interval (see `simulate/checks.rs`).
    fn step_unstable(&self, rate: &Self::Rate, end: &Self::Record, dt_s: f64, limit: f64) -> bool;

    /// The equations of motion in `phase`.
    fn equations<'m>(model: &'m Model, phase: &Phase) -> Self::Equations<'m>;
    /// The record at `(t_s, y)`.
    fn record(f: &Self::Equations<'_>, t_s: f64, y: &Self) -> Self::Record;
    /// The record at `(t_s, y)` in `phase`, for the rare places that have no equations at
    /// hand (kept out of the hot paths' code).
    fn record_in(model: &Model, phase: &Phase, t_s: f64, y: &Self) -> Self::Record;
    /// The state's rate of change at `(t_s, y)` in `phase`, likewise.
    fn rate_in(model: &Model, phase: &Phase, t_s: f64, y: &Self) -> Self::Rate;
    /// The state's rate of change at a record's instant, without evaluating the forces again.
    fn rate_from(f: &Self::Equations<'_>, record: &Self::Record) -> Self::Rate;
    /// The record's sample.
    fn sample(record: &Self::Record) -> &Sample;
    /// How many of [`Motion::followed`]'s quantities this motion follows: a vertical flight
    /// has no horizontal distance to follow, and its hot loop no time to spend on it.
    const FOLLOWED: usize;
    /// The summary's followed quantities at a record (see `peaks.rs`): speed, acceleration,
    /// deceleration, Mach number, dynamic pressure, horizontal distance from the pad, angle of
    /// attack.
    fn followed(record: &Self::Record) -> [f64; 7];
    /// How the rocket swings about its centre of gravity at a record, for a motion that turns
    /// (see `turning.rs`): none for one that turns into the wind at once.
    fn swing(_record: &Self::Record) -> Option<Swing> {
        None
    }
    /// The track the flight keeps beside the record's sample: none for a vertical flight.
    fn kept_track(record: &Self::Record) -> Option<Track>;
}

/// The same equations, evaluated out of line: for the rare evaluations (locating events and
/// maxima inside a step, taking a step again), where copies of the inlined forces in every
/// method's stages only cost the bundle bytes. The same arithmetic, so the same bits.
#[derive(Clone, Copy)]
pub(crate) struct OutOfLine<'a, E>(pub &'a E);

impl<S: crate::ode::OdeState, E: System<S>> System<S> for OutOfLine<'_, E> {
    #[inline(always)]
    fn rate(&self, t_s: f64, state: &S) -> S::Rate {
        rate_out_of_line(self.0, t_s, state)
    }
}

#[inline(never)]
fn rate_out_of_line<S: crate::ode::OdeState, E: System<S>>(f: &E, t_s: f64, state: &S) -> S::Rate {
    f.rate(t_s, state)
}
