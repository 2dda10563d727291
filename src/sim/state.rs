//! The rocket's state vector and its rate of change.
//!
//! The mass is not integrated: within a phase it is a closed-form function of time (see
//! `vehicle.rs`), so no integrator can drive it below the dry mass.

use crate::dopri5::{scaled_rms_norm, ErrorNorm, Tolerance};
use crate::ode::OdeState;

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

impl ErrorNorm for State {
    const ZERO: State = State { altitude_m: 0.0, velocity_m_s: 0.0 };

    fn error_norm(&self, y_new: &State, error: &State, tolerance: &Tolerance) -> f64 {
        let parts = |s: &State| [s.altitude_m, s.velocity_m_s];
        scaled_rms_norm(&parts(error), &parts(self), &parts(y_new), tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rocket_state_norm_is_zero_for_no_error_and_finite_for_huge_values() {
        let tol = Tolerance::default();
        let y = State { altitude_m: 1000.0, velocity_m_s: -50.0 };
        assert_eq!(y.error_norm(&y, &State::ZERO, &tol), 0.0);
        let huge = State { altitude_m: 1e300, velocity_m_s: -1e300 };
        for (y0, error) in [(huge, huge), (State::ZERO, huge), (huge, State::ZERO)] {
            assert!(y0.error_norm(&y0, &error, &tol).is_finite());
        }
        let at_tolerance = State { altitude_m: tol.atol + tol.rtol * 1000.0, ..State::ZERO };
        let expected = (1.0_f64 / 2.0).sqrt(); // one of two components exactly at tolerance
        assert!((y.error_norm(&y, &at_tolerance, &tol) - expected).abs() < 1e-15);
    }
}
