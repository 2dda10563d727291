//! The one error type of the core: which member of the scenario is at fault, as a typed
//! [`Member`], and what is wrong with it, as a [`Problem`] that carries the values needed to
//! fix it. Every message is written once, here; the command line prints
//! `member: problem`, the page shows the problem beside the control that owns the member.

use crate::dopri5::StepError;
use crate::format::{format_duration, format_number};
use crate::limits::Range;
use crate::member::Member;
use crate::motor::{builtin_motors, EngError};
use crate::scenario::{MAX_PINNED, MAX_STAGES, SCENARIO_VERSION};
use std::fmt;
use thiserror::Error;

/// Why a scenario cannot be simulated: `member` is the value to change, `problem` says how.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("{member}: {problem}")]
pub struct ScenarioError {
    /// The member at fault.
    pub member: Member,
    /// What is wrong with it, and what is accepted.
    pub problem: Problem,
}

impl ScenarioError {
    /// An error about `member`.
    pub fn new(member: Member, problem: Problem) -> ScenarioError {
        ScenarioError { member, problem }
    }
}

/// What the fuel, motor and stages a stage carries are, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Carried {
    /// A constant motor's fuel.
    Fuel,
    /// A thrust-curve motor (propellant and case).
    Motor,
    /// Fuel and the stages above.
    FuelAndStages,
    /// A motor and the stages above.
    MotorAndStages,
}

impl fmt::Display for Carried {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Carried::Fuel => "fuel",
            Carried::Motor => "loaded motor",
            Carried::FuelAndStages => "fuel and upper stages",
            Carried::MotorAndStages => "motor and upper stages",
        })
    }
}

/// What is wrong with a member.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum Problem {
    /// A number outside the member's accepted range (or NaN).
    #[error("must be {range}, not {}", range.with_unit(*value))]
    OutOfRange {
        /// The value given.
        value: f64,
        /// What is accepted.
        range: Range,
    },
    /// Fuel that never burns would give thrust for ever.
    #[error("must be more than 0 kg/s when there is fuel to burn")]
    NoBurnRate,
    /// The first stage's dry mass, liftoff mass less what it carries, is too small: the
    /// liftoff mass is not more than the fuel, motor and upper stages it includes.
    #[error(
        "leaves {} kg for the rocket's structure: its liftoff mass, {} kg, must be at least {} kg more than the {} kg of {carried} it includes",
        format_number(*dry_mass_kg), format_number(dry_mass_kg + carried_kg),
        format_number(crate::limits::DRY_MASS.min), format_number(*carried_kg)
    )]
    CarriesTooMuch {
        /// The dry mass left, kg.
        dry_mass_kg: f64,
        /// Mass of the fuel or motor and the upper stages, kg.
        carried_kg: f64,
        /// What that is.
        carried: Carried,
    },
    /// The first stage ignites at t = 0.
    #[error("must be 0 s, not {} s: the first stage ignites at t = 0", format_number(*delay_s))]
    FirstStageDelay {
        /// The delay given, s.
        delay_s: f64,
    },
    /// Too few or too many stages.
    #[error("must hold 1 to {MAX_STAGES} stages, not {found}")]
    StageCount {
        /// Stages given.
        found: usize,
    },
    /// More pinned flights than a chart can tell apart.
    #[error("must hold at most {MAX_PINNED} flights, not {found}")]
    TooManyPinned {
        /// Pinned flights given.
        found: usize,
    },
    /// A pinned flight with pinned flights of its own.
    #[error("holds pinned flights of its own: a pinned flight is one flight")]
    NestedPinned,
    /// A file of another format version.
    #[error("must be {SCENARIO_VERSION}, the scenario version this program reads, not {found}")]
    UnsupportedVersion {
        /// The version found.
        found: u32,
    },
    /// No built-in motor has this name.
    #[error(
        "no built-in motor is called \u{201c}{name}\u{201d}; the built-in motors are {}",
        builtin_names()
    )]
    UnknownMotor {
        /// The name given.
        name: String,
    },
    /// The `.eng` text cannot be read.
    #[error("{0}")]
    Eng(EngError),
    /// The `.eng` file has no motor of the chosen name.
    #[error("the file has no motor called \u{201c}{name}\u{201d}; it has {}", available.join(", "))]
    NoMotorInFile {
        /// The name given.
        name: String,
        /// The names of the file's motors.
        available: Vec<String>,
    },
    /// A Cd–Mach table without points.
    #[error("a Cd\u{2013}Mach table needs at least one (Mach, Cd) point")]
    EmptyTable,
    /// A Cd–Mach table with more points than any real one.
    #[error("must hold at most {} (Mach, Cd) points, not {}", format_number(crate::limits::MAX_TABLE_POINTS as f64), format_number(*found as f64))]
    TooManyPoints {
        /// Points given.
        found: usize,
    },
    /// A Cd–Mach point outside the accepted ranges.
    #[error("{}", point_problem(*mach, *cd))]
    PointOutOfRange {
        /// Mach number given.
        mach: f64,
        /// Cd given.
        cd: f64,
    },
    /// Mach numbers of a table that do not increase.
    #[error("Mach numbers must increase: Mach {} follows Mach {}", format_number(*mach), format_number(*previous))]
    NotIncreasing {
        /// This point's Mach number.
        mach: f64,
        /// The previous point's.
        previous: f64,
    },
    /// The flight needs more integration steps or samples than one simulation may take.
    #[error("time step {} s is too small: this flight needs more than {} steps (stopped at t = {} s); use a larger time step", format_number(*dt_s), format_number(*steps as f64), format_number(*stopped_at_s))]
    TooManySteps {
        /// Time step (or output interval) given, s.
        dt_s: f64,
        /// Simulated time reached when the budget ran out, s.
        stopped_at_s: f64,
        /// The budget: [`crate::MAX_STEPS`], or its share for a flight off the vertical.
        steps: usize,
    },
    /// The adaptive integrator needs more steps than one simulation may take.
    #[error("this flight needs more than {} adaptive steps, tried ones included (stopped at t = {} s): it is too long or too stiff; use less drag area, more mass or a looser tolerance", format_number(*attempts as f64), format_number(*stopped_at_s))]
    TooLong {
        /// Simulated time reached when the budget ran out, s.
        stopped_at_s: f64,
        /// The budget: [`crate::MAX_ADAPTIVE_ATTEMPTS`], or its share for a flight off the vertical.
        attempts: usize,
    },
    /// The fixed step is beyond the method's stability limit for the drag: each step would
    /// overcorrect the speed, and the integration oscillate or blow up.
    #[error("the time step {} is too large for this rocket: at t = {} s drag changes its speed in about {}; use a step below {}, or Dormand–Prince", format_duration(*dt_s), format_number(*at_s), format_duration(*drag_time_s), format_duration(*largest_step_s))]
    Unstable {
        /// The time step given, s.
        dt_s: f64,
        /// Simulated time of the first unstable step's end, s.
        at_s: f64,
        /// The drag's time constant there, 1/|∂a/∂v| = m / (ρ Cd A |v|), s.
        drag_time_s: f64,
        /// A step that is stable there, with a margin, s.
        largest_step_s: f64,
    },
    /// A fixed step too long for the rocket's swing about its centre of gravity: each step
    /// would overcorrect the angle of attack, and the rocket tumble in the numbers alone.
    #[error("the time step {} is too large for this rocket's fins: at t = {} s it swings into the wind and back in about {}; use a step below {}, or Dormand\u{2013}Prince", format_duration(*dt_s), format_number(*at_s), format_duration(*period_s), format_duration(*largest_step_s))]
    SwingsTooFast {
        /// The time step given, s.
        dt_s: f64,
        /// Simulated time of the first such step's end, s.
        at_s: f64,
        /// The period of its swing there, 2π/√k (k the restoring moment per radian over the
        /// inertia), s.
        period_s: f64,
        /// A step that is stable there, with a margin, s.
        largest_step_s: f64,
    },
    /// A fin count that is neither none nor three to eight.
    #[error("must be 0, or 3 to 8 fins, not {found}: one or two fins cannot steer a rocket in every direction")]
    FinCount {
        /// The count given.
        found: u32,
    },
    /// A nose as long as the body or longer.
    #[error("must be less than the rocket's length, {} m, not {} m", format_number(*length_m), format_number(*nose_m))]
    NoseTooLong {
        /// The nose's length given, m.
        nose_m: f64,
        /// The rocket's length, m.
        length_m: f64,
    },
    /// Fins that start on the nose.
    #[error("must put the fins behind the nose, at least {} m from the tip, not {} m", format_number(*nose_m), format_number(*position_m))]
    FinsOnNose {
        /// The fins' position given, m.
        position_m: f64,
        /// The nose's length, m.
        nose_m: f64,
    },
    /// Fins whose root runs past the body's end.
    #[error("puts the fins' root from {} to {} m, past the rocket's end at {} m", format_number(*position_m), format_number(*end_m), format_number(*length_m))]
    FinsPastBody {
        /// The fins' position, m.
        position_m: f64,
        /// Where their root ends, m.
        end_m: f64,
        /// The rocket's length, m.
        length_m: f64,
    },
    /// A centre of gravity outside the body.
    #[error("must be within the rocket, between 0 and {} m from the nose tip, not {} m", format_number(*length_m), format_number(*cg_m))]
    CgOutsideBody {
        /// The CG given, m.
        cg_m: f64,
        /// The rocket's length, m.
        length_m: f64,
    },
    /// A shape on a body without a cross-section.
    #[error("must be more than 0 m\u{b2} for a rocket with a shape: its diameter sets how much its fins and nose lift")]
    ShapeNeedsArea,
    /// A shape on a stack of stages.
    #[error("must hold one stage for a rocket with a shape, not {found}: the shape of a stack that drops its stages is not modelled")]
    ShapeOneStage {
        /// Stages given.
        found: usize,
    },
    /// The integration became unstable or could not meet its tolerance.
    #[error("the flight could not be integrated past t = {} s ({reason}); use a smaller time step, a higher-order method, or a looser tolerance", format_number(*at_s))]
    Diverged {
        /// Simulated time at which integration failed, s.
        at_s: f64,
        /// What went wrong.
        reason: Divergence,
    },
}

/// Why an integration could not go on: what [`Problem::Diverged`] says went wrong.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum Divergence {
    /// The adaptive method could not take a step.
    #[error(transparent)]
    Step(#[from] StepError),
    /// A state value became infinite or not a number.
    #[error("a value became infinite")]
    NotFinite,
    /// Only an unstable integration reaches the ground moving up.
    #[error("it reached the ground moving upward")]
    LandedMovingUp,
    /// From above the pad, a flight turns over at an apogee before it comes down.
    #[error("it came down without turning over at an apogee")]
    NoApogee,
    /// Without thrust, a second apogee means the velocity oscillates from step to step.
    #[error("the velocity oscillates from step to step")]
    Oscillates,
    /// Every state was finite, yet a figure formed from one is not (v² overflowing where v
    /// does not).
    #[error("a figure of its summary is not finite")]
    SummaryNotFinite,
}

impl Problem {
    /// `value` checked against `range`.
    pub fn check(value: f64, range: Range) -> Result<(), Problem> {
        if range.contains(value) {
            Ok(())
        } else {
            Err(Problem::OutOfRange { value, range })
        }
    }

    /// Whether the problem shows only while flying (the step budget, an unstable
    /// integration), as opposed to a value that validation refuses.
    pub fn arises_in_flight(&self) -> bool {
        matches!(
            self,
            Problem::TooManySteps { .. }
                | Problem::TooLong { .. }
                | Problem::Diverged { .. }
                | Problem::Unstable { .. }
                | Problem::SwingsTooFast { .. }
        )
    }

    /// This problem at `member`.
    pub fn at(self, member: Member) -> ScenarioError {
        ScenarioError::new(member, self)
    }
}

/// Which of a Cd–Mach point's two numbers is wrong, with its value and what is accepted.
fn point_problem(mach: f64, cd: f64) -> String {
    use crate::limits::{DRAG_COEFFICIENT, MACH};
    if MACH.contains(mach) {
        format!(
            "its Cd must be {DRAG_COEFFICIENT}, not {} (at Mach {})",
            format_number(cd),
            format_number(mach)
        )
    } else {
        format!("its Mach number must be {MACH}, not {}", format_number(mach))
    }
}

fn builtin_names() -> String {
    builtin_motors().iter().map(|m| m.name.as_str()).collect::<Vec<_>>().join(", ")
}

/// `value` checked against `range`, as an error about `member`.
pub fn check(member: Member, value: f64, range: Range) -> Result<(), ScenarioError> {
    Problem::check(value, range).map_err(|problem| problem.at(member))
}
