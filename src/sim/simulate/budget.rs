//! The work one flight may do, decided here and nowhere else: [`MAX_STEPS`] steps and as
//! many samples offered, and [`MAX_ADAPTIVE_ATTEMPTS`] adaptive step attempts; a flight off
//! the vertical, whose steps all go through the driver and cost two to three times a vertical
//! one's, half of each. Past it the flight is refused, never returned cut short, so that no
//! input hangs the page.

use super::{Quiet, Run};
use crate::constants::{MAX_ADAPTIVE_ATTEMPTS, MAX_STEPS};
use crate::error::{Problem, ScenarioError};
use crate::member::{IntegratorMember, Member};

/// Where the flight is when its budget is checked.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Progress {
    /// Before a step: there must be room for one more.
    Flying,
    /// After the step that ended the flight: it may have filled the budget exactly.
    Ended,
}

/// How many more samples may be offered after `offered`.
#[inline(always)]
pub(super) fn samples_left(offered: usize) -> usize {
    MAX_STEPS.saturating_sub(offered)
}

/// How many more fixed steps, each offering one sample, fit after `steps` steps and `offered`
/// samples.
#[inline(always)]
pub(super) fn fixed_steps_left(steps: usize, offered: usize) -> usize {
    MAX_STEPS.saturating_sub(steps).min(samples_left(offered))
}

/// A flight off the vertical's share of the budgets, as a divisor: its steps at the budget
/// took 0.86 s against 0.31 s vertical (fixed), 0.80 against 0.25 s and 1.01 against 0.73 s
/// (adaptive) natively, so half the steps keeps its worst case within the vertical one's.
const OFF_THE_VERTICAL_DIVISOR: usize = 2;

impl<S: Quiet> Run<S> {
    /// The steps and the adaptive attempts this flight may take.
    pub(super) fn budgets(&self) -> (usize, usize) {
        if self.model.vertical {
            (MAX_STEPS, MAX_ADAPTIVE_ATTEMPTS)
        } else {
            (MAX_STEPS / OFF_THE_VERTICAL_DIVISOR, MAX_ADAPTIVE_ATTEMPTS / OFF_THE_VERTICAL_DIVISOR)
        }
    }

    /// Refuses the flight once its work is over the budget, naming the setting to change: the
    /// time step (or output interval), or the adaptive method's tolerance when its steps
    /// ran out.
    pub(super) fn within_budget(&self, progress: Progress) -> Result<(), ScenarioError> {
        let offered = self.log.recorder.offered();
        let (steps, attempts) = self.budgets();
        let attempts_spent = self.at.attempts >= attempts;
        let steps_spent = self.at.steps >= steps;
        let over = self.output.cut
            || match progress {
                Progress::Flying => steps_spent || attempts_spent || samples_left(offered) == 0,
                Progress::Ended => offered > MAX_STEPS,
            };
        if !over {
            return Ok(());
        }
        let stopped_at_s = self.at.t_s;
        // The adaptive method's dt only spaces its output: a larger one would not help.
        Err(if self.settings.method.is_adaptive() && (attempts_spent || steps_spent) {
            Problem::TooLong { stopped_at_s, attempts }.at(self.integration_member())
        } else {
            Problem::TooManySteps { dt_s: self.settings.dt_s, stopped_at_s, steps }
                .at(Member::Integrator(IntegratorMember::TimeStep))
        })
    }
}
