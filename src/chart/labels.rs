//! Where the markers' labels go, in the backend's pixels, so that they can be read: no label
//! overlaps another, and no event's dashed line runs through a label.
//!
//! The rules, in order:
//! 1. Markers whose lines are closer than [`CLUSTER_CHARS`] characters look like one place on
//!    the chart: they share one label naming them in time order ("Liftoff, Max Q, Burnout").
//! 2. A label goes in the highest row where it fits: right of its last line, else left of its
//!    first, inside the plot and apart from the other labels of its row.
//! 3. Each line rises from the plot's bottom only to its own label's row, so a label in a row
//!    above may pass over it; a label may not pass over a line that reaches its row.
//! 4. Where a label finds no room in any row, it leaves out its least important names
//!    (ending in "…"; the events table lists them all); with no room even for its most
//!    important name, the lines stay unlabelled and stop below the labels they would cross.
//!
//! Labels are placed in time order. The code is plain loops over a handful of markers: sorts
//! and iterator adapters here would cost the page's bundle kilobytes.

use super::markers::{Marker, MarkerKind};
use crate::sim::EventKind;
use std::ops::Range;

/// Lines closer than this many characters of the labels' font share one label: they look like
/// one place, and a label of its own beside each would be a stack of rows.
pub const CLUSTER_CHARS: f64 = 1.5;
/// At most this many rows of labels: more would be a stack to decipher.
const MAX_ROWS: usize = 3;
/// The rows may take up at most this share of the plot's height, so that the flight's line
/// stays readable under them.
const MAX_ROWS_SHARE: f64 = 0.6;
/// Ends a label that leaves names out.
const MORE: char = '…';

/// The space labels are placed in, in the backend's pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LabelSpace {
    /// The plot's left edge.
    pub left_px: f64,
    /// The plot's right edge.
    pub right_px: f64,
    /// The plot's top edge.
    pub top_px: f64,
    /// The plot's bottom edge.
    pub bottom_px: f64,
    /// Width of one character of the labels' font (an upper estimate).
    pub char_px: f64,
    /// Height of a row of labels.
    pub row_px: f64,
}

impl LabelSpace {
    /// How many rows of labels the plot has room for (at least one).
    pub fn rows(&self) -> usize {
        let room = MAX_ROWS_SHARE * (self.bottom_px - self.top_px) / self.row_px.max(1.0);
        (room.floor() as usize).clamp(1, MAX_ROWS)
    }

    /// The top of row `row`.
    pub fn row_top_px(&self, row: usize) -> f64 {
        self.top_px + row as f64 * self.row_px
    }

    /// The space between a line and its label, and between two labels in a row.
    fn gap_px(&self) -> f64 {
        self.char_px / 2.0
    }

    /// Whether a line at `x` runs through (or too close to) text from `left` to `right`.
    fn crosses(&self, x: f64, left: f64, right: f64) -> bool {
        let margin = self.gap_px() / 2.0;
        x > left - margin && x < right + margin
    }
}

/// A label naming one marker or several close ones.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// The text drawn.
    pub text: String,
    /// The markers whose lines it stands beside (indices into the markers, in time order).
    pub markers: Range<usize>,
    /// Its row from the top.
    pub row: usize,
    /// Its left edge, px.
    pub left_px: f64,
    /// Its right edge, px (an upper estimate of the text's width).
    pub right_px: f64,
}

/// The labels of a chart and how far up each marker's line goes.
#[derive(Clone, Debug, PartialEq)]
pub struct Labels {
    /// The labels drawn, in time order.
    pub labels: Vec<Label>,
    /// For each marker, the top of its dashed line, px.
    pub line_tops_px: Vec<f64>,
}

/// How important a marker's name is on the chart, 0 the most: kept longest when a label must
/// leave names out.
fn importance(kind: MarkerKind) -> u8 {
    match kind {
        MarkerKind::Event(EventKind::Apogee) => 0,
        MarkerKind::Event(EventKind::Burnout) => 1,
        MarkerKind::Event(EventKind::Deployment) => 2,
        MarkerKind::MaxQ => 3,
        MarkerKind::Event(EventKind::Ignition) => 4,
        MarkerKind::Event(EventKind::Separation) => 5,
        MarkerKind::Event(EventKind::Liftoff) => 6,
        MarkerKind::Event(EventKind::Landing) => 7,
        MarkerKind::Event(EventKind::RailExit) => 8,
    }
}

/// Runs of markers whose lines are closer than [`CLUSTER_CHARS`] characters to the previous.
fn clusters(x_px: &[f64], char_px: f64) -> Vec<Range<usize>> {
    let mut runs: Vec<Range<usize>> = Vec::new();
    for i in 0..x_px.len() {
        match runs.last_mut() {
            Some(run) if x_px[i] - x_px[i - 1] < CLUSTER_CHARS * char_px => run.end = i + 1,
            _ => runs.push(i..i + 1),
        }
    }
    runs
}

/// The texts a label of `markers[run]` may have, longest first: every name, then fewer and
/// fewer, the least important left out first, ending in "…".
fn texts(markers: &[Marker], run: Range<usize>) -> Vec<String> {
    let mut kept: Vec<usize> = run.collect();
    let full = kept.len();
    let mut texts = Vec::new();
    while !kept.is_empty() {
        let mut text = String::new();
        for &i in &kept {
            if !text.is_empty() {
                text.push_str(", ");
            }
            text.push_str(&markers[i].label);
        }
        if kept.len() < full {
            text.push(MORE);
        }
        texts.push(text);
        // The least important goes next; of equals, the later.
        let mut least = 0;
        for at in 1..kept.len() {
            if importance(markers[kept[at]].kind) >= importance(markers[kept[least]].kind) {
                least = at;
            }
        }
        kept.remove(least);
    }
    texts
}

/// Where the labels of `markers` go, their lines at `x_px` (in time order), in `space`.
pub fn place_labels(markers: &[Marker], x_px: &[f64], space: &LabelSpace) -> Labels {
    let mut labels: Vec<Label> = Vec::new();
    for run in clusters(x_px, space.char_px) {
        for text in texts(markers, run.clone()) {
            if let Some(label) = placed(text, &run, x_px, space, &labels) {
                labels.push(label);
                break;
            }
        }
    }
    let mut line_tops_px = Vec::with_capacity(markers.len());
    for (i, &x) in x_px.iter().enumerate() {
        // Up to its own label's row; unlabelled, to just below the lowest label over it.
        let mut top = space.top_px;
        for label in &labels {
            if label.markers.contains(&i) {
                top = space.row_top_px(label.row);
                break;
            }
            if space.crosses(x, label.left_px, label.right_px) {
                top = top.max(space.row_top_px(label.row + 1));
            }
        }
        line_tops_px.push(top);
    }
    Labels { labels, line_tops_px }
}

/// `text` as the label of `markers[run]` in the first row and on the first side (right, then
/// left) where it stays in the plot, keeps apart from the other labels of its row, and passes
/// over no line that reaches its row nor has its own lines pass through another label.
fn placed(
    text: String,
    run: &Range<usize>,
    x_px: &[f64],
    space: &LabelSpace,
    others: &[Label],
) -> Option<Label> {
    let gap = space.gap_px();
    let width = text.chars().count() as f64 * space.char_px;
    let (first, last) = (x_px[run.start], x_px[run.end - 1]);
    let lines_in = |markers: &Range<usize>, l: f64, r: f64| {
        x_px[markers.clone()].iter().any(|&x| space.crosses(x, l, r))
    };
    for row in 0..space.rows() {
        for (left, right) in [(last + gap, last + gap + width), (first - gap - width, first - gap)]
        {
            let fits = left >= space.left_px
                && right <= space.right_px
                && others.iter().all(|other| {
                    let apart = other.row != row
                        || other.right_px + gap <= left
                        || right + gap <= other.left_px;
                    // Each line reaches every row from its label's down.
                    let not_crossed = other.row > row || !lines_in(&other.markers, left, right);
                    let not_crossing =
                        other.row < row || !lines_in(run, other.left_px, other.right_px);
                    apart && not_crossed && not_crossing
                });
            if fits {
                return Some(Label {
                    text,
                    markers: run.clone(),
                    row,
                    left_px: left,
                    right_px: right,
                });
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(label: &str, kind: MarkerKind) -> Marker {
        Marker { t_s: 0.0, label: label.into(), kind }
    }

    /// A plot `width_px` wide with room for three rows of labels, or one if `one_row`.
    fn space_of(width_px: f64, one_row: bool) -> LabelSpace {
        LabelSpace {
            left_px: 0.0,
            right_px: width_px,
            top_px: 0.0,
            bottom_px: if one_row { 30.0 } else { 200.0 },
            char_px: 7.0,
            row_px: 15.0,
        }
    }

    fn space(width_px: f64) -> LabelSpace {
        space_of(width_px, false)
    }

    #[test]
    fn close_lines_share_one_label_and_far_ones_have_their_own() {
        let markers = [
            at("Liftoff", MarkerKind::Event(EventKind::Liftoff)),
            at("Max Q", MarkerKind::MaxQ),
            at("Burnout", MarkerKind::Event(EventKind::Burnout)),
            at("Apogee", MarkerKind::Event(EventKind::Apogee)),
        ];
        let placed = place_labels(&markers, &[0.0, 8.0, 9.0, 300.0], &space(400.0));
        let texts: Vec<&str> = placed.labels.iter().map(|l| l.text.as_str()).collect();
        assert_eq!(texts, ["Liftoff, Max Q, Burnout", "Apogee"]);
        assert_eq!(placed.labels[0].markers, 0..3);
        assert!(placed.labels.iter().all(|l| l.row == 0));
        assert_eq!(placed.line_tops_px, [0.0; 4]);
    }

    #[test]
    fn a_label_that_would_pass_over_a_line_reaching_its_row_goes_a_row_lower() {
        let markers = [
            at("Burnout", MarkerKind::Event(EventKind::Burnout)),
            at("Apogee", MarkerKind::Event(EventKind::Apogee)),
        ];
        // Burnout's label (49 px) would reach past Apogee's line 30 px further on.
        let placed = place_labels(&markers, &[100.0, 130.0], &space(400.0));
        let rows: Vec<usize> = placed.labels.iter().map(|l| l.row).collect();
        assert_eq!(rows, [0, 1]);
        assert_eq!(placed.line_tops_px, [0.0, 15.0], "Apogee's line stops at its own row");
        // At the right end a label goes left of its line.
        let end = place_labels(&markers[..1], &[395.0], &space(400.0));
        assert!(end.labels[0].right_px < 395.0, "{:?}", end.labels);
    }

    #[test]
    fn without_room_a_label_leaves_out_its_least_important_names_then_all() {
        let markers = [
            at("Liftoff", MarkerKind::Event(EventKind::Liftoff)),
            at("Burnout", MarkerKind::Event(EventKind::Burnout)),
            at("Apogee", MarkerKind::Event(EventKind::Apogee)),
        ];
        let x = [10.0, 12.0, 14.0];
        // "Liftoff, Burnout, Apogee" is 24 characters, 168 px.
        let texts = |width| -> Vec<String> {
            let space = space_of(width, true);
            place_labels(&markers, &x, &space).labels.into_iter().map(|l| l.text).collect()
        };
        assert_eq!(texts(200.0), ["Liftoff, Burnout, Apogee"]);
        // In one row only: no room for two labels either.
        assert_eq!(texts(150.0), ["Burnout, Apogee…"]);
        assert_eq!(texts(80.0), ["Apogee…"]);
        assert!(texts(40.0).is_empty());
    }
}
