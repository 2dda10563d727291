//! The app's "advanced" choices and how they turn the report's seven inputs into a scenario.
//!
//! Pure logic, tested natively: the components only hold these values in signals.

use crate::sim::atmosphere::AtmosphereModel;
use crate::sim::drag::DragModel;
use crate::sim::gravity::GravityModel;
use crate::sim::motor::{builtin_motor, parse_eng};
use crate::sim::recovery::Parachute;
use crate::sim::{Inputs, MotorSpec, Scenario, Stage};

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
    /// A Cd–Mach table loaded with a scenario, used instead of the transonic example (as is)
    /// while `transonic_drag` is on.
    pub loaded_drag_table: Option<DragModel>,
    /// The motor.
    pub motor: MotorChoice,
    /// The parachute, if any (on the last stage).
    pub parachute: Option<Parachute>,
    /// Stages above the first, bottom first (at most two).
    pub upper_stages: Vec<UpperStage>,
}

/// A stage above the first: its structure, a built-in motor, and its ignition delay.
#[derive(Clone, Debug, PartialEq)]
pub struct UpperStage {
    /// Mass without the motor, kg.
    pub dry_mass_kg: f64,
    /// Built-in motor name.
    pub motor: String,
    /// Seconds from the stage below's burnout to this stage's ignition.
    pub ignition_delay_s: f64,
}

impl UpperStage {
    /// A stage like an Estes sustainer: 30 g with a C6 lit 0.2 s after the stage below burns out.
    pub fn example() -> UpperStage {
        UpperStage { dry_mass_kg: 0.03, motor: "C6".into(), ignition_delay_s: 0.2 }
    }

    /// Mass at liftoff, with the motor, kg (0 for the motor if the name is unknown: the
    /// scenario's validation then names it).
    pub fn liftoff_mass_kg(&self) -> f64 {
        self.dry_mass_kg + builtin_motor(&self.motor).map_or(0.0, |m| m.total_mass_kg)
    }

    fn stage(&self) -> Stage {
        Stage {
            dry_mass_kg: self.dry_mass_kg,
            motor: MotorSpec::Builtin { name: self.motor.clone() },
            ignition_delay_s: self.ignition_delay_s,
        }
    }
}

impl ModelChoices {
    /// Whether every choice is the report's.
    pub fn is_report_model(&self) -> bool {
        *self == ModelChoices::default()
    }

    /// Mass carried above the first stage at liftoff, kg.
    pub fn upper_mass_kg(&self) -> f64 {
        self.upper_stages.iter().map(UpperStage::liftoff_mass_kg).sum()
    }

    /// The scenario for the report's inputs with these choices. "Initial mass" stays the
    /// liftoff mass of the whole rocket: the first stage's dry mass is what remains after
    /// taking out its motor (fuel, or a curve motor's loaded mass) and the upper stages (the
    /// scenario's validation reports it if that leaves nothing).
    pub fn scenario(&self, inputs: &Inputs) -> Scenario {
        let mut scenario = Scenario::from(inputs);
        scenario.atmosphere = self.atmosphere;
        scenario.gravity = self.gravity;
        scenario.parachute = self.parachute;
        if self.transonic_drag {
            scenario.drag = match &self.loaded_drag_table {
                Some(table) => table.clone(),
                None => scaled_transonic(inputs.drag_coefficient),
            };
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
        stage.dry_mass_kg -= self.upper_mass_kg();
        scenario.stages.extend(self.upper_stages.iter().map(UpperStage::stage));
        scenario
    }
}

/// The page's inputs and choices for a scenario the page can show: upper stages with built-in
/// motors. A Cd–Mach table
/// other than the page's own becomes the page's transonic table from the same subsonic Cd.
pub fn from_scenario(scenario: &Scenario) -> Result<(Inputs, ModelChoices), String> {
    let Some((stage, upper)) = scenario.stages.split_first() else {
        return Err("this scenario has no stage".into());
    };
    let upper_stages = upper.iter().map(upper_stage).collect::<Result<Vec<_>, _>>()?;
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
    let choices = ModelChoices {
        atmosphere: scenario.atmosphere,
        gravity: scenario.gravity,
        transonic_drag: matches!(scenario.drag, DragModel::MachTable { .. }),
        loaded_drag_table: matches!(scenario.drag, DragModel::MachTable { .. })
            .then(|| scenario.drag.clone()),
        motor,
        parachute: scenario.parachute,
        upper_stages,
    };
    inputs.initial_mass_kg = stage.dry_mass_kg + motor_kg + choices.upper_mass_kg();
    Ok((inputs, choices))
}

/// An upper stage as the page shows it: with a built-in motor.
fn upper_stage(stage: &Stage) -> Result<UpperStage, String> {
    match &stage.motor {
        MotorSpec::Builtin { name } => Ok(UpperStage {
            dry_mass_kg: stage.dry_mass_kg,
            motor: name.clone(),
            ignition_delay_s: stage.ignition_delay_s,
        }),
        _ => Err("the page's upper stages use built-in motors; run this scenario with the rocket-sim command".into()),
    }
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
        let mut constant_upper = Scenario::default();
        constant_upper.stages.push(constant_upper.stages[0].clone());
        assert!(from_scenario(&constant_upper).unwrap_err().contains("built-in motors"));
    }

    #[test]
    fn upper_stages_are_carried_and_round_trip() {
        let inputs = Inputs { initial_mass_kg: 0.12, ..Inputs::default() };
        let choices = ModelChoices {
            motor: MotorChoice::Builtin("C6".into()),
            upper_stages: vec![UpperStage::example()],
            ..Default::default()
        };
        let scenario = choices.scenario(&inputs);
        assert_eq!(scenario.stages.len(), 2);
        let flight = simulate_scenario(&scenario).unwrap();
        assert!((flight.samples[0].mass_kg - 0.12).abs() < 1e-12, "{}", flight.samples[0].mass_kg);
        assert_eq!(flight.summary.stage_burnouts.len(), 2);
        let (back_inputs, back_choices) = from_scenario(&scenario).unwrap();
        assert_eq!(back_choices, choices);
        assert!((back_inputs.initial_mass_kg - 0.12).abs() < 1e-12);
    }

    #[test]
    fn a_loaded_cd_mach_table_is_kept() {
        let drag = DragModel::MachTable { points: vec![(0.0, 0.3), (1.2, 0.9), (2.0, 0.4)] };
        let scenario = Scenario { drag, ..Scenario::default() };
        let (inputs, choices) = from_scenario(&scenario).unwrap();
        assert_eq!(choices.scenario(&inputs).drag, scenario.drag);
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
