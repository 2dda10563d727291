//! Flight in three dimensions (`shared/reference/physics.md` §6): a point mass whose axis
//! follows the air-relative velocity (a stable rocket turning into the relative wind at once,
//! the limit of a very stable one), first along a rail of length L tilted θ from the vertical,
//! then free, in a horizontal wind. The mass, the motor, the air and the drag coefficient are
//! the vertical model's laws (`dynamics.rs`), taken at the airspeed.
//!
//! The vertical flight in still air stays on the vertical model (`state.rs`), whose equations
//! these reduce to, so that it keeps its bits and its cost.

use crate::dopri5::{scaled_rms_norm, ErrorNorm, Tolerance};
use crate::dynamics::{Equations, Model, Phase};
use crate::flight::{Sample, Track};
use crate::launch::{Rail, WindField};
use crate::laws::{AnyLaws, Laws};
use crate::motion::Motion;
use crate::ode::{OdeState, System};
use crate::simulate::IMPLAUSIBLE_CHANGE;

/// East, north, up.
pub(crate) type Vector = [f64; 3];

pub(crate) fn dot(a: &Vector, b: &Vector) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn norm(a: &Vector) -> f64 {
    dot(a, a).sqrt()
}

pub(crate) fn plus_scaled(a: &Vector, scale: f64, b: &Vector) -> Vector {
    [a[0] + scale * b[0], a[1] + scale * b[1], a[2] + scale * b[2]]
}

/// Whether a fixed step of `dt_s` ending at `end` (at airspeed `airspeed_m_s`) is beyond
/// `limit`, the method's stability interval, in three dimensions: the drag's linearised rate
/// ρ Cd A |v_a| / m = 2 D / (m |v_a|) times the step beyond it, or a change of velocity (from
/// the step's start to its end) that no acceleration at its ends explains.
#[inline(always)]
pub(crate) fn step_unstable_in_space(
    end: &Sample,
    airspeed_m_s: f64,
    (v0, v1): (&Vector, &Vector),
    (a0, a1): (&Vector, &Vector),
    (dt_s, limit): (f64, f64),
) -> bool {
    let drag_unstable = 2.0 * dt_s * end.drag_n > limit * end.mass_kg * airspeed_m_s;
    let change = [0, 1, 2].map(|i| v1[i] - v0[i]);
    let largest_m_s2 = norm(a0).max(norm(a1));
    drag_unstable || norm(&change) > IMPLAUSIBLE_CHANGE * dt_s * largest_m_s2
}

/// The state of a rocket flying in three dimensions at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Spatial {
    /// Position from the pad (east, north, up), m.
    pub position_m: Vector,
    /// Velocity over the ground, m/s.
    pub velocity_m_s: Vector,
}

/// The time derivative of a [`Spatial`] state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct SpatialRate {
    /// d(position)/dt, m/s.
    pub velocity_m_s: Vector,
    /// d(velocity)/dt, m/s².
    pub acceleration_m_s2: Vector,
}

impl OdeState for Spatial {
    type Rate = SpatialRate;

    #[inline(always)]
    fn advanced(&self, dt_s: f64, rate: &SpatialRate) -> Spatial {
        Spatial {
            position_m: plus_scaled(&self.position_m, dt_s, &rate.velocity_m_s),
            velocity_m_s: plus_scaled(&self.velocity_m_s, dt_s, &rate.acceleration_m_s2),
        }
    }

    fn is_finite(&self) -> bool {
        self.position_m.iter().chain(&self.velocity_m_s).all(|v| v.is_finite())
    }
}

impl ErrorNorm for Spatial {
    const ZERO: Spatial = Spatial { position_m: [0.0; 3], velocity_m_s: [0.0; 3] };

    /// The vertical state's norm of the position's and the velocity's magnitudes: the same
    /// whichever way the flight points (so that a rotated launch is controlled alike), and
    /// the vertical flight's own where it is vertical.
    fn error_norm(&self, y_new: &Spatial, error: &Spatial, tolerance: &Tolerance) -> f64 {
        let parts = |s: &Spatial| [norm(&s.position_m), norm(&s.velocity_m_s)];
        scaled_rms_norm(&parts(error), &parts(self), &parts(y_new), tolerance)
    }
}

/// What is recorded at an instant of a flight in three dimensions.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct SpatialRecord {
    /// The vertical components, and the forces' magnitudes.
    pub sample: Sample,
    /// Where it is over the ground, and its speed along the path.
    pub track: Track,
    /// The velocity over the ground, m/s.
    velocity_m_s: Vector,
    /// The acceleration, m/s².
    acceleration_m_s2: Vector,
    /// The speed through the air, m/s.
    airspeed_m_s: f64,
}

/// The equations of motion of one phase in three dimensions.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SpatialEquations<'m> {
    /// The vertical model's equations of the phase: its mass, motor, air and drag laws.
    laws: Equations<AnyLaws<'m>>,
    /// On the rail: the motion is along it.
    on_rail: bool,
    rail: Rail,
    wind: WindField,
}

/// The forces' outcome at one instant.
struct SpatialForces {
    mass_kg: f64,
    thrust_n: f64,
    drag_n: f64,
    air: crate::atmosphere::Air,
    airspeed_m_s: f64,
    acceleration_m_s2: Vector,
}

impl SpatialEquations<'_> {
    /// Forces and acceleration at `(t_s, y)`: drag D = −½ ρ |v_a| v_a Cd A against the
    /// air-relative velocity v_a = v − w(z); on the rail s̈ = (T + D·u)/m − g cos θ along u;
    /// off it, thrust along v_a/|v_a| (the rail's axis at zero airspeed) and a = (T ê + D)/m − g ẑ.
    /// Out of line: copied into every stage of every method it would cost the bundle far more
    /// than the call costs a flight whose steps all go through the driver anyway.
    #[inline(never)]
    fn forces(&self, t_s: f64, y: &Spatial) -> SpatialForces {
        let altitude_m = y.position_m[2];
        let [wind_east, wind_north] = self.wind.velocity_at(altitude_m);
        let v = y.velocity_m_s;
        let air_velocity = [v[0] - wind_east, v[1] - wind_north, v[2]];
        let airspeed_m_s = norm(&air_velocity);
        let laws = &self.laws.laws;
        let air = laws.air_at(altitude_m);
        let drag_area_m2 = laws.drag_area_m2(&air, airspeed_m_s);
        let drag_factor_kg_m = 0.5 * air.density_kg_m3 * drag_area_m2;
        let (thrust_n, motor_mass_kg) = laws.motor_at(t_s);
        let mass_kg = self.laws.carried_mass_kg + motor_mass_kg;
        let g_m_s2 = laws.gravity_m_s2(altitude_m);
        // D / m = −(k/m) |v_a| v_a.
        let drag_per_kg = -drag_factor_kg_m * airspeed_m_s / mass_kg;
        let acceleration_m_s2 = if self.laws.held {
            [0.0; 3]
        } else if self.on_rail {
            let u = &self.rail.axis;
            let along_m_s2 = thrust_n / mass_kg + drag_per_kg * dot(&air_velocity, u)
                - g_m_s2 * self.rail.cos_tilt;
            [along_m_s2 * u[0], along_m_s2 * u[1], along_m_s2 * u[2]]
        } else {
            let thrust_per_kg = thrust_n / mass_kg;
            let axis = if airspeed_m_s > 0.0 {
                air_velocity.map(|c| c / airspeed_m_s)
            } else {
                self.rail.axis
            };
            let push = plus_scaled(&[0.0, 0.0, -g_m_s2], thrust_per_kg, &axis);
            plus_scaled(&push, drag_per_kg, &air_velocity)
        };
        SpatialForces {
            mass_kg,
            thrust_n,
            drag_n: drag_factor_kg_m * airspeed_m_s * airspeed_m_s,
            air,
            airspeed_m_s,
            acceleration_m_s2,
        }
    }

    /// The rocket's axis at `y`, where its airspeed is `airspeed_m_s`: the rail's on it (and
    /// at rest), into the relative wind off it.
    fn axis(&self, y: &Spatial, airspeed_m_s: f64) -> Vector {
        if self.laws.held || self.on_rail || airspeed_m_s == 0.0 {
            return self.rail.axis;
        }
        let [wind_east, wind_north] = self.wind.velocity_at(y.position_m[2]);
        let v = y.velocity_m_s;
        [v[0] - wind_east, v[1] - wind_north, v[2]].map(|c| c / airspeed_m_s)
    }

    /// The record at `(t_s, y)`.
    #[inline(never)]
    fn record(&self, t_s: f64, y: &Spatial) -> SpatialRecord {
        let forces = self.forces(t_s, y);
        let (r, v, a) = (y.position_m, y.velocity_m_s, forces.acceleration_m_s2);
        let speed_m_s = norm(&v);
        SpatialRecord {
            sample: Sample {
                t_s,
                altitude_m: r[2],
                velocity_m_s: v[2],
                acceleration_m_s2: a[2],
                mass_kg: forces.mass_kg,
                thrust_n: forces.thrust_n,
                drag_n: forces.drag_n,
                mach: forces.air.mach(forces.airspeed_m_s),
                dynamic_pressure_pa: forces.air.dynamic_pressure_pa(forces.airspeed_m_s),
            },
            track: Track {
                east_m: r[0],
                north_m: r[1],
                speed_m_s,
                angle_of_attack_deg: 0.0,
                axis: self.axis(y, forces.airspeed_m_s),
            },
            velocity_m_s: v,
            acceleration_m_s2: a,
            airspeed_m_s: forces.airspeed_m_s,
        }
    }
}

impl System<Spatial> for SpatialEquations<'_> {
    #[inline(never)]
    fn rate(&self, t_s: f64, y: &Spatial) -> SpatialRate {
        if self.laws.held {
            return SpatialRate::default();
        }
        let acceleration_m_s2 = self.forces(t_s, y).acceleration_m_s2;
        SpatialRate { velocity_m_s: y.velocity_m_s, acceleration_m_s2 }
    }
}

impl Motion for Spatial {
    type Record = SpatialRecord;
    type Equations<'m> = SpatialEquations<'m>;
    const FOLLOWED: usize = 6;

    fn altitude_m(&self) -> f64 {
        self.position_m[2]
    }

    fn climb_m_s(&self) -> f64 {
        self.velocity_m_s[2]
    }

    fn rail_exit_changes_equations(&self) -> bool {
        true
    }

    fn rail_travel_m(&self, rail: &Rail) -> f64 {
        dot(&self.position_m, &rail.axis)
    }

    fn at_apogee(mut self) -> Spatial {
        self.velocity_m_s[2] = 0.0;
        self
    }

    fn on_the_ground(mut self) -> Spatial {
        self.position_m[2] = 0.0;
        self
    }

    fn step_unstable(
        &self,
        rate: &SpatialRate,
        end: &SpatialRecord,
        dt_s: f64,
        limit: f64,
    ) -> bool {
        let velocities = (&self.velocity_m_s, &end.velocity_m_s);
        let accelerations = (&rate.acceleration_m_s2, &end.acceleration_m_s2);
        step_unstable_in_space(
            &end.sample,
            end.airspeed_m_s,
            velocities,
            accelerations,
            (dt_s, limit),
        )
    }

    fn equations<'m>(model: &'m Model, phase: &Phase) -> SpatialEquations<'m> {
        SpatialEquations {
            laws: model.equations(phase),
            on_rail: phase.on_rail,
            rail: model.rail,
            wind: model.wind,
        }
    }

    fn record(f: &SpatialEquations<'_>, t_s: f64, y: &Spatial) -> SpatialRecord {
        f.record(t_s, y)
    }

    fn record_in(model: &Model, phase: &Phase, t_s: f64, y: &Spatial) -> SpatialRecord {
        Self::equations(model, phase).record(t_s, y)
    }

    fn rate_in(model: &Model, phase: &Phase, t_s: f64, y: &Spatial) -> SpatialRate {
        Self::equations(model, phase).rate(t_s, y)
    }

    fn rate_from(f: &SpatialEquations<'_>, record: &SpatialRecord) -> SpatialRate {
        if f.laws.held {
            return SpatialRate::default();
        }
        SpatialRate {
            velocity_m_s: record.velocity_m_s,
            acceleration_m_s2: record.acceleration_m_s2,
        }
    }

    fn sample(record: &SpatialRecord) -> &Sample {
        &record.sample
    }

    fn followed(record: &SpatialRecord) -> [f64; 7] {
        let (s, track) = (&record.sample, &record.track);
        [
            track.speed_m_s,
            s.acceleration_m_s2,
            -s.acceleration_m_s2,
            s.mach,
            s.dynamic_pressure_pa,
            track.distance_m(),
            0.0,
        ]
    }

    fn kept_track(record: &SpatialRecord) -> Option<Track> {
        Some(record.track)
    }
}
