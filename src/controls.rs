//! What the UI offers for each input: range, slider scale, unit, and parsing of typed text.
//!
//! Pure logic, tested natively; the components only wire it to the DOM. Ranges run from a small
//! model rocket (an Estes C6 flight: ~0.05 kg, ~5 N, ~0.006 kg/s, 2.5 cm² cross-section) to past
//! the report's 1 000 kg example; fields whose range spans decades get a logarithmic slider.

use crate::sim::{format_number, Field};
use thiserror::Error;

/// Slider positions per decade of a logarithmic slider: each arrow-key step is a factor of
/// 10^(1/100) ≈ 1.023, and every value with two significant digits has its own position.
pub const POSITIONS_PER_DECADE: u32 = 100;

/// How slider positions map to values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    /// Equal value steps, rounded to `step`.
    Linear {
        /// Value increment per position.
        step: f64,
    },
    /// Equal ratios between positions, from `slider_min` (> 0) to the maximum.
    Log {
        /// Value at slider position 0 (the typed minimum may be lower, e.g. 0).
        slider_min: f64,
    },
}

/// A control for one input field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlSpec {
    /// The input it sets.
    pub field: Field,
    /// Smallest value accepted from the number box.
    pub min: f64,
    /// Largest value accepted (and the slider's right end).
    pub max: f64,
    /// Slider scale.
    pub scale: Scale,
}

/// Why a typed value was not accepted.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ControlError {
    /// Nothing typed.
    #[error("Enter a value for {}", field.label().to_lowercase())]
    Empty {
        /// The field.
        field: Field,
    },
    /// Text that is not a number.
    #[error("{} must be a number, not \u{201c}{text}\u{201d}", field.label())]
    NotANumber {
        /// The field.
        field: Field,
        /// What was typed.
        text: String,
    },
    /// A number outside the control's range.
    #[error("{} must be between {} and {}{}", field.label(), format_number(*min), format_number(*max), unit_suffix(*field))]
    OutOfRange {
        /// The field.
        field: Field,
        /// Smallest accepted value.
        min: f64,
        /// Largest accepted value.
        max: f64,
    },
}

fn unit_suffix(field: Field) -> String {
    match field.unit() {
        "" => String::new(),
        unit => format!(" {unit}"),
    }
}

impl ControlSpec {
    /// The control for `field`.
    pub fn for_field(field: Field) -> ControlSpec {
        let log = |min, slider_min, max| ControlSpec {
            field,
            min,
            max,
            scale: Scale::Log { slider_min },
        };
        match field {
            Field::InitialMass => log(0.01, 0.01, 10_000.0),
            Field::FuelMass => log(0.0, 0.001, 10_000.0),
            Field::Thrust => log(0.0, 1.0, 1_000_000.0),
            Field::BurnRate => log(0.0001, 0.0001, 1_000.0),
            Field::DragCoefficient => {
                ControlSpec { field, min: 0.0, max: 2.0, scale: Scale::Linear { step: 0.01 } }
            }
            Field::Area => log(0.0, 0.00001, 10.0),
            Field::TimeStep => log(0.000001, 0.001, 1.0),
        }
    }

    /// The controls of every field, in the report's order.
    pub fn all() -> [ControlSpec; 7] {
        Field::ALL.map(ControlSpec::for_field)
    }

    /// Number of slider steps: positions run from 0 to this.
    pub fn positions(&self) -> u32 {
        let count = match self.scale {
            Scale::Linear { step } => (self.max - self.min) / step,
            Scale::Log { slider_min } => {
                (self.max / slider_min).log10() * f64::from(POSITIONS_PER_DECADE)
            }
        };
        count.round() as u32
    }

    /// Smallest value the slider reaches.
    pub fn slider_min(&self) -> f64 {
        match self.scale {
            Scale::Linear { .. } => self.min,
            Scale::Log { slider_min } => slider_min,
        }
    }

    /// The slider position showing `value` (clamped to the slider's ends).
    pub fn position_of(&self, value: f64) -> u32 {
        let fraction = match self.scale {
            Scale::Linear { .. } => (value - self.min) / (self.max - self.min),
            Scale::Log { slider_min } => {
                (value.max(slider_min) / slider_min).ln() / (self.max / slider_min).ln()
            }
        };
        let last = f64::from(self.positions());
        let position = (fraction * last).round();
        if position.is_nan() {
            0
        } else {
            position.clamp(0.0, last) as u32
        }
    }

    /// The value at slider `position`, rounded to a number people can read (three significant
    /// digits on a log scale, the step on a linear one).
    pub fn value_at(&self, position: u32) -> f64 {
        let last = self.positions();
        let fraction = f64::from(position.min(last)) / f64::from(last);
        match self.scale {
            Scale::Linear { step } => {
                let raw = self.min + fraction * (self.max - self.min);
                ((raw / step).round() * step).clamp(self.min, self.max)
            }
            Scale::Log { slider_min } => {
                let raw = slider_min * (self.max / slider_min).powf(fraction);
                round_significant(raw, 3).clamp(slider_min, self.max)
            }
        }
    }

    /// Parses the number box's text.
    pub fn parse(&self, text: &str) -> Result<f64, ControlError> {
        let field = self.field;
        let trimmed = text.trim();
        if trimmed.is_empty() {
            return Err(ControlError::Empty { field });
        }
        let value: f64 = trimmed
            .parse()
            .map_err(|_| ControlError::NotANumber { field, text: trimmed.to_string() })?;
        if !(self.min..=self.max).contains(&value) {
            return Err(ControlError::OutOfRange { field, min: self.min, max: self.max });
        }
        Ok(value)
    }

    /// The text the number box shows for `value` (plain digits, as `<input type=number>` wants).
    pub fn format(&self, value: f64) -> String {
        let rounded = round_significant(value, 6);
        let text = format!("{rounded}");
        text.strip_suffix(".0").map(str::to_string).unwrap_or(text)
    }
}

/// Rounds to `digits` significant decimal digits.
fn round_significant(value: f64, digits: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(digits - 1 - value.abs().log10().floor() as i32);
    (value * scale).round() / scale
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Inputs;

    #[test]
    fn defaults_sit_within_one_position_of_their_slider() {
        let defaults = Inputs::default();
        // One log position is a factor of 10^(1/100); one linear position is one step.
        let one_log_position = 10f64.powf(1.0 / f64::from(POSITIONS_PER_DECADE)) - 1.0;
        for spec in ControlSpec::all() {
            let value = defaults.get(spec.field);
            let shown = spec.value_at(spec.position_of(value));
            let tolerance = match spec.scale {
                Scale::Linear { step } => step / 2.0,
                Scale::Log { .. } => one_log_position * value,
            };
            assert!(
                (shown - value).abs() <= tolerance,
                "{:?}: {value} shows as {shown}",
                spec.field
            );
            assert_eq!(spec.parse(&spec.format(value)), Ok(value));
        }
    }

    #[test]
    fn every_slider_has_whole_decades_or_steps() {
        for spec in ControlSpec::all() {
            let exact = match spec.scale {
                Scale::Linear { step } => (spec.max - spec.min) / step,
                Scale::Log { slider_min } => (spec.max / slider_min).log10() * 100.0,
            };
            assert!((exact - exact.round()).abs() < 1e-9, "{:?}: {exact} positions", spec.field);
            assert!(spec.positions() >= 100, "{:?}", spec.field);
        }
    }

    #[test]
    fn log_slider_spans_its_decades() {
        let spec = ControlSpec::for_field(Field::Thrust);
        assert_eq!(spec.value_at(0), 1.0);
        assert_eq!(spec.positions(), 600);
        assert_eq!(spec.value_at(600), 1_000_000.0);
        assert_eq!(spec.position_of(0.0), 0);
        assert_eq!(spec.position_of(1e9), 600);
        let mut previous = 0.0;
        for position in 0..=spec.positions() {
            let value = spec.value_at(position);
            assert!(value > previous, "not increasing at {position}");
            previous = value;
        }
    }

    #[test]
    fn rejects_empty_garbage_and_out_of_range_text() {
        let spec = ControlSpec::for_field(Field::DragCoefficient);
        assert_eq!(spec.parse("  "), Err(ControlError::Empty { field: Field::DragCoefficient }));
        assert!(matches!(spec.parse("abc"), Err(ControlError::NotANumber { .. })));
        let message = spec.parse("3").unwrap_err().to_string();
        assert_eq!(message, "Drag coefficient must be between 0 and 2");
        assert_eq!(spec.parse(" 0.35 "), Ok(0.35));
        let thrust = ControlSpec::for_field(Field::Thrust).parse("-5").unwrap_err();
        assert_eq!(thrust.to_string(), "Thrust must be between 0 and 1 000 000 N");
    }

    #[test]
    fn formats_plain_numbers_for_number_boxes() {
        let spec = ControlSpec::for_field(Field::Thrust);
        assert_eq!(spec.format(20_000.0), "20000");
        assert_eq!(spec.format(0.1), "0.1");
        assert_eq!(spec.format(0.000123456789), "0.000123457");
    }
}
