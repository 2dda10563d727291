//! A labelled number box for one value of the advanced models (a parachute, an upper stage, a
//! tolerance), with its unit and its message.

use super::field_control::field_id;
use super::number_box::NumberBox;
use super::state::AppState;
use crate::controls::ControlId;
use leptos::prelude::*;

/// `label` and a number box for `control`, with the message about its value below.
#[component]
pub fn LabeledNumber(
    /// The control.
    control: ControlId,
    /// The visible label, without the unit (the unit follows the box).
    label: &'static str,
    /// A label that changes with the scenario, in place of `label`.
    #[prop(optional, into)]
    changing_label: Option<Signal<String>>,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let id = field_id(&control.label());
    let error = Memo::new(move |_| state.error_for(control));
    let unit = Memo::new(move |_| state.scenario.with(|s| control.unit(s)));
    let value = Memo::new(move |_| state.scenario.with(|s| control.read(s)));
    // The unit can change (a parachute opening by delay or by altitude).
    let accessible_name = Signal::derive(move || match unit.get() {
        "" => control.label(),
        unit => format!("{} ({unit})", control.label()),
    });
    let error_id = format!("{id}-error");
    view! {
        <div class="inline-number" class:invalid=move || error.get().is_some()>
            <label for=id.clone()>{move || changing_label.map_or_else(|| label.to_string(), |l| l.get())}</label>
            <NumberBox
                control=control
                value=value
                unit=unit
                id=id.clone()
                accessible_name=accessible_name
                error_id=error_id.clone()
            />
            <span class="unit" aria-hidden="true">{unit}</span>
            <p class="field-error" id=error_id data-testid=format!("{id}-error") aria-live="polite">
                {error}
            </p>
        </div>
    }
}
