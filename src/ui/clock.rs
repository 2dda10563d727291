//! The page's clock: the browser's `performance.now()`, which the tools' time budgets, the
//! core's timing and the charts' render marks read.

/// The browser's `Performance`, where it has one.
pub fn performance() -> Option<web_sys::Performance> {
    web_sys::window()?.performance()
}

/// Milliseconds since the page started loading (0 without `Performance`).
pub fn now_ms() -> f64 {
    performance().map_or(0.0, |p| p.now())
}
