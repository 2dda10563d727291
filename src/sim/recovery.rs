//! Recovery: a parachute deployed at apogee plus a delay, or at an altitude on the way down.
//!
//! Its drag adds Cd_p · π (d/2)² to the rocket's Cd · A once deployed (Knacke, *Parachute
//! Recovery Systems Design Manual*, NWC TP 6575, 1991, §5: drag area of a canopy). The canopy
//! opens at once (no inflation time): a simplification, stated in docs/architecture.md.

use crate::tagged::{read_once, required, Tagged};
use serde::de::{Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The descent rate usually aimed at for a model rocket under its parachute, m/s: slower, it
/// drifts far; faster, it lands hard (`shared/reference/physics.md` §6).
pub const USUAL_DESCENT_RATE_M_S: [f64; 2] = [3.5, 4.5];

/// When the parachute opens.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "at", rename_all = "snake_case")]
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

impl<'de> Deserialize<'de> for Deployment {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(DeploymentVisitor)
    }
}

struct DeploymentVisitor;

impl<'de> Visitor<'de> for DeploymentVisitor {
    type Value = Deployment;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a deployment (an object with its \"at\")")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Deployment, A::Error> {
        let (mut tagged, mut delay, mut altitude) = (Tagged::new("at"), None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "delay_s" => read_once(&mut map, &mut delay, "delay_s")?,
                "altitude_m" => read_once(&mut map, &mut altitude, "altitude_m")?,
                _ => tagged.read_other(&mut map, key)?,
            }
        }
        let given = [("delay_s", delay.is_some()), ("altitude_m", altitude.is_some())];
        let kinds = &["burnout", "apogee", "altitude"];
        let members: [&'static [&'static str]; 3] = [&["delay_s"], &["delay_s"], &["altitude_m"]];
        Ok(match tagged.kind(kinds, &members, &given)? {
            0 => Deployment::Burnout { delay_s: required(delay, "delay_s")? },
            1 => Deployment::Apogee { delay_s: required(delay, "delay_s")? },
            _ => Deployment::Altitude { altitude_m: required(altitude, "altitude_m")? },
        })
    }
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
