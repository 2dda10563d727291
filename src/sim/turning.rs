//! A rocket that turns (`shared/reference/physics.md` §7): §6's flight in three dimensions,
//! with the rocket's axis and angular velocity in the state. Each lifting surface (the nose,
//! the fins) feels the air at its own station, the rotation's velocity included, and its
//! normal force acts there: the sum turns the rocket into the wind (its restoring moment) and
//! slows its turning (its damping), at a rate set by its inertia. No roll.
//!
//! Where this departs from §7's text, and why:
//! - The normal force is ½ ρ |v_i|² A CNα sin α_i rather than … α_i: the same to first order
//!   (1 % apart at 14°), and it stays finite and smooth at any angle, so that a tumbling rocket
//!   is flown rather than refused. Written as −½ ρ A CNα |v_i| v_i⊥ (v_i⊥ the part of the
//!   surface's velocity through the air across the axis), it needs neither α nor a direction.
//! - Under the open parachute the rocket hangs from its canopy: the body's own lift is left
//!   out, its axis is held as it was, and its angle of attack is not followed (recorded 0).
//! - The centre of gravity and the inertia move linearly with the propellant burnt
//!   (`shape.rs`); the rate of change of the inertia itself (the jet damping) is neglected.

use crate::dopri5::{scaled_rms_norm, ErrorNorm, Tolerance};
use crate::dynamics::{Equations, Model, Phase};
use crate::flight::{Sample, Track};
use crate::integrator::Integrator;
use crate::launch::{Rail, WindField};
use crate::laws::{AnyLaws, Laws};
use crate::motion::Motion;
use crate::ode::{OdeState, System};
use crate::shape::Body;
use crate::spatial::{dot, norm, plus_scaled, step_unstable_in_space, Vector};

fn cross(a: &Vector, b: &Vector) -> Vector {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn scaled(a: &Vector, scale: f64) -> Vector {
    a.map(|c| c * scale)
}

/// The state of a rocket that turns, at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Turning {
    /// Position from the pad (east, north, up), m.
    pub position_m: Vector,
    /// Velocity over the ground, m/s.
    pub velocity_m_s: Vector,
    /// The rocket's axis, nose-wards: a unit vector, used normalised (integration lets its
    /// length drift by the method's error).
    pub axis: Vector,
    /// Angular velocity, rad/s (across the axis: no roll).
    pub spin_rad_s: Vector,
}

/// The time derivative of a [`Turning`] state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct TurningRate {
    /// d(position)/dt, m/s.
    pub velocity_m_s: Vector,
    /// d(velocity)/dt, m/s².
    pub acceleration_m_s2: Vector,
    /// d(axis)/dt = ω × ê, 1/s.
    pub axis_per_s: Vector,
    /// d(ω)/dt, rad/s².
    pub angular_acceleration_rad_s2: Vector,
}

impl OdeState for Turning {
    type Rate = TurningRate;

    /// Out of line: the driver's stages copy it for every method, and a turning flight's
    /// forces cost far more than the call.
    #[inline(never)]
    fn advanced(&self, dt_s: f64, rate: &TurningRate) -> Turning {
        Turning {
            position_m: plus_scaled(&self.position_m, dt_s, &rate.velocity_m_s),
            velocity_m_s: plus_scaled(&self.velocity_m_s, dt_s, &rate.acceleration_m_s2),
            axis: plus_scaled(&self.axis, dt_s, &rate.axis_per_s),
            spin_rad_s: plus_scaled(&self.spin_rad_s, dt_s, &rate.angular_acceleration_rad_s2),
        }
    }

    #[inline(never)]
    fn is_finite(&self) -> bool {
        let parts = [self.position_m, self.velocity_m_s, self.axis, self.spin_rad_s];
        parts.iter().flatten().all(|v| v.is_finite())
    }
}

impl ErrorNorm for Turning {
    const ZERO: Turning = Turning {
        position_m: [0.0; 3],
        velocity_m_s: [0.0; 3],
        axis: [0.0; 3],
        spin_rad_s: [0.0; 3],
    };

    /// §6's norm of the position's and the velocity's magnitudes, and likewise the axis's and
    /// the angular velocity's: the same whichever way the flight points.
    #[inline(never)]
    fn error_norm(&self, y_new: &Turning, error: &Turning, tolerance: &Tolerance) -> f64 {
        let parts = |s: &Turning| {
            [norm(&s.position_m), norm(&s.velocity_m_s), norm(&s.axis), norm(&s.spin_rad_s)]
        };
        scaled_rms_norm(&parts(error), &parts(self), &parts(y_new), tolerance)
    }
}

/// How the rocket swings about its centre of gravity at an instant, linearised: the angle of
/// attack α obeys α'' + c α' + k α = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Swing {
    /// k = q A Σ CNα_i (x_i − x_CG) / I, 1/s² (negative for an unstable rocket).
    pub stiffness_per_s2: f64,
    /// c = ½ ρ |v_a| A Σ CNα_i (x_i − x_CG)² / I, 1/s.
    pub damping_per_s: f64,
}

impl Swing {
    /// The roots of λ² + c λ + |k| = 0 (an unstable rocket, once it has turned tail first,
    /// swings with the same |k|), as (re, im), the more damped first.
    fn roots(&self) -> [(f64, f64); 2] {
        let half_c = 0.5 * self.damping_per_s;
        let discriminant = half_c * half_c - self.stiffness_per_s2.abs();
        if discriminant < 0.0 {
            let im = (-discriminant).sqrt();
            [(-half_c, im), (-half_c, -im)]
        } else {
            let root = discriminant.sqrt();
            [(-half_c - root, 0.0), (-half_c + root, 0.0)]
        }
    }

    /// Whether `method`'s fixed step `dt_s` amplifies the swing where the rocket damps it.
    pub fn unstable(&self, dt_s: f64, method: Integrator) -> bool {
        self.roots().iter().any(|&(re, im)| method.amplification(re * dt_s, im * dt_s) > 1.0)
    }

    /// The swing's period 2π/√|k|, s (infinite without a restoring moment).
    pub fn period_s(&self) -> f64 {
        std::f64::consts::TAU / self.stiffness_per_s2.abs().sqrt()
    }

    /// A step of `method` that is stable for this swing, with a margin of a half (the swing
    /// quickens as the rocket speeds up and its motor burns), found by bisection below `dt_s`
    /// (which is not), s.
    pub fn largest_stable_step_s(&self, dt_s: f64, method: Integrator) -> f64 {
        let (mut stable_s, mut unstable_s) = (0.0, dt_s);
        for _ in 0..50 {
            let mid_s = 0.5 * (stable_s + unstable_s);
            if self.unstable(mid_s, method) {
                unstable_s = mid_s;
            } else {
                stable_s = mid_s;
            }
        }
        0.5 * stable_s
    }
}

/// What is recorded at an instant of a turning rocket's flight.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct TurningRecord {
    /// The vertical components, and the forces' magnitudes.
    pub sample: Sample,
    /// Where it is over the ground, its speed, angle of attack and axis.
    pub track: Track,
    /// The state's rate of change there.
    rate: TurningRate,
    /// The speed through the air, m/s.
    airspeed_m_s: f64,
    /// Its swing there (none on the pad, the rail or the parachute).
    pub swing: Option<Swing>,
}

/// The equations of motion of one phase of a turning rocket.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TurningEquations<'m> {
    /// The vertical model's equations of the phase: its mass, motor, air and drag laws.
    laws: Equations<AnyLaws<'m>>,
    /// On the rail: the motion is along it, the axis the rail's.
    on_rail: bool,
    /// The body's lift acts (not under the open parachute).
    lifting: bool,
    rail: Rail,
    wind: WindField,
    body: Body,
}

/// The forces' outcome at one instant.
struct TurningForces {
    mass_kg: f64,
    thrust_n: f64,
    drag_n: f64,
    air: crate::atmosphere::Air,
    air_velocity_m_s: Vector,
    airspeed_m_s: f64,
    /// The axis, normalised.
    axis: Vector,
    rate: TurningRate,
}

impl TurningEquations<'_> {
    /// Forces, moments and the state's rate at `(t_s, y)`: §6's thrust along the axis, drag
    /// against the air velocity and weight, plus each surface's normal force; the moments of
    /// those about the CG turn the axis. Out of line, as §6's.
    #[inline(never)]
    fn forces(&self, t_s: f64, y: &Turning) -> TurningForces {
        let altitude_m = y.position_m[2];
        let [wind_east, wind_north] = self.wind.velocity_at(altitude_m);
        let v = y.velocity_m_s;
        let air_velocity_m_s = [v[0] - wind_east, v[1] - wind_north, v[2]];
        let airspeed_m_s = norm(&air_velocity_m_s);
        let laws = &self.laws.laws;
        let air = laws.air_at(altitude_m);
        let drag_factor_kg_m = 0.5 * air.density_kg_m3 * laws.drag_area_m2(&air, airspeed_m_s);
        let (thrust_n, motor_mass_kg) = laws.motor_at(t_s);
        let mass_kg = self.laws.carried_mass_kg + motor_mass_kg;
        let g_m_s2 = laws.gravity_m_s2(altitude_m);
        let drag_per_kg = -drag_factor_kg_m * airspeed_m_s / mass_kg;
        let length = norm(&y.axis);
        let axis = if length > 0.0 { scaled(&y.axis, 1.0 / length) } else { self.rail.axis };
        let mut rate = TurningRate { velocity_m_s: v, ..TurningRate::default() };
        if self.laws.held {
            rate.velocity_m_s = [0.0; 3];
        } else if self.on_rail {
            let u = &self.rail.axis;
            let along_m_s2 = thrust_n / mass_kg + drag_per_kg * dot(&air_velocity_m_s, u)
                - g_m_s2 * self.rail.cos_tilt;
            rate.acceleration_m_s2 = scaled(u, along_m_s2);
        } else {
            let push = plus_scaled(&[0.0, 0.0, -g_m_s2], thrust_n / mass_kg, &axis);
            rate.acceleration_m_s2 = plus_scaled(&push, drag_per_kg, &air_velocity_m_s);
            if self.lifting {
                self.lift(&mut rate, y, (&axis, &air_velocity_m_s), air.density_kg_m3, mass_kg);
            }
        }
        TurningForces {
            mass_kg,
            thrust_n,
            drag_n: drag_factor_kg_m * airspeed_m_s * airspeed_m_s,
            air,
            air_velocity_m_s,
            airspeed_m_s,
            axis,
            rate,
        }
    }

    /// Adds the surfaces' normal forces and their moments to `rate`: surface i at
    /// r_i = (x_CG − x_i) ê moves through the air at v_i = v_a + ω × r_i, and feels
    /// F_i = −½ ρ A CNα_i |v_i| v_i⊥.
    #[inline(always)]
    fn lift(
        &self,
        rate: &mut TurningRate,
        y: &Turning,
        (axis, air_velocity_m_s): (&Vector, &Vector),
        density_kg_m3: f64,
        mass_kg: f64,
    ) {
        let point = self.body.mass_point(mass_kg);
        let half_rho_area = 0.5 * density_kg_m3 * self.body.area_m2;
        let mut torque_n_m = [0.0; 3];
        for surface in &self.body.surfaces {
            let arm_m = scaled(axis, point.cg_m - surface.station_m);
            let local_m_s = plus_scaled(air_velocity_m_s, 1.0, &cross(&y.spin_rad_s, &arm_m));
            let across_m_s = plus_scaled(&local_m_s, -dot(&local_m_s, axis), axis);
            let force_n =
                scaled(&across_m_s, -half_rho_area * surface.cn_alpha_per_rad * norm(&local_m_s));
            rate.acceleration_m_s2 = plus_scaled(&rate.acceleration_m_s2, 1.0 / mass_kg, &force_n);
            torque_n_m = plus_scaled(&torque_n_m, 1.0, &cross(&arm_m, &force_n));
        }
        rate.angular_acceleration_rad_s2 = scaled(&torque_n_m, 1.0 / point.inertia_kg_m2);
        rate.axis_per_s = cross(&y.spin_rad_s, axis);
    }

    /// The linearised swing at an instant of total mass `mass_kg` in air of density
    /// `density_kg_m3` at airspeed `airspeed_m_s`.
    fn swing(&self, mass_kg: f64, density_kg_m3: f64, airspeed_m_s: f64) -> Swing {
        let point = self.body.mass_point(mass_kg);
        let (mut moment_m, mut damping_m2) = (0.0, 0.0);
        for surface in &self.body.surfaces {
            let behind_m = surface.station_m - point.cg_m;
            moment_m += surface.cn_alpha_per_rad * behind_m;
            damping_m2 += surface.cn_alpha_per_rad * behind_m * behind_m;
        }
        let per_inertia = 0.5 * density_kg_m3 * self.body.area_m2 / point.inertia_kg_m2;
        Swing {
            stiffness_per_s2: per_inertia * airspeed_m_s * airspeed_m_s * moment_m,
            damping_per_s: per_inertia * airspeed_m_s * damping_m2,
        }
    }

    /// The record at `(t_s, y)`.
    #[inline(never)]
    fn record(&self, t_s: f64, y: &Turning) -> TurningRecord {
        let forces = self.forces(t_s, y);
        let (r, v, a) = (y.position_m, y.velocity_m_s, forces.rate.acceleration_m_s2);
        let free = !self.laws.held && !self.on_rail && self.lifting;
        let angle_of_attack_deg = if free && forces.airspeed_m_s > 0.0 {
            let cosine = dot(&forces.axis, &forces.air_velocity_m_s) / forces.airspeed_m_s;
            cosine.clamp(-1.0, 1.0).acos().to_degrees()
        } else {
            0.0
        };
        let swing =
            free.then(|| self.swing(forces.mass_kg, forces.air.density_kg_m3, forces.airspeed_m_s));
        TurningRecord {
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
                speed_m_s: norm(&v),
                angle_of_attack_deg,
                axis: forces.axis,
            },
            rate: forces.rate,
            airspeed_m_s: forces.airspeed_m_s,
            swing,
        }
    }
}

impl System<Turning> for TurningEquations<'_> {
    #[inline(never)]
    fn rate(&self, t_s: f64, y: &Turning) -> TurningRate {
        self.forces(t_s, y).rate
    }
}

impl Motion for Turning {
    type Record = TurningRecord;
    type Equations<'m> = TurningEquations<'m>;
    const FOLLOWED: usize = 7;

    fn on_the_pad(model: &Model) -> Turning {
        Turning { axis: model.rail.axis, ..Turning::default() }
    }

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

    fn at_apogee(mut self) -> Turning {
        self.velocity_m_s[2] = 0.0;
        self
    }

    fn on_the_ground(mut self) -> Turning {
        self.position_m[2] = 0.0;
        self
    }

    fn step_unstable(
        &self,
        rate: &TurningRate,
        end: &TurningRecord,
        dt_s: f64,
        limit: f64,
    ) -> bool {
        // §6's tests (the swing's own is `Motion::swing`).
        let velocities = (&self.velocity_m_s, &end.rate.velocity_m_s);
        let accelerations = (&rate.acceleration_m_s2, &end.rate.acceleration_m_s2);
        step_unstable_in_space(
            &end.sample,
            end.airspeed_m_s,
            velocities,
            accelerations,
            (dt_s, limit),
        )
    }

    fn swing(record: &TurningRecord) -> Option<Swing> {
        record.swing
    }

    fn equations<'m>(model: &'m Model, phase: &Phase) -> TurningEquations<'m> {
        TurningEquations {
            laws: model.equations(phase),
            on_rail: phase.on_rail,
            lifting: !phase.chute_open,
            rail: model.rail,
            wind: model.wind,
            body: model.vehicle.body.unwrap_or_else(Body::none),
        }
    }

    fn record(f: &TurningEquations<'_>, t_s: f64, y: &Turning) -> TurningRecord {
        f.record(t_s, y)
    }

    fn record_in(model: &Model, phase: &Phase, t_s: f64, y: &Turning) -> TurningRecord {
        Self::equations(model, phase).record(t_s, y)
    }

    fn rate_in(model: &Model, phase: &Phase, t_s: f64, y: &Turning) -> TurningRate {
        Self::equations(model, phase).rate(t_s, y)
    }

    fn rate_from(_f: &TurningEquations<'_>, record: &TurningRecord) -> TurningRate {
        record.rate
    }

    fn sample(record: &TurningRecord) -> &Sample {
        &record.sample
    }

    fn followed(record: &TurningRecord) -> [f64; 7] {
        let (s, track) = (&record.sample, &record.track);
        [
            track.speed_m_s,
            s.acceleration_m_s2,
            -s.acceleration_m_s2,
            s.mach,
            s.dynamic_pressure_pa,
            track.distance_m(),
            // On the way up: over the top a rocket without a parachute turns over or falls
            // tail first, whatever its stability.
            if s.velocity_m_s > 0.0 { track.angle_of_attack_deg } else { 0.0 },
        ]
    }

    fn kept_track(record: &TurningRecord) -> Option<Track> {
        Some(record.track)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::MotorPhase;
    use crate::integrator::rk4_step;
    use crate::vehicle::Vehicle;

    /// physics.md §7's reference rocket in US 1976 air, its motor spent, free of the rail.
    fn coasting() -> Model {
        let scenario = crate::Scenario::from_json(
            r#"{"version": 1,
            "stages": [{"dry_mass_kg": 14.426, "motor": {"kind": "builtin", "name": "M1670-BS"}}],
            "area_m2": 0.0126677, "atmosphere": "us1976",
            "rocket": {"length_m": 2.5, "nose": {"shape": "von_karman", "length_m": 0.6},
                "fins": {"count": 4, "root_chord_m": 0.3, "tip_chord_m": 0.15, "span_m": 0.15,
                    "sweep_m": 0.15, "position_m": 2.2},
                "cg_m": 1.475, "cg_burnout_m": 1.3}}"#,
        )
        .unwrap();
        Model::new(Vehicle::resolve(&scenario).unwrap(), &scenario)
    }

    /// In vacuum (5 000 km up, where the standard atmosphere's density is below its floor and
    /// taken as exactly 0) nothing acts on the rocket's turning: a spin set going keeps its
    /// rate and turns the axis about it, the axis stays a unit vector across the spin, and the
    /// translational energy ½ m v² + m g z is the same at the end as at the start. RK4 is exact
    /// for the parabola (a polynomial of degree 2), so the energy to rounding; the rotation's
    /// error is RK4's, (ω dt)⁵/120 per step: 1e-9 over the run at ω dt = 0.005.
    #[test]
    fn in_vacuum_the_spin_and_the_energy_are_kept() {
        let model = coasting();
        let mut phase = model.on_the_pad();
        (phase.held, phase.on_rail) = (false, false);
        phase.motor = MotorPhase::Spent { burnout_s: 0.0 };
        model.refresh(&mut phase);
        let f = Turning::equations(&model, &phase);
        let tilt = 0.3_f64;
        let mut y = Turning {
            position_m: [0.0, 0.0, 5e6],
            velocity_m_s: [120.0, -40.0, 300.0],
            axis: [tilt.sin(), 0.0, tilt.cos()],
            spin_rad_s: [0.0, 0.5, 0.0],
        };
        let mass_kg = f.forces(0.0, &y).mass_kg;
        let g_m_s2 = f.laws.laws.gravity_m_s2(5e6);
        let energy = |y: &Turning| {
            0.5 * mass_kg * dot(&y.velocity_m_s, &y.velocity_m_s)
                + mass_kg * g_m_s2 * y.position_m[2]
        };
        let (start, dt_s) = (energy(&y), 0.01);
        for step in 0..2000 {
            let t_s = f64::from(step) * dt_s;
            y = rk4_step(&f, t_s, &y, dt_s, &f.rate(t_s, &y));
        }
        assert!((energy(&y) / start - 1.0).abs() < 1e-12, "{} vs {start}", energy(&y));
        assert_eq!(y.spin_rad_s, [0.0, 0.5, 0.0]);
        assert!((norm(&y.axis) - 1.0).abs() < 1e-9, "{:?}", y.axis);
        assert!(dot(&y.axis, &y.spin_rad_s).abs() < 1e-9);
        // 20 s at 0.5 rad/s about north: the axis has turned 10 rad from its start.
        let expected = tilt + 10.0;
        assert!(
            (y.axis[0] - expected.sin()).abs() < 1e-8 && (y.axis[2] - expected.cos()).abs() < 1e-8
        );
    }

    #[test]
    fn the_swing_is_refused_where_the_method_amplifies_it() {
        // The reference rocket near its fastest: k ≈ 430 /s², c ≈ 2.2 /s.
        let swing = Swing { stiffness_per_s2: 430.0, damping_per_s: 2.2 };
        // Euler amplifies any swing it does not damp: stable below c/(k + c²/4) ≈ 5.1 ms.
        assert!(
            !swing.unstable(0.005, Integrator::Euler) && swing.unstable(0.0052, Integrator::Euler)
        );
        // RK4 holds to |λ| dt ≈ 2.8 on the imaginary axis: √430 · 0.13 = 2.7.
        assert!(!swing.unstable(0.13, Integrator::Rk4) && swing.unstable(0.15, Integrator::Rk4));
        assert!(!swing.unstable(1.0, Integrator::Dopri5));
        let largest_s = swing.largest_stable_step_s(0.2, Integrator::Rk4);
        assert!(largest_s > 0.06 && largest_s < 0.075, "{largest_s}");
        assert!((swing.period_s() - std::f64::consts::TAU / 430f64.sqrt()).abs() < 1e-15);
    }
}
