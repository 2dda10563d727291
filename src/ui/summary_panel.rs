//! The figures of the flight on show, with their units.

use super::state::SharedFlight;
use crate::sim::{format_number, format_with_unit, Outcome, Summary};
use leptos::prelude::*;

/// One row of the summary: a label, a value with its unit, and a test id; and the number
/// in full, for tests that compare the page with the command line.
struct Figure {
    id: &'static str,
    label: &'static str,
    value: String,
    exact: Option<f64>,
}

/// "1 234 m", or "—" when the event did not happen.
fn with_unit(value: Option<f64>, unit: &str) -> String {
    value.map_or_else(|| "—".to_string(), |v| format_with_unit(v, unit))
}

/// "117.8 m/s at 1.23 s": a located maximum and its time (a no-break space before the "s", so
/// that a narrow column does not leave it alone on a line).
fn with_time(value: f64, unit: &str, t_s: f64) -> String {
    format!("{} at {}\u{a0}s", format_with_unit(value, unit), format_number(t_s))
}

fn figures(summary: &Summary) -> Vec<Figure> {
    let burnout = summary.burnout;
    let row = |id, label, value| Figure { id, label, value, exact: None };
    let mut rows = vec![
        Figure {
            exact: Some(summary.apogee_m),
            ..row("apogee", "Apogee", with_unit(Some(summary.apogee_m), "m"))
        },
        row("apogee-time", "Time of apogee", with_unit(summary.apogee_time_s, "s")),
        row(
            "max-speed",
            "Max speed",
            with_time(summary.max_speed_m_s, "m/s", summary.max_speed_time_s),
        ),
        row(
            "max-acceleration",
            "Max acceleration",
            with_time(summary.max_acceleration_m_s2, "m/s²", summary.max_acceleration_time_s),
        ),
        row(
            "max-deceleration",
            "Max deceleration",
            with_time(summary.max_deceleration_m_s2, "m/s²", summary.max_deceleration_time_s),
        ),
        row("burnout-time", "Burnout time", with_unit(burnout.map(|b| b.t_s), "s")),
        row("burnout-altitude", "Burnout altitude", with_unit(burnout.map(|b| b.altitude_m), "m")),
        row(
            "burnout-speed",
            "Burnout speed",
            with_unit(burnout.map(|b| b.velocity_m_s.abs()), "m/s"),
        ),
        Figure {
            exact: summary.flight_time_s,
            ..row("flight-time", "Flight time", with_unit(summary.flight_time_s, "s"))
        },
        row("impact-speed", "Impact speed", with_unit(summary.impact_speed_m_s, "m/s")),
        row("max-mach", "Max Mach", with_time(summary.max_mach, "", summary.max_mach_time_s)),
        row(
            "max-q",
            "Max dynamic pressure",
            with_time(summary.max_dynamic_pressure_pa, "Pa", summary.max_dynamic_pressure_time_s),
        ),
    ];
    if summary.deployment_speed_m_s.is_some() {
        rows.push(row(
            "deployment-speed",
            "Speed at deployment",
            with_unit(summary.deployment_speed_m_s, "m/s"),
        ));
        rows.push(row(
            "descent-rate",
            "Descent rate under parachute",
            with_unit(summary.descent_rate_m_s, "m/s"),
        ));
    }
    for (stage, burnout) in summary.stage_burnouts.iter().enumerate().skip(1) {
        let value =
            format!("{} s, {} m", format_number(burnout.t_s), format_number(burnout.altitude_m));
        rows.push(Figure { id: "stage-burnout", label: stage_label(stage), value, exact: None });
    }
    rows
}

fn stage_label(stage: usize) -> &'static str {
    match stage {
        1 => "Stage 2 burnout",
        2 => "Stage 3 burnout",
        _ => "Stage burnout",
    }
}

/// The summary of `flight`, with the outcome and a note when it is not the current inputs'.
#[component]
pub fn SummaryPanel(
    /// The flight on show.
    flight: Signal<Option<SharedFlight>>,
    /// The control to correct, while the inputs cannot be simulated.
    stale: Signal<Option<String>>,
) -> impl IntoView {
    let outcome = move || flight.get().map(|f| f.flight.outcome);
    let rows = move || {
        let summary = flight.get().map(|f| f.flight.summary.clone()).unwrap_or_default();
        figures(&summary)
            .into_iter()
            .map(|figure| {
                view! {
                    <div class="figure">
                        <dt>{figure.label}</dt>
                        <dd
                            data-testid=format!("summary-{}", figure.id)
                            data-value=figure.exact.map(|v| v.to_string())
                        >
                            {figure.value}
                        </dd>
                    </div>
                }
            })
            .collect_view()
    };
    view! {
        <section class="summary" aria-labelledby="summary-title" data-testid="summary">
            <h2 id="summary-title">"Flight summary"</h2>
            <p
                class="outcome"
                class:warning=move || !matches!(outcome(), Some(Outcome::Landed))
                data-testid="outcome"
                aria-live="polite"
            >
                {move || outcome().map(|o| o.to_string())}
            </p>
            <p class="stale" data-testid="stale-note" hidden=move || stale.get().is_none()>
                {move || {
                    let control = stale.get().unwrap_or_default();
                    match flight.get() {
                        Some(_) => format!("Not the current inputs: this is the last valid flight. Correct \u{201c}{control}\u{201d} to update it."),
                        None => format!("No flight to show yet: correct \u{201c}{control}\u{201d}."),
                    }
                }}
            </p>
            <dl class="figures">{rows}</dl>
        </section>
    }
}
