//! The flight driver: integrates phase by phase, ending steps at scheduled events (burnout,
//! thrust-curve knots, ignition, timed deployment) and locating state events (liftoff, apogee,
//! altitude deployment, landing) inside the step where their event function changes sign.

use super::constants::{MAX_ADAPTIVE_ATTEMPTS, MAX_STEPS};
use super::dynamics::{Equations, Model, MotorPhase, OutOfLine, Phase};
use super::error::{Problem, ScenarioError};
use super::events::locate_crossing;
use super::flight::{Event, EventKind, Flight, Outcome, Sample};
use super::inputs::Inputs;
use super::integrator::Integrator;
use super::laws::AnyLaws;
use super::member::{IntegratorMember, Member};
use super::ode::{OdeState, System};
use super::peaks::Peaks;
use super::recorder::Recorder;
use super::recovery::Deployment;
use super::scenario::{IntegratorSettings, Scenario};
use super::state::{Rate, State};
use super::stepper::{Grid, Step, StepSize, Stepper};
use super::summary::Summary;
use super::vehicle::Vehicle;

/// Simulates the report's rocket described by `inputs` (a shorthand for
/// [`simulate_scenario`] of its scenario).
pub fn simulate(inputs: &Inputs) -> Result<Flight, ScenarioError> {
    simulate_scenario(&Scenario::from(inputs))
}

/// Simulates one flight from ignition (t = 0) to landing, keeping every sample. The work is
/// bounded by [`MAX_STEPS`] steps and as many samples.
pub fn simulate_scenario(scenario: &Scenario) -> Result<Flight, ScenarioError> {
    simulate_scenario_keeping(scenario, None)
}

/// As [`simulate_scenario`], keeping about `max_samples` evenly thinned samples (plus every
/// event's) when given: for displays, which need far fewer points than a fine step makes. The
/// summary is taken over every step all the same.
pub fn simulate_scenario_keeping(
    scenario: &Scenario,
    max_samples: Option<usize>,
) -> Result<Flight, ScenarioError> {
    fly(scenario, max_samples, Stepping::QuietRuns)
}

/// How the driver takes the fixed steps in which nothing happens.
#[derive(Clone, Copy, PartialEq)]
enum Stepping {
    /// In [`Run::take_quiet_steps`]'s tight loop (what the app and the CLI use).
    QuietRuns,
    /// One by one through [`Run::advance`], as every other step: the tests' reference for
    /// the quiet loop, which must give the same flight to the last bit.
    #[cfg(test)]
    OneByOne,
}

fn fly(
    scenario: &Scenario,
    max_samples: Option<usize>,
    stepping: Stepping,
) -> Result<Flight, ScenarioError> {
    let vehicle = Vehicle::resolve(scenario)?;
    let model = Model { vehicle, atmosphere: scenario.atmosphere, gravity: scenario.gravity };
    let mut run = Run::new(model, &scenario.integrator, max_samples);
    run.settings.quiet_runs = stepping == Stepping::QuietRuns && !run.settings.method.is_adaptive();
    let outcome = run.fly()?;
    let mut summary = Summary::new(run.log.peaks.located(), &run.log.events);
    summary.descent_rate_m_s = run.descent_rate_m_s();
    if !summary.is_finite() {
        // Every step's state was finite, yet a figure formed from one is not (v² overflowing
        // where v does not): nonsense, not a flight.
        return Err(run.diverged("a figure of its summary is not finite".into()));
    }
    Ok(Flight {
        samples: run.log.recorder.into_samples(),
        events: run.log.events,
        outcome,
        summary,
    })
}

/// A time-known event: steps are cut to end on it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Scheduled {
    /// A bend of the thrust curve (not logged).
    Knot,
    Burnout,
    Ignition,
    Deployment,
}

/// The events ahead, fixed between two events.
#[derive(Clone, Copy)]
struct Plan {
    /// Time of the next scheduled event (∞ if none), s.
    stop_s: f64,
    scheduled: Option<Scheduled>,
    /// The state events to look for.
    watched: &'static [Watched],
    /// How a quiet step tests them ([`any_crossing`]).
    watch: Watch,
    /// Altitude at which the parachute opens on the way down (−∞ if not by altitude), m.
    deploy_altitude_m: f64,
}

/// A state event: one whose time is found where its event function changes sign.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Watched {
    /// Thrust reaches the weight on the pad.
    Liftoff,
    /// The velocity turns from up to down.
    Apogee,
    /// Down to the parachute's opening altitude.
    Deployment,
    /// Down to the pad's height.
    Landing,
}

/// The state events watched on the pad.
const HELD: &[Watched] = &[Watched::Liftoff];
/// The state events watched in the air (and [`DESCENDING_TO_DEPLOY`] after the apogee when
/// the parachute opens at an altitude).
const AIRBORNE: &[Watched] = &[Watched::Apogee, Watched::Landing];
/// The state events watched on the way down to the parachute's opening altitude.
const DESCENDING_TO_DEPLOY: &[Watched] = &[Watched::Apogee, Watched::Landing, Watched::Deployment];

/// A state event found inside a step.
struct Crossing {
    kind: Watched,
    t_s: f64,
    state: State,
}

/// The adaptive method's evenly spaced output samples (its steps are uneven and long).
struct Output {
    enabled: bool,
    dt_s: f64,
    /// Next output time, s.
    next_s: f64,
    /// Whether samples were due when the sample limit was reached (the flight is then
    /// refused, never returned with a gap).
    cut: bool,
}

impl Output {
    /// Appends the samples due inside `step` before `until_s`, from its dense output.
    #[inline(always)]
    fn fill<F>(
        &mut self,
        model: &Model,
        phase: &Phase,
        f: &F,
        step: &Step,
        until_s: f64,
        recorder: &mut Recorder,
    ) where
        F: System<State>,
    {
        if !self.enabled {
            return;
        }
        while self.next_s < until_s {
            if recorder.offered() >= MAX_STEPS {
                self.cut = true;
                return;
            }
            recorder.record(model.sample(phase, self.next_s, &step.state_at(f, self.next_s)));
            self.next_s += self.dt_s;
        }
    }
}

/// Where the flight has got to: what moves at every step.
#[derive(Clone, Copy)]
pub(super) struct Cursor {
    pub t_s: f64,
    pub state: State,
    /// f(t, state) in the current phase, kept so that each step evaluates it once.
    pub rate: Rate,
    /// Steps taken so far.
    pub steps: usize,
    /// The adaptive method's step attempts so far, rejected ones included.
    pub attempts: usize,
    /// The fixed steps' times since the last event.
    pub grid: Grid,
}

/// How the steps are taken: fixed for the whole flight.
struct Settings {
    method: Integrator,
    /// The fixed step, or the adaptive method's output spacing, s.
    dt_s: f64,
    /// Whether quiet fixed steps are taken in the tight loop.
    quiet_runs: bool,
    /// `dt_s` as the fixed steps' grids use it.
    step: StepSize,
}

/// What the flight leaves behind: the samples, the events, and what the driver must
/// remember of them.
struct Log {
    recorder: Recorder,
    /// The figures of merit, over every step.
    peaks: Peaks,
    events: Vec<Event>,
    apogee_s: Option<f64>,
    /// The step count at the last apogee.
    apogee_step: Option<usize>,
}

/// One simulation in progress.
struct Run {
    model: Model,
    stepper: Stepper,
    settings: Settings,
    /// What moves.
    at: Cursor,
    /// What the rocket is doing between two events.
    phase: Phase,
    /// The events ahead; `None` after an event, until computed again.
    plan: Option<Plan>,
    output: Output,
    /// What is logged.
    log: Log,
}

impl Run {
    fn new(model: Model, settings: &IntegratorSettings, max_samples: Option<usize>) -> Run {
        let phase = model.burning(0, 0.0, true, false);
        let burn_s = model.vehicle.stages[0].propulsion.burn_time_s();
        // Room for a typical flight (about three burn times) without regrowing and copying.
        let expected_samples = (3.0 * burn_s / settings.dt_s).min(MAX_STEPS as f64) as usize;
        let step = StepSize::new(settings.dt_s);
        Run {
            model,
            stepper: Stepper::new(settings),
            settings: Settings {
                method: settings.method,
                dt_s: settings.dt_s,
                quiet_runs: false,
                step,
            },
            at: Cursor {
                t_s: 0.0,
                state: State::default(),
                rate: Rate::default(),
                steps: 0,
                attempts: 0,
                grid: Grid::starting_at(step, 0.0),
            },
            phase,
            plan: None,
            output: Output {
                enabled: settings.method.is_adaptive(),
                dt_s: settings.dt_s,
                next_s: settings.dt_s,
                cut: false,
            },
            log: Log {
                recorder: Recorder::new(max_samples, expected_samples),
                events: Vec::with_capacity(8),
                peaks: Peaks::default(),
                apogee_s: None,
                apogee_step: None,
            },
        }
    }

    fn fly(&mut self) -> Result<Outcome, ScenarioError> {
        if self.model.vehicle.stages[0].propulsion.burn_time_s() == 0.0 {
            self.record();
            return Ok(Outcome::NoFuel);
        }
        // Thrust equal to the weight at t = 0 lifts off at once: the mass only decreases.
        if self.model.weight_excess_n(&self.phase, 0.0) <= 0.0 {
            self.phase.held = false;
            self.record();
            self.log(EventKind::Liftoff);
        } else {
            self.record();
        }
        self.begin_peaks();
        loop {
            if self.settings.quiet_runs {
                let plan = self.plan();
                self.take_quiet_steps(&plan);
            }
            let adaptive_budget_spent = self.at.attempts >= MAX_ADAPTIVE_ATTEMPTS;
            if self.at.steps >= MAX_STEPS
                || adaptive_budget_spent
                || self.log.recorder.offered() >= MAX_STEPS
                || self.output.cut
            {
                // The adaptive method's dt only spaces its output: a larger one would not help.
                let stopped_at_s = self.at.t_s;
                let adaptive = self.settings.method.is_adaptive();
                return Err(if adaptive && (adaptive_budget_spent || self.at.steps >= MAX_STEPS) {
                    Problem::TooLong { stopped_at_s }.at(self.integration_member())
                } else {
                    Problem::TooManySteps { dt_s: self.settings.dt_s, stopped_at_s }
                        .at(Member::Integrator(IntegratorMember::TimeStep))
                });
            }
            if let Some(outcome) = self.advance()? {
                // A last step that reached the ground past the sample limit: refused below.
                if !self.output.cut && self.log.recorder.offered() <= MAX_STEPS {
                    return Ok(outcome);
                }
            }
        }
    }

    /// Takes one step (ending at the next scheduled event or cut at a state event) and
    /// handles what happens at its end.
    fn advance(&mut self) -> Result<Option<Outcome>, ScenarioError> {
        let plan = self.plan();
        let (t_stop_s, scheduled) = (plan.stop_s, plan.scheduled);
        if let Some(event) = scheduled.filter(|_| t_stop_s <= self.at.t_s) {
            // Due now (e.g. an ignition with no delay): no step to take first. Counted as a
            // step, so that even a chain of such events stays within the budget.
            self.at.steps += 1;
            return Ok(self.at_event(|run| run.handle_scheduled(event)));
        }
        let (model, phase) = (&self.model, self.phase);
        let f = model.equations(&phase);
        let stops = (self.at.grid.next_s(), t_stop_s);
        let stepped = self.stepper.step(&f, self.at.t_s, &self.at.state, &self.at.rate, stops);
        match stepped {
            Ok(attempts) if self.settings.method.is_adaptive() => self.at.attempts += attempts,
            Ok(_) => {}
            Err(reason) => return Err(self.diverged(reason)),
        }
        self.at.steps += 1;
        let step = self.stepper.last();
        if !step.y1.is_finite() {
            return Err(self.diverged("a value became infinite".into()));
        }
        let step_end = f.sample(step.t1_s, &step.y1);
        let limit = self.settings.method.stability_limit();
        let start = (step.y0.velocity_m_s, self.at.rate.acceleration_m_s2);
        // Error control keeps the adaptive method's steps stable (or refuses them).
        let fixed = !self.settings.method.is_adaptive();
        if fixed && step_unstable(start, &step_end, step.t1_s - step.t0_s, limit) {
            let start = (step.t0_s, &step.y0);
            return Err(self.unstable(start, &step_end, limit));
        }
        if let Some(crossing) = self.earliest_crossing(&plan, &OutOfLine(&f), step) {
            let crossed_down = crossing.t_s > self.at.t_s;
            if crossing.kind == Watched::Landing
                && crossed_down
                && crossing.state.velocity_m_s > 0.0
            {
                // Only an unstable integration reaches the ground moving up.
                return Err(self.diverged("it reached the ground moving upward".into()));
            }
            if crossing.kind == Watched::Landing && crossed_down && self.log.apogee_s.is_none() {
                // From above the pad, a flight turns over (an apogee, located first even in
                // the same step) before it comes down; only an unstable step skips it.
                return Err(self.diverged("it came down without turning over at an apogee".into()));
            }
            if crossing.kind == Watched::Apogee
                && (self.coasted_since_apogee() || self.apogee_just_before())
            {
                // Without thrust a second apogee means the velocity oscillates from step to step.
                return Err(self.diverged("the velocity oscillates from step to step".into()));
            }
            self.output.fill(model, &phase, &f, step, crossing.t_s, &mut self.log.recorder);
            let end = f.sample(crossing.t_s, &crossing.state);
            self.log.peaks.step(step.t0_s, &step.y0, &end);
            (self.at.t_s, self.at.state) = (crossing.t_s, crossing.state);
            return Ok(self.at_event(|run| run.handle(crossing.kind)));
        }
        self.output.fill(model, &phase, &f, step, step.t1_s, &mut self.log.recorder);
        self.log.peaks.step(step.t0_s, &step.y0, &step_end);
        let reached_stop = step.t1_s == t_stop_s;
        (self.at.t_s, self.at.state) = (step.t1_s, step.y1);
        match scheduled {
            // A bend of the thrust curve: the phase goes on, so no phase to settle.
            Some(Scheduled::Knot) if reached_stop => Ok(self.handle_scheduled(Scheduled::Knot)),
            Some(event) if reached_stop => Ok(self.at_event(|run| run.handle_scheduled(event))),
            _ => {
                self.at.grid.advance();
                self.record_step_end(&step_end);
                Ok(None)
            }
        }
    }

    /// Handles an event reached now: the phase that ends is settled first (its maxima
    /// located by its own equations), the next one begun after.
    fn at_event(&mut self, handle: impl FnOnce(&mut Run) -> Option<Outcome>) -> Option<Outcome> {
        self.settle_peaks();
        let outcome = handle(self);
        self.begin_peaks();
        outcome
    }

    /// Locates the maxima of the phase that ends now, by the integrator's own solution.
    fn settle_peaks(&mut self) {
        let f = self.model.equations(&self.phase);
        let stepper = &self.stepper;
        self.log.peaks.settle(|span| {
            let step = stepper.retake(&OutOfLine(&f), span.t0_s, &span.y0, span.t1_s);
            move |t_s| sample_along(&f, &step, t_s)
        });
    }

    /// Starts following the maxima of the phase that begins now.
    fn begin_peaks(&mut self) {
        let sample = self.model.sample(&self.phase, self.at.t_s, &self.at.state);
        self.log.peaks.begin_phase(&sample);
    }

    /// The refusal of the fixed step from `(t0_s, y0)` to `end`, found beyond the method's
    /// stability limit there. The drag's rate at an unstable step's end is that of a state
    /// already thrown off (it can be a million times too high), so the rate the message
    /// gives is the larger of the step's start and the speed at which drag balances thrust
    /// and weight (where the speed is being pulled), if the end's is above that.
    #[cold]
    #[inline(never)]
    fn unstable(&self, (t0_s, y0): (f64, &State), end: &Sample, limit: f64) -> ScenarioError {
        let (model, phase) = (&self.model, &self.phase);
        let start = model.sample(phase, t0_s, y0);
        let air = model.atmosphere.air_at(y0.altitude_m);
        let drag_factor_kg_m =
            0.5 * air.density_kg_m3 * model.drag_area_m2(phase, air.mach(y0.velocity_m_s));
        let g_m_s2 = model.gravity.at(y0.altitude_m);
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

    fn diverged(&self, reason: String) -> ScenarioError {
        Problem::Diverged { at_s: self.at.t_s, reason }.at(self.integration_member())
    }

    /// The setting that governs the accuracy of the integration: the time step of a fixed-step
    /// method, the relative tolerance of the adaptive one.
    fn integration_member(&self) -> Member {
        Member::Integrator(if self.settings.method.is_adaptive() {
            IntegratorMember::RelativeTolerance
        } else {
            IntegratorMember::TimeStep
        })
    }

    /// The earliest time-known event after now, and its time (∞ if none).
    fn next_scheduled(&self) -> (f64, Option<Scheduled>) {
        let mut next = (f64::INFINITY, None);
        let mut consider = |t_s: f64, kind| {
            if t_s < next.0 {
                next = (t_s, Some(kind));
            }
        };
        let stages = &self.model.vehicle.stages;
        match self.phase.motor {
            MotorPhase::Burning { ignited_s } => {
                let propulsion = &stages[self.phase.stage].propulsion;
                consider(ignited_s + propulsion.burn_time_s(), Scheduled::Burnout);
                // Compared in absolute time: `ignited + knot` is what the step ends on, and it
                // must lie ahead of now (a relative comparison can round to a knot now). The
                // knots increase, and so does `ignited + knot`: a binary search, not a scan
                // from the first knot at every knot (quadratic in a long curve's points).
                let knots = propulsion.knots_s();
                let next = knots.partition_point(|k| ignited_s + k <= self.at.t_s);
                if let Some(knot_s) = knots.get(next).map(|k| ignited_s + k) {
                    consider(knot_s, Scheduled::Knot);
                }
            }
            MotorPhase::Spent { burnout_s } => {
                if let Some(next_stage) = stages.get(self.phase.stage + 1) {
                    consider(burnout_s + next_stage.ignition_delay_s, Scheduled::Ignition);
                }
            }
        }
        match (self.deployment(), self.phase.motor) {
            (Some(Deployment::Apogee { delay_s }), _) => {
                if let Some(apogee_s) = self.log.apogee_s {
                    consider(apogee_s + delay_s, Scheduled::Deployment);
                }
            }
            (Some(Deployment::Burnout { delay_s }), MotorPhase::Spent { burnout_s })
                if self.on_last_stage() =>
            {
                consider(burnout_s + delay_s, Scheduled::Deployment);
            }
            _ => {}
        }
        next
    }

    /// Whether the last apogee was only a few steps ago: a flight turns over once per climb,
    /// an unstable integration every other step.
    fn apogee_just_before(&self) -> bool {
        const FEW_STEPS: usize = 3;
        self.log.apogee_step.is_some_and(|step| self.at.steps - step <= FEW_STEPS)
    }

    /// Whether an apogee was passed with the motor already spent (so no thrust since).
    fn coasted_since_apogee(&self) -> bool {
        match (self.log.apogee_s, self.phase.motor) {
            (Some(apogee_s), MotorPhase::Spent { burnout_s }) => apogee_s >= burnout_s,
            _ => false,
        }
    }

    fn on_last_stage(&self) -> bool {
        self.phase.stage + 1 == self.model.vehicle.stages.len()
    }

    /// How the stowed parachute will open, if there is one still to open.
    fn deployment(&self) -> Option<Deployment> {
        let chute = self.model.vehicle.parachute.as_ref()?;
        (!self.phase.chute_open).then_some(chute.deploy)
    }

    /// The first state event whose function changes sign from positive to non-positive.
    #[inline(always)]
    fn earliest_crossing(
        &self,
        plan: &Plan,
        f: &impl System<State>,
        step: &Step,
    ) -> Option<Crossing> {
        let mut earliest: Option<Crossing> = None;
        for &kind in plan.watched {
            let g = |t_s: f64, state: &State| {
                event_function(&self.model, &self.phase, plan, kind, t_s, state)
            };
            let (g_start, g_end) = (g(step.t0_s, &step.y0), g(step.t1_s, &step.y1));
            if lands_where_it_is(kind, g_start, g_end) {
                return Some(Crossing { kind, t_s: step.t0_s, state: step.y0 });
            }
            if !changes_sign(g_start, g_end) {
                continue;
            }
            let at = |tau_s: f64| step.t0_s + tau_s;
            let g_of_tau = |tau_s: f64| g(at(tau_s), &step.state_at(f, at(tau_s)));
            let tau_s = locate_crossing(g_of_tau, step.t1_s - step.t0_s, g_start, g_end);
            if earliest.as_ref().is_none_or(|e| at(tau_s) < e.t_s) {
                earliest =
                    Some(Crossing { kind, t_s: at(tau_s), state: step.state_at(f, at(tau_s)) });
            }
        }
        earliest
    }

    /// The state events to look for, and how a quiet step tests them.
    fn watched_events(&self) -> (&'static [Watched], Watch) {
        if self.phase.held {
            (HELD, Watch::General)
        } else if matches!(self.deployment(), Some(Deployment::Altitude { .. }))
            && self.log.apogee_s.is_some()
        {
            (DESCENDING_TO_DEPLOY, Watch::Airborne { deployment: true })
        } else {
            (AIRBORNE, Watch::Airborne { deployment: false })
        }
    }

    /// What to watch for until the next event (computed once per event, not per step).
    fn plan(&mut self) -> Plan {
        if let Some(plan) = self.plan {
            return plan;
        }
        let (stop_s, scheduled) = self.next_scheduled();
        let deploy_altitude_m = match self.deployment() {
            Some(Deployment::Altitude { altitude_m }) => altitude_m,
            _ => f64::NEG_INFINITY,
        };
        let (watched, watch) = self.watched_events();
        let plan = Plan { stop_s, scheduled, watched, watch, deploy_altitude_m };
        self.plan = Some(plan);
        // A new plan follows an event: the fixed steps' times start again from it.
        self.at.grid = Grid::starting_at(self.settings.step, self.at.t_s);
        plan
    }
}

/// The value of `kind`'s event function at `(t_s, state)` in `phase`: positive before the
/// event, zero or negative from it on.
#[inline(always)]
fn event_function(
    model: &Model,
    phase: &Phase,
    plan: &Plan,
    kind: Watched,
    t_s: f64,
    state: &State,
) -> f64 {
    match kind {
        Watched::Liftoff => model.weight_excess_n(phase, t_s),
        Watched::Apogee => state.velocity_m_s,
        Watched::Deployment => state.altitude_m - plan.deploy_altitude_m,
        Watched::Landing => state.altitude_m,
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
const IMPLAUSIBLE_CHANGE: f64 = 4.0;

/// Whether a fixed step of `dt_s` from `(v0, a0)` to `end` is unstable: beyond the drag's
/// stability limit at its end ([`drag_unstable`]), or with a change of velocity no
/// acceleration at its ends explains (a step thrown so far that its end is in vacuum, where
/// there is no drag to show it: issue 8's 3.4e27 m "apogee").
#[inline(always)]
fn step_unstable((v0_m_s, a0_m_s2): (f64, f64), end: &Sample, dt_s: f64, limit: f64) -> bool {
    let largest_m_s2 = a0_m_s2.abs().max(end.acceleration_m_s2.abs());
    drag_unstable(end, dt_s, limit)
        || (end.velocity_m_s - v0_m_s).abs() > IMPLAUSIBLE_CHANGE * dt_s * largest_m_s2
}

/// Whether a fixed step of `dt_s` ending at `end` is beyond `limit`, the method's stability
/// interval (see [`Integrator::stability_limit`]), for the drag: the linearised drag rate
/// |∂a/∂v| = ρ Cd A |v| / m = 2 D / (m |v|), times the step, exceeds it. For Euler this is
/// exactly "one step's change of speed from drag exceeds the speed itself". Written without
/// a division: it runs at every step.
#[inline(always)]
fn drag_unstable(end: &Sample, dt_s: f64, limit: f64) -> bool {
    2.0 * dt_s * end.drag_n > limit * end.mass_kg * end.velocity_m_s.abs()
}

/// The sample at `t_s` inside `step`, by the method's own solution there. Out of line: the
/// maximum search calls it from several places, and inlined each time it cost the bundle
/// 11 KB of copies of the forces.
#[inline(never)]
fn sample_along(f: &Equations<AnyLaws<'_>>, step: &Step, t_s: f64) -> Sample {
    f.sample(t_s, &step.state_at(&OutOfLine(f), t_s))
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

/// Whether an event function with these values at a step's ends crosses zero in the step.
#[inline(always)]
fn changes_sign(g_start: f64, g_end: f64) -> bool {
    g_start > 0.0 && g_end <= 0.0
}

/// Airborne at pad height, or a rounding error below it, and going down (e.g. lifted off just
/// as the fuel ran out, or an apogee located at h = −4.9e-24 m): it lands where it is, at the
/// step's start. Ground contact must not depend on the sign of a rounding error (issue 12:
/// the landing never fired and the rocket sank 16.9 m into the ground).
#[inline(always)]
fn lands_where_it_is(kind: Watched, g_start: f64, g_end: f64) -> bool {
    kind == Watched::Landing && g_start <= 0.0 && g_end < g_start
}

/// Whether something happens in a step with these ends: a watched event function crosses.
/// In the air, by [`airborne_crossing`]; on the pad, by the loop over the plan's list.
#[inline(always)]
fn any_crossing(
    model: &Model,
    phase: &Phase,
    plan: &Plan,
    (t0_s, y0): (f64, &State),
    (t1_s, y1): (f64, &State),
) -> bool {
    if let Watch::Airborne { deployment } = plan.watch {
        return airborne_crossing(plan, deployment, y0, y1);
    }
    // A loop, not `Iterator::any`: that was left a call, with its arguments in memory.
    for &kind in plan.watched {
        let g_start = event_function(model, phase, plan, kind, t0_s, y0);
        let g_end = event_function(model, phase, plan, kind, t1_s, y1);
        if changes_sign(g_start, g_end) || lands_where_it_is(kind, g_start, g_end) {
            return true;
        }
    }
    false
}

/// How [`any_crossing`] tests a plan's watched events: in line for the sets watched in the
/// air ([`airborne_crossing`]), else by the loop over the list.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Watch {
    /// By the loop (on the pad: the liftoff's function needs the forces).
    General,
    /// Apogee and landing, and the parachute's altitude if `deployment`.
    Airborne { deployment: bool },
}

/// [`any_crossing`] for the events watched in the air, without the loop over the plan's list
/// and the choice of each event's function (without them, a fine-stepped flight takes 10 %
/// fewer instructions with Euler and 5 % fewer with RK4, by callgrind): the same functions
/// and the same tests, so the same answer (tested).
#[inline(always)]
fn airborne_crossing(plan: &Plan, deployment: bool, y0: &State, y1: &State) -> bool {
    let (h0_m, h1_m) = (y0.altitude_m, y1.altitude_m);
    let landing = changes_sign(h0_m, h1_m) || lands_where_it_is(Watched::Landing, h0_m, h1_m);
    let apogee = changes_sign(y0.velocity_m_s, y1.velocity_m_s);
    let deploy_m = plan.deploy_altitude_m;
    let deploys = deployment && changes_sign(h0_m - deploy_m, h1_m - deploy_m);
    // `|`, not `||`: each is a comparison or two, cheaper than a branch between them.
    landing | apogee | deploys
}

mod handlers;
mod quiet;
#[cfg(test)]
mod tests;
