//! The launch field: the rail's length, tilt and bearing, the wind's speed and bearing, and
//! whether the wind grows with height.

use super::labeled_number::LabeledNumber;
use super::state::AppState;
use crate::controls::ControlId;
use crate::edits::set_wind_grows;
use crate::sim::WindProfile;
use crate::units::compass_point;
use leptos::prelude::*;

/// The rail and the wind.
#[component]
pub fn LaunchControls() -> impl IntoView {
    let state = expect_context::<AppState>();
    let grows = Memo::new(move |_| {
        state.scenario.with(|s| matches!(s.wind.profile, WindProfile::PowerLaw { .. }))
    });
    let toggle = move |ev: leptos::ev::Event| {
        let on = event_target_checked(&ev);
        state.edit(ControlId::WindSpeed, |s| set_wind_grows(s, on));
    };
    // The compass point beside a bearing's box: "(E)".
    let point = move |read: fn(&crate::sim::Scenario) -> f64| {
        move || state.scenario.with(|s| format!("({})", compass_point(read(s))))
    };
    view! {
        <fieldset class="control launch" data-testid="launch-controls">
            <legend>"Launch rail and wind"</legend>
            <div class="launch-settings">
                <LabeledNumber control=ControlId::RailLength label="Launch rail length " />
                <LabeledNumber control=ControlId::RailTilt label="Rail tilt from vertical " />
                <div class="bearing">
                    <LabeledNumber control=ControlId::RailAzimuth label="Tilted towards " />
                    <span class="compass" data-testid="rail-compass">{point(|s| s.launch.azimuth_deg)}</span>
                </div>
                <LabeledNumber control=ControlId::WindSpeed label="Wind speed " />
                <div class="bearing">
                    <LabeledNumber control=ControlId::WindFrom label="Wind from " />
                    <span class="compass" data-testid="wind-compass">{point(|s| s.wind.from_deg)}</span>
                </div>
                <label class="inline-check">
                    <input type="checkbox" data-testid="wind-grows" prop:checked=move || grows.get() on:change=toggle />
                    " Wind grows with height"
                </label>
            </div>
            <p class="help-note">
                "Bearings are degrees clockwise from north (90 is east), or a compass point typed as such (SW). The wind is named by where it comes from: a wind from 270 blows towards the east. The rocket turns into the wind at once off the rail, as a very stable rocket does; a real one turns more slowly, so a slow rail exit in a strong wind flies differently."
            </p>
        </fieldset>
    }
}
