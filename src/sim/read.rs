//! Reading a scenario's JSON text: serde_json's errors, and one it does not give. A number
//! too small for a double (`1e-400`) is read by serde_json as 0, silently; a scenario file
//! that says `1e-400` means something else than 0, so it is refused, with its place.

use super::format::format_number;
use std::fmt;

/// Why a text is not a scenario.
#[derive(Debug)]
pub enum ReadError {
    /// The text is not JSON, or not JSON of a scenario (serde_json says where and why).
    Json(serde_json::Error),
    /// A number with digits other than zero that a double rounds to 0.
    TooSmall {
        /// Line of the number, from 1.
        line: usize,
        /// Column of its first character, from 1.
        column: usize,
        /// The number as written.
        text: String,
    },
}

impl ReadError {
    /// Line of the problem, from 1 (0 where there is no one place).
    pub fn line(&self) -> usize {
        match self {
            ReadError::Json(error) => error.line(),
            ReadError::TooSmall { line, .. } => *line,
        }
    }

    /// Column of the problem, from 1.
    pub fn column(&self) -> usize {
        match self {
            ReadError::Json(error) => error.column(),
            ReadError::TooSmall { column, .. } => *column,
        }
    }

    /// Whether the text is not JSON at all (rather than JSON that is not a scenario).
    pub fn is_syntax(&self) -> bool {
        use serde_json::error::Category;
        matches!(self, ReadError::Json(e) if matches!(e.classify(), Category::Syntax | Category::Eof))
    }
}

impl fmt::Display for ReadError {
    /// serde_json's message, and for a number too small the same form: "… at line L column C".
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Json(error) => write!(f, "{error}"),
            ReadError::TooSmall { line, column, text } => write!(
                f,
                "{text} is too small for a number of this program (it would be read as 0): write 0, or a number of at least {} at line {line} column {column}",
                format_number(f64::MIN_POSITIVE)
            ),
        }
    }
}

impl std::error::Error for ReadError {}

/// The scenario type's reader, with the check serde_json does not make.
pub(crate) fn from_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, ReadError> {
    let value = serde_json::from_str(text).map_err(ReadError::Json)?;
    match first_underflow(text) {
        Some(error) => Err(error),
        None => Ok(value),
    }
}

/// The first number in `text` (outside strings) that has a digit other than 0 but reads as 0.
fn first_underflow(text: &str) -> Option<ReadError> {
    let (mut line, mut line_start) = (1, 0);
    let (mut in_string, mut escaped) = (false, false);
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if in_string {
            (in_string, escaped) = match (escaped, c) {
                (true, _) => (true, false),
                (false, b'\\') => (true, true),
                (false, b'"') => (false, false),
                _ => (true, false),
            };
        } else if c == b'"' {
            in_string = true;
        } else if c == b'-' || c.is_ascii_digit() {
            let end = bytes[i..]
                .iter()
                .position(|b| {
                    !(b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.' | b'e' | b'E'))
                })
                .map_or(bytes.len(), |n| i + n);
            let literal = &text[i..end];
            let mantissa = literal.split(['e', 'E']).next().unwrap_or("");
            let nonzero = mantissa.bytes().any(|b| matches!(b, b'1'..=b'9'));
            if nonzero && literal.parse::<f64>() == Ok(0.0) {
                let column = text[line_start..i].chars().count() + 1;
                return Some(ReadError::TooSmall { line, column, text: literal.to_string() });
            }
            i = end;
            continue;
        }
        if c == b'\n' {
            (line, line_start) = (line + 1, i + 1);
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use crate::sim::Scenario;

    #[test]
    fn a_number_too_small_for_a_double_is_refused_with_its_place() {
        let file = Scenario::default().to_json().replace("\"area_m2\": 0.5", "\"area_m2\": 1e-400");
        let error = Scenario::from_json(&file).unwrap_err();
        let line = file.lines().position(|l| l.contains("1e-400")).unwrap() + 1;
        assert_eq!((error.line(), error.column()), (line, 14), "{error}");
        assert!(error.to_string().starts_with("1e-400 is too small"), "{error}");
        assert!(!error.is_syntax());
    }

    #[test]
    fn zeros_small_numbers_and_strings_pass() {
        let scenario = Scenario {
            name: "1e-400 in a \"name\" is text".into(),
            area_m2: 1e-300,
            ..Scenario::default()
        };
        let file = scenario.to_json().replace("\"area_m2\": 1e-300", "\"area_m2\": -0.0e-400");
        let read = Scenario::from_json(&file).expect("0 written small is still 0");
        assert_eq!(read.name, scenario.name);
        assert_eq!(read.area_m2, 0.0);
    }
}
