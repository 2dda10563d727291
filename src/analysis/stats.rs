//! Summary statistics of a sample: mean, standard deviation, percentiles, a histogram.
//!
//! Written here rather than taken from a statistics crate: these few lines are all a
//! dispersion needs, and the crates that offer them (statrs and the like) bring far more into
//! the page's bundle than they would save.

/// Statistics of one quantity over many flights.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    /// How many values.
    pub count: usize,
    /// Their mean.
    pub mean: f64,
    /// Their sample standard deviation (n − 1 in the denominator; 0 for fewer than two).
    pub std_dev: f64,
    /// The 5th percentile.
    pub p5: f64,
    /// The 95th percentile.
    pub p95: f64,
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
}

impl Stats {
    /// The statistics of `values` (all finite), `None` for no values.
    pub fn of(values: &[f64]) -> Option<Stats> {
        if values.is_empty() {
            return None;
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let squares: f64 = values.iter().map(|v| (v - mean) * (v - mean)).sum();
        let std_dev = if values.len() > 1 { (squares / (n - 1.0)).sqrt() } else { 0.0 };
        let mut sorted = values.to_vec();
        // Values equal in the total order have the same bits, so an unstable sort gives the
        // same sequence (and the page then needs only one sorting algorithm's code).
        sorted.sort_unstable_by(f64::total_cmp);
        Some(Stats {
            count: values.len(),
            mean,
            std_dev,
            p5: percentile(&sorted, 0.05),
            p95: percentile(&sorted, 0.95),
            min: sorted[0],
            max: sorted[sorted.len() - 1],
        })
    }

    /// The standard error of the mean, σ/√n.
    pub fn standard_error(&self) -> f64 {
        self.std_dev / (self.count as f64).sqrt()
    }
}

/// The `q` quantile of `sorted` (ascending, not empty), interpolated linearly between order
/// statistics (Hyndman & Fan 1996, type 7: R's and NumPy's default).
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    let position = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let below = position.floor() as usize;
    let above = (below + 1).min(sorted.len() - 1);
    sorted[below] + (position - below as f64) * (sorted[above] - sorted[below])
}

/// The share of `values` within `tolerance` of `target` (0 for no values).
pub fn share_within(values: &[f64], target: f64, tolerance: f64) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let within = values.iter().filter(|v| (*v - target).abs() <= tolerance).count();
    within as f64 / values.len() as f64
}

/// `values` counted in `bins` equal bins from their smallest to their largest: (lower edge,
/// upper edge, count) each. Values all equal (one flight, or a spread of zero) span nothing:
/// the bins are then of zero width at the value, still `bins` of them, and the middle one holds
/// every value, so that a histogram always has as many counts as it says.
pub fn histogram(values: &[f64], bins: usize) -> Vec<(f64, f64, usize)> {
    let Some(stats) = Stats::of(values) else { return Vec::new() };
    let bins = bins.max(1);
    let width = (stats.max - stats.min) / bins as f64;
    if width <= 0.0 {
        let count = |i: usize| if i == bins / 2 { values.len() } else { 0 };
        return (0..bins).map(|i| (stats.min, stats.min, count(i))).collect();
    }
    let mut counts = vec![0; bins];
    for v in values {
        let bin = (((v - stats.min) / width) as usize).min(bins - 1);
        counts[bin] += 1;
    }
    let edge = |i: usize| stats.min + i as f64 * width;
    counts.into_iter().enumerate().map(|(i, n)| (edge(i), edge(i + 1), n)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_of_a_known_sample() {
        let stats = Stats::of(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!(stats.mean, 5.0);
        assert!((stats.std_dev - (32.0_f64 / 7.0).sqrt()).abs() < 1e-15);
        assert_eq!((stats.min, stats.max), (2.0, 9.0));
        // NumPy: np.percentile([2,4,4,4,5,5,7,9], [5, 95]) = [2.7, 8.3].
        assert!((stats.p5 - 2.7).abs() < 1e-12 && (stats.p95 - 8.3).abs() < 1e-12, "{stats:?}");
        assert_eq!(Stats::of(&[]), None);
        assert_eq!(Stats::of(&[3.0]).unwrap().std_dev, 0.0);
    }

    #[test]
    fn shares_and_histograms_count_every_value() {
        let values: Vec<f64> = (0..100).map(f64::from).collect();
        assert_eq!(share_within(&values, 50.0, 10.0), 0.21);
        let bins = histogram(&values, 10);
        assert_eq!(bins.len(), 10);
        assert_eq!(bins.iter().map(|b| b.2).sum::<usize>(), 100);
        assert!(bins.iter().all(|b| b.2 == 10), "{bins:?}");
        let equal = histogram(&[1.0, 1.0], 5);
        assert_eq!(equal.len(), 5, "{equal:?}");
        assert_eq!(equal.iter().map(|b| b.2).collect::<Vec<_>>(), [0, 0, 2, 0, 0]);
        assert!(equal.iter().all(|b| (b.0, b.1) == (1.0, 1.0)), "{equal:?}");
        assert_eq!(histogram(&[7.0], 30).len(), 30);
    }
}
