//! Where a dispersion's flights land: the mean landing point, the ellipse that holds 95 % of
//! the landings, and the share that lands within a distance of the pad ("how big must the
//! field be?").
//!
//! The ellipse is the 95 % contour of the normal distribution with the landings' mean and
//! sample covariance: its semi-axes are √(k λᵢ) along the covariance's eigenvectors, with
//! k = −2 ln(1 − 0.95) = 5.991, the 95 % point of the χ² distribution with two degrees of
//! freedom (Wilks, *Statistical Methods in the Atmospheric Sciences*, 3rd ed., §11.3). How many
//! landings it really holds is counted too: for a spread that is not normal the two differ.

use crate::sim::angles::{atan2_deg, sin_cos_deg};
use crate::sim::LandingSpread;

/// k of the 95 % ellipse: −2 ln 0.05.
pub const ELLIPSE_95_K: f64 = 5.991_464_547_107_979;

/// The spread of `landings` ((east, north), m), and the share within `field_radius_m` of the
/// pad if that is above 0; `None` for fewer than two landings, or all at the pad (a vertical
/// flight in still air lands where it lifted off).
pub fn landing_spread(landings: &[[f64; 2]], field_radius_m: f64) -> Option<LandingSpread> {
    if landings.len() < 2 || landings.iter().all(|&[e, n]| e == 0.0 && n == 0.0) {
        return None;
    }
    let count = landings.len() as f64;
    let mean = |i: usize| landings.iter().map(|p| p[i]).sum::<f64>() / count;
    let (mean_east_m, mean_north_m) = (mean(0), mean(1));
    let centred = || landings.iter().map(|&[e, n]| (e - mean_east_m, n - mean_north_m));
    let covariance = |f: fn((f64, f64)) -> f64| centred().map(f).sum::<f64>() / (count - 1.0);
    let (see, snn, sen) =
        (covariance(|(e, _)| e * e), covariance(|(_, n)| n * n), covariance(|(e, n)| e * n));
    // The eigenvalues of [[see, sen], [sen, snn]], and the major axis's angle from east.
    let half_sum = 0.5 * (see + snn);
    let radius = (0.25 * (see - snn) * (see - snn) + sen * sen).sqrt();
    let (major, minor) = (half_sum + radius, (half_sum - radius).max(0.0));
    // The major axis's direction: an eigenvector of the major eigenvalue, (sen, major − see),
    // or along east or north when the spread has no correlation.
    let (ax, ay) = if sen != 0.0 {
        (sen, major - see)
    } else if see >= snn {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    let length = (ax * ax + ay * ay).sqrt();
    let (cos, sin) = (ax / length, ay / length);
    let inside = centred()
        .filter(|&(e, n)| {
            let (along, across) = (e * cos + n * sin, -e * sin + n * cos);
            let scaled = along * along / major.max(f64::MIN_POSITIVE)
                + if minor > 0.0 {
                    across * across / minor
                } else if across == 0.0 {
                    0.0
                } else {
                    f64::INFINITY
                };
            scaled <= ELLIPSE_95_K
        })
        .count();
    let within =
        landings.iter().filter(|&&[e, n]| (e * e + n * n).sqrt() <= field_radius_m).count();
    let farthest_m = landings.iter().map(|&[e, n]| (e * e + n * n).sqrt()).fold(0.0, f64::max);
    // The bearing of the major axis, clockwise from north, folded into [0, 180).
    let bearing = atan2_deg(cos, sin);
    let bearing_deg = if bearing < 0.0 {
        bearing + 180.0
    } else if bearing >= 180.0 {
        bearing - 180.0
    } else {
        bearing
    };
    Some(LandingSpread {
        count: landings.len() as u32,
        mean_east_m,
        mean_north_m,
        ellipse_major_m: (ELLIPSE_95_K * major).sqrt(),
        ellipse_minor_m: (ELLIPSE_95_K * minor).sqrt(),
        ellipse_bearing_deg: bearing_deg,
        share_in_ellipse: inside as f64 / count,
        farthest_m,
        share_within_field: (field_radius_m > 0.0).then(|| within as f64 / count),
    })
}

/// The ellipse's outline: `points` points (east, north), m, around it.
pub fn ellipse_outline(spread: &LandingSpread, points: usize) -> Vec<(f64, f64)> {
    // The major axis's direction (east, north): the sine and cosine of its bearing.
    let (cos, sin) = sin_cos_deg(spread.ellipse_bearing_deg);
    (0..=points)
        .map(|i| {
            let (s, c) = sin_cos_deg(360.0 * i as f64 / points as f64);
            let (a, b) = (spread.ellipse_major_m * c, spread.ellipse_minor_m * s);
            (spread.mean_east_m + a * cos - b * sin, spread.mean_north_m + a * sin + b * cos)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_distr::{Distribution, StandardNormal};

    /// Normal landings 30 m east of the pad, spread 40 m along the bearing 60° and 10 m across
    /// it: the ellipse comes back with those axes (times √k), that bearing, and about 95 % of
    /// the landings inside.
    #[test]
    fn the_ellipse_of_normal_landings_has_their_axes_and_holds_95_percent() {
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(5);
        let (along_deg, sigma_along, sigma_across) = (60.0_f64, 40.0, 10.0);
        let (sin, cos) = along_deg.to_radians().sin_cos();
        let landings: Vec<[f64; 2]> = (0..20_000)
            .map(|_| {
                let a: f64 = StandardNormal.sample(&mut rng);
                let c: f64 = StandardNormal.sample(&mut rng);
                let (a, c) = (a * sigma_along, c * sigma_across);
                // Along the bearing: east = sin, north = cos.
                [30.0 + a * sin + c * cos, a * cos - c * sin]
            })
            .collect();
        let spread = landing_spread(&landings, 100.0).unwrap();
        // The sample's own statistics: 20 000 draws give σ to about 0.5 % (1/√(2n)), the mean
        // to σ/√n, about 0.3 m.
        assert!((spread.mean_east_m - 30.0).abs() < 1.5 && spread.mean_north_m.abs() < 1.5);
        let k = ELLIPSE_95_K.sqrt();
        assert!((spread.ellipse_major_m / (k * sigma_along) - 1.0).abs() < 0.02, "{spread:?}");
        assert!((spread.ellipse_minor_m / (k * sigma_across) - 1.0).abs() < 0.02, "{spread:?}");
        assert!((spread.ellipse_bearing_deg - along_deg).abs() < 1.0, "{spread:?}");
        // Binomial: √(0.95 · 0.05 / 20 000) = 0.15 %.
        assert!((spread.share_in_ellipse - 0.95).abs() < 0.006, "{spread:?}");
        let share = spread.share_within_field.unwrap();
        assert!(share > 0.8 && share < 1.0, "{share}");
        let outline = ellipse_outline(&spread, 8);
        assert_eq!(outline.len(), 9);
        let far = outline[0];
        assert!(
            ((far.0 - spread.mean_east_m).hypot(far.1 - spread.mean_north_m)
                - spread.ellipse_major_m)
                .abs()
                < 1e-9
        );
    }

    #[test]
    fn landings_at_the_pad_or_too_few_have_no_spread() {
        assert_eq!(landing_spread(&[[0.0, 0.0]; 10], 50.0), None);
        assert_eq!(landing_spread(&[[3.0, 4.0]], 50.0), None);
        let line = landing_spread(&[[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]], 15.0).unwrap();
        assert!(line.ellipse_minor_m == 0.0 && (line.ellipse_bearing_deg - 90.0).abs() < 1e-9);
        assert_eq!(line.share_in_ellipse, 1.0, "on its own axis");
        assert!((line.share_within_field.unwrap() - 2.0 / 3.0).abs() < 1e-15);
        assert_eq!(line.farthest_m, 20.0);
    }
}
