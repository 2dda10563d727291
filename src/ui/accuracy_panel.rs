//! "Is the time step small enough?": the chosen method's apogee error against a converged
//! reference, and the error of Euler and RK4 against the step on log–log axes. Computed only
//! while open, and only once the inputs have stopped changing for a moment.

use super::canvas_backend::Canvas2dBackend;
use super::clock::now_ms;
use super::settled::settled_scenario;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use super::unfolded::Unfolded;
use crate::analysis::accuracy::{
    error_curve_until, observed_order, step_error, StepError, CURVE_STEPS_S, REFERENCE_TOLERANCE,
};
use crate::chart::{draw_error_curves, ChartStyle, ErrorCurves};
use crate::sim::{format_number, format_significant, Integrator, Scenario, Units};
use crate::units::Dimension;
use leptos::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;
use std::time::Duration;

/// What the panel shows for one scenario.
#[derive(Clone, Debug, PartialEq)]
struct Accuracy {
    /// The chosen method and step, and its error.
    error: StepError,
    /// The chosen method.
    method: Integrator,
    /// Its step (or Dormand–Prince's output interval), s.
    dt_s: f64,
    /// Euler's and RK4's (step, error) points that flew with a positive error.
    euler: Vec<(f64, f64)>,
    rk4: Vec<(f64, f64)>,
    /// Their observed orders.
    orders: (Option<f64>, Option<f64>),
}

/// Most time the curves may take, ms: a pause the reader notices but does not mind, once the
/// inputs have settled (a costly rocket gets the largest, cheapest steps only).
const CURVES_BUDGET_MS: f64 = 150.0;

fn measure(scenario: &Scenario) -> Result<Accuracy, String> {
    let error = step_error(scenario)?;
    if error.reference_apogee_m == 0.0 {
        return Err("the rocket does not lift off: every method gives the same".into());
    }
    let reference = error.reference_apogee_m;
    let deadline = now_ms() + CURVES_BUDGET_MS;
    let curve = |method| {
        error_curve_until(scenario, method, &CURVE_STEPS_S, reference, || now_ms() > deadline)
    };
    let (euler, rk4) = (curve(Integrator::Euler), curve(Integrator::Rk4));
    let orders = (observed_order(&euler, reference), observed_order(&rk4, reference));
    let flown =
        |c: Vec<(f64, Option<f64>)>| c.into_iter().filter_map(|(dt, e)| Some((dt, e?))).collect();
    Ok(Accuracy {
        error,
        method: scenario.integrator.method,
        dt_s: scenario.integrator.dt_s,
        euler: flown(euler),
        rk4: flown(rk4),
        orders,
    })
}

/// "Apogee off by 6.6 m (0.016 %)".
fn verdict(a: &Accuracy, units: Units) -> String {
    let off = Dimension::Length.format(a.error.error_m().abs(), units);
    let percent = format_significant(100.0 * a.error.relative().abs(), 2);
    let setting = match a.method {
        Integrator::Dopri5 => {
            format!("Dormand–Prince at its tolerances, output every {} s", format_number(a.dt_s))
        }
        method => format!("{} at a time step of {} s", method.label(), format_number(a.dt_s)),
    };
    format!("{setting}: apogee off by {off} ({percent} %) against a converged reference (Dormand–Prince at tolerance {}).", format_number(REFERENCE_TOLERANCE))
}

/// The folded area.
#[component]
pub fn AccuracyPanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    let open = RwSignal::new(false);
    let settled = settled_scenario(state.flight_inputs, open.into(), Duration::from_millis(200));
    let result = Memo::new(move |_| settled.with(|s| s.as_ref().map(measure)));
    let text = move || match result.get() {
        None => "Measuring…".to_string(),
        Some(Err(error)) => format!("Cannot measure: {error}"),
        Some(Ok(a)) => verdict(&a, state.units.get()),
    };
    let orders = move || {
        match result.get() {
        Some(Ok(Accuracy { orders: (Some(p1), Some(p4)), .. })) => format!(
            "Measured slopes: Euler {}, RK4 {} (their orders are 1 and 4: halve the step and Euler's error halves, RK4's falls sixteenfold).",
            format_significant(p1, 2),
            format_significant(p4, 2)
        ),
        _ => String::new(),
    }
    };
    let paint = move |area: &DrawingArea<Canvas2dBackend, Shift>, style: &ChartStyle| {
        let Some(Ok(a)) = result.get() else { return Ok(()) };
        let current = (a.method != Integrator::Dopri5).then(|| (a.dt_s, a.error.error_m().abs()));
        let curves = ErrorCurves { euler: &a.euler, rk4: &a.rk4, current };
        draw_error_curves(area, &curves, style).map_err(|e| e.to_string())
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
