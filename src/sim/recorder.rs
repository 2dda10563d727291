//! Recording the time series: every step, or evenly thinned to a bounded number of samples
//! for the browser (the figures of merit are followed over every step by `peaks.rs`).

use crate::flight::{Sample, Track};

/// Keeps the samples of one simulation, and their tracks for a flight that has them (one
/// that leaves the vertical).
pub(crate) struct Recorder {
    /// Most samples to keep (`usize::MAX`: all). Thinning halves the kept samples when it is
    /// exceeded twice over, so between `max` and `2 max` are kept.
    max: usize,
    /// Keep one regular sample in `stride`.
    stride: usize,
    /// Regular samples still to skip before the next kept one (a countdown: cheaper than a
    /// modulo on every step).
    skip: usize,
    /// Regular samples offered so far.
    offered: usize,
    kept: Vec<Sample>,
    /// Each kept sample's track, if the flight has tracks (then as many as `kept`).
    tracks: Vec<Track>,
    /// Whether each kept sample is an event's (never thinned out).
    pinned: Vec<bool>,
    /// The last sample offered, and its track: apart, each small enough to be stored
    /// without a call to copy it.
    last: Option<Sample>,
    last_track: Option<Track>,
}

impl Recorder {
    /// A recorder keeping about `max` samples (all when `None`), with room for `expected`, and
    /// for as many tracks if the flight is `tracked`.
    pub fn new(max: Option<usize>, expected: usize, tracked: bool) -> Recorder {
        let max = max.unwrap_or(usize::MAX).max(16);
        let capacity = expected.min(max.saturating_mul(2)) + 8;
        Recorder {
            max,
            stride: 1,
            skip: 0,
            offered: 0,
            kept: Vec::with_capacity(capacity),
            tracks: Vec::with_capacity(if tracked { capacity } else { 0 }),
            pinned: Vec::with_capacity(if max == usize::MAX { 0 } else { capacity }),
            last: None,
            last_track: None,
        }
    }

    /// Offers a sample of the time series, with its track if the flight has tracks.
    pub fn record(&mut self, sample: Sample, track: Option<Track>) {
        if self.skip == 0 {
            self.skip = self.stride - 1;
            self.push((sample, track), false);
        } else {
            self.skip -= 1;
        }
        self.offered += 1;
        (self.last, self.last_track) = (Some(sample), track);
    }

    /// Starts a run of samples without tracks offered in a loop: see [`Batch`].
    #[inline(always)]
    pub fn batch(&mut self) -> Batch<'_> {
        Batch { skip: self.skip, offered: self.offered, recorder: self }
    }

    /// Makes sure the last sample offered is kept: an event happened there.
    pub fn pin_last(&mut self) {
        let Some(last) = self.last() else { return };
        match self.kept.last() {
            Some(kept) if *kept == last.0 && same_place(self.tracks.last(), last.1.as_ref()) => {
                if let Some(flag) = self.pinned.last_mut() {
                    *flag = true;
                }
            }
            _ => self.push(last, true),
        }
    }

    /// The last sample offered, and its track.
    pub fn last(&self) -> Option<(Sample, Option<Track>)> {
        self.last.map(|sample| (sample, self.last_track))
    }

    /// Whether the last sample offered shows `sample` at the place of `track`.
    pub fn last_shows(&self, sample: &Sample, track: Option<&Track>) -> bool {
        matches!(&self.last, Some(last)
            if last == sample && same_place(self.last_track.as_ref(), track))
    }

    /// Samples offered so far (kept or not).
    pub fn offered(&self) -> usize {
        self.offered
    }

    /// The kept samples, and their tracks (none for a flight without).
    pub fn into_series(self) -> (Vec<Sample>, Vec<Track>) {
        (self.kept, self.tracks)
    }

    /// Inlined into the hot loops: called out of line with the sample in memory, its copy
    /// into the buffer read back the caller's eight-byte stores as sixteen-byte loads, which
    /// store forwarding cannot serve (a third of a fine-stepped Euler flight, `perf annotate`).
    #[inline(always)]
    fn push(&mut self, (sample, track): (Sample, Option<Track>), pinned: bool) {
        self.kept.push(sample);
        if let Some(track) = track {
            self.tracks.push(track);
        }
        if self.max != usize::MAX {
            self.push_pinned(pinned);
        }
    }

    /// The thinned recorder's part of [`Recorder::push`] (once per kept sample, not per step).
    #[inline(never)]
    fn push_pinned(&mut self, pinned: bool) {
        self.pinned.push(pinned);
        if self.kept.len() > 2 * self.max {
            self.thin();
        }
    }

    /// Drops every other unpinned sample and doubles the stride, in place (no new buffers).
    fn thin(&mut self) {
        let mut regular = 0usize;
        let mut len = 0;
        for i in 0..self.kept.len() {
            let pin = self.pinned[i];
            if !pin {
                regular += 1;
            }
            if pin || regular % 2 == 1 {
                (self.kept[len], self.pinned[len]) = (self.kept[i], pin);
                if let Some(&track) = self.tracks.get(i) {
                    self.tracks[len] = track;
                }
                len += 1;
            }
        }
        self.kept.truncate(len);
        self.tracks.truncate(len.min(self.tracks.len()));
        self.pinned.truncate(len);
        self.stride *= 2;
    }
}

/// Samples offered one per step of a hot loop. The running figures (countdown, count) are
/// held by value here, so that they can stay in registers, and are written back
/// by [`Batch::finish`]; updated in the recorder's memory at every step, they made a
/// fine-stepped flight about 6 % slower in wasm.
pub(crate) struct Batch<'a> {
    recorder: &'a mut Recorder,
    skip: usize,
    offered: usize,
}

impl Batch<'_> {
    /// Offers a sample of the time series.
    #[inline(always)]
    pub fn record(&mut self, sample: Sample) {
        if self.skip == 0 {
            self.skip = self.recorder.stride - 1;
            self.recorder.push((sample, None), false);
        } else {
            self.skip -= 1;
        }
        self.offered += 1;
    }

    /// Samples offered so far, in the recorder before and in this batch.
    #[inline(always)]
    pub fn offered(&self) -> usize {
        self.offered
    }

    /// Writes the running figures back to the recorder, with the last sample offered if
    /// any was (given here, not kept at every step: that cost a store of each sample).
    #[inline(always)]
    pub fn finish(self, last: Option<Sample>) {
        let recorder = self.recorder;
        if let Some(sample) = last {
            (recorder.last, recorder.last_track) = (Some(sample), None);
        }
        (recorder.skip, recorder.offered) = (self.skip, self.offered);
    }
}

/// Whether two tracks (or their absence) put the rocket at the same point and speed: at an
/// event that changes the equations, the axis the two phases give the same instant can differ
/// (along the rail, then into the wind), but it is one instant of the flight.
fn same_place(kept: Option<&Track>, offered: Option<&Track>) -> bool {
    match (kept, offered) {
        (Some(a), Some(b)) => {
            (a.east_m, a.north_m, a.speed_m_s) == (b.east_m, b.north_m, b.speed_m_s)
        }
        (None, None) => true,
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use crate::{simulate_scenario, simulate_scenario_keeping, EventKind, Scenario};

    fn fine_report_scenario() -> Scenario {
        let mut scenario = Scenario::default();
        scenario.integrator.dt_s = 0.001;
        scenario
    }

    #[test]
    fn thinned_flights_keep_every_event_and_the_same_summary() {
        let scenario = fine_report_scenario();
        let full = simulate_scenario(&scenario).unwrap();
        let thin = simulate_scenario_keeping(&scenario, Some(5000)).unwrap();
        assert!(
            thin.samples.len() <= 10_000 && thin.samples.len() >= 5000,
            "{}",
            thin.samples.len()
        );
        assert_eq!(thin.summary, full.summary);
        assert_eq!(thin.events, full.events);
        for event in &thin.events {
            assert!(thin.samples.contains(&event.at), "{:?} sample dropped", event.kind);
        }
        assert_eq!(thin.samples.first(), full.samples.first());
        assert_eq!(thin.samples.last(), full.samples.last());
        assert!(thin.samples.windows(2).all(|w| w[0].t_s <= w[1].t_s));
        assert!(thin.event(EventKind::Apogee).is_some());
    }

    #[test]
    fn thinned_samples_are_evenly_spaced_between_events() {
        let thin = simulate_scenario_keeping(&fine_report_scenario(), Some(2000)).unwrap();
        let gaps: Vec<f64> =
            thin.samples.windows(2).map(|w| w[1].t_s - w[0].t_s).filter(|&g| g > 1e-9).collect();
        let largest = gaps.iter().copied().fold(0.0, f64::max);
        let flight_s = thin.samples.last().unwrap().t_s;
        assert!(largest <= 2.0 * flight_s / 2000.0 + 1e-9, "gap {largest} s");
    }
}
