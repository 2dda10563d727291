//! The report's own program beside the model: for a rocket the report could describe, what
//! its Euler loop computes ([`crate::sim::report_algorithm`]) and what differs, with numbers
//! and the reason ("impact speed 30 972 m/s against 283 m/s: the report's drag pulls downward
//! while falling").

use crate::sim::atmosphere::AtmosphereModel;
use crate::sim::drag::DragModel;
use crate::sim::gravity::GravityModel;
use crate::sim::report_algorithm::{report_algorithm, ReportRun};
use crate::sim::{format_number, Inputs, MotorSpec, Scenario, Summary, Units};
use crate::units::Dimension;

/// The report's seven inputs of `scenario`, if the report's program could fly it: one stage
/// with a constant motor, a constant drag coefficient, the constant air and gravity, no
/// parachute.
pub fn report_inputs(scenario: &Scenario) -> Option<Inputs> {
    let [stage] = scenario.stages.as_slice() else { return None };
    let MotorSpec::Constant { thrust_n, fuel_mass_kg, burn_rate_kg_s } = stage.motor else {
        return None;
    };
    let DragModel::Constant { cd } = scenario.drag else { return None };
    let report_models = scenario.atmosphere == AtmosphereModel::Constant
        && scenario.gravity == GravityModel::Constant
        && scenario.parachute.is_none();
    report_models.then(|| Inputs {
        initial_mass_kg: scenario.liftoff_mass_kg(),
        fuel_mass_kg,
        thrust_n,
        burn_rate_kg_s,
        drag_coefficient: cd,
        area_m2: scenario.area_m2,
        dt_s: scenario.integrator.dt_s,
        integrator: scenario.integrator.method,
    })
}

/// Why the report's program cannot fly `scenario`, in a sentence.
pub const NOT_THE_REPORTS_KIND: &str = "The report's program flew only a one-stage rocket with constant thrust, a constant drag coefficient, constant air and gravity and no parachute.";

/// What the report's program computes for `scenario`, if it could fly it.
pub fn report_run(scenario: &Scenario) -> Option<ReportRun> {
    report_inputs(scenario).map(|inputs| report_algorithm(&inputs))
}

/// What differs between the report's run and the model's flight of the same inputs, each
/// with both numbers and the reason, in `units`.
pub fn differences(inputs: &Inputs, run: &ReportRun, model: &Summary, units: Units) -> Vec<String> {
    let length = |m: f64| Dimension::Length.format(m, units);
    let speed = |v: f64| Dimension::Speed.format(v, units);
    let mut said = Vec::new();
    let first = run.samples.first();
    if first.is_some_and(|s| s.altitude_m < 0.0) && model.liftoff_time_s.is_none() {
        said.push(format!(
            "The report's rocket sinks {} into the ground in its first step, as its thrust is less than its weight; here it stays on the pad.",
            length(-first.map_or(0.0, |s| s.altitude_m))
        ));
        return said;
    }
    if let (Some(report), Some(ours)) = (run.impact_speed_m_s(), model.impact_speed_m_s) {
        said.push(format!(
            "Impact speed {} against {}: the report's drag pulls downward also while the rocket falls, so nothing slows the fall.",
            speed(report),
            speed(ours)
        ));
    }
    said.push(format!(
        "Apogee {} against {}: the report takes its highest sample of Euler steps of {} s as the apogee and does not locate the burnout, where this model locates both within the step.",
        length(run.apogee_m()),
        length(model.apogee_m),
        format_number(inputs.dt_s)
    ));
    if let Some(ours) = model.flight_time_s {
        said.push(format!(
            "Flight time {} s against {} s: the faster fall ends sooner, and the report's clock runs one step behind its state.",
            format_number(run.end_time_s()),
            format_number(ours)
        ));
    }
    // Round-off leaves crumbs of fuel (1e-10 kg at dt 0.01 s); an overshoot is a real part of
    // a step's burn.
    let overshoot = -run.fuel_left_kg;
    if overshoot > 1e-6 * inputs.burn_rate_kg_s * inputs.dt_s {
        said.push(format!(
            "Its last burn step burns {} more fuel than was left.",
            Dimension::Mass.format(overshoot, units)
        ));
    }
    if let Some(last) = run.samples.last().filter(|s| s.altitude_m < 0.0) {
        said.push(format!("Its last sample lies {} below the ground.", length(-last.altitude_m)));
    }
    said
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::simulate_scenario;

    #[test]
    fn the_reports_example_differs_in_impact_speed_for_the_reason_it_does() {
        let scenario = Scenario::default();
        let inputs = report_inputs(&scenario).unwrap();
        assert_eq!(inputs, Inputs::default());
        let run = report_run(&scenario).unwrap();
        let model = simulate_scenario(&scenario).unwrap().summary;
        let said = differences(&inputs, &run, &model, Units::Si);
        assert!(said[0].starts_with("Impact speed 30 972 m/s against 283 m/s"), "{said:?}");
        assert!(said.iter().any(|s| s.contains("below the ground")), "{said:?}");
    }

    #[test]
    fn a_rocket_too_heavy_sinks_in_the_report_and_waits_here() {
        let mut scenario = Scenario::default();
        crate::controls::Field::Thrust.write(&mut scenario, 4_000.0);
        let inputs = report_inputs(&scenario).unwrap();
        let run = report_run(&scenario).unwrap();
        let model = simulate_scenario(&scenario).unwrap().summary;
        let said = differences(&inputs, &run, &model, Units::Si);
        assert_eq!(said.len(), 1);
        assert!(said[0].contains("sinks") && said[0].contains("stays on the pad"), "{said:?}");
    }

    #[test]
    fn only_the_reports_kind_of_rocket_is_flown_and_overshoot_is_measured() {
        let two = crate::presets::preset("two-stage").unwrap().scenario.clone();
        assert_eq!(report_inputs(&two), None);
        let us1976 = Scenario { atmosphere: AtmosphereModel::Us1976, ..Scenario::default() };
        assert_eq!(report_run(&us1976), None);
        // 500 kg at 5 kg/s in steps of 0.3 s: 1.5 kg a step, 334 steps burn 501 kg.
        let run = report_algorithm(&Inputs { dt_s: 0.3, ..Inputs::default() });
        assert!((run.fuel_left_kg + 1.0).abs() < 1e-9, "{}", run.fuel_left_kg);
        let scenario = Scenario {
            integrator: crate::sim::IntegratorSettings { dt_s: 0.3, ..Default::default() },
            ..Scenario::default()
        };
        let inputs = report_inputs(&scenario).unwrap();
        let model = simulate_scenario(&scenario).unwrap().summary;
        let said = differences(&inputs, &report_run(&scenario).unwrap(), &model, Units::Si);
        assert!(said.iter().any(|s| s.contains("burns 1 kg more fuel")), "{said:?}");
        // At 0.01 s the steps divide the fuel but for round-off: no overshoot is claimed.
        let fine = Scenario {
            integrator: crate::sim::IntegratorSettings { dt_s: 0.01, ..Default::default() },
            ..Scenario::default()
        };
        let said = differences(
            &report_inputs(&fine).unwrap(),
            &report_run(&fine).unwrap(),
            &simulate_scenario(&fine).unwrap().summary,
            Units::Si,
        );
        assert!(!said.iter().any(|s| s.contains("more fuel")), "{said:?}");
    }
}
