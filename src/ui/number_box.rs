//! A typed number box bound to one control of the scenario: it shows the scenario's value, or
//! the text being typed, and writes every text that parses into the scenario at once.

use super::state::AppState;
use crate::controls::{format_for_box, parse_number, same_value, ControlId};
use crate::sim::Units;
use leptos::prelude::*;

/// A text box for `control`'s value.
#[component]
pub fn NumberBox(
    /// The control it sets.
    control: ControlId,
    /// The control's value (its caller reads the scenario once for all its parts).
    value: Memo<Option<f64>>,
    /// The control's unit.
    #[prop(into)]
    unit: Signal<&'static str>,
    /// Element id (also its test id).
    id: String,
    /// Accessible name, with the unit.
    #[prop(into)]
    accessible_name: Signal<String>,
    /// Id of the element holding its message.
    error_id: String,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    // A memo, so that a slider tick elsewhere (which changes the scenario) writes nothing here.
    let invalid = Memo::new(move |_| if state.has_error(control) { "true" } else { "false" });
    // The scenario is SI; the box shows and takes the page's units (converted here only).
    let dimension = move || state.scenario.with_untracked(|s| control.dimension(s));
    // The typed text while it is being edited, unless the value has since changed elsewhere
    // (a slider, a file): then the value.
    let text = move || {
        let units = state.units.get();
        let current = value.get();
        let shown =
            || current.map(|v| format_for_box(dimension().shown(v, units))).unwrap_or_default();
        match state.drafts.with(|d| d.get(control).map(str::to_string)) {
            Some(text) => match (control.parse(&text, unit.get()), current) {
                (Ok(typed), Some(now)) if !same_value(dimension().to_si(typed, units), now) => {
                    shown()
                }
                _ => text,
            },
            None => shown(),
        }
    };
    // Handlers read the app's signals, never this box's memos: a box removed while focused
    // (its field just became "set by the motor") still gets its `change` event.
    let unit_now = move || state.scenario.with_untracked(|s| control.unit(s));
    let on_input = move |ev: leptos::ev::Event| {
        let text = event_target_value(&ev);
        let parsed = control.parse(&text, unit_now());
        state.drafts.update(|d| d.insert(control, text));
        let units = state.scenario.with_untracked(|s| s.units);
        // The number the box shows for the current value, as typed back: in US units it is
        // rounded (20 000 N shows as 4 496.18 lbf), and writing it would move the value.
        let shown_now = state
            .scenario
            .with_untracked(|s| control.read(s))
            .and_then(|si| parse_number(&format_for_box(dimension().shown(si, units)), "").ok());
        match parsed {
            Ok(number) if units != Units::Si && shown_now == Some(number) => {}
            Ok(number) => state.set_number(control, dimension().to_si(number, units)),
            Err(_) => state.last_changed.set(Some(control)),
        }
    };
    // Leaving the box (or Enter) shows the value as the page writes numbers, if it parses.
    let on_change = move |ev: leptos::ev::Event| {
        if control.parse(&event_target_value(&ev), unit_now()).is_ok() {
            state.forget_draft(control);
        }
    };
    view! {
        <input
            type="text"
            inputmode="decimal"
            autocomplete="off"
            spellcheck="false"
            class="number"
            id=id.clone()
            data-testid=id
            aria-label=accessible_name
            aria-invalid=invalid
            aria-describedby=error_id
            prop:value=text
            on:input=on_input
            on:change=on_change
        />
    }
}
