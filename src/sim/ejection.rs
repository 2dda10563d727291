//! When a parachute fired by the motor's ejection charge opens, against apogee: for the
//! scenario's own delay and for each delay the motor is sold with, from one flight without the
//! parachute (until it opens, a flight with one is that flight).

use crate::flight::{interpolated, EventKind, Flight};
use crate::motor::EjectionDelays;
use crate::recovery::Deployment;
use crate::simulate::simulate_without_parachute;
use crate::{Scenario, ScenarioError};

/// Samples kept of the flight without a parachute: its speeds are read between them.
const SAMPLES_KEPT: usize = 4_000;

/// A parachute's opening at one delay after burnout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Opening {
    /// The delay after the last stage's burnout, s.
    pub delay_s: f64,
    /// When it opens, s from ignition.
    pub at_s: f64,
    /// When it opens after the apogee the rocket reaches without it, s (negative: before).
    pub after_apogee_s: f64,
    /// The rocket's speed along its path then, m/s; `None` if it has landed by then.
    pub speed_m_s: Option<f64>,
}

/// The openings of a parachute deployed at burnout plus a delay.
#[derive(Clone, Debug, PartialEq)]
pub struct DelayAdvice {
    /// The scenario's own delay.
    pub chosen: Opening,
    /// Each delay the last stage's motor is sold with that opens a parachute, ascending
    /// (none for a motor without a list: a constant one, a plugged one, a booster).
    pub offered: Vec<Opening>,
    /// The offered opening nearest to apogee, if any opens before landing.
    pub nearest: Option<Opening>,
    /// The name of the motor whose delays are offered, as in its file ("C6").
    pub motor_name: Option<String>,
}

/// The openings of `scenario`'s parachute, if it is deployed at burnout plus a delay (`None`
/// otherwise), or the scenario's error.
pub fn delay_advice(scenario: &Scenario) -> Result<Option<DelayAdvice>, ScenarioError> {
    let Some(Deployment::Burnout { delay_s }) = scenario.parachute.map(|p| p.deploy) else {
        return Ok(None);
    };
    let (flight, motor) = simulate_without_parachute(scenario, Some(SAMPLES_KEPT))?;
    let (Some(burnout), Some(apogee)) = (last_burnout_s(&flight), flight.event(EventKind::Apogee))
    else {
        return Ok(None);
    };
    let opening = |delay_s: f64| {
        let at_s = burnout + delay_s;
        let speed_m_s = speed_at(&flight, at_s);
        Opening { delay_s, at_s, after_apogee_s: at_s - apogee.at.t_s, speed_m_s }
    };
    let delays = motor.as_ref().and_then(|m| EjectionDelays::read(&m.delays));
    let offered: Vec<Opening> =
        delays.map_or_else(Vec::new, |d| d.for_recovery_s()).into_iter().map(opening).collect();
    let nearest = offered
        .iter()
        .filter(|o| o.speed_m_s.is_some())
        .min_by(|a, b| a.after_apogee_s.abs().total_cmp(&b.after_apogee_s.abs()))
        .copied();
    let motor_name = motor.map(|m| m.name);
    Ok(Some(DelayAdvice { chosen: opening(delay_s), offered, nearest, motor_name }))
}

/// When the last stage burns out, s.
fn last_burnout_s(flight: &Flight) -> Option<f64> {
    flight.events.iter().rev().find(|e| e.kind == EventKind::Burnout).map(|e| e.at.t_s)
}

/// The speed along the path at `t_s`, linear between the samples around it (the vertical
/// velocity's, for a vertical flight, so that it passes through zero at apogee); `None` after
/// the flight's last sample (on the ground).
fn speed_at(flight: &Flight, t_s: f64) -> Option<f64> {
    let samples = &flight.samples;
    match flight.track.len() == samples.len() {
        true => interpolated(samples, t_s, |i| flight.track[i].speed_m_s),
        false => interpolated(samples, t_s, |i| samples[i].velocity_m_s).map(f64::abs),
    }
}
