//! A stage's motor: the report's constant thrust, a built-in thrust curve, or the user's own
//! `.eng` file (picked or dropped), with the motor's figures, its message, and, when it cannot
//! lift the rocket, what it can lift and an example rocket that flies on it.

use super::files;
use super::help::{Help, Term};
use super::lift_advice::LiftAdvice;
use super::state::AppState;
use crate::controls::ControlId;
use crate::edits::{constant_like, set_motor};
use crate::sim::motor::{builtin_motors, parse_eng};
use crate::sim::{format_number, MotorFigures, MotorSpec, Scenario, Units};
use crate::units::Dimension;
use leptos::prelude::*;

const CONSTANT_ID: &str = "constant";
const FILE_ID: &str = "file";

fn choice_id(motor: &MotorSpec) -> String {
    match motor {
        MotorSpec::Constant { .. } => CONSTANT_ID.into(),
        MotorSpec::Builtin { name } => builtin_motors()
            .iter()
            .find(|m| m.name.eq_ignore_ascii_case(name.trim()))
            .map_or_else(|| name.clone(), |m| m.name.clone()),
        MotorSpec::Eng { .. } => FILE_ID.into(),
    }
}

/// The motor of stage `index` (cloned).
fn motor_of(scenario: &Scenario, index: usize) -> Option<MotorSpec> {
    scenario.stages.get(index).map(|s| s.motor.clone())
}

/// "Estes C6: 8.8 N·s over 1.86 s, peak 14.09 N; 23.1 g loaded, 10.8 g of propellant" (in
/// grams in SI: a model motor's kilograms would be all zeros).
fn describe(figures: &MotorFigures, units: Units) -> String {
    let mass = |kg: f64| match units {
        Units::Si => format!("{} g", format_number(kg * 1000.0)),
        Units::UsCustomary => Dimension::Mass.format(kg, units),
    };
    format!(
        "{} {}: {} over {} s, peak {}; {} loaded, {} of propellant",
        figures.manufacturer,
        figures.name,
        Dimension::Impulse.format(figures.total_impulse_n_s, units),
        format_number(figures.burn_time_s),
        Dimension::Force.format(figures.peak_thrust_n, units),
        mass(figures.loaded_mass_kg),
        mass(figures.propellant_mass_kg)
    )
}

/// A select of motors plus a file picker and drop zone for `.eng` files, for stage `index`.
#[component]
pub fn MotorPicker(
    /// Which stage (0 = the first).
    index: usize,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let control = ControlId::Motor(index);
    let id = if index == 0 { "motor".to_string() } else { format!("stage-{}-motor", index + 1) };
    let motor = Memo::new(move |_| state.scenario.with(|s| motor_of(s, index)));
    let read_error = RwSignal::new(None::<String>);
    let choose = move |spec: MotorSpec| state.edit(control, |s| set_motor(s, index, spec));
    let load = move |file: Option<web_sys::File>| {
        let Some(file) = file else { return };
        files::read_text(file, move |result| match result {
            Ok((_, file_text)) => {
                read_error.set(None);
                choose(MotorSpec::Eng { file_text, motor: None });
            }
            Err(message) => read_error.set(Some(message)),
        });
    };
    let options = builtin_motors()
        .iter()
        .map(|m| {
            let label = format!(
                "{} {} ({} N\u{b7}s)",
                m.manufacturer,
                m.name,
                format_number(m.curve.total_impulse_n_s())
            );
            view! { <option value=m.name.clone()>{label}</option> }
        })
        .collect_view();
    let on_change = move |ev: leptos::ev::Event| {
        read_error.set(None);
        let current = state.scenario.with_untracked(|s| motor_of(s, index));
        let spec = match event_target_value(&ev).as_str() {
            FILE_ID => return,
            CONSTANT_ID => current
                .as_ref()
                .map(constant_like)
                .unwrap_or_else(|| constant_like(&MotorSpec::Builtin { name: String::new() })),
            name => MotorSpec::Builtin { name: name.to_string() },
        };
        choose(spec);
    };
    let is_file = move || matches!(motor.get(), Some(MotorSpec::Eng { .. }));
    let figures = move || match motor.get() {
        Some(spec @ (MotorSpec::Builtin { .. } | MotorSpec::Eng { .. })) => {
            spec.figures().map(|f| describe(&f, state.units.get()))
        }
        _ => None,
    };
    let message = Memo::new(move |_| read_error.get().or_else(|| state.error_for(control)));
    view! {
        <div
            class="control motor-picker"
            class:invalid=move || message.get().is_some()
            on:dragover=move |ev: leptos::ev::DragEvent| ev.prevent_default()
            on:drop=move |ev: leptos::ev::DragEvent| {
                ev.prevent_default();
                load(files::dropped_file(&ev));
            }
        >
            <label class="control-label" for=id.clone()>{control.label()}</label>
            <select
                id=id.clone()
                data-testid=id.clone()
                prop:value=move || motor.get().map(|m| choice_id(&m)).unwrap_or_default()
                on:change=on_change
            >
                <option value=CONSTANT_ID>"Constant thrust and burn rate"</option>
                {options}
                <option value=FILE_ID hidden=move || !is_file()>"Your .eng file"</option>
            </select>
            <Show when=is_file>
                <FileMotorSelect index=index />
            </Show>
            <div class="with-help">
                <p class="hint motor-figures" data-testid=format!("{id}-figures")>{figures}</p>
                <Show when=move || figures().is_some()>
                    <Help term=Term::NewtonSeconds />
                </Show>
            </div>
            <label class="file-drop">
                "Your own RASP .eng file: choose or drop it here "
                <input
                    type="file"
                    accept=".eng,.txt"
                    data-testid=format!("{id}-file")
                    on:change=move |ev| load(files::picked_file(&ev))
                />
            </label>
            <Help term=Term::Eng />
            <p class="field-error" data-testid=format!("{id}-error") aria-live="polite">{message}</p>
            <Show when=move || index == 0>
                <LiftAdvice id="motor" />
            </Show>
        </div>
    }
}

/// Which motor of an `.eng` file with several.
#[component]
fn FileMotorSelect(
    /// Which stage.
    index: usize,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let names = Memo::new(move |_| {
        state.scenario.with(|s| match motor_of(s, index) {
            Some(MotorSpec::Eng { file_text, .. }) => parse_eng(&file_text)
                .map(|motors| motors.into_iter().map(|m| m.name).collect::<Vec<_>>())
                .unwrap_or_default(),
            _ => Vec::new(),
        })
    });
    let chosen = Memo::new(move |_| {
        state.scenario.with(|s| match motor_of(s, index) {
            Some(MotorSpec::Eng { motor: Some(name), .. }) => name,
            _ => names.get().first().cloned().unwrap_or_default(),
        })
    });
    let on_change = move |ev: leptos::ev::Event| {
        let name = event_target_value(&ev);
        state.edit(ControlId::Motor(index), |s| {
            if let Some(MotorSpec::Eng { motor, .. }) =
                s.stages.get_mut(index).map(|st| &mut st.motor)
            {
                *motor = Some(name);
            }
        });
    };
    let single = move || names.get().len() < 2;
    let id = format!(
        "{}-file-motor",
        if index == 0 { "motor".to_string() } else { format!("stage-{}-motor", index + 1) }
    );
    view! {
        <label class="inline-number" hidden=single>
            "Motor in the file "
            <select data-testid=id prop:value=move || chosen.get() on:change=on_change>
                {move || names.get().into_iter().map(|n| view! { <option value=n.clone()>{n.clone()}</option> }).collect_view()}
            </select>
        </label>
    }
}
