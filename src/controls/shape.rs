//! The controls of the rocket's shape: their plain names, and how each reads and writes its
//! member. The centre of gravity at burnout moves with the one at liftoff (the motor's own
//! shift kept), and an inertia left out shows the uniform rod the core assumes.

use crate::sim::member::RocketMember;
use crate::sim::shape::RocketShape;
use crate::sim::Scenario;

/// The plain name the page gives a member of the shape.
pub fn shape_label(member: RocketMember) -> &'static str {
    match member {
        RocketMember::Length => "Rocket length",
        RocketMember::NoseLength => "Nose length",
        RocketMember::FinCount => "Number of fins",
        RocketMember::RootChord => "Fin length at the body",
        RocketMember::TipChord => "Fin length at the tip",
        RocketMember::Span => "Fin height",
        RocketMember::Sweep => "Fin sweep",
        RocketMember::FinPosition => "Fins start at",
        RocketMember::Cg => "Balance point",
        RocketMember::CgBurnout => "Balance point after burnout",
        RocketMember::Inertia => "Moment of inertia",
        RocketMember::InertiaBurnout => "Moment of inertia after burnout",
    }
}

/// The value the control of `member` shows, if the rocket has a shape.
pub fn read_shape(scenario: &Scenario, member: RocketMember) -> Option<f64> {
    let shape = scenario.rocket.as_ref()?;
    let fins = &shape.fins;
    let [inertia, inertia_burnout] = scenario.shape_inertias_kg_m2()?;
    Some(match member {
        RocketMember::Length => shape.length_m,
        RocketMember::NoseLength => shape.nose.length_m,
        RocketMember::FinCount => f64::from(fins.count),
        RocketMember::RootChord => fins.root_chord_m,
        RocketMember::TipChord => fins.tip_chord_m,
        RocketMember::Span => fins.span_m,
        RocketMember::Sweep => fins.sweep_m,
        RocketMember::FinPosition => fins.position_m,
        RocketMember::Cg => shape.cg_m,
        RocketMember::CgBurnout => shape.cg_burnout_m,
        RocketMember::Inertia => inertia,
        RocketMember::InertiaBurnout => inertia_burnout,
    })
}

/// Sets `member` of the rocket's shape to `value` (nothing without a shape). The fin count
/// takes the nearest whole number its list offers.
pub fn write_shape(scenario: &mut Scenario, member: RocketMember, value: f64) {
    let Some(shape) = scenario.rocket.as_mut() else { return };
    let fins = &mut shape.fins;
    match member {
        RocketMember::Length => shape.length_m = value,
        RocketMember::NoseLength => shape.nose.length_m = value,
        RocketMember::FinCount => fins.count = fin_count_of(value),
        RocketMember::RootChord => fins.root_chord_m = value,
        RocketMember::TipChord => fins.tip_chord_m = value,
        RocketMember::Span => fins.span_m = value,
        RocketMember::Sweep => fins.sweep_m = value,
        RocketMember::FinPosition => fins.position_m = value,
        RocketMember::Cg => move_cg(shape, value),
        RocketMember::CgBurnout => shape.cg_burnout_m = value,
        RocketMember::Inertia => shape.inertia_kg_m2 = Some(value),
        RocketMember::InertiaBurnout => shape.inertia_burnout_kg_m2 = Some(value),
    }
}

/// The fin counts the page offers.
pub const FIN_COUNTS: [u32; 7] = [0, 3, 4, 5, 6, 7, 8];

/// The offered fin count nearest `value` (NaN: none).
fn fin_count_of(value: f64) -> u32 {
    let distance = |count: &&u32| (f64::from(**count) - value).abs();
    FIN_COUNTS.iter().min_by(|a, b| distance(a).total_cmp(&distance(b))).copied().unwrap_or(0)
}

/// The balance point at liftoff set to `cg_m`, the one at burnout moved by as much.
fn move_cg(shape: &mut RocketShape, cg_m: f64) {
    let moved_m = cg_m - shape.cg_m;
    shape.cg_m = cg_m;
    shape.cg_burnout_m += moved_m;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::preset;

    #[test]
    fn moving_the_balance_point_moves_the_burnouts_with_it() {
        let mut scenario = shaped();
        let before = scenario.rocket.unwrap();
        write_shape(&mut scenario, RocketMember::Cg, before.cg_m + 0.01);
        let after = scenario.rocket.unwrap();
        assert!((after.cg_burnout_m - (before.cg_burnout_m + 0.01)).abs() < 1e-12);
    }

    #[test]
    fn the_fin_count_takes_the_nearest_offered_count() {
        let mut scenario = shaped();
        for (typed, count) in [(4.4, 4), (1.0, 0), (2.0, 3), (9.0, 8), (f64::NAN, 0)] {
            write_shape(&mut scenario, RocketMember::FinCount, typed);
            assert_eq!(scenario.rocket.unwrap().fins.count, count, "{typed}");
        }
    }

    #[test]
    fn every_member_reads_back_what_was_written() {
        let members = [
            RocketMember::Length,
            RocketMember::NoseLength,
            RocketMember::RootChord,
            RocketMember::TipChord,
            RocketMember::Span,
            RocketMember::Sweep,
            RocketMember::FinPosition,
            RocketMember::CgBurnout,
            RocketMember::Inertia,
            RocketMember::InertiaBurnout,
        ];
        for member in members {
            let mut scenario = shaped();
            write_shape(&mut scenario, member, 0.123);
            assert_eq!(read_shape(&scenario, member), Some(0.123), "{member:?}");
        }
        assert_eq!(read_shape(&Scenario::default(), RocketMember::Length), None);
    }

    fn shaped() -> Scenario {
        preset("estes-c6-parachute").expect("the example").scenario.clone()
    }
}
