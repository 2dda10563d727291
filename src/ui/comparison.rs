//! Pinned flights: the button that pins the current flight, the legend that names each line
//! by what it changes (with a button to remove it), and the table of their figures beside the
//! current flight's. What they say is [`crate::page::pinned`].

use super::state::AppState;
use crate::chart::{line_css, LineLook};
use crate::compare::ComparedFigure;
use crate::page::pinned::{named, pin_label, Named};
use leptos::prelude::*;

/// A short line in the colour and dash pattern of `look`, as the charts draw it.
pub fn swatch(look: LineLook) -> impl IntoView {
    let (color, dash) = line_css(look);
    view! {
        <svg class="swatch" width="36" height="12" viewBox="0 0 36 12" aria-hidden="true">
            <line x1="1" y1="6" x2="35" y2="6" stroke=color stroke-width="3" stroke-dasharray=dash />
        </svg>
    }
}

/// "Pin this flight", with how many are pinned.
#[component]
pub fn PinButton() -> impl IntoView {
    let state = expect_context::<AppState>();
    let count = Memo::new(move |_| state.scenario.with(|s| s.pinned.len()));
    let label = move || pin_label(count.get());
    view! {
        <button
            type="button"
            class="pin"
            data-testid="pin"
            disabled=move || !state.can_pin()
            on:click=move |_| state.pin_current()
        >
            {label}
        </button>
    }
}

/// Whether any flight is pinned.
fn any_pinned(state: AppState) -> Memo<bool> {
    Memo::new(move |_| state.scenario.with(|s| !s.pinned.is_empty()))
}

/// The pinned flights, named beside the current scenario.
fn named_rows(state: AppState) -> Vec<Named> {
    let units = state.units.get();
    state.pinned.with(|pinned| state.scenario.with(|current| named(current, pinned, units)))
}

/// The legend of the current and pinned flights, each with a button that removes it, and one
/// that removes them all; nothing while no flight is pinned.
#[component]
pub fn PinnedLegend() -> impl IntoView {
    let state = expect_context::<AppState>();
    let rows = move || named_rows(state);
    let any = any_pinned(state);
    let legend = move || {
        rows()
            .into_iter()
            .map(|Named { index, look, name, summary }| {
                let problem = summary.err();
                let remove_label = format!("Remove pinned flight: {name}");
                view! {
                    <li data-testid="legend-pinned">
                        {swatch(look)}
                        <span class="legend-name">{name}</span>
                        <span class="legend-problem" hidden=problem.is_none()>{problem.clone()}</span>
                        <button type="button" class="small" aria-label=remove_label on:click=move |_| state.unpin(index)>
                            "Remove"
                        </button>
                    </li>
                }
            })
            .collect_view()
    };
    view! {
        <section class="pinned" aria-label="Pinned flights" data-testid="pinned" hidden=move || !any.get()>
            <ul class="legend" data-testid="legend">
                <li>{swatch(LineLook::Current)}<span class="legend-name">"Current flight"</span></li>
                {legend}
            </ul>
            <button type="button" class="small" data-testid="clear-pins" on:click=move |_| state.clear_pins()>
                "Clear all pinned flights"
            </button>
        </section>
    }
}

/// The comparison table: each pinned flight's figures and their differences to the current
/// flight's; nothing while no flight is pinned.
#[component]
pub fn ComparisonTable() -> impl IntoView {
    let state = expect_context::<AppState>();
    let rows = move || named_rows(state);
    let current_summary =
        move || state.shown.with(|f| f.as_ref().map(|f| f.flight.summary.clone()));
    let any = any_pinned(state);
    let table_rows = move || {
        let units = state.units.get();
        let current = current_summary().unwrap_or_default();
        let current_cells = ComparedFigure::ALL
            .into_iter()
            .map(|figure| view! { <td>{figure.format(&current, units)}</td> })
            .collect::<Vec<_>>();
        let current_row = view! {
            <tr data-testid="compare-current">
                <th scope="row">{swatch(LineLook::Current)}" Current flight"</th>
                {current_cells}
            </tr>
        };
        let pinned_rows = rows()
            .into_iter()
            .map(|Named { look, name, summary, .. }| {
                let cells = ComparedFigure::ALL
                    .into_iter()
                    .map(|figure| match &summary {
                        Ok(pinned) => {
                            let value = figure.format(pinned, units);
                            let delta = figure.format_difference(&current, pinned, units);
                            view! { <td>{value}<span class="delta">{delta}</span></td> }.into_any()
                        }
                        Err(_) => view! { <td>"—"</td> }.into_any(),
                    })
                    .collect::<Vec<_>>();
                view! {
                    <tr data-testid="compare-pinned">
                        <th scope="row">{swatch(look)}" "{name}</th>
                        {cells}
                    </tr>
                }
            })
            .collect_view();
        view! { {current_row}{pinned_rows} }
    };
    let headings = ComparedFigure::ALL
        .into_iter()
        .map(|figure| view! { <th scope="col">{figure.label()}</th> })
        .collect::<Vec<_>>();
    // The note is outside the table, which may scroll sideways: a caption would scroll with
    // it, and be cut.
    view! {
        <section class="comparison" aria-labelledby="comparison-title" data-testid="comparison" hidden=move || !any.get()>
            <h2 id="comparison-title">"Comparison with the pinned flights"</h2>
            <p class="table-note" id="comparison-note">
                "Each pinned flight's figures, and under each its difference to the current flight (pinned − current)"
            </p>
            <div class="table-scroll">
                <table class="compare" data-testid="compare-table" aria-labelledby="comparison-title" aria-describedby="comparison-note">
                    <thead><tr><th scope="col">"Flight"</th>{headings}</tr></thead>
                    <tbody>{table_rows}</tbody>
                </table>
            </div>
        </section>
    }
}
