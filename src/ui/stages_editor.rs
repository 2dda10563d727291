//! Upper stages: each with its dry mass, a built-in motor and an ignition delay.

use super::choice_number::ChoiceNumber;
use super::state::AppState;
use super::ui_error::ErrorTarget;
use crate::model_choices::{ModelChoices, UpperStage};
use crate::sim::motor::builtin_motors;
use crate::sim::scenario::MAX_STAGES;
use leptos::prelude::*;

/// A number box for one member of upper stage `index`.
#[component]
fn StageNumber(
    /// The app state.
    state: AppState,
    /// Which upper stage (0 = the second stage).
    index: usize,
    /// Visible label with unit.
    label: &'static str,
    /// Test id.
    id: String,
    /// Reads the member.
    get: fn(&UpperStage) -> f64,
    /// Writes the member.
    set: fn(&mut UpperStage, f64),
) -> impl IntoView {
    let read = move |c: &ModelChoices| c.upper_stages.get(index).map(get);
    let write = move |c: &mut ModelChoices, value: f64| {
        if let Some(stage) = c.upper_stages.get_mut(index) {
            set(stage, value);
        }
    };
    view! { <ChoiceNumber state=state label=label id=id get=read set=write /> }
}

/// One upper stage's row.
#[component]
fn StageRow(
    /// The app state.
    state: AppState,
    /// Which upper stage (0 = the second stage).
    index: usize,
) -> impl IntoView {
    let options = builtin_motors()
        .iter()
        .map(|m| view! { <option value=m.name.clone()>{format!("{} {}", m.manufacturer, m.name)}</option> })
        .collect_view();
    let motor = move || {
        state
            .choices
            .with(|c| c.upper_stages.get(index).map(|s| s.motor.clone()).unwrap_or_default())
    };
    let set_motor = move |ev: leptos::ev::Event| {
        let name = event_target_value(&ev);
        state.choices.update(|c| {
            if let Some(s) = c.upper_stages.get_mut(index) {
                s.motor = name
            }
        });
    };
    let remove = move |_| {
        state.choices.update(|c| {
            if index < c.upper_stages.len() {
                c.upper_stages.remove(index);
            }
        })
    };
    view! {
        <fieldset class="stage" data-testid=format!("stage-{}", index + 2)>
            <legend>{format!("Stage {}", index + 2)}</legend>
            <StageNumber state=state index=index label="Dry mass (kg) " id=format!("stage-{}-dry-mass", index + 2) get=|s| s.dry_mass_kg set=|s, v| s.dry_mass_kg = v />
            <label class="inline-number">
                "Motor "
                <select data-testid=format!("stage-{}-motor", index + 2) prop:value=motor on:change=set_motor>{options}</select>
            </label>
            <StageNumber state=state index=index label="Ignition delay after burnout below (s) " id=format!("stage-{}-delay", index + 2) get=|s| s.ignition_delay_s set=|s, v| s.ignition_delay_s = v />
            <button type="button" class="small" on:click=remove>{format!("Remove stage {}", index + 2)}</button>
        </fieldset>
    }
}

/// The list of upper stages with an "add" button.
#[component]
pub fn StagesEditor(
    /// The app state.
    state: AppState,
) -> impl IntoView {
    let count = move || state.choices.with(|c| c.upper_stages.len());
    let full = move || count() + 1 >= MAX_STAGES;
    let rows = move || {
        (0..count()).map(|index| view! { <StageRow state=state index=index /> }).collect_view()
    };
    let add = move |_| {
        state.choices.update(|c| {
            if c.upper_stages.len() + 1 < MAX_STAGES {
                c.upper_stages.push(UpperStage::example());
            }
        })
    };
    view! {
        <div class="control stages">
            <span class="control-label">"Stages"</span>
            <p class="hint">"Stage 1 is the rocket above, with its motor; \"Initial mass\" is the whole rocket at liftoff. Each upper stage ignites after the one below burns out, which is then dropped."</p>
            {rows}
            <button type="button" data-testid="add-stage" on:click=add disabled=full>
                "Add a stage"
            </button>
            <p class="field-error" data-testid="stages-error" aria-live="polite">{move || state.error_at(ErrorTarget::Stages)}</p>
        </div>
    }
}
