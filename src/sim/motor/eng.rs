//! Parser for RASP `.eng` thrust-curve files.
//!
//! Format: thrustcurve.org, "RASP Engine File Format"
//! (<https://www.thrustcurve.org/info/raspformat.html>), as read by OpenRocket and RocketPy and
//! as written in the files distributed with OpenRocket. A file holds one or more motors; each
//! is a header line of seven whitespace-separated fields — name, diameter (mm), length (mm),
//! delays (dash-separated, `0` none, `P` plugged), propellant mass (kg), total loaded mass (kg),
//! manufacturer (the rest of the line) — followed by one `time thrust` pair (s, N) per line.
//!
//! Leniency, for files in the wild: `;` starts a comment anywhere on a line; blank lines,
//! LF, CRLF or CR-only line ends, a UTF-8 byte-order mark and spaces or tabs around fields are
//! ignored. A new motor starts at a line that is not a `time thrust` pair and whose first field
//! is not a number. The RASP rule that the last point has thrust 0 is not enforced: the curve
//! ends at the last point whatever its thrust, and thrust is 0 after it (no point is added).
//! Units: the header keeps the file's mm and kg; the curve is in s and N.

use super::curve::{check_point, num, CurveError, ThrustCurve};
use super::Motor;
use crate::decimal::parse_f64;
use thiserror::Error;

/// What to write for the seven header fields, quoted in error messages.
const HEADER_FIELDS: &str = "name diameter length delays propellant-kg total-kg manufacturer";

/// Most time-thrust points one motor may have: the published curves of real motors have tens
/// to a few hundred (thrustcurve.org), so this refuses only damaged or generated files, and
/// bounds the work of reading and flying one (a file of 300 000 points took 50 s to fly).
pub const MAX_CURVE_POINTS: usize = 10_000;

/// Longest excerpt of a line quoted in an error message, in characters.
const EXCERPT_CHARS: usize = 60;

/// Why a `.eng` text could not be read. Line numbers count from 1, as editors do.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum EngError {
    /// The text holds no header line (it is empty, or only comments and blank lines).
    #[error(
        "no motor found: a .eng file needs a header line ({HEADER_FIELDS}) and time-thrust lines"
    )]
    NoMotor,
    /// A header line has fewer than seven fields.
    #[error("line {line}: the header needs 7 fields ({HEADER_FIELDS}), found {found}")]
    HeaderFieldCount {
        /// Line number, from 1.
        line: usize,
        /// Number of fields on the line.
        found: usize,
    },
    /// A numeric header field is not a finite number.
    #[error("line {line}: expected the {field} (a number), found \"{found}\"")]
    HeaderNumber {
        /// Line number, from 1.
        line: usize,
        /// Which field, with its unit, e.g. "diameter in mm".
        field: &'static str,
        /// The text found instead (shortened if long).
        found: String,
    },
    /// A numeric header field is out of range.
    #[error("line {line}: the {field} must be {rule}, found {}", num(*found))]
    HeaderRange {
        /// Line number, from 1.
        line: usize,
        /// Which field, with its unit, e.g. "diameter in mm".
        field: &'static str,
        /// The allowed range, e.g. "more than 0".
        rule: &'static str,
        /// The value found.
        found: f64,
    },
    /// The propellant would weigh as much as the loaded motor or more.
    #[error(
        "line {line}: the propellant mass ({} kg) must be less than the total loaded mass ({} kg)",
        num(*propellant_kg),
        num(*total_kg)
    )]
    PropellantNotLessThanTotal {
        /// Line number, from 1.
        line: usize,
        /// Propellant mass found, kg.
        propellant_kg: f64,
        /// Total loaded mass found, kg.
        total_kg: f64,
    },
    /// A data line is not two finite numbers.
    #[error("line {line}: expected a time and a thrust (two numbers), found \"{found}\"")]
    PointFields {
        /// Line number, from 1.
        line: usize,
        /// The text found instead (shortened if long).
        found: String,
    },
    /// A curve with more points than any real motor's file has.
    #[error("line {line}: motor \"{name}\" has more than {} time-thrust points; the thrust curves of real motors have fewer than 1 000", crate::format::format_number(MAX_CURVE_POINTS as f64))]
    TooManyPoints {
        /// Line number of the first point over the limit, from 1.
        line: usize,
        /// The motor's name.
        name: String,
    },
    /// A header is followed by no data line.
    #[error("line {line}: motor \"{name}\" has no time-thrust lines after its header")]
    NoPoints {
        /// Line number of the header, from 1.
        line: usize,
        /// The motor's name.
        name: String,
    },
    /// The points do not form a thrust curve (negative, or times not increasing).
    #[error("line {line}: {source}")]
    Curve {
        /// Line number of the offending point (of the header if no one point is to blame).
        line: usize,
        /// What is wrong with the curve.
        source: CurveError,
    },
}

/// `motor` as the text of a RASP `.eng` file that [`parse_eng`] reads back as the same motor:
/// its header, then every knot of its curve (the (0 s, 0 N) one included), each number in its
/// shortest form that reads back exactly.
pub fn to_eng_text(motor: &Motor) -> String {
    let mut text = format!(
        "{} {} {} {} {} {} {}\n",
        motor.name,
        motor.diameter_mm,
        motor.length_mm,
        motor.delays,
        motor.propellant_mass_kg,
        motor.total_mass_kg,
        motor.manufacturer
    );
    for (t_s, f_n) in motor.curve.points() {
        text.push_str(&format!("{t_s} {f_n}\n"));
    }
    text
}

/// Reads every motor in a RASP `.eng` text, in file order. Never panics on any input.
pub fn parse_eng(text: &str) -> Result<Vec<Motor>, EngError> {
    let mut motors = Vec::new();
    let mut current: Option<PendingMotor> = None;
    for (line, content) in numbered_lines(text) {
        if content.is_empty() {
            continue;
        }
        match current.as_mut() {
            Some(pending) if !starts_header(content) => pending.push_point(line, content)?,
            _ => {
                if let Some(pending) = current.take() {
                    motors.push(pending.finish()?);
                }
                current = Some(PendingMotor::from_header(line, content)?);
            }
        }
    }
    if let Some(pending) = current {
        motors.push(pending.finish()?);
    }
    if motors.is_empty() {
        return Err(EngError::NoMotor);
    }
    Ok(motors)
}

/// The lines with their numbers (from 1), each cut at `;` and trimmed, without the byte-order
/// marks an editor or a concatenation of files leaves at a line's start (`trim` keeps them:
/// U+FEFF is not white space).
fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let separator = if text.contains('\n') { '\n' } else { '\r' };
    text.split(separator).enumerate().map(|(i, raw)| {
        let content = raw.trim_start_matches('\u{feff}').split(';').next().unwrap_or_default();
        (i + 1, content.trim().trim_start_matches('\u{feff}'))
    })
}

/// Whether a non-empty line after a header begins the next motor rather than adding a point.
fn starts_header(content: &str) -> bool {
    let mut fields = content.split_whitespace();
    let first_is_number = fields.next().is_some_and(|f| parse_f64(f).is_some());
    !first_is_number && fields.count() != 1
}

/// A finite number, or `None`.
fn parse_finite(text: &str) -> Option<f64> {
    parse_f64(text).filter(|value| value.is_finite())
}

/// `text`, shortened to [`EXCERPT_CHARS`] characters for quoting in a message.
fn excerpt(text: &str) -> String {
    match text.char_indices().nth(EXCERPT_CHARS) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text.to_string(),
    }
}

/// The first six fields of a header line and the rest of it (the manufacturer).
fn split_header(content: &str) -> Option<([&str; 6], &str)> {
    let mut fields = [""; 6];
    let mut rest = content.trim();
    for field in &mut fields {
        let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
        *field = &rest[..end];
        rest = rest[end..].trim_start();
    }
    (!rest.is_empty()).then_some((fields, rest))
}

/// The header fields of a motor, as read.
struct Header {
    name: String,
    diameter_mm: f64,
    length_mm: f64,
    delays: String,
    propellant_mass_kg: f64,
    total_mass_kg: f64,
    manufacturer: String,
}

impl Header {
    /// Checks that sizes and masses are physical: positive sizes and loaded mass, propellant
    /// of 0 or more and lighter than the loaded motor.
    fn check_ranges(&self, line: usize) -> Result<(), EngError> {
        let range = |field, rule, found| Err(EngError::HeaderRange { line, field, rule, found });
        if self.diameter_mm <= 0.0 {
            return range("diameter in mm", "more than 0", self.diameter_mm);
        }
        if self.length_mm <= 0.0 {
            return range("length in mm", "more than 0", self.length_mm);
        }
        if self.propellant_mass_kg < 0.0 {
            return range("propellant mass in kg", "0 or more", self.propellant_mass_kg);
        }
        if self.total_mass_kg <= 0.0 {
            return range("total loaded mass in kg", "more than 0", self.total_mass_kg);
        }
        if self.propellant_mass_kg >= self.total_mass_kg {
            let (propellant_kg, total_kg) = (self.propellant_mass_kg, self.total_mass_kg);
            return Err(EngError::PropellantNotLessThanTotal { line, propellant_kg, total_kg });
        }
        Ok(())
    }
}

/// A motor whose header has been read and whose points are being collected.
struct PendingMotor {
    /// The header fields.
    header: Header,
    /// Line number of the header.
    header_line: usize,
    /// Points read so far and the line of each.
    points: Vec<(f64, f64)>,
    point_lines: Vec<usize>,
}

impl PendingMotor {
    /// Reads a header line.
    fn from_header(line: usize, content: &str) -> Result<Self, EngError> {
        let Some((fields, manufacturer)) = split_header(content) else {
            let found = content.split_whitespace().count();
            return Err(EngError::HeaderFieldCount { line, found });
        };
        let number = |index: usize, field: &'static str| {
            let found = || EngError::HeaderNumber { line, field, found: excerpt(fields[index]) };
            parse_finite(fields[index]).ok_or_else(found)
        };
        let diameter_mm = number(1, "diameter in mm")?;
        let length_mm = number(2, "length in mm")?;
        let propellant_mass_kg = number(4, "propellant mass in kg")?;
        let total_mass_kg = number(5, "total loaded mass in kg")?;
        let header = Header {
            name: fields[0].to_string(),
            diameter_mm,
            length_mm,
            delays: fields[3].to_string(),
            propellant_mass_kg,
            total_mass_kg,
            manufacturer: manufacturer.to_string(),
        };
        header.check_ranges(line)?;
        Ok(PendingMotor { header, header_line: line, points: Vec::new(), point_lines: Vec::new() })
    }

    /// Reads a `time thrust` line and checks it against the point before.
    fn push_point(&mut self, line: usize, content: &str) -> Result<(), EngError> {
        if self.points.len() >= MAX_CURVE_POINTS {
            return Err(EngError::TooManyPoints { line, name: self.header.name.clone() });
        }
        let mut fields = content.split_whitespace().map(parse_finite);
        let point = match (fields.next(), fields.next(), fields.next()) {
            (Some(Some(time_s)), Some(Some(thrust_n)), None) => (time_s, thrust_n),
            _ => return Err(EngError::PointFields { line, found: excerpt(content) }),
        };
        check_point(self.points.len(), point, self.points.last().copied())
            .map_err(|source| EngError::Curve { line, source })?;
        self.points.push(point);
        self.point_lines.push(line);
        Ok(())
    }

    /// Builds the motor from its header and points.
    fn finish(self) -> Result<Motor, EngError> {
        if self.points.is_empty() {
            return Err(EngError::NoPoints { line: self.header_line, name: self.header.name });
        }
        let curve = ThrustCurve::new(&self.points).map_err(|source| {
            let point_line = source.index().and_then(|i| self.point_lines.get(i).copied());
            EngError::Curve { line: point_line.unwrap_or(self.header_line), source }
        })?;
        let header = self.header;
        Ok(Motor {
            name: header.name,
            diameter_mm: header.diameter_mm,
            length_mm: header.length_mm,
            delays: header.delays,
            propellant_mass_kg: header.propellant_mass_kg,
            total_mass_kg: header.total_mass_kg,
            manufacturer: header.manufacturer,
            curve,
        })
    }
}
