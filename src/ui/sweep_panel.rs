//! "What if…": one input swept over a span, the apogee and a second figure of each flight
//! against it, the current value marked and the best named. Recomputed live on every change
//! while open, with Dormand–Prince at a loose tolerance (the time step sweep flies the
//! scenario's own method), and how far that is from the full flight is said beside it.

use super::canvas_backend::Canvas2dBackend;
use super::clock::now_ms;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use super::unfolded::Unfolded;
use crate::analysis::sweep::{
    check_against, check_converged, sweep_until, Sweep, SweepAccuracy, SweepInput, SweepSpec,
    DEFAULT_POINTS, FAST_TOLERANCE,
};
use crate::chart::{draw_sweep, ChartStyle, SweepAxis, SweepCurve};
use crate::compare::ComparedFigure;
use crate::controls::{format_for_box, parse_number};
use crate::sim::{format_number, format_significant, Scenario, Summary, Units};
use crate::units::Dimension;
use leptos::prelude::*;
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;

/// Most time one change may spend on the sweep, ms: what a 60 Hz frame leaves after the
/// flight and its charts. The report's rocket needs about a tenth of it (101 points).
const SWEEP_BUDGET_MS: f64 = 12.0;

/// The second figures a sweep can show under the apogee.
const SECOND_FIGURES: [ComparedFigure; 6] = [
    ComparedFigure::MaxSpeed,
    ComparedFigure::FlightTime,
    ComparedFigure::ImpactSpeed,
    ComparedFigure::LandingDistance,
    ComparedFigure::StaticMargin,
    ComparedFigure::DeploymentSpeed,
];

/// A sweep's result: its points and how close its way of flying is to the full flight.
#[derive(Clone, Debug, PartialEq)]
struct Swept {
    sweep: Sweep,
    check: Option<f64>,
    current: Option<f64>,
    /// The input's dimension in the scenario swept (a parachute's opening is a delay or an
    /// altitude).
    dimension: Dimension,
}

fn run(
    scenario: &Scenario,
    input: SweepInput,
    range: Option<(f64, f64)>,
    full: Option<&Summary>,
) -> Option<Swept> {
    let current = input.value(scenario);
    let (from, to) = range.or_else(|| current.map(|v| input.default_range(v)))?;
    let spec = SweepSpec { input, from, to, points: DEFAULT_POINTS, accuracy: SweepAccuracy::Fast };
    // The page's bound on one change's work: a costly rocket gets fewer points, coarse first.
    let deadline = now_ms() + SWEEP_BUDGET_MS;
    let swept = sweep_until(scenario, &spec, || now_ms() > deadline);
    // Against the converged flight when the sweep flies its own way (its points' own error);
    // the time step sweep flies the rocket's method, so it is exact at the current value.
    let check = match spec.input.logarithmic() {
        true => full.and_then(|full| check_against(scenario, &spec, ComparedFigure::Apogee, full)),
        false => check_converged(scenario, &spec, ComparedFigure::Apogee),
    };
    let dimension = input.control().dimension(scenario);
    Some(Swept { check, sweep: swept, current, dimension })
}

/// "Apogee is highest at fuel mass 750 kg (64 235 m)".
fn best_text(swept: &Swept, second: ComparedFigure, units: Units) -> String {
    let input = swept.sweep.spec.input;
    let dimension = swept.dimension;
    let at = |figure: ComparedFigure, words: &str| {
        swept.sweep.best(figure).map(|(value, best)| {
            format!(
                "{words} at {} {} ({}).",
                input.control().label().to_ascii_lowercase(),
                dimension.format(value, units),
                figure.dimension().format(best, units)
            )
        })
    };
    let Some(apogee) = at(ComparedFigure::Apogee, "Apogee is highest") else {
        return "No flight of the sweep flew.".to_string();
    };
    match second {
        ComparedFigure::LandingDistance => {
            format!("{apogee} {}", at(second, "It lands farthest").unwrap_or_default())
        }
        ComparedFigure::StaticMargin => {
            let curve = swept.sweep.curve(second);
            let label = input.control().label().to_ascii_lowercase();
            format!("{apogee} {}", stable_text(&curve, &label, |v| dimension.format(v, units)))
        }
        ComparedFigure::DeploymentSpeed => {
            let curve = swept.sweep.curve(second);
            let Some((value, speed)) = curve.into_iter().min_by(|a, b| a.1.total_cmp(&b.1)) else {
                return apogee;
            };
            let label = input.control().label().to_ascii_lowercase();
            let (value, speed) =
                (dimension.format(value, units), second.dimension().format(speed, units));
            format!("{apogee} It opens slowest at {label} {value} ({speed}).")
        }
        _ => apogee,
    }
}

/// Where along a sweep the margin is at least one caliber: "Its margin is 1 caliber or more
/// for fin height from 0.029 to 0.1 m." (`curve`: input, margin; in input order).
fn stable_text(curve: &[(f64, f64)], input: &str, format: impl Fn(f64) -> String) -> String {
    let stable = curve.iter().filter(|p| p.1 >= crate::sim::shape::MARGINAL_CAL);
    let (low, high) =
        stable.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.0), hi.max(p.0)));
    if low > high {
        return "Its margin is under 1 caliber all along: it is not stable anywhere here.".into();
    }
    format!("Its margin is 1 caliber or more for {input} from {} to {}.", format(low), format(high))
}

/// "Each of the 101 points is flown by Dormand–Prince at tolerance 1e-6: within 0.000 02 % of
/// the full flight at the current value."
fn accuracy_text(swept: &Swept) -> String {
    let points = swept.sweep.points.len();
    let refused = swept.sweep.points.iter().filter(|p| p.result.is_err()).count();
    let mut refused =
        if refused > 0 { format!(" {refused} of them could not fly.") } else { String::new() };
    if points < DEFAULT_POINTS {
        refused.push_str(&format!(" {points} of {DEFAULT_POINTS} points: this rocket is too costly to fly them all on every change."));
    }
    if swept.sweep.spec.input.logarithmic() {
        return format!("Each of the {points} points is flown with the rocket's own method and time step.{refused}");
    }
    let within = swept.check.map_or_else(String::new, |e| {
        format!(
            ": at the current value its apogee is within {} % of the converged flight's",
            format_significant(100.0 * e, 2)
        )
    });
    format!(
        "Each of the {points} points is flown by Dormand–Prince at tolerance {}{within}.{refused}",
        format_number(FAST_TOLERANCE)
    )
}

/// The tool's state, kept in [`AppState`] so that choosing an example can open it.
#[derive(Clone, Copy)]
pub struct WhatIf {
    /// Whether its area is open.
    open: RwSignal<bool>,
    /// The input swept.
    input: RwSignal<SweepInput>,
    /// The span swept, SI (`None`: the input's default span).
    range: RwSignal<Option<(f64, f64)>>,
    /// The figure shown under the apogee.
    second: RwSignal<ComparedFigure>,
}

impl WhatIf {
    /// Closed, on the fuel mass.
    pub fn new() -> WhatIf {
        WhatIf {
            open: RwSignal::new(false),
            input: RwSignal::new(SweepInput::Field(crate::controls::Field::FuelMass)),
            range: RwSignal::new(None),
            second: RwSignal::new(ComparedFigure::MaxSpeed),
        }
    }

    /// Sweeps `chosen` over its default span for `scenario`. The span is fixed when the area
    /// opens or an input is chosen, so that moving the swept input's own slider moves the
    /// marker along the curve rather than the window with it.
    fn choose(&self, chosen: SweepInput, scenario: &Scenario) {
        self.range.set(chosen.default_range_in(scenario));
        self.input.set(chosen);
        self.second.set(chosen.asked_figure());
    }

    /// Opens the area on `chosen`, over its default span for `scenario` (an example's sweep).
    pub fn open_on(&self, chosen: SweepInput, scenario: &Scenario) {
        self.choose(chosen, &scenario.to_pin());
        self.open.set(true);
    }
}

/// The folded area.
#[component]
pub fn SweepPanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    let WhatIf { open, input, range, second } = state.what_if;
    let fix_window = move |chosen: SweepInput| {
        state.flight_inputs.with_untracked(|(s, _)| state.what_if.choose(chosen, s));
    };
    let result = Memo::new(move |_| {
        if !open.get() {
            return None;
        }
        let (input, range) = (input.get(), range.get());
        // The current flight, when it is of these inputs: the sweep's accuracy is against it.
        let full = state.simulation.with(|s| s.as_ref().ok().map(|f| f.flight.summary.clone()));
        state.flight_inputs.with(|(flight, _)| run(flight, input, range, full.as_ref()))
    });
    let choices = move || {
        state.scenario.with(|s| {
            SweepInput::ALL
                .into_iter()
                .filter(|i| i.value(s).is_some())
                .map(|i| view! { <option value=i.id()>{i.control().label()}</option> })
                .collect_view()
        })
    };
    let seconds =
        move || SECOND_FIGURES.map(|f| view! { <option value=f.label()>{f.label()}</option> });
    let bound = move |which: usize| {
        let units = state.units.get();
        result.with(|r| {
            r.as_ref().map(|r| {
                let spec = &r.sweep.spec;
                let dimension = spec.input.control().dimension(&Scenario::default());
                format_for_box(dimension.shown(if which == 0 { spec.from } else { spec.to }, units))
            })
        })
    };
    let set_bound = move |which: usize, text: String| {
        let Some(current) = result.get_untracked() else { return };
        let spec = current.sweep.spec;
        let units = state.units.get_untracked();
        let dimension = spec.input.control().dimension(&Scenario::default());
        if let Ok(value) = parse_number(&text, dimension.unit(units)) {
            let si = dimension.to_si(value, units);
            range.set(Some(if which == 0 { (si, spec.to) } else { (spec.from, si) }));
        }
    };
    let unit = move || {
        let units = state.units.get();
        input.get().control().dimension(&Scenario::default()).unit(units)
    };
    let paint = move |area: &DrawingArea<Canvas2dBackend, Shift>, style: &ChartStyle| {
        let Some(r) = result.get() else { return Ok(()) };
        let figure = second.get();
        let apogee = r.sweep.curve(ComparedFigure::Apogee);
        let other = r.sweep.curve(figure);
        let curves = [
            SweepCurve {
                points: &apogee,
                label: "Apogee",
                dimension: ComparedFigure::Apogee.dimension(),
            },
            SweepCurve { points: &other, label: figure.label(), dimension: figure.dimension() },
        ];
        let spec = r.sweep.spec;
        let axis = SweepAxis {
            label: &spec.input.control().label(),
            dimension: spec.input.control().dimension(&Scenario::default()),
            current: r.current,
            best: r.sweep.best(ComparedFigure::Apogee).map(|b| b.0),
        };
        draw_sweep(area, &curves, &axis, style).map_err(|e| e.to_string())
    };
    let best =
        move || result.with(|r| r.as_ref().map(|r| best_text(r, second.get(), state.units.get())));
    let accuracy = move || result.with(|r| r.as_ref().map(accuracy_text));
    let label = Signal::derive(move || {
        format!(
            "Apogee and {} against the swept input. {}",
            second.get().label().to_ascii_lowercase(),
            best().unwrap_or_default()
        )
    });
    let unfolded = Unfolded::new();
    let content = move || {
        view! {
            <div class="tool-settings">
                <label>"Vary "
                    <select data-testid="sweep-input" prop:value=move || input.get().id()
                        on:change=move |ev| {
                            if let Some(chosen) = SweepInput::from_id(&event_target_value(&ev)) {
                                fix_window(chosen);
                            }
                        }>
                        {choices}
                    </select>
                </label>
                <label>" from "
                    <input type="text" inputmode="decimal" class="number" data-testid="sweep-from" prop:value=move || bound(0).unwrap_or_default()
                        on:change=move |ev| set_bound(0, event_target_value(&ev)) />
                    <span class="unit">{unit}</span>
                </label>
                <label>" to "
                    <input type="text" inputmode="decimal" class="number" data-testid="sweep-to" prop:value=move || bound(1).unwrap_or_default()
                        on:change=move |ev| set_bound(1, event_target_value(&ev)) />
                    <span class="unit">{unit}</span>
                </label>
                <label>" and show "
                    <select data-testid="sweep-second" prop:value=move || second.get().label() on:change=move |ev| {
                        let chosen = event_target_value(&ev);
                        if let Some(f) = SECOND_FIGURES.into_iter().find(|f| f.label() == chosen) { second.set(f); }
                    }>
                        {seconds}
                    </select>
                </label>
            </div>
            <p class="verdict" data-testid="sweep-best">{best}</p>
            <figure class="tool-figure">
                <figcaption class="hint" data-testid="sweep-accuracy">{accuracy}</figcaption>
                <Show when=move || open.get()>
                    <ToolCanvas test_id="sweep-chart" label=label paint=paint />
                </Show>
            </figure>
        }
    };
    view! {
        <details class="tool sweep-tool" data-testid="sweep-tool" prop:open=open on:toggle=move |ev| {
            let is_open = unfolded.toggled(&ev, content);
            if is_open { fix_window(input.get_untracked()); }
            open.set(is_open);
        }>
            <summary>"What if\u{2026}"</summary>
        </details>
    }
}
