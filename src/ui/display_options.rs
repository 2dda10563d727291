//! How the page shows things: the units (part of the scenario, so shared with it) and large
//! text for the back row of a classroom (this browser's choice, kept in its storage).

use super::state::AppState;
use crate::sim::Units;
use crate::units::units_label;
use leptos::prelude::*;

/// This browser's storage key for "Large text".
const LARGE_TEXT_KEY: &str = "rocket-sim.large-text";

fn local_storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok()?
}

/// The units select and the "Large text" toggle.
#[component]
pub fn DisplayOptions() -> impl IntoView {
    let state = expect_context::<AppState>();
    let stored = local_storage().and_then(|s| s.get_item(LARGE_TEXT_KEY).ok().flatten());
    state.large_text.set(stored.as_deref() == Some("1"));
    Effect::new(move |_| {
        let on = state.large_text.get();
        if let Some(storage) = local_storage() {
            let _ = storage.set_item(LARGE_TEXT_KEY, if on { "1" } else { "0" });
        }
        if let Some(root) =
            web_sys::window().and_then(|w| w.document()).and_then(|d| d.document_element())
        {
            let _ = root.class_list().toggle_with_force("large-text", on);
        }
    });
    let options = [Units::Si, Units::UsCustomary].map(|units| {
        let id = if units == Units::Si { "si" } else { "us" };
        view! { <option value=id>{units_label(units)}</option> }
    });
    let current = move || if state.units.get() == Units::Si { "si" } else { "us" };
    view! {
        <div class="display-options">
            <label for="units">"Units"</label>
            <select
                id="units"
                data-testid="units"
                prop:value=current
                on:change=move |ev| {
                    let units = if event_target_value(&ev) == "us" { Units::UsCustomary } else { Units::Si };
                    state.set_units(units);
                }
            >
                {options}
            </select>
            <button
                type="button"
                class="toggle"
                data-testid="large-text"
                aria-pressed=move || if state.large_text.get() { "true" } else { "false" }
                on:click=move |_| state.large_text.update(|on| *on = !*on)
            >
                "Large text"
            </button>
        </div>
    }
}
