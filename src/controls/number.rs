//! Numbers as people type them: digit groups (spaces, and the thin and no-break spaces the page
//! itself prints), a decimal comma where it cannot be read otherwise, scientific notation, an
//! optional unit; and numbers as the number boxes show them.
//!
//! Only the syntax is checked here: whether the value is accepted is the scenario's validation.

use crate::sim::decimal::parse_f64;
use crate::sim::format_significant;
use thiserror::Error;

/// Significant digits a number box shows: more than any slider position needs, so that a
/// value the user typed reads back as typed.
const BOX_DIGITS: u32 = 6;

/// Why typed text is not a number.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum NumberError {
    /// Nothing typed.
    #[error("enter a number")]
    Empty,
    /// Text that is not a number.
    #[error(
        "\u{201c}{text}\u{201d} is not a number: type digits, such as 20 000, 0.5, 0,5 or 2e4"
    )]
    NotANumber {
        /// What was typed.
        text: String,
    },
    /// A comma that may separate decimals or thousands.
    #[error("\u{201c}{text}\u{201d} could be {as_thousands} or {as_decimal}: type it without the comma, or with a point for decimals")]
    AmbiguousComma {
        /// What was typed.
        text: String,
        /// The reading with a thousands separator, as typed without it.
        as_thousands: String,
        /// The reading with a decimal comma, with a point.
        as_decimal: String,
    },
    /// A number too large for the computer (beyond 1.8e308).
    #[error("\u{201c}{text}\u{201d} is too large")]
    TooLarge {
        /// What was typed.
        text: String,
    },
}

/// Spaces accepted between digit groups: space, no-break space, figure space, thin space,
/// narrow no-break space.
const GROUP_SPACES: [char; 5] = [' ', '\u{a0}', '\u{2007}', '\u{2009}', '\u{202f}'];

/// Parses typed text; `unit` ("kg", "m²"), if typed after the number, is ignored.
pub fn parse_number(text: &str, unit: &str) -> Result<f64, NumberError> {
    let trimmed = text.trim_matches(|c: char| c.is_whitespace() || GROUP_SPACES.contains(&c));
    let without_unit = match trimmed.strip_suffix(unit) {
        Some(rest) if !unit.is_empty() => rest,
        _ => trimmed,
    };
    let compact: String = without_unit
        .chars()
        .filter(|c| !GROUP_SPACES.contains(c) && !c.is_whitespace())
        .map(|c| if c == '\u{2212}' { '-' } else { c })
        .collect();
    if compact.is_empty() {
        return Err(NumberError::Empty);
    }
    let not_a_number = || NumberError::NotANumber { text: trimmed.to_string() };
    let plain = with_point_decimals(&compact, trimmed)?;
    if !is_decimal_syntax(&plain) {
        return Err(not_a_number());
    }
    let value = parse_f64(&plain).ok_or_else(not_a_number)?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(NumberError::TooLarge { text: trimmed.to_string() })
    }
}

/// The number with `.` as its only decimal separator and no group separators.
fn with_point_decimals(compact: &str, typed: &str) -> Result<String, NumberError> {
    let (mantissa, exponent) = match compact.find(['e', 'E']) {
        Some(at) => compact.split_at(at),
        None => (compact, ""),
    };
    let (commas, points) = (mantissa.matches(',').count(), mantissa.matches('.').count());
    let unsigned = mantissa.trim_start_matches(['-', '+']);
    let mantissa = match (commas, points) {
        (0, 0 | 1) => mantissa.to_string(),
        // 1,234.5 (English groups) or 1.234,5 (groups with a decimal comma).
        (_, 1) if is_grouped(unsigned.split('.').next().unwrap_or(""), ',') => {
            mantissa.replace(',', "")
        }
        (1, _) if is_grouped(unsigned.split(',').next().unwrap_or(""), '.') => {
            mantissa.replace('.', "").replace(',', ".")
        }
        (0, _) if is_grouped(unsigned, '.') => mantissa.replace('.', ""),
        (1, 0) => decimal_comma(mantissa, typed)?,
        (_, 0) if is_grouped(unsigned, ',') => mantissa.replace(',', ""),
        _ => return Err(NumberError::NotANumber { text: typed.to_string() }),
    };
    Ok(format!("{mantissa}{exponent}"))
}

/// A single comma: a decimal comma, unless three digits follow a whole number of more than
/// zero ("1,500" could be either).
fn decimal_comma(mantissa: &str, typed: &str) -> Result<String, NumberError> {
    let (whole, fraction) = mantissa.split_once(',').unwrap_or((mantissa, ""));
    let digits = whole.trim_start_matches(['-', '+']);
    let ambiguous = fraction.len() == 3
        && fraction.chars().all(|c| c.is_ascii_digit())
        && !digits.is_empty()
        && digits.chars().all(|c| c.is_ascii_digit())
        && !digits.trim_start_matches('0').is_empty();
    if ambiguous {
        return Err(NumberError::AmbiguousComma {
            text: typed.to_string(),
            as_thousands: format!("{whole}{fraction}"),
            as_decimal: format!("{whole}.{}", fraction.trim_end_matches('0'))
                .trim_end_matches('.')
                .to_string(),
        });
    }
    Ok(format!("{whole}.{fraction}"))
}

/// Whether `digits` is groups of three digits after a first group of one to three, separated
/// by `separator`, with at least one separator: "1,000", "12.345.678".
fn is_grouped(digits: &str, separator: char) -> bool {
    let mut groups = digits.split(separator);
    let first = groups.next().unwrap_or("");
    let mut rest = groups.peekable();
    rest.peek().is_some()
        && (1..=3).contains(&first.len())
        && first.chars().all(|c| c.is_ascii_digit())
        && rest.all(|g| g.len() == 3 && g.chars().all(|c| c.is_ascii_digit()))
}

/// `[+-]digits[.digits][(e|E)[+-]digits]`, with digits on at least one side of the point:
/// what Rust's `f64` parser accepts less its words ("inf", "NaN").
fn is_decimal_syntax(text: &str) -> bool {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(at) => (&text[..at], Some(&text[at + 1..])),
        None => (text, None),
    };
    let mantissa = mantissa.strip_prefix(['-', '+']).unwrap_or(mantissa);
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = |s: &str| s.chars().all(|c| c.is_ascii_digit());
    let mantissa_ok =
        digits(whole) && digits(fraction) && !(whole.is_empty() && fraction.is_empty());
    let exponent_ok = exponent.is_none_or(|e| {
        let e = e.strip_prefix(['-', '+']).unwrap_or(e);
        !e.is_empty() && digits(e)
    });
    mantissa_ok && exponent_ok
}

/// The text a number box shows for `value`: grouped digits as elsewhere on the page, with
/// enough significant digits to read back as the value for any round number.
pub fn format_for_box(value: f64) -> String {
    format_significant(value, BOX_DIGITS)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parses(text: &str) -> f64 {
        parse_number(text, "N").unwrap_or_else(|e| panic!("{text:?}: {e}"))
    }

    #[test]
    fn typed_numbers_with_groups_comma_and_exponent() {
        assert_eq!(parses("20000"), 20_000.0);
        assert_eq!(parses("20 000"), 20_000.0);
        assert_eq!(parses("20\u{202f}000"), 20_000.0);
        assert_eq!(parses("20\u{a0}000 N"), 20_000.0);
        assert_eq!(parses(" 0,2 "), 0.2);
        assert_eq!(parses("0,200"), 0.2);
        assert_eq!(parses("1,5"), 1.5);
        assert_eq!(parses("12,75"), 12.75);
        assert_eq!(parses("1,000,000"), 1e6);
        assert_eq!(parses("1.000.000"), 1e6);
        assert_eq!(parses("1,234.5"), 1234.5);
        assert_eq!(parses("1.234,5"), 1234.5);
        assert_eq!(parses("2e4"), 2e4);
        assert_eq!(parses("2.5E-3"), 0.0025);
        assert_eq!(parses("1,5e3"), 1500.0);
        assert_eq!(parses("\u{2212}3"), -3.0);
        assert_eq!(parses(".5"), 0.5);
        assert_eq!(parses("0.000 001"), 1e-6);
    }

    #[test]
    fn typed_garbage_is_refused_with_its_reason() {
        assert_eq!(parse_number("   ", "N"), Err(NumberError::Empty));
        for garbage in
            ["abc", "inf", "NaN", "1e", "--1", "1.2.3", "1,2,3", "e5", ".", "5 kg", "1,2.3,4"]
        {
            assert!(
                matches!(parse_number(garbage, "N"), Err(NumberError::NotANumber { .. })),
                "{garbage:?} gave {:?}",
                parse_number(garbage, "N")
            );
        }
        let ambiguous = parse_number("1,500", "kg").unwrap_err();
        assert_eq!(
            ambiguous.to_string(),
            "\u{201c}1,500\u{201d} could be 1500 or 1.5: type it without the comma, or with a point for decimals"
        );
        assert!(matches!(parse_number("1e400", ""), Err(NumberError::TooLarge { .. })));
    }

    #[test]
    fn boxes_show_what_the_parser_reads_back() {
        for value in [20_000.0, 0.1, 0.000483, 1e-6, 2.9e6, 0.2, 1234.5, 0.000123457, 5e-7] {
            let text = format_for_box(value);
            assert_eq!(parse_number(&text, "").unwrap(), value, "{value} shown as {text:?}");
        }
        assert_eq!(format_for_box(20_000.0), "20 000");
        assert_eq!(format_for_box(0.000483), "0.000 483");
    }
}
