//! The figures of the flight on show, with their units.

use super::state::AppState;
use crate::controls::ControlId;
use crate::page::ejection::{opening_words, suggestion};
use crate::page::pinned::SharedFlight;
use crate::sim::recovery::Deployment;
use crate::sim::{Outcome, Units};
use crate::summary_rows::{outcome_text, summary_rows, summary_warnings};
use leptos::prelude::*;

/// The summary of `flight`, with the outcome and a note when it is not the current inputs'.
#[component]
pub fn SummaryPanel(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
    /// The control to correct, while the inputs cannot be simulated.
    stale: Signal<Option<String>>,
    /// The units shown.
    units: Signal<Units>,
) -> impl IntoView {
    let outcome = move || flight.get().map(|f| f.flight.outcome);
    let rows = move || {
        let summary = flight.get().map(|f| f.flight.summary.clone()).unwrap_or_default();
        summary_rows(&summary, units.get())
            .into_iter()
            .map(|figure| {
                view! {
                    <div class="figure">
                        <dt>{figure.label}</dt>
                        <dd
                            data-testid=format!("summary-{}", figure.id)
                            data-value=figure.exact.map(|v| v.to_string())
                        >
                            {figure.value}
                        </dd>
                    </div>
                }
            })
            .collect_view()
    };
    view! {
        <section class="summary" aria-labelledby="summary-title" data-testid="summary">
            <h2 id="summary-title">"Flight summary"</h2>
            <p
                class="outcome"
                class:warning=move || !matches!(outcome(), Some(Outcome::Landed))
                data-testid="outcome"
                aria-live="polite"
            >
                {move || outcome().map(|o| outcome_text(&o, units.get()))}
            </p>
            <p class="stale" data-testid="stale-note" hidden=move || stale.get().is_none()>
                {move || {
                    let control = stale.get().unwrap_or_default();
                    match flight.get() {
                        Some(_) => format!("Not the current inputs: this is the last valid flight. Correct \u{201c}{control}\u{201d} to update it."),
                        None => format!("No flight to show yet: correct \u{201c}{control}\u{201d}."),
                    }
                }}
            </p>
            <dl class="figures">{rows}</dl>
            <DelayAdvicePanel flight=flight units=units />
            <ul class="warnings" data-testid="summary-warnings">
                {move || {
                    flight
                        .get()
                        .map(|f| summary_warnings(&f.flight.summary))
                        .unwrap_or_default()
                        .into_iter()
                        .map(|warning| view! { <li class="warning">{warning}</li> })
                        .collect_view()
                }}
            </ul>
        </section>
    }
}

/// When the parachute fired at burnout plus a delay opens against apogee, and the delay of the
/// motor's list that opens it nearest apogee, offered in one click.
#[component]
fn DelayAdvicePanel(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
    /// The units shown.
    units: Signal<Units>,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let advice = move || flight.get().and_then(|f| f.delay_advice);
    let opens = move || {
        advice().map(|a| format!("The parachute opens {}.", opening_words(&a.chosen, units.get())))
    };
    let offer = move || advice().and_then(|a| suggestion(&a, units.get()));
    let choose = move |_| {
        if let Some(offer) = offer() {
            state.edit(ControlId::ChuteDeploy, |s| {
                if let Some(parachute) = s.parachute.as_mut() {
                    parachute.deploy = Deployment::Burnout { delay_s: offer.delay_s };
                }
            });
        }
    };
    view! {
        <div class="delay-advice" hidden=move || advice().is_none()>
            <p data-testid="parachute-opens">{opens}</p>
            <p data-testid="delay-suggestion" hidden=move || offer().is_none()>
                {move || offer().map(|o| format!("{}. ", o.text))}
                <button type="button" class="small" data-testid="choose-delay" on:click=choose>
                    {move || offer().map(|o| format!("Choose {}", o.designation))}
                </button>
            </p>
        </div>
    }
}
