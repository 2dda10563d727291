//! The key figures of the flight on show in one line that stays at the top of a phone's screen
//! while the inputs below are adjusted (on wider screens the summary is beside the inputs).

use crate::compare::ComparedFigure;
use crate::page::pinned::SharedFlight;
use crate::sim::Units;
use leptos::prelude::*;

/// Apogee, max speed and flight time, kept in view on narrow screens.
#[component]
pub fn KeyFigures(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
    /// The units shown.
    units: Signal<Units>,
) -> impl IntoView {
    let figures = [ComparedFigure::Apogee, ComparedFigure::MaxSpeed, ComparedFigure::FlightTime];
    let items = move || {
        let units = units.get();
        flight.with(|shown| {
            let Some(shown) = shown else { return Vec::new() };
            figures
                .into_iter()
                .map(|figure| {
                    let value = figure.format(&shown.flight.summary, units);
                    view! { <span class="key-figure"><span class="key-label">{figure.label()}</span>" "<b>{value}</b></span> }
                })
                .collect::<Vec<_>>()
        })
    };
    view! {
        <div class="key-figures" data-testid="key-figures" aria-hidden="true">{items}</div>
    }
}
