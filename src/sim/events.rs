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

/// Relative precision of a located maximum's time: about √ε. A maximum is flat, so q(t* ± δ)
/// differs from q(t*) by less than rounding for smaller δ; its value is then exact to rounding.
const MAXIMUM_TIME_PRECISION: f64 = 1.5e-8;

/// The absolute floor of that precision, s (for a maximum at t ≈ 0).
const MAXIMUM_TIME_FLOOR_S: f64 = 1e-12;

/// Returns `(t, q(t))` with `q` largest over `[start_s, end_s]`, given `at_s` inside the
/// bracket where `q(at_s) = q_at` is the largest value known so far (e.g. the largest step end),
/// for a `q` with one maximum there. Brent's method (R. P. Brent, *Algorithms for Minimization
/// without Derivatives*, Prentice-Hall 1973, ch. 5; as `brent` in Press et al., *Numerical
/// Recipes*, 3rd ed., §10.3): parabolic steps through the three best points where they behave,
/// golden-section steps where they do not, so a smooth maximum takes a handful of evaluations
/// and any `q`, NaN included, at most [`MAX_ITERATIONS`]. Never worse than `(at_s, q_at)`.
pub(crate) fn locate_maximum(
    q: impl Fn(f64) -> f64,
    (start_s, end_s): (f64, f64),
    (at_s, q_at): (f64, f64),
) -> (f64, f64) {
    /// (3 − √5) / 2: the golden section's smaller part.
    const GOLDEN: f64 = 0.381_966_011_250_105_1;
    // Minimises −q; x the best point, w the second best, v the previous w.
    let (mut low_s, mut high_s) = (start_s, end_s);
    let (mut x, mut w, mut v) = (at_s, at_s, at_s);
    let (mut fx, mut fw, mut fv) = (-q_at, -q_at, -q_at);
    // The step taken last (d) and the one before (e).
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..MAX_ITERATIONS {
        let middle_s = 0.5 * (low_s + high_s);
        let tol1 = MAXIMUM_TIME_PRECISION * x.abs() + MAXIMUM_TIME_FLOOR_S;
        let tol2 = 2.0 * tol1;
        if (x - middle_s).abs() <= tol2 - 0.5 * (high_s - low_s) {
            break;
        }
        let golden = |x: f64| if x >= middle_s { low_s - x } else { high_s - x };
        if e.abs() > tol1 {
            // The parabola through (x, fx), (w, fw), (v, fv): its vertex is x + p / q.
            let r = (x - w) * (fx - fv);
            let mut q_ = (x - v) * (fx - fw);
            let mut p = (x - v) * q_ - (x - w) * r;
            q_ = 2.0 * (q_ - r);
            if q_ > 0.0 {
                p = -p;
            }
            q_ = q_.abs();
            let previous = e;
            e = d;
            let acceptable = p.abs() < (0.5 * q_ * previous).abs()
                && p > q_ * (low_s - x)
                && p < q_ * (high_s - x);
            if acceptable {
                d = p / q_;
                let u = x + d;
                if u - low_s < tol2 || high_s - u < tol2 {
                    d = tol1.copysign(middle_s - x);
                }
            } else {
                e = golden(x);
                d = GOLDEN * e;
            }
        } else {
            e = golden(x);
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let fu = -q(u);
        // Strictly better only: on a plateau flat to rounding (a speed approaching its
        // terminal value at landing) the point given stays, with its time.
        if fu < fx {
            if u >= x {
                low_s = x;
            } else {
                high_s = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                low_s = u;
            } else {
                high_s = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, -fx)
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
    fn finds_the_maximum_of_a_parabola_a_smooth_peak_and_a_ramp() {
        let calls = std::cell::Cell::new(0);
        let parabola = |t: f64| {
            calls.set(calls.get() + 1);
            3.0 - (t - 0.37) * (t - 0.37)
        };
        let (t, q) = locate_maximum(parabola, (0.0, 1.0), (0.5, parabola(0.5)));
        // A maximum is flat: its time is known to about √ε where its value is exact.
        assert!((t - 0.37).abs() <= 1e-7 && (q - 3.0).abs() < 1e-15, "{t}");
        // Golden-section search alone takes 40 to shrink the bracket as far.
        assert!(calls.get() <= 25, "{} evaluations", calls.get());
        let peak = |t: f64| (-(t - 1.234f64).powi(2)).exp() * (1.0 + 0.1 * t);
        let (t, q) = locate_maximum(peak, (0.0, 3.0), (1.0, peak(1.0)));
        let slope = |t: f64| (peak(t + 1e-6) - peak(t - 1e-6)) / 2e-6;
        assert!(slope(t).abs() < 1e-6 && q >= peak(1.0), "{t}");
        let (t, q) = locate_maximum(|t| t, (2.0, 5.0), (4.0, 4.0));
        assert!(5.0 - t <= 1e-6 && q == t, "{t}");
        let (t, q) = locate_maximum(|_| f64::NAN, (2.0, 5.0), (3.0, 1.0));
        assert_eq!((t, q), (3.0, 1.0), "never worse than the point given");
    }

    #[test]
    fn survives_nan() {
        let tau = locate_crossing(|_| f64::NAN, 1.0, 1.0, -1.0);
        assert!((0.0..=1.0).contains(&tau));
    }
}
