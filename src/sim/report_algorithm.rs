//! The original report's own algorithm, defects and all, for showing beside the model what the
//! report's program would have printed: its Euler loop, in the order of its Python
//! (`shared/reference/original-report.md`, transcribed in `scripts/report_algorithm.py`).
//!
//! Its defects, kept on purpose: drag always points down (`thrust - drag - weight`, and
//! `-drag - weight` while falling), so the rocket lands at tens of km/s; there is no pad: a
//! rocket whose thrust is below its weight sinks at once; each burn step takes `burn_rate ×
//! dt` of fuel even when less is left; the velocity and altitude are updated before the time
//! is, so each sample's time is one step behind its state; the last sample lies below ground.
//! The arithmetic is the Python's operation for operation, so that the samples agree with it
//! to the last bits (a test runs the Python and compares).

use crate::constants::MAX_STEPS;
use crate::inputs::Inputs;

/// The report's gravitational acceleration, m/s² (its `Gravitational_acceleration`).
const REPORT_GRAVITY_M_S2: f64 = 9.81;
/// The report's air density, kg/m³ (its `Air_density`).
const REPORT_AIR_DENSITY_KG_M3: f64 = 1.225;

/// One sample of the report's loop, as its four lists hold it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReportSample {
    /// Its `time_data` entry, s: the time at the start of the step whose end state follows.
    pub t_s: f64,
    /// Its `altitude_data` entry, m.
    pub altitude_m: f64,
    /// Its `velocity_data` entry, m/s.
    pub velocity_m_s: f64,
    /// Its `acceleration_data` entry, m/s².
    pub acceleration_m_s2: f64,
}

/// What the report's program computes for one set of inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportRun {
    /// Every sample the report's lists hold, in order.
    pub samples: Vec<ReportSample>,
    /// Whether the loop was stopped at [`MAX_STEPS`] before reaching the ground (the report's
    /// loop would run on: with fuel and no burn rate it never ends), or at a state that is not
    /// finite.
    pub stopped_early: bool,
    /// The fuel left when the loop ended, kg: negative when its last burn step took more than
    /// there was.
    pub fuel_left_kg: f64,
}

impl ReportRun {
    /// The highest altitude among the samples, m (the report's `max(altitude_data)`).
    pub fn apogee_m(&self) -> f64 {
        self.samples.iter().map(|s| s.altitude_m).fold(f64::NEG_INFINITY, f64::max).max(0.0)
    }

    /// The speed of the last sample, m/s (the report's impact speed).
    pub fn impact_speed_m_s(&self) -> Option<f64> {
        (!self.stopped_early).then(|| self.samples.last().map(|s| s.velocity_m_s.abs()))?
    }

    /// The time of the last sample, s (the report's flight time).
    pub fn end_time_s(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.t_s)
    }
}

/// Runs the report's loop for `inputs` (its integrator choice is ignored: the report had
/// only Euler), stopping after [`MAX_STEPS`] samples at the latest.
pub fn report_algorithm(inputs: &Inputs) -> ReportRun {
    let (thrust, burn_rate, dt) = (inputs.thrust_n, inputs.burn_rate_kg_s, inputs.dt_s);
    let (cd, area) = (inputs.drag_coefficient, inputs.area_m2);
    let mut fuel_mass = inputs.fuel_mass_kg;
    let mut mass = inputs.initial_mass_kg;
    let (mut time, mut altitude, mut velocity) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut samples = Vec::new();
    while altitude >= 0.0 {
        let stepping = dt > 0.0;
        if samples.len() >= MAX_STEPS || !stepping || !velocity.is_finite() {
            return ReportRun { samples, stopped_early: true, fuel_left_kg: fuel_mass };
        }
        let weight = mass * REPORT_GRAVITY_M_S2;
        // `0.5 * Air_density * velocity ** 2 * cd * Cross_section_Area`, left to right; x ** 2
        // is C's pow(x, 2.0), which is correctly rounded and so equals x * x.
        let drag = 0.5 * REPORT_AIR_DENSITY_KG_M3 * (velocity * velocity) * cd * area;
        let net_force = if fuel_mass > 0.0 {
            let net = thrust - drag - weight;
            fuel_mass -= burn_rate * dt;
            mass -= burn_rate * dt;
            net
        } else {
            -drag - weight
        };
        let acceleration = net_force / mass;
        velocity += acceleration * dt;
        altitude += velocity * dt;
        samples.push(ReportSample {
            t_s: time,
            altitude_m: altitude,
            velocity_m_s: velocity,
            acceleration_m_s2: acceleration,
        });
        time += dt;
    }
    ReportRun { samples, stopped_early: false, fuel_left_kg: fuel_mass }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reports_example_shows_its_defects() {
        let run = report_algorithm(&Inputs::default());
        assert!(!run.stopped_early);
        // The report's printed figures (the report: apogee about 40 063 m, impact about 31 km/s).
        assert!((run.apogee_m() - 40_063.0).abs() < 1.0, "{}", run.apogee_m());
        assert!(run.impact_speed_m_s().unwrap() > 30_000.0);
        let last = run.samples.last().unwrap();
        assert!(last.altitude_m < 0.0, "the last sample is below ground");
        assert_eq!(run.samples[0].t_s, 0.0, "time one step behind: the first state is after dt");
        assert!(run.samples[0].altitude_m > 0.0);
    }

    #[test]
    fn a_rocket_too_heavy_sinks_through_the_pad_at_once() {
        let run = report_algorithm(&Inputs { thrust_n: 4_000.0, ..Inputs::default() });
        assert_eq!(run.samples.len(), 1);
        assert!(run.samples[0].altitude_m < 0.0);
    }

    #[test]
    fn a_loop_that_would_never_end_is_stopped() {
        let run = report_algorithm(&Inputs { burn_rate_kg_s: 0.0, ..Inputs::default() });
        assert!(run.stopped_early && run.samples.len() == MAX_STEPS);
        assert_eq!(run.impact_speed_m_s(), None);
        let never = report_algorithm(&Inputs { dt_s: 0.0, ..Inputs::default() });
        assert!(never.stopped_early && never.samples.is_empty());
    }
}
