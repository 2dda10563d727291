//! Number formatting for messages shown to people: thin-grouped thousands, few digits.

/// Formats a number for a message: at most four significant digits after grouping, thousands
/// separated by spaces (SI style, BIPM SI Brochure §5.4.4: "8 000", "9 810", "0.001").
pub fn format_number(value: f64) -> String {
    if !value.is_finite() {
        return value.to_string();
    }
    let magnitude = value.abs();
    if magnitude != 0.0 && !(1e-4..1e12).contains(&magnitude) {
        return format!("{value:.3e}");
    }
    let decimals = decimals_for(magnitude);
    let text = format!("{value:.decimals$}");
    let text = trim_zeros(&text);
    group_thousands(&text)
}

/// Decimal places that keep four significant digits (none for numbers of 1 000 or more).
fn decimals_for(magnitude: f64) -> usize {
    if magnitude == 0.0 || magnitude >= 1000.0 {
        0
    } else {
        (3 - magnitude.log10().floor() as i32).clamp(0, 8) as usize
    }
}

fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
    }
}

fn group_thousands(text: &str) -> String {
    let (sign, rest) = match text.strip_prefix('-') {
        Some(rest) => ("-", rest),
        None => ("", text),
    };
    let (int_part, frac_part) = match rest.split_once('.') {
        Some((i, f)) => (i, Some(f)),
        None => (rest, None),
    };
    let mut grouped = String::new();
    for (i, digit) in int_part.chars().enumerate() {
        if i > 0 && (int_part.len() - i) % 3 == 0 {
            grouped.push(' ');
        }
        grouped.push(digit);
    }
    match frac_part {
        Some(f) => format!("{sign}{grouped}.{f}"),
        None => format!("{sign}{grouped}"),
    }
}

#[cfg(test)]
mod tests {
    use super::format_number;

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
    }

    #[test]
    fn uses_exponents_for_extremes() {
        assert_eq!(format_number(1e-7), "1.000e-7");
        assert_eq!(format_number(f64::NAN), "NaN");
    }
}
