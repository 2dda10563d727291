//! Validation: every bad value is a [`ScenarioError`] naming the member to fix and what it
//! accepts, and no input, however extreme, makes the simulation panic or hang.

mod common;

use common::full_scenario;
use rocket_sim_core::drag::DragModel;
use rocket_sim_core::limits::{self, Range};
use rocket_sim_core::member::{
    DragMember, IntegratorMember, MotorMember, ParachuteMember, StageMember,
};
use rocket_sim_core::motor::MAX_CURVE_POINTS;
use rocket_sim_core::recovery::Deployment;
use rocket_sim_core::{
    simulate, simulate_scenario, Carried, EventKind, Flight, Inputs, Integrator, Member, MotorSpec,
    Outcome, Problem, Sample, Scenario, ScenarioError, GRAVITY_M_S2, MAX_STEPS,
};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// A rejected run of MAX_STEPS steps takes ~0.45 s in a debug build on the development
/// machine; 5 s is the brief's bound, room for slow CI machines.
const BUDGET_WALL_TIME: Duration = Duration::from_secs(5);

type Setter = fn(&mut Scenario, f64);

fn set_motor(scenario: &mut Scenario, stage: usize, member: MotorMember, value: f64) {
    if let MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } =
        &mut scenario.stages[stage].motor
    {
        *match member {
            MotorMember::Thrust => thrust_n,
            MotorMember::FuelMass => fuel_mass_kg,
            _ => burn_rate_kg_s,
        } = value;
    }
}

fn set_delay(scenario: &mut Scenario, value: f64) {
    if let Some(p) = scenario.parachute.as_mut() {
        p.deploy = Deployment::Apogee { delay_s: value };
    }
}

fn set_altitude(scenario: &mut Scenario, value: f64) {
    if let Some(p) = scenario.parachute.as_mut() {
        p.deploy = Deployment::Altitude { altitude_m: value };
    }
}

/// Every number member of [`full_scenario`] (and the deployment altitude), how to set it, and
/// the range it accepts.
fn number_members() -> Vec<(Member, Setter, Range)> {
    use IntegratorMember as I;
    use ParachuteMember as P;
    let motor = |stage, m| Member::Stage(stage, StageMember::Motor(m));
    vec![
        (
            Member::Stage(1, StageMember::DryMass),
            |s, v| s.stages[1].dry_mass_kg = v,
            limits::DRY_MASS,
        ),
        (
            Member::Stage(1, StageMember::IgnitionDelay),
            |s, v| s.stages[1].ignition_delay_s = v,
            limits::DELAY,
        ),
        (
            motor(0, MotorMember::Thrust),
            |s, v| set_motor(s, 0, MotorMember::Thrust, v),
            limits::THRUST,
        ),
        (
            motor(0, MotorMember::FuelMass),
            |s, v| set_motor(s, 0, MotorMember::FuelMass, v),
            limits::FUEL_MASS,
        ),
        (
            motor(0, MotorMember::BurnRate),
            |s, v| set_motor(s, 0, MotorMember::BurnRate, v),
            limits::BURN_RATE,
        ),
        (
            motor(1, MotorMember::Thrust),
            |s, v| set_motor(s, 1, MotorMember::Thrust, v),
            limits::THRUST,
        ),
        (Member::Area, |s, v| s.area_m2 = v, limits::AREA),
        (
            Member::Drag(DragMember::Cd),
            |s, v| s.drag = DragModel::Constant { cd: v },
            limits::DRAG_COEFFICIENT,
        ),
        (
            Member::Parachute(P::Cd),
            |s, v| s.parachute.as_mut().unwrap().cd = v,
            limits::DRAG_COEFFICIENT,
        ),
        (
            Member::Parachute(P::Diameter),
            |s, v| s.parachute.as_mut().unwrap().diameter_m = v,
            limits::CHUTE_DIAMETER,
        ),
        (Member::Parachute(P::DeployDelay), set_delay, limits::DELAY),
        (Member::Parachute(P::DeployAltitude), set_altitude, limits::DEPLOY_ALTITUDE),
        (Member::Integrator(I::TimeStep), |s, v| s.integrator.dt_s = v, limits::TIME_STEP),
        (Member::Integrator(I::RelativeTolerance), |s, v| s.integrator.rtol = v, limits::TOLERANCE),
        (Member::Integrator(I::AbsoluteTolerance), |s, v| s.integrator.atol = v, limits::TOLERANCE),
    ]
}

/// The validation error of `scenario`; panics if it is valid.
#[track_caller]
fn refused(scenario: &Scenario, what: &str) -> ScenarioError {
    match scenario.validate() {
        Ok(()) => panic!("{what}: accepted"),
        Err(error) => error,
    }
}

#[test]
fn every_number_member_refuses_values_out_of_its_range_naming_itself() {
    assert!(full_scenario().validate().is_ok());
    for (member, set, range) in number_members() {
        let beyond = [range.min - 1.0, range.max * 2.0, -1e-300, f64::MAX, f64::MIN];
        let odd = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        for value in beyond.into_iter().filter(|&v| !range.contains(v)).chain(odd) {
            let what = format!("{member} = {value}");
            let mut scenario = full_scenario();
            set(&mut scenario, value);
            let error = refused(&scenario, &what);
            assert_eq!(error.member, member, "{what}: {error}");
            let Problem::OutOfRange { value: reported, range: told } = error.problem else {
                panic!("{what}: {error}");
            };
            assert_eq!((reported.to_bits(), told), (value.to_bits(), range), "{what}");
            assert!(error.to_string().starts_with(&format!("{member}: must be ")), "{error}");
        }
        let mut at_ends = full_scenario();
        set(&mut at_ends, range.max);
        assert_eq!(at_ends.validate().map_err(|e| e.member).err().filter(|m| *m == member), None);
    }
}

#[test]
fn ranges_are_checked_before_relations_between_members() {
    // Thrust 1e300 must not be blamed on the time step, nor fuel 1e300 on the step budget.
    let mut scenario = full_scenario();
    set_motor(&mut scenario, 0, MotorMember::FuelMass, 1e300);
    let error = refused(&scenario, "fuel 1e300");
    assert_eq!(error.member, Member::Stage(0, StageMember::Motor(MotorMember::FuelMass)));
    let mut scenario = full_scenario();
    scenario.parachute.as_mut().unwrap().cd = 1e300;
    assert_eq!(refused(&scenario, "chute cd").member, Member::Parachute(ParachuteMember::Cd));
}

#[test]
fn rejects_fuel_not_less_than_initial_mass_naming_both() {
    for fuel_kg in [1000.0, 1_000.000_001, 5000.0] {
        let inputs = Inputs { fuel_mass_kg: fuel_kg, ..Inputs::default() };
        let error = simulate(&inputs).unwrap_err();
        assert_eq!(error.member, Member::Stage(0, StageMember::DryMass), "fuel {fuel_kg}");
        let Problem::CarriesTooMuch { carried_kg, carried, .. } = error.problem else {
            panic!("fuel {fuel_kg}: {error}");
        };
        assert_eq!((carried_kg, carried), (fuel_kg, Carried::Fuel));
        let message = error.problem.to_string();
        assert!(message.contains("liftoff mass, 1 000 kg"), "{message}");
    }
    let expected = "stages[0].dry_mass_kg: leaves -4 000 kg for the rocket's structure: its \
                    liftoff mass, 1 000 kg, must be at least 0.0001 kg more than the 5 000 kg \
                    of fuel it includes";
    let five_tonnes = Inputs { fuel_mass_kg: 5000.0, ..Inputs::default() };
    assert_eq!(simulate(&five_tonnes).unwrap_err().to_string(), expected);
    // No fuel and no mass at all: a plain range.
    let empty = Inputs { initial_mass_kg: 0.0, fuel_mass_kg: 0.0, ..Inputs::default() };
    let error = simulate(&empty).unwrap_err();
    assert!(matches!(error.problem, Problem::OutOfRange { .. }), "{error}");
}

#[test]
fn the_first_stage_carries_its_motor_and_the_upper_stages() {
    let mut scenario = full_scenario();
    scenario.stages[0].motor = MotorSpec::Builtin { name: "C6".into() };
    scenario.stages[0].dry_mass_kg = -400.0;
    let error = refused(&scenario, "dry -400");
    let Problem::CarriesTooMuch { carried, carried_kg, .. } = error.problem else {
        panic!("{error}");
    };
    assert_eq!(carried, Carried::MotorAndStages);
    assert!((carried_kg - (0.0231 + 150.0)).abs() < 1e-3, "{carried_kg}");
}

#[test]
fn rejects_zero_burn_rate_with_fuel() {
    let inputs = Inputs { burn_rate_kg_s: 0.0, ..Inputs::default() };
    let error = simulate(&inputs).unwrap_err();
    let member = Member::Stage(0, StageMember::Motor(MotorMember::BurnRate));
    assert_eq!(error, Problem::NoBurnRate.at(member));
    // Without fuel a zero burn rate is fine: nothing burns and nothing flies.
    let no_fuel = Inputs { fuel_mass_kg: 0.0, ..inputs };
    let flight = simulate(&no_fuel).expect("no fuel, no burn rate: valid");
    assert_eq!(flight.outcome, Outcome::NoFuel);
    assert!(flight.outcome.to_string().to_lowercase().contains("does not lift off"));
    assert_eq!(flight.samples.len(), 1);
}

#[test]
fn rejects_structural_mistakes_naming_the_member() {
    let mut scenario = full_scenario();
    for delay_s in [1.0, 1e-300] {
        scenario.stages[0].ignition_delay_s = delay_s;
        let error = refused(&scenario, "first delay");
        let first_delay = Member::Stage(0, StageMember::IgnitionDelay);
        assert_eq!(error, Problem::FirstStageDelay { delay_s }.at(first_delay));
        let message = error.to_string();
        assert!(
            message.contains(&format!("not {} s", rocket_sim_core::format_number(delay_s))),
            "{message}"
        );
    }
    let mut scenario = full_scenario();
    scenario.stages.clear();
    assert_eq!(refused(&scenario, "no stage"), Problem::StageCount { found: 0 }.at(Member::Stages));
    let mut scenario = full_scenario();
    scenario.stages[1].motor = MotorSpec::Builtin { name: "Z9".into() };
    let error = refused(&scenario, "unknown motor");
    assert_eq!(error.member, Member::Stage(1, StageMember::Motor(MotorMember::Name)));
    assert!(error.to_string().contains("the built-in motors are B6-0, C6, F50T, H242T, M1670-BS"));
    let mut scenario = full_scenario();
    scenario.drag = DragModel::MachTable { points: vec![(0.0, 0.3), (1.0, 9.0)] };
    let error = refused(&scenario, "table point");
    assert_eq!(error.member, Member::Drag(DragMember::Point(1)));
    scenario.drag = DragModel::MachTable { points: vec![(0.5, 0.3), (0.5, 0.4)] };
    let error = refused(&scenario, "table order");
    assert_eq!(
        error,
        Problem::NotIncreasing { mach: 0.5, previous: 0.5 }.at(Member::Drag(DragMember::Point(1)))
    );
    scenario.drag = DragModel::MachTable { points: vec![] };
    assert_eq!(
        refused(&scenario, "empty table"),
        Problem::EmptyTable.at(Member::Drag(DragMember::Points))
    );
}

#[test]
fn rejects_time_step_needing_more_than_max_steps_in_bounded_time() {
    // The report's ~292 s flight at dt = 5e-5 s needs ~5.8 million steps; at the smallest
    // accepted step, 1e-6 s, 290 million. Both stop after MAX_STEPS steps, at t = MAX_STEPS · dt.
    for dt_s in [5e-5, 1e-6] {
        let inputs = Inputs { dt_s, ..Inputs::default() };
        let started = Instant::now();
        let error = simulate(&inputs).unwrap_err();
        let elapsed = started.elapsed();
        let what = format!("dt {dt_s:e} s");
        assert_eq!(error.member, Member::Integrator(IntegratorMember::TimeStep), "{what}");
        let Problem::TooManySteps { dt_s: reported, stopped_at_s, steps } = error.problem else {
            panic!("{what}: {error:?}");
        };
        assert_eq!((reported, steps), (dt_s, MAX_STEPS));
        // Within a step of the budget: the first sample, at t = 0, counts among the samples.
        let budget_s = MAX_STEPS as f64 * dt_s;
        common::assert_close(stopped_at_s, budget_s, common::Tol::Abs(1.5 * dt_s), "stopped at");
        assert!(elapsed < BUDGET_WALL_TIME, "{what}: took {elapsed:?}");
    }
    // Just inside the budget: the report's flight at dt = 0.001 s is ~292 000 steps.
    assert!(simulate(&Inputs { dt_s: 0.001, ..Inputs::default() }).is_ok());
}

#[test]
fn rejects_unstable_euler_step_instead_of_oscillating() {
    // Terminal speed √(m g/k) = 0.92 m/s: Euler is stable in the descent only for
    // dt < v_t/g = 0.094 s. At dt = 0.1 s the velocity flips sign from step to step. RK4 at
    // the same step returns Diverged; Euler must either do so or fly a physical flight (one
    // apogee). At dt = 0.01 s it does (one apogee, 5.27 m, 7.5 s flight; at 0.1 s: 1.64 m, 3.6 s).
    let inputs = Inputs {
        initial_mass_kg: 0.05,
        fuel_mass_kg: 0.01,
        thrust_n: 5.0,
        burn_rate_kg_s: 0.006,
        drag_coefficient: 1.5,
        area_m2: 0.5,
        dt_s: 0.1,
        integrator: Integrator::Euler,
    };
    let resolved = simulate(&Inputs { dt_s: 0.01, ..inputs }).expect("resolved step");
    assert_eq!(apogee_count(&resolved), 1);
    match simulate(&inputs) {
        Err(error) => {
            assert_eq!(error.member, Member::Integrator(IntegratorMember::TimeStep), "{error}")
        }
        Ok(flight) => assert_eq!(apogee_count(&flight), 1, "{}", flight.outcome),
    }
}

#[test]
fn rejects_too_many_steps_with_advice_that_helps() {
    // A stiff flight within the page's ranges: a 0.05 kg rocket with a 10 m² area (terminal
    // speed 0.09 m/s) under 1e6 N. The adaptive steps are set by stability, ~0.01 s, whatever
    // dt is.
    let inputs = Inputs {
        initial_mass_kg: 0.05,
        fuel_mass_kg: 0.04,
        thrust_n: 1e6,
        burn_rate_kg_s: 0.01,
        drag_coefficient: 2.0,
        area_m2: 10.0,
        dt_s: 0.1,
        integrator: Integrator::Dopri5,
    };
    // Whatever the outcome, the advice must not be to enlarge dt (it does not help), and the
    // same inputs with a 100× larger dt must end the same way.
    let outcome = simulate(&inputs);
    if let Err(error) = &outcome {
        assert!(!error.to_string().contains("larger time step"), "{error}");
        let tolerance = Member::Integrator(IntegratorMember::RelativeTolerance);
        assert_eq!(error.member, tolerance, "{error}");
    }
    let larger = simulate(&Inputs { dt_s: 100.0 * inputs.dt_s, ..inputs });
    assert_eq!(outcome.is_ok(), larger.is_ok(), "{:?} vs {:?}", outcome.err(), larger.err());
}

#[test]
fn rejects_overflowing_drag_up_front() {
    // The report rocket with Cd 1e200 at Euler once returned an infinite drag sample; the
    // drag coefficient's range now refuses it before any step.
    let inputs =
        Inputs { drag_coefficient: 1e200, integrator: Integrator::Euler, ..Inputs::default() };
    let error = simulate(&inputs).unwrap_err();
    assert_eq!(error.member, Member::Drag(DragMember::Cd), "{error}");
    let scenario = Scenario::from(&inputs);
    assert_eq!(simulate_scenario(&scenario).unwrap_err(), error);
}

fn apogee_count(flight: &Flight) -> usize {
    flight.events.iter().filter(|e| e.kind == EventKind::Apogee).count()
}

/// xorshift64 (Marsaglia 2003): deterministic and dependency-free.
struct XorShift(u64);

impl XorShift {
    fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn log_uniform(&mut self, low: f64, high: f64) -> f64 {
        (low.ln() + self.unit() * (high / low).ln()).exp()
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[(self.next_u64() % items.len() as u64) as usize]
    }
}

/// Extreme but valid values; each field draws one of them 10 % of the time.
const EXTREMES: [f64; 10] =
    [0.0, 1e-300, f64::MIN_POSITIVE, 1e-12, 1e-3, 1.0, 9.81, 1e3, 1e12, 1e300];
/// Invalid values and −0, 3 % of the time: the sweep covers the error paths too.
const ODD: [f64; 5] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0, -0.0];
/// Most sweep cases get a dt of at least (estimated flight time) / STEP_CAP so that the sweep
/// stays fast in debug; every thousandth case keeps a tiny dt and runs into MAX_STEPS.
const STEP_CAP: f64 = 20_000.0;
const SWEEP_CASES: usize = 2000;
/// Relative round-off allowed on masses: the mass is (m0 − fuel) + fuel left, which can differ
/// from m0 by an ulp at t = 0 (seen), and an integrated mass would carry up to MAX_STEPS
/// roundings (seen in an earlier version: 1 ulp below dry mass for a 1e12 kg rocket).
const MASS_ROUND_OFF: f64 = 1e-9;

fn sweep_value(rng: &mut XorShift, low: f64, high: f64) -> f64 {
    match rng.unit() {
        u if u < 0.10 => rng.pick(&EXTREMES),
        u if u < 0.13 => rng.pick(&ODD),
        _ => rng.log_uniform(low, high),
    }
}

/// A generous estimate of the flight's duration, s: burn, rise at the vacuum Δv, fall from the
/// vacuum height in vacuum or at the dry rocket's terminal speed. NaN for invalid inputs.
fn duration_estimate_s(inputs: &Inputs) -> f64 {
    let g = GRAVITY_M_S2;
    let dry_kg = inputs.dry_mass_kg();
    let burn_s = inputs.fuel_mass_kg / inputs.burn_rate_kg_s;
    let dv = inputs.thrust_n / inputs.burn_rate_kg_s * (inputs.initial_mass_kg / dry_kg).ln();
    let height_m = dv * burn_s + dv * dv / (2.0 * g);
    let k = common::drag_factor_kg_m(inputs);
    let drag_fall_s = if k > 0.0 { height_m / common::terminal_speed_m_s(dry_kg, k) } else { 0.0 };
    burn_s + dv / g + (2.0 * height_m / g).sqrt() + drag_fall_s
}

/// Steps an explicit method needs to stay stable over the flight: duration × the largest
/// drag rate 2 k v / m (at the vacuum Δv or the terminal speed), over RK-type stability ~3.
fn stiff_steps_estimate(inputs: &Inputs) -> f64 {
    let dry_kg = inputs.dry_mass_kg();
    let k = common::drag_factor_kg_m(inputs);
    let dv = inputs.thrust_n / inputs.burn_rate_kg_s * (inputs.initial_mass_kg / dry_kg).ln();
    let speed_m_s = dv.max(0.0) + common::terminal_speed_m_s(dry_kg, k).min(f64::MAX);
    let rate_per_s = 2.0 * k * speed_m_s / dry_kg;
    let steps = duration_estimate_s(inputs) * rate_per_s / 3.0;
    if steps.is_nan() {
        f64::INFINITY
    } else {
        steps
    }
}

fn sweep_inputs(rng: &mut XorShift, case: usize) -> Inputs {
    let initial_mass_kg = sweep_value(rng, 0.01, 1e4);
    let fuel_mass_kg = match rng.unit() {
        u if u < 0.9 => initial_mass_kg * rng.unit(),
        _ => sweep_value(rng, 1e-3, 1e4),
    };
    let mut inputs = Inputs {
        initial_mass_kg,
        fuel_mass_kg,
        thrust_n: sweep_value(rng, 1.0, 1e6),
        burn_rate_kg_s: sweep_value(rng, 1e-4, 1e3),
        drag_coefficient: sweep_value(rng, 1e-3, 2.0),
        area_m2: sweep_value(rng, 1e-5, 10.0),
        dt_s: sweep_value(rng, 1e-3, 1.0),
        integrator: rng.pick(&Integrator::ALL),
    };
    if inputs.integrator == Integrator::Dopri5 && stiff_steps_estimate(&inputs) > STEP_CAP {
        // The adaptive method's work is set by its tolerances and the problem's stiffness, not
        // by dt (its output interval): a stiff case runs to MAX_STEPS, ~4 s each in debug.
        // Those are checked at RK4 instead, whose work dt bounds.
        inputs.integrator = Integrator::Rk4;
    }
    if case % 1000 == 999 {
        // The smallest accepted step: the flight runs into MAX_STEPS.
        inputs.dt_s = limits::TIME_STEP.min;
    } else if inputs.dt_s > 0.0 {
        let floor_s = duration_estimate_s(&inputs) / STEP_CAP;
        if floor_s > inputs.dt_s {
            inputs.dt_s = if floor_s.is_finite() { floor_s } else { f64::MAX };
        }
    }
    inputs
}

/// What the sweep found, each entry naming the case and its inputs.
#[derive(Default)]
struct SweepReport {
    panics: Vec<String>,
    /// Errors that blame a member the report's inputs do not set.
    foreign_members: Vec<String>,
    /// Ok flights whose state is not finite or not physical ([`state_problem`]).
    bad_states: Vec<String>,
    /// Ok flights with a non-finite force or acceleration in some sample.
    non_finite_forces: Vec<String>,
    elapsed: Duration,
}

/// The sweep runs once; the tests below read different parts of its report.
fn sweep_report() -> &'static SweepReport {
    static REPORT: OnceLock<SweepReport> = OnceLock::new();
    REPORT.get_or_init(|| {
        let started = Instant::now();
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
        let mut report = SweepReport::default();
        for case in 0..SWEEP_CASES {
            let inputs = sweep_inputs(&mut rng, case);
            let name = |why: &str| format!("case {case}: {why}: {inputs:?}");
            match catch_unwind(AssertUnwindSafe(|| simulate(&inputs))) {
                Err(_) => report.panics.push(name("panicked")),
                Ok(Err(error)) => {
                    if !is_report_member(error.member) {
                        report.foreign_members.push(name(&error.to_string()));
                    }
                }
                Ok(Ok(flight)) => {
                    if let Some(why) = state_problem(&inputs, &flight) {
                        report.bad_states.push(name(&why));
                    }
                    let finite = |s: &&Sample| s.values().iter().all(|v| v.is_finite());
                    if let Some(s) = flight.samples.iter().find(|s| !finite(s)) {
                        report.non_finite_forces.push(name(&format!("{s:?}")));
                    }
                }
            }
        }
        report.elapsed = started.elapsed();
        report
    })
}

/// Whether the state of every sample is finite and physical: time from 0 and never back,
/// altitude not below the pad, mass between dry and initial (up to round-off).
fn state_problem(inputs: &Inputs, flight: &Flight) -> Option<String> {
    let Some(first) = flight.samples.first() else { return Some("no samples".into()) };
    let slack_kg = MASS_ROUND_OFF * inputs.initial_mass_kg;
    let initial_mass = (first.mass_kg - inputs.initial_mass_kg).abs() <= slack_kg;
    if first.t_s != 0.0 || first.altitude_m != 0.0 || !initial_mass {
        return Some(format!("first sample {first:?}"));
    }
    if let Some(pair) = flight.samples.windows(2).find(|p| p[1].t_s < p[0].t_s) {
        return Some(format!("time goes back: {:?} then {:?}", pair[0], pair[1]));
    }
    let (low_kg, high_kg) = (inputs.dry_mass_kg() - slack_kg, inputs.initial_mass_kg + slack_kg);
    flight.samples.iter().find_map(|s| {
        let state = [s.t_s, s.altitude_m, s.velocity_m_s, s.mass_kg];
        let physical = state.iter().all(|v| v.is_finite())
            && s.altitude_m >= 0.0
            && (low_kg..=high_kg).contains(&s.mass_kg);
        (!physical).then(|| format!("sample {s:?}"))
    })
}

/// Whether the report's seven inputs set `member`.
fn is_report_member(member: Member) -> bool {
    use MotorMember::{BurnRate, FuelMass, Thrust};
    matches!(
        member,
        Member::Stage(0, StageMember::DryMass | StageMember::Motor(Thrust | FuelMass | BurnRate))
            | Member::Drag(DragMember::Cd)
            | Member::Area
            | Member::Integrator(IntegratorMember::TimeStep | IntegratorMember::RelativeTolerance)
    )
}

#[track_caller]
fn assert_none_found(found: &[String], what: &str) {
    assert!(found.is_empty(), "{} {what}, first: {:#?}", found.len(), &found[..found.len().min(5)]);
}

#[test]
fn sweep_never_panics_and_states_stay_physical() {
    let report = sweep_report();
    assert_none_found(&report.panics, "panics");
    assert_none_found(&report.foreign_members, "errors blaming a member the inputs do not set");
    assert_none_found(&report.bad_states, "flights with an unphysical state");
    // Every case is bounded; in debug the sweep takes ~7 s (the cases that run into MAX_STEPS,
    // ~0.45 s each, most of it).
    assert!(report.elapsed < Duration::from_secs(60), "sweep took {:?}", report.elapsed);
}

#[test]
fn sweep_ok_flights_have_only_finite_samples() {
    assert_none_found(&sweep_report().non_finite_forces, "flights with non-finite samples");
}

/// An `.eng` text of one motor with `points` time-thrust points over 2 s.
fn long_curve(points: usize) -> String {
    let mut text = String::from("X9 98 700 P 3.1 5.2 Test\n");
    for i in 1..=points {
        let t_s = 2.0 * i as f64 / points as f64;
        let f_n = if i == points { 0.0 } else { 1500.0 + (i % 37) as f64 };
        text.push_str(&format!("{t_s:.9} {f_n}\n"));
    }
    text
}

fn eng_rocket(file_text: String) -> Scenario {
    let mut scenario = Scenario::default();
    scenario.stages[0].dry_mass_kg = 9.0;
    scenario.stages[0].motor = MotorSpec::Eng { file_text, motor: None };
    scenario.area_m2 = 0.0075;
    scenario
}

#[test]
fn bounded_work_a_huge_thrust_curve_is_refused_at_once() {
    // 300 000 points took 50 s to fly: the scan for the next knot started from the first.
    // Refused before flying, it takes about 0.3 s in a debug build, and took 1.05 s while the
    // other tests and a second build shared the two cores: the wall-time budget still tells
    // the two apart by a factor of ten.
    let started = Instant::now();
    let error = simulate_scenario(&eng_rocket(long_curve(300_000))).unwrap_err();
    let elapsed = started.elapsed();
    assert_eq!(error.member, Member::Stage(0, StageMember::Motor(MotorMember::FileText)));
    assert!(error.to_string().contains("more than 10 000 time-thrust points"), "{error}");
    assert!(elapsed < BUDGET_WALL_TIME, "took {elapsed:?}");
}

#[test]
fn bounded_work_the_longest_accepted_thrust_curve_flies_within_the_budget() {
    let started = Instant::now();
    let flight = simulate_scenario(&eng_rocket(long_curve(MAX_CURVE_POINTS))).expect("flies");
    let elapsed = started.elapsed();
    assert_eq!(flight.outcome, Outcome::Landed);
    assert!(elapsed < BUDGET_WALL_TIME, "took {elapsed:?} (a debug build)");
}

/// One long step of the descent that both fills the adaptive method's output limit
/// (1 000 001 samples) and reaches the ground must not return a flight with a gap before
/// landing: over the limit is a refusal, never a silent cut.
#[test]
fn rejects_an_output_spacing_that_needs_more_samples_than_the_limit() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/transonic-h242.json");
    let text = std::fs::read_to_string(path).expect("example file");
    let mut scenario = Scenario::from_json(&text).expect("parses");
    // Samples are the output every dt plus a fixed number more (step ends, events), whatever
    // dt is: from one flight, the spacing at which the limit is passed in the last step.
    let flight = simulate_scenario(&scenario).expect("flies");
    let landing_s = flight.samples.last().unwrap().t_s;
    let outputs = (landing_s / scenario.integrator.dt_s).floor();
    let others = flight.samples.len() as f64 - outputs;
    let filled_in_the_last_step = landing_s / (MAX_STEPS as f64 - others + 0.5);
    // Around that spacing the flight either fits (then whole, without a gap) or is refused.
    let mut refused = 0;
    for k in [-2.0, -1.0, 0.0, 1.0, 2.0, 5.0] {
        let dt_s = filled_in_the_last_step * (1.0 - k * 2e-7);
        scenario.integrator.dt_s = dt_s;
        match simulate_scenario(&scenario) {
            Ok(flight) => {
                assert!(
                    flight.samples.len() <= MAX_STEPS,
                    "dt {dt_s}: {} samples",
                    flight.samples.len()
                );
                let gap =
                    flight.samples.windows(2).map(|w| w[1].t_s - w[0].t_s).fold(0.0, f64::max);
                assert!(gap <= dt_s * (1.0 + 1e-6), "dt {dt_s}: a gap of {gap} s");
            }
            Err(error) => {
                assert!(
                    matches!(error.problem, Problem::TooManySteps { .. }),
                    "dt {dt_s}: {error}"
                );
                assert_eq!(error.member, Member::Integrator(IntegratorMember::TimeStep));
                refused += 1;
            }
        }
    }
    assert!(refused > 0, "no spacing passed the limit: the test does not reach its case");
}

#[test]
fn a_cd_mach_point_says_which_number_is_wrong() {
    let mut scenario = full_scenario();
    scenario.drag = DragModel::MachTable { points: vec![(0.0, 0.3), (1.2, 9.0), (2.0, 0.4)] };
    let error = refused(&scenario, "cd");
    assert_eq!(
        error.to_string(),
        "drag.points[1]: its Cd must be between 0 and 5, not 9 (at Mach 1.2)"
    );
    scenario.drag = DragModel::MachTable { points: vec![(0.0, 0.3), (-1e-300, 0.4)] };
    let error = refused(&scenario, "mach");
    assert_eq!(
        error.to_string(),
        "drag.points[1]: its Mach number must be between 0 and 50, not -1e-300"
    );
}

/// Found by the property test: RK4 at dt = 1 s on a 2 kg rocket with 0.64 m² of drag area (a
/// drag time constant of a tenth of a second) "landed" at 5.7e23 m/s without ever turning
/// over. Such a flight is refused, naming the time step, the drag's time constant and a step
/// that is stable, and that step flies.
#[test]
fn refuses_an_unstable_step_and_names_one_that_flies() {
    let mut scenario = Scenario::default();
    scenario.stages[0].dry_mass_kg = 1.0;
    scenario.stages[0].motor =
        MotorSpec::Constant { thrust_n: 209.968991837094, fuel_mass_kg: 1.0, burn_rate_kg_s: 1.0 };
    scenario.area_m2 = 0.6374286472781228;
    scenario.drag = DragModel::Constant { cd: 0.9880667226395963 };
    scenario.atmosphere = rocket_sim_core::atmosphere::AtmosphereModel::Us1976;
    for method in [Integrator::Rk4, Integrator::Euler] {
        scenario.integrator.method = method;
        scenario.integrator.dt_s = 1.0;
        let error = simulate_scenario(&scenario).unwrap_err();
        assert_eq!(error.member, Member::Integrator(IntegratorMember::TimeStep), "{error}");
        let Problem::Unstable { largest_step_s, drag_time_s, .. } = error.problem else {
            panic!("{method:?}: {error}");
        };
        let text = error.to_string();
        assert!(
            text.starts_with(
                "integrator.dt_s: the time step 1 s is too large for this rocket: at t = "
            ),
            "{text}"
        );
        assert!(text.ends_with(", or Dormand–Prince"), "{text}");
        assert!((0.05..0.5).contains(&drag_time_s), "{method:?}: {drag_time_s} s");
        scenario.integrator.dt_s = largest_step_s;
        let flight = simulate_scenario(&scenario)
            .unwrap_or_else(|e| panic!("{method:?} at the suggested {largest_step_s} s: {e}"));
        assert_eq!(apogee_count(&flight), 1);
    }
}

/// The stiffest rocket within the ranges: 0.1 g with 3 N of thrust and 1 m² of area at
/// dt = 1 s. Without the stability check it would be reported as a flight to 3.4e27 m; the
/// refusal names drag's microsecond time constant.
#[test]
fn refuses_a_step_a_million_times_too_large() {
    let mut scenario = Scenario::default();
    scenario.stages[0].dry_mass_kg = 1e-4;
    scenario.stages[0].motor =
        MotorSpec::Constant { thrust_n: 3.0, fuel_mass_kg: 1e-5, burn_rate_kg_s: 1e-5 };
    scenario.area_m2 = 1.0;
    scenario.atmosphere = rocket_sim_core::atmosphere::AtmosphereModel::Us1976;
    scenario.integrator.dt_s = 1.0;
    let error = simulate_scenario(&scenario).unwrap_err();
    let Problem::Unstable { drag_time_s, .. } = error.problem else { panic!("{error}") };
    assert!(drag_time_s < 1e-4, "{error}");
    // The message docs/scenario-format.md and docs/architecture.md quote.
    assert_eq!(
        error.to_string(),
        "integrator.dt_s: the time step 1 s is too large for this rocket: at t = 1 s drag \
         changes its speed in about 82 µs; use a step below 115 µs, or Dormand–Prince"
    );
}

/// A late ignition's fuel can round below 0 (burn rate 6.3e7 kg/s, dry mass 1.4e-7 kg: mass
/// −5e-7 kg, acceleration −3e11 m/s²). Both values are outside their ranges, named; within them, the fuel left never goes below 0 (unit test in vehicle.rs) and
/// no sample's mass is below the dry mass (the property test).
#[test]
fn regress_the_negative_mass_scenario_is_refused_by_its_members_ranges() {
    let mut scenario = full_scenario();
    set_motor(&mut scenario, 1, MotorMember::BurnRate, 6.3e7);
    let error = refused(&scenario, "burn rate");
    assert_eq!(error.member, Member::Stage(1, StageMember::Motor(MotorMember::BurnRate)));
    let mut scenario = full_scenario();
    scenario.stages[1].dry_mass_kg = 1.4e-7;
    let error = refused(&scenario, "dry mass");
    assert_eq!(error.member, Member::Stage(1, StageMember::DryMass));
}

#[test]
fn an_eng_file_without_the_named_motor_says_which_it_has() {
    let mut scenario = full_scenario();
    let file_text = "A1 18 70 0 0.01 0.02 X\n0.1 5\n0.5 0\nB2 18 70 0 0.01 0.02 X\n0.1 9\n0.9 0\n";
    scenario.stages[1].motor =
        MotorSpec::Eng { file_text: file_text.into(), motor: Some("C3".into()) };
    let error = refused(&scenario, "motor name");
    assert_eq!(
        error.to_string(),
        "stages[1].motor.motor: the file has no motor called \u{201c}C3\u{201d}; it has A1, B2"
    );
}

/// The reference rocket of physics.md §7 with `edit` made to its shape.
fn shaped(edit: fn(&mut rocket_sim_core::shape::RocketShape)) -> Scenario {
    let mut scenario = common::scenarios::reference_rocket(0.0);
    edit(scenario.rocket.as_mut().unwrap());
    scenario
}

#[test]
fn every_member_of_the_shape_refuses_nonsense_naming_itself() {
    use rocket_sim_core::member::RocketMember as R;
    use rocket_sim_core::shape::RocketShape;
    type Edit = fn(&mut RocketShape, f64);
    let members: [(R, Edit); 11] = [
        (R::Length, |s, v| s.length_m = v),
        (R::NoseLength, |s, v| s.nose.length_m = v),
        (R::RootChord, |s, v| s.fins.root_chord_m = v),
        (R::TipChord, |s, v| s.fins.tip_chord_m = v),
        (R::Span, |s, v| s.fins.span_m = v),
        (R::Sweep, |s, v| s.fins.sweep_m = v),
        (R::FinPosition, |s, v| s.fins.position_m = v),
        (R::Cg, |s, v| s.cg_m = v),
        (R::CgBurnout, |s, v| s.cg_burnout_m = v),
        (R::Inertia, |s, v| s.inertia_kg_m2 = Some(v)),
        (R::InertiaBurnout, |s, v| s.inertia_burnout_kg_m2 = Some(v)),
    ];
    for (member, edit) in members {
        for value in [f64::NAN, -0.1, 1e12] {
            let mut scenario = common::scenarios::reference_rocket(0.0);
            edit(scenario.rocket.as_mut().unwrap(), value);
            let error = refused(&scenario, &format!("{member} = {value}"));
            assert_eq!(error.member, Member::Rocket(member), "{error}");
            assert!(matches!(error.problem, Problem::OutOfRange { .. }), "{error}");
        }
    }
    // Zero is no inertia, no span, no root: refused; a tip chord or a sweep of 0 is a shape.
    for (member, edit) in
        members.iter().filter(|(m, _)| matches!(m, R::Inertia | R::Span | R::RootChord))
    {
        let mut scenario = common::scenarios::reference_rocket(0.0);
        edit(scenario.rocket.as_mut().unwrap(), 0.0);
        assert_eq!(refused(&scenario, "zero").member, Member::Rocket(*member));
    }
}

#[test]
fn the_shapes_relations_are_refused_naming_the_member_to_change() {
    use rocket_sim_core::member::RocketMember as R;
    let cases: [(&str, Scenario, Member, &str); 8] = [
        ("two fins", shaped(|s| s.fins.count = 2), Member::Rocket(R::FinCount), "3 to 8 fins"),
        ("nine fins", shaped(|s| s.fins.count = 9), Member::Rocket(R::FinCount), "not 9"),
        (
            "a nose past the end",
            shaped(|s| s.nose.length_m = 2.5),
            Member::Rocket(R::NoseLength),
            "less than the rocket's length",
        ),
        (
            "fins on the nose",
            shaped(|s| s.fins.position_m = 0.5),
            Member::Rocket(R::FinPosition),
            "behind the nose",
        ),
        (
            "fins past the end",
            shaped(|s| s.fins.root_chord_m = 0.5),
            Member::Rocket(R::FinPosition),
            "past the rocket's end at 2.5 m",
        ),
        (
            "CG behind the body",
            shaped(|s| s.cg_m = 2.6),
            Member::Rocket(R::Cg),
            "within the rocket",
        ),
        (
            "CG at the tip",
            shaped(|s| s.cg_burnout_m = 0.0),
            Member::Rocket(R::CgBurnout),
            "within the rocket",
        ),
        (
            "no cross-section",
            Scenario { area_m2: 0.0, ..shaped(|_| {}) },
            Member::Area,
            "more than 0 m²",
        ),
    ];
    for (what, scenario, member, says) in cases {
        let error = refused(&scenario, what);
        assert_eq!(error.member, member, "{what}: {error}");
        assert!(error.to_string().contains(says), "{what}: {error}");
    }
    let mut two_stages = shaped(|_| {});
    two_stages.stages.push(two_stages.stages[0].clone());
    two_stages.stages[1].ignition_delay_s = 1.0;
    assert_eq!(refused(&two_stages, "two stages").member, Member::Stages);
    // Without fins, where they would be does not matter: a bare body (it tumbles) flies.
    assert!(shaped(|s| (s.fins.count, s.fins.position_m) = (0, 0.1)).validate().is_ok());
}
