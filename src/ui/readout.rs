//! The readout of the charts' crosshair: at the time the pointer or the arrow keys chose,
//! each flight's altitude, velocity and acceleration (and Mach number and dynamic pressure
//! while their charts are open; the speed along the path and the distance from the pad off
//! the vertical: [`columns`]), with units. It floats over the chart pointed at, in the
//! half of the plot away from the crosshair, so that nothing moves under the pointer.

use super::state::AppState;
use crate::chart::{PlotFrame, Quantity};
use crate::compare::legend_name;
use crate::page::readout::{cells, columns};
use crate::sim::format_number;
use leptos::prelude::*;

/// The readout over `chart`, hidden unless that chart is pointed at or focused.
#[component]
pub fn Readout(
    /// The chart it belongs to.
    chart: Quantity,
    /// Where that chart's plot is, CSS px.
    frame: RwSignal<Option<PlotFrame>>,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let here = Memo::new(move |_| state.cursor.get().filter(|c| c.chart == chart).map(|c| c.t_s));
    let off_the_vertical = state.off_the_vertical;
    let shaped = Memo::new(move |_| state.scenario.with(|s| s.rocket.is_some()));
    let quantities = move || columns(state.flow_open.get(), off_the_vertical.get(), shaped.get());
    let headings = move || {
        let (units, off) = (state.units.get(), off_the_vertical.get());
        quantities()
            .into_iter()
            .map(|c| view! { <th scope="col">{c.heading(off, units)}</th> })
            .collect_view()
    };
    let rows = move || {
        let Some(t_s) = here.get() else { return Vec::new() };
        let units = state.units.get();
        let quantities = quantities();
        let mut rows = Vec::new();
        if let Some(current) = state.shown.get() {
            let values = cells(&current.flight, &quantities, t_s, units);
            rows.push(("Current flight".to_string(), values));
        }
        state.pinned.with(|pinned| {
            state.scenario.with(|scenario| {
                for p in pinned {
                    if let Ok(flight) = &p.flight {
                        let name = legend_name(scenario, &p.scenario, units);
                        rows.push((name, cells(&flight.flight, &quantities, t_s, units)));
                    }
                }
            })
        });
        rows.into_iter()
            .map(|(name, cells)| {
                let cells = cells.into_iter().map(|c| view! { <td>{c}</td> }).collect_view();
                view! { <tr><th scope="row">{name}</th>{cells}</tr> }
            })
            .collect::<Vec<_>>()
    };
    let time = move || here.get().map(|t| format!("At t = {} s", format_number(t)));
    // In the half of the plot away from the crosshair.
    let on_left = move || match (here.get(), frame.get()) {
        (Some(t_s), Some(f)) => f.x_of(t_s) > 0.5 * (f.left_px + f.right_px),
        _ => false,
    };
    let left =
        move || frame.get().filter(|_| on_left()).map(|f| format!("{:.0}px", f.left_px + 6.0));
    let right = move || (!on_left()).then_some("0.5rem");
    let top = move || frame.get().map(|f| format!("{:.0}px", f.top_px + 4.0));
    view! {
        <section
            class="readout"
            data-testid=format!("readout-{}", chart.id())
            aria-live=move || {
                let keyed = state.cursor.with(|c| c.is_some_and(|c| c.by_keyboard));
                if keyed { "polite" } else { "off" }
            }
            hidden=move || here.get().is_none()
            style:left=left
            style:right=right
            style:top=top
        >
            <div class="table-scroll">
                <table>
                    <caption class="readout-time">{time}</caption>
                    <thead><tr><th scope="col">"Flight"</th>{headings}</tr></thead>
                    <tbody>{rows}</tbody>
                </table>
            </div>
            <button type="button" class="small" aria-label="Hide the readout" on:click=move |_| state.cursor.set(None)>"\u{d7}"</button>
        </section>
    }
}
