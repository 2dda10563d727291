//! A labelled `<select>` bound to one enumerated member of the scenario.

use super::state::AppState;
use crate::sim::Scenario;
use leptos::prelude::*;

/// A select of `options` (`(id, label)` pairs) showing `get(scenario)` and applying
/// `set(scenario, id)` when another is chosen.
#[component]
pub fn ChoiceSelect(
    /// The visible label; also the element id and test id, lower-cased.
    label: &'static str,
    /// `(id, label)` of each option.
    options: Vec<(&'static str, &'static str)>,
    /// The id of the current choice (a function, not a closure: one select's code for all).
    get: fn(&Scenario) -> &'static str,
    /// Applies the option with this id.
    set: fn(&mut Scenario, &str),
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let id = label.to_ascii_lowercase();
    let current = Memo::new(move |_| state.scenario.with(get));
    let options = options
        .into_iter()
        .map(|(value, text)| view! { <option value=value>{text}</option> })
        .collect_view();
    view! {
        <div class="control">
            <label class="control-label" for=id.clone()>{label}</label>
            <select
                id=id.clone()
                data-testid=id
                prop:value=current
                on:change=move |ev| {
                    let chosen = event_target_value(&ev);
                    state.scenario.update(|s| set(s, &chosen));
                }
            >
                {options}
            </select>
        </div>
    }
}
