//! "The report's own program": draws beside the flight what the original report's Python
//! would have computed for the same inputs, and lists what differs and why.

use super::comparison::swatch;
use super::state::AppState;
use super::unfolded::Unfolded;
use crate::analysis::report::{differences, report_inputs, NOT_THE_REPORTS_KIND};
use crate::chart::LineLook;
use leptos::prelude::*;

/// The folded area with its checkbox and its list of differences.
#[component]
pub fn ReportPanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    let said = move || {
        let run = state.report_run.get()?;
        let units = state.units.get();
        let inputs = state.scenario.with(report_inputs)?;
        let model = state.shown.get()?;
        Some(differences(&inputs, &run, &model.flight.summary, units))
    };
    let applies = Memo::new(move |_| state.scenario.with(|s| report_inputs(s).is_some()));
    let items = move || {
        said().unwrap_or_default().into_iter().map(|line| view! { <li>{line}</li> }).collect_view()
    };
    let unfolded = Unfolded::new();
    let content = move || {
        view! {
            <p class="hint">"The Python of the report this simulator grew from (see About this model), transcribed with its defects: Euler steps, drag that always pulls down, no launch pad, the last burn step overshooting the fuel, the clock one step behind."</p>
            <label class="check">
                <input type="checkbox" data-testid="show-report" prop:checked=move || state.show_report.get() disabled=move || !applies.get()
                    on:change=move |ev| state.show_report.set(event_target_checked(&ev)) />
                " Draw what the original program computes "
                {swatch(LineLook::Report)}
            </label>
            <p class="hint" hidden=move || applies.get()>{NOT_THE_REPORTS_KIND}</p>
            <ul class="differences" data-testid="report-differences">{items}</ul>
        }
    };
    view! {
        <details class="tool report-tool" data-testid="report-tool" on:toggle=move |ev| { unfolded.toggled(&ev, content); }>
            <summary>"The original student program beside this model"</summary>
        </details>
    }
}
