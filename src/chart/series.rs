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
    /// Mach number (dimensionless).
    Mach,
    /// Dynamic pressure, Pa.
    DynamicPressure,
}

impl Quantity {
    /// The three charts of the report, in its order.
    pub const REPORT: [Quantity; 3] =
        [Quantity::Altitude, Quantity::Velocity, Quantity::Acceleration];

    /// Every quantity: the report's three, then Mach number and dynamic pressure.
    pub const ALL: [Quantity; 5] = [
        Quantity::Altitude,
        Quantity::Velocity,
        Quantity::Acceleration,
        Quantity::Mach,
        Quantity::DynamicPressure,
    ];

    /// The chart's title.
    pub fn title(self) -> &'static str {
        match self {
            Quantity::Altitude => "Altitude",
            Quantity::Velocity => "Velocity",
            Quantity::Acceleration => "Acceleration",
            Quantity::Mach => "Mach number",
            Quantity::DynamicPressure => "Dynamic pressure",
        }
    }

    /// The unit of the value axis.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Altitude => "m",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s²",
            Quantity::Mach => "–",
            Quantity::DynamicPressure => "Pa",
        }
    }

    /// A short stable identifier (for element ids and test hooks).
    pub fn id(self) -> &'static str {
        match self {
            Quantity::Altitude => "altitude",
            Quantity::Velocity => "velocity",
            Quantity::Acceleration => "acceleration",
            Quantity::Mach => "mach",
            Quantity::DynamicPressure => "dynamic-pressure",
        }
    }

    /// The quantity's value in one sample.
    pub fn of(self, sample: &Sample) -> f64 {
        match self {
            Quantity::Altitude => sample.altitude_m,
            Quantity::Velocity => sample.velocity_m_s,
            Quantity::Acceleration => sample.acceleration_m_s2,
            Quantity::Mach => sample.mach,
            Quantity::DynamicPressure => sample.dynamic_pressure_pa,
        }
    }
}

/// The points of every chart of one flight, thinned together in one pass.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FlightSeries {
    points: [Vec<(f64, f64)>; 5],
}

impl FlightSeries {
    /// The (time, value) points of every quantity, at most about `max_points` per quantity.
    ///
    /// When the flight has more samples, time is cut into `max_points / 4` equal columns and
    /// each keeps, per quantity, its first, lowest, highest and last sample in time order, so
    /// that peaks, the jumps at events and the line's ends are drawn exactly (the usual min–max
    /// decimation for line charts). One pass over the samples, since this runs on every
    /// slider tick.
    pub fn of(flight: &Flight, max_points: usize) -> FlightSeries {
        let samples = &flight.samples;
        if samples.len() <= max_points.max(4) {
            let all = |q: Quantity| samples.iter().map(|s| (s.t_s, q.of(s))).collect();
            return FlightSeries { points: Quantity::ALL.map(all) };
        }
        let columns = (max_points / 4).max(1);
        let t_start_s = samples[0].t_s;
        let column_s = (samples[samples.len() - 1].t_s - t_start_s) / columns as f64;
        let mut points = Quantity::ALL.map(|_| Vec::with_capacity(4 * columns + 4));
        let mut column = Quantity::ALL.map(|q| Column::at(0, q, samples));
        let mut column_end_s = t_start_s + column_s;
        for (i, sample) in samples.iter().enumerate().skip(1) {
            if sample.t_s >= column_end_s {
                for (q, quantity) in Quantity::ALL.into_iter().enumerate() {
                    column[q].push_to(&mut points[q], quantity, samples);
                }
                column = Quantity::ALL.map(|q| Column::at(i, q, samples));
                let index = ((sample.t_s - t_start_s) / column_s).floor();
                column_end_s = t_start_s + (index + 1.0) * column_s;
                continue;
            }
            for (q, quantity) in Quantity::ALL.into_iter().enumerate() {
                column[q].include(i, quantity.of(sample));
            }
        }
        for (q, quantity) in Quantity::ALL.into_iter().enumerate() {
            column[q].push_to(&mut points[q], quantity, samples);
        }
        FlightSeries { points }
    }

    /// The points of one quantity, in time order.
    pub fn get(&self, quantity: Quantity) -> &[(f64, f64)] {
        let index = Quantity::ALL.iter().position(|&q| q == quantity).unwrap_or(0);
        &self.points[index]
    }
}

/// Indices of the samples a column keeps for one quantity, with the extremes' values.
#[derive(Clone, Copy)]
struct Column {
    first: usize,
    low: usize,
    high: usize,
    last: usize,
    low_value: f64,
    high_value: f64,
}

impl Column {
    fn at(i: usize, quantity: Quantity, samples: &[Sample]) -> Column {
        let value = quantity.of(&samples[i]);
        Column { first: i, low: i, high: i, last: i, low_value: value, high_value: value }
    }

    fn include(&mut self, i: usize, value: f64) {
        self.last = i;
        if value < self.low_value {
            (self.low, self.low_value) = (i, value);
        }
        if value > self.high_value {
            (self.high, self.high_value) = (i, value);
        }
    }

    /// Pushes the kept samples in time order, each once.
    fn push_to(&self, points: &mut Vec<(f64, f64)>, quantity: Quantity, samples: &[Sample]) {
        let mut kept = [self.first, self.low, self.high, self.last];
        kept.sort_unstable();
        let mut previous = None;
        for i in kept {
            if previous != Some(i) {
                points.push((samples[i].t_s, quantity.of(&samples[i])));
            }
            previous = Some(i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    #[test]
    fn short_flights_keep_every_sample() {
        let flight = simulate(&Inputs { dt_s: 1.0, ..Inputs::default() }).unwrap();
        let points = FlightSeries::of(&flight, 10_000).get(Quantity::Altitude).to_vec();
        assert_eq!(points.len(), flight.samples.len());
    }

    #[test]
    fn thinning_bounds_the_points_and_keeps_the_peak_and_ends() {
        let flight = simulate(&Inputs { dt_s: 0.001, ..Inputs::default() }).unwrap();
        let points = FlightSeries::of(&flight, 2000).get(Quantity::Altitude).to_vec();
        assert!(points.len() <= 2000, "{} points", points.len());
        let peak = points.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(peak, flight.summary.apogee_m);
        let last = flight.samples.last().unwrap();
        assert_eq!(points.last(), Some(&(last.t_s, last.altitude_m)));
        assert_eq!(points[0], (0.0, 0.0));
        assert!(points.windows(2).all(|w| w[0].0 <= w[1].0), "not in time order");
    }

    #[test]
    fn thinning_keeps_the_acceleration_jump_at_burnout() {
        let flight = simulate(&Inputs { dt_s: 0.001, ..Inputs::default() }).unwrap();
        let points = FlightSeries::of(&flight, 1000).get(Quantity::Acceleration).to_vec();
        let highest = points.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let lowest = points.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert_eq!(highest, flight.summary.max_acceleration_m_s2);
        assert_eq!(lowest, -flight.summary.max_deceleration_m_s2);
    }
}
