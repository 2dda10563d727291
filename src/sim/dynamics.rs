//! Forces and equations of motion, one set per flight phase.
//!
//! Newton's second law for a body of varying mass under thrust T, weight m·g and quadratic
//! drag D = ½ ρ v² (Cd A + Cd_p A_p) directed against the velocity (Anderson, *Fundamentals
//! of Aerodynamics*, 5th ed., §1.5; NASA Glenn, "Rocket Thrust Equation" and "Drag
//! Equation"). Phases change only at located events, never inside these equations.

use crate::atmosphere::{Air, AtmosphereModel};
use crate::drag::{self, DragModel};
use crate::flight::{Compared, Sample, Track};
use crate::gravity::GravityModel;
use crate::launch::{Rail, WindField};
use crate::laws::{AnyLaws, DragLaw, Laws, MotorLaw, ReportLaws};
use crate::ode::System;
use crate::scenario::Scenario;
use crate::state::{Rate, State};
use crate::vehicle::{Propulsion, Vehicle};

/// The active stage's motor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum MotorPhase {
    /// Burning since `ignited_s`.
    Burning { ignited_s: f64 },
    /// Burnt out at `burnout_s`.
    Spent { burnout_s: f64 },
}

/// What the rocket is doing between two events.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Phase {
    /// Held by the pad: thrust has not yet exceeded weight.
    pub held: bool,
    /// Index of the lowest stage still attached.
    pub stage: usize,
    /// Its motor.
    pub motor: MotorPhase,
    /// Whether the parachute is open.
    pub chute_open: bool,
    /// On the launch rail (after liftoff, until it leaves the rail's end).
    pub on_rail: bool,
    /// Mass of the attached stages other than the active motor, kg (fixed within a phase).
    pub carried_mass_kg: f64,
    /// Cd·A of rocket and open parachute, m², when it does not depend on Mach (constant
    /// Cd): computed once per phase instead of at every evaluation.
    pub fixed_drag_area_m2: Option<f64>,
}

/// Forces and flow quantities at one instant, for samples.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Forces {
    pub mass_kg: f64,
    pub thrust_n: f64,
    pub drag_n: f64,
    pub air: Air,
    pub acceleration_m_s2: f64,
}

/// The vehicle in its environment.
#[derive(Clone, Debug)]
pub(crate) struct Model {
    pub vehicle: Vehicle,
    pub atmosphere: AtmosphereModel,
    pub gravity: GravityModel,
    /// The launch rail.
    pub rail: Rail,
    /// The wind.
    pub wind: WindField,
    /// Whether the flight stays over the pad (a vertical rail in still air) and the rocket has
    /// no shape: it is then the vertical model's.
    pub vertical: bool,
}

impl Model {
    /// The model of `scenario`'s flight with its resolved `vehicle`.
    pub fn new(vehicle: Vehicle, scenario: &Scenario) -> Model {
        Model {
            vehicle,
            atmosphere: scenario.atmosphere,
            gravity: scenario.gravity,
            rail: scenario.launch.rail(),
            wind: scenario.wind.field(),
            vertical: scenario.flies_vertically() && scenario.rocket.is_none(),
        }
    }

    /// What holds the rocket on the pad until the thrust overcomes it: its weight (a vertical
    /// launch), its weight's share along a tilted rail, or, tilted with no rail to guide it,
    /// the weight against the thrust's upward part.
    pub fn pad_hold(&self) -> Compared {
        match self.rail.cos_tilt {
            1.0 => Compared::Weight,
            _ if self.rail.length_m > 0.0 => Compared::WeightAlongRail,
            _ => Compared::UpwardThrust,
        }
    }

    /// The phase at t = 0: the first stage lit, held by the pad, the parachute stowed.
    pub fn on_the_pad(&self) -> Phase {
        self.lit(Phase {
            held: true,
            stage: 0,
            motor: MotorPhase::Burning { ignited_s: 0.0 },
            chute_open: false,
            on_rail: self.rail.length_m > 0.0,
            carried_mass_kg: self.vehicle.stack_mass_kg(0, 0.0),
            fixed_drag_area_m2: None,
        })
    }

    /// The phase after `previous`'s stage is dropped and the next one lit at `t_s`, in the air,
    /// with the parachute as it was.
    pub fn next_stage_lit(&self, previous: &Phase, t_s: f64) -> Phase {
        let stage = previous.stage + 1;
        self.lit(Phase {
            held: false,
            stage,
            motor: MotorPhase::Burning { ignited_s: t_s },
            carried_mass_kg: self.vehicle.stack_mass_kg(stage, 0.0),
            fixed_drag_area_m2: None,
            ..*previous
        })
    }

    /// `phase` with what it caches computed.
    fn lit(&self, mut phase: Phase) -> Phase {
        self.refresh(&mut phase);
        phase
    }

    /// Recomputes what `phase` caches after one of its members changed.
    pub fn refresh(&self, phase: &mut Phase) {
        phase.fixed_drag_area_m2 = match self.vehicle.drag {
            DragModel::Constant { .. } => Some(self.drag_area_m2(phase, 0.0)),
            DragModel::MachTable { .. } => None,
        };
    }

    /// Drag area Cd·A of rocket and open parachute at Mach `mach`, m².
    pub fn drag_area_m2(&self, phase: &Phase, mach: f64) -> f64 {
        let cd = self.vehicle.drag.cd_at(mach);
        drag::drag_area_m2(cd, self.vehicle.area_m2, self.chute_drag_area_m2(phase))
    }

    /// Drag area of the parachute if it is open, else 0, m².
    fn chute_drag_area_m2(&self, phase: &Phase) -> f64 {
        match (&self.vehicle.parachute, phase.chute_open) {
            (Some(chute), true) => chute.drag_area_m2(),
            _ => 0.0,
        }
    }

    /// The equations of motion in `phase`, with everything that is fixed within it looked up
    /// once.
    #[inline(always)]
    pub fn equations(&self, phase: &Phase) -> Equations<AnyLaws<'_>> {
        let propulsion = &self.vehicle.stages[phase.stage].propulsion;
        let motor = match (phase.motor, propulsion) {
            (MotorPhase::Spent { .. }, _) => {
                MotorLaw::Spent { mass_kg: propulsion.spent_mass_kg() }
            }
            (
                MotorPhase::Burning { ignited_s },
                &Propulsion::Constant { thrust_n, fuel_kg, burn_rate_kg_s },
            ) => MotorLaw::Constant { thrust_n, fuel_kg, burn_rate_kg_s, ignited_s },
            (MotorPhase::Burning { ignited_s }, Propulsion::Curve(motor)) => {
                MotorLaw::Curve { motor, ignited_s }
            }
        };
        let drag = match phase.fixed_drag_area_m2 {
            Some(drag_area_m2) => DragLaw::Fixed { drag_area_m2 },
            None => DragLaw::ByMach {
                model: &self.vehicle.drag,
                area_m2: self.vehicle.area_m2,
                chute_m2: self.chute_drag_area_m2(phase),
            },
        };
        let laws = AnyLaws { motor, drag, atmosphere: self.atmosphere, gravity: self.gravity };
        Equations {
            held: phase.held,
            carried_mass_kg: phase.carried_mass_kg,
            cos_tilt: self.rail.cos_tilt,
            pad_hold: self.pad_hold(),
            laws,
        }
    }

    /// Thrust at `t_s`, N.
    pub fn thrust_n(&self, phase: &Phase, t_s: f64) -> f64 {
        self.equations(phase).motor_at(t_s).0
    }

    /// Total mass at `t_s`, kg.
    pub fn mass_kg(&self, phase: &Phase, t_s: f64) -> f64 {
        self.equations(phase).mass_kg(t_s)
    }

    /// The sample at `(t_s, state)` in `phase`.
    pub fn sample(&self, phase: &Phase, t_s: f64, state: &State) -> Sample {
        self.equations(phase).sample(t_s, state)
    }

    /// The equations of motion in `phase`.
    pub fn rate(&self, phase: &Phase, t_s: f64, state: &State) -> Rate {
        self.equations(phase).rate(t_s, state)
    }

    /// Weight minus thrust at the pad, N: positive while the pad must hold the rocket (the
    /// liftoff event function).
    #[inline(always)]
    pub fn weight_excess_n(&self, phase: &Phase, t_s: f64) -> f64 {
        self.equations(phase).weight_excess_n(t_s)
    }
}

/// The equations of motion of one phase, by value: the integrators' right-hand side. Built
/// once per run of steps, so that nothing in the stages' arithmetic is looked up again
/// (reloaded from memory at every evaluation, those lookups cost a third of a fine-stepped
/// flight in wasm).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Equations<L> {
    /// Held by the pad: no motion.
    pub held: bool,
    /// Mass of the attached stages other than the active motor, kg.
    pub carried_mass_kg: f64,
    /// cos θ of the rail's tilt: on a rail, the share of the weight the thrust must exceed on
    /// the pad; with none, the share of the thrust that must exceed the weight.
    cos_tilt: f64,
    /// What the pad's hold compares ([`Model::pad_hold`]).
    pad_hold: Compared,
    pub laws: L,
}

impl<'a> Equations<AnyLaws<'a>> {
    /// The same equations on [`ReportLaws`], if the phase's models are the report's.
    pub fn as_report(&self) -> Option<Equations<ReportLaws>> {
        let laws = self.laws.as_report()?;
        let (held, carried_mass_kg, cos_tilt) = (self.held, self.carried_mass_kg, self.cos_tilt);
        Some(Equations { held, carried_mass_kg, cos_tilt, pad_hold: self.pad_hold, laws })
    }
}

impl<L: Laws> Equations<L> {
    /// Thrust (N) and motor mass (kg) at `t_s`.
    #[inline(always)]
    fn motor_at(&self, t_s: f64) -> (f64, f64) {
        self.laws.motor_at(t_s)
    }

    /// Total mass at `t_s`, kg.
    fn mass_kg(&self, t_s: f64) -> f64 {
        self.carried_mass_kg + self.motor_at(t_s).1
    }

    /// What the pad holds back, N: on a rail, the weight's share along it less the thrust;
    /// with none (nothing guides the rocket), the weight less the thrust's upward part. For a
    /// vertical launch, cos θ = 1 exactly: the weight less the thrust.
    #[inline(always)]
    fn weight_excess_n(&self, t_s: f64) -> f64 {
        let (thrust_n, motor_mass_kg) = self.motor_at(t_s);
        let weight_n = (self.carried_mass_kg + motor_mass_kg) * self.laws.gravity_m_s2(0.0);
        match self.pad_hold {
            Compared::UpwardThrust => weight_n - thrust_n * self.cos_tilt,
            Compared::Weight | Compared::WeightAlongRail => weight_n * self.cos_tilt - thrust_n,
        }
    }

    /// Forces and acceleration at `(t_s, state)`.
    #[inline(always)]
    pub fn forces(&self, t_s: f64, state: &State) -> Forces {
        let v = state.velocity_m_s;
        let air = self.laws.air_at(state.altitude_m);
        let drag_area_m2 = self.laws.drag_area_m2(&air, v);
        let drag_factor_kg_m = 0.5 * air.density_kg_m3 * drag_area_m2;
        let (thrust_n, motor_mass_kg) = self.motor_at(t_s);
        let mass_kg = self.carried_mass_kg + motor_mass_kg;
        let weight_n = mass_kg * self.laws.gravity_m_s2(state.altitude_m);
        // a = (T − W)/m − (k/m)·v|v|. Everything but the last product and difference is
        // independent of the velocity, so it is computed off the serial chain of dependent
        // integrator stages, whose latency is most of the cost of a step.
        let inverse_mass_per_kg = 1.0 / mass_kg;
        let acceleration_m_s2 = if self.held {
            0.0
        } else {
            let push_m_s2 = (thrust_n - weight_n) * inverse_mass_per_kg;
            push_m_s2 - (drag_factor_kg_m * inverse_mass_per_kg * v) * v.abs()
        };
        let drag_n = drag_factor_kg_m * v * v;
        Forces { mass_kg, thrust_n, drag_n, air, acceleration_m_s2 }
    }

    /// The sample at `(t_s, state)`.
    #[inline(always)]
    pub fn sample(&self, t_s: f64, state: &State) -> Sample {
        let forces = self.forces(t_s, state);
        let v = state.velocity_m_s;
        Sample {
            t_s,
            altitude_m: state.altitude_m,
            velocity_m_s: v,
            acceleration_m_s2: forces.acceleration_m_s2,
            mass_kg: forces.mass_kg,
            thrust_n: forces.thrust_n,
            drag_n: forces.drag_n,
            mach: forces.air.mach(v),
            dynamic_pressure_pa: forces.air.dynamic_pressure_pa(v),
        }
    }

    /// The rate of change of the state at a sample's instant (its velocity and acceleration:
    /// the same as [`System::rate`], without evaluating the forces again).
    #[inline(always)]
    pub fn rate_from(&self, sample: &Sample) -> Rate {
        if self.held {
            return Rate::default();
        }
        Rate { climb_m_s: sample.velocity_m_s, acceleration_m_s2: sample.acceleration_m_s2 }
    }
}

impl<L: Laws> System<State> for Equations<L> {
    #[inline(always)]
    fn rate(&self, t_s: f64, state: &State) -> Rate {
        if self.held {
            return Rate::default();
        }
        let acceleration_m_s2 = self.forces(t_s, state).acceleration_m_s2;
        Rate { climb_m_s: state.velocity_m_s, acceleration_m_s2 }
    }
}

/// The vertical flight: today's state, its equations on any laws, and its sample as record.
impl crate::motion::Motion for State {
    type Record = Sample;
    type Equations<'m> = Equations<AnyLaws<'m>>;
    const FOLLOWED: usize = 5;

    #[inline(always)]
    fn altitude_m(&self) -> f64 {
        self.altitude_m
    }

    #[inline(always)]
    fn climb_m_s(&self) -> f64 {
        self.velocity_m_s
    }

    fn rail_exit_changes_equations(&self) -> bool {
        false
    }

    fn rail_travel_m(&self, _rail: &Rail) -> f64 {
        self.altitude_m
    }

    fn at_apogee(self) -> State {
        State { velocity_m_s: 0.0, ..self }
    }

    fn on_the_ground(self) -> State {
        State { altitude_m: 0.0, ..self }
    }

    #[inline(always)]
    fn step_unstable(&self, rate: &Rate, end: &Sample, dt_s: f64, limit: f64) -> bool {
        let start = (self.velocity_m_s, rate.acceleration_m_s2);
        crate::simulate::step_unstable(start, end, dt_s, limit)
    }

    #[inline(always)]
    fn equations<'m>(model: &'m Model, phase: &Phase) -> Equations<AnyLaws<'m>> {
        model.equations(phase)
    }

    #[inline(always)]
    fn record(f: &Equations<AnyLaws<'_>>, t_s: f64, y: &State) -> Sample {
        f.sample(t_s, y)
    }

    fn record_in(model: &Model, phase: &Phase, t_s: f64, y: &State) -> Sample {
        model.sample(phase, t_s, y)
    }

    fn rate_in(model: &Model, phase: &Phase, t_s: f64, y: &State) -> Rate {
        model.rate(phase, t_s, y)
    }

    #[inline(always)]
    fn rate_from(f: &Equations<AnyLaws<'_>>, record: &Sample) -> Rate {
        f.rate_from(record)
    }

    #[inline(always)]
    fn sample(record: &Sample) -> &Sample {
        record
    }

    #[inline(always)]
    fn followed(record: &Sample) -> [f64; 7] {
        [
            record.velocity_m_s.abs(),
            record.acceleration_m_s2,
            -record.acceleration_m_s2,
            record.mach,
            record.dynamic_pressure_pa,
            0.0,
            0.0,
        ]
    }

    fn kept_track(_record: &Sample) -> Option<Track> {
        None
    }
}
