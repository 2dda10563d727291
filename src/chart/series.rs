//! The points of one chart: a quantity against time, thinned to at most a few points per pixel.

use crate::sim::{interpolated, Flight, Sample, Track, Units};
use crate::units::Dimension;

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

    /// What kind of quantity it is, which decides its unit.
    pub fn dimension(self) -> Dimension {
        match self {
            Quantity::Altitude => Dimension::Length,
            Quantity::Velocity => Dimension::Speed,
            Quantity::Acceleration => Dimension::Acceleration,
            Quantity::Mach => Dimension::Dimensionless,
            Quantity::DynamicPressure => Dimension::Pressure,
        }
    }

    /// The unit of the value axis in `units` (empty for the Mach number).
    pub fn unit(self, units: Units) -> &'static str {
        self.dimension().unit(units)
    }

    /// The chart's heading: its title and unit, "Altitude (m)"; "Mach number" alone.
    pub fn heading(self, units: Units) -> String {
        match self.unit(units) {
            "" => self.title().to_string(),
            unit => format!("{} ({unit})", self.title()),
        }
    }

    /// Whether the chart of `flight` draws its speed along the path as a second line: the
    /// velocity chart of a flight off the vertical, whose samples hold the vertical component.
    pub fn with_path_speed(self, flight: &Flight) -> bool {
        self == Quantity::Velocity && !flight.track.is_empty()
    }

    /// The chart's heading for `flight`: off the vertical the velocity and the acceleration
    /// are their vertical components ("Vertical velocity (m/s)"), as the samples hold them,
    /// and the velocity chart names its second line, the speed along the path.
    pub fn heading_of(self, flight: &Flight, units: Units) -> String {
        if self.with_path_speed(flight) {
            let [vertical, along] = Quantity::two_line_heading(units);
            return format!("{vertical} {along}");
        }
        self.heading_off_the_vertical(!flight.track.is_empty(), units)
    }

    /// The heading of the chart or column of this quantity: off the vertical the velocity
    /// and the acceleration are their vertical components ("Vertical velocity (m/s)").
    pub fn heading_off_the_vertical(self, off_the_vertical: bool, units: Units) -> String {
        match off_the_vertical && matches!(self, Quantity::Velocity | Quantity::Acceleration) {
            // ASCII only: Unicode lower-casing would cost the bundle its tables.
            true => format!("Vertical {}", self.heading(units).to_ascii_lowercase()),
            false => self.heading(units),
        }
    }

    /// The velocity chart's heading off the vertical in two parts, the one line's name each,
    /// for a caption that puts each line's look before its part.
    pub fn two_line_heading(units: Units) -> [String; 2] {
        let unit = Quantity::Velocity.unit(units);
        ["Vertical velocity and".to_string(), format!("speed along the path ({unit})")]
    }

    /// The value axis's title for `flight`: its heading, short where the chart has two lines
    /// ("Velocity and speed (m/s)"), which the caption's legend names.
    pub fn axis_title_of(self, flight: &Flight, units: Units) -> String {
        match self.with_path_speed(flight) {
            true => format!("Velocity and speed ({})", self.unit(units)),
            false => self.heading_of(flight, units),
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

/// The value of `quantity` in `flight` at `t_s`, SI: linear between the samples on either
/// side (the later value at an event's jump), `None` outside the flight.
pub fn value_at(flight: &Flight, quantity: Quantity, t_s: f64) -> Option<f64> {
    interpolated(&flight.samples, t_s, |i| quantity.of(&flight.samples[i]))
}

/// `figure` of `flight`'s track at `t_s`, SI, interpolated as [`value_at`]: of a vertical
/// flight, which has no track, its track over the pad ([`Track::over_the_pad`]).
pub fn track_value_at(flight: &Flight, figure: fn(&Track) -> f64, t_s: f64) -> Option<f64> {
    let samples = &flight.samples;
    match flight.track.len() == samples.len() {
        true => interpolated(samples, t_s, |i| figure(&flight.track[i])),
        false => interpolated(samples, t_s, |i| figure(&Track::over_the_pad(&samples[i]))),
    }
}

/// The (time, speed along the path) points of `flight` for the chart of `quantity`, thinned
/// as [`thinned_points`]: `None` unless that chart draws the speed ([`Quantity::with_path_speed`]).
pub fn path_speed_points(
    flight: &Flight,
    quantity: Quantity,
    max_points: usize,
) -> Option<Vec<(f64, f64)>> {
    let drawn = quantity.with_path_speed(flight) && flight.track.len() == flight.samples.len();
    drawn.then(|| thinned_by(&flight.samples, max_points, |i| flight.track[i].speed_m_s))
}

/// The (time, value) points of `quantity` in `flight`, at most about `max_points` of them.
///
/// When the flight has more samples, time is cut into `max_points / 4` equal columns and each
/// keeps its first, lowest, highest and last sample in time order, so that peaks, the jumps at
/// events and the line's ends are drawn exactly (the usual min–max decimation for line
/// charts). With two columns per device pixel of the plot the thinned line looks the same as
/// the full one. One pass over the samples, since this runs for each chart on every slider
/// tick.
pub fn thinned_points(flight: &Flight, quantity: Quantity, max_points: usize) -> Vec<(f64, f64)> {
    thinned_by(&flight.samples, max_points, |i| quantity.of(&flight.samples[i]))
}

/// The (time, `value` of sample index) points of `samples`, thinned as [`thinned_points`].
fn thinned_by(
    samples: &[Sample],
    max_points: usize,
    value: impl Fn(usize) -> f64,
) -> Vec<(f64, f64)> {
    if samples.len() <= max_points.max(4) {
        return samples.iter().enumerate().map(|(i, s)| (s.t_s, value(i))).collect();
    }
    let columns = (max_points / 4).max(1);
    let t_start_s = samples[0].t_s;
    let column_s = (samples[samples.len() - 1].t_s - t_start_s) / columns as f64;
    let mut points = Vec::with_capacity(4 * columns + 4);
    let mut column = Column::at(0, value(0));
    let mut column_end_s = t_start_s + column_s;
    for (i, sample) in samples.iter().enumerate().skip(1) {
        if sample.t_s >= column_end_s {
            column.push_to(&mut points, samples, &value);
            column = Column::at(i, value(i));
            let index = ((sample.t_s - t_start_s) / column_s).floor();
            column_end_s = t_start_s + (index + 1.0) * column_s;
            continue;
        }
        column.include(i, value(i));
    }
    column.push_to(&mut points, samples, &value);
    points
}

/// `points` (in time order) thinned as [`thinned_points`] thins a flight's samples: at most
/// about `max_points`, each column's first, lowest, highest and last kept.
pub fn thinned_pairs(points: &[(f64, f64)], max_points: usize) -> Vec<(f64, f64)> {
    if points.len() <= max_points.max(4) {
        return points.to_vec();
    }
    let columns = (max_points / 4).max(1);
    let (t0, t1) = (points[0].0, points[points.len() - 1].0);
    let width = (t1 - t0) / columns as f64;
    let mut kept = Vec::with_capacity(4 * columns + 4);
    let mut start = 0;
    while start < points.len() {
        let column = if width > 0.0 { ((points[start].0 - t0) / width).floor() } else { 0.0 };
        let end_t = t0 + (column + 1.0) * width;
        let end = start + points[start..].partition_point(|p| p.0 < end_t).max(1);
        let slice = &points[start..end];
        let low = (0..slice.len()).min_by(|&a, &b| slice[a].1.total_cmp(&slice[b].1)).unwrap_or(0);
        let high = (0..slice.len()).max_by(|&a, &b| slice[a].1.total_cmp(&slice[b].1)).unwrap_or(0);
        // The first and the last bound the extremes: only these two need ordering.
        let picks = [0, low.min(high), low.max(high), slice.len() - 1];
        let mut previous = None;
        for i in picks {
            if previous != Some(i) {
                kept.push(slice[i]);
            }
            previous = Some(i);
        }
        start = end;
    }
    kept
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
    fn at(i: usize, value: f64) -> Column {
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
    fn push_to(
        &self,
        points: &mut Vec<(f64, f64)>,
        samples: &[Sample],
        value: impl Fn(usize) -> f64,
    ) {
        // The first and the last bound the extremes: only these two need ordering.
        let kept = [self.first, self.low.min(self.high), self.low.max(self.high), self.last];
        let mut previous = None;
        for i in kept {
            if previous != Some(i) {
                points.push((samples[i].t_s, value(i)));
            }
            previous = Some(i);
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    /// The tilted launch example's flight: a model rocket from a rod tilted 30° east.
    pub(crate) fn tilted_launch() -> Flight {
        let example = &crate::presets::preset("tilted-launch").unwrap().scenario;
        crate::sim::simulate_scenario(example).unwrap()
    }

    #[test]
    fn off_the_vertical_the_velocity_and_acceleration_charts_say_they_are_vertical() {
        let vertical = simulate(&Inputs::default()).unwrap();
        assert_eq!(Quantity::Velocity.heading_of(&vertical, Units::Si), "Velocity (m/s)");
        let mut scenario = crate::sim::Scenario::default();
        scenario.launch.angle_deg = 5.0;
        let tilted = crate::sim::simulate_scenario(&scenario).unwrap();
        let velocity = Quantity::Velocity.heading_of(&tilted, Units::Si);
        assert_eq!(velocity, "Vertical velocity and speed along the path (m/s)");
        assert_eq!(
            Quantity::Velocity.axis_title_of(&tilted, Units::Si),
            "Velocity and speed (m/s)"
        );
        assert_eq!(Quantity::Velocity.axis_title_of(&vertical, Units::Si), "Velocity (m/s)");
        let acceleration = Quantity::Acceleration.heading_of(&tilted, Units::UsCustomary);
        assert_eq!(acceleration, "Vertical acceleration (ft/s²)");
        assert_eq!(Quantity::Altitude.heading_of(&tilted, Units::Si), "Altitude (m)");
    }

    #[test]
    fn the_speed_along_the_path_is_drawn_on_the_velocity_chart_of_a_flight_off_the_vertical() {
        let vertical = simulate(&Inputs::default()).unwrap();
        for quantity in Quantity::ALL {
            assert_eq!(path_speed_points(&vertical, quantity, 2000), None, "{quantity:?}");
        }
        let tilted = tilted_launch();
        assert_eq!(path_speed_points(&tilted, Quantity::Altitude, 2000), None);
        let thinned = path_speed_points(&tilted, Quantity::Velocity, 2000).unwrap();
        assert!(thinned.len() <= 2000 && thinned.len() > 1000, "{}", thinned.len());
        // Every sample kept: the speed is at least the vertical component's size.
        let speed = path_speed_points(&tilted, Quantity::Velocity, usize::MAX).unwrap();
        assert_eq!(speed.len(), tilted.samples.len());
        let vertical_part = thinned_points(&tilted, Quantity::Velocity, usize::MAX);
        for (&(t, v), &(t2, speed)) in vertical_part.iter().zip(&speed) {
            assert!(t == t2 && speed >= v.abs() - 1e-9, "{t}: {speed} against {v}");
        }
        let top = speed.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let top_vertical = vertical_part.iter().map(|p| p.1.abs()).fold(f64::MIN, f64::max);
        assert!(top > 1.05 * top_vertical, "{top} against {top_vertical}");
    }

    #[test]
    fn track_figures_are_interpolated_and_a_vertical_flight_stays_over_the_pad() {
        let vertical = simulate(&Inputs::default()).unwrap();
        let a = vertical.samples[10];
        let distance = |t: &Track| t.distance_m();
        assert_eq!(track_value_at(&vertical, distance, a.t_s), Some(0.0));
        let speed = track_value_at(&vertical, |t| t.speed_m_s, a.t_s);
        assert_eq!(speed, Some(a.velocity_m_s.abs()));
        let tilted = tilted_launch();
        let (i, j) = (tilted.samples.len() / 2, tilted.samples.len() / 2 + 1);
        let middle = 0.5 * (tilted.samples[i].t_s + tilted.samples[j].t_s);
        let between = track_value_at(&tilted, distance, middle).unwrap();
        let expected = 0.5 * (tilted.track[i].distance_m() + tilted.track[j].distance_m());
        assert!((between - expected).abs() < 1e-9 * expected && expected > 100.0, "{between}");
        let end = tilted.samples.last().unwrap().t_s;
        assert_eq!(track_value_at(&tilted, distance, end + 1.0), None);
    }

    #[test]
    fn values_between_samples_are_interpolated_and_none_outside() {
        let flight = simulate(&Inputs::default()).unwrap();
        let (a, b) = (&flight.samples[10], &flight.samples[11]);
        let middle = 0.5 * (a.t_s + b.t_s);
        let altitude = value_at(&flight, Quantity::Altitude, middle).unwrap();
        assert!((altitude - 0.5 * (a.altitude_m + b.altitude_m)).abs() < 1e-9);
        assert_eq!(value_at(&flight, Quantity::Velocity, a.t_s), Some(a.velocity_m_s));
        let last = flight.samples.last().unwrap();
        assert_eq!(value_at(&flight, Quantity::Altitude, last.t_s), Some(last.altitude_m));
        assert_eq!(value_at(&flight, Quantity::Altitude, last.t_s + 1.0), None);
        assert_eq!(value_at(&flight, Quantity::Altitude, -1.0), None);
        // At burnout the acceleration jumps: the value at the event is the one after it.
        let burnout = flight.summary.burnout.unwrap().t_s;
        let after = value_at(&flight, Quantity::Acceleration, burnout).unwrap();
        assert!(after < 0.0, "{after}");
    }

    #[test]
    fn pairs_are_thinned_like_samples() {
        let flight = simulate(&Inputs { dt_s: 0.001, ..Inputs::default() }).unwrap();
        let pairs: Vec<(f64, f64)> = flight.samples.iter().map(|s| (s.t_s, s.altitude_m)).collect();
        let thinned = thinned_pairs(&pairs, 2000);
        assert!(thinned.len() <= 2004 && thinned.len() > 1000, "{}", thinned.len());
        assert_eq!(thinned[0], pairs[0]);
        assert_eq!(*thinned.last().unwrap(), *pairs.last().unwrap());
        let peak = thinned.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(peak, pairs.iter().map(|p| p.1).fold(f64::MIN, f64::max));
        assert!(thinned.windows(2).all(|w| w[0].0 <= w[1].0));
        assert_eq!(thinned_pairs(&pairs[..3], 2000), pairs[..3]);
    }

    #[test]
    fn short_flights_keep_every_sample() {
        let flight = simulate(&Inputs { dt_s: 1.0, ..Inputs::default() }).unwrap();
        let points = thinned_points(&flight, Quantity::Altitude, 10_000);
        assert_eq!(points.len(), flight.samples.len());
    }

    #[test]
    fn thinning_bounds_the_points_and_keeps_the_peak_and_ends() {
        let flight = simulate(&Inputs { dt_s: 0.001, ..Inputs::default() }).unwrap();
        let points = thinned_points(&flight, Quantity::Altitude, 2000);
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
        let points = thinned_points(&flight, Quantity::Acceleration, 1000);
        let highest = points.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let lowest = points.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        // The summary's maxima are located between steps, so they are at least the largest
        // sample, and at dt = 1 ms within 1e-9 of it.
        let (max, min) =
            (flight.summary.max_acceleration_m_s2, -flight.summary.max_deceleration_m_s2);
        assert!(highest <= max && (max - highest) <= 1e-9 * max.abs(), "{highest} against {max}");
        assert!(lowest >= min && (lowest - min) <= 1e-9 * min.abs(), "{lowest} against {min}");
    }
}
