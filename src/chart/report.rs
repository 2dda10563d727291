//! The whole result as one picture for a lab report: a title, the summary's figures, the
//! legend of the flights drawn, and the report's three charts under each other; for a flight
//! off the vertical its speed along the path on the velocity chart (in the legend too) and the
//! side and top views beside each other under the charts. Generic over the backend: a canvas
//! for "Download PNG" in the page, SVG in tests.

use super::draw::{draw_chart, line_css, ChartLine, ChartStyle, LineLook, INK};
use super::ground::{draw_side_view, draw_top_view, GroundFlight, TopMarks};
use super::series::{path_speed_points, thinned_points, Quantity};
use crate::sim::decimal::parse_f64;
use crate::sim::Flight;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// Heights in the picture, CSS px (times the style's pixel ratio and, for text, its scale).
const TITLE_PX: f64 = 30.0;
const FIGURE_ROW_PX: f64 = 22.0;
const LEGEND_ROW_PX: f64 = 26.0;
const CHART_PX: f64 = 300.0;
const PADDING_PX: f64 = 16.0;
/// Summary figures per row.
const FIGURE_COLUMNS: usize = 3;
/// Legend entries per row.
const LEGEND_COLUMNS: usize = 2;

/// One flight of the picture: its flight, how its line is drawn and its legend's name.
#[derive(Clone, Copy, Debug)]
pub struct ReportFlight<'a> {
    /// The flight.
    pub flight: &'a Flight,
    /// How its lines are drawn.
    pub look: LineLook,
    /// The legend's name for it.
    pub name: &'a str,
}

/// What the picture shows.
#[derive(Clone, Debug)]
pub struct ReportContent<'a> {
    /// The title ("Rocket flight: Estes Alpha III").
    pub title: String,
    /// The summary's (label, value) rows of the current flight.
    pub figures: Vec<(String, String)>,
    /// The current flight (its events are marked).
    pub current: ReportFlight<'a>,
    /// The pinned flights drawn beside it.
    pub pinned: Vec<ReportFlight<'a>>,
    /// The wind's velocity at the pad's height (east, north), m/s: the top view's arrow.
    pub wind_m_s: Option<[f64; 2]>,
}

/// The legend's name of the current flight's speed along its path.
const PATH_SPEED_NAME: &str = "Current flight: speed along the path";

impl ReportContent<'_> {
    /// The current flight's, then the pinned ones'.
    fn flights(&self) -> Vec<&ReportFlight<'_>> {
        std::iter::once(&self.current).chain(&self.pinned).collect()
    }

    /// Whether a flight drawn leaves the vertical: then the picture has the side and top views.
    fn has_views(&self) -> bool {
        self.flights().iter().any(|f| !f.flight.track.is_empty())
    }

    /// The legend's entries: each flight's, and the current one's speed along its path.
    fn legend(&self) -> Vec<ReportFlight<'_>> {
        let mut entries: Vec<ReportFlight> = self.flights().into_iter().copied().collect();
        if Quantity::Velocity.with_path_speed(self.current.flight) {
            let (flight, look) = (self.current.flight, LineLook::PathSpeed);
            entries.insert(1, ReportFlight { flight, look, name: PATH_SPEED_NAME });
        }
        entries
    }
}

/// The picture's height in CSS px (its width is the caller's): what the backend must be,
/// times the pixel ratio.
pub fn report_height_css(content: &ReportContent) -> f64 {
    let figure_rows = content.figures.len().div_ceil(FIGURE_COLUMNS) as f64;
    let legend_rows = content.legend().len().div_ceil(LEGEND_COLUMNS) as f64;
    let chart_rows = if content.has_views() { 4.0 } else { 3.0 };
    2.0 * PADDING_PX
        + TITLE_PX
        + figure_rows * FIGURE_ROW_PX
        + legend_rows * LEGEND_ROW_PX
        + chart_rows * CHART_PX
}

/// Draws the picture of `content` on `area` (sized by [`report_height_css`] times the pixel
/// ratio).
pub fn draw_report<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    content: &ReportContent,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let px = |css: f64| css * style.pixel_ratio;
    let text_px = |css: f64| px(css * style.text_scale);
    area.fill(&WHITE)?;
    let (width, _) = area.dim_in_pixel();
    let column = |count: usize| (f64::from(width) - 2.0 * px(PADDING_PX)) / count as f64;
    let ink = INK;
    let title_font = (FontFamily::SansSerif, text_px(20.0)).into_font().color(&ink);
    let at = |x: f64, y: f64| (x.round() as i32, y.round() as i32);
    let mut y = px(PADDING_PX);
    area.draw(&Text::new(content.title.clone(), at(px(PADDING_PX), y), title_font))?;
    y += px(TITLE_PX);
    let figure_font = (FontFamily::SansSerif, text_px(13.0)).into_font().color(&ink);
    for (i, (label, value)) in content.figures.iter().enumerate() {
        let x = px(PADDING_PX) + (i % FIGURE_COLUMNS) as f64 * column(FIGURE_COLUMNS);
        let row_y = y + (i / FIGURE_COLUMNS) as f64 * px(FIGURE_ROW_PX);
        let text = format!("{label}: {}", value.replace('\u{a0}', " "));
        area.draw(&Text::new(text, at(x, row_y), figure_font.clone()))?;
    }
    y += content.figures.len().div_ceil(FIGURE_COLUMNS) as f64 * px(FIGURE_ROW_PX);
    let legend = content.legend();
    for (i, flight) in legend.iter().enumerate() {
        let x = px(PADDING_PX) + (i % LEGEND_COLUMNS) as f64 * column(LEGEND_COLUMNS);
        let row_y = y + (i / LEGEND_COLUMNS) as f64 * px(LEGEND_ROW_PX);
        draw_legend_entry(area, flight, at(x, row_y + px(8.0)), style)?;
    }
    y += legend.len().div_ceil(LEGEND_COLUMNS) as f64 * px(LEGEND_ROW_PX);
    let (_, charts) = area.split_vertically(y.round() as u32);
    let rows = if content.has_views() { 4 } else { 3 };
    let areas = charts.split_evenly((rows, 1));
    for (quantity, chart_area) in Quantity::REPORT.into_iter().zip(&areas) {
        draw_report_chart(chart_area, content, quantity, style)?;
    }
    if let Some(views) = areas.get(3) {
        draw_views(views, content, style)?;
    }
    Ok(())
}

/// One of the report's charts: every flight's line of `quantity`, the current flight's speed
/// along its path on the velocity chart.
fn draw_report_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    content: &ReportContent,
    quantity: Quantity,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let max_points = 2 * area.dim_in_pixel().0 as usize;
    let flights = content.flights();
    let points: Vec<Vec<(f64, f64)>> =
        flights.iter().map(|f| thinned_points(f.flight, quantity, max_points)).collect();
    let mut lines: Vec<ChartLine> =
        points.iter().zip(&flights).map(|(points, f)| ChartLine { points, look: f.look }).collect();
    let path_speed = path_speed_points(content.current.flight, quantity, max_points);
    if let Some(points) = &path_speed {
        lines.push(ChartLine { points, look: LineLook::PathSpeed });
    }
    draw_chart(area, content.current.flight, &lines, quantity, style)?;
    Ok(())
}

/// The side view and the top view beside each other.
fn draw_views<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    content: &ReportContent,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let flights: Vec<GroundFlight> =
        content.flights().iter().map(|f| GroundFlight { flight: f.flight, look: f.look }).collect();
    let (side, top) = area.split_horizontally(area.dim_in_pixel().0 / 2);
    draw_side_view(&side, &flights, style)?;
    let marks = TopMarks { wind_m_s: content.wind_m_s, ..TopMarks::default() };
    draw_top_view(&top, &flights, &marks, style)?;
    Ok(())
}

/// A legend entry: a short line in the flight's colour and dashes, then its name.
fn draw_legend_entry<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    flight: &ReportFlight,
    (x, y): (i32, i32),
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let px = |css: f64| (css * style.pixel_ratio).round() as i32;
    let (hex, dash) = line_css(flight.look);
    let channel = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).unwrap_or(0);
    let color = RGBColor(channel(1), channel(3), channel(5));
    let stroke = color.stroke_width(px(3.0).max(1) as u32);
    let segment = [(x, y), (x + px(36.0), y)];
    let dashes: Vec<i32> = dash.split(' ').filter_map(parse_f64).map(px).collect();
    match dashes[..] {
        [on, off] => area.draw(&DashedPathElement::new(
            segment,
            on.max(1) as u32,
            off.max(1) as u32,
            stroke,
        ))?,
        _ => area.draw(&PathElement::new(segment, stroke))?,
    }
    let font = (FontFamily::SansSerif, (13.0 * style.text_scale * style.pixel_ratio))
        .into_font()
        .color(&BLACK);
    area.draw(&Text::new(flight.name.to_string(), (x + px(44.0), y - px(8.0)), font))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    #[test]
    fn the_picture_holds_title_figures_legend_and_three_charts() {
        let current = simulate(&Inputs::default()).unwrap();
        let pinned = simulate(&Inputs { thrust_n: 15_000.0, ..Inputs::default() }).unwrap();
        let content = ReportContent {
            title: "Rocket flight".into(),
            figures: vec![
                ("Apogee".into(), "40 070 m".into()),
                ("Flight time".into(), "291.8\u{a0}s".into()),
            ],
            current: ReportFlight {
                flight: &current,
                look: LineLook::Current,
                name: "Current flight",
            },
            pinned: vec![ReportFlight {
                flight: &pinned,
                look: LineLook::Pinned(0),
                name: "Thrust 15 000 N",
            }],
            wind_m_s: None,
        };
        let height = report_height_css(&content);
        assert_eq!(height, 32.0 + 30.0 + 22.0 + 26.0 + 900.0);
        let mut svg = String::new();
        {
            let backend = SVGBackend::with_string(&mut svg, (900, height as u32));
            draw_report(&backend.into_drawing_area(), &content, &ChartStyle::default()).unwrap();
        }
        for text in [
            "Rocket flight",
            "Apogee: 40 070 m",
            "Flight time: 291.8 s",
            "Current flight",
            "Thrust 15 000 N",
        ] {
            assert!(svg.contains(text), "no {text:?}");
        }
        for quantity in Quantity::REPORT {
            assert!(
                svg.contains(&quantity.heading(crate::sim::Units::Si)),
                "no {quantity:?} chart"
            );
        }
        assert!(!svg.contains("East of the pad") && !svg.contains(PATH_SPEED_NAME), "vertical");
    }

    #[test]
    fn a_flight_off_the_vertical_adds_its_speed_along_the_path_and_the_two_views() {
        let tilted = crate::chart::series::tests::tilted_launch();
        let content = ReportContent {
            title: "Rocket flight".into(),
            figures: vec![("Landing point".into(), "1 km".into())],
            current: ReportFlight { flight: &tilted, look: LineLook::Current, name: "Current" },
            pinned: Vec::new(),
            wind_m_s: Some([3.0, 0.0]),
        };
        // Two legend entries in one row; a fourth row of charts: the views.
        assert_eq!(report_height_css(&content), 32.0 + 30.0 + 22.0 + 26.0 + 1200.0);
        let mut svg = String::new();
        {
            let backend = SVGBackend::with_string(&mut svg, (1000, 1310));
            draw_report(&backend.into_drawing_area(), &content, &ChartStyle::default()).unwrap();
        }
        let speed_color = line_css(LineLook::PathSpeed).0.to_uppercase();
        for text in [
            PATH_SPEED_NAME,
            "Velocity and speed (m/s)",
            "Distance from the pad",
            "East of the pad",
            &speed_color,
        ] {
            assert!(svg.contains(text), "no {text:?}");
        }
    }
}
