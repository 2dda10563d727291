//! The "advanced models" area: atmosphere, gravity, drag, tolerances, motor, stages,
//! parachute, scenario files.

use super::choice_select::ChoiceSelect;
use super::labeled_number::LabeledNumber;
use super::launch_controls::LaunchControls;
use super::motor_picker::MotorPicker;
use super::parachute_controls::ParachuteControls;
use super::scenario_io::ScenarioIo;
use super::stages_editor::StagesEditor;
use super::state::AppState;
use crate::controls::ControlId;
use crate::edits::set_transonic_drag;
use crate::sim::atmosphere::AtmosphereModel;
use crate::sim::drag::DragModel;
use crate::sim::gravity::GravityModel;
use leptos::prelude::*;

/// The advanced model choices, one labelled control each.
#[component]
pub fn AdvancedPanel() -> impl IntoView {
    view! {
        <div class="advanced-controls">
            <ChoiceSelect
                label="Atmosphere"
                options=AtmosphereModel::ALL.map(|m| (m.id(), m.label())).to_vec()
                get=|s| s.atmosphere.id()
                set=|s, id| if let Some(model) = AtmosphereModel::from_id(id) { s.atmosphere = model }
            />
            <ChoiceSelect
                label="Gravity"
                options=GravityModel::ALL.map(|m| (m.id(), m.label())).to_vec()
                get=|s| s.gravity.id()
                set=|s, id| if let Some(model) = GravityModel::from_id(id) { s.gravity = model }
            />
            <DragChoice />
            <MotorPicker index=0 />
            <StagesEditor />
            <ParachuteControls />
            <LaunchControls />
            <fieldset class="control tolerances">
                <legend>"Dormand\u{2013}Prince tolerances"</legend>
                <LabeledNumber control=ControlId::RelativeTolerance label="Relative " />
                <LabeledNumber control=ControlId::AbsoluteTolerance label="Absolute (m, m/s) " />
            </fieldset>
            <ScenarioIo />
        </div>
    }
}

/// Constant Cd, or a Cd–Mach table (the transonic example scaled from the drag coefficient,
/// or a loaded scenario's own).
#[component]
fn DragChoice() -> impl IntoView {
    let state = expect_context::<AppState>();
    let table =
        Memo::new(move |_| state.scenario.with(|s| matches!(s.drag, DragModel::MachTable { .. })));
    let error = Memo::new(move |_| state.error_for(ControlId::Drag));
    view! {
        <div class="control" class:invalid=move || error.get().is_some()>
            <label>
                <input
                    type="checkbox"
                    data-testid="transonic-drag"
                    prop:checked=table
                    on:change=move |ev| {
                        let on = event_target_checked(&ev);
                        state.edit(ControlId::Drag, |s| set_transonic_drag(s, on));
                    }
                />
                " Drag rises through Mach 1 (a Cd\u{2013}Mach table, scaled by the drag coefficient)"
            </label>
            <p class="field-error" data-testid="drag-error" aria-live="polite">{error}</p>
        </div>
    }
}
