//! One chart: a canvas redrawn whenever the flight on show, the pinned flights, the units or
//! the canvas's size change, with a crosshair at the readout's time that the pointer (hover,
//! touch) and the arrow keys move.

use super::canvas::{draw_on_canvas, Overlay};
use super::comparison::swatch;
use super::help::{Help, Term};
use super::panic_banner;
use super::readout::Readout;
use super::resize::observe_size;
use super::state::{AppState, Cursor};
use crate::chart::{describe, LineLook, PlotFrame, Quantity};
use crate::page::pinned::SharedFlight;
use leptos::ev::{KeyboardEvent, PointerEvent};
use leptos::html::Canvas;
use leptos::prelude::*;

/// Text size of the charts with "Large text" on.
pub const LARGE_TEXT_SCALE: f64 = 1.4;

/// Key presses that move a focused chart's readout: a hundredth of the time axis per arrow
/// press, a tenth with Shift or per Page key, Home and End to the ends.
fn moved_cursor(key: &str, shift: bool, at_s: Option<f64>, frame: &PlotFrame) -> Option<f64> {
    let span = frame.t_end_s - frame.t_start_s;
    let step = if shift { span / 10.0 } else { span / 100.0 };
    let at = at_s.unwrap_or(frame.t_start_s);
    let next = match key {
        "ArrowRight" | "ArrowUp" => at + step,
        "ArrowLeft" | "ArrowDown" => at - step,
        "PageUp" => at + span / 10.0,
        "PageDown" => at - span / 10.0,
        "Home" => frame.t_start_s,
        "End" => frame.t_end_s,
        _ => return None,
    };
    Some(next.clamp(frame.t_start_s, frame.t_end_s))
}

/// A chart of `quantity` against time.
#[component]
pub fn ChartCanvas(
    /// What to plot.
    quantity: Quantity,
    /// The flight (`None` draws nothing).
    flight: Signal<Option<SharedFlight>>,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let canvas_ref = NodeRef::<Canvas>::new();
    // The canvas's CSS size as a ResizeObserver reports it, rather than read from the layout
    // at each draw: that read forced a layout of the page (changed by the summary) on every
    // slider tick.
    let size = observe_size(canvas_ref);
    let frame = RwSignal::new(None::<PlotFrame>);
    Effect::new(move |_| {
        let (Some(canvas), Some(flight), Some(size)) = (canvas_ref.get(), flight.get(), size.get())
        else {
            return;
        };
        // A chart inside a closed <details> has no box: drawing it would be wasted work on
        // every slider tick. Opening it resizes it, which draws it then.
        if size.width == 0.0 {
            return;
        }
        let text_scale = if state.large_text.get() { LARGE_TEXT_SCALE } else { 1.0 };
        let report = state.report_run.get();
        let drawn = state.pinned.with(|pinned| {
            let units = state.units.get();
            let overlay = Overlay { pinned, units, text_scale, report: report.as_deref() };
            draw_on_canvas(&canvas, &flight, quantity, size, overlay)
        });
        match drawn {
            Ok(drawn) => frame.set(Some(drawn)),
            Err(message) => panic_banner::show(&format!(
                "The {} chart could not be drawn: {message}",
                quantity.id()
            )),
        }
    });
    let point_at = move |ev: &PointerEvent| {
        if let Some(frame) = frame.get_untracked() {
            let t_s = frame.time_at(f64::from(ev.offset_x()));
            state.cursor.set(Some(Cursor { t_s, chart: quantity, by_keyboard: false }));
        }
    };
    let leave = move |ev: PointerEvent| {
        // A mouse that leaves takes the readout with it; a finger lifted leaves it to read.
        if ev.pointer_type() == "mouse" {
            state.cursor.set(None);
        }
    };
    let keydown = move |ev: KeyboardEvent| {
        let Some(frame) = frame.get_untracked() else { return };
        if ev.key() == "Escape" {
            state.cursor.set(None);
            return;
        }
        let at = state.cursor.get_untracked().map(|c| c.t_s);
        if let Some(t_s) = moved_cursor(&ev.key(), ev.shift_key(), at, &frame) {
            ev.prevent_default();
            state.cursor.set(Some(Cursor { t_s, chart: quantity, by_keyboard: true }));
        }
    };
    let crosshair_left = move || {
        let (Some(frame), Some(t_s)) = (frame.get(), state.cursor.get().map(|c| c.t_s)) else {
            return None;
        };
        let inside = (frame.t_start_s..=frame.t_end_s).contains(&t_s);
        inside.then(|| format!("{:.1}px", frame.x_of(t_s)))
    };
    let crosshair_top = move || frame.get().map(|f| format!("{:.1}px", f.top_px));
    let crosshair_height =
        move || frame.get().map(|f| format!("{:.1}px", (f.bottom_px - f.top_px).max(0.0)));
    let description = move || {
        let pinned = state.pinned.with(|p| p.iter().filter(|p| p.flight.is_ok()).count());
        flight
            .with(|f| f.as_ref().map(|f| describe(&f.flight, quantity, state.units.get(), pinned)))
    };
    let heading = move || {
        let units = state.units.get();
        flight.with(|f| match f {
            Some(f) => quantity.heading_of(&f.flight, units),
            None => quantity.heading(units),
        })
    };
    // The velocity chart off the vertical: each line's look before its part of the heading.
    let two_lines =
        move || flight.with(|f| f.as_ref().is_some_and(|f| quantity.with_path_speed(&f.flight)));
    let caption = move || match two_lines() {
        true => {
            let [vertical, along] = Quantity::two_line_heading(state.units.get());
            view! {
                <span class="caption-legend" data-testid="velocity-legend">
                    {swatch(LineLook::Current)}" "{vertical}" "{swatch(LineLook::PathSpeed)}" "{along}
                </span>
            }
            .into_any()
        }
        false => heading().into_any(),
    };
    view! {
        <figure class="chart">
            <figcaption>
                {caption}
                {match quantity {
                    Quantity::Mach => Some(view! { <Help term=Term::Mach /> }),
                    Quantity::DynamicPressure => Some(view! { <Help term=Term::DynamicPressure /> }),
                    _ => None,
                }}
            </figcaption>
            <div class="plot">
                <canvas
                    node_ref=canvas_ref
                    id=format!("chart-{}", quantity.id())
                    data-testid=format!("chart-{}", quantity.id())
                    role="img"
                    tabindex="0"
                    aria-label=description
                    on:pointermove=move |ev| point_at(&ev)
                    on:pointerdown=move |ev| point_at(&ev)
                    on:pointerleave=leave
                    on:keydown=keydown
                ></canvas>
                <div
                    class="crosshair"
                    aria-hidden="true"
                    hidden=move || crosshair_left().is_none()
                    style:left=crosshair_left
                    style:top=crosshair_top
                    style:height=crosshair_height
                ></div>
                <Readout chart=quantity frame=frame />
            </div>
        </figure>
    }
}
