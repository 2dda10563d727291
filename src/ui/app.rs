//! The whole page: inputs on one side, summary and charts on the other.

use super::advanced_panel::AdvancedPanel;
use super::chart_canvas::ChartCanvas;
use super::events_table::EventsTable;
use super::example_picker::ExamplePicker;
use super::field_control::FieldControl;
use super::integrator_select::IntegratorSelect;
use super::lift_advice::LiftAdvice;
use super::persistence::{keep, restore};
use super::share_controls::ShareControls;
use super::state::AppState;
use super::summary_panel::SummaryPanel;
use crate::chart::Quantity;
use crate::controls::Field;
use crate::sim::Scenario;
use leptos::prelude::*;

/// The simulator, starting from the link's scenario, the one this browser stored, or the
/// report's example, and keeping every change.
#[component]
pub fn App() -> impl IntoView {
    let restored = restore();
    let state = AppState::new(restored.scenario);
    state.notice.set(restored.notice);
    keep(state);
    view! { <Page state=state /> }
}

/// The page for `state`.
#[component]
pub fn Page(
    /// The app state.
    state: AppState,
) -> impl IntoView {
    let controls = Field::ALL.map(|field| view! { <FieldControl state=state field=field /> });
    let shown = Signal::from(state.shown);
    let stale = Signal::from(Memo::new(move |_| state.stale_reason()));
    let charts = Quantity::REPORT.map(|quantity| {
        view! { <ChartCanvas quantity=quantity flight=shown /> }
    });
    let flow_charts = [Quantity::Mach, Quantity::DynamicPressure].map(|quantity| {
        view! { <ChartCanvas quantity=quantity flight=shown /> }
    });
    let general = Memo::new(move |_| state.general_error());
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
                <ExamplePicker state=state />
                {controls}
                <IntegratorSelect state=state />
                <details class="advanced" data-testid="advanced">
                    <summary>"Advanced models: atmosphere, gravity, drag, motor, stages, parachute, files"</summary>
                    <AdvancedPanel state=state />
                </details>
                <div class="actions">
                    <button type="button" class="reset" data-testid="reset" on:click=move |_| state.replace(Scenario::default())>
                        "Reset to the report's example"
                    </button>
                    <ShareControls state=state />
                </div>
            </section>
            <section class="results" class:is-stale=move || stale.get().is_some() aria-label="Results">
                <div class="notice" data-testid="notice" role="status" hidden=move || state.notice.get().is_none()>
                    <span>{move || state.notice.get()}</span>
                    <button type="button" class="small" aria-label="Dismiss" on:click=move |_| state.notice.set(None)>"\u{d7}"</button>
                </div>
                <p class="general-error" data-testid="general-error" hidden=move || general.get().is_none()>
                    {move || general.get()}
                </p>
                <LiftAdvice state=state id="summary" />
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
