//! The drive parts as discrete variables (`"foot-release-motor"`, `"worm-set"`, `"hip-motor"` in
//! `[optimize] variables`): each is the smallest adequate entry of its catalog (`drive::parts`).
//!
//! Unlike the roller, a drive part does not interact with the link lengths (the foot release has its own
//! geometry; the cam torque T = M dtheta4/dphi does not depend on the links), so the choice is made once,
//! on the starting design with the chosen roller, and holds for the optimum; the re-check confirms it.

use super::OptimizeError;
use crate::design::Design;
use crate::math::strength::hip_motor::HipDemand;
use crate::stages::analysis::Analysis;
use crate::stages::drive::parts::{foot_release_parts, hip_motor_part, PartChoice, PartRole};

/// The chosen parts for `roles`, and notes on the choice (a part no catalog entry can supply is kept as
/// the design has it, and the note says so). The hip motor is chosen from the hip demand of the starting
/// design's analysis `start` (the cam torque T = M dtheta4/dphi depends on neither links nor roller).
pub fn choose_drive_parts(
    d: &Design,
    start: &Analysis,
    roles: &[PartRole],
) -> Result<(Vec<PartChoice>, Vec<String>), OptimizeError> {
    let mut parts = Vec::new();
    let mut notes = Vec::new();
    let motor = roles.contains(&PartRole::FootReleaseMotor);
    let worm = roles.contains(&PartRole::WormSet);
    if (motor || worm) && d.foot_release.is_some() {
        for c in foot_release_parts(d, motor && worm)? {
            if roles.contains(&c.role) {
                parts.push(c);
            }
        }
    }
    if roles.contains(&PartRole::HipMotor) {
        match (&start.cams, &start.drive) {
            (Ok(_), Some(stage)) => {
                let demands: Vec<&HipDemand> =
                    stage.legs.values().map(|r| &r.hip_drive.demand).collect();
                parts.push(hip_motor_part(d, &demands));
            }
            (Err(e), _) => notes.push(format!(
                "hip-motor: the starting design's cams cannot be synthesized ({e}): not chosen"
            )),
            (Ok(_), None) => notes.push(
                "hip-motor: the starting design's strength checks were not run: not chosen".into(),
            ),
        }
    }
    for p in &parts {
        notes.push(match &p.smallest_adequate {
            Some(n) => format!(
                "{}: {n} chosen from {} (figures: {}{})",
                p.role.key(),
                p.catalog,
                p.source.as_deref().unwrap_or("-"),
                if p.assumed.is_empty() {
                    String::new()
                } else {
                    format!("; assumed: {}", p.assumed.join(", "))
                }
            ),
            None => format!(
                "{}: no entry of {} is adequate; the design's own part is kept ({})",
                p.role.key(),
                p.catalog,
                p.trials
                    .iter()
                    .map(|t| format!("{}: {}", t.name, t.shortfalls.join("; ")))
                    .collect::<Vec<_>>()
                    .join(" | ")
            ),
        });
    }
    Ok((parts, notes))
}

/// The chosen parts for the optimizer's report: which part came from which catalog, and which of its
/// figures are assumed.
pub fn parts_summary(parts: &[PartChoice]) -> String {
    let mut t = String::new();
    for p in parts {
        match &p.smallest_adequate {
            Some(n) => t.push_str(&format!(
                "  {:<18} {n}  (catalog {}; {}{})\n",
                p.role.key(),
                p.catalog,
                p.source.as_deref().unwrap_or("-"),
                if p.assumed.is_empty() {
                    "; all figures published".to_string()
                } else {
                    format!("; assumed: {}", p.assumed.join(", "))
                }
            )),
            None => t.push_str(&format!(
                "  {:<18} NO ADEQUATE ENTRY in {}: {} kept\n",
                p.role.key(),
                p.catalog,
                p.in_design.as_deref().unwrap_or("the design's part")
            )),
        }
    }
    t
}
