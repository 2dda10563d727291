//! The figures of merit of a flight, read off its samples and events.

use super::flight::{Event, EventKind, Sample};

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
    /// Largest upward acceleration, m/s².
    pub max_acceleration_m_s2: f64,
    /// Largest deceleration (magnitude of the most negative acceleration), m/s².
    pub max_deceleration_m_s2: f64,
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
}

impl Summary {
    /// Summarises a flight from its time series and events (the descent rate, which needs
    /// the model, is left `None` for the caller).
    pub fn of(samples: &[Sample], events: &[Event]) -> Summary {
        let mut extremes = Extremes::default();
        samples.iter().for_each(|s| extremes.include(s));
        Summary::from_extremes(&extremes, events)
    }

    /// Summarises a flight from extremes gathered while it was simulated, and its events.
    pub(crate) fn from_extremes(extremes: &Extremes, events: &[Event]) -> Summary {
        let at = |kind| events.iter().find(|e| e.kind == kind).map(|e| e.at);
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
        Summary {
            apogee_m: extremes.altitude_m,
            apogee_time_s: highest.map(|e| e.at.t_s),
            max_speed_m_s: extremes.speed_m_s,
            max_acceleration_m_s2: extremes.acceleration_m_s2,
            max_deceleration_m_s2: extremes.deceleration_m_s2,
            max_mach: extremes.mach.0,
            max_mach_time_s: extremes.mach.1,
            max_dynamic_pressure_pa: extremes.dynamic_pressure_pa.0,
            max_dynamic_pressure_time_s: extremes.dynamic_pressure_pa.1,
            burnout: stage_burnouts.first().copied(),
            stage_burnouts,
            liftoff_time_s: liftoff.map(|s| s.t_s),
            deployment_speed_m_s: at(EventKind::Deployment).map(|s| s.velocity_m_s.abs()),
            descent_rate_m_s: None,
            flight_time_s: liftoff.zip(landing).map(|(up, down)| down.t_s - up.t_s),
            impact_speed_m_s: landing.map(|s| s.velocity_m_s.abs()),
        }
    }
}

/// The largest values over a time series (each at least 0), gathered sample by sample; Mach
/// and dynamic pressure with their times.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Extremes {
    altitude_m: f64,
    speed_m_s: f64,
    acceleration_m_s2: f64,
    deceleration_m_s2: f64,
    mach: (f64, f64),
    dynamic_pressure_pa: (f64, f64),
}

impl Extremes {
    /// Takes `s` into account.
    #[inline]
    pub fn include(&mut self, s: &Sample) {
        raise(&mut self.altitude_m, s.altitude_m);
        raise(&mut self.speed_m_s, s.velocity_m_s.abs());
        raise(&mut self.acceleration_m_s2, s.acceleration_m_s2);
        raise(&mut self.deceleration_m_s2, -s.acceleration_m_s2);
        if s.mach > self.mach.0 {
            self.mach = (s.mach, s.t_s);
        }
        if s.dynamic_pressure_pa > self.dynamic_pressure_pa.0 {
            self.dynamic_pressure_pa = (s.dynamic_pressure_pa, s.t_s);
        }
    }
}

/// Raises `largest` to `value` if it is larger, ignoring a NaN `value` as `f64::max` does.
/// Not `f64::max` itself: in wasm that is a call to libm's `fmax` (for its NaN rules on both
/// arguments), and this runs at every step.
#[inline(always)]
fn raise(largest: &mut f64, value: f64) {
    if value > *largest {
        *largest = value;
    }
}
