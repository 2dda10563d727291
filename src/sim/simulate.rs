//! The flight driver: integrates phase by phase, ending steps at scheduled events (burnout,
//! thrust-curve knots, ignition, timed deployment) and locating state events (liftoff, apogee,
//! altitude deployment, landing) inside the step where their event function changes sign.

use crate::constants::MAX_STEPS;
use crate::dynamics::{Model, MotorPhase, Phase};
use crate::error::{Divergence, Problem, ScenarioError};
use crate::events::locate_crossing;
use crate::flight::{Event, EventKind, Flight, Outcome};
use crate::flying::Flying;
use crate::inputs::Inputs;
use crate::integrator::Integrator;
use crate::member::{IntegratorMember, Member};
use crate::motion::{Motion, OutOfLine};
use crate::motor::Motor;
use crate::ode::System;
use crate::peaks::{Located, Peaks};
use crate::recorder::Recorder;
use crate::recovery::Deployment;
use crate::scenario::{IntegratorSettings, Scenario};
use crate::shape::MARGINAL_CAL;
use crate::stepper::{Grid, Step, StepSize, Stepper};
use crate::summary::{Summary, Warning, SAFE_DEPLOYMENT_SPEED_M_S, SAFE_RAIL_EXIT_SPEED_M_S};
use crate::vehicle::{Propulsion, Vehicle};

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

/// As [`simulate_scenario_keeping`] with the parachute left stowed, without copying the
/// scenario: until it opens, the flight with a parachute is this one. With it, the last
/// stage's motor as the flight resolved it (`None` for a constant one), so that it is not read
/// again.
pub(crate) fn simulate_without_parachute(
    scenario: &Scenario,
    max_samples: Option<usize>,
) -> Result<(Flight, Option<Motor>), ScenarioError> {
    let mut vehicle = Vehicle::resolve(scenario)?;
    vehicle.parachute = None;
    let motor = vehicle.stages.last().and_then(|stage| match &stage.propulsion {
        Propulsion::Curve(motor) => Some(Motor::clone(motor)),
        Propulsion::Constant { .. } => None,
    });
    let model = Model::new(vehicle, scenario);
    let flight = fly_as::<Flying>(model, scenario, max_samples, Stepping::QuietRuns)?;
    Ok((flight, motor))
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
    let model = Model::new(vehicle, scenario);
    let mut flight = fly_as::<Flying>(model, scenario, max_samples, stepping)?;
    flight.summary.warnings = warnings(scenario, &flight.summary);
    flight.summary.static_margin_cal =
        scenario.rocket.map(|shape| shape.stability(scenario.area_m2).margin_cal);
    Ok(flight)
}

/// The largest angle of attack of a flight of `scenario`, and when, if its rocket has a
/// shape (without one it turns into the wind at once).
fn angle_of_attack(scenario: &Scenario, located: &Located) -> (Option<f64>, Option<f64>) {
    match scenario.rocket {
        Some(_) => (Some(located.angle_of_attack_deg.value), Some(located.angle_of_attack_deg.t_s)),
        None => (None, None),
    }
}

/// Flies `model` as the motion `S`.
fn fly_as<S: Quiet>(
    model: Model,
    scenario: &Scenario,
    max_samples: Option<usize>,
    stepping: Stepping,
) -> Result<Flight, ScenarioError> {
    let mut run = Run::<S>::new(model, &scenario.integrator, max_samples);
    run.at.state = S::on_the_pad(&run.model);
    run.settings.quiet_runs = stepping == Stepping::QuietRuns && !run.settings.method.is_adaptive();
    let outcome = run.fly()?;
    let peaks = &run.log.peaks;
    let located = peaks.located();
    let mut summary = Summary::new(&located, &run.log.events, peaks.highest_sample());
    summary.descent_rate_m_s = run.descent_rate_m_s();
    (summary.max_angle_of_attack_deg, summary.max_angle_of_attack_time_s) =
        angle_of_attack(scenario, &located);
    if !summary.is_finite() {
        return Err(run.diverged(Divergence::SummaryNotFinite));
    }
    let (samples, track) = run.log.recorder.into_series();
    Ok(Flight { samples, track, events: run.log.events, outcome, summary })
}

/// The launch field's warnings about a flight of `scenario`.
fn warnings(scenario: &Scenario, summary: &Summary) -> Vec<Warning> {
    let mut warnings = Vec::new();
    if let Some(shape) = &scenario.rocket {
        // The smaller of liftoff's and burnout's: the margin at its worst.
        let stability = shape.stability(scenario.area_m2);
        let margin_cal = stability.margin_cal.min(stability.margin_burnout_cal);
        if margin_cal < 0.0 {
            warnings.push(Warning::Unstable { margin_cal });
        } else if margin_cal < MARGINAL_CAL {
            warnings.push(Warning::Marginal { margin_cal });
        }
    }
    let turns_at_once = scenario.rocket.is_none();
    match summary.rail_exit_speed_m_s {
        Some(speed_m_s) if speed_m_s < SAFE_RAIL_EXIT_SPEED_M_S => {
            warnings.push(Warning::SlowRailExit { speed_m_s, turns_at_once });
        }
        None if scenario.launch.rail_length_m == 0.0 && !scenario.flies_vertically() => {
            warnings.push(Warning::NoRail);
        }
        _ => {}
    }
    let fast_deployment = summary.deployment_speed_m_s.filter(|s| *s > SAFE_DEPLOYMENT_SPEED_M_S);
    if let Some(speed_m_s) = fast_deployment {
        let deploy = scenario.parachute.map(|p| p.deploy);
        let after_burnout = matches!(deploy, Some(Deployment::Burnout { .. }));
        warnings.push(Warning::FastDeployment { speed_m_s, after_burnout });
    }
    warnings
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
    watch: Watch,
}

/// A state event found inside a step.
struct Crossing<S> {
    kind: Watched,
    t_s: f64,
    state: S,
}

/// What ended a step: how the driver goes on from its end.
enum StepEnd<S: Motion> {
    /// Nothing happened: the step ended on the grid (or, for the adaptive method, where its
    /// error control put it), at this record.
    Quiet(S::Record),
    /// A watched state event inside the step, where the step is cut.
    Crossed(Crossing<S>),
    /// The scheduled event at the step's end, or due now without a step.
    Scheduled(Scheduled),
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
    fn fill<S: Motion>(
        &mut self,
        (model, phase): (&Model, &Phase),
        f: &S::Equations<'_>,
        step: &Step<S>,
        until_s: f64,
        (recorder, peaks): (&mut Recorder, &mut Peaks<S>),
    ) {
        if !self.enabled {
            return;
        }
        while self.next_s < until_s {
            if samples_left(recorder.offered()) == 0 {
                self.cut = true;
                return;
            }
            let record = S::record_in(model, phase, self.next_s, &step.state_at(f, self.next_s));
            peaks.sample(&record);
            recorder.record(*S::sample(&record), S::kept_track(&record));
            self.next_s += self.dt_s;
        }
    }
}

/// Where the flight has got to: what moves at every step.
#[derive(Clone, Copy)]
pub(super) struct Cursor<S: Motion> {
    pub t_s: f64,
    pub state: S,
    /// f(t, state) in the current phase, kept so that each step evaluates it once.
    pub rate: S::Rate,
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
struct Log<S: Motion> {
    recorder: Recorder,
    /// The figures of merit, over every step.
    peaks: Peaks<S>,
    events: Vec<Event>,
    apogee_s: Option<f64>,
    /// The step count at the last apogee.
    apogee_step: Option<usize>,
}

/// One simulation in progress.
struct Run<S: Motion> {
    model: Model,
    stepper: Stepper<S>,
    settings: Settings,
    /// What moves.
    at: Cursor<S>,
    /// What the rocket is doing between two events.
    phase: Phase,
    /// The events ahead; `None` after an event, until computed again.
    plan: Option<Plan>,
    output: Output,
    /// What is logged.
    log: Log<S>,
}

impl<S: Quiet> Run<S> {
    fn new(model: Model, settings: &IntegratorSettings, max_samples: Option<usize>) -> Run<S> {
        let phase = model.on_the_pad();
        let burn_s = model.vehicle.stages[0].propulsion.burn_time_s();
        // Room for a typical flight (about three burn times) without regrowing and copying.
        let expected_samples = (3.0 * burn_s / settings.dt_s).min(MAX_STEPS as f64) as usize;
        let tracked = !model.vertical;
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
                state: S::default(),
                rate: S::Rate::default(),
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
                recorder: Recorder::new(max_samples, expected_samples, tracked),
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
                S::take_quiet_steps(self, &plan);
            }
            self.within_budget(Progress::Flying)?;
            if let Some(outcome) = self.advance()? {
                self.within_budget(Progress::Ended)?;
                return Ok(outcome);
            }
        }
    }

    /// Takes one step (ending at the next scheduled event or cut at a state event) and
    /// handles what ended it.
    fn advance(&mut self) -> Result<Option<Outcome>, ScenarioError> {
        let plan = self.plan();
        Ok(match self.take_step(&plan)? {
            StepEnd::Quiet(end) => {
                self.at.grid.advance();
                self.record_step_end(&end);
                None
            }
            StepEnd::Crossed(crossing) => self.at_event(|run| run.handle(crossing.kind)),
            // A bend of the thrust curve: the phase goes on, so no phase to settle.
            StepEnd::Scheduled(Scheduled::Knot) => self.handle_scheduled(Scheduled::Knot),
            StepEnd::Scheduled(event) => self.at_event(|run| run.handle_scheduled(event)),
        })
    }

    /// Takes one step of `plan` from the current state, refusing it if it diverged, and moves
    /// to its end (or to the crossing that cuts it), with its outputs and peaks taken in.
    fn take_step(&mut self, plan: &Plan) -> Result<StepEnd<S>, ScenarioError> {
        if let Some(event) = plan.scheduled.filter(|_| plan.stop_s <= self.at.t_s) {
            // Due now (e.g. an ignition with no delay): no step to take first. Counted as a
            // step, so that even a chain of such events stays within the budget.
            self.at.steps += 1;
            return Ok(StepEnd::Scheduled(event));
        }
        let f = S::equations(&self.model, &self.phase);
        let stops = (self.at.grid.next_s(), plan.stop_s);
        let stepped = self.stepper.step(&f, self.at.t_s, &self.at.state, &self.at.rate, stops);
        match stepped {
            Ok(attempts) if self.settings.method.is_adaptive() => self.at.attempts += attempts,
            Ok(_) => {}
            Err(reason) => return Err(self.diverged(reason.into())),
        }
        self.at.steps += 1;
        let step = self.stepper.last();
        let (end, mut crossing) = self.check_step(plan, &f, step)?;
        if let Some(exit) = crossing.take_if(|c| passes_by::<S>(c)) {
            // Off the rail with the same equations: marked where it happens, the step going
            // on to its end (so that its arithmetic, and the grid's, stay the same).
            let log = (&mut self.log.recorder, &mut self.log.peaks);
            self.output.fill((&self.model, &self.phase), &f, step, exit.t_s, log);
            let record = S::record(&f, exit.t_s, &exit.state);
            self.log.peaks.sample(&record);
            self.log.recorder.record(*S::sample(&record), S::kept_track(&record));
            self.log.event(EventKind::RailExit, self.phase.stage);
            self.phase.on_rail = false;
            let plan = Plan { watch: self.watch(), ..*plan };
            self.plan = Some(plan);
            crossing = self.check_step(&plan, &f, step)?.1;
        }
        let plan = self.plan.unwrap_or(*plan);
        if let Some(crossing) = crossing {
            let log = (&mut self.log.recorder, &mut self.log.peaks);
            self.output.fill((&self.model, &self.phase), &f, step, crossing.t_s, log);
            let end = S::record(&f, crossing.t_s, &crossing.state);
            self.log.peaks.step(step.t0_s, &step.y0, &end);
            (self.at.t_s, self.at.state) = (crossing.t_s, crossing.state);
            return Ok(StepEnd::Crossed(crossing));
        }
        let log = (&mut self.log.recorder, &mut self.log.peaks);
        self.output.fill((&self.model, &self.phase), &f, step, step.t1_s, log);
        self.log.peaks.step(step.t0_s, &step.y0, &end);
        (self.at.t_s, self.at.state) = (step.t1_s, step.y1);
        Ok(match plan.scheduled {
            Some(event) if step.t1_s == plan.stop_s => StepEnd::Scheduled(event),
            _ => StepEnd::Quiet(end),
        })
    }

    /// Handles an event reached now: the phase that ends is settled first (its maxima
    /// located by its own equations), the next one begun after.
    fn at_event(&mut self, handle: impl FnOnce(&mut Run<S>) -> Option<Outcome>) -> Option<Outcome> {
        self.settle_peaks();
        let outcome = handle(self);
        self.begin_peaks();
        outcome
    }

    /// Locates the maxima of the phase that ends now, by the integrator's own solution.
    fn settle_peaks(&mut self) {
        let f = S::equations(&self.model, &self.phase);
        let stepper = &self.stepper;
        self.log.peaks.settle(|span| {
            let step = stepper.retake(&OutOfLine(&f), span.t0_s, &span.y0, span.t1_s);
            move |t_s| sample_along::<S>(&f, &step, t_s)
        });
    }

    /// Starts following the maxima of the phase that begins now.
    fn begin_peaks(&mut self) {
        let record = S::record_in(&self.model, &self.phase, self.at.t_s, &self.at.state);
        self.log.peaks.begin_phase(&record);
    }

    fn diverged(&self, reason: Divergence) -> ScenarioError {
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

    /// The first state event whose function changes sign from positive to non-positive inside
    /// `step`, or a landing at the step's lowest point where it turns up.
    #[inline(always)]
    fn earliest_crossing(
        &self,
        plan: &Plan,
        f: &impl System<S>,
        step: &Step<S>,
    ) -> Option<Crossing<S>> {
        let mut earliest: Option<Crossing<S>> = None;
        let watch = plan.watch;
        let at = |tau_s: f64| step.t0_s + tau_s;
        for &kind in watch.events() {
            let g =
                |t_s: f64, state: &S| watch.function(kind, &self.model, &self.phase, t_s, state);
            // One function of τ for both searches (the event's, and a turn-up's lowest point,
            // where the apogee's function with its sign turned crosses zero), so that the root
            // finder is compiled once.
            let along = |kind: Watched, sign: f64| {
                move |tau_s: f64| {
                    let state = step.state_at(f, at(tau_s));
                    sign * watch.function(kind, &self.model, &self.phase, at(tau_s), &state)
                }
            };
            let (g_start, mut g_end) = (g(step.t0_s, &step.y0), g(step.t1_s, &step.y1));
            if lands_where_it_is(kind, g_start, g_end) {
                return Some(Crossing { kind, t_s: step.t0_s, state: step.y0 });
            }
            let mut span_s = step.t1_s - step.t0_s;
            let by_altitude = matches!(kind, Watched::Landing | Watched::Deployment);
            if by_altitude
                && !changes_sign(g_start, g_end)
                && turns_up(&step.y0, &step.y1)
                && step.y0.climb_m_s() < 0.0
            {
                if kind == Watched::Landing && g_start <= 0.0 {
                    // At the pad's height and going down: it lands where it is.
                    return Some(Crossing { kind, t_s: step.t0_s, state: step.y0 });
                }
                // The lowest point, where the velocity turns from down to up: the search for
                // the ground (or the parachute's altitude) ends there, if it is reached at all.
                let (down, up) = (-step.y0.climb_m_s(), -step.y1.climb_m_s());
                span_s = locate_crossing(along(Watched::Apogee, -1.0), span_s, down, up);
                g_end = g(at(span_s), &step.state_at(f, at(span_s)));
            }
            if !changes_sign(g_start, g_end) {
                continue;
            }
            let tau_s = locate_crossing(along(kind, 1.0), span_s, g_start, g_end);
            if earliest.as_ref().is_none_or(|e| at(tau_s) < e.t_s) {
                earliest =
                    Some(Crossing { kind, t_s: at(tau_s), state: step.state_at(f, at(tau_s)) });
            }
        }
        earliest
    }

    /// The state events to look for until the next event.
    fn watch(&self) -> Watch {
        match self.deployment() {
            _ if self.phase.held => Watch::OnThePad,
            _ if self.phase.on_rail => Watch::OnTheRail { length_m: self.model.rail.length_m },
            Some(Deployment::Altitude { altitude_m }) if self.log.apogee_s.is_some() => {
                Watch::ToDeploy { altitude_m }
            }
            _ => Watch::Airborne,
        }
    }

    /// What to watch for until the next event (computed once per event, not per step).
    fn plan(&mut self) -> Plan {
        if let Some(plan) = self.plan {
            return plan;
        }
        let (stop_s, scheduled) = self.next_scheduled();
        let plan = Plan { stop_s, scheduled, watch: self.watch() };
        self.plan = Some(plan);
        // A new plan follows an event: the fixed steps' times start again from it.
        self.at.grid = Grid::starting_at(self.settings.step, self.at.t_s);
        plan
    }
}

/// Whether `crossing` is a rail exit that leaves the equations as they were (see
/// [`Motion::rail_exit_changes_equations`]).
fn passes_by<S: Motion>(crossing: &Crossing<S>) -> bool {
    crossing.kind == Watched::RailExit && !crossing.state.rail_exit_changes_equations()
}

/// The sample at `t_s` inside `step`, by the method's own solution there. Out of line: the
/// maximum search calls it from several places, and inlined each time it would copy the
/// forces into each of them.
#[inline(never)]
fn sample_along<S: Motion>(f: &S::Equations<'_>, step: &Step<S>, t_s: f64) -> S::Record {
    S::record(f, t_s, &step.state_at(&OutOfLine(f), t_s))
}

mod budget;
mod checks;
mod handlers;
mod quiet;
mod schedule;
#[cfg(test)]
mod tests;
mod watch;

use budget::{samples_left, Progress};
pub(crate) use checks::{step_unstable, IMPLAUSIBLE_CHANGE};
use quiet::Quiet;
use watch::{changes_sign, lands_where_it_is, turns_up, Watch, Watched};
