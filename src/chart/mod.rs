//! Charts of a flight, drawn with plotters on any `DrawingBackend`: a canvas in the browser,
//! an SVG string in native tests.
//!
//! [`thinned_points`] prepares a chart's points (a pure function, thinned to the pixels
//! available); [`draw_chart`] draws them against time with the chart's title, axis labels,
//! units, grid and a marker at every event ([`markers`]).

mod draw;
mod markers;
mod series;

pub use draw::{draw_chart, ChartStyle};
pub use markers::{label_places, markers, LabelPlace, Marker, MarkerKind};
pub use series::{thinned_points, Quantity};
