//! Drawing a chart on a `<canvas>`: HiDPI sizing, the plotters backend on it, and the
//! attributes that tests and benchmarks read.

use super::canvas_backend::Canvas2dBackend;
use super::clock::now_ms;
use crate::chart::{
    draw_chart, path_speed_points, text_scale_for_width, thinned_pairs, thinned_points, ChartLine,
    ChartStyle, LineLook, PlotFrame, Quantity,
};
use crate::page::pinned::{PinnedFlight, SharedFlight};
use crate::sim::report_algorithm::{ReportRun, ReportSample};
use crate::sim::Units;
use plotters::prelude::IntoDrawingArea;
use web_sys::HtmlCanvasElement;

/// Points per device pixel of a chart's width: one min–max column (first, lowest, highest
/// and last sample, so up to four points) per two pixels, which draws every peak and jump
/// as the full line would, for about 1 700 points on a projector-wide chart.
const POINTS_PER_PIXEL: usize = 2;

/// A box's size in CSS pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CssSize {
    /// Width, CSS px.
    pub width: f64,
    /// Height, CSS px.
    pub height: f64,
}

/// What a chart is drawn with besides its flight: the pinned flights, units and text size.
#[derive(Clone, Copy)]
pub struct Overlay<'a> {
    /// The pinned flights (those that do not fly are left out).
    pub pinned: &'a [PinnedFlight],
    /// The units shown.
    pub units: Units,
    /// Text size relative to normal.
    pub text_scale: f64,
    /// What the report's program computes, to draw beside the flight.
    pub report: Option<&'a ReportRun>,
}

/// The report's run as (time, value) points of `quantity`, if it has that quantity (its
/// program computed altitude, velocity and acceleration only).
fn report_points(run: &ReportRun, quantity: Quantity) -> Option<Vec<(f64, f64)>> {
    let value: fn(&ReportSample) -> f64 = match quantity {
        Quantity::Altitude => |s| s.altitude_m,
        Quantity::Velocity => |s| s.velocity_m_s,
        Quantity::Acceleration => |s| s.acceleration_m_s2,
        Quantity::Mach | Quantity::DynamicPressure => return None,
    };
    Some(run.samples.iter().map(|s| (s.t_s, value(s))).collect())
}

/// Draws `quantity` of `flight` and of each pinned flight of `overlay` on `canvas`, sized to its CSS box `size` times the device
/// pixel ratio so that lines and text stay sharp (the backend draws in canvas pixels and does
/// not scale by itself), with the line thinned to the canvas's width. Afterwards `data-render-count` is incremented, `data-rendered-at` holds
/// `performance.now()` and `data-simulate-ms` the core's time for this flight, for the browser
/// tests and the input-to-redraw benchmark.
pub fn draw_on_canvas(
    canvas: &HtmlCanvasElement,
    flight: &SharedFlight,
    quantity: Quantity,
    size: CssSize,
    overlay: Overlay,
) -> Result<PlotFrame, String> {
    let (backend, pixel_ratio) = sized_backend(canvas, size)?;
    let (css_width, width) = (size.width.max(200.0), canvas.width());
    let text_scale = overlay.text_scale * text_scale_for_width(css_width);
    let style = ChartStyle { pixel_ratio, units: overlay.units, text_scale };
    let area = backend.into_drawing_area();
    let max_points = POINTS_PER_PIXEL * width as usize;
    let flying = overlay.pinned.iter().filter_map(|p| Some((p.look, p.flight.as_ref().ok()?)));
    let pinned: Vec<(usize, Vec<(f64, f64)>)> =
        flying.map(|(i, f)| (i, thinned_points(&f.flight, quantity, max_points))).collect();
    let current = thinned_points(&flight.flight, quantity, max_points);
    let report = overlay
        .report
        .and_then(|run| report_points(run, quantity))
        .map(|points| thinned_pairs(&points, max_points));
    let mut lines: Vec<ChartLine> =
        pinned.iter().map(|(i, points)| ChartLine { points, look: LineLook::Pinned(*i) }).collect();
    if let Some(points) = &report {
        lines.push(ChartLine { points, look: LineLook::Report });
    }
    let path_speed = path_speed_points(&flight.flight, quantity, max_points);
    if let Some(points) = &path_speed {
        lines.push(ChartLine { points, look: LineLook::PathSpeed });
    }
    lines.push(ChartLine { points: &current, look: LineLook::Current });
    let drawn =
        draw_chart(&area, &flight.flight, &lines, quantity, &style).map_err(|e| e.to_string())?;
    let _ = canvas.set_attribute("data-markers", &drawn.labels.join(","));
    let _ = canvas.set_attribute("data-lines", &lines.len().to_string());
    let _ = canvas.set_attribute("data-label-px", &drawn.label_font_px.to_string());
    mark_rendered(canvas, flight.simulate_ms);
    // The frame in CSS pixels, where pointer events are.
    let css = |device_px: f64| device_px / pixel_ratio;
    let frame = drawn.frame;
    Ok(PlotFrame {
        left_px: css(frame.left_px),
        right_px: css(frame.right_px),
        top_px: css(frame.top_px),
        bottom_px: css(frame.bottom_px),
        ..frame
    })
}

/// A plotters backend on `canvas`, its bitmap sized to its CSS box `size` (at least 200×150)
/// times the device pixel ratio, and that ratio.
pub fn sized_backend(
    canvas: &HtmlCanvasElement,
    size: CssSize,
) -> Result<(Canvas2dBackend, f64), String> {
    let window = web_sys::window().ok_or("no window")?;
    let pixel_ratio = window.device_pixel_ratio().clamp(1.0, 4.0);
    let (css_width, css_height) = (size.width.max(200.0), size.height.max(150.0));
    let (width, height) =
        ((css_width * pixel_ratio).round() as u32, (css_height * pixel_ratio).round() as u32);
    if canvas.width() != width || canvas.height() != height {
        canvas.set_width(width);
        canvas.set_height(height);
    }
    let backend = Canvas2dBackend::new(canvas.clone()).ok_or("no 2D context")?;
    Ok((backend, pixel_ratio))
}

/// Counts a drawing of `canvas` in `data-render-count` and its time in `data-rendered-at`.
pub fn mark_drawn(canvas: &HtmlCanvasElement) {
    let count: u64 =
        canvas.get_attribute("data-render-count").and_then(|text| text.parse().ok()).unwrap_or(0);
    let _ = canvas.set_attribute("data-render-count", &(count + 1).to_string());
    let _ = canvas.set_attribute("data-rendered-at", &now_ms().to_string());
}

/// As [`mark_drawn`], with the core's time for the flight drawn in `data-simulate-ms`.
fn mark_rendered(canvas: &HtmlCanvasElement, simulate_ms: f64) {
    mark_drawn(canvas);
    let _ = canvas.set_attribute("data-simulate-ms", &simulate_ms.to_string());
}
