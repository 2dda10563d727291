//! Words for what a chart shows, for a screen reader ("Altitude against time: apogee
//! 40 070 m at 130.2 s"; off the vertical with where it goes over the ground), and the
//! flight's samples thinned to a table a person can read.

use super::series::Quantity;
use crate::sim::{format_number, Event, Flight, Sample, Summary, Units};
use crate::units::{compass_point, Dimension};

/// A sentence saying what the chart of `quantity` shows for `flight`: its extremes with
/// their times, in `units`, and how many pinned flights are drawn beside it.
pub fn describe(flight: &Flight, quantity: Quantity, units: Units, pinned: usize) -> String {
    let summary = &flight.summary;
    let at = |value: f64, dimension: Dimension, t_s: f64| {
        format!("{} at {} s", dimension.format(value, units), format_number(t_s))
    };
    let facts = match quantity {
        Quantity::Altitude => match summary.apogee_time_s {
            Some(t_s) => format!("apogee {}", at(summary.apogee_m, Dimension::Length, t_s)),
            None => "the rocket stays on the pad".to_string(),
        },
        Quantity::Velocity => {
            let max = at(summary.max_speed_m_s, Dimension::Speed, summary.max_speed_time_s);
            match summary.impact_speed_m_s {
                Some(impact) => {
                    format!("max speed {max}, impact {}", Dimension::Speed.format(impact, units))
                }
                None => format!("max speed {max}"),
            }
        }
        Quantity::Acceleration => format!(
            "max acceleration {}, max deceleration {}",
            at(
                summary.max_acceleration_m_s2,
                Dimension::Acceleration,
                summary.max_acceleration_time_s
            ),
            at(
                summary.max_deceleration_m_s2,
                Dimension::Acceleration,
                summary.max_deceleration_time_s
            )
        ),
        Quantity::Mach => {
            format!(
                "max {}",
                at(summary.max_mach, Dimension::Dimensionless, summary.max_mach_time_s)
            )
        }
        Quantity::DynamicPressure => format!(
            "max {}",
            at(
                summary.max_dynamic_pressure_pa,
                Dimension::Pressure,
                summary.max_dynamic_pressure_time_s
            )
        ),
    };
    let beside = match pinned {
        0 => String::new(),
        1 => ", beside 1 pinned flight".to_string(),
        n => format!(", beside {n} pinned flights"),
    };
    let (title, ground) = match flight.track.is_empty() {
        true => (quantity.title().to_string(), String::new()),
        false => (off_vertical_title(quantity), over_the_ground(quantity, summary, units)),
    };
    format!("{title} against time: {facts}{ground}{beside}")
}

/// The chart's title off the vertical: the components it shows, and the second line.
fn off_vertical_title(quantity: Quantity) -> String {
    match quantity {
        Quantity::Velocity => "Vertical velocity and speed along the path".to_string(),
        Quantity::Acceleration => "Vertical acceleration".to_string(),
        _ => quantity.title().to_string(),
    }
}

/// What a flight off the vertical adds to the altitude chart's words: where the apogee and
/// the landing are from the pad.
fn over_the_ground(quantity: Quantity, summary: &Summary, units: Units) -> String {
    if quantity != Quantity::Altitude {
        return String::new();
    }
    let mut words = String::new();
    if let Some(distance_m) = summary.apogee_distance_m {
        let place = place(distance_m, summary.apogee_bearing_deg, units);
        words.push_str(&format!(", {place} from the pad"));
    }
    if let Some(distance_m) = summary.landing_distance_m {
        let place = place(distance_m, summary.landing_bearing_deg, units);
        words.push_str(&format!(", landing {place} from the pad"));
    }
    words
}

/// "120 m towards 75° (E)", or "0 m" over the pad.
fn place(distance_m: f64, bearing_deg: Option<f64>, units: Units) -> String {
    let distance = Dimension::Length.format(distance_m, units);
    match bearing_deg {
        Some(b) => {
            format!("{distance} towards {}° ({})", format_number(b.round()), compass_point(b))
        }
        None => distance,
    }
}

/// The side and top views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GroundView {
    /// Altitude against the distance from the pad along the line to the landing point.
    Side,
    /// The ground track, north up.
    Top,
}

/// A sentence saying what `view` of a flight off the vertical shows, for a screen reader.
pub fn describe_view(view: GroundView, summary: &Summary, units: Units) -> String {
    let length = |m: f64| Dimension::Length.format(m, units);
    match view {
        GroundView::Side => format!(
            "Side view: altitude against the distance from the pad along the line to the landing point. The apogee, {}, is {} from the pad; the farthest point is {} away.",
            length(summary.apogee_m),
            place(summary.apogee_distance_m.unwrap_or(0.0), summary.apogee_bearing_deg, units),
            length(summary.max_horizontal_distance_m)
        ),
        GroundView::Top => match (summary.landing_east_m, summary.landing_north_m) {
            (Some(east), Some(north)) => format!(
                "Top view, north up: the ground track from the pad to the landing point, {} east and {} north of the pad, {} from it.",
                length(east),
                length(north),
                place(summary.landing_distance_m.unwrap_or(0.0), summary.landing_bearing_deg, units)
            ),
            _ => "Top view, north up: the ground track from the pad.".to_string(),
        },
    }
}

/// One row of the samples table: a sample, and the events logged at it.
#[derive(Clone, Debug, PartialEq)]
pub struct TableRow {
    /// The sample.
    pub sample: Sample,
    /// Labels of the events at this sample ("Burnout"), empty for most rows.
    pub events: Vec<&'static str>,
}

/// About `rows` of `flight`'s samples for a table: evenly spaced in sample order, with the
/// first and last and every event's sample kept, in time order.
pub fn table_rows(flight: &Flight, rows: usize) -> Vec<TableRow> {
    let samples = &flight.samples;
    let every = samples.len().div_ceil(rows.max(2)).max(1);
    let is_event = |sample: &Sample| flight.events.iter().any(|e| e.at == *sample);
    samples
        .iter()
        .enumerate()
        .filter(|(i, s)| i % every == 0 || *i + 1 == samples.len() || is_event(s))
        .map(|(_, sample)| TableRow { sample: *sample, events: events_at(&flight.events, sample) })
        .collect()
}

fn events_at(events: &[Event], sample: &Sample) -> Vec<&'static str> {
    events.iter().filter(|e| e.at == *sample).map(|e| e.kind.label()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::{simulate, Inputs};

    #[test]
    fn a_description_names_the_extremes_with_units_and_times() {
        let flight = simulate(&Inputs::default()).unwrap();
        let altitude = describe(&flight, Quantity::Altitude, Units::Si, 0);
        let apogee = format_number(flight.summary.apogee_m);
        assert!(altitude.starts_with("Altitude against time: apogee "), "{altitude}");
        assert!(altitude.contains(&format!("{apogee} m at ")), "{altitude}");
        let velocity = describe(&flight, Quantity::Velocity, Units::UsCustomary, 2);
        assert!(velocity.contains("ft/s") && velocity.ends_with("beside 2 pinned flights"));
        let stays = simulate(&Inputs { thrust_n: 100.0, ..Inputs::default() }).unwrap();
        assert!(describe(&stays, Quantity::Altitude, Units::Si, 0).contains("stays on the pad"));
    }

    #[test]
    fn off_the_vertical_the_words_say_where_it_goes_and_vertical_flights_read_as_before() {
        let vertical = simulate(&Inputs::default()).unwrap();
        let words = describe(&vertical, Quantity::Altitude, Units::Si, 0);
        assert!(!words.contains("from the pad") && !words.contains("towards"), "{words}");
        let velocity = describe(&vertical, Quantity::Velocity, Units::Si, 0);
        assert!(velocity.starts_with("Velocity against time: max speed "), "{velocity}");
        let tilted = crate::chart::series::tests::tilted_launch();
        let s = &tilted.summary;
        let altitude = describe(&tilted, Quantity::Altitude, Units::Si, 1);
        let landing = format!(
            "landing {} m towards 90° (E) from the pad",
            format_number(s.landing_distance_m.unwrap())
        );
        assert!(altitude.contains(&landing), "{altitude}");
        assert!(altitude.ends_with("beside 1 pinned flight"), "{altitude}");
        let velocity = describe(&tilted, Quantity::Velocity, Units::Si, 0);
        assert!(velocity.starts_with("Vertical velocity and speed along the path against time"));
        let top = describe_view(GroundView::Top, s, Units::UsCustomary);
        assert!(
            top.contains(" ft east and ") && top.contains("ft towards 90° (E) from it"),
            "{top}"
        );
        let side = describe_view(GroundView::Side, s, Units::Si);
        assert!(side.contains("towards 90° (E) from the pad"), "{side}");
    }

    #[test]
    fn the_table_is_thinned_but_keeps_the_ends_and_every_event() {
        let flight = simulate(&Inputs { dt_s: 0.01, ..Inputs::default() }).unwrap();
        let rows = table_rows(&flight, 50);
        assert!(rows.len() >= 50 && rows.len() <= 50 + 2 + flight.events.len(), "{}", rows.len());
        assert_eq!(rows[0].sample, flight.samples[0]);
        assert_eq!(rows.last().unwrap().sample, *flight.samples.last().unwrap());
        let labelled: usize = rows.iter().map(|r| r.events.len()).sum();
        assert_eq!(labelled, flight.events.len());
        assert!(rows.windows(2).all(|w| w[0].sample.t_s <= w[1].sample.t_s));
    }
}
