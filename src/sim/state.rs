//! The rocket's state vector and its rate of change.
//!
//! The mass is not integrated: within a phase it is a closed-form function of time (see
//! `vehicle.rs`), so no integrator can drive it below the dry mass.

use super::integrator::OdeState;

/// The state of a vertically flying rocket at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct State {
    /// Height above the pad, m.
    pub altitude_m: f64,
    /// Vertical velocity, m/s, positive upward.
    pub velocity_m_s: f64,
}

/// The time derivative of a [`State`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Rate {
    /// d(altitude)/dt, m/s.
    pub climb_m_s: f64,
    /// d(velocity)/dt, m/s².
    pub acceleration_m_s2: f64,
}

impl OdeState for State {
    type Rate = Rate;

    fn advanced(&self, dt_s: f64, rate: &Rate) -> State {
        State {
            altitude_m: self.altitude_m + dt_s * rate.climb_m_s,
            velocity_m_s: self.velocity_m_s + dt_s * rate.acceleration_m_s2,
        }
    }

    fn is_finite(&self) -> bool {
        self.altitude_m.is_finite() && self.velocity_m_s.is_finite()
    }
}
