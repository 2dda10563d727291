//! The motor choice: the report's constant thrust, a built-in thrust curve, or the user's
//! own `.eng` file (picked or dropped).

use super::files;
use super::state::AppState;
use super::ui_error::ErrorTarget;
use crate::model_choices::MotorChoice;
use crate::sim::format_number;
use crate::sim::motor::builtin_motors;
use leptos::prelude::*;

const CONSTANT_ID: &str = "constant";
const CUSTOM_ID: &str = "custom";

fn choice_id(choice: &MotorChoice) -> String {
    match choice {
        MotorChoice::Constant => CONSTANT_ID.into(),
        MotorChoice::Builtin(name) => name.clone(),
        MotorChoice::Custom { .. } => CUSTOM_ID.into(),
    }
}

/// A select of motors plus a file picker and drop zone for `.eng` files.
#[component]
pub fn MotorPicker(
    /// The app state.
    state: AppState,
) -> impl IntoView {
    let read_error = RwSignal::new(None::<String>);
    let load = move |file: Option<web_sys::File>| {
        let Some(file) = file else { return };
        files::read_text(file, move |result| match result {
            Ok((file_name, text)) => {
                read_error.set(None);
                state.choices.update(|c| c.motor = MotorChoice::Custom { file_name, text });
            }
            Err(message) => read_error.set(Some(message)),
        });
    };
    let custom_name = move || {
        state.choices.with(|c| match &c.motor {
            MotorChoice::Custom { file_name, .. } => Some(file_name.clone()),
            _ => None,
        })
    };
    let options = builtin_motors()
        .iter()
        .map(|motor| {
            let label = format!(
                "{} {} ({} N·s, {} s)",
                motor.manufacturer,
                motor.name,
                format_number(motor.curve.total_impulse_n_s()),
                format_number(motor.curve.burn_time_s())
            );
            view! { <option value=motor.name.clone()>{label}</option> }
        })
        .collect_view();
    let on_change = move |ev: leptos::ev::Event| {
        let id = event_target_value(&ev);
        let choice = match id.as_str() {
            CONSTANT_ID => MotorChoice::Constant,
            CUSTOM_ID => return,
            name => MotorChoice::Builtin(name.to_string()),
        };
        state.choices.update(|c| c.motor = choice);
    };
    let message = move || read_error.get().or_else(|| state.error_at(ErrorTarget::Motor));
    view! {
        <div
            class="control motor-picker"
            on:dragover=move |ev: leptos::ev::DragEvent| ev.prevent_default()
            on:drop=move |ev: leptos::ev::DragEvent| {
                ev.prevent_default();
                load(files::dropped_file(&ev));
            }
        >
            <label class="control-label" for="motor">"Motor"</label>
            <select
                id="motor"
                data-testid="motor"
                prop:value=move || state.choices.with(|c| choice_id(&c.motor))
                on:change=on_change
            >
                <option value=CONSTANT_ID>"Constant thrust (the sliders)"</option>
                {options}
                <option value=CUSTOM_ID hidden=move || custom_name().is_none()>
                    {move || format!("Your file: {}", custom_name().unwrap_or_default())}
                </option>
            </select>
            <label class="file-drop">
                "Your own RASP .eng file: choose or drop it here "
                <input
                    type="file"
                    accept=".eng,.txt"
                    data-testid="motor-file"
                    on:change=move |ev| load(files::picked_file(&ev))
                />
            </label>
            <p class="field-error" data-testid="motor-error" aria-live="polite">{message}</p>
        </div>
    }
}
