//! The time-known events ahead: burnout, the thrust curve's next bend, the next stage's
//! ignition, and a parachute opened at a set time after apogee or burnout.

use super::{Quiet, Run, Scheduled};
use crate::dynamics::MotorPhase;
use crate::recovery::Deployment;

impl<S: Quiet> Run<S> {
    /// The earliest time-known event after now, and its time (∞ if none).
    pub(super) fn next_scheduled(&self) -> (f64, Option<Scheduled>) {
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
}
