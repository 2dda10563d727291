//! Charts of a flight, drawn with plotters on any `DrawingBackend`: a canvas in the browser,
//! an SVG string in native tests.
//!
//! [`FlightSeries`] prepares the points of all three charts in one pass (a pure function,
//! thinned to the pixels available); [`draw_chart`] draws one quantity against time with its title, axis labels, units, grid and
//! the burnout and apogee markers.

mod draw;
mod series;

pub use draw::{draw_chart, ChartStyle};
pub use series::{FlightSeries, Quantity};
