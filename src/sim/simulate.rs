//! The flight driver: integrates phase by phase, locating every event inside its step.

use super::constants::{GRAVITY_M_S2, MAX_STEPS};
use super::dynamics::{Phase, Rocket};
use super::error::InputError;
use super::events::locate_crossing;
use super::flight::{Event, EventKind, Flight, Outcome, Sample};
use super::inputs::Inputs;
use super::integrator::{Integrator, OdeState};
use super::state::{Rate, State};
use super::summary::Summary;

/// Simulates one flight from ignition (t = 0) to landing.
///
/// Validates the inputs first; the work is bounded by [`MAX_STEPS`] integration steps.
pub fn simulate(inputs: &Inputs) -> Result<Flight, InputError> {
    inputs.validate()?;
    let mut run = Run::new(inputs);
    let outcome = run.fly()?;
    let summary = Summary::of(&run.samples, &run.events);
    Ok(Flight { inputs: *inputs, samples: run.samples, events: run.events, outcome, summary })
}

/// A zero-crossing found inside a step.
struct Crossing {
    kind: EventKind,
    after_s: f64,
    state: State,
}

/// The mutable state of one simulation in progress.
struct Run {
    rocket: Rocket,
    integrator: Integrator,
    dt_s: f64,
    burnout_time_s: f64,
    t_s: f64,
    state: State,
    phase: Phase,
    /// f(t, state) in the current phase, kept so that each step evaluates it once.
    rate: Rate,
    steps: usize,
    samples: Vec<Sample>,
    events: Vec<Event>,
}

impl Run {
    fn new(inputs: &Inputs) -> Run {
        let rocket = Rocket::new(inputs);
        let state = State { altitude_m: 0.0, velocity_m_s: 0.0, mass_kg: inputs.initial_mass_kg };
        let burnout_time_s = inputs.fuel_mass_kg / inputs.burn_rate_kg_s.max(f64::MIN_POSITIVE);
        // Room for a typical flight (about three burn times) without regrowing and copying.
        let expected_samples = (3.0 * burnout_time_s / inputs.dt_s).min(MAX_STEPS as f64) as usize;
        Run {
            rocket,
            integrator: inputs.integrator,
            dt_s: inputs.dt_s,
            burnout_time_s,
            t_s: 0.0,
            state,
            phase: Phase::OnPad,
            rate: rocket.rate(Phase::OnPad, &state),
            steps: 0,
            samples: Vec::with_capacity(expected_samples + 8),
            events: Vec::with_capacity(4),
        }
    }

    fn fly(&mut self) -> Result<Outcome, InputError> {
        if self.burnout_time_s == 0.0 {
            self.record();
            return Ok(Outcome::NoFuel);
        }
        if self.rocket.weight_excess_n(&self.state) < 0.0 {
            self.switch_to(Phase::Powered);
            self.record();
            self.log(EventKind::Liftoff);
        } else {
            self.record();
        }
        loop {
            if self.steps >= MAX_STEPS {
                return Err(InputError::TooManySteps { dt_s: self.dt_s, stopped_at_s: self.t_s });
            }
            if let Some(outcome) = self.advance()? {
                return Ok(outcome);
            }
        }
    }

    /// Takes one step (shortened to end at burnout or at an event) and handles its event.
    fn advance(&mut self) -> Result<Option<Outcome>, InputError> {
        let until_burnout_s = self.burnout_time_s - self.t_s;
        // The tolerance absorbs the rounding of t accumulated over many steps, so that no step
        // of a few ulps is left before burnout.
        let rounding_s = 1e-9 * self.burnout_time_s.max(self.dt_s);
        let reaches_burnout =
            self.phase != Phase::Coasting && until_burnout_s <= self.dt_s + rounding_s;
        let step_s = if reaches_burnout { until_burnout_s } else { self.dt_s };
        let end = self.trial_step(step_s);
        self.steps += 1;
        if !end.is_finite() {
            return Err(InputError::Diverged { dt_s: self.dt_s, at_s: self.t_s });
        }
        if let Some(crossing) = self.earliest_crossing(step_s, &end) {
            self.t_s += crossing.after_s;
            self.state = crossing.state;
            return Ok(self.handle(crossing.kind));
        }
        self.state = end;
        if reaches_burnout {
            self.t_s = self.burnout_time_s;
            return Ok(self.handle(EventKind::Burnout));
        }
        self.t_s += step_s;
        self.record();
        Ok(None)
    }

    fn trial_step(&self, step_s: f64) -> State {
        let (rocket, phase) = (self.rocket, self.phase);
        let f = move |_t_s: f64, y: &State| rocket.rate(phase, y);
        self.integrator.step(&f, self.t_s, &self.state, step_s, &self.rate)
    }

    /// The first event whose function changes sign from positive to non-positive in the step.
    fn earliest_crossing(&self, step_s: f64, end: &State) -> Option<Crossing> {
        let mut earliest: Option<Crossing> = None;
        for &kind in self.watched_events() {
            let g = |state: &State| self.event_function(kind, state);
            let (g_start, g_end) = (g(&self.state), g(end));
            if !(g_start > 0.0 && g_end <= 0.0) {
                continue;
            }
            let after_s = locate_crossing(|tau| g(&self.trial_step(tau)), step_s, g_start, g_end);
            if earliest.as_ref().is_none_or(|e| after_s < e.after_s) {
                earliest = Some(Crossing { kind, after_s, state: self.trial_step(after_s) });
            }
        }
        earliest
    }

    fn watched_events(&self) -> &'static [EventKind] {
        match self.phase {
            Phase::OnPad => &[EventKind::Liftoff],
            Phase::Powered | Phase::Coasting => &[EventKind::Apogee, EventKind::Landing],
        }
    }

    /// Positive before the event, zero or negative from it on.
    fn event_function(&self, kind: EventKind, state: &State) -> f64 {
        match kind {
            EventKind::Liftoff => self.rocket.weight_excess_n(state),
            EventKind::Apogee => state.velocity_m_s,
            EventKind::Landing => state.altitude_m,
            EventKind::Burnout => self.burnout_time_s - self.t_s,
        }
    }

    /// Records the event at the current state and switches phase; returns the outcome if the
    /// flight is over.
    fn handle(&mut self, kind: EventKind) -> Option<Outcome> {
        match kind {
            EventKind::Liftoff => {
                self.record();
                self.switch_to(Phase::Powered);
                self.log(kind);
                None
            }
            EventKind::Burnout => {
                self.state.mass_kg = self.rocket.dry_mass_kg;
                self.record();
                self.log(kind);
                if self.phase == Phase::OnPad {
                    return Some(Outcome::NoLiftoff {
                        thrust_n: self.rocket.thrust_n,
                        weight_n: self.rocket.dry_mass_kg * GRAVITY_M_S2,
                    });
                }
                self.switch_to(Phase::Coasting);
                self.record();
                None
            }
            EventKind::Apogee => {
                self.state.velocity_m_s = 0.0;
                self.record();
                self.log(kind);
                None
            }
            EventKind::Landing => {
                self.state.altitude_m = 0.0;
                self.record();
                self.log(kind);
                Some(Outcome::Landed)
            }
        }
    }

    fn switch_to(&mut self, phase: Phase) {
        self.phase = phase;
        self.rate = self.rocket.rate(phase, &self.state);
    }

    /// Appends the current state to the time series (and refreshes the cached rate).
    #[inline]
    fn record(&mut self) {
        self.rate = self.rocket.rate(self.phase, &self.state);
        self.samples.push(Sample {
            t_s: self.t_s,
            altitude_m: self.state.altitude_m,
            velocity_m_s: self.state.velocity_m_s,
            acceleration_m_s2: self.rate.acceleration_m_s2,
            mass_kg: self.state.mass_kg,
            thrust_n: self.rocket.thrust_n(self.phase),
            drag_n: self.rocket.drag_n(self.state.velocity_m_s),
        });
    }

    /// Logs an event at the last recorded sample.
    fn log(&mut self, kind: EventKind) {
        if let Some(&at) = self.samples.last() {
            self.events.push(Event { kind, at });
        }
    }
}
