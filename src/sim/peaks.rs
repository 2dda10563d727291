//! The largest values the summary reports (speed, acceleration, deceleration, Mach number,
//! dynamic pressure, horizontal distance, angle of attack), found over every integration step and located inside the step where
//! they occur, not read off the kept samples (read off samples 0.1 s apart, an Estes C6's
//! peak acceleration would come out 9 % low, at a time snapped to the output grid).
//!
//! Between two events each quantity is a smooth function of time. Of the points where the
//! integrator's solution is known (every step's end, and the phase's first point at the event
//! that began it), the one with the largest value brackets the phase's maximum between its
//! neighbours, for a quantity with one maximum there; the maximum is then located by
//! Brent's method ([`locate_maximum`]) over the integrator's own solution inside the step
//! before and the step after that point (its partial step for Euler and RK4, its dense
//! output for Dormand–Prince). At an event the value is the one-sided value of the phase:
//! the acceleration just before burnout, not after.

use crate::events::locate_maximum;
use crate::motion::Motion;

/// How many quantities there are to follow: see [`Motion::followed`]. A kind of motion
/// follows the first [`Motion::FOLLOWED`] of them.
const COUNT: usize = 7;

/// One integration step of the current phase, from `(t0_s, y0)` to `t1_s`: enough to take it
/// again.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Span<S> {
    pub t0_s: f64,
    pub y0: S,
    pub t1_s: f64,
}

/// The largest point so far of each quantity in the phase being flown, with the steps on
/// either side of it: what [`Peaks::settle`] searches when the phase ends. Invariant, for each
/// quantity i: `value[i]` is its largest value at the phase's points so far, first reached at
/// `t_s[i]`; the step that ended at that point is `last` while bit i of `rising` is set and
/// `before[i]` otherwise, and the step that began at it is `after[i]`, `None` until taken.
///
/// The step before a point is copied into `before[i]` only once the quantity stops rising
/// ([`PhaseMaxima::mark`]): while it rises, its newest point is the end of the last step, so
/// that step is `last` itself, and a step in which every quantity goes on as before copies
/// nothing. By quantity, in arrays, so that a step compares and keeps all of them without a
/// branch each.
#[derive(Clone, Copy, Debug)]
struct PhaseMaxima<S> {
    /// Each quantity's largest value at the phase's points so far.
    value: [f64; COUNT],
    /// When it was reached, s.
    t_s: [f64; COUNT],
    /// Bit i: quantity i reached it at the end of the last step taken in, whose span is then
    /// `last` (its `before`, not yet copied there).
    rising: u8,
    /// Bit i: quantity i is not rising and has no `after` yet, so a step must look at it.
    waiting: u8,
    /// The step that ended at each point (none at the phase's first point).
    before: [Option<Span<S>>; COUNT],
    /// The step that began at it (none at the phase's last point).
    after: [Option<Span<S>>; COUNT],
    /// The last step taken in.
    last: Span<S>,
}

impl<S: Motion> PhaseMaxima<S> {
    /// Every followed quantity's bit in [`PhaseMaxima::rising`] and
    /// [`PhaseMaxima::waiting`].
    const ALL: u8 = (1 << S::FOLLOWED) - 1;

    /// No point yet.
    fn none() -> PhaseMaxima<S> {
        PhaseMaxima {
            value: [f64::NEG_INFINITY; COUNT],
            t_s: [0.0; COUNT],
            rising: 0,
            waiting: Self::ALL,
            before: [None; COUNT],
            after: [None; COUNT],
            last: Span { t0_s: 0.0, y0: S::default(), t1_s: 0.0 },
        }
    }

    /// Takes in which quantities `rose` in the step `span` from `t0_s`: a quantity that
    /// starts rising has no step after its point yet; one that stops keeps the last step as
    /// the one before it, and this one, which begins at its point, as the one after.
    #[inline(never)]
    fn mark(&mut self, rose: u8, t0_s: f64, span: &Span<S>) {
        for i in 0..S::FOLLOWED {
            let bit = 1 << i;
            if rose & bit != 0 {
                self.after[i] = None;
                continue;
            }
            if self.rising & bit != 0 {
                self.before[i] = Some(self.last);
            }
            if self.after[i].is_none() && self.t_s[i] == t0_s {
                self.after[i] = Some(*span);
            }
        }
        self.rising = rose;
        self.waiting = (0..S::FOLLOWED)
            .filter(|&i| rose & (1 << i) == 0 && self.after[i].is_none())
            .fold(0, |bits, i| bits | 1 << i);
    }

    /// Quantity `index`'s point and the steps around it.
    fn candidate(&self, index: usize) -> (Peak, Option<Span<S>>, Option<Span<S>>) {
        let before =
            if self.rising & (1 << index) != 0 { Some(self.last) } else { self.before[index] };
        let point = Peak { value: self.value[index], t_s: self.t_s[index] };
        (point, before, self.after[index])
    }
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
    /// Largest horizontal distance from the pad, m.
    pub horizontal_distance_m: Peak,
    /// Largest angle of attack, degrees.
    pub angle_of_attack_deg: Peak,
}

impl Located {
    fn peaks_mut(&mut self) -> [&mut Peak; COUNT] {
        [
            &mut self.speed_m_s,
            &mut self.acceleration_m_s2,
            &mut self.deceleration_m_s2,
            &mut self.mach,
            &mut self.dynamic_pressure_pa,
            &mut self.horizontal_distance_m,
            &mut self.angle_of_attack_deg,
        ]
    }
}

/// Follows the quantities step by step and locates their maxima phase by phase.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Peaks<S> {
    phase: PhaseMaxima<S>,
    located: Located,
    /// The largest of each quantity over the samples recorded other than at step ends (the
    /// adaptive method's output samples, an event's samples): a reported maximum is never
    /// below a value the flight's own samples show, even where the search inside the steps
    /// around the largest step end misses a larger value inside another step.
    sampled: Located,
    /// The highest of those samples' altitudes, m (Dormand–Prince's dense output can put an
    /// output sample a hair above the apogee located where its velocity turns).
    highest_sample: Peak,
}

impl<S: Motion> Default for Peaks<S> {
    fn default() -> Self {
        Peaks {
            phase: PhaseMaxima::none(),
            located: Located::default(),
            sampled: Located::default(),
            highest_sample: Peak::default(),
        }
    }
}

impl<S: Copy> Peaks<S> {
    /// The same peaks with each state of the steps they keep mapped by `f` (to follow them
    /// as another kind of state for a while, and back).
    pub fn map_states<T: Copy>(&self, f: impl Fn(S) -> T) -> Peaks<T> {
        let span = |s: Span<S>| Span { t0_s: s.t0_s, y0: f(s.y0), t1_s: s.t1_s };
        let phase = &self.phase;
        Peaks {
            phase: PhaseMaxima {
                value: phase.value,
                t_s: phase.t_s,
                rising: phase.rising,
                waiting: phase.waiting,
                before: phase.before.map(|s| s.map(span)),
                after: phase.after.map(|s| s.map(span)),
                last: span(phase.last),
            },
            located: self.located,
            sampled: self.sampled,
            highest_sample: self.highest_sample,
        }
    }
}

impl<S: Motion> Peaks<S> {
    /// Starts a phase at its first point, `sample` (the state just after the event).
    pub fn begin_phase(&mut self, record: &S::Record) {
        let t_s = S::sample(record).t_s;
        self.phase =
            PhaseMaxima { value: S::followed(record), t_s: [t_s; COUNT], ..PhaseMaxima::none() };
    }

    /// Takes in the step of the current phase from `(t0_s, y0)` to `end`'s time.
    #[inline(always)]
    pub fn step(&mut self, t0_s: f64, y0: &S, end: &S::Record) {
        let end_s = S::sample(end).t_s;
        let span = Span { t0_s, y0: *y0, t1_s: end_s };
        let phase = &mut self.phase;
        let mut rose = 0;
        for (i, value) in S::followed(end).into_iter().take(S::FOLLOWED).enumerate() {
            let up = value > phase.value[i];
            phase.value[i] = if up { value } else { phase.value[i] };
            phase.t_s[i] = if up { end_s } else { phase.t_s[i] };
            rose |= u8::from(up) << i;
        }
        if rose != phase.rising || phase.waiting != 0 {
            phase.mark(rose, t0_s, &span);
        }
        phase.last = span;
    }

    /// Ends the current phase: locates each quantity's maximum inside the steps around its
    /// largest point and keeps it if it is the flight's largest so far. `along(span)` gives
    /// the sample at any time inside `span`, by the integrator's own solution in this phase.
    pub fn settle<A, R>(&mut self, mut along: A)
    where
        A: FnMut(&Span<S>) -> R,
        R: Fn(f64) -> S::Record,
    {
        let phase = self.phase;
        for (index, best) in self.located.peaks_mut().into_iter().enumerate().take(S::FOLLOWED) {
            let (point, before_span, after_span) = phase.candidate(index);
            let mut peak = point;
            let before = before_span.as_ref().map(&mut along);
            let after = after_span.as_ref().map(&mut along);
            if before.is_some() || after.is_some() {
                // One search over both steps: the solution is continuous at the point.
                let t_point_s = point.t_s;
                let start_s = before_span.map_or(t_point_s, |span| span.t0_s);
                let end_s = after_span.map_or(t_point_s, |span| span.t1_s);
                let value_at = |t_s: f64| {
                    let side = if t_s <= t_point_s { &before } else { &after };
                    side.as_ref()
                        .map_or(f64::NEG_INFINITY, |record_at| S::followed(&record_at(t_s))[index])
                };
                let (t_s, value) =
                    locate_maximum(value_at, (start_s, end_s), (t_point_s, point.value));
                peak = Peak { value, t_s };
            }
            if peak.value > best.value {
                *best = peak;
            }
        }
        self.phase = PhaseMaxima::none();
    }

    /// Takes in a sample recorded other than at a step end.
    pub fn sample(&mut self, record: &S::Record) {
        let sample = S::sample(record);
        if sample.altitude_m > self.highest_sample.value {
            self.highest_sample = Peak { value: sample.altitude_m, t_s: sample.t_s };
        }
        let followed = S::followed(record).into_iter().take(S::FOLLOWED);
        for (best, value) in self.sampled.peaks_mut().into_iter().zip(followed) {
            if value > best.value {
                *best = Peak { value, t_s: sample.t_s };
            }
        }
    }

    /// The highest altitude of the samples taken in by [`Peaks::sample`] (0 m at t = 0 if none
    /// is above the pad).
    pub fn highest_sample(&self) -> Peak {
        self.highest_sample
    }

    /// The maxima of the phases settled so far: each the located one, or a recorded sample's
    /// where that is larger.
    pub fn located(&self) -> Located {
        let mut located = self.located;
        let mut sampled = self.sampled;
        for (best, sample) in located.peaks_mut().into_iter().zip(sampled.peaks_mut()) {
            if sample.value > best.value {
                *best = *sample;
            }
        }
        located
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flight::Sample;
    use crate::state::State;

    /// The followed quantities of a vertical flight's sample.
    fn values(sample: &Sample) -> [f64; COUNT] {
        State::followed(sample)
    }

    fn sample(t_s: f64, velocity_m_s: f64) -> Sample {
        Sample { t_s, velocity_m_s, ..Sample::default() }
    }

    /// The quantities as they were followed before they were kept in arrays: a record per
    /// quantity, its spans copied at every step. The arrays must give the same points and
    /// spans after any sequence of calls.
    #[derive(Clone, Copy, Debug)]
    struct Record {
        point: Peak,
        before: Option<Span<State>>,
        after: Option<Span<State>>,
    }

    impl Record {
        const NONE: Record = Record {
            point: Peak { value: f64::NEG_INFINITY, t_s: 0.0 },
            before: None,
            after: None,
        };
    }

    fn reference_step(records: &mut [Record; COUNT], t0_s: f64, y0: &State, end: &Sample) {
        let span = Span { t0_s, y0: *y0, t1_s: end.t_s };
        for (record, value) in records.iter_mut().zip(values(end)) {
            if value > record.point.value {
                *record =
                    Record { point: Peak { value, t_s: end.t_s }, before: Some(span), after: None };
            } else if record.after.is_none() && record.point.t_s == t0_s {
                record.after = Some(span);
            }
        }
    }

    /// A few thousand random calls: mostly contiguous steps, some that start elsewhere or
    /// again at a point, new phases and settled ones, values with ties and NaN.
    #[test]
    fn the_arrays_follow_exactly_what_a_record_per_quantity_did() {
        let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let mut peaks = Peaks::<State>::default();
        let mut records = [Record::NONE; COUNT];
        let (mut t_s, mut level) = (0.0_f64, [0.0_f64; 4]);
        for call in 0..20_000 {
            for (k, x) in level.iter_mut().enumerate() {
                let drift = if (call / 300 + k) % 2 == 0 { 0.5 } else { -0.5 };
                *x += drift * f64::from((next() % 3) as u8);
            }
            let nan = next() % 97 == 0;
            let at = |t: f64| Sample {
                t_s: t,
                velocity_m_s: level[0],
                acceleration_m_s2: if nan { f64::NAN } else { level[1] },
                mach: level[2],
                dynamic_pressure_pa: level[3],
                ..Sample::default()
            };
            let y0 =
                State { altitude_m: f64::from((next() % 1000) as u16), velocity_m_s: level[0] };
            match next() % 40 {
                0 => {
                    peaks.begin_phase(&at(t_s));
                    records = [Record::NONE; COUNT];
                    for (record, value) in records.iter_mut().zip(values(&at(t_s))) {
                        record.point = Peak { value, t_s };
                    }
                }
                1 => {
                    peaks.settle(|_span| |t: f64| Sample { t_s: t, ..Sample::default() });
                    records = [Record::NONE; COUNT];
                }
                choice => {
                    // Now and then a step from an earlier point, or again from the last one.
                    let t0_s = match choice {
                        2 => t_s - 1.0,
                        3 => t_s - 0.5,
                        _ => t_s,
                    };
                    let end = at(t0_s + 0.5);
                    peaks.step(t0_s, &y0, &end);
                    reference_step(&mut records, t0_s, &y0, &end);
                    t_s = end.t_s;
                }
            }
            for (index, record) in records.iter().enumerate().take(State::FOLLOWED) {
                let (point, before, after) = peaks.phase.candidate(index);
                let same = point.value.to_bits() == record.point.value.to_bits()
                    && point.t_s == record.point.t_s
                    && before == record.before
                    && after == record.after;
                assert!(
                    same,
                    "call {call}, quantity {index}: {:?} vs {record:?}",
                    (point, before, after)
                );
            }
        }
    }

    /// v(t) = 10 − (t − 1.3)², sampled at whole seconds: the largest point is t = 1, the
    /// maximum is between it and t = 2.
    #[test]
    fn locates_a_maximum_between_points() {
        let v = |t: f64| 10.0 - (t - 1.3) * (t - 1.3);
        let mut peaks = Peaks::<State>::default();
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
        let mut peaks = Peaks::<State>::default();
        peaks.begin_phase(&sample(0.0, 1.0));
        peaks.step(0.0, &State::default(), &sample(0.5, 2.0));
        peaks.step(0.5, &State::default(), &sample(1.0, 3.0));
        peaks.settle(|_span| |t_s| sample(t_s, 1.0 + 2.0 * t_s));
        assert_eq!(peaks.located().speed_m_s, Peak { value: 3.0, t_s: 1.0 });
    }
}
