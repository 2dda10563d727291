//! The flight's samples as a table in a folded area, thinned to a readable count: the charts'
//! data for a screen reader and for copying into a lab report.

use crate::chart::{table_rows, Quantity};
use crate::page::pinned::SharedFlight;
use crate::sim::{format_number, Units};
use leptos::prelude::*;

/// Rows of the table (the ends and every event are added to these).
const TABLE_ROWS: usize = 60;

fn rows_of(flight: &SharedFlight, units: Units) -> Vec<AnyView> {
    table_rows(&flight.flight, TABLE_ROWS)
        .into_iter()
        .map(|row| {
            let cells = Quantity::REPORT
                .into_iter()
                .map(|q| {
                    let value = q.dimension().shown(q.of(&row.sample), units);
                    view! { <td>{format_number(value)}</td> }
                })
                .collect::<Vec<_>>();
            let events = row.events.join(", ");
            view! {
                <tr>
                    <td>{format_number(row.sample.t_s)}</td>
                    {cells}
                    <td>{events}</td>
                </tr>
            }
            .into_any()
        })
        .collect()
}

/// A folded table of the current flight's samples; built only while open.
#[component]
pub fn SamplesTable(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
    /// The units shown.
    units: Signal<Units>,
) -> impl IntoView {
    let open = RwSignal::new(false);
    let headings = move || {
        let units = units.get();
        Quantity::REPORT
            .into_iter()
            .map(|q| view! { <th scope="col">{q.heading(units)}</th> })
            .collect::<Vec<_>>()
    };
    let rows = move || {
        if !open.get() {
            return Vec::new();
        }
        let units = units.get();
        flight.with(|f| f.as_ref().map(|f| rows_of(f, units)).unwrap_or_default())
    };
    view! {
        <details class="samples" data-testid="samples" on:toggle=move |ev| open.set(event_target::<web_sys::HtmlDetailsElement>(&ev).open())>
            <summary>"The flight as a table of numbers"</summary>
            <div class="table-scroll">
                <table class="samples-table" data-testid="samples-table">
                    <caption>"Samples of the current flight, thinned to about 60 rows; every event has its row"</caption>
                    <thead><tr><th scope="col">"Time (s)"</th>{headings}<th scope="col">"Event"</th></tr></thead>
                    <tbody>{rows}</tbody>
                </table>
            </div>
        </details>
    }
}
