//! The JSON report: the outcome, the summary with unit-suffixed names, and the events, in a
//! fixed member order. Figures of events that did not happen are `null`.

use rocket_sim::sim::{Event, EventKind, Flight, Outcome, Scenario};
use serde::Serialize;

use rocket_sim::csv::kind_id;

/// A stable identifier for an outcome.
fn outcome_id(outcome: &Outcome) -> &'static str {
    match outcome {
        Outcome::Landed => "landed",
        Outcome::NoLiftoff { .. } => "no_liftoff",
        Outcome::NoFuel => "no_fuel",
    }
}

/// One event. Stages count from 1 (the bottom stage), as in the text report.
#[derive(Serialize)]
struct EventJson {
    kind: String,
    stage: usize,
    t_s: f64,
    altitude_m: f64,
    velocity_m_s: f64,
    acceleration_m_s2: f64,
    mass_kg: f64,
    mach: f64,
    east_m: f64,
    north_m: f64,
}

impl From<&Event> for EventJson {
    fn from(event: &Event) -> Self {
        let s = &event.at;
        EventJson {
            kind: kind_id(event.kind),
            stage: event.stage + 1,
            t_s: s.t_s,
            altitude_m: s.altitude_m,
            velocity_m_s: s.velocity_m_s,
            acceleration_m_s2: s.acceleration_m_s2,
            mass_kg: s.mass_kg,
            mach: s.mach,
            east_m: event.track.east_m,
            north_m: event.track.north_m,
        }
    }
}

/// The whole report.
#[derive(Serialize)]
struct Report<'a> {
    scenario_file: &'a str,
    name: &'a str,
    outcome: &'static str,
    outcome_message: String,
    apogee_m: f64,
    apogee_time_s: Option<f64>,
    max_speed_m_s: f64,
    max_speed_time_s: f64,
    max_acceleration_m_s2: f64,
    max_acceleration_time_s: f64,
    max_deceleration_m_s2: f64,
    max_deceleration_time_s: f64,
    max_mach: f64,
    max_mach_time_s: f64,
    max_dynamic_pressure_pa: f64,
    max_dynamic_pressure_time_s: f64,
    liftoff_time_s: Option<f64>,
    stage_burnouts: Vec<EventJson>,
    deployment_speed_m_s: Option<f64>,
    descent_rate_m_s: Option<f64>,
    flight_time_s: Option<f64>,
    impact_speed_m_s: Option<f64>,
    rail_exit_speed_m_s: Option<f64>,
    rail_exit_time_s: Option<f64>,
    apogee_distance_m: Option<f64>,
    apogee_bearing_deg: Option<f64>,
    landing_east_m: Option<f64>,
    landing_north_m: Option<f64>,
    landing_distance_m: Option<f64>,
    landing_bearing_deg: Option<f64>,
    drift_m: Option<f64>,
    max_horizontal_distance_m: f64,
    max_horizontal_distance_time_s: f64,
    burnout_path_angle_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    cp_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    static_margin_cal: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    static_margin_burnout_cal: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_angle_of_attack_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_angle_of_attack_time_s: Option<f64>,
    warnings: Vec<String>,
    sample_count: usize,
    events: Vec<EventJson>,
}

/// The report of `flight`, simulated from `scenario` read from `source`, as pretty JSON.
pub fn report(source: &str, scenario: &Scenario, flight: &Flight) -> String {
    let s = &flight.summary;
    let stability = scenario.rocket.map(|shape| shape.stability(scenario.area_m2));
    let burnouts = flight.events.iter().filter(|e| e.kind == EventKind::Burnout);
    let report = Report {
        scenario_file: source,
        name: &scenario.name,
        outcome: outcome_id(&flight.outcome),
        outcome_message: flight.outcome.to_string(),
        apogee_m: s.apogee_m,
        apogee_time_s: s.apogee_time_s,
        max_speed_m_s: s.max_speed_m_s,
        max_speed_time_s: s.max_speed_time_s,
        max_acceleration_m_s2: s.max_acceleration_m_s2,
        max_acceleration_time_s: s.max_acceleration_time_s,
        max_deceleration_m_s2: s.max_deceleration_m_s2,
        max_deceleration_time_s: s.max_deceleration_time_s,
        max_mach: s.max_mach,
        max_mach_time_s: s.max_mach_time_s,
        max_dynamic_pressure_pa: s.max_dynamic_pressure_pa,
        max_dynamic_pressure_time_s: s.max_dynamic_pressure_time_s,
        liftoff_time_s: s.liftoff_time_s,
        stage_burnouts: burnouts.map(EventJson::from).collect(),
        deployment_speed_m_s: s.deployment_speed_m_s,
        descent_rate_m_s: s.descent_rate_m_s,
        flight_time_s: s.flight_time_s,
        impact_speed_m_s: s.impact_speed_m_s,
        rail_exit_speed_m_s: s.rail_exit_speed_m_s,
        rail_exit_time_s: s.rail_exit_time_s,
        apogee_distance_m: s.apogee_distance_m,
        apogee_bearing_deg: s.apogee_bearing_deg,
        landing_east_m: s.landing_east_m,
        landing_north_m: s.landing_north_m,
        landing_distance_m: s.landing_distance_m,
        landing_bearing_deg: s.landing_bearing_deg,
        drift_m: s.drift_m,
        max_horizontal_distance_m: s.max_horizontal_distance_m,
        max_horizontal_distance_time_s: s.max_horizontal_distance_time_s,
        burnout_path_angle_deg: s.burnout_path_angle_deg,
        cp_m: stability.map(|s| s.cp_m),
        static_margin_cal: stability.map(|s| s.margin_cal),
        static_margin_burnout_cal: stability.map(|s| s.margin_burnout_cal),
        max_angle_of_attack_deg: s.max_angle_of_attack_deg,
        max_angle_of_attack_time_s: s.max_angle_of_attack_time_s,
        warnings: s.warnings.iter().map(ToString::to_string).collect(),
        sample_count: flight.samples.len(),
        events: flight.events.iter().map(EventJson::from).collect(),
    };
    // Plain numbers and strings always serialise (a non-finite number becomes `null`).
    serde_json::to_string_pretty(&report).unwrap_or_default()
}
