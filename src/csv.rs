//! The time series as CSV: one row per sample, units in the header, events named on the row
//! of the sample at which they were logged. The command line's `--csv` and the page's
//! "Download CSV" both write it with this code.

use crate::sim::{EventKind, Flight, Sample, Units};
use crate::units::Dimension;
use std::io::{self, Write};

/// The dimension of each of [`Sample::VALUE_NAMES`]' columns.
const COLUMN_DIMENSIONS: [Dimension; 9] = [
    Dimension::Time,
    Dimension::Length,
    Dimension::Speed,
    Dimension::Acceleration,
    Dimension::Mass,
    Dimension::Force,
    Dimension::Force,
    Dimension::Dimensionless,
    Dimension::Pressure,
];

/// A stable identifier for an event kind ("burnout", "max_q"), as the CSV and JSON write it.
pub fn kind_id(kind: EventKind) -> String {
    kind.label().to_ascii_lowercase().replace([' ', '-'], "_")
}

/// The header's column names: SI's are [`Sample::VALUE_NAMES`]; in US customary units each
/// dimensional name carries its unit instead ("altitude_ft", "thrust_lbf").
fn column_names(units: Units) -> Vec<String> {
    let si_suffixes = ["_s", "_m", "_m_s", "_m_s2", "_kg", "_n", "_n", "", "_pa"];
    let us_suffixes = ["_s", "_ft", "_ft_s", "_ft_s2", "_lb", "_lbf", "_lbf", "", "_lbf_ft2"];
    Sample::VALUE_NAMES
        .iter()
        .zip(si_suffixes.iter().zip(us_suffixes))
        .map(|(name, (si, us))| match units {
            Units::Si => name.to_string(),
            Units::UsCustomary => format!("{}{us}", name.strip_suffix(si).unwrap_or(name)),
        })
        .collect()
}

/// The CSV of `flight` in `units` as text (an error if a value is not finite).
pub fn to_string(flight: &Flight, units: Units) -> Result<String, String> {
    let mut out = Vec::new();
    write(&mut out, flight, units).map_err(|e| e.to_string())?;
    String::from_utf8(out).map_err(|e| e.to_string())
}

/// Writes the CSV of `flight` in `units` to `out`. Numbers are written in their shortest form
/// that reads back exactly, as decimals from 0.000 01 to 1e16 and with an exponent outside
/// (1e-300, not three hundred digits). A flight with a value that is not finite is refused
/// before anything is written.
pub fn write(out: &mut impl Write, flight: &Flight, units: Units) -> io::Result<()> {
    if let Some(sample) = flight.samples.iter().find(|s| !s.values().iter().all(|v| v.is_finite()))
    {
        let message =
            format!("the flight has a value that is not a number at t = {} s", sample.t_s);
        return Err(io::Error::other(message));
    }
    // The header: every column with its unit, then the events.
    writeln!(out, "{},event", column_names(units).join(","))?;
    let mut events = flight.events.iter().peekable();
    for sample in &flight.samples {
        write_numbers(out, sample, units)?;
        // Each event is a copy of the sample recorded when it was logged, and both lists are in
        // time order: so the next events equal to this sample are its events.
        let mut separator = ",";
        while let Some(event) = events.next_if(|e| e.at == *sample) {
            write!(out, "{separator}{}", kind_id(event.kind))?;
            separator = " ";
        }
        if separator == "," {
            out.write_all(b",")?;
        }
        out.write_all(b"\n")?;
    }
    out.flush()
}

fn write_numbers(out: &mut impl Write, s: &Sample, units: Units) -> io::Result<()> {
    for (i, (value, dimension)) in s.values().iter().zip(COLUMN_DIMENSIONS).enumerate() {
        if i > 0 {
            out.write_all(b",")?;
        }
        write_number(out, dimension.shown(*value, units))?;
    }
    Ok(())
}

/// `value` in its shortest exact form: plain between 1e-5 and 1e16, with an exponent outside.
fn write_number(out: &mut impl Write, value: f64) -> io::Result<()> {
    if value == 0.0 || (1e-5..1e16).contains(&value.abs()) {
        write!(out, "{value}")
    } else {
        write!(out, "{value:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    #[test]
    fn the_header_names_every_column_with_its_unit() {
        assert_eq!(column_names(Units::Si), Sample::VALUE_NAMES);
        let us = column_names(Units::UsCustomary).join(",");
        assert_eq!(
            us,
            "t_s,altitude_ft,velocity_ft_s,acceleration_ft_s2,mass_lb,thrust_lbf,drag_lbf,mach,dynamic_pressure_lbf_ft2"
        );
    }

    #[test]
    fn us_customary_rows_are_the_si_rows_converted() {
        let flight = simulate(&Inputs { dt_s: 1.0, ..Inputs::default() }).unwrap();
        let si = to_string(&flight, Units::Si).unwrap();
        let us = to_string(&flight, Units::UsCustomary).unwrap();
        assert_eq!(si.lines().count(), us.lines().count());
        for (si_row, us_row) in si.lines().zip(us.lines()).skip(1) {
            let cells = |row: &str| -> Vec<String> { row.split(',').map(String::from).collect() };
            let (a, b) = (cells(si_row), cells(us_row));
            assert_eq!(a[0], b[0], "time is seconds in both");
            assert_eq!(a[9], b[9], "the same events");
            // Every column in its own US unit: ft, ft/s, ft/s², lb, lbf, lbf, Mach, lbf/ft².
            let per_us_unit = [
                1.0,
                0.3048,
                0.3048,
                0.3048,
                0.453_592_37,
                4.448_221_615_260_5,
                4.448_221_615_260_5,
                1.0,
                47.880_258_980_335_85,
            ];
            for (k, factor) in per_us_unit.iter().enumerate() {
                let (si, us): (f64, f64) = (a[k].parse().unwrap(), b[k].parse().unwrap());
                assert!(
                    (us * factor - si).abs() <= 1e-12 * si.abs(),
                    "column {k}: {us} against {si}"
                );
            }
        }
    }

    fn written(value: f64) -> String {
        let mut out = Vec::new();
        write_number(&mut out, value).unwrap();
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn numbers_are_short_and_read_back_exactly() {
        for (value, text) in [
            (0.1, "0.1"),
            (1e-300, "1e-300"),
            (-2.5e-7, "-2.5e-7"),
            (40070.38148475119, "40070.38148475119"),
            (3.391e27, "3.391e27"),
            (0.0, "0"),
        ] {
            assert_eq!(written(value), text);
            assert_eq!(text.parse::<f64>().unwrap(), value);
        }
    }
}
