//! Reading a decimal number: the grammar and the value of Rust's `f64::from_str`, through
//! serde_json's correctly rounded parser (its `float_roundtrip` feature), which the page
//! carries anyway for its scenario files. The standard library's own parser would bring its
//! table of 128-bit powers of five into the web bundle: 10 KB that gzip cannot shrink.
//! Both round correctly to the nearest double, so they give the same bits for every input.

/// The value of `text` as `text.parse::<f64>()` reads it, or `None` where that is an error:
/// an optional sign, then `inf`, `infinity` or `nan` in any case, or digits with at most one
/// decimal point and an optional exponent (`e` or `E`, a sign, digits). Values too large for a
/// double are infinite and values too small are zero, with their sign, as there.
pub fn parse_f64(text: &str) -> Option<f64> {
    let (negative, unsigned) = match text.as_bytes().first() {
        Some(b'-') => (true, &text[1..]),
        Some(b'+') => (false, &text[1..]),
        _ => (false, text),
    };
    let magnitude = match unsigned.to_ascii_lowercase().as_str() {
        "inf" | "infinity" => f64::INFINITY,
        "nan" => f64::NAN,
        _ => magnitude_of(unsigned)?,
    };
    Some(if negative { -magnitude } else { magnitude })
}

/// The value of an unsigned number in Rust's grammar, or `None` outside it.
fn magnitude_of(unsigned: &str) -> Option<f64> {
    let (mantissa, exponent) = match unsigned.find(['e', 'E']) {
        Some(at) => (&unsigned[..at], &unsigned[at + 1..]),
        None => (unsigned, "0"),
    };
    let (whole, fraction) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let exponent_digits = exponent.strip_prefix(['+', '-']).unwrap_or(exponent);
    let all_digits = |part: &str| part.bytes().all(|b| b.is_ascii_digit());
    let valid = all_digits(whole)
        && all_digits(fraction)
        && !(whole.is_empty() && fraction.is_empty())
        && !exponent_digits.is_empty()
        && all_digits(exponent_digits);
    if !valid {
        return None;
    }
    // JSON's grammar: no leading zeros, digits on both sides of the point.
    let whole = match whole.trim_start_matches('0') {
        "" => "0",
        digits => digits,
    };
    let fraction = if fraction.is_empty() { "0" } else { fraction };
    let json = format!("{whole}.{fraction}e{exponent}");
    // The grammar is checked, so the only error left is a magnitude beyond the largest double.
    Some(serde_json::from_str::<f64>(&json).unwrap_or(f64::INFINITY))
}

#[cfg(test)]
mod tests {
    use super::parse_f64;

    /// Same bits as the standard library, or the same refusal.
    pub(super) fn agrees(text: &str) -> bool {
        match (text.parse::<f64>(), parse_f64(text)) {
            (Ok(expected), Some(found)) => {
                expected.to_bits() == found.to_bits() || (expected.is_nan() && found.is_nan())
            }
            (Err(_), None) => true,
            _ => false,
        }
    }

    #[test]
    fn reads_what_the_standard_library_reads_to_the_bit() {
        let cases = [
            "0",
            "-0",
            "+0",
            "0.0",
            "-0.0",
            "1",
            "1.",
            ".5",
            "-.5",
            "+.5",
            "007",
            "00.100",
            "1e5",
            "1E5",
            "1e+5",
            "1e-5",
            "1.5e05",
            "2.2250738585072011e-308",
            "4.9e-324",
            "2e-324",
            "-2e-324",
            "1.7976931348623157e308",
            "1.7976931348623159e308",
            "1e309",
            "-1e309",
            "1e-400",
            "1e99999999999999",
            "1e-99999999999999",
            "0.1",
            "0.2",
            "0.30000000000000004",
            "9007199254740993",
            "18446744073709551616",
            "123456789012345678901234567890",
            "0.000000000000000000000000000001234",
            "inf",
            "-inf",
            "+INF",
            "Infinity",
            "-infinity",
            "nan",
            "NaN",
            "-NaN",
            "",
            "-",
            "+",
            ".",
            "-.",
            "e5",
            ".e5",
            "1e",
            "1e+",
            "1e-",
            "1.2.3",
            "1e5.5",
            "1e5e5",
            "--1",
            "+-1",
            " 1",
            "1 ",
            "1,5",
            "0x10",
            "infinit",
            "nanx",
            "1_000",
            "١",
        ];
        for text in cases {
            assert!(
                agrees(text),
                "{text:?}: {:?} against {:?}",
                text.parse::<f64>(),
                parse_f64(text)
            );
        }
    }
}

// proptest's random source does not build for wasm32-unknown-unknown.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod properties {
    use super::tests::agrees;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn agrees_on_numbers_drawn_from_the_grammar(
            text in r"[+-]?[0-9]{0,25}(\.[0-9]{0,25})?([eE][+-]?[0-9]{1,4})?"
        ) {
            prop_assert!(agrees(&text), "{:?}", text);
        }

        #[test]
        fn agrees_on_every_double_written_out(bits in any::<u64>()) {
            let value = f64::from_bits(bits);
            for text in [format!("{value}"), format!("{value:e}"), format!("{value:.3e}")] {
                prop_assert!(agrees(&text), "{:?}", text);
            }
        }

        #[test]
        fn agrees_on_any_short_text(text in r"[0-9eE.+\-a-zA-Z ]{0,8}") {
            prop_assert!(agrees(&text), "{:?}", text);
        }
    }
}
