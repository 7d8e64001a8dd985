//! The common form of the checks' panels: linear axes, one heating case,
//! symbols not joined.

use crate::output::{Legend, Mark, Panel, Point, Series};
use crate::stats::Estimate;

/// `e` at `x`, with its error.
pub(super) fn point(x: f64, e: Estimate) -> Point {
    Point::new(x, e)
}

/// The horizontal line at `y` over `[from, to]`.
pub(super) fn level(y: f64, from: f64, to: f64) -> Vec<Point> {
    vec![Point::exact(from, y), Point::exact(to, y)]
}

pub(super) fn series(
    name: &str,
    label: impl Into<String>,
    color: usize,
    mark: Mark,
    points: Vec<Point>,
) -> Series {
    Series::new(name, Some(label.into()), color, mark, points).case(1.0)
}

/// A panel with `[x, y]` labels and ranges, no notes, the legend upper
/// right.
pub(super) fn panel(
    id: &str,
    title: String,
    labels: [&str; 2],
    ranges: [(f64, f64); 2],
    series: Vec<Series>,
) -> Panel {
    Panel {
        id: id.into(),
        title,
        x_label: labels[0].into(),
        y_label: labels[1].into(),
        x_log: false,
        y_log: false,
        x_range: ranges[0],
        y_range: ranges[1],
        series,
        notes: Vec::new(),
        legend: Legend::UpperRight,
        equal_aspect: false,
    }
}
