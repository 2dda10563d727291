//! Where a flight goes over the ground: the side view (altitude against the horizontal
//! distance from the pad) and the top view (the ground track, north up, with the pad, the
//! apogee, the landing point, the wind's arrow, and a dispersion's landings with their 95 %
//! ellipse). Generic over the backend, as the other charts.

use super::analysis::{cartesian, mesh, px};
use super::draw::{look_style, ChartStyle, LineLook, APOGEE_COLOR, FONT, INK};
use crate::sim::{EventKind, Flight, Track, Units};
use crate::units::Dimension;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

/// One flight in the views, and how it is drawn.
#[derive(Clone, Copy, Debug)]
pub struct GroundFlight<'a> {
    /// The flight (its track: empty for a vertical one, drawn over the pad).
    pub flight: &'a Flight,
    /// Its look, as in the time charts.
    pub look: LineLook,
}

/// What the top view draws besides the flights.
#[derive(Clone, Copy, Debug, Default)]
pub struct TopMarks<'a> {
    /// The wind's velocity at the pad's height (east, north), m/s: its arrow.
    pub wind_m_s: Option<[f64; 2]>,
    /// A dispersion's landings (east, north), m.
    pub landings_m: &'a [[f64; 2]],
    /// Their 95 % ellipse's outline (east, north), m.
    pub ellipse_m: &'a [(f64, f64)],
}

/// Most points of a line: the views are a few hundred pixels wide.
const MAX_POINTS: usize = 600;
const LANDING_COLOR: RGBColor = RGBColor(190, 18, 60);
const PAD_COLOR: RGBColor = RGBColor(15, 23, 42);
const SPREAD_COLOR: RGBColor = RGBColor(100, 116, 139);

/// The (east, north, altitude) points of `flight`, at most [`MAX_POINTS`] of them evenly
/// chosen, the last always kept.
fn path(flight: &Flight) -> Vec<(f64, f64, f64)> {
    let n = flight.samples.len();
    let stride = n.div_ceil(MAX_POINTS).max(1);
    let at = |i: usize| {
        let track = flight.track.get(i).copied().unwrap_or_default();
        (track.east_m, track.north_m, flight.samples[i].altitude_m)
    };
    let mut points: Vec<_> = (0..n).step_by(stride).map(at).collect();
    if n > 0 && (n - 1) % stride != 0 {
        points.push(at(n - 1));
    }
    points
}

/// `lo..hi` with 8 % room on each side (a span of 10 m around the middle if empty).
fn padded(lo: f64, hi: f64) -> Range<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi - lo < 1e-9 {
        let middle = if lo.is_finite() { lo } else { 0.0 };
        return middle - 5.0..middle + 5.0;
    }
    let pad = 0.08 * (hi - lo);
    lo - pad..hi + pad
}

/// Draws `points` (in the chart's coordinates) in `look`.
fn draw_line<DB: DrawingBackend, X, Y>(
    chart: &mut ChartContext<DB, Cartesian2d<X, Y>>,
    points: Vec<(f64, f64)>,
    look: LineLook,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (color, dash) = look_style(look);
    let width = if look == LineLook::Current { 2.5 } else { 2.0 };
    let stroke = color.stroke_width(px(style, width) as u32);
    match dash {
        Some((on, off)) => {
            let (on, off) = (px(style, on) as u32, px(style, off) as u32);
            chart.draw_series(DashedLineSeries::new(points, on, off, stroke))?;
        }
        None => {
            chart.draw_series(LineSeries::new(points, stroke))?;
        }
    }
    Ok(())
}

fn title(label: &str, units: Units) -> String {
    format!("{label} ({})", Dimension::Length.unit(units))
}

/// The horizontal line the side view looks across, as the (east, north) unit vector of its
/// positive direction: from the pad towards where `flight` lands, or (landing on the pad) its
/// apogee; east if it never leaves the pad. Distances along it keep their sign, so that a
/// rocket that weathercocks upwind and drifts back past the pad is drawn doing so.
fn side_axis(flight: Option<&Flight>) -> [f64; 2] {
    let away = |kind| {
        flight.and_then(|f| f.event(kind)).map(|e| e.track).filter(|t| t.distance_m() > 1e-9)
    };
    match away(EventKind::Landing).or_else(|| away(EventKind::Apogee)) {
        Some(track) => [track.east_m / track.distance_m(), track.north_m / track.distance_m()],
        None => [1.0, 0.0],
    }
}

/// Draws the side view: each flight's altitude against its distance from the pad along the
/// current flight's line from the pad to its landing point (`side_axis`).
pub fn draw_side_view<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    flights: &[GroundFlight],
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let units = style.units;
    let shown = |m: f64| Dimension::Length.shown(m, units);
    let current = flights.iter().find(|f| f.look == LineLook::Current);
    let [ux, uy] = side_axis(current.map(|f| f.flight));
    let along = |east_m: f64, north_m: f64| shown(east_m * ux + north_m * uy);
    let paths: Vec<Vec<(f64, f64)>> = flights
        .iter()
        .map(|f| path(f.flight).iter().map(|&(e, n, z)| (along(e, n), shown(z))).collect())
        .collect();
    let all = paths.iter().flatten();
    let (x_lo, x_hi) = all.clone().fold((0.0, 0.0), |(lo, hi), p| (p.0.min(lo), p.0.max(hi)));
    let y_hi = all.map(|p| p.1).fold(0.0, f64::max);
    let y_range = 0.0..padded(0.0, y_hi).end;
    let mut chart = cartesian(area, padded(x_lo, x_hi), y_range, style)?;
    let towards = crate::units::compass_point(libm::atan2(ux, uy).to_degrees());
    let x_desc = title(&format!("Distance from the pad towards {towards}"), units);
    mesh(&mut chart, &x_desc, &title("Altitude", units), style)?;
    // Pinned flights first, the current one on top.
    for (flight, points) in flights.iter().zip(paths).rev() {
        draw_line(&mut chart, points, flight.look, style)?;
    }
    if let Some(event) = current.and_then(|f| f.flight.event(EventKind::Apogee)) {
        let at = (along(event.track.east_m, event.track.north_m), shown(event.at.altitude_m));
        let dot = Circle::new(at, px(style, 5.0) as i32, APOGEE_COLOR.filled());
        chart.draw_series(std::iter::once(dot))?;
    }
    area.present()
}

/// The ranges of a top view of `points` (east, north, shown units) on a plot `width_px` by
/// `height_px`: the pad and every point inside, one metre the same length across and up.
fn square_ranges(points: &[(f64, f64)], width_px: f64, height_px: f64) -> (Range<f64>, Range<f64>) {
    let (mut e_lo, mut e_hi, mut n_lo, mut n_hi) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for &(e, n) in points {
        (e_lo, e_hi, n_lo, n_hi) = (e_lo.min(e), e_hi.max(e), n_lo.min(n), n_hi.max(n));
    }
    let (e, n) = (padded(e_lo, e_hi), padded(n_lo, n_hi));
    let per_px =
        ((e.end - e.start) / width_px.max(1.0)).max((n.end - n.start) / height_px.max(1.0));
    let grow = |r: Range<f64>, px: f64| {
        let middle = 0.5 * (r.start + r.end);
        let half = 0.5 * per_px * px;
        middle - half..middle + half
    };
    (grow(e, width_px), grow(n, height_px))
}

/// Draws the top view: each flight's ground track (north up), the pad, the current flight's
/// apogee and landing point, the wind's arrow and a dispersion's landings with their ellipse.
pub fn draw_top_view<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    flights: &[GroundFlight],
    marks: &TopMarks,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let units = style.units;
    let shown = |m: f64| Dimension::Length.shown(m, units);
    let tracks: Vec<Vec<(f64, f64)>> = flights
        .iter()
        .map(|f| path(f.flight).iter().map(|&(e, n, _)| (shown(e), shown(n))).collect())
        .collect();
    let mut extent: Vec<(f64, f64)> = tracks.iter().flatten().copied().collect();
    extent.extend(marks.landings_m.iter().map(|&[e, n]| (shown(e), shown(n))));
    extent.extend(marks.ellipse_m.iter().map(|&(e, n)| (shown(e), shown(n))));
    let (width, height) = area.dim_in_pixel();
    // The plot's size: what the label areas and margins (as `cartesian` sets them) leave.
    let (left, bottom) = (px(style, 74.0 * style.text_scale), px(style, 36.0 * style.text_scale));
    let plot_w = f64::from(width) - left - px(style, 24.0);
    let plot_h = f64::from(height) - bottom - px(style, 16.0);
    let (e_range, n_range) = square_ranges(&extent, plot_w, plot_h);
    let mut chart = cartesian(area, e_range.clone(), n_range.clone(), style)?;
    let (x_desc, y_desc) = (title("East of the pad", units), title("North of the pad", units));
    mesh(&mut chart, &x_desc, &y_desc, style)?;
    let dot = px(style, 2.0) as i32;
    let spread = SPREAD_COLOR.mix(0.6).filled();
    let landings =
        marks.landings_m.iter().map(|&[e, n]| Circle::new((shown(e), shown(n)), dot, spread));
    chart.draw_series(landings)?;
    if !marks.ellipse_m.is_empty() {
        let outline = marks.ellipse_m.iter().map(|&(e, n)| (shown(e), shown(n)));
        chart.draw_series(LineSeries::new(
            outline,
            SPREAD_COLOR.stroke_width(px(style, 1.5) as u32),
        ))?;
    }
    for (flight, points) in flights.iter().zip(tracks).rev() {
        draw_line(&mut chart, points, flight.look, style)?;
    }
    let pad = Cross::new(
        (0.0, 0.0),
        px(style, 6.0) as i32,
        PAD_COLOR.stroke_width(px(style, 2.0) as u32),
    );
    chart.draw_series(std::iter::once(pad))?;
    if let Some(current) = flights.iter().find(|f| f.look == LineLook::Current) {
        let place = |track: Track| (shown(track.east_m), shown(track.north_m));
        if let Some(event) = current.flight.event(EventKind::Apogee) {
            let apogee =
                Circle::new(place(event.track), px(style, 5.0) as i32, APOGEE_COLOR.filled());
            chart.draw_series(std::iter::once(apogee))?;
        }
        if let Some(event) = current.flight.event(EventKind::Landing) {
            let landing = Circle::new(
                place(event.track),
                px(style, 6.0) as i32,
                LANDING_COLOR.stroke_width(px(style, 2.5) as u32),
            );
            chart.draw_series(std::iter::once(landing))?;
        }
    }
    if let Some(wind) = marks.wind_m_s.filter(|w| w[0] != 0.0 || w[1] != 0.0) {
        let landing = flights
            .iter()
            .find(|f| f.look == LineLook::Current)
            .and_then(|f| f.flight.event(EventKind::Landing))
            .map_or((0.0, 0.0), |e| (shown(e.track.east_m), shown(e.track.north_m)));
        draw_wind_arrow(&chart, wind, (e_range, n_range), landing, style)?;
    }
    area.present()
}

/// The wind's arrow in the corner of the view farthest from `avoid` (the landing point),
/// pointing where the wind blows, with its speed under it.
fn draw_wind_arrow<DB: DrawingBackend, X, Y>(
    chart: &ChartContext<DB, Cartesian2d<X, Y>>,
    wind_m_s: [f64; 2],
    (e, n): (Range<f64>, Range<f64>),
    avoid: (f64, f64),
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let speed = (wind_m_s[0] * wind_m_s[0] + wind_m_s[1] * wind_m_s[1]).sqrt();
    let (ux, uy) = (wind_m_s[0] / speed, wind_m_s[1] / speed);
    // An eighth of the view long, its middle in from a corner.
    let length = 0.125 * (e.end - e.start).min(n.end - n.start);
    let inset = 1.1 * length;
    let corners = [
        (e.start + inset, n.end - inset),
        (e.end - inset, n.end - inset),
        (e.start + inset, n.start + 1.6 * inset),
        (e.end - inset, n.start + 1.6 * inset),
    ];
    let away = |c: &(f64, f64)| (c.0 - avoid.0).powi(2) + (c.1 - avoid.1).powi(2);
    let centre =
        corners.into_iter().max_by(|a, b| away(a).total_cmp(&away(b))).unwrap_or(corners[0]);
    let tail = (centre.0 - ux * length / 2.0, centre.1 - uy * length / 2.0);
    let head = (centre.0 + ux * length / 2.0, centre.1 + uy * length / 2.0);
    // Barbs 0.5 rad either side of the shaft: cos 0.5 and sin 0.5.
    const COS_BARB: f64 = 0.877_582_561_890_372_8;
    const SIN_BARB: f64 = 0.479_425_538_604_203;
    let barb = |side: f64| {
        let (c, s) = (COS_BARB, side * SIN_BARB);
        let (bx, by) = (-(ux * c - uy * s), -(ux * s + uy * c));
        (head.0 + 0.35 * length * bx, head.1 + 0.35 * length * by)
    };
    let plot = chart.plotting_area();
    let stroke = INK.stroke_width(px(style, 2.0) as u32);
    plot.draw(&PathElement::new(vec![tail, head], stroke))?;
    plot.draw(&PathElement::new(vec![barb(1.0), head, barb(-1.0)], stroke))?;
    let label = format!("Wind {}", Dimension::Speed.format(speed, style.units));
    let font = (FONT, px(style, 12.0 * style.text_scale)).into_font().color(&INK);
    let below = (centre.0 - 0.9 * length, centre.1 - 0.75 * length);
    plot.draw(&Text::new(label, below, font))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate_scenario, Launch, Scenario, Wind};
    use plotters::backend::SVGBackend;

    fn tilted(azimuth_deg: f64) -> Flight {
        let mut scenario = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        scenario.launch = Launch { rail_length_m: 1.0, angle_deg: 15.0, azimuth_deg };
        scenario.wind = Wind { speed_m_s: 4.0, from_deg: 270.0, ..Wind::default() };
        simulate_scenario(&Scenario { ..scenario }).unwrap()
    }

    #[test]
    fn the_side_view_looks_across_the_landing_line_keeping_the_side_of_the_pad() {
        // Weathercocked into a west wind, the breeze's model rocket climbs west of the pad and
        // drifts back past it to land east: its apogee is at a negative distance.
        let breeze = crate::presets::preset("model-rocket-breeze").unwrap().scenario.clone();
        let flight = simulate_scenario(&breeze).unwrap();
        let [ux, uy] = side_axis(Some(&flight));
        assert!((ux - 1.0).abs() < 1e-9 && uy.abs() < 1e-9, "towards the east: {ux} {uy}");
        let apogee = flight.event(EventKind::Apogee).unwrap().track;
        assert!(apogee.east_m * ux + apogee.north_m * uy < -10.0, "{apogee:?}");
        // A flight that never leaves the pad looks across towards the east.
        assert_eq!(side_axis(None), [1.0, 0.0]);
        let vertical = simulate_scenario(&Scenario::default()).unwrap();
        assert_eq!(side_axis(Some(&vertical)), [1.0, 0.0]);
    }

    #[test]
    fn a_top_view_keeps_a_metre_the_same_length_across_and_up() {
        let (e, n) = square_ranges(&[(0.0, 0.0), (500.0, 40.0)], 400.0, 200.0);
        let (per_px_e, per_px_n) = ((e.end - e.start) / 400.0, (n.end - n.start) / 200.0);
        assert!((per_px_e / per_px_n - 1.0).abs() < 1e-12, "{e:?} {n:?}");
        assert!(e.start < 0.0 && e.end > 500.0 && n.start < 0.0 && n.end > 40.0);
    }

    #[test]
    fn both_views_draw_a_tilted_flight_with_its_marks_and_a_pinned_one() {
        let (current, pinned) = (tilted(90.0), tilted(180.0));
        let flights = [
            GroundFlight { flight: &current, look: LineLook::Current },
            GroundFlight { flight: &pinned, look: LineLook::Pinned(0) },
        ];
        let mut side = String::new();
        draw_side_view(
            &SVGBackend::with_string(&mut side, (500, 300)).into_drawing_area(),
            &flights,
            &ChartStyle::default(),
        )
        .unwrap();
        assert!(
            side.contains("Distance from the pad towards E (m)") && side.contains("Altitude (m)")
        );
        let marks = TopMarks {
            wind_m_s: Some([4.0, 0.0]),
            landings_m: &[[300.0, 10.0], [320.0, -20.0]],
            ellipse_m: &[(280.0, 0.0), (340.0, 0.0)],
        };
        let mut top = String::new();
        draw_top_view(
            &SVGBackend::with_string(&mut top, (500, 400)).into_drawing_area(),
            &flights,
            &marks,
            &ChartStyle::default(),
        )
        .unwrap();
        assert!(top.contains("East of the pad (m)") && top.contains("Wind 4 m/s"), "{top}");
        // The current flight's line and the pinned one's colour.
        assert!(top.contains("#1D4ED8") || top.contains("#1d4ed8"));
        assert!(top.to_lowercase().contains(&super::super::draw::line_css(LineLook::Pinned(0)).0));
    }
}
