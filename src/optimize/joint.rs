//! The joint whose cam the optimizer designs (`gaitcam optimize --joint hip|knee`, [`OptimizeSpec::joint`]):
//! where that cam's settings, trajectories, loads, strength reports and roller are found in a design and
//! its analysis, so that one optimizer (problem, limits, roller choice, writer) serves either cam.
//!
//! The knee cam (`[knee-cam]`, the knee-release variants) is optimized exactly as the hip cam is: the
//! problem's samples are the knee trajectories (theta4 = knee flexion + crank offset), its limits come
//! from the knee cams' own strength checks under the knee moment (`optimize::limits`), and the written
//! design changes `[knee-cam]` alone. The other cam is held as the design has it; the re-check runs
//! every check of both (`optimize::recheck`).
//!
//! [`OptimizeSpec::joint`]: super::OptimizeSpec::joint

use super::OptimizeError;
use crate::core::legs::Joint;
use crate::core::loads::LegLoads;
use crate::design::Design;
use crate::io::catalog::rollers::{FollowerCatalog, FollowerEntry};
use crate::stages::analysis::Analysis;
use crate::stages::cam::CamSettings;
use crate::stages::trajectory::JointTrajectories;

/// The error of a knee optimization on a design without a `[knee-cam]`.
fn no_knee_cam() -> OptimizeError {
    OptimizeError::Spec(
        "joint knee: the design has no [knee-cam] section, so there is no knee cam to optimize (only the knee-release variants have one, e.g. designs/knee_release.toml)".into(),
    )
}

/// The starting settings of the design's cam of `joint` (its linkage, roller, limits and drive phase).
pub fn cam_settings(design: &Design, joint: Joint) -> Result<CamSettings, OptimizeError> {
    CamSettings::of_design(design, joint).ok_or_else(no_knee_cam)
}

/// The trajectories the cam of `joint` follows, from the design's analysis: the hip trajectories, or
/// the knee trajectories of its knee cams.
pub fn trajectories(start: &Analysis, joint: Joint) -> Result<&JointTrajectories, OptimizeError> {
    match joint {
        Joint::Hip => Ok(&start.trajectories),
        Joint::Knee => start
            .knee
            .as_ref()
            .map(|k| &k.trajectories)
            .ok_or_else(no_knee_cam),
    }
}

/// The moments the cam of `joint` delivers, per leg, from the analysis: the hip moments, or the knee
/// moments its knee cams' strength checks read (the walk's knee joint moments, or the load case's
/// `knee-moment-peak`); `None` where there are no loads.
pub fn loads(start: &Analysis, joint: Joint) -> Option<&LegLoads> {
    match joint {
        Joint::Hip => start.loads.loads(),
        Joint::Knee => start.knee.as_ref()?.loads.as_ref(),
    }
}

/// The roller of the cam of `joint` as the design gives it: its catalog designation (`[hip-cam]
/// follower`; a knee cam names none, its checks take the catalog's first entry of its diameter) and its
/// diameter, m. A design without a `[knee-cam]` has no knee problem ([`cam_settings`] refuses it): its
/// hip cam's roller is returned.
pub fn roller(design: &Design, joint: Joint) -> (Option<&str>, f64) {
    match (joint, &design.knee_cam) {
        (Joint::Knee, Some(k)) => (None, k.geometry.roller_diameter_m),
        _ => (
            design.hip_cam.follower.as_deref(),
            design.hip_cam.roller_diameter_m,
        ),
    }
}

/// True when `entry` can be the roller of the cam of `joint`: any entry for the hip cam (its
/// `follower` names it); for a knee cam, which is given by its diameter alone, the entry its checks
/// rate at that diameter (the catalog's first of the diameter).
pub fn can_carry(catalog: &FollowerCatalog, joint: Joint, entry: &FollowerEntry) -> bool {
    match joint {
        Joint::Hip => true,
        Joint::Knee => catalog
            .entry_with_diameter(entry.roller_diameter_m)
            .is_some_and(|e| e.designation == entry.designation),
    }
}

/// The design with another catalog follower on the cam of `joint`: for the hip cam its designation,
/// diameter and the catalog's width (a `roller-width` of the old roller removed); for the knee cam its
/// diameter.
pub fn with_follower(design: &Design, joint: Joint, entry: &FollowerEntry) -> Design {
    let mut d = design.clone();
    match (joint, &mut d.knee_cam) {
        (Joint::Knee, Some(k)) => k.geometry.roller_diameter_m = entry.roller_diameter_m,
        _ => {
            d.hip_cam.follower = Some(entry.designation.clone());
            d.hip_cam.roller_diameter_m = entry.roller_diameter_m;
            d.hip_cam.roller_width_m = None;
        }
    }
    d
}

/// The design file's section of the cam of `joint`.
pub fn section(joint: Joint) -> &'static str {
    match joint {
        Joint::Hip => "hip-cam",
        Joint::Knee => "knee-cam",
    }
}

/// Why the cams of `joint` cannot be made in the analysis `a` (`cam::Infeasible::cause`, in a few
/// words), or `None` when they can.
pub fn cams_not_made(a: &Analysis, joint: Joint) -> Option<String> {
    match joint {
        Joint::Hip => a.cams.as_ref().err().map(|e| e.cause()),
        Joint::Knee => a
            .knee
            .as_ref()
            .and_then(|k| k.cams.as_ref().err())
            .map(|e| e.cause()),
    }
}
