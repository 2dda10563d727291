//! The hot loop: fixed steps in which nothing happens.
//!
//! Most of a fine-stepped flight is such steps (291 758 of them for the report's example at
//! dt = 0.001 s). Taken one by one through [`Run::advance`], inlined into the whole driver,
//! their state lived in memory and the flight took about three times as long as the
//! arithmetic needs in wasm; here it lives in locals of a small function of its own.

use super::{any_crossing, Plan, Run};
use crate::sim::constants::MAX_STEPS;
use crate::sim::dopri5;
use crate::sim::dynamics::Equations;
use crate::sim::integrator::{euler_step, rk4_step, Integrator, OdeState};
use crate::sim::state::{Rate, State};
use crate::sim::stepper::fixed_step_end_s;

impl Run {
    /// Takes fixed steps, recording each, for as long as nothing happens in them. It stops
    /// before a step that would end at a scheduled event, cross a watched state event or
    /// reach a non-finite state, and at the step budget: [`Run::advance`] then takes that step
    /// again (the same arithmetic, so the same result) and handles it.
    pub(super) fn take_quiet_steps(&mut self, plan: &Plan) {
        // One loop per method, so that the choice is not made again at every step.
        match self.method {
            Integrator::Euler => {
                self.quiet_steps_by(plan, |f, t, y, h, r| euler_step(f, t, y, h, r))
            }
            Integrator::Rk4 => self.quiet_steps_by(plan, |f, t, y, h, r| rk4_step(f, t, y, h, r)),
            Integrator::Dopri5 => {
                self.quiet_steps_by(plan, |f, t, y, h, r| dopri5::fixed_step(f, t, y, h, r))
            }
        }
    }

    #[inline(never)]
    fn quiet_steps_by<M>(&mut self, plan: &Plan, method: M)
    where
        M: Fn(&Equations, f64, &State, f64, &Rate) -> State,
    {
        let Run { model, phase, dt_s, t_s, state, rate, steps, recorder, .. } = self;
        let (dt_s, phase) = (*dt_s, *phase);
        let f = model.equations(&phase);
        let (mut t0_s, mut y0, mut rate0, mut taken) = (*t_s, *state, *rate, *steps);
        let mut batch = recorder.batch();
        while taken < MAX_STEPS && batch.offered() < MAX_STEPS {
            let t1_s = fixed_step_end_s(dt_s, t0_s, plan.stop_s);
            if t1_s == plan.stop_s {
                break;
            }
            let y1 = method(&f, t0_s, &y0, t1_s - t0_s, &rate0);
            if !y1.is_finite() || any_crossing(model, &phase, plan, (t0_s, &y0), (t1_s, &y1)) {
                break;
            }
            taken += 1;
            let sample = f.sample(t1_s, &y1);
            rate0 = f.rate_from(&sample);
            batch.record(sample);
            (t0_s, y0) = (t1_s, y1);
        }
        // The last sample offered, again (the same arithmetic, so the same sample).
        batch.finish((taken > *steps).then(|| f.sample(t0_s, &y0)));
        (*t_s, *state, *rate, *steps) = (t0_s, y0, rate0, taken);
    }
}
