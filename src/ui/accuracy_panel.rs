//! "Is the time step small enough?": the chosen method's apogee error against a converged
//! reference, and the error of Euler and RK4 against the step on log–log axes. Computed only
//! while open, and only once the inputs have stopped changing for a moment. What it measures
//! and says is [`crate::page::accuracy`].

use super::canvas_backend::Canvas2dBackend;
use super::clock::now_ms;
use super::settled::settled_scenario;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use super::unfolded::Unfolded;
use crate::chart::{draw_error_curves, ChartStyle, ErrorCurves};
use crate::page::accuracy::{measure, orders, unmeasured, verdict};
use crate::sim::Integrator;
use leptos::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;
use std::time::Duration;

/// The folded area.
#[component]
pub fn AccuracyPanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    let open = RwSignal::new(false);
    let settled = settled_scenario(state.flight_inputs, open.into(), Duration::from_millis(200));
    let result = Memo::new(move |_| settled.with(|s| s.as_ref().map(|s| measure(s, now_ms))));
    let text = move || {
        result.with(|r| match r {
            None => "Measuring…".to_string(),
            Some(Err(why)) => {
                let last = state.last_changed.get();
                state.scenario.with_untracked(|s| unmeasured(why, last, s))
            }
            Some(Ok(a)) => verdict(a, state.units.get()),
        })
    };
    let orders = move || {
        result
            .with(|r| r.as_ref().and_then(|r| r.as_ref().ok()).and_then(orders))
            .unwrap_or_default()
    };
    let paint = move |area: &DrawingArea<Canvas2dBackend, Shift>, style: &ChartStyle| {
        result.with(|r| {
            let Some(Ok(a)) = r else { return Ok(()) };
            let current =
                (a.method != Integrator::Dopri5).then(|| (a.dt_s, a.error.error_m().abs()));
            let curves = ErrorCurves { euler: &a.euler, rk4: &a.rk4, current };
            draw_error_curves(area, &curves, style).map_err(|e| e.to_string())
        })
    };
    let label =
        Signal::derive(move || format!("Apogee error against time step, log–log. {}", orders()));
    let unfolded = Unfolded::new();
    let content = move || {
        view! {
            <p class="verdict" data-testid="accuracy-verdict" aria-live="polite">{text}</p>
            <Show when=move || open.get()>
                <ToolCanvas test_id="accuracy-chart" label=label paint=paint />
            </Show>
            <p class="hint" data-testid="accuracy-orders">{orders}</p>
        }
    };
    view! {
        <details class="tool accuracy-tool" data-testid="accuracy-tool" on:toggle=move |ev| open.set(unfolded.toggled(&ev, content))>
            <summary>"Is the time step small enough?"</summary>
        </details>
    }
}
