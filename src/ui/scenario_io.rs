//! Saving the current scenario as JSON and loading one.

use super::files;
use super::state::AppState;
use crate::sim::{ReadError, Scenario};
use leptos::prelude::*;

/// "Save scenario" and "Load scenario" buttons with a status line.
#[component]
pub fn ScenarioIo() -> impl IntoView {
    let state = expect_context::<AppState>();
    let status = RwSignal::new(String::new());
    let save = move |_| {
        let json = state.scenario.with_untracked(Scenario::to_json);
        match files::download("rocket-scenario.json", &json, "application/json") {
            Ok(()) => status.set("Saved rocket-scenario.json.".into()),
            Err(message) => status.set(format!("Could not save: {message}")),
        }
    };
    let load = move |ev: leptos::ev::Event| {
        let Some(file) = files::picked_file(&ev) else { return };
        files::read_text(file, move |result| {
            let loaded = result.and_then(|(name, text)| {
                let scenario = Scenario::from_json(&text).map_err(|e| {
                    // "altimeter.csv is not a scenario file: a scenario is …"
                    let joint = if let ReadError::NotAScenario = e { " is " } else { ": " };
                    format!("{name}{joint}{e}")
                })?;
                state.replace(scenario);
                Ok(format!("Loaded {name}."))
            });
            status.set(loaded.unwrap_or_else(|message| message));
        });
    };
    view! {
        <div class="scenario-io">
            <button type="button" data-testid="save-scenario" on:click=save>"Save scenario"</button>
            <label class="button-like">
                "Load scenario"
                <input type="file" accept=".json,application/json" data-testid="load-scenario" on:change=load />
            </label>
            <p class="status" data-testid="scenario-status" aria-live="polite">{status}</p>
        </div>
    }
}
