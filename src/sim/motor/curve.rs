//! Piecewise-linear thrust curves: thrust, impulse and knot times of a rocket motor.
//!
//! A curve is a list of `(time_s, thrust_n)` knots that starts at t = 0 s, joined by straight
//! lines, as in the RASP `.eng` format (thrustcurve.org, "RASP Engine File Format",
//! <https://www.thrustcurve.org/info/raspformat.html>). A point (0 s, 0 N) is implied unless
//! the first point is at 0 s. Thrust is 0 N before 0 s and after the last knot, whose time is
//! the burn time; a last knot with non-zero thrust is kept, so thrust drops to 0 N just after
//! it. Impulses are exact integrals of the piecewise-linear curve (the trapezoid rule is exact
//! for straight segments). Units: seconds, newtons, newton-seconds.

use thiserror::Error;

/// Why a list of `(time_s, thrust_n)` points is not a thrust curve.
///
/// `index` counts the points as given, from 0 (the implied (0, 0) point is not counted).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum CurveError {
    /// No points at all.
    #[error("a thrust curve needs at least one time-thrust point")]
    Empty,
    /// A time or thrust is NaN or infinite.
    #[error(
        "time and thrust must be finite numbers, found {} s and {} N",
        num(*time_s),
        num(*thrust_n)
    )]
    NotFinite {
        /// Position of the point in the list, from 0.
        index: usize,
        /// Time given, s.
        time_s: f64,
        /// Thrust given, N.
        thrust_n: f64,
    },
    /// A time is before ignition.
    #[error("times must not be negative, found {} s", num(*time_s))]
    NegativeTime {
        /// Position of the point in the list, from 0.
        index: usize,
        /// Time given, s.
        time_s: f64,
    },
    /// A thrust is below zero.
    #[error("thrust must not be negative, found {} N at {} s", num(*thrust_n), num(*time_s))]
    NegativeThrust {
        /// Position of the point in the list, from 0.
        index: usize,
        /// Time of the point, s.
        time_s: f64,
        /// Thrust given, N.
        thrust_n: f64,
    },
    /// A time is not later than the one before it.
    #[error("times must increase: {} s after {} s", num(*time_s), num(*previous_s))]
    NotIncreasing {
        /// Position of the point in the list, from 0.
        index: usize,
        /// Time of this point, s.
        time_s: f64,
        /// Time of the point before it, s.
        previous_s: f64,
    },
    /// The only point is at 0 s, so the motor never burns.
    #[error("the curve needs a point after 0 s (its last time is the burn time)")]
    NoBurnTime {
        /// Position of the point in the list, from 0.
        index: usize,
    },
    /// The numbers are so large that the impulse overflows `f64`.
    #[error("the total impulse is too large to compute (numbers beyond 1e308)")]
    ImpulseNotFinite {
        /// Position of the point at which the running impulse overflowed, from 0.
        index: usize,
    },
}

impl CurveError {
    /// Position (from 0) of the offending point in the list given, if one point is to blame.
    pub fn index(&self) -> Option<usize> {
        match *self {
            CurveError::Empty => None,
            CurveError::NotFinite { index, .. }
            | CurveError::NegativeTime { index, .. }
            | CurveError::NegativeThrust { index, .. }
            | CurveError::NotIncreasing { index, .. }
            | CurveError::NoBurnTime { index }
            | CurveError::ImpulseNotFinite { index } => Some(index),
        }
    }
}

/// Formats a number for an error message: as written when short, in exponent form when not.
pub(crate) fn num(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 || (1e-6..1e15).contains(&magnitude) || !value.is_finite() {
        value.to_string()
    } else {
        format!("{value:e}")
    }
}

/// Checks point `index` against the one before it (`previous`, if any).
pub(crate) fn check_point(
    index: usize,
    (time_s, thrust_n): (f64, f64),
    previous: Option<(f64, f64)>,
) -> Result<(), CurveError> {
    if !time_s.is_finite() || !thrust_n.is_finite() {
        return Err(CurveError::NotFinite { index, time_s, thrust_n });
    }
    if time_s < 0.0 {
        return Err(CurveError::NegativeTime { index, time_s });
    }
    if thrust_n < 0.0 {
        return Err(CurveError::NegativeThrust { index, time_s, thrust_n });
    }
    match previous {
        Some((previous_s, _)) if time_s <= previous_s => {
            Err(CurveError::NotIncreasing { index, time_s, previous_s })
        }
        _ => Ok(()),
    }
}

/// Exact impulse of the straight segment from knot `a` to knot `b`, N·s.
fn segment_impulse_n_s(a: (f64, f64), b: (f64, f64)) -> f64 {
    // Halving before adding keeps the sum finite for any two finite thrusts.
    (b.0 - a.0) * (a.1 * 0.5 + b.1 * 0.5)
}

/// A motor's thrust against time since ignition: piecewise-linear through its knots.
#[derive(Clone, Debug, PartialEq)]
pub struct ThrustCurve {
    /// Knots `(time_s, thrust_n)`, the first at 0 s, times strictly increasing.
    points: Vec<(f64, f64)>,
    /// The knot times, s (the same as `points[i].0`).
    times_s: Vec<f64>,
    /// Impulse delivered from 0 s to each knot, N·s.
    cumulative_impulse_n_s: Vec<f64>,
}

impl ThrustCurve {
    /// Builds a curve from `(time_s, thrust_n)` points: times at or after 0 s and strictly
    /// increasing, thrusts at or above 0 N, all finite, with at least one time after 0 s.
    /// A point (0 s, 0 N) is put in front unless the first point is at 0 s.
    pub fn new(points: &[(f64, f64)]) -> Result<Self, CurveError> {
        let Some(&first) = points.first() else {
            return Err(CurveError::Empty);
        };
        let mut previous = None;
        for (index, &point) in points.iter().enumerate() {
            check_point(index, point, previous)?;
            previous = Some(point);
        }
        let implied = usize::from(first.0 > 0.0);
        let mut knots = Vec::with_capacity(points.len() + implied);
        if implied == 1 {
            knots.push((0.0, 0.0));
        }
        // Adding 0.0 turns a -0.0 from the file into +0.0.
        knots.extend(points.iter().map(|&(t_s, f_n)| (t_s + 0.0, f_n + 0.0)));
        if knots.len() < 2 {
            return Err(CurveError::NoBurnTime { index: 0 });
        }
        let mut cumulative_impulse_n_s = Vec::with_capacity(knots.len());
        cumulative_impulse_n_s.push(0.0);
        for (k, pair) in knots.windows(2).enumerate() {
            let total_n_s = cumulative_impulse_n_s[k] + segment_impulse_n_s(pair[0], pair[1]);
            if !total_n_s.is_finite() {
                return Err(CurveError::ImpulseNotFinite { index: k + 1 - implied });
            }
            cumulative_impulse_n_s.push(total_n_s);
        }
        let times_s = knots.iter().map(|&(t_s, _)| t_s).collect();
        Ok(ThrustCurve { points: knots, times_s, cumulative_impulse_n_s })
    }

    /// The knots `(time_s, thrust_n)`, starting at 0 s (including an implied (0, 0) point).
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    /// The knot times, s, starting at 0 s and ending at the burn time. An integrator that ends
    /// a step at each of them never steps over a feature of the curve.
    pub fn breakpoints_s(&self) -> &[f64] {
        &self.times_s
    }

    /// Index of the last knot at or before `t_s`, for `t_s` within `0..=burn time`.
    fn knot_at_or_before(&self, t_s: f64) -> usize {
        self.times_s.partition_point(|&knot_s| knot_s <= t_s).saturating_sub(1)
    }

    /// Thrust at `t_s` seconds after ignition, N: linear between knots, 0 N before 0 s, after
    /// the burn time, and for NaN.
    pub fn thrust_at_n(&self, t_s: f64) -> f64 {
        if !(0.0..=self.burn_time_s()).contains(&t_s) {
            return 0.0;
        }
        let i = self.knot_at_or_before(t_s);
        let (t0_s, f0_n) = self.points[i];
        match self.points.get(i + 1) {
            Some(&(t1_s, f1_n)) if t_s > t0_s => {
                f0_n + (f1_n - f0_n) * ((t_s - t0_s) / (t1_s - t0_s))
            }
            _ => f0_n,
        }
    }

    /// Time of the last knot, s: the end of the burn.
    pub fn burn_time_s(&self) -> f64 {
        self.times_s.last().copied().unwrap_or(0.0)
    }

    /// Total impulse, N·s: the exact integral of the curve from 0 s to the burn time.
    pub fn total_impulse_n_s(&self) -> f64 {
        self.cumulative_impulse_n_s.last().copied().unwrap_or(0.0)
    }

    /// Impulse delivered from 0 s to `t_s`, N·s: the exact integral of the curve. 0 at or
    /// before 0 s (and for NaN), the total impulse at or after the burn time, non-decreasing.
    pub fn impulse_until_n_s(&self, t_s: f64) -> f64 {
        let total_n_s = self.total_impulse_n_s();
        if t_s.is_nan() || t_s <= 0.0 {
            return 0.0;
        }
        if t_s >= self.burn_time_s() {
            return total_n_s;
        }
        let i = self.knot_at_or_before(t_s);
        let partial_n_s = segment_impulse_n_s(self.points[i], (t_s, self.thrust_at_n(t_s)));
        (self.cumulative_impulse_n_s[i] + partial_n_s).min(total_n_s)
    }

    /// Largest thrust on the curve, N.
    pub fn peak_thrust_n(&self) -> f64 {
        self.points.iter().fold(0.0, |peak_n, &(_, f_n)| f_n.max(peak_n))
    }

    /// Time of the (first) largest thrust, s.
    pub fn peak_thrust_time_s(&self) -> f64 {
        let peak_n = self.peak_thrust_n();
        self.points.iter().find(|&&(_, f_n)| f_n == peak_n).map_or(0.0, |&(t_s, _)| t_s)
    }

    /// Average thrust over the burn, N: total impulse divided by burn time.
    pub fn average_thrust_n(&self) -> f64 {
        self.total_impulse_n_s() / self.burn_time_s()
    }
}
