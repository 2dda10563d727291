//! The rows of the flight summary as the page shows them, in the page's units: a label, a
//! value with its unit, a stable id, and the number in full for tests that compare the page
//! with the command line. The page's summary and the downloaded image use the same rows.

use crate::sim::drag::DragModel;
use crate::sim::recovery::USUAL_DESCENT_RATE_M_S;
use crate::sim::SAFE_DEPLOYMENT_SPEED_M_S;
use crate::sim::{
    distinct_figures, format_number, format_significant, no_liftoff_sentence, MotorSpec, Outcome,
    Scenario, Summary, Units,
};
use crate::units::{compass_point, Dimension};

/// One row of the summary.
#[derive(Clone, Debug, PartialEq)]
pub struct SummaryRow {
    /// A stable identifier ("apogee"), for test hooks.
    pub id: &'static str,
    /// The label ("Apogee").
    pub label: &'static str,
    /// The value with its unit ("40 070 m"), "—" for an event that did not happen.
    pub value: String,
    /// The number in full, SI (for the figures the page compares with the command line).
    pub exact: Option<f64>,
}

/// The summary's rows for `summary` in `units`.
pub fn summary_rows(summary: &Summary, units: Units) -> Vec<SummaryRow> {
    // "1 234 m", or "—" when the event did not happen.
    let with_unit = |value: Option<f64>, dimension: Dimension| {
        value.map_or_else(|| "—".to_string(), |v| dimension.format(v, units))
    };
    // "117.8 m/s at 1.23 s": a located maximum and its time (a no-break space before the "s",
    // so that a narrow column does not leave it alone on a line).
    let with_time = |value: f64, dimension: Dimension, t_s: f64| {
        format!("{} at {}\u{a0}s", dimension.format(value, units), format_number(t_s))
    };
    let burnout = summary.burnout;
    let row = |id, label, value| SummaryRow { id, label, value, exact: None };
    let mut rows = vec![
        SummaryRow {
            exact: Some(summary.apogee_m),
            ..row("apogee", "Apogee", with_unit(Some(summary.apogee_m), Dimension::Length))
        },
        row("apogee-time", "Time of apogee", with_unit(summary.apogee_time_s, Dimension::Time)),
        row(
            "max-speed",
            "Max speed",
            with_time(summary.max_speed_m_s, Dimension::Speed, summary.max_speed_time_s),
        ),
        row(
            "max-acceleration",
            "Max acceleration",
            with_time(
                summary.max_acceleration_m_s2,
                Dimension::Acceleration,
                summary.max_acceleration_time_s,
            ),
        ),
        row(
            "max-deceleration",
            "Max deceleration",
            with_time(
                summary.max_deceleration_m_s2,
                Dimension::Acceleration,
                summary.max_deceleration_time_s,
            ),
        ),
        row("burnout-time", "Burnout time", with_unit(burnout.map(|b| b.t_s), Dimension::Time)),
        row(
            "burnout-altitude",
            "Burnout altitude",
            with_unit(burnout.map(|b| b.altitude_m), Dimension::Length),
        ),
        row(
            "burnout-speed",
            "Burnout speed",
            with_unit(burnout.map(|b| b.velocity_m_s.abs()), Dimension::Speed),
        ),
        SummaryRow {
            exact: summary.flight_time_s,
            ..row("flight-time", "Flight time", with_unit(summary.flight_time_s, Dimension::Time))
        },
        row("impact-speed", "Impact speed", with_unit(summary.impact_speed_m_s, Dimension::Speed)),
        row(
            "max-mach",
            "Max Mach",
            with_time(summary.max_mach, Dimension::Dimensionless, summary.max_mach_time_s),
        ),
        row(
            "max-q",
            "Max dynamic pressure",
            with_time(
                summary.max_dynamic_pressure_pa,
                Dimension::Pressure,
                summary.max_dynamic_pressure_time_s,
            ),
        ),
    ];
    if summary.deployment_speed_m_s.is_some() {
        rows.push(row(
            "deployment-speed",
            "Speed at deployment",
            deployment_words(summary.deployment_speed_m_s, units),
        ));
        rows.push(row(
            "descent-rate",
            "Descent rate under parachute",
            descent_words(summary.descent_rate_m_s, units),
        ));
    }
    rows.extend(launch_field_rows(summary, units));
    if let (Some(margin_cal), Some(angle_deg), Some(t_s)) = (
        summary.static_margin_cal,
        summary.max_angle_of_attack_deg,
        summary.max_angle_of_attack_time_s,
    ) {
        rows.push(row(
            "static-margin",
            "Static margin",
            crate::page::stability::margin_words(margin_cal).1,
        ));
        rows.push(row(
            "max-angle-of-attack",
            "Max angle of attack (on the way up)",
            with_time(angle_deg, Dimension::Angle, t_s),
        ));
    }
    for (stage, burnout) in summary.stage_burnouts.iter().enumerate().skip(1) {
        let altitude = Dimension::Length.format(burnout.altitude_m, units);
        let value = format!("{} s, {altitude}", format_number(burnout.t_s));
        rows.push(SummaryRow {
            id: "stage-burnout",
            label: stage_label(stage),
            value,
            exact: None,
        });
    }
    rows
}

/// The speed at deployment, and whether it is too fast for a real parachute: "24.6 m/s: faster
/// than the 20 m/s a parachute takes".
fn deployment_words(speed_m_s: Option<f64>, units: Units) -> String {
    let Some(speed_m_s) = speed_m_s else { return "—".to_string() };
    let speed = Dimension::Speed.format(speed_m_s, units);
    if speed_m_s > SAFE_DEPLOYMENT_SPEED_M_S {
        let safe = Dimension::Speed.format(SAFE_DEPLOYMENT_SPEED_M_S, units);
        format!("{speed}: faster than the {safe} a parachute takes")
    } else {
        speed
    }
}

/// The descent rate against the usual model-rocket target: "6.1 m/s: faster than the usual
/// 3.5–4.5 m/s".
fn descent_words(rate_m_s: Option<f64>, units: Units) -> String {
    let Some(rate_m_s) = rate_m_s else { return "—".to_string() };
    let [low, high] = USUAL_DESCENT_RATE_M_S;
    // A rule of thumb, to two digits in either unit: "3.5–4.5 m/s", "11–15 ft/s".
    let shown = |v: f64| format_significant(Dimension::Speed.shown(v, units), 2);
    let usual = format!("{}\u{2013}{} {}", shown(low), shown(high), Dimension::Speed.unit(units));
    let rate = Dimension::Speed.format(rate_m_s, units);
    if rate_m_s > high {
        format!("{rate}: faster than the usual {usual}")
    } else if rate_m_s < low {
        format!("{rate}: slower than the usual {usual}, so it drifts further")
    } else {
        format!("{rate}: within the usual {usual}")
    }
}

fn stage_label(stage: usize) -> &'static str {
    match stage {
        1 => "Stage 2 burnout",
        2 => "Stage 3 burnout",
        _ => "Stage burnout",
    }
}

/// "120 m towards 75° (E)", or "over the pad".
fn place(distance_m: f64, bearing_deg: Option<f64>, units: Units) -> String {
    match bearing_deg {
        Some(bearing_deg) => format!(
            "{} towards {}° ({})",
            Dimension::Length.format(distance_m, units),
            format_number(bearing_deg.round()),
            compass_point(bearing_deg)
        ),
        None => "over the pad".to_string(),
    }
}

/// The launch field's rows: the rail exit (with a rail), and where the flight went over the
/// ground (for a flight that left the vertical).
fn launch_field_rows(summary: &Summary, units: Units) -> Vec<SummaryRow> {
    let mut rows = Vec::new();
    if let (Some(speed_m_s), Some(t_s)) = (summary.rail_exit_speed_m_s, summary.rail_exit_time_s) {
        rows.push(SummaryRow {
            id: "rail-exit-speed",
            label: "Rail exit speed",
            value: format!(
                "{} at {}\u{a0}s",
                Dimension::Speed.format(speed_m_s, units),
                format_number(t_s)
            ),
            exact: Some(speed_m_s),
        });
    }
    let off_the_vertical = summary.max_horizontal_distance_m > 0.0;
    if !off_the_vertical {
        return rows;
    }
    let row = |id, label, value| SummaryRow { id, label, value, exact: None };
    if let Some(distance_m) = summary.apogee_distance_m {
        rows.push(row(
            "apogee-position",
            "Apogee over the ground",
            place(distance_m, summary.apogee_bearing_deg, units),
        ));
    }
    if let (Some(east_m), Some(north_m), Some(distance_m)) =
        (summary.landing_east_m, summary.landing_north_m, summary.landing_distance_m)
    {
        rows.push(SummaryRow {
            exact: Some(distance_m),
            ..row(
                "landing-distance",
                "Landing point",
                place(distance_m, summary.landing_bearing_deg, units),
            )
        });
        let length = |value: f64| Dimension::Length.format(value, units);
        rows.push(SummaryRow {
            exact: Some(east_m),
            ..row("landing-east", "Landing, east of the pad", length(east_m))
        });
        rows.push(SummaryRow {
            exact: Some(north_m),
            ..row("landing-north", "Landing, north of the pad", length(north_m))
        });
    }
    if let Some(drift_m) = summary.drift_m {
        rows.push(row(
            "drift",
            "Drift under the parachute",
            Dimension::Length.format(drift_m, units),
        ));
    }
    rows.push(row(
        "max-distance",
        "Farthest from the pad",
        format!(
            "{} at {}\u{a0}s",
            Dimension::Length.format(summary.max_horizontal_distance_m, units),
            format_number(summary.max_horizontal_distance_time_s)
        ),
    ));
    if let Some(angle_deg) = summary.burnout_path_angle_deg {
        let value = format!("{}° above the horizontal", format_significant(angle_deg, 3));
        rows.push(row("burnout-path-angle", "Path angle at burnout", value));
    }
    rows
}

/// The launch field's warnings about the flight, in words.
pub fn summary_warnings(summary: &Summary) -> Vec<String> {
    summary.warnings.iter().map(ToString::to_string).collect()
}

/// The flight's outcome in words, in `units`: "Does not lift off: thrust 899.2 lbf is less than
/// its weight 1 102 lbf, even with all its fuel burnt".
pub fn outcome_text(outcome: &Outcome, units: Units) -> String {
    match outcome {
        Outcome::NoLiftoff { thrust_n, weight_n, at_s, compared } => {
            let force = Dimension::Force;
            let written = |si, digits| {
                let shown = format_significant(force.shown(si, units), digits);
                format!("{shown} {}", force.unit(units))
            };
            let [thrust, weight] = distinct_figures([*thrust_n, *weight_n], &written);
            no_liftoff_sentence(&thrust, &weight, *compared, *at_s)
        }
        other => other.to_string(),
    }
}

/// The models and settings the seven inputs do not show, in one line for a printed page:
/// "Motor: C6 · Air: US Standard Atmosphere 1976 · Gravity: constant, 9.81 m/s² · …".
pub fn models_line(scenario: &Scenario, units: Units) -> String {
    let motor = match scenario.stages.first().map(|s| &s.motor) {
        Some(MotorSpec::Builtin { name }) => name.clone(),
        // Named without reading the file: this runs on every change of the scenario.
        Some(MotorSpec::Eng { motor: Some(name), .. }) => format!("{name} (.eng file)"),
        Some(MotorSpec::Eng { motor: None, .. }) => "the first of an .eng file".to_string(),
        _ => "constant thrust".to_string(),
    };
    let drag = match scenario.drag {
        DragModel::Constant { .. } => "constant Cd",
        DragModel::MachTable { .. } => "Cd–Mach table",
    };
    let mut parts = vec![
        format!("Motor: {motor}"),
        format!("Stages: {}", scenario.stages.len()),
        format!("Drag: {drag}"),
        format!("Air: {}", scenario.atmosphere.label()),
        format!("Gravity: {}", scenario.gravity.label()),
        format!("Method: {}", scenario.integrator.method.label()),
    ];
    if let Some(chute) = &scenario.parachute {
        parts.push(format!(
            "Parachute: {} across, Cd {}",
            Dimension::Length.format(chute.diameter_m, units),
            format_number(chute.cd)
        ));
    }
    parts.join(" · ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flight_off_the_vertical_shows_where_it_went_and_a_vertical_one_does_not() {
        let mut scenario = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        let vertical = crate::sim::simulate_scenario(&scenario).unwrap().summary;
        let ids = |summary: &Summary| -> Vec<&str> {
            summary_rows(summary, Units::Si).iter().map(|r| r.id).collect()
        };
        assert!(!ids(&vertical).contains(&"landing-distance"), "{:?}", ids(&vertical));
        scenario.launch =
            crate::sim::Launch { rail_length_m: 1.0, angle_deg: 10.0, azimuth_deg: 90.0 };
        scenario.wind.speed_m_s = 3.0;
        scenario.wind.from_deg = 270.0;
        let tilted = crate::sim::simulate_scenario(&scenario).unwrap().summary;
        let rows = summary_rows(&tilted, Units::Si);
        let find = |id| rows.iter().find(|r| r.id == id).unwrap_or_else(|| panic!("no {id}"));
        assert_eq!(find("landing-east").exact, tilted.landing_east_m);
        assert_eq!(find("rail-exit-speed").exact, tilted.rail_exit_speed_m_s);
        assert!(find("landing-distance").value.ends_with("(E)"), "{:?}", find("landing-distance"));
        assert!(find("apogee-position").value.contains("towards"));
        let us = summary_rows(&tilted, Units::UsCustomary);
        assert!(us.iter().any(|r| r.id == "landing-east" && r.value.ends_with(" ft")));
    }
    use crate::sim::{simulate, Inputs};

    #[test]
    fn rows_follow_the_units_and_keep_the_exact_si_number() {
        let summary = simulate(&Inputs::default()).unwrap().summary;
        let si = summary_rows(&summary, Units::Si);
        let us = summary_rows(&summary, Units::UsCustomary);
        let apogee = |rows: &[SummaryRow]| rows.iter().find(|r| r.id == "apogee").unwrap().clone();
        assert_eq!(apogee(&si).value, format!("{} m", format_number(summary.apogee_m)));
        let feet = format_number(summary.apogee_m / 0.3048);
        assert_eq!(apogee(&us).value, format!("{feet} ft"));
        assert_eq!(apogee(&us).exact, Some(summary.apogee_m), "the exact number stays SI");
        let time =
            |rows: &[SummaryRow]| rows.iter().find(|r| r.id == "flight-time").unwrap().clone();
        assert_eq!(time(&si).value, time(&us).value, "seconds in both");
        let speed = us.iter().find(|r| r.id == "max-speed").unwrap();
        assert!(speed.value.contains("ft/s at "), "{}", speed.value);
    }

    #[test]
    fn the_parachute_rows_compare_with_what_a_real_parachute_takes() {
        let summary = |deploy, descent| Summary {
            deployment_speed_m_s: deploy,
            descent_rate_m_s: descent,
            ..Summary::default()
        };
        let value = |s: &Summary, id: &str, units| {
            summary_rows(s, units).into_iter().find(|r| r.id == id).unwrap().value
        };
        let fast = summary(Some(24.6), Some(6.1));
        assert_eq!(
            value(&fast, "deployment-speed", Units::Si),
            "24.6 m/s: faster than the 20 m/s a parachute takes"
        );
        assert_eq!(
            value(&fast, "descent-rate", Units::Si),
            "6.1 m/s: faster than the usual 3.5\u{2013}4.5 m/s"
        );
        let gentle = summary(Some(5.1), Some(3.9));
        assert_eq!(value(&gentle, "deployment-speed", Units::Si), "5.1 m/s");
        assert_eq!(
            value(&gentle, "descent-rate", Units::Si),
            "3.9 m/s: within the usual 3.5\u{2013}4.5 m/s"
        );
        let floating = summary(Some(5.1), Some(2.0));
        let slow = value(&floating, "descent-rate", Units::Si);
        assert_eq!(slow, "2 m/s: slower than the usual 3.5\u{2013}4.5 m/s, so it drifts further");
        let us = value(&gentle, "descent-rate", Units::UsCustomary);
        assert_eq!(us, "12.8 ft/s: within the usual 11\u{2013}15 ft/s");
    }

    #[test]
    fn the_outcome_is_in_the_pages_units_and_as_the_core_says_it_in_si() {
        let outcome = Outcome::NoLiftoff {
            thrust_n: 4_000.0,
            weight_n: 4_905.0,
            at_s: None,
            compared: crate::sim::Compared::Weight,
        };
        assert_eq!(outcome_text(&outcome, Units::Si), outcome.to_string());
        let us = outcome_text(&outcome, Units::UsCustomary);
        assert!(us.contains("thrust 899.2 lbf") && us.contains("weight 1 103 lbf"), "{us}");
    }

    #[test]
    fn the_models_line_names_what_the_inputs_do_not_show() {
        let line = models_line(&Scenario::default(), Units::Si);
        assert!(
            line.starts_with("Motor: constant thrust · Stages: 1 · Drag: constant Cd"),
            "{line}"
        );
        let c6 = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        let line = models_line(&c6, Units::UsCustomary);
        assert!(
            line.contains("Motor: C6")
                && line.contains("Parachute: ")
                && line.contains(" ft across"),
            "{line}"
        );
    }
}
