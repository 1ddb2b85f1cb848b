//! A chart as data: title, axis labels with units, named series and how each is drawn.

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// A line through the points.
    Line,
    /// Small circles at the points (measured data).
    Points,
    /// A dashed line (limits).
    Dashed,
    /// Separate straight segments, the points taken in pairs (start, end): bars of a timeline, links
    /// of a stick figure. One colour and one legend entry for all.
    Segments,
}

/// One named series of (x, y) points.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points, in axis units.
    pub points: Vec<(f64, f64)>,
    /// How to draw it.
    pub mark: Mark,
    /// Drawn in the warning colour ([`super::WARNING`]): a limit, the stretch that violates it, its peak.
    pub warning: bool,
}

impl Series {
    /// The same series in the warning colour.
    pub fn warning(self) -> Self {
        Series {
            warning: true,
            ..self
        }
    }

    /// A line series.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            mark: Mark::Line,
            warning: false,
        }
    }
    /// A point series.
    pub fn points(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            mark: Mark::Points,
            warning: false,
        }
    }
    /// Separate segments from consecutive point pairs.
    pub fn segments(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            mark: Mark::Segments,
            warning: false,
        }
    }
    /// A dashed series (for limits).
    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            mark: Mark::Dashed,
            warning: false,
        }
    }
}

/// A chart: labels say their units, e.g. "hip angle (deg)".
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
    /// Equal scales on both axes (for cam profiles).
    pub equal_aspect: bool,
}

/// Why a chart could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw the chart \"{title}\": {reason}")]
pub struct PlotError {
    /// The chart's title.
    pub title: String,
    /// What went wrong.
    pub reason: String,
}
