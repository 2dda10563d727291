//! The refusal of a step that diverged: not finite, beyond the method's stability limit, or
//! crossing an event in a way no sound integration does. A refused step is never part of a
//! flight.

use super::{Crossing, Plan, Quiet, Run, Watched};
use crate::error::{Divergence, Problem, ScenarioError};
use crate::flight::Sample;
use crate::member::{IntegratorMember, Member};
use crate::motion::OutOfLine;
use crate::stepper::Step;
use crate::turning::Swing;

impl<S: Quiet> Run<S> {
    /// The sample at the end of `step` and the earliest watched event inside it, or the
    /// refusal of a step that diverged, checked in this order: a state that is not finite;
    /// a fixed step beyond the method's stability limit ([`step_unstable`]; error control
    /// keeps the adaptive method's steps stable, or refuses them); a landing moving upward,
    /// or before any apogee; an apogee that shows the velocity oscillating.
    pub(super) fn check_step(
        &self,
        plan: &Plan,
        f: &S::Equations<'_>,
        step: &Step<S>,
    ) -> Result<(S::Record, Option<Crossing<S>>), ScenarioError> {
        if !step.y1.is_finite() {
            return Err(self.diverged(Divergence::NotFinite));
        }
        let end = S::record(f, step.t1_s, &step.y1);
        let limit = self.settings.method.stability_limit();
        let fixed = !self.settings.method.is_adaptive();
        if fixed && step.y0.step_unstable(&self.at.rate, &end, step.t1_s - step.t0_s, limit) {
            return Err(self.unstable((step.t0_s, &step.y0), S::sample(&end), limit));
        }
        let dt_s = step.t1_s - step.t0_s;
        match S::swing(&end) {
            Some(swing) if fixed && swing.unstable(dt_s, self.settings.method) => {
                return Err(self.swinging(&swing, S::sample(&end).t_s, dt_s));
            }
            _ => {}
        }
        let crossing = self.earliest_crossing(plan, &OutOfLine(f), step);
        if let Some(reason) = crossing.as_ref().and_then(|c| self.impossible(c)) {
            return Err(self.diverged(reason));
        }
        Ok((end, crossing))
    }

    /// What makes `crossing` impossible for a sound integration, if anything.
    fn impossible(&self, crossing: &Crossing<S>) -> Option<Divergence> {
        let crossed_down = crossing.t_s > self.at.t_s;
        match crossing.kind {
            Watched::Landing if crossed_down && crossing.state.climb_m_s() > 0.0 => {
                Some(Divergence::LandedMovingUp)
            }
            // From above the pad, a flight turns over (an apogee, located first even in the
            // same step) before it comes down.
            Watched::Landing if crossed_down && self.log.apogee_s.is_none() => {
                Some(Divergence::NoApogee)
            }
            Watched::Apogee if self.coasted_since_apogee() || self.apogee_just_before() => {
                Some(Divergence::Oscillates)
            }
            _ => None,
        }
    }

    /// The refusal of the fixed step from `(t0_s, y0)` to `end`, found beyond the method's
    /// stability limit there. The drag's rate at an unstable step's end is that of a state
    /// already thrown off (it can be a million times too high), so the rate the message
    /// gives is the larger of the step's start and the speed at which drag balances thrust
    /// and weight (where the speed is being pulled), if the end's is above that.
    #[cold]
    #[inline(never)]
    fn unstable(&self, (t0_s, y0): (f64, &S), end: &Sample, limit: f64) -> ScenarioError {
        let (model, phase) = (&self.model, &self.phase);
        let start = *S::sample(&S::record_in(model, phase, t0_s, y0));
        let air = model.atmosphere.air_at(y0.altitude_m());
        let drag_factor_kg_m =
            0.5 * air.density_kg_m3 * model.drag_area_m2(phase, air.mach(y0.climb_m_s()));
        let g_m_s2 = model.gravity.at(y0.altitude_m());
        // Thrust and mass depend on time alone, so the end's are right even where its state
        // is not; the mass falls along the step, and the rate rises with it.
        let balance_rate_per_s = |s: &Sample| {
            let push_m_s2 = s.thrust_n / s.mass_kg - g_m_s2;
            2.0 * (drag_factor_kg_m / s.mass_kg * push_m_s2.abs()).sqrt()
        };
        let balance_per_s = balance_rate_per_s(&start).max(balance_rate_per_s(end));
        let dt_s = end.t_s - t0_s;
        // The first estimate that explains the refusal; the end's own if none does.
        let estimates =
            [drag_rate_per_s(&start).max(drag_rate_per_s(end).min(balance_per_s)), balance_per_s];
        let explains = |rate_per_s: &f64| *rate_per_s * dt_s > limit;
        let rate_per_s =
            estimates.into_iter().find(explains).unwrap_or_else(|| drag_rate_per_s(end));
        let drag_time_s = 1.0 / rate_per_s;
        Problem::Unstable {
            dt_s: self.settings.dt_s,
            at_s: end.t_s,
            drag_time_s,
            largest_step_s: STABILITY_MARGIN * limit * drag_time_s,
        }
        .at(Member::Integrator(IntegratorMember::TimeStep))
    }
}

impl<S: Quiet> Run<S> {
    /// The refusal of a fixed step of `dt_s` ending at `at_s`, whose rocket's `swing` there
    /// it amplifies.
    #[cold]
    #[inline(never)]
    fn swinging(&self, swing: &Swing, at_s: f64, dt_s: f64) -> ScenarioError {
        Problem::SwingsTooFast {
            dt_s: self.settings.dt_s,
            at_s,
            period_s: swing.period_s(),
            largest_step_s: swing.largest_stable_step_s(dt_s, self.settings.method),
        }
        .at(Member::Integrator(IntegratorMember::TimeStep))
    }
}

/// The share of the stability limit a suggested step may use. A step just at the limit
/// neither grows nor damps an error; at 0.9 of it (of the rate estimated from the refused
/// step), RK4 still overshot the speed at which drag balances thrust enough to be refused
/// again (the test `refuses_an_unstable_step_and_names_one_that_flies`); at half of it, it
/// flies.
const STABILITY_MARGIN: f64 = 0.5;

/// How many times the largest acceleration at its ends a step may change the velocity by:
/// between step ends the acceleration is smooth, and for a step of an exact solution the
/// ratio is at most about 1 (for drag alone, v' = −c v², 1/3 at Euler's stability limit).
pub(crate) const IMPLAUSIBLE_CHANGE: f64 = 4.0;

/// Whether a fixed step of `dt_s` from `(v0, a0)` to `end` is unstable: beyond the drag's
/// stability limit at its end ([`drag_unstable`]), or with a change of velocity no
/// acceleration at its ends explains (a step thrown so far that its end is in vacuum, where
/// there is no drag to show it: a 3.4e27 m "apogee").
#[inline(always)]
pub(crate) fn step_unstable(
    (v0_m_s, a0_m_s2): (f64, f64),
    end: &Sample,
    dt_s: f64,
    limit: f64,
) -> bool {
    let largest_m_s2 = a0_m_s2.abs().max(end.acceleration_m_s2.abs());
    drag_unstable(end, dt_s, limit)
        || (end.velocity_m_s - v0_m_s).abs() > IMPLAUSIBLE_CHANGE * dt_s * largest_m_s2
}

/// Whether a fixed step of `dt_s` ending at `end` is beyond `limit`, the method's stability
/// interval (see [`crate::Integrator::stability_limit`]), for the drag: the linearised drag
/// rate |∂a/∂v| = ρ Cd A |v| / m = 2 D / (m |v|), times the step, exceeds it. For Euler this
/// is exactly "one step's change of speed from drag exceeds the speed itself". Written without
/// a division: it runs at every step.
#[inline(always)]
fn drag_unstable(end: &Sample, dt_s: f64, limit: f64) -> bool {
    2.0 * dt_s * end.drag_n > limit * end.mass_kg * end.velocity_m_s.abs()
}

/// The linearised drag rate |∂a/∂v| = 2 D / (m |v|) at a sample, per s (0 at rest).
fn drag_rate_per_s(sample: &Sample) -> f64 {
    let rate_per_s = 2.0 * sample.drag_n / (sample.mass_kg * sample.velocity_m_s.abs());
    if rate_per_s.is_nan() {
        0.0
    } else {
        rate_per_s
    }
}
