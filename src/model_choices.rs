//! The app's "advanced" choices and how they turn the report's seven inputs into a scenario.
//!
//! Pure logic, tested natively: the components only hold these values in signals.

use crate::sim::atmosphere::AtmosphereModel;
use crate::sim::drag::DragModel;
use crate::sim::gravity::GravityModel;
use crate::sim::motor::{builtin_motor, parse_eng};
use crate::sim::recovery::Parachute;
use crate::sim::{Inputs, MotorSpec, Scenario};

/// The motor of the (single) stage.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum MotorChoice {
    /// The report's constant thrust, fuel mass and burn rate (the sliders).
    #[default]
    Constant,
    /// A built-in thrust curve, by name.
    Builtin(String),
    /// The user's own `.eng` file.
    Custom {
        /// The file's name, for display.
        file_name: String,
        /// Its text.
        text: String,
    },
}

impl MotorChoice {
    /// Whether the thrust, fuel mass and burn rate sliders apply.
    pub fn uses_sliders(&self) -> bool {
        matches!(self, MotorChoice::Constant)
    }

    /// The motor's loaded mass (propellant and case), kg, for curve motors that resolve.
    pub fn loaded_mass_kg(&self) -> Option<f64> {
        match self {
            MotorChoice::Constant => None,
            MotorChoice::Builtin(name) => builtin_motor(name).map(|m| m.total_mass_kg),
            MotorChoice::Custom { text, .. } => {
                parse_eng(text).ok()?.first().map(|m| m.total_mass_kg)
            }
        }
    }
}

/// Every model choice beyond the report's seven inputs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelChoices {
    /// The atmosphere.
    pub atmosphere: AtmosphereModel,
    /// Gravity.
    pub gravity: GravityModel,
    /// Whether Cd follows the transonic Cd–Mach table (scaled so that its subsonic value is
    /// the drag-coefficient input) instead of staying constant.
    pub transonic_drag: bool,
    /// The motor.
    pub motor: MotorChoice,
    /// The parachute, if any.
    pub parachute: Option<Parachute>,
}

impl ModelChoices {
    /// Whether every choice is the report's.
    pub fn is_report_model(&self) -> bool {
        *self == ModelChoices::default()
    }

    /// The scenario for the report's inputs with these choices. With a curve motor,
    /// "initial mass" stays the liftoff mass: the stage's dry mass is what remains after
    /// taking the motor's loaded mass out (the scenario's validation reports it if ≤ 0).
    pub fn scenario(&self, inputs: &Inputs) -> Scenario {
        let mut scenario = Scenario::from(inputs);
        scenario.atmosphere = self.atmosphere;
        scenario.gravity = self.gravity;
        scenario.parachute = self.parachute;
        if self.transonic_drag {
            scenario.drag = scaled_transonic(inputs.drag_coefficient);
        }
        let stage = &mut scenario.stages[0];
        match &self.motor {
            MotorChoice::Constant => {}
            MotorChoice::Builtin(name) => {
                stage.motor = MotorSpec::Builtin { name: name.clone() };
                stage.dry_mass_kg =
                    inputs.initial_mass_kg - self.motor.loaded_mass_kg().unwrap_or(0.0);
            }
            MotorChoice::Custom { text, .. } => {
                stage.motor = MotorSpec::Eng { file_text: text.clone(), motor: None };
                stage.dry_mass_kg =
                    inputs.initial_mass_kg - self.motor.loaded_mass_kg().unwrap_or(0.0);
            }
        }
        scenario
    }
}

/// The page's inputs and choices for a scenario the page can show: one stage. A Cd–Mach table
/// other than the page's own becomes the page's transonic table from the same subsonic Cd.
pub fn from_scenario(scenario: &Scenario) -> Result<(Inputs, ModelChoices), String> {
    let [stage] = scenario.stages.as_slice() else {
        return Err(format!(
            "this scenario has {} stages: the page edits one-stage rockets; run it with the rocket-sim command",
            scenario.stages.len()
        ));
    };
    let mut inputs = Inputs {
        drag_coefficient: scenario.drag.cd_at(0.0),
        area_m2: scenario.area_m2,
        dt_s: scenario.integrator.dt_s,
        integrator: scenario.integrator.method,
        ..Inputs::default()
    };
    let motor = match &stage.motor {
        MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } => {
            (inputs.thrust_n, inputs.fuel_mass_kg, inputs.burn_rate_kg_s) =
                (*thrust_n, *fuel_mass_kg, *burn_rate_kg_s);
            MotorChoice::Constant
        }
        MotorSpec::Builtin { name } => MotorChoice::Builtin(name.clone()),
        MotorSpec::Eng { file_text, .. } => {
            MotorChoice::Custom { file_name: "scenario".into(), text: file_text.clone() }
        }
    };
    let motor_kg = motor.loaded_mass_kg().unwrap_or(inputs.fuel_mass_kg);
    inputs.initial_mass_kg = stage.dry_mass_kg + motor_kg;
    let choices = ModelChoices {
        atmosphere: scenario.atmosphere,
        gravity: scenario.gravity,
        transonic_drag: matches!(scenario.drag, DragModel::MachTable { .. }),
        motor,
        parachute: scenario.parachute,
    };
    Ok((inputs, choices))
}

/// A round parachute (Cd 0.75, the usual value for a flat circular canopy: Knacke, NWC TP 6575,
/// Table 5-1) opening 1 s after apogee, sized so that `mass_kg` descends at about 5 m/s at sea
/// level: d = √(8 m g / (π ρ Cd v²)).
pub fn default_parachute(mass_kg: f64) -> Parachute {
    use crate::sim::recovery::Deployment;
    use crate::sim::{AIR_DENSITY_KG_M3, GRAVITY_M_S2};
    const CD: f64 = 0.75;
    const DESCENT_M_S: f64 = 5.0;
    let diameter_m = (8.0 * mass_kg.max(0.0) * GRAVITY_M_S2
        / (std::f64::consts::PI * AIR_DENSITY_KG_M3 * CD * DESCENT_M_S * DESCENT_M_S))
        .sqrt();
    let rounded_m = (diameter_m * 100.0).round().max(1.0) / 100.0;
    Parachute { cd: CD, diameter_m: rounded_m, deploy: Deployment::Apogee { delay_s: 1.0 } }
}

/// The transonic example table scaled so that its value at Mach 0 is `subsonic_cd`.
fn scaled_transonic(subsonic_cd: f64) -> DragModel {
    match DragModel::transonic_example() {
        DragModel::MachTable { points } => {
            let base = points.first().map_or(1.0, |p| p.1);
            let scale = if base > 0.0 { subsonic_cd / base } else { 1.0 };
            DragModel::MachTable {
                points: points.into_iter().map(|(mach, cd)| (mach, cd * scale)).collect(),
            }
        }
        constant => constant,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulate_scenario;

    #[test]
    fn report_choices_give_the_report_scenario() {
        let inputs = Inputs::default();
        assert_eq!(ModelChoices::default().scenario(&inputs), Scenario::from(&inputs));
        assert!(ModelChoices::default().is_report_model());
    }

    #[test]
    fn a_builtin_motor_keeps_the_liftoff_mass() {
        let inputs = Inputs { initial_mass_kg: 0.05, ..Inputs::default() };
        let choices =
            ModelChoices { motor: MotorChoice::Builtin("C6".into()), ..Default::default() };
        let flight = simulate_scenario(&choices.scenario(&inputs)).unwrap();
        assert!((flight.samples[0].mass_kg - 0.05).abs() < 1e-12, "{}", flight.samples[0].mass_kg);
        assert!(flight.summary.apogee_m > 10.0);
    }

    #[test]
    fn one_stage_scenarios_round_trip_through_the_page() {
        let inputs = Inputs { initial_mass_kg: 0.06, drag_coefficient: 0.4, ..Inputs::default() };
        let choices = ModelChoices {
            motor: MotorChoice::Builtin("C6".into()),
            parachute: Some(default_parachute(0.04)),
            atmosphere: AtmosphereModel::Us1976,
            ..Default::default()
        };
        let (back_inputs, back_choices) = from_scenario(&choices.scenario(&inputs)).unwrap();
        assert_eq!(back_choices, choices);
        assert!((back_inputs.initial_mass_kg - 0.06).abs() < 1e-12);
        let mut two = Scenario::default();
        two.stages.push(two.stages[0].clone());
        assert!(from_scenario(&two).unwrap_err().contains("2 stages"));
    }

    #[test]
    fn transonic_table_starts_at_the_slider_value() {
        let inputs = Inputs { drag_coefficient: 0.3, ..Inputs::default() };
        let choices = ModelChoices { transonic_drag: true, ..Default::default() };
        let scenario = choices.scenario(&inputs);
        assert!((scenario.drag.cd_at(0.0) - 0.3).abs() < 1e-12);
        assert!(scenario.drag.cd_at(1.05) > 0.45);
    }
}
