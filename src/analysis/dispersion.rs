//! Dispersion: how sure are we of the apogee? Many flights of the scenario, each with its
//! thrust, burn time, mass and drag coefficients drawn at random around their values, and the
//! spread of their apogees and flight times.
//!
//! Each uncertainty is one standard deviation in percent of a normal distribution, cut at
//! three standard deviations so that no draw is unphysical (a 5 % thrust uncertainty varies
//! the thrust by at most 15 %). Flight `i` draws from its own generator seeded by the seed
//! and `i` (PCG-64 MCG, O'Neill 2014, `rand_pcg`), so the same seed and count give the same
//! numbers however the flights are split: in chunks in the page, across cores natively.

use crate::sim::drag::DragModel;
use crate::sim::{simulate_scenario_keeping, MotorSpec, Scenario};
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
    /// Thrust (constant-thrust motors).
    pub thrust_pct: f64,
    /// Burn time, at the same fuel (constant-thrust motors).
    pub burn_time_pct: f64,
    /// Every stage's dry mass.
    pub mass_pct: f64,
    /// The rocket's drag coefficient (every point of a Cd–Mach table alike).
    pub cd_pct: f64,
    /// The parachute's drag coefficient.
    pub chute_cd_pct: f64,
}

impl Default for Uncertainties {
    /// Spreads a model-rocket builder would expect: motors vary by a few percent from one to
    /// the next (NFPA 1125 allows ±20 % of total impulse, but one batch varies far less), a
    /// build's mass by a couple of percent, drag coefficients estimated from tables by 5 to
    /// 10 %.
    fn default() -> Self {
        Uncertainties {
            thrust_pct: 3.0,
            burn_time_pct: 3.0,
            mass_pct: 2.0,
            cd_pct: 5.0,
            chute_cd_pct: 10.0,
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

/// What one dispersed flight gave: apogee and flight time, or nothing if it was refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dispersed {
    /// Apogee, m.
    pub apogee_m: f64,
    /// Flight time, s (`None` if it never lifted off).
    pub flight_time_s: Option<f64>,
}

/// A factor 1 + σ·z for one standard deviation of `pct` percent, z standard normal cut at
/// [`CUT_SIGMAS`].
fn factor(rng: &mut Pcg64Mcg, pct: f64) -> f64 {
    let z: f64 = StandardNormal.sample(rng);
    1.0 + pct / 100.0 * z.clamp(-CUT_SIGMAS, CUT_SIGMAS)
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
        if let MotorSpec::Constant { thrust_n, burn_rate_kg_s, .. } = &mut stage.motor {
            *thrust_n *= thrust;
            *burn_rate_kg_s /= burn_time;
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
    flight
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
    Some(Dispersed { apogee_m: summary.apogee_m, flight_time_s: summary.flight_time_s })
}

/// The apogees and flight times of the flights that flew, and how many were refused.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Collected {
    /// Apogees, m, in flight order.
    pub apogees_m: Vec<f64>,
    /// Flight times, s, of the flights that landed.
    pub flight_times_s: Vec<f64>,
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
    fn no_uncertainty_gives_the_scenarios_own_flight_every_time() {
        let scenario = Scenario::default();
        let zero = Uncertainties {
            thrust_pct: 0.0,
            burn_time_pct: 0.0,
            mass_pct: 0.0,
            cd_pct: 0.0,
            chute_cd_pct: 0.0,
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
