//! An element's CSS size as a signal, from a ResizeObserver.

use super::canvas::CssSize;
use leptos::html::Canvas;
use leptos::prelude::*;
use send_wrapper::SendWrapper;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast;
use web_sys::{ResizeObserver, ResizeObserverEntry};

/// The content-box size of the canvas behind `target`, updated whenever it changes (window
/// resized, a `<details>` opened or closed, the layout reflowed); `None` until first known.
/// The observer reports a new size once per frame at most and costs nothing in between, where
/// reading `clientWidth` at each draw would force a layout.
pub fn observe_size(target: NodeRef<Canvas>) -> ReadSignal<Option<CssSize>> {
    let (size, set_size) = signal(None);
    Effect::new(move |_| {
        let Some(canvas) = target.get() else {
            return;
        };
        let on_resize = Closure::<dyn FnMut(js_sys::Array)>::new(move |entries: js_sys::Array| {
            let last = entries.iter().last().and_then(|e| e.dyn_into::<ResizeObserverEntry>().ok());
            if let Some(entry) = last {
                let rect = entry.content_rect();
                set_size.set(Some(CssSize { width: rect.width(), height: rect.height() }));
            }
        });
        let Ok(observer) = ResizeObserver::new(on_resize.as_ref().unchecked_ref()) else {
            // No ResizeObserver (very old browsers): the size at mount, never updated.
            let (width, height) = (canvas.client_width(), canvas.client_height());
            set_size.set(Some(CssSize { width: f64::from(width), height: f64::from(height) }));
            return;
        };
        observer.observe(&canvas);
        let owned = SendWrapper::new((observer, on_resize));
        on_cleanup(move || owned.0.disconnect());
    });
    size
}
