//! Tests of [`ThrustCurve`] against curves whose thrust and impulse are known exactly.

use super::curve::{num, CurveError, ThrustCurve};

fn triangle() -> ThrustCurve {
    ThrustCurve::new(&[(1.0, 10.0), (3.0, 0.0)]).unwrap()
}

#[test]
fn analytic_triangle_thrust_is_linear_between_knots_and_zero_outside() {
    let curve = triangle();
    assert_eq!(curve.points(), &[(0.0, 0.0), (1.0, 10.0), (3.0, 0.0)]);
    assert_eq!(curve.breakpoints_s(), &[0.0, 1.0, 3.0]);
    for (t_s, expected_n) in [(-1.0, 0.0), (0.0, 0.0), (0.5, 5.0), (1.0, 10.0), (2.5, 2.5)] {
        assert!((curve.thrust_at_n(t_s) - expected_n).abs() < 1e-12, "t = {t_s}");
    }
    assert_eq!(curve.thrust_at_n(3.0), 0.0);
    assert_eq!(curve.thrust_at_n(3.5), 0.0);
    assert_eq!(curve.thrust_at_n(f64::NAN), 0.0);
}

#[test]
fn analytic_triangle_impulse_is_exact() {
    let curve = triangle();
    assert_eq!(curve.total_impulse_n_s(), 15.0);
    assert_eq!(curve.burn_time_s(), 3.0);
    assert_eq!(curve.average_thrust_n(), 5.0);
    assert_eq!(curve.peak_thrust_n(), 10.0);
    assert_eq!(curve.peak_thrust_time_s(), 1.0);
    // ∫0^0.5 10 t dt = 1.25; ∫0^2 = 5 + ∫1^2 (10 - 5 (t - 1)) dt = 5 + 7.5.
    for (t_s, expected_n_s) in [(-1.0, 0.0), (0.5, 1.25), (1.0, 5.0), (2.0, 12.5), (9.0, 15.0)] {
        assert!((curve.impulse_until_n_s(t_s) - expected_n_s).abs() < 1e-12, "t = {t_s}");
    }
}

#[test]
fn explicit_zero_first_point_gives_the_same_curve_as_implied() {
    let explicit = ThrustCurve::new(&[(0.0, 0.0), (1.0, 10.0), (3.0, 0.0)]).unwrap();
    assert_eq!(explicit, triangle());
}

#[test]
fn nonzero_last_point_is_kept_and_thrust_drops_to_zero_after_it() {
    let curve = ThrustCurve::new(&[(1.0, 4.0), (2.0, 4.0)]).unwrap();
    assert_eq!(curve.burn_time_s(), 2.0);
    assert_eq!(curve.thrust_at_n(2.0), 4.0);
    assert_eq!(curve.thrust_at_n(2.0 + 1e-9), 0.0);
    assert_eq!(curve.total_impulse_n_s(), 6.0);
}

#[test]
fn invalid_points_are_rejected_with_their_index() {
    let nan = f64::NAN;
    let cases: [(&[(f64, f64)], CurveError); 6] = [
        (&[], CurveError::Empty),
        (&[(1.0, nan)], CurveError::NotFinite { index: 0, time_s: 1.0, thrust_n: nan }),
        (&[(-1.0, 1.0)], CurveError::NegativeTime { index: 0, time_s: -1.0 }),
        (
            &[(1.0, 1.0), (2.0, -1.0)],
            CurveError::NegativeThrust { index: 1, time_s: 2.0, thrust_n: -1.0 },
        ),
        (
            &[(1.0, 1.0), (1.0, 0.0)],
            CurveError::NotIncreasing { index: 1, time_s: 1.0, previous_s: 1.0 },
        ),
        (&[(0.0, 5.0)], CurveError::NoBurnTime { index: 0 }),
    ];
    for (points, expected) in cases {
        let error = ThrustCurve::new(points).unwrap_err();
        // NaN != NaN, so compare the messages.
        assert_eq!(error.to_string(), expected.to_string());
        assert_eq!(error.index(), expected.index());
    }
}

#[test]
fn overflowing_impulse_is_an_error_not_infinity() {
    let error = ThrustCurve::new(&[(1e308, 1e308), (1.7e308, 1e308)]).unwrap_err();
    assert_eq!(error, CurveError::ImpulseNotFinite { index: 0 });
    assert_eq!(num(1e300), "1e300");
    assert_eq!(num(0.25), "0.25");
}
