//! The seven quantities the report asked its user for, plus the integrator: a shorthand for
//! writing the report's single-stage scenario ([`Scenario::from`](crate::Scenario)). The
//! scenario is the one model of the inputs; these are neither stored nor validated apart.

use crate::integrator::Integrator;

/// The report's inputs, SI units.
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
    /// Dry mass (initial mass less fuel), kg.
    pub fn dry_mass_kg(&self) -> f64 {
        self.initial_mass_kg - self.fuel_mass_kg
    }
}
