//! The app's reactive state: the scenario in one signal (the one model of the inputs), the
//! text of number boxes while they are being typed in, and the simulation derived from them.

use super::clock::now_ms;
use super::sweep_panel::WhatIf;
use crate::analysis::report::report_run;
use crate::chart::Quantity;
use crate::controls::{message_at, owner, ControlId, Drafts, NumberError};
use crate::page::dispersion_run::LastRun;
use crate::page::editing::{edited, stale_draft, with_rocket, DragShape};
use crate::page::pinned::{pinned_flights, same_list, PinnedFlight, SharedFlight};
use crate::sim::ejection::delay_advice;
use crate::sim::report_algorithm::ReportRun;
use crate::sim::{simulate_scenario_keeping, Scenario, ScenarioError, Units, MAX_PINNED};
use leptos::prelude::*;
use std::sync::Arc;

/// The crosshair's time, and the chart that shows its readout (the one pointed at or focused).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cursor {
    /// Time, s.
    pub t_s: f64,
    /// The chart pointed at or focused.
    pub chart: Quantity,
    /// Whether the keys moved it (then a screen reader announces the readout; a pointer's
    /// every move would flood it).
    pub by_keyboard: bool,
}

/// Samples kept for display (between this and twice as many): several per device pixel of
/// the widest chart, far fewer than a fine time step makes (the summary still uses every step).
const DISPLAY_SAMPLES: usize = 8000;

/// Simulates `scenario`, timing the core.
fn timed_simulation(scenario: &Scenario) -> Result<SharedFlight, ScenarioError> {
    let started_ms = now_ms();
    let result = simulate_scenario_keeping(scenario, Some(DISPLAY_SAMPLES));
    let simulate_ms = now_ms() - started_ms;
    if result.is_err() {
        mark_refused(simulate_ms);
    }
    let flight = Arc::new(result?);
    // The same scenario flies, so its errors are the flight's, already shown.
    let delay_advice = delay_advice(scenario).ok().flatten().map(Arc::new);
    Ok(SharedFlight { flight, simulate_ms, delay_advice })
}

/// Leaves the core's time for a refused simulation on the page's root element
/// (`data-simulate-ms`): the end-to-end test measures the work budget's worst cases with it,
/// where no chart is drawn (a flown flight's time is on its canvases). Only then: a write to
/// the root element on every slider tick would be DOM work the charts do not need.
fn mark_refused(simulate_ms: f64) {
    let root = web_sys::window().and_then(|w| w.document()).and_then(|d| d.document_element());
    if let Some(root) = root {
        let _ = root.set_attribute("data-simulate-ms", &simulate_ms.to_string());
    }
}

/// Everything the components share, provided once by [`super::App`] as context
/// (`expect_context::<AppState>()`). All members are `Copy` handles.
#[derive(Clone, Copy)]
pub struct AppState {
    /// Every input: what the page shows, stores and shares.
    pub scenario: RwSignal<Scenario>,
    /// The text of number boxes being typed in, by control (as typed, parsed or not).
    pub drafts: RwSignal<Drafts>,
    /// The control the user changed last: an error about a relation between two inputs is
    /// shown there.
    pub last_changed: RwSignal<Option<ControlId>>,
    /// A one-line notice for the general area (a link or a stored rocket that could not be
    /// read), until dismissed.
    pub notice: RwSignal<Option<String>>,
    /// The Cd–Mach table the drag coefficient scales.
    drag_shape: StoredValue<DragShape>,
    /// What the flight depends on: the scenario without pinned flights, units and dispersion
    /// ([`Scenario::to_pin`]), and whether its list of pinned flights is sound. Tools that fly
    /// the rocket follow this, not the whole scenario.
    pub flight_inputs: Memo<(Scenario, Result<(), ScenarioError>)>,
    /// The simulation of the scenario.
    pub simulation: Memo<Result<SharedFlight, ScenarioError>>,
    /// The flight on show: the current one, or the last valid one while the scenario is not.
    pub shown: Memo<Option<SharedFlight>>,
    /// The pinned flights, in the order they were pinned.
    pub pinned: Memo<Vec<PinnedFlight>>,
    /// The units the page shows.
    pub units: Memo<Units>,
    /// Whether a flight on show (the current one or a pinned one) leaves the vertical: the
    /// side and top views are shown and the readout adds the horizontal figures.
    pub off_the_vertical: Memo<bool>,
    /// Where the charts' crosshair and readout are (`None`: no readout).
    pub cursor: RwSignal<Option<Cursor>>,
    /// Larger text on the charts and the summary, for the back row.
    pub large_text: RwSignal<bool>,
    /// Whether the Mach number and dynamic pressure charts are open (the readout adds them).
    pub flow_open: RwSignal<bool>,
    /// Whether the charts draw what the report's own program computes for these inputs.
    pub show_report: RwSignal<bool>,
    /// That run, while shown and the rocket is of the report's kind.
    pub report_run: Memo<Option<Arc<ReportRun>>>,
    /// The last dispersion run (its rocket, settings, apogees and landings), for the top view.
    pub last_dispersion: RwSignal<Option<Arc<LastRun>>>,
    /// The What if… tool's state: open or not, the input it sweeps and its span (an example
    /// rocket can open it on an input).
    pub what_if: WhatIf,
}

impl AppState {
    /// State holding `scenario`.
    pub fn new(scenario: Scenario) -> AppState {
        let drag_shape = StoredValue::new(DragShape::of(&scenario));
        let scenario = RwSignal::new(scenario);
        // The flight depends on neither the pinned flights nor the units: pinning, removing or
        // switching units does not simulate it again (only the pins' count is checked).
        let flight_inputs = Memo::new(move |_| scenario.with(|s| (s.to_pin(), s.check_pinned())));
        let simulation = Memo::new(move |_| {
            flight_inputs.with(|(flight, pins)| match pins {
                Ok(()) => timed_simulation(flight),
                Err(error) => Err(error.clone()),
            })
        });
        let shown =
            Memo::new(move |previous: Option<&Option<SharedFlight>>| match simulation.get() {
                Ok(flight) => Some(flight),
                Err(_) => previous.cloned().flatten(),
            });
        // The list is compared in place on every tick (not copied); the flights are simulated
        // only for scenarios not pinned before.
        let pinned = Memo::new(move |previous: Option<&Vec<PinnedFlight>>| {
            scenario.with(|s| {
                let list = &s.pinned[..s.pinned.len().min(MAX_PINNED)];
                match previous {
                    Some(before) if same_list(before, list) => before.clone(),
                    _ => {
                        pinned_flights(list, previous.map_or(&[], Vec::as_slice), timed_simulation)
                    }
                }
            })
        });
        let show_report = RwSignal::new(false);
        let report_run = Memo::new(move |_| {
            // Not of inputs the model refuses: the report's loop would run on nonsense.
            if !show_report.get() || simulation.with(Result::is_err) {
                return None;
            }
            flight_inputs.with(|(flight, _)| report_run(flight)).map(Arc::new)
        });
        let off_the_vertical = Memo::new(move |_| {
            let leaves = |f: &SharedFlight| !f.flight.track.is_empty();
            shown.with(|s| s.as_ref().is_some_and(leaves))
                || pinned.with(|pinned| pinned.iter().any(|p| p.flight.as_ref().is_ok_and(leaves)))
        });
        AppState {
            scenario,
            drafts: RwSignal::new(Drafts::new()),
            last_changed: RwSignal::new(None),
            notice: RwSignal::new(None),
            drag_shape,
            flight_inputs,
            simulation,
            shown,
            pinned,
            units: Memo::new(move |_| scenario.with(|s| s.units)),
            off_the_vertical,
            cursor: RwSignal::new(None),
            large_text: RwSignal::new(false),
            flow_open: RwSignal::new(false),
            show_report,
            report_run,
            last_dispersion: RwSignal::new(None),
            what_if: WhatIf::new(),
        }
    }

    /// Whether the current flight can be pinned: it flies and fewer than [`MAX_PINNED`] are.
    pub fn can_pin(&self) -> bool {
        let room = self.scenario.with(|s| s.pinned.len() < MAX_PINNED);
        room && self.simulation.with(Result::is_ok)
    }

    /// Pins the current flight (kept in the scenario, so saved and shared with it).
    pub fn pin_current(&self) {
        if self.can_pin() {
            self.scenario.update(|s| {
                let pin = s.to_pin();
                s.pinned.push(pin);
            });
        }
    }

    /// Removes pinned flight `index`.
    pub fn unpin(&self, index: usize) {
        self.scenario.update(|s| {
            if index < s.pinned.len() {
                s.pinned.remove(index);
            }
        });
    }

    /// Removes every pinned flight.
    pub fn clear_pins(&self) {
        if self.scenario.with_untracked(|s| !s.pinned.is_empty()) {
            self.scenario.update(|s| s.pinned.clear());
        }
    }

    /// Shows the page in `units` (typed text is dropped: it was in the other units).
    pub fn set_units(&self, units: Units) {
        if self.scenario.with_untracked(|s| s.units) != units {
            self.drafts.set(Drafts::new());
            self.scenario.update(|s| s.units = units);
        }
    }

    /// Applies `edit` to the scenario on behalf of `control`. An edit that changes nothing
    /// does not simulate again; typed text of controls that no longer apply is dropped.
    pub fn edit(&self, control: ControlId, edit: impl FnOnce(&mut Scenario)) {
        let mut next = self.scenario.get_untracked();
        edit(&mut next);
        self.take_edit(control, next);
    }

    /// What follows any edit on behalf of `control` that made `next`: one function rather
    /// than a copy in each edit's code.
    fn take_edit(&self, control: ControlId, next: Scenario) {
        // Signals notify even when set to the value they hold: on a slider tick this would
        // re-run every control's message for nothing.
        if self.last_changed.get_untracked() != Some(control) {
            self.last_changed.set(Some(control));
        }
        let Some(next) = self.scenario.with_untracked(|now| edited(now, next)) else { return };
        self.drag_shape.update_value(|shape| shape.note(control, &next));
        self.drop_stale_drafts(control, &next);
        self.scenario.set(next);
    }

    /// Drops `control`'s typed text, if it has some (only then are the boxes told: a slider
    /// tick must not make every box rewrite its text).
    pub fn forget_draft(&self, control: ControlId) {
        if self.drafts.with_untracked(|d| d.contains(control)) {
            self.drafts.update(|d| d.remove(control));
        }
    }

    /// Sets number control `control` to `value` (a Cd–Mach table is scaled from its shape).
    pub fn set_number(&self, control: ControlId, value: f64) {
        let shape = self.drag_shape.get_value();
        self.edit(control, |s| shape.write(control, s, value));
    }

    /// Drops the typed text that `control`'s change to `next` made stale ([`stale_draft`]).
    fn drop_stale_drafts(&self, control: ControlId, next: &Scenario) {
        let stale = |c: ControlId| stale_draft(control, c, next);
        if self.drafts.with_untracked(|d| d.any(stale)) {
            self.drafts.update(|d| d.retain(|c| !stale(c)));
        }
    }

    /// Replaces the rocket (an example rocket, a reset, a motor's own rocket), keeping what
    /// [`with_rocket`] keeps: the page's units, pinned flights and dispersion settings.
    pub fn replace_rocket(&self, rocket: &Scenario) {
        self.replace(self.scenario.with_untracked(|s| with_rocket(s, rocket)));
    }

    /// Replaces the whole scenario (a file, a link): typed text is dropped and the boxes show
    /// the new values.
    pub fn replace(&self, scenario: Scenario) {
        self.drafts.set(Drafts::new());
        self.last_changed.set(None);
        self.drag_shape.set_value(DragShape::of(&scenario));
        self.scenario.set(scenario);
    }

    /// The message for `control`, if any: its typed text is not a number, or the scenario's
    /// error is about a member it owns (tracks the state).
    pub fn error_for(&self, control: ControlId) -> Option<String> {
        if let Some(Err(error)) = self.draft_number(control) {
            return Some(format!("{}: {error}", control.label()));
        }
        self.scenario_error_for(control)
    }

    /// Whether `control` has a message (its value is not the one on show).
    pub fn has_error(&self, control: ControlId) -> bool {
        self.error_for(control).is_some()
    }

    /// The typed text of `control`, parsed, if it has some (tracks the state).
    pub fn draft_number(&self, control: ControlId) -> Option<Result<f64, NumberError>> {
        // The unit changes only with the parachute's opening mode, which clears no draft: not
        // tracked, so that a slider tick does not re-parse every box's text.
        let unit = self.scenario.with_untracked(|s| control.unit(s));
        self.drafts.with(|d| d.get(control).map(|text| control.parse(text, unit)))
    }

    /// The scenario's error if `control` owns it (tracks the state).
    pub fn scenario_error_for(&self, control: ControlId) -> Option<String> {
        let last = self.last_changed.get();
        self.simulation.with(|s| match s {
            Err(error) if owner(error, last) == Some(control) => {
                Some(self.scenario.with_untracked(|s| message_at(error, control, s, s.units)))
            }
            _ => None,
        })
    }

    /// The scenario's error when no control of the page owns its member (tracks the state).
    pub fn general_error(&self) -> Option<String> {
        let last = self.last_changed.get();
        self.simulation.with(|s| match s {
            Err(error) if owner(error, last).is_none() => Some(format!("This rocket's {error}")),
            _ => None,
        })
    }

    /// What keeps the page from showing the current inputs' flight, naming the control to
    /// correct: a box whose text is not a number, or the scenario's error.
    pub fn stale_reason(&self) -> Option<String> {
        let unit_of = |control: ControlId| self.scenario.with_untracked(|s| control.unit(s));
        let unparsed = self.drafts.with(|drafts| {
            drafts.first_where(|control, text| control.parse(text, unit_of(control)).is_err())
        });
        if let Some(control) = unparsed {
            return Some(control.label());
        }
        let last = self.last_changed.get();
        self.simulation.with(|s| match s {
            Err(error) => {
                Some(owner(error, last).map_or_else(|| error.member.to_string(), ControlId::label))
            }
            Ok(_) => None,
        })
    }
}
