//! The roller follower as a discrete design variable (`"roller"` in `[optimize] variables`): the link
//! lengths are optimized once for every catalog follower that can carry the load case's force, and the
//! best feasible result is kept.
//!
//! Candidates are the catalog entries rated at the cam's hardness that carry the simulated follower force
//! (or the starting design's load-path peak, when larger) times the follower safety factor; the load path
//! part that depends on the linkage is a constraint of every run (`Group::FollowerForce`). An entry is
//! skipped when another candidate *dominates* it: a roller no larger, with no less capacity and no less
//! contact force on a flat track (F_flat, module `evaluate`). A larger roller only tightens the flank
//! curvature and least-radius constraints and only enlarges the cam, while the follower force and the
//! pressure angle do not depend on it, so a dominated roller cannot give a better optimum.
//!
//! The first undominated candidate is optimized with the design's global phase (which includes the
//! starting design among its starts); the others, whose problems differ from it only in the roller's
//! radius and contact limit, by the local method from its optimum (`continuation`), in parallel.
//!
//! The roller is that of the cam being optimized (`OptimizeSpec::joint`): for the knee cam, which names
//! no follower and whose checks rate the catalog's first entry of its diameter, the candidates are those
//! entries (`joint::can_carry`) and the written design gives `[knee-cam] roller-diameter`.

use super::continuation::{optimize_from, optimum_point};
use super::joint;
use super::limits::limits_of;
use super::{
    nominal_scale, optimize, CandidateReport, LoadLimits, OptimizeError, OptimizeOutcome,
    OptimizeSpec, Progress, Status,
};
use crate::core::legs::Joint;
use crate::design::Design;
use crate::io::catalog::rollers::FollowerEntry;
use crate::stages::analysis::Analysis;
use rayon::prelude::*;
use serde::Serialize;
use std::sync::Arc;

/// One candidate roller and what the optimizer made of it.
#[derive(Debug, Clone, Serialize)]
pub struct RollerTrial {
    /// Catalog designation.
    pub designation: String,
    /// Roller diameter, m.
    pub roller_diameter_m: f64,
    /// Roller width (contact length), m.
    pub roller_width_m: f64,
    /// Capacity at the cam's hardness, N.
    pub capacity_n: f64,
    /// The catalog entry has assumed figures.
    pub assumed: bool,
    /// The candidate that dominates this one (not optimized), if any.
    pub dominated_by: Option<String>,
    /// Optimized: a feasible design was found.
    pub feasible: Option<bool>,
    /// Optimized: peak of each objective term, SI (empty when dominated).
    pub objective_si: Vec<f64>,
    /// Optimized: comparison value, sum of w_j peak_j / typical size_j (lower is better).
    pub comparison: Option<f64>,
    /// This roller was chosen.
    pub chosen: bool,
}

/// The result of an optimization, with or without the roller choice.
#[derive(Debug, Clone)]
pub struct Optimized {
    /// The optimizer's outcome for the chosen roller (or the design's own).
    pub outcome: OptimizeOutcome,
    /// The starting design with the chosen roller (the design itself without the roller choice).
    pub design: Design,
    /// Notes on the limits taken from the strength checks, and on the roller choice.
    pub notes: Vec<String>,
    /// Every candidate roller (empty without the roller choice).
    pub rollers: Vec<RollerTrial>,
    /// Problem evaluations over all candidates.
    pub evaluations: usize,
    /// The starting design's roller diameter, m.
    pub start_roller_diameter_m: f64,
    /// The drive parts chosen from their catalogs (module `drive_parts`).
    pub parts: Vec<crate::stages::drive::parts::PartChoice>,
    /// The strength limits the chosen roller's optimization honoured (from that design's checks): what a
    /// Pareto front of the same design starts from (`pareto::pareto_front`).
    pub limits: LoadLimits,
    /// Why the starting design's cams of the optimized joint cannot be made (`cam::Infeasible::cause`),
    /// if so: the start's objective figures (the closed form's at the samples) are then not those of a
    /// cam, and the text says why instead of printing them.
    pub start_not_made: Option<String>,
}

/// One candidate's optimization: its index among the trials, its design, its limits and their notes,
/// the outcome.
/// A candidate roller before its optimization: its index, its design and its limits with their notes.
type Prepared = (usize, Design, (LoadLimits, Vec<String>));
type CandidateRun = (usize, Design, (LoadLimits, Vec<String>), OptimizeOutcome);

/// The weighted objective of a design point with every term over its typical size (not over the
/// starting design's value, which differs between candidate rollers): comparable across candidates.
fn weighted(spec: &OptimizeSpec, c: &CandidateReport) -> f64 {
    spec.terms
        .iter()
        .map(|(t, w)| {
            let v = c
                .objective_terms
                .iter()
                .find(|x| x.term == *t)
                .map_or(f64::NAN, |x| x.value_si);
            w * v / nominal_scale(*t)
        })
        .sum()
}

fn comparison(spec: &OptimizeSpec, o: &OptimizeOutcome) -> f64 {
    weighted(spec, &o.optimum)
}

fn violation(o: &OptimizeOutcome) -> f64 {
    match o.result {
        Status::Infeasible { violation, .. } => violation,
        _ => 0.0,
    }
}

/// The link lengths alone, with the design's own roller (and a note on why, if any).
fn with_own_roller(
    design: &Design,
    start: &Analysis,
    spec: &OptimizeSpec,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
    note: Option<String>,
) -> Result<Optimized, OptimizeError> {
    let (limits, mut notes) = limits_of(design, start, spec.joint);
    notes.extend(note);
    let traj = joint::trajectories(start, spec.joint)?;
    let outcome = optimize(design, traj, spec, &limits, progress)?;
    Ok(Optimized {
        evaluations: outcome.evaluations,
        outcome,
        design: design.clone(),
        notes,
        rollers: Vec::new(),
        start_roller_diameter_m: joint::roller(design, spec.joint).1,
        parts: Vec::new(),
        limits,
        start_not_made: None,
    })
}

/// What the optimizer does with a design's knee cams (`[knee-cam]`) when it optimizes the hip cam: a
/// note of its result.
pub const KNEE_CAMS_KEPT: &str = "the design's knee cams are kept as they are: the optimizer varies the hip cam only (--joint knee optimizes the knee cam instead), and its constraints read the hip cam's loads alone, not the knee cam's torque on the shared shaft; the re-check of the optimized design runs every check, the knee cams' and the shared shaft's included";

/// What the optimizer does with a design's hip cams when it optimizes the knee cam: a note of its
/// result.
pub const HIP_CAMS_KEPT: &str = "the knee cam is optimized (--joint knee) and the design's hip cams are kept as they are: the constraints read the knee cam's own limits and strength checks under the knee moment, not the hip cam's torque on the shared shaft; the re-check of the optimized design runs every check, the hip cams' and the shared shaft's included";

/// Optimizes the design's cam of `spec.joint`: the link lengths alone, or (with `spec.choose_roller`)
/// for every adequate, undominated catalog roller, keeping the best feasible one (else the least
/// infeasible one); then the drive parts among the variables (module `drive_parts`). The other cam is
/// held as the design has it.
///
/// `start` is the analysis of `design` (its cams and strength checks, computed once by the caller).
/// `Err` when the design has no cam of `spec.joint`.
pub fn optimize_design(
    design: &Design,
    start: &Analysis,
    spec: &OptimizeSpec,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Result<Optimized, OptimizeError> {
    joint::cam_settings(design, spec.joint)?;
    let mut o = optimize_links(design, start, spec, progress)?;
    o.start_not_made = joint::cams_not_made(start, spec.joint);
    match spec.joint {
        Joint::Hip if design.knee_cam.is_some() => o.notes.push(KNEE_CAMS_KEPT.to_string()),
        Joint::Hip => {}
        Joint::Knee => {
            o.notes.push(HIP_CAMS_KEPT.to_string());
            let given = OptimizeSpec::hip_bounds_given(design);
            if !given.is_empty() {
                let keys: Vec<&str> = given.iter().map(|v| v.key()).collect();
                o.notes.push(format!(
                    "[optimize.bounds] of {} are the hip cam's and not applied: the knee cam's variables are bounded about its own values (lengths 0.6 to 1.6 times, guide offset +-25 mm, crank offset +-30 deg)",
                    keys.join(", ")
                ));
            }
        }
    }
    if !spec.drive_parts.is_empty() {
        let (parts, notes) =
            super::drive_parts::choose_drive_parts(&o.design, start, &spec.drive_parts)?;
        o.parts = parts;
        o.notes.extend(notes);
    }
    Ok(o)
}

fn optimize_links(
    design: &Design,
    start: &Analysis,
    spec: &OptimizeSpec,
    progress: Arc<dyn Fn(Progress) + Send + Sync>,
) -> Result<Optimized, OptimizeError> {
    if !spec.choose_roller {
        return with_own_roller(design, start, spec, progress, None);
    }
    // The starting design's selection (load case and load-path peak); when it cannot be synthesized,
    // the load case's simulated force alone, or (without one) the design's own roller.
    // (The load case's follower force is the hip cam's: none for the knee cam.)
    let fallback = design
        .load_override()
        .map(|l| l.follower_force_peak_n)
        .filter(|_| spec.joint == Joint::Hip);
    let Some(selection) = super::limits::starting_selection(start, spec.joint).or_else(|| {
        fallback.map(|f| {
            crate::math::strength::follower::select_follower(
                &design.catalog,
                f,
                design.hip_cam.follower_safety_factor,
                &design.hip_cam.cam_material,
            )
        })
    }) else {
        let note = "roller: the starting design has no strength checks and no stated follower force to choose a roller for; the design's own roller is kept".to_string();
        return with_own_roller(design, start, spec, progress, Some(note));
    };
    let catalog = &design.catalog;
    // Adequate entries with their F_flat figure of merit (width x radius; the materials are common).
    let adequate: Vec<(&FollowerEntry, f64, f64)> = selection
        .candidates
        .iter()
        .filter(|c| c.adequate)
        .filter_map(|c| {
            let e = catalog.entry_named(&c.designation)?;
            Some((e, c.capacity_n, e.roller_width_m * e.roller_diameter_m))
        })
        .filter(|(e, _, _)| joint::can_carry(catalog, spec.joint, e))
        .collect();
    if adequate.is_empty() {
        // Nothing to choose: the link lengths alone, with the design's roller; the re-check then names
        // the follower check that fails.
        let note = format!(
            "roller: no catalog follower carries {:.0} N x SF {} = {:.0} N; the design's own roller is kept",
            selection.design_force_n, selection.safety_factor, selection.required_capacity_n
        );
        return with_own_roller(design, start, spec, progress, Some(note));
    }
    let mut trials: Vec<RollerTrial> = adequate
        .iter()
        .map(|(e, cap, merit)| {
            let dominated_by = adequate
                .iter()
                .find(|(o, ocap, omerit)| {
                    o.designation != e.designation
                        && o.roller_diameter_m <= e.roller_diameter_m
                        && ocap >= cap
                        && omerit >= merit
                        && (o.roller_diameter_m, -ocap, -omerit)
                            < (e.roller_diameter_m, -cap, -merit)
                })
                .map(|(o, _, _)| o.designation.clone());
            RollerTrial {
                designation: e.designation.clone(),
                roller_diameter_m: e.roller_diameter_m,
                roller_width_m: e.roller_width_m,
                capacity_n: *cap,
                assumed: e.assumed,
                dominated_by,
                feasible: None,
                objective_si: Vec::new(),
                comparison: None,
                chosen: false,
            }
        })
        .collect();
    // Name an undominated dominator (dominance is transitive, so following the chain ends at one).
    for i in 0..trials.len() {
        let mut by = trials[i].dominated_by.clone();
        while let Some(next) = by
            .as_ref()
            .and_then(|b| trials.iter().find(|t| &t.designation == b))
            .and_then(|t| t.dominated_by.clone())
        {
            by = Some(next);
        }
        trials[i].dominated_by = by;
    }
    let runs: Vec<usize> = (0..trials.len())
        .filter(|&i| trials[i].dominated_by.is_none())
        .collect();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
    // Each roller's design and limits, in parallel. The candidate roller's own cams and strength checks
    // (another design than the start) give the limits, which read its follower, contact and shaft:
    // under the starting design's walk (no roller changes it), without the foot-release drive (no
    // roller changes that either) and without the load case's own checks (nor those).
    let prepared: Vec<Result<Prepared, OptimizeError>> = runs
        .par_iter()
        .map(|&i| {
            let d = joint::with_follower(design, spec.joint, adequate[i].0);
            let mut for_limits = d.clone();
            for_limits.foot_release = None;
            let candidate = Analysis::with_loads(
                &for_limits,
                &crate::stages::analysis::Scope::cams_and_strength(),
                start.trajectories.clone(),
                start.loads.clone(),
            )?;
            let limits = limits_of(&d, &candidate, spec.joint);
            Ok((i, d, limits))
        })
        .collect();
    let mut prepared = prepared.into_iter();
    let traj = joint::trajectories(start, spec.joint)?;
    // One roller's optimization: the global phase for the first, the local method from the first's
    // optimum for the others, whose problems differ only in the roller.
    let run = |(i, d, limits): Prepared,
               from: Option<&[Vec<f64>]>|
     -> Result<CandidateRun, OptimizeError> {
        let o = match from {
            None => optimize(&d, traj, spec, &limits.0, quiet.clone())?,
            Some(starts) => optimize_from(&d, traj, spec, &limits.0, starts, false)?,
        };
        let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(Progress::Roller {
            done: k,
            of: runs.len(),
        });
        Ok((i, d, limits, o))
    };
    let first_prepared = prepared.next().expect("at least one undominated roller")?;
    let first = run(first_prepared, None)?;
    let from = vec![optimum_point(spec, &first.3)];
    let later: Vec<_> = prepared.collect::<Result<_, _>>()?;
    let mut results: Vec<Result<CandidateRun, OptimizeError>> = vec![Ok(first)];
    results.par_extend(later.into_par_iter().map(|p| run(p, Some(&from))));
    let mut best: Option<CandidateRun> = None;
    let mut evaluations = 0;
    for r in results {
        let (i, d, notes, o) = r?;
        evaluations += o.evaluations;
        let t = &mut trials[i];
        t.feasible = Some(!matches!(o.result, Status::Infeasible { .. }));
        t.objective_si = o
            .optimum
            .objective_terms
            .iter()
            .map(|x| x.value_si)
            .collect();
        t.comparison = Some(comparison(spec, &o));
        let better = match &best {
            None => true,
            Some((_, _, _, b)) => {
                let (fa, fb) = (violation(&o) <= 0.0, violation(b) <= 0.0);
                match (fa, fb) {
                    (true, false) => true,
                    (false, true) => false,
                    (true, true) => comparison(spec, &o) < comparison(spec, b),
                    (false, false) => violation(&o) < violation(b),
                }
            }
        };
        if better {
            best = Some((i, d, notes, o));
        }
    }
    let (i, d, (limits, mut notes), mut outcome) =
        best.expect("at least one undominated candidate");
    trials[i].chosen = true;
    // Compare with the design as given, with its own roller and the limits that roller has.
    let (own_limits, _) = limits_of(design, start, spec.joint);
    let traj = joint::trajectories(start, spec.joint)?;
    outcome.start = super::evaluate_start(design, traj, spec, &own_limits)?;
    let start_value = weighted(spec, &outcome.start);
    outcome.optimum.objective_scaled = comparison(spec, &outcome) / start_value;
    outcome.objective_change = outcome.optimum.objective_scaled - 1.0;
    notes.push(format!(
        "roller chosen from the catalog: {} ({:.1} mm) among {} adequate for {:.0} N x SF {} ({} optimized, {} dominated)",
        trials[i].designation,
        1e3 * trials[i].roller_diameter_m,
        trials.len(),
        selection.design_force_n,
        selection.safety_factor,
        runs.len(),
        trials.len() - runs.len()
    ));
    Ok(Optimized {
        outcome,
        design: d,
        notes,
        rollers: trials,
        evaluations,
        start_roller_diameter_m: joint::roller(design, spec.joint).1,
        parts: Vec::new(),
        limits,
        start_not_made: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::optimize::limits_from_checks;

    /// The shortcuts of the roller choice change nothing: every undominated candidate's limits, from the
    /// analysis under the starting design's walk without the foot release, equal those of its own full
    /// analysis (the walk simulated again for it); and the later candidates' optima, by the local method
    /// from the first's optimum, are no worse (1e-8) than a full optimization of each.
    #[test]
    fn later_rollers_match_their_full_optimization() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let spec = OptimizeSpec::from_design(&d);
        let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
        let start = Analysis::full(&d).unwrap();
        let o = optimize_design(&d, &start, &spec, quiet.clone()).unwrap();
        let undominated: Vec<&RollerTrial> = o
            .rollers
            .iter()
            .filter(|t| t.dominated_by.is_none())
            .collect();
        assert!(undominated.len() >= 2);
        for t in &undominated[1..] {
            let dd = joint::with_follower(
                &d,
                Joint::Hip,
                d.catalog.entry_named(&t.designation).unwrap(),
            );
            let (full_limits, _) = limits_from_checks(&dd, &Analysis::full(&dd).unwrap());
            let mut lean = dd.clone();
            lean.foot_release = None;
            let lean_analysis = Analysis::with_loads(
                &lean,
                &crate::stages::analysis::Scope::cams_and_strength(),
                start.trajectories.clone(),
                start.loads.clone(),
            )
            .unwrap();
            let (lean_limits, _) = limits_from_checks(&dd, &lean_analysis);
            assert_eq!(
                serde_json::to_string(&full_limits).unwrap(),
                serde_json::to_string(&lean_limits).unwrap(),
                "{}",
                t.designation
            );
            let full =
                optimize(&dd, &start.trajectories, &spec, &full_limits, quiet.clone()).unwrap();
            if violation(&full) <= 0.0 {
                let (mine, theirs) = (t.comparison.unwrap(), comparison(&spec, &full));
                assert!(
                    mine <= theirs * (1.0 + 1e-8),
                    "{}: {mine} against {theirs}",
                    t.designation
                );
            }
        }
    }

    /// On the reference design (roller among its variables): the chosen roller has the least objective of
    /// the feasible candidates, and a dominated roller, optimized anyway, is no better than the roller that
    /// dominates it (the argument for skipping it).
    /// The whole `gaitcam optimize` of the reference design, with the roller among the variables (issue
    /// 16's target): the same roller and the same optimum from 30 seeds, the cam size to 1e-8 relative
    /// and every link length to 1e-6 (the multi-start's own tolerance, `the_same_optimum_from_every_seed`).
    #[test]
    fn the_roller_choice_is_the_same_from_every_seed() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let start = Analysis::full(&d).unwrap();
        let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
        let (mut first, mut first_roller) = (None, None);
        for seed in 1..=30 {
            let mut spec = OptimizeSpec::from_design(&d);
            assert!(spec.choose_roller);
            spec.seed = seed;
            let o = optimize_design(&d, &start, &spec, quiet.clone()).unwrap();
            let roller = o.rollers.iter().find(|t| t.chosen).unwrap();
            let r0 = first_roller.get_or_insert_with(|| roller.designation.clone());
            assert_eq!(&roller.designation, r0, "seed {seed}");
            crate::optimize::run::tests::assert_same_optimum(seed, &o.outcome, &mut first);
        }
    }

    #[test]
    fn chosen_roller_is_best_and_dominated_ones_are_no_better() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let spec = OptimizeSpec::from_design(&d);
        assert!(spec.choose_roller);
        let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
        let start = Analysis::full(&d).unwrap();
        let o = optimize_design(&d, &start, &spec, quiet.clone()).unwrap();
        let chosen = o.rollers.iter().find(|t| t.chosen).unwrap();
        assert_eq!(
            o.design.hip_cam.follower.as_deref(),
            Some(chosen.designation.as_str())
        );
        for t in o.rollers.iter().filter(|t| t.feasible == Some(true)) {
            assert!(
                t.comparison.unwrap() >= chosen.comparison.unwrap(),
                "{}",
                t.designation
            );
        }
        let dominated: Vec<&RollerTrial> = o
            .rollers
            .iter()
            .filter(|t| t.dominated_by.is_some())
            .collect();
        assert!(!dominated.is_empty());
        for t in dominated {
            let by = o
                .rollers
                .iter()
                .find(|b| Some(&b.designation) == t.dominated_by.as_ref())
                .unwrap();
            assert!(by.roller_diameter_m <= t.roller_diameter_m && by.capacity_n >= t.capacity_n);
            let entry = d.catalog.entry_named(&t.designation).unwrap();
            let dd = joint::with_follower(&d, Joint::Hip, entry);
            let (limits, _) = limits_from_checks(&dd, &Analysis::full(&dd).unwrap());
            let run = optimize(&dd, &start.trajectories, &spec, &limits, quiet.clone()).unwrap();
            let mine = comparison(&spec, &run);
            let theirs = by.comparison.unwrap();
            assert!(
                violation(&run) > 0.0 || mine >= theirs - 1e-9,
                "{}: {mine} against {} {theirs}",
                t.designation,
                by.designation
            );
        }
    }
}
