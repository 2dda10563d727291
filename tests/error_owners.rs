//! Every error the core can return reaches the page's control that owns its member, or the
//! general error area when no control does (never a wrong control): a table over every
//! [`Problem`] the core returns, and every number control written out of its range.
#![cfg(not(target_arch = "wasm32"))]

/// The core's closed-form oracles and scenarios, shared with its own tests.
#[path = "../src/sim/tests/common/mod.rs"]
mod common;

use common::full_scenario;
use rocket_sim::controls::{error_message, owner, shown_problem, ControlId, Field};
use rocket_sim::edits;
use rocket_sim::sim::drag::DragModel;
use rocket_sim::sim::member::{IntegratorMember, MotorMember, RocketMember, StageMember};
use rocket_sim::sim::shape::RocketShape;
use rocket_sim::sim::{
    simulate_scenario, Integrator, Member, MotorSpec, Problem, Scenario, ScenarioError, Stage,
    Units,
};
use std::collections::BTreeSet;

/// The variant of a problem, by name. The match is exhaustive on purpose: a new kind of error
/// does not compile until it is named here, and then the table below must cover it.
fn variant(problem: &Problem) -> &'static str {
    match problem {
        Problem::OutOfRange { .. } => "OutOfRange",
        Problem::NoBurnRate => "NoBurnRate",
        Problem::CarriesTooMuch { .. } => "CarriesTooMuch",
        Problem::FirstStageDelay { .. } => "FirstStageDelay",
        Problem::StageCount { .. } => "StageCount",
        Problem::UnsupportedVersion { .. } => "UnsupportedVersion",
        Problem::UnknownMotor { .. } => "UnknownMotor",
        Problem::Eng(_) => "Eng",
        Problem::NoMotorInFile { .. } => "NoMotorInFile",
        Problem::EmptyTable => "EmptyTable",
        Problem::TooManyPoints { .. } => "TooManyPoints",
        Problem::PointOutOfRange { .. } => "PointOutOfRange",
        Problem::NotIncreasing { .. } => "NotIncreasing",
        Problem::TooManySteps { .. } => "TooManySteps",
        Problem::TooLong { .. } => "TooLong",
        Problem::Diverged { .. } => "Diverged",
        Problem::Unstable { .. } => "Unstable",
        Problem::TooManyPinned { .. } => "TooManyPinned",
        Problem::NestedPinned => "NestedPinned",
        Problem::SwingsTooFast { .. } => "SwingsTooFast",
        Problem::FinCount { .. } => "FinCount",
        Problem::NoseTooLong { .. } => "NoseTooLong",
        Problem::FinsOnNose { .. } => "FinsOnNose",
        Problem::FinsPastBody { .. } => "FinsPastBody",
        Problem::CgOutsideBody { .. } => "CgOutsideBody",
        Problem::ShapeNeedsArea => "ShapeNeedsArea",
        Problem::ShapeOneStage { .. } => "ShapeOneStage",
    }
}

/// Every variant but `Diverged`: a guard behind the stability check (`Unstable`), which
/// refuses every unstable step found here first (without that check the same stiff
/// rocket would diverge).
const VARIANTS: usize = 26;

/// One case: what is broken, the control changed last, and the control that must show it.
struct Case {
    what: &'static str,
    edit: fn(&mut Scenario),
    last_changed: Option<ControlId>,
    member: Member,
    shown_at: Option<ControlId>,
}

fn stage_motor(scenario: &mut Scenario, index: usize) -> &mut MotorSpec {
    &mut scenario.stages[index].motor
}

fn eng(text: &str, motor: Option<&str>) -> MotorSpec {
    MotorSpec::Eng { file_text: text.into(), motor: motor.map(String::from) }
}

const TWO_MOTORS: &str =
    "A1 18 70 0 0.01 0.02 X\n0.1 5\n0.5 0\n;\nB2 18 70 0 0.01 0.02 X\n0.1 9\n0.9 0\n";

/// A tiny rocket with a huge drag area: stiff (a drag time constant of a fraction of a
/// millisecond) and slow to come down.
fn stiff(scenario: &mut Scenario) {
    scenario.stages.truncate(1);
    scenario.stages[0] = Stage {
        dry_mass_kg: 1e-4,
        motor: MotorSpec::Constant { thrust_n: 1.0, fuel_mass_kg: 1e-4, burn_rate_kg_s: 1e-5 },
        ignition_delay_s: 0.0,
    };
    (scenario.area_m2, scenario.drag) = (100.0, DragModel::Constant { cd: 5.0 });
    scenario.parachute = None;
}

/// The scenario made physics.md §7's reference rocket, with `edit` made to its shape.
fn shaped(scenario: &mut Scenario, edit: fn(&mut RocketShape)) {
    *scenario = common::scenarios::reference_rocket(0.0);
    edit(scenario.rocket.as_mut().unwrap());
}

fn cases() -> Vec<Case> {
    use MotorMember as M;
    use StageMember as S;
    let stage = Member::Stage;
    let case = |what, edit, last_changed, member, shown_at| Case {
        what,
        edit,
        last_changed,
        member,
        shown_at,
    };
    let field = |f| Some(ControlId::Field(f));
    vec![
        case(
            "thrust",
            |s| Field::Thrust.write(s, -1.0),
            None,
            stage(0, S::Motor(M::Thrust)),
            field(Field::Thrust),
        ),
        case(
            "no burn rate",
            |s| Field::BurnRate.write(s, 0.0),
            None,
            stage(0, S::Motor(M::BurnRate)),
            field(Field::BurnRate),
        ),
        case(
            "upper no burn rate",
            |s| ControlId::StageBurnRate(1).write(s, 0.0),
            None,
            stage(1, S::Motor(M::BurnRate)),
            Some(ControlId::StageBurnRate(1)),
        ),
        case(
            "fuel after the mass",
            |s| Field::FuelMass.write(s, 2000.0),
            field(Field::FuelMass),
            stage(0, S::DryMass),
            field(Field::FuelMass),
        ),
        case(
            "mass after the fuel",
            |s| Field::InitialMass.write(s, 300.0),
            field(Field::InitialMass),
            stage(0, S::DryMass),
            field(Field::InitialMass),
        ),
        case(
            "a file's mass",
            |s| s.stages[0].dry_mass_kg = -5.0,
            None,
            stage(0, S::DryMass),
            field(Field::InitialMass),
        ),
        case(
            "stage added",
            |s| {
                Field::InitialMass.write(s, 650.05);
                edits::add_stage(s);
            },
            Some(ControlId::Stages),
            stage(0, S::DryMass),
            Some(ControlId::Stages),
        ),
        case(
            "an upper stage's mass is no relation",
            |s| Field::InitialMass.write(s, 300.0),
            Some(ControlId::StageDryMass(1)),
            stage(0, S::DryMass),
            field(Field::InitialMass),
        ),
        case(
            "fuel where there is no burn rate",
            |s| {
                Field::FuelMass.write(s, 0.0);
                Field::BurnRate.write(s, 0.0);
                Field::FuelMass.write(s, 100.0);
            },
            field(Field::FuelMass),
            stage(0, S::Motor(M::BurnRate)),
            field(Field::FuelMass),
        ),
        case(
            "first delay",
            |s| s.stages[0].ignition_delay_s = 2.0,
            None,
            stage(0, S::IgnitionDelay),
            None,
        ),
        case(
            "four stages",
            |s| s.stages = vec![s.stages[0].clone(); 4],
            Some(ControlId::Stages),
            Member::Stages,
            Some(ControlId::Stages),
        ),
        case("version", |s| s.version = 2, None, Member::Version, None),
        case(
            "unknown motor",
            |s| *stage_motor(s, 0) = MotorSpec::Builtin { name: "Z9".into() },
            None,
            stage(0, S::Motor(M::Name)),
            Some(ControlId::Motor(0)),
        ),
        case(
            "bad eng",
            |s| *stage_motor(s, 1) = eng("A1 18 70 0 0.01 0.02 X\n0.1 five\n", None),
            None,
            stage(1, S::Motor(M::FileText)),
            Some(ControlId::Motor(1)),
        ),
        case(
            "no such motor",
            |s| *stage_motor(s, 0) = eng(TWO_MOTORS, Some("C3")),
            None,
            stage(0, S::Motor(M::FileMotor)),
            Some(ControlId::Motor(0)),
        ),
        case(
            "a table too long",
            |s| {
                s.drag = DragModel::MachTable {
                    points: (0..1001).map(|i| (f64::from(i) * 0.01, 0.3)).collect(),
                }
            },
            None,
            Member::Drag(rocket_sim::sim::member::DragMember::Points),
            Some(ControlId::Drag),
        ),
        case(
            "empty table",
            |s| s.drag = DragModel::MachTable { points: vec![] },
            None,
            Member::Drag(rocket_sim::sim::member::DragMember::Points),
            Some(ControlId::Drag),
        ),
        case(
            "table point",
            |s| s.drag = DragModel::MachTable { points: vec![(0.0, 0.2), (1.0, 50.0)] },
            None,
            Member::Drag(rocket_sim::sim::member::DragMember::Point(1)),
            Some(ControlId::Drag),
        ),
        case(
            "table order",
            |s| s.drag = DragModel::MachTable { points: vec![(1.0, 0.2), (0.5, 0.3)] },
            None,
            Member::Drag(rocket_sim::sim::member::DragMember::Point(1)),
            Some(ControlId::Drag),
        ),
        case(
            "step budget",
            |s| Field::TimeStep.write(s, 2e-6),
            None,
            Member::Integrator(IntegratorMember::TimeStep),
            field(Field::TimeStep),
        ),
        case(
            "adaptive budget",
            |s| {
                stiff(s);
                s.integrator.method = Integrator::Dopri5
            },
            None,
            Member::Integrator(IntegratorMember::RelativeTolerance),
            Some(ControlId::RelativeTolerance),
        ),
        case("six pinned flights", |s| s.pinned = vec![s.to_pin(); 6], None, Member::Pinned, None),
        case(
            "a pinned flight with its own",
            |s| {
                let mut nested = s.to_pin();
                nested.pinned.push(s.to_pin());
                s.pinned = vec![s.to_pin(), nested];
            },
            None,
            Member::PinnedFlight(1),
            None,
        ),
        case(
            "fin count",
            |s| shaped(s, |r| r.fins.count = 2),
            None,
            Member::Rocket(RocketMember::FinCount),
            Some(ControlId::Shape(RocketMember::FinCount)),
        ),
        case(
            "nose past the end",
            |s| shaped(s, |r| r.nose.length_m = 3.0),
            None,
            Member::Rocket(RocketMember::NoseLength),
            Some(ControlId::Shape(RocketMember::NoseLength)),
        ),
        case(
            "fins on the nose",
            |s| shaped(s, |r| r.fins.position_m = 0.1),
            None,
            Member::Rocket(RocketMember::FinPosition),
            Some(ControlId::Shape(RocketMember::FinPosition)),
        ),
        case(
            "fins past the end",
            |s| shaped(s, |r| r.fins.root_chord_m = 1.0),
            None,
            Member::Rocket(RocketMember::FinPosition),
            Some(ControlId::Shape(RocketMember::FinPosition)),
        ),
        case(
            "CG outside the body",
            |s| shaped(s, |r| r.cg_m = 2.6),
            None,
            Member::Rocket(RocketMember::Cg),
            Some(ControlId::Shape(RocketMember::Cg)),
        ),
        case(
            "shape without a cross-section",
            |s| {
                shaped(s, |_| {});
                s.area_m2 = 0.0;
            },
            None,
            Member::Area,
            field(Field::Area),
        ),
        case(
            "shape on two stages",
            |s| {
                shaped(s, |_| {});
                s.stages.push(s.stages[0].clone());
                s.stages[1].ignition_delay_s = 1.0;
            },
            None,
            Member::Stages,
            Some(ControlId::Stages),
        ),
        case(
            "swing too fast for the step",
            |s| {
                shaped(s, |_| {});
                s.wind.speed_m_s = 5.0;
                (s.integrator.method, s.integrator.dt_s) = (Integrator::Rk4, 0.2);
            },
            None,
            Member::Integrator(IntegratorMember::TimeStep),
            field(Field::TimeStep),
        ),
        case(
            "unstable step",
            |s| {
                stiff(s);
                s.integrator.dt_s = 1.0
            },
            None,
            Member::Integrator(IntegratorMember::TimeStep),
            field(Field::TimeStep),
        ),
    ]
}

/// The error of `scenario`: its validation's, or its flight's.
fn error_of(scenario: &Scenario) -> Option<ScenarioError> {
    simulate_scenario(scenario).err()
}

#[test]
fn every_problem_the_core_returns_reaches_its_members_control() {
    let mut seen = BTreeSet::new();
    for case in cases() {
        let mut scenario = full_scenario();
        (case.edit)(&mut scenario);
        let Some(error) = error_of(&scenario) else {
            panic!("{}: flew", case.what);
        };
        assert_eq!(error.member, case.member, "{}: {error}", case.what);
        assert_eq!(owner(&error, case.last_changed), case.shown_at, "{}: {error}", case.what);
        seen.insert(variant(&error.problem));
    }
    assert_eq!(seen.len(), VARIANTS, "covered only {seen:?}");
}

/// Every number control of the page.
fn number_controls() -> Vec<ControlId> {
    let mut controls: Vec<ControlId> = Field::ALL.map(ControlId::Field).to_vec();
    controls.extend([
        ControlId::StageDryMass(1),
        ControlId::StageDelay(1),
        ControlId::StageThrust(1),
        ControlId::StageFuel(1),
        ControlId::StageBurnRate(1),
        ControlId::ChuteCd,
        ControlId::ChuteDiameter,
        ControlId::ChuteDeploy,
        ControlId::RelativeTolerance,
        ControlId::AbsoluteTolerance,
    ]);
    controls
}

#[test]
fn every_number_control_owns_the_errors_of_the_values_it_writes() {
    let scenario = full_scenario();
    assert!(scenario.validate().is_ok());
    for control in number_controls() {
        let current =
            control.read(&scenario).unwrap_or_else(|| panic!("{control:?} reads nothing"));
        for value in [-1.0, 1e9, f64::NAN] {
            let mut changed = scenario.clone();
            control.write(&mut changed, value);
            let what = format!("{control:?} = {value}");
            assert_eq!(
                changed.validate().map_err(|e| owner(&e, Some(control))).err(),
                Some(Some(control)),
                "{what}: {:?}",
                changed.validate()
            );
        }
        let mut same = scenario.clone();
        control.write(&mut same, current);
        assert_eq!(control.read(&same), Some(current), "{control:?} reads back");
    }
}

#[test]
fn the_initial_mass_shows_its_range_in_its_own_terms() {
    let mut scenario = full_scenario();
    Field::InitialMass.write(&mut scenario, 2e7);
    let error = scenario.validate().unwrap_err();
    let control = owner(&error, Some(ControlId::Field(Field::InitialMass))).unwrap();
    let message = shown_problem(&error, control, &scenario).to_string();
    assert_eq!(message, "must be between 650 and 10 000 650 kg, not 20 000 000 kg");
}

#[test]
fn out_of_range_messages_are_in_the_pages_units() {
    let mut scenario = Scenario { units: Units::UsCustomary, ..Scenario::default() };
    Field::Thrust.write(&mut scenario, 1e9);
    let error = error_of(&scenario).expect("a thrust of 1e9 N is refused");
    let shown = shown_problem(&error, ControlId::Field(Field::Thrust), &scenario).to_string();
    // 100 000 000 N and 1e9 N in pounds-force.
    let max = rocket_sim::sim::format_number(1e8 / 4.448_221_615_260_5);
    let typed = rocket_sim::sim::format_number(1e9 / 4.448_221_615_260_5);
    assert_eq!(shown, format!("must be between 0 and {max} lbf, not {typed} lbf"));
    // The initial mass: shifted by what the stage carries, then in pounds.
    let mut heavy = Scenario { units: Units::UsCustomary, ..Scenario::default() };
    Field::InitialMass.write(&mut heavy, 2e7);
    let error = error_of(&heavy).expect("20 000 t is refused");
    let shown = shown_problem(&error, ControlId::Field(Field::InitialMass), &heavy).to_string();
    let typed = rocket_sim::sim::format_number(2e7 / 0.453_592_37);
    assert!(shown.ends_with(&format!("not {typed} lb")), "{shown}");
    // SI stays as it was.
    Field::Thrust.write(&mut scenario, 1e9);
    scenario.units = Units::Si;
    let error = error_of(&scenario).unwrap();
    let shown = shown_problem(&error, ControlId::Field(Field::Thrust), &scenario).to_string();
    assert_eq!(shown, "must be between 0 and 100 000 000 N, not 1 000 000 000 N");
}

#[test]
fn a_message_away_from_its_control_names_the_control_not_the_member() {
    let mut scenario = Scenario::default();
    Field::TimeStep.write(&mut scenario, 20.0);
    let error = error_of(&scenario).expect("a step of 20 s is refused");
    assert_eq!(error.to_string(), "integrator.dt_s: must be between 0.000 001 and 10 s, not 20 s");
    assert_eq!(
        error_message(&error, None, &scenario, scenario.units),
        "Time step: must be between 0.000 001 and 10 s, not 20 s"
    );
    // A relation between two inputs is named where the user changed it.
    let mut heavy = Scenario::default();
    Field::FuelMass.write(&mut heavy, 2e7);
    let error = error_of(&heavy).expect("20 000 t of fuel is refused");
    let fuel = error_message(&error, Some(ControlId::Field(Field::FuelMass)), &heavy, heavy.units);
    assert!(fuel.starts_with("Fuel mass: "), "{fuel}");
    // A member no control sets is all there is to name.
    let mut lit_late = Scenario::default();
    lit_late.stages[0].ignition_delay_s = 1.0;
    let error = error_of(&lit_late).expect("a first stage lit late is refused");
    assert_eq!(error_message(&error, None, &lit_late, lit_late.units), error.to_string());
}

/// Every number control of the rocket's shape owns the errors of the values it writes, and
/// reads back what it wrote.
#[test]
fn every_shape_control_owns_the_errors_of_the_values_it_writes() {
    let scenario = common::scenarios::reference_rocket(0.0);
    let members = [
        RocketMember::Length,
        RocketMember::NoseLength,
        RocketMember::RootChord,
        RocketMember::TipChord,
        RocketMember::Span,
        RocketMember::Sweep,
        RocketMember::FinPosition,
        RocketMember::Cg,
        RocketMember::CgBurnout,
        RocketMember::Inertia,
        RocketMember::InertiaBurnout,
    ];
    for control in members.map(ControlId::Shape) {
        let current =
            control.read(&scenario).unwrap_or_else(|| panic!("{control:?} reads nothing"));
        for value in [-1.0, 1e12, f64::NAN] {
            let mut changed = scenario.clone();
            control.write(&mut changed, value);
            let owned = changed.validate().map_err(|e| owner(&e, Some(control))).err();
            assert_eq!(
                owned,
                Some(Some(control)),
                "{control:?} = {value}: {:?}",
                changed.validate()
            );
        }
        let mut same = scenario.clone();
        control.write(&mut same, current);
        assert_eq!(control.read(&same), Some(current), "{control:?} reads back");
    }
}
