//! Tests of [`parse_eng`]: leniency towards real-world files, and one error per defect, with
//! its line number and message.

use super::{parse_eng, EngError, Motor};

const C6: &str = include_str!("data/Estes_C6.eng");
const B6: &str = include_str!("data/Estes_B6-0.eng");
const HEADER: &str = "C6 18 70 0-3-5-7 0.0108 0.0231 Estes\n";

fn only_motor(text: &str) -> Motor {
    let mut motors = parse_eng(text).unwrap();
    assert_eq!(motors.len(), 1);
    motors.remove(0)
}

fn message(text: &str) -> String {
    parse_eng(text).unwrap_err().to_string()
}

/// Two files joined into one leave the second's byte-order mark at the start of its header
/// line: it is not part of the motor's name.
#[test]
fn a_byte_order_mark_at_a_later_header_is_not_part_of_the_name() {
    let joined =
        format!("{}\n\u{feff}M1 18 70 0 0.0108 0.0231 Test\n0.1 10\n0.5 0\n", C6.trim_end());
    let motors = parse_eng(&joined).expect("both motors read");
    let names: Vec<&str> = motors.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["C6", "M1"]);
}

#[test]
fn line_endings_spaces_tabs_comments_and_bom_give_the_same_motor() {
    let plain = only_motor(C6);
    let padded: String = C6.lines().map(|l| format!(" \t {l} \t \n")).collect();
    let commented: String = C6.lines().map(|l| format!("; note\n\n{l} ; why\n")).collect();
    let variants = [
        C6.replace('\n', "\r\n"),
        C6.replace('\n', "\r"),
        C6.trim_end().to_string(),
        format!("\u{feff}{C6}"),
        padded,
        commented,
        C6.replace("Estes \n", "Estes\n0 0\n"),
        C6.replace("Estes \n", "Estes\n0.0 0.000\n"),
    ];
    for (i, text) in variants.iter().enumerate() {
        assert_eq!(only_motor(text), plain, "variant {i}");
    }
}

#[test]
fn several_motors_in_one_file_are_read_in_order() {
    let expected = [only_motor(C6), only_motor(B6)];
    for separator in ["", ";\n", "\n\n; next motor\n"] {
        let motors = parse_eng(&format!("{C6}{separator}{B6}")).unwrap();
        assert_eq!(motors, expected, "separator {separator:?}");
    }
}

#[test]
fn manufacturer_is_the_rest_of_the_header_line() {
    let motor = only_motor("X1 29 98 P 0.01 0.05  Acme  Rocket Co \t\n1 2\n2 0\n");
    assert_eq!((motor.name.as_str(), motor.delays.as_str()), ("X1", "P"));
    assert_eq!(motor.manufacturer, "Acme  Rocket Co");
}

#[test]
fn last_point_with_thrust_is_accepted_and_ends_the_burn() {
    let motor = only_motor(&format!("{HEADER}0.5 10\n1.0 8\n"));
    assert_eq!(motor.curve.burn_time_s(), 1.0);
    assert_eq!(motor.curve.points().last(), Some(&(1.0, 8.0)));
    assert_eq!(motor.curve.thrust_at_n(1.01), 0.0);
}

/// Asserts that `text` fails with exactly `expected`.
fn assert_fails(text: &str, expected: &str) {
    assert_eq!(message(text), expected, "input {text:?}");
}

#[test]
fn malformed_header_names_the_line_and_field() {
    let fields = "name diameter length delays propellant-kg total-kg manufacturer";
    assert_fails(
        "C6 18 70 0-3-5-7 0.0108\n0.1 1\n",
        &format!("line 1: the header needs 7 fields ({fields}), found 5"),
    );
    assert_fails(
        &format!("{HEADER}0.1 1\nC6 18 70\n"),
        &format!("line 3: the header needs 7 fields ({fields}), found 3"),
    );
    assert_fails(
        "C6 x 70 0 0.01 0.02 E\n1 1\n",
        "line 1: expected the diameter in mm (a number), found \"x\"",
    );
    assert_fails(
        "C6 18 inf 0 0.01 0.02 E\n",
        "line 1: expected the length in mm (a number), found \"inf\"",
    );
    assert_fails(
        "C6 18 70 0 0.01 1e400 E\n",
        "line 1: expected the total loaded mass in kg (a number), found \"1e400\"",
    );
    assert_fails(
        "C6 0 70 0 0.01 0.02 E\n",
        "line 1: the diameter in mm must be more than 0, found 0",
    );
    assert_fails(
        "C6 18 70 0 -0.01 0.02 E\n",
        "line 1: the propellant mass in kg must be 0 or more, found -0.01",
    );
    assert_fails(
        "C6 18 70 0 0.03 0.02 E\n",
        "line 1: the propellant mass (0.03 kg) must be less than the total loaded mass (0.02 kg)",
    );
    assert_fails(
        &format!("{HEADER}{HEADER}0.1 1\n"),
        "line 1: motor \"C6\" has no time-thrust lines after its header",
    );
}

#[test]
fn malformed_points_name_the_line_and_what_was_found() {
    let expected = "expected a time and a thrust (two numbers), found";
    assert_fails(&format!("{HEADER}0.1 1\n0.5 abc\n"), &format!("line 3: {expected} \"0.5 abc\""));
    assert_fails(&format!("{HEADER}0.1 nan\n"), &format!("line 2: {expected} \"0.1 nan\""));
    assert_fails(&format!("{HEADER}0.1 1 2\n"), &format!("line 2: {expected} \"0.1 1 2\""));
    assert_fails(
        &format!("{HEADER}0.3 1\n0.2 1\n"),
        "line 3: times must increase: 0.2 s after 0.3 s",
    );
    assert_fails(
        &format!(";c\n{HEADER};c\n0.1 1\n\n0.1 2\n"),
        "line 6: times must increase: 0.1 s after 0.1 s",
    );
    assert_fails(&format!("{HEADER}-0.1 1\n"), "line 2: times must not be negative, found -0.1 s");
    assert_fails(
        &format!("{HEADER}0.1 -1\n"),
        "line 2: thrust must not be negative, found -1 N at 0.1 s",
    );
    assert_fails(
        &format!("{HEADER}0 5\n"),
        "line 2: the curve needs a point after 0 s (its last time is the burn time)",
    );
    assert_fails(
        &format!("{HEADER}1e308 1e308\n1.7e308 1e308\n"),
        "line 2: the total impulse is too large to compute (numbers beyond 1e308)",
    );
}

#[test]
fn empty_or_comment_only_text_has_no_motor() {
    for text in ["", "\n\n", "; just a comment\r\n;\r\n", "\u{feff}", " \t "] {
        assert_eq!(parse_eng(text), Err(EngError::NoMotor), "input {text:?}");
    }
    assert!(message("").starts_with("no motor found"));
}

#[test]
fn a_megabyte_line_is_quoted_briefly() {
    let long_line = "7".repeat(1 << 20) + " x";
    let text = format!("{HEADER}0.1 1\n{long_line}\n");
    let error = message(&text);
    assert!(error.starts_with("line 3: expected a time and a thrust"), "{error}");
    assert!(error.len() < 200, "{} bytes", error.len());
    let header_error = message(&format!("{} 18 70 0 0.01 0.02\n", "é".repeat(1 << 19)));
    assert!(header_error.starts_with("line 1: the header needs 7 fields"));
}
