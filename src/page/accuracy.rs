//! "Is the time step small enough?": what the panel measures of a scenario (the chosen
//! method's apogee error against a converged reference, and Euler's and RK4's error against
//! the step, within a time budget) and what it says of it.

use crate::analysis::accuracy::{
    error_curve_until, observed_order, step_error, StepError, CURVE_STEPS_S, REFERENCE_TOLERANCE,
};
use crate::controls::{error_message, ControlId};
use crate::sim::{format_number, format_significant, Integrator, Scenario, ScenarioError, Units};
use crate::units::Dimension;

/// Most time the curves may take, ms: a pause the reader notices but does not mind, once the
/// inputs have settled (a costly rocket gets the largest, cheapest steps only).
pub const CURVES_BUDGET_MS: f64 = 150.0;

/// What the panel shows for one scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Accuracy {
    /// The chosen method and step, and its error.
    pub error: StepError,
    /// The chosen method.
    pub method: Integrator,
    /// Its step (or Dormand–Prince's output interval), s.
    pub dt_s: f64,
    /// Euler's (step, error) points that flew with a positive error.
    pub euler: Vec<(f64, f64)>,
    /// RK4's.
    pub rk4: Vec<(f64, f64)>,
    /// Their observed orders.
    pub orders: (Option<f64>, Option<f64>),
}

/// Why the panel has nothing to measure.
#[derive(Clone, Debug, PartialEq)]
pub enum Unmeasured {
    /// The scenario, or its reference, does not fly.
    Refused(ScenarioError),
    /// The rocket stays on the pad: every method gives the same.
    NoLiftoff,
}

/// Measures `scenario`, the curves stopping once `now_ms()` is [`CURVES_BUDGET_MS`] past their
/// start.
pub fn measure(scenario: &Scenario, now_ms: impl Fn() -> f64) -> Result<Accuracy, Unmeasured> {
    let error = step_error(scenario).map_err(Unmeasured::Refused)?;
    if error.reference_apogee_m == 0.0 {
        return Err(Unmeasured::NoLiftoff);
    }
    let reference = error.reference_apogee_m;
    let deadline = now_ms() + CURVES_BUDGET_MS;
    let curve = |method| {
        error_curve_until(scenario, method, &CURVE_STEPS_S, reference, || now_ms() > deadline)
    };
    let (euler, rk4) = (curve(Integrator::Euler), curve(Integrator::Rk4));
    let orders = (observed_order(&euler, reference), observed_order(&rk4, reference));
    let flown =
        |c: Vec<(f64, Option<f64>)>| c.into_iter().filter_map(|(dt, e)| Some((dt, e?))).collect();
    Ok(Accuracy {
        error,
        method: scenario.integrator.method,
        dt_s: scenario.integrator.dt_s,
        euler: flown(euler),
        rk4: flown(rk4),
        orders,
    })
}

/// "Runge–Kutta 4 at a time step of 0.1 s: apogee off by 6.6 m (0.016 %) against a converged
/// reference (Dormand–Prince at tolerance 1e-13)."
pub fn verdict(a: &Accuracy, units: Units) -> String {
    let off = Dimension::Length.format(a.error.error_m().abs(), units);
    let percent = format_significant(100.0 * a.error.relative().abs(), 2);
    let setting = match a.method {
        Integrator::Dopri5 => {
            format!("Dormand–Prince at its tolerances, output every {} s", format_number(a.dt_s))
        }
        method => format!("{} at a time step of {} s", method.label(), format_number(a.dt_s)),
    };
    format!("{setting}: apogee off by {off} ({percent} %) against a converged reference (Dormand–Prince at tolerance {}).", format_number(REFERENCE_TOLERANCE))
}

/// Why nothing is measured, naming the control to correct as the page does beside it (given
/// the control changed last and the page's `scenario`, for its terms and units).
pub fn unmeasured(
    why: &Unmeasured,
    last_changed: Option<ControlId>,
    scenario: &Scenario,
) -> String {
    match why {
        Unmeasured::Refused(error) => {
            let message = error_message(error, last_changed, scenario, scenario.units);
            format!("Cannot measure: {message}")
        }
        Unmeasured::NoLiftoff => {
            "Cannot measure: the rocket does not lift off: every method gives the same".into()
        }
    }
}

/// The measured slopes of Euler and RK4 in words, if both were measured.
pub fn orders(a: &Accuracy) -> Option<String> {
    let (Some(p1), Some(p4)) = a.orders else { return None };
    Some(format!(
        "Measured slopes: Euler {}, RK4 {} (their orders are 1 and 4: halve the step and Euler's error halves, RK4's falls sixteenfold).",
        format_significant(p1, 2),
        format_significant(p4, 2)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controls::{message_at, Field};
    use std::cell::Cell;

    #[test]
    fn the_report_rocket_is_measured_with_slopes_one_and_four() {
        let accuracy = measure(&Scenario::default(), || 0.0).unwrap();
        assert_eq!((accuracy.method, accuracy.dt_s), (Integrator::Rk4, 0.1));
        assert_eq!(
            (accuracy.euler.len(), accuracy.rk4.len()),
            (CURVE_STEPS_S.len(), CURVE_STEPS_S.len())
        );
        let verdict = verdict(&accuracy, Units::Si);
        assert!(
            verdict.starts_with("Runge–Kutta 4 at a time step of 0.1 s: apogee off by ")
                && verdict.ends_with(
                    " against a converged reference (Dormand–Prince at tolerance 1e-13)."
                ),
            "{verdict}"
        );
        let orders = orders(&accuracy).unwrap();
        assert!(orders.starts_with("Measured slopes: Euler 1"), "{orders}");
        assert!(orders.contains(", RK4 4") || orders.contains(", RK4 3."), "{orders}");
    }

    #[test]
    fn the_curves_stop_at_the_budget() {
        let clock = Cell::new(0.0);
        let ticking = || {
            clock.set(clock.get() + CURVES_BUDGET_MS / 3.0);
            clock.get()
        };
        let accuracy = measure(&Scenario::default(), ticking).unwrap();
        assert!(
            accuracy.euler.len() + accuracy.rk4.len() < 2 * CURVE_STEPS_S.len(),
            "{accuracy:?}"
        );
    }

    #[test]
    fn dormand_prince_is_said_by_its_output_interval() {
        let mut scenario = Scenario::default();
        scenario.integrator.method = Integrator::Dopri5;
        let accuracy = measure(&scenario, || 0.0).unwrap();
        let verdict = verdict(&accuracy, Units::UsCustomary);
        assert!(
            verdict.starts_with(
                "Dormand–Prince at its tolerances, output every 0.1 s: apogee off by "
            ),
            "{verdict}"
        );
        assert!(verdict.contains(" ft ("), "in the page's units: {verdict}");
    }

    #[test]
    fn a_refused_time_step_names_the_control_not_the_member() {
        let mut scenario = Scenario::default();
        Field::TimeStep.write(&mut scenario, 20.0);
        let why = measure(&scenario, || 0.0).unwrap_err();
        let text = unmeasured(&why, None, &scenario);
        assert_eq!(text, "Cannot measure: Time step: must be between 0.000 001 and 10 s, not 20 s");
        // In the page's units and the control's terms, as the control's own message.
        let mut thrust = Scenario { units: Units::UsCustomary, ..Scenario::default() };
        Field::Thrust.write(&mut thrust, 1e9);
        let why = measure(&thrust.to_pin(), || 0.0).unwrap_err();
        let Unmeasured::Refused(error) = &why else { panic!("{why:?}") };
        let beside = message_at(error, ControlId::Field(Field::Thrust), &thrust, thrust.units);
        assert_eq!(unmeasured(&why, None, &thrust), format!("Cannot measure: {beside}"));
        assert!(beside.starts_with("Thrust: must be between 0 and ") && beside.ends_with(" lbf"));
    }

    #[test]
    fn a_rocket_on_the_pad_has_nothing_to_measure() {
        let heavy = crate::presets::preset("too-heavy").unwrap().scenario.clone();
        let why = measure(&heavy, || 0.0).unwrap_err();
        assert_eq!(why, Unmeasured::NoLiftoff);
        assert_eq!(
            unmeasured(&why, None, &heavy),
            "Cannot measure: the rocket does not lift off: every method gives the same"
        );
    }
}
