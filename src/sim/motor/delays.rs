//! A motor's ejection delays, as its `.eng` header lists them: "0-3-5-7" (a C6 is sold as
//! C6-0, C6-3, C6-5 and C6-7), "P" for a plugged motor with no ejection charge (thrustcurve.org,
//! "RASP Engine File Format", <https://www.thrustcurve.org/info/raspformat.html>).

use crate::decimal::parse_f64;

/// The ejection delays a motor is sold with.
#[derive(Clone, Debug, PartialEq)]
pub enum EjectionDelays {
    /// "P": plugged, no ejection charge (recovery is fired by the rocket's own electronics).
    Plugged,
    /// The delays offered, s, ascending and distinct. A 0 is a booster's: its charge fires at
    /// burnout to light the next stage, not to open a parachute.
    Offered(Vec<f64>),
}

impl EjectionDelays {
    /// The delays of the header's field `field`, or `None` if it is neither "P" nor numbers of
    /// seconds (0 to 60) separated by dashes.
    pub fn read(field: &str) -> Option<EjectionDelays> {
        let field = field.trim();
        if field.eq_ignore_ascii_case("p") {
            return Some(EjectionDelays::Plugged);
        }
        let mut delays_s: Vec<f64> = Vec::new();
        for part in field.split('-') {
            let delay_s = parse_f64(part).filter(|d| (0.0..=MAX_DELAY_S).contains(d))?;
            // Kept in order as they come: a sort would bring its own code for a few numbers.
            let at = delays_s.partition_point(|d| *d < delay_s);
            if delays_s.get(at) != Some(&delay_s) {
                delays_s.insert(at, delay_s);
            }
        }
        Some(EjectionDelays::Offered(delays_s))
    }

    /// The delays that open a parachute (the non-zero ones), s, ascending.
    pub fn for_recovery_s(&self) -> Vec<f64> {
        match self {
            EjectionDelays::Plugged => Vec::new(),
            EjectionDelays::Offered(delays_s) => {
                delays_s.iter().copied().filter(|d| *d > 0.0).collect()
            }
        }
    }
}

/// The longest delay read, s: the longest sold are about 14 s (AeroTech's, "long" delays);
/// a field beyond a minute is not a list of delays.
const MAX_DELAY_S: f64 = 60.0;

/// The designation of `motor_name` sold with `delay_s`, as it is printed on the motor: the
/// delay after the impulse class and average thrust, before any letters of the propellant or
/// the casing ("C6" → "C6-5", "F50T" → "F50-6T", "H242T" → "H242-10T").
pub fn designation(motor_name: &str, delay_s: f64) -> String {
    let name = motor_name.trim();
    let digits_end = name
        .char_indices()
        .skip(1)
        .find(|(_, c)| !c.is_ascii_digit())
        .map_or(name.len(), |(i, _)| i);
    let (class_and_thrust, rest) = name.split_at(digits_end);
    let delay = crate::format_significant(delay_s, 3);
    match rest.strip_prefix('-') {
        // A name that carries its delay already ("B6-0") has it replaced.
        Some(old) if !old.is_empty() && old.bytes().all(|b| b.is_ascii_digit()) => {
            format!("{class_and_thrust}-{delay}")
        }
        // Any other dash ("M1670-BS"): the delay goes at the end.
        Some(_) => format!("{name}-{delay}"),
        None => format!("{class_and_thrust}-{delay}{rest}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_fields_of_real_headers() {
        let offered = |d: &[f64]| Some(EjectionDelays::Offered(d.to_vec()));
        assert_eq!(EjectionDelays::read("0-3-5-7"), offered(&[0.0, 3.0, 5.0, 7.0]));
        assert_eq!(EjectionDelays::read("4-6-9"), offered(&[4.0, 6.0, 9.0]));
        assert_eq!(EjectionDelays::read("10"), offered(&[10.0]));
        assert_eq!(EjectionDelays::read("0"), offered(&[0.0]));
        assert_eq!(EjectionDelays::read("7-5-5"), offered(&[5.0, 7.0]));
        assert_eq!(EjectionDelays::read(" P "), Some(EjectionDelays::Plugged));
        assert_eq!(EjectionDelays::read("p"), Some(EjectionDelays::Plugged));
    }

    #[test]
    fn refuses_fields_that_are_not_delays() {
        for field in ["", "-", "3-", "S-M-L", "1e9", "-3", "3--5", "inf", "nan", "61"] {
            assert_eq!(EjectionDelays::read(field), None, "{field:?}");
        }
    }

    #[test]
    fn a_booster_and_a_plugged_motor_open_no_parachute() {
        assert!(EjectionDelays::read("0").unwrap().for_recovery_s().is_empty());
        assert!(EjectionDelays::Plugged.for_recovery_s().is_empty());
        assert_eq!(EjectionDelays::read("0-3-5-7").unwrap().for_recovery_s(), [3.0, 5.0, 7.0]);
    }

    #[test]
    fn designations_are_written_as_on_the_motor() {
        assert_eq!(designation("C6", 5.0), "C6-5");
        assert_eq!(designation("F50T", 6.0), "F50-6T");
        assert_eq!(designation("H242T", 10.0), "H242-10T");
        assert_eq!(designation("B6-0", 3.0), "B6-3");
        assert_eq!(designation("M1670-BS", 0.0), "M1670-BS-0");
        assert_eq!(designation("C6", 4.5), "C6-4.5");
    }
}
