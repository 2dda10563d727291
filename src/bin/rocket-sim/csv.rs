//! The time series as CSV: one row per sample, units in the header, events named on the row
//! of the sample at which they were logged.

use super::json::kind_id;
use rocket_sim::sim::{Flight, Sample};
use std::io::{self, Write};

/// Writes the CSV of `flight` to `out`. Numbers are written in full (shortest round-trip form).
pub fn write(out: &mut impl Write, flight: &Flight) -> io::Result<()> {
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
        write!(out, "{value}")?;
    }
    Ok(())
}
