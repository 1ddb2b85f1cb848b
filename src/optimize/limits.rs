//! The strength limits the optimizer honours, taken from the strength checks of the starting design:
//! the least cam-centre to roller-centre distance (shaft radius + hub wall + roller radius + clearance)
//! the roller's capacity over its safety factor when the roller in use is in the catalog, and the Hertz
//! contact limit (the roller's width, both materials' elastic constants, the allowable pressure and the
//! load case's simulated force), and each leg's hip moment over the stride from the analysis' loads (the
//! walking dynamics of the design's PGO, or the load case that overrides them). All are held fixed during
//! the search; the optimized design is checked again in full afterwards.
//!
//! For the knee cam (`--joint knee`) the same limits come from the knee cams' own strength checks (rows
//! "<leg> knee" of `gaitcam check`: their shaft, follower and contact under the knee moment), and the
//! moment the cam delivers is each leg's knee moment (the walk's, or the load case's
//! `knee-moment-peak`), carried in [`LoadLimits::hip_moment`] as the moment at the cam's joint.

use super::joint;
use super::{ContactLimit, LoadLimits};
use crate::analysis::Analysis;
use crate::design::{Design, Joint};
use crate::strength::FollowerSelection;

/// How the notes naming the source of each leg's loads begin (`optimize_text` prints them).
pub const LOAD_NOTE: &str = "loads, ";

/// The follower selection of the starting design's strength checks of the cams of `joint` (`None` when
/// its cams cannot be synthesized).
pub fn starting_selection(start: &Analysis, joint: Joint) -> Option<FollowerSelection> {
    joint::strength_reports(start.drive.as_ref()?, joint)
        .values()
        .map(|r| r.follower.selection.clone())
        .max_by(|a, b| a.required_capacity_n.total_cmp(&b.required_capacity_n))
}

/// The limits of the hip cam of `design`, from its analysis `start` ([`limits_of`] the hip).
pub fn limits_from_checks(design: &Design, start: &Analysis) -> (LoadLimits, Vec<String>) {
    limits_of(design, start, Joint::Hip)
}

/// The limits of the cam of `joint` of `design`, from its analysis `start`, with notes saying where
/// each came from or why it is missing.
pub fn limits_of(design: &Design, start: &Analysis, joint: Joint) -> (LoadLimits, Vec<String>) {
    let mut limits = LoadLimits::default();
    let mut notes = Vec::new();
    let loads = joint::loads(start, joint);
    let simulated_force_n = loads.and_then(|l| {
        l.iter()
            .filter_map(|(_, h)| h.follower_force_peak_n)
            .reduce(f64::max)
    });
    if let Some(loads) = loads {
        limits = limits.with_loads(loads);
        for (leg, h) in loads.iter() {
            notes.push(format!(
                "{LOAD_NOTE}{leg} leg: {} moment from {} (peak {:.1} N*m), plus the linkage's inertia",
                joint.name(),
                h.source,
                h.hip_moment.peak_n_m(),
            ));
        }
    }
    let reports = start
        .drive
        .as_ref()
        .map(|d| joint::strength_reports(d, joint))
        .filter(|r| !r.is_empty());
    match reports {
        None => notes.push(format!(
            "the starting design{} cannot be synthesized: no strength limits (least r2, follower force) applied",
            if joint == Joint::Hip { "" } else { "'s knee cams" }
        )),
        Some(reports) => {
            let r2 = reports
                .values()
                .map(|r| r.r2_lower_bound_m())
                .fold(f64::NEG_INFINITY, f64::max);
            if r2.is_finite() {
                limits.r2_min_m = Some(r2);
                notes.push(format!(
                    "least r2 {:.2} mm from the shaft bent by the starting design's follower force, at its selected or given diameter",
                    1e3 * r2
                ));
            }
            let Some(r) = reports.values().next() else {
                return (limits, notes);
            };
            let contact = &r.contact;
            // Materials and the follower safety factor are `[hip-cam]`'s for either cam (the knee cam's
            // strength checks read them there: `drive::strength_input`).
            let c = &design.hip_cam;
            // The allowable from the materials (the strength module's rule), the roller's width as the
            // follower check chose it (the design's, else its catalog entry's).
            match crate::strength::contact::allowable_pa(&c.cam_material, &c.roller_material) {
                Some((allow, allowable_source)) => {
                    let compliance =
                        c.cam_material.compliance_per_pa() + c.roller_material.compliance_per_pa();
                    limits.contact = Some(ContactLimit::new(
                        0.5 * contact.roller_diameter_m,
                        contact.roller_width_m,
                        compliance,
                        allow,
                        simulated_force_n,
                    ));
                    notes.push(format!(
                        "Hertz pressure at most {:.0} MPa on both flanks ({}), roller width {:.1} mm{}",
                        allow / 1e6,
                        allowable_source,
                        1e3 * contact.roller_width_m,
                        simulated_force_n.map_or(String::new(), |f| format!(
                            ", also under the load case's {f:.0} N"
                        ))
                    ));
                }
                None => {
                    notes.push("no allowable contact stress: Hertz pressure not constrained".into())
                }
            }
            // The roller in use, rated from the catalog and the cam's hardness (the strength module's
            // rule, as the follower check rates it).
            let sf = c.follower_safety_factor;
            let (designation, diameter_m) = joint::roller(design, joint);
            let in_use = design.catalog.entry_in_use(designation, diameter_m);
            match in_use {
                Some(e) => {
                    let capacity = crate::strength::follower::rate_entry(
                        &design.catalog,
                        e,
                        c.cam_material.hardness_hrc,
                        r.follower.selection.required_capacity_n,
                    )
                    .capacity_n;
                    limits.follower_force_allow_n = Some(capacity / sf);
                    notes.push(format!(
                        "follower force at most {:.0} N: capacity {:.0} N of {} over safety factor {}",
                        capacity / sf,
                        capacity,
                        e.designation,
                        sf
                    ));
                }
                None => notes.push(format!(
                    "the roller in use ({:.2} mm) is not in the catalog: its capacity is unknown, follower force not constrained",
                    1e3 * r.follower.roller_diameter_m
                )),
            }
        }
    }
    (limits, notes)
}

/// The least r2 of cams whose strength reports are `reports`, by hand: the largest shaft radius (as the
/// checks selected it) + hub wall + roller radius + clearance.
#[cfg(test)]
pub(crate) fn least_r2_by_hand<'a>(
    d: &Design,
    reports: impl Iterator<Item = &'a crate::strength::StrengthReport>,
    roller_diameter_m: f64,
) -> f64 {
    reports
        .map(|r| {
            0.5 * r.shaft.diameter_used_m
                + d.hip_cam.shaft.hub_wall_m
                + 0.5 * roller_diameter_m
                + d.hip_cam.shaft.clearance_m
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};

    /// Issue 14, item 7: in every load mode the least r2 the optimizer inherits comes from a shaft bent
    /// by the follower's design force (under the load case's override, its stated 7245 N, not the load
    /// path's 1465 N) and sized to the selected preferred diameter.
    #[test]
    fn the_least_r2_comes_from_the_shaft_under_the_follower_force() {
        for overrides in [vec![], vec!["load-case.use=override".parse().unwrap()]] {
            let d = load_design(&DesignSource::builtin(), &overrides).unwrap();
            let a = Analysis::full(&d).unwrap();
            let drive = a.drive.as_ref().unwrap();
            for r in drive.legs.values() {
                assert_eq!(
                    r.shaft.bending_force_peak_n,
                    r.follower.selection.design_force_n
                );
                assert_eq!(
                    r.shaft.diameter_source,
                    crate::strength::shaft::DiameterSource::Selected
                );
            }
            let (limits, _) = limits_from_checks(&d, &a);
            let r2 = limits.r2_min_m.unwrap();
            let expected = least_r2_by_hand(&d, drive.legs.values(), d.hip_cam.roller_diameter_m);
            assert!((r2 - expected).abs() < 1e-15, "{r2} vs {expected}");
            if !overrides.is_empty() {
                // The stated 7245 N bends the shaft: 28 mm selected, r2_min = 14 + 3 + 7.62 + 1 mm.
                for r in drive.legs.values() {
                    assert_eq!(r.shaft.bending_force_peak_n, 7245.0);
                    assert_eq!(r.shaft.diameter_used_m, 0.028);
                }
                assert!((r2 - 0.025_62).abs() < 1e-9, "{r2}");
            }
        }
    }
}
