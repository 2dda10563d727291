//! Drag coefficient models: constant, or a piecewise-linear table against Mach number.

use crate::tagged::{read_once, required, Tagged};
use serde::de::{Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};

/// Drag area of the rocket and its open parachute, m²: Cd·A + Cd_p·A_p. Drag areas of bodies
/// in series along the flow add (the drag equation of NASA Glenn, "Drag Equation", applied to
/// each; the parachute's `chute_drag_area_m2` is 0 while it is stowed).
#[inline(always)]
pub(crate) fn drag_area_m2(cd: f64, area_m2: f64, chute_drag_area_m2: f64) -> f64 {
    cd * area_m2 + chute_drag_area_m2
}

/// The rocket's drag coefficient (referred to the cross-sectional area).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DragModel {
    /// The same Cd at every speed (the report).
    Constant {
        /// Drag coefficient, dimensionless.
        cd: f64,
    },
    /// Cd interpolated linearly between `(Mach, Cd)` points, held at the end values outside.
    MachTable {
        /// `(Mach, Cd)` pairs with increasing Mach numbers.
        points: Vec<(f64, f64)>,
    },
}

impl<'de> Deserialize<'de> for DragModel {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(DragVisitor)
    }
}

struct DragVisitor;

impl<'de> Visitor<'de> for DragVisitor {
    type Value = DragModel;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a drag model (an object with its kind)")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<DragModel, A::Error> {
        let (mut tagged, mut cd, mut points) = (Tagged::new("kind"), None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "cd" => read_once(&mut map, &mut cd, "cd")?,
                "points" => read_once(&mut map, &mut points, "points")?,
                _ => tagged.read_other(&mut map, key)?,
            }
        }
        let given = [("cd", cd.is_some()), ("points", points.is_some())];
        let kinds = &["constant", "mach_table"];
        Ok(match tagged.kind(kinds, &[&["cd"], &["points"]], &given)? {
            0 => DragModel::Constant { cd: required(cd, "cd")? },
            _ => DragModel::MachTable { points: required(points, "points")? },
        })
    }
}

impl Default for DragModel {
    fn default() -> Self {
        DragModel::Constant { cd: 0.2 }
    }
}

impl DragModel {
    /// A typical slender-rocket transonic rise (shape after Stine & Stine, *Handbook of Model
    /// Rocketry*, 7th ed., ch. 16, and OpenRocket's component drag estimates): subsonic 0.45,
    /// peak 0.75 near Mach 1.05, easing to 0.50 by Mach 3.
    pub fn transonic_example() -> DragModel {
        DragModel::MachTable {
            points: vec![(0.0, 0.45), (0.8, 0.47), (1.05, 0.75), (1.5, 0.62), (3.0, 0.5)],
        }
    }

    /// Cd at Mach number `mach`.
    #[inline]
    pub fn cd_at(&self, mach: f64) -> f64 {
        match self {
            DragModel::Constant { cd } => *cd,
            DragModel::MachTable { points } => interpolate(points, mach),
        }
    }
}

/// Piecewise-linear interpolation, constant beyond the ends (and for a NaN argument, the first
/// value).
fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let Some(&(x_first, y_first)) = points.first() else {
        return 0.0;
    };
    if x.is_nan() || x <= x_first {
        return y_first;
    }
    let upper = points.partition_point(|&(xi, _)| xi < x);
    match points.get(upper) {
        None => points[points.len() - 1].1,
        Some(&(x1, y1)) => {
            let (x0, y0) = points[upper - 1];
            y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_interpolates_and_holds_its_ends() {
        let table = DragModel::MachTable { points: vec![(0.5, 0.4), (1.0, 0.8), (2.0, 0.6)] };
        assert_eq!(table.cd_at(0.0), 0.4);
        assert_eq!(table.cd_at(0.75), 0.6000000000000001);
        assert_eq!(table.cd_at(1.0), 0.8);
        assert_eq!(table.cd_at(1.5), 0.7);
        assert_eq!(table.cd_at(9.0), 0.6);
        assert_eq!(table.cd_at(f64::NAN), 0.4);
    }
}
