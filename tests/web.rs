//! Browser tests: the mounted app in headless Chrome (wasm-bindgen-test).
//!
//! Run with `cargo test --target wasm32-unknown-unknown --test web` (scripts/check does).
//! Physics is tested natively; these check the wiring: inputs → simulation → charts/summary.
#![cfg(target_arch = "wasm32")]

use leptos::prelude::*;
use rocket_sim::controls::{ControlId, Field, Slider};
use rocket_sim::sim::Scenario;
use rocket_sim::ui::{AppState, Page};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web_sys::{
    CanvasRenderingContext2d, Element, HtmlCanvasElement, HtmlInputElement, HtmlSelectElement,
};

wasm_bindgen_test_configure!(run_in_browser);

fn document() -> web_sys::Document {
    web_sys::window().unwrap().document().unwrap()
}

/// Mounts a fresh page on the report's example in its own 1 100 px wide container (without
/// the browser storage and address the app keeps, so that tests do not share state) and
/// returns the container and the page's state.
async fn mount_page() -> (Element, AppState) {
    let root = document().create_element("div").unwrap();
    root.set_attribute("style", "width: 1100px").unwrap();
    document().body().unwrap().append_child(&root).unwrap();
    let (sender, receiver) = std::sync::mpsc::channel();
    leptos::mount::mount_to(root.clone().unchecked_into(), move || {
        let state = AppState::new(Scenario::default());
        provide_context(state);
        sender.send(state).unwrap();
        view! { <Page /> }
    })
    .forget();
    let state = receiver.recv().unwrap();
    // The charts first draw when their ResizeObservers report a size, in the next frame.
    next_frame().await;
    settle().await;
    (root, state)
}

async fn mount_app() -> Element {
    mount_page().await.0
}

async fn next_frame() {
    for _ in 0..2 {
        let promise = js_sys::Promise::new(&mut |resolve, _| {
            web_sys::window().unwrap().request_animation_frame(&resolve).unwrap();
        });
        wasm_bindgen_futures::JsFuture::from(promise).await.unwrap();
    }
}

/// Lets effects run and the canvases redraw.
async fn settle() {
    for _ in 0..3 {
        leptos::task::tick().await;
        let promise = js_sys::Promise::new(&mut |resolve, _| {
            web_sys::window()
                .unwrap()
                .set_timeout_with_callback_and_timeout_and_arguments_0(&resolve, 0)
                .unwrap();
        });
        wasm_bindgen_futures::JsFuture::from(promise).await.unwrap();
    }
}

fn by_test_id<T: JsCast>(root: &Element, id: &str) -> T {
    root.query_selector(&format!("[data-testid='{id}']"))
        .unwrap()
        .unwrap_or_else(|| panic!("no element {id}"))
        .dyn_into::<T>()
        .unwrap_or_else(|_| panic!("{id} has another type"))
}

fn text_of(root: &Element, id: &str) -> String {
    by_test_id::<Element>(root, id).text_content().unwrap_or_default()
}

/// A fingerprint of every chart's pixels.
fn chart_hashes(root: &Element) -> Vec<u64> {
    ["altitude", "velocity", "acceleration"]
        .iter()
        .map(|id| {
            let canvas: HtmlCanvasElement = by_test_id(root, &format!("chart-{id}"));
            let context: CanvasRenderingContext2d =
                canvas.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
            let pixels = context
                .get_image_data(0.0, 0.0, f64::from(canvas.width()), f64::from(canvas.height()))
                .unwrap()
                .data();
            assert!(pixels.iter().any(|&byte| byte < 200), "chart {id} is blank");
            pixels.iter().fold(0xcbf29ce484222325u64, |hash, &byte| {
                (hash ^ u64::from(byte)).wrapping_mul(0x100000001b3)
            })
        })
        .collect()
}

async fn type_into(root: &Element, id: &str, text: &str) {
    let input: HtmlInputElement = by_test_id(root, id);
    input.set_value(text);
    input.dispatch_event(&web_sys::Event::new("input").unwrap()).unwrap();
    settle().await;
}

async fn select_integrator(root: &Element, id: &str) {
    let select: HtmlSelectElement = by_test_id(root, "integrator");
    select.set_value(id);
    select.dispatch_event(&web_sys::Event::new("change").unwrap()).unwrap();
    settle().await;
}

#[wasm_bindgen_test]
async fn mounts_with_three_painted_charts_and_the_report_summary() {
    let root = mount_app().await;
    assert_eq!(chart_hashes(&root).len(), 3);
    assert_eq!(text_of(&root, "summary-apogee"), "40 070 m");
    assert_eq!(text_of(&root, "summary-burnout-time"), "100 s");
    assert_eq!(text_of(&root, "outcome"), "Flew and landed");
}

#[wasm_bindgen_test]
async fn every_input_repaints_the_charts_and_updates_the_summary() {
    let root = mount_app().await;
    select_integrator(&root, "euler").await;
    let changes = [
        ("initial-mass-number", "1100"),
        ("fuel-mass-number", "450"),
        ("thrust-number", "25000"),
        ("burn-rate-number", "4"),
        ("drag-coefficient-number", "0.3"),
        ("cross-sectional-area-number", "0.4"),
        // Under Euler (first order) a coarser step visibly changes the flight.
        ("time-step-number", "1"),
    ];
    for (id, value) in changes {
        let (charts_before, summary_before) = (chart_hashes(&root), text_of(&root, "summary"));
        type_into(&root, id, value).await;
        let charts_after = chart_hashes(&root);
        assert!(
            charts_before.iter().zip(&charts_after).all(|(a, b)| a != b),
            "{id}: charts not repainted"
        );
        assert_ne!(text_of(&root, "summary"), summary_before, "{id}: summary not updated");
    }
}

#[wasm_bindgen_test]
async fn slider_input_events_repaint_and_sync_the_number_box() {
    let root = mount_app().await;
    let before = chart_hashes(&root);
    let thrust = Slider::for_field(Field::Thrust);
    let position = thrust.position_of(10_000.0);
    type_into(&root, "thrust-slider", &position.to_string()).await;
    let number: HtmlInputElement = by_test_id(&root, "thrust-number");
    assert_eq!(number.value(), "10 000");
    assert_ne!(chart_hashes(&root), before);
}

#[wasm_bindgen_test]
async fn the_integrator_selector_changes_the_flight() {
    let root = mount_app().await;
    type_into(&root, "time-step-number", "1").await;
    let (before, apogee) = (chart_hashes(&root), text_of(&root, "summary-apogee"));
    select_integrator(&root, "euler").await;
    assert_ne!(text_of(&root, "summary-apogee"), apogee);
    assert_ne!(chart_hashes(&root), before);
}

#[wasm_bindgen_test]
async fn invalid_input_shows_its_message_and_keeps_the_charts() {
    let root = mount_app().await;
    let before = chart_hashes(&root);
    type_into(&root, "fuel-mass-number", "2000").await;
    let message = text_of(&root, "fuel-mass-error");
    assert!(message.contains("more than the 2 000 kg of fuel"), "{message}");
    assert_eq!(chart_hashes(&root), before, "charts must keep the last valid flight");
    assert_eq!(text_of(&root, "summary-apogee"), "40 070 m");
    type_into(&root, "fuel-mass-number", "500").await;
    type_into(&root, "time-step-number", "").await;
    assert!(text_of(&root, "time-step-error").contains("enter a number"));
    type_into(&root, "time-step-number", "0.00001").await;
    assert!(
        text_of(&root, "time-step-error").contains("too small"),
        "{}",
        text_of(&root, "time-step-error")
    );
    assert_eq!(chart_hashes(&root), before);
    type_into(&root, "time-step-number", "0.1").await;
    assert_eq!(text_of(&root, "fuel-mass-error"), "");
    assert_eq!(text_of(&root, "time-step-error"), "");
}

#[wasm_bindgen_test]
async fn controls_write_the_scenario_signal_and_follow_it() {
    let (root, state) = mount_page().await;
    type_into(&root, "thrust-number", "25 000").await;
    type_into(&root, "drag-coefficient-number", "0,3").await;
    let scenario = state.scenario.get_untracked();
    assert_eq!(Field::Thrust.value(&scenario), Some(25_000.0));
    assert_eq!(Field::DragCoefficient.value(&scenario), Some(0.3));
    // The other way: the scenario changes, the box and the slider follow.
    state.scenario.update(|s| s.area_m2 = 0.25);
    settle().await;
    let area: HtmlInputElement = by_test_id(&root, "cross-sectional-area-number");
    assert_eq!(area.value(), "0.25");
    let slider: HtmlInputElement = by_test_id(&root, "cross-sectional-area-slider");
    let expected = Slider::for_field(Field::Area).position_of(0.25);
    assert_eq!(slider.value(), expected.to_string());
    // A thrust-curve motor sets the thrust: the control shows the motor's figures instead.
    let two_stage = rocket_sim::presets::preset("two-stage").unwrap().scenario.clone();
    state.replace(two_stage.clone());
    settle().await;
    assert_eq!(state.scenario.get_untracked(), two_stage);
    let figure = text_of(&root, "thrust-figure");
    assert!(figure.contains("peak") && figure.contains("set by the motor"), "{figure}");
}

#[wasm_bindgen_test]
async fn an_invalid_typed_value_keeps_the_last_valid_flight_and_its_slider() {
    let (root, state) = mount_page().await;
    let before = (chart_hashes(&root), state.scenario.get_untracked());
    let slider: HtmlInputElement = by_test_id(&root, "time-step-slider");
    let position = slider.value();
    for typed in ["abc", "20", "1,500"] {
        type_into(&root, "time-step-number", typed).await;
        assert_eq!(slider.value(), position, "{typed}: the slider moved");
        assert_eq!(chart_hashes(&root), before.0, "{typed}: charts changed");
        assert!(!text_of(&root, "time-step-error").is_empty(), "{typed}: no message");
        let note = text_of(&root, "stale-note");
        assert!(note.contains("Time step"), "{typed}: {note}");
        // Text that does not parse leaves the scenario as it was; a number out of range is
        // kept in it (it is what the user typed) and refused by validation.
        if typed == "abc" {
            assert_eq!(state.scenario.get_untracked(), before.1);
        }
    }
    type_into(&root, "time-step-number", "0.1").await;
    assert_eq!(text_of(&root, "time-step-error"), "");
    assert_eq!(slider.value(), position);
}

#[wasm_bindgen_test]
async fn a_relation_error_is_shown_at_the_field_just_changed() {
    let (root, state) = mount_page().await;
    type_into(&root, "initial-mass-number", "400").await;
    assert!(text_of(&root, "initial-mass-error").contains("500 kg of fuel"));
    assert_eq!(text_of(&root, "fuel-mass-error"), "");
    type_into(&root, "initial-mass-number", "1000").await;
    type_into(&root, "fuel-mass-number", "1500").await;
    assert!(text_of(&root, "fuel-mass-error").contains("1 500 kg of fuel"));
    assert_eq!(text_of(&root, "initial-mass-error"), "");
    assert_eq!(state.last_changed.get_untracked(), Some(ControlId::Field(Field::FuelMass)));
}

#[wasm_bindgen_test]
async fn typed_text_of_a_control_that_goes_away_is_dropped() {
    let (root, state) = mount_page().await;
    type_into(&root, "thrust-number", "lots").await;
    assert!(!text_of(&root, "thrust-error").is_empty());
    let c6 = rocket_sim::sim::MotorSpec::Builtin { name: "C6".into() };
    state.edit(ControlId::Motor(0), |s| rocket_sim::edits::set_motor(s, 0, c6));
    settle().await;
    assert_eq!(text_of(&root, "thrust-error"), "", "the thrust is now set by the motor");
    assert!(state.stale_reason().is_none(), "{:?}", state.stale_reason());
}

#[wasm_bindgen_test]
async fn the_drag_coefficient_scales_a_cd_mach_table_without_losing_its_shape() {
    let (_root, state) = mount_page().await;
    let transonic = rocket_sim::presets::preset("transonic-h242").unwrap().scenario.clone();
    state.replace(transonic.clone());
    let cd = ControlId::Field(Field::DragCoefficient);
    for value in [0.0, 0.9, 0.31, 0.42] {
        state.set_number(cd, value);
        assert_eq!(Field::DragCoefficient.value(&state.scenario.get_untracked()), Some(value));
    }
    // Back at the table's own low-speed Cd after 0 and three scalings: the same table.
    assert_eq!(state.scenario.get_untracked().drag, transonic.drag);
}

fn click(root: &Element, selector: &str) {
    let element: web_sys::HtmlElement = root
        .query_selector(selector)
        .unwrap()
        .unwrap_or_else(|| panic!("no {selector}"))
        .dyn_into()
        .unwrap();
    element.click();
}

fn lines_drawn(root: &Element) -> Vec<String> {
    ["altitude", "velocity", "acceleration"]
        .iter()
        .map(|id| {
            let canvas: Element = by_test_id(root, &format!("chart-{id}"));
            canvas.get_attribute("data-lines").unwrap_or_default()
        })
        .collect()
}

fn count(root: &Element, selector: &str) -> u32 {
    root.query_selector_all(selector).unwrap().length()
}

#[wasm_bindgen_test]
async fn pinning_keeps_a_flight_drawn_named_and_tabled_until_removed() {
    let (root, state) = mount_page().await;
    assert_eq!(lines_drawn(&root), ["1", "1", "1"]);
    click(&root, "[data-testid='pin']");
    settle().await;
    assert_eq!(state.scenario.get_untracked().pinned.len(), 1);
    assert_eq!(lines_drawn(&root), ["2", "2", "2"]);
    let before = chart_hashes(&root);
    type_into(&root, "thrust-number", "15000").await;
    assert_ne!(chart_hashes(&root), before, "the current flight redraws beside the pinned one");
    assert_eq!(lines_drawn(&root), ["2", "2", "2"], "the pinned flight stays");
    let legend =
        root.query_selector("[data-testid='legend-pinned'] .legend-name").unwrap().unwrap();
    assert_eq!(legend.text_content().unwrap(), "Thrust 20 000 N");
    assert_eq!(count(&root, "[data-testid='compare-pinned']"), 1);
    let table = text_of(&root, "compare-table");
    assert!(table.contains("Thrust 20 000 N") && table.contains("40 070 m"), "{table}");
    click(&root, "[data-testid='pin']");
    settle().await;
    assert_eq!(count(&root, "[data-testid='legend-pinned']"), 2);
    // Removing the first leaves the second, drawn in its own colour still.
    let second = rocket_sim::chart::line_css(rocket_sim::chart::LineLook::Pinned(1)).0;
    click(&root, "[data-testid='legend-pinned'] button");
    settle().await;
    let pinned = state.scenario.get_untracked().pinned;
    assert_eq!(pinned.len(), 1);
    assert_eq!(Field::Thrust.value(&pinned[0]), Some(15_000.0));
    let swatch =
        root.query_selector("[data-testid='legend-pinned'] .swatch line").unwrap().unwrap();
    assert_eq!(
        swatch.get_attribute("stroke"),
        Some(second),
        "the remaining flight kept its colour"
    );
    click(&root, "[data-testid='clear-pins']");
    settle().await;
    assert!(state.scenario.get_untracked().pinned.is_empty());
    assert_eq!(lines_drawn(&root), ["1", "1", "1"]);
    let comparison: web_sys::HtmlElement = by_test_id(&root, "comparison");
    assert!(comparison.hidden(), "no table without pinned flights");
}

#[wasm_bindgen_test]
async fn five_pinned_flights_at_most() {
    let (root, state) = mount_page().await;
    for _ in 0..7 {
        click(&root, "[data-testid='pin']");
        settle().await;
    }
    assert_eq!(state.scenario.get_untracked().pinned.len(), rocket_sim::sim::MAX_PINNED);
    let pin: web_sys::HtmlButtonElement = by_test_id(&root, "pin");
    assert!(pin.disabled() && pin.text_content().unwrap().contains("5 of 5"));
}

#[wasm_bindgen_test]
async fn us_units_change_what_is_shown_and_typed_but_not_the_scenario() {
    let (root, state) = mount_page().await;
    let select: HtmlSelectElement = by_test_id(&root, "units");
    select.set_value("us");
    select.dispatch_event(&web_sys::Event::new("change").unwrap()).unwrap();
    settle().await;
    let thrust: HtmlInputElement = by_test_id(&root, "thrust-number");
    assert_eq!(thrust.value(), "4 496.18");
    assert!(text_of(&root, "summary-apogee").ends_with(" ft"));
    assert_eq!(Field::Thrust.value(&state.scenario.get_untracked()), Some(20_000.0));
    type_into(&root, "thrust-number", "5000").await;
    let thrust_n = Field::Thrust.value(&state.scenario.get_untracked()).unwrap();
    assert!((thrust_n - 5000.0 * 4.448_221_615_260_5).abs() < 1e-9, "{thrust_n}");
    select.set_value("si");
    select.dispatch_event(&web_sys::Event::new("change").unwrap()).unwrap();
    settle().await;
    assert!(text_of(&root, "summary-apogee").ends_with(" m"));
    let thrust: HtmlInputElement = by_test_id(&root, "thrust-number");
    assert_eq!(thrust.value(), "22 241.1");
}

/// A scenario with a tilted rail, wind and a parachute, as a file holds it.
fn windy_scenario() -> Scenario {
    Scenario::from_json(include_str!("scenarios/budget-fixed-step-windy.json")).unwrap()
}

#[wasm_bindgen_test]
async fn links_deflated_by_the_browser_read_back_in_the_browser() {
    use rocket_sim::ui::link::{from_fragment, to_fragment};
    for scenario in [Scenario::default(), windy_scenario()] {
        let fragment = to_fragment(&scenario).await;
        assert_eq!(from_fragment(&fragment).await, Ok(scenario.clone()), "{fragment}");
        assert_eq!(from_fragment(&format!("#{fragment}")).await, Ok(scenario));
    }
    // The report's example in a short link, as natively (share.rs's tests).
    let fragment = to_fragment(&Scenario::default()).await;
    assert!(fragment.len() < 160, "{} characters: {fragment}", fragment.len());
    web_sys::console::log_1(
        &format!("the windy scenario's link: {}", to_fragment(&windy_scenario()).await).into(),
    );
}

#[wasm_bindgen_test]
async fn a_link_deflated_natively_reads_in_the_browser() {
    // Written by `rocket_sim::share::to_fragment` (miniz_oxide); share.rs's native tests check
    // that it still writes exactly this.
    let native = include_str!("links/windy-miniz.txt").trim();
    assert_eq!(rocket_sim::ui::link::from_fragment(native).await, Ok(windy_scenario()));
    // What a browser without a compressor writes: stored blocks.
    use rocket_sim::share::{fragment_of_deflated, link_json, stored_deflate};
    let stored = fragment_of_deflated(&stored_deflate(&link_json(&windy_scenario())));
    assert_eq!(rocket_sim::ui::link::from_fragment(&stored).await, Ok(windy_scenario()));
}

#[wasm_bindgen_test]
async fn a_browser_without_the_streams_writes_stored_links_and_says_it_cannot_open_them() {
    use rocket_sim::share::ShareError;
    use rocket_sim::ui::link::{from_fragment, to_fragment};
    let window = web_sys::window().unwrap();
    let hidden = ["CompressionStream", "DecompressionStream"]
        .map(|name| (name, js_sys::Reflect::get(&window, &name.into()).unwrap()));
    for (name, _) in &hidden {
        js_sys::Reflect::delete_property(&window, &(*name).into()).unwrap();
    }
    let fragment = to_fragment(&windy_scenario()).await;
    let opened = from_fragment(&fragment).await;
    for (name, value) in &hidden {
        js_sys::Reflect::set(&window, &(*name).into(), value).unwrap();
    }
    assert_eq!(opened, Err(ShareError::Unsupported));
    // Its link opens where the streams are.
    assert_eq!(from_fragment(&fragment).await, Ok(windy_scenario()));
}

#[wasm_bindgen_test]
async fn cut_edited_and_bomb_links_are_refused_in_the_browser() {
    use rocket_sim::share::{fragment_of_deflated, ShareError};
    use rocket_sim::ui::link::{from_fragment, to_fragment};
    let fragment = to_fragment(&Scenario::default()).await;
    let cut = &fragment[..fragment.len() / 2];
    assert_eq!(from_fragment(cut).await, Err(ShareError::Damaged));
    assert_eq!(from_fragment("s=abc$def").await, Err(ShareError::Damaged));
    assert_eq!(from_fragment("s=AAAA").await, Err(ShareError::Damaged));
    assert_eq!(from_fragment("section-2").await, Err(ShareError::NoScenario));
    // 5 MiB of spaces deflate to a few kilobytes; inflating stops at the 4 MiB limit.
    let spaces = rocket_sim::share::link_json(&Scenario::default())
        .into_iter()
        .chain(std::iter::repeat_n(b' ', 5 * 1024 * 1024))
        .collect::<Vec<u8>>();
    let bomb = fragment_of_deflated(&deflate_in_the_browser(&spaces).await);
    assert!(bomb.len() < 16 * 1024, "{} characters", bomb.len());
    assert_eq!(from_fragment(&bomb).await, Err(ShareError::Damaged));
}

/// `bytes` deflated (raw) by the browser's `CompressionStream`, through JavaScript.
async fn deflate_in_the_browser(bytes: &[u8]) -> Vec<u8> {
    let deflate = js_sys::Function::new_with_args(
        "bytes",
        "return new Response(new Blob([bytes]).stream()\
           .pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer()",
    );
    let array = js_sys::Uint8Array::from(bytes);
    let promise: js_sys::Promise = deflate.call1(&JsValue::NULL, &array).unwrap().unchecked_into();
    let buffer = wasm_bindgen_futures::JsFuture::from(promise).await.unwrap();
    js_sys::Uint8Array::new(&buffer).to_vec()
}
