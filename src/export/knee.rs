//! The knee cams' drawings after the hip cams': the same files, named after the knee, for a design with
//! a `[knee-cam]` whose cams could be made.

use super::{export_cams, DrawingChecks, Export, ExportError, ExportOptions};
use crate::design::Design;

/// The hip cams' drawings with the knee cams' after them, when the design has knee cams that could be
/// made (knee cams that cannot be made have no drawings; the run's summary says why).
pub fn with_knee_cams(
    design: &Design,
    knee: Option<&crate::stages::analysis::KneeCams>,
    checks: &DrawingChecks,
    options: &ExportOptions,
    mut hip: Export,
) -> Result<Export, ExportError> {
    if let Some((k, stage)) = knee.and_then(|k| k.cams.as_ref().ok().map(|s| (k, s))) {
        hip.append(export_cams(
            design,
            &k.trajectories,
            stage,
            checks,
            options,
        )?);
    }
    Ok(hip)
}
