//! Reading a scenario's JSON text: serde_json's errors, and three it does not give. A text
//! that does not start with `{` is another kind of file (a CSV, an `.eng` file), whose first
//! character serde_json would report as a token it expected otherwise ("expected ident"): it
//! is refused as not a scenario, with what a scenario looks like. A number too small for a
//! double (`1e-400`) is read by serde_json as 0, silently; a scenario file that says `1e-400`
//! means something else than 0, so it is refused, with its place. And serde reads a struct
//! from a list of its members' values in order (`"motor": ["constant", 20000, 500, 5]`): a
//! scenario's members are always named, so a list where an object belongs is refused too.

use crate::format::format_number;
use std::borrow::Cow;
use std::fmt;

/// Why a text is not a scenario.
#[derive(Debug)]
pub enum ReadError {
    /// The text does not start as every scenario does, with `{`: another kind of file (a CSV,
    /// an `.eng` file), a JSON array or value, or no text at all. It has no one place.
    NotAScenario,
    /// The text is not JSON, or not JSON of a scenario: serde_json's error, and where it is
    /// (serde_json's place, except for an unknown member inside a tagged object such as
    /// `motor`, which serde_json places at the object's end: the member's own place then).
    Json {
        /// serde_json's error.
        error: serde_json::Error,
        /// Line, from 1.
        line: usize,
        /// Column, from 1.
        column: usize,
    },
    /// A number with digits other than zero that a double rounds to 0.
    TooSmall {
        /// Line of the number, from 1.
        line: usize,
        /// Column of its first character, from 1.
        column: usize,
        /// The number as written.
        text: String,
    },
    /// A list (`[…]`) where an object with named members belongs.
    List {
        /// Line of the `[`, from 1.
        line: usize,
        /// Its column, from 1.
        column: usize,
        /// The member whose value it is.
        member: String,
    },
}

impl ReadError {
    /// Line of the problem, from 1 (0 where there is no one place).
    pub fn line(&self) -> usize {
        match self {
            ReadError::NotAScenario => 0,
            ReadError::Json { line, .. }
            | ReadError::TooSmall { line, .. }
            | ReadError::List { line, .. } => *line,
        }
    }

    /// Column of the problem, from 1 (0 where there is no one place).
    pub fn column(&self) -> usize {
        match self {
            ReadError::NotAScenario => 0,
            ReadError::Json { column, .. }
            | ReadError::TooSmall { column, .. }
            | ReadError::List { column, .. } => *column,
        }
    }

    /// Whether the text is not JSON at all (rather than JSON that is not a scenario).
    pub fn is_syntax(&self) -> bool {
        use serde_json::error::Category;
        matches!(self, ReadError::Json { error, .. } if matches!(error.classify(), Category::Syntax | Category::Eof))
    }
}

impl fmt::Display for ReadError {
    /// serde_json's message, and for a number too small the same form: "… at line L column C";
    /// for a text that is not a scenario, what a scenario is (its place would say nothing).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::NotAScenario => f.write_str(
                "not a scenario file: a scenario is a JSON file such as the page's Save scenario \
                 or `rocket-sim --example` writes, starting with {\"version\": 1, …}",
            ),
            ReadError::Json { error, line, column } => {
                let text = error.to_string();
                let suffix = format!(" at line {} column {}", error.line(), error.column());
                let problem = text.strip_suffix(&suffix).unwrap_or(&text);
                if *line == 0 {
                    write!(f, "{problem}")
                } else {
                    write!(f, "{problem} at line {line} column {column}")
                }
            }
            ReadError::TooSmall { line, column, text } => write!(
                f,
                "{} is too small for a number of this program (it would be read as 0): write 0, or a number of at least {} at line {line} column {column}",
                shortened(text),
                format_number(f64::MIN_POSITIVE)
            ),
            ReadError::List { line, column, member } => write!(
                f,
                "`{member}` must be an object with named members, not a list at line {line} column {column}"
            ),
        }
    }
}

impl std::error::Error for ReadError {}

/// The longest number a message quotes in full, bytes (a number is ASCII).
const QUOTED_NUMBER_BYTES: usize = 24;

/// `number` as a message quotes it: whole if short, else its start and end around an ellipsis
/// (a file may hold a number of a hundred thousand digits).
fn shortened(number: &str) -> String {
    match (number.get(..12), number.get(number.len().saturating_sub(8)..)) {
        (Some(start), Some(end)) if number.len() > QUOTED_NUMBER_BYTES => format!("{start}…{end}"),
        _ => number.to_string(),
    }
}

/// The scenario type's reader, with the checks serde_json does not make.
pub(crate) fn from_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, ReadError> {
    // JSON's white space is ASCII.
    let start = text.bytes().position(|b| !b.is_ascii_whitespace()).unwrap_or(text.len());
    if text.as_bytes().get(start) != Some(&b'{') {
        return Err(ReadError::NotAScenario);
    }
    let value = serde_json::from_str(text).map_err(|error| {
        // A list where a tagged object belongs (a motor, a drag model, a deployment) is refused
        // by its reader; said as for any other object, naming the member.
        let list = error.to_string().starts_with("invalid type: sequence");
        match first_unread_problem(text) {
            Some(problem @ ReadError::List { .. }) if list => problem,
            _ => located(text, error),
        }
    })?;
    match first_unread_problem(text) {
        Some(error) => Err(error),
        None => Ok(value),
    }
}

/// The members whose values are lists: a scenario's stages and pinned scenarios, a histogram's
/// counts, a Cd–Mach table's points (each point a list of two numbers).
const LIST_MEMBERS: [&str; 4] = ["stages", "pinned", "histogram", "points"];

/// What a scan of the text is inside: an object (with the last key read in it) or a list (with
/// the member whose value it is).
enum Container<'a> {
    Object { key: Option<Cow<'a, str>> },
    List { member: Option<Cow<'a, str>> },
}

/// Whether a list may open here, inside `within` (the innermost container): only as a member
/// of [`LIST_MEMBERS`], or as a point of a Cd–Mach table's list.
fn list_allowed(within: Option<&Container>) -> bool {
    match within {
        Some(Container::Object { key: Some(key) }) => LIST_MEMBERS.contains(&key.as_ref()),
        Some(Container::List { member: Some(member) }) => member == "points",
        _ => false,
    }
}

/// The first problem serde_json does not report in the (JSON) `text`: a number that has a
/// digit other than 0 but reads as 0, or a list where an object belongs.
fn first_unread_problem(text: &str) -> Option<ReadError> {
    let (mut line, mut line_start) = (1, 0);
    let mut within: Vec<Container> = Vec::new();
    let bytes = text.as_bytes();
    let place = |i: usize, line_start: usize| text[line_start..i].chars().count() + 1;
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            b'"' => {
                let end = string_end(bytes, i);
                if let Some(Container::Object { key }) = within.last_mut() {
                    let after = text[end..].trim_start();
                    if after.starts_with(':') {
                        *key = key_text(text.get(i..end).unwrap_or_default());
                    }
                }
                i = end;
                continue;
            }
            b'{' => within.push(Container::Object { key: None }),
            b'[' => {
                let member = match within.last() {
                    Some(Container::Object { key }) => key.clone(),
                    Some(Container::List { member }) => member.clone(),
                    None => None,
                };
                if !list_allowed(within.last()) {
                    let member = member.unwrap_or_default().into_owned();
                    let column = place(i, line_start);
                    return Some(ReadError::List { line, column, member });
                }
                within.push(Container::List { member });
            }
            b'}' | b']' => {
                within.pop();
            }
            b'-' | b'0'..=b'9' => {
                let end = bytes[i..]
                    .iter()
                    .position(|b| {
                        !(b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.' | b'e' | b'E'))
                    })
                    .map_or(bytes.len(), |n| i + n);
                let literal = &text[i..end];
                let mantissa = literal.split(['e', 'E']).next().unwrap_or("");
                let nonzero = mantissa.bytes().any(|b| matches!(b, b'1'..=b'9'));
                if nonzero && crate::decimal::parse_f64(literal) == Some(0.0) {
                    let column = place(i, line_start);
                    return Some(ReadError::TooSmall { line, column, text: literal.to_string() });
                }
                i = end;
                continue;
            }
            b'\n' => (line, line_start) = (line + 1, i + 1),
            _ => {}
        }
        i += 1;
    }
    None
}

/// A member's name from its quoted JSON text: as written, or decoded where it has escapes
/// (`"st\u0061ges"` is `stages`; a name that does not decode is no member's).
fn key_text(quoted: &str) -> Option<Cow<'_, str>> {
    let raw = quoted.get(1..quoted.len().saturating_sub(1))?;
    if !raw.contains('\\') {
        return Some(Cow::Borrowed(raw));
    }
    let (mut name, mut rest) = (String::new(), raw);
    while let Some(at) = rest.find('\\') {
        name.push_str(&rest[..at]);
        let escaped = rest.get(at + 1..)?;
        let (c, used) = match escaped.as_bytes().first()? {
            b'u' => (char::from_u32(u32::from_str_radix(escaped.get(1..5)?, 16).ok()?)?, 5),
            b'n' => ('\n', 1),
            b't' => ('\t', 1),
            b'r' => ('\r', 1),
            b'b' => ('\u{8}', 1),
            b'f' => ('\u{c}', 1),
            &other => (char::from(other), 1),
        };
        name.push(c);
        rest = escaped.get(used..)?;
    }
    name.push_str(rest);
    Some(Cow::Owned(name))
}

/// The byte offset just after the string that starts with the `"` at `start`.
fn string_end(bytes: &[u8], start: usize) -> usize {
    let mut escaped = false;
    for (offset, &c) in bytes[start + 1..].iter().enumerate() {
        match (escaped, c) {
            (true, _) => escaped = false,
            (false, b'\\') => escaped = true,
            (false, b'"') => return start + offset + 2,
            _ => {}
        }
    }
    bytes.len()
}

/// serde_json's `error` with its place, moved for an unknown member to the member's key: the
/// last `"name":` before the place serde_json gives (the end of the object holding it).
fn located(text: &str, error: serde_json::Error) -> ReadError {
    let (line, column) = (error.line(), error.column());
    let message = error.to_string();
    let unknown = message.strip_prefix("unknown field `").and_then(|rest| rest.split('`').next());
    let key_place = unknown.and_then(|name| {
        let end = byte_offset(text, line, column)?;
        let key = format!("\"{name}\"");
        let before = &text[..end];
        let mut search_end = before.len();
        while let Some(at) = before[..search_end].rfind(&key) {
            let after = before[at + key.len()..].trim_start();
            if after.starts_with(':') {
                return Some(place_of(text, at));
            }
            search_end = at;
        }
        None
    });
    let (line, column) = key_place.unwrap_or((line, column));
    ReadError::Json { error, line, column }
}

/// The byte offset of line `line`, column `column` (both from 1), if the text has it.
fn byte_offset(text: &str, line: usize, column: usize) -> Option<usize> {
    let line_start =
        if line <= 1 { 0 } else { text.match_indices('\n').nth(line - 2).map(|(at, _)| at + 1)? };
    let rest = &text[line_start..];
    let within = rest.char_indices().nth(column.saturating_sub(1)).map_or(rest.len(), |(at, _)| at);
    Some(line_start + within)
}

/// The line and column (from 1) of byte offset `at`.
fn place_of(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |n| n + 1);
    (line, before[line_start..].chars().count() + 1)
}

#[cfg(test)]
mod tests {
    use crate::Scenario;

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
    fn an_unknown_member_inside_a_tagged_object_is_placed_at_its_key() {
        let file = Scenario::default()
            .to_json()
            .replace("\"burn_rate_kg_s\": 5.0", "\"burn_rate_kg_s\": 5.0,\n        \"bogus\": 1");
        let error = Scenario::from_json(&file).unwrap_err();
        let line = file.lines().position(|l| l.contains("bogus")).unwrap() + 1;
        assert_eq!((error.line(), error.column()), (line, 9), "{error}");
        assert!(error.to_string().ends_with(&format!("at line {line} column 9")), "{error}");
        // At the top level serde_json's place (just after the key) stays.
        let top = Scenario::default().to_json().replace("\"area_m2\"", "\"area_m3\"");
        let error = Scenario::from_json(&top).unwrap_err();
        let line = top.lines().position(|l| l.contains("area_m3")).unwrap() + 1;
        assert_eq!(error.line(), line, "{error}");
    }

    #[test]
    fn a_long_number_too_small_is_quoted_short() {
        let tiny = format!("0.{}1", "0".repeat(100_000));
        let file = Scenario::default()
            .to_json()
            .replace("\"area_m2\": 0.5", &format!("\"area_m2\": {tiny}"));
        let message = Scenario::from_json(&file).unwrap_err().to_string();
        assert!(message.starts_with("0.0000000000…00000001 is too small"), "{message}");
        assert!(message.chars().count() < 250, "{message}");
    }

    #[test]
    fn a_list_where_an_object_belongs_is_refused_naming_its_member() {
        let file = Scenario::default().to_json();
        let start = file.find("\"motor\": {").unwrap() + "\"motor\": ".len();
        let end = start + file[start..].find('}').unwrap() + 1;
        let listed = format!("{}[\"constant\", 20000, 500, 5]{}", &file[..start], &file[end..]);
        let error = Scenario::from_json(&listed).unwrap_err();
        let line = listed.lines().position(|l| l.contains("[\"constant\"")).unwrap() + 1;
        assert_eq!(error.line(), line, "{error}");
        assert!(
            error.to_string().starts_with("`motor` must be an object with named members"),
            "{error}"
        );
        let whole = Scenario::from_json("[1,\"\",\"\",[],0.5]").unwrap_err();
        assert!(whole.to_string().starts_with("not a scenario file"), "{whole}");
    }

    #[test]
    fn a_member_name_written_with_escapes_is_its_name() {
        let file = Scenario::default().to_json().replacen("\"stages\"", "\"st\\u0061ges\"", 1);
        assert!(file.contains("st\\u0061ges"), "{file}");
        assert_eq!(Scenario::from_json(&file).unwrap(), Scenario::default());
    }

    #[test]
    fn member_names_with_any_escape_decode_or_are_no_name() {
        use super::key_text;
        assert_eq!(key_text(r#""st\u0061ges""#).as_deref(), Some("stages"));
        assert_eq!(key_text(r#""a\"b\\c\/d""#).as_deref(), Some("a\"b\\c/d"));
        for odd in [r#""\u12""#, r#""\""#, r#""\uD800""#, "\"\\\u{e9}\"", r#""\u00e9x""#, "\"", ""]
        {
            let _ = key_text(odd);
        }
    }

    #[test]
    fn lists_where_lists_belong_pass() {
        let drag = crate::drag::DragModel::MachTable { points: vec![(0.0, 0.3), (1.0, 0.5)] };
        let scenario = Scenario { drag, pinned: vec![Scenario::default()], ..Scenario::default() };
        let read =
            Scenario::from_json(&scenario.to_json()).expect("lists of stages, points, pinned");
        assert_eq!(read, scenario);
        // A name may hold brackets: they are text.
        let named = Scenario { name: "[not a list] {nor an object}".into(), ..Scenario::default() };
        assert_eq!(Scenario::from_json(&named.to_json()).unwrap(), named);
    }

    #[test]
    fn a_text_that_does_not_start_with_a_brace_is_not_a_scenario() {
        for text in [
            "time_s,altitude_m\n0,0\n",
            "\n  [1, 2]",
            "; an .eng file\nC6 18 70 0 0.0108 0.0231 Estes\n",
            "",
        ] {
            let error = Scenario::from_json(text).unwrap_err();
            assert!(matches!(error, super::ReadError::NotAScenario), "{text:?}: {error:?}");
            let message = error.to_string();
            assert!(
                message.starts_with("not a scenario file: a scenario is a JSON file"),
                "{message}"
            );
            assert!(message.contains("{\"version\": 1, …}"), "{message}");
            assert!(!error.is_syntax());
        }
        // A scenario's text after white space is read as before.
        let spaced = format!("\n  {}", Scenario::default().to_json());
        assert_eq!(Scenario::from_json(&spaced).unwrap(), Scenario::default());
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
