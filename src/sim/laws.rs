//! What the forces depend on within one flight phase, looked up once per phase: the air and
//! gravity at an altitude, the motor's thrust and mass at a time, the drag area.
//!
//! Two implementations of the same formulas: [`AnyLaws`] for every model the scenario can
//! choose, and [`ReportLaws`] for the report's own (constant air and gravity, constant Cd,
//! constant thrust or a spent motor), with no choice left to make at each evaluation. The
//! flight's hot loop runs on the latter when it can: in wasm the general version's branches
//! and calls, even untaken, cost it about a tenth of its time. Both give the same numbers
//! to the last bit (tested in `simulate::tests`), and both are built of the same formulas
//! (`fuel_left_kg`, `drag_area_m2`, the constant air and gravity): only the choosing is written
//! twice. They pay for their copy: a fine-stepped flight natively is faster with them
//! (`docs/performance.md`).

use crate::atmosphere::{Air, AtmosphereModel};
use crate::drag::{drag_area_m2, DragModel};
use crate::gravity::GravityModel;
use crate::motor::Motor;
use crate::vehicle::fuel_left_kg;

/// The ingredients of the forces in one phase.
pub(crate) trait Laws: Copy {
    /// The air at `altitude_m`.
    fn air_at(&self, altitude_m: f64) -> Air;
    /// Gravitational acceleration at `altitude_m`, m/s².
    fn gravity_m_s2(&self, altitude_m: f64) -> f64;
    /// Thrust (N) and motor mass (kg) at `t_s`.
    fn motor_at(&self, t_s: f64) -> (f64, f64);
    /// Drag area Cd·A of rocket and open parachute in `air` at speed `speed_m_s`, m².
    fn drag_area_m2(&self, air: &Air, speed_m_s: f64) -> f64;
}

/// The motor's thrust and mass law within a phase.
#[derive(Clone, Copy, Debug)]
pub(crate) enum MotorLaw<'a> {
    /// The report's motor: constant thrust and burn rate, burning since `ignited_s`.
    Constant { thrust_n: f64, fuel_kg: f64, burn_rate_kg_s: f64, ignited_s: f64 },
    /// A thrust curve, burning since `ignited_s`.
    Curve { motor: &'a Motor, ignited_s: f64 },
    /// Burnt out: no thrust, the spent motor's mass.
    Spent { mass_kg: f64 },
}

/// The drag area's law within a phase.
#[derive(Clone, Copy, Debug)]
pub(crate) enum DragLaw<'a> {
    /// Constant Cd: the drag area Cd·A of rocket and open parachute, m².
    Fixed { drag_area_m2: f64 },
    /// Cd from the Mach number, times `area_m2`, plus the open parachute's `chute_m2`.
    ByMach { model: &'a DragModel, area_m2: f64, chute_m2: f64 },
}

/// Any model the scenario can choose.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AnyLaws<'a> {
    pub motor: MotorLaw<'a>,
    pub drag: DragLaw<'a>,
    pub atmosphere: AtmosphereModel,
    pub gravity: GravityModel,
}

impl AnyLaws<'_> {
    /// The same laws without a choice left, if they are the report's.
    pub fn as_report(&self) -> Option<ReportLaws> {
        let DragLaw::Fixed { drag_area_m2 } = self.drag else { return None };
        if self.atmosphere != AtmosphereModel::Constant || self.gravity != GravityModel::Constant {
            return None;
        }
        let (thrust_n, mass_kg, burn_rate_kg_s, ignited_s) = match self.motor {
            MotorLaw::Constant { thrust_n, fuel_kg, burn_rate_kg_s, ignited_s } => {
                (thrust_n, fuel_kg, burn_rate_kg_s, ignited_s)
            }
            // A spent motor as one burning at rate 0 with no thrust: m − 0·τ is m exactly.
            MotorLaw::Spent { mass_kg } => (0.0, mass_kg, 0.0, 0.0),
            MotorLaw::Curve { .. } => return None,
        };
        Some(ReportLaws { thrust_n, mass_kg, burn_rate_kg_s, ignited_s, drag_area_m2 })
    }
}

impl Laws for AnyLaws<'_> {
    #[inline(always)]
    fn air_at(&self, altitude_m: f64) -> Air {
        self.atmosphere.air_at(altitude_m)
    }

    #[inline(always)]
    fn gravity_m_s2(&self, altitude_m: f64) -> f64 {
        self.gravity.at(altitude_m)
    }

    #[inline(always)]
    fn motor_at(&self, t_s: f64) -> (f64, f64) {
        match self.motor {
            MotorLaw::Constant { thrust_n, fuel_kg, burn_rate_kg_s, ignited_s } => {
                (thrust_n, fuel_left_kg(fuel_kg, burn_rate_kg_s, t_s - ignited_s))
            }
            MotorLaw::Curve { motor, ignited_s } => {
                let burning_s = t_s - ignited_s;
                (motor.curve.thrust_at_n(burning_s), motor.mass_kg(burning_s))
            }
            MotorLaw::Spent { mass_kg } => (0.0, mass_kg),
        }
    }

    #[inline(always)]
    fn drag_area_m2(&self, air: &Air, speed_m_s: f64) -> f64 {
        match self.drag {
            DragLaw::Fixed { drag_area_m2 } => drag_area_m2,
            DragLaw::ByMach { model, area_m2, chute_m2 } => {
                drag_area_m2(model.cd_at(air.mach(speed_m_s)), area_m2, chute_m2)
            }
        }
    }
}

/// The report's models: constant air and gravity, a fixed drag area, and a motor of constant
/// thrust (or a spent one, with none) whose mass falls linearly.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ReportLaws {
    thrust_n: f64,
    /// Motor mass at `ignited_s`, kg.
    mass_kg: f64,
    burn_rate_kg_s: f64,
    ignited_s: f64,
    drag_area_m2: f64,
}

impl Laws for ReportLaws {
    #[inline(always)]
    fn air_at(&self, altitude_m: f64) -> Air {
        AtmosphereModel::Constant.air_at(altitude_m)
    }

    #[inline(always)]
    fn gravity_m_s2(&self, altitude_m: f64) -> f64 {
        GravityModel::Constant.at(altitude_m)
    }

    #[inline(always)]
    fn motor_at(&self, t_s: f64) -> (f64, f64) {
        (self.thrust_n, fuel_left_kg(self.mass_kg, self.burn_rate_kg_s, t_s - self.ignited_s))
    }

    #[inline(always)]
    fn drag_area_m2(&self, _air: &Air, _speed_m_s: f64) -> f64 {
        self.drag_area_m2
    }
}
