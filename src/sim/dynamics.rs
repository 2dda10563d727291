//! Forces and equations of motion of the report's rocket, one set per flight phase.
//!
//! Newton's second law for a body of varying mass under thrust T, weight m·g and quadratic
//! drag D = ½ ρ v² Cd A directed against the velocity (Anderson, *Fundamentals of
//! Aerodynamics*, 5th ed., §1.5; NASA Glenn, "Rocket Thrust Equation" and "Drag Equation").
//! Phases change only at located events, never inside these equations.

use super::constants::{AIR_DENSITY_KG_M3, GRAVITY_M_S2};
use super::inputs::Inputs;
use super::state::{Rate, State};

/// What the rocket is doing between two events.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Phase {
    /// Engine burning but thrust not yet above weight: held by the pad.
    OnPad,
    /// Airborne with the engine burning.
    Powered,
    /// Airborne with the fuel gone.
    Coasting,
}

impl Phase {
    fn burning(self) -> bool {
        matches!(self, Phase::OnPad | Phase::Powered)
    }
}

/// The constant parameters of one rocket, derived from the inputs.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Rocket {
    pub thrust_n: f64,
    pub burn_rate_kg_s: f64,
    pub dry_mass_kg: f64,
    /// ½ ρ Cd A, kg/m: drag force per squared speed.
    pub drag_factor_kg_m: f64,
}

impl Rocket {
    pub fn new(inputs: &Inputs) -> Rocket {
        Rocket {
            thrust_n: inputs.thrust_n,
            burn_rate_kg_s: inputs.burn_rate_kg_s,
            dry_mass_kg: inputs.dry_mass_kg(),
            drag_factor_kg_m: 0.5 * AIR_DENSITY_KG_M3 * inputs.drag_coefficient * inputs.area_m2,
        }
    }

    /// Thrust in `phase`, N.
    pub fn thrust_n(&self, phase: Phase) -> f64 {
        if phase.burning() {
            self.thrust_n
        } else {
            0.0
        }
    }

    /// Magnitude of the drag force at `velocity_m_s`, N (it acts against the velocity).
    pub fn drag_n(&self, velocity_m_s: f64) -> f64 {
        self.drag_factor_kg_m * velocity_m_s * velocity_m_s
    }

    /// Weight minus thrust, N: positive while the pad must hold the rocket (the liftoff event
    /// function).
    pub fn weight_excess_n(&self, state: &State) -> f64 {
        state.mass_kg * GRAVITY_M_S2 - self.thrust_n
    }

    /// The equations of motion in `phase`.
    pub fn rate(&self, phase: Phase, state: &State) -> Rate {
        let mass_flow_kg_s = if phase.burning() { -self.burn_rate_kg_s } else { 0.0 };
        if phase == Phase::OnPad {
            return Rate { climb_m_s: 0.0, acceleration_m_s2: 0.0, mass_flow_kg_s };
        }
        let v = state.velocity_m_s;
        let drag_along_velocity_n = -self.drag_factor_kg_m * v * v.abs();
        let weight_n = state.mass_kg * GRAVITY_M_S2;
        // Thrust − weight does not depend on the velocity: adding drag last shortens the chain.
        let net_force_n = (self.thrust_n(phase) - weight_n) + drag_along_velocity_n;
        // Multiplying by 1/m rather than dividing by m keeps the division off the step's
        // critical path (the mass is known before the velocity-dependent drag): RK4 stages are
        // serially dependent, so this latency is most of the cost of a step.
        let inverse_mass_per_kg = 1.0 / state.mass_kg;
        Rate { climb_m_s: v, acceleration_m_s2: net_force_n * inverse_mass_per_kg, mass_flow_kg_s }
    }
}
