//! The figures of merit of a flight: its events' states and the maxima located over every
//! integration step (`peaks.rs`). Each maximum is over the whole flight and at least 0.

use crate::flight::{Event, EventKind, Sample, Track};
use crate::peaks::{Located, Peak};

/// Time, altitude and velocity at one event.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventState {
    /// Time since ignition, s.
    pub t_s: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// Vertical velocity, m/s, positive upward.
    pub velocity_m_s: f64,
}

impl From<&Sample> for EventState {
    fn from(sample: &Sample) -> Self {
        EventState {
            t_s: sample.t_s,
            altitude_m: sample.altitude_m,
            velocity_m_s: sample.velocity_m_s,
        }
    }
}

/// The summary of a flight. Figures of events that did not happen are `None`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// Highest altitude reached, m (0 if the rocket never left the pad).
    pub apogee_m: f64,
    /// Time of apogee, s.
    pub apogee_time_s: Option<f64>,
    /// Largest speed (magnitude of velocity), m/s.
    pub max_speed_m_s: f64,
    /// When the largest speed was reached, s.
    pub max_speed_time_s: f64,
    /// Largest upward acceleration, m/s².
    pub max_acceleration_m_s2: f64,
    /// When the largest acceleration was reached, s.
    pub max_acceleration_time_s: f64,
    /// Largest deceleration (magnitude of the most negative acceleration), m/s².
    pub max_deceleration_m_s2: f64,
    /// When the largest deceleration was reached, s.
    pub max_deceleration_time_s: f64,
    /// Largest Mach number.
    pub max_mach: f64,
    /// When the largest Mach number was reached, s.
    pub max_mach_time_s: f64,
    /// Largest dynamic pressure ½ρv², Pa.
    pub max_dynamic_pressure_pa: f64,
    /// When the largest dynamic pressure was reached, s.
    pub max_dynamic_pressure_time_s: f64,
    /// State at the first stage's burnout.
    pub burnout: Option<EventState>,
    /// State at each stage's burnout, in stage order.
    pub stage_burnouts: Vec<EventState>,
    /// Liftoff time, s.
    pub liftoff_time_s: Option<f64>,
    /// Speed when the parachute opened, m/s.
    pub deployment_speed_m_s: Option<f64>,
    /// Steady descent speed under the open parachute at the pad, m/s.
    pub descent_rate_m_s: Option<f64>,
    /// Time from liftoff to landing, s.
    pub flight_time_s: Option<f64>,
    /// Speed at landing, m/s.
    pub impact_speed_m_s: Option<f64>,
    /// When the rocket left the launch rail's end, s (`None` without a rail).
    pub rail_exit_time_s: Option<f64>,
    /// Its speed then, m/s.
    pub rail_exit_speed_m_s: Option<f64>,
    /// Horizontal distance of the apogee from the pad, m.
    pub apogee_distance_m: Option<f64>,
    /// Bearing of the apogee from the pad, degrees clockwise from north (`None` over the pad).
    pub apogee_bearing_deg: Option<f64>,
    /// Where it landed: distance east of the pad, m.
    pub landing_east_m: Option<f64>,
    /// Distance north of the pad, m.
    pub landing_north_m: Option<f64>,
    /// Horizontal distance of the landing from the pad, m.
    pub landing_distance_m: Option<f64>,
    /// Bearing of the landing from the pad, degrees clockwise from north (`None` on the pad).
    pub landing_bearing_deg: Option<f64>,
    /// Straight horizontal distance from where the parachute opened to where it landed, m.
    pub drift_m: Option<f64>,
    /// Largest horizontal distance from the pad, m.
    pub max_horizontal_distance_m: f64,
    /// When it was reached, s.
    pub max_horizontal_distance_time_s: f64,
    /// Flight-path angle at the first stage's burnout, degrees above the horizontal.
    pub burnout_path_angle_deg: Option<f64>,
    /// Largest angle of attack, degrees (`None` for a rocket without a shape, which turns
    /// into the wind at once).
    pub max_angle_of_attack_deg: Option<f64>,
    /// When it was reached, s.
    pub max_angle_of_attack_time_s: Option<f64>,
    /// The static margin at liftoff, calibers (`None` without a shape).
    pub static_margin_cal: Option<f64>,
    /// What a flyer should know before launching this rocket.
    pub warnings: Vec<Warning>,
}

/// A launch-field warning about a flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Warning {
    /// It leaves the rail slower than [`SAFE_RAIL_EXIT_SPEED_M_S`].
    SlowRailExit {
        /// The rail exit speed, m/s.
        speed_m_s: f64,
        /// Whether the model turns the rocket into the wind at once (it has no shape).
        turns_at_once: bool,
    },
    /// Its centre of pressure is ahead of its centre of gravity: it tumbles.
    Unstable {
        /// The static margin, calibers (below 0).
        margin_cal: f64,
    },
    /// Its static margin is under [`crate::shape::MARGINAL_CAL`].
    Marginal {
        /// The static margin, calibers.
        margin_cal: f64,
    },
    /// It flies tilted or in wind with no rail to guide it.
    NoRail,
    /// Its parachute opens faster than [`SAFE_DEPLOYMENT_SPEED_M_S`].
    FastDeployment {
        /// The speed when it opens, m/s.
        speed_m_s: f64,
        /// Whether it opens at a delay after burnout (which another delay can move).
        after_burnout: bool,
    },
}

/// The fastest a parachute is opened without a warning: OpenRocket warns of a "recovery device
/// deployment at high speed" above 20 m/s (`BasicEventSimulationEngine`, its check of the
/// rocket's velocity at deployment): faster, the opening shock can tear a model rocket's
/// canopy or shock cord, or the cord cut ("zipper") the body tube.
pub const SAFE_DEPLOYMENT_SPEED_M_S: f64 = 20.0;

/// The common guideline for the least rail exit speed of a stable flight: about 15 m/s
/// (50 ft/s) (`shared/reference/physics.md` §6; the figure RockSim and OpenRocket users quote
/// for fins to steer the rocket before the wind turns it).
pub const SAFE_RAIL_EXIT_SPEED_M_S: f64 = 15.0;

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::SlowRailExit { speed_m_s, turns_at_once } => {
                write!(
                    f,
                    "It leaves the rail at {} m/s, under the {} m/s a stable flight needs: a \
                     longer rail or a stronger motor helps.",
                    crate::format::format_significant(*speed_m_s, 3),
                    crate::format::format_number(SAFE_RAIL_EXIT_SPEED_M_S)
                )?;
                if *turns_at_once {
                    f.write_str(
                        " This model turns the rocket into the wind at once, so in wind a slow \
                         rocket flies differently from what it shows: give it a shape to see \
                         how it turns.",
                    )?;
                }
                Ok(())
            }
            Warning::Unstable { margin_cal } => write!(
                f,
                "It is unstable: its centre of pressure is {} calibers ahead of its centre of \
                 gravity, so it will tumble. Bigger fins, fins further back or weight in the \
                 nose move them apart.",
                crate::format::format_significant(-margin_cal, 2)
            ),
            Warning::Marginal { margin_cal } => write!(
                f,
                "Its static margin is only {} calibers, under the {} caliber a stable flight \
                 needs (1 to 2 is the usual aim): bigger fins or weight in the nose help.",
                crate::format::format_significant(*margin_cal, 2),
                crate::format::format_number(crate::shape::MARGINAL_CAL)
            ),
            Warning::FastDeployment { speed_m_s, after_burnout } => {
                write!(
                    f,
                    "The parachute opens at {} m/s, faster than {} m/s: the shock can tear a \
                     real parachute or its shock cord.",
                    crate::format::format_significant(*speed_m_s, 3),
                    crate::format::format_number(SAFE_DEPLOYMENT_SPEED_M_S)
                )?;
                if *after_burnout {
                    f.write_str(" A delay that opens it nearer apogee helps.")?;
                }
                Ok(())
            }
            Warning::NoRail => f.write_str(
                "There is no launch rail: tilted or in wind, nothing guides the rocket as it \
                 lifts off, and unless its thrust is several times its weight it turns over or \
                 into the wind at once. Give it a rail (1 m for a model rocket).",
            ),
        }
    }
}

impl Summary {
    /// Whether every figure is finite (a figure of an event that did not happen is).
    pub fn is_finite(&self) -> bool {
        let optional = [
            self.apogee_time_s,
            self.liftoff_time_s,
            self.deployment_speed_m_s,
            self.descent_rate_m_s,
            self.flight_time_s,
            self.impact_speed_m_s,
            self.rail_exit_time_s,
            self.rail_exit_speed_m_s,
            self.apogee_distance_m,
            self.apogee_bearing_deg,
            self.landing_east_m,
            self.landing_north_m,
            self.landing_distance_m,
            self.landing_bearing_deg,
            self.drift_m,
            self.burnout_path_angle_deg,
            self.max_angle_of_attack_deg,
            self.max_angle_of_attack_time_s,
            self.static_margin_cal,
        ];
        let always = [
            self.apogee_m,
            self.max_speed_m_s,
            self.max_speed_time_s,
            self.max_acceleration_m_s2,
            self.max_acceleration_time_s,
            self.max_deceleration_m_s2,
            self.max_deceleration_time_s,
            self.max_mach,
            self.max_mach_time_s,
            self.max_dynamic_pressure_pa,
            self.max_dynamic_pressure_time_s,
            self.max_horizontal_distance_m,
            self.max_horizontal_distance_time_s,
        ];
        let burnouts =
            self.stage_burnouts.iter().flat_map(|b| [b.t_s, b.altitude_m, b.velocity_m_s]);
        always.into_iter().chain(optional.into_iter().flatten()).chain(burnouts).all(f64::is_finite)
    }

    /// Summarises a flight from the maxima located while it was simulated, its events, and its
    /// highest sample other than at a step end: the apogee is the highest apogee event, or that
    /// sample where it is higher, so that no sample is above the reported apogee.
    pub(crate) fn new(located: &Located, events: &[Event], highest_sample: Peak) -> Summary {
        let event = |kind| events.iter().find(|e: &&Event| e.kind == kind);
        let at = |kind| event(kind).map(|e| e.at);
        let liftoff = at(EventKind::Liftoff);
        let landing = at(EventKind::Landing);
        let burnouts =
            events.iter().filter(|e| e.kind == EventKind::Burnout).map(|e| EventState::from(&e.at));
        let stage_burnouts: Vec<EventState> = burnouts.collect();
        // A stage lit after a coast makes a second apogee: the summary's is the highest.
        let highest = events
            .iter()
            .filter(|e| e.kind == EventKind::Apogee)
            .max_by(|a, b| a.at.altitude_m.total_cmp(&b.at.altitude_m));
        let apogee_track = highest.map(|e| e.track);
        let (apogee_m, apogee_time_s) = match highest {
            Some(e) if e.at.altitude_m.max(0.0) >= highest_sample.value => {
                (e.at.altitude_m.max(0.0), Some(e.at.t_s))
            }
            _ if highest_sample.value > 0.0 => (highest_sample.value, Some(highest_sample.t_s)),
            _ => (0.0, None),
        };
        Summary {
            apogee_m,
            apogee_time_s,
            max_speed_m_s: located.speed_m_s.value,
            max_speed_time_s: located.speed_m_s.t_s,
            max_acceleration_m_s2: located.acceleration_m_s2.value,
            max_acceleration_time_s: located.acceleration_m_s2.t_s,
            max_deceleration_m_s2: located.deceleration_m_s2.value,
            max_deceleration_time_s: located.deceleration_m_s2.t_s,
            max_mach: located.mach.value,
            max_mach_time_s: located.mach.t_s,
            max_dynamic_pressure_pa: located.dynamic_pressure_pa.value,
            max_dynamic_pressure_time_s: located.dynamic_pressure_pa.t_s,
            burnout: stage_burnouts.first().copied(),
            stage_burnouts,
            liftoff_time_s: liftoff.map(|s| s.t_s),
            deployment_speed_m_s: event(EventKind::Deployment).map(|e| e.track.speed_m_s),
            descent_rate_m_s: None,
            flight_time_s: liftoff.zip(landing).map(|(up, down)| down.t_s - up.t_s),
            impact_speed_m_s: event(EventKind::Landing).map(|e| e.track.speed_m_s),
            ..Summary::over_the_ground(located, events, apogee_track)
        }
    }

    /// The figures over the ground: the rail exit, where the apogee and the landing are, the
    /// drift under the parachute, the largest distance, the path's angle at burnout.
    fn over_the_ground(located: &Located, events: &[Event], apogee: Option<Track>) -> Summary {
        let track = |kind| events.iter().find(|e: &&Event| e.kind == kind).map(|e| e.track);
        let rail_exit = events.iter().find(|e| e.kind == EventKind::RailExit);
        let landing = track(EventKind::Landing);
        let drift_m = track(EventKind::Deployment).zip(landing).map(|(open, down)| {
            let moved = Track {
                east_m: down.east_m - open.east_m,
                north_m: down.north_m - open.north_m,
                ..Track::default()
            };
            moved.distance_m()
        });
        let burnout = events.iter().find(|e| e.kind == EventKind::Burnout);
        Summary {
            rail_exit_time_s: rail_exit.map(|e| e.at.t_s),
            rail_exit_speed_m_s: rail_exit.map(|e| e.track.speed_m_s),
            apogee_distance_m: apogee.map(|t| t.distance_m()),
            apogee_bearing_deg: apogee.and_then(|t| t.bearing_deg()),
            landing_east_m: landing.map(|t| t.east_m),
            landing_north_m: landing.map(|t| t.north_m),
            landing_distance_m: landing.map(|t| t.distance_m()),
            landing_bearing_deg: landing.and_then(|t| t.bearing_deg()),
            drift_m,
            max_horizontal_distance_m: located.horizontal_distance_m.value,
            max_horizontal_distance_time_s: located.horizontal_distance_m.t_s,
            burnout_path_angle_deg: burnout.and_then(|e| path_angle_deg(&e.at, &e.track)),
            ..Summary::default()
        }
    }
}

/// The angle of the velocity above the horizontal, degrees (`None` at rest).
fn path_angle_deg(sample: &Sample, track: &Track) -> Option<f64> {
    let climb_m_s = sample.velocity_m_s;
    let horizontal_m_s =
        (track.speed_m_s * track.speed_m_s - climb_m_s * climb_m_s).max(0.0).sqrt();
    (track.speed_m_s > 0.0).then(|| crate::angles::atan2_deg(climb_m_s, horizontal_m_s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_summary_is_finite_unless_a_figure_is_not() {
        assert!(Summary::default().is_finite(), "no events: every figure absent or 0");
        let infinite_q = Summary { max_dynamic_pressure_pa: f64::INFINITY, ..Summary::default() };
        assert!(!infinite_q.is_finite());
        let nan_impact = Summary { impact_speed_m_s: Some(f64::NAN), ..Summary::default() };
        assert!(!nan_impact.is_finite());
        let burnout = EventState { velocity_m_s: f64::NEG_INFINITY, ..EventState::default() };
        let bad_burnout = Summary { stage_burnouts: vec![burnout], ..Summary::default() };
        assert!(!bad_burnout.is_finite());
    }
}
