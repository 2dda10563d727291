//! The scenario: every input of a simulation in one versioned, serde-(de)serialisable value.
//!
//! JSON layout (`docs/scenario-format.md`): `version`, `stages` (bottom first), `area_m2`,
//! `drag`, `atmosphere`, `gravity`, `parachute`, `launch`, `wind`, `rocket`, `integrator`. Omitted
//! optional members take the report's model (constant drag, air and gravity; no parachute; a
//! vertical rail of length 0 in still air; RK4 at 0.1 s).

use crate::atmosphere::AtmosphereModel;
use crate::drag::DragModel;
use crate::error::ScenarioError;
use crate::gravity::GravityModel;
use crate::inputs::Inputs;
use crate::integrator::Integrator;
use crate::launch::{Launch, Wind};
use crate::read::ReadError;
use crate::recovery::Parachute;
use crate::shape::RocketShape;
use crate::tagged::{read_once, required, Tagged};
use crate::vehicle::Vehicle;
use serde::de::{Deserializer, MapAccess, Visitor};
use serde::{Deserialize, Serialize};

/// The scenario format version this program reads and writes.
pub const SCENARIO_VERSION: u32 = 1;

/// Most stages a rocket may have.
pub const MAX_STAGES: usize = 3;

/// Most flights a scenario keeps pinned for comparison: beyond five, lines of distinct
/// colour and dash pattern can no longer be told apart on a chart.
pub const MAX_PINNED: usize = 5;

/// The units the page shows and takes typed values in. The scenario's numbers are SI
/// whatever this says: it is how they are shown, converted only at the display edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Units {
    /// SI: m, m/s, m/s², N, kg, m², Pa.
    #[default]
    Si,
    /// US customary: ft, ft/s, ft/s², lbf, lb, in², lbf/ft².
    UsCustomary,
}

impl Units {
    /// Whether these are the default units (left out of files and links).
    pub fn is_si(&self) -> bool {
        *self == Units::Si
    }
}

/// Every input of one simulation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Format version: [`SCENARIO_VERSION`].
    pub version: u32,
    /// A name for people (optional).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// A sentence or two for people about what the scenario shows (optional).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// One to [`MAX_STAGES`] stages, bottom (first to burn) first.
    pub stages: Vec<Stage>,
    /// Cross-sectional (reference) area of the rocket, m².
    pub area_m2: f64,
    /// The rocket's drag coefficient.
    #[serde(default)]
    pub drag: DragModel,
    /// The atmosphere.
    #[serde(default)]
    pub atmosphere: AtmosphereModel,
    /// Gravity.
    #[serde(default)]
    pub gravity: GravityModel,
    /// An optional parachute on the last stage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parachute: Option<Parachute>,
    /// The launch rail (a vertical one of length 0 when omitted).
    #[serde(default, skip_serializing_if = "Launch::is_default")]
    pub launch: Launch,
    /// The wind (none when omitted).
    #[serde(default, skip_serializing_if = "Wind::is_default")]
    pub wind: Wind,
    /// The rocket's shape (none when omitted: a point mass that turns into the wind at once,
    /// physics.md §6; with one, a body that turns at its own rate, §7).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rocket: Option<RocketShape>,
    /// The integration method and its step or tolerances.
    #[serde(default)]
    pub integrator: IntegratorSettings,
    /// Flights kept for comparison, up to [`MAX_PINNED`]: each a whole scenario of its own
    /// (with no pinned flights of its own), drawn beside this one. They do not change this
    /// scenario's flight.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pinned: Vec<Scenario>,
    /// The units the page shows (SI when omitted). Display only: every number above is SI.
    #[serde(default, skip_serializing_if = "Units::is_si")]
    pub units: Units,
    /// A dispersion's settings and, once run, its result (none when omitted). It does not
    /// change this scenario's flight; its numbers are checked when it is run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dispersion: Option<DispersionRecord>,
}

/// A dispersion of the scenario: its settings, and its result once run, kept with the scenario
/// so that a saved file or a shared link shows the same dispersion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DispersionRecord {
    /// Thrust uncertainty, one standard deviation, percent.
    pub thrust_pct: f64,
    /// Burn time uncertainty, percent.
    pub burn_time_pct: f64,
    /// Dry mass uncertainty, percent.
    pub mass_pct: f64,
    /// Drag coefficient uncertainty, percent.
    pub cd_pct: f64,
    /// Parachute drag coefficient uncertainty, percent.
    pub chute_cd_pct: f64,
    /// Wind speed uncertainty, percent (0 when omitted).
    #[serde(default)]
    pub wind_speed_pct: f64,
    /// Wind direction uncertainty, degrees (0 when omitted).
    #[serde(default)]
    pub wind_direction_deg: f64,
    /// Rail tilt uncertainty, degrees (0 when omitted).
    #[serde(default)]
    pub tilt_deg: f64,
    /// How many flights.
    pub flights: u32,
    /// The seed.
    pub seed: u64,
    /// A target apogee, m (0: none).
    #[serde(default)]
    pub target_apogee_m: f64,
    /// The tolerance around the target, m.
    #[serde(default)]
    pub tolerance_m: f64,
    /// A distance from the pad, m: the share of the landings within it (0: none).
    #[serde(default)]
    pub field_radius_m: f64,
    /// The result of these settings for this scenario, once run (dropped when the rocket
    /// changes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub result: Option<DispersionOutcome>,
}

/// What a dispersion gave.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DispersionOutcome {
    /// Flights refused (a draw that made the scenario invalid).
    pub refused: u32,
    /// How long it took where it ran, s (for the page's "flights a second").
    pub elapsed_s: f64,
    /// The apogees, m.
    pub apogee_m: Spread,
    /// The flight times of the flights that landed, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flight_time_s: Option<Spread>,
    /// The share of the flights within the tolerance of the target apogee, if one was set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub share_within_target: Option<f64>,
    /// Where the flights landed, if they spread over the ground.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub landing: Option<LandingSpread>,
}

/// Where a dispersion's flights landed (see `analysis/landing.rs`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandingSpread {
    /// How many landed.
    pub count: u32,
    /// The mean landing point: east of the pad, m.
    pub mean_east_m: f64,
    /// North of the pad, m.
    pub mean_north_m: f64,
    /// The semi-major axis of the ellipse that holds 95 % of a normal spread, m.
    pub ellipse_major_m: f64,
    /// Its semi-minor axis, m.
    pub ellipse_minor_m: f64,
    /// The bearing of its major axis, degrees clockwise from north, 0 to 180.
    pub ellipse_bearing_deg: f64,
    /// The share of the landings inside it.
    pub share_in_ellipse: f64,
    /// The farthest landing from the pad, m.
    pub farthest_m: f64,
    /// The share within the field's radius of the pad, if one was set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub share_within_field: Option<f64>,
}

/// The spread of one quantity over a dispersion's flights.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spread {
    /// How many values.
    pub count: u32,
    /// Their mean.
    pub mean: f64,
    /// Their sample standard deviation.
    pub std_dev: f64,
    /// The 5th percentile.
    pub p5: f64,
    /// The 95th percentile.
    pub p95: f64,
    /// The smallest value.
    pub min: f64,
    /// The largest value.
    pub max: f64,
    /// Counts in equal bins from `min` to `max`.
    pub histogram: Vec<u32>,
}

/// One stage: its structure and its motor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage {
    /// Mass of the stage without its motor's propellant (for a curve motor, without the whole
    /// motor: the motor's loaded mass is added), kg, > 0. Payload belongs to the last stage.
    pub dry_mass_kg: f64,
    /// The motor.
    pub motor: MotorSpec,
    /// Seconds between the previous stage's burnout and this stage's ignition (when the spent
    /// stage is dropped), ≥ 0. Must be 0 for the first stage, which ignites at t = 0.
    #[serde(default)]
    pub ignition_delay_s: f64,
}

/// A motor: the report's constant thrust and burn rate, or a thrust curve.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MotorSpec {
    /// Constant thrust while the fuel lasts, burnt at a constant rate (the report).
    Constant {
        /// Thrust, N.
        thrust_n: f64,
        /// Fuel (propellant) mass, kg.
        fuel_mass_kg: f64,
        /// Burn rate, kg/s.
        burn_rate_kg_s: f64,
    },
    /// One of the built-in motors (`shared/data/motors`), by name, e.g. "C6" or "H242T".
    Builtin {
        /// Motor name as in its file's header, or the file name without `.eng`.
        name: String,
    },
    /// A motor from the text of a RASP `.eng` file.
    Eng {
        /// The file's text.
        file_text: String,
        /// Which motor of the file (by name); the first when omitted.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        motor: Option<String>,
    },
}

impl<'de> Deserialize<'de> for MotorSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(MotorVisitor)
    }
}

struct MotorVisitor;

impl<'de> Visitor<'de> for MotorVisitor {
    type Value = MotorSpec;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a motor (an object with its kind)")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<MotorSpec, A::Error> {
        let mut tagged = Tagged::new("kind");
        let (mut thrust_n, mut fuel_mass_kg, mut burn_rate_kg_s) = (None, None, None);
        let (mut name, mut file_text, mut motor) = (None, None, None::<Option<String>>);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "thrust_n" => read_once(&mut map, &mut thrust_n, "thrust_n")?,
                "fuel_mass_kg" => read_once(&mut map, &mut fuel_mass_kg, "fuel_mass_kg")?,
                "burn_rate_kg_s" => read_once(&mut map, &mut burn_rate_kg_s, "burn_rate_kg_s")?,
                "name" => read_once(&mut map, &mut name, "name")?,
                "file_text" => read_once(&mut map, &mut file_text, "file_text")?,
                "motor" => read_once(&mut map, &mut motor, "motor")?,
                _ => tagged.read_other(&mut map, key)?,
            }
        }
        let given = [
            ("thrust_n", thrust_n.is_some()),
            ("fuel_mass_kg", fuel_mass_kg.is_some()),
            ("burn_rate_kg_s", burn_rate_kg_s.is_some()),
            ("name", name.is_some()),
            ("file_text", file_text.is_some()),
            ("motor", motor.is_some()),
        ];
        let kinds = &["constant", "builtin", "eng"];
        let members: [&'static [&'static str]; 3] =
            [&["thrust_n", "fuel_mass_kg", "burn_rate_kg_s"], &["name"], &["file_text", "motor"]];
        Ok(match tagged.kind(kinds, &members, &given)? {
            0 => MotorSpec::Constant {
                thrust_n: required(thrust_n, "thrust_n")?,
                fuel_mass_kg: required(fuel_mass_kg, "fuel_mass_kg")?,
                burn_rate_kg_s: required(burn_rate_kg_s, "burn_rate_kg_s")?,
            },
            1 => MotorSpec::Builtin { name: required(name, "name")? },
            _ => MotorSpec::Eng {
                file_text: required(file_text, "file_text")?,
                motor: motor.flatten(),
            },
        })
    }
}

/// The integrator and its parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSettings {
    /// The method (RK4 when omitted).
    #[serde(default)]
    pub method: Integrator,
    /// Euler and RK4: the time step, s. Dormand–Prince: the interval between output samples
    /// (steps are chosen by error control, dense output fills in the samples), s. 0.1 s when
    /// omitted.
    #[serde(default = "default_dt_s")]
    pub dt_s: f64,
    /// Dormand–Prince relative tolerance ([`DEFAULT_RTOL`] when omitted).
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Dormand–Prince absolute tolerance, m and m/s ([`DEFAULT_ATOL`] when omitted).
    #[serde(default = "default_atol")]
    pub atol: f64,
}

fn default_dt_s() -> f64 {
    DEFAULT_DT_S
}

/// Dormand–Prince's relative tolerance when a scenario gives none: apogee and flight time to
/// about 1e-9 relative, at about the cost of RK4 at its default step (docs/performance.md).
pub const DEFAULT_RTOL: f64 = 1e-9;

/// Dormand–Prince's absolute tolerance (m and m/s) when a scenario gives none.
pub const DEFAULT_ATOL: f64 = 1e-9;

/// The time step (or output interval) when a scenario gives none, s: the report's.
pub const DEFAULT_DT_S: f64 = 0.1;

fn default_rtol() -> f64 {
    DEFAULT_RTOL
}

fn default_atol() -> f64 {
    DEFAULT_ATOL
}

impl Default for IntegratorSettings {
    fn default() -> Self {
        IntegratorSettings {
            method: Integrator::Rk4,
            dt_s: DEFAULT_DT_S,
            rtol: DEFAULT_RTOL,
            atol: DEFAULT_ATOL,
        }
    }
}

impl Default for Scenario {
    /// The report's example.
    fn default() -> Self {
        Scenario::from(&Inputs::default())
    }
}

impl From<&Inputs> for Scenario {
    /// The report's single-stage rocket with the report's models.
    fn from(inputs: &Inputs) -> Self {
        let motor = MotorSpec::Constant {
            thrust_n: inputs.thrust_n,
            fuel_mass_kg: inputs.fuel_mass_kg,
            burn_rate_kg_s: inputs.burn_rate_kg_s,
        };
        Scenario {
            version: SCENARIO_VERSION,
            name: String::new(),
            description: String::new(),
            stages: vec![Stage { dry_mass_kg: inputs.dry_mass_kg(), motor, ignition_delay_s: 0.0 }],
            area_m2: inputs.area_m2,
            drag: DragModel::Constant { cd: inputs.drag_coefficient },
            atmosphere: AtmosphereModel::Constant,
            gravity: GravityModel::Constant,
            parachute: None,
            launch: Launch::default(),
            wind: Wind::default(),
            rocket: None,
            integrator: IntegratorSettings {
                method: inputs.integrator,
                dt_s: inputs.dt_s,
                ..Default::default()
            },
            pinned: Vec::new(),
            units: Units::Si,
            dispersion: None,
        }
    }
}

impl Scenario {
    /// Checks every member; the error names the first member at fault (in the order of the
    /// file, numbers against their ranges before relations between members).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        Vehicle::resolve(self).map(drop)
    }

    /// Whether the flight stays over the pad: a vertical rail in still air. It is then flown
    /// by the vertical model, which the flight in three dimensions reduces to.
    pub fn flies_vertically(&self) -> bool {
        self.launch.angle_deg == 0.0 && self.wind.is_calm()
    }

    /// This scenario as a flight to pin, or to simulate: without pinned flights of its own
    /// (not even copied), and in SI (the units are the page's, not the flight's).
    pub fn to_pin(&self) -> Scenario {
        Scenario {
            version: self.version,
            name: self.name.clone(),
            description: self.description.clone(),
            stages: self.stages.clone(),
            area_m2: self.area_m2,
            drag: self.drag.clone(),
            atmosphere: self.atmosphere,
            gravity: self.gravity,
            parachute: self.parachute,
            launch: self.launch,
            wind: self.wind,
            rocket: self.rocket,
            integrator: self.integrator,
            pinned: Vec::new(),
            units: Units::Si,
            dispersion: None,
        }
    }

    /// Checks the list of pinned flights only (how many, none with its own): what the page
    /// checks when it simulates [`Scenario::to_pin`] of this scenario.
    pub fn check_pinned(&self) -> Result<(), ScenarioError> {
        crate::validate::check_pinned(&self.pinned)
    }

    /// Reads a scenario from JSON text (refusing numbers too small for a double, which
    /// serde_json would read as 0). Inline, as `to_json`: so that serde's code for the
    /// scenario is generated in the crate that reads and writes files, which the web build
    /// compiles for size, not in this one, which it compiles for speed.
    #[inline]
    pub fn from_json(text: &str) -> Result<Scenario, ReadError> {
        crate::read::from_json(text)
    }

    /// The scenario as pretty-printed JSON.
    #[inline]
    pub fn to_json(&self) -> String {
        // Serialising plain data with string keys cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}
