//! A visible banner for panics: the page must never go blank without saying why.

use wasm_bindgen::JsCast;

/// Id of the banner element that `index.html` provides (hidden until needed).
const BANNER_ID: &str = "fatal-error";
/// Id of the loading notice in `index.html`.
const LOADING_ID: &str = "loading";

/// Installs a panic hook that logs to the console and shows the banner.
pub fn install() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show(&format!("The simulator stopped because of an internal error: {info}. Reload the page to start again."));
    }));
}

/// Shows `message` in the banner.
pub fn show(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(banner) = document.get_element_by_id(BANNER_ID) {
        banner.set_text_content(Some(message));
        if let Ok(banner) = banner.dyn_into::<web_sys::HtmlElement>() {
            banner.set_hidden(false);
        }
    }
}

/// Removes the "loading" notice once the app is about to mount.
pub fn remove_loading_notice() {
    let notice =
        web_sys::window().and_then(|w| w.document()).and_then(|d| d.get_element_by_id(LOADING_ID));
    if let Some(notice) = notice {
        notice.remove();
    }
}
