//! The tolerance study (`gaitcam study tolerance`): manufacturing tolerances of the links, pivots, cam
//! profile, roller and guide, and what they do to the hip curve (docs/tolerance.md).
//!
//! - `as_built`: the as-built machine (deviations applied, the roller on the displaced pitch curve,
//!   the loop closed) and the linearized loop's sensitivities.
//! - `monte_carlo`: per-sample seeded draws and one machine's hip-curve error.
//! - `corners`: the worst-case corners (all 2^k).
//! - `sensitivity`: the ranking of the tolerances, checked by central differences.
//! - `statistics`: quantiles and the histogram.
//! - `study`: the study itself and its report (its text, CSV and SVG: `render::text::tolerance`,
//!   `render::charts::tolerance`).

pub mod as_built;
pub mod corners;
pub mod monte_carlo;
pub mod sensitivity;
pub mod statistics;
pub mod study;

#[cfg(test)]
mod tests;

pub use as_built::{AsBuilt, AsBuiltStop, Deviations, Feature, LegCam, Pose};
pub use monte_carlo::Draws;
pub use sensitivity::Sensitivity;
pub use statistics::{Histogram, Quantiles};
pub use study::{
    tolerance_study, BandPoint, SampleFigures, SampleRow, ToleranceSettings, ToleranceStudy,
    WorstCase, MAX_TOLERANCE_SAMPLES,
};
