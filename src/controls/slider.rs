//! Slider scales: which value each slider position stands for. Logarithmic sliders step
//! through round values, 1.0, 1.1, … 1.9, 2.0, 2.2, … 4.8, 5.0, 5.5, … 9.5, 10 in every
//! decade (steps of 1, 2 and 5 in the second digit, each 5 % to 10 % of the value), so that the
//! arrow keys go 1 000 → 1 100 → 1 200 kg; linear sliders step by a round increment.
//!
//! A slider's range is what is useful to drag; a typed value may lie beyond it (the slider
//! then sits at its end) as long as the scenario's validation accepts it.

use super::field::Field;

/// Second-digit mantissas of one decade, in tenths: 10 to 19 by 1, 20 to 48 by 2, 50 to 95
/// by 5.
const MANTISSA_TENTHS: [u32; 35] = [
    10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 22, 24, 26, 28, 30, 32, 34, 36, 38, 40, 42, 44, 46,
    48, 50, 55, 60, 65, 70, 75, 80, 85, 90, 95,
];

/// Positions per decade of a logarithmic slider.
pub const POSITIONS_PER_DECADE: u32 = MANTISSA_TENTHS.len() as u32;

/// How positions map to values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    /// Round values over whole decades, from 10^`from_exponent`.
    Decades {
        /// The first position's value is 10 to this power.
        from_exponent: i32,
        /// How many decades the slider spans.
        decades: u32,
    },
    /// `min + position / per_unit`.
    Linear {
        /// The first position's value.
        min: f64,
        /// Positions per unit of value (100: steps of 0.01).
        per_unit: u32,
        /// Number of steps.
        steps: u32,
    },
}

/// A slider for one field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slider {
    /// The field it sets.
    pub field: Field,
    /// Its scale.
    pub scale: Scale,
}

impl Slider {
    /// The slider of `field`: ranges from a 10 g model rocket to a Saturn V where that is
    /// still useful to drag.
    pub fn for_field(field: Field) -> Slider {
        let decades = |from_exponent, decades| Scale::Decades { from_exponent, decades };
        let scale = match field {
            Field::InitialMass => decades(-2, 9),
            Field::FuelMass => decades(-3, 10),
            Field::Thrust => decades(0, 8),
            Field::BurnRate => decades(-4, 9),
            Field::DragCoefficient => Scale::Linear { min: 0.0, per_unit: 100, steps: 200 },
            Field::Area => decades(-5, 7),
            Field::TimeStep => decades(-4, 5),
        };
        Slider { field, scale }
    }

    /// The last position (positions run from 0 to this).
    pub fn positions(&self) -> u32 {
        match self.scale {
            Scale::Decades { decades, .. } => decades * POSITIONS_PER_DECADE,
            Scale::Linear { steps, .. } => steps,
        }
    }

    /// Positions that PageUp and PageDown move: a decade, or a tenth of a linear range.
    pub fn page(&self) -> u32 {
        match self.scale {
            Scale::Decades { .. } => POSITIONS_PER_DECADE,
            Scale::Linear { steps, .. } => (steps / 10).max(1),
        }
    }

    /// The value at `position` (clamped to the last): a round number, exactly as the same
    /// digits typed would read.
    pub fn value_at(&self, position: u32) -> f64 {
        let position = position.min(self.positions());
        match self.scale {
            Scale::Linear { min, per_unit, .. } => min + f64::from(position) / f64::from(per_unit),
            Scale::Decades { from_exponent, .. } => {
                let decade = (position / POSITIONS_PER_DECADE) as i32;
                let tenths = MANTISSA_TENTHS[(position % POSITIONS_PER_DECADE) as usize];
                // tenths × 10^(exponent − 1), by exact integers, so 0.0022 is the double
                // nearest to 0.0022.
                let exponent = from_exponent + decade - 1;
                let power = 10f64.powi(exponent.abs());
                if exponent >= 0 {
                    f64::from(tenths) * power
                } else {
                    f64::from(tenths) / power
                }
            }
        }
    }

    /// The position nearest to `value` (the ends for values beyond them, 0 for NaN).
    pub fn position_of(&self, value: f64) -> u32 {
        let last = self.positions();
        if value.is_nan() {
            return 0;
        }
        match self.scale {
            Scale::Linear { min, per_unit, .. } => {
                ((value - min) * f64::from(per_unit)).round().clamp(0.0, f64::from(last)) as u32
            }
            Scale::Decades { from_exponent, .. } => {
                let (first, end) = (self.value_at(0), self.value_at(last));
                if value <= first {
                    return 0;
                }
                if value >= end {
                    return last;
                }
                let decade = (value.log10().floor() as i32 - from_exponent).max(0) as u32;
                let start = decade * POSITIONS_PER_DECADE;
                // Nearest in ratio among this decade's positions and the next decade's first.
                (start..=(start + POSITIONS_PER_DECADE).min(last))
                    .min_by(|&a, &b| {
                        let distance = |p| (self.value_at(p) / value).ln().abs();
                        distance(a).total_cmp(&distance(b))
                    })
                    .unwrap_or(0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrow_keys_step_through_round_values() {
        let mass = Slider::for_field(Field::InitialMass);
        let at_1000 = mass.position_of(1000.0);
        assert_eq!(mass.value_at(at_1000), 1000.0);
        let steps: Vec<f64> = (at_1000 - 2..=at_1000 + 2).map(|p| mass.value_at(p)).collect();
        assert_eq!(steps, [900.0, 950.0, 1000.0, 1100.0, 1200.0]);
        let dt = Slider::for_field(Field::TimeStep);
        let values: Vec<f64> = (0..=3).map(|p| dt.value_at(p)).collect();
        assert_eq!(values, [0.0001, 0.00011, 0.00012, 0.00013]);
        assert_eq!(dt.value_at(dt.positions()), 10.0);
    }

    #[test]
    fn every_position_is_a_round_number_and_reads_back() {
        for field in Field::ALL {
            let slider = Slider::for_field(field);
            let mut previous = f64::NEG_INFINITY;
            for position in 0..=slider.positions() {
                let value = slider.value_at(position);
                assert!(value > previous, "{field:?}: not increasing at {position}");
                // Round: two significant digits on a log scale, whole hundredths on a linear one.
                let round = match slider.scale {
                    Scale::Decades { .. } => {
                        let text = format!("{value:e}");
                        let mantissa = text.split('e').next().unwrap_or("");
                        mantissa.chars().filter(char::is_ascii_digit).count() <= 2
                    }
                    Scale::Linear { per_unit, .. } => {
                        let steps = value * f64::from(per_unit);
                        (steps - steps.round()).abs() < 1e-9
                    }
                };
                assert!(round, "{field:?} at {position}: {value}");
                assert_eq!(slider.position_of(value), position, "{field:?}: {value}");
                previous = value;
            }
        }
    }

    #[test]
    fn the_report_example_sits_on_positions_and_ends_clamp() {
        let report = [1000.0, 500.0, 20_000.0, 5.0, 0.2, 0.5, 0.1];
        for (field, value) in Field::ALL.into_iter().zip(report) {
            let slider = Slider::for_field(field);
            assert_eq!(slider.value_at(slider.position_of(value)), value, "{field:?}");
        }
        let thrust = Slider::for_field(Field::Thrust);
        assert_eq!(thrust.position_of(0.0), 0);
        assert_eq!(thrust.position_of(1e12), thrust.positions());
        assert_eq!(thrust.value_at(thrust.positions()), 1e8);
        assert_eq!(thrust.position_of(f64::NAN), 0);
        assert_eq!(thrust.page(), 35);
    }
}
