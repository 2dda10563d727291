//! Taking the results away: the flight's CSV (the command line's, from the same code), one
//! picture of the summary, legend and charts, and the page printed.

use super::canvas_backend::Canvas2dBackend;
use super::chart_canvas::LARGE_TEXT_SCALE;
use super::files;
use super::state::AppState;
use crate::chart::{
    draw_report, report_height_css, ChartStyle, LineLook, ReportContent, ReportFlight,
};
use crate::compare::legend_name;
use crate::sim::simulate_scenario;
use crate::summary_rows::summary_rows;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea;
use wasm_bindgen::JsCast;

/// Width of the downloaded picture, CSS px (times the device's pixel ratio): a page of a lab
/// report at print resolution.
const PICTURE_WIDTH_CSS: f64 = 1000.0;

/// The current scenario's CSV, every sample kept as the command line keeps them (the page's
/// own flight keeps fewer, for drawing).
fn csv_text(state: AppState) -> Result<String, String> {
    let scenario = state.scenario.get_untracked();
    let flight = simulate_scenario(&scenario).map_err(|e| e.to_string())?;
    crate::csv::to_string(&flight, scenario.units)
}

/// The wind's velocity (east, north) where an anemometer measures it, 10 m up; `None` in
/// still air.
pub fn wind_at_anemometer(wind: &crate::sim::Wind) -> Option<[f64; 2]> {
    (!wind.is_calm()).then(|| wind.velocity_at(10.0))
}

/// The picture of the current and pinned flights as a PNG data URL.
fn picture(state: AppState) -> Result<String, String> {
    let shown = state.shown.get_untracked().ok_or("no flight to draw")?;
    let scenario = state.scenario.get_untracked();
    let units = scenario.units;
    let pinned = state.pinned.get_untracked();
    let names: Vec<String> =
        pinned.iter().map(|p| legend_name(&scenario, &p.scenario, units)).collect();
    let flights = pinned.iter().zip(&names).filter_map(|(p, name)| {
        let flight = p.flight.as_ref().ok()?;
        Some(ReportFlight { flight: &flight.flight, look: LineLook::Pinned(p.look), name })
    });
    let title = match scenario.name.as_str() {
        "" => "Rocket flight".to_string(),
        name => format!("Rocket flight: {name}"),
    };
    let content = ReportContent {
        title,
        figures: summary_rows(&shown.flight.summary, units)
            .into_iter()
            .map(|row| (row.label.to_string(), row.value))
            .collect(),
        current: ReportFlight {
            flight: &shown.flight,
            look: LineLook::Current,
            name: "Current flight",
        },
        pinned: flights.collect(),
        wind_m_s: wind_at_anemometer(&scenario.wind),
    };
    let window = web_sys::window().ok_or("no window")?;
    let pixel_ratio = window.device_pixel_ratio().clamp(1.0, 4.0);
    let text_scale = if state.large_text.get_untracked() { LARGE_TEXT_SCALE } else { 1.0 };
    let style = ChartStyle { pixel_ratio, units, text_scale };
    let document = window.document().ok_or("no document")?;
    let canvas: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .map_err(|_| "no canvas")?
        .dyn_into()
        .map_err(|_| "no canvas")?;
    canvas.set_width((PICTURE_WIDTH_CSS * pixel_ratio).round() as u32);
    canvas.set_height((report_height_css(&content) * pixel_ratio).round() as u32);
    let backend = Canvas2dBackend::new(canvas.clone()).ok_or("no 2D context")?;
    draw_report(&backend.into_drawing_area(), &content, &style).map_err(|e| e.to_string())?;
    canvas
        .to_data_url_with_type("image/png")
        .map_err(|_| "the browser refused the picture".to_string())
}

/// "Download CSV", "Download PNG" and "Print", with a line for what went wrong.
#[component]
pub fn ResultActions() -> impl IntoView {
    let state = expect_context::<AppState>();
    let status = RwSignal::new(String::new());
    let report = move |result: Result<(), String>| {
        status.set(result.err().map(|e| format!("Could not download: {e}")).unwrap_or_default())
    };
    let csv = move |_| {
        let mime = "text/csv;charset=utf-8";
        report(csv_text(state).and_then(|text| files::download("rocket-flight.csv", &text, mime)))
    };
    let png = move |_| {
        report(picture(state).and_then(|url| files::click_link(&url, "rocket-flight.png")))
    };
    let print = move |_| {
        if let Some(window) = web_sys::window() {
            let _ = window.print();
        }
    };
    let none = move || state.shown.with(Option::is_none);
    // The CSV is of the current inputs (every sample, simulated again): not while they fail.
    let failing = move || state.simulation.with(Result::is_err);
    view! {
        <button type="button" class="secondary" data-testid="download-csv" disabled=failing on:click=csv>"Download CSV"</button>
        <button type="button" class="secondary" data-testid="download-png" disabled=none on:click=png>"Download PNG"</button>
        <button type="button" class="secondary" data-testid="print" on:click=print>"Print"</button>
        <p class="status" data-testid="download-status" role="status">{status}</p>
    }
}
