//! The motion the driver flies: the vertical flight, the flight in three dimensions of a rocket
//! that turns into the wind at once, or of one that turns at its own rate, chosen per flight. One driver serves both, dispatching at its leaves (a state's arithmetic, a
//! phase's equations) rather than being compiled once for each: a second copy of the driver
//! cost the page's bundle 15 KB gzipped. The vertical flight's arithmetic is the vertical
//! model's own, operation for operation, so its flights keep their bits; its hot loop runs
//! on the vertical state itself (`simulate/quiet.rs`).

use crate::dopri5::{combine, ErrorNorm, Tolerance};
use crate::dynamics::{Equations, Model, Phase};
use crate::flight::{Sample, Track};
use crate::integrator::rk4_step;
use crate::launch::Rail;
use crate::laws::AnyLaws;
use crate::motion::Motion;
use crate::ode::{OdeState, System};
use crate::spatial::{Spatial, SpatialEquations, SpatialRate, SpatialRecord};
use crate::state::{Rate, State};
use crate::turning::{Swing, Turning, TurningEquations, TurningRate, TurningRecord};

/// A flight's state, of either kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Flying {
    Vertical(State),
    Spatial(Spatial),
    Turning(Turning),
}

/// Its rate of change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum FlyingRate {
    Vertical(Rate),
    Spatial(SpatialRate),
    Turning(TurningRate),
}

/// What it records at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum FlyingRecord {
    Vertical(Sample),
    Spatial(SpatialRecord),
    Turning(TurningRecord),
}

/// Its equations in one phase.
#[derive(Clone, Copy, Debug)]
pub(crate) enum FlyingEquations<'m> {
    Vertical(Equations<AnyLaws<'m>>),
    Spatial(SpatialEquations<'m>),
    Turning(TurningEquations<'m>),
}

/// A state and a rate of different kinds never meet (each phase's equations are of the
/// flight's kind); if they did, the state would not be a number, and the flight refused as
/// diverged rather than the mistake hidden.
const NOT_A_STATE: Flying =
    Flying::Vertical(State { altitude_m: f64::NAN, velocity_m_s: f64::NAN });
/// The rate of such a meeting, likewise.
const NOT_A_RATE: FlyingRate =
    FlyingRate::Vertical(Rate { climb_m_s: f64::NAN, acceleration_m_s2: f64::NAN });

impl Default for Flying {
    fn default() -> Self {
        Flying::Vertical(State::default())
    }
}

impl Default for FlyingRate {
    fn default() -> Self {
        FlyingRate::Vertical(Rate::default())
    }
}

impl OdeState for Flying {
    type Rate = FlyingRate;

    #[inline(always)]
    fn advanced(&self, dt_s: f64, rate: &FlyingRate) -> Flying {
        // The state's kind, then the rate's: matched as a pair, three kinds cost more
        // (docs/performance.md).
        match self {
            Flying::Spatial(y) => match rate {
                FlyingRate::Spatial(r) => Flying::Spatial(y.advanced(dt_s, r)),
                _ => NOT_A_STATE,
            },
            Flying::Turning(y) => match rate {
                FlyingRate::Turning(r) => Flying::Turning(y.advanced(dt_s, r)),
                _ => NOT_A_STATE,
            },
            Flying::Vertical(y) => match rate {
                FlyingRate::Vertical(r) => Flying::Vertical(y.advanced(dt_s, r)),
                _ => NOT_A_STATE,
            },
        }
    }

    fn is_finite(&self) -> bool {
        match self {
            Flying::Vertical(y) => y.is_finite(),
            Flying::Spatial(y) => y.is_finite(),
            Flying::Turning(y) => y.is_finite(),
        }
    }
}

impl ErrorNorm for Flying {
    const ZERO: Flying = Flying::Vertical(State::ZERO);

    fn zero(&self) -> Flying {
        match self {
            Flying::Vertical(_) => Flying::Vertical(State::ZERO),
            Flying::Spatial(_) => Flying::Spatial(Spatial::ZERO),
            Flying::Turning(_) => Flying::Turning(Turning::ZERO),
        }
    }

    fn combined(&self, h_s: f64, weights: &[f64; 7], k: &[FlyingRate; 7]) -> Flying {
        let sum = match self {
            Flying::Spatial(y) => all_of(k, |r| match r {
                FlyingRate::Spatial(r) => Some(*r),
                _ => None,
            })
            .map(|k| Flying::Spatial(combine(y, h_s, weights, &k))),
            Flying::Turning(y) => all_of(k, |r| match r {
                FlyingRate::Turning(r) => Some(*r),
                _ => None,
            })
            .map(|k| Flying::Turning(combine(y, h_s, weights, &k))),
            Flying::Vertical(y) => all_of(k, |r| match r {
                FlyingRate::Vertical(r) => Some(*r),
                _ => None,
            })
            .map(|k| Flying::Vertical(combine(y, h_s, weights, &k))),
        };
        sum.unwrap_or(NOT_A_STATE)
    }

    fn error_norm(&self, y_new: &Flying, error: &Flying, tolerance: &Tolerance) -> f64 {
        match (self, y_new, error) {
            (Flying::Vertical(y), Flying::Vertical(y1), Flying::Vertical(e)) => {
                y.error_norm(y1, e, tolerance)
            }
            (Flying::Spatial(y), Flying::Spatial(y1), Flying::Spatial(e)) => {
                y.error_norm(y1, e, tolerance)
            }
            (Flying::Turning(y), Flying::Turning(y1), Flying::Turning(e)) => {
                y.error_norm(y1, e, tolerance)
            }
            _ => f64::NAN,
        }
    }
}

impl System<Flying> for FlyingEquations<'_> {
    fn rk4_step(&self, t_s: f64, y: &Flying, dt_s: f64, k1: &FlyingRate) -> Flying {
        match (self, y, k1) {
            (FlyingEquations::Spatial(f), Flying::Spatial(y), FlyingRate::Spatial(k1)) => {
                Flying::Spatial(rk4_step(f, t_s, y, dt_s, k1))
            }
            (FlyingEquations::Turning(f), Flying::Turning(y), FlyingRate::Turning(k1)) => {
                Flying::Turning(rk4_step(f, t_s, y, dt_s, k1))
            }
            (FlyingEquations::Vertical(f), Flying::Vertical(y), FlyingRate::Vertical(k1)) => {
                Flying::Vertical(rk4_step(f, t_s, y, dt_s, k1))
            }
            _ => NOT_A_STATE,
        }
    }

    #[inline(always)]
    fn rate(&self, t_s: f64, y: &Flying) -> FlyingRate {
        // A NaN rate where the kinds differ: see `NOT_A_STATE`.
        match self {
            FlyingEquations::Spatial(f) => match y {
                Flying::Spatial(y) => FlyingRate::Spatial(f.rate(t_s, y)),
                _ => NOT_A_RATE,
            },
            FlyingEquations::Turning(f) => match y {
                Flying::Turning(y) => FlyingRate::Turning(f.rate(t_s, y)),
                _ => NOT_A_RATE,
            },
            FlyingEquations::Vertical(f) => match y {
                Flying::Vertical(y) => FlyingRate::Vertical(f.rate(t_s, y)),
                _ => NOT_A_RATE,
            },
        }
    }
}

/// The seven rates as rates of one kind, if all are of it (as `pick` finds them).
fn all_of<R: Copy + Default>(
    k: &[FlyingRate; 7],
    pick: fn(&FlyingRate) -> Option<R>,
) -> Option<[R; 7]> {
    let mut rates = [R::default(); 7];
    for (rate, k) in rates.iter_mut().zip(k) {
        *rate = pick(k)?;
    }
    Some(rates)
}

/// `$body` with `$y` bound to the vertical or the spatial state inside `$state`.
macro_rules! either {
    ($state:expr, $y:ident => $body:expr) => {
        match $state {
            Flying::Vertical($y) => $body,
            Flying::Spatial($y) => $body,
            Flying::Turning($y) => $body,
        }
    };
}

impl Motion for Flying {
    type Record = FlyingRecord;
    type Equations<'m> = FlyingEquations<'m>;
    const FOLLOWED: usize = Turning::FOLLOWED;

    fn on_the_pad(model: &Model) -> Flying {
        match (model.vertical, &model.vehicle.body) {
            (true, _) => Flying::Vertical(State::default()),
            (false, None) => Flying::Spatial(Spatial::default()),
            (false, Some(_)) => Flying::Turning(Turning::on_the_pad(model)),
        }
    }

    fn rail_exit_changes_equations(&self) -> bool {
        either!(self, y => y.rail_exit_changes_equations())
    }

    #[inline(always)]
    fn altitude_m(&self) -> f64 {
        either!(self, y => y.altitude_m())
    }

    #[inline(always)]
    fn climb_m_s(&self) -> f64 {
        either!(self, y => y.climb_m_s())
    }

    fn rail_travel_m(&self, rail: &Rail) -> f64 {
        either!(self, y => y.rail_travel_m(rail))
    }

    fn at_apogee(self) -> Flying {
        match self {
            Flying::Vertical(y) => Flying::Vertical(y.at_apogee()),
            Flying::Spatial(y) => Flying::Spatial(y.at_apogee()),
            Flying::Turning(y) => Flying::Turning(y.at_apogee()),
        }
    }

    fn on_the_ground(self) -> Flying {
        match self {
            Flying::Vertical(y) => Flying::Vertical(y.on_the_ground()),
            Flying::Spatial(y) => Flying::Spatial(y.on_the_ground()),
            Flying::Turning(y) => Flying::Turning(y.on_the_ground()),
        }
    }

    fn step_unstable(&self, rate: &FlyingRate, end: &FlyingRecord, dt_s: f64, limit: f64) -> bool {
        match (self, rate, end) {
            (Flying::Vertical(y), FlyingRate::Vertical(r), FlyingRecord::Vertical(e)) => {
                y.step_unstable(r, e, dt_s, limit)
            }
            (Flying::Spatial(y), FlyingRate::Spatial(r), FlyingRecord::Spatial(e)) => {
                y.step_unstable(r, e, dt_s, limit)
            }
            (Flying::Turning(y), FlyingRate::Turning(r), FlyingRecord::Turning(e)) => {
                y.step_unstable(r, e, dt_s, limit)
            }
            _ => true,
        }
    }

    #[inline(always)]
    fn equations<'m>(model: &'m Model, phase: &Phase) -> FlyingEquations<'m> {
        match (model.vertical, &model.vehicle.body) {
            (true, _) => FlyingEquations::Vertical(State::equations(model, phase)),
            (false, None) => FlyingEquations::Spatial(Spatial::equations(model, phase)),
            (false, Some(_)) => FlyingEquations::Turning(Turning::equations(model, phase)),
        }
    }

    fn record(f: &FlyingEquations<'_>, t_s: f64, y: &Flying) -> FlyingRecord {
        match (f, y) {
            (FlyingEquations::Vertical(f), Flying::Vertical(y)) => {
                FlyingRecord::Vertical(State::record(f, t_s, y))
            }
            (FlyingEquations::Spatial(f), Flying::Spatial(y)) => {
                FlyingRecord::Spatial(Spatial::record(f, t_s, y))
            }
            (FlyingEquations::Turning(f), Flying::Turning(y)) => {
                FlyingRecord::Turning(Turning::record(f, t_s, y))
            }
            _ => FlyingRecord::Vertical(Sample { t_s, altitude_m: f64::NAN, ..Sample::default() }),
        }
    }

    fn record_in(model: &Model, phase: &Phase, t_s: f64, y: &Flying) -> FlyingRecord {
        Self::record(&Self::equations(model, phase), t_s, y)
    }

    fn rate_in(model: &Model, phase: &Phase, t_s: f64, y: &Flying) -> FlyingRate {
        Self::equations(model, phase).rate(t_s, y)
    }

    fn rate_from(f: &FlyingEquations<'_>, record: &FlyingRecord) -> FlyingRate {
        match (f, record) {
            (FlyingEquations::Vertical(f), FlyingRecord::Vertical(r)) => {
                FlyingRate::Vertical(State::rate_from(f, r))
            }
            (FlyingEquations::Spatial(f), FlyingRecord::Spatial(r)) => {
                FlyingRate::Spatial(Spatial::rate_from(f, r))
            }
            (FlyingEquations::Turning(f), FlyingRecord::Turning(r)) => {
                FlyingRate::Turning(Turning::rate_from(f, r))
            }
            _ => NOT_A_RATE,
        }
    }

    fn sample(record: &FlyingRecord) -> &Sample {
        match record {
            FlyingRecord::Vertical(r) => State::sample(r),
            FlyingRecord::Spatial(r) => Spatial::sample(r),
            FlyingRecord::Turning(r) => Turning::sample(r),
        }
    }

    fn followed(record: &FlyingRecord) -> [f64; 7] {
        match record {
            FlyingRecord::Vertical(r) => State::followed(r),
            FlyingRecord::Spatial(r) => Spatial::followed(r),
            FlyingRecord::Turning(r) => Turning::followed(r),
        }
    }

    fn swing(record: &FlyingRecord) -> Option<Swing> {
        match record {
            FlyingRecord::Turning(r) => Turning::swing(r),
            _ => None,
        }
    }

    fn kept_track(record: &FlyingRecord) -> Option<Track> {
        match record {
            FlyingRecord::Vertical(r) => State::kept_track(r),
            FlyingRecord::Spatial(r) => Spatial::kept_track(r),
            FlyingRecord::Turning(r) => Turning::kept_track(r),
        }
    }
}
