//! One chart: a canvas redrawn whenever the flight on show or the canvas's size changes.

use super::canvas::draw_on_canvas;
use super::panic_banner;
use super::resize::observe_size;
use super::state::SharedFlight;
use crate::chart::Quantity;
use leptos::html::Canvas;
use leptos::prelude::*;

/// A chart of `quantity` against time.
#[component]
pub fn ChartCanvas(
    /// What to plot.
    quantity: Quantity,
    /// The flight (`None` draws nothing).
    flight: Signal<Option<SharedFlight>>,
) -> impl IntoView {
    let canvas_ref = NodeRef::<Canvas>::new();
    // The canvas's CSS size as a ResizeObserver reports it, rather than read from the layout
    // at each draw: that read forced a layout of the page (changed by the summary) on every
    // slider tick.
    let size = observe_size(canvas_ref);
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
        if let Err(message) = draw_on_canvas(&canvas, &flight, quantity, size) {
            panic_banner::show(&format!(
                "The {} chart could not be drawn: {message}",
                quantity.id()
            ));
        }
    });
    let label = format!("{} ({}) against time (s)", quantity.title(), quantity.unit());
    view! {
        <figure class="chart">
            <figcaption>{format!("{} ({})", quantity.title(), quantity.unit())}</figcaption>
            <canvas
                node_ref=canvas_ref
                id=format!("chart-{}", quantity.id())
                data-testid=format!("chart-{}", quantity.id())
                role="img"
                aria-label=label
            ></canvas>
        </figure>
    }
}
