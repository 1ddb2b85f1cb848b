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
//! `knee-moment-peak`), carried in [`LoadLimits::moments`] as the moment at the cam's joint.

use super::joint;
use super::{ContactLimit, LoadLimits};
use crate::core::legs::{Joint, Leg};
use crate::design::Design;
use crate::math::strength::FollowerSelection;
use crate::stages::analysis::Analysis;

/// How the notes naming the source of each leg's loads begin (`optimize_text` prints them).
pub const LOAD_NOTE: &str = "loads, ";

/// The follower selection of the starting design's strength checks of the cams of `joint` (`None` when
/// its cams cannot be synthesized).
pub fn starting_selection(start: &Analysis, joint: Joint) -> Option<FollowerSelection> {
    start
        .drive
        .as_ref()?
        .reports(joint)
        .iter_in(Leg::BY_NAME)
        .map(|(_, r)| r.follower.selection.clone())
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
        l.iter_in(Leg::BY_NAME)
            .filter_map(|(_, h)| h.follower_force_peak_n)
            .reduce(f64::max)
    });
    if let Some(loads) = loads {
        limits = limits.with_loads(loads);
        for (leg, h) in loads.iter_in(Leg::BY_NAME) {
            notes.push(format!(
                "{LOAD_NOTE}{} leg: {} moment from {} (peak {:.1} N*m), plus the linkage's inertia",
                leg.name(),
                joint.name(),
                h.source,
                h.moment.peak_n_m(),
            ));
        }
    }
    let reports = start
        .drive
        .as_ref()
        .map(|d| d.reports(joint))
        .filter(|r| !r.is_empty());
    match reports {
        None => notes.push(format!(
            "the starting design{} cannot be synthesized: no least r2 and no Hertz contact limit applied (the re-check applies them)",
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
            if let Some((_, r)) = reports.iter_in(Leg::BY_NAME).next() {
            let contact = &r.contact;
            // Materials and the follower safety factor are `[hip-cam]`'s for either cam (the knee cam's
            // strength checks read them there: `drive::strength_input`).
            let c = &design.hip_cam;
            // The allowable from the materials (the strength module's rule), the roller's width as the
            // follower check chose it (the design's, else its catalog entry's).
            match crate::math::strength::contact::allowable_pa(&c.cam_material, &c.roller_material) {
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
            }
        }
    }
    // The follower's capacity needs no strength report (its rating is the catalog's and the cam's
    // hardness): a constraint whether or not the starting design's cams can be made.
    let (allow, note) = follower_force_limit(design, joint);
    limits.follower_force_allow_n = allow;
    notes.push(note);
    (limits, notes)
}

/// The follower force the cam of `joint` may carry, N, with a note saying where it comes from: the
/// follower check's own limit over the follower safety factor, rated as `strength::follower` rates it
/// (the catalog entry at the cam's hardness).
///
/// - A catalog roller: its capacity (the limit of `follower.capacity`).
/// - A stated roller that is not in the catalog, whose own rating is unknown (`follower.capacity` is
///   not evaluated): the largest capacity of any catalog follower (the limit of `follower.selection`,
///   which no roller of the catalog passes above it). `follower.diameter`, whether a catalog roller no
///   larger than the stated one carries the force, is not a constraint (the roller is not a variable):
///   the re-check applies it, and the note says so.
///
/// The follower check's design force is the larger of the load path's peak and the load case's
/// simulated force; the constraint rows bound the load path's force (the part the linkage changes).
/// `None` (with the reason) when the catalog rates no follower above zero.
pub fn follower_force_limit(design: &Design, joint: Joint) -> (Option<f64>, String) {
    let c = &design.hip_cam;
    let sf = c.follower_safety_factor;
    let hardness = c.cam_material.hardness_hrc;
    let catalog = &design.catalog;
    let capacity =
        |e| crate::math::strength::follower::rate_entry(catalog, e, hardness, 0.0).capacity_n;
    let (designation, diameter_m) = joint::roller(design, joint);
    if let Some(e) = catalog.entry_in_use(designation, diameter_m) {
        let cap = capacity(e);
        return (
            Some(cap / sf),
            format!(
                "follower force at most {:.0} N: capacity {:.0} N of {} over safety factor {}",
                cap / sf,
                cap,
                e.designation,
                sf
            ),
        );
    }
    let best = catalog
        .followers
        .iter()
        .map(|e| (capacity(e), e))
        .filter(|(cap, _)| *cap > 0.0)
        .max_by(|a, b| a.0.total_cmp(&b.0));
    match best {
        Some((cap, e)) => (
            Some(cap / sf),
            format!(
                "the roller in use ({:.2} mm) is not in the catalog, so its own rating is unknown: follower force at most {:.0} N, the largest catalog capacity ({:.0} N of {}) over safety factor {} (the limit of follower.selection); follower.diameter (a catalog roller no larger than this one carrying the force) is not a constraint: the re-check applies it",
                1e3 * diameter_m,
                cap / sf,
                cap,
                e.designation,
                sf
            ),
        ),
        None => (
            None,
            format!(
                "the roller in use ({:.2} mm) is not in the catalog and the catalog rates no follower: follower force not constrained (the re-check applies the follower checks)",
                1e3 * diameter_m
            ),
        ),
    }
}

/// The least r2 of cams whose strength reports are `reports`, by hand: the largest shaft radius (as the
/// checks selected it) + hub wall + roller radius + clearance.
#[cfg(test)]
pub(crate) fn least_r2_by_hand<'a>(
    d: &Design,
    reports: impl Iterator<Item = &'a crate::math::strength::StrengthReport>,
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

    /// Issue 25, item 6: the reference design's 0.6 in roller is not in the catalog, so its
    /// `follower.capacity` is not evaluated and the optimizer used to leave the follower force free
    /// (`--set 'hip-cam.r4="2.6 mm"'` reported feasible fronts at 112 to 301 kN). The follower force is
    /// now bounded by the follower check's own limit, `follower.selection`'s: the largest capacity the
    /// strength module rates any catalog follower at, over the safety factor; and so whether or not the
    /// starting cams can be made. A catalog roller keeps its own capacity.
    #[test]
    fn a_stated_roller_bounds_the_follower_force_in_the_optimizer() {
        let source = DesignSource::from_path(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/reference_exact.toml"
        )))
        .unwrap();
        let d = load_design(&source, &[]).unwrap();
        let a = Analysis::full(&d).unwrap();
        let r = &a.drive.as_ref().unwrap().legs[Leg::Left];
        assert!(r.not_evaluated.iter().any(|n| n.id == "follower.capacity"));
        let best = r
            .follower
            .selection
            .candidates
            .iter()
            .map(|c| c.capacity_n)
            .fold(0.0, f64::max);
        let sf = d.hip_cam.follower_safety_factor;
        let (limits, notes) = limits_from_checks(&d, &a);
        assert_eq!(limits.follower_force_allow_n, Some(best / sf));
        assert!(notes
            .iter()
            .any(|n| n.contains("the limit of follower.selection")));
        // The crank too short for any cam: the same bound, without a strength report.
        let short = load_design(&source, &["hip-cam.r4=\"2.6 mm\"".parse().unwrap()]).unwrap();
        let b = Analysis::full(&short).unwrap();
        assert!(b.cams.is_err());
        let (limits, _) = limits_from_checks(&short, &b);
        assert_eq!(limits.follower_force_allow_n, Some(best / sf));
        // The optimizer honours it: its rows bound the follower force, and the start's 100 kN breaks it.
        let spec = crate::optimize::OptimizeSpec::from_design(&short);
        let start =
            crate::optimize::evaluate_start(&short, &b.trajectories, &spec, &limits).unwrap();
        let row = start
            .constraints
            .iter()
            .find(|c| c.group == crate::optimize::Group::FollowerForce)
            .unwrap();
        assert!(!row.satisfied, "{row:?}");
        // A catalog roller: its own capacity, as before.
        let entry = d.catalog.followers.last().unwrap();
        let with = crate::optimize::joint::with_follower(&d, Joint::Hip, entry);
        let (limits, _) = limits_from_checks(&with, &Analysis::full(&with).unwrap());
        let own = crate::math::strength::follower::rate_entry(
            &d.catalog,
            entry,
            d.hip_cam.cam_material.hardness_hrc,
            0.0,
        )
        .capacity_n;
        assert_eq!(limits.follower_force_allow_n, Some(own / sf));
    }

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
                    crate::math::strength::shaft::DiameterSource::Selected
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
