//! Atmosphere models: the report's constant air and the U.S. Standard Atmosphere 1976.
//!
//! Altitudes are geometric metres above sea level (the pad is at sea level); the 1976 layers are
//! defined in geopotential metres, converted with H = r0 z / (r0 + z). Output is SI: kg/m³, Pa,
//! K, m/s. Source: U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), Part 1 and Table 4; see also
//! `shared/reference/physics.md` §3. Below −5 000 m the altitude is clamped to −5 000 m; above
//! 86 km (84 852 m geopotential) the air is continued as one isothermal layer at 186.946 K (not
//! part of the standard), so every finite or infinite input gives finite, positive values.

/// Sea-level pressure P0, Pa (U.S. Standard Atmosphere, 1976, Part 1, adopted constants).
const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;
/// Sea-level temperature T0, K (U.S. Standard Atmosphere, 1976, Part 1, adopted constants).
const SEA_LEVEL_TEMPERATURE_K: f64 = 288.15;
/// Effective Earth radius r0 for geopotential altitude, m (U.S. Standard Atmosphere, 1976, Part 1).
const EARTH_RADIUS_M: f64 = 6_356_766.0;
/// Standard gravity g0, m/s² (U.S. Standard Atmosphere, 1976, Part 1, adopted constants).
const G0_M_S2: f64 = 9.806_65;
/// Universal gas constant R*, J/(kmol·K) (U.S. Standard Atmosphere, 1976, Part 1, constants).
const GAS_CONSTANT_J_KMOL_K: f64 = 8_314.32;
/// Sea-level mean molar mass M0, kg/kmol (U.S. Standard Atmosphere, 1976, Part 1, constants).
const MOLAR_MASS_KG_KMOL: f64 = 28.964_4;
/// Specific gas constant of air R = R*/M0 = 287.0531 J/(kg·K) (U.S. Standard Atmosphere, 1976).
///
/// Unrounded: with 287.053 the chained base pressures miss Table 4 (5 474.885, not 5 474.889 Pa).
const AIR_GAS_CONSTANT_J_KG_K: f64 = GAS_CONSTANT_J_KMOL_K / MOLAR_MASS_KG_KMOL;
/// Ratio of specific heats γ of air (U.S. Standard Atmosphere, 1976, Part 1, speed of sound).
const HEAT_CAPACITY_RATIO: f64 = 1.4;
/// Lowest altitude evaluated, m: deeper inputs are clamped here (our choice, keeps T and p finite).
const MIN_ALTITUDE_M: f64 = -5_000.0;

/// One layer: temperature is linear in geopotential altitude from its base up to the next base.
struct Layer {
    /// Geopotential altitude of the base, m.
    base_m: f64,
    /// Temperature at the base, K.
    base_k: f64,
    /// Temperature gradient dT/dH, K/m (0 for isothermal layers).
    lapse_k_m: f64,
}

/// Layers of the U.S. Standard Atmosphere, 1976, Table 4 (H_b, T_b, L_b), plus a last isothermal
/// layer from 84 852 m (86 km geometric) upwards at the 86 km temperature: our continuation.
const LAYERS: [Layer; 8] = [
    Layer { base_m: 0.0, base_k: 288.15, lapse_k_m: -0.0065 },
    Layer { base_m: 11_000.0, base_k: 216.65, lapse_k_m: 0.0 },
    Layer { base_m: 20_000.0, base_k: 216.65, lapse_k_m: 0.001 },
    Layer { base_m: 32_000.0, base_k: 228.65, lapse_k_m: 0.0028 },
    Layer { base_m: 47_000.0, base_k: 270.65, lapse_k_m: 0.0 },
    Layer { base_m: 51_000.0, base_k: 270.65, lapse_k_m: -0.0028 },
    Layer { base_m: 71_000.0, base_k: 214.65, lapse_k_m: -0.002 },
    Layer { base_m: 84_852.0, base_k: 186.946, lapse_k_m: 0.0 },
];

impl Layer {
    /// Temperature at geopotential altitude `h_m` in this layer, K.
    fn temperature_k(&self, h_m: f64) -> f64 {
        self.base_k + self.lapse_k_m * (h_m - self.base_m)
    }

    /// Pressure at `h_m` given the base pressure `base_pa` (hydrostatic equation, ideal gas).
    /// `exp` and `pow` from the `libm` crate, not the platform's: the same bits natively and in
    /// wasm, so that the page flies exactly the command line's flight (glibc's last bits differ
    /// from wasm's, and an adaptive integrator's steps follow them).
    fn pressure_pa(&self, base_pa: f64, h_m: f64) -> f64 {
        if self.lapse_k_m == 0.0 {
            let scale_height_m = AIR_GAS_CONSTANT_J_KG_K * self.base_k / G0_M_S2;
            base_pa * libm::exp(-(h_m - self.base_m) / scale_height_m)
        } else {
            let exponent = G0_M_S2 / (AIR_GAS_CONSTANT_J_KG_K * self.lapse_k_m);
            base_pa * libm::pow(self.base_k / self.temperature_k(h_m), exponent)
        }
    }
}

/// Which atmosphere model the simulation uses.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum AtmosphereModel {
    /// The report's air: ρ = 1.225 kg/m³, T = 288.15 K, p = 101 325 Pa, a = 340.294 m/s at
    /// every altitude.
    #[default]
    Constant,
    /// U.S. Standard Atmosphere, 1976, to 86 km, continued isothermally above.
    Us1976,
}

/// The air at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// Density ρ, kg/m³; always finite and ≥ 0: exactly 0 where it would be below
    /// [`VACUUM_DENSITY_KG_M3`].
    pub density_kg_m3: f64,
    /// Static pressure p, Pa; always finite and > 0 (floored at `f64::MIN_POSITIVE`).
    pub pressure_pa: f64,
    /// Temperature T, K; always finite and > 0.
    pub temperature_k: f64,
    /// Speed of sound a = √(γ R T), m/s; always finite and > 0.
    pub speed_of_sound_m_s: f64,
}

/// Densities below this are vacuum, kg/m³ (reached about 2 500 km up in the isothermal
/// continuation). Not for physics (the exosphere begins at about 500 km), but for speed: the
/// density of the layer formula falls towards `f64::MIN_POSITIVE`, and the drag force formed
/// from it falls into subnormal numbers, whose arithmetic is about a hundred times slower. A
/// flight climbing out of the atmosphere at the work budget's million steps would spend most
/// of its time on drag forces below 1e-300 N that change nothing.
pub const VACUUM_DENSITY_KG_M3: f64 = 1e-200;

/// `density_kg_m3`, or 0 below [`VACUUM_DENSITY_KG_M3`] (NaN in, NaN out).
fn vacuum_below_floor(density_kg_m3: f64) -> f64 {
    if density_kg_m3 < VACUUM_DENSITY_KG_M3 {
        0.0
    } else {
        density_kg_m3
    }
}

impl Air {
    /// Ideal-gas air at temperature `temperature_k` and pressure `pressure_pa`.
    fn from_temperature_pressure(temperature_k: f64, pressure_pa: f64) -> Self {
        let pressure_pa = pressure_pa.max(f64::MIN_POSITIVE);
        let rt_j_kg = AIR_GAS_CONSTANT_J_KG_K * temperature_k;
        Self {
            density_kg_m3: vacuum_below_floor(pressure_pa / rt_j_kg),
            pressure_pa,
            temperature_k,
            speed_of_sound_m_s: (HEAT_CAPACITY_RATIO * rt_j_kg).sqrt(),
        }
    }

    /// Mach number |v| / a for a speed `speed_m_s` in this air (NaN in, NaN out).
    pub fn mach(&self, speed_m_s: f64) -> f64 {
        speed_m_s.abs() / self.speed_of_sound_m_s
    }

    /// Dynamic pressure ½ρv², Pa, for a speed `speed_m_s` in this air.
    pub fn dynamic_pressure_pa(&self, speed_m_s: f64) -> f64 {
        0.5 * self.density_kg_m3 * speed_m_s * speed_m_s
    }
}

impl AtmosphereModel {
    /// Every model, in the order the UI lists them.
    pub const ALL: [AtmosphereModel; 2] = [AtmosphereModel::Constant, AtmosphereModel::Us1976];

    /// Human-readable name for the UI.
    pub fn label(self) -> &'static str {
        match self {
            AtmosphereModel::Constant => "Constant density, 1.225 kg/m³",
            AtmosphereModel::Us1976 => "US Standard Atmosphere 1976",
        }
    }

    /// Stable identifier for scenario files and form values.
    pub fn id(self) -> &'static str {
        match self {
            AtmosphereModel::Constant => "constant",
            AtmosphereModel::Us1976 => "us1976",
        }
    }

    /// The model whose [`id`](Self::id) is `id`, or `None` for an unknown id.
    pub fn from_id(id: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|model| model.id() == id)
    }

    /// The air at geometric altitude `altitude_m` above sea level (the pad is at sea level).
    ///
    /// Never panics and always returns finite, positive values. A NaN altitude gives sea-level
    /// air, so that the atmosphere is never the source of a NaN (a NaN state is the integrator's
    /// to report); −∞ and altitudes below −5 000 m give the air at −5 000 m; +∞ gives the air at
    /// `f64::MAX` (pressure and density at their `f64::MIN_POSITIVE` floor).
    #[inline]
    pub fn air_at(self, altitude_m: f64) -> Air {
        match self {
            AtmosphereModel::Constant => constant_air(),
            AtmosphereModel::Us1976 if altitude_m.is_nan() => us1976_air(0.0),
            AtmosphereModel::Us1976 => us1976_air(altitude_m.clamp(MIN_ALTITUDE_M, f64::MAX)),
        }
    }
}

/// The report's air: its density with the standard sea-level temperature and pressure.
#[inline]
fn constant_air() -> Air {
    Air {
        density_kg_m3: crate::AIR_DENSITY_KG_M3,
        ..Air::from_temperature_pressure(SEA_LEVEL_TEMPERATURE_K, SEA_LEVEL_PRESSURE_PA)
    }
}

/// Geopotential altitude r0 z / (r0 + z) of a finite geometric altitude, m (no r0 z overflow).
fn geopotential_m(altitude_m: f64) -> f64 {
    altitude_m / (1.0 + altitude_m / EARTH_RADIUS_M)
}

/// U.S. Standard Atmosphere 1976 at a finite geometric altitude ≥ −5 000 m; base pressures are
/// chained upwards from 101 325 Pa (they reproduce Table 4 to its printed digits).
fn us1976_air(altitude_m: f64) -> Air {
    let h_m = geopotential_m(altitude_m);
    let index = LAYERS[1..].iter().take_while(|next| h_m >= next.base_m).count();
    let layer = &LAYERS[index];
    let base_pa = base_pressures_pa()[index];
    Air::from_temperature_pressure(layer.temperature_k(h_m), layer.pressure_pa(base_pa, h_m))
}

/// The pressure at each layer's base, chained upwards from 101 325 Pa once (it costs several
/// `powf`/`exp` calls, and the integrator asks for the air four times a step).
fn base_pressures_pa() -> &'static [f64; 8] {
    static BASES: std::sync::OnceLock<[f64; 8]> = std::sync::OnceLock::new();
    BASES.get_or_init(|| {
        let mut bases = [SEA_LEVEL_PRESSURE_PA; 8];
        for i in 1..LAYERS.len() {
            bases[i] = LAYERS[i - 1].pressure_pa(bases[i - 1], LAYERS[i].base_m);
        }
        bases
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Half a unit in the last digit physics.md prints: the value rounds to the printed one.
    fn assert_printed(actual: f64, printed: f64, last_digit: f64, what: &str) {
        let tolerance = 0.5 * last_digit * (1.0 + 1e-9);
        assert!((actual - printed).abs() <= tolerance, "{what}: {actual} vs printed {printed}");
    }

    /// Geometric altitude of geopotential altitude `h_m` (inverse of `geopotential_m`), m.
    fn geometric_m(h_m: f64) -> f64 {
        EARTH_RADIUS_M * h_m / (EARTH_RADIUS_M - h_m)
    }

    /// Relative jump allowed across a boundary: the air changes by ~3e-10 over the ±1 µm probe.
    const BOUNDARY_JUMP_REL: f64 = 1e-9;
    /// Half-width of the probe around each boundary, m (well above the ~1e-11 m rounding of z).
    const PROBE_M: f64 = 1e-6;
    /// physics.md's a = 340.26 m/s at 0 is √(1.4·287·288.15); the standard (R = 287.053) gives
    /// 340.294, a 0.034 m/s difference this tolerance admits.
    const PHYSICS_MD_SOUND_SPEED_M_S: f64 = 0.04;

    fn us(altitude_m: f64) -> Air {
        AtmosphereModel::Us1976.air_at(altitude_m)
    }

    fn values(air: &Air) -> [f64; 4] {
        [air.density_kg_m3, air.pressure_pa, air.temperature_k, air.speed_of_sound_m_s]
    }

    // physics.md's kilometres are geopotential: at geometric 11 km the density is 0.36480, not
    // 0.3639178, and at geometric 1 km it is 1.11166 (prints 1.1117, not 1.1116).
    #[test]
    fn us1976_check_values_physics_md_at_geopotential_altitudes() {
        let density = |h_km: f64| us(geometric_m(h_km * 1e3)).density_kg_m3;
        assert_printed(density(0.0), 1.224_999, 1e-6, "rho 0 km");
        assert_printed(density(1.0), 1.1116, 1e-4, "rho 1 km");
        assert_printed(density(11.0), 0.363_917_8, 1e-7, "rho 11 km");
        assert_printed(density(20.0), 0.088_034_8, 1e-7, "rho 20 km");
        assert_printed(density(32.0), 0.013_225, 1e-6, "rho 32 km");
        let one_km = us(geometric_m(1e3));
        assert_printed(one_km.temperature_k, 281.65, 1e-2, "T 1 km");
        assert_printed(one_km.pressure_pa, 89_875.0, 1.0, "p 1 km");
        assert_printed(one_km.speed_of_sound_m_s, 336.43, 1e-2, "a 1 km");
        let sea_m_s = us(0.0).speed_of_sound_m_s;
        assert_printed(sea_m_s, 340.294, 1e-3, "a 0 km (standard)");
        assert!((sea_m_s - 340.26).abs() < PHYSICS_MD_SOUND_SPEED_M_S, "a 0 km: {sea_m_s}");
        assert_printed(us(11e3).density_kg_m3, 0.364_80, 1e-5, "rho 11 km geometric");
    }

    #[test]
    fn us1976_chained_base_pressures_match_table_4() {
        let table_pa = [22_632.06, 5_474.889, 868.0187, 110.9063, 66.938_87, 3.956_420, 0.3734];
        let last_digit = [1e-2, 1e-3, 1e-4, 1e-4, 1e-5, 1e-6, 1e-4];
        for ((layer, pressure_pa), digit) in LAYERS[1..].iter().zip(table_pa).zip(last_digit) {
            let base = us(geometric_m(layer.base_m));
            assert_printed(base.pressure_pa, pressure_pa, digit, "base pressure");
            assert_printed(base.temperature_k, layer.base_k, 1e-3, "base temperature");
        }
    }

    #[test]
    fn us1976_continuous_at_every_layer_boundary_and_86_km() {
        for layer in &LAYERS[1..] {
            let z_m = geometric_m(layer.base_m);
            let (below, above) = (us(z_m - PROBE_M), us(z_m + PROBE_M));
            for (b, a) in values(&below).into_iter().zip(values(&above)) {
                assert!((a - b).abs() / b < BOUNDARY_JUMP_REL, "jump at {z_m} m: {b} -> {a}");
            }
        }
        assert_printed(us(86e3).temperature_k, 186.946, 1e-3, "T 86 km geometric");
    }

    #[test]
    fn us1976_density_decreases_from_0_to_200_km() {
        let density = |i: i32| us(f64::from(i) * 10.0).density_kg_m3;
        assert!((1..=20_000).all(|i| density(i) < density(i - 1)));
    }

    #[test]
    fn us1976_positive_finite_and_non_increasing_up_to_f64_max() {
        let mut previous = us(86e3);
        for exponent in 0..=3080 {
            let air = us(86e3 * 10f64.powf(f64::from(exponent) / 10.0).min(f64::MAX / 86e3));
            assert!(air.density_kg_m3 <= previous.density_kg_m3 && air.density_kg_m3 >= 0.0);
            let vacuum = air.density_kg_m3 == 0.0 || air.density_kg_m3 >= VACUUM_DENSITY_KG_M3;
            assert!(vacuum, "{air:?}: a density near the subnormal numbers");
            assert!(air.pressure_pa <= previous.pressure_pa && air.pressure_pa > 0.0);
            previous = air;
        }
        assert!(us(1e6).density_kg_m3 > 0.0);
        assert_eq!(us(1e7).density_kg_m3, 0.0);
    }

    #[test]
    fn us1976_positive_finite_for_extreme_inputs() {
        let inputs = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, -1e9, f64::MAX];
        for altitude_m in inputs.into_iter().chain([f64::MIN, f64::MIN_POSITIVE, -0.0, 1e6]) {
            let air = us(altitude_m);
            assert!(
                values(&air).iter().all(|v| v.is_finite() && *v >= 0.0),
                "{altitude_m}: {air:?}"
            );
            assert!(air.pressure_pa > 0.0 && air.temperature_k > 0.0, "{altitude_m}: {air:?}");
        }
        assert_eq!(us(f64::NAN), us(0.0));
        assert_eq!(us(-1e9), us(MIN_ALTITUDE_M));
    }

    #[test]
    fn us1976_continues_smoothly_below_sea_level() {
        let (below, sea) = (us(-1e-3), us(0.0));
        assert!(below.density_kg_m3 > sea.density_kg_m3);
        assert!((below.density_kg_m3 - sea.density_kg_m3) / sea.density_kg_m3 < 1e-6);
    }

    #[test]
    fn constant_is_the_report_air_at_every_altitude() {
        for altitude_m in [f64::NAN, f64::NEG_INFINITY, -1e9, 0.0, 86e3, 1e300, f64::INFINITY] {
            let air = AtmosphereModel::Constant.air_at(altitude_m);
            assert_eq!(air.density_kg_m3, 1.225);
            assert_eq!((air.temperature_k, air.pressure_pa), (288.15, 101_325.0));
            assert_printed(air.speed_of_sound_m_s, 340.294, 1e-3, "a constant");
        }
        assert_eq!(AtmosphereModel::default(), AtmosphereModel::Constant);
    }

    #[test]
    fn constant_mach_and_dynamic_pressure() {
        let air = AtmosphereModel::Constant.air_at(0.0);
        let a_m_s = air.speed_of_sound_m_s;
        assert_eq!((air.mach(-a_m_s), air.mach(0.5 * a_m_s)), (1.0, 0.5));
        // ½ · 1.225 · 100² = 6 125 Pa up to the rounding of one product.
        assert!((air.dynamic_pressure_pa(-100.0) - 6_125.0).abs() < 1e-9);
    }

    #[test]
    fn constant_and_us1976_ids_round_trip() {
        for model in AtmosphereModel::ALL {
            assert_eq!(AtmosphereModel::from_id(model.id()), Some(model));
            assert!(!model.label().is_empty());
        }
        assert_eq!(AtmosphereModel::from_id("isa"), None);
    }
}
