//! Dispersion: how sure are we of the apogee, and where will it land? Many flights of the
//! scenario, each with its thrust, burn time, mass, drag coefficients, wind and rail tilt
//! drawn at random around their values, and the spread of their apogees, flight times and
//! landing points.
//!
//! Each uncertainty is one standard deviation in percent of a normal distribution, cut at
//! three standard deviations so that no draw is unphysical (a 5 % thrust uncertainty varies
//! the thrust by at most 15 %). Flight `i` draws from its own generator seeded by the seed
//! and `i` (PCG-64 MCG, O'Neill 2014, `rand_pcg`), so the same seed and count give the same
//! numbers however the flights are split: in chunks in the page, across cores natively.

use super::landing::landing_spread;
use super::stats::{histogram, share_within, Stats};
use crate::sim::angles::bearing_deg;
use crate::sim::drag::DragModel;
use crate::sim::limits;
use crate::sim::member::{DispersionMember, Member};
use crate::sim::motor::{to_eng_text, ThrustCurve};
use crate::sim::{
    check, simulate_scenario_keeping, DispersionOutcome, DispersionRecord, MotorSpec, Scenario,
    ScenarioError, Spread,
};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64Mcg;
use std::ops::Range;

/// Draws beyond this many standard deviations are cut (drawn again would bias less, but a
/// bounded loop matters more here: three sigma keeps 99.7 % of a normal's draws as they are).
const CUT_SIGMAS: f64 = 3.0;
/// Samples each dispersed flight keeps: only its summary is used.
const KEPT_SAMPLES: usize = 4;
/// Most flights of one dispersion: bounds its work.
pub const MAX_FLIGHTS: usize = 1_000_000;

/// One-standard-deviation uncertainties, percent of each value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uncertainties {
    /// Thrust (a thrust curve's every point alike).
    pub thrust_pct: f64,
    /// Burn time, at the same fuel (a thrust curve stretched in time).
    pub burn_time_pct: f64,
    /// Every stage's dry mass.
    pub mass_pct: f64,
    /// The rocket's drag coefficient (every point of a Cd–Mach table alike).
    pub cd_pct: f64,
    /// The parachute's drag coefficient.
    pub chute_cd_pct: f64,
    /// The wind's speed, percent.
    pub wind_speed_pct: f64,
    /// The wind's direction, degrees (not percent).
    pub wind_direction_deg: f64,
    /// The rail's tilt, degrees (not percent): drawn about the set tilt, towards its bearing
    /// (a vertical rail leans whichever way its draw and a second one say).
    pub tilt_deg: f64,
}

impl Default for Uncertainties {
    /// Spreads a model-rocket builder would expect: motors vary by a few percent from one to
    /// the next (NFPA 1125 allows ±20 % of total impulse, but one batch varies far less), a
    /// build's mass by a couple of percent, drag coefficients estimated from tables by 5 to
    /// 10 %; the wind, forecast or read off a hand anemometer, by a fifth in speed and 15° in
    /// direction over the minutes of a flight (gusts are larger, and shorter). The rail's tilt
    /// not at all until asked: a rocket slow off a short rail (or with none) turns over at a
    /// degree's tilt, which would then be most of what the spread shows.
    fn default() -> Self {
        Uncertainties {
            thrust_pct: 3.0,
            burn_time_pct: 3.0,
            mass_pct: 2.0,
            cd_pct: 5.0,
            chute_cd_pct: 10.0,
            wind_speed_pct: 20.0,
            wind_direction_deg: 15.0,
            tilt_deg: 0.0,
        }
    }
}

/// What to run: the uncertainties, how many flights and the seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DispersionSpec {
    /// The uncertainties.
    pub uncertainties: Uncertainties,
    /// How many flights, 1 to [`MAX_FLIGHTS`].
    pub flights: usize,
    /// The seed: the same seed and count give the same flights.
    pub seed: u64,
}

impl Default for DispersionSpec {
    fn default() -> Self {
        DispersionSpec { uncertainties: Uncertainties::default(), flights: 1000, seed: 1 }
    }
}

/// What one dispersed flight gave: apogee, flight time and landing point, or nothing if it
/// was refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dispersed {
    /// Apogee, m.
    pub apogee_m: f64,
    /// Flight time, s (`None` if it never lifted off).
    pub flight_time_s: Option<f64>,
    /// Where it landed (east, north of the pad), m (`None` if it never lifted off).
    pub landing_m: Option<[f64; 2]>,
}

/// A factor 1 + σ·z for one standard deviation of `pct` percent, z standard normal cut at
/// [`CUT_SIGMAS`].
fn factor(rng: &mut Pcg64Mcg, pct: f64) -> f64 {
    let z: f64 = StandardNormal.sample(rng);
    1.0 + pct / 100.0 * z.clamp(-CUT_SIGMAS, CUT_SIGMAS)
}

/// A draw of one standard deviation of `sigma` (in the quantity's unit), cut at
/// [`CUT_SIGMAS`].
fn offset(rng: &mut Pcg64Mcg, sigma: f64) -> f64 {
    let z: f64 = StandardNormal.sample(rng);
    sigma * z.clamp(-CUT_SIGMAS, CUT_SIGMAS)
}

/// The generator of flight `index` of the dispersion seeded by `seed`.
fn generator(seed: u64, index: u64) -> Pcg64Mcg {
    // Distinct flights, distinct seeds: the golden-ratio increment of SplitMix64 (Steele et
    // al. 2014) spreads consecutive indices over the whole seed space.
    Pcg64Mcg::seed_from_u64(seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// Flight `index` of the dispersion: `scenario` with its uncertain members drawn.
pub fn perturbed(scenario: &Scenario, spec: &DispersionSpec, index: u64) -> Scenario {
    let mut rng = generator(spec.seed, index);
    let u = &spec.uncertainties;
    // Always five draws in the same order, so that a member's draw does not depend on which
    // others the scenario has.
    let (thrust, burn_time, mass, cd, chute_cd) = (
        factor(&mut rng, u.thrust_pct),
        factor(&mut rng, u.burn_time_pct),
        factor(&mut rng, u.mass_pct),
        factor(&mut rng, u.cd_pct),
        factor(&mut rng, u.chute_cd_pct),
    );
    let mut flight = scenario.to_pin();
    for stage in &mut flight.stages {
        stage.dry_mass_kg *= mass;
        match &mut stage.motor {
            MotorSpec::Constant { thrust_n, burn_rate_kg_s, .. } => {
                *thrust_n *= thrust;
                *burn_rate_kg_s /= burn_time;
            }
            curve if thrust != 1.0 || burn_time != 1.0 => {
                if let Some(scaled) = scaled_curve_motor(curve, thrust, burn_time) {
                    *curve = scaled;
                }
            }
            _ => {}
        }
    }
    flight.drag = match &flight.drag {
        DragModel::Constant { cd: value } => DragModel::Constant { cd: value * cd },
        DragModel::MachTable { points } => {
            DragModel::MachTable { points: points.iter().map(|&(m, c)| (m, c * cd)).collect() }
        }
    };
    if let Some(chute) = &mut flight.parachute {
        chute.cd *= chute_cd;
    }
    // Then the launch field's, after the first five (so that a dispersion without them draws
    // what it always drew); each changes the flight only if its uncertainty is set.
    let (wind_speed, wind_turn_deg, tilt_change_deg, lean) = (
        factor(&mut rng, u.wind_speed_pct),
        offset(&mut rng, u.wind_direction_deg),
        offset(&mut rng, u.tilt_deg),
        offset(&mut rng, 180.0 / CUT_SIGMAS),
    );
    flight.wind.speed_m_s *= wind_speed;
    if u.wind_direction_deg > 0.0 {
        flight.wind.from_deg = bearing_deg(flight.wind.from_deg + wind_turn_deg);
    }
    if u.tilt_deg > 0.0 {
        let launch = &mut flight.launch;
        if launch.angle_deg == 0.0 {
            // Upright, the rail leans any way: a bearing drawn over the whole circle.
            launch.azimuth_deg = bearing_deg(180.0 + lean);
        }
        let tilt_deg = launch.angle_deg + tilt_change_deg;
        // Past the vertical, it leans the other way.
        if tilt_deg < 0.0 {
            launch.azimuth_deg = bearing_deg(launch.azimuth_deg + 180.0);
        }
        launch.angle_deg = tilt_deg.abs().min(limits::RAIL_TILT.max);
    }
    flight
}

/// A thrust-curve motor with its thrusts times `thrust` and its times times `burn_time` (the
/// same propellant, burnt in proportion to the impulse as before), as an `.eng` motor.
fn scaled_curve_motor(spec: &MotorSpec, thrust: f64, burn_time: f64) -> Option<MotorSpec> {
    let mut motor = spec.curve_motor()?;
    let points: Vec<(f64, f64)> =
        motor.curve.points().iter().map(|&(t_s, f_n)| (t_s * burn_time, f_n * thrust)).collect();
    motor.curve = ThrustCurve::new(&points).ok()?;
    Some(MotorSpec::Eng { file_text: to_eng_text(&motor), motor: None })
}

/// Flies flights `indices` of the dispersion (a chunk of it, or all).
pub fn fly(
    scenario: &Scenario,
    spec: &DispersionSpec,
    indices: Range<usize>,
) -> Vec<Option<Dispersed>> {
    indices.map(|i| fly_one(scenario, spec, i)).collect()
}

/// Flies flight `index` of the dispersion.
pub fn fly_one(scenario: &Scenario, spec: &DispersionSpec, index: usize) -> Option<Dispersed> {
    let flight = perturbed(scenario, spec, index as u64);
    let summary = simulate_scenario_keeping(&flight, Some(KEPT_SAMPLES)).ok()?.summary;
    let landing_m = summary.landing_east_m.zip(summary.landing_north_m).map(|(e, n)| [e, n]);
    Some(Dispersed { apogee_m: summary.apogee_m, flight_time_s: summary.flight_time_s, landing_m })
}

/// The apogees and flight times of the flights that flew, and how many were refused.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Collected {
    /// Apogees, m, in flight order.
    pub apogees_m: Vec<f64>,
    /// Flight times, s, of the flights that landed.
    pub flight_times_s: Vec<f64>,
    /// Landing points (east, north), m, of the flights that landed.
    pub landings_m: Vec<[f64; 2]>,
    /// Flights refused (a draw that made the scenario invalid or unstable).
    pub refused: usize,
}

impl Collected {
    /// Adds `results` (in flight order).
    pub fn add(&mut self, results: &[Option<Dispersed>]) {
        for result in results {
            match result {
                Some(d) => {
                    self.apogees_m.push(d.apogee_m);
                    self.flight_times_s.extend(d.flight_time_s);
                    self.landings_m.extend(d.landing_m);
                }
                None => self.refused += 1,
            }
        }
    }

    /// How many flights were added.
    pub fn flights(&self) -> usize {
        self.apogees_m.len() + self.refused
    }
}

/// The spec of `record`, its numbers checked against their ranges (the error names the
/// member, as every scenario error does).
pub fn spec_of(record: &DispersionRecord) -> Result<DispersionSpec, ScenarioError> {
    use DispersionMember as M;
    let member = Member::Dispersion;
    for (m, value) in [
        (M::ThrustPct, record.thrust_pct),
        (M::BurnTimePct, record.burn_time_pct),
        (M::MassPct, record.mass_pct),
        (M::CdPct, record.cd_pct),
        (M::ChuteCdPct, record.chute_cd_pct),
    ] {
        check(member(m), value, limits::UNCERTAINTY)?;
    }
    check(member(M::WindSpeedPct), record.wind_speed_pct, limits::UNCERTAINTY)?;
    check(member(M::WindDirection), record.wind_direction_deg, limits::DIRECTION_UNCERTAINTY)?;
    check(member(M::Tilt), record.tilt_deg, limits::TILT_UNCERTAINTY)?;
    check(member(M::Flights), f64::from(record.flights), limits::DISPERSION_FLIGHTS)?;
    check(member(M::TargetApogee), record.target_apogee_m, limits::TARGET)?;
    check(member(M::Tolerance), record.tolerance_m, limits::TARGET)?;
    check(member(M::FieldRadius), record.field_radius_m, limits::TARGET)?;
    Ok(DispersionSpec {
        uncertainties: Uncertainties {
            thrust_pct: record.thrust_pct,
            burn_time_pct: record.burn_time_pct,
            mass_pct: record.mass_pct,
            cd_pct: record.cd_pct,
            chute_cd_pct: record.chute_cd_pct,
            wind_speed_pct: record.wind_speed_pct,
            wind_direction_deg: record.wind_direction_deg,
            tilt_deg: record.tilt_deg,
        },
        flights: record.flights as usize,
        seed: record.seed,
    })
}

/// The record of `spec` with a target (0: none) and a tolerance, not yet run.
pub fn record_of(
    spec: &DispersionSpec,
    target_apogee_m: f64,
    tolerance_m: f64,
) -> DispersionRecord {
    let u = &spec.uncertainties;
    DispersionRecord {
        thrust_pct: u.thrust_pct,
        burn_time_pct: u.burn_time_pct,
        mass_pct: u.mass_pct,
        cd_pct: u.cd_pct,
        chute_cd_pct: u.chute_cd_pct,
        wind_speed_pct: u.wind_speed_pct,
        wind_direction_deg: u.wind_direction_deg,
        tilt_deg: u.tilt_deg,
        flights: spec.flights.min(u32::MAX as usize) as u32,
        seed: spec.seed,
        target_apogee_m,
        tolerance_m,
        field_radius_m: 0.0,
        result: None,
    }
}

/// Bins of each histogram a result keeps.
pub const HISTOGRAM_BINS: usize = 30;

/// The spread of `values`, with its histogram (`None` for no values).
fn spread(values: &[f64]) -> Option<Spread> {
    let stats = Stats::of(values)?;
    let counts = histogram(values, HISTOGRAM_BINS).into_iter().map(|b| b.2 as u32).collect();
    Some(Spread {
        count: stats.count as u32,
        mean: stats.mean,
        std_dev: stats.std_dev,
        p5: stats.p5,
        p95: stats.p95,
        min: stats.min,
        max: stats.max,
        histogram: counts,
    })
}

/// The bins of a kept histogram: (lower edge, upper edge, count) each, from its spread's
/// smallest value to its largest, as [`histogram`] counted them.
pub fn bins_of(spread: &Spread) -> Vec<(f64, f64, usize)> {
    let n = spread.histogram.len().max(1) as f64;
    let width = (spread.max - spread.min) / n;
    let edge = |i: usize| spread.min + i as f64 * width;
    spread
        .histogram
        .iter()
        .enumerate()
        .map(|(i, &count)| (edge(i), edge(i + 1), count as usize))
        .collect()
}

/// What `collected` gave, as a record keeps it (`None` if no flight flew).
pub fn outcome_of(
    collected: &Collected,
    record: &DispersionRecord,
    elapsed_s: f64,
) -> Option<DispersionOutcome> {
    let target = (record.target_apogee_m > 0.0).then_some(record.target_apogee_m);
    Some(DispersionOutcome {
        refused: collected.refused as u32,
        elapsed_s,
        apogee_m: spread(&collected.apogees_m)?,
        flight_time_s: spread(&collected.flight_times_s),
        share_within_target: target
            .map(|t| share_within(&collected.apogees_m, t, record.tolerance_m)),
        landing: landing_spread(&collected.landings_m, record.field_radius_m),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::stats::Stats;

    #[test]
    fn the_same_seed_gives_the_same_flights_however_they_are_split() {
        let scenario = Scenario::default();
        let spec = DispersionSpec { flights: 40, ..DispersionSpec::default() };
        let whole = fly(&scenario, &spec, 0..40);
        let mut chunks = fly(&scenario, &spec, 0..13);
        chunks.extend(fly(&scenario, &spec, 13..40));
        assert_eq!(whole, chunks);
        let other = fly(&scenario, &DispersionSpec { seed: 2, ..spec }, 0..40);
        assert_ne!(whole, other);
        let apogees: Vec<f64> = whole.iter().map(|d| d.unwrap().apogee_m).collect();
        assert!(apogees.windows(2).any(|w| w[0] != w[1]), "the flights differ");
    }

    #[test]
    fn a_record_is_checked_member_by_member_and_keeps_what_was_found() {
        let spec = DispersionSpec { flights: 200, ..DispersionSpec::default() };
        let record = record_of(&spec, 40_000.0, 2_000.0);
        assert_eq!(spec_of(&record), Ok(spec));
        let wild = DispersionRecord { cd_pct: 50.0, ..record.clone() };
        let error = spec_of(&wild).unwrap_err();
        assert_eq!(error.to_string(), "dispersion.cd_pct: must be between 0 and 30 %, not 50 %");
        let none = DispersionRecord { flights: 0, ..record.clone() };
        assert_eq!(
            spec_of(&none).unwrap_err().member,
            Member::Dispersion(DispersionMember::Flights)
        );
        let scenario = Scenario::default();
        let mut collected = Collected::default();
        collected.add(&fly(&scenario, &spec, 0..spec.flights));
        let outcome = outcome_of(&collected, &record, 0.5).unwrap();
        let stats = Stats::of(&collected.apogees_m).unwrap();
        assert_eq!((outcome.apogee_m.mean, outcome.apogee_m.p95), (stats.mean, stats.p95));
        assert_eq!(outcome.apogee_m.histogram.iter().sum::<u32>(), 200);
        assert_eq!(
            outcome.share_within_target,
            Some(share_within(&collected.apogees_m, 40_000.0, 2_000.0))
        );
    }

    #[test]
    fn a_kept_histogram_gives_back_the_bins_it_counted() {
        let values: Vec<f64> =
            (0..500).map(|i| 1000.0 + (f64::from(i) * 0.37).sin() * 80.0).collect();
        let kept = spread(&values).unwrap();
        assert_eq!(bins_of(&kept), histogram(&values, HISTOGRAM_BINS));
        let same = spread(&[5.0, 5.0, 5.0]).unwrap();
        let bins = bins_of(&same);
        assert_eq!(bins.len(), HISTOGRAM_BINS, "every value the same: still {HISTOGRAM_BINS} bins");
        assert!(bins.iter().all(|b| (b.0, b.1) == (5.0, 5.0)), "of zero width at the value");
        assert_eq!(bins.iter().map(|b| b.2).sum::<usize>(), 3);
    }

    #[test]
    fn a_thrust_curve_motor_is_dispersed_too() {
        let c6 = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        let only = |thrust_pct, burn_time_pct| Uncertainties {
            thrust_pct,
            burn_time_pct,
            mass_pct: 0.0,
            cd_pct: 0.0,
            chute_cd_pct: 0.0,
            wind_speed_pct: 0.0,
            wind_direction_deg: 0.0,
            tilt_deg: 0.0,
        };
        let own = crate::sim::simulate_scenario(&c6).unwrap().summary.apogee_m;
        let still = DispersionSpec { uncertainties: only(0.0, 0.0), flights: 3, seed: 1 };
        assert!(fly(&c6, &still, 0..3).iter().all(|d| d.unwrap().apogee_m == own));
        let spec = DispersionSpec { uncertainties: only(5.0, 5.0), flights: 20, seed: 1 };
        let apogees: Vec<f64> =
            fly(&c6, &spec, 0..20).iter().map(|d| d.unwrap().apogee_m).collect();
        let stats = Stats::of(&apogees).unwrap();
        assert!(
            stats.std_dev > 0.01 * own && (stats.mean / own - 1.0).abs() < 0.1,
            "{stats:?} against {own}"
        );
        // The scaled curve: thrusts and times by the drawn factors, the same propellant.
        let scaled = scaled_curve_motor(&MotorSpec::Builtin { name: "C6".into() }, 1.1, 0.9)
            .unwrap()
            .curve_motor()
            .unwrap();
        let original = MotorSpec::Builtin { name: "C6".into() }.curve_motor().unwrap();
        assert_eq!(scaled.propellant_mass_kg, original.propellant_mass_kg);
        let (a, b) = (scaled.curve.points()[3], original.curve.points()[3]);
        assert!((a.0 - 0.9 * b.0).abs() < 1e-12 && (a.1 - 1.1 * b.1).abs() < 1e-9, "{a:?} {b:?}");
    }

    #[test]
    fn the_launch_fields_uncertainties_spread_the_landings_and_leave_old_records_alone() {
        let c6 = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        let windy = Scenario {
            wind: crate::sim::Wind { speed_m_s: 4.0, from_deg: 270.0, ..Default::default() },
            launch: crate::sim::Launch { rail_length_m: 1.0, ..Default::default() },
            ..c6.clone()
        };
        let mut spec = DispersionSpec { flights: 60, ..DispersionSpec::default() };
        spec.uncertainties.tilt_deg = 1.0;
        let mut collected = Collected::default();
        collected.add(&fly(&windy, &spec, 0..60));
        let spread = landing_spread(&collected.landings_m, 400.0).expect("they spread");
        // A west wind carries them east; the wind's speed, direction and the rail's tilt
        // scatter them around that.
        assert!(spread.mean_east_m > 50.0 && spread.ellipse_major_m > 5.0, "{spread:?}");
        assert!(spread.share_in_ellipse > 0.8, "{spread:?}");
        // An old record, without them: the flights it always flew (the first five draws).
        let old = Uncertainties {
            wind_speed_pct: 0.0,
            wind_direction_deg: 0.0,
            tilt_deg: 0.0,
            ..spec.uncertainties
        };
        let old_spec = DispersionSpec { uncertainties: old, ..spec };
        for i in 0..5 {
            let drawn = perturbed(&c6, &old_spec, i);
            assert_eq!((drawn.launch, drawn.wind), (c6.launch, c6.wind), "flight {i}");
        }
        let record = record_of(&spec, 0.0, 10.0);
        let text = serde_json::to_string(&DispersionRecord {
            wind_speed_pct: 0.0,
            wind_direction_deg: 0.0,
            tilt_deg: 0.0,
            ..record.clone()
        })
        .unwrap();
        let without: serde_json::Value = serde_json::from_str(&text).unwrap();
        let mut object = without.as_object().unwrap().clone();
        for key in ["wind_speed_pct", "wind_direction_deg", "tilt_deg", "field_radius_m"] {
            object.remove(key);
        }
        let read: DispersionRecord = serde_json::from_value(object.into()).unwrap();
        assert_eq!(spec_of(&read).unwrap().uncertainties, old);
    }

    #[test]
    fn no_uncertainty_gives_the_scenarios_own_flight_every_time() {
        let scenario = Scenario::default();
        let zero = Uncertainties {
            thrust_pct: 0.0,
            burn_time_pct: 0.0,
            mass_pct: 0.0,
            cd_pct: 0.0,
            chute_cd_pct: 0.0,
            wind_speed_pct: 0.0,
            wind_direction_deg: 0.0,
            tilt_deg: 0.0,
        };
        let spec = DispersionSpec { uncertainties: zero, flights: 5, seed: 9 };
        let apogee = crate::sim::simulate_scenario(&scenario).unwrap().summary.apogee_m;
        for d in fly(&scenario, &spec, 0..5) {
            assert_eq!(d.unwrap().apogee_m, apogee);
        }
    }

    #[test]
    fn draws_stay_within_three_sigma_and_spread_as_asked() {
        let scenario = Scenario::default();
        let spec = DispersionSpec::default();
        let thrusts: Vec<f64> = (0..4000)
            .map(|i| match perturbed(&scenario, &spec, i).stages[0].motor {
                MotorSpec::Constant { thrust_n, .. } => thrust_n / 20_000.0 - 1.0,
                _ => unreachable!(),
            })
            .collect();
        let stats = Stats::of(&thrusts).unwrap();
        assert!(stats.max <= 0.09 + 1e-12 && stats.min >= -0.09 - 1e-12, "{stats:?}");
        // 3 % one-sigma, cut at 3 sigma (which narrows it by 1.3 %): within 4 % of 0.03 for
        // 4 000 draws (the standard error of a standard deviation is σ/√(2n) = 1.1 %).
        assert!((stats.std_dev / 0.03 - 1.0).abs() < 0.04, "{stats:?}");
        assert!(stats.mean.abs() < 4.0 * stats.standard_error(), "{stats:?}");
    }
}
