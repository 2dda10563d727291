//! Rocket motors: RASP `.eng` thrust curves, propellant burn-off, and the built-in motors.
//!
//! Format: thrustcurve.org, "RASP Engine File Format"
//! (<https://www.thrustcurve.org/info/raspformat.html>); see [`parse_eng`]. The built-in motors
//! are public certification data as distributed with OpenRocket (Estes B6-0 and C6, AeroTech
//! F50 and H242, Cesaroni M1670), embedded from `data/` so the app needs no file access.
//! Propellant burns in proportion to the impulse delivered so far (the usual assumption, e.g.
//! OpenRocket's). Units: s, N, N·s and kg; diameter and length stay in the file's mm.

mod curve;
#[cfg(test)]
mod curve_tests;
mod delays;
mod eng;
#[cfg(test)]
mod eng_tests;
#[cfg(test)]
mod fuzz_tests;

pub use curve::{CurveError, ThrustCurve};
pub use delays::{designation, EjectionDelays};
pub use eng::{parse_eng, to_eng_text, EngError, MAX_CURVE_POINTS};

use std::sync::OnceLock;

/// A rocket motor: its RASP header data and thrust curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Motor {
    /// Designation from the file header, e.g. "C6" or "M1670-BS".
    pub name: String,
    /// Casing diameter, mm (as in the file).
    pub diameter_mm: f64,
    /// Casing length, mm (as in the file).
    pub length_mm: f64,
    /// Ejection delays offered, s, dash-separated as in the file: "0-3-5-7"; "0" for none,
    /// "P" for plugged.
    pub delays: String,
    /// Propellant mass at ignition, kg; 0 or more and less than `total_mass_kg`.
    pub propellant_mass_kg: f64,
    /// Mass of the loaded motor (casing and propellant) at ignition, kg.
    pub total_mass_kg: f64,
    /// Manufacturer, as written in the file (e.g. "Estes", "AT", "CTI").
    pub manufacturer: String,
    /// Thrust against time since ignition.
    pub curve: ThrustCurve,
}

impl Motor {
    /// Propellant burnt by `t_s` seconds after ignition, kg: the propellant mass times the
    /// fraction of the total impulse delivered by then. 0 before ignition and for a curve with
    /// no impulse; the whole propellant mass from the burn time on.
    pub fn propellant_burnt_kg(&self, t_s: f64) -> f64 {
        let total_n_s = self.curve.total_impulse_n_s();
        if total_n_s <= 0.0 {
            return 0.0;
        }
        let fraction = (self.curve.impulse_until_n_s(t_s) / total_n_s).clamp(0.0, 1.0);
        self.propellant_mass_kg * fraction
    }

    /// Mass of the motor `t_s` seconds after ignition, kg: loaded mass less propellant burnt.
    pub fn mass_kg(&self, t_s: f64) -> f64 {
        self.total_mass_kg - self.propellant_burnt_kg(t_s)
    }

    /// Mass of the spent motor, kg: loaded mass less all the propellant.
    pub fn burnout_mass_kg(&self) -> f64 {
        self.total_mass_kg - self.propellant_mass_kg
    }
}

/// The embedded `.eng` files as (file stem, text), in order of total impulse.
const BUILTIN_FILES: [(&str, &str); 5] = [
    ("Estes_B6-0", include_str!("data/Estes_B6-0.eng")),
    ("Estes_C6", include_str!("data/Estes_C6.eng")),
    ("AeroTech_F50", include_str!("data/AeroTech_F50.eng")),
    ("AeroTech_H242", include_str!("data/AeroTech_H242.eng")),
    ("Cesaroni_M1670", include_str!("data/Cesaroni_M1670.eng")),
];

/// The built-in motors, parsed once, with the stem of the file each came from.
struct Builtins {
    motors: Vec<Motor>,
    stems: Vec<&'static str>,
}

fn builtins() -> &'static Builtins {
    static BUILTINS: OnceLock<Builtins> = OnceLock::new();
    BUILTINS.get_or_init(|| {
        let mut builtins = Builtins { motors: Vec::new(), stems: Vec::new() };
        for (stem, text) in BUILTIN_FILES {
            // A built-in file that fails to parse is a bug caught by the tests; the app
            // offers the other motors rather than failing.
            for motor in parse_eng(text).unwrap_or_default() {
                builtins.motors.push(motor);
                builtins.stems.push(stem);
            }
        }
        builtins
    })
}

/// The built-in motors, in order of total impulse: B6-0, C6, F50T, H242T, M1670-BS.
/// Parsed on the first call; later calls are free.
pub fn builtin_motors() -> &'static [Motor] {
    &builtins().motors
}

/// The built-in motor called `name`, ignoring ASCII case and surrounding spaces: either its
/// header name ("C6", "B6-0", "F50T", "H242T", "M1670-BS") or the stem of its file, which
/// names the manufacturer ("Estes_C6", "Estes_B6-0", "AeroTech_F50", "AeroTech_H242",
/// "Cesaroni_M1670"). Header names are tried first.
pub fn builtin_motor(name: &str) -> Option<Motor> {
    let name = name.trim();
    let builtins = builtins();
    let by_name = builtins.motors.iter().position(|m| m.name.eq_ignore_ascii_case(name));
    let by_stem = || builtins.stems.iter().position(|stem| stem.eq_ignore_ascii_case(name));
    by_name.or_else(by_stem).map(|i| builtins.motors[i].clone())
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_builtin_motor_reads_back_from_its_eng_text() {
        for motor in super::builtin_motors() {
            let text = super::to_eng_text(motor);
            assert_eq!(super::parse_eng(&text).unwrap(), std::slice::from_ref(motor), "{text}");
        }
    }

    use super::*;

    /// The points of an `.eng` file read with no help from the parser: every line of two
    /// numbers, after an implied (0, 0).
    fn raw_points(text: &str) -> Vec<(f64, f64)> {
        let mut points = vec![(0.0, 0.0)];
        for line in text.lines() {
            let fields: Vec<f64> = line.split_whitespace().filter_map(|f| f.parse().ok()).collect();
            if let [t_s, f_n] = fields[..] {
                points.push((t_s, f_n));
            }
        }
        points
    }

    fn trapezoid_n_s(points: &[(f64, f64)]) -> f64 {
        points.windows(2).map(|w| (w[1].0 - w[0].0) * (w[0].1 + w[1].1) / 2.0).sum()
    }

    #[test]
    fn every_builtin_file_parses_to_one_motor() {
        for (stem, text) in BUILTIN_FILES {
            let motors = parse_eng(text).unwrap_or_else(|e| panic!("{stem}: {e}"));
            assert_eq!(motors.len(), 1, "{stem}");
        }
        let names: Vec<&str> = builtin_motors().iter().map(|m| m.name.as_str()).collect();
        assert_eq!(names, ["B6-0", "C6", "F50T", "H242T", "M1670-BS"]);
    }

    #[test]
    fn builtin_total_impulse_equals_independent_trapezoid_integral() {
        for (stem, text) in BUILTIN_FILES {
            let motor = builtin_motor(stem).unwrap();
            let expected_n_s = trapezoid_n_s(&raw_points(text));
            let total_n_s = motor.curve.total_impulse_n_s();
            assert!((total_n_s - expected_n_s).abs() < 1e-9 * expected_n_s, "{stem}");
        }
    }

    #[test]
    fn estes_c6_matches_published_figures() {
        // physics.md §4: total impulse ≈ 8.8 N·s, peak 14.09 N at 0.192 s, burn 1.86 s,
        // propellant 10.8 g, loaded 23.1 g (NAR certification data).
        let c6 = builtin_motor("C6").unwrap();
        assert!((c6.curve.total_impulse_n_s() - 8.8).abs() < 0.05);
        assert_eq!(c6.curve.peak_thrust_n(), 14.09);
        assert_eq!(c6.curve.peak_thrust_time_s(), 0.192);
        assert_eq!(c6.curve.burn_time_s(), 1.86);
        assert_eq!(c6.propellant_mass_kg, 0.0108);
        assert_eq!(c6.total_mass_kg, 0.0231);
        assert_eq!((c6.diameter_mm, c6.length_mm), (18.0, 70.0));
        assert_eq!((c6.delays.as_str(), c6.manufacturer.as_str()), ("0-3-5-7", "Estes"));
        let average_n = c6.curve.average_thrust_n();
        assert!((average_n - c6.curve.total_impulse_n_s() / 1.86).abs() < 1e-12);
    }

    #[test]
    fn impulse_until_is_monotone_and_reaches_total_at_burn_time() {
        for motor in builtin_motors() {
            let curve = &motor.curve;
            let burn_s = curve.burn_time_s();
            assert_eq!(curve.impulse_until_n_s(burn_s), curve.total_impulse_n_s());
            assert_eq!(curve.impulse_until_n_s(0.0), 0.0);
            let mut previous_n_s = 0.0;
            for k in 0..=2000 {
                let impulse_n_s = curve.impulse_until_n_s(burn_s * f64::from(k) / 2000.0);
                assert!(impulse_n_s >= previous_n_s, "{} at step {k}", motor.name);
                previous_n_s = impulse_n_s;
            }
            for &t_s in curve.breakpoints_s() {
                let expected_n_s = trapezoid_n_s(
                    &curve.points().iter().copied().filter(|p| p.0 <= t_s).collect::<Vec<_>>(),
                );
                assert!((curve.impulse_until_n_s(t_s) - expected_n_s).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn propellant_burns_from_zero_to_full_mass() {
        for motor in builtin_motors() {
            let burn_s = motor.curve.burn_time_s();
            assert_eq!(motor.propellant_burnt_kg(-1.0), 0.0);
            assert_eq!(motor.propellant_burnt_kg(0.0), 0.0);
            assert_eq!(motor.propellant_burnt_kg(burn_s), motor.propellant_mass_kg);
            assert_eq!(motor.propellant_burnt_kg(burn_s + 10.0), motor.propellant_mass_kg);
            assert_eq!(motor.mass_kg(0.0), motor.total_mass_kg);
            assert_eq!(motor.mass_kg(burn_s), motor.burnout_mass_kg());
            let half_kg = motor.propellant_burnt_kg(burn_s / 2.0);
            assert!(half_kg > 0.0 && half_kg < motor.propellant_mass_kg, "{}", motor.name);
        }
    }

    #[test]
    fn zero_impulse_curve_burns_no_propellant() {
        let mut motor = builtin_motor("C6").unwrap();
        motor.curve = ThrustCurve::new(&[(1.0, 0.0)]).unwrap();
        assert_eq!(motor.propellant_burnt_kg(2.0), 0.0);
        assert_eq!(motor.mass_kg(2.0), motor.total_mass_kg);
    }

    #[test]
    fn builtin_motor_accepts_header_name_or_file_stem_in_any_case() {
        let c6 = builtin_motor("C6").unwrap();
        assert_eq!(builtin_motor(" c6 "), Some(c6.clone()));
        assert_eq!(builtin_motor("Estes_C6"), Some(c6));
        assert_eq!(builtin_motor("cesaroni_m1670").unwrap().name, "M1670-BS");
        assert_eq!(builtin_motor("F50T").unwrap().manufacturer, "AeroTech");
        assert_eq!(builtin_motor("Z9"), None);
        assert_eq!(builtin_motor(""), None);
    }
}
