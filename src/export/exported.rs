//! What an export made: the files (name, bytes) and, per cam, the fit figures of its curves, its blank
//! radius, its keyway and the verdict its drawings carry.

use super::marks::Verdict;
use super::profile::Curve;
use super::sheet::CamSheet;
use super::Keyway;
use crate::core::legs::{Joint, Leg};
use crate::stages::cam::CamLeg;
use serde::Serialize;

/// What was exported for one leg's cam.
#[derive(Debug, Clone, Serialize)]
pub struct LegExport {
    /// The joint whose cam it is.
    pub joint: Joint,
    /// The leg.
    pub leg: Leg,
    /// Per curve (inner flank, outer flank, pitch): arcs, lines, deviation, tangency.
    pub curves: Vec<CurveFit>,
    /// Cam blank outer radius, m.
    pub cam_outer_radius_m: f64,
    /// The keyway, if any.
    pub keyway: Option<Keyway>,
    /// What the drawing says of the cam's checks: empty when it passes them all, else the failed checks
    /// (and what was not evaluated) that its "NOT FOR MANUFACTURE" note names.
    #[serde(skip_serializing_if = "Verdict::passes")]
    pub verdict: Verdict,
}

/// How one curve was fitted.
#[derive(Debug, Clone, Serialize)]
pub struct CurveFit {
    /// Which curve.
    pub curve: Curve,
    /// Number of arcs.
    pub arcs: usize,
    /// Number of lines.
    pub lines: usize,
    /// Largest sampled deviation from the exact curve, m.
    pub max_deviation_m: f64,
    /// Largest angle between consecutive pieces, rad.
    pub max_joint_angle_rad: f64,
}

/// The export of every leg: the files (name, bytes) and the fit figures.
#[derive(Debug, Clone)]
pub struct Export {
    /// Files in a predictable order: per leg (right, then left as synthesized) DXF, SVG, CSV, then the
    /// leg's SolidWorks curves, CMM lists and chord DXF; last the device motion (`.mot`).
    pub files: Vec<(String, Vec<u8>)>,
    /// Per leg.
    pub legs: Vec<LegExport>,
}

impl LegExport {
    /// "right leg" for a hip cam (as the hip's outputs always said), "right leg knee cam" for a knee cam.
    pub fn label(&self) -> String {
        match self.joint {
            Joint::Hip => format!("{} leg", self.leg.name()),
            joint => format!("{} leg {} cam", self.leg.name(), joint.name()),
        }
    }
}

impl Export {
    /// The files and figures of `other` (another joint's cams) after these.
    pub fn append(&mut self, other: Export) {
        self.files.extend(other.files);
        self.legs.extend(other.legs);
    }
}

/// The fit figures of one cam's drawing.
pub(super) fn leg_export(cam: &CamLeg, sheet: &CamSheet, verdict: Verdict) -> LegExport {
    LegExport {
        joint: cam.joint,
        leg: cam.leg,
        curves: sheet
            .curves
            .iter()
            .map(|c| CurveFit {
                curve: c.curve,
                arcs: c.arcs(),
                lines: c.lines(),
                max_deviation_m: c.max_deviation_m,
                max_joint_angle_rad: c.max_joint_angle_rad,
            })
            .collect(),
        cam_outer_radius_m: cam.cam_outer_radius_m,
        keyway: sheet.keyway,
        verdict,
    }
}
