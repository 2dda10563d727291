//! The scenario in a link and in the browser's storage.
//!
//! A link's fragment holds `s=` and the scenario as compact JSON (members at their defaults
//! left out), deflated (RFC 1951: in the page by the browser's `CompressionStream`, natively by
//! `miniz_oxide`; either reads the other's) and base64url-encoded without padding
//! (RFC 4648 §5, `base64`): URL-safe, so the fragment needs no escaping. The stored entry is
//! the scenario's JSON, which carries its version. Both read back to the same scenario.

use crate::sim::scenario::SCENARIO_VERSION;
use crate::sim::{Member, Problem, Scenario};
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;
use thiserror::Error;

/// What starts the scenario in a link's fragment (after `#`).
pub const FRAGMENT_PREFIX: &str = "s=";

/// Largest scenario a link may inflate to, bytes: far more than any scenario with an `.eng`
/// motor, small enough that an edited link cannot make the page inflate a bomb.
pub const MAX_INFLATED_BYTES: usize = 4 * 1024 * 1024;

/// Why a link or a stored entry does not hold a scenario.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ShareError {
    /// The fragment does not start with [`FRAGMENT_PREFIX`].
    #[error("it holds no rocket")]
    NoScenario,
    /// Not base64url text, or bytes that do not inflate: the link was cut or edited.
    #[error("it was cut short or edited; copy the whole link again")]
    Damaged,
    /// The browser cannot inflate links (it has no `DecompressionStream`).
    #[error("this browser is too old to open shared links (they need one from 2023 or later)")]
    Unsupported,
    /// The text is not a scenario of this version.
    #[error("it is not a rocket this page can read ({0})")]
    NotAScenario(String),
}

/// The bytes a link deflates: `scenario` as compact JSON without its default members.
pub fn link_json(scenario: &Scenario) -> Vec<u8> {
    compact_json(scenario).into_bytes()
}

/// The link fragment (without `#`) holding the deflated [`link_json`] of a scenario.
pub fn fragment_of_deflated(deflated: &[u8]) -> String {
    format!("{FRAGMENT_PREFIX}{}", URL_SAFE_NO_PAD.encode(deflated))
}

/// `bytes` as deflate's stored (uncompressed) blocks, RFC 1951 §3.2.4: a stream every
/// inflater reads, for a browser that has no compressor of its own (before 2023).
pub fn stored_deflate(bytes: &[u8]) -> Vec<u8> {
    let mut blocks: Vec<&[u8]> = bytes.chunks(usize::from(u16::MAX)).collect();
    if blocks.is_empty() {
        blocks.push(&[]);
    }
    let last = blocks.len() - 1;
    let mut out = Vec::with_capacity(bytes.len() + 5 * blocks.len());
    for (i, block) in blocks.into_iter().enumerate() {
        // Each block at most u16::MAX bytes long, so its length fits.
        let length = block.len() as u16;
        out.push(u8::from(i == last));
        out.extend(length.to_le_bytes());
        out.extend((!length).to_le_bytes());
        out.extend(block);
    }
    out
}

/// The deflated bytes in a link fragment (with or without its `#`).
pub fn deflated_of_fragment(fragment: &str) -> Result<Vec<u8>, ShareError> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    let code = fragment.strip_prefix(FRAGMENT_PREFIX).ok_or(ShareError::NoScenario)?;
    URL_SAFE_NO_PAD.decode(code.trim()).map_err(|_| ShareError::Damaged)
}

/// The scenario in a link's inflated bytes.
pub fn scenario_of_inflated(json: Vec<u8>) -> Result<Scenario, ShareError> {
    let text = String::from_utf8(json).map_err(|_| ShareError::Damaged)?;
    from_stored(&text)
}

/// The link fragment (without `#`) holding `scenario`, deflated here (`miniz_oxide`). The page
/// deflates in the browser instead (`CompressionStream`), which writes the same format.
#[cfg(not(target_arch = "wasm32"))]
pub fn to_fragment(scenario: &Scenario) -> String {
    fragment_of_deflated(&miniz_oxide::deflate::compress_to_vec(&link_json(scenario), 10))
}

/// The scenario in a link fragment (with or without its `#`), inflated here (`miniz_oxide`).
#[cfg(not(target_arch = "wasm32"))]
pub fn from_fragment(fragment: &str) -> Result<Scenario, ShareError> {
    let deflated = deflated_of_fragment(fragment)?;
    let json = miniz_oxide::inflate::decompress_to_vec_with_limit(&deflated, MAX_INFLATED_BYTES)
        .map_err(|_| ShareError::Damaged)?;
    scenario_of_inflated(json)
}

/// The text stored for `scenario`: its JSON.
pub fn to_stored(scenario: &Scenario) -> String {
    scenario.to_json()
}

/// The scenario in stored (or link) JSON text, if it is one of this version.
pub fn from_stored(text: &str) -> Result<Scenario, ShareError> {
    let scenario =
        Scenario::from_json(text).map_err(|e| ShareError::NotAScenario(e.to_string()))?;
    if scenario.version != SCENARIO_VERSION {
        let error = Problem::UnsupportedVersion { found: scenario.version }.at(Member::Version);
        return Err(ShareError::NotAScenario(error.to_string()));
    }
    Ok(scenario)
}

/// Members left out of links when their value, as compact JSON writes it, is the default
/// that reading fills in again: (member name, value). Compared on whole values, member by
/// member ([`without_defaults`]), never on a stretch of text, so that `0.05` is never taken
/// for `0.0`.
const DEFAULT_MEMBERS: [(&str, &str); 7] = [
    ("ignition_delay_s", "0.0"),
    ("drag", r#"{"kind":"constant","cd":0.2}"#),
    ("atmosphere", r#""constant""#),
    ("gravity", r#""constant""#),
    ("rtol", "1e-9"),
    ("atol", "1e-9"),
    ("integrator", r#"{"method":"rk4","dt_s":0.1}"#),
];

/// The scenario's compact JSON without the members that are at their defaults: a shorter link.
/// Formed from the saved file's JSON with its layout taken out, so that the bundle holds one
/// JSON writer for scenarios (a second, compact one, or a pass through a `serde_json::Value`,
/// costs kilobytes of the bundle).
fn compact_json(scenario: &Scenario) -> String {
    let json = without_layout(&scenario.to_json());
    let mut compact = String::with_capacity(json.len());
    match without_defaults(&json, 0, &mut compact) {
        Some(end) if end == json.len() => compact,
        // Not reached for the JSON serde_json writes; the whole text is a correct link too.
        _ => json,
    }
}

/// Writes the JSON value that starts at byte `at` of the compact `json` to `out`, leaving out
/// of every object the members of [`DEFAULT_MEMBERS`] whose value (itself written so first)
/// is the default. Returns where the value ends, or `None` where a bracket, a member or a
/// string is out of place (every step moves on, so it always ends).
fn without_defaults(json: &str, at: usize, out: &mut String) -> Option<usize> {
    let bytes = json.as_bytes();
    match *bytes.get(at)? {
        b'{' => {
            out.push('{');
            let (mut at, mut first) = (at + 1, true);
            while *bytes.get(at)? != b'}' {
                let key_end = string_end(bytes, at)?;
                let key = json.get(at + 1..key_end - 1)?;
                if bytes.get(key_end) != Some(&b':') {
                    return None;
                }
                let mut value = String::new();
                let end = without_defaults(json, key_end + 1, &mut value)?;
                if !DEFAULT_MEMBERS.contains(&(key, value.as_str())) {
                    out.push_str(if first { "" } else { "," });
                    out.push_str(json.get(at..=key_end)?);
                    out.push_str(&value);
                    first = false;
                }
                at = match bytes.get(end)? {
                    b',' => end + 1,
                    b'}' => end,
                    _ => return None,
                };
            }
            out.push('}');
            Some(at + 1)
        }
        b'[' => {
            out.push('[');
            let mut at = at + 1;
            while *bytes.get(at)? != b']' {
                at = without_defaults(json, at, out)?;
                match bytes.get(at)? {
                    b',' => {
                        out.push(',');
                        at += 1;
                    }
                    b']' => {}
                    _ => return None,
                }
            }
            out.push(']');
            Some(at + 1)
        }
        b'"' => {
            let end = string_end(bytes, at)?;
            out.push_str(json.get(at..end)?);
            Some(end)
        }
        _ => {
            let end = bytes[at..]
                .iter()
                .position(|b| matches!(b, b',' | b'}' | b']'))
                .map_or(bytes.len(), |n| at + n);
            out.push_str(json.get(at..end)?);
            Some(end)
        }
    }
}

/// The byte offset just after the JSON string whose `"` is at `start`, if it ends.
fn string_end(bytes: &[u8], start: usize) -> Option<usize> {
    let mut escaped = false;
    for (offset, &c) in bytes.get(start + 1..)?.iter().enumerate() {
        match (escaped, c) {
            (true, _) => escaped = false,
            (false, b'\\') => escaped = true,
            (false, b'"') => return Some(start + offset + 2),
            _ => {}
        }
    }
    None
}

/// `json` without the spaces and line breaks between its tokens (those inside strings kept).
fn without_layout(json: &str) -> String {
    let mut compact = String::with_capacity(json.len());
    let (mut in_string, mut escaped) = (false, false);
    for c in json.chars() {
        if in_string {
            compact.push(c);
            (in_string, escaped) = match (escaped, c) {
                (true, _) => (true, false),
                (false, '\\') => (true, true),
                (false, '"') => (false, false),
                _ => (true, false),
            };
        } else if !matches!(c, ' ' | '\n' | '\r' | '\t') {
            in_string = c == '"';
            compact.push(c);
        }
    }
    compact
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::sim::{MotorSpec, Stage};

    #[test]
    fn the_report_example_round_trips_in_a_short_link() {
        let scenario = Scenario::default();
        let fragment = to_fragment(&scenario);
        assert_eq!(from_fragment(&fragment), Ok(scenario.clone()));
        assert_eq!(from_fragment(&format!("#{fragment}")), Ok(scenario));
        eprintln!("the report's example: a fragment of {} characters", fragment.len());
        assert!(fragment.len() < 160, "{} characters: {fragment}", fragment.len());
    }

    #[test]
    fn an_embedded_eng_motor_fits_in_a_link_under_8_kb() {
        let mut scenario = Scenario::default();
        // A long thrust curve, as thrustcurve.org has them: 300 points of 5 significant digits.
        let points: String = (1..=300)
            .map(|i| {
                format!("{:.4} {:.3}\n", f64::from(i) * 0.013, 1500.0 + f64::from(i % 37) * 7.125)
            })
            .collect();
        let text = format!("; a long curve\nM1500 98 700 P 3.1 5.2 Test\n{points}");
        scenario.stages[0] = Stage {
            dry_mass_kg: 9.0,
            motor: MotorSpec::Eng { file_text: text, motor: None },
            ignition_delay_s: 0.0,
        };
        let fragment = to_fragment(&scenario);
        assert_eq!(from_fragment(&fragment), Ok(scenario));
        eprintln!("a 300-point .eng motor: a fragment of {} characters", fragment.len());
        assert!(fragment.len() < 8 * 1024, "{} characters", fragment.len());
    }

    #[test]
    fn defaults_left_out_of_links_are_the_scenarios_defaults() {
        // Each is how compact JSON writes the default member, so each is left out.
        let json = serde_json::to_string(&Scenario::default()).unwrap();
        assert_eq!(without_layout(&Scenario::default().to_json()), json);
        let compact = compact_json(&Scenario::default());
        for (name, _) in DEFAULT_MEMBERS {
            assert!(!compact.contains(&format!("\"{name}\"")), "{name} is left in: {compact}");
        }
        assert_eq!(Scenario::from_json(&compact).unwrap(), Scenario::default(), "{compact}");
        // Text that looks like a member inside a name stays: it is a string, not a member.
        let named = Scenario { name: r#","gravity":"constant""#.into(), ..Scenario::default() };
        assert_eq!(Scenario::from_json(&compact_json(&named)).unwrap(), named);
    }

    #[test]
    fn a_value_that_starts_like_a_default_is_kept() {
        // An upper stage lit 0.05 s after the one below: "0.0" is where its text starts.
        let mut scenario = Scenario::default();
        let upper = Stage { ignition_delay_s: 0.05, ..scenario.stages[0].clone() };
        scenario.stages.push(upper);
        let fragment = to_fragment(&scenario);
        assert_eq!(from_fragment(&fragment), Ok(scenario.clone()));
        let compact = compact_json(&scenario);
        assert!(compact.contains(r#""ignition_delay_s":0.05"#), "{compact}");
        assert!(!compact.contains(r#""ignition_delay_s":0.0,"#), "{compact}");
    }

    #[test]
    fn text_that_is_not_json_is_not_compacted_and_never_loops() {
        for text in ["[1}", "{\"a\" 1}", "{\"a\":1]", "[", "{\"a\":", "\"open", "[1,"] {
            assert_eq!(without_defaults(text, 0, &mut String::new()), None, "{text}");
        }
    }

    #[test]
    fn layout_comes_out_but_not_from_strings() {
        let named =
            Scenario { name: "a \"quoted\" name,\n with  spaces\\".into(), ..Scenario::default() };
        let compact = without_layout(&named.to_json());
        assert_eq!(compact, serde_json::to_string(&named).unwrap());
    }

    #[test]
    fn cut_or_edited_links_are_explained() {
        let fragment = to_fragment(&Scenario::default());
        let cut = &fragment[..fragment.len() / 2];
        assert!(matches!(
            from_fragment(cut),
            Err(ShareError::Damaged | ShareError::NotAScenario(_))
        ));
        let one_less = &fragment[..fragment.len() - 1];
        assert!(matches!(
            from_fragment(one_less),
            Err(ShareError::Damaged | ShareError::NotAScenario(_))
        ));
        assert_eq!(from_fragment("s=abc$def"), Err(ShareError::Damaged));
        assert_eq!(from_fragment("section-2"), Err(ShareError::NoScenario));
        let other_json =
            URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(b"{\"a\":1}", 6));
        assert!(matches!(
            from_fragment(&format!("s={other_json}")),
            Err(ShareError::NotAScenario(_))
        ));
        let v2 = to_stored(&Scenario { version: 2, ..Scenario::default() });
        let message = from_stored(&v2).unwrap_err().to_string();
        assert!(message.contains("version: must be 1") && message.contains("not 2"), "{message}");
    }

    /// A scenario with a tilted rail, wind and a parachute, as a file holds it.
    fn windy_scenario() -> Scenario {
        Scenario::from_json(include_str!("../tests/scenarios/budget-fixed-step-windy.json"))
            .unwrap()
    }

    #[test]
    fn stored_blocks_inflate_back() {
        let long: Vec<u8> = (0..150_000u32).map(|i| (i % 251) as u8).collect();
        for bytes in [&b""[..], b"{\"a\":1}", &long] {
            let stored = stored_deflate(bytes);
            let inflated = miniz_oxide::inflate::decompress_to_vec(&stored).unwrap();
            assert_eq!(inflated, bytes);
        }
        // The default scenario's link made so reads as the scenario.
        let link = fragment_of_deflated(&stored_deflate(&link_json(&Scenario::default())));
        assert_eq!(from_fragment(&link), Ok(Scenario::default()));
    }

    #[test]
    fn links_written_here_and_by_chromium_read_the_same() {
        // The page's browser test reads the first in Chromium; the second is what Chromium 156's
        // CompressionStream wrote for the same scenario (tests/web.rs logs it).
        let native = include_str!("../tests/links/windy-miniz.txt").trim();
        assert_eq!(to_fragment(&windy_scenario()), native, "rewrite tests/links/windy-miniz.txt");
        let chromium = include_str!("../tests/links/windy-chromium.txt").trim();
        assert_ne!(chromium, native, "the two compressors' bytes differ");
        assert_eq!(from_fragment(chromium), Ok(windy_scenario()));
    }
}
