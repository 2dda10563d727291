//! The human-readable report: outcome, figures of merit with their units, and the event log.

use rocket_sim::sim::{format_number as num, Event, EventKind, Flight, Scenario};
use std::fmt::Write;

/// Width of the label column.
const LABEL_WIDTH: usize = 22;

/// The report of `flight`, simulated from `scenario` read from `source`.
pub fn report(source: &str, scenario: &Scenario, flight: &Flight) -> String {
    let mut out = String::new();
    match scenario.name.as_str() {
        "" => line(&mut out, "Scenario", source.to_string()),
        name => line(&mut out, "Scenario", format!("{name} ({source})")),
    }
    line(&mut out, "Outcome", flight.outcome.to_string());
    out.push('\n');
    figures(&mut out, flight);
    out.push('\n');
    events(&mut out, &flight.events);
    out
}

fn line(out: &mut String, label: &str, value: String) {
    // Writing to a String cannot fail.
    let _ = writeln!(out, "{label:<LABEL_WIDTH$}{value}");
}

/// `value unit`, or `value unit at t = time s`.
fn at(value: f64, unit: &str, t_s: Option<f64>) -> String {
    let value = if unit.is_empty() { num(value) } else { format!("{} {unit}", num(value)) };
    match t_s {
        Some(t_s) => format!("{value} at t = {} s", num(t_s)),
        None => value,
    }
}

/// Time, altitude and velocity of an event.
fn state(event: &Event) -> String {
    let s = &event.at;
    format!(
        "t = {} s, altitude {} m, velocity {} m/s",
        num(s.t_s),
        num(s.altitude_m),
        num(s.velocity_m_s)
    )
}

/// The figures of merit, one a line.
fn figures(out: &mut String, flight: &Flight) {
    let s = &flight.summary;
    line(out, "Apogee", at(s.apogee_m, "m", s.apogee_time_s));
    line(out, "Max speed", at(s.max_speed_m_s, "m/s", Some(s.max_speed_time_s)));
    let acceleration = at(s.max_acceleration_m_s2, "m/s²", Some(s.max_acceleration_time_s));
    line(out, "Max acceleration", acceleration);
    let deceleration = at(s.max_deceleration_m_s2, "m/s²", Some(s.max_deceleration_time_s));
    line(out, "Max deceleration", deceleration);
    line(out, "Max Mach", at(s.max_mach, "", Some(s.max_mach_time_s)));
    let q_time_s = Some(s.max_dynamic_pressure_time_s);
    line(out, "Max dynamic pressure", at(s.max_dynamic_pressure_pa, "Pa", q_time_s));
    stages_and_recovery(out, flight);
    over_the_ground(out, flight);
    line(out, "Samples", flight.samples.len().to_string());
    for warning in &s.warnings {
        line(out, "Warning", warning.to_string());
    }
}

/// Distance and bearing from the pad: "120 m towards 75°", or "over the pad".
fn place(distance_m: f64, bearing_deg: Option<f64>) -> String {
    match bearing_deg {
        Some(bearing_deg) => format!("{} m towards {}°", num(distance_m), num(bearing_deg)),
        None => "over the pad".to_string(),
    }
}

/// The rail exit, and for a flight that leaves the vertical where it goes over the ground.
fn over_the_ground(out: &mut String, flight: &Flight) {
    let s = &flight.summary;
    if let (Some(speed_m_s), Some(t_s)) = (s.rail_exit_speed_m_s, s.rail_exit_time_s) {
        line(out, "Rail exit", at(speed_m_s, "m/s", Some(t_s)));
    }
    if flight.track.is_empty() {
        return;
    }
    if let Some(distance_m) = s.apogee_distance_m {
        line(out, "Apogee position", place(distance_m, s.apogee_bearing_deg));
    }
    if let (Some(east_m), Some(north_m), Some(distance_m)) =
        (s.landing_east_m, s.landing_north_m, s.landing_distance_m)
    {
        let point = format!("{} m east, {} m north", num(east_m), num(north_m));
        line(
            out,
            "Landing point",
            format!("{point}: {}", place(distance_m, s.landing_bearing_deg)),
        );
    }
    if let Some(drift_m) = s.drift_m {
        line(out, "Drift", format!("{} (parachute open to landing)", at(drift_m, "m", None)));
    }
    let farthest = at(s.max_horizontal_distance_m, "m", Some(s.max_horizontal_distance_time_s));
    line(out, "Max distance", farthest);
    if let Some(angle_deg) = s.burnout_path_angle_deg {
        line(out, "Burnout path angle", format!("{}° above the horizontal", num(angle_deg)));
    }
}

/// Each stage's burnout, the parachute, the landing.
fn stages_and_recovery(out: &mut String, flight: &Flight) {
    let s = &flight.summary;
    for event in flight.events.iter().filter(|e| e.kind == EventKind::Burnout) {
        line(out, &format!("Stage {} burnout", event.stage + 1), state(event));
    }
    if let (Some(event), Some(speed_m_s)) =
        (flight.event(EventKind::Deployment), s.deployment_speed_m_s)
    {
        let when = format!("{} at t = {} s", at(speed_m_s, "m/s", None), num(event.at.t_s));
        line(out, "Deployment speed", format!("{when}, altitude {} m", num(event.at.altitude_m)));
    }
    if let Some(rate_m_s) = s.descent_rate_m_s {
        line(
            out,
            "Descent rate",
            format!("{} (steady, near the ground)", at(rate_m_s, "m/s", None)),
        );
    }
    if let Some(flight_time_s) = s.flight_time_s {
        line(out, "Flight time", at(flight_time_s, "s", None));
    }
    if let Some(impact_m_s) = s.impact_speed_m_s {
        line(out, "Impact speed", at(impact_m_s, "m/s", None));
    }
}

fn events(out: &mut String, events: &[Event]) {
    let _ = writeln!(out, "Events");
    let _ = writeln!(
        out,
        "  {:<12}{:>6}{:>12}{:>16}{:>18}",
        "event", "stage", "t (s)", "altitude (m)", "velocity (m/s)"
    );
    for event in events {
        let s = &event.at;
        let _ = writeln!(
            out,
            "  {:<12}{:>6}{:>12}{:>16}{:>18}",
            event.kind.label(),
            event.stage + 1,
            num(s.t_s),
            num(s.altitude_m),
            num(s.velocity_m_s)
        );
    }
    if events.is_empty() {
        let _ = writeln!(out, "  (none)");
    }
}
