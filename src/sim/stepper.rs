//! One integration step at a time, fixed or adaptive, never past a given stop time, with the
//! state anywhere inside the step for locating events.

use crate::dopri5::{self, AcceptedStep, ErrorNorm, StepControl, StepError, Tolerance};
use crate::integrator::Integrator;
use crate::ode::System;
use crate::scenario::IntegratorSettings;

/// A step from `t0_s` to `t1_s`.
pub(crate) struct Step<S: ErrorNorm> {
    pub t0_s: f64,
    pub t1_s: f64,
    pub y0: S,
    pub y1: S,
    rate0: S::Rate,
    method: Integrator,
    dense: Option<AcceptedStep<S>>,
}

impl<S: ErrorNorm> Step<S> {
    /// The state at `t_s` within the step: the method's own partial step from its start
    /// (Euler, RK4) or the continuous extension (Dormand–Prince).
    pub fn state_at(&self, f: &impl System<S>, t_s: f64) -> S {
        match &self.dense {
            Some(dense) => dense.state_at(t_s),
            None if t_s >= self.t1_s => self.y1,
            None => self.method.step(f, self.t0_s, &self.y0, t_s - self.t0_s, &self.rate0),
        }
    }
}

/// Chooses and takes steps; the last step is kept in place (it is large for the adaptive
/// method, and moving it every step cost more than the step itself).
pub(crate) struct Stepper<S: ErrorNorm> {
    method: Integrator,
    dt_s: f64,
    control: StepControl,
    /// The adaptive method's proposal for its next step (`None` after a phase change).
    next_s: Option<f64>,
    last: Step<S>,
}

impl<S: ErrorNorm<Rate: Default> + Default> Stepper<S> {
    pub fn new(settings: &IntegratorSettings) -> Stepper<S> {
        let tolerance = Tolerance { rtol: settings.rtol, atol: settings.atol };
        let control = StepControl { tolerance, ..StepControl::default() };
        let origin = S::default();
        let last = Step {
            t0_s: 0.0,
            t1_s: 0.0,
            y0: origin,
            y1: origin,
            rate0: S::Rate::default(),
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
    /// reach it, else (for a fixed step) at the grid's next time `next_s`; [`Stepper::last`]
    /// is then that step. Returns the attempts it took (1 for a fixed step).
    pub fn step<F>(
        &mut self,
        f: &F,
        t_s: f64,
        y: &S,
        rate: &S::Rate,
        (next_s, t_stop_s): (f64, f64),
    ) -> Result<usize, StepError>
    where
        F: System<S>,
    {
        let last = &mut self.last;
        (last.t0_s, last.y0, last.rate0) = (t_s, *y, *rate);
        if !self.method.is_adaptive() {
            last.t1_s = fixed_step_end_s(next_s, t_s, self.dt_s, t_stop_s);
            last.y1 = self.method.step(f, t_s, y, last.t1_s - t_s, rate);
            return Ok(1);
        }
        let control = &self.control;
        let h_try_s = self
            .next_s
            .unwrap_or_else(|| dopri5::initial_step_s(f, t_s, y, rate, t_stop_s, control));
        let accepted = dopri5::step(f, t_s, y, rate, h_try_s, t_stop_s, control)?;
        self.next_s = Some(accepted.next_step_s);
        (last.t1_s, last.y1) = (accepted.t1_s, accepted.y1);
        last.dense = Some(accepted);
        Ok(1 + accepted.rejections as usize)
    }

    /// The step from `(t0_s, y0)` to `t1_s` again, by the same method (for the adaptive one,
    /// without error control: the step was accepted once), in the same equations `f`.
    pub fn retake<F: System<S>>(&self, f: &F, t0_s: f64, y0: &S, t1_s: f64) -> Step<S> {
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
    pub fn last(&self) -> &Step<S> {
        &self.last
    }
}

/// End of a fixed step: `next_s` (the grid's next time, about `t_s + dt_s`), or the stop time
/// when it is at most a step away. The tolerance absorbs rounding, so that no step of a few
/// ulps is left before a scheduled event.
#[inline(always)]
pub(crate) fn fixed_step_end_s(next_s: f64, t_s: f64, dt_s: f64, t_stop_s: f64) -> f64 {
    let rounding_s = 1e-9 * (t_stop_s.abs() + dt_s);
    if t_stop_s.is_finite() && t_stop_s - t_s <= dt_s + rounding_s {
        t_stop_s
    } else {
        next_s
    }
}

/// A fixed step as a short decimal where it is one: `dt = m / 10^d`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepSize {
    dt_s: f64,
    /// `(m, 10^d)` with m a whole number up to [`MAX_DECIMAL_UNITS`], if dt is such a decimal.
    decimal: Option<(f64, f64)>,
}

/// Largest m of a decimal step m / 10^d: with at most a million steps, n·m stays below 2^53,
/// so it is exact.
const MAX_DECIMAL_UNITS: f64 = 1e6;

impl StepSize {
    pub fn new(dt_s: f64) -> StepSize {
        let decimal = (0..=9).map(|d| 10f64.powi(d)).find_map(|scale| {
            let units = (dt_s * scale).round();
            ((1.0..=MAX_DECIMAL_UNITS).contains(&units) && units / scale == dt_s)
                .then_some((units, scale))
        });
        StepSize { dt_s, decimal }
    }
}

/// The times of a run of fixed steps from an event, computed rather than accumulated:
/// t_n = t₀ + n·dt, and where dt = m/10^d and t₀ are both on the decimal grid,
/// t_n = (t₀·10^d + n·m) / 10^d with one rounding, so that t = 0.3 is 0.3 and not
/// 0.30000000000000004 (the sum of three 0.1s).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Grid {
    origin_s: f64,
    /// t₀·10^d when it is a whole number below 2^52.
    origin_units: Option<f64>,
    /// Steps taken on this grid.
    steps: f64,
    step: StepSize,
}

impl Grid {
    /// A grid of `step` from `origin_s`.
    pub fn starting_at(step: StepSize, origin_s: f64) -> Grid {
        let origin_units = step.decimal.and_then(|(_, scale)| {
            let units = origin_s * scale;
            (units.fract() == 0.0 && units.abs() < 2f64.powi(52)).then_some(units)
        });
        Grid { origin_s, origin_units, steps: 0.0, step }
    }

    /// The time of the grid's next point.
    #[inline(always)]
    pub fn next_s(&self) -> f64 {
        let n = self.steps + 1.0;
        match (self.step.decimal, self.origin_units) {
            (Some((units, scale)), Some(origin_units)) => (origin_units + n * units) / scale,
            (Some((units, scale)), None) => self.origin_s + n * units / scale,
            (None, _) => self.origin_s + n * self.step.dt_s,
        }
    }

    /// Moves to the next point.
    #[inline(always)]
    pub fn advance(&mut self) {
        self.steps += 1.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimal_steps_give_decimal_times() {
        let mut grid = Grid::starting_at(StepSize::new(0.1), 0.0);
        let mut times = Vec::new();
        for _ in 0..1000 {
            times.push(grid.next_s());
            grid.advance();
        }
        assert_eq!(times[2], 0.3);
        for (n, t_s) in times.iter().enumerate() {
            let text = t_s.to_string();
            assert!(text.len() <= 5, "step {}: {text}", n + 1);
        }
        let after_burnout = Grid::starting_at(StepSize::new(0.01), 100.0);
        assert_eq!(after_burnout.next_s().to_string(), "100.01");
    }

    #[test]
    fn other_steps_are_multiplied_not_summed() {
        let dt_s = 0.03257188592549478;
        assert!(StepSize::new(dt_s).decimal.is_none());
        let mut grid = Grid::starting_at(StepSize::new(dt_s), 1.5);
        for _ in 0..999 {
            grid.advance();
        }
        assert_eq!(grid.next_s(), 1.5 + 1000.0 * dt_s);
    }
}
