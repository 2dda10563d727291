//! The parachute: on or off, its size and drag coefficient, and when it opens.

use super::labeled_number::LabeledNumber;
use super::state::AppState;
use crate::controls::ControlId;
use crate::edits::{set_deploy_mode, set_parachute, DeployMode};
use leptos::prelude::*;

/// Parachute settings.
#[component]
pub fn ParachuteControls() -> impl IntoView {
    let state = expect_context::<AppState>();
    let enabled = Memo::new(move |_| state.scenario.with(|s| s.parachute.is_some()));
    let mode = Memo::new(move |_| {
        state
            .scenario
            .with(|s| s.parachute.map_or(DeployMode::Apogee, |p| DeployMode::of(p.deploy)).id())
    });
    let toggle = move |ev: leptos::ev::Event| {
        let on = event_target_checked(&ev);
        state.edit(ControlId::ChuteDiameter, |s| set_parachute(s, on));
    };
    let set_mode = move |ev: leptos::ev::Event| {
        if let Some(mode) = DeployMode::from_id(&event_target_value(&ev)) {
            state.edit(ControlId::ChuteDeploy, |s| set_deploy_mode(s, mode));
        }
    };
    let deploy_label = Signal::derive(move || {
        match DeployMode::from_id(mode.get()) {
            Some(DeployMode::Altitude) => "Opening altitude ",
            Some(DeployMode::Burnout) => "Delay after burnout ",
            _ => "Delay after apogee ",
        }
        .to_string()
    });
    view! {
        <fieldset class="control parachute">
            <legend>
                <label>
                    <input type="checkbox" data-testid="parachute" prop:checked=move || enabled.get() on:change=toggle />
                    " Parachute"
                </label>
            </legend>
            <Show when=move || enabled.get()>
                <div class="parachute-settings">
                    <LabeledNumber control=ControlId::ChuteDiameter label="Diameter " />
                    <LabeledNumber control=ControlId::ChuteCd label="Cd " />
                    <label class="inline-number">
                        "Opens "
                        <select data-testid="parachute-deploy" on:change=set_mode prop:value=move || mode.get()>
                            {DeployMode::ALL.map(|m| view! { <option value=m.id()>{m.label()}</option> })}
                        </select>
                    </label>
                    <LabeledNumber control=ControlId::ChuteDeploy label="" changing_label=deploy_label />
                </div>
            </Show>
        </fieldset>
    }
}
