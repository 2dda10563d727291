//! One integration step at a time, fixed or adaptive, never past a given stop time, with the
//! state anywhere inside the step for locating events.

use super::dopri5::{self, AcceptedStep, StepControl, Tolerance};
use super::integrator::Integrator;
use super::ode::System;
use super::scenario::IntegratorSettings;
use super::state::{Rate, State};

/// A step from `t0_s` to `t1_s`.
pub(crate) struct Step {
    pub t0_s: f64,
    pub t1_s: f64,
    pub y0: State,
    pub y1: State,
    rate0: Rate,
    method: Integrator,
    dense: Option<AcceptedStep<State>>,
}

impl Step {
    /// The state at `t_s` within the step: the method's own partial step from its start
    /// (Euler, RK4) or the continuous extension (Dormand–Prince).
    pub fn state_at(&self, f: &impl System<State>, t_s: f64) -> State {
        match &self.dense {
            Some(dense) => dense.state_at(t_s),
            None if t_s >= self.t1_s => self.y1,
            None => self.method.step(f, self.t0_s, &self.y0, t_s - self.t0_s, &self.rate0),
        }
    }
}

/// Chooses and takes steps; the last step is kept in place (it is large for the adaptive
/// method, and moving it every step cost more than the step itself).
pub(crate) struct Stepper {
    method: Integrator,
    dt_s: f64,
    control: StepControl,
    /// The adaptive method's proposal for its next step (`None` after a phase change).
    next_s: Option<f64>,
    last: Step,
}

impl Stepper {
    pub fn new(settings: &IntegratorSettings) -> Stepper {
        let tolerance = Tolerance { rtol: settings.rtol, atol: settings.atol };
        let control = StepControl { tolerance, ..StepControl::default() };
        let origin = State::default();
        let last = Step {
            t0_s: 0.0,
            t1_s: 0.0,
            y0: origin,
            y1: origin,
            rate0: Rate::default(),
            method: settings.method,
            dense: None,
        };
        Stepper { method: settings.method, dt_s: settings.dt_s, control, next_s: None, last }
    }

    /// Forgets the adaptive step size: the dynamics changed at an event.
    pub fn restart(&mut self) {
        self.next_s = None;
    }

    /// Takes a step from `(t_s, y)` with `rate = f(t_s, y)`, ending at `t_stop_s` if it would
    /// reach it; [`Stepper::last`] is then that step.
    pub fn step<F>(
        &mut self,
        f: &F,
        t_s: f64,
        y: &State,
        rate: &Rate,
        t_stop_s: f64,
    ) -> Result<(), String>
    where
        F: System<State>,
    {
        let last = &mut self.last;
        (last.t0_s, last.y0, last.rate0) = (t_s, *y, *rate);
        if !self.method.is_adaptive() {
            last.t1_s = fixed_step_end_s(self.dt_s, t_s, t_stop_s);
            last.y1 = self.method.step(f, t_s, y, last.t1_s - t_s, rate);
            return Ok(());
        }
        let control = &self.control;
        let h_try_s = self
            .next_s
            .unwrap_or_else(|| dopri5::initial_step_s(f, t_s, y, rate, t_stop_s, control));
        let accepted =
            dopri5::step(f, t_s, y, rate, h_try_s, t_stop_s, control).map_err(|e| e.to_string())?;
        self.next_s = Some(accepted.next_step_s);
        (last.t1_s, last.y1) = (accepted.t1_s, accepted.y1);
        last.dense = Some(accepted);
        Ok(())
    }

    /// The step from `(t0_s, y0)` to `t1_s` again, by the same method (for the adaptive one,
    /// without error control: the step was accepted once), in the same equations `f`.
    pub fn retake<F: System<State>>(&self, f: &F, t0_s: f64, y0: &State, t1_s: f64) -> Step {
        let rate0 = f.rate(t0_s, y0);
        let (y1, dense) = if self.method.is_adaptive() {
            let dense = dopri5::step_to(f, t0_s, y0, &rate0, t1_s);
            (dense.y1, Some(dense))
        } else {
            (self.method.step(f, t0_s, y0, t1_s - t0_s, &rate0), None)
        };
        Step { t0_s, t1_s, y0: *y0, y1, rate0, method: self.method, dense }
    }

    /// The last step taken.
    pub fn last(&self) -> &Step {
        &self.last
    }
}

/// End of a fixed step: `t_s + dt_s`, or the stop time when it is at most a step away. The
/// tolerance absorbs the rounding of t accumulated over many steps, so that no step of a few
/// ulps is left before a scheduled event.
pub(crate) fn fixed_step_end_s(dt_s: f64, t_s: f64, t_stop_s: f64) -> f64 {
    let rounding_s = 1e-9 * (t_stop_s.abs() + dt_s);
    if t_stop_s.is_finite() && t_stop_s - t_s <= dt_s + rounding_s {
        t_stop_s
    } else {
        t_s + dt_s
    }
}
