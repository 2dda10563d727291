//! The page's canvas backend against plotters-canvas, which it replaced: the same
//! drawing on both gives the same pixels. Run in headless Chrome by scripts/check.
#![cfg(target_arch = "wasm32")]

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use rocket_sim::ui::Canvas2dBackend;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

fn canvas() -> HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    canvas.set_width(640);
    canvas.set_height(400);
    document.body().unwrap().append_child(&canvas).unwrap();
    canvas
}

/// Every kind of drawing call: a mesh with labels (rotated ones among them), lines, dashed and
/// filled shapes, circles, pixels and text in several colours, alphas, sizes and anchors.
fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) {
    area.fill(&WHITE).unwrap();
    let mut chart = ChartBuilder::on(area)
        .caption("Altitude", ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(0f64..10f64, -1.2f64..1.2f64)
        .unwrap();
    chart.configure_mesh().x_desc("time (s)").y_desc("altitude (km)").draw().unwrap();
    let wave = (0..=200).map(|i| f64::from(i) / 20.0).map(|t| (t, t.sin()));
    chart.draw_series(LineSeries::new(wave, BLUE.stroke_width(3))).unwrap();
    let faint = (0..=50).map(|i| f64::from(i) / 5.0).map(|t| (t, 0.5 * t.cos()));
    chart.draw_series(LineSeries::new(faint, RED.mix(0.4).stroke_width(2))).unwrap();
    chart
        .draw_series((0..10).map(|i| Circle::new((f64::from(i), 0.9), 4, GREEN.filled())))
        .unwrap();
    chart.draw_series((0..10).map(|i| Circle::new((f64::from(i), -0.9), 5, BLACK))).unwrap();
    chart
        .draw_series([Rectangle::new([(6.0, 0.2), (8.0, 0.6)], MAGENTA.mix(0.3).filled())])
        .unwrap();
    chart.draw_series([Rectangle::new([(1.0, -0.6), (3.0, -0.2)], CYAN)]).unwrap();
    chart
        .draw_series([Polygon::new(vec![(4.0, 0.0), (5.0, 0.8), (6.0, 0.0)], YELLOW.mix(0.5))])
        .unwrap();
    let label = ("serif", 16).into_font().color(&RED);
    let rotated = ("sans-serif", 14).into_font().transform(FontTransform::Rotate90);
    area.draw(&Text::new("burnout", (300, 120), label)).unwrap();
    area.draw(&Text::new("apogee", (500, 150), rotated)).unwrap();
    area.draw_pixel((10, 10), &BLACK).unwrap();
    area.present().unwrap();
}

fn pixels(canvas: &HtmlCanvasElement) -> Vec<u8> {
    let context: CanvasRenderingContext2d =
        canvas.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    context.get_image_data(0.0, 0.0, 640.0, 400.0).unwrap().data().0
}

#[wasm_bindgen_test]
fn the_page_backend_draws_the_same_pixels_as_plotters_canvas() {
    let (reference, ours) = (canvas(), canvas());
    draw(&CanvasBackend::with_canvas_object(reference.clone()).unwrap().into_drawing_area());
    draw(&Canvas2dBackend::new(ours.clone()).unwrap().into_drawing_area());
    let (expected, drawn) = (pixels(&reference), pixels(&ours));
    let inked = expected.chunks(4).filter(|p| p[0] < 250 || p[1] < 250 || p[2] < 250).count();
    assert!(inked > 10_000, "the reference drawing has {inked} inked pixels");
    let differing = expected.chunks(4).zip(drawn.chunks(4)).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} pixels differ");
}
