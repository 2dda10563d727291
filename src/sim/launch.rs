//! The launch: the rail the rocket leaves along and the wind it flies into
//! (`shared/reference/physics.md` §6). The frame has the pad at its origin, x east, y north,
//! z up; bearings are degrees clockwise from north.

use crate::angles::sin_cos_deg;
use serde::de::{self, MapAccess, Visitor};
use serde::ser::SerializeStruct;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The launch rail: its length and where it points.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Launch {
    /// Length of the rail (or rod) the rocket slides along before it flies free, m.
    pub rail_length_m: f64,
    /// Tilt of the rail from the vertical, degrees.
    pub angle_deg: f64,
    /// The bearing the rail leans towards, degrees clockwise from north.
    pub azimuth_deg: f64,
}

impl Launch {
    /// Whether this is the default launch (a vertical rail of length 0), left out of files.
    pub fn is_default(&self) -> bool {
        *self == Launch::default()
    }

    /// The rail's geometry.
    pub(crate) fn rail(&self) -> Rail {
        let (sin_tilt, cos_tilt) = sin_cos_deg(self.angle_deg);
        let (sin_azimuth, cos_azimuth) = sin_cos_deg(self.azimuth_deg);
        Rail {
            axis: [sin_tilt * sin_azimuth, sin_tilt * cos_azimuth, cos_tilt],
            cos_tilt,
            length_m: self.rail_length_m,
        }
    }
}

/// The rail as the equations use it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rail {
    /// Unit vector along the rail, upward: u = (sin θ sin ψ, sin θ cos ψ, cos θ).
    pub axis: [f64; 3],
    /// cos θ: the share of the weight that acts along the rail.
    pub cos_tilt: f64,
    /// Its length, m.
    pub length_m: f64,
}

/// A horizontal wind, from a bearing, constant or growing with height.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wind {
    /// Wind speed (at the reference height for a power law), m/s.
    pub speed_m_s: f64,
    /// The bearing it blows from, degrees clockwise from north (the meteorological
    /// convention: 270 is a west wind, blowing towards the east).
    pub from_deg: f64,
    /// How it changes with height.
    #[serde(default)]
    pub profile: WindProfile,
}

impl Wind {
    /// Whether there is no wind at any height.
    pub fn is_calm(&self) -> bool {
        self.speed_m_s == 0.0
    }

    /// Whether this is the default wind (none), left out of files.
    pub fn is_default(&self) -> bool {
        *self == Wind::default()
    }

    /// The wind's velocity (east, north) at height `altitude_m`, m/s.
    pub fn velocity_at(&self, altitude_m: f64) -> [f64; 2] {
        self.field().velocity_at(altitude_m)
    }

    /// The wind as the equations use it.
    pub(crate) fn field(&self) -> WindField {
        let (sin_from, cos_from) = sin_cos_deg(self.from_deg);
        WindField {
            towards: [-sin_from, -cos_from],
            speed_m_s: self.speed_m_s,
            profile: self.profile,
        }
    }
}

/// How the wind's speed changes with height. Read and written as a file writes it:
/// `"constant"`, or `{"kind": "power_law", "reference_height_m": …, "exponent": …}` (by hand:
/// serde's untagged enums cost the page's bundle 2 KB more).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum WindProfile {
    /// The same speed at every height.
    #[default]
    Constant,
    /// W(z) = W_ref (z / z_ref)^α: the wind profile power law of the atmospheric surface layer
    /// (Hellmann; Peterson & Hennessey, "On the use of power laws for estimates of wind power
    /// potential", J. Appl. Meteorol. 17, 1978: α = 1/7 for open ground in a neutral
    /// atmosphere, at z_ref = 10 m, the height of standard anemometers).
    PowerLaw {
        /// The height at which the wind's speed is given, m.
        reference_height_m: f64,
        /// The exponent α.
        exponent: f64,
    },
}

impl WindProfile {
    /// The power law at its usual values: z_ref = 10 m, α = 1/7.
    pub const OPEN_GROUND: WindProfile =
        WindProfile::PowerLaw { reference_height_m: 10.0, exponent: 1.0 / 7.0 };
}

/// What a profile is written as, for messages.
const PROFILE_EXPECTED: &str =
    "\"constant\" or {\"kind\": \"power_law\", \"reference_height_m\": …, \"exponent\": …}";

impl Serialize for WindProfile {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match *self {
            WindProfile::Constant => serializer.serialize_str("constant"),
            WindProfile::PowerLaw { reference_height_m, exponent } => {
                let mut law = serializer.serialize_struct("WindProfile", 3)?;
                law.serialize_field("kind", "power_law")?;
                law.serialize_field("reference_height_m", &reference_height_m)?;
                law.serialize_field("exponent", &exponent)?;
                law.end()
            }
        }
    }
}

impl<'de> Deserialize<'de> for WindProfile {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(ProfileVisitor)
    }
}

struct ProfileVisitor;

impl<'de> Visitor<'de> for ProfileVisitor {
    type Value = WindProfile;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(PROFILE_EXPECTED)
    }

    fn visit_str<E: de::Error>(self, name: &str) -> Result<WindProfile, E> {
        match name {
            "constant" => Ok(WindProfile::Constant),
            other => Err(E::unknown_variant(other, &["constant", "power_law"])),
        }
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<WindProfile, A::Error> {
        const FIELDS: &[&str] = &["kind", "reference_height_m", "exponent"];
        let (mut kind, mut height, mut exponent) = (None, None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "kind" => kind = Some(map.next_value::<String>()?),
                "reference_height_m" => height = Some(map.next_value::<f64>()?),
                "exponent" => exponent = Some(map.next_value::<f64>()?),
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        match kind.as_deref() {
            Some("power_law") => {}
            Some(other) => return Err(de::Error::unknown_variant(other, &["power_law"])),
            None => return Err(de::Error::missing_field("kind")),
        }
        Ok(WindProfile::PowerLaw {
            reference_height_m: height
                .ok_or_else(|| de::Error::missing_field("reference_height_m"))?,
            exponent: exponent.ok_or_else(|| de::Error::missing_field("exponent"))?,
        })
    }
}

/// The wind as the equations use it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WindField {
    /// Unit vector (east, north) the wind blows towards: −(sin φ, cos φ).
    pub towards: [f64; 2],
    pub speed_m_s: f64,
    pub profile: WindProfile,
}

impl WindField {
    /// The wind's velocity (east, north) at height `altitude_m`, m/s: none below the pad's
    /// height for a power law, whose speed is 0 at the ground.
    #[inline(always)]
    pub fn velocity_at(&self, altitude_m: f64) -> [f64; 2] {
        let speed_m_s = match self.profile {
            WindProfile::Constant => self.speed_m_s,
            WindProfile::PowerLaw { reference_height_m, exponent } => {
                // libm's pow: the same bits on every platform.
                self.speed_m_s * libm::pow(altitude_m.max(0.0) / reference_height_m, exponent)
            }
        };
        [speed_m_s * self.towards[0], speed_m_s * self.towards[1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_west_wind_blows_east_and_grows_with_height_by_the_power_law() {
        let wind = Wind { speed_m_s: 5.0, from_deg: 270.0, profile: WindProfile::OPEN_GROUND };
        let field = wind.field();
        let [east, north] = field.velocity_at(10.0);
        assert!((east - 5.0).abs() < 1e-12 && north.abs() < 1e-12, "{east} {north}");
        let [east_high, _] = field.velocity_at(1280.0);
        // (1280 / 10)^(1/7) = 2 exactly in real numbers.
        assert!((east_high - 10.0).abs() < 1e-12, "{east_high}");
        assert_eq!(field.velocity_at(-1.0), [0.0, 0.0], "no wind below the pad");
    }

    #[test]
    fn a_rail_tilted_east_points_east_and_up() {
        let rail = Launch { rail_length_m: 1.0, angle_deg: 30.0, azimuth_deg: 90.0 }.rail();
        let [east, north, up] = rail.axis;
        assert!((east - 0.5).abs() < 1e-15 && north == 0.0, "exactly east: {east} {north}");
        assert!((up - 0.75_f64.sqrt()).abs() < 1e-15 && rail.cos_tilt == up);
        let vertical = Launch::default().rail();
        assert_eq!((vertical.axis, vertical.cos_tilt), ([0.0, 0.0, 1.0], 1.0));
    }

    #[test]
    fn the_profile_reads_and_writes_as_a_name_or_a_law() {
        let constant: WindProfile = serde_json::from_str("\"constant\"").unwrap();
        assert_eq!(constant, WindProfile::Constant);
        let text = r#"{"kind":"power_law","reference_height_m":10.0,"exponent":0.142857}"#;
        let law: WindProfile = serde_json::from_str(text).unwrap();
        assert_eq!(law, WindProfile::PowerLaw { reference_height_m: 10.0, exponent: 0.142857 });
        assert_eq!(serde_json::to_string(&law).unwrap(), text);
        assert_eq!(serde_json::to_string(&constant).unwrap(), "\"constant\"");
        let wrong = serde_json::from_str::<WindProfile>("\"gusty\"").unwrap_err().to_string();
        assert!(wrong.contains("unknown variant `gusty`"), "{wrong}");
        let number = serde_json::from_str::<WindProfile>("5").unwrap_err().to_string();
        assert!(number.contains("\"constant\" or {\"kind\": \"power_law\""), "{number}");
        let extra = r#"{"kind":"power_law","reference_height_m":10,"exponent":0.1,"gust":1}"#;
        let extra = serde_json::from_str::<WindProfile>(extra).unwrap_err().to_string();
        assert!(extra.contains("unknown field `gust`"), "{extra}");
        let short = serde_json::from_str::<WindProfile>(r#"{"kind":"power_law","exponent":0.1}"#);
        assert!(short.unwrap_err().to_string().contains("missing field `reference_height_m`"));
    }
}
