//! Drawing one chart with plotters, generic over the backend.

use super::labels::{place_labels, LabelSpace};
use super::markers::{markers, MarkerKind};
use super::series::Quantity;
use crate::sim::{format_number, EventKind, Flight, Units, MAX_PINNED};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

/// Sizes, density and units of a chart drawing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChartStyle {
    /// Device pixels per CSS pixel (`window.devicePixelRatio`): text and lines scale with it.
    pub pixel_ratio: f64,
    /// The units the value axis is shown in (the points are SI).
    pub units: Units,
    /// Text size relative to normal (1; larger for the back row of a classroom).
    pub text_scale: f64,
}

impl Default for ChartStyle {
    fn default() -> Self {
        ChartStyle { pixel_ratio: 1.0, units: Units::Si, text_scale: 1.0 }
    }
}

/// How a line is drawn: the current flight solid, each pinned flight in its own colour and
/// dash pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineLook {
    /// The current flight.
    Current,
    /// Pinned flight `index` (from 0).
    Pinned(usize),
    /// What the original report's program computes for the same inputs.
    Report,
    /// The current flight's speed along its path, beside its vertical velocity (a flight off
    /// the vertical).
    PathSpeed,
}

/// One line of a chart: SI points (thinned: see [`super::thinned_points`]) and its look.
#[derive(Clone, Copy, Debug)]
pub struct ChartLine<'a> {
    /// (time s, value SI) points in time order.
    pub points: &'a [(f64, f64)],
    /// How it is drawn.
    pub look: LineLook,
}

/// Where a chart's plot lies on its drawing, in the backend's pixels, and the times at its
/// left and right edges: what a crosshair needs to turn a pointer position into a time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlotFrame {
    /// Left edge of the plot, px.
    pub left_px: f64,
    /// Right edge of the plot, px.
    pub right_px: f64,
    /// Top edge of the plot, px.
    pub top_px: f64,
    /// Bottom edge of the plot, px.
    pub bottom_px: f64,
    /// Time at the left edge, s.
    pub t_start_s: f64,
    /// Time at the right edge, s.
    pub t_end_s: f64,
}

impl PlotFrame {
    /// The time at horizontal position `x_px`, held to the plot's ends.
    pub fn time_at(&self, x_px: f64) -> f64 {
        let width = (self.right_px - self.left_px).max(1.0);
        let fraction = ((x_px - self.left_px) / width).clamp(0.0, 1.0);
        self.t_start_s + fraction * (self.t_end_s - self.t_start_s)
    }

    /// The horizontal position of time `t_s`, px.
    pub fn x_of(&self, t_s: f64) -> f64 {
        let span = self.t_end_s - self.t_start_s;
        let fraction = if span > 0.0 { (t_s - self.t_start_s) / span } else { 0.0 };
        self.left_px + fraction * (self.right_px - self.left_px)
    }
}

/// What [`draw_chart`] drew: the markers' labels in time order, the plot's frame and the
/// size of its axis labels.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawn {
    /// The labels of the markers drawn, in time order.
    pub labels: Vec<String>,
    /// Where the plot is.
    pub frame: PlotFrame,
    /// The axis labels' font size, CSS px.
    pub label_font_px: f64,
}

/// Chart widths (CSS px) at which text starts to grow, and by how much at most: a chart
/// twice as wide as a laptop's is seen from twice as far (a projector's back row), so its
/// text grows with it, from 13 px at 700 px to 18 px from 980 px.
const TEXT_GROWS_FROM_PX: f64 = 700.0;
const MAX_WIDTH_TEXT_SCALE: f64 = 1.4;

/// How much larger than normal a chart `css_width` wide draws its text.
pub fn text_scale_for_width(css_width: f64) -> f64 {
    (css_width / TEXT_GROWS_FROM_PX).clamp(1.0, MAX_WIDTH_TEXT_SCALE)
}

pub(super) const LINE_COLOR: RGBColor = RGBColor(29, 78, 216);
/// The report's program: dark brown, long dashes with short gaps, unlike every pinned look.
const REPORT_LOOK: (RGBColor, f64, f64) = (RGBColor(120, 53, 15), 18.0, 3.0);
/// The speed along the path: Okabe–Ito's sky blue, which no pinned look uses, a lighter kin
/// of the current flight's blue, in short dashes.
const PATH_SPEED_LOOK: (RGBColor, f64, f64) = (RGBColor(86, 180, 233), 6.0, 2.0);
/// Pinned flights' colours and dash patterns (dash, gap; CSS px): the Okabe–Ito palette for
/// colour-blind readers (Okabe & Ito 2008, "Color Universal Design"), vermillion, bluish
/// green, reddish purple, orange and black, each with its own dashes so that a grey print
/// tells them apart too.
pub(super) const PINNED_LOOKS: [(RGBColor, f64, f64); MAX_PINNED] = [
    (RGBColor(213, 94, 0), 12.0, 5.0),
    (RGBColor(0, 158, 115), 3.0, 4.0),
    (RGBColor(204, 121, 167), 20.0, 6.0),
    (RGBColor(230, 159, 0), 7.0, 7.0),
    (RGBColor(60, 60, 60), 2.0, 9.0),
];
const BURNOUT_COLOR: RGBColor = RGBColor(194, 65, 12);
pub(super) const APOGEE_COLOR: RGBColor = RGBColor(21, 128, 61);
const STAGING_COLOR: RGBColor = RGBColor(126, 34, 206);
const RECOVERY_COLOR: RGBColor = RGBColor(15, 118, 110);
const MAX_Q_COLOR: RGBColor = RGBColor(190, 18, 60);
const GROUND_COLOR: RGBColor = RGBColor(71, 85, 105);
/// Marker labels' font size, CSS px, and the width of one character in it, em: an upper
/// estimate (the widest of the labels measures 0.59 em a character in Chromium's sans-serif,
/// most 0.35 to 0.53), so that estimated boxes hold the drawn text.
const MARKER_FONT_PX: f64 = 12.0;
const CHAR_WIDTH_EM: f64 = 0.6;
/// A row of marker labels, em of their font (the text and a little space under it), and the
/// space above the first row, CSS px.
const ROW_EM: f64 = 1.25;
const LABEL_TOP_PX: f64 = 3.0;
/// The markers' dashes and the gaps between them, CSS px.
const DASH_PX: f64 = 4.0;
const DASH_GAP_PX: f64 = 3.0;
/// Axis labels' font size, CSS px.
const LABEL_FONT_PX: f64 = 13.0;
/// Left and right margins and the value axis's label area, CSS px (at normal text size).
const MARGIN_PX: f64 = 8.0;
const MARGIN_RIGHT_PX: f64 = 16.0;
const Y_LABEL_AREA_PX: f64 = 74.0;
const X_LABEL_AREA_PX: f64 = 36.0;
pub(super) const GRID_COLOR: RGBColor = RGBColor(226, 232, 240);
pub(super) const AXIS_COLOR: RGBColor = RGBColor(71, 85, 105);
/// The charts' typeface: named by plotters' enum, not by the text "sans-serif", which plotters
/// would lower-case with the Unicode tables (11 KB of the bundle) to recognise it.
pub(super) const FONT: FontFamily<'static> = FontFamily::SansSerif;
/// Text that is not an axis's: titles, marks.
pub(super) const INK: RGBColor = RGBColor(15, 23, 42);

/// The colour of a line and its dash pattern (dash, gap; CSS px), none for a solid line.
pub(super) fn look_style(look: LineLook) -> (RGBColor, Option<(f64, f64)>) {
    match look {
        LineLook::Current => (LINE_COLOR, None),
        LineLook::Pinned(index) => {
            let (color, on, off) = PINNED_LOOKS[index % MAX_PINNED];
            (color, Some((on, off)))
        }
        LineLook::Report => (REPORT_LOOK.0, Some((REPORT_LOOK.1, REPORT_LOOK.2))),
        LineLook::PathSpeed => (PATH_SPEED_LOOK.0, Some((PATH_SPEED_LOOK.1, PATH_SPEED_LOOK.2))),
    }
}

/// The colour and dash pattern of a line as CSS would write them ("#1d4ed8", "12 5"; empty
/// for a solid line), for a legend drawn beside the chart.
pub fn line_css(look: LineLook) -> (String, String) {
    let (color, dash) = look_style(look);
    let dash = dash.map_or_else(String::new, |(on, off)| format!("{on} {off}"));
    (format!("#{:02x}{:02x}{:02x}", color.0, color.1, color.2), dash)
}

/// Draws `quantity` against time on `area`: axes titled with their units (in
/// `style.units`), grid, every line of `lines` (pinned flights first, the current one on
/// top, over its speed along the path), and a dashed marker at every event of `flight` (the current flight) and at its
/// maximum dynamic pressure ([`markers`]), labelled in rows that do not overlap. The axes fit
/// every line.
pub fn draw_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    flight: &Flight,
    lines: &[ChartLine],
    quantity: Quantity,
    style: &ChartStyle,
) -> Result<Drawn, DrawingAreaErrorKind<DB::ErrorType>> {
    let px = |css: f64| (css * style.pixel_ratio).round().max(1.0);
    let text = |css: f64| px(css * style.text_scale);
    area.fill(&WHITE)?;
    let dimension = quantity.dimension();
    let shown = |p: &(f64, f64)| (p.0, dimension.shown(p.1, style.units));
    let (x_range, y_range) = ranges(lines.iter().flat_map(|l| l.points.iter().map(shown)));
    // The page shows the chart's title above the canvas; the value axis carries it too, so
    // the canvas spends its height on the plot.
    let mut chart = ChartBuilder::on(area)
        .margin(px(MARGIN_PX) as i32)
        .margin_right(px(MARGIN_RIGHT_PX) as i32)
        .x_label_area_size(text(X_LABEL_AREA_PX) as i32)
        .y_label_area_size(text(Y_LABEL_AREA_PX) as i32)
        .build_cartesian_2d(x_range.clone(), y_range.clone())?;
    let label_font = (FONT, text(LABEL_FONT_PX)).into_font().color(&AXIS_COLOR);
    chart
        .configure_mesh()
        .light_line_style(GRID_COLOR)
        .bold_line_style(GRID_COLOR.mix(0.9))
        .axis_style(AXIS_COLOR)
        .x_desc("Time (s)")
        .y_desc(quantity.axis_title_of(flight, style.units))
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
    let pinned = lines.iter().filter(|l| l.look != LineLook::Current);
    for line in pinned.chain(lines.iter().filter(|l| l.look == LineLook::Current)) {
        let points = line.points.iter().map(shown);
        let (color, dash) = look_style(line.look);
        let stroke = color.stroke_width(px(2.0) as u32);
        match dash {
            None => {
                chart.draw_series(LineSeries::new(points, stroke))?;
            }
            Some((on, off)) => {
                let (on, off) = (px(on) as u32, px(off) as u32);
                chart.draw_series(DashedLineSeries::new(points, on, off, stroke))?;
            }
        }
    }
    let (x_pixels, y_pixels) = chart.plotting_area().get_pixel_range();
    let frame = PlotFrame {
        left_px: f64::from(x_pixels.start),
        right_px: f64::from(x_pixels.end),
        top_px: f64::from(y_pixels.start),
        bottom_px: f64::from(y_pixels.end),
        t_start_s: x_range.start,
        t_end_s: x_range.end,
    };
    let marked = markers(flight);
    let font_px = text(MARKER_FONT_PX);
    let space = LabelSpace {
        left_px: frame.left_px,
        right_px: frame.right_px,
        top_px: frame.top_px + px(LABEL_TOP_PX),
        bottom_px: frame.bottom_px,
        char_px: font_px * CHAR_WIDTH_EM,
        row_px: (font_px * ROW_EM).ceil(),
    };
    let x_px: Vec<f64> = marked.iter().map(|m| frame.x_of(m.t_s)).collect();
    let placed = place_labels(&marked, &x_px, &space);
    let plot = chart.plotting_area().strip_coord_spec();
    // The stripped plot's coordinates start at its top left corner.
    let at =
        |x: f64, y: f64| ((x - frame.left_px).round() as i32, (y - frame.top_px).round() as i32);
    for ((marker, &x), &top) in marked.iter().zip(&x_px).zip(&placed.line_tops_px) {
        let style = marker_color(marker.kind).stroke_width(px(1.5) as u32);
        let (on, off) = (px(DASH_PX), px(DASH_GAP_PX));
        let mut bottom = frame.bottom_px;
        while bottom > top {
            let dash = [at(x, bottom), at(x, (bottom - on).max(top))];
            plot.draw(&PathElement::new(dash, style))?;
            bottom -= on + off;
        }
    }
    for label in placed.labels {
        // A label naming several events is in none of their colours.
        let color = match label.markers.len() {
            1 => marker_color(marked[label.markers.start].kind),
            _ => INK,
        };
        let font = (FONT, font_px).into_font().color(&color);
        let position = at(label.left_px, space.row_top_px(label.row));
        plot.draw(&Text::new(label.text, position, font))?;
    }
    area.present()?;
    let label_font_px = text(LABEL_FONT_PX) / style.pixel_ratio;
    Ok(Drawn { labels: marked.into_iter().map(|m| m.label).collect(), frame, label_font_px })
}

/// The colour of a marker: burnouts orange, staging purple, apogee green, recovery teal,
/// max Q red, the ground grey.
fn marker_color(kind: MarkerKind) -> RGBColor {
    match kind {
        MarkerKind::Event(EventKind::Burnout) => BURNOUT_COLOR,
        MarkerKind::Event(EventKind::Separation | EventKind::Ignition) => STAGING_COLOR,
        MarkerKind::Event(EventKind::Apogee) => APOGEE_COLOR,
        MarkerKind::Event(EventKind::Deployment) => RECOVERY_COLOR,
        MarkerKind::Event(EventKind::Liftoff | EventKind::RailExit | EventKind::Landing) => {
            GROUND_COLOR
        }
        MarkerKind::MaxQ => MAX_Q_COLOR,
    }
}

/// Axis ranges that hold every point with a little headroom, never empty.
fn ranges(points: impl Iterator<Item = (f64, f64)>) -> (Range<f64>, Range<f64>) {
    let (mut t_min, mut t_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut y_min, mut y_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for (t, y) in points {
        (t_min, t_max) = (t_min.min(t), t_max.max(t));
        (y_min, y_max) = (y_min.min(y), y_max.max(y));
    }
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

    fn drawn_with(
        flight: &Flight,
        pinned: &[&Flight],
        quantity: Quantity,
        style: &ChartStyle,
    ) -> (String, Drawn) {
        let mut svg = String::new();
        let drawn = {
            let area = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
            let current = thinned_points(flight, quantity, 2000);
            let others: Vec<_> = pinned.iter().map(|f| thinned_points(f, quantity, 2000)).collect();
            let mut lines: Vec<ChartLine> = others
                .iter()
                .enumerate()
                .map(|(i, points)| ChartLine { points, look: LineLook::Pinned(i) })
                .collect();
            lines.push(ChartLine { points: &current, look: LineLook::Current });
            draw_chart(&area, flight, &lines, quantity, style).unwrap()
        };
        (svg, drawn)
    }

    fn svg_of(flight: &Flight, quantity: Quantity) -> String {
        drawn_with(flight, &[], quantity, &ChartStyle::default()).0
    }

    #[test]
    fn pinned_flights_are_drawn_dashed_in_their_colours_and_the_axes_fit_all() {
        let current = simulate(&Inputs::default()).unwrap();
        let higher = simulate(&Inputs { initial_mass_kg: 800.0, ..Inputs::default() }).unwrap();
        let style = ChartStyle::default();
        let (alone, alone_drawn) = drawn_with(&current, &[], Quantity::Altitude, &style);
        let (both, drawn) = drawn_with(&current, &[&higher], Quantity::Altitude, &style);
        let (pinned_color, _) = line_css(LineLook::Pinned(0));
        assert!(!alone.contains(&pinned_color) && both.contains(&pinned_color.to_uppercase()));
        // Dashes: the pinned line is many short paths, the current one a single polyline.
        assert!(both.matches("<polyline").count() > alone.matches("<polyline").count() + 20);
        // The time axis reaches the longer flight's landing.
        let landing = higher.samples.last().unwrap().t_s;
        assert!(landing > current.samples.last().unwrap().t_s);
        assert!(drawn.frame.t_end_s >= landing && alone_drawn.frame.t_end_s < landing);
        assert_eq!(drawn.labels, alone_drawn.labels, "markers are the current flight's");
    }

    #[test]
    fn a_frame_turns_positions_into_times_and_back() {
        let flight = simulate(&Inputs::default()).unwrap();
        let (_, drawn) = drawn_with(&flight, &[], Quantity::Velocity, &ChartStyle::default());
        let frame = drawn.frame;
        assert!(frame.left_px > 0.0 && frame.right_px < 640.0 && frame.left_px < frame.right_px);
        assert_eq!(frame.time_at(frame.left_px - 50.0), frame.t_start_s);
        assert_eq!(frame.time_at(frame.right_px + 50.0), frame.t_end_s);
        let t = 0.3 * frame.t_end_s;
        assert!((frame.time_at(frame.x_of(t)) - t).abs() < 1e-9);
    }

    #[test]
    fn us_units_label_and_scale_the_value_axis() {
        let flight = simulate(&Inputs::default()).unwrap();
        let us = ChartStyle { units: Units::UsCustomary, ..ChartStyle::default() };
        let (svg, _) = drawn_with(&flight, &[], Quantity::Altitude, &us);
        assert!(svg.contains("Altitude (ft)"), "no feet");
        // 40 070 m is 131 464 ft: the axis reaches beyond 100 000 (in metres it ends at 40 000).
        assert!(svg.contains(">\n100 000\n<"), "axis not in feet: {svg}");
    }

    #[test]
    fn text_grows_on_wide_charts_and_with_large_text() {
        assert_eq!(text_scale_for_width(400.0), 1.0);
        assert_eq!(text_scale_for_width(700.0), 1.0);
        assert_eq!(text_scale_for_width(1100.0), 1.4);
        let flight = simulate(&Inputs::default()).unwrap();
        let large = ChartStyle { text_scale: 1.4, ..ChartStyle::default() };
        let (_, normal) = drawn_with(&flight, &[], Quantity::Altitude, &ChartStyle::default());
        let (_, big) = drawn_with(&flight, &[], Quantity::Altitude, &large);
        assert_eq!((normal.label_font_px, big.label_font_px), (13.0, 18.0));
    }

    #[test]
    fn the_frame_is_where_the_line_is_drawn() {
        let flight = simulate(&Inputs::default()).unwrap();
        let (svg, drawn) = drawn_with(&flight, &[], Quantity::Altitude, &ChartStyle::default());
        // The flight's line is the polyline in the line colour; it spans the time axis.
        let line = svg.lines().find(|l| l.contains("<polyline") && l.contains("#1D4ED8")).unwrap();
        let points = line.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
        let xs: Vec<f64> =
            points.split(' ').filter_map(|p| p.split(',').next()?.parse().ok()).collect();
        let (first, last) = (xs[0], *xs.last().unwrap());
        assert!((first - drawn.frame.left_px).abs() <= 1.0, "{first} against {:?}", drawn.frame);
        assert!((last - drawn.frame.right_px).abs() <= 1.0, "{last} against {:?}", drawn.frame);
    }

    #[test]
    fn css_looks_are_solid_for_the_current_flight_and_distinct_for_pinned_ones() {
        assert_eq!(line_css(LineLook::Current), ("#1d4ed8".to_string(), String::new()));
        let looks: Vec<_> = (0..MAX_PINNED).map(|i| line_css(LineLook::Pinned(i))).collect();
        for (i, a) in looks.iter().enumerate() {
            for b in &looks[i + 1..] {
                assert!(a.0 != b.0 && a.1 != b.1, "{a:?} and {b:?}");
            }
        }
    }

    #[test]
    fn draws_titles_units_and_markers() {
        let flight = simulate(&Inputs::default()).unwrap();
        for quantity in Quantity::ALL {
            let svg = svg_of(&flight, quantity);
            assert!(svg.contains(&quantity.heading(Units::Si)), "{quantity:?}");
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
    fn the_speed_along_the_path_has_its_own_look_on_a_velocity_chart_off_the_vertical() {
        let others =
            (0..MAX_PINNED).map(LineLook::Pinned).chain([LineLook::Current, LineLook::Report]);
        let (speed_color, speed_dash) = line_css(LineLook::PathSpeed);
        assert!(others.map(|look| line_css(look).0).all(|c| c != speed_color), "{speed_color}");
        assert!(!speed_dash.is_empty(), "dashed, unlike the current flight's line");
        let svg = |flight: &Flight| {
            let current = thinned_points(flight, Quantity::Velocity, 2000);
            let speed = crate::chart::path_speed_points(flight, Quantity::Velocity, 2000);
            let mut lines = vec![ChartLine { points: &current, look: LineLook::Current }];
            if let Some(points) = &speed {
                lines.insert(0, ChartLine { points, look: LineLook::PathSpeed });
            }
            let mut svg = String::new();
            let area = SVGBackend::with_string(&mut svg, (640, 320)).into_drawing_area();
            draw_chart(&area, flight, &lines, Quantity::Velocity, &ChartStyle::default()).unwrap();
            drop(area);
            svg
        };
        let tilted = svg(&crate::chart::series::tests::tilted_launch());
        assert!(tilted.contains(&speed_color.to_uppercase()), "no speed line");
        assert!(tilted.contains("Velocity and speed (m/s)"), "the axis names both");
        let vertical = svg(&simulate(&Inputs::default()).unwrap());
        assert!(
            !vertical.contains(&speed_color.to_uppercase()) && vertical.contains("Velocity (m/s)")
        );
    }

    #[test]
    fn ranges_are_never_empty() {
        let (t, y) = ranges([(0.0, 0.0)].into_iter());
        assert!(t.end > t.start && y.end > y.start);
        let (t, y) = ranges(std::iter::empty());
        assert!(t.end > t.start && y.end > y.start);
    }
}
