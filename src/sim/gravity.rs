//! Gravity models: the report's constant g, or g falling with the inverse square of the
//! distance from the Earth's centre.

use crate::constants::GRAVITY_M_S2;
use serde::{Deserialize, Serialize};

/// Mean Earth radius R₁ = 6 371 008.8 m (IUGG mean radius; Moritz, "Geodetic Reference System
/// 1980", Bulletin Géodésique 54 (1980), and the IUGG 1980 resolution).
pub const EARTH_MEAN_RADIUS_M: f64 = 6_371_008.8;

/// How gravity varies with altitude.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GravityModel {
    /// g = 9.81 m/s² everywhere (the report).
    #[default]
    Constant,
    /// g = 9.81 m/s² · (R / (R + h))², R the mean Earth radius (Newton's law of gravitation).
    InverseSquare,
}

impl GravityModel {
    /// Both models, for selectors.
    pub const ALL: [GravityModel; 2] = [GravityModel::Constant, GravityModel::InverseSquare];

    /// A name for people.
    pub fn label(self) -> &'static str {
        match self {
            GravityModel::Constant => "Constant, 9.81 m/s²",
            GravityModel::InverseSquare => "Inverse-square with altitude",
        }
    }

    /// A short stable identifier.
    pub fn id(self) -> &'static str {
        match self {
            GravityModel::Constant => "constant",
            GravityModel::InverseSquare => "inverse_square",
        }
    }

    /// The model with identifier `id`.
    pub fn from_id(id: &str) -> Option<GravityModel> {
        GravityModel::ALL.into_iter().find(|model| model.id() == id)
    }

    /// Gravitational acceleration at `altitude_m` above the pad (sea level), m/s², downward.
    ///
    /// Altitudes below −R/2 are clamped there, so that no input divides by zero.
    #[inline]
    pub fn at(self, altitude_m: f64) -> f64 {
        match self {
            GravityModel::Constant => GRAVITY_M_S2,
            GravityModel::InverseSquare => {
                let radius_m = EARTH_MEAN_RADIUS_M + altitude_m.max(-0.5 * EARTH_MEAN_RADIUS_M);
                GRAVITY_M_S2 * (EARTH_MEAN_RADIUS_M / radius_m).powi(2)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_square_is_the_report_value_at_the_pad_and_quarter_at_one_radius() {
        assert_eq!(GravityModel::InverseSquare.at(0.0), GRAVITY_M_S2);
        let one_radius = GravityModel::InverseSquare.at(EARTH_MEAN_RADIUS_M);
        assert!((one_radius - GRAVITY_M_S2 / 4.0).abs() < 1e-12);
        assert!(GravityModel::InverseSquare.at(-1e12).is_finite());
        assert_eq!(GravityModel::Constant.at(1e6), GRAVITY_M_S2);
    }
}
