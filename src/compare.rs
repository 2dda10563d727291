//! Comparing flights: what a pinned flight's scenario changes from the current one, named for
//! a legend ("Thrust 15 000 N", "Euler, Time step 0.5 s"), and the figures a comparison table
//! shows with their differences. Pure: the page and the tests use the same functions.

use crate::controls::{same_value, Field};
use crate::sim::atmosphere::AtmosphereModel;
use crate::sim::drag::DragModel;
use crate::sim::gravity::GravityModel;
use crate::sim::recovery::{Deployment, Parachute};
use crate::sim::{format_number, Integrator, MotorSpec, Scenario, Summary, Units};
use crate::units::Dimension;

/// Most differences a legend entry names before it says how many more there are.
const NAMED_DIFFERENCES: usize = 3;

/// The integrator's short name.
fn method_name(method: Integrator) -> &'static str {
    match method {
        Integrator::Euler => "Euler",
        Integrator::Rk4 => "RK4",
        Integrator::Dopri5 => "Dormand–Prince",
    }
}

fn motor_name(motor: &MotorSpec) -> String {
    match motor {
        MotorSpec::Constant { .. } => "Constant-thrust motor".to_string(),
        MotorSpec::Builtin { name } => format!("Motor {name}"),
        MotorSpec::Eng { motor: Some(name), .. } => format!("Motor {name}"),
        MotorSpec::Eng { motor: None, .. } => match motor.figures() {
            Some(figures) if !figures.name.is_empty() => format!("Motor {}", figures.name),
            _ => "Motor from a .eng file".to_string(),
        },
    }
}

fn parachute_name(
    parachute: Option<&Parachute>,
    current: Option<&Parachute>,
    units: Units,
) -> String {
    let Some(chute) = parachute else {
        return "No parachute".to_string();
    };
    let length = |m: f64| Dimension::Length.format(m, units);
    match current {
        Some(now) if now.diameter_m == chute.diameter_m && now.cd == chute.cd => {
            match chute.deploy {
                Deployment::Apogee { delay_s } => {
                    format!("Parachute {} s after apogee", format_number(delay_s))
                }
                Deployment::Burnout { delay_s } => {
                    format!("Parachute {} s after burnout", format_number(delay_s))
                }
                Deployment::Altitude { altitude_m } => {
                    format!("Parachute at {}", length(altitude_m))
                }
            }
        }
        Some(now) if now.diameter_m == chute.diameter_m => {
            format!("Parachute Cd {}", format_number(chute.cd))
        }
        _ => format!("Parachute {}", length(chute.diameter_m)),
    }
}

/// What `pinned` changes from `current`, each as the pinned flight's own setting ("Thrust
/// 15 000 N"), in the order of the page's controls; empty when they fly alike.
pub fn differences(current: &Scenario, pinned: &Scenario, units: Units) -> Vec<String> {
    let mut named = Vec::new();
    let settings = (&pinned.integrator, &current.integrator);
    if settings.0.method != settings.1.method {
        named.push(method_name(settings.0.method).to_string());
    }
    for field in Field::ALL {
        if let (Some(then), Some(now)) = (field.value(pinned), field.value(current)) {
            if !same_value(then, now) {
                let value = field.dimension().format(then, units);
                named.push(format!("{} {value}", field.label()));
            }
        }
    }
    let motors =
        (pinned.stages.first().map(|s| &s.motor), current.stages.first().map(|s| &s.motor));
    let kinds_differ = |a: &MotorSpec, b: &MotorSpec| {
        !matches!((a, b), (MotorSpec::Constant { .. }, MotorSpec::Constant { .. })) && a != b
    };
    if let (Some(then), Some(now)) = motors {
        if kinds_differ(then, now) {
            named.push(motor_name(then));
        }
    }
    if pinned.stages.len() != current.stages.len() {
        let count = pinned.stages.len();
        named.push(format!("{count} stage{}", if count == 1 { "" } else { "s" }));
    } else if pinned.stages.get(1..) != current.stages.get(1..) {
        named.push("Upper stages".to_string());
    }
    named.extend(model_differences(current, pinned, units));
    let tolerances = (settings.0.rtol, settings.0.atol) != (settings.1.rtol, settings.1.atol);
    if tolerances && settings.0.method == Integrator::Dopri5 {
        named.push(format!(
            "Tolerances {} / {}",
            format_number(settings.0.rtol),
            format_number(settings.0.atol)
        ));
    }
    named
}

/// The drag, air, gravity and parachute that `pinned` has and `current` has not.
fn model_differences(current: &Scenario, pinned: &Scenario, units: Units) -> Vec<String> {
    let mut named = Vec::new();
    let is_table = |drag: &DragModel| matches!(drag, DragModel::MachTable { .. });
    if is_table(&pinned.drag) != is_table(&current.drag) {
        named.push(if is_table(&pinned.drag) { "Cd–Mach table" } else { "Constant Cd" }.into());
    } else if pinned.drag != current.drag && pinned.drag.cd_at(0.0) == current.drag.cd_at(0.0) {
        named.push("Cd–Mach table changed".to_string());
    }
    if pinned.atmosphere != current.atmosphere {
        named.push(
            match pinned.atmosphere {
                AtmosphereModel::Constant => "Constant air density",
                AtmosphereModel::Us1976 => "US 1976 atmosphere",
            }
            .to_string(),
        );
    }
    if pinned.gravity != current.gravity {
        named.push(
            match pinned.gravity {
                GravityModel::Constant => "Constant gravity",
                GravityModel::InverseSquare => "Inverse-square gravity",
            }
            .to_string(),
        );
    }
    if pinned.parachute != current.parachute {
        named.push(parachute_name(pinned.parachute.as_ref(), current.parachute.as_ref(), units));
    }
    named
}

/// A legend's name for `pinned` beside `current`: its differences, the first
/// three named and the rest counted; its own name when it differs in more
/// than that and has one; "Same inputs" when it flies alike.
pub fn legend_name(current: &Scenario, pinned: &Scenario, units: Units) -> String {
    let named = differences(current, pinned, units);
    if named.is_empty() {
        return "Same inputs".to_string();
    }
    if named.len() > NAMED_DIFFERENCES && !pinned.name.is_empty() && pinned.name != current.name {
        return pinned.name.clone();
    }
    let mut name = named[..named.len().min(NAMED_DIFFERENCES)].join(", ");
    if named.len() > NAMED_DIFFERENCES {
        name.push_str(&format!(" and {} more", named.len() - NAMED_DIFFERENCES));
    }
    name
}

/// A figure of the comparison table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ComparedFigure {
    /// Highest altitude.
    Apogee,
    /// Time of the highest apogee.
    ApogeeTime,
    /// Largest speed.
    MaxSpeed,
    /// Liftoff to landing.
    FlightTime,
    /// Speed at landing.
    ImpactSpeed,
    /// Distance of the landing from the pad (a sweep's figure; not a column of the table).
    LandingDistance,
    /// The static margin at liftoff, calibers (a sweep's figure, for a rocket with a shape).
    StaticMargin,
    /// The speed when the parachute opens (a sweep's figure, for a rocket with a parachute).
    DeploymentSpeed,
}

impl ComparedFigure {
    /// The table's columns, in order.
    pub const ALL: [ComparedFigure; 5] = [
        ComparedFigure::Apogee,
        ComparedFigure::ApogeeTime,
        ComparedFigure::MaxSpeed,
        ComparedFigure::FlightTime,
        ComparedFigure::ImpactSpeed,
    ];

    /// The column's heading.
    pub fn label(self) -> &'static str {
        match self {
            ComparedFigure::Apogee => "Apogee",
            ComparedFigure::ApogeeTime => "Time of apogee",
            ComparedFigure::MaxSpeed => "Max speed",
            ComparedFigure::FlightTime => "Flight time",
            ComparedFigure::ImpactSpeed => "Impact speed",
            ComparedFigure::LandingDistance => "Landing distance",
            ComparedFigure::StaticMargin => "Static margin (calibers)",
            ComparedFigure::DeploymentSpeed => "Speed at deployment",
        }
    }

    /// The figure's dimension.
    pub fn dimension(self) -> Dimension {
        match self {
            ComparedFigure::Apogee | ComparedFigure::LandingDistance => Dimension::Length,
            ComparedFigure::ApogeeTime | ComparedFigure::FlightTime => Dimension::Time,
            ComparedFigure::MaxSpeed
            | ComparedFigure::ImpactSpeed
            | ComparedFigure::DeploymentSpeed => Dimension::Speed,
            ComparedFigure::StaticMargin => Dimension::Dimensionless,
        }
    }

    /// The figure of `summary`, SI (`None` for an event that did not happen).
    pub fn of(self, summary: &Summary) -> Option<f64> {
        match self {
            ComparedFigure::Apogee => Some(summary.apogee_m),
            ComparedFigure::ApogeeTime => summary.apogee_time_s,
            ComparedFigure::MaxSpeed => Some(summary.max_speed_m_s),
            ComparedFigure::FlightTime => summary.flight_time_s,
            ComparedFigure::ImpactSpeed => summary.impact_speed_m_s,
            ComparedFigure::LandingDistance => summary.landing_distance_m,
            ComparedFigure::StaticMargin => summary.static_margin_cal,
            ComparedFigure::DeploymentSpeed => summary.deployment_speed_m_s,
        }
    }

    /// The pinned flight's figure less the current flight's, SI (`None` unless both have it).
    pub fn difference(self, current: &Summary, pinned: &Summary) -> Option<f64> {
        Some(self.of(pinned)? - self.of(current)?)
    }

    /// `summary`'s figure with its unit, "—" when the event did not happen.
    pub fn format(self, summary: &Summary, units: Units) -> String {
        self.of(summary).map_or_else(|| "—".to_string(), |v| self.dimension().format(v, units))
    }

    /// The difference of `pinned` to `current` with its sign and unit ("+1 234 m",
    /// "−56.2 m/s", "0 s"), "—" unless both flights have the figure.
    pub fn format_difference(self, current: &Summary, pinned: &Summary, units: Units) -> String {
        let Some(delta) = self.difference(current, pinned) else {
            return "—".to_string();
        };
        let text = self.dimension().format(delta.abs(), units);
        if delta > 0.0 {
            format!("+{text}")
        } else if delta < 0.0 {
            format!("\u{2212}{text}")
        } else {
            text
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate_scenario, Stage};

    fn with(edit: impl FnOnce(&mut Scenario)) -> Scenario {
        let mut scenario = Scenario::default();
        edit(&mut scenario);
        scenario
    }

    #[test]
    fn a_legend_names_what_the_pinned_flight_changes() {
        let current = Scenario::default();
        let si = Units::Si;
        let thrust = with(|s| Field::Thrust.write(s, 15_000.0));
        assert_eq!(legend_name(&current, &thrust, si), "Thrust 15 000 N");
        let euler = with(|s| {
            s.integrator.method = Integrator::Euler;
            s.integrator.dt_s = 0.5;
        });
        assert_eq!(legend_name(&current, &euler, si), "Euler, Time step 0.5 s");
        assert_eq!(legend_name(&current, &current.to_pin(), si), "Same inputs");
        let us1976 = with(|s| s.atmosphere = AtmosphereModel::Us1976);
        assert_eq!(legend_name(&current, &us1976, si), "US 1976 atmosphere");
        assert_eq!(legend_name(&us1976, &current, si), "Constant air density");
        // In US units the value is shown in the page's units.
        assert_eq!(legend_name(&current, &thrust, Units::UsCustomary), "Thrust 3 372 lbf");
    }

    #[test]
    fn the_fuel_keeps_the_liftoff_mass_so_only_the_fuel_is_named() {
        let current = Scenario::default();
        let fuel = with(|s| Field::FuelMass.write(s, 600.0));
        assert_eq!(differences(&current, &fuel, Units::Si), ["Fuel mass 600 kg"]);
        // Values that do not add up exactly: the liftoff mass is read back as dry mass plus
        // fuel, a round-off away from what was typed.
        let odd = with(|s| {
            Field::InitialMass.write(s, 1000.3);
            Field::FuelMass.write(s, 500.1);
        });
        let more_fuel = {
            let mut s = odd.clone();
            Field::FuelMass.write(&mut s, 600.7);
            s
        };
        assert_eq!(differences(&odd, &more_fuel, Units::Si), ["Fuel mass 600.7 kg"]);
    }

    #[test]
    fn motors_stages_models_and_parachutes_are_named() {
        let current = Scenario::default();
        let c6 = with(|s| s.stages[0].motor = MotorSpec::Builtin { name: "C6".into() });
        assert!(differences(&current, &c6, Units::Si).contains(&"Motor C6".to_string()));
        let two = with(|s| {
            let upper = Stage { ignition_delay_s: 1.0, ..s.stages[0].clone() };
            s.stages.push(upper);
        });
        assert!(differences(&current, &two, Units::Si).contains(&"2 stages".to_string()));
        let chute =
            Parachute { cd: 0.8, diameter_m: 2.0, deploy: Deployment::Apogee { delay_s: 0.0 } };
        let with_chute = with(|s| s.parachute = Some(chute));
        assert_eq!(differences(&current, &with_chute, Units::Si), ["Parachute 2 m"]);
        assert_eq!(differences(&with_chute, &current, Units::Si), ["No parachute"]);
        let later = with(|s| {
            s.parachute = Some(Parachute { deploy: Deployment::Apogee { delay_s: 3.0 }, ..chute })
        });
        assert_eq!(differences(&with_chute, &later, Units::Si), ["Parachute 3 s after apogee"]);
        let table = with(|s| s.drag = DragModel::transonic_example());
        assert!(differences(&current, &table, Units::Si).contains(&"Cd–Mach table".to_string()));
    }

    #[test]
    fn many_differences_are_counted_or_named_by_the_rockets_name() {
        let current = Scenario::default();
        let mut other = with(|s| {
            Field::Thrust.write(s, 15_000.0);
            Field::Area.write(s, 0.3);
            Field::TimeStep.write(s, 0.05);
            s.gravity = GravityModel::InverseSquare;
            s.atmosphere = AtmosphereModel::Us1976;
        });
        assert_eq!(
            legend_name(&current, &other, Units::Si),
            "Thrust 15 000 N, Cross-sectional area 0.3 m², Time step 0.05 s and 2 more"
        );
        other.name = "Heavy lifter".into();
        assert_eq!(legend_name(&current, &other, Units::Si), "Heavy lifter");
    }

    #[test]
    fn differences_are_pinned_less_current_with_sign_and_unit() {
        let current = simulate_scenario(&Scenario::default()).unwrap().summary;
        let lighter = with(|s| Field::InitialMass.write(s, 900.0));
        let pinned = simulate_scenario(&lighter).unwrap().summary;
        for figure in ComparedFigure::ALL {
            let delta = figure.difference(&current, &pinned).unwrap();
            assert_eq!(delta, figure.of(&pinned).unwrap() - figure.of(&current).unwrap());
        }
        assert!(pinned.apogee_m > current.apogee_m);
        let text = ComparedFigure::Apogee.format_difference(&current, &pinned, Units::Si);
        assert!(text.starts_with('+') && text.ends_with(" m"), "{text}");
        let back = ComparedFigure::Apogee.format_difference(&pinned, &current, Units::Si);
        assert!(back.starts_with('\u{2212}'), "{back}");
        let same = ComparedFigure::FlightTime.format_difference(&current, &current, Units::Si);
        assert_eq!(same, "0 s");
        let pad = with(|s| Field::Thrust.write(s, 100.0));
        let stays = simulate_scenario(&pad).unwrap().summary;
        assert_eq!(ComparedFigure::ImpactSpeed.format_difference(&current, &stays, Units::Si), "—");
        assert_eq!(ComparedFigure::ApogeeTime.format(&stays, Units::Si), "—");
        let feet = ComparedFigure::Apogee.format(&current, Units::UsCustomary);
        assert!(feet.ends_with(" ft"), "{feet}");
    }
}
