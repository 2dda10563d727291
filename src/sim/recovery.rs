//! Recovery: a parachute deployed at apogee plus a delay, or at an altitude on the way down.
//!
//! Its drag adds Cd_p · π (d/2)² to the rocket's Cd · A once deployed (Knacke, *Parachute
//! Recovery Systems Design Manual*, NWC TP 6575, 1991, §5: drag area of a canopy). The canopy
//! opens at once (no inflation time): a simplification, stated in the README.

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

    /// Problems with the values, as `(field, message)`.
    pub fn problem(&self) -> Option<(&'static str, String)> {
        let bad = |v: f64| !(v.is_finite() && v >= 0.0);
        if bad(self.cd) {
            return Some(("cd", format!("must be a finite number ≥ 0, not {}", self.cd)));
        }
        if bad(self.diameter_m) {
            return Some((
                "diameter_m",
                format!("must be a finite number ≥ 0, not {}", self.diameter_m),
            ));
        }
        match self.deploy {
            Deployment::Apogee { delay_s } | Deployment::Burnout { delay_s } if bad(delay_s) => {
                Some(("deploy.delay_s", format!("must be a finite number ≥ 0, not {delay_s}")))
            }
            Deployment::Altitude { altitude_m }
                if !(altitude_m.is_finite() && altitude_m > 0.0) =>
            {
                Some((
                    "deploy.altitude_m",
                    format!("must be a finite number > 0, not {altitude_m}"),
                ))
            }
            _ => None,
        }
    }
}
