//! What the first stage's thrust-curve motor can lift when the rocket is too heavy for it,
//! and the example rocket that flies on that motor.

use crate::presets::{for_motor, Preset};
use crate::sim::{MotorSpec, Scenario};
use crate::units::Dimension;

/// Advice for a rocket its first motor cannot lift.
#[derive(Clone, Debug, PartialEq)]
pub struct LiftAdvice {
    /// What the motor can lift against what the rocket weighs, in the scenario's units.
    pub message: String,
    /// The example rocket that flies on that motor, if there is one.
    pub example: Option<&'static Preset>,
}

/// The advice for `scenario`: `None` unless its first stage has a thrust-curve motor whose
/// peak thrust does not exceed the rocket's weight at liftoff (a constant motor's thrust is a
/// number on the page, and its message says the same).
pub fn lift_advice(scenario: &Scenario) -> Option<LiftAdvice> {
    let motor = scenario.stages.first().map(|s| &s.motor)?;
    if matches!(motor, MotorSpec::Constant { .. }) {
        return None;
    }
    let figures = motor.figures()?;
    let (liftoff_kg, most_kg) = (scenario.liftoff_mass_kg(), figures.lifts_at_most_kg());
    if liftoff_kg < most_kg {
        return None;
    }
    let article =
        if figures.manufacturer.starts_with(['A', 'E', 'I', 'O', 'U']) { "An" } else { "A" };
    let units = scenario.units;
    let message = format!(
        "{article} {} {}\u{2019}s peak thrust of {} lifts at most {}; this rocket weighs {} at liftoff.",
        figures.manufacturer,
        figures.name,
        Dimension::Force.format(figures.peak_thrust_n, units),
        Dimension::Mass.format(most_kg, units),
        Dimension::Mass.format(liftoff_kg, units)
    );
    Some(LiftAdvice { message, example: for_motor(&figures.name) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controls::Field;
    use crate::edits::set_motor;
    use crate::sim::Units;

    fn on_motor(name: &str, liftoff_kg: f64) -> Scenario {
        let mut scenario = Scenario::default();
        set_motor(&mut scenario, 0, MotorSpec::Builtin { name: name.into() });
        Field::InitialMass.write(&mut scenario, liftoff_kg);
        scenario
    }

    #[test]
    fn a_motor_too_weak_for_the_rocket_says_what_it_lifts_and_offers_its_rocket() {
        let advice = lift_advice(&on_motor("C6", 2.0)).unwrap();
        assert_eq!(
            advice.message,
            "An Estes C6\u{2019}s peak thrust of 14.09 N lifts at most 1.436 kg; this rocket weighs 2 kg at liftoff."
        );
        let example = advice.example.unwrap();
        assert_eq!(example.scenario.stages[0].motor, MotorSpec::Builtin { name: "C6".into() });
        assert!(example.scenario.liftoff_mass_kg() < 1.436, "the example flies on it");
    }

    #[test]
    fn the_advice_is_in_the_pages_units_and_articles() {
        let mut heavy = on_motor("M1670-BS", 10_000.0);
        heavy.units = Units::UsCustomary;
        let message = lift_advice(&heavy).unwrap().message;
        assert_eq!(
            message,
            "A CTI M1670-BS\u{2019}s peak thrust of 494.6 lbf lifts at most 494.4 lb; this rocket weighs 22 046 lb at liftoff."
        );
    }

    #[test]
    fn no_advice_for_a_rocket_that_lifts_off_or_a_constant_motor() {
        assert_eq!(lift_advice(&on_motor("C6", 0.06)), None);
        let mut constant = Scenario::default();
        Field::Thrust.write(&mut constant, 1.0);
        assert_eq!(lift_advice(&constant), None, "the thrust's own message says it");
        let c6 = MotorSpec::Builtin { name: "C6".into() }.figures().unwrap();
        let just = on_motor("C6", c6.lifts_at_most_kg() * (1.0 + 1e-9));
        assert!(
            lift_advice(&just).is_some(),
            "a rocket a hair heavier than it lifts gets the advice"
        );
    }
}
