//! The hot loop: fixed steps in which nothing happens.
//!
//! Most of a fine-stepped flight is such steps (291 758 of them for the report's example at
//! dt = 0.001 s). Taken one by one through [`Run::advance`], inlined into the whole driver,
//! their state would live in memory and the flight would take several times as long in wasm as a
//! bare loop of the same arithmetic; here it lives in locals of a small function of its own.

use super::budget::fixed_steps_left;
use super::checks::step_unstable;
use super::{Cursor, Plan, Run};
use crate::dynamics::{Equations, Model, Phase};
use crate::flight::Sample;
use crate::integrator::{euler_step, rk4_step, Integrator};
use crate::laws::Laws;
use crate::motion::Motion;
use crate::ode::OdeState;
use crate::peaks::Peaks;
use crate::recorder::Recorder;
use crate::state::{Rate, State};
use crate::stepper::fixed_step_end_s;

/// A kind of motion's run of quiet fixed steps, if it has one: the vertical flight's is a
/// tight loop of its own; any other takes every step through [`Run::advance`].
pub(super) trait Quiet: Motion {
    /// Takes fixed steps, recording each, for as long as nothing happens in them. It stops
    /// before a step that would end at a scheduled event, cross a watched state event or
    /// reach a non-finite state, and at the work budget: [`Run::advance`] then takes that step
    /// again (the same arithmetic, so the same result) and handles it.
    fn take_quiet_steps(run: &mut Run<Self>, plan: &Plan);
}

impl Quiet for State {
    fn take_quiet_steps(run: &mut Run<State>, plan: &Plan) {
        let Run { model, phase, settings, at, log, .. } = run;
        let recorder = &mut log.recorder;
        let mut quiet = QuietRun {
            model,
            phase,
            plan,
            dt_s: settings.dt_s,
            stability_limit: settings.method.stability_limit(),
            recorder,
            peaks: &mut log.peaks,
        };
        let equations = model.equations(phase);
        // One loop per method and kind of laws, so that no choice is made again at each step.
        match (settings.method, equations.as_report()) {
            (Integrator::Euler, Some(report)) => quiet.steps(&report, at, euler_step),
            (Integrator::Euler, None) => quiet.steps(&equations, at, euler_step),
            (Integrator::Rk4, Some(report)) => quiet.steps(&report, at, rk4_step),
            (Integrator::Rk4, None) => quiet.steps(&equations, at, rk4_step),
            // Its steps are not fixed: all of them go through `advance`.
            (Integrator::Dopri5, _) => {}
        }
    }
}

/// What a run of quiet steps reads and records into.
struct QuietRun<'a> {
    model: &'a Model,
    phase: &'a Phase,
    plan: &'a Plan,
    dt_s: f64,
    /// The method's stability limit (see `drag_unstable`).
    stability_limit: f64,
    recorder: &'a mut Recorder<Sample>,
    peaks: &'a mut Peaks<State>,
}

impl QuietRun<'_> {
    /// Takes the quiet steps from `at` with `method` on `f`, and moves `at` to where they
    /// end. Out of line: a small function of its own, whose values stay in registers.
    #[inline(never)]
    fn steps<L, M>(&mut self, f: &Equations<L>, at: &mut Cursor<State>, method: M)
    where
        L: Laws,
        M: Fn(&Equations<L>, f64, &State, f64, &Rate) -> State,
    {
        let (model, phase, plan, dt_s) = (self.model, self.phase, self.plan, self.dt_s);
        let (mut t0_s, mut y0, mut rate0, mut taken) = (at.t_s, at.state, at.rate, at.steps);
        let mut grid = at.grid;
        let stability_limit = self.stability_limit;
        let mut batch = self.recorder.batch();
        // By value, as the batch's figures: so that the loop can keep them in registers.
        let mut peaks = *self.peaks;
        // Each step offers one sample: the budget left is a number of steps.
        let last = taken + fixed_steps_left(taken, batch.offered());
        while taken < last {
            let t1_s = fixed_step_end_s(grid.next_s(), t0_s, dt_s, plan.stop_s);
            if t1_s == plan.stop_s {
                break;
            }
            let y1 = method(f, t0_s, &y0, t1_s - t0_s, &rate0);
            // Tested before the state's finiteness, not after it: both are pure comparisons,
            // so the answer is the same, and no branch is needed between them.
            let crosses = plan.watch.crossed(model, phase, (t0_s, &y0), (t1_s, &y1));
            if !y1.is_finite() || crosses {
                break;
            }
            let sample = f.sample(t1_s, &y1);
            let start = (y0.velocity_m_s, rate0.acceleration_m_s2);
            if step_unstable(start, &sample, t1_s - t0_s, stability_limit) {
                break;
            }
            taken += 1;
            rate0 = f.rate_from(&sample);
            peaks.step(t0_s, &y0, &sample);
            batch.record(sample);
            (t0_s, y0) = (t1_s, y1);
            grid.advance();
        }
        // The last sample offered, again (the same arithmetic, so the same sample).
        batch.finish((taken > at.steps).then(|| f.sample(t0_s, &y0)));
        *self.peaks = peaks;
        *at = Cursor { t_s: t0_s, state: y0, rate: rate0, steps: taken, grid, ..*at };
    }
}
