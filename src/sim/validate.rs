//! The first pass of validation: every number of a scenario against its member's range
//! ([`crate::limits`]), in the order of the file, before motors are resolved and before any
//! relation between members is checked, so that an error names the member whose own value is
//! out of range.

use crate::drag::DragModel;
use crate::error::{check, Problem, ScenarioError};
use crate::launch::{Launch, Wind, WindProfile};
use crate::limits;
use crate::member::{
    DragMember, IntegratorMember, LaunchMember, Member, MotorMember, ParachuteMember, RocketMember,
    StageMember, WindMember,
};
use crate::recovery::{Deployment, Parachute};
use crate::scenario::{
    IntegratorSettings, MotorSpec, Scenario, Stage, MAX_PINNED, MAX_STAGES, SCENARIO_VERSION,
};
use crate::shape::RocketShape;

/// Checks the version, the number of stages and every number against its range.
pub(crate) fn check_ranges(scenario: &Scenario) -> Result<(), ScenarioError> {
    if scenario.version != SCENARIO_VERSION {
        return Err(Problem::UnsupportedVersion { found: scenario.version }.at(Member::Version));
    }
    let count = scenario.stages.len();
    if count == 0 || count > MAX_STAGES {
        return Err(Problem::StageCount { found: count }.at(Member::Stages));
    }
    for (index, stage) in scenario.stages.iter().enumerate() {
        check_stage(index, stage)?;
    }
    check(Member::Area, scenario.area_m2, limits::AREA)?;
    check_drag(&scenario.drag)?;
    if let Some(parachute) = &scenario.parachute {
        check_parachute(parachute)?;
    }
    check_launch(&scenario.launch)?;
    check_wind(&scenario.wind)?;
    if let Some(shape) = &scenario.rocket {
        check_shape_ranges(shape)?;
    }
    check_integrator(&scenario.integrator)?;
    check_pinned(&scenario.pinned)
}

/// The list of pinned flights: how many, and that none holds its own. Each pinned flight's
/// numbers are checked when it is simulated, so that a bad one does not stop this flight.
pub(crate) fn check_pinned(pinned: &[Scenario]) -> Result<(), ScenarioError> {
    if pinned.len() > MAX_PINNED {
        return Err(Problem::TooManyPinned { found: pinned.len() }.at(Member::Pinned));
    }
    match pinned.iter().position(|p| !p.pinned.is_empty()) {
        Some(index) => Err(Problem::NestedPinned.at(Member::PinnedFlight(index))),
        None => Ok(()),
    }
}

fn check_stage(index: usize, stage: &Stage) -> Result<(), ScenarioError> {
    let member = |m| Member::Stage(index, m);
    let motor = |m| member(StageMember::Motor(m));
    // The motor first: a page derives the first stage's dry mass from the liftoff mass less
    // what it carries, so a bad fuel mass would otherwise show as a bad dry mass.
    if let MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } = stage.motor {
        check(motor(MotorMember::Thrust), thrust_n, limits::THRUST)?;
        check(motor(MotorMember::FuelMass), fuel_mass_kg, limits::FUEL_MASS)?;
        check(motor(MotorMember::BurnRate), burn_rate_kg_s, limits::BURN_RATE)?;
        if fuel_mass_kg > 0.0 && burn_rate_kg_s == 0.0 {
            return Err(Problem::NoBurnRate.at(motor(MotorMember::BurnRate)));
        }
    }
    // The lower end of the first stage's dry mass is a relation, checked once the motors are
    // known; its upper end is a range.
    let relation_later = index == 0 && stage.dry_mass_kg < limits::DRY_MASS.min;
    if !relation_later {
        check(member(StageMember::DryMass), stage.dry_mass_kg, limits::DRY_MASS)?;
    }
    check(member(StageMember::IgnitionDelay), stage.ignition_delay_s, limits::DELAY)?;
    if index == 0 && stage.ignition_delay_s != 0.0 {
        let delay_s = stage.ignition_delay_s;
        return Err(Problem::FirstStageDelay { delay_s }.at(member(StageMember::IgnitionDelay)));
    }
    Ok(())
}

fn check_drag(drag: &DragModel) -> Result<(), ScenarioError> {
    let points = match drag {
        DragModel::Constant { cd } => {
            return check(Member::Drag(DragMember::Cd), *cd, limits::DRAG_COEFFICIENT)
        }
        DragModel::MachTable { points } => points,
    };
    if points.is_empty() {
        return Err(Problem::EmptyTable.at(Member::Drag(DragMember::Points)));
    }
    if points.len() > limits::MAX_TABLE_POINTS {
        let problem = Problem::TooManyPoints { found: points.len() };
        return Err(problem.at(Member::Drag(DragMember::Points)));
    }
    for (index, &(mach, cd)) in points.iter().enumerate() {
        let member = Member::Drag(DragMember::Point(index));
        if !(limits::MACH.contains(mach) && limits::DRAG_COEFFICIENT.contains(cd)) {
            return Err(Problem::PointOutOfRange { mach, cd }.at(member));
        }
        if let Some(&(previous, _)) = index.checked_sub(1).and_then(|i| points.get(i)) {
            if mach <= previous {
                return Err(Problem::NotIncreasing { mach, previous }.at(member));
            }
        }
    }
    Ok(())
}

fn check_parachute(parachute: &Parachute) -> Result<(), ScenarioError> {
    let member = Member::Parachute;
    check(member(ParachuteMember::Cd), parachute.cd, limits::DRAG_COEFFICIENT)?;
    check(member(ParachuteMember::Diameter), parachute.diameter_m, limits::CHUTE_DIAMETER)?;
    match parachute.deploy {
        Deployment::Apogee { delay_s } | Deployment::Burnout { delay_s } => {
            check(member(ParachuteMember::DeployDelay), delay_s, limits::DELAY)
        }
        Deployment::Altitude { altitude_m } => {
            check(member(ParachuteMember::DeployAltitude), altitude_m, limits::DEPLOY_ALTITUDE)
        }
    }
}

fn check_launch(launch: &Launch) -> Result<(), ScenarioError> {
    let member = Member::Launch;
    check(member(LaunchMember::RailLength), launch.rail_length_m, limits::RAIL_LENGTH)?;
    check(member(LaunchMember::Angle), launch.angle_deg, limits::RAIL_TILT)?;
    check(member(LaunchMember::Azimuth), launch.azimuth_deg, limits::BEARING)
}

fn check_wind(wind: &Wind) -> Result<(), ScenarioError> {
    let member = Member::Wind;
    check(member(WindMember::Speed), wind.speed_m_s, limits::WIND_SPEED)?;
    check(member(WindMember::From), wind.from_deg, limits::BEARING)?;
    if let WindProfile::PowerLaw { reference_height_m, exponent } = wind.profile {
        let height = member(WindMember::ReferenceHeight);
        check(height, reference_height_m, limits::WIND_REFERENCE_HEIGHT)?;
        check(member(WindMember::Exponent), exponent, limits::WIND_EXPONENT)?;
    }
    Ok(())
}

fn check_integrator(settings: &IntegratorSettings) -> Result<(), ScenarioError> {
    let member = Member::Integrator;
    check(member(IntegratorMember::TimeStep), settings.dt_s, limits::TIME_STEP)?;
    check(member(IntegratorMember::RelativeTolerance), settings.rtol, limits::TOLERANCE)?;
    check(member(IntegratorMember::AbsoluteTolerance), settings.atol, limits::TOLERANCE)
}

fn check_shape_ranges(shape: &RocketShape) -> Result<(), ScenarioError> {
    let member = Member::Rocket;
    let fins = &shape.fins;
    check(member(RocketMember::Length), shape.length_m, limits::ROCKET_LENGTH)?;
    check(member(RocketMember::NoseLength), shape.nose.length_m, limits::NOSE_LENGTH)?;
    if fins.count != 0 && !limits::FIN_COUNTS.contains(&fins.count) {
        return Err(Problem::FinCount { found: fins.count }.at(member(RocketMember::FinCount)));
    }
    check(member(RocketMember::RootChord), fins.root_chord_m, limits::FIN_SIZE)?;
    check(member(RocketMember::TipChord), fins.tip_chord_m, limits::FIN_OFFSET)?;
    check(member(RocketMember::Span), fins.span_m, limits::FIN_SIZE)?;
    check(member(RocketMember::Sweep), fins.sweep_m, limits::FIN_OFFSET)?;
    check(member(RocketMember::FinPosition), fins.position_m, limits::STATION)?;
    check(member(RocketMember::Cg), shape.cg_m, limits::STATION)?;
    check(member(RocketMember::CgBurnout), shape.cg_burnout_m, limits::STATION)?;
    let inertias = [
        (RocketMember::Inertia, shape.inertia_kg_m2),
        (RocketMember::InertiaBurnout, shape.inertia_burnout_kg_m2),
    ];
    for (which, inertia) in inertias {
        if let Some(value) = inertia {
            check(member(which), value, limits::INERTIA)?;
        }
    }
    Ok(())
}

/// The relations of a rocket's shape to its scenario and between its members, once every
/// number is in range: one stage with a cross-section; the nose shorter than the rocket, the
/// fins' root behind the nose and within the body, the centre of gravity within the body.
pub(crate) fn check_shape_relations(scenario: &Scenario) -> Result<(), ScenarioError> {
    let Some(shape) = &scenario.rocket else {
        return Ok(());
    };
    let stages = scenario.stages.len();
    if stages != 1 {
        return Err(Problem::ShapeOneStage { found: stages }.at(Member::Stages));
    }
    if scenario.area_m2 == 0.0 {
        return Err(Problem::ShapeNeedsArea.at(Member::Area));
    }
    let member = Member::Rocket;
    let (length_m, nose_m) = (shape.length_m, shape.nose.length_m);
    if nose_m >= length_m {
        return Err(Problem::NoseTooLong { nose_m, length_m }.at(member(RocketMember::NoseLength)));
    }
    let fins = &shape.fins;
    let position_m = fins.position_m;
    if fins.count > 0 && position_m < nose_m {
        let problem = Problem::FinsOnNose { position_m, nose_m };
        return Err(problem.at(member(RocketMember::FinPosition)));
    }
    let end_m = position_m + fins.root_chord_m;
    if fins.count > 0 && end_m > length_m {
        let problem = Problem::FinsPastBody { position_m, end_m, length_m };
        return Err(problem.at(member(RocketMember::FinPosition)));
    }
    for (which, cg_m) in
        [(RocketMember::Cg, shape.cg_m), (RocketMember::CgBurnout, shape.cg_burnout_m)]
    {
        if cg_m <= 0.0 || cg_m >= length_m {
            return Err(Problem::CgOutsideBody { cg_m, length_m }.at(member(which)));
        }
    }
    Ok(())
}
