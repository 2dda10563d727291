//! What the first stage's thrust-curve motor can lift when the rocket is heavier, with a
//! button to the example rocket that flies on that motor. Shown at the motor picker, where
//! the motor is chosen, and above the summary, where a "does not lift off" is read.

use super::state::AppState;
use crate::presets::{for_motor, Preset};
use crate::sim::{MotorSpec, Scenario};
use crate::units::Dimension;
use leptos::prelude::*;

/// What a first-stage curve motor can lift, when the rocket is heavier, and the example rocket
/// that flies on it.
fn lift_advice(scenario: &Scenario) -> Option<(String, Option<&'static Preset>)> {
    let motor = scenario.stages.first().map(|s| &s.motor)?;
    if matches!(motor, MotorSpec::Constant { .. }) {
        return None;
    }
    let figures = motor.figures()?;
    let (liftoff_kg, most_kg) = (scenario.liftoff_mass_kg(), figures.lifts_at_most_kg());
    if liftoff_kg < most_kg {
        return None;
    }
    let article =
        if figures.manufacturer.starts_with(['A', 'E', 'I', 'O', 'U']) { "An" } else { "A" };
    let units = scenario.units;
    let message = format!(
        "{article} {} {}\u{2019}s peak thrust of {} lifts at most {}; this rocket weighs {} at liftoff.",
        figures.manufacturer,
        figures.name,
        Dimension::Force.format(figures.peak_thrust_n, units),
        Dimension::Mass.format(most_kg, units),
        Dimension::Mass.format(liftoff_kg, units)
    );
    Some((message, for_motor(&figures.name)))
}

/// What the first stage's motor can lift, with a button to the example rocket that flies on it.
#[component]
pub fn LiftAdvice(
    /// Test id stem.
    id: &'static str,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let advice = Memo::new(move |_| state.scenario.with(lift_advice));
    let text = move || advice.get().map(|a| a.0);
    let preset = move || advice.get().and_then(|a| a.1);
    let (advice_id, button_id) = (format!("{id}-advice"), format!("{id}-use-example"));
    view! {
        <div class="advice" data-testid=advice_id hidden=move || advice.get().is_none()>
            <p>{text}</p>
            <Show when=move || preset().is_some()>
                <button type="button" data-testid=button_id.clone() on:click=move |_| {
                    if let Some(p) = preset() {
                        state.replace_rocket(&p.scenario);
                    }
                }>
                    {move || preset().map(|p| format!("Use the example rocket: {}", p.scenario.name))}
                </button>
            </Show>
        </div>
    }
}
