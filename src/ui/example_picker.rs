//! The example rockets: a select of the files in `scenarios/`, with the chosen one's
//! description. The select shows the example the scenario is (names and descriptions aside),
//! or "Your rocket" once anything differs, without the example's name and description
//! ([`shown_texts`]). An example may open the What if… tool on an input.

use super::state::AppState;
use crate::presets::{matching, preset, presets, shown_texts};
use leptos::prelude::*;

/// The value of the select's option for a scenario that is none of the examples.
const OWN_ID: &str = "own";

/// A labelled select of the example rockets.
#[component]
pub fn ExamplePicker() -> impl IntoView {
    let state = expect_context::<AppState>();
    let matched = Memo::new(move |_| state.scenario.with(|s| matching(s).map(|p| p.id)));
    let own_label = Memo::new(move |_| {
        state.scenario.with(|s| match shown_texts(s).0 {
            "" => "Your rocket".to_string(),
            name => format!("Your rocket: {name}"),
        })
    });
    let description = Memo::new(move |_| {
        state.scenario.with(|s| match shown_texts(s).1 {
            "" => "Your own rocket: change any input, or choose an example.".to_string(),
            text => text.to_string(),
        })
    });
    let options = presets()
        .iter()
        .map(|p| view! { <option value=p.id>{p.scenario.name.clone()}</option> })
        .collect_view();
    let on_change = move |ev: leptos::ev::Event| {
        if let Some(p) = preset(&event_target_value(&ev)) {
            state.replace_rocket(&p.scenario);
            if let Some(input) = p.what_if {
                state.what_if.open_on(input, &p.scenario);
            }
        }
    };
    view! {
        <div class="control examples">
            <label class="control-label" for="examples">"Example rockets"</label>
            <select
                id="examples"
                data-testid="examples"
                aria-describedby="examples-description"
                prop:value=move || matched.get().unwrap_or(OWN_ID)
                on:change=on_change
            >
                <option value=OWN_ID hidden=move || matched.get().is_some()>{own_label}</option>
                {options}
            </select>
            <p class="hint" id="examples-description" data-testid="examples-description">{description}</p>
        </div>
    }
}
