//! The scenario kept across reloads and visits, and in the address (its fragment), so that a
//! reload restores it, reopening the page finds it again, and a copied link reproduces it.
//!
//! Three copies: this tab's (`sessionStorage`, which a reload keeps and other tabs do not
//! share), this browser's (`localStorage`, the last change in any tab, for the next visit) and
//! the address's. At start: a reload restores this tab's copy; a link opened (typed, clicked,
//! pasted) wins over what this browser stored; a plain visit restores this browser's copy. A
//! copy that does not read is reported and the page starts from the report's example, without
//! overwriting what was stored until the user changes something. All three follow
//! [`SAVE_DELAY`] after the last change, and at once when the page is left or hidden
//! (`pagehide`, `visibilitychange`), so that a slider drag does not write them on every tick;
//! the address by `history.replaceState` (so the back button is not flooded, and within
//! browsers' limits on how often it may be called: Safari refuses more than 100 calls in 30 s).

use super::clock;
use super::link::{from_fragment, to_fragment};
use super::state::AppState;
use crate::share::{from_stored, to_stored, FRAGMENT_PREFIX};
use crate::sim::Scenario;
use leptos::prelude::*;
use std::cell::Cell;
use std::time::Duration;
use wasm_bindgen::JsCast;

/// The `localStorage` key of the stored scenario.
const STORAGE_KEY: &str = "rocket-sim.scenario";

/// How long after the last change the scenario is stored and put in the address.
const SAVE_DELAY: Duration = Duration::from_millis(300);

/// The scenario to start from, and a notice if a link or a stored entry could not be read.
pub struct Restored {
    /// The scenario.
    pub scenario: Scenario,
    /// What could not be read, in one line.
    pub notice: Option<String>,
}

/// This browser's storage (every tab's).
fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

/// This tab's storage (kept by a reload, not shared with other tabs).
fn tab_storage() -> Option<web_sys::Storage> {
    web_sys::window()?.session_storage().ok().flatten()
}

fn stored_in(storage: Option<web_sys::Storage>) -> Option<String> {
    storage.and_then(|s| s.get_item(STORAGE_KEY).ok().flatten())
}

fn fragment() -> String {
    web_sys::window().and_then(|w| w.location().hash().ok()).unwrap_or_default()
}

/// Whether this page load is a reload (not a link opened or typed).
fn is_reload() -> bool {
    let Some(performance) = clock::performance() else { return false };
    let entries = performance.get_entries_by_type("navigation");
    let timing = entries.get(0).dyn_into::<web_sys::PerformanceNavigationTiming>().ok();
    timing.is_some_and(|t| t.type_() == web_sys::NavigationType::Reload)
}

/// The scenario the page starts from: this tab's on a reload, the link's, what this browser
/// stored, or the report's example.
pub async fn restore() -> Restored {
    let tab = is_reload().then(|| stored_in(tab_storage())).flatten();
    if let Some(Ok(scenario)) = tab.map(|text| from_stored(&text)) {
        return Restored { scenario, notice: None };
    }
    let hash = fragment();
    if hash.trim_start_matches('#').starts_with(FRAGMENT_PREFIX) {
        return match from_fragment(&hash).await {
            Ok(scenario) => Restored { scenario, notice: None },
            Err(error) => Restored {
                scenario: Scenario::default(),
                notice: Some(format!("The rocket in this link could not be opened: {error}. Showing the starting rocket instead.")),
            },
        };
    }
    match stored_in(storage()).map(|text| from_stored(&text)) {
        Some(Ok(scenario)) => Restored { scenario, notice: None },
        Some(Err(error)) => Restored {
            scenario: Scenario::default(),
            notice: Some(format!("The rocket saved in this browser could not be restored: {error}. Starting from the starting rocket (the original report’s example).")),
        },
        None => Restored { scenario: Scenario::default(), notice: None },
    }
}

thread_local! {
    /// How many times the address has been asked for: the link deflates in the background,
    /// and only the latest request may write the address.
    static ADDRESS_REQUESTS: Cell<u64> = const { Cell::new(0) };
}

/// Replaces the address's fragment with `scenario`'s, without a new history entry, and
/// returns that fragment (without `#`); an earlier request still deflating then leaves the
/// address alone.
async fn write_address(scenario: Scenario) -> String {
    let request = ADDRESS_REQUESTS.with(|n| {
        n.set(n.get() + 1);
        n.get()
    });
    let fragment = to_fragment(&scenario).await;
    let Some(window) = web_sys::window() else { return fragment };
    let url = format!("#{fragment}");
    let latest = ADDRESS_REQUESTS.with(Cell::get) == request;
    if latest && window.location().hash().ok().as_deref() != Some(url.as_str()) {
        if let Ok(history) = window.history() {
            let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url));
        }
    }
    fragment
}

/// Puts `state`'s scenario in the address, in the background.
fn update_address(state: AppState) {
    let scenario = state.scenario.get_untracked();
    leptos::task::spawn_local(async move {
        write_address(scenario).await;
    });
}

/// The link to the current scenario (and the address brought up to date): built from the
/// page's address rather than read back, in case the browser refused the update.
pub async fn current_link(state: AppState) -> String {
    let fragment = write_address(state.scenario.get_untracked()).await;
    let Some(location) = web_sys::window().map(|w| w.location()) else { return String::new() };
    let part = |p: Result<String, wasm_bindgen::JsValue>| p.unwrap_or_default();
    let (origin, path, query) =
        (part(location.origin()), part(location.pathname()), part(location.search()));
    format!("{origin}{path}{query}#{fragment}")
}

/// Stores `state`'s scenario for this tab and this browser and puts it in the address.
fn save(state: AppState) {
    let text = state.scenario.with_untracked(to_stored);
    for storage in [tab_storage(), storage()].into_iter().flatten() {
        let _ = storage.set_item(STORAGE_KEY, &text);
    }
    update_address(state);
}

/// Keeps the scenario stored and in the address from now on, and follows a link pasted into
/// the address bar of the open page.
pub fn keep(state: AppState) {
    // Only the address at start: what was stored stays until the user changes something
    // (a damaged link must not overwrite this browser's rocket with the report's example).
    // After the first frame's charts (a task queued from the frame's callbacks runs after its
    // drawing): forming the link would otherwise delay the first chart.
    request_animation_frame(move || set_timeout(move || update_address(state), Duration::ZERO));
    let pending = StoredValue::new(None::<TimeoutHandle>);
    let flush = move || {
        if let Some(handle) = pending.get_value() {
            handle.clear();
            pending.set_value(None);
            save(state);
        }
    };
    Effect::new(move |first: Option<()>| {
        state.scenario.track();
        if first.is_none() {
            return;
        }
        if let Some(handle) = pending.get_value() {
            handle.clear();
        }
        let later = move || {
            pending.set_value(None);
            save(state);
        };
        pending.set_value(set_timeout_with_handle(later, SAVE_DELAY).ok());
    });
    let on_hide = window_event_listener(leptos::ev::pagehide, move |_| flush());
    let on_hidden = window_event_listener(leptos::ev::visibilitychange, move |_| flush());
    let on_link = window_event_listener(leptos::ev::hashchange, move |_| {
        leptos::task::spawn_local(follow_link(state));
    });
    on_cleanup(move || {
        on_hide.remove();
        on_hidden.remove();
        on_link.remove();
    });
}

/// Shows the rocket of a link pasted into the open page's address bar.
async fn follow_link(state: AppState) {
    match from_fragment(&fragment()).await {
        Ok(scenario) if state.scenario.with_untracked(|s| *s == scenario) => {}
        Ok(scenario) => {
            state.notice.set(None);
            state.replace(scenario);
        }
        Err(error) => {
            state.notice.set(Some(format!("The rocket in this link could not be opened: {error}.")))
        }
    }
}
