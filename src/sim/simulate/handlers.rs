//! What happens at each event, and the recording of samples and events.

use super::{Log, Quiet, Run, Scheduled, Watched};
use crate::dynamics::MotorPhase;
use crate::flight::{Compared, Event, EventKind, Outcome, Track};
use crate::motion::Motion;
use crate::recovery::Deployment;

impl<S: Motion> Log<S> {
    /// Logs an event of `stage` at the last recorded sample.
    pub(super) fn event(&mut self, kind: EventKind, stage: usize) {
        if let Some((at, track)) = self.recorder.last() {
            self.recorder.pin_last();
            let track = track.unwrap_or_else(|| Track::over_the_pad(&at));
            self.events.push(Event { kind, stage, at, track });
        }
    }
}

impl<S: Quiet> Run<S> {
    /// Handles a state event at the current state; returns the outcome if the flight is over.
    pub(super) fn handle(&mut self, kind: Watched) -> Option<Outcome> {
        self.plan = None;
        match kind {
            Watched::Liftoff => {
                self.record();
                self.phase.held = false;
                self.log(EventKind::Liftoff);
                self.restart_phase();
                None
            }
            Watched::RailExit => {
                self.record();
                self.phase.on_rail = false;
                self.log(EventKind::RailExit);
                self.restart_phase();
                self.record();
                None
            }
            Watched::Apogee => {
                self.at.state = self.at.state.at_apogee();
                self.record();
                self.log(EventKind::Apogee);
                self.log.apogee_s = Some(self.at.t_s);
                self.log.apogee_step = Some(self.at.steps);
                if let Some(Deployment::Altitude { altitude_m }) = self.deployment() {
                    if self.at.state.altitude_m() <= altitude_m {
                        self.deploy();
                    }
                }
                None
            }
            Watched::Deployment => {
                self.record();
                self.deploy();
                None
            }
            Watched::Landing => {
                self.at.state = self.at.state.on_the_ground();
                self.record();
                self.log(EventKind::Landing);
                Some(Outcome::Landed)
            }
        }
    }

    /// Handles a time-known event reached at the end of a step.
    pub(super) fn handle_scheduled(&mut self, event: Scheduled) -> Option<Outcome> {
        self.plan = None;
        match event {
            Scheduled::Knot => {
                let end = S::record_in(&self.model, &self.phase, self.at.t_s, &self.at.state);
                self.record_step_end(&end);
                None
            }
            Scheduled::Burnout => self.burn_out(),
            Scheduled::Ignition => {
                self.record();
                self.log(EventKind::Separation);
                self.phase = self.model.next_stage_lit(&self.phase, self.at.t_s);
                self.log(EventKind::Ignition);
                self.restart_phase();
                self.record();
                None
            }
            Scheduled::Deployment => {
                self.record();
                self.deploy();
                None
            }
        }
    }

    fn burn_out(&mut self) -> Option<Outcome> {
        self.record();
        self.log(EventKind::Burnout);
        if self.phase.held {
            return Some(self.closest_to_liftoff());
        }
        self.phase.motor = MotorPhase::Spent { burnout_s: self.at.t_s };
        self.restart_phase();
        self.record();
        None
    }

    /// A rocket held on the pad through its whole burn, with the thrust and weight of the
    /// instant where thrust came closest to the weight among the curve's knots and the burnout
    /// (now). Thrust is linear between the knots and the weight falls as the motor burns, so
    /// the closest approach is at a knot or next to one (inside a segment of falling thrust it
    /// can lie a little after the knot). Each knot ends a step, where the pad still held the
    /// rocket, so the thrust stated is below the weight stated.
    fn closest_to_liftoff(&self) -> Outcome {
        let (model, phase) = (&self.model, &self.phase);
        let propulsion = &model.vehicle.stages[phase.stage].propulsion;
        let ignited_s = match phase.motor {
            MotorPhase::Burning { ignited_s } => ignited_s,
            MotorPhase::Spent { burnout_s } => burnout_s,
        };
        let knots = propulsion.knots_s().iter().map(|k| ignited_s + k);
        let times = knots.filter(|&t_s| t_s < self.at.t_s).chain([self.at.t_s]);
        let compared = model.pad_hold();
        let figures = |t_s: f64| {
            let (weight_n, thrust_n) =
                (model.mass_kg(phase, t_s) * model.gravity.at(0.0), model.thrust_n(phase, t_s));
            match compared {
                Compared::UpwardThrust => (t_s, thrust_n * model.rail.cos_tilt, weight_n),
                _ => (t_s, thrust_n, weight_n * model.rail.cos_tilt),
            }
        };
        let margin = |&(_, thrust_n, weight_n): &(f64, f64, f64)| thrust_n - weight_n;
        let closest = times.map(figures).max_by(|a, b| margin(a).total_cmp(&margin(b)));
        let (at_s, thrust_n, weight_n) = closest.unwrap_or_else(|| figures(self.at.t_s));
        let burnt_out = at_s == self.at.t_s;
        Outcome::NoLiftoff { thrust_n, weight_n, at_s: (!burnt_out).then_some(at_s), compared }
    }

    fn deploy(&mut self) {
        self.phase.chute_open = true;
        self.log(EventKind::Deployment);
        self.restart_phase();
        self.record();
    }

    /// After a phase change: the rate changes and the adaptive step size is forgotten.
    fn restart_phase(&mut self) {
        self.model.refresh(&mut self.phase);
        self.stepper.restart();
        self.at.rate = S::rate_in(&self.model, &self.phase, self.at.t_s, &self.at.state);
    }

    /// Appends the current state to the time series, unless it shows what the last sample
    /// shows (an event that changes nothing a sample shows, such as the burnout of a curve
    /// that ends at zero thrust, or a rail exit without thrust that changes only the
    /// horizontal acceleration), and refreshes the cached rate.
    pub(super) fn record(&mut self) {
        let f = S::equations(&self.model, &self.phase);
        let record = S::record(&f, self.at.t_s, &self.at.state);
        self.at.rate = S::rate_from(&f, &record);
        self.log.peaks.sample(&record);
        let shown = (*S::sample(&record), S::kept_track(&record));
        if !self.log.recorder.last_shows(&shown.0, shown.1.as_ref()) {
            self.log.recorder.record(shown.0, shown.1);
        }
    }

    /// At a step's end, given its sample: fixed-step methods record every step; the adaptive
    /// one records its evenly spaced outputs instead. The rate there is the sample's.
    pub(super) fn record_step_end(&mut self, end: &S::Record) {
        self.at.rate = S::rate_from(&S::equations(&self.model, &self.phase), end);
        if !self.settings.method.is_adaptive() {
            self.log.recorder.record(*S::sample(end), S::kept_track(end));
        }
    }

    /// Logs an event at the last recorded sample.
    pub(super) fn log(&mut self, kind: EventKind) {
        self.log.event(kind, self.phase.stage);
    }

    /// Steady descent speed under the open canopy at the pad, m/s: √(2 m g / (ρ Cd A)).
    pub(super) fn descent_rate_m_s(&self) -> Option<f64> {
        if !self.phase.chute_open {
            return None;
        }
        let air = self.model.atmosphere.air_at(0.0);
        let drag_area_m2 = self.model.drag_area_m2(&self.phase, 0.0);
        let weight_n = self.model.mass_kg(&self.phase, self.at.t_s) * self.model.gravity.at(0.0);
        Some((2.0 * weight_n / (air.density_kg_m3 * drag_area_m2)).sqrt())
    }
}
