//! The largest values the summary reports (speed, acceleration, deceleration, Mach number,
//! dynamic pressure), found over every integration step and located inside the step where
//! they occur, not read off the kept samples (issue 8: read off samples 0.1 s apart, an Estes
//! C6's peak acceleration came out 9 % low, at a time snapped to the output grid).
//!
//! Between two events each quantity is a smooth function of time. Of the points where the
//! integrator's solution is known (every step's end, and the phase's first point at the event
//! that began it), the one with the largest value brackets the phase's maximum between its
//! neighbours, for a quantity with one maximum there; the maximum is then located by
//! Brent's method ([`locate_maximum`]) over the integrator's own solution inside the step
//! before and the step after that point (its partial step for Euler and RK4, its dense
//! output for Dormand–Prince). At an event the value is the one-sided value of the phase:
//! the acceleration just before burnout, not after.

use super::events::locate_maximum;
use super::flight::Sample;
use super::state::State;

/// How many quantities are followed: see [`values`].
const COUNT: usize = 5;

/// The followed quantities of a sample: speed, acceleration, deceleration, Mach number,
/// dynamic pressure (in the order of [`Located`]'s members).
#[inline(always)]
fn values(sample: &Sample) -> [f64; COUNT] {
    [
        sample.velocity_m_s.abs(),
        sample.acceleration_m_s2,
        -sample.acceleration_m_s2,
        sample.mach,
        sample.dynamic_pressure_pa,
    ]
}

/// One integration step of the current phase, from `(t0_s, y0)` to `t1_s`: enough to take it
/// again.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Span {
    pub t0_s: f64,
    pub y0: State,
    pub t1_s: f64,
}

/// The largest value of one quantity at the points of the current phase, with the steps
/// on either side of its point.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    value: f64,
    t_s: f64,
    /// The step that ended at the point (none at the phase's first point).
    before: Option<Span>,
    /// The step that began at it (none at the phase's last point).
    after: Option<Span>,
}

impl Candidate {
    const NONE: Candidate =
        Candidate { value: f64::NEG_INFINITY, t_s: 0.0, before: None, after: None };
}

/// A located largest value and its time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Peak {
    /// The value, in the quantity's unit.
    pub value: f64,
    /// When it occurs, s.
    pub t_s: f64,
}

/// The located largest values over the flight so far (each at least 0, at t = 0 if never
/// above).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Located {
    /// Largest speed, m/s.
    pub speed_m_s: Peak,
    /// Largest upward acceleration, m/s².
    pub acceleration_m_s2: Peak,
    /// Largest deceleration (magnitude of the most negative acceleration), m/s².
    pub deceleration_m_s2: Peak,
    /// Largest Mach number.
    pub mach: Peak,
    /// Largest dynamic pressure, Pa.
    pub dynamic_pressure_pa: Peak,
}

impl Located {
    fn peaks_mut(&mut self) -> [&mut Peak; COUNT] {
        [
            &mut self.speed_m_s,
            &mut self.acceleration_m_s2,
            &mut self.deceleration_m_s2,
            &mut self.mach,
            &mut self.dynamic_pressure_pa,
        ]
    }
}

/// Follows the quantities step by step and locates their maxima phase by phase.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Peaks {
    phase: [Candidate; COUNT],
    located: Located,
}

impl Default for Peaks {
    fn default() -> Self {
        Peaks { phase: [Candidate::NONE; COUNT], located: Located::default() }
    }
}

impl Peaks {
    /// Starts a phase at its first point, `sample` (the state just after the event).
    pub fn begin_phase(&mut self, sample: &Sample) {
        for (candidate, value) in self.phase.iter_mut().zip(values(sample)) {
            *candidate = Candidate { value, t_s: sample.t_s, before: None, after: None };
        }
    }

    /// Takes in the step of the current phase from `(t0_s, y0)` to `end`'s time.
    #[inline(always)]
    pub fn step(&mut self, t0_s: f64, y0: &State, end: &Sample) {
        let span = Span { t0_s, y0: *y0, t1_s: end.t_s };
        for (candidate, value) in self.phase.iter_mut().zip(values(end)) {
            if value > candidate.value {
                *candidate = Candidate { value, t_s: end.t_s, before: Some(span), after: None };
            } else if candidate.after.is_none() && candidate.t_s == t0_s {
                candidate.after = Some(span);
            }
        }
    }

    /// Ends the current phase: locates each quantity's maximum inside the steps around its
    /// largest point and keeps it if it is the flight's largest so far. `along(span)` gives
    /// the sample at any time inside `span`, by the integrator's own solution in this phase.
    pub fn settle<A, S>(&mut self, mut along: A)
    where
        A: FnMut(&Span) -> S,
        S: Fn(f64) -> Sample,
    {
        let candidates = self.phase;
        for (index, (candidate, best)) in
            candidates.iter().zip(self.located.peaks_mut()).enumerate()
        {
            let mut peak = Peak { value: candidate.value, t_s: candidate.t_s };
            let before = candidate.before.as_ref().map(&mut along);
            let after = candidate.after.as_ref().map(&mut along);
            if before.is_some() || after.is_some() {
                // One search over both steps: the solution is continuous at the point.
                let t_point_s = candidate.t_s;
                let start_s = candidate.before.map_or(t_point_s, |span| span.t0_s);
                let end_s = candidate.after.map_or(t_point_s, |span| span.t1_s);
                let value_at = |t_s: f64| {
                    let side = if t_s <= t_point_s { &before } else { &after };
                    side.as_ref()
                        .map_or(f64::NEG_INFINITY, |sample_at| values(&sample_at(t_s))[index])
                };
                let (t_s, value) =
                    locate_maximum(value_at, (start_s, end_s), (t_point_s, candidate.value));
                peak = Peak { value, t_s };
            }
            if peak.value > best.value {
                *best = peak;
            }
        }
        self.phase = [Candidate::NONE; COUNT];
    }

    /// The located maxima of the phases settled so far.
    pub fn located(&self) -> &Located {
        &self.located
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t_s: f64, velocity_m_s: f64) -> Sample {
        Sample { t_s, velocity_m_s, ..Sample::default() }
    }

    /// v(t) = 10 − (t − 1.3)², sampled at whole seconds: the largest point is t = 1, the
    /// maximum is between it and t = 2.
    #[test]
    fn locates_a_maximum_between_points() {
        let v = |t: f64| 10.0 - (t - 1.3) * (t - 1.3);
        let mut peaks = Peaks::default();
        peaks.begin_phase(&sample(0.0, v(0.0)));
        for t in 1..=4 {
            let t0 = f64::from(t - 1);
            peaks.step(t0, &State::default(), &sample(f64::from(t), v(f64::from(t))));
        }
        peaks.settle(|_span| move |t_s| sample(t_s, v(t_s)));
        let speed = peaks.located().speed_m_s;
        assert!((speed.value - 10.0).abs() < 1e-12, "{speed:?}");
        assert!((speed.t_s - 1.3).abs() < 1e-6, "{speed:?}");
    }

    /// Rising to the phase's end (as the acceleration does up to burnout): the one-sided
    /// value at the last point, exactly.
    #[test]
    fn a_maximum_at_the_phase_end_is_its_last_point() {
        let mut peaks = Peaks::default();
        peaks.begin_phase(&sample(0.0, 1.0));
        peaks.step(0.0, &State::default(), &sample(0.5, 2.0));
        peaks.step(0.5, &State::default(), &sample(1.0, 3.0));
        peaks.settle(|_span| |t_s| sample(t_s, 1.0 + 2.0 * t_s));
        assert_eq!(peaks.located().speed_m_s, Peak { value: 3.0, t_s: 1.0 });
    }
}
