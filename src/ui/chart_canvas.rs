//! One chart: a canvas redrawn whenever the flight on show or the window size changes.

use super::canvas::draw_on_canvas;
use super::panic_banner;
use super::state::SharedPlot;
use crate::chart::Quantity;
use leptos::html::Canvas;
use leptos::prelude::*;

/// A chart of `quantity` against time.
#[component]
pub fn ChartCanvas(
    /// What to plot.
    quantity: Quantity,
    /// The flight and its points (`None` draws nothing).
    plot: Signal<Option<SharedPlot>>,
    /// Changes when the window is resized, so the canvas is resized too.
    viewport: Signal<u32>,
) -> impl IntoView {
    let canvas_ref = NodeRef::<Canvas>::new();
    Effect::new(move |_| {
        viewport.track();
        let (Some(canvas), Some(plot)) = (canvas_ref.get(), plot.get()) else {
            return;
        };
        // A chart inside a closed <details> has no box: drawing it would be wasted work on
        // every slider tick. Opening it bumps `viewport`, which draws it then.
        if canvas.client_width() == 0 {
            return;
        }
        if let Err(message) = draw_on_canvas(&canvas, &plot, quantity) {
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
