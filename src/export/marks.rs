//! The mark of a cam that must not be made: a drawing of a cam that fails a check, or whose strength could
//! not be checked, carries a "NOT FOR MANUFACTURE" note under its title block, on the `NOTES` layer (red
//! in the DXF and the SVG), naming every failed check with its value and limit in the drawing's units.
//!
//! A cam's drawing answers for the cam's kinematic checks (pressure angle, flank curvature, transmission
//! angle, ...), for the strength checks of the cam part itself when they were evaluated (the follower, the
//! contact on the flanks, the cam shaft: [`crate::math::strength::CAM_PART_CHECKS`]), and for the bore it is
//! drawn with against the cam shaft's least diameter. The checks come from the analysis' rows
//! ([`Analysis::checks`]), the same rows `gaitcam check` and `run` report; a passing cam's drawing
//! carries no mark and is unchanged.

use super::drawing::{Drawing, Entity, Layer};
use super::sheet::{cam_drawing, CamSheet};
use super::{DrawingUnits, ExportError, ExportOptions};
use crate::core::check::{Check, CheckKind, CheckOwner, Sense};
use crate::core::legs::Joint;
use crate::core::legs::Leg;
use crate::core::scalar::V2;
use crate::core::units::DisplayUnit;
use crate::design::Design;
use crate::math::strength::is_cam_part_check;
use crate::stages::analysis::{Analysis, LoadStage};
use crate::stages::cam::{CamLeg, CamSettings};
use crate::stages::trajectory::LegTrajectory;

/// The heading of the mark.
pub const NOT_FOR_MANUFACTURE: &str = "NOT FOR MANUFACTURE";

/// Id of the check of the drawn bore against the cam shaft's least diameter.
pub const BORE_CHECK_ID: &str = "bore.diameter";

/// Text heights of the mark, metres: the heading twice the title's (ISO 3098: 7 mm), the lines as the
/// title's (3.5 mm).
const HEADING_TEXT_M: f64 = 7.0e-3;
const LINE_TEXT_M: f64 = 3.5e-3;
/// Line pitch in text heights, and the gap between the title block and the mark, metres.
const LINE_PITCH: f64 = 1.7;
const GAP_M: f64 = 6.0e-3;

/// The cam shaft's sizes by the strength checks of one cam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftSizes {
    /// Least diameter for the loads (static and fatigue), m.
    pub least_diameter_m: f64,
    /// The diameter the strength checks compared with it (the design's or the selected preferred one), m.
    pub checked_diameter_m: f64,
}

/// What the checks say of one cam.
#[derive(Debug, Clone, PartialEq)]
pub struct CamChecks {
    /// The cam's joint.
    pub joint: Joint,
    /// The cam's leg.
    pub leg: Leg,
    /// Its failed checks: kinematic, and the cam part's strength checks.
    pub failed: Vec<Check>,
    /// What could not be checked, in words (the strength checks, when there were no loads).
    pub not_evaluated: Vec<String>,
    /// The cam shaft's sizes, when the strength checks were evaluated.
    pub shaft: Option<ShaftSizes>,
}

/// The check results of every cam of an analysis, for their drawings.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DrawingChecks {
    /// One entry per cam that could be made.
    pub cams: Vec<CamChecks>,
}

impl DrawingChecks {
    /// The checks of every cam of `analysis` (hip cams, then knee cams), from its check rows.
    pub fn of(analysis: &Analysis) -> Self {
        let rows = analysis.checks();
        let stages = std::iter::once(analysis.cams.as_ref().ok())
            .chain(analysis.knee.as_ref().map(|k| k.cams.as_ref().ok()))
            .flatten();
        let mut cams = Vec::new();
        for stage in stages {
            for cam in &stage.legs {
                let owner = CheckOwner::cam(cam.leg, cam.joint);
                let failed = rows
                    .iter()
                    .filter(|r| {
                        r.key.owner == owner
                            && !r.check.pass
                            && (r.key.kind == CheckKind::Kinematic
                                || is_cam_part_check(&r.check.id))
                    })
                    .map(|r| r.check.clone())
                    .collect();
                let report = analysis
                    .drive
                    .as_ref()
                    .and_then(|d| d.reports(cam.joint).get(cam.leg));
                let not_evaluated = match report {
                    Some(_) => Vec::new(),
                    None => vec![format!(
                        "strength checks of the cam shaft, contact and follower not evaluated: {}",
                        strength_missing(analysis, cam.joint)
                    )],
                };
                cams.push(CamChecks {
                    joint: cam.joint,
                    leg: cam.leg,
                    failed,
                    not_evaluated,
                    shaft: report.map(|r| ShaftSizes {
                        least_diameter_m: r.shaft.least_diameter_m,
                        checked_diameter_m: r.shaft.diameter_used_m,
                    }),
                });
            }
        }
        DrawingChecks { cams }
    }

    /// What the drawing of one cam, with a bore of `bore_diameter_m`, must say: the cam's failed checks,
    /// the bore's check against the cam shaft's least diameter when the strength checks did not already
    /// compare this diameter, and what was not evaluated. A cam these results do not cover is "not
    /// evaluated".
    pub fn verdict(&self, joint: Joint, leg: Leg, bore_diameter_m: f64) -> Verdict {
        let Some(cam) = self.cams.iter().find(|c| c.joint == joint && c.leg == leg) else {
            return Verdict {
                failed: Vec::new(),
                not_evaluated: vec!["no check results were given for this cam".into()],
            };
        };
        let mut failed = cam.failed.clone();
        if let Some(s) = cam.shaft {
            let bore = Check::at_least(BORE_CHECK_ID, bore_diameter_m, s.least_diameter_m, "m")
                .describe("the drawn bore against the cam shaft's least diameter (shaft.diameter)");
            if !bore.pass && bore_diameter_m != s.checked_diameter_m {
                failed.push(bore);
            }
        }
        Verdict {
            failed,
            not_evaluated: cam.not_evaluated.clone(),
        }
    }
}

/// Why a cam's strength report is missing.
fn strength_missing(analysis: &Analysis, joint: Joint) -> String {
    match (&analysis.loads, &analysis.drive) {
        (LoadStage::NotRun, _) => "the strength checks were not run".into(),
        (LoadStage::NotWalking { .. }, _) => analysis
            .loads
            .walking_check()
            .and_then(|c| c.note)
            .unwrap_or_else(|| "the PGO does not walk: no loads".into()),
        (_, Some(_)) if joint == Joint::Knee => "no knee moments for the knee cam".into(),
        _ => "no loads".into(),
    }
}

/// What one cam's drawing says of its checks.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Verdict {
    /// The failed checks the drawing names.
    pub failed: Vec<Check>,
    /// What could not be checked, in words.
    pub not_evaluated: Vec<String>,
}

impl Verdict {
    /// True when the drawing carries no mark: every check passed and every check was evaluated.
    pub fn passes(&self) -> bool {
        self.failed.is_empty() && self.not_evaluated.is_empty()
    }

    /// The mark's lines after its heading: one per failed check (value and limit in `units`), then one
    /// per check not evaluated.
    pub fn lines(&self, units: DrawingUnits) -> Vec<String> {
        self.failed
            .iter()
            .map(|c| check_line(c, units))
            .chain(self.not_evaluated.iter().cloned())
            .collect()
    }

    /// The heading: "NOT FOR MANUFACTURE: FAILS 2 CHECKS", "... STRENGTH NOT CHECKED".
    pub fn heading(&self) -> String {
        let n = self.failed.len();
        match (n, self.not_evaluated.is_empty()) {
            (0, _) => format!("{NOT_FOR_MANUFACTURE}: NOT FULLY CHECKED"),
            (1, true) => format!("{NOT_FOR_MANUFACTURE}: FAILS 1 CHECK"),
            (n, true) => format!("{NOT_FOR_MANUFACTURE}: FAILS {n} CHECKS"),
            (n, false) => format!(
                "{NOT_FOR_MANUFACTURE}: FAILS {n} CHECK{}, NOT FULLY CHECKED",
                if n == 1 { "" } else { "S" }
            ),
        }
    }
}

/// A value in the drawing's units: lengths in mm or in with the drawing's decimals, other quantities in
/// their display unit (rad as deg, Pa as MPa, ...), a ratio without a unit.
fn value_text(value_si: f64, si_unit: &str, units: DrawingUnits) -> String {
    if si_unit == "m" {
        let v = value_si * units.per_metre();
        return if v.is_finite() {
            format!("{v:.*} {}", units.decimals(), units.name())
        } else {
            "-".into()
        };
    }
    let shown = DisplayUnit::of(si_unit);
    match shown.unit {
        "1" => shown.number(value_si),
        unit => format!("{} {unit}", shown.number(value_si)),
    }
}

/// One failed check: "pressure_angle: 34.85 deg, above the limit 30.00 deg".
pub fn check_line(c: &Check, units: DrawingUnits) -> String {
    let relation = match c.sense {
        Sense::AtMost => "above the limit",
        Sense::AtLeast => "below the least",
    };
    format!(
        "{}: {}, {relation} {}",
        c.id,
        value_text(c.value, &c.unit, units),
        value_text(c.limit, &c.unit, units)
    )
}

/// One leg's cam drawing ([`cam_drawing`]) with the "NOT FOR MANUFACTURE" note of its verdict under
/// the title block when the cam fails a check of `checks`, and the verdict.
pub fn marked_cam_drawing(
    design: &Design,
    settings: &CamSettings,
    traj: &LegTrajectory,
    cam: &CamLeg,
    checks: &DrawingChecks,
    options: &ExportOptions,
) -> Result<(CamSheet, Verdict), ExportError> {
    let mut sheet = cam_drawing(design, settings, traj, cam, options)?;
    let verdict = checks.verdict(cam.joint, cam.leg, options.bore_diameter_m);
    draw_mark(&mut sheet.drawing, &verdict);
    Ok((sheet, verdict))
}

/// Draws the mark of `verdict` under everything already on `d` (the drawing and its title block).
pub(super) fn draw_mark(d: &mut Drawing, verdict: &Verdict) {
    if verdict.passes() {
        return;
    }
    let k = d.units.per_metre();
    let Some([lo, _]) = d.extents(&Layer::ALL) else {
        return;
    };
    let x = lo[0] / k;
    let mut y = lo[1] / k - GAP_M;
    let lines = std::iter::once((HEADING_TEXT_M, verdict.heading()))
        .chain(verdict.lines(d.units).into_iter().map(|l| (LINE_TEXT_M, l)));
    for (height, text) in lines {
        y -= LINE_PITCH * height;
        d.add_si(
            Layer::Notes,
            Entity::Text {
                at: V2::new(x, y),
                height,
                rotation_rad: 0.0,
                text,
            },
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_check_reads_in_the_drawings_units() {
        let angle = Check::at_most(
            "pressure_angle",
            34.85f64.to_radians(),
            30f64.to_radians(),
            "rad",
        );
        assert_eq!(
            check_line(&angle, DrawingUnits::Mm),
            "pressure_angle: 34.85 deg, above the limit 30.00 deg"
        );
        let bore = Check::at_least(BORE_CHECK_ID, 0.010, 0.03155, "m");
        assert_eq!(
            check_line(&bore, DrawingUnits::Mm),
            "bore.diameter: 10.00 mm, below the least 31.55 mm"
        );
        assert_eq!(
            check_line(&bore, DrawingUnits::In),
            "bore.diameter: 0.3937 in, below the least 1.2421 in"
        );
        let ratio = Check::at_most("flank_curvature.inner", 1.25, 1.0, "1");
        assert_eq!(
            check_line(&ratio, DrawingUnits::Mm),
            "flank_curvature.inner: 1.250, above the limit 1.000"
        );
    }

    #[test]
    fn the_bore_is_checked_against_the_least_shaft_unless_the_shaft_check_did() {
        let checks = DrawingChecks {
            cams: vec![CamChecks {
                joint: Joint::Hip,
                leg: Leg::Right,
                failed: Vec::new(),
                not_evaluated: Vec::new(),
                shaft: Some(ShaftSizes {
                    least_diameter_m: 0.03155,
                    checked_diameter_m: 0.032,
                }),
            }],
        };
        assert!(checks.verdict(Joint::Hip, Leg::Right, 0.032).passes());
        assert!(checks.verdict(Joint::Hip, Leg::Right, 0.040).passes());
        let small = checks.verdict(Joint::Hip, Leg::Right, 0.010);
        assert_eq!(small.failed.len(), 1);
        assert_eq!(small.failed[0].id, BORE_CHECK_ID);
        // A cam the results do not cover is not evaluated, and marked.
        let left = checks.verdict(Joint::Hip, Leg::Left, 0.032);
        assert!(!left.passes() && left.heading().contains("NOT FULLY CHECKED"));
        // The reason as it was given: "0.5 m" must not read "0.5 M".
        assert_eq!(
            left.lines(DrawingUnits::Mm),
            ["no check results were given for this cam"]
        );
    }
}
