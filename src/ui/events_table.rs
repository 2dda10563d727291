//! The list of located events of the flight on show.

use crate::page::pinned::SharedFlight;
use crate::sim::{format_number, Units};
use crate::units::Dimension;
use leptos::prelude::*;

/// A table of events: what, which stage, when, where, how fast.
#[component]
pub fn EventsTable(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
    /// The units shown.
    units: Signal<Units>,
) -> impl IntoView {
    let rows = move || {
        let units = units.get();
        let Some(shared) = flight.get() else { return Vec::new() };
        let flight = &shared.flight;
        let several_stages = flight.summary.stage_burnouts.len() > 1;
        let mut rows: Vec<(f64, String, String, String)> = flight
            .events
            .iter()
            .map(|event| {
                let name = if several_stages {
                    format!("{} (stage {})", event.kind.label(), event.stage + 1)
                } else {
                    event.kind.label().to_string()
                };
                let (altitude, velocity) = (event.at.altitude_m, event.at.velocity_m_s);
                let cells = (
                    Dimension::Length.format(altitude, units),
                    Dimension::Speed.format(velocity, units),
                );
                (event.at.t_s, name, cells.0, cells.1)
            })
            .collect();
        let summary = &flight.summary;
        if summary.max_dynamic_pressure_pa > 0.0 {
            // Max Q is not an event of the flight's log but an extreme, with its time.
            let q = Dimension::Pressure.format(summary.max_dynamic_pressure_pa, units);
            let name = format!("Max Q ({q})");
            let dash = "\u{2014}".to_string();
            let row = (summary.max_dynamic_pressure_time_s, name, dash.clone(), dash);
            let at = rows.partition_point(|r| r.0 <= row.0);
            rows.insert(at, row);
        }
        rows.into_iter()
            .map(|(t_s, name, altitude, velocity)| {
                view! {
                    <tr>
                        <th scope="row">{name}</th>
                        <td>{format!("{} s", format_number(t_s))}</td>
                        <td>{altitude}</td>
                        <td>{velocity}</td>
                    </tr>
                }
            })
            .collect::<Vec<_>>()
    };
    view! {
        <table class="events" data-testid="events">
            <caption>"Events"</caption>
            <thead>
                <tr><th scope="col">"Event"</th><th scope="col">"Time"</th><th scope="col">"Altitude"</th><th scope="col">"Velocity"</th></tr>
            </thead>
            <tbody>{rows}</tbody>
        </table>
    }
}
