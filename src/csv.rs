//! The time series as CSV: one row per sample, units in the header, events named on the row
//! of the sample at which they were logged. Times increase from row to row except at an event
//! that changes what a sample shows (a burnout under thrust, a staging, a parachute opening),
//! which has a row before it and a different one after it at the same time. The command line's
//! `--csv` and the page's "Download CSV" both write it with this code.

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

/// The track's columns, for a flight that leaves the vertical: where it is over the ground and
/// its speed along the path.
const TRACK_NAMES: [&str; 3] = ["east_m", "north_m", "speed_m_s"];
/// Their dimensions.
const TRACK_DIMENSIONS: [Dimension; 3] = [Dimension::Length, Dimension::Length, Dimension::Speed];

/// The attitude's columns, for a rocket with a shape: its angle of attack and its axis (a unit
/// vector east, north, up), the same in both systems of units.
const ATTITUDE_NAMES: [&str; 4] = ["angle_of_attack_deg", "axis_east", "axis_north", "axis_up"];

/// The track's column names in `units`.
fn track_names(units: Units) -> [&'static str; 3] {
    match units {
        Units::Si => TRACK_NAMES,
        Units::UsCustomary => ["east_ft", "north_ft", "speed_ft_s"],
    }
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
    let track_finite = flight.track.iter().all(|t| {
        [t.east_m, t.north_m, t.speed_m_s, t.angle_of_attack_deg].iter().all(|v| v.is_finite())
    });
    let bad_sample = flight.samples.iter().find(|s| !s.values().iter().all(|v| v.is_finite()));
    if let Some(sample) = bad_sample.or(flight.samples.first().filter(|_| !track_finite)) {
        let message =
            format!("the flight has a value that is not a number at t = {} s", sample.t_s);
        return Err(io::Error::other(message));
    }
    // The header: every column with its unit (the track's too, for a flight that has one),
    // then the events.
    let mut names = column_names(units);
    let tracked = !flight.track.is_empty();
    if tracked {
        names.extend(track_names(units).map(String::from));
    }
    // A rocket with a shape turns at its own rate: its attitude too.
    let turning = tracked && flight.summary.max_angle_of_attack_deg.is_some();
    if turning {
        names.extend(ATTITUDE_NAMES.map(String::from));
    }
    writeln!(out, "{},event", names.join(","))?;
    let mut events = flight.events.iter().peekable();
    // Each row is formed in one buffer and written at once: number by number through
    // `write!`, the text formatting would take many times as long as the flight.
    let mut row = Vec::with_capacity(256);
    let mut digits = zmij::Buffer::new();
    for (index, sample) in flight.samples.iter().enumerate() {
        row.clear();
        push_numbers(&mut row, &mut digits, sample, units);
        if let Some(track) = flight.track.get(index).filter(|_| tracked) {
            let values = [track.east_m, track.north_m, track.speed_m_s];
            for (value, dimension) in values.into_iter().zip(TRACK_DIMENSIONS) {
                row.push(b',');
                push_number(&mut row, &mut digits, dimension.shown(value, units));
            }
            if turning {
                let [east, north, up] = track.axis;
                for value in [track.angle_of_attack_deg, east, north, up] {
                    row.push(b',');
                    push_number(&mut row, &mut digits, value);
                }
            }
        }
        // Each event is a copy of the sample recorded when it was logged, and both lists are in
        // time order: so the next events equal to this sample are its events.
        let mut separator = ",";
        while let Some(event) = events.next_if(|e| e.at == *sample) {
            row.extend_from_slice(separator.as_bytes());
            row.extend_from_slice(kind_id(event.kind).as_bytes());
            separator = " ";
        }
        if separator == "," {
            row.push(b',');
        }
        row.push(b'\n');
        out.write_all(&row)?;
    }
    out.flush()
}

fn push_numbers(row: &mut Vec<u8>, digits: &mut zmij::Buffer, s: &Sample, units: Units) {
    for (i, (value, dimension)) in s.values().iter().zip(COLUMN_DIMENSIONS).enumerate() {
        if i > 0 {
            row.push(b',');
        }
        push_number(row, digits, dimension.shown(*value, units));
    }
}

/// `value` (finite) in its shortest exact form: plain between 1e-5 and 1e16, with an exponent
/// outside; the same text as `format!("{value}")` and `format!("{value:e}")`.
fn push_number(row: &mut Vec<u8>, digits: &mut zmij::Buffer, value: f64) {
    let plain = value == 0.0 || (1e-5..1e16).contains(&value.abs());
    if !plain || may_be_halfway(value) {
        // Rare in a flight; the standard library's formatting is fast enough for these.
        let text = if plain { format!("{value}") } else { format!("{value:e}") };
        row.extend_from_slice(text.as_bytes());
        return;
    }
    // zmij finds the same shortest digits that read back (by the Schubfach method) and writes
    // plain notation in this range, with ".0" on whole numbers, which Rust's `{}` leaves off.
    let text = digits.format_finite(value);
    row.extend_from_slice(text.strip_suffix(".0").unwrap_or(text).as_bytes());
}

/// Whether `value` (normal, not 0) may lie exactly halfway between its two nearest shortest
/// decimals: there zmij rounds the last digit to even and the standard library up
/// (2 204 455 245 086 954.25 is "…954.2" in one and "…954.3" in the other). Halfway needs an exact
/// decimal expansion one digit longer than the shortest, so at most 18 significant digits.
/// With b = ⌊log₂|v|⌋, d = ⌊log₁₀|v|⌋ and tz trailing zero bits in the 53-bit significand,
/// the exact expansion has 53 + d − b − tz significant digits (whole numbers below 2^53 are
/// their own shortest form, never halfway); this tests that count against 19 with d taken
/// from below, so that it errs towards the standard library.
fn may_be_halfway(value: f64) -> bool {
    const SIGNIFICAND_BITS: u32 = 52;
    if value.fract() == 0.0 && value.abs() < 2f64.powi(53) {
        return false;
    }
    let bits = value.to_bits();
    let b = ((bits >> SIGNIFICAND_BITS) & 0x7ff) as i32 - 1023;
    let significand = (bits & ((1 << SIGNIFICAND_BITS) - 1)) | (1 << SIGNIFICAND_BITS);
    let tz = significand.trailing_zeros() as i32;
    // ⌊b·log₁₀2⌋ by 1233/4096 ≈ log₁₀2 (exact for |b| < 1000; the shift rounds down), less one.
    let d_low = ((b * 1233) >> 12) - 1;
    53 + d_low - b - tz <= 19
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    /// The text of `value` as the standard library writes it (the CSV's format, which the fast writer must match).
    fn std_text(value: f64) -> String {
        if value == 0.0 || (1e-5..1e16).contains(&value.abs()) {
            format!("{value}")
        } else {
            format!("{value:e}")
        }
    }

    #[test]
    fn numbers_are_written_as_the_standard_library_writes_them() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(11);
        let mut values = vec![0.0, -0.0, 1.0, 100.0, 1e-5, 9.999_999_999_999_999e-6, 1e16];
        values.extend([1e16_f64.next_down(), 1e15, 5e-324, f64::MAX, f64::MIN_POSITIVE, 0.1]);
        // Random bit patterns cover every exponent; random decimals the flights' range.
        values.extend((0..100_000).map(|_| f64::from_bits(rng.random::<u64>())));
        values.extend((0..100_000).map(|_| rng.random_range(-1e6..1e6_f64)));
        // Few significant bits at every magnitude: where exact decimals are short enough to
        // lie halfway between two shortest ones (2204455245086954.25).
        for exponent in 1000..1077_u64 {
            for trailing_zeros in 0..52 {
                let significand = rng.random::<u64>() & ((1 << 52) - (1 << trailing_zeros));
                values.push(f64::from_bits((exponent << 52) | significand));
            }
        }
        values.push(2_204_455_245_086_954.0 + 0.25); // exactly …954.25
        for value in values.into_iter().filter(|v| v.is_finite()) {
            assert_eq!(written(value), std_text(value), "{value:e}");
        }
    }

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
        let mut row = Vec::new();
        push_number(&mut row, &mut zmij::Buffer::new(), value);
        String::from_utf8(row).unwrap()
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
