//! The state events watched between two events: which they are, their event functions, and
//! the quiet loop's test of whether any of them happens in a step.

use crate::dynamics::{Model, Phase};
use crate::motion::Motion;

/// A state event: one whose time is found where its event function changes sign.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Watched {
    /// Thrust reaches the weight on the pad.
    Liftoff,
    /// The rail's end.
    RailExit,
    /// The velocity turns from up to down.
    Apogee,
    /// Down to the parachute's opening altitude.
    Deployment,
    /// Down to the pad's height.
    Landing,
}

/// The state events watched until the next event, with what their functions need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Watch {
    /// Held on the pad: liftoff.
    OnThePad,
    /// On the launch rail of `length_m`: its end, and an apogee and landing if it slides back.
    OnTheRail {
        /// The rail's length, m.
        length_m: f64,
    },
    /// In the air: apogee and landing.
    Airborne,
    /// In the air after an apogee, the parachute to open on the way down at `altitude_m`:
    /// apogee, landing and the deployment.
    ToDeploy {
        /// The opening altitude above the pad, m.
        altitude_m: f64,
    },
}

impl Watch {
    /// The events watched, in the order a crossing in the same step is looked for.
    pub fn events(self) -> &'static [Watched] {
        match self {
            Watch::OnThePad => &[Watched::Liftoff],
            Watch::OnTheRail { .. } => &[Watched::Apogee, Watched::Landing, Watched::RailExit],
            Watch::Airborne => &[Watched::Apogee, Watched::Landing],
            Watch::ToDeploy { .. } => &[Watched::Apogee, Watched::Landing, Watched::Deployment],
        }
    }

    /// The value of `kind`'s event function at `(t_s, state)` in `phase`: positive before the
    /// event, zero or negative from it on (+∞ for an event not watched here).
    #[inline(always)]
    pub fn function<S: Motion>(
        self,
        kind: Watched,
        model: &Model,
        phase: &Phase,
        t_s: f64,
        y: &S,
    ) -> f64 {
        match (kind, self) {
            (Watched::Liftoff, _) => model.weight_excess_n(phase, t_s),
            (Watched::RailExit, Watch::OnTheRail { length_m }) => {
                length_m - y.rail_travel_m(&model.rail)
            }
            (Watched::RailExit, _) => f64::INFINITY,
            (Watched::Apogee, _) => y.climb_m_s(),
            (Watched::Deployment, Watch::ToDeploy { altitude_m }) => y.altitude_m() - altitude_m,
            (Watched::Deployment, _) => f64::INFINITY,
            (Watched::Landing, _) => y.altitude_m(),
        }
    }

    /// Whether any watched event may happen in the step from `(t0_s, y0)` to `(t1_s, y1)`: one
    /// of [`Watch::events`] for which [`may_happen`] holds. Written out per set rather than as
    /// a loop over the list, since the quiet loop asks it at every step: the same functions
    /// and tests, so the same answer (tested).
    #[inline(always)]
    pub fn crossed<S: Motion>(
        self,
        model: &Model,
        phase: &Phase,
        (t0_s, y0): (f64, &S),
        (t1_s, y1): (f64, &S),
    ) -> bool {
        let airborne = || {
            let (h0_m, h1_m) = (y0.altitude_m(), y1.altitude_m());
            let landing =
                changes_sign(h0_m, h1_m) || lands_where_it_is(Watched::Landing, h0_m, h1_m);
            // The apogee's sign change or a turn up ([`turns_up`]): the velocity is above 0 at
            // one end only. `|`, not `||`: cheaper than a branch between them.
            landing | ((y0.climb_m_s() > 0.0) != (y1.climb_m_s() > 0.0))
        };
        match self {
            Watch::OnThePad => {
                changes_sign(model.weight_excess_n(phase, t0_s), model.weight_excess_n(phase, t1_s))
            }
            Watch::Airborne => airborne(),
            Watch::OnTheRail { length_m } => {
                let exits = changes_sign(
                    length_m - y0.rail_travel_m(&model.rail),
                    length_m - y1.rail_travel_m(&model.rail),
                );
                airborne() | exits
            }
            Watch::ToDeploy { altitude_m } => {
                let deploys =
                    changes_sign(y0.altitude_m() - altitude_m, y1.altitude_m() - altitude_m);
                airborne() | deploys
            }
        }
    }
}

/// Whether the event `kind`, whose function is `g_start` and `g_end` at the ends of the step
/// from `y0` to `y1`, may happen in it: its function [`changes_sign`], or the rocket
/// [`lands_where_it_is`], or, for the landing and the parachute's altitude, it [`turns_up`]
/// inside the step, whose lowest point may then reach that height between two ends above it.
/// The rule [`Watch::crossed`] writes out per set, and is tested against.
#[cfg(test)]
pub(super) fn may_happen<S: Motion>(
    kind: Watched,
    (g_start, g_end): (f64, f64),
    y0: &S,
    y1: &S,
) -> bool {
    changes_sign(g_start, g_end)
        || lands_where_it_is(kind, g_start, g_end)
        || (matches!(kind, Watched::Landing | Watched::Deployment) && turns_up(y0, y1))
}

/// Whether the step from `y0` to `y1` turns from falling (or rest) to rising, as a falling
/// upper stage lit again does: its altitude may have a lowest point inside.
#[inline(always)]
pub(super) fn turns_up<S: Motion>(y0: &S, y1: &S) -> bool {
    // Not "below or at 0": a start that is not a number counts as not rising, as in `crossed`.
    let rising_at_start = y0.climb_m_s() > 0.0;
    !rising_at_start && y1.climb_m_s() > 0.0
}

/// Whether an event function with these values at a step's ends crosses zero in the step.
#[inline(always)]
pub(super) fn changes_sign(g_start: f64, g_end: f64) -> bool {
    g_start > 0.0 && g_end <= 0.0
}

/// Airborne at pad height, or a rounding error below it, and going down (e.g. lifted off just
/// as the fuel ran out, or an apogee located at h = −4.9e-24 m): it lands where it is, at the
/// step's start. Ground contact must not depend on the sign of a rounding error (or the
/// landing would never fire and the rocket would sink into the ground).
#[inline(always)]
pub(super) fn lands_where_it_is(kind: Watched, g_start: f64, g_end: f64) -> bool {
    kind == Watched::Landing && g_start <= 0.0 && g_end < g_start
}
