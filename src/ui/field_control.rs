//! One input: a slider and a number box kept in sync, with its unit and error message.

use super::state::FieldState;
use crate::sim::format_number;
use leptos::ev::KeyboardEvent;
use leptos::prelude::*;

/// The element id stem of a field ("Initial mass" → "initial-mass").
pub fn field_id(label: &str) -> String {
    label.to_lowercase().replace(' ', "-")
}

/// A slider plus a typed number box for one input field.
#[component]
pub fn FieldControl(
    /// The field's state.
    field: FieldState,
    /// The message to show beside the field, if its value is not acceptable.
    #[prop(into)]
    error: Signal<Option<String>>,
    /// Whether the field does not apply (e.g. thrust with a thrust-curve motor).
    #[prop(into)]
    disabled: Signal<bool>,
) -> impl IntoView {
    let spec = field.spec;
    let label = spec.field.label();
    let unit = spec.field.unit();
    let id = field_id(label);
    let accessible_name = match unit {
        "" => format!("{label} (dimensionless)"),
        unit => format!("{label} ({unit})"),
    };
    // The slider stays where the last acceptable value put it while the box holds a bad one.
    let position = Memo::new(move |previous: Option<&u32>| match field.parsed() {
        Ok(value) => spec.position_of(value),
        Err(_) => previous.copied().unwrap_or(0),
    });
    let value_text = move || {
        let value = spec.value_at(position.get());
        format!("{} {unit}", format_number(value)).trim_end().to_string()
    };
    let set_position = move |position: u32| field.set_value(spec.value_at(position));
    let on_keydown = move |ev: KeyboardEvent| {
        let page = (spec.positions() / 10).max(1);
        let now = position.get_untracked();
        let target = match ev.key().as_str() {
            "PageUp" => now.saturating_add(page).min(spec.positions()),
            "PageDown" => now.saturating_sub(page),
            _ => return,
        };
        ev.prevent_default();
        set_position(target);
    };
    let error_id = format!("{id}-error");
    view! {
        <div
            class="control"
            class:invalid=move || error.get().is_some()
            class:disabled=move || disabled.get()
            data-testid=format!("control-{id}")
        >
            <label class="control-label" for=format!("{id}-number")>
                {label}
            </label>
            <div class="control-row">
                <input
                    type="range"
                    id=format!("{id}-slider")
                    data-testid=format!("{id}-slider")
                    min="0"
                    max=spec.positions().to_string()
                    step="1"
                    disabled=move || disabled.get()
                    aria-label=accessible_name.clone()
                    aria-valuetext=value_text
                    aria-describedby=error_id.clone()
                    prop:value=move || position.get().to_string()
                    on:input=move |ev| {
                        if let Ok(position) = event_target_value(&ev).parse::<u32>() {
                            set_position(position);
                        }
                    }
                    on:keydown=on_keydown
                />
                <input
                    type="text"
                    inputmode="decimal"
                    autocomplete="off"
                    spellcheck="false"
                    id=format!("{id}-number")
                    data-testid=format!("{id}-number")
                    class="number"
                    disabled=move || disabled.get()
                    aria-label=accessible_name
                    aria-invalid=move || if error.get().is_some() { "true" } else { "false" }
                    aria-describedby=error_id.clone()
                    prop:value=move || field.text.get()
                    on:input=move |ev| field.text.set(event_target_value(&ev))
                />
                <span class="unit" aria-hidden="true">{if unit.is_empty() { "–" } else { unit }}</span>
            </div>
            <p class="field-error" id=error_id data-testid=format!("{id}-error") aria-live="polite">
                {move || error.get()}
            </p>
        </div>
    }
}
