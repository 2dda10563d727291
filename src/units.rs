//! Display units: the page shows and takes values in SI or US customary units, while the
//! scenario and the core stay SI. Conversion happens here and only at the display edge.
//!
//! Factors are the exact definitions of NIST Special Publication 811 (2008), Appendix B.8/B.9:
//! the international foot 0.3048 m, the avoirdupois pound 0.453 592 37 kg, the pound-force
//! one pound times standard gravity 9.806 65 m/s² (4.448 221 615 260 5 N), the square inch
//! 6.4516e-4 m².

use crate::sim::{format_with_unit, Units};

/// One foot, m (exact).
const FOOT_M: f64 = 0.3048;
/// One pound (avoirdupois), kg (exact).
const POUND_KG: f64 = 0.453_592_37;
/// Standard gravity, m/s² (exact, CGPM 1901), which makes a pound-force of a pound.
const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;
/// One pound-force, N.
const POUND_FORCE_N: f64 = POUND_KG * STANDARD_GRAVITY_M_S2;
/// One square inch, m² (exact: 0.0254 m squared).
const SQUARE_INCH_M2: f64 = 0.0254 * 0.0254;

/// What kind of quantity a number is, which decides its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dimension {
    /// A pure number (Cd, Mach number, a tolerance).
    Dimensionless,
    /// Time: seconds in both systems.
    Time,
    /// Altitude, length, diameter: m or ft.
    Length,
    /// Speed: m/s or ft/s.
    Speed,
    /// Acceleration: m/s² or ft/s².
    Acceleration,
    /// Force (thrust, weight): N or lbf.
    Force,
    /// Mass: kg or lb.
    Mass,
    /// Mass flow (burn rate): kg/s or lb/s.
    MassFlow,
    /// Area: m² or in².
    Area,
    /// Pressure (dynamic pressure): Pa or lbf/ft².
    Pressure,
    /// Impulse: N·s or lbf·s.
    Impulse,
    /// An angle or a bearing: degrees in both systems.
    Angle,
    /// A moment of inertia: kg m² or lb ft².
    Inertia,
}

impl Dimension {
    /// The unit this dimension is shown in (empty for a pure number).
    pub fn unit(self, units: Units) -> &'static str {
        let (si, us) = match self {
            Dimension::Dimensionless => ("", ""),
            Dimension::Time => ("s", "s"),
            Dimension::Length => ("m", "ft"),
            Dimension::Speed => ("m/s", "ft/s"),
            Dimension::Acceleration => ("m/s²", "ft/s²"),
            Dimension::Force => ("N", "lbf"),
            Dimension::Mass => ("kg", "lb"),
            Dimension::MassFlow => ("kg/s", "lb/s"),
            Dimension::Area => ("m²", "in²"),
            Dimension::Pressure => ("Pa", "lbf/ft²"),
            Dimension::Impulse => ("N·s", "lbf·s"),
            Dimension::Angle => ("°", "°"),
            Dimension::Inertia => ("kg m²", "lb ft²"),
        };
        match units {
            Units::Si => si,
            Units::UsCustomary => us,
        }
    }

    /// SI units in one shown unit (1 for SI itself).
    fn si_per_unit(self, units: Units) -> f64 {
        if units == Units::Si {
            return 1.0;
        }
        match self {
            Dimension::Dimensionless | Dimension::Time | Dimension::Angle => 1.0,
            Dimension::Length | Dimension::Speed | Dimension::Acceleration => FOOT_M,
            Dimension::Force | Dimension::Impulse => POUND_FORCE_N,
            Dimension::Mass | Dimension::MassFlow => POUND_KG,
            Dimension::Area => SQUARE_INCH_M2,
            Dimension::Pressure => POUND_FORCE_N / (FOOT_M * FOOT_M),
            Dimension::Inertia => POUND_KG * FOOT_M * FOOT_M,
        }
    }

    /// An SI value in the shown unit.
    pub fn shown(self, si: f64, units: Units) -> f64 {
        match units {
            Units::Si => si,
            Units::UsCustomary => si / self.si_per_unit(units),
        }
    }

    /// A value typed in the shown unit, in SI.
    pub fn to_si(self, shown: f64, units: Units) -> f64 {
        match units {
            Units::Si => shown,
            Units::UsCustomary => shown * self.si_per_unit(units),
        }
    }

    /// An SI value shown with its unit: "1 500 kg", "3 307 lb".
    pub fn format(self, si: f64, units: Units) -> String {
        format_with_unit(self.shown(si, units), self.unit(units))
    }
}

/// The compass point nearest `bearing_deg` (degrees clockwise from north): "N", "NE", … "NW".
pub fn compass_point(bearing_deg: f64) -> &'static str {
    const POINTS: [&str; 8] = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];
    let eighth = (crate::sim::angles::bearing_deg(bearing_deg) / 45.0).round() as usize % 8;
    POINTS[eighth]
}

/// The bearing of a compass point of the 16-wind rose typed as text ("N", "ene", "SW"),
/// degrees clockwise from north, or `None` for any other text.
pub fn bearing_of_compass_point(text: &str) -> Option<f64> {
    const POINTS: [&str; 16] = [
        "N", "NNE", "NE", "ENE", "E", "ESE", "SE", "SSE", "S", "SSW", "SW", "WSW", "W", "WNW",
        "NW", "NNW",
    ];
    let text = text.trim();
    let index = POINTS.iter().position(|p| p.eq_ignore_ascii_case(text))?;
    Some(22.5 * index as f64)
}

/// The units' name for a select: "SI" or "US customary".
pub fn units_label(units: Units) -> &'static str {
    match units {
        Units::Si => "SI (m, kg, N)",
        Units::UsCustomary => "US customary (ft, lb, lbf)",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Dimension; 13] = [
        Dimension::Dimensionless,
        Dimension::Time,
        Dimension::Length,
        Dimension::Speed,
        Dimension::Acceleration,
        Dimension::Force,
        Dimension::Mass,
        Dimension::MassFlow,
        Dimension::Area,
        Dimension::Pressure,
        Dimension::Impulse,
        Dimension::Angle,
        Dimension::Inertia,
    ];

    #[test]
    fn compass_points_typed_are_their_bearings() {
        let typed =
            ["N", "nne", " NE ", "E", "SSW", "sw", "W", "NNW"].map(bearing_of_compass_point);
        let expected = [0.0, 22.5, 45.0, 90.0, 202.5, 225.0, 270.0, 337.5].map(Some);
        assert_eq!(typed, expected);
        for other in ["", "NEE", "north", "45", "N E"] {
            assert_eq!(bearing_of_compass_point(other), None, "{other:?}");
        }
        // Each of the eight points the page names reads back as its bearing.
        for bearing in (0..8).map(|i| 45.0 * f64::from(i)) {
            let named = compass_point(bearing);
            assert_eq!(bearing_of_compass_point(named), Some(bearing), "{named}");
        }
    }

    #[test]
    fn bearings_name_their_nearest_compass_point() {
        let named: Vec<&str> =
            [0.0, 22.4, 22.6, 90.0, 180.0, 270.0, 337.6, 360.0, -45.0].map(compass_point).to_vec();
        assert_eq!(named, ["N", "N", "NE", "E", "S", "W", "N", "N", "NW"]);
    }

    #[test]
    fn si_is_shown_as_it_is() {
        for dimension in ALL {
            for value in [0.0, 1.5, -40_070.381, 1e-9, 3e8] {
                assert_eq!(dimension.shown(value, Units::Si), value);
                assert_eq!(dimension.to_si(value, Units::Si), value);
            }
        }
    }

    #[test]
    fn us_customary_factors_are_nists() {
        let us = Units::UsCustomary;
        // NIST SP 811 B.9 values, to their printed digits.
        assert_eq!(Dimension::Length.shown(0.3048, us), 1.0);
        assert_eq!(Dimension::Mass.to_si(1.0, us), 0.453_592_37);
        assert!((Dimension::Force.to_si(1.0, us) - 4.448_222).abs() < 1e-6);
        assert!((Dimension::Area.to_si(1.0, us) - 6.4516e-4).abs() < 1e-18);
        assert!((Dimension::Pressure.to_si(1.0, us) - 47.880_26).abs() < 1e-5);
        // The report's rocket: 20 000 N is 4 496 lbf, 1 000 kg is 2 205 lb.
        assert_eq!(Dimension::Force.format(20_000.0, us), "4 496 lbf");
        assert_eq!(Dimension::Mass.format(1_000.0, us), "2 205 lb");
        assert_eq!(Dimension::Length.format(1_000.0, us), "3 281 ft");
        assert_eq!(Dimension::Time.format(12.5, us), "12.5 s");
    }

    #[test]
    fn a_shown_number_typed_back_shows_the_same() {
        use crate::controls::{format_for_box, parse_number};
        let us = Units::UsCustomary;
        for (dimension, si) in [
            (Dimension::Force, 20_000.0),
            (Dimension::Mass, 1_000.0),
            (Dimension::Mass, 0.0231),
            (Dimension::MassFlow, 5.0),
            (Dimension::Area, 0.5),
            (Dimension::Length, 0.3),
        ] {
            let text = format_for_box(dimension.shown(si, us));
            let typed = parse_number(&text, dimension.unit(us)).unwrap();
            let back = dimension.to_si(typed, us);
            // The box rounds to six digits: typed back, the value moves by less than that,
            // and shows the same text (the page then keeps the value unchanged).
            assert!((back - si).abs() <= 5e-6 * si, "{dimension:?} {si}: {text} gives {back}");
            assert_eq!(format_for_box(dimension.shown(back, us)), text);
        }
    }

    #[test]
    fn conversions_round_trip_to_a_few_ulps() {
        let us = Units::UsCustomary;
        for dimension in ALL {
            for value in [1e-6, 0.1, 0.2, 1.0, 9.81, 500.0, 20_000.0, 40_070.381_484_751_19, 1e8] {
                let back = dimension.to_si(dimension.shown(value, us), us);
                assert!(
                    (back - value).abs() <= 4.0 * f64::EPSILON * value,
                    "{dimension:?} {value}"
                );
                let typed = dimension.shown(dimension.to_si(value, us), us);
                assert!(
                    (typed - value).abs() <= 4.0 * f64::EPSILON * value,
                    "{dimension:?} {value}"
                );
            }
        }
    }
}
