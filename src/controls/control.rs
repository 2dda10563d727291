//! Every control of the page that sets part of the scenario, what it reads and writes, and
//! which control owns each member the core's errors name: the UI shows an error beside its
//! owner, and an error no control owns in the general error area.

use super::field::Field;
use super::number::{parse_number, NumberError};
use super::shape::{read_shape, shape_label, write_shape};
use crate::sim::limits::Range;
use crate::sim::member::{
    DragMember, IntegratorMember, LaunchMember, Member, MotorMember, ParachuteMember, RocketMember,
    StageMember, WindMember,
};
use crate::sim::recovery::Deployment;
use crate::sim::{MotorSpec, Problem, Scenario, ScenarioError, Units};
use crate::units::Dimension;

/// A control of the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ControlId {
    /// One of the report's seven inputs.
    Field(Field),
    /// The motor picker of stage `index` (0 = the first stage).
    Motor(usize),
    /// The dry mass of upper stage `index` (≥ 1).
    StageDryMass(usize),
    /// The ignition delay of upper stage `index` (≥ 1).
    StageDelay(usize),
    /// The thrust of upper stage `index`'s constant motor.
    StageThrust(usize),
    /// The fuel mass of upper stage `index`'s constant motor.
    StageFuel(usize),
    /// The burn rate of upper stage `index`'s constant motor.
    StageBurnRate(usize),
    /// The list of stages (adding and removing them).
    Stages,
    /// The choice of drag model (constant Cd or a Cd–Mach table).
    Drag,
    /// The parachute's drag coefficient.
    ChuteCd,
    /// The parachute's diameter.
    ChuteDiameter,
    /// The parachute's opening delay or altitude.
    ChuteDeploy,
    /// Dormand–Prince's relative tolerance.
    RelativeTolerance,
    /// Dormand–Prince's absolute tolerance.
    AbsoluteTolerance,
    /// The launch rail's length.
    RailLength,
    /// The rail's tilt from the vertical.
    RailTilt,
    /// The bearing the rail is tilted towards.
    RailAzimuth,
    /// The wind's speed.
    WindSpeed,
    /// The bearing the wind blows from.
    WindFrom,
    /// A number of the rocket's shape (the fin count is chosen from a list).
    Shape(RocketMember),
    /// The nose's profile (chosen from a list).
    NoseShape,
}

impl ControlId {
    /// The control's name as the page labels it.
    pub fn label(self) -> String {
        let stage = |index: usize, what: &str| format!("Stage {} {what}", index + 1);
        match self {
            ControlId::Field(field) => field.label().to_string(),
            ControlId::Motor(0) => "Motor".to_string(),
            ControlId::Motor(index) => stage(index, "motor"),
            ControlId::StageDryMass(index) => stage(index, "dry mass"),
            ControlId::StageDelay(index) => stage(index, "ignition delay"),
            ControlId::StageThrust(index) => stage(index, "thrust"),
            ControlId::StageFuel(index) => stage(index, "fuel mass"),
            ControlId::StageBurnRate(index) => stage(index, "burn rate"),
            ControlId::Stages => "Stages".to_string(),
            ControlId::Drag => "Drag model".to_string(),
            ControlId::ChuteCd => "Parachute Cd".to_string(),
            ControlId::ChuteDiameter => "Parachute diameter".to_string(),
            ControlId::ChuteDeploy => "Parachute opening".to_string(),
            ControlId::RelativeTolerance => "Relative tolerance".to_string(),
            ControlId::AbsoluteTolerance => "Absolute tolerance".to_string(),
            ControlId::RailLength => "Launch rail length".to_string(),
            ControlId::RailTilt => "Rail tilt from vertical".to_string(),
            ControlId::RailAzimuth => "Tilted towards".to_string(),
            ControlId::WindSpeed => "Wind speed".to_string(),
            ControlId::WindFrom => "Wind from".to_string(),
            ControlId::Shape(member) => shape_label(member).to_string(),
            ControlId::NoseShape => "Nose shape".to_string(),
        }
    }

    /// The upper stage a control belongs to, if it is one of a stage's number boxes (their
    /// indices shift when a stage is removed).
    pub fn stage_index(self) -> Option<usize> {
        match self {
            ControlId::StageDryMass(i)
            | ControlId::StageDelay(i)
            | ControlId::StageThrust(i)
            | ControlId::StageFuel(i)
            | ControlId::StageBurnRate(i) => Some(i),
            _ => None,
        }
    }

    /// What kind of quantity a number control sets (a pure number for other controls).
    pub fn dimension(self, scenario: &Scenario) -> Dimension {
        match self {
            ControlId::Field(field) => field.dimension(),
            ControlId::StageDryMass(_) | ControlId::StageFuel(_) => Dimension::Mass,
            ControlId::StageDelay(_) => Dimension::Time,
            ControlId::StageThrust(_) => Dimension::Force,
            ControlId::StageBurnRate(_) => Dimension::MassFlow,
            ControlId::ChuteDiameter | ControlId::RailLength => Dimension::Length,
            ControlId::RailTilt | ControlId::RailAzimuth | ControlId::WindFrom => Dimension::Angle,
            ControlId::WindSpeed => Dimension::Speed,
            ControlId::Shape(RocketMember::FinCount) => Dimension::Dimensionless,
            ControlId::Shape(RocketMember::Inertia | RocketMember::InertiaBurnout) => {
                Dimension::Inertia
            }
            ControlId::Shape(_) => Dimension::Length,
            ControlId::ChuteDeploy => match scenario.parachute.map(|p| p.deploy) {
                Some(Deployment::Altitude { .. }) => Dimension::Length,
                _ => Dimension::Time,
            },
            _ => Dimension::Dimensionless,
        }
    }

    /// `text` typed into this control's box, as a number in its `unit`: a bearing may also be
    /// typed as a compass point ("SW" is 225°).
    pub fn parse(self, text: &str, unit: &str) -> Result<f64, NumberError> {
        let bearing = matches!(self, ControlId::RailAzimuth | ControlId::WindFrom);
        match bearing.then(|| crate::units::bearing_of_compass_point(text)).flatten() {
            Some(degrees) => Ok(degrees),
            None => parse_number(text, unit),
        }
    }

    /// The unit a number control shows and is typed in, in the scenario's units ("" for pure
    /// numbers and for other controls).
    pub fn unit(self, scenario: &Scenario) -> &'static str {
        self.dimension(scenario).unit(scenario.units)
    }

    /// The value a number control shows, if it applies to `scenario`.
    pub fn read(self, scenario: &Scenario) -> Option<f64> {
        let stage = |index: usize| scenario.stages.get(index);
        let constant = |index: usize| match stage(index).map(|s| &s.motor) {
            Some(&MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s }) => {
                Some((thrust_n, fuel_mass_kg, burn_rate_kg_s))
            }
            _ => None,
        };
        let chute = scenario.parachute.as_ref();
        match self {
            ControlId::Field(field) => field.value(scenario),
            ControlId::StageDryMass(index) => stage(index).map(|s| s.dry_mass_kg),
            ControlId::StageDelay(index) => stage(index).map(|s| s.ignition_delay_s),
            ControlId::StageThrust(index) => constant(index).map(|c| c.0),
            ControlId::StageFuel(index) => constant(index).map(|c| c.1),
            ControlId::StageBurnRate(index) => constant(index).map(|c| c.2),
            ControlId::ChuteCd => chute.map(|p| p.cd),
            ControlId::ChuteDiameter => chute.map(|p| p.diameter_m),
            ControlId::ChuteDeploy => chute.map(|p| match p.deploy {
                Deployment::Apogee { delay_s } | Deployment::Burnout { delay_s } => delay_s,
                Deployment::Altitude { altitude_m } => altitude_m,
            }),
            ControlId::RelativeTolerance => Some(scenario.integrator.rtol),
            ControlId::AbsoluteTolerance => Some(scenario.integrator.atol),
            ControlId::RailLength => Some(scenario.launch.rail_length_m),
            ControlId::RailTilt => Some(scenario.launch.angle_deg),
            ControlId::RailAzimuth => Some(scenario.launch.azimuth_deg),
            ControlId::WindSpeed => Some(scenario.wind.speed_m_s),
            ControlId::WindFrom => Some(scenario.wind.from_deg),
            ControlId::Shape(member) => read_shape(scenario, member),
            ControlId::Motor(_) | ControlId::Stages | ControlId::Drag | ControlId::NoseShape => {
                None
            }
        }
    }

    /// Sets a number control's value in `scenario` (nothing if it does not apply).
    pub fn write(self, scenario: &mut Scenario, value: f64) {
        match self {
            ControlId::Field(field) => return field.write(scenario, value),
            ControlId::Shape(member) => return write_shape(scenario, member, value),
            _ => {}
        }
        if let Some(slot) = self.slot(scenario) {
            *slot = value;
        }
    }

    /// The member a number control other than the report's fields sets.
    fn slot(self, scenario: &mut Scenario) -> Option<&mut f64> {
        match self {
            ControlId::StageDryMass(i) => scenario.stages.get_mut(i).map(|s| &mut s.dry_mass_kg),
            ControlId::StageDelay(i) => scenario.stages.get_mut(i).map(|s| &mut s.ignition_delay_s),
            ControlId::StageThrust(i) => constant_motor(scenario, i).map(|c| c.0),
            ControlId::StageFuel(i) => constant_motor(scenario, i).map(|c| c.1),
            ControlId::StageBurnRate(i) => constant_motor(scenario, i).map(|c| c.2),
            ControlId::ChuteCd => scenario.parachute.as_mut().map(|p| &mut p.cd),
            ControlId::ChuteDiameter => scenario.parachute.as_mut().map(|p| &mut p.diameter_m),
            ControlId::ChuteDeploy => scenario.parachute.as_mut().map(|p| match &mut p.deploy {
                Deployment::Apogee { delay_s } | Deployment::Burnout { delay_s } => delay_s,
                Deployment::Altitude { altitude_m } => altitude_m,
            }),
            ControlId::RelativeTolerance => Some(&mut scenario.integrator.rtol),
            ControlId::AbsoluteTolerance => Some(&mut scenario.integrator.atol),
            ControlId::RailLength => Some(&mut scenario.launch.rail_length_m),
            ControlId::RailTilt => Some(&mut scenario.launch.angle_deg),
            ControlId::RailAzimuth => Some(&mut scenario.launch.azimuth_deg),
            ControlId::WindSpeed => Some(&mut scenario.wind.speed_m_s),
            ControlId::WindFrom => Some(&mut scenario.wind.from_deg),
            ControlId::Field(_)
            | ControlId::Motor(_)
            | ControlId::Stages
            | ControlId::Drag
            | ControlId::Shape(_)
            | ControlId::NoseShape => None,
        }
    }
}

/// Thrust, fuel mass and burn rate of stage `index`'s motor, if it is a constant one.
fn constant_motor(scenario: &mut Scenario, index: usize) -> Option<(&mut f64, &mut f64, &mut f64)> {
    match scenario.stages.get_mut(index).map(|s| &mut s.motor) {
        Some(MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s }) => {
            Some((thrust_n, fuel_mass_kg, burn_rate_kg_s))
        }
        _ => None,
    }
}

/// The control that owns `error`'s member, given the control the user changed last, or `None`
/// when no control of the page sets that member (the error then goes to the general area).
///
/// An error about a relation between two inputs is shown where the user just made the change:
/// what the first stage carries against its liftoff mass (the fuel, the first motor, a stage
/// added; else the initial mass), fuel without a burn rate (the fuel; else the burn rate).
pub fn owner(error: &ScenarioError, last_changed: Option<ControlId>) -> Option<ControlId> {
    match (&error.problem, error.member) {
        (Problem::CarriesTooMuch { .. }, _) => {
            let carried =
                [ControlId::Field(Field::FuelMass), ControlId::Motor(0), ControlId::Stages];
            Some(
                last_changed
                    .filter(|c| carried.contains(c))
                    .unwrap_or(ControlId::Field(Field::InitialMass)),
            )
        }
        (Problem::NoBurnRate, Member::Stage(index, _)) => {
            let fuel = if index == 0 {
                ControlId::Field(Field::FuelMass)
            } else {
                ControlId::StageFuel(index)
            };
            match last_changed {
                Some(changed) if changed == fuel => Some(fuel),
                _ => member_owner(error.member),
            }
        }
        _ => member_owner(error.member),
    }
}

/// `error`'s problem as `control` shows it: in the control's own terms and in the page's
/// units. The initial mass is the first stage's dry mass plus what it carries, so a range of
/// the dry mass is shown shifted by that (20 000 000 kg typed is "not 20 000 000 kg", not the
/// dry mass left).
pub fn shown_problem(error: &ScenarioError, control: ControlId, scenario: &Scenario) -> Problem {
    problem_in(error, control, scenario, scenario.units)
}

/// [`shown_problem`] in `units`.
fn problem_in(
    error: &ScenarioError,
    control: ControlId,
    scenario: &Scenario,
    units: Units,
) -> Problem {
    let problem = in_control_terms(error, control, scenario);
    in_shown_units(problem, control.dimension(scenario), units)
}

/// `error` of `scenario` as a person reads it beside `control`, in `units` (the page's, which
/// a pinned scenario does not carry): the control's label and the problem in its terms ("Time
/// step: must be between 0.000 001 and 10 s, not 20 s").
pub fn message_at(
    error: &ScenarioError,
    control: ControlId,
    scenario: &Scenario,
    units: Units,
) -> String {
    format!("{}: {}", control.label(), problem_in(error, control, scenario, units))
}

/// `error` of `scenario` as a person reads it away from its control (a tool, a pinned
/// flight's legend), in `units`: named by the control that owns its member as [`message_at`]
/// says it, given the control changed last; by the member itself only when no control of the
/// page sets it (a member a file or a link sets, which the file's reader must find).
pub fn error_message(
    error: &ScenarioError,
    last_changed: Option<ControlId>,
    scenario: &Scenario,
    units: Units,
) -> String {
    match owner(error, last_changed) {
        Some(control) => message_at(error, control, scenario, units),
        None => error.to_string(),
    }
}

/// An out-of-range value and its range in `units`, as a box of `dimension` shows and takes
/// them (other problems as they are).
pub fn in_shown_units(problem: Problem, dimension: Dimension, units: Units) -> Problem {
    match problem {
        Problem::OutOfRange { value, range }
            if units != Units::Si && range.unit == dimension.unit(Units::Si) =>
        {
            let shown = |si: f64| dimension.shown(si, units);
            let range = Range {
                min: shown(range.min),
                max: shown(range.max),
                unit: dimension.unit(units),
                ..range
            };
            Problem::OutOfRange { value: shown(value), range }
        }
        problem => problem,
    }
}

fn in_control_terms(error: &ScenarioError, control: ControlId, scenario: &Scenario) -> Problem {
    let dry_mass = Member::Stage(0, StageMember::DryMass);
    match &error.problem {
        Problem::OutOfRange { value, range }
            if control == ControlId::Field(Field::InitialMass) && error.member == dry_mass =>
        {
            let carried_kg = scenario.carried_by_first_stage_kg();
            let range =
                Range { min: range.min + carried_kg, max: range.max + carried_kg, ..*range };
            Problem::OutOfRange { value: value + carried_kg, range }
        }
        problem => problem.clone(),
    }
}

/// The control that sets `member`, if the page has one.
pub fn member_owner(member: Member) -> Option<ControlId> {
    Some(match member {
        Member::Version
        | Member::Stage(0, StageMember::IgnitionDelay)
        | Member::Pinned
        | Member::PinnedFlight(_)
        | Member::Dispersion(_)
        | Member::Wind(WindMember::ReferenceHeight | WindMember::Exponent) => return None,
        Member::Launch(LaunchMember::RailLength) => ControlId::RailLength,
        Member::Launch(LaunchMember::Angle) => ControlId::RailTilt,
        Member::Launch(LaunchMember::Azimuth) => ControlId::RailAzimuth,
        Member::Wind(WindMember::Speed) => ControlId::WindSpeed,
        Member::Wind(WindMember::From) => ControlId::WindFrom,
        Member::Stages => ControlId::Stages,
        Member::Stage(0, StageMember::DryMass) => ControlId::Field(Field::InitialMass),
        Member::Stage(0, StageMember::Motor(MotorMember::Thrust)) => {
            ControlId::Field(Field::Thrust)
        }
        Member::Stage(0, StageMember::Motor(MotorMember::FuelMass)) => {
            ControlId::Field(Field::FuelMass)
        }
        Member::Stage(0, StageMember::Motor(MotorMember::BurnRate)) => {
            ControlId::Field(Field::BurnRate)
        }
        Member::Stage(index, StageMember::DryMass) => ControlId::StageDryMass(index),
        Member::Stage(index, StageMember::IgnitionDelay) => ControlId::StageDelay(index),
        Member::Stage(index, StageMember::Motor(MotorMember::Thrust)) => {
            ControlId::StageThrust(index)
        }
        Member::Stage(index, StageMember::Motor(MotorMember::FuelMass)) => {
            ControlId::StageFuel(index)
        }
        Member::Stage(index, StageMember::Motor(MotorMember::BurnRate)) => {
            ControlId::StageBurnRate(index)
        }
        Member::Stage(index, StageMember::Motor(_)) => ControlId::Motor(index),
        Member::Area => ControlId::Field(Field::Area),
        Member::Drag(DragMember::Cd) => ControlId::Field(Field::DragCoefficient),
        Member::Drag(DragMember::Points | DragMember::Point(_)) => ControlId::Drag,
        Member::Parachute(ParachuteMember::Cd) => ControlId::ChuteCd,
        Member::Parachute(ParachuteMember::Diameter) => ControlId::ChuteDiameter,
        Member::Parachute(ParachuteMember::DeployDelay | ParachuteMember::DeployAltitude) => {
            ControlId::ChuteDeploy
        }
        Member::Integrator(IntegratorMember::TimeStep) => ControlId::Field(Field::TimeStep),
        Member::Integrator(IntegratorMember::RelativeTolerance) => ControlId::RelativeTolerance,
        Member::Integrator(IntegratorMember::AbsoluteTolerance) => ControlId::AbsoluteTolerance,
        Member::Rocket(member) => ControlId::Shape(member),
    })
}
