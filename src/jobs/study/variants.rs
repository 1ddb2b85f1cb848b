//! `gaitcam study variants` (the study's PGO variants walked side by side) and `gaitcam study release`
//! (the foot release's start and duration swept), from `stages::walk::variants`.

use super::failure::StudyJobError;
use crate::design::Design;
use crate::io::output::{check_json, write_atomic};
use crate::io::plot::render_svg;
use crate::math::dynamics::settings::Variant;
use crate::render::charts::variants::variants_chart;
use crate::render::text::variants::{release_text, variants_text};
use crate::stages::walk::variants::{compare, release_sweep, ReleaseRow, VariantRow};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The most release starts or durations of one sweep.
pub const MAX_RELEASE_TIMINGS: usize = 50;

/// The variants walked, as `--format json` prints them.
#[derive(Debug, Serialize)]
pub struct Variants {
    /// The design.
    pub design: String,
    /// One row per variant.
    pub variants: Vec<VariantRow>,
    /// Where the chart was drawn, if asked.
    #[serde(skip)]
    pub plot: Option<PathBuf>,
}

impl Variants {
    /// The table for people.
    pub fn text(&self) -> String {
        variants_text(&self.variants)
    }

    /// True when every variant walks.
    pub fn all_walk(&self) -> bool {
        self.variants.iter().all(|r| r.diverged.is_none())
    }
}

/// Every variant of `design` walked, the bar chart of power ratio and peak hip moment drawn to `plot`
/// when given.
pub fn variants(design: &Design, plot: Option<&Path>) -> Result<Variants, StudyJobError> {
    let rows = compare(design)?;
    if let Some(path) = plot {
        let chart = variants_chart(&design.name, &rows);
        write_atomic(path, render_svg(&chart)?.as_bytes(), true)?;
    }
    // The typed rows checked: a JSON value would turn a non-finite number into null.
    check_json("the variants study", &rows)?;
    Ok(Variants {
        design: design.name.clone(),
        variants: rows,
        plot: plot.map(Path::to_path_buf),
    })
}

/// A release sweep, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct Release {
    /// The design.
    pub design: String,
    /// One row per timing.
    pub timings: Vec<ReleaseRow>,
    /// The variant walked (its name).
    pub variant: &'static str,
    /// The variant walked.
    #[serde(skip)]
    pub walked: Variant,
    /// The orthosis' stroke, m (the text's clearance reference).
    #[serde(skip)]
    pub stroke_m: f64,
}

impl Release {
    /// The table for people.
    pub fn text(&self) -> String {
        release_text(&self.design, self.walked, self.stroke_m, &self.timings)
    }
}

/// The release of `variant` of `design` started at each of `starts` and lasting each of `durations`
/// (stride fractions of the leg's own cycle), the swing taken as the stride after `gait.toe-off`.
pub fn release(
    design: &Design,
    variant: Variant,
    starts: &[f64],
    durations: &[f64],
) -> Result<Release, StudyJobError> {
    let swing = 1.0 - design.gait.toe_off_fraction;
    let rows = release_sweep(design, variant, starts, durations, swing)?;
    check_json("the release study", &rows)?;
    Ok(Release {
        design: design.name.clone(),
        timings: rows,
        variant: variant.name(),
        walked: variant,
        stroke_m: design.dynamics.orthosis.stroke_m,
    })
}

/// Refuses a list of release starts (`durations` false) or durations that is not stride fractions in
/// (0, 1) (a start may be 0), or longer than [`MAX_RELEASE_TIMINGS`]; `name` is the list's option.
pub fn check_timings(name: &str, list: &[f64], durations: bool) -> Result<(), StudyJobError> {
    if let Some(bad) = list
        .iter()
        .find(|x| !(x.is_finite() && **x >= 0.0 && **x < 1.0) || (durations && **x <= 0.0))
    {
        return Err(StudyJobError::ReleaseTimings(format!(
            "{name}: every value must be a stride fraction in (0, 1), got {bad}"
        )));
    }
    if list.len() > MAX_RELEASE_TIMINGS {
        return Err(StudyJobError::ReleaseTimings(format!(
            "{name}: at most {MAX_RELEASE_TIMINGS} values, got {}",
            list.len()
        )));
    }
    Ok(())
}
