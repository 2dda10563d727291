//! `rocket-sim sweep` and `rocket-sim dispersion`: the page's teaching tools on the command
//! line, on the same core, with the flights spread over every core (rayon).

use super::args::{is_std_stream, DispersionArgs, Output, SweepArgs};
use super::input;
use rayon::prelude::*;
use rocket_sim::analysis::dispersion::{self, Collected, DispersionSpec};
use rocket_sim::analysis::dispersion_text::{command_line_text, landing_lines, Within};
use rocket_sim::analysis::landing::landing_spread;
use rocket_sim::analysis::stats::{share_within, Stats};
use rocket_sim::analysis::sweep::{self, Sweep, SweepAccuracy, SweepInput, SweepSpec};
use rocket_sim::compare::ComparedFigure;
use rocket_sim::sim::{format_with_unit, DispersionRecord, Scenario, Units};
use serde_json::{json, Value};

/// What a tool prints: text or JSON for stdout, and CSV for `--csv`.
pub struct Report {
    /// The summary as text.
    pub text: String,
    /// The summary as JSON.
    pub json: Value,
    /// Every flight as CSV.
    pub csv: String,
}

/// Writes `report` as `output` asks: the CSV to its file or stdout, then the summary.
pub fn emit(
    report: &Report,
    output: &Output,
    scenario_path: &std::path::Path,
) -> Result<String, String> {
    if let Some(path) = &output.csv {
        if is_std_stream(path) {
            return Ok(report.csv.trim_end().to_string());
        }
        input::write_text(path, scenario_path, &report.csv)?;
    }
    Ok(if output.json {
        serde_json::to_string_pretty(&report.json).unwrap_or_default()
    } else {
        report.text.trim_end().to_string()
    })
}

/// The sweep that `args` asks for of `scenario`, or what is wrong with the arguments: an
/// input the sweep cannot vary, or one this rocket does not have (a thrust curve has no
/// thrust to set, a rocket without a parachute no diameter), whose flights would all be one.
pub fn sweep_spec(args: &SweepArgs, scenario: &Scenario) -> Result<SweepSpec, String> {
    let names = SweepInput::ALL.map(SweepInput::id).join(", ");
    let input = SweepInput::from_id(&args.input).ok_or_else(|| {
        format!("--input {}: not an input a sweep can vary ({names})", args.input)
    })?;
    let Some(value) = input.value(scenario) else {
        let name = input.control().label().to_ascii_lowercase();
        let why = match input {
            SweepInput::ChuteDiameter | SweepInput::ParachuteOpening => "it has no parachute",
            SweepInput::StageDelay => "it has no second stage",
            SweepInput::Field(_) => "its motor is a thrust curve, which sets it",
            SweepInput::FinSpan | SweepInput::BalancePoint => "it has no shape (its rocket member)",
            // Every rocket has a rail and a wind (of length and speed 0 at the least).
            SweepInput::RailTilt | SweepInput::WindSpeed => "",
        };
        return Err(format!("--input {}: this rocket has no {name} to vary: {why}", args.input));
    };
    let (low, high) = input.default_range_in(scenario).unwrap_or(input.default_range(value));
    let (from, to) = (args.from.unwrap_or(low), args.to.unwrap_or(high));
    let accuracy = if args.fast { SweepAccuracy::Fast } else { SweepAccuracy::AsScenario };
    Ok(SweepSpec { input, from, to, points: args.points as usize, accuracy })
}

/// Runs `rocket-sim sweep` of `spec` ([`sweep_spec`]).
pub fn run_sweep(spec: SweepSpec, scenario: &Scenario) -> Report {
    let points =
        spec.values().into_par_iter().map(|v| sweep::fly_point(scenario, &spec, v)).collect();
    let swept = Sweep { spec, points };
    sweep_report(&swept, scenario)
}

fn sweep_report(swept: &Sweep, scenario: &Scenario) -> Report {
    let input = swept.spec.input;
    let unit = input.control().unit(&Scenario { units: Default::default(), ..scenario.clone() });
    let name = input.control().label();
    let figures = [
        ComparedFigure::Apogee,
        ComparedFigure::MaxSpeed,
        ComparedFigure::FlightTime,
        ComparedFigure::ImpactSpeed,
        ComparedFigure::LandingDistance,
    ];
    let column = |f: ComparedFigure| match f {
        ComparedFigure::Apogee => "apogee_m",
        ComparedFigure::MaxSpeed => "max_speed_m_s",
        ComparedFigure::FlightTime => "flight_time_s",
        ComparedFigure::ImpactSpeed => "impact_speed_m_s",
        ComparedFigure::ApogeeTime => "apogee_time_s",
        ComparedFigure::LandingDistance => "landing_distance_m",
        ComparedFigure::StaticMargin => "static_margin_cal",
        ComparedFigure::DeploymentSpeed => "deployment_speed_m_s",
    };
    let value_column = format!("{}{}", input.id().replace('-', "_"), unit_suffix(unit));
    let mut csv = format!("{value_column},{},refused\n", figures.map(column).join(","));
    let mut text = String::new();
    let mut rows = Vec::new();
    for point in &swept.points {
        let cells: Vec<String> = figures
            .iter()
            .map(|f| {
                point
                    .result
                    .as_ref()
                    .ok()
                    .and_then(|s| f.of(s))
                    .map_or(String::new(), |v| v.to_string())
            })
            .collect();
        let refused = point
            .result
            .as_ref()
            .err()
            .map_or(String::new(), |e| format!("\"{}\"", e.replace('"', "'")));
        csv.push_str(&format!("{},{},{refused}\n", point.value, cells.join(",")));
        let mut row = json!({ "value": point.value });
        match &point.result {
            Ok(summary) => {
                for f in figures {
                    row[column(f)] = json!(f.of(summary));
                }
            }
            Err(error) => row["refused"] = json!(error),
        }
        rows.push(row);
    }
    let best = swept.best(ComparedFigure::Apogee);
    match best {
        Some((value, apogee)) => text.push_str(&format!(
            "Apogee is highest at {} {} ({}), over {} flights from {} to {}.\n",
            name.to_ascii_lowercase(),
            format_with_unit(value, unit),
            format_with_unit(apogee, "m"),
            swept.points.len(),
            format_with_unit(swept.spec.from, unit),
            format_with_unit(swept.spec.to, unit),
        )),
        None => text.push_str("No flight of the sweep flew.\n"),
    }
    text.push_str(&format!(
        "{name:>22}  {:>12}  {:>12}  {:>12}  {:>12}\n",
        "apogee", "max speed", "flight time", "impact"
    ));
    for point in &swept.points {
        let cells: Vec<String> = figures
            .iter()
            .map(|f| match point.result.as_ref() {
                Ok(s) => f.format(s, Default::default()),
                Err(_) => "refused".to_string(),
            })
            .collect();
        text.push_str(&format!(
            "{:>22}  {:>12}  {:>12}  {:>12}  {:>12}\n",
            format_with_unit(point.value, unit),
            cells[0],
            cells[1],
            cells[2],
            cells[3]
        ));
    }
    let json = json!({
        "input": input.id(),
        "unit": unit,
        "accuracy": match swept.spec.accuracy { SweepAccuracy::Fast => "fast", SweepAccuracy::AsScenario => "as_scenario" },
        "best_apogee": best.map(|(value, apogee_m)| json!({ "value": value, "apogee_m": apogee_m })),
        "points": rows,
    });
    Report { text, json, csv }
}

/// "_n", "_kg_s", "_m2": a unit as a CSV column's suffix ("" for pure numbers).
fn unit_suffix(unit: &str) -> String {
    match unit {
        "" => String::new(),
        "°" => "_deg".to_string(),
        unit => format!("_{}", unit.replace('/', "_").replace('²', "2").to_ascii_lowercase()),
    }
}

/// Runs `rocket-sim dispersion`, the flights spread over every core.
pub fn run_dispersion(args: &DispersionArgs, scenario: &Scenario) -> Result<Report, String> {
    // The page's record of a dispersion, checked by the same code (member by member).
    let record = DispersionRecord {
        thrust_pct: args.thrust_pct,
        burn_time_pct: args.burn_time_pct,
        mass_pct: args.mass_pct,
        cd_pct: args.cd_pct,
        chute_cd_pct: args.chute_cd_pct,
        wind_speed_pct: args.wind_speed_pct,
        wind_direction_deg: args.wind_direction_deg,
        tilt_deg: args.tilt_deg,
        flights: args.flights.min(u64::from(u32::MAX)) as u32,
        seed: args.seed,
        target_apogee_m: args.target.unwrap_or(0.0),
        tolerance_m: args.tolerance,
        field_radius_m: args.field_radius.unwrap_or(0.0),
        result: None,
    };
    let spec = dispersion::spec_of(&record).map_err(|e| e.to_string())?;
    let results: Vec<_> = (0..spec.flights)
        .into_par_iter()
        .map(|i| dispersion::fly_one(scenario, &spec, i))
        .collect();
    let mut collected = Collected::default();
    collected.add(&results);
    let mut csv = String::from("flight,apogee_m,flight_time_s,landing_east_m,landing_north_m\n");
    let text = |value: Option<f64>| value.map_or(String::new(), |v| v.to_string());
    for (i, result) in results.iter().enumerate() {
        match result {
            Some(d) => csv.push_str(&format!(
                "{i},{},{},{},{}\n",
                d.apogee_m,
                text(d.flight_time_s),
                text(d.landing_m.map(|p| p[0])),
                text(d.landing_m.map(|p| p[1]))
            )),
            None => csv.push_str(&format!("{i},,,,\n")),
        }
    }
    let target = args.target.map(|t| (t, args.tolerance));
    Ok(dispersion_report(&spec, &collected, target, record.field_radius_m, csv))
}

fn dispersion_report(
    spec: &DispersionSpec,
    collected: &Collected,
    target: Option<(f64, f64)>,
    field_radius_m: f64,
    csv: String,
) -> Report {
    let apogee = Stats::of(&collected.apogees_m);
    let time = Stats::of(&collected.flight_times_s);
    let share = target.map(|(t, tol)| share_within(&collected.apogees_m, t, tol));
    let within = target.zip(share).map(|((target_m, tolerance_m), share)| Within {
        target_m,
        tolerance_m,
        share,
    });
    let mut text =
        command_line_text(spec, collected.refused, apogee.as_ref(), time.as_ref(), within);
    let landing = landing_spread(&collected.landings_m, field_radius_m);
    for line in landing.iter().flat_map(|l| landing_lines(l, field_radius_m, Units::Si)) {
        text.push_str(&line);
        text.push('\n');
    }
    let stats_json = |s: Option<Stats>| {
        s.map(|s| json!({ "mean": s.mean, "std_dev": s.std_dev, "p5": s.p5, "p95": s.p95, "min": s.min, "max": s.max, "count": s.count }))
    };
    let u = &spec.uncertainties;
    let json = json!({
        "flights": spec.flights,
        "seed": spec.seed,
        "refused": collected.refused,
        "uncertainties_pct": { "thrust": u.thrust_pct, "burn_time": u.burn_time_pct, "mass": u.mass_pct, "cd": u.cd_pct, "chute_cd": u.chute_cd_pct, "wind_speed": u.wind_speed_pct },
        "uncertainties_deg": { "wind_direction": u.wind_direction_deg, "tilt": u.tilt_deg },
        "apogee_m": stats_json(apogee),
        "flight_time_s": stats_json(time),
        "target": target.map(|(t, tol)| json!({ "apogee_m": t, "tolerance_m": tol, "share": share })),
        "landing": landing,
    });
    Report { text, json, csv }
}
