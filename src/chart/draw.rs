//! Drawing one chart with plotters, generic over the backend.

use super::markers::{label_places, markers, LabelPlace, Marker, MarkerKind};
use super::series::Quantity;
use crate::sim::{format_number, EventKind, Flight};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

/// Sizes and density of a chart drawing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChartStyle {
    /// Device pixels per CSS pixel (`window.devicePixelRatio`): text and lines scale with it.
    pub pixel_ratio: f64,
}

impl Default for ChartStyle {
    fn default() -> Self {
        ChartStyle { pixel_ratio: 1.0 }
    }
}

const LINE_COLOR: RGBColor = RGBColor(29, 78, 216);
const BURNOUT_COLOR: RGBColor = RGBColor(194, 65, 12);
const APOGEE_COLOR: RGBColor = RGBColor(21, 128, 61);
const STAGING_COLOR: RGBColor = RGBColor(126, 34, 206);
const RECOVERY_COLOR: RGBColor = RGBColor(15, 118, 110);
const MAX_Q_COLOR: RGBColor = RGBColor(190, 18, 60);
const GROUND_COLOR: RGBColor = RGBColor(71, 85, 105);
/// Marker labels' font size, CSS px, and the width of one character in it (about 0.6 em).
const MARKER_FONT_PX: f64 = 12.0;
const MARKER_CHAR_PX: f64 = 0.6 * MARKER_FONT_PX;
/// Left and right margins and the value axis's label area, CSS px.
const MARGIN_PX: f64 = 8.0;
const MARGIN_RIGHT_PX: f64 = 16.0;
const Y_LABEL_AREA_PX: f64 = 74.0;
const GRID_COLOR: RGBColor = RGBColor(226, 232, 240);
const AXIS_COLOR: RGBColor = RGBColor(71, 85, 105);
const FONT: &str = "sans-serif";

/// Draws `quantity` of `flight` against time on `area`: axes titled with their units, grid,
/// the line through `points` (the quantity's, thinned: see [`super::thinned_points`]), and a
/// dashed marker at every event and at maximum dynamic pressure ([`markers`]), labelled in rows
/// that do not overlap. Returns the labels of the markers drawn, in time order.
pub fn draw_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    flight: &Flight,
    points: &[(f64, f64)],
    quantity: Quantity,
    style: &ChartStyle,
) -> Result<Vec<String>, DrawingAreaErrorKind<DB::ErrorType>> {
    let px = |css: f64| (css * style.pixel_ratio).round().max(1.0);
    area.fill(&WHITE)?;
    let (x_range, y_range) = ranges(points);
    let title = format!("{} ({})", quantity.title(), quantity.unit());
    // The page shows the chart's title above the canvas; the value axis carries it too, so
    // the canvas spends its height on the plot.
    let mut chart = ChartBuilder::on(area)
        .margin(px(MARGIN_PX) as i32)
        .margin_right(px(MARGIN_RIGHT_PX) as i32)
        .x_label_area_size(px(36.0) as i32)
        .y_label_area_size(px(Y_LABEL_AREA_PX) as i32)
        .build_cartesian_2d(x_range.clone(), y_range.clone())?;
    let label_font = (FONT, px(13.0)).into_font().color(&AXIS_COLOR);
    chart
        .configure_mesh()
        .light_line_style(GRID_COLOR)
        .bold_line_style(GRID_COLOR.mix(0.9))
        .axis_style(AXIS_COLOR)
        .x_desc("Time (s)")
        .y_desc(title)
        .label_style(label_font.clone())
        .axis_desc_style(label_font)
        .x_label_formatter(&|t| format_number(*t))
        .y_label_formatter(&|v| format_number(*v))
        .x_labels(8)
        .y_labels(6)
        .draw()?;
    if y_range.start < 0.0 && y_range.end > 0.0 {
        let zero = [(x_range.start, 0.0), (x_range.end, 0.0)];
        chart.draw_series(LineSeries::new(zero, AXIS_COLOR.stroke_width(px(1.0) as u32)))?;
    }
    let line = LINE_COLOR.stroke_width(px(2.0) as u32);
    chart.draw_series(LineSeries::new(points.iter().copied(), line))?;
    let marked = markers(flight);
    let plot_px =
        f64::from(area.dim_in_pixel().0) - px(MARGIN_PX + MARGIN_RIGHT_PX + Y_LABEL_AREA_PX);
    let time_per_char_s = px(MARKER_CHAR_PX) / plot_px.max(1.0) * (x_range.end - x_range.start);
    let places = label_places(&marked, time_per_char_s, x_range.end);
    for (marker, place) in marked.iter().zip(places) {
        draw_marker(&mut chart, marker, place, &y_range, &px)?;
    }
    area.present()?;
    Ok(marked.into_iter().map(|m| m.label).collect())
}

/// The colour of a marker: burnouts orange, staging purple, apogee green, recovery teal,
/// max Q red, the ground grey.
fn marker_color(kind: MarkerKind) -> RGBColor {
    match kind {
        MarkerKind::Event(EventKind::Burnout) => BURNOUT_COLOR,
        MarkerKind::Event(EventKind::Separation | EventKind::Ignition) => STAGING_COLOR,
        MarkerKind::Event(EventKind::Apogee) => APOGEE_COLOR,
        MarkerKind::Event(EventKind::Deployment) => RECOVERY_COLOR,
        MarkerKind::Event(EventKind::Liftoff | EventKind::Landing) => GROUND_COLOR,
        MarkerKind::MaxQ => MAX_Q_COLOR,
    }
}

fn draw_marker<DB: DrawingBackend>(
    chart: &mut ChartContext<
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    marker: &Marker,
    place: LabelPlace,
    y_range: &Range<f64>,
    px: &impl Fn(f64) -> f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let color = marker_color(marker.kind);
    let style = color.stroke_width(px(1.5) as u32);
    let dashes = dashed_vertical(marker.t_s, y_range, 24);
    chart.draw_series(dashes.into_iter().map(|segment| PathElement::new(segment, style)))?;
    let font = (FONT, px(MARKER_FONT_PX)).into_font().color(&color);
    let row_height = 0.09 * (y_range.end - y_range.start);
    let top = y_range.end - 0.01 * (y_range.end - y_range.start) - place.row as f64 * row_height;
    chart.draw_series(std::iter::once(Text::new(
        format!(" {}", marker.label),
        (place.start_s, top),
        font,
    )))?;
    Ok(())
}

/// Segments of a dashed vertical line at `t_s` across `y_range`.
fn dashed_vertical(t_s: f64, y_range: &Range<f64>, dashes: usize) -> Vec<Vec<(f64, f64)>> {
    let span = (y_range.end - y_range.start) / (2 * dashes) as f64;
    (0..dashes)
        .map(|i| {
            let y0 = y_range.start + (2 * i) as f64 * span;
            vec![(t_s, y0), (t_s, y0 + span)]
        })
        .collect()
}

/// Axis ranges that hold every point with a little headroom, never empty.
fn ranges(points: &[(f64, f64)]) -> (Range<f64>, Range<f64>) {
    let fold = |pick: fn(&(f64, f64)) -> f64| {
        points
            .iter()
            .map(pick)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
    };
    let (t_min, t_max) = fold(|p| p.0);
    let (y_min, y_max) = fold(|p| p.1);
    let t_range = padded(t_min, t_max, 0.0);
    let y_range = padded(y_min.min(0.0), y_max.max(0.0), 0.05);
    (t_range, y_range)
}

/// `lo..hi` widened by `pad` of its span on each side (to a unit span if it is empty).
fn padded(lo: f64, hi: f64, pad: f64) -> Range<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        let centre = if lo.is_finite() { lo } else { 0.0 };
        return centre - 0.5..centre + 1.0;
    }
    let margin = pad * (hi - lo);
    lo - margin..hi + margin
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chart::thinned_points;
    use crate::sim::{simulate, Inputs};

    fn svg_of(flight: &Flight, quantity: Quantity) -> String {
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
            let points = thinned_points(flight, quantity, 2000);
            draw_chart(&area, flight, &points, quantity, &ChartStyle::default()).unwrap();
        }
        svg
    }

    #[test]
    fn draws_titles_units_and_markers() {
        let flight = simulate(&Inputs::default()).unwrap();
        for quantity in Quantity::ALL {
            let svg = svg_of(&flight, quantity);
            assert!(
                svg.contains(&format!("{} ({})", quantity.title(), quantity.unit())),
                "{quantity:?}"
            );
            assert!(svg.contains("Time (s)"));
            assert!(svg.contains("Burnout") && svg.contains("Apogee"));
            assert!(svg.contains("<polyline"), "no line drawn for {quantity:?}");
        }
    }

    #[test]
    fn different_flights_draw_differently() {
        let base = simulate(&Inputs::default()).unwrap();
        let heavier = simulate(&Inputs { initial_mass_kg: 1200.0, ..Inputs::default() }).unwrap();
        assert_ne!(svg_of(&base, Quantity::Velocity), svg_of(&heavier, Quantity::Velocity));
    }

    #[test]
    fn a_rocket_that_stays_on_the_pad_still_draws() {
        let flight = simulate(&Inputs { thrust_n: 100.0, ..Inputs::default() }).unwrap();
        let svg = svg_of(&flight, Quantity::Altitude);
        assert!(svg.contains("Altitude (m)"));
        assert!(!svg.contains("Apogee"));
    }

    #[test]
    fn ranges_are_never_empty() {
        let (t, y) = ranges(&[(0.0, 0.0)]);
        assert!(t.end > t.start && y.end > y.start);
        let (t, y) = ranges(&[]);
        assert!(t.end > t.start && y.end > y.start);
    }
}
