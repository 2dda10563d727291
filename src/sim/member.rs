//! Typed paths to the members of a [`Scenario`](crate::Scenario): an error says which value it
//! is about as data (`Member::Stage(1, StageMember::DryMass)`), never as text to be matched.
//! [`Member`]'s `Display` is the JSON path of the member (`stages[1].dry_mass_kg`), as the
//! command line prints it and `docs/scenario-format.md` names it.

use std::fmt;

/// A member of a scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Member {
    /// `version`.
    Version,
    /// `stages`, the list itself (how many there are).
    Stages,
    /// A member of stage `index` (0 = the first, bottom stage).
    Stage(usize, StageMember),
    /// `area_m2`.
    Area,
    /// A member of `drag`.
    Drag(DragMember),
    /// A member of `parachute`.
    Parachute(ParachuteMember),
    /// A member of `launch`.
    Launch(LaunchMember),
    /// A member of `wind`.
    Wind(WindMember),
    /// A member of `integrator`.
    Integrator(IntegratorMember),
    /// A member of `rocket`, the rocket's shape.
    Rocket(RocketMember),
    /// `pinned`, the list itself (how many there are).
    Pinned,
    /// Pinned flight `index` (from 0) as a whole.
    PinnedFlight(usize),
    /// A member of `dispersion`.
    Dispersion(DispersionMember),
}

/// A member of a dispersion's settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DispersionMember {
    /// `thrust_pct`.
    ThrustPct,
    /// `burn_time_pct`.
    BurnTimePct,
    /// `mass_pct`.
    MassPct,
    /// `cd_pct`.
    CdPct,
    /// `chute_cd_pct`.
    ChuteCdPct,
    /// `wind_speed_pct`.
    WindSpeedPct,
    /// `wind_direction_deg`.
    WindDirection,
    /// `tilt_deg`.
    Tilt,
    /// `field_radius_m`.
    FieldRadius,
    /// `flights`.
    Flights,
    /// `target_apogee_m`.
    TargetApogee,
    /// `tolerance_m`.
    Tolerance,
}

/// A member of one stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StageMember {
    /// `dry_mass_kg`.
    DryMass,
    /// `ignition_delay_s`.
    IgnitionDelay,
    /// A member of the stage's `motor`.
    Motor(MotorMember),
}

/// A member of a motor.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MotorMember {
    /// `thrust_n` of a constant motor.
    Thrust,
    /// `fuel_mass_kg` of a constant motor.
    FuelMass,
    /// `burn_rate_kg_s` of a constant motor.
    BurnRate,
    /// `name` of a built-in motor.
    Name,
    /// `file_text` of an `.eng` motor.
    FileText,
    /// `motor` of an `.eng` motor: which motor of the file.
    FileMotor,
}

/// A member of the drag model.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DragMember {
    /// `cd` of a constant drag coefficient.
    Cd,
    /// `points` of a Cd–Mach table, the list itself.
    Points,
    /// Point `index` (from 0) of a Cd–Mach table.
    Point(usize),
}

/// A member of the parachute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParachuteMember {
    /// `cd`.
    Cd,
    /// `diameter_m`.
    Diameter,
    /// `deploy.delay_s` (after apogee or after burnout).
    DeployDelay,
    /// `deploy.altitude_m`.
    DeployAltitude,
}

/// A member of the launch rail.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LaunchMember {
    /// `rail_length_m`.
    RailLength,
    /// `angle_deg`: the tilt from the vertical.
    Angle,
    /// `azimuth_deg`: the bearing it leans towards.
    Azimuth,
}

/// A member of the wind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WindMember {
    /// `speed_m_s`.
    Speed,
    /// `from_deg`.
    From,
    /// `profile.reference_height_m` of a power law.
    ReferenceHeight,
    /// `profile.exponent` of a power law.
    Exponent,
}

/// A member of the rocket's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RocketMember {
    /// `length_m`.
    Length,
    /// `nose.length_m`.
    NoseLength,
    /// `fins.count`.
    FinCount,
    /// `fins.root_chord_m`.
    RootChord,
    /// `fins.tip_chord_m`.
    TipChord,
    /// `fins.span_m`.
    Span,
    /// `fins.sweep_m`.
    Sweep,
    /// `fins.position_m`.
    FinPosition,
    /// `cg_m`.
    Cg,
    /// `cg_burnout_m`.
    CgBurnout,
    /// `inertia_kg_m2`.
    Inertia,
    /// `inertia_burnout_kg_m2`.
    InertiaBurnout,
}

/// A member of the integrator settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum IntegratorMember {
    /// `dt_s`: the time step, or the adaptive method's output interval.
    TimeStep,
    /// `rtol`.
    RelativeTolerance,
    /// `atol`.
    AbsoluteTolerance,
}

impl fmt::Display for Member {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Member::Version => f.write_str("version"),
            Member::Stages => f.write_str("stages"),
            Member::Stage(index, member) => write!(f, "stages[{index}].{member}"),
            Member::Area => f.write_str("area_m2"),
            Member::Drag(member) => write!(f, "drag.{member}"),
            Member::Parachute(member) => write!(f, "parachute.{member}"),
            Member::Launch(member) => write!(f, "launch.{member}"),
            Member::Wind(member) => write!(f, "wind.{member}"),
            Member::Integrator(member) => write!(f, "integrator.{member}"),
            Member::Rocket(member) => write!(f, "rocket.{member}"),
            Member::Pinned => f.write_str("pinned"),
            Member::PinnedFlight(index) => write!(f, "pinned[{index}]"),
            Member::Dispersion(member) => write!(f, "dispersion.{member}"),
        }
    }
}

impl fmt::Display for LaunchMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LaunchMember::RailLength => "rail_length_m",
            LaunchMember::Angle => "angle_deg",
            LaunchMember::Azimuth => "azimuth_deg",
        })
    }
}

impl fmt::Display for RocketMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RocketMember::Length => "length_m",
            RocketMember::NoseLength => "nose.length_m",
            RocketMember::FinCount => "fins.count",
            RocketMember::RootChord => "fins.root_chord_m",
            RocketMember::TipChord => "fins.tip_chord_m",
            RocketMember::Span => "fins.span_m",
            RocketMember::Sweep => "fins.sweep_m",
            RocketMember::FinPosition => "fins.position_m",
            RocketMember::Cg => "cg_m",
            RocketMember::CgBurnout => "cg_burnout_m",
            RocketMember::Inertia => "inertia_kg_m2",
            RocketMember::InertiaBurnout => "inertia_burnout_kg_m2",
        })
    }
}

impl fmt::Display for WindMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            WindMember::Speed => "speed_m_s",
            WindMember::From => "from_deg",
            WindMember::ReferenceHeight => "profile.reference_height_m",
            WindMember::Exponent => "profile.exponent",
        })
    }
}

impl fmt::Display for DispersionMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            DispersionMember::ThrustPct => "thrust_pct",
            DispersionMember::BurnTimePct => "burn_time_pct",
            DispersionMember::MassPct => "mass_pct",
            DispersionMember::CdPct => "cd_pct",
            DispersionMember::ChuteCdPct => "chute_cd_pct",
            DispersionMember::WindSpeedPct => "wind_speed_pct",
            DispersionMember::WindDirection => "wind_direction_deg",
            DispersionMember::Tilt => "tilt_deg",
            DispersionMember::FieldRadius => "field_radius_m",
            DispersionMember::Flights => "flights",
            DispersionMember::TargetApogee => "target_apogee_m",
            DispersionMember::Tolerance => "tolerance_m",
        })
    }
}

impl fmt::Display for StageMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StageMember::DryMass => f.write_str("dry_mass_kg"),
            StageMember::IgnitionDelay => f.write_str("ignition_delay_s"),
            StageMember::Motor(member) => write!(f, "motor.{member}"),
        }
    }
}

impl fmt::Display for MotorMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MotorMember::Thrust => "thrust_n",
            MotorMember::FuelMass => "fuel_mass_kg",
            MotorMember::BurnRate => "burn_rate_kg_s",
            MotorMember::Name => "name",
            MotorMember::FileText => "file_text",
            MotorMember::FileMotor => "motor",
        })
    }
}

impl fmt::Display for DragMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DragMember::Cd => f.write_str("cd"),
            DragMember::Points => f.write_str("points"),
            DragMember::Point(index) => write!(f, "points[{index}]"),
        }
    }
}

impl fmt::Display for ParachuteMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ParachuteMember::Cd => "cd",
            ParachuteMember::Diameter => "diameter_m",
            ParachuteMember::DeployDelay => "deploy.delay_s",
            ParachuteMember::DeployAltitude => "deploy.altitude_m",
        })
    }
}

impl fmt::Display for IntegratorMember {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            IntegratorMember::TimeStep => "dt_s",
            IntegratorMember::RelativeTolerance => "rtol",
            IntegratorMember::AbsoluteTolerance => "atol",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn members_print_as_their_json_paths() {
        let cases = [
            (Member::Version, "version"),
            (Member::Stage(1, StageMember::DryMass), "stages[1].dry_mass_kg"),
            (Member::Stage(0, StageMember::Motor(MotorMember::FileMotor)), "stages[0].motor.motor"),
            (Member::Drag(DragMember::Point(3)), "drag.points[3]"),
            (Member::Parachute(ParachuteMember::DeployDelay), "parachute.deploy.delay_s"),
            (Member::Integrator(IntegratorMember::RelativeTolerance), "integrator.rtol"),
            (Member::PinnedFlight(2), "pinned[2]"),
            (Member::Launch(LaunchMember::Angle), "launch.angle_deg"),
            (Member::Wind(WindMember::Exponent), "wind.profile.exponent"),
            (Member::Rocket(RocketMember::Span), "rocket.fins.span_m"),
            (Member::Rocket(RocketMember::NoseLength), "rocket.nose.length_m"),
        ];
        for (member, path) in cases {
            assert_eq!(member.to_string(), path);
        }
    }
}
