//! Is the time step small enough? The chosen method's apogee against a converged reference
//! (Dormand–Prince at a tight tolerance), and how the error of Euler and RK4 falls with the
//! step: on a log–log chart their slopes are their orders, 1 and 4.

use crate::sim::{simulate_scenario_keeping, Integrator, Scenario, ScenarioError};

/// The reference's tolerances (relative and absolute): about a thousandth of the smallest
/// error the error curve shows (RK4 at 0.01 s, near 1e-10 relative on the report's example).
pub const REFERENCE_TOLERANCE: f64 = 1e-13;
/// The steps of the error curve, s: two and a half decades, few enough to fly at once (about
/// 60 000 Euler and RK4 steps in all on the report's example).
pub const CURVE_STEPS_S: [f64; 7] = [1.0, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01];
/// Samples kept by these flights: only their apogee is used.
const KEPT_SAMPLES: usize = 4;

/// The chosen method's apogee and its error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepError {
    /// The scenario's own apogee, m.
    pub apogee_m: f64,
    /// The reference apogee, m.
    pub reference_apogee_m: f64,
}

impl StepError {
    /// The apogee's error, m (own less reference).
    pub fn error_m(&self) -> f64 {
        self.apogee_m - self.reference_apogee_m
    }

    /// The error relative to the reference apogee (0 for a rocket that stays on the pad).
    pub fn relative(&self) -> f64 {
        if self.reference_apogee_m == 0.0 {
            0.0
        } else {
            self.error_m() / self.reference_apogee_m
        }
    }
}

/// `scenario` flown with `method` at `dt_s` (the reference's tolerances for Dormand–Prince).
fn with_method(scenario: &Scenario, method: Integrator, dt_s: f64) -> Scenario {
    let mut flown = scenario.to_pin();
    flown.integrator.method = method;
    flown.integrator.dt_s = dt_s;
    if method == Integrator::Dopri5 {
        flown.integrator.rtol = REFERENCE_TOLERANCE;
        flown.integrator.atol = REFERENCE_TOLERANCE;
        // Only its apogee is used: no dense output every step (the largest interval allowed).
        flown.integrator.dt_s = crate::sim::limits::TIME_STEP.max;
    }
    flown
}

fn apogee_of(scenario: &Scenario) -> Result<f64, ScenarioError> {
    simulate_scenario_keeping(scenario, Some(KEPT_SAMPLES)).map(|f| f.summary.apogee_m)
}

/// The reference apogee of `scenario`: Dormand–Prince at [`REFERENCE_TOLERANCE`].
pub fn reference_apogee_m(scenario: &Scenario) -> Result<f64, ScenarioError> {
    apogee_of(&with_method(scenario, Integrator::Dopri5, scenario.integrator.dt_s))
}

/// The error of `scenario`'s own method and step.
pub fn step_error(scenario: &Scenario) -> Result<StepError, ScenarioError> {
    Ok(StepError {
        apogee_m: apogee_of(&scenario.to_pin())?,
        reference_apogee_m: reference_apogee_m(scenario)?,
    })
}

/// The apogee's absolute error of `method` at each of `steps_s`, m, against `reference_m`
/// (`None` where the step is refused).
pub fn error_curve(
    scenario: &Scenario,
    method: Integrator,
    steps_s: &[f64],
    reference_m: f64,
) -> Vec<(f64, Option<f64>)> {
    error_curve_until(scenario, method, steps_s, reference_m, || false)
}

/// As [`error_curve`], stopping once `out_of_time` says so (asked before each step; the
/// largest steps, the cheapest, come first).
pub fn error_curve_until(
    scenario: &Scenario,
    method: Integrator,
    steps_s: &[f64],
    reference_m: f64,
    mut out_of_time: impl FnMut() -> bool,
) -> Vec<(f64, Option<f64>)> {
    let mut curve = Vec::with_capacity(steps_s.len());
    for &dt_s in steps_s {
        if out_of_time() {
            break;
        }
        let apogee = apogee_of(&with_method(scenario, method, dt_s)).ok();
        curve.push((dt_s, apogee.map(|a| (a - reference_m).abs())));
    }
    curve
}

/// The smallest error that [`observed_order`] fits, relative to the apogee: ten times the
/// reference's tolerance. Below it the reference's own error and round-off make the error
/// curve level out (RK4 reaches it near 0.05 s on the report's example).
pub const FITTED_ERROR_FLOOR: f64 = 10.0 * REFERENCE_TOLERANCE;

/// The least-squares slope of log(error) against log(step) over the errors above
/// [`FITTED_ERROR_FLOOR`] × `reference_m`: the method's observed order (`None` with fewer than
/// two such points).
pub fn observed_order(curve: &[(f64, Option<f64>)], reference_m: f64) -> Option<f64> {
    let floor = FITTED_ERROR_FLOOR * reference_m.abs();
    let points: Vec<(f64, f64)> = curve
        .iter()
        .filter_map(|&(dt, e)| e.filter(|e| *e > floor).map(|e| (dt.ln(), e.ln())))
        .collect();
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = points.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0 / n, y + p.1 / n));
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulate_scenario;

    #[test]
    fn the_error_is_the_difference_of_two_direct_runs() {
        let mut scenario = Scenario::default();
        scenario.integrator.method = Integrator::Euler;
        let error = step_error(&scenario).unwrap();
        assert_eq!(error.apogee_m, simulate_scenario(&scenario).unwrap().summary.apogee_m);
        let mut reference = scenario.clone();
        reference.integrator.method = Integrator::Dopri5;
        reference.integrator.rtol = REFERENCE_TOLERANCE;
        reference.integrator.atol = REFERENCE_TOLERANCE;
        assert_eq!(
            error.reference_apogee_m,
            simulate_scenario(&reference).unwrap().summary.apogee_m
        );
        // Euler at 0.1 s on the report's example: metres off, not kilometres.
        assert!(error.error_m().abs() > 0.1 && error.error_m().abs() < 100.0, "{error:?}");
        assert_eq!(error.relative(), error.error_m() / error.reference_apogee_m);
    }

    #[test]
    fn curve_points_are_direct_runs_and_a_curve_can_stop_early() {
        let scenario = Scenario::default();
        let reference = reference_apogee_m(&scenario).unwrap();
        let curve = error_curve(&scenario, Integrator::Euler, &[0.5, 0.1], reference);
        for (dt_s, error) in curve {
            let mut direct = scenario.clone();
            direct.integrator.method = Integrator::Euler;
            direct.integrator.dt_s = dt_s;
            let apogee = simulate_scenario(&direct).unwrap().summary.apogee_m;
            assert_eq!(error, Some((apogee - reference).abs()), "at {dt_s} s");
        }
        let mut asked = 0;
        let cut = error_curve_until(&scenario, Integrator::Rk4, &CURVE_STEPS_S, reference, || {
            asked += 1;
            asked > 2
        });
        assert_eq!(cut.len(), 2);
    }

    #[test]
    fn the_slopes_are_the_orders_one_and_four() {
        let scenario = Scenario::default();
        let reference = reference_apogee_m(&scenario).unwrap();
        let euler = error_curve(&scenario, Integrator::Euler, &CURVE_STEPS_S, reference);
        let rk4 = error_curve(&scenario, Integrator::Rk4, &CURVE_STEPS_S, reference);
        let order = |curve| observed_order(curve, reference).unwrap();
        let (p1, p4) = (order(&euler), order(&rk4));
        // Tolerances: the fit is over two and a half decades in which the leading error term
        // dominates; the orders' integers are 1 and 4.
        assert!((p1 - 1.0).abs() < 0.15, "Euler slope {p1}: {euler:?}");
        assert!((p4 - 4.0).abs() < 0.3, "RK4 slope {p4}: {rk4:?}");
        assert_eq!(observed_order(&[(0.1, Some(1.0))], 1.0), None);
    }
}
