//! The list of located events of the flight on show.

use super::state::SharedFlight;
use crate::sim::format_number;
use leptos::prelude::*;

/// A table of events: what, which stage, when, where, how fast.
#[component]
pub fn EventsTable(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
) -> impl IntoView {
    let rows = move || {
        let Some(shared) = flight.get() else { return Vec::new() };
        let several_stages = shared.flight.summary.stage_burnouts.len() > 1;
        shared
            .flight
            .events
            .iter()
            .map(|event| {
                let name = if several_stages {
                    format!("{} (stage {})", event.kind.label(), event.stage + 1)
                } else {
                    event.kind.label().to_string()
                };
                view! {
                    <tr>
                        <th scope="row">{name}</th>
                        <td>{format!("{} s", format_number(event.at.t_s))}</td>
                        <td>{format!("{} m", format_number(event.at.altitude_m))}</td>
                        <td>{format!("{} m/s", format_number(event.at.velocity_m_s))}</td>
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
