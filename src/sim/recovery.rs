//! Recovery: a parachute deployed at apogee plus a delay, or at an altitude on the way down.
//!
//! Its drag adds Cd_p · π (d/2)² to the rocket's Cd · A once deployed (Knacke, *Parachute
//! Recovery Systems Design Manual*, NWC TP 6575, 1991, §5: drag area of a canopy). The canopy
//! opens at once (no inflation time): a simplification, stated in docs/architecture.md.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// When the parachute opens.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "at", rename_all = "snake_case", deny_unknown_fields)]
pub enum Deployment {
    /// `delay_s` seconds after the last stage's burnout, as a motor's ejection charge does.
    Burnout {
        /// Delay after the last burnout, s (≥ 0): the motor's delay (5 s for a C6-5).
        delay_s: f64,
    },
    /// `delay_s` seconds after apogee.
    Apogee {
        /// Delay after apogee, s (≥ 0).
        delay_s: f64,
    },
    /// When the rocket descends through `altitude_m` after apogee (or at apogee if it is
    /// already below it).
    Altitude {
        /// Deployment altitude above the pad, m (> 0).
        altitude_m: f64,
    },
}

/// A parachute.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parachute {
    /// Drag coefficient of the canopy referred to its nominal area (about 0.75 for a round
    /// canopy, 1.5 for a cruciform or annular one).
    pub cd: f64,
    /// Nominal (flat) diameter, m.
    pub diameter_m: f64,
    /// When it opens.
    pub deploy: Deployment,
}

impl Parachute {
    /// Drag area Cd · A of the open canopy, m².
    pub fn drag_area_m2(&self) -> f64 {
        self.cd * PI * (0.5 * self.diameter_m).powi(2)
    }
}
