//! "The rocket's shape": the body, nose, fins and balance point, each a slider and a box; a
//! drawing to scale with the CG and the CP, live; the margin in plain words; and the flight's
//! angle of attack. Open when the rocket has a shape; built the first time it is opened.

use super::choice_select::ChoiceSelect;
use super::labeled_number::LabeledNumber;
use super::state::AppState;
use super::tool_canvas::ToolCanvas;
use super::unfolded::Unfolded;
use crate::chart::{draw_rocket, draw_sweep, Stations, SweepAxis, SweepCurve};
use crate::controls::shape::FIN_COUNTS;
use crate::controls::ControlId;
use crate::page::stability::{margin_words, slider_range, starting_shape, Verdict};
use crate::sim::barrowman::NoseShape;
use crate::sim::decimal::parse_f64;
use crate::sim::member::RocketMember;
use crate::sim::shape::diameter_of_area_m;
use crate::units::Dimension;
use leptos::prelude::*;

/// The folded area.
#[component]
pub fn ShapePanel() -> impl IntoView {
    let state = expect_context::<AppState>();
    let shaped = Memo::new(move |_| state.scenario.with(|s| s.rocket.is_some()));
    let unfolded = Unfolded::new();
    view! {
        <details
            class="shape"
            data-testid="shape"
            prop:open=move || shaped.get()
            on:toggle=move |ev| { unfolded.toggled(&ev, || view! { <ShapeContent /> }); }
        >
            <summary>"The rocket's shape: fins, nose and balance point"</summary>
        </details>
    }
}

/// The nose profiles' ids and names.
const NOSES: [(&str, &str); 4] = [
    ("cone", "Cone"),
    ("ogive", "Ogive (curved)"),
    ("parabolic", "Parabolic"),
    ("von_karman", "Von Kármán"),
];

fn nose_id(shape: NoseShape) -> &'static str {
    match shape {
        NoseShape::Cone => "cone",
        NoseShape::Ogive => "ogive",
        NoseShape::Parabolic => "parabolic",
        NoseShape::VonKarman => "von_karman",
    }
}

/// The fin counts' ids (their numbers) and names.
const FIN_NAMES: [(&str, &str); 7] =
    [("0", "None"), ("3", "3"), ("4", "4"), ("5", "5"), ("6", "6"), ("7", "7"), ("8", "8")];

fn fin_count_id(count: u32) -> &'static str {
    let index = FIN_COUNTS.iter().position(|&c| c == count).unwrap_or(0);
    FIN_NAMES[index].0
}

/// The fins' and the balance point's sliders, in the order a builder measures them.
const FIN_ROWS: [(RocketMember, &str); 7] = [
    (RocketMember::RootChord, "Fin length at the body "),
    (RocketMember::TipChord, "Fin length at the tip "),
    (RocketMember::Span, "Fin height "),
    (RocketMember::Sweep, "Fin sweep (tip behind root) "),
    (RocketMember::FinPosition, "Fins start, from the nose tip "),
    (RocketMember::Cg, "Balance point (CG), from the nose tip "),
    (RocketMember::CgBurnout, "Balance point after burnout "),
];

/// The inertias' boxes (no slider: few know them; the rod's are shown).
const INERTIA_ROWS: [(RocketMember, &str); 2] = [
    (RocketMember::Inertia, "Moment of inertia "),
    (RocketMember::InertiaBurnout, "Moment of inertia after burnout "),
];

#[component]
fn ShapeContent() -> impl IntoView {
    let state = expect_context::<AppState>();
    let shaped = Memo::new(move |_| state.scenario.with(|s| s.rocket.is_some()));
    let give = move |_| {
        state.edit(ControlId::Shape(RocketMember::Length), |s| {
            s.rocket = Some(starting_shape(s.area_m2));
        });
    };
    let take = move |_| state.edit(ControlId::Shape(RocketMember::Length), |s| s.rocket = None);
    view! {
        <div class="shape-content">
            <p class="help-note" hidden=move || shaped.get()>
                "Without a shape the rocket is a point that turns into the wind at once. Give it a body, a nose and fins to see where they put its centre of pressure, and how it really turns."
            </p>
            <button type="button" data-testid="give-shape" hidden=move || shaped.get() on:click=give>
                "Give the rocket a shape"
            </button>
            <div hidden=move || !shaped.get()>
                <Stability />
                <div class="shape-controls">
                    <ShapeNumber member=RocketMember::Length label="Rocket length " />
                    <ChoiceSelect
                        label="Nose"
                        options=NOSES.to_vec()
                        get=|s| s.rocket.map_or("ogive", |r| nose_id(r.nose.shape))
                        set=|s, id| {
                            let shape = match id {
                                "cone" => NoseShape::Cone,
                                "parabolic" => NoseShape::Parabolic,
                                "von_karman" => NoseShape::VonKarman,
                                _ => NoseShape::Ogive,
                            };
                            if let Some(rocket) = s.rocket.as_mut() { rocket.nose.shape = shape }
                        }
                    />
                    <ShapeNumber member=RocketMember::NoseLength label="Nose length " />
                    <ChoiceSelect
                        label="Fins"
                        options=FIN_NAMES.to_vec()
                        get=|s| s.rocket.map_or("0", |r| fin_count_id(r.fins.count))
                        set=|s, id| {
                            if let (Some(rocket), Ok(count)) = (s.rocket.as_mut(), id.parse()) {
                                rocket.fins.count = count;
                            }
                        }
                    />
                    {FIN_ROWS.map(|(member, label)| view! { <ShapeNumber member=member label=label /> }).collect_view()}
                    <p class="help-note">"Find the balance point by balancing the rocket on your finger, motor in."</p>
                    <div class="shape-inertias">
                        {INERTIA_ROWS.map(|(member, label)| view! { <LabeledNumber control=ControlId::Shape(member) label=label /> }).collect_view()}
                    </div>
                    <p class="help-note">"Left as they come, the inertias are a uniform rod's, m L²/12."</p>
                </div>
                <AngleOfAttack />
                <button type="button" class="small" data-testid="take-shape" on:click=take>
                    "Take the shape away (a point that turns at once)"
                </button>
            </div>
        </div>
    }
}

/// The drawing, and the margin in words.
#[component]
fn Stability() -> impl IntoView {
    let state = expect_context::<AppState>();
    // Memos of the types the page already has (a string, a flag): each new type of memo costs
    // the bundle its own copy of the reactive machinery.
    let verdict = move || {
        state.scenario.with(|s| s.rocket.map(|r| margin_words(r.stability(s.area_m2).margin_cal).0))
    };
    let unstable = Memo::new(move |_| verdict() == Some(Verdict::Unstable));
    let marginal = Memo::new(move |_| verdict() == Some(Verdict::Marginal));
    let words = Memo::new(move |_| {
        state.scenario.with(|s| {
            let Some(shape) = s.rocket else { return String::new() };
            let stability = shape.stability(s.area_m2);
            let after = crate::sim::format_significant(stability.margin_burnout_cal, 2);
            format!(
                "Static margin: {}; {after} after burnout",
                margin_words(stability.margin_cal).1
            )
        })
    });
    let label = Memo::new(move |_| {
        state.scenario.with(|s| {
            let Some(shape) = s.rocket else { return String::new() };
            let at = |x_m: f64| crate::sim::format_significant(x_m, 3);
            format!(
                "The rocket side on, to scale: centre of gravity {} m and centre of pressure {} m from the nose tip",
                at(shape.cg_m),
                at(shape.stability(s.area_m2).cp_m)
            )
        })
    });
    let paint = move |area: &plotters::prelude::DrawingArea<
        super::canvas_backend::Canvas2dBackend,
        plotters::coord::Shift,
    >,
                      style: &crate::chart::ChartStyle| {
        state.scenario.with(|s| {
            let Some(shape) = s.rocket else { return Ok(()) };
            let cp_m = shape.stability(s.area_m2).cp_m;
            let radius_m = diameter_of_area_m(s.area_m2) / 2.0;
            let stations = Stations { cg_m: shape.cg_m, cp_m };
            draw_rocket(area, &shape, radius_m, stations, style).map_err(|e| e.to_string())
        })
    };
    view! {
        <div class="shape-drawing">
            <ToolCanvas test_id="rocket-drawing" label=label paint=paint />
        </div>
        <p class="margin" data-testid="margin" aria-live="polite" class:unstable=unstable class:marginal=marginal>
            {words}
        </p>
    }
}

/// The flight's angle of attack against time, with its largest marked.
#[component]
fn AngleOfAttack() -> impl IntoView {
    let state = expect_context::<AppState>();
    let largest = move || {
        state.shown.with(|f| {
            let s = &f.as_ref()?.flight.summary;
            s.max_angle_of_attack_deg.zip(s.max_angle_of_attack_time_s)
        })
    };
    let turned = Memo::new(move |_| largest().is_some_and(|(deg, _)| deg > 0.0));
    let words = Memo::new(move |_| match largest() {
        Some((0.0, _)) => {
            "Its angle of attack stays 0° on the way up: nothing turns it from its path."
                .to_string()
        }
        Some((deg, t_s)) => format!(
            "Largest angle of attack on the way up: {}° at t = {} s",
            crate::sim::format_significant(deg, 3),
            crate::sim::format_significant(t_s, 3)
        ),
        None => String::new(),
    });
    let paint = move |area: &plotters::prelude::DrawingArea<
        super::canvas_backend::Canvas2dBackend,
        plotters::coord::Shift,
    >,
                      style: &crate::chart::ChartStyle| {
        let Some(shown) = state.shown.get() else { return Ok(()) };
        let flight = &shown.flight;
        if flight.summary.max_angle_of_attack_deg.is_none() {
            return Ok(());
        }
        // The way up, as the largest is taken: over the top it turns over or hangs from its
        // parachute, and a long descent would squeeze the boost into the left edge.
        let until_s = flight.summary.apogee_time_s.unwrap_or(f64::INFINITY);
        let points: Vec<(f64, f64)> = flight
            .samples
            .iter()
            .zip(&flight.track)
            .filter(|(s, _)| s.t_s <= until_s)
            .map(|(s, t)| (s.t_s, t.angle_of_attack_deg))
            .collect();
        // The largest of the samples drawn: the located largest is often at the rail's end,
        // whose kept sample is the rail's own (0°).
        let best = points.iter().max_by(|a, b| a.1.total_cmp(&b.1)).map(|p| p.0);
        let curve =
            SweepCurve { points: &points, label: "Angle of attack", dimension: Dimension::Angle };
        let axis = SweepAxis { label: "Time", dimension: Dimension::Time, current: None, best };
        draw_sweep(area, &[curve], &axis, style).map_err(|e| e.to_string())
    };
    view! {
        <p class="angle-of-attack" data-testid="angle-of-attack">{words}</p>
        <div class="attitude-chart" hidden=move || !turned.get()>
            <ToolCanvas test_id="angle-of-attack-chart" label="The angle between the rocket's axis and its flight through the air, against time, from liftoff to apogee" paint=paint />
        </div>
    }
}

/// A slider and a box for `member` of the shape.
#[component]
fn ShapeNumber(member: RocketMember, label: &'static str) -> impl IntoView {
    let state = expect_context::<AppState>();
    let control = ControlId::Shape(member);
    let range = move |part: usize| {
        state.scenario.with(|s| {
            let (min, max, step) =
                s.rocket.map_or((0.0, 1.0, 0.01), |r| slider_range(member, &r, s.area_m2));
            [min, max, step][part]
        })
    };
    let value = move || state.scenario.with(|s| control.read(s)).unwrap_or(0.0);
    let on_input = move |ev: leptos::ev::Event| {
        if let Some(value) = parse_f64(&event_target_value(&ev)) {
            state.forget_draft(control);
            state.set_number(control, value);
        }
    };
    view! {
        <div class="shape-number">
            <LabeledNumber control=control label=label />
            <input
                type="range"
                class="shape-slider"
                data-testid=format!("{}-slider", crate::sim::member::Member::Rocket(member))
                aria-label=format!("{} (slider)", control.label())
                min=move || range(0)
                max=move || range(1)
                step=move || range(2)
                prop:value=move || value().to_string()
                on:input=on_input
            />
        </div>
    }
}
