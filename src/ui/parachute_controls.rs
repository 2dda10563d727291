//! The parachute: on or off, its size and drag coefficient, and when it opens.

use super::choice_number::ChoiceNumber;
use super::state::AppState;
use super::ui_error::ErrorTarget;
use crate::model_choices::{default_parachute, ModelChoices};
use crate::sim::recovery::{Deployment, Parachute};
use leptos::prelude::*;

/// A number box for one value of the parachute.
#[component]
fn ChuteNumber(
    /// The app state.
    state: AppState,
    /// The visible label, with its unit.
    label: &'static str,
    /// Test id.
    id: &'static str,
    /// Reads the value from the parachute.
    get: fn(&Parachute) -> f64,
    /// Writes the value into the parachute.
    set: fn(&mut Parachute, f64),
) -> impl IntoView {
    let read = move |c: &ModelChoices| c.parachute.as_ref().map(get);
    let write = move |c: &mut ModelChoices, value: f64| {
        if let Some(parachute) = c.parachute.as_mut() {
            set(parachute, value);
        }
    };
    view! { <ChoiceNumber state=state label=label id=id get=read set=write /> }
}

fn deploy_value(p: &Parachute) -> f64 {
    match p.deploy {
        Deployment::Apogee { delay_s } | Deployment::Burnout { delay_s } => delay_s,
        Deployment::Altitude { altitude_m } => altitude_m,
    }
}

fn set_deploy_value(p: &mut Parachute, value: f64) {
    p.deploy = match p.deploy {
        Deployment::Apogee { .. } => Deployment::Apogee { delay_s: value },
        Deployment::Burnout { .. } => Deployment::Burnout { delay_s: value },
        Deployment::Altitude { .. } => Deployment::Altitude { altitude_m: value },
    };
}

/// Parachute settings.
#[component]
pub fn ParachuteControls(
    /// The app state.
    state: AppState,
    /// Mass of the rocket, kg, to size a new parachute for.
    mass_kg: Signal<f64>,
) -> impl IntoView {
    let enabled = move || state.choices.with(|c| c.parachute.is_some());
    let mode = move || {
        state.choices.with(|c| match c.parachute.map(|p| p.deploy) {
            Some(Deployment::Altitude { .. }) => "altitude",
            Some(Deployment::Burnout { .. }) => "burnout",
            _ => "apogee",
        })
    };
    let toggle = move |ev: leptos::ev::Event| {
        let on = event_target_checked(&ev);
        let chute = on.then(|| default_parachute(mass_kg.get_untracked()));
        state.choices.update(|c| c.parachute = chute);
    };
    let set_mode = move |ev: leptos::ev::Event| {
        let deploy = match event_target_value(&ev).as_str() {
            "altitude" => Deployment::Altitude { altitude_m: 300.0 },
            "burnout" => Deployment::Burnout { delay_s: 5.0 },
            _ => Deployment::Apogee { delay_s: 1.0 },
        };
        state.choices.update(|c| {
            if let Some(p) = c.parachute.as_mut() {
                p.deploy = deploy
            }
        });
    };
    view! {
        <fieldset class="control parachute">
            <legend>
                <label>
                    <input type="checkbox" data-testid="parachute" prop:checked=enabled on:change=toggle />
                    " Parachute"
                </label>
            </legend>
            <div class="parachute-settings" hidden=move || !enabled()>
                <ChuteNumber state=state label="Diameter (m) " id="parachute-diameter" get=|p| p.diameter_m set=|p, v| p.diameter_m = v />
                <ChuteNumber state=state label="Cd " id="parachute-cd" get=|p| p.cd set=|p, v| p.cd = v />
                <label class="inline-number">
                    "Opens "
                    <select data-testid="parachute-deploy" on:change=set_mode prop:value=mode>
                        <option value="apogee">"after apogee, delay (s)"</option>
                        <option value="burnout">"after burnout, delay (s), as an ejection charge"</option>
                        <option value="altitude">"on the way down at altitude (m)"</option>
                    </select>
                </label>
                <ChuteNumber state=state label="" id="parachute-deploy-value" get=deploy_value set=set_deploy_value />
            </div>
            <p class="field-error" data-testid="parachute-error" aria-live="polite">
                {move || state.error_at(ErrorTarget::Parachute)}
            </p>
        </fieldset>
    }
}
