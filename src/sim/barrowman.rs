//! Where a rocket's aerodynamic forces act: Barrowman's normal-force slopes and centres of
//! pressure of the nose and a set of trapezoidal fins (J. and J. Barrowman, *The Theoretical
//! Prediction of the Center of Pressure*, NARAM-8, 1966; NAR TR-11, 1967), as physics.md §7
//! writes them, and the static margin they give against the centre of gravity.
//!
//! Lengths are from the nose tip along the axis, m; slopes per radian of angle of attack,
//! referred to the body's cross-section A = π d²/4 (d the reference diameter). Subsonic
//! (Mach 0) values, as the margin is usually quoted; the body tube's own lift is neglected, as
//! Barrowman does.

use serde::{Deserialize, Serialize};

/// The nose's profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoseShape {
    /// A cone.
    Cone,
    /// A tangent ogive.
    Ogive,
    /// A parabolic series nose (K = 1).
    Parabolic,
    /// The Haack series' von Kármán (LD-Haack) nose.
    VonKarman,
}

impl NoseShape {
    /// Where the nose's normal force acts, as a fraction of its length from the tip
    /// (Barrowman, TR-11: 2/3 for a cone, 0.466 for an ogive, 1/2 for a parabolic or a
    /// von Kármán nose, as physics.md §7 lists them).
    pub fn cp_fraction(self) -> f64 {
        match self {
            NoseShape::Cone => 2.0 / 3.0,
            NoseShape::Ogive => 0.466,
            NoseShape::Parabolic | NoseShape::VonKarman => 0.5,
        }
    }
}

/// A nose of the body's diameter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nose {
    /// Its profile.
    pub shape: NoseShape,
    /// Its length, m.
    pub length_m: f64,
}

/// Every nose's normal-force slope, per radian: 2 whatever its profile (slender-body theory,
/// Barrowman TR-11).
pub const NOSE_CN_ALPHA_PER_RAD: f64 = 2.0;

/// A set of identical trapezoidal fins around the body.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fins {
    /// How many (0, or 3 to 8).
    pub count: u32,
    /// Chord at the body, m.
    pub root_chord_m: f64,
    /// Chord at the tip, m.
    pub tip_chord_m: f64,
    /// Span from the body to the tip, m.
    pub span_m: f64,
    /// How far the tip's leading edge lies behind the root's, m.
    pub sweep_m: f64,
    /// The root's leading edge from the nose tip, m.
    pub position_m: f64,
}

impl Fins {
    /// Length of the mid-chord line, from the root's mid-chord to the tip's, m.
    fn mid_chord_m(&self) -> f64 {
        let behind_m = self.sweep_m + 0.5 * self.tip_chord_m - 0.5 * self.root_chord_m;
        (self.span_m * self.span_m + behind_m * behind_m).sqrt()
    }

    /// The fins' normal-force slope on a body of diameter `diameter_m`, per radian, with the
    /// body's interference (1 + r/(s + r)): (1 + r/(s + r)) · 4N (s/d)² /
    /// (1 + √(1 + (2 l_m/(c_r + c_t))²)).
    pub fn cn_alpha_per_rad(&self, diameter_m: f64) -> f64 {
        let (s, r) = (self.span_m, 0.5 * diameter_m);
        let chords_m = self.root_chord_m + self.tip_chord_m;
        let stretch = 2.0 * self.mid_chord_m() / chords_m;
        let span_cal = s / diameter_m;
        let alone = 4.0 * f64::from(self.count) * span_cal * span_cal
            / (1.0 + (1.0 + stretch * stretch).sqrt());
        (1.0 + r / (s + r)) * alone
    }

    /// Where the fins' normal force acts from the nose tip, m: x_f + x_t (c_r + 2c_t) /
    /// (3(c_r + c_t)) + (c_r + c_t − c_r c_t/(c_r + c_t)) / 6.
    pub fn cp_m(&self) -> f64 {
        let (root, tip) = (self.root_chord_m, self.tip_chord_m);
        let chords_m = root + tip;
        self.position_m
            + self.sweep_m * (root + 2.0 * tip) / (3.0 * chords_m)
            + (chords_m - root * tip / chords_m) / 6.0
    }
}

/// The rocket's aerodynamic figures: its total normal-force slope and where it acts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aerodynamics {
    /// The nose's and the fins' slopes summed, per radian.
    pub cn_alpha_per_rad: f64,
    /// The centre of pressure from the nose tip, m: Σ CNα_i x_i / Σ CNα_i.
    pub cp_m: f64,
}

/// The nose's and the fins' figures on a body of diameter `diameter_m`.
pub fn aerodynamics(nose: &Nose, fins: &Fins, diameter_m: f64) -> Aerodynamics {
    let nose_cp_m = nose.shape.cp_fraction() * nose.length_m;
    let fins_slope = if fins.count == 0 { 0.0 } else { fins.cn_alpha_per_rad(diameter_m) };
    let cn_alpha_per_rad = NOSE_CN_ALPHA_PER_RAD + fins_slope;
    let moment = NOSE_CN_ALPHA_PER_RAD * nose_cp_m
        + if fins.count == 0 { 0.0 } else { fins_slope * fins.cp_m() };
    Aerodynamics { cn_alpha_per_rad, cp_m: moment / cn_alpha_per_rad }
}

/// The static margin, in calibers (body diameters): how far the centre of pressure lies
/// behind the centre of gravity, (x_CP − x_CG)/d. Above 0 the rocket turns into the wind;
/// 1 to 2 is the usual target (physics.md §7); below 0 it is unstable.
pub fn static_margin_cal(cp_m: f64, cg_m: f64, diameter_m: f64) -> f64 {
    (cp_m - cg_m) / diameter_m
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// physics.md §7's reference rocket (kept with RocketPy 1.13's figures for it): 5 in
    /// (0.127 m) body, von Kármán nose 0.6 m, four fins c_r 0.3, c_t 0.15, s 0.15, x_t 0.15 at
    /// 2.2 m, CG 1.475 m at liftoff.
    pub(crate) const NOSE: Nose = Nose { shape: NoseShape::VonKarman, length_m: 0.6 };
    pub(crate) const FINS: Fins = Fins {
        count: 4,
        root_chord_m: 0.3,
        tip_chord_m: 0.15,
        span_m: 0.15,
        sweep_m: 0.15,
        position_m: 2.2,
    };
    const DIAMETER_M: f64 = 0.127;

    #[test]
    fn the_reference_rocket_has_rocketpys_fin_slope_and_margin() {
        // RocketPy quotes the fins' slope and the margin to the digits given (12.89 /rad,
        // 4.55 calibers): agreement to half a unit of their last digit.
        let fins = FINS.cn_alpha_per_rad(DIAMETER_M);
        assert!((fins - 12.89).abs() < 0.005, "{fins}");
        let aero = aerodynamics(&NOSE, &FINS, DIAMETER_M);
        let margin = static_margin_cal(aero.cp_m, 1.475, DIAMETER_M);
        assert!((margin - 4.55).abs() < 0.005, "{margin}");
    }

    #[test]
    fn the_sums_are_the_hand_worked_ones() {
        // By hand: l_m = √(0.15² + 0.075²) = 0.167 705 m; 2 l_m/(c_r + c_t) = 0.745 356;
        // 16 (0.15/0.127)² / (1 + √1.555 556) = 9.932 296; interference 1 + 0.0635/0.2135.
        // Hand values are worked to 7 digits: the tolerance is 1e-6 relative.
        let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-6;
        assert!(close(FINS.mid_chord_m(), 0.167_705_1), "{}", FINS.mid_chord_m());
        let fins = FINS.cn_alpha_per_rad(DIAMETER_M);
        assert!(close(fins, 9.932_296 * (1.0 + 0.0635 / 0.2135)), "{fins}");
        // x_f + 0.15 · 0.6/1.35 + (0.45 − 0.045/0.45)/6 = 2.2 + 0.066 667 + 0.058 333.
        assert!(close(FINS.cp_m(), 2.325), "{}", FINS.cp_m());
        let aero = aerodynamics(&NOSE, &FINS, DIAMETER_M);
        assert!(close(aero.cn_alpha_per_rad, 2.0 + fins));
        assert!(close(aero.cp_m, (2.0 * 0.3 + fins * 2.325) / (2.0 + fins)), "{}", aero.cp_m);
    }

    #[test]
    fn each_nose_acts_where_barrowman_puts_it_and_alone_is_unstable() {
        let bare = Fins { count: 0, ..FINS };
        for (shape, fraction) in [
            (NoseShape::Cone, 2.0 / 3.0),
            (NoseShape::Ogive, 0.466),
            (NoseShape::Parabolic, 0.5),
            (NoseShape::VonKarman, 0.5),
        ] {
            let aero = aerodynamics(&Nose { shape, length_m: 0.6 }, &bare, DIAMETER_M);
            assert_eq!(aero.cn_alpha_per_rad, 2.0);
            assert!((aero.cp_m - fraction * 0.6).abs() < 1e-15, "{shape:?}: {}", aero.cp_m);
            // Without fins the CP is in the nose, far ahead of the CG: it would tumble.
            assert!(static_margin_cal(aero.cp_m, 1.475, DIAMETER_M) < -5.0);
        }
    }

    #[test]
    fn bigger_fins_move_the_cp_back_and_raise_the_margin() {
        let mut last = f64::NEG_INFINITY;
        for span_m in [0.02, 0.05, 0.1, 0.15, 0.25] {
            let aero = aerodynamics(&NOSE, &Fins { span_m, ..FINS }, DIAMETER_M);
            let margin = static_margin_cal(aero.cp_m, 1.475, DIAMETER_M);
            assert!(margin > last, "span {span_m}: {margin} after {last}");
            last = margin;
        }
        // Six fins act where four do, with one and a half times the slope.
        let six = Fins { count: 6, ..FINS };
        assert_eq!(six.cp_m(), FINS.cp_m());
        let ratio = six.cn_alpha_per_rad(DIAMETER_M) / FINS.cn_alpha_per_rad(DIAMETER_M);
        assert!((ratio - 1.5).abs() < 1e-15);
    }
}
