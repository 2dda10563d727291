//! The rocket's side drawing, to scale: body, nose of its profile, fins, the centre of gravity
//! (the black-and-white disc flyers draw) and the centre of pressure (a red dot). Generic over
//! the backend; the outline is a pure function of the shape.

use super::analysis::px;
use super::draw::{ChartStyle, AXIS_COLOR, FONT, INK};
use crate::sim::barrowman::NoseShape;
use crate::sim::shape::RocketShape;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::f64::consts::PI;

/// Points of the nose's upper profile from its tip to its base, (x from the tip, radius), m.
const NOSE_POINTS: usize = 24;

/// The nose's radius at `x_m` from its tip, for a nose of `length_m` on a body of radius
/// `radius_m` (tangent ogive, parabola K = 1 and LD-Haack as OpenRocket draws them, Niskanen
/// 2009, §3.1.2).
pub fn nose_radius_m(shape: NoseShape, x_m: f64, length_m: f64, radius_m: f64) -> f64 {
    let x = (x_m / length_m).clamp(0.0, 1.0);
    match shape {
        NoseShape::Cone => radius_m * x,
        NoseShape::Ogive => {
            let rho = (radius_m * radius_m + length_m * length_m) / (2.0 * radius_m);
            let from_base = length_m * (1.0 - x);
            (rho * rho - from_base * from_base).max(0.0).sqrt() + radius_m - rho
        }
        NoseShape::Parabolic => radius_m * (2.0 * x - x * x),
        NoseShape::VonKarman => {
            // θ = acos(1 − 2x); sin 2θ / 2 = sin θ cos θ, written without a sine (the page's
            // only one would bring the bundle its argument reduction).
            let cos_theta = 1.0 - 2.0 * x;
            let sin_cos = cos_theta * (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
            radius_m / PI.sqrt() * (cos_theta.acos() - sin_cos).max(0.0).sqrt()
        }
    }
}

/// The body's upper outline, nose tip to tail, (x from the tip, height above the axis), m.
pub fn body_outline(shape: &RocketShape, radius_m: f64) -> Vec<(f64, f64)> {
    let nose_m = shape.nose.length_m;
    let mut points: Vec<(f64, f64)> = (0..=NOSE_POINTS)
        .map(|i| {
            let x_m = nose_m * i as f64 / NOSE_POINTS as f64;
            (x_m, nose_radius_m(shape.nose.shape, x_m, nose_m, radius_m))
        })
        .collect();
    points.push((shape.length_m, radius_m));
    points
}

/// One fin's outline above the body, (x, height), m: root leading edge, tip leading edge, tip
/// trailing edge, root trailing edge.
pub fn fin_outline(shape: &RocketShape, radius_m: f64) -> [(f64, f64); 4] {
    let f = &shape.fins;
    let tip_m = radius_m + f.span_m;
    [
        (f.position_m, radius_m),
        (f.position_m + f.sweep_m, tip_m),
        (f.position_m + f.sweep_m + f.tip_chord_m, tip_m),
        (f.position_m + f.root_chord_m, radius_m),
    ]
}

/// What the drawing marks along the axis, m from the nose tip.
#[derive(Clone, Copy, Debug)]
pub struct Stations {
    /// The centre of gravity.
    pub cg_m: f64,
    /// The centre of pressure.
    pub cp_m: f64,
}

/// The centre of pressure's colour.
const CP_COLOR: RGBColor = RGBColor(220, 38, 38);
/// The body's fill.
const BODY_FILL: RGBColor = RGBColor(226, 232, 240);

/// Draws `shape` of body radius `radius_m` side on, filling the area's width (or its height,
/// whichever binds) at one scale for both axes, with the CG and the CP marked and labelled.
pub fn draw_rocket<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    shape: &RocketShape,
    radius_m: f64,
    stations: Stations,
    style: &ChartStyle,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.fill(&WHITE)?;
    let (width, height) = area.dim_in_pixel();
    let fins = fin_outline(shape, radius_m);
    let reach_m = fins.iter().map(|p| p.0).fold(shape.length_m, f64::max);
    let half_m = if shape.fins.count > 0 { radius_m + shape.fins.span_m } else { radius_m };
    // One metre in pixels, the same across and along.
    let margin = px(style, 10.0);
    let label_room = px(style, 34.0 * style.text_scale);
    let scale = ((f64::from(width) - 2.0 * margin) / reach_m)
        .min((f64::from(height) - 2.0 * margin - label_room) / (2.0 * half_m));
    let axis_y = margin + half_m * scale;
    let at =
        |(x_m, y_m): (f64, f64)| ((margin + x_m * scale) as i32, (axis_y - y_m * scale) as i32);
    let mirrored =
        |points: &[(f64, f64)]| points.iter().map(|&(x, y)| at((x, -y))).collect::<Vec<_>>();
    let outline = body_outline(shape, radius_m);
    let mut body: Vec<(i32, i32)> = outline.iter().map(|&p| at(p)).collect();
    body.extend(mirrored(&outline).into_iter().rev());
    let edge = AXIS_COLOR.stroke_width(px(style, 1.5) as u32);
    if shape.fins.count > 0 {
        for side in [1.0, -1.0] {
            let fin: Vec<(i32, i32)> = fins.iter().map(|&(x, y)| at((x, side * y))).collect();
            area.draw(&Polygon::new(fin.clone(), BODY_FILL.filled()))?;
            area.draw(&PathElement::new([fin.clone(), vec![fin[0]]].concat(), edge))?;
        }
    }
    area.draw(&Polygon::new(body.clone(), BODY_FILL.filled()))?;
    area.draw(&PathElement::new([body.clone(), vec![body[0]]].concat(), edge))?;
    let mark_px = px(style, 7.0 * style.text_scale);
    draw_cg(area, at((stations.cg_m, 0.0)), mark_px as i32)?;
    area.draw(&Circle::new(at((stations.cp_m, 0.0)), (0.7 * mark_px) as i32, CP_COLOR.filled()))?;
    let font = (FONT, px(style, 13.0 * style.text_scale)).into_font();
    let label_y = (axis_y + half_m * scale + 0.4 * label_room) as i32;
    let (cg_x, cp_x) = (at((stations.cg_m, 0.0)).0, at((stations.cp_m, 0.0)).0);
    // The labels sit under their marks, pushed apart when the marks are close.
    let gap = (px(style, 34.0 * style.text_scale)) as i32;
    let (cg_label_x, cp_label_x) = if (cp_x - cg_x).abs() < gap {
        let mid = (cg_x + cp_x) / 2;
        let sign = if cp_x >= cg_x { 1 } else { -1 };
        (mid - sign * gap / 2, mid + sign * gap / 2)
    } else {
        (cg_x, cp_x)
    };
    let centred = |text: &str, x: i32, color: RGBColor| {
        let shifted = x - (0.3 * font_px(style) * text.len() as f64) as i32;
        Text::new(text.to_string(), (shifted, label_y), font.clone().color(&color))
    };
    area.draw(&centred("CG", cg_label_x, INK))?;
    area.draw(&centred("CP", cp_label_x, CP_COLOR))?;
    area.present()
}

fn font_px(style: &ChartStyle) -> f64 {
    px(style, 13.0 * style.text_scale)
}

/// The centre of gravity's sign: a disc of radius `r` px in quarters, two black, two white.
fn draw_cg<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    r: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    area.draw(&Circle::new((x, y), r, WHITE.filled()))?;
    for side in [1.0, -1.0] {
        let mut wedge = vec![(x, y)];
        wedge.extend((0..=8).map(|i| {
            let (sin, cos) = crate::sim::angles::sin_cos_deg(11.25 * f64::from(i));
            let (dx, dy) = (side * f64::from(r) * cos, side * f64::from(r) * sin);
            (x + dx as i32, y - dy as i32)
        }));
        area.draw(&Polygon::new(wedge, BLACK.filled()))?;
    }
    area.draw(&Circle::new((x, y), r, BLACK.stroke_width(1)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::page::stability::starting_shape;

    #[test]
    fn every_nose_runs_from_a_point_to_the_body() {
        for shape in [NoseShape::Cone, NoseShape::Ogive, NoseShape::Parabolic, NoseShape::VonKarman]
        {
            assert!(nose_radius_m(shape, 0.0, 0.07, 0.012).abs() < 1e-12, "{shape:?} tip");
            assert!(
                (nose_radius_m(shape, 0.07, 0.07, 0.012) - 0.012).abs() < 1e-12,
                "{shape:?} base"
            );
            let mut last = 0.0;
            for i in 1..=10 {
                let r = nose_radius_m(shape, 0.007 * f64::from(i), 0.07, 0.012);
                assert!(r >= last - 1e-15, "{shape:?} grows");
                last = r;
            }
        }
        // The cone is straight; the ogive bulges past it; von Kármán's is half-way in between at
        // its middle (r/√π · √(π/2) = r/√2).
        assert!((nose_radius_m(NoseShape::Cone, 0.035, 0.07, 0.012) - 0.006).abs() < 1e-12);
        assert!(nose_radius_m(NoseShape::Ogive, 0.035, 0.07, 0.012) > 0.006);
        let middle = nose_radius_m(NoseShape::VonKarman, 0.035, 0.07, 0.012);
        assert!((middle - 0.012 / 2f64.sqrt()).abs() < 1e-12, "{middle}");
    }

    #[test]
    fn the_drawing_holds_the_body_the_fins_and_both_marks() {
        let shape = starting_shape(0.000483);
        let mut svg = String::new();
        {
            let area = SVGBackend::with_string(&mut svg, (600, 160)).into_drawing_area();
            let stations = Stations { cg_m: shape.cg_m, cp_m: 0.22 };
            draw_rocket(&area, &shape, 0.0124, stations, &ChartStyle::default()).unwrap();
        }
        assert!(svg.contains("CG\n") && svg.contains("CP\n"), "{svg}");
        assert!(svg.matches("<polygon").count() >= 5, "body, two fins, two quarters");
        assert_eq!(
            fin_outline(&shape, 0.0124)[3].0,
            shape.fins.position_m + shape.fins.root_chord_m
        );
        assert_eq!(body_outline(&shape, 0.0124).last(), Some(&(shape.length_m, 0.0124)));
    }
}
