//! The charts' readout: which figures it shows at the crosshair's time and how each reads.
//! Every chart's quantity; for a flight off the vertical the velocity is its vertical
//! component, and the speed along the path and the distance from the pad are added.

use crate::chart::{track_value_at, value_at, Quantity};
use crate::sim::{Flight, Track, Units};
use crate::units::Dimension;

/// One column of the readout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Column {
    /// A chart's quantity.
    Chart(Quantity),
    /// The speed along the path, m/s.
    PathSpeed,
    /// The horizontal distance from the pad, m.
    Distance,
    /// The angle of attack of a rocket with a shape, degrees.
    AngleOfAttack,
}

/// The readout's columns: the report's three quantities (all five while the Mach number and
/// dynamic pressure charts are open), then, when a flight shown leaves the vertical, the
/// speed along the path and the distance from the pad.
pub fn columns(flow_open: bool, off_the_vertical: bool, shaped: bool) -> Vec<Column> {
    let quantities: &[Quantity] = if flow_open { &Quantity::ALL } else { &Quantity::REPORT };
    let mut columns: Vec<Column> = quantities.iter().map(|&q| Column::Chart(q)).collect();
    if off_the_vertical {
        columns.extend([Column::PathSpeed, Column::Distance]);
    }
    if shaped {
        columns.push(Column::AngleOfAttack);
    }
    columns
}

impl Column {
    /// The column's heading with its unit: off the vertical, the velocity and acceleration
    /// say they are vertical ("Vertical velocity (m/s)").
    pub fn heading(self, off_the_vertical: bool, units: Units) -> String {
        let with_unit = |title: &str| format!("{title} ({})", self.dimension().unit(units));
        match self {
            Column::Chart(q) => q.heading_off_the_vertical(off_the_vertical, units),
            Column::PathSpeed => with_unit("Speed along the path"),
            Column::Distance => with_unit("Distance from the pad"),
            Column::AngleOfAttack => with_unit("Angle of attack"),
        }
    }

    fn dimension(self) -> Dimension {
        match self {
            Column::Chart(q) => q.dimension(),
            Column::PathSpeed => Dimension::Speed,
            Column::Distance => Dimension::Length,
            Column::AngleOfAttack => Dimension::Angle,
        }
    }

    /// Its value in `flight` at `t_s`, SI; `None` outside the flight.
    pub fn value_at(self, flight: &Flight, t_s: f64) -> Option<f64> {
        match self {
            Column::Chart(q) => value_at(flight, q, t_s),
            Column::PathSpeed => track_value_at(flight, |t| t.speed_m_s, t_s),
            Column::Distance => track_value_at(flight, Track::distance_m, t_s),
            Column::AngleOfAttack => track_value_at(flight, |t| t.angle_of_attack_deg, t_s),
        }
    }
}

/// The cells of `flight` at `t_s`: each column's value with its unit, "ended" after its end.
pub fn cells(flight: &Flight, columns: &[Column], t_s: f64, units: Units) -> Vec<String> {
    columns
        .iter()
        .map(|&c| match c.value_at(flight, t_s) {
            Some(value) => c.dimension().format(value, units),
            None => "ended".to_string(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    #[test]
    fn a_vertical_flight_reads_as_before() {
        assert_eq!(columns(false, false, false), Quantity::REPORT.map(Column::Chart).to_vec());
        assert_eq!(columns(true, false, false), Quantity::ALL.map(Column::Chart).to_vec());
        let headings: Vec<String> =
            columns(false, false, false).iter().map(|c| c.heading(false, Units::Si)).collect();
        assert_eq!(headings, ["Altitude (m)", "Velocity (m/s)", "Acceleration (m/s²)"]);
    }

    #[test]
    fn off_the_vertical_it_adds_the_speed_along_the_path_and_the_distance_from_the_pad() {
        let shown = columns(false, true, false);
        assert_eq!(shown[3..], [Column::PathSpeed, Column::Distance]);
        let headings: Vec<String> = shown.iter().map(|c| c.heading(true, Units::Si)).collect();
        assert_eq!(headings[1], "Vertical velocity (m/s)");
        assert_eq!(headings[3..], ["Speed along the path (m/s)", "Distance from the pad (m)"]);
        assert_eq!(
            Column::Distance.heading(true, Units::UsCustomary),
            "Distance from the pad (ft)"
        );
        let example = &crate::presets::preset("tilted-launch").unwrap().scenario;
        let tilted = crate::sim::simulate_scenario(example).unwrap();
        let apogee = tilted.summary.apogee_time_s.unwrap();
        let row = cells(&tilted, &shown, apogee, Units::Si);
        let distance = crate::sim::format_number(tilted.summary.apogee_distance_m.unwrap());
        assert!(row[4].starts_with(&distance[..3]) && row[4].ends_with(" m"), "{row:?}");
        // At the apogee the climb has stopped: the speed is all horizontal.
        assert_eq!(row[1], "0 m/s", "{row:?}");
        assert_ne!(row[3], "0 m/s", "{row:?}");
        let end = tilted.samples.last().unwrap().t_s;
        assert_eq!(cells(&tilted, &shown, end + 1.0, Units::Si)[3], "ended");
        // A vertical flight pinned beside it stays over the pad.
        let vertical = simulate(&Inputs::default()).unwrap();
        assert_eq!(cells(&vertical, &shown, 10.0, Units::Si)[4], "0 m");
    }

    #[test]
    fn a_rocket_with_a_shape_reads_its_angle_of_attack() {
        let shown = columns(false, true, true);
        assert_eq!(shown.last(), Some(&Column::AngleOfAttack));
        assert_eq!(Column::AngleOfAttack.heading(true, Units::Si), "Angle of attack (°)");
        let example = &crate::presets::preset("model-rocket-breeze").unwrap().scenario;
        let flight = crate::sim::simulate_scenario(example).unwrap();
        // Largest at the rail's end (where the kept sample is the rail's, at 0°), then it turns
        // into the wind within a few hundredths of a second.
        let exit = flight.summary.max_angle_of_attack_time_s.unwrap();
        let largest = flight.summary.max_angle_of_attack_deg.unwrap();
        let soon = Column::AngleOfAttack.value_at(&flight, exit + 0.01).unwrap();
        assert!(soon > 0.5 * largest && soon < largest, "{soon} after {largest}");
        let later = Column::AngleOfAttack.value_at(&flight, exit + 1.0).unwrap();
        assert!(later < 0.1 * largest, "{later}");
    }
}
