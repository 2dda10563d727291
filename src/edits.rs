//! The page's edits of the scenario beyond setting one number: choosing a motor, adding and
//! removing stages, the parachute, the drag model. Pure functions of the scenario, tested
//! natively; the components call them inside one signal update.
//!
//! A motor swap keeps the airframe, as swapping the motor of a real rocket does: the stage's
//! dry mass stays, and "Initial mass" (the liftoff mass) changes by the motors' difference.
//! Adding or removing a stage keeps the liftoff mass, and the first stage's dry mass absorbs
//! the difference.

use crate::controls::field::tidy;
use crate::controls::Field;
use crate::sim::drag::DragModel;
use crate::sim::launch::WindProfile;
use crate::sim::limits;
use crate::sim::recovery::{Deployment, Parachute};
use crate::sim::scenario::MAX_STAGES;
use crate::sim::{MotorSpec, Scenario, Stage, AIR_DENSITY_KG_M3, GRAVITY_M_S2};

/// Applies `edit` and then restores the liftoff mass it had before.
fn keeping_liftoff_mass(scenario: &mut Scenario, edit: impl FnOnce(&mut Scenario)) {
    let liftoff_kg = tidy(scenario.liftoff_mass_kg());
    edit(scenario);
    Field::InitialMass.write(scenario, liftoff_kg);
}

/// The constant motor that matches `motor`'s figures (its average thrust for its burn time,
/// burning its propellant evenly), or the report's for a motor that does not resolve.
pub fn constant_like(motor: &MotorSpec) -> MotorSpec {
    let report = || Scenario::default().stages[0].motor.clone();
    match (motor, motor.figures()) {
        (MotorSpec::Constant { .. }, _) => motor.clone(),
        (_, Some(f)) if f.burn_time_s > 0.0 => MotorSpec::Constant {
            thrust_n: f.average_thrust_n,
            fuel_mass_kg: f.propellant_mass_kg,
            burn_rate_kg_s: f.propellant_mass_kg / f.burn_time_s,
        },
        _ => report(),
    }
}

/// Gives stage `index` the motor `motor`, keeping the stage's dry mass (its airframe).
pub fn set_motor(scenario: &mut Scenario, index: usize, motor: MotorSpec) {
    if let Some(stage) = scenario.stages.get_mut(index) {
        stage.motor = motor;
    }
}

/// A stage like an Estes sustainer: 30 g with a C6 lit 0.2 s after the stage below burns out.
pub fn example_upper_stage() -> Stage {
    Stage {
        dry_mass_kg: 0.03,
        motor: MotorSpec::Builtin { name: "C6".into() },
        ignition_delay_s: 0.2,
    }
}

/// Adds an upper stage (up to [`MAX_STAGES`]), keeping the liftoff mass.
pub fn add_stage(scenario: &mut Scenario) {
    if scenario.stages.len() < MAX_STAGES {
        keeping_liftoff_mass(scenario, |s| s.stages.push(example_upper_stage()));
    }
}

/// Removes upper stage `index` (≥ 1), keeping the liftoff mass.
pub fn remove_stage(scenario: &mut Scenario, index: usize) {
    if index >= 1 && index < scenario.stages.len() {
        keeping_liftoff_mass(scenario, |s| {
            s.stages.remove(index);
        });
    }
}

/// A round parachute (Cd 0.75, the usual value for a flat circular canopy: Knacke, NWC TP
/// 6575, Table 5-1) opening 1 s after apogee, sized so that `mass_kg` descends at about 5 m/s
/// at sea level: d = √(8 m g / (π ρ Cd v²)), to the centimetre, and at most the largest accepted
/// diameter (a Saturn-class rocket would need kilometres).
pub fn default_parachute(mass_kg: f64) -> Parachute {
    const CD: f64 = 0.75;
    const DESCENT_M_S: f64 = 5.0;
    let diameter_m = (8.0 * mass_kg.max(0.0) * GRAVITY_M_S2
        / (std::f64::consts::PI * AIR_DENSITY_KG_M3 * CD * DESCENT_M_S * DESCENT_M_S))
        .sqrt();
    let rounded_m = ((diameter_m * 100.0).round().max(1.0) / 100.0).min(limits::CHUTE_DIAMETER.max);
    Parachute { cd: CD, diameter_m: rounded_m, deploy: Deployment::Apogee { delay_s: 1.0 } }
}

/// Adds a parachute sized for the liftoff mass (a little larger than needed, never less), or
/// removes it.
pub fn set_parachute(scenario: &mut Scenario, on: bool) {
    scenario.parachute = on.then(|| default_parachute(scenario.liftoff_mass_kg()));
}

/// Makes the wind grow with height by the open-ground power law, or keeps it the same at
/// every height.
pub fn set_wind_grows(scenario: &mut Scenario, grows: bool) {
    scenario.wind.profile = if grows { WindProfile::OPEN_GROUND } else { WindProfile::Constant };
}

/// How the parachute opens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeployMode {
    /// A delay after apogee.
    Apogee,
    /// A delay after the last burnout, as an ejection charge.
    Burnout,
    /// At an altitude on the way down.
    Altitude,
}

impl DeployMode {
    /// Every mode, in the order the page offers them.
    pub const ALL: [DeployMode; 3] =
        [DeployMode::Apogee, DeployMode::Burnout, DeployMode::Altitude];

    /// The mode of `deploy`.
    pub fn of(deploy: Deployment) -> DeployMode {
        match deploy {
            Deployment::Apogee { .. } => DeployMode::Apogee,
            Deployment::Burnout { .. } => DeployMode::Burnout,
            Deployment::Altitude { .. } => DeployMode::Altitude,
        }
    }

    /// An identifier for forms.
    pub fn id(self) -> &'static str {
        match self {
            DeployMode::Apogee => "apogee",
            DeployMode::Burnout => "burnout",
            DeployMode::Altitude => "altitude",
        }
    }

    /// The mode with identifier `id`.
    pub fn from_id(id: &str) -> Option<DeployMode> {
        DeployMode::ALL.into_iter().find(|mode| mode.id() == id)
    }

    /// A label for people.
    pub fn label(self) -> &'static str {
        match self {
            DeployMode::Apogee => "after apogee, delay (s)",
            DeployMode::Burnout => "after burnout, delay (s), as an ejection charge",
            DeployMode::Altitude => "on the way down at altitude (m)",
        }
    }
}

/// Changes how the parachute opens, with a typical delay or altitude.
pub fn set_deploy_mode(scenario: &mut Scenario, mode: DeployMode) {
    if let Some(parachute) = scenario.parachute.as_mut() {
        if DeployMode::of(parachute.deploy) != mode {
            parachute.deploy = match mode {
                DeployMode::Apogee => Deployment::Apogee { delay_s: 1.0 },
                DeployMode::Burnout => Deployment::Burnout { delay_s: 5.0 },
                DeployMode::Altitude => Deployment::Altitude { altitude_m: 300.0 },
            };
        }
    }
}

/// Switches between a constant Cd and a Cd–Mach table with a transonic rise scaled from the
/// current Cd.
pub fn set_transonic_drag(scenario: &mut Scenario, on: bool) {
    let cd = scenario.drag.cd_at(0.0);
    scenario.drag = if on {
        crate::controls::field::with_low_speed_cd(&DragModel::transonic_example(), cd)
    } else {
        DragModel::Constant { cd }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulate_scenario;

    fn liftoff(scenario: &Scenario) -> f64 {
        scenario.liftoff_mass_kg()
    }

    #[test]
    fn a_motor_swap_keeps_the_airframe_and_changes_the_liftoff_mass_by_the_motors_difference() {
        let mut scenario = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        let loaded =
            |name: &str| MotorSpec::Builtin { name: name.into() }.figures().unwrap().loaded_mass_kg;
        assert!((liftoff(&scenario) - (0.035 + loaded("C6"))).abs() < 1e-15);
        set_motor(&mut scenario, 0, MotorSpec::Builtin { name: "B6-0".into() });
        assert_eq!(scenario.stages[0].dry_mass_kg, 0.035, "the airframe");
        assert!((liftoff(&scenario) - (0.035 + loaded("B6-0"))).abs() < 1e-15);
        // Back to the C6: the example rocket again.
        set_motor(&mut scenario, 0, MotorSpec::Builtin { name: "C6".into() });
        assert_eq!(crate::presets::matching(&scenario).map(|p| p.id), Some("estes-c6-parachute"));
        // An upper stage keeps its airframe too.
        add_stage(&mut scenario);
        let upper = scenario.stages[1].dry_mass_kg;
        set_motor(&mut scenario, 1, MotorSpec::Builtin { name: "B6-0".into() });
        assert_eq!(scenario.stages[1].dry_mass_kg, upper);
    }

    #[test]
    fn a_builtin_motor_in_the_report_rocket_keeps_its_dry_mass_and_flies() {
        let mut scenario = Scenario::default();
        set_motor(&mut scenario, 0, MotorSpec::Builtin { name: "C6".into() });
        assert_eq!(scenario.stages[0].dry_mass_kg, 500.0);
        Field::InitialMass.write(&mut scenario, 0.06);
        Field::DragCoefficient.write(&mut scenario, 0.45);
        Field::Area.write(&mut scenario, 0.00048);
        let flight = simulate_scenario(&scenario).unwrap();
        assert!((flight.samples[0].mass_kg - 0.06).abs() < 1e-12);
        assert!(flight.summary.apogee_m > 10.0);
    }

    #[test]
    fn constant_like_matches_the_motors_impulse_and_propellant() {
        let c6 = MotorSpec::Builtin { name: "C6".into() };
        let MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } = constant_like(&c6)
        else {
            panic!("not constant");
        };
        let figures = c6.figures().unwrap();
        let burn_s = fuel_mass_kg / burn_rate_kg_s;
        assert!((thrust_n * burn_s - figures.total_impulse_n_s).abs() < 1e-9);
        assert_eq!(fuel_mass_kg, figures.propellant_mass_kg);
    }

    #[test]
    fn stages_come_and_go_keeping_the_liftoff_mass() {
        let mut scenario = Scenario::default();
        set_motor(&mut scenario, 0, MotorSpec::Builtin { name: "C6".into() });
        Field::InitialMass.write(&mut scenario, 0.12);
        add_stage(&mut scenario);
        add_stage(&mut scenario);
        add_stage(&mut scenario);
        assert_eq!(scenario.stages.len(), MAX_STAGES);
        assert!((liftoff(&scenario) - 0.12).abs() < 1e-15);
        remove_stage(&mut scenario, 1);
        assert_eq!(scenario.stages.len(), 2);
        assert!((liftoff(&scenario) - 0.12).abs() < 1e-15);
        remove_stage(&mut scenario, 0);
        assert_eq!(scenario.stages.len(), 2, "the first stage stays");
    }

    #[test]
    fn parachute_and_drag_model_switches() {
        let mut scenario = Scenario::default();
        set_parachute(&mut scenario, true);
        let chute = scenario.parachute.unwrap();
        assert!(chute.diameter_m > 10.0, "a 1 000 kg rocket needs a big canopy: {chute:?}");
        set_deploy_mode(&mut scenario, DeployMode::Altitude);
        assert_eq!(scenario.parachute.unwrap().deploy, Deployment::Altitude { altitude_m: 300.0 });
        set_parachute(&mut scenario, false);
        assert_eq!(scenario.parachute, None);
        set_transonic_drag(&mut scenario, true);
        assert!((scenario.drag.cd_at(0.0) - 0.2).abs() < 1e-12);
        assert!(scenario.drag.cd_at(1.05) > 0.3);
        set_transonic_drag(&mut scenario, false);
        assert_eq!(scenario.drag, DragModel::Constant { cd: 0.2 });
    }
}
