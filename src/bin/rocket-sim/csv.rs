//! The time series as CSV: one row per sample, units in the header, events named on the row
//! of the sample at which they were logged.

use super::json::kind_id;
use rocket_sim::sim::{Flight, Sample};
use std::io::{self, Write};

/// Writes the CSV of `flight` to `out`. Numbers are written in their shortest form that reads
/// back exactly, as decimals from 0.000 01 to 1e16 and with an exponent outside (1e-300, not
/// three hundred digits). A flight with a value that is not finite is refused before anything
/// is written.
pub fn write(out: &mut impl Write, flight: &Flight) -> io::Result<()> {
    if let Some(sample) = flight.samples.iter().find(|s| !s.values().iter().all(|v| v.is_finite()))
    {
        let message =
            format!("the flight has a value that is not a number at t = {} s", sample.t_s);
        return Err(io::Error::other(message));
    }
    // The header: every column with its unit, then the events.
    writeln!(out, "{},event", Sample::VALUE_NAMES.join(","))?;
    let mut events = flight.events.iter().peekable();
    for sample in &flight.samples {
        write_numbers(out, sample)?;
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

fn write_numbers(out: &mut impl Write, s: &Sample) -> io::Result<()> {
    for (i, value) in s.values().iter().enumerate() {
        if i > 0 {
            out.write_all(b",")?;
        }
        write_number(out, *value)?;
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
    use super::write_number;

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
