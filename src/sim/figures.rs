//! What a motor and a rocket amount to before flying: the figures people read off a motor's
//! data sheet (propellant, average and peak thrust, burn time) and the rocket's liftoff mass.

use crate::motor::Motor;
use crate::scenario::{MotorSpec, Scenario};
use crate::vehicle::{resolve_motor, Propulsion};

/// A motor's figures.
#[derive(Clone, Debug, PartialEq)]
pub struct MotorFigures {
    /// Designation ("C6"); empty for a constant motor.
    pub name: String,
    /// Manufacturer ("Estes"); empty for a constant motor.
    pub manufacturer: String,
    /// Mass before ignition (propellant, and a curve motor's case), kg.
    pub loaded_mass_kg: f64,
    /// Propellant (fuel) mass, kg.
    pub propellant_mass_kg: f64,
    /// Total impulse, N·s.
    pub total_impulse_n_s: f64,
    /// Average thrust over the burn (total impulse / burn time), N.
    pub average_thrust_n: f64,
    /// Largest thrust, N.
    pub peak_thrust_n: f64,
    /// Burn time, s.
    pub burn_time_s: f64,
}

impl MotorFigures {
    fn of_curve(motor: &Motor) -> MotorFigures {
        let curve = &motor.curve;
        let (impulse_n_s, burn_s) = (curve.total_impulse_n_s(), curve.burn_time_s());
        MotorFigures {
            name: motor.name.clone(),
            manufacturer: motor.manufacturer.clone(),
            loaded_mass_kg: motor.total_mass_kg,
            propellant_mass_kg: motor.propellant_mass_kg,
            total_impulse_n_s: impulse_n_s,
            average_thrust_n: if burn_s > 0.0 { impulse_n_s / burn_s } else { 0.0 },
            peak_thrust_n: curve.peak_thrust_n(),
            burn_time_s: burn_s,
        }
    }

    /// The heaviest rocket (liftoff mass, kg) whose weight at standard gravity the motor's
    /// peak thrust exceeds: a rule of thumb for what it can lift at all.
    pub fn lifts_at_most_kg(&self) -> f64 {
        self.peak_thrust_n / crate::constants::GRAVITY_M_S2
    }
}

impl MotorSpec {
    /// The thrust-curve motor this names or holds (`None` for a constant motor or one that
    /// does not resolve).
    pub fn curve_motor(&self) -> Option<Motor> {
        match resolve_motor(self).ok()? {
            Propulsion::Curve(motor) => Some(*motor),
            Propulsion::Constant { .. } => None,
        }
    }

    /// The motor's figures, or `None` if it does not resolve (an unknown built-in name, an
    /// `.eng` text that does not parse; validation says why).
    pub fn figures(&self) -> Option<MotorFigures> {
        let propulsion = resolve_motor(self).ok()?;
        Some(match &propulsion {
            Propulsion::Curve(motor) => MotorFigures::of_curve(motor),
            Propulsion::Constant { thrust_n, fuel_kg, .. } => MotorFigures {
                name: String::new(),
                manufacturer: String::new(),
                loaded_mass_kg: *fuel_kg,
                propellant_mass_kg: *fuel_kg,
                total_impulse_n_s: thrust_n * propulsion.burn_time_s(),
                average_thrust_n: *thrust_n,
                peak_thrust_n: *thrust_n,
                burn_time_s: propulsion.burn_time_s(),
            },
        })
    }

    /// Mass before ignition, kg (0 for a motor that does not resolve).
    pub fn loaded_mass_kg(&self) -> f64 {
        match self {
            MotorSpec::Constant { fuel_mass_kg, .. } => *fuel_mass_kg,
            _ => self.figures().map_or(0.0, |f| f.loaded_mass_kg),
        }
    }
}

impl Scenario {
    /// Mass the first stage carries at liftoff besides its own structure: its fuel or loaded
    /// motor and the upper stages with theirs, kg.
    pub fn carried_by_first_stage_kg(&self) -> f64 {
        let Some((first, upper)) = self.stages.split_first() else {
            return 0.0;
        };
        let upper_kg: f64 = upper.iter().map(|s| s.dry_mass_kg + s.motor.loaded_mass_kg()).sum();
        first.motor.loaded_mass_kg() + upper_kg
    }

    /// The moments of inertia of the rocket's shape at liftoff and at burnout, kg m²: the
    /// scenario's, or where it leaves one out the uniform rod m L²/12 the flight assumes
    /// (`None` without a shape).
    pub fn shape_inertias_kg_m2(&self) -> Option<[f64; 2]> {
        let shape = self.rocket.as_ref()?;
        let liftoff_kg = self.liftoff_mass_kg();
        let propellant_kg =
            self.stages.first()?.motor.figures().map_or(0.0, |f| f.propellant_mass_kg);
        Some(shape.inertias_kg_m2(liftoff_kg, liftoff_kg - propellant_kg))
    }

    /// The whole rocket's mass at liftoff, kg: the report's "initial mass".
    pub fn liftoff_mass_kg(&self) -> f64 {
        self.stages.first().map_or(0.0, |s| s.dry_mass_kg) + self.carried_by_first_stage_kg()
    }
}
