//! Charts of a flight, drawn with plotters on any `DrawingBackend`: a canvas in the browser,
//! an SVG string in native tests.
//!
//! [`thinned_points`] prepares a chart's points (a pure function, thinned to the pixels
//! available); [`draw_chart`] draws them against time with the chart's title, axis labels,
//! units, grid and a marker at every event ([`markers`]).

mod analysis;
mod describe;
mod draw;
mod ground;
mod labels;
mod markers;
mod report;
mod rocket_drawing;
mod series;

pub use analysis::{
    draw_error_curves, draw_histogram, draw_sweep, ErrorCurves, HistogramData, SweepAxis,
    SweepCurve,
};
pub use describe::{describe, describe_view, table_rows, GroundView, TableRow};
pub use draw::{
    draw_chart, line_css, text_scale_for_width, ChartLine, ChartStyle, Drawn, LineLook, PlotFrame,
};
pub use ground::{draw_side_view, draw_top_view, GroundFlight, TopMarks};
pub use labels::{place_labels, Label, LabelSpace, Labels};
pub use markers::{markers, Marker, MarkerKind};
pub use report::{draw_report, report_height_css, ReportContent, ReportFlight};
pub use rocket_drawing::{body_outline, draw_rocket, fin_outline, nose_radius_m, Stations};
pub use series::{
    path_speed_points, thinned_pairs, thinned_points, track_value_at, value_at, Quantity,
};

#[cfg(test)]
mod label_tests;
