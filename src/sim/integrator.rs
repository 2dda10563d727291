//! The integration methods, generic over the state: they know nothing about rockets.
//!
//! Sources: explicit Euler and the classical fourth-order Runge–Kutta method as in
//! Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed. (1993),
//! §II.1, eq. (1.8) (RK4 tableau, Table 1.2); the adaptive Dormand–Prince 5(4) method is in
//! [`crate::dopri5`].

use crate::ode::{OdeState, System};
use serde::{Deserialize, Serialize};

/// The integration method.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Explicit (forward) Euler, first order: the method of the original report.
    Euler,
    /// Classical Runge–Kutta, fourth order, fixed step.
    #[default]
    Rk4,
    /// Dormand–Prince 5(4) with error control and dense output.
    Dopri5,
}

impl Integrator {
    /// Every method, for selectors.
    pub const ALL: [Integrator; 3] = [Integrator::Rk4, Integrator::Dopri5, Integrator::Euler];

    /// A name for people.
    pub fn label(self) -> &'static str {
        match self {
            Integrator::Euler => "Euler (simplest, least accurate)",
            Integrator::Rk4 => "Runge–Kutta 4",
            Integrator::Dopri5 => "Dormand–Prince 5(4), adaptive",
        }
    }

    /// A short stable identifier (for form values and files).
    pub fn id(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::Rk4 => "rk4",
            Integrator::Dopri5 => "dopri5",
        }
    }

    /// The method with identifier `id`, if any.
    pub fn from_id(id: &str) -> Option<Integrator> {
        Integrator::ALL.into_iter().find(|method| method.id() == id)
    }

    /// The order of the global error: halving the step divides it by 2^order.
    pub fn order(self) -> u32 {
        match self {
            Integrator::Euler => 1,
            Integrator::Rk4 => 4,
            Integrator::Dopri5 => 5,
        }
    }

    /// How far along the negative real axis a step h·λ may reach and stay stable (|R(hλ)| ≤ 1
    /// for the method's stability function R): 2 for Euler (R = 1 + z), 2.785 for RK4
    /// (R = 1 + z + z²/2 + z³/6 + z⁴/24; Hairer & Wanner, *Solving Ordinary Differential
    /// Equations II*, 2nd ed. (1996), §IV.2, Fig. 2.1). The adaptive method keeps itself stable
    /// by its error control, so it has no fixed limit here.
    pub fn stability_limit(self) -> f64 {
        match self {
            Integrator::Euler => 2.0,
            Integrator::Rk4 => 2.785,
            Integrator::Dopri5 => f64::INFINITY,
        }
    }

    /// |R(z)| of the method's fixed step for y' = λy at z = λ dt = re + i·im: how much one step
    /// multiplies a mode of the linearised problem (R = 1 + z for Euler, 1 + z + z²/2 + z³/6 +
    /// z⁴/24 for RK4; Hairer & Wanner, §IV.2). The adaptive method's steps are controlled by
    /// its error estimate instead: 0.
    pub fn amplification(self, re: f64, im: f64) -> f64 {
        let terms: &[f64] = match self {
            Integrator::Euler => &[1.0, 1.0],
            Integrator::Rk4 => &[1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0],
            Integrator::Dopri5 => return 0.0,
        };
        // Horner's rule in complex arithmetic, from the highest power down.
        let (mut sum_re, mut sum_im) = (0.0, 0.0);
        for &coefficient in terms.iter().rev() {
            let product_re = sum_re * re - sum_im * im;
            sum_im = sum_re * im + sum_im * re;
            sum_re = product_re + coefficient;
        }
        (sum_re * sum_re + sum_im * sum_im).sqrt()
    }

    /// Whether the step size is chosen by error control rather than given.
    pub fn is_adaptive(self) -> bool {
        self == Integrator::Dopri5
    }

    /// Advances `y` at time `t_s` by one fixed step `dt_s`, given `rate = f(t_s, y)` (which
    /// callers already hold, so it is not evaluated twice). Dormand–Prince takes its
    /// fifth-order step without error control here (see [`crate::dopri5::step`] for that).
    #[inline(always)]
    pub fn step<S, F>(self, f: &F, t_s: f64, y: &S, dt_s: f64, rate: &S::Rate) -> S
    where
        S: OdeState,
        F: System<S>,
    {
        match self {
            Integrator::Euler => euler_step(f, t_s, y, dt_s, rate),
            Integrator::Rk4 => f.rk4_step(t_s, y, dt_s, rate),
            Integrator::Dopri5 => crate::dopri5::fixed_step(f, t_s, y, dt_s, rate),
        }
    }
}

/// One explicit Euler step, given `rate = f(t_s, y)` (so `f` is not needed).
#[inline(always)]
pub(crate) fn euler_step<S, F>(_f: &F, _t_s: f64, y: &S, dt_s: f64, rate: &S::Rate) -> S
where
    S: OdeState,
    F: System<S>,
{
    y.advanced(dt_s, rate)
}

/// One classical Runge–Kutta step, given `k1 = f(t_s, y)`.
#[inline(always)]
pub(crate) fn rk4_step<S, F>(f: &F, t_s: f64, y: &S, dt_s: f64, k1: &S::Rate) -> S
where
    S: OdeState,
    F: System<S>,
{
    let half_s = 0.5 * dt_s;
    let k2 = f.rate(t_s + half_s, &y.advanced(half_s, k1));
    let k3 = f.rate(t_s + half_s, &y.advanced(half_s, &k2));
    let k4 = f.rate(t_s + dt_s, &y.advanced(dt_s, &k3));
    y.advanced(dt_s / 6.0, k1)
        .advanced(dt_s / 3.0, &k2)
        .advanced(dt_s / 3.0, &k3)
        .advanced(dt_s / 6.0, &k4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y' = y, y(0) = 1: the textbook test problem with exact solution e^t.
    #[derive(Clone, Copy)]
    struct Scalar(f64);

    impl OdeState for Scalar {
        type Rate = f64;
        fn advanced(&self, dt_s: f64, rate: &f64) -> Scalar {
            Scalar(self.0 + dt_s * rate)
        }
        fn is_finite(&self) -> bool {
            self.0.is_finite()
        }
    }

    fn integrate(method: Integrator, steps: u32) -> f64 {
        let f = |_t: f64, y: &Scalar| y.0;
        let dt = 1.0 / f64::from(steps);
        let mut y = Scalar(1.0);
        for i in 0..steps {
            let t = f64::from(i) * dt;
            y = method.step(&f, t, &y, dt, &f(t, &y));
        }
        y.0
    }

    #[test]
    fn analytic_exponential_orders() {
        for method in Integrator::ALL {
            // Few enough steps that Dormand–Prince's error stays well above round-off.
            let error = |n| (integrate(method, n) - std::f64::consts::E).abs();
            let ratio = error(16) / error(32);
            let expected = f64::from(1u32 << method.order());
            assert!((ratio / expected - 1.0).abs() < 0.1, "{method:?}: ratio {ratio}");
        }
    }

    #[test]
    fn ids_round_trip() {
        for method in Integrator::ALL {
            assert_eq!(Integrator::from_id(method.id()), Some(method));
        }
        assert_eq!(Integrator::from_id("leapfrog"), None);
    }
}
