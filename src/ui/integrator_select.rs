//! The choice of integration method.

use crate::sim::Integrator;
use leptos::prelude::*;

/// A labelled `<select>` of the integrators.
#[component]
pub fn IntegratorSelect(
    /// The chosen method.
    integrator: RwSignal<Integrator>,
) -> impl IntoView {
    let options = Integrator::ALL.map(|method| {
        view! {
            <option value=method.id() selected=move || integrator.get() == method>
                {method.label()}
            </option>
        }
    });
    view! {
        <div class="control integrator">
            <label class="control-label" for="integrator">"Integrator"</label>
            <select
                id="integrator"
                data-testid="integrator"
                on:change=move |ev| {
                    if let Some(method) = Integrator::from_id(&event_target_value(&ev)) {
                        integrator.set(method);
                    }
                }
            >
                {options}
            </select>
        </div>
    }
}
