//! What an integration method needs of a problem y' = f(t, y): a state it can advance and a
//! right-hand side to evaluate. Nothing here knows about rockets, and nothing that
//! integrates (`integrator.rs`, `dopri5.rs`) needs to know more than this.

/// A state that an integrator can advance: `y + dt · rate`.
pub trait OdeState: Copy {
    /// The time derivative of the state.
    type Rate: Copy;

    /// The state advanced by `dt_s` seconds at the constant rate `rate`.
    fn advanced(&self, dt_s: f64, rate: &Self::Rate) -> Self;

    /// Whether every component is finite (neither NaN nor infinite).
    fn is_finite(&self) -> bool;
}

/// The right-hand side f of y' = f(t, y). Closures are systems; so is a rocket in one flight
/// phase (`dynamics::Equations`), whose evaluation must be inlined into the integrators'
/// stages: called through a closure LLVM kept it out of line, and passing the state through
/// memory at each call cost more in wasm than the arithmetic.
pub trait System<S: OdeState> {
    /// dy/dt at `(t_s, y)`.
    fn rate(&self, t_s: f64, y: &S) -> S::Rate;

    /// One classical Runge–Kutta step from `(t_s, y)` given `k1 = f(t_s, y)` (`integrator.rs`).
    /// A system of several kinds of state chooses its kind once here,
    /// rather than at each of the step's eleven evaluations and sums.
    #[inline(always)]
    fn rk4_step(&self, t_s: f64, y: &S, dt_s: f64, k1: &S::Rate) -> S
    where
        Self: Sized,
    {
        crate::integrator::rk4_step(self, t_s, y, dt_s, k1)
    }
}

impl<S: OdeState, F: Fn(f64, &S) -> S::Rate> System<S> for F {
    #[inline(always)]
    fn rate(&self, t_s: f64, y: &S) -> S::Rate {
        self(t_s, y)
    }
}
