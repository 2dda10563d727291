//! The whole page: inputs on one side, summary and charts on the other.

use super::accuracy_panel::AccuracyPanel;
use super::advanced_panel::AdvancedPanel;
use super::chart_canvas::ChartCanvas;
use super::comparison::{ComparisonTable, PinButton, PinnedLegend};
use super::dispersion_panel::DispersionPanel;
use super::display_options::DisplayOptions;
use super::events_table::EventsTable;
use super::example_picker::ExamplePicker;
use super::field_control::FieldControl;
use super::ground_views::GroundViews;
use super::help::AboutModel;
use super::integrator_select::IntegratorSelect;
use super::key_figures::KeyFigures;
use super::lift_advice::LiftAdvice;
use super::persistence::{keep, Restored};
use super::report_panel::ReportPanel;
use super::result_actions::ResultActions;
use super::samples_table::SamplesTable;
use super::shape_panel::ShapePanel;
use super::share_controls::ShareControls;
use super::state::AppState;
use super::summary_panel::SummaryPanel;
use super::sweep_panel::SweepPanel;
use super::unfolded::Unfolded;
use crate::chart::Quantity;
use crate::controls::Field;
use crate::sim::Scenario;
use leptos::prelude::*;

/// The simulator, starting from the link's scenario, the one this browser stored, or the
/// report's example, and keeping every change.
#[component]
pub fn App(restored: Restored) -> impl IntoView {
    let state = AppState::new(restored.scenario);
    state.notice.set(restored.notice);
    provide_context(state);
    keep(state);
    view! { <Page /> }
}

/// The page, for the [`AppState`] in context.
#[component]
pub fn Page() -> impl IntoView {
    let state = expect_context::<AppState>();
    let controls = Field::ALL.map(|field| view! { <FieldControl field=field /> });
    let (shown, units) = (Signal::from(state.shown), Signal::from(state.units));
    let stale = Signal::from(Memo::new(move |_| state.stale_reason()));
    let charts = Quantity::REPORT.map(|quantity| {
        view! { <ChartCanvas quantity=quantity flight=shown /> }
    });
    let flow_charts = move || {
        [Quantity::Mach, Quantity::DynamicPressure].map(|quantity| {
            view! { <ChartCanvas quantity=quantity flight=shown /> }
        })
    };
    let (advanced, more_results) = (Unfolded::new(), Unfolded::new());
    let more_content = move || {
        view! {
            <div class="charts">{flow_charts}</div>
            <EventsTable flight=shown units=units />
        }
    };
    let advanced_content = move || {
        view! {
            <AdvancedPanel />
        }
    };
    let general = Memo::new(move |_| state.general_error());
    // Printed only; a memo, so that a slider tick rewrites nothing when the line is the same.
    let models = Memo::new(move |_| {
        let units = state.units.get();
        state.scenario.with(|s| crate::summary_rows::models_line(s, units))
    });
    view! {
        <header class="page-header">
            <div>
                <h1>"Rocket flight simulator"</h1>
                <p class="tagline">
                    "A rocket flying under thrust, drag and its weight, straight up or from a tilted rail into wind: move a slider or type a value and the flight is simulated again."
                </p>
            </div>
            <DisplayOptions />
        </header>
        <KeyFigures flight=shown units=units />
        <main class="layout">
            <section class="inputs" aria-labelledby="inputs-title">
                <h2 id="inputs-title">"Rocket and simulation"</h2>
                <ExamplePicker />
                <p class="print-only models-line" data-testid="models-line">{models}</p>
                <AboutModel />
                {controls}
                <IntegratorSelect />
                <ShapePanel />
                <details class="advanced" data-testid="advanced" on:toggle=move |ev| { advanced.toggled(&ev, advanced_content); }>
                    <summary>"Advanced models: atmosphere, gravity, drag, motor, stages, parachute, files"</summary>
                </details>
                <div class="actions">
                    <button type="button" class="reset" data-testid="reset" on:click=move |_| state.replace_rocket(&Scenario::default())>
                        "Reset to the starting rocket"
                    </button>
                    <ShareControls />
                </div>
            </section>
            <section class="results" class:is-stale=move || stale.get().is_some() aria-label="Results">
                <div class="results-side">
                    <div class="notice" data-testid="notice" role="status" hidden=move || state.notice.get().is_none()>
                        <span>{state.notice}</span>
                        <button type="button" class="small" aria-label="Dismiss" on:click=move |_| state.notice.set(None)>"\u{d7}"</button>
                    </div>
                    <p class="general-error" data-testid="general-error" hidden=move || general.get().is_none()>
                        {general}
                    </p>
                    <LiftAdvice id="summary" />
                    <SummaryPanel flight=shown stale=stale units=units />
                    <div class="result-actions">
                        <PinButton />
                        <ResultActions />
                    </div>
                    <PinnedLegend />
                    <GroundViews />
                </div>
                <div class="results-main">
                    <div class="charts">{charts}</div>
                    <ComparisonTable />
                    <details
                        class="more-results"
                        data-testid="more-results"
                        on:toggle=move |ev| state.flow_open.set(more_results.toggled(&ev, more_content))
                    >
                        <summary>"Mach number, dynamic pressure and the list of events"</summary>
                    </details>
                    <SamplesTable flight=shown units=units />
                    <SweepPanel />
                    <DispersionPanel />
                    <ReportPanel />
                    <AccuracyPanel />
                </div>
            </section>
        </main>
    }
}
