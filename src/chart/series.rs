//! The points of one chart: a quantity against time, thinned to at most a few points per pixel.

use crate::sim::{Flight, Sample};

/// A quantity plotted against time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// Altitude, m.
    Altitude,
    /// Vertical velocity, m/s.
    Velocity,
    /// Vertical acceleration, m/s².
    Acceleration,
}

impl Quantity {
    /// The three charts of the report, in its order.
    pub const ALL: [Quantity; 3] = [
        Quantity::Altitude,
        Quantity::Velocity,
        Quantity::Acceleration,
    ];

    /// The chart's title.
    pub fn title(self) -> &'static str {
        match self {
            Quantity::Altitude => "Altitude",
            Quantity::Velocity => "Velocity",
            Quantity::Acceleration => "Acceleration",
        }
    }

    /// The unit of the value axis.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Altitude => "m",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s²",
        }
    }

    /// A short stable identifier (for element ids and test hooks).
    pub fn id(self) -> &'static str {
        match self {
            Quantity::Altitude => "altitude",
            Quantity::Velocity => "velocity",
            Quantity::Acceleration => "acceleration",
        }
    }

    /// The quantity's value in one sample.
    pub fn of(self, sample: &Sample) -> f64 {
        match self {
            Quantity::Altitude => sample.altitude_m,
            Quantity::Velocity => sample.velocity_m_s,
            Quantity::Acceleration => sample.acceleration_m_s2,
        }
    }
}

/// The (time, value) points of `quantity`, at most about `max_points` of them.
///
/// When the flight has more samples, time is cut into `max_points / 4` equal columns and each
/// keeps its first, lowest, highest and last sample in time order, so that peaks, the jumps at
/// events and the line's ends are all drawn exactly (the usual min–max decimation for line
/// charts). Columns that hold no sample are skipped.
pub fn series(flight: &Flight, quantity: Quantity, max_points: usize) -> Vec<(f64, f64)> {
    let samples = &flight.samples;
    let point = |s: &Sample| (s.t_s, quantity.of(s));
    if samples.len() <= max_points.max(4) {
        return samples.iter().map(point).collect();
    }
    let columns = (max_points / 4).max(1);
    let (t_start_s, t_end_s) = (samples[0].t_s, samples[samples.len() - 1].t_s);
    let column_s = (t_end_s - t_start_s) / columns as f64;
    let column_of = |s: &Sample| {
        let index = ((s.t_s - t_start_s) / column_s) as usize;
        index.min(columns - 1)
    };
    let mut points = Vec::with_capacity(4 * columns);
    let mut start = 0;
    while start < samples.len() {
        let column = column_of(&samples[start]);
        let end = start
            + samples[start..]
                .iter()
                .take_while(|s| column_of(s) == column)
                .count();
        push_column(&samples[start..end], quantity, &mut points);
        start = end;
    }
    points
}

/// Pushes a column's first, extreme and last samples, in time order, without repeats.
fn push_column(column: &[Sample], quantity: Quantity, points: &mut Vec<(f64, f64)>) {
    let by_value = |a: &&Sample, b: &&Sample| quantity.of(a).total_cmp(&quantity.of(b));
    let (Some(low), Some(high)) = (
        column.iter().min_by(by_value),
        column.iter().max_by(by_value),
    ) else {
        return;
    };
    let mut picks = [&column[0], low, high, &column[column.len() - 1]];
    picks.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    let mut last: Option<&Sample> = None;
    for pick in picks {
        if last.is_none_or(|previous| !std::ptr::eq(previous, pick)) {
            points.push((pick.t_s, quantity.of(pick)));
        }
        last = Some(pick);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    #[test]
    fn short_flights_keep_every_sample() {
        let flight = simulate(&Inputs {
            dt_s: 1.0,
            ..Inputs::default()
        })
        .unwrap();
        let points = series(&flight, Quantity::Altitude, 10_000);
        assert_eq!(points.len(), flight.samples.len());
    }

    #[test]
    fn thinning_bounds_the_points_and_keeps_the_peak_and_ends() {
        let flight = simulate(&Inputs {
            dt_s: 0.001,
            ..Inputs::default()
        })
        .unwrap();
        let points = series(&flight, Quantity::Altitude, 2000);
        assert!(points.len() <= 2000, "{} points", points.len());
        let peak = points.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(peak, flight.summary.apogee_m);
        let last = flight.samples.last().unwrap();
        assert_eq!(points.last(), Some(&(last.t_s, last.altitude_m)));
        assert_eq!(points[0], (0.0, 0.0));
        assert!(
            points.windows(2).all(|w| w[0].0 <= w[1].0),
            "not in time order"
        );
    }

    #[test]
    fn thinning_keeps_the_acceleration_jump_at_burnout() {
        let flight = simulate(&Inputs {
            dt_s: 0.001,
            ..Inputs::default()
        })
        .unwrap();
        let points = series(&flight, Quantity::Acceleration, 1000);
        let highest = points.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let lowest = points.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert_eq!(highest, flight.summary.max_acceleration_m_s2);
        assert_eq!(lowest, -flight.summary.max_deceleration_m_s2);
    }
}
