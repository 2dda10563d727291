//! The rocket resolved from a scenario: motors looked up or parsed, every value checked.
//!
//! Masses and thrusts are closed-form functions of time within a phase (constant burn rate,
//! or propellant burnt in proportion to the impulse delivered — the RASP convention,
//! physics.md §4), so the mass never drifts below the dry mass whatever the integrator.

use crate::drag::DragModel;
use crate::error::{check, Carried, Problem, ScenarioError};
use crate::limits;
use crate::member::{Member, MotorMember, StageMember};
use crate::motor::{builtin_motor, parse_eng, Motor};
use crate::recovery::Parachute;
use crate::scenario::{MotorSpec, Scenario, Stage};
use crate::shape::Body;
use crate::validate::{check_ranges, check_shape_relations};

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
                fuel_left_kg(*fuel_kg, *burn_rate_kg_s, burning_s)
            }
            Propulsion::Curve(motor) => motor.mass_kg(burning_s),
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

/// Fuel left `burning_s` seconds after the ignition of a constant motor, kg: the one place the
/// report's linear burn is written. Never below 0: at burnout, `burning_s` is formed as the
/// burnout time less the ignition time, which can round past `fuel / rate` (a negative
/// mass of −5e-7 kg, with an acceleration of −3e11 m/s², has been seen).
#[inline(always)]
pub(crate) fn fuel_left_kg(fuel_kg: f64, burn_rate_kg_s: f64, burning_s: f64) -> f64 {
    let left_kg = fuel_kg - burn_rate_kg_s * burning_s;
    if left_kg > 0.0 {
        left_kg
    } else {
        0.0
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
    /// The rocket as a body that turns (§7), if the scenario gives its shape.
    pub body: Option<Body>,
}

impl Vehicle {
    /// Resolves and checks `scenario`: every number against its range first
    /// ([`check_ranges`]), then the motors, then the first stage's dry mass against what it
    /// carries. Errors name the offending member.
    pub fn resolve(scenario: &Scenario) -> Result<Vehicle, ScenarioError> {
        check_ranges(scenario)?;
        let stages = scenario.stages.iter().enumerate().map(|(i, stage)| resolve_stage(i, stage));
        let vehicle = Vehicle {
            stages: stages.collect::<Result<_, _>>()?,
            area_m2: scenario.area_m2,
            drag: scenario.drag.clone(),
            parachute: scenario.parachute,
            body: None,
        };
        vehicle.check_first_dry_mass()?;
        check_shape_relations(scenario)?;
        let body = scenario.rocket.as_ref().map(|shape| {
            let liftoff_mass_kg =
                vehicle.stack_mass_kg(0, vehicle.stages[0].propulsion.loaded_mass_kg());
            let burnt_mass_kg =
                vehicle.stack_mass_kg(0, vehicle.stages[0].propulsion.spent_mass_kg());
            Body::new(shape, scenario.area_m2, liftoff_mass_kg, burnt_mass_kg)
        });
        Ok(Vehicle { body, ..vehicle })
    }

    /// The first stage's dry mass is what is left of the liftoff mass once its fuel or motor
    /// and the upper stages are taken out: when too little is left, the error says so.
    fn check_first_dry_mass(&self) -> Result<(), ScenarioError> {
        let first = &self.stages[0];
        let member = Member::Stage(0, StageMember::DryMass);
        if first.dry_mass_kg >= limits::DRY_MASS.min {
            return Ok(());
        }
        let carried_kg =
            self.stack_mass_kg(0, first.propulsion.loaded_mass_kg()) - first.dry_mass_kg;
        if carried_kg <= 0.0 {
            return check(member, first.dry_mass_kg, limits::DRY_MASS);
        }
        let curve = matches!(first.propulsion, Propulsion::Curve(_));
        let carried = match (curve, self.stages.len() > 1) {
            (false, false) => Carried::Fuel,
            (true, false) => Carried::Motor,
            (false, true) => Carried::FuelAndStages,
            (true, true) => Carried::MotorAndStages,
        };
        let problem =
            Problem::CarriesTooMuch { dry_mass_kg: first.dry_mass_kg, carried_kg, carried };
        Err(problem.at(member))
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
    let motor_member = |m| Member::Stage(index, StageMember::Motor(m));
    let propulsion =
        resolve_motor(&stage.motor).map_err(|(m, problem)| problem.at(motor_member(m)))?;
    Ok(StageSpec {
        dry_mass_kg: stage.dry_mass_kg,
        propulsion,
        ignition_delay_s: stage.ignition_delay_s,
    })
}

/// The motor's propulsion (its numbers are already checked), or the motor member at fault.
pub(crate) fn resolve_motor(spec: &MotorSpec) -> Result<Propulsion, (MotorMember, Problem)> {
    match spec {
        MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } => {
            Ok(Propulsion::Constant {
                thrust_n: *thrust_n,
                fuel_kg: *fuel_mass_kg,
                burn_rate_kg_s: *burn_rate_kg_s,
            })
        }
        MotorSpec::Builtin { name } => match builtin_motor(name) {
            Some(motor) => Ok(Propulsion::Curve(Box::new(motor))),
            None => Err((MotorMember::Name, Problem::UnknownMotor { name: name.clone() })),
        },
        MotorSpec::Eng { file_text, motor } => {
            let motors =
                parse_eng(file_text).map_err(|e| (MotorMember::FileText, Problem::Eng(e)))?;
            let chosen = match motor {
                None => motors.first(),
                Some(name) => motors.iter().find(|m| m.name.eq_ignore_ascii_case(name.trim())),
            };
            match (chosen, motor) {
                (Some(found), _) => Ok(Propulsion::Curve(Box::new(found.clone()))),
                (None, name) => {
                    let available = motors.iter().map(|m| m.name.clone()).collect();
                    let name = name.clone().unwrap_or_default();
                    Err((MotorMember::FileMotor, Problem::NoMotorInFile { name, available }))
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fuel_left_kg;

    #[test]
    fn fuel_left_at_a_rounded_burnout_is_never_negative() {
        // Ignition times and fuel loads for which (ignition + burn) − ignition rounds past the
        // burn time, so that the plain formula gives a negative mass.
        let mut found = 0;
        for i in 1..2000 {
            let (fuel_kg, rate_kg_s, ignited_s) =
                (0.1 * f64::from(i), 0.7, 1000.0 + f64::from(i) / 3.0);
            let burning_s = (ignited_s + fuel_kg / rate_kg_s) - ignited_s;
            if fuel_kg - rate_kg_s * burning_s < 0.0 {
                found += 1;
                assert_eq!(fuel_left_kg(fuel_kg, rate_kg_s, burning_s), 0.0);
            }
        }
        assert!(found > 0, "no rounding case found: the test does not test anything");
        assert_eq!(fuel_left_kg(10.0, 2.0, 1.0), 8.0);
    }
}
