//! The parachute's opening in words, against apogee, and the delay of the motor's list to
//! suggest instead (issue 25): "opens 1.5 s before apogee, at 14.8 m/s"; "C6-7 opens 0.52 s
//! after apogee, at 5.1 m/s".

use crate::sim::ejection::{DelayAdvice, Opening};
use crate::sim::motor::designation;
use crate::sim::{format_significant, Units};
use crate::units::Dimension;

/// Within this of apogee an opening is said to be at apogee, s: closer than the summary's
/// two digits tell apart.
const AT_APOGEE_S: f64 = 0.005;

/// When `opening` is against apogee and how fast the rocket is moving then, in `units`.
pub fn opening_words(opening: &Opening, units: Units) -> String {
    let Some(speed_m_s) = opening.speed_m_s else {
        return "after the rocket has landed".to_string();
    };
    let speed = Dimension::Speed.format(speed_m_s, units);
    let after_s = opening.after_apogee_s;
    if after_s.abs() < AT_APOGEE_S {
        return format!("at apogee, at {speed}");
    }
    let when = if after_s < 0.0 { "before" } else { "after" };
    format!("{}\u{a0}s {when} apogee, at {speed}", format_significant(after_s.abs(), 2))
}

/// A delay of the motor's list to offer in one click.
#[derive(Clone, Debug, PartialEq)]
pub struct Suggestion {
    /// The delay, s.
    pub delay_s: f64,
    /// The motor with it, as printed on the motor: "C6-7".
    pub designation: String,
    /// What it does: "C6-7 opens 0.52 s after apogee, at 5.1 m/s".
    pub text: String,
}

/// The offered delay that opens nearest apogee, if it is not the scenario's own.
pub fn suggestion(advice: &DelayAdvice, units: Units) -> Option<Suggestion> {
    let nearest = advice.nearest?;
    let motor_name = advice.motor_name.as_deref()?;
    if nearest.delay_s == advice.chosen.delay_s {
        return None;
    }
    let designation = designation(motor_name, nearest.delay_s);
    let text = format!("{designation} opens {}", opening_words(&nearest, units));
    Some(Suggestion { delay_s: nearest.delay_s, designation, text })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::ejection::delay_advice;
    use crate::sim::recovery::Deployment;
    use crate::sim::Scenario;

    fn opening(after_apogee_s: f64, speed_m_s: Option<f64>) -> Opening {
        Opening { delay_s: 5.0, at_s: 6.86, after_apogee_s, speed_m_s }
    }

    #[test]
    fn an_opening_is_said_against_apogee_with_its_speed() {
        let words = |after, speed| opening_words(&opening(after, speed), Units::Si);
        assert_eq!(words(-1.478, Some(14.82)), "1.5\u{a0}s before apogee, at 14.82 m/s");
        assert_eq!(words(0.5217, Some(5.104)), "0.52\u{a0}s after apogee, at 5.104 m/s");
        assert_eq!(words(0.001, Some(0.3)), "at apogee, at 0.3 m/s");
        assert_eq!(words(3.0, None), "after the rocket has landed");
        let us = opening_words(&opening(0.5, Some(5.0)), Units::UsCustomary);
        assert!(us.ends_with("ft/s"), "{us}");
    }

    #[test]
    fn the_c6_example_is_offered_its_seven_second_delay_and_then_nothing() {
        let mut scenario: Scenario =
            serde_json::from_str(include_str!("../../scenarios/estes-c6-parachute.json")).unwrap();
        let advice = delay_advice(&scenario).unwrap().unwrap();
        let offer = suggestion(&advice, Units::Si).expect("C6-7 opens nearer apogee than C6-5");
        assert_eq!((offer.delay_s, offer.designation.as_str()), (7.0, "C6-7"));
        assert!(
            offer.text.starts_with("C6-7 opens 0.52\u{a0}s after apogee, at "),
            "{}",
            offer.text
        );
        scenario.parachute.as_mut().unwrap().deploy = Deployment::Burnout { delay_s: 7.0 };
        let advice = delay_advice(&scenario).unwrap().unwrap();
        assert_eq!(suggestion(&advice, Units::Si), None, "the nearest is chosen already");
    }
}
