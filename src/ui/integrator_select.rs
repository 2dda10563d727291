//! The choice of integration method.

use super::help::{Help, Term};
use super::state::AppState;
use crate::sim::Integrator;
use leptos::prelude::*;

/// A labelled `<select>` of the integrators.
#[component]
pub fn IntegratorSelect() -> impl IntoView {
    let state = expect_context::<AppState>();
    let method = Memo::new(move |_| state.scenario.with(|s| s.integrator.method));
    let options = Integrator::ALL.map(|m| view! { <option value=m.id()>{m.label()}</option> });
    view! {
        <div class="control integrator">
            <label class="control-label" for="integrator">"Integrator"</label>
            <Help term=Term::Integrator />
            <select
                id="integrator"
                data-testid="integrator"
                prop:value=move || method.get().id()
                on:change=move |ev| {
                    if let Some(chosen) = Integrator::from_id(&event_target_value(&ev)) {
                        state.scenario.update(|s| s.integrator.method = chosen);
                    }
                }
            >
                {options}
            </select>
        </div>
    }
}
