//! Dispersion: how sure are we of the apogee? N flights with their thrust, burn time, masses
//! and drag drawn around their values (seeded: the same N and seed give the same numbers),
//! run in slices between which the page stays responsive, with progress and a cancel button;
//! histograms of apogee and flight time, their mean, spread and 5–95 % range, and the share
//! of flights within a tolerance of a target apogee. The rules are in
//! [`crate::page::dispersion`].

use super::canvas_backend::Canvas2dBackend;
use super::clock::now_ms;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use super::unfolded::Unfolded;
use crate::analysis::dispersion::{fly, outcome_of, spec_of, Collected};
use crate::analysis::dispersion_text::page_summary;
use crate::chart::{draw_histogram, ChartStyle, HistogramData};
use crate::controls::{format_for_box, parse_number};
use crate::page::dispersion::{default_record, problem_message, Setting};
use crate::page::dispersion_run::{
    all_refused, histogram, keep_result, Histogram, HistogramView, LastRun,
};
use crate::sim::{format_number, DispersionRecord, Scenario};
use leptos::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;
use std::sync::Arc;
use wasm_bindgen_futures::JsFuture;

/// How long one slice of flights may run before the page gets the thread back, ms: well
/// under a 60 Hz frame, so that a slider still moves while a long dispersion runs.
const SLICE_MS: f64 = 10.0;

/// Resolves on the next task: the browser may paint and handle input in between.
async fn next_task() {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        if let Some(window) = web_sys::window() {
            let _ = window.set_timeout_with_callback(&resolve);
        }
    });
    let _ = JsFuture::from(promise).await;
}

/// A number box for one setting, in the page's units.
#[component]
fn SettingBox(
    /// The setting.
    setting: Setting,
    /// The last run's apogees, to read a new target from without flying again.
    last_run: StoredValue<Option<LastRun>>,
    /// Whether a run is going on (the settings are then fixed).
    running: RwSignal<bool>,
    /// The scenario's record (or the defaults), read once for every box.
    settings: Memo<DispersionRecord>,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let dimension = setting.dimension();
    let shown = move || {
        let value = settings.with(|r| setting.get(r));
        format_for_box(dimension.shown(value, state.units.get()))
    };
    let on_change = move |ev: leptos::ev::Event| {
        let units = state.units.get_untracked();
        let Ok(typed) = parse_number(&event_target_value(&ev), setting.unit(units)) else {
            return;
        };
        let value = dimension.to_si(typed, units);
        let rocket = state.scenario.with_untracked(Scenario::to_pin);
        state.scenario.update(|s| {
            let mut record = s.dispersion.take().unwrap_or_else(default_record);
            last_run.with_value(|last| setting.apply(&mut record, value, &rocket, last.as_ref()));
            s.dispersion = Some(record);
        });
    };
    view! {
        <label class="inline-number">
            {setting.label()}
            <input type="text" inputmode="decimal" class="number" data-testid=setting.test_id() prop:value=shown on:change=on_change disabled=move || running.get() />
            <span class="unit">{move || setting.unit(state.units.get())}</span>
        </label>
    }
}

/// The folded area.
#[component]
pub fn DispersionPanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    // A memo: every slider tick changes the scenario, and the record (compared, not copied
    // for each box and figure) changes only when a setting does.
    let settings = Memo::new(move |_| {
        state.scenario.with(|s| s.dispersion.clone()).unwrap_or_else(default_record)
    });
    let progress = RwSignal::new(0usize);
    let running = RwSignal::new(false);
    let run_id = StoredValue::new(0u64);
    let problem = RwSignal::new(None::<String>);
    let last_run = StoredValue::new(None::<LastRun>);
    let start = move |_| {
        let settings =
            state.scenario.with_untracked(|s| s.dispersion.clone()).unwrap_or_else(default_record);
        let spec = match spec_of(&settings) {
            Ok(spec) => spec,
            Err(error) => {
                return problem.set(Some(problem_message(&error, state.units.get_untracked())))
            }
        };
        problem.set(None);
        let id = run_id.get_value() + 1;
        run_id.set_value(id);
        let scenario = Arc::new(state.scenario.with_untracked(Scenario::to_pin));
        // The settings run are the scenario's from now on (the defaults, if it had none).
        if state.scenario.with_untracked(|s| s.dispersion.is_none()) {
            state.scenario.update(|s| s.dispersion = Some(settings.clone()));
        }
        running.set(true);
        progress.set(0);
        leptos::task::spawn_local(async move {
            let started = now_ms();
            let mut collected = Collected::default();
            let mut next = 0;
            while next < spec.flights {
                let slice_start = now_ms();
                while next < spec.flights && now_ms() - slice_start < SLICE_MS {
                    collected.add(&fly(&scenario, &spec, next..next + 1));
                    next += 1;
                }
                if run_id.try_get_value() != Some(id) {
                    return;
                }
                progress.set(next);
                next_task().await;
            }
            if run_id.try_get_value() != Some(id) {
                return;
            }
            running.set(false);
            let elapsed_s = (now_ms() - started) / 1000.0;
            let outcome = outcome_of(&collected, &settings, elapsed_s);
            if outcome.is_none() {
                problem.set(Some(all_refused(collected.flights())));
            }
            let (apogees_m, landings_m) = (collected.apogees_m, collected.landings_m);
            let run = LastRun { rocket: (*scenario).clone(), settings, apogees_m, landings_m };
            state.scenario.update(|s| keep_result(s, &run, outcome));
            state.last_dispersion.set(Some(std::sync::Arc::new(run.clone())));
            last_run.set_value(Some(run));
        });
    };
    let cancel = move |_| {
        run_id.set_value(run_id.get_value() + 1);
        running.set(false);
    };
    let result = Memo::new(move |_| {
        state.scenario.with(|s| s.dispersion.as_ref().and_then(|d| d.result.clone()))
    });
    let summary = move || {
        let units = state.units.get();
        let lines =
            result.with(|r| settings.with(|s| Some(page_summary(r.as_ref()?, s, units))))?;
        Some(lines.into_iter().map(|l| view! { <li>{l}</li> }).collect_view())
    };
    let histogram_of = move |which: Histogram| {
        move |area: &DrawingArea<Canvas2dBackend, Shift>, style: &ChartStyle| {
            let view = result.with(|r| settings.with(|s| histogram(r.as_ref()?, s, which)));
            let Some(view) = view else { return Ok(()) };
            let HistogramView { bins, label, dimension, marks } = view;
            let data = HistogramData { bins: &bins, label, dimension, marks };
            draw_histogram(area, &data, style).map_err(|e| e.to_string())
        }
    };
    let setting_boxes = move |shown: &'static [Setting]| {
        shown
            .iter()
            .map(|&setting| view! { <SettingBox setting=setting last_run=last_run running=running settings=settings /> })
            .collect_view()
    };
    let total = move || settings.with(|r| r.flights.max(1) as usize);
    let has_result = move || result.with(Option::is_some);
    let unfolded = Unfolded::new();
    let content = move || {
        view! {
            <p class="hint">"Each uncertainty is one standard deviation, in percent, of a normal spread cut at three; a thrust curve is scaled in thrust and stretched in time. The settings and the last result are kept with the rocket (saved, stored and shared); a change of the rocket clears the result."</p>
            <div class="tool-settings">{setting_boxes(&Setting::UNCERTAINTIES)}</div>
            <div class="tool-settings">{setting_boxes(&Setting::FIELD)}</div>
            <div class="tool-settings">{setting_boxes(&Setting::RUN)}</div>
            <p class="field-error" data-testid="dispersion-problem" hidden=move || problem.get().is_none()>{problem}</p>
            <div class="progress-row">
                <button type="button" class="small" data-testid="dispersion-run" disabled=move || running.get() on:click=start>
                    {move || format!("Run {} flights", format_number(total() as f64))}
                </button>
                <button type="button" class="small" data-testid="dispersion-cancel" disabled=move || !running.get() on:click=cancel>"Cancel"</button>
                <progress data-testid="dispersion-progress" max=move || total().to_string() value=move || progress.get().to_string()></progress>
                <span data-testid="dispersion-count" aria-live="polite">
                    {move || if running.get() { format!("{} of {} flights", format_number(progress.get() as f64), format_number(total() as f64)) } else { String::new() }}
                </span>
            </div>
            <ul class="stats" data-testid="dispersion-stats">{summary}</ul>
            <Show when=has_result>
                <div class="histograms">
                    <ToolCanvas test_id="dispersion-apogee" label="Histogram of the apogees" paint=histogram_of(Histogram::Apogee) />
                    <ToolCanvas test_id="dispersion-flight-time" label="Histogram of the flight times" paint=histogram_of(Histogram::FlightTime) />
                </div>
            </Show>
        }
    };
    view! {
        <details class="tool dispersion-tool" data-testid="dispersion-tool" on:toggle=move |ev| { unfolded.toggled(&ev, content); }>
            <summary>"How sure is the apogee? (dispersion)"</summary>
        </details>
    }
}
