//! The side and top views of a flight off the vertical (the current one and the pinned ones),
//! with the last dispersion's landings on the top view; shown only when a flight leaves the
//! vertical.

use super::result_actions::wind_at_anemometer;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use crate::analysis::landing::{ellipse_outline, landing_spread};
use crate::chart::{
    describe_view, draw_side_view, draw_top_view, GroundFlight, GroundView, LineLook, TopMarks,
};
use crate::sim::Flight;
use leptos::prelude::*;
use std::sync::Arc;

/// Points around the ellipse.
const ELLIPSE_POINTS: usize = 72;

/// The side and top views.
#[component]
pub fn GroundViews() -> impl IntoView {
    let state = expect_context::<AppState>();
    // The flights drawn: the current one first, then every pinned one that flew.
    let flights = Memo::new(move |_| {
        let mut all: Vec<(Arc<Flight>, LineLook)> = Vec::new();
        if let Some(shown) = state.shown.get() {
            all.push((shown.flight.clone(), LineLook::Current));
        }
        for pinned in state.pinned.get() {
            if let Ok(shared) = &pinned.flight {
                all.push((shared.flight.clone(), LineLook::Pinned(pinned.look)));
            }
        }
        all
    });
    // The last dispersion's landings and their ellipse, if they are of this rocket: worked out
    // when the run or the rocket changes, not at every drawing.
    let spread = Memo::new(move |_| {
        let landings: Vec<[f64; 2]> = state.flight_inputs.with(|(rocket, _)| {
            state.last_dispersion.with(|run| {
                run.as_ref()
                    .filter(|run| run.rocket == *rocket)
                    .map(|run| run.landings_m.clone())
                    .unwrap_or_default()
            })
        });
        let ellipse = landing_spread(&landings, 0.0)
            .map(|s| ellipse_outline(&s, ELLIPSE_POINTS))
            .unwrap_or_default();
        Arc::new((landings, ellipse))
    });
    let side = move |area: &_, style: &_| {
        let all = flights.get();
        draw_side_view(area, &drawn(&all), style).map_err(|e| e.to_string())
    };
    let top = move |area: &_, style: &_| {
        let all = flights.get();
        let wind_m_s = state.flight_inputs.with(|(rocket, _)| wind_at_anemometer(&rocket.wind));
        let spread = spread.get();
        let (landings, ellipse) = (&spread.0, &spread.1);
        let marks = TopMarks { wind_m_s, landings_m: landings, ellipse_m: ellipse };
        draw_top_view(area, &drawn(&all), &marks, style).map_err(|e| e.to_string())
    };
    let describe = move |view: GroundView| {
        let units = state.units.get();
        let summary = state.shown.get().map(|f| f.flight.summary.clone()).unwrap_or_default();
        describe_view(view, &summary, units)
    };
    view! {
        <Show when=move || state.off_the_vertical.get()>
            <section class="ground-views" data-testid="ground-views" aria-label="Where it goes">
                <h2>"Where it goes"</h2>
                <ToolCanvas test_id="side-view" label=Signal::derive(move || describe(GroundView::Side)) paint=side />
                <ToolCanvas test_id="top-view" label=Signal::derive(move || describe(GroundView::Top)) paint=top />
            </section>
        </Show>
    }
}

/// The flights as the views take them.
fn drawn(all: &[(Arc<Flight>, LineLook)]) -> Vec<GroundFlight<'_>> {
    all.iter().map(|(flight, look)| GroundFlight { flight, look: *look }).collect()
}
