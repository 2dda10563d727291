//! Number formatting for people: digit groups of three on both sides of the decimal point,
//! few digits, exponents only for the extremes.

/// Smallest magnitude written without an exponent.
const PLAIN_MIN: f64 = 1e-6;
/// Magnitude from which an exponent is used.
const PLAIN_MAX: f64 = 1e12;

/// Formats a number for a message: four significant digits (all the digits of a whole number
/// from 1 000 up), groups of three digits separated by spaces, on both sides of the decimal
/// point once there are more than four decimals (SI style, BIPM SI Brochure, 9th ed., §5.4.4:
/// "8 000", "9 810", "0.001", "0.000 001").
pub fn format_number(value: f64) -> String {
    format_significant(value, 4)
}

/// `value` as [`format_number`] writes it, then its unit: "1 500 kg"; the bare number for a
/// pure number (an empty unit).
pub fn format_with_unit(value: f64, unit: &str) -> String {
    match unit {
        "" => format_number(value),
        // The SI Brochure (9th ed., §5.4.3): a space before every unit but the degree of angle.
        "°" => format!("{}°", format_number(value)),
        unit => format!("{} {unit}", format_number(value)),
    }
}

/// A duration in the unit that keeps it readable, to two significant digits: "10 µs",
/// "2.3 ms", "0.8 s".
pub fn format_duration(seconds: f64) -> String {
    let (value, unit) = if seconds.abs() < 1e-3 {
        (seconds * 1e6, "µs")
    } else if seconds.abs() < 0.1 {
        (seconds * 1e3, "ms")
    } else {
        (seconds, "s")
    };
    format!("{} {unit}", format_significant(value, 2))
}

/// As [`format_number`], with `digits` significant digits (at least 1).
pub fn format_significant(value: f64, digits: u32) -> String {
    if !value.is_finite() {
        return value.to_string();
    }
    let magnitude = value.abs();
    if magnitude != 0.0 && !(PLAIN_MIN..PLAIN_MAX).contains(&magnitude) {
        let precision = digits.max(1) as usize - 1;
        let text = format!("{value:.precision$e}");
        return match text.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim_zeros(mantissa)),
            None => text,
        };
    }
    let decimals = decimals_for(magnitude, digits.max(1));
    let text = format!("{value:.decimals$}");
    group_digits(trim_zeros(&text))
}

/// Decimal places that keep `digits` significant digits (none for whole numbers that already
/// have that many).
fn decimals_for(magnitude: f64, digits: u32) -> usize {
    if magnitude == 0.0 {
        return 0;
    }
    let leading = magnitude.log10().floor() as i32;
    (digits as i32 - 1 - leading).clamp(0, 15) as usize
}

fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

fn group_digits(text: &str) -> String {
    let (sign, rest) = match text.strip_prefix('-') {
        Some(rest) => ("-", rest),
        None => ("", text),
    };
    let (int_part, frac_part) = match rest.split_once('.') {
        Some((i, f)) => (i, Some(f)),
        None => (rest, None),
    };
    let mut grouped = String::from(sign);
    for (i, digit) in int_part.chars().enumerate() {
        if i > 0 && (int_part.len() - i) % 3 == 0 {
            grouped.push(' ');
        }
        grouped.push(digit);
    }
    if let Some(fraction) = frac_part {
        grouped.push('.');
        // Four decimals stay together ("0.1234"); more are grouped in threes ("0.000 483").
        let group = fraction.len() > 4;
        for (i, digit) in fraction.chars().enumerate() {
            if group && i > 0 && i % 3 == 0 {
                grouped.push(' ');
            }
            grouped.push(digit);
        }
    }
    grouped
}

#[cfg(test)]
mod tests {
    use super::{format_duration, format_number, format_significant};

    #[test]
    fn groups_thousands_with_spaces() {
        assert_eq!(format_number(8000.0), "8 000");
        assert_eq!(format_number(9810.0), "9 810");
        assert_eq!(format_number(1_000_000.0), "1 000 000");
        assert_eq!(format_number(-23_456.7), "-23 457");
    }

    #[test]
    fn keeps_four_significant_digits_below_a_thousand() {
        assert_eq!(format_number(0.001), "0.001");
        assert_eq!(format_number(283.456), "283.5");
        assert_eq!(format_number(1.0), "1");
        assert_eq!(format_number(0.0), "0");
        assert_eq!(format_number(9.81), "9.81");
        assert_eq!(format_number(999.96), "1 000");
    }

    #[test]
    fn groups_long_decimals_in_threes() {
        assert_eq!(format_number(1e-6), "0.000 001");
        assert_eq!(format_number(0.000483), "0.000 483");
        assert_eq!(format_number(0.1234), "0.1234");
        assert_eq!(format_number(0.012345), "0.012 35");
        assert_eq!(format_significant(0.000123456789, 6), "0.000 123 457");
        assert_eq!(format_significant(20_000.0, 6), "20 000");
        assert_eq!(format_significant(1234.5678, 6), "1 234.57");
    }

    #[test]
    fn durations_in_readable_units() {
        assert_eq!(format_duration(1.04e-5), "10 µs");
        assert_eq!(format_duration(0.00234), "2.3 ms");
        assert_eq!(format_duration(0.8), "0.8 s");
    }

    #[test]
    fn uses_exponents_for_extremes() {
        assert_eq!(format_number(1e-7), "1e-7");
        assert_eq!(format_number(1.5e-9), "1.5e-9");
        assert_eq!(format_number(3.391e27), "3.391e27");
        assert_eq!(format_number(f64::NAN), "NaN");
    }
}
