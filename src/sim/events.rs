//! Locating an event inside one integration step.
//!
//! An event function g(τ) of the time τ into the step is positive before the event and zero or
//! negative after it. The root is bracketed and found by the Illinois variant of regula falsi
//! (Dowell & Jarratt, BIT 11 (1971) 168–174), with a bisection every fourth iteration so the
//! bracket always shrinks. Each g(τ) is one re-integrated partial step, so the located state is
//! the integrator's own solution at that time, not an interpolation.

/// The event time is found to within this many seconds.
pub(crate) const EVENT_TIME_TOLERANCE_S: f64 = 1e-9;

/// Bound on root-finding iterations (each costs one partial step).
const MAX_ITERATIONS: u32 = 200;

/// Returns τ in (0, `step_s`] at which `g` first turns non-positive, given `g(0) = g_start > 0`
/// and `g(step_s) = g_end <= 0`. The returned τ lies on the non-positive side, within
/// [`EVENT_TIME_TOLERANCE_S`] of the root.
pub(crate) fn locate_crossing(
    g: impl Fn(f64) -> f64,
    step_s: f64,
    g_start: f64,
    g_end: f64,
) -> f64 {
    let (mut before_s, mut g_before) = (0.0, g_start);
    let (mut after_s, mut g_after) = (step_s, g_end);
    let mut last_kept_side = 0i8;
    for iteration in 0..MAX_ITERATIONS {
        if after_s - before_s <= EVENT_TIME_TOLERANCE_S || g_after == 0.0 {
            break;
        }
        let secant_s = (before_s * g_after - after_s * g_before) / (g_after - g_before);
        let bisect = iteration % 4 == 3 || !(secant_s > before_s && secant_s < after_s);
        let probe_s = if bisect { 0.5 * (before_s + after_s) } else { secant_s };
        let g_probe = g(probe_s);
        if g_probe > 0.0 {
            (before_s, g_before) = (probe_s, g_probe);
            if last_kept_side == 1 {
                g_after *= 0.5;
            }
            last_kept_side = 1;
        } else {
            (after_s, g_after) = (probe_s, g_probe);
            if last_kept_side == -1 {
                g_before *= 0.5;
            }
            last_kept_side = -1;
        }
    }
    after_s
}

/// Returns `(t, q(t))` with `q` largest over `[start_s, end_s]`, for a `q` with one maximum
/// there: the bracket is shrunk to [`EVENT_TIME_TOLERANCE_S`], but a maximum is flat, so t is
/// known only to about √ε of the time scale where q(t) is exact to rounding (a maximum at an end is
/// approached to within the tolerance; callers compare with the ends' own values). Golden-
/// section search (J. Kiefer, "Sequential minimax search for a maximum", Proc. AMS 4 (1953)
/// 502–506; Press et al., *Numerical Recipes*, 3rd ed., §10.2): no derivative needed, and the
/// bracket shrinks by 0.618 per evaluation whatever `q` does, NaN included.
pub(crate) fn locate_maximum(q: impl Fn(f64) -> f64, start_s: f64, end_s: f64) -> (f64, f64) {
    /// (√5 − 1) / 2.
    const SHRINK: f64 = 0.618_033_988_749_894_8;
    let (mut low_s, mut high_s) = (start_s, end_s);
    let mut left_s = high_s - SHRINK * (high_s - low_s);
    let mut right_s = low_s + SHRINK * (high_s - low_s);
    let (mut q_left, mut q_right) = (q(left_s), q(right_s));
    for _ in 0..MAX_ITERATIONS {
        if high_s - low_s <= EVENT_TIME_TOLERANCE_S {
            break;
        }
        if q_left >= q_right {
            (high_s, right_s, q_right) = (right_s, left_s, q_left);
            left_s = high_s - SHRINK * (high_s - low_s);
            q_left = q(left_s);
        } else {
            (low_s, left_s, q_left) = (left_s, right_s, q_right);
            right_s = low_s + SHRINK * (high_s - low_s);
            q_right = q(right_s);
        }
    }
    if q_left >= q_right {
        (left_s, q_left)
    } else {
        (right_s, q_right)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_linear_root() {
        let tau = locate_crossing(|t| 1.0 - 4.0 * t, 1.0, 1.0, -3.0);
        assert!((tau - 0.25).abs() <= EVENT_TIME_TOLERANCE_S);
        assert!(1.0 - 4.0 * tau <= 0.0);
    }

    #[test]
    fn finds_root_of_flat_cubic() {
        let g = |t: f64| (0.7 - t).powi(3);
        let tau = locate_crossing(g, 1.0, g(0.0), g(1.0));
        assert!((tau - 0.7).abs() <= 1e-6, "{tau}");
    }

    #[test]
    fn finds_the_maximum_of_a_parabola_and_of_a_ramp() {
        let (t, q) = locate_maximum(|t| 3.0 - (t - 0.37) * (t - 0.37), 0.0, 1.0);
        // A maximum is flat: q(t*) − q(t* ± δ) drops below rounding for δ ≈ √ε, so its time is
        // known to about 1e-8 where its value is exact.
        assert!((t - 0.37).abs() <= 1e-7 && (q - 3.0).abs() < 1e-15, "{t}");
        let (t, _) = locate_maximum(|t| t, 2.0, 5.0);
        assert!(5.0 - t <= EVENT_TIME_TOLERANCE_S, "{t}");
        let (t, _) = locate_maximum(|_| f64::NAN, 2.0, 5.0);
        assert!((2.0..=5.0).contains(&t));
    }

    #[test]
    fn survives_nan() {
        let tau = locate_crossing(|_| f64::NAN, 1.0, 1.0, -1.0);
        assert!((0.0..=1.0).contains(&tau));
    }
}
