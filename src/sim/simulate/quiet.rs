//! The hot loop: fixed steps in which nothing happens.
//!
//! Most of a fine-stepped flight is such steps (291 758 of them for the report's example at
//! dt = 0.001 s). Taken one by one through [`Run::advance`], inlined into the whole driver,
//! their state would live in memory and the flight would take several times as long in wasm as a
//! bare loop of the same arithmetic; here it lives in locals of a small function of its own.

use super::budget::fixed_steps_left;
use super::checks::step_unstable;
use super::{Cursor, Plan, Run, Settings};
use crate::dynamics::{Equations, Model, Phase};
use crate::flying::{Flying, FlyingRate};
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
        vertical_quiet_steps(
            (model, phase, settings),
            plan,
            at,
            (&mut log.recorder, &mut log.peaks),
        );
    }
}

/// A vertical flight's quiet steps are the vertical state's own loop, on the vertical state
/// (moved out of the enum and back around the loop, once per run of steps).
impl Quiet for Flying {
    fn take_quiet_steps(run: &mut Run<Flying>, plan: &Plan) {
        let (Flying::Vertical(state), FlyingRate::Vertical(rate)) = (run.at.state, run.at.rate)
        else {
            return;
        };
        let Run { model, phase, settings, at: flying, log, .. } = run;
        let mut at = Cursor {
            t_s: flying.t_s,
            state,
            rate,
            steps: flying.steps,
            attempts: flying.attempts,
            grid: flying.grid,
        };
        let not_vertical = State { altitude_m: f64::NAN, velocity_m_s: f64::NAN };
        let mut peaks = log.peaks.map_states(|y| match y {
            Flying::Vertical(y) => y,
            Flying::Spatial(_) | Flying::Turning(_) => not_vertical,
        });
        vertical_quiet_steps(
            (model, phase, settings),
            plan,
            &mut at,
            (&mut log.recorder, &mut peaks),
        );
        log.peaks = peaks.map_states(Flying::Vertical);
        *flying = Cursor {
            t_s: at.t_s,
            state: Flying::Vertical(at.state),
            rate: FlyingRate::Vertical(at.rate),
            steps: at.steps,
            attempts: at.attempts,
            grid: at.grid,
        };
    }
}

/// Takes a vertical flight's quiet fixed steps from `at` (see [`Quiet::take_quiet_steps`]).
fn vertical_quiet_steps(
    (model, phase, settings): (&Model, &Phase, &Settings),
    plan: &Plan,
    at: &mut Cursor<State>,
    (recorder, peaks): (&mut Recorder, &mut Peaks<State>),
) {
    let mut quiet = QuietRun {
        model,
        phase,
        plan,
        dt_s: settings.dt_s,
        stability_limit: settings.method.stability_limit(),
        recorder,
        peaks,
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

/// The flight in three dimensions takes every step through [`Run::advance`]: it is flown only
/// off the vertical, where the cost of a step is the forces', not the driver's.
impl Quiet for crate::spatial::Spatial {
    fn take_quiet_steps(_run: &mut Run<Self>, _plan: &Plan) {}
}

/// What a run of quiet steps reads and records into.
struct QuietRun<'a> {
    model: &'a Model,
    phase: &'a Phase,
    plan: &'a Plan,
    dt_s: f64,
    /// The method's stability limit (see `drag_unstable`).
    stability_limit: f64,
    recorder: &'a mut Recorder,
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
