//! Dormand–Prince 5(4): an adaptive explicit Runge–Kutta integrator with error control and
//! dense output, generic over the state (it knows nothing about rockets).
//!
//! One call to [`step`] takes one accepted step, never past a caller-given stop time, so a
//! driver can end a step exactly at a scheduled event; [`AcceptedStep::state_at`] evaluates
//! the solution anywhere inside that step, for locating events by root finding. Times in s.
//!
//! Sources: J. R. Dormand & P. J. Prince, "A family of embedded Runge–Kutta formulae",
//! J. Comp. Appl. Math. 6 (1980) 19–26; Hairer, Nørsett & Wanner, *Solving Ordinary
//! Differential Equations I*, 2nd ed. (1993): tableau Table II.5.2, step-size control
//! §II.4 eqs. (4.11)–(4.13), starting step §II.4 p. 169, dense output (Shampine 1986) §II.6
//! and their `dopri5` Fortran code (coefficients `d1..d7`, `contd5`).

use crate::ode::{OdeState, System};
use thiserror::Error;

/// Stage times as fractions of the step, c₁..c₇.
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
/// Row `i` holds the weights of k₁..k₇ in the argument of stage `i + 2`; the last row is the
/// fifth-order solution b, so stage 7 is evaluated at y₁ and reused as the next k₁ (FSAL).
#[rustfmt::skip]
const A: [[f64; 7]; 6] = [
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0],
];
/// Fifth-order weights b.
const B: [f64; 7] = A[5];
/// Error weights b − b̂ (fifth minus embedded fourth order).
#[rustfmt::skip]
const E: [f64; 7] = [
    71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dense-output coefficients of Shampine (1986), as `d1..d7` in Hairer's `dopri5`.
#[rustfmt::skip]
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0, 0.0, 87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0, 701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0, 69997945.0 / 29380423.0,
];
/// Safety factor on the predicted optimal step (Hairer–Wanner eq. II.4.13, `safe = 0.9`).
const SAFETY: f64 = 0.9;
/// Largest shrink per attempt (Hairer–Wanner `facmin`, `dopri5` `fac1 = 0.2`).
const FACTOR_MIN: f64 = 0.2;
/// Largest growth per step: within the 1.5..5 range Hairer–Wanner recommend for `facmax`.
const FACTOR_MAX: f64 = 5.0;
/// A step that would end within 1 % of the stop time is stretched to end on it (as `dopri5`'s
/// `x + 1.01 h > xend`), so no sliver step follows.
const STOP_STRETCH: f64 = 1.01;

/// Error tolerances: a step is accepted when its scaled error norm is at most 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance, dimensionless, > 0. Default 1e-8: eight significant digits, far
    /// below the uncertainty of any physical model input.
    pub rtol: f64,
    /// Absolute tolerance in the state's units, > 0 (it keeps the scale positive where a
    /// component passes through zero). Default 1e-6 (µm, µm/s, mg for the rocket).
    pub atol: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance { rtol: 1e-8, atol: 1e-6 }
    }
}

/// Step-size control settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepControl {
    /// The error tolerances.
    pub tolerance: Tolerance,
    /// Smallest step, s, > 0, except a final step onto the stop time. Default 1e-12 s.
    pub min_step_s: f64,
    /// Largest step, s, > 0. Default infinity (no limit).
    pub max_step_s: f64,
    /// Rejected attempts allowed within one step before giving up. Default 20 (each
    /// rejection shrinks the step by at least 10 %, by up to 5×).
    pub max_rejections: u32,
}

impl Default for StepControl {
    fn default() -> Self {
        let tolerance = Tolerance::default();
        StepControl { tolerance, min_step_s: 1e-12, max_step_s: f64::INFINITY, max_rejections: 20 }
    }
}

/// A state whose local error can be measured: the extension of [`OdeState`] that error
/// control needs.
pub trait ErrorNorm: OdeState {
    /// The zero vector: `ZERO.advanced(dt_s, rate)` is the displacement `dt_s · rate`, so the
    /// error estimate h Σ eᵢkᵢ is formed without cancellation.
    const ZERO: Self;

    /// The zero vector of the same kind as this state (for a state that can be of several
    /// kinds; [`ErrorNorm::ZERO`] otherwise).
    fn zero(&self) -> Self {
        Self::ZERO
    }

    /// The norm of the displacement `error` of a step from `self` to `y_new`, scaled so that 1
    /// means "exactly at the tolerance" (e.g. [`scaled_rms_norm`]). NaN if anything is NaN.
    fn error_norm(&self, y_new: &Self, error: &Self, tolerance: &Tolerance) -> f64;

    /// `self` + h Σ wᵢkᵢ as a chain of `advanced`, skipping zero weights (so θ = 0, 1 are
    /// exact). A state of several kinds chooses its kind once here rather than at every term.
    fn combined(&self, h_s: f64, weights: &[f64; 7], k: &[Self::Rate; 7]) -> Self {
        combine(self, h_s, weights, k)
    }
}

/// The Hairer–Wanner norm (eq. II.4.11): √(mean((eᵢ / (atol + rtol·max(|y0ᵢ|, |y1ᵢ|)))²))
/// over the components the three slices share, computed without overflow (finite whenever
/// every ratio is); NaN if any ratio is NaN; 0 for no components.
pub fn scaled_rms_norm(error: &[f64], y0: &[f64], y1: &[f64], tolerance: &Tolerance) -> f64 {
    let scale = |a: &f64, b: &f64| tolerance.atol + tolerance.rtol * a.abs().max(b.abs());
    let ratios = || error.iter().zip(y0.iter().zip(y1)).map(|(e, (a, b))| e / scale(a, b));
    if ratios().any(f64::is_nan) {
        return f64::NAN;
    }
    let largest = ratios().fold(0.0_f64, |m, r| m.max(r.abs()));
    if largest == 0.0 || largest.is_infinite() {
        return largest;
    }
    let sum: f64 = ratios().map(|r| (r / largest).powi(2)).sum();
    largest * (sum / ratios().count() as f64).sqrt()
}

/// Why a step could not be taken.
#[derive(Clone, Copy, Debug, Error, PartialEq)]
pub enum StepError {
    /// The step needed for the tolerance is below the minimum: the solution may be blowing up,
    /// the problem may be stiff or discontinuous inside the step, or the tolerance too tight.
    #[error(
        "step size underflow at t = {t_s} s: step {step_s} s is below the minimum {min_step_s} s"
    )]
    StepSizeUnderflow {
        /// Start of the step, s.
        t_s: f64,
        /// The step that would have been needed, s.
        step_s: f64,
        /// The minimum step allowed, s.
        min_step_s: f64,
    },
    /// Every allowed attempt was rejected.
    #[error("{rejections} rejected steps in a row at t = {t_s} s (last step tried {step_s} s)")]
    TooManyRejections {
        /// Start of the step, s.
        t_s: f64,
        /// Attempts rejected.
        rejections: u32,
        /// The last step tried, s.
        step_s: f64,
    },
    /// The state, or the rates evaluated from it, are NaN or infinite at every step tried.
    #[error("the solution is not finite at t = {t_s} s")]
    NonFinite {
        /// Start of the step, s.
        t_s: f64,
    },
    /// The request itself is invalid: the step must be positive and `t_s < t_stop_s`.
    #[error("invalid step request at t = {t_s} s: step {step_s} s, stop time {t_stop_s} s")]
    InvalidRequest {
        /// Start of the step, s.
        t_s: f64,
        /// The step asked for, s.
        step_s: f64,
        /// The stop time, s.
        t_stop_s: f64,
    },
}

/// One accepted step from `t0_s` to `t1_s`, with what dense output needs.
#[derive(Clone, Copy, Debug)]
pub struct AcceptedStep<S: OdeState> {
    /// Start of the step, s.
    pub t0_s: f64,
    /// End of the step, s: equal to the stop time when the step reached it.
    pub t1_s: f64,
    /// State at `t0_s`.
    pub y0: S,
    /// Fifth-order state at `t1_s`.
    pub y1: S,
    /// Proposed size of the next step, s (within the maximum step).
    pub next_step_s: f64,
    /// Attempts rejected before this one was accepted.
    pub rejections: u32,
    h_s: f64,
    k: [S::Rate; 7],
}

impl<S: ErrorNorm> AcceptedStep<S> {
    /// The rate at `(t1_s, y1)`, already evaluated (FSAL): pass it to the next [`step`].
    pub fn rate_at_end(&self) -> S::Rate {
        self.k[6]
    }

    /// The state at `t_s` by the fourth-order continuous extension, with `t_s` clamped to
    /// the step; exactly `y0` at `t0_s` and `y1` at `t1_s`.
    pub fn state_at(&self, t_s: f64) -> S {
        if t_s <= self.t0_s {
            self.y0
        } else if t_s >= self.t1_s {
            self.y1
        } else {
            self.state_at_fraction((t_s - self.t0_s) / self.h_s)
        }
    }

    /// `contd5` of `dopri5`, y0 + θ(Δ + (1−θ)(hk₁ − Δ + θ(2Δ − hk₁ − hk₇ + (1−θ)h Σdᵢkᵢ)))
    /// with Δ = h Σbᵢkᵢ, expanded into one weight per stage.
    fn state_at_fraction(&self, theta: f64) -> S {
        let theta1 = 1.0 - theta;
        let weights: [f64; 7] = std::array::from_fn(|i| {
            let first = if i == 0 { 1.0 } else { 0.0 };
            let last = if i == 6 { 1.0 } else { 0.0 };
            let b = B[i];
            theta * (b + theta1 * (first - b + theta * (2.0 * b - first - last + theta1 * D[i])))
        });
        self.y0.combined(self.h_s, &weights, &self.k)
    }
}

/// y + h Σ wᵢkᵢ as a chain of `advanced`, skipping zero weights (so θ = 0, 1 are exact).
pub(crate) fn combine<S: OdeState>(y: &S, h_s: f64, weights: &[f64; 7], k: &[S::Rate; 7]) -> S {
    let mut sum = *y;
    for (w, rate) in weights.iter().zip(k) {
        if *w != 0.0 {
            sum = sum.advanced(h_s * w, rate);
        }
    }
    sum
}

/// The step-size factor for error norm `err` (Hairer–Wanner eq. II.4.13 with q = 4).
fn step_factor(err: f64) -> f64 {
    if err.is_nan() {
        FACTOR_MIN
    } else {
        // libm's pow, the same bits on every platform (see atmosphere.rs).
        (SAFETY * libm::pow(err, -0.2)).clamp(FACTOR_MIN, FACTOR_MAX)
    }
}

/// The stages of one step of size `h_s` ending at `t1_s`: (fifth-order y₁, the seven rates).
fn stages<S, F>(f: &F, t_s: f64, y: &S, rate: &S::Rate, h_s: f64, t1_s: f64) -> (S, [S::Rate; 7])
where
    S: OdeState,
    F: System<S>,
{
    let mut k = [*rate; 7];
    for i in 1..6 {
        let t_stage_s = if C[i] == 1.0 { t1_s } else { t_s + C[i] * h_s };
        k[i] = f.rate(t_stage_s, &combine(y, h_s, &A[i - 1], &k));
    }
    let y1 = combine(y, h_s, &B, &k);
    k[6] = f.rate(t1_s, &y1);
    (y1, k)
}

/// One attempt of size `h_s` ending at `t1_s`: (fifth-order y₁, error displacement, stages).
fn attempt<S, F>(
    f: &F,
    t_s: f64,
    y: &S,
    rate: &S::Rate,
    h_s: f64,
    t1_s: f64,
) -> (S, S, [S::Rate; 7])
where
    S: ErrorNorm,
    F: System<S>,
{
    let (y1, k) = stages(f, t_s, y, rate, h_s, t1_s);
    (y1, y.zero().combined(h_s, &E, &k), k)
}

/// One fifth-order step of fixed size `dt_s`, without error control (for convergence tests
/// and for re-integrating part of a step).
pub fn fixed_step<S, F>(f: &F, t_s: f64, y: &S, dt_s: f64, rate: &S::Rate) -> S
where
    S: OdeState,
    F: System<S>,
{
    stages(f, t_s, y, rate, dt_s, t_s + dt_s).0
}

/// The step from `(t_s, y)`, where `rate = f(t_s, y)`, to `t1_s` without error control, with
/// its dense output: for going back over a step already accepted (its arithmetic is that of
/// [`step`] landing on `t1_s`, so the same step gives the same solution).
pub fn step_to<S, F>(f: &F, t_s: f64, y: &S, rate: &S::Rate, t1_s: f64) -> AcceptedStep<S>
where
    S: OdeState,
    F: System<S>,
{
    let h_s = t1_s - t_s;
    let (y1, k) = stages(f, t_s, y, rate, h_s, t1_s);
    AcceptedStep { t0_s: t_s, t1_s, y0: *y, y1, next_step_s: h_s, rejections: 0, h_s, k }
}

/// Takes one accepted step from `(t_s, y)`, where `rate = f(t_s, y)`, trying `h_try_s` first
/// (capped by `control.max_step_s`) and never going past `t_stop_s`; a step that reaches it
/// ends exactly on it. Costs 6 evaluations of `f` per attempt.
pub fn step<S, F>(
    f: &F,
    t_s: f64,
    y: &S,
    rate: &S::Rate,
    h_try_s: f64,
    t_stop_s: f64,
    control: &StepControl,
) -> Result<AcceptedStep<S>, StepError>
where
    S: ErrorNorm,
    F: System<S>,
{
    if !(h_try_s > 0.0 && t_s < t_stop_s) {
        return Err(StepError::InvalidRequest { t_s, step_s: h_try_s, t_stop_s });
    }
    if !y.is_finite() {
        return Err(StepError::NonFinite { t_s });
    }
    let requested_s = h_try_s.min(control.max_step_s);
    let (mut trial_s, mut rejections, mut non_finite) = (requested_s, 0, false);
    loop {
        let lands = t_s + STOP_STRETCH * trial_s >= t_stop_s;
        let (h_s, t1_s) = if lands { (t_stop_s - t_s, t_stop_s) } else { (trial_s, t_s + trial_s) };
        if (!lands && h_s < control.min_step_s) || t1_s <= t_s {
            return Err(if non_finite {
                StepError::NonFinite { t_s }
            } else {
                StepError::StepSizeUnderflow { t_s, step_s: h_s, min_step_s: control.min_step_s }
            });
        }
        let (y1, error, k) = attempt(f, t_s, y, rate, h_s, t1_s);
        let err = y.error_norm(&y1, &error, &control.tolerance);
        if err <= 1.0 && y1.is_finite() {
            // No growth right after a rejection (Hairer–Wanner §II.4, after eq. 4.13).
            let factor = if rejections > 0 { step_factor(err).min(1.0) } else { step_factor(err) };
            let mut next_step_s = h_s * factor;
            if lands && rejections == 0 {
                next_step_s = next_step_s.max(requested_s); // a shortened step says little
            }
            let next_step_s = next_step_s.min(control.max_step_s);
            return Ok(AcceptedStep {
                t0_s: t_s,
                t1_s,
                y0: *y,
                y1,
                next_step_s,
                rejections,
                h_s,
                k,
            });
        }
        non_finite = !err.is_finite() || !y1.is_finite();
        rejections += 1;
        if rejections > control.max_rejections {
            return Err(if non_finite {
                StepError::NonFinite { t_s }
            } else {
                StepError::TooManyRejections { t_s, rejections, step_s: h_s }
            });
        }
        trial_s = h_s * step_factor(if non_finite { f64::NAN } else { err });
    }
}

/// A first step for [`step`] by Hairer–Wanner's heuristic (§II.4, p. 169, `hinit`): one extra
/// evaluation of `f`; the result lies within the step limits and before `t_stop_s`.
pub fn initial_step_s<S, F>(
    f: &F,
    t_s: f64,
    y: &S,
    rate: &S::Rate,
    t_stop_s: f64,
    control: &StepControl,
) -> f64
where
    S: ErrorNorm,
    F: System<S>,
{
    let norm = |v: &S| y.error_norm(y, v, &control.tolerance);
    let (d0, d1) = (norm(y), norm(&y.zero().advanced(1.0, rate)));
    let span_s = t_stop_s - t_s;
    let h0_s = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 }.min(span_s);
    let rate1 = f.rate(t_s + h0_s, &y.advanced(h0_s, rate));
    let d2 = norm(&y.zero().advanced(1.0, &rate1).advanced(-1.0, rate)) / h0_s;
    let d12 = d1.max(d2);
    let h1_s = if d12 <= 1e-15 { (1e-3 * h0_s).max(1e-6) } else { libm::pow(0.01 / d12, 0.2) };
    let h_s = (100.0 * h0_s).min(h1_s).min(control.max_step_s).min(span_s);
    h_s.max(control.min_step_s.min(span_s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;
    use std::f64::consts::PI;

    /// Global error at most this × tolerance (rtol = atol): measured 0.2–0.5 for y' = y and the
    /// Gaussian, 13–14 for the oscillator, whose phase error grows over five periods.
    const GLOBAL_ERROR_PER_TOL: f64 = 20.0;
    /// Tolerance 100× tighter ⇒ error ~100× smaller (∝ h⁵ ∝ tol; measured 82–107): ±½ decade.
    const TOL_RATIO_BAND: (f64, f64) = (30.0, 300.0);
    /// Halving h divides an O(h⁵) error by 32; measured 27–31, approaching 32 from below.
    const FIFTH_ORDER_BAND: (f64, f64) = (24.0, 40.0);

    /// A test state of N components; `Scalar` and `Planar` name the two sizes used.
    #[derive(Clone, Copy, Debug, PartialEq)]
    struct Vector<const N: usize>([f64; N]);
    type Scalar = Vector<1>;
    type Planar = Vector<2>;
    impl<const N: usize> OdeState for Vector<N> {
        type Rate = [f64; N];
        fn advanced(&self, dt_s: f64, rate: &[f64; N]) -> Self {
            Vector(std::array::from_fn(|i| self.0[i] + dt_s * rate[i]))
        }
        fn is_finite(&self) -> bool {
            self.0.iter().all(|x| x.is_finite())
        }
    }
    impl<const N: usize> ErrorNorm for Vector<N> {
        const ZERO: Self = Vector([0.0; N]);
        fn error_norm(&self, y_new: &Self, error: &Self, tol: &Tolerance) -> f64 {
            scaled_rms_norm(&error.0, &self.0, &y_new.0, tol)
        }
    }

    /// y'' = −y as (x, v): exact (cos t, −sin t).
    fn oscillator(_t: f64, y: &Planar) -> [f64; 2] {
        [y.0[1], -y.0[0]]
    }
    fn oscillator_exact(t: f64) -> Planar {
        Vector([t.cos(), -t.sin()])
    }
    fn distance(a: &Planar, b: &Planar) -> f64 {
        (a.0[0] - b.0[0]).hypot(a.0[1] - b.0[1])
    }

    fn control(tol: f64) -> StepControl {
        StepControl { tolerance: Tolerance { rtol: tol, atol: tol }, ..StepControl::default() }
    }

    /// Integrates from t = 0 to `t_end_s` as a driver would; the step count is bounded.
    fn solve<S, F>(
        f: &F,
        y0: S,
        t_end_s: f64,
        c: &StepControl,
    ) -> Result<Vec<AcceptedStep<S>>, StepError>
    where
        S: ErrorNorm,
        F: System<S>,
    {
        let (mut t_s, mut y, mut rate) = (0.0, y0, f.rate(0.0, &y0));
        let mut h_s = initial_step_s(f, t_s, &y, &rate, t_end_s, c);
        let mut steps = Vec::new();
        while t_s < t_end_s {
            assert!(steps.len() < 100_000, "unbounded work at t = {t_s}");
            let s = step(f, t_s, &y, &rate, h_s, t_end_s, c)?;
            (t_s, y, rate, h_s) = (s.t1_s, s.y1, s.rate_at_end(), s.next_step_s);
            steps.push(s);
        }
        Ok(steps)
    }

    fn assert_scales_with_tolerance(name: &str, error_at: impl Fn(f64) -> f64) {
        let (coarse, fine) = (error_at(1e-6), error_at(1e-8));
        assert!(coarse <= GLOBAL_ERROR_PER_TOL * 1e-6, "{name}: error {coarse:e} at tol 1e-6");
        assert!(fine <= GLOBAL_ERROR_PER_TOL * 1e-8, "{name}: error {fine:e} at tol 1e-8");
        let ratio = coarse / fine;
        assert!(ratio > TOL_RATIO_BAND.0 && ratio < TOL_RATIO_BAND.1, "{name}: ratio {ratio}");
    }

    #[test]
    fn analytic_exponential_growth() {
        assert_scales_with_tolerance("y' = y", |tol| {
            let steps =
                solve(&|_t, y: &Scalar| [y.0[0]], Vector([1.0]), 2.0, &control(tol)).unwrap();
            (steps.last().unwrap().y1.0[0] - 2.0_f64.exp()).abs() / 2.0_f64.exp()
        });
    }

    #[test]
    fn analytic_gaussian() {
        assert_scales_with_tolerance("y' = -2ty", |tol| {
            let steps =
                solve(&|t, y: &Scalar| [-2.0 * t * y.0[0]], Vector([1.0]), 3.0, &control(tol));
            (steps.unwrap().last().unwrap().y1.0[0] - (-9.0_f64).exp()).abs()
        });
    }

    #[test]
    fn analytic_harmonic_oscillator_five_periods() {
        assert_scales_with_tolerance("y'' = -y", |tol| {
            let steps = solve(&oscillator, oscillator_exact(0.0), 10.0 * PI, &control(tol));
            distance(&steps.unwrap().last().unwrap().y1, &oscillator_exact(10.0 * PI))
        });
    }

    #[test]
    fn convergence_fifth_order() {
        // Step control off: h_max = h and a tolerance so loose that nothing is rejected.
        let error_with_steps = |n: u32| {
            let h_s = 1.0 / f64::from(n);
            let fixed = StepControl { max_step_s: h_s, ..control(1.0) };
            let f = |_t: f64, y: &Scalar| [y.0[0]];
            let (mut t_s, mut y, mut steps) = (0.0, Vector([1.0]), 0);
            while t_s < 2.0 {
                let s = step(&f, t_s, &y, &f(t_s, &y), h_s, 2.0, &fixed).unwrap();
                assert_eq!((s.rejections, s.t1_s - s.t0_s), (0, h_s));
                (t_s, y, steps) = (s.t1_s, s.y1, steps + 1);
            }
            assert_eq!(steps, 2 * n);
            (y.0[0] - 2.0_f64.exp()).abs()
        };
        for n in [8, 16] {
            let ratio = error_with_steps(n) / error_with_steps(2 * n);
            assert!(ratio > FIFTH_ORDER_BAND.0 && ratio < FIFTH_ORDER_BAND.1, "n = {n}: {ratio}");
        }
    }

    #[test]
    fn dense_output_matches_exact_inside_steps() {
        let tol = 1e-8;
        let steps = solve(&oscillator, oscillator_exact(0.0), 10.0 * PI, &control(tol)).unwrap();
        for s in &steps {
            assert_eq!((s.state_at(s.t0_s), s.state_at(s.t1_s)), (s.y0, s.y1));
            assert_eq!((s.state_at_fraction(0.0), s.state_at_fraction(1.0)), (s.y0, s.y1));
            for theta in [0.1, 0.25, 0.5, 0.75, 0.9] {
                let t_s = s.t0_s + theta * (s.t1_s - s.t0_s);
                let error = distance(&s.state_at(t_s), &oscillator_exact(t_s));
                assert!(error <= GLOBAL_ERROR_PER_TOL * tol, "t = {t_s}: {error:e}");
            }
        }
    }

    #[test]
    fn dense_output_local_error_is_fifth_power_of_step() {
        // One step from the exact state: the interpolant's local error at θ = ½ is O(h⁵).
        let midpoint_error = |h_s: f64| {
            let f = |_t: f64, y: &Scalar| [y.0[0]];
            let s = step(&f, 0.0, &Vector([1.0]), &[1.0], h_s, h_s, &control(1.0)).unwrap();
            (s.state_at(0.5 * h_s).0[0] - (0.5 * h_s).exp()).abs()
        };
        for h_s in [0.2, 0.1, 0.05] {
            let ratio = midpoint_error(h_s) / midpoint_error(0.5 * h_s);
            assert!(ratio > FIFTH_ORDER_BAND.0 && ratio < FIFTH_ORDER_BAND.1, "h = {h_s}: {ratio}");
        }
    }

    #[test]
    fn fsal_six_evaluations_per_attempt() {
        let calls = Cell::new(0_u32);
        let f = |t: f64, y: &Planar| {
            calls.set(calls.get() + 1);
            oscillator(t, y)
        };
        let steps = solve(&f, oscillator_exact(0.0), 10.0 * PI, &control(1e-8)).unwrap();
        let attempts: u32 = steps.iter().map(|s| 1 + s.rejections).sum();
        // One rate at t = 0 and one probe in initial_step_s, then 6 per attempt.
        assert_eq!(calls.get(), 2 + 6 * attempts);
    }

    #[test]
    fn blow_up_returns_an_error() {
        // y' = y², y(0) = 1: y = 1/(1 − t) has no solution past t = 1.
        let result = solve(&|_t, y: &Scalar| [y.0[0] * y.0[0]], Vector([1.0]), 2.0, &control(1e-8));
        match result {
            Err(StepError::StepSizeUnderflow { t_s, .. } | StepError::NonFinite { t_s }) => {
                // The numerical singularity sits within about the tolerance of t = 1.
                assert!((t_s - 1.0).abs() < 1e-6, "t = {t_s}")
            }
            other => panic!("expected an error, got {:?}", other.map(|s| s.len())),
        }
    }

    #[test]
    fn nan_rates_and_bad_requests_are_errors() {
        let f = |t: f64, y: &Scalar| [if t > 0.5 { f64::NAN } else { y.0[0] }];
        assert!(matches!(
            solve(&f, Vector([1.0]), 1.0, &control(1e-8)),
            Err(StepError::NonFinite { .. })
        ));
        let bad = step(&f, 1.0, &Vector([1.0]), &[1.0], 0.1, 1.0, &control(1e-8));
        assert!(matches!(bad, Err(StepError::InvalidRequest { .. })));
    }
}
