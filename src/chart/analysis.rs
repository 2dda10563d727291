//! Charts of the teaching tools: a figure against a swept input, a histogram of a dispersion,
//! and the integrators' error against the time step on log–log axes. Generic over the backend.

use super::draw::{
    ChartStyle, APOGEE_COLOR, AXIS_COLOR, FONT, GRID_COLOR, INK, LINE_COLOR, PINNED_LOOKS,
};
use crate::sim::format_number;
use crate::units::Dimension;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

// The flight charts' colours: the first curve as the current flight, the second as the first
// pinned one, marks as the apogee.
const AXIS: RGBColor = AXIS_COLOR;
const GRID: RGBColor = GRID_COLOR;
const FIRST: RGBColor = LINE_COLOR;
const SECOND: RGBColor = PINNED_LOOKS[0].0;
const MARK: RGBColor = APOGEE_COLOR;

/// A curve of one figure against the swept input, SI both.
#[derive(Clone, Copy, Debug)]
pub struct SweepCurve<'a> {
    /// (input, figure) points in input order.
    pub points: &'a [(f64, f64)],
    /// The figure's name ("Apogee").
    pub label: &'a str,
    /// The figure's dimension.
    pub dimension: Dimension,
}

/// What a sweep chart shows besides its curves.
#[derive(Clone, Copy, Debug)]
pub struct SweepAxis<'a> {
    /// The input's name ("Fuel mass").
    pub label: &'a str,
    /// The input's dimension.
    pub dimension: Dimension,
    /// The input's current value, SI: marked.
    pub current: Option<f64>,
    /// The value at which the first curve is highest, SI: marked.
    pub best: Option<f64>,
}

/// `lo..hi` padded by 5 % (a unit span if empty).
fn padded(lo: f64, hi: f64) -> Range<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        let centre = if lo.is_finite() { lo } else { 0.0 };
        return centre - 0.5..centre + 0.5;
    }
    let pad = 0.05 * (hi - lo);
    lo - pad..hi + pad
}

fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)))
}

/// Draws each of `curves` against the swept input in a pane of its own (stacked, sharing the
/// input axis), with the current value marked by a dashed line and the best value of the
/// first curve by a dot.
pub fn draw_sweep<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    curves: &[SweepCurve],
    axis: &SweepAxis,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let panes = area.split_evenly((curves.len().max(1), 1));
    let units = style.units;
    let shown_x = |x: f64| axis.dimension.shown(x, units);
    for (i, (curve, pane)) in curves.iter().zip(panes).enumerate() {
        let shown = |p: &(f64, f64)| (shown_x(p.0), curve.dimension.shown(p.1, units));
        let (x_lo, x_hi) = span(curve.points.iter().map(|p| shown(p).0));
        let (y_lo, y_hi) = span(curve.points.iter().map(|p| shown(p).1));
        let (x_range, y_range) = (padded(x_lo, x_hi), padded(y_lo.min(0.0), y_hi));
        let color = if i == 0 { FIRST } else { SECOND };
        let x_desc = heading(axis.label, axis.dimension, units);
        let y_desc = heading(curve.label, curve.dimension, units);
        let mut chart = cartesian(&pane, x_range.clone(), y_range.clone(), style)?;
        mesh(&mut chart, &x_desc, &y_desc, style)?;
        let stroke = color.stroke_width(px(style, 2.0) as u32);
        chart.draw_series(LineSeries::new(curve.points.iter().map(shown), stroke))?;
        if let Some(current) = axis.current {
            let x = shown_x(current);
            let dash = AXIS.stroke_width(px(style, 1.5) as u32);
            let line = [(x, y_range.start), (x, y_range.end)];
            chart.draw_series(DashedLineSeries::new(
                line,
                px(style, 6.0) as u32,
                px(style, 4.0) as u32,
                dash,
            ))?;
        }
        if let (0, Some(best)) = (i, axis.best) {
            if let Some(point) = curve.points.iter().find(|p| p.0 == best) {
                let at = shown(point);
                let dot = Circle::new(at, px(style, 5.0) as i32, MARK.filled());
                chart.draw_series(std::iter::once(dot))?;
            }
        }
    }
    area.present()
}

/// A histogram's bins (lower edge, upper edge, count; SI edges) and what to mark.
#[derive(Clone, Debug)]
pub struct HistogramData<'a> {
    /// The bins.
    pub bins: &'a [(f64, f64, usize)],
    /// The quantity's name ("Apogee").
    pub label: &'a str,
    /// Its dimension.
    pub dimension: Dimension,
    /// Values to mark with a dashed line and a label: mean, 5 %, 95 %, a target.
    pub marks: Vec<(f64, &'a str)>,
}

/// Draws a histogram with its marks.
pub fn draw_histogram<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &HistogramData,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let units = style.units;
    let shown = |v: f64| data.dimension.shown(v, units);
    let (lo, hi) = span(
        data.bins
            .iter()
            .flat_map(|b| [shown(b.0), shown(b.1)])
            .chain(data.marks.iter().map(|m| shown(m.0))),
    );
    let most = data.bins.iter().map(|b| b.2).max().unwrap_or(1).max(1) as f64;
    let x_range = padded(lo, hi);
    let font = (FONT, px(style, 12.0 * style.text_scale)).into_font().color(&INK);
    let texts: Vec<String> = data.marks.iter().map(|(_, label)| format!(" {label}")).collect();
    // The label rows depend on the x axis alone, and the plot's height on neither axis (the
    // label areas have fixed sizes): a first chart over the bars' counts gives both.
    let bars = cartesian(area, x_range.clone(), 0.0..most, style)?;
    let mut spans_px = Vec::with_capacity(texts.len());
    for ((value, _), text) in data.marks.iter().zip(&texts) {
        let left_px = bars.backend_coord(&(shown(*value), 0.0)).0;
        let (width_px, _) = area.estimate_text_size(text, &font)?;
        spans_px.push((left_px, left_px + width_px as i32));
    }
    let rows = label_rows(&spans_px);
    let plot_height_px =
        f64::from((bars.backend_coord(&(lo, 0.0)).1 - bars.backend_coord(&(lo, most)).1).max(1));
    let headroom = LabelHeadroom {
        most_flights: most,
        row_count: rows.iter().max().map_or(1, |last| last + 1),
        plot_height_px,
        line_px: px(style, 14.0 * style.text_scale),
        pad_px: px(style, 6.0),
    };
    // Bins of zero width (every value equal) are drawn as wide as one of 30 across the axis.
    let least_width = (x_range.end - x_range.start) / 30.0;
    let mut chart = cartesian(area, x_range, 0.0..headroom.top_flights(), style)?;
    mesh(&mut chart, &heading(data.label, data.dimension, units), "Flights", style)?;
    chart.draw_series(data.bins.iter().map(|&(a, b, n)| {
        let (a, b) = (shown(a), shown(b));
        let (a, b) = if b > a { (a, b) } else { (a - least_width / 2.0, a + least_width / 2.0) };
        Rectangle::new([(a, 0.0), (b, n as f64)], FIRST.mix(0.55).filled())
    }))?;
    for (((value, _), text), row) in data.marks.iter().zip(&texts).zip(rows) {
        let x = shown(*value);
        let y = headroom.row_y(row);
        let stroke = INK.stroke_width(px(style, 1.5) as u32);
        chart.draw_series(DashedLineSeries::new(
            [(x, 0.0), (x, y)],
            px(style, 5.0) as u32,
            px(style, 4.0) as u32,
            stroke,
        ))?;
        chart.draw_series(std::iter::once(Text::new(text.clone(), (x, y), font.clone())))?;
    }
    area.present()
}

/// The most of a histogram's plot its rows of mark labels take: four rows (all marks at one
/// value, as when every uncertainty is 0) in large text on the page's smallest histogram take
/// 69 % of it (92 of 133 px); on anything smaller the rows reach into the bars rather than
/// leave the bars no room.
const MAX_LABEL_SHARE: f64 = 0.75;

/// The room above a histogram's tallest bar for its rows of mark labels, kept in pixels so
/// that the rows clear the bars at any chart height and text size.
struct LabelHeadroom {
    /// The tallest bar.
    most_flights: f64,
    /// How many rows of labels there are.
    row_count: usize,
    /// The plot's height, px.
    plot_height_px: f64,
    /// A row's height, px.
    line_px: f64,
    /// The space above the first row and below the last, px.
    pad_px: f64,
}

impl LabelHeadroom {
    /// The share of the plot above the tallest bar: the rows and their padding, but at most
    /// [`MAX_LABEL_SHARE`] of it.
    fn share(&self) -> f64 {
        let rows_px = 2.0 * self.pad_px + self.row_count as f64 * self.line_px;
        (rows_px / self.plot_height_px).min(MAX_LABEL_SHARE)
    }

    /// The top of the y axis, flights: the tallest bar ends where the labels' room begins.
    fn top_flights(&self) -> f64 {
        self.most_flights / (1.0 - self.share())
    }

    /// The top of row `row`'s labels (row 0 the highest), flights.
    fn row_y(&self, row: usize) -> f64 {
        let below_top_px = self.pad_px + row as f64 * self.line_px;
        (self.top_flights() * (1.0 - below_top_px / self.plot_height_px)).max(0.0)
    }
}

/// The row of each label, given the pixel spans `(left, right)` the labels would take on one
/// row: each goes to the first row where it overlaps none of the labels already there, so that
/// marks close together (a target beside the mean) stack instead of printing over each other.
fn label_rows(spans_px: &[(i32, i32)]) -> Vec<usize> {
    let mut rows: Vec<Vec<(i32, i32)>> = Vec::new();
    let clear = |row: &Vec<(i32, i32)>, (left, right): (i32, i32)| {
        row.iter().all(|&(l, r)| right < l || left > r)
    };
    spans_px
        .iter()
        .map(|&span| {
            let index = rows.iter().position(|row| clear(row, span)).unwrap_or(rows.len());
            if index == rows.len() {
                rows.push(Vec::new());
            }
            rows[index].push(span);
            index
        })
        .collect()
}

/// The integrators' error curves, (step s, error m) each, and the current setting.
#[derive(Clone, Debug)]
pub struct ErrorCurves<'a> {
    /// Euler's points.
    pub euler: &'a [(f64, f64)],
    /// RK4's points.
    pub rk4: &'a [(f64, f64)],
    /// The scenario's own step and error, if it uses a fixed step.
    pub current: Option<(f64, f64)>,
}

/// Draws the apogee's error against the time step on log–log axes, with a slope 1 and a slope
/// 4 line beside the curves: the methods' orders, read as the slopes.
pub fn draw_error_curves<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    curves: &ErrorCurves,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let units = style.units;
    let shown = |e: f64| Dimension::Length.shown(e, units);
    let all = curves.euler.iter().chain(curves.rk4).chain(curves.current.iter());
    let (dt_lo, dt_hi) = span(all.clone().map(|p| p.0));
    let (e_lo, e_hi) = span(all.map(|p| shown(p.1)).filter(|e| *e > 0.0));
    // No positive error (a rocket that stays on the pad: every method agrees exactly) leaves
    // no log axis to draw; plotters' log ticks would never end on an infinite range.
    if !(e_lo.is_finite() && e_hi.is_finite() && dt_lo.is_finite() && dt_hi.is_finite()) {
        let font = (FONT, px(style, 14.0 * style.text_scale)).into_font().color(&INK);
        let message = "Every method and step gives the same apogee here: no error to draw.";
        area.draw(&Text::new(message, (px(style, 12.0) as i32, px(style, 24.0) as i32), font))?;
        return area.present();
    }
    let (dt_lo, dt_hi) = (dt_lo.max(1e-7) / 1.5, dt_hi.max(dt_lo) * 1.5);
    let (e_lo, e_hi) = (e_lo.max(1e-300) / 3.0, e_hi.max(e_lo) * 3.0);
    let margin = px(style, 8.0) as i32;
    let mut chart = ChartBuilder::on(area)
        .margin(margin)
        .margin_right(px(style, 16.0) as i32)
        .x_label_area_size(px(style, 36.0 * style.text_scale) as i32)
        .y_label_area_size(px(style, 74.0 * style.text_scale) as i32)
        .build_cartesian_2d((dt_lo..dt_hi).log_scale(), (e_lo..e_hi).log_scale())?;
    let font = (FONT, px(style, 13.0 * style.text_scale)).into_font().color(&AXIS);
    let y_desc = format!("Apogee error ({})", Dimension::Length.unit(units));
    chart
        .configure_mesh()
        .light_line_style(GRID)
        .bold_line_style(GRID.mix(0.9))
        .axis_style(AXIS)
        .x_desc("Time step (s)")
        .y_desc(y_desc)
        .label_style(font.clone())
        .axis_desc_style(font.clone())
        .x_label_formatter(&|v| format_number(*v))
        .y_label_formatter(&|v| format_number(*v))
        .draw()?;
    let positive = |p: &&(f64, f64)| p.1 > 0.0;
    for (points, color, name, order) in
        [(curves.euler, SECOND, "Euler", 1.0), (curves.rk4, FIRST, "RK4", 4.0)]
    {
        let stroke = color.stroke_width(px(style, 2.0) as u32);
        let line: Vec<(f64, f64)> =
            points.iter().filter(positive).map(|p| (p.0, shown(p.1))).collect();
        chart.draw_series(LineSeries::new(line.iter().copied(), stroke))?;
        chart.draw_series(
            line.iter().map(|&p| Circle::new(p, px(style, 3.0) as i32, color.filled())),
        )?;
        // A line of slope `order` through the curve's largest-step point, a third of a decade below.
        if let Some(&(dt0, e0)) = line.first() {
            let through = |dt: f64| e0 / 3.0 * (dt / dt0).powf(order);
            let guide = [(dt0, through(dt0)), (dt0 / 10.0, through(dt0 / 10.0))];
            let dash = color.mix(0.6).stroke_width(px(style, 1.5) as u32);
            chart.draw_series(DashedLineSeries::new(
                guide,
                px(style, 5.0) as u32,
                px(style, 4.0) as u32,
                dash,
            ))?;
            let label =
                Text::new(format!(" {name}: slope {order}"), guide[1], font.clone().color(&color));
            chart.draw_series(std::iter::once(label))?;
        }
    }
    if let Some((dt, e)) = curves.current.filter(|c| c.1 > 0.0) {
        let dot = Circle::new(
            (dt, shown(e)),
            px(style, 6.0) as i32,
            MARK.stroke_width(px(style, 2.5) as u32),
        );
        chart.draw_series(std::iter::once(dot))?;
    }
    area.present()
}

pub(super) fn px(style: &ChartStyle, css: f64) -> f64 {
    (css * style.pixel_ratio).round().max(1.0)
}

fn heading(label: &str, dimension: Dimension, units: crate::sim::Units) -> String {
    match dimension.unit(units) {
        "" => label.to_string(),
        unit => format!("{label} ({unit})"),
    }
}

type Cartesian<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

pub(super) fn cartesian<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    x: Range<f64>,
    y: Range<f64>,
    style: &ChartStyle,
) -> Result<Cartesian<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    ChartBuilder::on(area)
        .margin(px(style, 8.0) as i32)
        .margin_right(px(style, 16.0) as i32)
        .x_label_area_size(px(style, 36.0 * style.text_scale) as i32)
        .y_label_area_size(px(style, 74.0 * style.text_scale) as i32)
        .build_cartesian_2d(x, y)
}

pub(super) fn mesh<DB: DrawingBackend>(
    chart: &mut Cartesian<DB>,
    x_desc: &str,
    y_desc: &str,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = (FONT, px(style, 13.0 * style.text_scale)).into_font().color(&AXIS);
    chart
        .configure_mesh()
        .light_line_style(GRID)
        .bold_line_style(GRID.mix(0.9))
        .axis_style(AXIS)
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(font.clone())
        .axis_desc_style(font)
        .x_label_formatter(&|v| format_number(*v))
        .y_label_formatter(&|v| format_number(*v))
        .x_labels(6)
        .y_labels(5)
        .draw()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn svg(draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>)) -> String {
        svg_of_size((640, 320), draw)
    }

    fn svg_of_size(size: (u32, u32), draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>)) -> String {
        let mut text = String::new();
        draw(&SVGBackend::with_string(&mut text, size).into_drawing_area());
        text
    }

    /// The value of the `y` attribute in an SVG element's text.
    fn y_attribute(element: &str) -> f64 {
        let y = &element[element.find(" y=\"").unwrap() + 4..];
        y[..y.find('"').unwrap()].parse().unwrap()
    }

    #[test]
    fn a_sweep_chart_titles_both_panes_and_marks_the_current_value() {
        let apogee: Vec<(f64, f64)> =
            (0..11).map(|i| (100.0 * f64::from(i), 1000.0 * f64::from(i))).collect();
        let speed: Vec<(f64, f64)> = apogee.iter().map(|p| (p.0, p.1 / 10.0)).collect();
        let curves = [
            SweepCurve { points: &apogee, label: "Apogee", dimension: Dimension::Length },
            SweepCurve { points: &speed, label: "Max speed", dimension: Dimension::Speed },
        ];
        let axis = SweepAxis {
            label: "Fuel mass",
            dimension: Dimension::Mass,
            current: Some(500.0),
            best: Some(1000.0),
        };
        let text = svg(|area| draw_sweep(area, &curves, &axis, &ChartStyle::default()).unwrap());
        for heading in ["Fuel mass (kg)", "Apogee (m)", "Max speed (m/s)"] {
            assert!(text.contains(heading), "no {heading}");
        }
        assert!(text.contains("<circle"), "the best value is not marked");
    }

    #[test]
    fn a_histogram_draws_a_bar_per_bin_and_its_marks() {
        let bins = [(0.0, 1.0, 3), (1.0, 2.0, 7), (2.0, 3.0, 2)];
        let data = HistogramData {
            bins: &bins,
            label: "Apogee",
            dimension: Dimension::Length,
            marks: vec![(1.4, "mean")],
        };
        let text = svg(|area| draw_histogram(area, &data, &ChartStyle::default()).unwrap());
        assert!(text.matches("<rect").count() > bins.len(), "bars missing");
        assert!(text.contains("mean") && text.contains("Apogee (m)"));
    }

    /// Every value equal (one flight): 30 bins of zero width at the value, drawn as a bar.
    #[test]
    fn a_histogram_of_equal_values_draws_its_bar() {
        let bins = crate::analysis::stats::histogram(&[412.0], 30);
        let data = HistogramData {
            bins: &bins,
            label: "Apogee",
            dimension: Dimension::Length,
            marks: vec![],
        };
        let text = svg(|area| draw_histogram(area, &data, &ChartStyle::default()).unwrap());
        let bars: Vec<f64> = text
            .split("<rect")
            .filter(|r| r.contains("opacity=\"0.55\""))
            .filter_map(|r| r.split("width=\"").nth(1)?.split('"').next()?.parse().ok())
            .collect();
        assert!(bars.iter().any(|&width_px| width_px >= 5.0), "no visible bar: {bars:?}");
    }

    #[test]
    fn labels_that_would_overlap_go_to_the_next_free_row() {
        assert_eq!(
            label_rows(&[(0, 40), (100, 140), (30, 60), (35, 50), (61, 90)]),
            [0, 0, 1, 2, 0]
        );
        assert_eq!(label_rows(&[]), Vec::<usize>::new());
    }

    #[test]
    fn a_histogram_stacks_the_labels_of_marks_close_together() {
        let bins = [(0.0, 1.0, 3), (1.0, 2.0, 7), (2.0, 3.0, 2)];
        let marks = vec![(1.40, "mean"), (0.2, "5 %"), (2.8, "95 %"), (1.42, "target")];
        let data =
            HistogramData { bins: &bins, label: "Apogee", dimension: Dimension::Length, marks };
        let text = svg(|area| draw_histogram(area, &data, &ChartStyle::default()).unwrap());
        let y_of = |label: &str| {
            let at = text.find(&format!(">\n {label}\n<")).unwrap_or_else(|| panic!("no {label}"));
            y_attribute(&text[text[..at].rfind("<text").unwrap()..at])
        };
        assert!(y_of("target") > y_of("mean"), "target's label is not below the mean's");
        assert_eq!(y_of("5 %"), y_of("mean"), "labels far apart share a row");
    }

    /// The top (`y`) of each element `tag` whose opening tag contains `marker`, in the SVG.
    fn tops(text: &str, tag: &str, marker: &str) -> Vec<f64> {
        text.split(&format!("<{tag} "))
            .skip(1)
            .map(|element| &element[..element.find('>').unwrap()])
            .filter(|opening| opening.contains(marker))
            .map(y_attribute)
            .collect()
    }

    #[test]
    fn stacked_labels_stay_above_the_tallest_bar() {
        let bins = [(0.0, 1.0, 3), (1.0, 2.0, 7), (2.0, 3.0, 2)];
        // Four marks a hair apart over the tallest bar: four rows of labels.
        let marks = vec![(1.40, "mean"), (1.41, "5 %"), (1.42, "95 %"), (1.43, "target")];
        let data =
            HistogramData { bins: &bins, label: "Apogee", dimension: Dimension::Length, marks };
        // The dispersion chart's smallest height on the page, in normal and large text too.
        for (height_px, text_scale) in [(320, 1.0), (200, 1.0), (200, 1.4)] {
            let style = ChartStyle { text_scale, ..ChartStyle::default() };
            let text = svg_of_size((640, height_px), |area| {
                draw_histogram(area, &data, &style).unwrap();
            });
            let case = format!("{height_px} px high, text × {text_scale}");
            let bars = tops(&text, "rect", "opacity=\"0.55\"");
            assert_eq!(bars.len(), 3, "{case}: bars {bars:?}");
            let bar_top = bars.iter().fold(f64::MAX, |a, &b| a.min(b));
            let labels = tops(&text, "text", "fill=\"#0F172A\"");
            assert_eq!(labels.len(), 4, "{case}: {labels:?}");
            let line_px = px(&style, 12.0 * style.text_scale);
            for pair in labels.windows(2) {
                assert!(pair[1] >= pair[0] + line_px, "{case}: rows overlap: {labels:?}");
            }
            let lowest = labels.iter().fold(f64::MIN, |a, &b| a.max(b));
            assert!(
                lowest + line_px < bar_top,
                "{case}: label at {lowest} over the bar at {bar_top}"
            );
        }
    }

    #[test]
    fn an_error_chart_without_errors_says_so_and_ends() {
        let zero = [(1.0, 0.0), (0.1, 0.0)];
        let curves = ErrorCurves { euler: &zero, rk4: &zero, current: Some((0.1, 0.0)) };
        let text = svg(|area| draw_error_curves(area, &curves, &ChartStyle::default()).unwrap());
        assert!(text.contains("no error to draw"));
        let none = ErrorCurves { euler: &[], rk4: &[], current: None };
        svg(|area| draw_error_curves(area, &none, &ChartStyle::default()).unwrap());
    }

    #[test]
    fn an_error_chart_draws_both_methods_and_their_slopes() {
        let euler = [(1.0, 100.0), (0.1, 10.0), (0.01, 1.0)];
        let rk4 = [(1.0, 1.0), (0.1, 1e-4), (0.01, 1e-8)];
        let curves = ErrorCurves { euler: &euler, rk4: &rk4, current: Some((0.1, 1e-4)) };
        let text = svg(|area| draw_error_curves(area, &curves, &ChartStyle::default()).unwrap());
        assert!(text.contains("Euler: slope 1") && text.contains("RK4: slope 4"));
        assert!(text.contains("Time step (s)") && text.contains("Apogee error (m)"));
    }
}
