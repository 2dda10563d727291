//! Angles in degrees, as the scenario gives them: sine and cosine exact at every quarter turn
//! (an east rail has no northward part at all, not 6e-17 of one), and the same bits on every
//! platform (the platforms' own `sin` and `atan2` differ in their last bits, and the page and
//! the command line must give the same landing point).

/// sin and cos of `degrees` (a scenario's angles lie from 0 to 360°; far larger ones lose
/// the exactness of their reduction). The angle is reduced exactly to the nearest quarter
/// turn and a remainder of at most 45°, whose sine and cosine are their Taylor series to the term below
/// 1e-17 (x¹⁹/19! and x¹⁸/18! at π/4: Abramowitz & Stegun 4.3.65–66); the quarter turn then
/// swaps and signs them exactly.
pub fn sin_cos_deg(degrees: f64) -> (f64, f64) {
    let quarter = (degrees / 90.0).round();
    let x = (degrees - 90.0 * quarter).to_radians();
    let x2 = x * x;
    // Horner's rule from the smallest term up.
    let (mut sin, mut cos) = (0.0, 0.0);
    for k in (1..=9).rev() {
        let k = f64::from(k);
        sin = (1.0 - sin) * x2 / ((2.0 * k) * (2.0 * k + 1.0));
        cos = (1.0 - cos) * x2 / ((2.0 * k - 1.0) * (2.0 * k));
    }
    let (sin, cos) = (x * (1.0 - sin), 1.0 - cos);
    // `quarter` is a whole number (saturated to an i64 beyond its range).
    match (quarter as i64).rem_euclid(4) {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// `degrees` as a bearing in [0, 360) (without `rem_euclid`, whose `fmod` costs the page's
/// bundle a kilobyte).
pub fn bearing_deg(degrees: f64) -> f64 {
    let turned = degrees - 360.0 * (degrees / 360.0).floor();
    // A rounding can leave 360 itself (for −1e-17): that is north.
    if turned >= 360.0 {
        0.0
    } else {
        turned
    }
}

/// The angle of (x, y) from the x axis towards the y axis, degrees in (−180, 180], by
/// libm's `atan2` (the same bits on every platform).
pub fn atan2_deg(y: f64, x: f64) -> f64 {
    libm::atan2(y, x).to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turns_are_exact_and_the_rest_within_a_few_ulps_of_the_platform() {
        for degrees in [0.0, 90.0, 180.0, 270.0, 360.0, -90.0, 450.0] {
            let (sin, cos) = sin_cos_deg(degrees);
            assert!(sin.fract() == 0.0 && cos.fract() == 0.0, "{degrees}°: {sin} {cos}");
            assert_eq!(sin * sin + cos * cos, 1.0);
        }
        assert_eq!(sin_cos_deg(90.0), (1.0, 0.0));
        assert_eq!(sin_cos_deg(270.0), (-1.0, 0.0));
        for tenth in -3600..=7200 {
            let degrees = f64::from(tenth) / 10.0 + 0.0123;
            let (sin, cos) = sin_cos_deg(degrees);
            // The platform's on the angle reduced to ±180° (exactly), whose conversion to
            // radians is then off by at most an ulp of π: a few ulps of 1 in the values.
            let reduced = degrees - 360.0 * (degrees / 360.0).round();
            let (s, c) = reduced.to_radians().sin_cos();
            let ulps = |a: f64, b: f64| (a - b).abs() / f64::EPSILON;
            assert!(ulps(sin, s) <= 4.0 && ulps(cos, c) <= 4.0, "{degrees}°: {sin} {s} {cos} {c}");
        }
    }

    #[test]
    fn bearings_are_folded_into_one_turn() {
        for (degrees, bearing) in
            [(0.0, 0.0), (360.0, 0.0), (-90.0, 270.0), (725.0, 5.0), (-1e-17, 0.0)]
        {
            assert_eq!(bearing_deg(degrees), bearing, "{degrees}");
        }
        assert_eq!(bearing_deg(359.5), 359.5);
    }

    #[test]
    fn the_angle_of_a_vector_is_measured_from_its_first_axis() {
        assert_eq!(atan2_deg(1.0, 0.0), 90.0);
        assert_eq!(atan2_deg(0.0, -1.0), 180.0);
        assert!((atan2_deg(1.0, 1.0) - 45.0).abs() < 1e-14);
    }
}
