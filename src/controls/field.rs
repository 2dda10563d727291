//! The report's seven inputs as views over the scenario: each reads its value from the
//! [`Scenario`] and writes it back, so that the scenario stays the one model of the inputs.
//!
//! "Initial mass" is the whole rocket at liftoff (the first stage's dry mass plus everything
//! it carries); changing the fuel keeps it, as in the report, where the initial mass includes
//! the fuel. Fuel mass, thrust and burn rate are the first stage's constant motor; with a
//! thrust-curve motor they are set by the motor ([`Reading::SetByMotor`]).

use crate::sim::decimal::parse_f64;
use crate::sim::drag::DragModel;
use crate::sim::{MotorFigures, MotorSpec, Scenario, Units};
use crate::units::Dimension;

/// One of the report's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Field {
    /// Mass of the whole rocket at liftoff, fuel included (kg).
    InitialMass,
    /// Fuel mass of the first stage's constant motor (kg).
    FuelMass,
    /// Thrust of the first stage's constant motor (N).
    Thrust,
    /// Burn rate of the first stage's constant motor (kg/s).
    BurnRate,
    /// Drag coefficient (at low speed, for a Cd–Mach table).
    DragCoefficient,
    /// Cross-sectional area (m²).
    Area,
    /// Integration time step (s).
    TimeStep,
}

/// What a field shows.
#[derive(Clone, Debug, PartialEq)]
pub enum Reading {
    /// A value the user sets.
    Value(f64),
    /// A figure of the first stage's thrust-curve motor (`None` if the motor does not resolve).
    SetByMotor(Option<MotorFigures>),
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

    /// What kind of quantity the field is, which decides its unit.
    pub fn dimension(self) -> Dimension {
        match self {
            Field::InitialMass | Field::FuelMass => Dimension::Mass,
            Field::Thrust => Dimension::Force,
            Field::BurnRate => Dimension::MassFlow,
            Field::DragCoefficient => Dimension::Dimensionless,
            Field::Area => Dimension::Area,
            Field::TimeStep => Dimension::Time,
        }
    }

    /// The SI unit the field is entered in (empty for dimensionless fields).
    pub fn unit(self) -> &'static str {
        self.dimension().unit(Units::Si)
    }

    /// The field's value in `scenario`.
    pub fn read(self, scenario: &Scenario) -> Reading {
        let motor = scenario.stages.first().map(|s| &s.motor);
        let constant = match motor {
            Some(&MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s }) => {
                Some((thrust_n, fuel_mass_kg, burn_rate_kg_s))
            }
            _ => None,
        };
        let value = match (self, constant) {
            (Field::InitialMass, _) => scenario.liftoff_mass_kg(),
            (Field::FuelMass, Some((_, fuel_kg, _))) => fuel_kg,
            (Field::Thrust, Some((thrust_n, _, _))) => thrust_n,
            (Field::BurnRate, Some((_, _, rate_kg_s))) => rate_kg_s,
            (Field::FuelMass | Field::Thrust | Field::BurnRate, None) => {
                return Reading::SetByMotor(motor.and_then(MotorSpec::figures))
            }
            (Field::DragCoefficient, _) => scenario.drag.cd_at(0.0),
            (Field::Area, _) => scenario.area_m2,
            (Field::TimeStep, _) => scenario.integrator.dt_s,
        };
        Reading::Value(value)
    }

    /// The field's value, if the user sets it.
    pub fn value(self, scenario: &Scenario) -> Option<f64> {
        match self.read(scenario) {
            Reading::Value(value) => Some(value),
            Reading::SetByMotor(_) => None,
        }
    }

    /// Sets the field to `value` in `scenario` (a motor figure of a thrust-curve motor is not
    /// changed). Setting the fuel mass keeps the liftoff mass.
    pub fn write(self, scenario: &mut Scenario, value: f64) {
        if self == Field::InitialMass {
            let carried_kg = scenario.carried_by_first_stage_kg();
            if let Some(first) = scenario.stages.first_mut() {
                first.dry_mass_kg = tidy(value - carried_kg);
            }
            return;
        }
        if self == Field::FuelMass {
            let liftoff_kg = tidy(scenario.liftoff_mass_kg());
            if let Some(MotorSpec::Constant { fuel_mass_kg, .. }) = first_motor(scenario) {
                *fuel_mass_kg = value;
                Field::InitialMass.write(scenario, liftoff_kg);
            }
            return;
        }
        match (self, first_motor(scenario)) {
            (Field::Thrust, Some(MotorSpec::Constant { thrust_n, .. })) => *thrust_n = value,
            (Field::BurnRate, Some(MotorSpec::Constant { burn_rate_kg_s, .. })) => {
                *burn_rate_kg_s = value
            }
            (Field::DragCoefficient, _) => scenario.drag = with_low_speed_cd(&scenario.drag, value),
            (Field::Area, _) => scenario.area_m2 = value,
            (Field::TimeStep, _) => scenario.integrator.dt_s = value,
            _ => {}
        }
    }
}

/// Whether two values are the same number up to the round-off of a view's arithmetic (the
/// initial mass is read back as dry mass plus what it carries, the dry mass kept to 12
/// significant digits by [`tidy`]).
pub fn same_value(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-11 * a.abs().max(b.abs())
}

/// `value` to 12 significant digits. A mass a view forms as a difference (the liftoff mass
/// less what it carries) carries the round-off of the larger terms, which would otherwise
/// show in saved files as 0.040 000 000 000 002 27 kg; typed values have far fewer digits.
pub fn tidy(value: f64) -> f64 {
    if value.is_finite() {
        parse_f64(&format!("{value:.11e}")).unwrap_or(value)
    } else {
        value
    }
}

fn first_motor(scenario: &mut Scenario) -> Option<&mut MotorSpec> {
    scenario.stages.first_mut().map(|s| &mut s.motor)
}

/// `drag` with `cd` at low speed: the constant Cd, or a Cd–Mach table scaled so that its
/// first point's Cd is `cd` (its shape kept). A table of zeros takes `cd` at every point.
pub fn with_low_speed_cd(drag: &DragModel, cd: f64) -> DragModel {
    match drag {
        DragModel::Constant { .. } => DragModel::Constant { cd },
        DragModel::MachTable { points } => {
            let base = drag.cd_at(0.0);
            // The first point gets `cd` exactly, so that a constant Cd round-trips.
            let scaled = |p_cd: f64| match base {
                b if b > 0.0 && p_cd != b => p_cd * (cd / b),
                _ => cd,
            };
            let points = points.iter().map(|&(mach, p_cd)| (mach, scaled(p_cd))).collect();
            DragModel::MachTable { points }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{Inputs, Stage};

    #[test]
    fn the_report_fields_read_the_report_scenario() {
        let scenario = Scenario::default();
        let inputs = Inputs::default();
        let expected = [
            inputs.initial_mass_kg,
            inputs.fuel_mass_kg,
            inputs.thrust_n,
            inputs.burn_rate_kg_s,
            inputs.drag_coefficient,
            inputs.area_m2,
            inputs.dt_s,
        ];
        for (field, value) in Field::ALL.into_iter().zip(expected) {
            assert_eq!(field.value(&scenario), Some(value), "{field:?}");
        }
    }

    #[test]
    fn writing_a_field_reads_it_back_and_changes_nothing_else() {
        for field in Field::ALL {
            let mut scenario = Scenario::default();
            let value = field.value(&scenario).unwrap() * 1.5;
            field.write(&mut scenario, value);
            assert_eq!(field.value(&scenario), Some(value), "{field:?}");
            for other in Field::ALL.into_iter().filter(|&f| f != field) {
                let unchanged = other.value(&Scenario::default());
                assert_eq!(other.value(&scenario), unchanged, "{field:?} changed {other:?}");
            }
        }
    }

    #[test]
    fn fuel_keeps_the_liftoff_mass_and_a_curve_motor_sets_the_motor_figures() {
        let mut scenario = Scenario::default();
        Field::FuelMass.write(&mut scenario, 1500.0);
        assert_eq!(scenario.stages[0].dry_mass_kg, -500.0);
        assert_eq!(Field::InitialMass.value(&scenario), Some(1000.0));
        scenario.stages[0].motor = MotorSpec::Builtin { name: "C6".into() };
        let Reading::SetByMotor(Some(figures)) = Field::Thrust.read(&scenario) else {
            panic!("a C6 sets the thrust");
        };
        assert!((figures.peak_thrust_n - 14.09).abs() < 0.01, "{figures:?}");
        Field::Thrust.write(&mut scenario, 5.0);
        assert_eq!(scenario.stages[0].motor, MotorSpec::Builtin { name: "C6".into() });
    }

    #[test]
    fn initial_mass_includes_upper_stages_and_a_drag_table_scales() {
        let mut scenario = Scenario::default();
        let upper = Stage {
            dry_mass_kg: 30.0,
            motor: MotorSpec::Builtin { name: "M1670-BS".into() },
            ignition_delay_s: 1.0,
        };
        scenario.stages.push(upper);
        let liftoff_kg = Field::InitialMass.value(&scenario).unwrap();
        assert!((liftoff_kg - (1000.0 + 30.0 + 5.231)).abs() < 1e-9, "{liftoff_kg}");
        Field::InitialMass.write(&mut scenario, 2000.0);
        assert!((scenario.stages[0].dry_mass_kg - (1500.0 - 35.231)).abs() < 1e-9);
        scenario.drag = DragModel::MachTable { points: vec![(0.0, 0.4), (1.0, 0.8)] };
        Field::DragCoefficient.write(&mut scenario, 0.2);
        assert_eq!(scenario.drag, DragModel::MachTable { points: vec![(0.0, 0.2), (1.0, 0.4)] });
    }

    #[test]
    fn masses_formed_as_differences_keep_no_round_off() {
        let mut scenario = Scenario::default();
        // 0.06 kg with a C6 of 23.1 g in it: 0.0369 kg, not 0.06 − 0.0231 = 0.036899999….
        crate::edits::set_motor(&mut scenario, 0, MotorSpec::Builtin { name: "C6".into() });
        Field::InitialMass.write(&mut scenario, 0.06);
        assert_eq!(scenario.stages[0].dry_mass_kg, 0.0369);
        assert_eq!(Field::InitialMass.value(&scenario), Some(0.06));
        assert_eq!(tidy(0.04000000000000227), 0.04);
        assert!(tidy(f64::NAN).is_nan());
    }
}
