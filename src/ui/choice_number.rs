//! A number box bound to one value inside the advanced model choices.

use super::state::AppState;
use crate::model_choices::ModelChoices;
use leptos::prelude::*;

/// A labelled `<input type=number>` showing `get(choices)` and writing `set(choices, value)`
/// on change; text that does not parse is ignored (the box keeps it, the model does not).
#[component]
pub fn ChoiceNumber<G, S>(
    /// The app state.
    state: AppState,
    /// The visible label, with its unit.
    label: &'static str,
    /// Test id.
    #[prop(into)]
    id: String,
    /// Reads the value (`None` when the thing it belongs to is absent).
    get: G,
    /// Writes the value.
    set: S,
) -> impl IntoView
where
    G: Fn(&ModelChoices) -> Option<f64> + Copy + Send + Sync + 'static,
    S: Fn(&mut ModelChoices, f64) + Copy + Send + Sync + 'static,
{
    let value = move || state.choices.with(|c| get(c).map(|v| v.to_string()).unwrap_or_default());
    view! {
        <label class="inline-number">
            {label}
            <input
                type="number"
                step="any"
                data-testid=id
                prop:value=value
                on:change=move |ev| {
                    if let Ok(number) = event_target_value(&ev).trim().parse::<f64>() {
                        state.choices.update(|c| set(c, number));
                    }
                }
            />
        </label>
    }
}
