//! The rocket's shape (`shared/reference/physics.md` §7): its body, nose and fins, where its
//! centre of gravity lies and how hard it is to turn. From these come its centre of pressure
//! and static margin (Barrowman, `barrowman.rs`), and the flight of a body that turns into
//! the wind at its own rate (`turning.rs`) instead of at once.
//!
//! Lengths are from the nose tip along the axis, m. The reference diameter is the body's, from
//! the scenario's cross-sectional area (d = √(4A/π)).

use crate::barrowman::{aerodynamics, static_margin_cal, Fins, Nose, NOSE_CN_ALPHA_PER_RAD};
use serde::{Deserialize, Serialize};

/// The rocket as a body: what §7 needs beyond §6's point mass.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RocketShape {
    /// Length from the nose tip to the body's end, m.
    pub length_m: f64,
    /// The nose.
    pub nose: Nose,
    /// The fins.
    pub fins: Fins,
    /// Centre of gravity at liftoff (motor in), from the nose tip, m.
    pub cg_m: f64,
    /// Centre of gravity at burnout, m.
    pub cg_burnout_m: f64,
    /// Moment of inertia about a transverse axis through the CG at liftoff, kg m² (a uniform
    /// rod's m L²/12 when omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_kg_m2: Option<f64>,
    /// The same at burnout, kg m² (a uniform rod's when omitted).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia_burnout_kg_m2: Option<f64>,
}

/// Where a shape's aerodynamic forces act, against its centre of gravity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stability {
    /// The nose's and the fins' normal-force slopes summed, per radian.
    pub cn_alpha_per_rad: f64,
    /// The centre of pressure from the nose tip at Mach 0, m.
    pub cp_m: f64,
    /// The static margin at liftoff, calibers.
    pub margin_cal: f64,
    /// The static margin at burnout, calibers.
    pub margin_burnout_cal: f64,
}

/// The margin below which a rocket is called marginal, calibers: one body diameter, the lower
/// end of the usual 1–2 (physics.md §7).
pub const MARGINAL_CAL: f64 = 1.0;

/// The body's diameter of cross-section `area_m2`, m.
pub fn diameter_of_area_m(area_m2: f64) -> f64 {
    (4.0 * area_m2 / std::f64::consts::PI).sqrt()
}

impl RocketShape {
    /// The shape's stability on a body of cross-section `area_m2`.
    pub fn stability(&self, area_m2: f64) -> Stability {
        let diameter_m = diameter_of_area_m(area_m2);
        let aero = aerodynamics(&self.nose, &self.fins, diameter_m);
        Stability {
            cn_alpha_per_rad: aero.cn_alpha_per_rad,
            cp_m: aero.cp_m,
            margin_cal: static_margin_cal(aero.cp_m, self.cg_m, diameter_m),
            margin_burnout_cal: static_margin_cal(aero.cp_m, self.cg_burnout_m, diameter_m),
        }
    }

    /// The moments of inertia at liftoff and at burnout, kg m², for a rocket of
    /// `liftoff_mass_kg` that weighs `burnt_mass_kg` with its propellant burnt: the shape's,
    /// or where it leaves one out a uniform rod's, m L²/12.
    pub fn inertias_kg_m2(&self, liftoff_mass_kg: f64, burnt_mass_kg: f64) -> [f64; 2] {
        let rod = |mass_kg: f64| mass_kg * self.length_m * self.length_m / 12.0;
        [
            self.inertia_kg_m2.unwrap_or_else(|| rod(liftoff_mass_kg)),
            self.inertia_burnout_kg_m2.unwrap_or_else(|| rod(burnt_mass_kg)),
        ]
    }

    /// Each lifting surface's normal-force slope (per radian) and station (m from the tip):
    /// the nose, then the fins (a slope of 0 without fins).
    pub(crate) fn surfaces(&self, diameter_m: f64) -> [Surface; 2] {
        let fins = if self.fins.count == 0 { 0.0 } else { self.fins.cn_alpha_per_rad(diameter_m) };
        [
            Surface {
                cn_alpha_per_rad: NOSE_CN_ALPHA_PER_RAD,
                station_m: self.nose.shape.cp_fraction() * self.nose.length_m,
            },
            Surface { cn_alpha_per_rad: fins, station_m: self.fins.cp_m() },
        ]
    }
}

/// One lifting surface: its normal-force slope and where it acts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Surface {
    /// Per radian, on the body's cross-section.
    pub cn_alpha_per_rad: f64,
    /// From the nose tip, m.
    pub station_m: f64,
}

/// The shape resolved for a flight: its surfaces, and its centre of gravity and inertia from
/// liftoff to burnout. Both move linearly with the propellant burnt (physics.md §7): they are
/// interpolated on the mass, from the liftoff mass to the mass with every propellant burnt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Body {
    pub surfaces: [Surface; 2],
    /// Cross-sectional area, m².
    pub area_m2: f64,
    liftoff_mass_kg: f64,
    burnt_mass_kg: f64,
    cg_m: [f64; 2],
    inertia_kg_m2: [f64; 2],
}

/// Where the mass is at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MassPoint {
    /// Centre of gravity from the nose tip, m.
    pub cg_m: f64,
    /// Transverse moment of inertia about it, kg m².
    pub inertia_kg_m2: f64,
}

impl Body {
    /// The body of `shape` on a cross-section `area_m2`, for a rocket of `liftoff_mass_kg`
    /// that weighs `burnt_mass_kg` once every propellant is burnt.
    pub fn new(
        shape: &RocketShape,
        area_m2: f64,
        liftoff_mass_kg: f64,
        burnt_mass_kg: f64,
    ) -> Body {
        Body {
            surfaces: shape.surfaces(diameter_of_area_m(area_m2)),
            area_m2,
            liftoff_mass_kg,
            burnt_mass_kg,
            cg_m: [shape.cg_m, shape.cg_burnout_m],
            inertia_kg_m2: shape.inertias_kg_m2(liftoff_mass_kg, burnt_mass_kg),
        }
    }

    /// A body without lift (for equations that are never flown without one).
    pub fn none() -> Body {
        let surface = Surface { cn_alpha_per_rad: 0.0, station_m: 0.0 };
        Body {
            surfaces: [surface; 2],
            area_m2: 0.0,
            liftoff_mass_kg: 0.0,
            burnt_mass_kg: 0.0,
            cg_m: [0.0; 2],
            inertia_kg_m2: [1.0; 2],
        }
    }

    /// The centre of gravity and inertia at total mass `mass_kg`.
    pub fn mass_point(&self, mass_kg: f64) -> MassPoint {
        let propellant_kg = self.liftoff_mass_kg - self.burnt_mass_kg;
        let burnt = if propellant_kg > 0.0 {
            ((self.liftoff_mass_kg - mass_kg) / propellant_kg).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let between = |[start, end]: [f64; 2]| start + burnt * (end - start);
        MassPoint { cg_m: between(self.cg_m), inertia_kg_m2: between(self.inertia_kg_m2) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::barrowman::tests::{FINS, NOSE};

    /// physics.md §7's reference rocket (its nose and fins as Barrowman's tests have them).
    fn reference() -> RocketShape {
        RocketShape {
            length_m: 2.5,
            nose: NOSE,
            fins: FINS,
            cg_m: 1.475,
            cg_burnout_m: 1.3,
            inertia_kg_m2: Some(11.22),
            inertia_burnout_kg_m2: Some(8.35),
        }
    }

    #[test]
    fn the_reference_rockets_margins_are_rocketpys() {
        let area_m2 = std::f64::consts::PI * 0.0635 * 0.0635;
        let stability = reference().stability(area_m2);
        // RocketPy 1.13 quotes 4.55 calibers at liftoff (physics.md §7): to half its last digit.
        assert!((stability.margin_cal - 4.55).abs() < 0.005, "{stability:?}");
        // The CG moves 0.175 m forward, 1.378 calibers of 0.127 m.
        let moved = stability.margin_burnout_cal - stability.margin_cal;
        assert!((moved - 0.175 / 0.127).abs() < 1e-12, "{moved}");
    }

    #[test]
    fn the_mass_point_moves_with_the_propellant_burnt_and_stops_at_its_ends() {
        let body = Body::new(&reference(), 0.012668, 20.0, 17.0);
        assert_eq!(body.mass_point(20.0), MassPoint { cg_m: 1.475, inertia_kg_m2: 11.22 });
        assert_eq!(body.mass_point(17.0), MassPoint { cg_m: 1.3, inertia_kg_m2: 8.35 });
        let half = body.mass_point(18.5);
        assert!((half.cg_m - 1.3875).abs() < 1e-12 && (half.inertia_kg_m2 - 9.785).abs() < 1e-12);
        // A dropped stage or a rounding below the burnt mass: the burnout's.
        assert_eq!(body.mass_point(10.0), body.mass_point(17.0));
    }

    #[test]
    fn omitted_inertias_are_a_uniform_rods() {
        let shape = RocketShape { inertia_kg_m2: None, inertia_burnout_kg_m2: None, ..reference() };
        let body = Body::new(&shape, 0.012668, 12.0, 6.0);
        assert_eq!(body.mass_point(12.0).inertia_kg_m2, 12.0 * 2.5 * 2.5 / 12.0);
        assert_eq!(body.mass_point(6.0).inertia_kg_m2, 6.0 * 2.5 * 2.5 / 12.0);
    }
}
