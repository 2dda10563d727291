//! Upper stages: each with its dry mass, its motor (the numbers of a constant one), and its
//! ignition delay; and the buttons to add and remove stages.

use super::labeled_number::LabeledNumber;
use super::motor_picker::MotorPicker;
use super::state::AppState;
use crate::controls::ControlId;
use crate::edits::{add_stage, remove_stage};
use crate::sim::scenario::MAX_STAGES;
use crate::sim::MotorSpec;
use leptos::prelude::*;

/// Upper stage `index`'s row.
#[component]
fn StageRow(
    /// Which stage (≥ 1).
    index: usize,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let constant = Memo::new(move |_| {
        state.scenario.with(|s| {
            matches!(s.stages.get(index).map(|st| &st.motor), Some(MotorSpec::Constant { .. }))
        })
    });
    let remove = move |_| state.edit(ControlId::Stages, |s| remove_stage(s, index));
    view! {
        <fieldset class="stage" data-testid=format!("stage-{}", index + 1)>
            <legend>{format!("Stage {}", index + 1)}</legend>
            <LabeledNumber control=ControlId::StageDryMass(index) label="Dry mass, without its motor " />
            <MotorPicker index=index />
            <Show when=move || constant.get()>
                <LabeledNumber control=ControlId::StageThrust(index) label="Thrust " />
                <LabeledNumber control=ControlId::StageFuel(index) label="Fuel mass " />
                <LabeledNumber control=ControlId::StageBurnRate(index) label="Burn rate " />
            </Show>
            <LabeledNumber control=ControlId::StageDelay(index) label="Ignition delay after the burnout below " />
            <button type="button" class="small" data-testid=format!("remove-stage-{}", index + 1) on:click=remove>
                {format!("Remove stage {}", index + 1)}
            </button>
        </fieldset>
    }
}

/// The upper stages with an "add" button.
#[component]
pub fn StagesEditor() -> impl IntoView {
    let state = expect_context::<AppState>();
    let count = Memo::new(move |_| state.scenario.with(|s| s.stages.len()));
    let rows =
        move || (1..count.get()).map(|index| view! { <StageRow index=index /> }).collect_view();
    let add = move |_| state.edit(ControlId::Stages, add_stage);
    let full = move || count.get() >= MAX_STAGES;
    let error = Memo::new(move |_| state.error_for(ControlId::Stages));
    view! {
        <div class="control stages">
            <span class="control-label">"Stages"</span>
            <p class="hint">"Stage 1 is the rocket above, with its motor; \"Initial mass\" is the whole rocket at liftoff. Each upper stage ignites after the one below burns out, which is then dropped."</p>
            {rows}
            <button type="button" data-testid="add-stage" on:click=add disabled=full>
                "Add a stage"
            </button>
            <p class="field-error" data-testid="stages-error" aria-live="polite">{error}</p>
        </div>
    }
}
