//! What the first stage's thrust-curve motor can lift when the rocket is heavier, with a
//! button to the example rocket that flies on that motor ([`crate::page::lift_advice`]).
//! Shown at the motor picker, where the motor is chosen, and above the summary, where a "does
//! not lift off" is read.

use super::state::AppState;
use crate::page::lift_advice::lift_advice;
use leptos::prelude::*;

/// What the first stage's motor can lift, with a button to the example rocket that flies on it.
#[component]
pub fn LiftAdvice(
    /// Test id stem.
    id: &'static str,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let advice = Memo::new(move |_| state.scenario.with(lift_advice));
    let text = move || advice.with(|a| a.as_ref().map(|a| a.message.clone()));
    let preset = move || advice.with(|a| a.as_ref().and_then(|a| a.example));
    let (advice_id, button_id) = (format!("{id}-advice"), format!("{id}-use-example"));
    view! {
        <div class="advice" data-testid=advice_id hidden=move || advice.get().is_none()>
            <p>{text}</p>
            <Show when=move || preset().is_some()>
                <button type="button" data-testid=button_id.clone() on:click=move |_| {
                    if let Some(p) = preset() {
                        state.replace_rocket(&p.scenario);
                    }
                }>
                    {move || preset().map(|p| format!("Use the example rocket: {}", p.scenario.name))}
                </button>
            </Show>
        </div>
    }
}
