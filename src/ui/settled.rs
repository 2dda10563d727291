//! The scenario once it has stopped changing for a moment: what the costlier teaching tools
//! follow, so that a slider drag is not slowed by them.

use crate::sim::{Scenario, ScenarioError};
use leptos::prelude::*;
use std::time::Duration;

/// The scenario's flight inputs ([`Scenario::to_pin`], as `flight_inputs` follows them)
/// `delay` after the last change, while `open`; `None` until then.
pub fn settled_scenario(
    flight_inputs: Memo<(Scenario, Result<(), ScenarioError>)>,
    open: Signal<bool>,
    delay: Duration,
) -> ReadSignal<Option<Scenario>> {
    let (settled, set_settled) = signal(None);
    let pending = StoredValue::new(None::<TimeoutHandle>);
    Effect::new(move |_| {
        if !open.get() {
            return;
        }
        let flight = flight_inputs.with(|(flight, _)| flight.clone());
        if let Some(handle) = pending.get_value() {
            handle.clear();
        }
        // Set only when it changed: a notification that changes nothing re-runs nothing.
        let settle = move || {
            if settled.with_untracked(|old| old.as_ref() != Some(&flight)) {
                set_settled.set(Some(flight));
            }
        };
        let handle = set_timeout_with_handle(settle, delay).ok();
        pending.set_value(handle);
    });
    settled
}
