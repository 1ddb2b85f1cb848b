//! SVG charts (plotters' SVG backend): trajectories, cam profiles, pressure angle, forces.
//!
//! A [`Chart`] is data only: title, axis labels with units, and named series. [`render_svg`] draws it
//! with axes, grid and legend and returns the SVG text; the caller decides where it goes. The same chart
//! always gives the same bytes.

mod chart;
mod svg;

pub use chart::{Chart, Mark, PlotError, Series};
pub use svg::{render_svg, render_svg_stack, WARNING};
