//! A dispersion's result in words: the page's summary and `rocket-sim dispersion`'s text, with
//! the lines they share (each quantity's spread, the share within a target) written once.

use super::dispersion::DispersionSpec;
use super::stats::Stats;
use crate::sim::{
    format_number, DispersionOutcome, DispersionRecord, LandingSpread, Spread, Units,
};
use crate::units::Dimension;

impl From<&Spread> for Stats {
    fn from(spread: &Spread) -> Stats {
        Stats {
            count: spread.count as usize,
            mean: spread.mean,
            std_dev: spread.std_dev,
            p5: spread.p5,
            p95: spread.p95,
            min: spread.min,
            max: spread.max,
        }
    }
}

/// "Apogee: mean 40 085 m, standard deviation 2 019 m, 5–95 %: 36 826 to 43 481 m".
pub fn spread_line(what: &str, stats: &Stats, dimension: Dimension, units: Units) -> String {
    format!(
        "{what}: mean {}, standard deviation {}, 5–95 %: {} to {}",
        dimension.format(stats.mean, units),
        dimension.format(stats.std_dev, units),
        format_number(dimension.shown(stats.p5, units)),
        dimension.format(stats.p95, units)
    )
}

/// "Within 1 000 m of 40 000 m: 37.6 % of the flights that flew."
pub fn within_line(tolerance_m: f64, target_m: f64, share: f64, units: Units) -> String {
    format!(
        "Within {} of {}: {} % of the flights that flew.",
        Dimension::Length.format(tolerance_m, units),
        Dimension::Length.format(target_m, units),
        format_number(100.0 * share)
    )
}

/// Where the flights landed, in `units`: "Landing: mean 312 m east and 4 m north of the pad;
/// 95 % ellipse 180 × 40 m, its long axis along 84°, holds 95.2 % of the landings; farthest
/// 520 m.", and the share within the field if one was set.
pub fn landing_lines(spread: &LandingSpread, field_radius_m: f64, units: Units) -> Vec<String> {
    let length = |value: f64| Dimension::Length.format(value, units);
    let mut lines = vec![format!(
        "Landing: mean {} east and {} north of the pad; 95 % ellipse {} × {}, its long axis \
         along {}°, holds {} % of the landings; farthest {}.",
        length(spread.mean_east_m),
        length(spread.mean_north_m),
        format_number(Dimension::Length.shown(spread.ellipse_major_m, units)),
        length(spread.ellipse_minor_m),
        format_number(spread.ellipse_bearing_deg.round()),
        format_number(100.0 * spread.share_in_ellipse),
        length(spread.farthest_m),
    )];
    if let Some(share) = spread.share_within_field {
        lines.push(format!(
            "Within {} of the pad: {} % of the landings.",
            length(field_radius_m),
            format_number(100.0 * share)
        ));
    }
    lines
}

/// The page's summary of `outcome`, run with `settings`, in `units`: the run (with how fast it
/// went in this browser), the apogee's and the flight time's spread, the share within the
/// target.
pub fn page_summary(
    outcome: &DispersionOutcome,
    settings: &DispersionRecord,
    units: Units,
) -> Vec<String> {
    let flights = outcome.apogee_m.count + outcome.refused;
    let rate = f64::from(flights) / outcome.elapsed_s.max(1e-9);
    let spread = |what: &str, spread: Option<&Spread>, dimension: Dimension| match spread {
        Some(s) => spread_line(what, &Stats::from(s), dimension, units),
        None => format!("{what}: no flight flew"),
    };
    let mut lines = vec![
        format!(
            "{} flights (seed {}) in {} s, {} flights a second; {} refused.",
            format_number(f64::from(flights)),
            settings.seed,
            format_number(outcome.elapsed_s),
            format_number(rate.round()),
            outcome.refused
        ),
        spread("Apogee", Some(&outcome.apogee_m), Dimension::Length),
        spread("Flight time", outcome.flight_time_s.as_ref(), Dimension::Time),
    ];
    if let Some(share) = outcome.share_within_target {
        lines.push(within_line(settings.tolerance_m, settings.target_apogee_m, share, units));
    }
    if let Some(landing) = &outcome.landing {
        lines.extend(landing_lines(landing, settings.field_radius_m, units));
    }
    lines
}

/// A share of the flights within a tolerance of a target apogee.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Within {
    /// The target apogee, m.
    pub target_m: f64,
    /// The tolerance around it, m.
    pub tolerance_m: f64,
    /// The share of the flights that flew within it, 0 to 1.
    pub share: f64,
}

/// `rocket-sim dispersion`'s text, SI, one line each, every line ended: the run of `spec`
/// with `refused` flights refused, the apogee's and the flight time's statistics (`None`: no
/// flight) and the share `within` a target.
pub fn command_line_text(
    spec: &DispersionSpec,
    refused: usize,
    apogee: Option<&Stats>,
    flight_time: Option<&Stats>,
    within: Option<Within>,
) -> String {
    let line = |what: &str, stats: Option<&Stats>, dimension: Dimension| match stats {
        Some(stats) => spread_line(what, stats, dimension, Units::Si) + "\n",
        None => format!("{what}: no flight\n"),
    };
    let mut text = format!(
        "{} flights (seed {}), {} refused.\n",
        format_number(spec.flights as f64),
        spec.seed,
        refused
    );
    text.push_str(&line("Apogee", apogee, Dimension::Length));
    text.push_str(&line("Flight time", flight_time, Dimension::Time));
    if let Some(w) = within {
        text.push_str(&within_line(w.tolerance_m, w.target_m, w.share, Units::Si));
        text.push('\n');
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::dispersion::{fly, outcome_of, record_of, Collected};
    use crate::analysis::stats::share_within;
    use crate::sim::Scenario;

    /// The command line's text of `collected`, as `rocket-sim dispersion` computes it.
    fn cli_text(
        spec: &DispersionSpec,
        collected: &Collected,
        target: Option<(f64, f64)>,
    ) -> String {
        let within = target.map(|(target_m, tolerance_m)| Within {
            target_m,
            tolerance_m,
            share: share_within(&collected.apogees_m, target_m, tolerance_m),
        });
        let apogee = Stats::of(&collected.apogees_m);
        let time = Stats::of(&collected.flight_times_s);
        command_line_text(spec, collected.refused, apogee.as_ref(), time.as_ref(), within)
    }

    #[test]
    fn the_page_and_the_command_line_say_the_same_of_the_same_flights() {
        let spec = DispersionSpec { flights: 200, ..DispersionSpec::default() };
        let mut collected = Collected::default();
        collected.add(&fly(&Scenario::default(), &spec, 0..spec.flights));
        let record = record_of(&spec, 40_000.0, 1000.0);
        let outcome = outcome_of(&collected, &record, 0.25).unwrap();
        let page = page_summary(&outcome, &record, Units::Si);
        let cli = cli_text(&spec, &collected, Some((40_000.0, 1000.0)));
        let cli: Vec<&str> = cli.lines().collect();
        assert_eq!(page[1..], cli[1..], "all but the first line");
        assert_eq!(cli[0], "200 flights (seed 1), 0 refused.");
        assert_eq!(page[0], "200 flights (seed 1) in 0.25 s, 800 flights a second; 0 refused.");
        let apogee = Stats::of(&collected.apogees_m).unwrap();
        assert_eq!(
            cli[1],
            format!(
                "Apogee: mean {} m, standard deviation {} m, 5–95 %: {} to {} m",
                format_number(apogee.mean),
                format_number(apogee.std_dev),
                format_number(apogee.p5),
                format_number(apogee.p95)
            )
        );
        assert!(cli[3].starts_with("Within 1 000 m of 40 000 m: "), "{}", cli[3]);
    }

    #[test]
    fn the_page_says_its_figures_in_its_units() {
        let stats = Stats {
            count: 2,
            mean: 3048.0,
            std_dev: 30.48,
            p5: 304.8,
            p95: 6096.0,
            min: 0.0,
            max: 1.0,
        };
        assert_eq!(
            spread_line("Apogee", &stats, Dimension::Length, Units::UsCustomary),
            "Apogee: mean 10 000 ft, standard deviation 100 ft, 5–95 %: 1 000 to 20 000 ft"
        );
        assert_eq!(
            within_line(304.8, 3048.0, 0.5, Units::UsCustomary),
            "Within 1 000 ft of 10 000 ft: 50 % of the flights that flew."
        );
    }

    #[test]
    fn no_flight_is_said_in_each_ones_words() {
        let spec = DispersionSpec { flights: 3, ..DispersionSpec::default() };
        let refused = Collected { refused: 3, ..Collected::default() };
        let text = cli_text(&spec, &refused, None);
        assert_eq!(
            text,
            "3 flights (seed 1), 3 refused.\nApogee: no flight\nFlight time: no flight\n"
        );
        let mut collected = Collected::default();
        collected.add(&fly(&Scenario::default(), &spec, 0..3));
        let record = record_of(&spec, 0.0, 10.0);
        let outcome = outcome_of(&collected, &record, 1.0).unwrap();
        let landed_none = DispersionOutcome { flight_time_s: None, ..outcome };
        let page = page_summary(&landed_none, &record, Units::Si);
        assert_eq!(page.len(), 3, "no target, no share");
        assert_eq!(page[2], "Flight time: no flight flew");
    }
}
