//! Dispersion: how sure are we of the apogee? N flights with their thrust, burn time, masses
//! and drag drawn around their values (seeded: the same N and seed give the same numbers),
//! run in slices between which the page stays responsive, with progress and a cancel button;
//! histograms of apogee and flight time, their mean, spread and 5–95 % range, and the share
//! of flights within a tolerance of a target apogee.

use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use crate::analysis::dispersion::{fly, Collected, DispersionSpec, Uncertainties, MAX_FLIGHTS};
use crate::analysis::stats::{histogram, share_within, Stats};
use crate::chart::{draw_histogram, ChartStyle, HistogramData};
use crate::controls::{format_for_box, parse_number};
use crate::sim::{format_number, Scenario, Units};
use crate::units::Dimension;
use leptos::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;
use plotters_canvas::CanvasBackend;
use std::sync::Arc;
use wasm_bindgen_futures::JsFuture;

/// How long one slice of flights may run before the page gets the thread back, ms: well
/// under a 60 Hz frame, so that a slider still moves while a long dispersion runs.
const SLICE_MS: f64 = 10.0;
/// Bins of each histogram.
const BINS: usize = 30;

/// A finished dispersion and what it was of.
#[derive(Clone, Debug, PartialEq)]
struct Finished {
    scenario: Arc<Scenario>,
    spec: DispersionSpec,
    collected: Collected,
    elapsed_ms: f64,
}

fn now_ms() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map_or(0.0, |p| p.now())
}

/// Resolves on the next task: the browser may paint and handle input in between.
async fn next_task() {
    let promise = js_sys::Promise::new(&mut |resolve, _| {
        if let Some(window) = web_sys::window() {
            let _ = window.set_timeout_with_callback(&resolve);
        }
    });
    let _ = JsFuture::from(promise).await;
}

/// "Apogee: mean 40 085 m, standard deviation 2 019 m, 5–95 %: 36 826 to 43 481 m".
fn stats_line(what: &str, values: &[f64], dimension: Dimension, units: Units) -> String {
    match Stats::of(values) {
        Some(s) => format!(
            "{what}: mean {}, standard deviation {}, 5–95 %: {} to {}",
            dimension.format(s.mean, units),
            dimension.format(s.std_dev, units),
            format_number(dimension.shown(s.p5, units)),
            dimension.format(s.p95, units)
        ),
        None => format!("{what}: no flight flew"),
    }
}

/// A number box for one setting, in `dimension`'s shown unit.
#[component]
fn SettingBox(
    /// The app state.
    state: AppState,
    /// The label.
    label: &'static str,
    /// Test id.
    test_id: &'static str,
    /// The value, SI.
    value: RwSignal<f64>,
    /// Its dimension.
    dimension: Dimension,
    /// A unit shown after the box in place of the dimension's ("%").
    #[prop(optional)]
    unit: Option<&'static str>,
) -> impl IntoView {
    let shown = move || format_for_box(dimension.shown(value.get(), state.units.get()));
    let unit_text = move || unit.unwrap_or_else(|| dimension.unit(state.units.get()));
    view! {
        <label class="inline-number">
            {label}
            <input type="text" inputmode="decimal" class="number" data-testid=test_id prop:value=shown
                on:change=move |ev| {
                    let units = state.units.get_untracked();
                    if let Ok(v) = parse_number(&event_target_value(&ev), unit.unwrap_or(dimension.unit(units))) {
                        value.set(dimension.to_si(v, units));
                    }
                } />
            <span class="unit">{unit_text}</span>
        </label>
    }
}

/// The folded area.
#[component]
pub fn DispersionPanel(
    /// The app state.
    state: AppState,
) -> impl IntoView {
    let u = Uncertainties::default();
    let pct =
        [u.thrust_pct, u.burn_time_pct, u.mass_pct, u.cd_pct, u.chute_cd_pct].map(RwSignal::new);
    let flights = RwSignal::new(1000.0_f64);
    let seed = RwSignal::new(1.0_f64);
    let target = RwSignal::new(0.0_f64);
    let tolerance = RwSignal::new(10.0_f64);
    let progress = RwSignal::new(0usize);
    let running = RwSignal::new(false);
    let run_id = StoredValue::new(0u64);
    let finished = RwSignal::new(None::<Finished>);
    let spec = move || DispersionSpec {
        uncertainties: Uncertainties {
            thrust_pct: pct[0].get_untracked(),
            burn_time_pct: pct[1].get_untracked(),
            mass_pct: pct[2].get_untracked(),
            cd_pct: pct[3].get_untracked(),
            chute_cd_pct: pct[4].get_untracked(),
        },
        flights: (flights.get_untracked().round() as usize).clamp(1, MAX_FLIGHTS),
        seed: seed.get_untracked().max(0.0) as u64,
    };
    let start = move |_| {
        let id = run_id.get_value() + 1;
        run_id.set_value(id);
        let (scenario, spec) = (Arc::new(state.scenario.get_untracked().to_pin()), spec());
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
            if run_id.try_get_value() == Some(id) {
                finished.set(Some(Finished {
                    scenario,
                    spec,
                    collected,
                    elapsed_ms: now_ms() - started,
                }));
                running.set(false);
            }
        });
    };
    let cancel = move |_| {
        run_id.set_value(run_id.get_value() + 1);
        running.set(false);
    };
    let stale = move || {
        finished.with(|f| {
            f.as_ref().is_some_and(|f| state.scenario.with(|s| s.to_pin() != *f.scenario))
        })
    };
    let summary = move || {
        let units = state.units.get();
        finished.with(|f| {
            let f = f.as_ref()?;
            let c = &f.collected;
            let rate = c.flights() as f64 / (f.elapsed_ms / 1000.0).max(1e-9);
            let mut lines = vec![
                format!(
                    "{} flights (seed {}) in {} s, {} flights a second; {} refused.",
                    format_number(c.flights() as f64),
                    f.spec.seed,
                    format_number(f.elapsed_ms / 1000.0),
                    format_number(rate.round()),
                    c.refused
                ),
                stats_line("Apogee", &c.apogees_m, Dimension::Length, units),
                stats_line("Flight time", &c.flight_times_s, Dimension::Time, units),
            ];
            let (t, tol) = (target.get(), tolerance.get());
            if t > 0.0 {
                let share = share_within(&c.apogees_m, t, tol);
                lines.push(format!(
                    "Within {} of {}: {} % of the flights that flew.",
                    Dimension::Length.format(tol, units),
                    Dimension::Length.format(t, units),
                    format_number(100.0 * share)
                ));
            }
            Some(lines.into_iter().map(|l| view! { <li>{l}</li> }).collect_view())
        })
    };
    let histogram_of = move |apogee: bool| {
        move |area: &DrawingArea<CanvasBackend, Shift>, style: &ChartStyle| {
            let Some(f) = finished.get() else { return Ok(()) };
            let (values, label, dimension) = if apogee {
                (&f.collected.apogees_m, "Apogee", Dimension::Length)
            } else {
                (&f.collected.flight_times_s, "Flight time", Dimension::Time)
            };
            let bins = histogram(values, BINS);
            let mut marks = Vec::new();
            if let Some(s) = Stats::of(values) {
                marks.extend([(s.mean, "mean"), (s.p5, "5 %"), (s.p95, "95 %")]);
            }
            if apogee && target.get() > 0.0 {
                marks.push((target.get(), "target"));
            }
            let data = HistogramData { bins: &bins, label, dimension, marks };
            draw_histogram(area, &data, style).map_err(|e| e.to_string())
        }
    };
    let labels =
        ["Thrust ± ", "Burn time ± ", "Dry mass ± ", "Drag coefficient ± ", "Parachute Cd ± "];
    let ids = [
        "dispersion-thrust",
        "dispersion-burn-time",
        "dispersion-mass",
        "dispersion-cd",
        "dispersion-chute-cd",
    ];
    let boxes = (0..5)
        .map(|i| view! { <SettingBox state=state label=labels[i] test_id=ids[i] value=pct[i] dimension=Dimension::Dimensionless unit="%" /> })
        .collect_view();
    let total = move || (flights.get().round() as usize).clamp(1, MAX_FLIGHTS);
    let has_result = move || finished.with(Option::is_some);
    view! {
        <details class="tool dispersion-tool" data-testid="dispersion-tool">
            <summary>"How sure is the apogee? (dispersion)"</summary>
            <p class="hint">"Each uncertainty is one standard deviation, in percent, of a normal spread cut at three; thrust and burn time apply to constant-thrust motors."</p>
            <div class="tool-settings">{boxes}</div>
            <div class="tool-settings">
                <SettingBox state=state label="Flights " test_id="dispersion-flights" value=flights dimension=Dimension::Dimensionless unit="" />
                <SettingBox state=state label="Seed " test_id="dispersion-seed" value=seed dimension=Dimension::Dimensionless unit="" />
                <SettingBox state=state label="Target apogee " test_id="dispersion-target" value=target dimension=Dimension::Length />
                <SettingBox state=state label="± " test_id="dispersion-tolerance" value=tolerance dimension=Dimension::Length />
            </div>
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
            <p class="stale" hidden=move || !stale()>"These results are of an earlier version of this rocket: run again."</p>
            <ul class="stats" data-testid="dispersion-stats">{summary}</ul>
            <Show when=has_result>
                <div class="histograms">
                    <ToolCanvas state=state test_id="dispersion-apogee" label="Histogram of the apogees" paint=histogram_of(true) />
                    <ToolCanvas state=state test_id="dispersion-flight-time" label="Histogram of the flight times" paint=histogram_of(false) />
                </div>
            </Show>
        </details>
    }
}
