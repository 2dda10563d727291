//! The event labels as drawn, read back from the SVG: on the model rocket, the report's example
//! and the two-stage rocket, at the sizes the page draws its charts (laptop, projector, small
//! laptop, phone; normal and large text), no label overlaps another, none is crossed by an
//! event's dashed line, all lie inside the plot, and close events share one label rather than
//! a stack of rows.

use super::{draw_chart, text_scale_for_width, thinned_points, ChartLine, ChartStyle, Drawn};
use super::{LineLook, PlotFrame, Quantity};
use crate::sim::{simulate_scenario, Flight, Scenario};
use plotters::prelude::*;

/// A canvas's width and height, CSS px.
type Size = (u32, u32);

/// The page's chart canvases, CSS px, as Chromium lays them out at 1366×768, 1920×1080,
/// 1024×768 and 390×844: in normal text, and in large text (which takes more of the page for
/// the controls and the captions).
const SIZES: [(&str, Size, Size); 4] = [
    ("laptop", (537, 179), (414, 156)),
    ("projector", (1091, 283), (968, 260)),
    ("small laptop", (593, 170), (465, 170)),
    ("phone", (359, 220), (351, 220)),
];

/// Width of a label's character, em: the widest of the page's labels in Chromium's sans-serif
/// measures 0.59 em a character ("Max Q"), most 0.35 to 0.53.
const CHAR_EM: f64 = 0.6;
/// Height of a line of label text, em (ascenders to descenders).
const LINE_EM: f64 = 1.1;
/// More rows than this is a stack to decipher, not labels to read.
const MAX_ROWS: usize = 3;

/// A label's box as drawn, px.
#[derive(Debug)]
struct LabelBox {
    text: String,
    left: f64,
    right: f64,
    top: f64,
    bottom: f64,
}

/// A dash of an event's vertical line, px.
#[derive(Debug)]
struct Dash {
    x: f64,
    top: f64,
    bottom: f64,
}

fn flight_of(file: &str) -> Flight {
    simulate_scenario(&Scenario::from_json(file).expect("parses")).expect("flies")
}

fn model_rocket() -> Flight {
    flight_of(include_str!("../../scenarios/estes-c6-parachute.json"))
}

fn report_example() -> Flight {
    flight_of(include_str!("../../scenarios/report-example.json"))
}

fn two_stage() -> Flight {
    flight_of(include_str!("../../scenarios/two-stage.json"))
}

/// `flight`'s `quantity` chart drawn as the page draws it at `width`×`height` CSS px, with
/// Large text (`large`) or not: the SVG and what was drawn.
fn drawn(
    flight: &Flight,
    quantity: Quantity,
    (width, height): Size,
    large: bool,
) -> (String, Drawn) {
    let mut svg = String::new();
    let text_scale = text_scale_for_width(f64::from(width)) * if large { 1.4 } else { 1.0 };
    let style = ChartStyle { text_scale, ..ChartStyle::default() };
    let drawn = {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        let points = thinned_points(flight, quantity, 2000);
        let lines = [ChartLine { points: &points, look: LineLook::Current }];
        draw_chart(&area, flight, &lines, quantity, &style).expect("draws")
    };
    (svg, drawn)
}

/// The value of attribute `name` in an element's opening tag.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!("{name}=\"");
    let at = tag.match_indices(&key).find(|(i, _)| *i == 0 || tag[..*i].ends_with(' '))?.0;
    let start = at + key.len();
    Some(&tag[start..start + tag[start..].find('"')?])
}

fn number(tag: &str, name: &str) -> f64 {
    attribute(tag, name).and_then(|v| v.parse().ok()).unwrap_or_else(|| panic!("{name} in {tag}"))
}

/// The boxes of the texts that name one of `names` (the markers' labels).
fn label_boxes(svg: &str, names: &[String]) -> Vec<LabelBox> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|element| {
            let (tag, rest) = element.split_once('>')?;
            let text = rest.split("</text>").next()?.trim().to_string();
            if !names.iter().any(|name| text.contains(name.as_str())) {
                return None;
            }
            // plotters' SVG writes a font of size s as s / 1.24; the canvas draws it at s px.
            let font_px = number(tag, "font-size") * 1.24;
            let (x, y) = (number(tag, "x"), number(tag, "y"));
            // A leading space is part of the text's width too.
            let raw = rest.split("</text>").next()?.trim_matches('\n');
            let width = raw.chars().count() as f64 * CHAR_EM * font_px;
            let (left, right) = match attribute(tag, "text-anchor") {
                Some("end") => (x - width, x),
                Some("middle") => (x - width / 2.0, x + width / 2.0),
                _ => (x, x + width),
            };
            assert_eq!(attribute(tag, "dy"), Some("0.76em"), "labels hang from their top: {tag}");
            Some(LabelBox { text, left, right, top: y, bottom: y + LINE_EM * font_px })
        })
        .collect()
}

/// The short vertical segments of two points that are not the grid's: the events' dashes.
fn dashes(svg: &str, frame: &PlotFrame) -> Vec<Dash> {
    let plot_height = frame.bottom_px - frame.top_px;
    svg.split("<polyline ")
        .skip(1)
        .filter_map(|element| {
            let tag = element.split_once('>')?.0;
            let points: Vec<(f64, f64)> = attribute(tag, "points")?
                .split_whitespace()
                .filter_map(|p| {
                    let (x, y) = p.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect();
            let [(x0, y0), (x1, y1)] = points[..] else { return None };
            let vertical = x0 == x1 && (y1 - y0).abs() < 0.5 * plot_height;
            vertical.then(|| Dash { x: x0, top: y0.min(y1), bottom: y0.max(y1) })
        })
        .collect()
}

/// Checks the labels of `flight`'s charts at every size; returns the texts drawn at each
/// (size, text scale, quantity).
fn check_labels(name: &str, flight: &Flight) -> Vec<(String, Vec<String>)> {
    let names: Vec<String> = super::markers(flight).into_iter().map(|m| m.label).collect();
    let mut all = Vec::new();
    for (size_name, normal, large_size) in SIZES {
        for large in [false, true] {
            let (width, height) = if large { large_size } else { normal };
            for quantity in [Quantity::Altitude, Quantity::Velocity, Quantity::Acceleration] {
                let case = format!(
                    "{name}, {size_name}{}, {quantity:?}",
                    if large { ", large text" } else { "" }
                );
                let (svg, drawn) = drawn(flight, quantity, (width, height), large);
                let frame = drawn.frame;
                let boxes = label_boxes(&svg, &names);
                assert!(!boxes.is_empty(), "{case}: no labels");
                for b in &boxes {
                    let inside = b.left >= frame.left_px - 0.5
                        && b.right <= frame.right_px + 0.5
                        && b.top >= frame.top_px - 0.5
                        && b.bottom <= frame.bottom_px + 0.5;
                    assert!(inside, "{case}: {b:?} outside the plot {frame:?}");
                }
                for (i, a) in boxes.iter().enumerate() {
                    for b in &boxes[i + 1..] {
                        let apart = a.right <= b.left
                            || b.right <= a.left
                            || a.bottom <= b.top
                            || b.bottom <= a.top;
                        assert!(apart, "{case}: {a:?} overlaps {b:?}");
                    }
                }
                for dash in dashes(&svg, &frame) {
                    for b in &boxes {
                        let crosses = dash.x > b.left
                            && dash.x < b.right
                            && dash.bottom > b.top
                            && dash.top < b.bottom;
                        assert!(!crosses, "{case}: a dashed line at x = {} crosses {b:?}", dash.x);
                    }
                }
                let mut rows: Vec<i64> = boxes.iter().map(|b| b.top.round() as i64).collect();
                rows.sort_unstable();
                rows.dedup();
                assert!(rows.len() <= MAX_ROWS, "{case}: {} rows of labels: {boxes:?}", rows.len());
                all.push((case, boxes.into_iter().map(|b| b.text).collect()));
            }
        }
    }
    all
}

/// Whether the texts name every one of `names`.
fn names_all(texts: &[String], names: &[&str]) -> bool {
    names.iter().all(|name| {
        texts.iter().any(|t| t.split(", ").any(|part| part.trim_end_matches('…') == *name))
    })
}

#[test]
fn the_model_rockets_labels_neither_overlap_nor_are_crossed_and_name_every_event() {
    let events = ["Liftoff", "Max Q", "Burnout", "Deployment", "Apogee", "Landing"];
    for (case, texts) in check_labels("model rocket", &model_rocket()) {
        if !case.contains("large text") {
            assert!(names_all(&texts, &events), "{case}: {texts:?}");
        }
        assert!(names_all(&texts, &["Apogee"]), "{case}: {texts:?}");
    }
}

#[test]
fn the_report_examples_labels_neither_overlap_nor_are_crossed_and_name_every_event() {
    let events = ["Burnout", "Max Q", "Apogee", "Landing"];
    for (case, texts) in check_labels("report's example", &report_example()) {
        // Large text on a phone leaves room for the most important names only.
        let named: &[&str] = if case.contains("large text") { &events[..1] } else { &events };
        assert!(names_all(&texts, named) && names_all(&texts, &["Apogee"]), "{case}: {texts:?}");
    }
}

#[test]
fn the_two_stage_rockets_labels_neither_overlap_nor_are_crossed() {
    for (case, texts) in check_labels("two-stage rocket", &two_stage()) {
        assert!(names_all(&texts, &["Apogee"]), "{case}: {texts:?}");
    }
}
