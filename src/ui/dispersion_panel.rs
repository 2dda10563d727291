//! Dispersion: how sure are we of the apogee? N flights with their thrust, burn time, masses
//! and drag drawn around their values (seeded: the same N and seed give the same numbers),
//! run in slices between which the page stays responsive, with progress and a cancel button;
//! histograms of apogee and flight time, their mean, spread and 5–95 % range, and the share
//! of flights within a tolerance of a target apogee.

use super::canvas_backend::Canvas2dBackend;
use super::clock::now_ms;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use super::unfolded::Unfolded;
use crate::analysis::dispersion::{fly, outcome_of, record_of, spec_of, Collected, DispersionSpec};
use crate::analysis::stats::share_within;
use crate::chart::{draw_histogram, ChartStyle, HistogramData};
use crate::controls::{format_for_box, parse_number};
use crate::sim::{format_number, DispersionRecord, Scenario, Spread, Units};
use crate::units::Dimension;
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

/// "Apogee: mean 40 085 m, standard deviation 2 019 m, 5–95 %: 36 826 to 43 481 m".
fn stats_line(what: &str, spread: Option<&Spread>, dimension: Dimension, units: Units) -> String {
    match spread {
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

/// The settings a scenario without any starts from: the defaults, no target, ±10 m.
fn default_record() -> DispersionRecord {
    record_of(&DispersionSpec::default(), 0.0, 10.0)
}

/// As [`record`], untracked (for event handlers).
fn record_untracked(state: AppState) -> DispersionRecord {
    state.scenario.with_untracked(|s| s.dispersion.clone()).unwrap_or_else(default_record)
}

/// The last run's apogees and what they are of (the rocket and the settings), so that a new
/// target is read from them without flying again.
type LastRun = Option<(Scenario, DispersionRecord, Vec<f64>)>;

/// The scenario's dispersion record, or the defaults (tracks the scenario).
fn record(state: AppState) -> DispersionRecord {
    state.scenario.with(|s| s.dispersion.clone()).unwrap_or_else(default_record)
}

/// Changes the scenario's record by `edit`; its result goes unless `keep_result` may keep it.
fn update_record(state: AppState, edit: impl FnOnce(&mut DispersionRecord)) {
    state.scenario.update(|s| {
        let mut record = s.dispersion.take().unwrap_or_else(default_record);
        edit(&mut record);
        s.dispersion = Some(record);
    });
}

/// One setting of the record: how to read and write it, its label, unit and dimension.
#[derive(Clone, Copy)]
struct Setting {
    label: &'static str,
    test_id: &'static str,
    dimension: Dimension,
    /// A unit shown in place of the dimension's ("%", or none for counts).
    unit: Option<&'static str>,
    get: fn(&DispersionRecord) -> f64,
    set: fn(&mut DispersionRecord, f64),
}

/// How many of [`SETTINGS`] are uncertainties (shown on the first row, the run's on the second).
const UNCERTAINTIES: usize = 5;

const SETTINGS: [Setting; 9] = [
    Setting {
        label: "Thrust ± ",
        test_id: "dispersion-thrust",
        dimension: Dimension::Dimensionless,
        unit: Some("%"),
        get: |r| r.thrust_pct,
        set: |r, v| r.thrust_pct = v,
    },
    Setting {
        label: "Burn time ± ",
        test_id: "dispersion-burn-time",
        dimension: Dimension::Dimensionless,
        unit: Some("%"),
        get: |r| r.burn_time_pct,
        set: |r, v| r.burn_time_pct = v,
    },
    Setting {
        label: "Dry mass ± ",
        test_id: "dispersion-mass",
        dimension: Dimension::Dimensionless,
        unit: Some("%"),
        get: |r| r.mass_pct,
        set: |r, v| r.mass_pct = v,
    },
    Setting {
        label: "Drag coefficient ± ",
        test_id: "dispersion-cd",
        dimension: Dimension::Dimensionless,
        unit: Some("%"),
        get: |r| r.cd_pct,
        set: |r, v| r.cd_pct = v,
    },
    Setting {
        label: "Parachute Cd ± ",
        test_id: "dispersion-chute-cd",
        dimension: Dimension::Dimensionless,
        unit: Some("%"),
        get: |r| r.chute_cd_pct,
        set: |r, v| r.chute_cd_pct = v,
    },
    Setting {
        label: "Flights ",
        test_id: "dispersion-flights",
        dimension: Dimension::Dimensionless,
        unit: Some(""),
        get: |r| f64::from(r.flights),
        set: |r, v| r.flights = v.round().clamp(0.0, f64::from(u32::MAX)) as u32,
    },
    Setting {
        label: "Seed ",
        test_id: "dispersion-seed",
        dimension: Dimension::Dimensionless,
        unit: Some(""),
        get: |r| r.seed as f64,
        // A whole number the box can show exactly (below 2^53): others are refused.
        set: |r, v| {
            if v >= 0.0 && v.fract() == 0.0 && v < 9.007_199_254_740_992e15 {
                r.seed = v as u64
            }
        },
    },
    Setting {
        label: "Target apogee ",
        test_id: "dispersion-target",
        dimension: Dimension::Length,
        unit: None,
        get: |r| r.target_apogee_m,
        set: |r, v| r.target_apogee_m = v,
    },
    Setting {
        label: "± ",
        test_id: "dispersion-tolerance",
        dimension: Dimension::Length,
        unit: None,
        get: |r| r.tolerance_m,
        set: |r, v| r.tolerance_m = v,
    },
];

/// Whether a setting only changes how a result is read (the target), not the flights.
fn only_reads_the_result(setting: &Setting) -> bool {
    matches!(setting.test_id, "dispersion-target" | "dispersion-tolerance")
}

/// A number box for one setting, in the page's units.
#[component]
fn SettingBox(
    /// The setting.
    setting: Setting,
    /// The last run's apogees, to read a new target from without flying again.
    apogees: StoredValue<LastRun>,
    /// Whether a run is going on (the settings are then fixed).
    running: RwSignal<bool>,
    /// The scenario's record (or the defaults), read once for every box.
    settings: Memo<DispersionRecord>,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let shown = move || {
        let value = settings.with(|r| (setting.get)(r));
        format_for_box(setting.dimension.shown(value, state.units.get()))
    };
    let unit_text =
        move || setting.unit.unwrap_or_else(|| setting.dimension.unit(state.units.get()));
    let on_change = move |ev: leptos::ev::Event| {
        let units = state.units.get_untracked();
        let unit = setting.unit.unwrap_or(setting.dimension.unit(units));
        let Ok(typed) = parse_number(&event_target_value(&ev), unit) else { return };
        let value = setting.dimension.to_si(typed, units);
        let rocket = state.scenario.with_untracked(Scenario::to_pin);
        update_record(state, |r| {
            (setting.set)(r, value);
            if !only_reads_the_result(&setting) {
                r.result = None;
                return;
            }
            // A new target: read from the last run's apogees if they are of this rocket and
            // these settings; else the share is unknown until the next run.
            let values = apogees.with_value(|a| {
                let same = |(of, settings, _): &&(Scenario, DispersionRecord, Vec<f64>)| {
                    *of == rocket && same_flights(settings, r)
                };
                a.as_ref().filter(same).map(|a| a.2.clone())
            });
            let target = (r.target_apogee_m > 0.0).then_some(r.target_apogee_m);
            if let Some(result) = r.result.as_mut() {
                result.share_within_target =
                    values.and_then(|v| target.map(|t| share_within(&v, t, r.tolerance_m)));
            }
        });
    };
    view! {
        <label class="inline-number">
            {setting.label}
            <input type="text" inputmode="decimal" class="number" data-testid=setting.test_id prop:value=shown on:change=on_change disabled=move || running.get() />
            <span class="unit">{unit_text}</span>
        </label>
    }
}

/// Whether two records fly the same flights (all but target and tolerance equal).
fn same_flights(a: &DispersionRecord, b: &DispersionRecord) -> bool {
    let strip = |r: &DispersionRecord| DispersionRecord {
        target_apogee_m: 0.0,
        tolerance_m: 0.0,
        result: None,
        ..r.clone()
    };
    strip(a) == strip(b)
}

/// The bins of a kept histogram: (lower, upper, count) from its spread's min to max.
fn bins_of(spread: &Spread) -> Vec<(f64, f64, usize)> {
    let n = spread.histogram.len().max(1) as f64;
    let width = (spread.max - spread.min) / n;
    spread
        .histogram
        .iter()
        .enumerate()
        .map(|(i, &count)| {
            (spread.min + i as f64 * width, spread.min + (i + 1) as f64 * width, count as usize)
        })
        .collect()
}

/// The folded area.
#[component]
pub fn DispersionPanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    // A memo: every slider tick changes the scenario, and the record (compared, not copied
    // for each box and figure) changes only when a setting does.
    let settings = Memo::new(move |_| record(state));
    let progress = RwSignal::new(0usize);
    let running = RwSignal::new(false);
    let run_id = StoredValue::new(0u64);
    let problem = RwSignal::new(None::<String>);
    let apogees = StoredValue::new(None::<(Scenario, DispersionRecord, Vec<f64>)>);
    let start = move |_| {
        let settings = record_untracked(state);
        let spec = match spec_of(&settings) {
            Ok(spec) => spec,
            Err(error) => return problem.set(Some(format!("This dispersion's {error}"))),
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
                let flights = format_number(collected.flights() as f64);
                problem.set(Some(format!(
                    "All {flights} flights were refused: the drawn rockets do not fly."
                )));
            }
            apogees.set_value(Some(((*scenario).clone(), settings.clone(), collected.apogees_m)));
            // Kept only if neither the rocket nor the settings changed while it ran.
            state.scenario.update(|s| {
                let same_rocket = s.to_pin() == *scenario;
                if let Some(r) =
                    s.dispersion.as_mut().filter(|r| same_rocket && same_flights(r, &settings))
                {
                    r.result = outcome;
                }
            });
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
        let r = result.get()?;
        let settings = settings.get();
        let flights = r.apogee_m.count + r.refused;
        let rate = f64::from(flights) / r.elapsed_s.max(1e-9);
        let mut lines = vec![
            format!(
                "{} flights (seed {}) in {} s, {} flights a second; {} refused.",
                format_number(f64::from(flights)),
                settings.seed,
                format_number(r.elapsed_s),
                format_number(rate.round()),
                r.refused
            ),
            stats_line("Apogee", Some(&r.apogee_m), Dimension::Length, units),
            stats_line("Flight time", r.flight_time_s.as_ref(), Dimension::Time, units),
        ];
        if let Some(share) = r.share_within_target {
            lines.push(format!(
                "Within {} of {}: {} % of the flights that flew.",
                Dimension::Length.format(settings.tolerance_m, units),
                Dimension::Length.format(settings.target_apogee_m, units),
                format_number(100.0 * share)
            ));
        }
        Some(lines.into_iter().map(|l| view! { <li>{l}</li> }).collect_view())
    };
    let histogram_of = move |apogee: bool| {
        move |area: &DrawingArea<Canvas2dBackend, Shift>, style: &ChartStyle| {
            let Some(r) = result.get() else { return Ok(()) };
            let settings = settings.get();
            let (spread, label, dimension) = if apogee {
                (Some(&r.apogee_m), "Apogee", Dimension::Length)
            } else {
                (r.flight_time_s.as_ref(), "Flight time", Dimension::Time)
            };
            let Some(spread) = spread else { return Ok(()) };
            let bins = bins_of(spread);
            let mut marks = vec![(spread.mean, "mean"), (spread.p5, "5 %"), (spread.p95, "95 %")];
            if apogee && settings.target_apogee_m > 0.0 {
                marks.push((settings.target_apogee_m, "target"));
            }
            let data = HistogramData { bins: &bins, label, dimension, marks };
            draw_histogram(area, &data, style).map_err(|e| e.to_string())
        }
    };
    let setting_boxes = move |settings_shown: &'static [Setting]| {
        settings_shown
            .iter()
            .map(|&setting| view! { <SettingBox setting=setting apogees=apogees running=running settings=settings /> })
            .collect_view()
    };
    let (uncertainties, run_settings) = SETTINGS.split_at(UNCERTAINTIES);
    let total = move || settings.with(|r| r.flights.max(1) as usize);
    let has_result = move || result.with(Option::is_some);
    let unfolded = Unfolded::new();
    let content = move || {
        view! {
            <p class="hint">"Each uncertainty is one standard deviation, in percent, of a normal spread cut at three; a thrust curve is scaled in thrust and stretched in time. The settings and the last result are kept with the rocket (saved, stored and shared); a change of the rocket clears the result."</p>
            <div class="tool-settings">{setting_boxes(uncertainties)}</div>
            <div class="tool-settings">{setting_boxes(run_settings)}</div>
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
                    <ToolCanvas test_id="dispersion-apogee" label="Histogram of the apogees" paint=histogram_of(true) />
                    <ToolCanvas test_id="dispersion-flight-time" label="Histogram of the flight times" paint=histogram_of(false) />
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
