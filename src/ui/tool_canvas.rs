//! A canvas for a teaching tool's chart: sized like the flight's charts, redrawn whenever what
//! its painter reads changes (the painter runs inside an effect, so it tracks its signals).

use super::canvas::{mark_drawn, sized_backend};
use super::canvas_backend::Canvas2dBackend;
use super::chart_canvas::LARGE_TEXT_SCALE;
use super::resize::observe_size;
use super::state::AppState;
use crate::chart::{text_scale_for_width, ChartStyle};
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, IntoDrawingArea};
use std::sync::Arc;

/// What draws a tool's chart; what it reads is tracked.
type Painter = Arc<
    dyn Fn(&DrawingArea<Canvas2dBackend, Shift>, &ChartStyle) -> Result<(), String> + Send + Sync,
>;

/// A canvas painted by `paint`, described by `label` to screen readers.
#[component]
pub fn ToolCanvas<F>(
    /// Test id.
    test_id: &'static str,
    /// What it shows, in words.
    #[prop(into)]
    label: Signal<String>,
    /// Draws the chart; what it reads is tracked.
    paint: F,
) -> impl IntoView
where
    F: Fn(&DrawingArea<Canvas2dBackend, Shift>, &ChartStyle) -> Result<(), String>
        + Send
        + Sync
        + 'static,
{
    // One canvas's code for every tool: compiled once for each painter, it cost the bundle
    // kilobytes.
    painted_canvas(test_id, label, Arc::new(paint))
}

fn painted_canvas(test_id: &'static str, label: Signal<String>, paint: Painter) -> impl IntoView {
    let state = expect_context::<AppState>();
    let canvas_ref = NodeRef::<Canvas>::new();
    let size = observe_size(canvas_ref);
    let error = RwSignal::new(None::<String>);
    Effect::new(move |_| {
        let (Some(canvas), Some(size)) = (canvas_ref.get(), size.get()) else { return };
        if size.width == 0.0 {
            return;
        }
        let large = if state.large_text.get() { LARGE_TEXT_SCALE } else { 1.0 };
        let drawn = sized_backend(&canvas, size).and_then(|(backend, pixel_ratio)| {
            let text_scale = large * text_scale_for_width(size.width);
            let style = ChartStyle { pixel_ratio, units: state.units.get(), text_scale };
            paint(&backend.into_drawing_area(), &style)
        });
        error.set(drawn.err());
        mark_drawn(&canvas);
    });
    view! {
        <canvas node_ref=canvas_ref class="tool-canvas" data-testid=test_id role="img" aria-label=move || label.get()></canvas>
        <p class="field-error" hidden=move || error.get().is_none()>{error}</p>
    }
}
