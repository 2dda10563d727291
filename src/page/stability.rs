//! The rules of the page's "The rocket's shape": the margin in plain words, a shape to start
//! from, and the range each slider of the shape drags over.

use crate::sim::barrowman::{Fins, Nose, NoseShape};
use crate::sim::format_significant;
use crate::sim::member::RocketMember;
use crate::sim::shape::{diameter_of_area_m, RocketShape, MARGINAL_CAL};

/// How a margin reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// 1 caliber or more.
    Stable,
    /// From 0 to 1 caliber.
    Marginal,
    /// Below 0: the CP is ahead of the CG.
    Unstable,
}

/// A margin above this many calibers turns the rocket hard into the wind (over-stable, the
/// usual word for it; 1 to 2 is the usual aim, physics.md §7).
const OVER_STABLE_CAL: f64 = 3.0;

/// `margin_cal` in plain words, with its verdict: "stable: 1.4 calibers".
pub fn margin_words(margin_cal: f64) -> (Verdict, String) {
    let calibers = |value: f64| format!("{} calibers", format_significant(value, 2));
    if margin_cal < 0.0 {
        (Verdict::Unstable, format!("unstable: it will tumble ({})", calibers(margin_cal)))
    } else if margin_cal < MARGINAL_CAL {
        let words = format!("marginal: {} (1 to 2 is the usual aim)", calibers(margin_cal));
        (Verdict::Marginal, words)
    } else if margin_cal > OVER_STABLE_CAL {
        let words = format!("very stable: {}, it turns hard into the wind", calibers(margin_cal));
        (Verdict::Stable, words)
    } else {
        (Verdict::Stable, format!("stable: {}", calibers(margin_cal)))
    }
}

/// A shape to start from for a body of cross-section `area_m2`: the Estes Alpha III's
/// proportions (OpenRocket's test rocket: 10.9 diameters long, an ogive nose of 2.8, three
/// fins), scaled to the body's diameter. Its margin is about 1.7 calibers at any size.
pub fn starting_shape(area_m2: f64) -> RocketShape {
    let d = diameter_of_area_m(area_m2);
    let length_m = 10.9 * d;
    let root_chord_m = 2.02 * d;
    RocketShape {
        length_m,
        nose: Nose { shape: NoseShape::Ogive, length_m: 2.82 * d },
        fins: Fins {
            count: 3,
            root_chord_m,
            tip_chord_m: 1.21 * d,
            span_m: 2.02 * d,
            sweep_m: 0.81 * d,
            position_m: length_m - root_chord_m,
        },
        cg_m: 0.663 * length_m,
        cg_burnout_m: 0.615 * length_m,
        inertia_kg_m2: None,
        inertia_burnout_kg_m2: None,
    }
}

/// The range a slider of `member` drags over, and its step, m: in body diameters for the
/// rocket's and its parts' sizes (so that a model rocket and a sounding rocket both fill the
/// slider), along the rocket for the stations. A typed value may lie beyond it.
pub fn slider_range(member: RocketMember, shape: &RocketShape, area_m2: f64) -> (f64, f64, f64) {
    let d = diameter_of_area_m(area_m2);
    let (min, max) = match member {
        RocketMember::Length => (3.0 * d, 40.0 * d),
        RocketMember::NoseLength => (0.5 * d, 8.0 * d),
        RocketMember::RootChord | RocketMember::TipChord | RocketMember::Sweep => (0.0, 6.0 * d),
        RocketMember::Span => (0.0, 5.0 * d),
        RocketMember::FinPosition | RocketMember::Cg | RocketMember::CgBurnout => {
            (0.0, shape.length_m)
        }
        // Inertias and the fin count have no slider.
        _ => (0.0, 0.0),
    };
    (min, max, round_step(d / 20.0))
}

/// The largest of 1, 2 or 5 times a power of ten not above `step`.
fn round_step(step: f64) -> f64 {
    let decade = 10f64.powf(step.log10().floor());
    [5.0, 2.0, 1.0].into_iter().map(|m| m * decade).find(|s| *s <= step).unwrap_or(decade)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margins_read_as_a_flyer_says_them() {
        assert_eq!(margin_words(1.42), (Verdict::Stable, "stable: 1.4 calibers".into()));
        assert_eq!(margin_words(0.6).0, Verdict::Marginal);
        assert!(margin_words(0.6).1.starts_with("marginal: 0.6 calibers"));
        assert_eq!(
            margin_words(-0.83),
            (Verdict::Unstable, "unstable: it will tumble (-0.83 calibers)".into())
        );
        assert!(margin_words(4.56).1.starts_with("very stable: 4.6 calibers"));
    }

    #[test]
    fn the_starting_shape_is_stable_at_any_size_and_valid() {
        for area_m2 in [0.000483, 0.0126677, 1.0] {
            let shape = starting_shape(area_m2);
            let margin = shape.stability(area_m2).margin_cal;
            assert!((1.5..2.0).contains(&margin), "{area_m2} m²: {margin}");
            let mut scenario =
                crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
            (scenario.area_m2, scenario.rocket) = (area_m2, Some(shape));
            assert_eq!(scenario.validate().map_err(|e| e.member), Ok(()), "{area_m2} m²");
        }
    }

    #[test]
    fn sliders_span_the_body_in_diameters_with_round_steps() {
        let area_m2 = 0.000483; // 24.8 mm
        let shape = starting_shape(area_m2);
        let (min, max, step) = slider_range(RocketMember::Length, &shape, area_m2);
        assert!((min - 0.0744).abs() < 1e-3 && (max - 0.992).abs() < 1e-3, "{min} {max}");
        assert_eq!(step, 0.001);
        assert_eq!(slider_range(RocketMember::Cg, &shape, area_m2).1, shape.length_m);
        assert_eq!(round_step(0.0063), 0.005);
        assert_eq!(round_step(0.0249), 0.02);
    }
}
