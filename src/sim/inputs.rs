//! The simulation's inputs: the seven quantities the report asked its user for, plus the
//! integrator, with their validation.

use super::error::InputError;
use super::integrator::Integrator;

/// One input field, as named in the report. Errors name the field they concern.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Field {
    /// Initial mass of the rocket, including fuel (kg).
    InitialMass,
    /// Fuel mass (kg).
    FuelMass,
    /// Thrust of the engine (N).
    Thrust,
    /// Fuel burn rate (kg/s).
    BurnRate,
    /// Drag coefficient (dimensionless).
    DragCoefficient,
    /// Cross-sectional area (m²).
    Area,
    /// Integration time step (s).
    TimeStep,
}

impl Field {
    /// Every field, in the report's order.
    pub const ALL: [Field; 7] = [
        Field::InitialMass,
        Field::FuelMass,
        Field::Thrust,
        Field::BurnRate,
        Field::DragCoefficient,
        Field::Area,
        Field::TimeStep,
    ];

    /// The report's name for the field, as shown to the user.
    pub fn label(self) -> &'static str {
        match self {
            Field::InitialMass => "Initial mass",
            Field::FuelMass => "Fuel mass",
            Field::Thrust => "Thrust",
            Field::BurnRate => "Burn rate",
            Field::DragCoefficient => "Drag coefficient",
            Field::Area => "Cross-sectional area",
            Field::TimeStep => "Time step",
        }
    }

    /// The SI unit the field is entered in (empty for dimensionless fields).
    pub fn unit(self) -> &'static str {
        match self {
            Field::InitialMass | Field::FuelMass => "kg",
            Field::Thrust => "N",
            Field::BurnRate => "kg/s",
            Field::DragCoefficient => "",
            Field::Area => "m²",
            Field::TimeStep => "s",
        }
    }
}

/// All inputs of one simulation, SI units.
///
/// [`Inputs::default`] is the report's example: 1 000 kg rocket with 500 kg of fuel,
/// 20 000 N thrust, 5 kg/s burn rate, Cd 0.2, 0.5 m², dt 0.1 s (integrated with RK4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Initial mass including fuel, kg; must exceed the fuel mass.
    pub initial_mass_kg: f64,
    /// Fuel mass, kg; 0 or more and less than the initial mass.
    pub fuel_mass_kg: f64,
    /// Engine thrust while fuel lasts, N; 0 or more.
    pub thrust_n: f64,
    /// Fuel burn rate, kg/s; more than 0 when there is fuel.
    pub burn_rate_kg_s: f64,
    /// Drag coefficient Cd, dimensionless; 0 or more.
    pub drag_coefficient: f64,
    /// Cross-sectional (reference) area, m²; 0 or more.
    pub area_m2: f64,
    /// Integration time step, s; more than 0.
    pub dt_s: f64,
    /// Integration method.
    pub integrator: Integrator,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            initial_mass_kg: 1000.0,
            fuel_mass_kg: 500.0,
            thrust_n: 20_000.0,
            burn_rate_kg_s: 5.0,
            drag_coefficient: 0.2,
            area_m2: 0.5,
            dt_s: 0.1,
            integrator: Integrator::default(),
        }
    }
}

impl Inputs {
    /// The value of one field.
    pub fn get(&self, field: Field) -> f64 {
        match field {
            Field::InitialMass => self.initial_mass_kg,
            Field::FuelMass => self.fuel_mass_kg,
            Field::Thrust => self.thrust_n,
            Field::BurnRate => self.burn_rate_kg_s,
            Field::DragCoefficient => self.drag_coefficient,
            Field::Area => self.area_m2,
            Field::TimeStep => self.dt_s,
        }
    }

    /// A copy with one field set to `value`.
    pub fn with(mut self, field: Field, value: f64) -> Self {
        let slot = match field {
            Field::InitialMass => &mut self.initial_mass_kg,
            Field::FuelMass => &mut self.fuel_mass_kg,
            Field::Thrust => &mut self.thrust_n,
            Field::BurnRate => &mut self.burn_rate_kg_s,
            Field::DragCoefficient => &mut self.drag_coefficient,
            Field::Area => &mut self.area_m2,
            Field::TimeStep => &mut self.dt_s,
        };
        *slot = value;
        self
    }

    /// Dry mass (initial mass less fuel), kg.
    pub fn dry_mass_kg(&self) -> f64 {
        self.initial_mass_kg - self.fuel_mass_kg
    }

    /// Checks the physical constraints, field by field in the report's order.
    ///
    /// The step budget ([`InputError::TooManySteps`]) depends on the whole flight and is
    /// checked while simulating.
    pub fn validate(&self) -> Result<(), InputError> {
        for field in Field::ALL {
            let value = self.get(field);
            if !value.is_finite() {
                return Err(InputError::NotFinite { field });
            }
            if value < 0.0 {
                return Err(InputError::Negative { field, value });
            }
        }
        if self.fuel_mass_kg >= self.initial_mass_kg {
            return Err(InputError::FuelNotLessThanMass {
                fuel_kg: self.fuel_mass_kg,
                initial_mass_kg: self.initial_mass_kg,
            });
        }
        if self.fuel_mass_kg > 0.0 && self.burn_rate_kg_s == 0.0 {
            return Err(InputError::ZeroBurnRate);
        }
        if self.dt_s == 0.0 {
            return Err(InputError::NonPositiveTimeStep { dt_s: self.dt_s });
        }
        Ok(())
    }
}
