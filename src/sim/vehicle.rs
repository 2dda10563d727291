//! The rocket resolved from a scenario: motors looked up or parsed, every value checked.
//!
//! Masses and thrusts are closed-form functions of time within a phase (constant burn rate,
//! or propellant burnt in proportion to the impulse delivered — the RASP convention,
//! physics.md §4), so the mass never drifts below the dry mass whatever the integrator.

use super::drag::DragModel;
use super::error::ScenarioError;
use super::motor::{builtin_motor, parse_eng, Motor};
use super::recovery::Parachute;
use super::scenario::{MotorSpec, Scenario, Stage, MAX_STAGES, SCENARIO_VERSION};

/// A stage's propulsion.
#[derive(Clone, Debug)]
pub(crate) enum Propulsion {
    /// Constant thrust for `fuel_kg / burn_rate_kg_s` seconds.
    Constant { thrust_n: f64, fuel_kg: f64, burn_rate_kg_s: f64 },
    /// A thrust curve.
    Curve(Box<Motor>),
}

impl Propulsion {
    /// Burn duration, s.
    pub fn burn_time_s(&self) -> f64 {
        match self {
            Propulsion::Constant { fuel_kg, burn_rate_kg_s, .. } if *fuel_kg > 0.0 => {
                fuel_kg / burn_rate_kg_s
            }
            Propulsion::Constant { .. } => 0.0,
            Propulsion::Curve(motor) => motor.curve.burn_time_s(),
        }
    }

    /// Mass of the motor (propellant, and for a curve motor its case) `burning_s` seconds
    /// after ignition, kg.
    #[inline]
    pub fn mass_kg(&self, burning_s: f64) -> f64 {
        match self {
            Propulsion::Constant { fuel_kg, burn_rate_kg_s, .. } => {
                fuel_kg - burn_rate_kg_s * burning_s
            }
            Propulsion::Curve(motor) => motor.mass_kg(burning_s),
        }
    }

    /// Largest thrust, N.
    pub fn peak_thrust_n(&self) -> f64 {
        match self {
            Propulsion::Constant { thrust_n, .. } => *thrust_n,
            Propulsion::Curve(motor) => motor.curve.peak_thrust_n(),
        }
    }

    /// Mass before ignition, kg.
    pub fn loaded_mass_kg(&self) -> f64 {
        self.mass_kg(0.0)
    }

    /// Mass after burnout, kg.
    pub fn spent_mass_kg(&self) -> f64 {
        match self {
            Propulsion::Constant { .. } => 0.0,
            Propulsion::Curve(motor) => motor.burnout_mass_kg(),
        }
    }

    /// Times after ignition at which the thrust curve bends: steps end there, so that no part
    /// of a curve (a slow or late start above all) is stepped over.
    pub fn knots_s(&self) -> &[f64] {
        match self {
            Propulsion::Constant { .. } => &[],
            Propulsion::Curve(motor) => motor.curve.breakpoints_s(),
        }
    }
}

/// A resolved stage.
#[derive(Clone, Debug)]
pub(crate) struct StageSpec {
    pub dry_mass_kg: f64,
    pub propulsion: Propulsion,
    pub ignition_delay_s: f64,
}

/// Everything the equations of motion need, checked.
#[derive(Clone, Debug)]
pub(crate) struct Vehicle {
    pub stages: Vec<StageSpec>,
    pub area_m2: f64,
    pub drag: DragModel,
    pub parachute: Option<Parachute>,
}

impl Vehicle {
    /// Resolves and checks `scenario`; errors name the offending member.
    pub fn resolve(scenario: &Scenario) -> Result<Vehicle, ScenarioError> {
        if scenario.version != SCENARIO_VERSION {
            return Err(ScenarioError::UnsupportedVersion { found: scenario.version });
        }
        if scenario.stages.is_empty() || scenario.stages.len() > MAX_STAGES {
            let message =
                format!("a rocket has 1 to {MAX_STAGES} stages, not {}", scenario.stages.len());
            return Err(ScenarioError::invalid("stages", message));
        }
        check_non_negative("area_m2", scenario.area_m2)?;
        if let Some(problem) = scenario.drag.problem() {
            return Err(ScenarioError::invalid("drag", problem));
        }
        if let Some((member, problem)) = scenario.parachute.as_ref().and_then(Parachute::problem) {
            return Err(ScenarioError::invalid(format!("parachute.{member}"), problem));
        }
        let stages = scenario.stages.iter().enumerate().map(|(i, stage)| resolve_stage(i, stage));
        let vehicle = Vehicle {
            stages: stages.collect::<Result<_, _>>()?,
            area_m2: scenario.area_m2,
            drag: scenario.drag.clone(),
            parachute: scenario.parachute,
        };
        vehicle.check_totals()?;
        Ok(vehicle)
    }

    /// Each value may be finite and the sums still overflow: the forces must stay finite.
    fn check_totals(&self) -> Result<(), ScenarioError> {
        let liftoff_kg = self.stack_mass_kg(0, self.stages[0].propulsion.loaded_mass_kg());
        if !liftoff_kg.is_finite() {
            return Err(ScenarioError::invalid(
                "stages",
                "the rocket's total mass is too large to compute",
            ));
        }
        let largest_cd = match &self.drag {
            DragModel::Constant { cd } => *cd,
            DragModel::MachTable { points } => points.iter().map(|p| p.1).fold(0.0, f64::max),
        };
        let chute_m2 = self.parachute.as_ref().map_or(0.0, Parachute::drag_area_m2);
        // ½ρv² multiplies it: with ρ and v finite, a drag area below 1e100 m² keeps drag finite.
        let drag_area_m2 = largest_cd * self.area_m2 + chute_m2;
        if drag_area_m2.is_nan() || drag_area_m2 >= 1e100 {
            return Err(ScenarioError::invalid(
                "area_m2",
                "the drag area (drag coefficient × area) is too large to compute",
            ));
        }
        Ok(())
    }

    /// Mass of stages `from..` with stage `from`'s motor at `motor_mass_kg`, kg.
    pub fn stack_mass_kg(&self, from: usize, motor_mass_kg: f64) -> f64 {
        let upper: f64 = self
            .stages
            .iter()
            .skip(from + 1)
            .map(|s| s.dry_mass_kg + s.propulsion.loaded_mass_kg())
            .sum();
        self.stages.get(from).map_or(0.0, |s| s.dry_mass_kg) + motor_mass_kg + upper
    }
}

fn resolve_stage(index: usize, stage: &Stage) -> Result<StageSpec, ScenarioError> {
    let path = |member: &str| format!("stages[{index}].{member}");
    if !(stage.dry_mass_kg.is_finite() && stage.dry_mass_kg > 0.0) {
        let message = format!("must be a finite number > 0 kg, not {}", stage.dry_mass_kg);
        return Err(ScenarioError::invalid(path("dry_mass_kg"), message));
    }
    check_non_negative(&path("ignition_delay_s"), stage.ignition_delay_s)?;
    if index == 0 && stage.ignition_delay_s != 0.0 {
        return Err(ScenarioError::invalid(
            path("ignition_delay_s"),
            "must be 0: the first stage ignites at t = 0",
        ));
    }
    let propulsion = resolve_motor(&stage.motor, &path("motor"))?;
    Ok(StageSpec {
        dry_mass_kg: stage.dry_mass_kg,
        propulsion,
        ignition_delay_s: stage.ignition_delay_s,
    })
}

fn resolve_motor(spec: &MotorSpec, path: &str) -> Result<Propulsion, ScenarioError> {
    match spec {
        MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } => {
            check_non_negative(&format!("{path}.thrust_n"), *thrust_n)?;
            check_non_negative(&format!("{path}.fuel_mass_kg"), *fuel_mass_kg)?;
            check_non_negative(&format!("{path}.burn_rate_kg_s"), *burn_rate_kg_s)?;
            if *fuel_mass_kg > 0.0 && *burn_rate_kg_s == 0.0 {
                let message = "must be more than 0 kg/s when there is fuel to burn";
                return Err(ScenarioError::invalid(format!("{path}.burn_rate_kg_s"), message));
            }
            Ok(Propulsion::Constant {
                thrust_n: *thrust_n,
                fuel_kg: *fuel_mass_kg,
                burn_rate_kg_s: *burn_rate_kg_s,
            })
        }
        MotorSpec::Builtin { name } => {
            builtin_motor(name).map(|m| Propulsion::Curve(Box::new(m))).ok_or_else(|| {
                ScenarioError::invalid(
                    format!("{path}.name"),
                    format!("no built-in motor is called \u{201c}{name}\u{201d}"),
                )
            })
        }
        MotorSpec::Eng { file_text, motor } => {
            let motors = parse_eng(file_text)
                .map_err(|e| ScenarioError::invalid(format!("{path}.file_text"), e.to_string()))?;
            let chosen = match motor {
                None => motors.into_iter().next(),
                Some(name) => motors.into_iter().find(|m| m.name.eq_ignore_ascii_case(name.trim())),
            };
            chosen.map(|m| Propulsion::Curve(Box::new(m))).ok_or_else(|| {
                ScenarioError::invalid(
                    format!("{path}.motor"),
                    "the file has no motor of that name",
                )
            })
        }
    }
}

fn check_non_negative(path: &str, value: f64) -> Result<(), ScenarioError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ScenarioError::invalid(path, format!("must be a finite number ≥ 0, not {value}")))
    }
}
