//! What if one input were different? A sweep flies the scenario at evenly spaced values of one
//! input and reports a figure of each flight: "apogee is highest at fuel mass 620 kg".
//!
//! For speed a sweep may fly each point with Dormand–Prince at a loose tolerance
//! ([`SweepAccuracy::Fast`]) instead of the scenario's own method; it says how far that is
//! from the scenario's own flight at the current value ([`check`]).

use crate::compare::ComparedFigure;
use crate::controls::{ControlId, Field};
use crate::sim::member::RocketMember;
use crate::sim::{simulate_scenario_keeping, Integrator, Scenario, Summary};

/// Samples each swept flight keeps: a sweep needs only the summary.
const KEPT_SAMPLES: usize = 16;
/// Dormand–Prince's tolerances for a fast sweep, relative and absolute (m, m/s): about 1e-6
/// relative on apogee and flight time, at a tenth of the cost of the default 1e-9.
pub const FAST_TOLERANCE: f64 = 1e-6;
/// The output interval of a fast sweep's flights, s: the largest the scenario allows.
const FAST_OUTPUT_INTERVAL_S: f64 = 10.0;
/// Points of a sweep when none is asked for: a smooth curve on a chart a few hundred pixels wide.
pub const DEFAULT_POINTS: usize = 101;
/// Most points of a sweep: bounds the work of one sweep by that of this many flights.
pub const MAX_POINTS: usize = 1001;

/// The inputs a sweep can vary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SweepInput {
    /// One of the report's seven inputs (the drag coefficient among them).
    Field(Field),
    /// The parachute's diameter.
    ChuteDiameter,
    /// The second stage's ignition delay.
    StageDelay,
    /// The launch rail's tilt from the vertical.
    RailTilt,
    /// The wind's speed.
    WindSpeed,
    /// The fins' height (span), for a rocket with a shape.
    FinSpan,
    /// The balance point (CG) at liftoff, for a rocket with a shape.
    BalancePoint,
    /// When the parachute opens: its delay (after burnout or apogee) or its altitude.
    ParachuteOpening,
}

impl SweepInput {
    /// Every input a sweep can vary, in the page's order.
    pub const ALL: [SweepInput; 14] = [
        SweepInput::Field(Field::InitialMass),
        SweepInput::Field(Field::FuelMass),
        SweepInput::Field(Field::Thrust),
        SweepInput::Field(Field::BurnRate),
        SweepInput::Field(Field::DragCoefficient),
        SweepInput::Field(Field::Area),
        SweepInput::Field(Field::TimeStep),
        SweepInput::ChuteDiameter,
        SweepInput::ParachuteOpening,
        SweepInput::StageDelay,
        SweepInput::RailTilt,
        SweepInput::WindSpeed,
        SweepInput::FinSpan,
        SweepInput::BalancePoint,
    ];

    /// The control that sets it.
    pub fn control(self) -> ControlId {
        match self {
            SweepInput::Field(field) => ControlId::Field(field),
            SweepInput::ChuteDiameter => ControlId::ChuteDiameter,
            SweepInput::StageDelay => ControlId::StageDelay(1),
            SweepInput::RailTilt => ControlId::RailTilt,
            SweepInput::WindSpeed => ControlId::WindSpeed,
            SweepInput::FinSpan => ControlId::Shape(RocketMember::Span),
            SweepInput::BalancePoint => ControlId::Shape(RocketMember::Cg),
            SweepInput::ParachuteOpening => ControlId::ChuteDeploy,
        }
    }

    /// A stable identifier (for files, links and the command line): "thrust", "time-step".
    pub fn id(self) -> String {
        let label = self.control().label().to_ascii_lowercase().replace(' ', "-");
        label.replace(['(', ')'], "")
    }

    /// The input with identifier `id`.
    pub fn from_id(id: &str) -> Option<SweepInput> {
        SweepInput::ALL.into_iter().find(|input| input.id() == id)
    }

    /// Its value in `scenario`, if the scenario has it (a thrust-curve motor has no thrust to
    /// set, a rocket without a parachute no diameter).
    pub fn value(self, scenario: &Scenario) -> Option<f64> {
        self.control().read(scenario)
    }

    /// The figure a sweep of this input is asked about beside the apogee: where it lands for
    /// the launch field's tilt and wind ("which tilt goes farthest?"), the top speed otherwise.
    pub fn asked_figure(self) -> ComparedFigure {
        match self {
            SweepInput::RailTilt | SweepInput::WindSpeed => ComparedFigure::LandingDistance,
            SweepInput::FinSpan | SweepInput::BalancePoint => ComparedFigure::StaticMargin,
            // "Which delay?": how fast it opens.
            SweepInput::ParachuteOpening => ComparedFigure::DeploymentSpeed,
            _ => ComparedFigure::MaxSpeed,
        }
    }

    /// Whether the values are spread on a log scale (the time step spans decades).
    pub fn logarithmic(self) -> bool {
        self == SweepInput::Field(Field::TimeStep)
    }

    /// A sensible span around `value`: half to one and a half times it (a tenth to ten times
    /// for the time step, within its limits), or 0 to 1 for a value of 0 (a Cd of 0, no
    /// delay); the rail's tilt from 0 to 80°, the wind from none to twice its speed (at
    /// least 10 m/s).
    pub fn default_range(self, value: f64) -> (f64, f64) {
        let step = crate::sim::limits::TIME_STEP;
        match self {
            // Which tilt goes farthest: from the vertical to 80°.
            SweepInput::RailTilt => return (0.0, 80.0),
            // Still air to a strong wind, or twice the wind set.
            SweepInput::WindSpeed => return (0.0, (2.0 * value).max(10.0)),
            // "How big must the fins be?": from stubs to four times these.
            SweepInput::FinSpan => return (0.1 * value, 4.0 * value),
            _ => {}
        }
        match (self.logarithmic(), value) {
            (true, v) => ((v / 10.0).max(step.min), (v * 10.0).min(step.max)),
            (false, v) if v > 0.0 => (0.5 * v, 1.5 * v),
            (false, _) => (0.0, 1.0),
        }
    }

    /// [`SweepInput::default_range`] of its value in `scenario`, kept to values the scenario
    /// can fly: the fuel below the liftoff mass it is part of, the liftoff mass above what
    /// the first stage carries.
    pub fn default_range_in(self, scenario: &Scenario) -> Option<(f64, f64)> {
        let (low, high) = self.default_range(self.value(scenario)?);
        Some(match self {
            SweepInput::Field(Field::FuelMass) => {
                (low, high.min(0.95 * scenario.liftoff_mass_kg()))
            }
            SweepInput::Field(Field::InitialMass) => {
                (low.max(1.05 * scenario.carried_by_first_stage_kg()), high)
            }
            // Within the body: from a third of it to its last twentieth.
            SweepInput::BalancePoint => {
                let length_m = scenario.rocket.map_or(high, |r| r.length_m);
                (low.max(length_m / 3.0), high.min(0.95 * length_m))
            }
            _ => (low, high),
        })
    }
}

/// How each point of a sweep is flown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepAccuracy {
    /// With the scenario's own method and step (the time step sweep always is).
    AsScenario,
    /// With Dormand–Prince at [`FAST_TOLERANCE`].
    Fast,
}

/// One sweep to run: the input, its range, how many points and how they are flown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepSpec {
    /// The input varied.
    pub input: SweepInput,
    /// The first value, SI.
    pub from: f64,
    /// The last value, SI.
    pub to: f64,
    /// How many values, 2 to [`MAX_POINTS`].
    pub points: usize,
    /// How each is flown.
    pub accuracy: SweepAccuracy,
}

/// One point of a sweep: the input's value and its flight's summary (`None`: refused, with
/// the reason in words).
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// The input's value, SI.
    pub value: f64,
    /// The flight's summary, or why it did not fly.
    pub result: Result<Summary, String>,
}

/// A sweep's points, in the order of the values.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// What was run.
    pub spec: SweepSpec,
    /// Every point.
    pub points: Vec<SweepPoint>,
}

impl SweepSpec {
    /// The values of the sweep, evenly spaced (in their logarithm for a log input).
    pub fn values(&self) -> Vec<f64> {
        let n = self.points.clamp(2, MAX_POINTS);
        let log = self.input.logarithmic() && self.from > 0.0 && self.to > 0.0;
        (0..n)
            .map(|i| {
                let fraction = i as f64 / (n - 1) as f64;
                if log {
                    (self.from.ln() + fraction * (self.to.ln() - self.from.ln())).exp()
                } else {
                    self.from + fraction * (self.to - self.from)
                }
            })
            .collect()
    }
}

/// `scenario` with the sweep's input at `value`, flown as `accuracy` says.
pub fn point_scenario(scenario: &Scenario, spec: &SweepSpec, value: f64) -> Scenario {
    let mut point = scenario.to_pin();
    spec.input.control().write(&mut point, value);
    if spec.accuracy == SweepAccuracy::Fast && spec.input != SweepInput::Field(Field::TimeStep) {
        point.integrator.method = Integrator::Dopri5;
        point.integrator.rtol = FAST_TOLERANCE;
        point.integrator.atol = FAST_TOLERANCE;
        // Dormand–Prince's time step is only its output interval: a sweep needs no samples
        // (the summary follows every step), and writing one every 0.1 s cost most of the time.
        point.integrator.dt_s = FAST_OUTPUT_INTERVAL_S;
    }
    point
}

/// The flight of one point.
pub fn fly_point(scenario: &Scenario, spec: &SweepSpec, value: f64) -> SweepPoint {
    let point = point_scenario(scenario, spec, value);
    let result = simulate_scenario_keeping(&point, Some(KEPT_SAMPLES))
        .map(|flight| flight.summary)
        .map_err(|error| error.to_string());
    SweepPoint { value, result }
}

/// Runs the sweep `spec` of `scenario`, one flight after another.
pub fn sweep(scenario: &Scenario, spec: &SweepSpec) -> Sweep {
    sweep_until(scenario, spec, || false)
}

/// The indices of `n` points, coarse first (the ends, the middle, the quarters, …), so that a
/// sweep cut short still spans its whole range.
fn coarse_first(n: usize) -> Vec<usize> {
    let mut order = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let mut stride = n.next_power_of_two();
    while stride >= 1 {
        for i in (0..n).step_by(stride).chain(std::iter::once(n - 1)) {
            if !seen[i] {
                seen[i] = true;
                order.push(i);
            }
        }
        stride /= 2;
    }
    order
}

/// As [`sweep`], but stops flying once `out_of_time` says so (asked before each point): the
/// page's bound on the work of one change. The points flown are coarse first and in value
/// order in the result.
pub fn sweep_until(
    scenario: &Scenario,
    spec: &SweepSpec,
    mut out_of_time: impl FnMut() -> bool,
) -> Sweep {
    let values = spec.values();
    // Each point in its value's slot, so that the flown ones come out in the values' order
    // without a sort (a sort of these points would be one more sorting algorithm's code).
    let mut slots: Vec<Option<SweepPoint>> = (0..values.len()).map(|_| None).collect();
    for i in coarse_first(values.len()) {
        if out_of_time() {
            break;
        }
        slots[i] = Some(fly_point(scenario, spec, values[i]));
    }
    Sweep { spec: *spec, points: slots.into_iter().flatten().collect() }
}

impl Sweep {
    /// The value at which `figure` is highest, and that figure (`None` if no point flew or
    /// the figure is absent everywhere).
    pub fn best(&self, figure: ComparedFigure) -> Option<(f64, f64)> {
        self.curve(figure).into_iter().max_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// The (value, figure) pairs of the points that flew and have the figure.
    pub fn curve(&self, figure: ComparedFigure) -> Vec<(f64, f64)> {
        self.points
            .iter()
            .filter_map(|p| Some((p.value, figure.of(p.result.as_ref().ok()?)?)))
            .collect()
    }
}

/// How far a sweep's way of flying is from the scenario's own flight at the current value:
/// the relative difference of `figure` (`None` if either does not fly or lacks it). The page
/// prints it beside the sweep: "points within 0.000 2 % of the full flight".
pub fn check(scenario: &Scenario, spec: &SweepSpec, figure: ComparedFigure) -> Option<f64> {
    let full = simulate_scenario_keeping(scenario, Some(KEPT_SAMPLES)).ok()?.summary;
    check_against(scenario, spec, figure, &full)
}

/// How far a sweep's way of flying is from the converged flight (Dormand–Prince at the
/// accuracy panel's reference tolerance) at the current value: the sweep points' own error,
/// not the scenario's method's.
pub fn check_converged(
    scenario: &Scenario,
    spec: &SweepSpec,
    figure: ComparedFigure,
) -> Option<f64> {
    let mut reference = scenario.to_pin();
    reference.integrator.method = Integrator::Dopri5;
    reference.integrator.rtol = crate::analysis::accuracy::REFERENCE_TOLERANCE;
    reference.integrator.atol = crate::analysis::accuracy::REFERENCE_TOLERANCE;
    reference.integrator.dt_s = FAST_OUTPUT_INTERVAL_S;
    let full = simulate_scenario_keeping(&reference, Some(KEPT_SAMPLES)).ok()?.summary;
    check_against(scenario, spec, figure, &full)
}

/// As [`check`], against `full`, the summary of the scenario's own flight when the caller
/// has it already (the page does: flying it again would double the cost of a fine step).
pub fn check_against(
    scenario: &Scenario,
    spec: &SweepSpec,
    figure: ComparedFigure,
    full: &Summary,
) -> Option<f64> {
    let value = spec.input.value(scenario)?;
    let swept = fly_point(scenario, spec, value).result.ok()?;
    let (a, b) = (figure.of(&swept)?, figure.of(full)?);
    Some(if b == 0.0 { (a - b).abs() } else { ((a - b) / b).abs() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sweep_of_the_tilt_finds_the_farthest_landing_near_45_degrees_in_vacuum() {
        // A short hard burn in vacuum (no drag), from no rail.
        let stage = crate::sim::Stage {
            dry_mass_kg: 1.0,
            motor: crate::sim::MotorSpec::Constant {
                thrust_n: 400.0,
                fuel_mass_kg: 0.1,
                burn_rate_kg_s: 0.4,
            },
            ignition_delay_s: 0.0,
        };
        let mut scenario = Scenario { stages: vec![stage], area_m2: 0.0, ..Scenario::default() };
        scenario.launch.azimuth_deg = 90.0;
        scenario.integrator.dt_s = 0.01;
        let input = SweepInput::RailTilt;
        assert_eq!(input.id(), "rail-tilt-from-vertical");
        let (from, to) = input.default_range_in(&scenario).unwrap();
        let spec = SweepSpec { input, from, to, points: 17, accuracy: SweepAccuracy::AsScenario };
        let swept = sweep(&scenario, &spec);
        let (best_deg, _) = swept.best(ComparedFigure::LandingDistance).unwrap();
        assert!((best_deg - 45.0).abs() <= 5.0, "the farthest tilt is {best_deg}°");
        // The current value (vertical) lands on the pad.
        assert_eq!(swept.curve(ComparedFigure::LandingDistance)[0], (0.0, 0.0));
        assert_eq!(SweepInput::WindSpeed.default_range(0.0), (0.0, 10.0));
    }
    #[test]
    fn a_sweep_of_the_ejection_delay_opens_slowest_nearest_apogee() {
        let scenario: Scenario =
            serde_json::from_str(include_str!("../../scenarios/estes-c6-parachute.json")).unwrap();
        let input = SweepInput::ParachuteOpening;
        assert_eq!(SweepInput::from_id(&input.id()), Some(input));
        assert_eq!(
            (input.id().as_str(), input.asked_figure()),
            ("parachute-opening", ComparedFigure::DeploymentSpeed)
        );
        assert_eq!(input.value(&scenario), Some(5.0), "the example's C6-5");
        // The C6's delays, 3 to 7 s: its apogee comes 6.48 s after burnout (see
        // `sim_ejection.rs`), so the delay nearest it opens slowest, and the speed falls to it.
        let spec =
            SweepSpec { input, from: 3.0, to: 7.0, points: 5, accuracy: SweepAccuracy::AsScenario };
        let curve = sweep(&scenario, &spec).curve(ComparedFigure::DeploymentSpeed);
        assert_eq!(curve.len(), 5, "{curve:?}");
        let slowest = curve.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        assert_eq!(slowest.0, 6.0, "{curve:?}");
        assert!(curve[..4].windows(2).all(|w| w[1].1 < w[0].1), "slower up to apogee: {curve:?}");
        assert!(curve[4].1 > curve[3].1, "faster again past apogee: {curve:?}");
        let without = Scenario { parachute: None, ..scenario };
        assert_eq!(input.value(&without), None, "no parachute, nothing to sweep");
    }

    use crate::sim::simulate_scenario;

    fn thrust_sweep(accuracy: SweepAccuracy) -> SweepSpec {
        SweepSpec {
            input: SweepInput::Field(Field::Thrust),
            from: 10_000.0,
            to: 30_000.0,
            points: 5,
            accuracy,
        }
    }

    #[test]
    fn points_are_single_simulations() {
        let scenario = Scenario::default();
        let spec = thrust_sweep(SweepAccuracy::AsScenario);
        let swept = sweep(&scenario, &spec);
        assert_eq!(swept.points.len(), 5);
        for point in &swept.points {
            let mut alone = scenario.clone();
            Field::Thrust.write(&mut alone, point.value);
            let summary = simulate_scenario(&alone).unwrap().summary;
            assert_eq!(point.result.as_ref().unwrap(), &summary, "at {} N", point.value);
        }
        let values: Vec<f64> = swept.points.iter().map(|p| p.value).collect();
        assert_eq!(values, [10_000.0, 15_000.0, 20_000.0, 25_000.0, 30_000.0]);
    }

    #[test]
    fn a_sweep_cut_short_spans_its_range_and_spans_stay_flyable() {
        let order = coarse_first(101);
        assert_eq!(&order[..3], &[0, 100, 64]);
        let mut sorted = order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..101).collect::<Vec<_>>());
        let scenario = Scenario::default();
        let spec = thrust_sweep(SweepAccuracy::Fast);
        let mut budget = 3;
        let cut = sweep_until(&scenario, &spec, || {
            budget -= 1;
            budget < 0
        });
        let values: Vec<f64> = cut.points.iter().map(|p| p.value).collect();
        assert_eq!(values, [10_000.0, 20_000.0, 30_000.0], "the ends and the middle first");
        let fuel = SweepInput::Field(Field::FuelMass).default_range_in(&scenario).unwrap();
        assert_eq!(fuel, (250.0, 750.0));
        let step = SweepInput::Field(Field::TimeStep);
        assert_eq!(step.default_range(2.0), (0.2, 10.0));
        assert_eq!(step.default_range(0.000_005), (0.000_001, 0.000_05));
    }

    #[test]
    fn the_best_value_is_the_highest_point() {
        let scenario = Scenario::default();
        let spec = SweepSpec {
            input: SweepInput::Field(Field::FuelMass),
            from: 100.0,
            to: 900.0,
            points: 41,
            accuracy: SweepAccuracy::Fast,
        };
        let swept = sweep(&scenario, &spec);
        let (best_fuel, best_apogee) = swept.best(ComparedFigure::Apogee).unwrap();
        let curve = swept.curve(ComparedFigure::Apogee);
        assert!(curve.iter().all(|p| p.1 <= best_apogee));
        // The liftoff mass is kept, so more fuel replaces structure: the last point is best.
        assert_eq!(best_fuel, 900.0);
        assert_eq!(best_apogee, curve.last().unwrap().1);
    }

    #[test]
    fn fast_points_are_close_to_the_scenarios_own_and_say_how_close() {
        let scenario = Scenario::default();
        let spec = thrust_sweep(SweepAccuracy::Fast);
        let error = check(&scenario, &spec, ComparedFigure::Apogee).unwrap();
        assert!(error < 1e-5, "{error}");
        let exact =
            check(&scenario, &thrust_sweep(SweepAccuracy::AsScenario), ComparedFigure::Apogee);
        assert_eq!(exact, Some(0.0));
        let converged = check_converged(&scenario, &spec, ComparedFigure::Apogee).unwrap();
        assert!(converged < 1e-5 && converged > 0.0, "{converged}");
    }

    #[test]
    fn refused_points_are_kept_with_their_reason_and_log_inputs_span_decades() {
        let scenario = Scenario::default();
        let spec = SweepSpec {
            input: SweepInput::Field(Field::TimeStep),
            from: 0.001,
            to: 10.0,
            points: 5,
            accuracy: SweepAccuracy::Fast,
        };
        let values = spec.values();
        assert!((values[1] - 0.01).abs() < 1e-15 && (values[4] - 10.0).abs() < 1e-12, "{values:?}");
        let swept = sweep(&scenario, &spec);
        assert!(swept.points.iter().any(|p| p.result.is_err()), "a 10 s step is refused");
        assert!(swept.points[0].result.is_ok());
        assert_eq!(SweepInput::from_id("time-step"), Some(SweepInput::Field(Field::TimeStep)));
        assert_eq!(SweepInput::from_id("parachute-diameter"), Some(SweepInput::ChuteDiameter));
        assert_eq!(SweepInput::Field(Field::FuelMass).default_range(500.0), (250.0, 750.0));
    }
}
