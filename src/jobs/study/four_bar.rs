//! `gaitcam study four-bar`: a four-bar hip drive (the older prototype's) against the design's hip
//! trajectory of one leg (`study::four_bar_drive`).

use super::failure::StudyJobError;
use crate::core::legs::Leg;
use crate::core::tolerance;
use crate::design::Design;
use crate::io::output::{check_json, write_atomic};
use crate::math::kinematics::GrashofClass;
use crate::render::charts::study::four_bar_svg;
use crate::render::text::study::four_bar_csv;
use crate::render::text::study::four_bar_text;
use crate::render::text::study::serde_name;
use crate::stages::cam::{stride_fractions, CamSettings};
use crate::stages::trajectory::hip_trajectories;
use crate::study::{fit_phase, DriveComparison, DriveStop, FourBarDrive, FourBarTarget};
use serde::Serialize;
use std::path::PathBuf;

/// What to compare.
#[derive(Debug, Clone)]
pub struct FourBarRequest {
    /// The drive (its links checked: `FourBar::validate`).
    pub drive: FourBarDrive,
    /// Fit the crank phase and rocker offset by least squares (the drive's are ignored).
    pub fit_phase: bool,
    /// The leg whose trajectory is the target, when not the design's data leg.
    pub leg: Option<Leg>,
    /// Draw the drive against the target to this SVG file.
    pub plot: Option<PathBuf>,
}

/// A drive that could not be evaluated, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct FourBarStopped {
    /// The design.
    pub design: String,
    /// Where and why it stopped.
    pub diagnostic: DriveStop,
    /// The links' Grashof class.
    pub grashof: GrashofClass,
    /// The leg.
    pub leg: Leg,
    /// Why, in words.
    pub reason: String,
    /// Always false.
    pub solved: bool,
}

/// A drive compared with the target, as `--format json` prints it.
#[derive(Debug, Serialize)]
pub struct FourBarCompared {
    /// The comparison (the drive, fitted when asked).
    pub comparison: DriveComparison,
    /// The design.
    pub design: String,
    /// The phase and offset were fitted.
    pub fitted: bool,
    /// The leg.
    pub leg: Leg,
    /// Always true.
    pub solved: bool,
    /// Where the drive was drawn, if asked.
    #[serde(skip)]
    pub plot: Option<PathBuf>,
}

impl FourBarCompared {
    /// The comparison for people.
    pub fn text(&self) -> String {
        let c = &self.comparison;
        four_bar_text(&self.design, self.leg, &c.drive, c, self.fitted)
    }

    /// The curves, one row per sample.
    pub fn csv(&self) -> String {
        four_bar_csv(&self.comparison)
    }
}

/// How the comparison ended.
#[derive(Debug)]
pub enum FourBar {
    /// The drive does not assemble somewhere on the cycle (exit 1).
    Stopped {
        /// The diagnostic.
        stopped: FourBarStopped,
        /// Why, in one line.
        message: String,
    },
    /// Compared.
    Compared(Box<FourBarCompared>),
}

/// The drive of `request` against `design`'s hip trajectory.
pub fn four_bar(design: &Design, request: &FourBarRequest) -> Result<FourBar, StudyJobError> {
    let traj = hip_trajectories(design)?;
    let mut ts = stride_fractions(&CamSettings::from_design(design));
    // A closed sampling repeats t = 0 at t = 1: count it once.
    if ts.len() > 1 && (ts[ts.len() - 1] - 1.0).abs() <= tolerance::STRIDE_FRACTION {
        ts.pop();
    }
    let leg = request.leg.unwrap_or(design.gait.data_leg);
    let target = FourBarTarget::from_trajectory(traj.leg(leg), &ts)?;
    let drive = &request.drive;
    let result = if request.fit_phase {
        fit_phase(drive, &target).and_then(|d| d.compare(&target))
    } else {
        drive.compare(&target)
    };
    let four_bar = drive.four_bar;
    let comparison = match result {
        Ok(c) => c,
        Err(stop) => {
            return Ok(FourBar::Stopped {
                message: format!(
                    "four-bar drive (Grashof class {}): {stop}",
                    serde_name(&four_bar.grashof())
                ),
                stopped: FourBarStopped {
                    design: design.name.clone(),
                    diagnostic: stop,
                    grashof: four_bar.grashof(),
                    leg,
                    reason: stop.to_string(),
                    solved: false,
                },
            })
        }
    };
    check_json("the four-bar drive", &comparison)?;
    if let Some(path) = &request.plot {
        write_atomic(
            path,
            four_bar_svg(&design.name, &comparison)?.as_bytes(),
            true,
        )?;
    }
    Ok(FourBar::Compared(Box::new(FourBarCompared {
        comparison,
        design: design.name.clone(),
        fitted: request.fit_phase,
        leg,
        solved: true,
        plot: request.plot.clone(),
    })))
}
