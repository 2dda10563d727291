//! The whole page: inputs on one side, summary and the three charts on the other.

use super::advanced_panel::AdvancedPanel;
use super::chart_canvas::ChartCanvas;
use super::events_table::EventsTable;
use super::field_control::FieldControl;
use super::integrator_select::IntegratorSelect;
use super::state::AppState;
use super::summary_panel::SummaryPanel;
use super::ui_error::ErrorTarget;
use crate::chart::Quantity;
use crate::sim::{Field, Inputs};
use leptos::prelude::*;

/// The simulator, starting from the report's example.
#[component]
pub fn App() -> impl IntoView {
    let state = AppState::new(Inputs::default());
    let controls = state.fields.map(|field| {
        let error = Signal::derive(move || state.error_for(field.spec.field));
        let set_by_motor =
            matches!(field.spec.field, Field::Thrust | Field::FuelMass | Field::BurnRate);
        let disabled =
            Signal::derive(move || set_by_motor && !state.choices.with(|c| c.motor.uses_sliders()));
        view! { <FieldControl field=field error=error disabled=disabled /> }
    });
    let shown = Signal::from(state.shown);
    let stale = Signal::derive(move || state.showing_stale());
    let charts = Quantity::REPORT.map(|quantity| {
        view! { <ChartCanvas quantity=quantity flight=shown /> }
    });
    let flow_charts = [Quantity::Mach, Quantity::DynamicPressure].map(|quantity| {
        view! { <ChartCanvas quantity=quantity flight=shown /> }
    });
    let general_error = move || state.error_at(ErrorTarget::General);
    view! {
        <header class="page-header">
            <h1>"Rocket flight simulator"</h1>
            <p class="tagline">
                "A rocket flying straight up under thrust, air drag and its weight. Move a slider or type a value: the flight is simulated again at once."
            </p>
        </header>
        <main class="layout">
            <section class="inputs" aria-labelledby="inputs-title">
                <h2 id="inputs-title">"Rocket and simulation"</h2>
                {controls}
                <IntegratorSelect integrator=state.integrator />
                <details class="advanced" data-testid="advanced">
                    <summary>"Advanced models: atmosphere, gravity, drag, motor, parachute, files"</summary>
                    <AdvancedPanel state=state />
                </details>
                <button
                    type="button"
                    class="reset"
                    data-testid="reset"
                    on:click=move |_| state.reset(Inputs::default())
                >
                    "Reset to the report's example"
                </button>
            </section>
            <section class="results" aria-label="Results">
                <p class="general-error" data-testid="general-error" hidden=move || general_error().is_none()>
                    {general_error}
                </p>
                <SummaryPanel flight=shown stale=stale />
                <div class="charts">{charts}</div>
                <details class="more-results" data-testid="more-results">
                    <summary>"Mach number, dynamic pressure and the list of events"</summary>
                    <div class="charts">{flow_charts}</div>
                    <EventsTable flight=shown />
                </details>
            </section>
        </main>
    }
}
