//! One of the report's inputs: a slider and a number box kept in sync, with its unit, the
//! slider's ends and its message; or, with a thrust-curve motor, the motor's own figure.

use super::help::{Help, Term};
use super::number_box::NumberBox;
use super::state::AppState;
use crate::controls::{ControlId, Field, Reading, Slider};
use crate::sim::{format_with_unit, MotorFigures, Units};
use crate::units::Dimension;
use leptos::ev::{KeyboardEvent, PointerEvent};
use leptos::prelude::*;

/// The element id stem of a label ("Initial mass" → "initial-mass").
pub fn field_id(label: &str) -> String {
    // The labels are ASCII: Unicode lower-casing would cost 3 KB of tables in the bundle.
    label.to_ascii_lowercase().replace(' ', "-").replace(['(', ')'], "")
}

/// What the motor sets in place of `field`, in words.
fn motor_figure(field: Field, figures: Option<&MotorFigures>, units: Units) -> String {
    let Some(f) = figures else {
        return "set by the motor (see the motor's message)".into();
    };
    match field {
        Field::FuelMass => {
            format!("{} of propellant", Dimension::Mass.format(f.propellant_mass_kg, units))
        }
        Field::Thrust => format!(
            "average {}, peak {}",
            Dimension::Force.format(f.average_thrust_n, units),
            Dimension::Force.format(f.peak_thrust_n, units)
        ),
        _ => {
            let rate = if f.burn_time_s > 0.0 { f.propellant_mass_kg / f.burn_time_s } else { 0.0 };
            format!(
                "burns for {} ({} on average)",
                format_with_unit(f.burn_time_s, "s"),
                Dimension::MassFlow.format(rate, units)
            )
        }
    }
}

/// How far a finger must move along a slider before it changes the value, CSS px.
const TOUCH_DRAG_PX: i32 = 8;

/// A touch on a slider: where it started, the slider's position then, whether it has moved.
#[derive(Clone, Copy)]
struct TouchDrag {
    start_x: i32,
    position: u32,
    moved: bool,
}

/// A slider plus a typed number box for one of the report's inputs.
#[component]
pub fn FieldControl(
    /// The input.
    field: Field,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let control = ControlId::Field(field);
    let label = field.label();
    let id = field_id(label);
    let reading = Memo::new(move |_| state.scenario.with(|s| field.read(s)));
    let set_by_motor = Memo::new(move |_| matches!(reading.get(), Reading::SetByMotor(_)));
    let error = Memo::new(move |_| state.error_for(control));
    let error_id = format!("{id}-error");
    let row_error_id = error_id.clone();
    let figure_id = format!("{id}-figure");
    let figure = move || match reading.get() {
        Reading::SetByMotor(figures) => motor_figure(field, figures.as_ref(), state.units.get()),
        Reading::Value(_) => String::new(),
    };
    view! {
        <div
            class="control"
            class:invalid=move || error.get().is_some()
            class:set-by-motor=set_by_motor
            data-testid=format!("control-{id}")
        >
            <label class="control-label" for=format!("{id}-number")>{label}</label>
            {(field == Field::DragCoefficient).then(|| view! { <Help term=Term::Cd /> })}
            <Show
                when=move || !set_by_motor.get()
                fallback=move || view! {
                    <p class="motor-figure" data-testid=figure_id.clone()>
                        {figure}
                        <span class="set-by">" \u{2014} set by the motor"</span>
                    </p>
                }
            >
                <SliderRow field=field reading=reading error_id=row_error_id.clone() />
            </Show>
            <p class="field-error" id=error_id.clone() data-testid=error_id aria-live="polite">
                {error}
            </p>
        </div>
    }
}

/// The slider, the number box and the unit of `field`.
#[component]
fn SliderRow(
    /// The input.
    field: Field,
    /// What the field reads in the scenario (read once for the whole control).
    reading: Memo<Reading>,
    /// Id of the element holding its message.
    error_id: String,
) -> impl IntoView {
    let state = expect_context::<AppState>();
    let control = ControlId::Field(field);
    let slider = Slider::for_field(field);
    let label = field.label();
    let dimension = field.dimension();
    let units = state.units;
    let unit = Signal::derive(move || dimension.unit(units.get()));
    let id = field_id(label);
    let accessible_name = Signal::derive(move || match unit.get() {
        "" => format!("{label} (dimensionless)"),
        unit => format!("{label} ({unit})"),
    });
    let value = Memo::new(move |_| match reading.get() {
        Reading::Value(value) => Some(value),
        Reading::SetByMotor(_) => None,
    });
    // The slider stays where the last accepted value put it while the value is refused.
    let position = Memo::new(move |previous: Option<&u32>| match (value.get(), previous) {
        (_, Some(&before)) if state.has_error(control) => before,
        (Some(value), _) => slider.position_of(value),
        (None, before) => before.copied().unwrap_or(0),
    });
    let value_text = move || dimension.format(value.get().unwrap_or(0.0), units.get());
    let set_position = move |position: u32| {
        state.forget_draft(control);
        state.set_number(control, slider.value_at(position));
    };
    let on_keydown = move |ev: KeyboardEvent| {
        let Some(now) = position.try_get_untracked() else { return };
        let target = match ev.key().as_str() {
            "PageUp" => now.saturating_add(slider.page()).min(slider.positions()),
            "PageDown" => now.saturating_sub(slider.page()),
            _ => return,
        };
        ev.prevent_default();
        set_position(target);
    };
    // On a touch screen a tap on the track would jump the value there (a decade or more on a
    // log scale): a touch changes the value only once the finger has moved along the slider.
    let touch = StoredValue::new(None::<TouchDrag>);
    let on_pointerdown = move |ev: PointerEvent| {
        if ev.pointer_type() == "touch" {
            let at = position.get_untracked();
            touch.set_value(Some(TouchDrag { start_x: ev.client_x(), position: at, moved: false }));
        }
    };
    let on_pointermove = move |ev: PointerEvent| {
        touch.update_value(|drag| {
            if let Some(drag) = drag {
                drag.moved |= (ev.client_x() - drag.start_x).abs() >= TOUCH_DRAG_PX;
            }
        });
    };
    let end_touch = move |_: PointerEvent| touch.set_value(None);
    let ends = move || {
        let units = units.get();
        let end = |position| dimension.format(slider.value_at(position), units);
        (end(0), end(slider.positions()))
    };
    view! {
        <div class="control-row">
            <div class="slider">
                <input
                    type="range"
                    id=format!("{id}-slider")
                    data-testid=format!("{id}-slider")
                    min="0"
                    max=slider.positions().to_string()
                    step="1"
                    aria-label=accessible_name
                    aria-valuetext=value_text
                    aria-describedby=error_id.clone()
                    prop:value=move || {
                        // Also when only the value changed: a refused drag moved the thumb,
                        // and it goes back to the last accepted position.
                        value.track();
                        position.get().to_string()
                    }
                    on:input=move |ev| {
                        if let Some(drag) = touch.get_value().filter(|d| !d.moved) {
                            // A tap so far: the thumb goes back to where it was.
                            let input: web_sys::HtmlInputElement = event_target(&ev);
                            input.set_value(&drag.position.to_string());
                            return;
                        }
                        if let Ok(position) = event_target_value(&ev).parse::<u32>() {
                            set_position(position);
                        }
                    }
                    on:pointerdown=on_pointerdown
                    on:pointermove=on_pointermove
                    on:pointerup=end_touch
                    on:pointercancel=end_touch
                    on:keydown=on_keydown
                />
                <div class="slider-ends" aria-hidden="true">
                    <span>{move || ends().0}</span>
                    <span>{move || ends().1}</span>
                </div>
            </div>
            <NumberBox
                control=control
                value=value
                unit=unit
                id=format!("{id}-number")
                accessible_name=accessible_name
                error_id=error_id
            />
            <span class="unit" aria-hidden="true">{unit}</span>
        </div>
    }
}
