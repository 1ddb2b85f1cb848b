//! The device's motion and hip moment as OpenSim Storage files, so the cam can be checked in an OpenSim
//! (or gait2d) model: `device_motion.mot`, the joint angles the orthosis imposes over one stride, and
//! `device_hip_moment.sto`, the hip moment the drive delivers. Format: [`crate::math::gait::storage`].
//!
//! Rows at the cam's stride fractions t (the design's samples, with t = 1 added when the sampling is
//! periodic, so the file runs from one heel strike of the data leg to the next), time = t T (T the stride
//! period, `[gait] stride-period`).
//!
//! - **Hip** (`hip_flexion_r`, `hip_flexion_l`): each leg's synthesized cam driven through the design's
//!   own linkage and solved forward ([`crate::math::kinematics::ForwardProblem`]: the roller at cam angle
//!   psi = 2 pi t, then the loop for theta4), hip flexion = theta4 - crank offset, in degrees. This is the
//!   motion the cam makes, independent of the series it was made from (they agree to the loop's
//!   residual: the round-trip test).
//! - **Knee and ankle** (`knee_angle_*`, `ankle_angle_*`): as the design's walking-model variant
//!   (`[dynamics] variant`) holds them: the knee follows its fitted series when the variant drives it
//!   (normal, knee-release, foot-knee-release), else it is locked straight (0); the ankle follows its
//!   series in normal walking and stands on the footplate (0) in every orthosis variant. Signs as in the
//!   design's data (Winter: knee flexion and ankle dorsiflexion positive).
//! - **Hip moment** (`hip_flexion_<data leg>_moment`, N*m, flexion positive): the design's load history
//!   as the strength checks read it ([`crate::core::loads::JointMoment::moment_at_n_m`]), on the data leg's
//!   stride fraction. An envelope load case writes its peak at every row and says so on the name line.

use super::ExportError;
use crate::core::legs::Leg;
use crate::core::loads::LegLoads;
use crate::core::tolerance;
use crate::design::Design;
use crate::math::gait::storage::Storage;
use crate::math::kinematics::{design_crank_branch, CamGuide, ForwardProblem};
use crate::stages::cam::{stride_fractions, CamSettings, CamStage};
use crate::stages::trajectory::{joint_trajectories, HipTrajectories};
use crate::study::cam_leg_profile;

/// File name of the joint motion.
pub const MOTION_FILE: &str = "device_motion.mot";

/// File name of the hip moment.
pub const MOMENT_FILE: &str = "device_hip_moment.sto";

/// The rows' stride fractions: the cam's samples, closed with t = 1.
pub fn storage_stride_fractions(settings: &CamSettings) -> Vec<f64> {
    let mut ts = stride_fractions(settings);
    if ts
        .last()
        .is_some_and(|&t| t < 1.0 - tolerance::STRIDE_FRACTION)
    {
        ts.push(1.0);
    }
    ts
}

/// OpenSim's side suffix of a leg.
fn side(leg: Leg) -> &'static str {
    match leg {
        Leg::Right => "r",
        Leg::Left => "l",
    }
}

/// Hip flexion of one leg's cam by the forward solve, degrees, at `ts`.
fn forward_hip_deg(
    settings: &CamSettings,
    traj: &HipTrajectories,
    stage: &CamStage,
    leg: Leg,
    ts: &[f64],
) -> Result<Vec<f64>, ExportError> {
    let motion = |reason: String| ExportError::Motion { leg, reason };
    let cam = stage
        .leg(leg)
        .ok_or_else(|| motion("no cam synthesized for this leg".into()))?;
    let profile = cam_leg_profile(cam).map_err(|e| motion(e.to_string()))?;
    let linkage = settings.linkage;
    let branch = design_crank_branch(&linkage, settings.theta4_jet(traj.leg(leg), 0.0)[0])
        .map_err(|e| motion(e.to_string()))?;
    let problem = ForwardProblem::new(
        &profile,
        CamGuide::of(&linkage),
        linkage,
        branch,
        settings.newton,
    )
    .map_err(|e| motion(e.to_string()))?;
    let curve = problem.solve(ts).map_err(|e| motion(e.to_string()))?;
    Ok(curve
        .theta4_rad()
        .iter()
        .map(|th| (th - settings.crank_offset_rad).to_degrees())
        .collect())
}

/// `device_motion.mot`: both legs' hip (forward-solved), knee and ankle angles in degrees.
pub fn device_motion_mot(
    design: &Design,
    traj: &HipTrajectories,
    stage: &CamStage,
) -> Result<String, ExportError> {
    let settings = &stage.settings;
    let ts = storage_stride_fractions(settings);
    let variant = design.dynamics.variant;
    let joint = |fit| {
        joint_trajectories(design, fit).map_err(|e| ExportError::Motion {
            leg: traj.data_leg,
            reason: e.to_string(),
        })
    };
    let (knee, ankle) = (joint(&design.gait.knee)?, joint(&design.gait.ankle)?);
    let mut labels = vec!["time".to_string()];
    let mut columns = Vec::new();
    for leg in Leg::BOTH {
        let s = side(leg);
        columns.push(forward_hip_deg(settings, traj, stage, leg, &ts)?);
        let held = |series: &HipTrajectories, follows: bool| -> Vec<f64> {
            let l = series.leg(leg);
            ts.iter()
                .map(|&t| {
                    if follows {
                        l.sign * l.fit.series.value(t)
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        columns.push(held(&knee, variant.knee_driven()));
        columns.push(held(&ankle, !variant.orthosis()));
        labels.extend([
            format!("hip_flexion_{s}"),
            format!("knee_angle_{s}"),
            format!("ankle_angle_{s}"),
        ]);
    }
    let storage = Storage {
        name: format!(
            "gaitcam device motion, design {} ({}), variant {}",
            design.name,
            design.content_hash,
            variant.name()
        ),
        in_degrees: Some(true),
        labels,
        rows: rows(&ts, design.gait.stride_period_s, &columns),
    };
    Ok(storage.text())
}

/// `device_hip_moment.sto`: each leg's hip moment over the stride from the analysis' loads (the walking
/// dynamics of the design's PGO, or its load-case override), N*m, one column per leg.
pub fn device_hip_moment_sto(design: &Design, settings: &CamSettings, loads: &LegLoads) -> String {
    let ts = storage_stride_fractions(settings);
    let mut labels = vec!["time".to_string()];
    let mut columns = Vec::new();
    let mut sources = Vec::new();
    for leg in [Leg::Right, Leg::Left] {
        let h = loads.of(leg);
        labels.push(format!("hip_flexion_{}_moment", side(leg)));
        columns.push(ts.iter().map(|&t| h.moment.moment_at_n_m(t)).collect());
        let envelope = if h.moment.is_envelope() {
            " (an envelope: the peak at every phase, signs unknown)"
        } else {
            ""
        };
        sources.push(format!("{} leg from {}{envelope}", leg.name(), h.source));
    }
    Storage {
        name: format!(
            "gaitcam device hip moment, design {} ({}), {}",
            design.name,
            design.content_hash,
            sources.join("; ")
        ),
        in_degrees: Some(true),
        labels,
        rows: rows(&ts, design.gait.stride_period_s, &columns),
    }
    .text()
}

fn rows(ts: &[f64], period_s: f64, columns: &[Vec<f64>]) -> Vec<Vec<f64>> {
    ts.iter()
        .enumerate()
        .map(|(i, &t)| {
            std::iter::once(t * period_s)
                .chain(columns.iter().map(|c| c[i]))
                .collect()
        })
        .collect()
}
