//! A two-objective Pareto front, cam size against peak follower force, by the epsilon-constraint
//! method (Haimes et al., 1971): minimise the cam size subject to peak force <= epsilon for epsilons
//! between the force at the smallest cam and the least force any design reaches.
//!
//! The two ends are full optimizations (the design's global phase). The points between them are a
//! continuation from the least-force end: each epsilon is a little looser than the one before, so the
//! previous point's optimum is feasible and close to the next; the local method starts there
//! (`continuation::optimize_from`), one point after the other.
//!
//! [`pareto_of`] is the front `gaitcam run` and `gaitcam optimize --pareto` draw: that of an
//! optimization's design (its chosen roller) under the limits that optimization honoured, every point
//! then checked again in full (`recheck`), so that a point is *feasible* only when the re-check finds no
//! failure the optimizer's variables reach (a check the optimizer cannot see, `follower.diameter` of a
//! stated roller say, is applied there).

use super::continuation::{optimize_from, optimum_point};
use super::roller::Optimized;
use super::{
    joint, optimize, LoadLimits, OptimizeError, OptimizeOutcome, OptimizeSpec, Progress, Status,
};
use crate::core::legs::Joint;
use crate::design::Design;
use crate::design::DesignVariable;
use crate::design::ObjectiveTerm;
use crate::io::plot::{Chart, Series};
use crate::stages::analysis::Analysis;
use rayon::prelude::*;
use serde::Serialize;
use std::sync::Arc;

/// One design on the front.
#[derive(Debug, Clone, Serialize)]
pub struct ParetoPoint {
    /// The force limit epsilon of this point, N.
    pub force_limit_n: f64,
    /// Cam outer radius, m; left out of the JSON (an empty CSV cell) when not evaluated (the point's
    /// linkage does not assemble).
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub cam_size_m: f64,
    /// Peak follower force, N; left out when not evaluated, as the cam size.
    #[serde(skip_serializing_if = "crate::io::output::finite::not_finite")]
    pub follower_force_n: f64,
    /// The variables (design-file key, SI value).
    pub variables: Vec<(&'static str, f64)>,
    /// Meets every constraint of the optimizer (module `evaluate`).
    pub meets_constraints: bool,
    /// The closed-form pose (r2 m, theta3 rad) of the point's linkage at t = 0: Newton's first guess
    /// for its re-check, as the optimized design file writes it.
    #[serde(skip)]
    pub first_pose: Option<(f64, f64)>,
    /// The full re-check of the point's design ([`pareto_of`]; `None` from [`pareto_front`] alone).
    pub recheck: Option<PointRecheck>,
    /// Feasible: meets every constraint and, re-checked, fails no check that the starting design does
    /// not fail with the same value (a failure the optimizer's variables cannot reach is listed in
    /// `recheck`, not counted). Without a re-check: meets every constraint.
    pub feasible: bool,
}

/// The full re-check of one point of a front: every check of `gaitcam check --strict` on its design.
#[derive(Debug, Clone, Serialize)]
pub struct PointRecheck {
    /// Why the point's cams cannot be synthesized, if so.
    pub infeasible: Option<String>,
    /// Each failing check.
    pub failures: Vec<PointFailure>,
}

/// One failing check of a point of a front.
#[derive(Debug, Clone, Serialize)]
pub struct PointFailure {
    /// Whose check (serialised as its label: `left`, `right`, `both`, `left knee`, ...).
    pub leg: crate::core::check::CheckOwner,
    /// The check's id.
    pub id: String,
    /// The starting design fails it with the same value: the optimizer's variables do not reach it.
    pub unchanged_from_start: bool,
}

impl PointRecheck {
    /// No failure that the optimizer's variables reach, and the cams can be made.
    pub fn passes_what_the_variables_reach(&self) -> bool {
        self.infeasible.is_none() && self.failures.iter().all(|f| f.unchanged_from_start)
    }
}

/// The design of `design` with the variables of the cam of `joint` set to `values` (SI) and, as the
/// optimized design file has it (`write`), Newton's first guess at `first_pose` (r2 m, theta3 rad: the
/// closed-form pose of the new linkage at t = 0, `OptimizeOutcome::first_pose`), so that the synthesis
/// starts on the linkage's own branch.
pub fn design_with(
    design: &Design,
    joint: Joint,
    values: &[(DesignVariable, f64)],
    first_pose: Option<(f64, f64)>,
) -> Design {
    let mut d = design.clone();
    let (linkage, synthesis) = match (joint, &mut d.knee_cam) {
        (Joint::Knee, Some(k)) => (&mut k.geometry.linkage, &mut k.geometry.synthesis),
        _ => (&mut d.hip_cam.linkage, &mut d.hip_cam.synthesis),
    };
    if let Some((r2_m, theta3_rad)) = first_pose.filter(|(r2, _)| *r2 > 0.0) {
        synthesis.first_guess_r2_m = r2_m;
        synthesis.first_guess_theta3_rad = theta3_rad;
    }
    for &(v, x) in values {
        match v {
            DesignVariable::R1 => linkage.r1_m = x,
            DesignVariable::R3 => linkage.r3_m = x,
            DesignVariable::R4 => linkage.r4_m = x,
            DesignVariable::GuideOffset => linkage.guide_offset_m = x,
            DesignVariable::CrankOffset => linkage.crank_offset_rad = x,
        }
    }
    d
}

/// The Pareto front of an optimization (`roller::optimize_design`): the design it optimized, with the
/// roller it chose, under the limits that optimization honoured (`Optimized::limits`), with `points`
/// designs, each checked again in full against the starting design's analysis `start` (under its walk:
/// `recheck::recheck_under_start_loads`). The one front of `gaitcam run` and `gaitcam optimize --pareto`.
pub fn pareto_of(
    optimized: &Optimized,
    start: &Analysis,
    spec: &OptimizeSpec,
    points: usize,
) -> Result<Vec<ParetoPoint>, OptimizeError> {
    let traj = joint::trajectories(start, spec.joint)?;
    let mut front = pareto_front(&optimized.design, traj, spec, &optimized.limits, points)?;
    front.par_iter_mut().for_each(|p| {
        let values: Vec<(DesignVariable, f64)> = spec
            .variables
            .iter()
            .zip(&p.variables)
            .map(|(b, (_, v))| (b.variable, *v))
            .collect();
        let d = design_with(&optimized.design, spec.joint, &values, p.first_pose);
        let full = super::recheck::recheck_under_start_loads(start, &d);
        let r = PointRecheck {
            infeasible: full.infeasible,
            failures: full
                .failures
                .into_iter()
                .map(|f| PointFailure {
                    leg: f.key.owner,
                    id: f.check.id,
                    unchanged_from_start: f.unchanged_from_start,
                })
                .collect(),
        };
        p.feasible = p.meets_constraints && r.passes_what_the_variables_reach();
        p.recheck = Some(r);
    });
    Ok(front)
}

fn term_value(o: &OptimizeOutcome, t: ObjectiveTerm) -> f64 {
    o.optimum
        .objective_terms
        .iter()
        .find(|x| x.term == t)
        .map_or(f64::NAN, |x| x.value_si)
}

fn point(o: &OptimizeOutcome, eps: f64) -> ParetoPoint {
    ParetoPoint {
        force_limit_n: eps,
        cam_size_m: term_value(o, ObjectiveTerm::CamSize),
        follower_force_n: term_value(o, ObjectiveTerm::FollowerForce),
        variables: o
            .optimum
            .variables
            .iter()
            .map(|v| (v.name, v.value_si))
            .collect(),
        meets_constraints: !matches!(o.result, Status::Infeasible { .. }),
        first_pose: o.first_pose,
        recheck: None,
        feasible: !matches!(o.result, Status::Infeasible { .. }),
    }
}

/// The front with `points` designs (at least 2), from the smallest cam to the least follower force,
/// under `limits`, not re-checked (`feasible`: meets every constraint; [`pareto_of`] re-checks).
///
/// `traj`: the design's trajectories (from its analysis).
pub fn pareto_front(
    design: &Design,
    traj: &crate::stages::trajectory::HipTrajectories,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
    points: usize,
) -> Result<Vec<ParetoPoint>, OptimizeError> {
    let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
    // Both terms are tracked in every run; the weight of the force term is tiny in the size runs.
    let with = |terms: Vec<(ObjectiveTerm, f64)>| OptimizeSpec {
        terms,
        ..spec.clone()
    };
    let size_first = with(vec![
        (ObjectiveTerm::CamSize, 1.0),
        (ObjectiveTerm::FollowerForce, 0.0),
    ]);
    let force_first = with(vec![
        (ObjectiveTerm::FollowerForce, 1.0),
        (ObjectiveTerm::CamSize, 0.0),
    ]);
    // The two ends (independent, seeded runs in parallel), then the points between them from the
    // least-force end up, each from the one before.
    let (smallest, least_force) = rayon::join(
        || optimize(design, traj, &size_first, limits, quiet.clone()),
        || optimize(design, traj, &force_first, limits, quiet.clone()),
    );
    let (smallest, least_force) = (smallest?, least_force?);
    let (f_hi, f_lo) = (
        term_value(&smallest, ObjectiveTerm::FollowerForce),
        term_value(&least_force, ObjectiveTerm::FollowerForce),
    );
    let n = points.max(2);
    let mut previous = optimum_point(&force_first, &least_force);
    let mut between: Vec<ParetoPoint> = Vec::with_capacity(n - 2);
    for k in (1..n - 1).rev() {
        let eps = f_hi + (f_lo - f_hi) * k as f64 / (n - 1) as f64;
        let lim = LoadLimits {
            follower_force_allow_n: Some(limits.follower_force_allow_n.map_or(eps, |a| a.min(eps))),
            ..limits.clone()
        };
        let o = optimize_from(design, traj, &size_first, &lim, &[previous], false)?;
        previous = optimum_point(&size_first, &o);
        between.push(point(&o, eps));
    }
    between.reverse();
    let mut front = vec![point(&smallest, f_hi)];
    front.extend(between);
    front.push(point(&least_force, f_lo));
    Ok(front)
}

/// What the full re-check of a front's points found, in words: the checks that fail at points the
/// optimizer's constraints admit (those that make a point infeasible), and those that fail as at the
/// start (not counted: the optimizer's variables do not reach them).
pub fn recheck_words(front: &[ParetoPoint]) -> String {
    let mut reached: Vec<String> = Vec::new();
    let mut as_at_start: Vec<String> = Vec::new();
    let mut no_cam = 0;
    for r in front.iter().filter_map(|p| p.recheck.as_ref()) {
        if r.infeasible.is_some() {
            no_cam += 1;
        }
        for f in &r.failures {
            let list = if f.unchanged_from_start {
                &mut as_at_start
            } else {
                &mut reached
            };
            if !list.contains(&f.id) {
                list.push(f.id.clone());
            }
        }
    }
    let mut words = vec!["each re-checked in full".to_string()];
    if no_cam > 0 {
        words.push(format!("{no_cam} whose cams cannot be made"));
    }
    if !reached.is_empty() {
        words.push(format!("failing {}", reached.join(", ")));
    }
    if !as_at_start.is_empty() {
        words.push(format!(
            "failing as the starting design does (not counted) {}",
            as_at_start.join(", ")
        ));
    }
    format!(" ({})", words.join("; "))
}

/// The front as CSV with units in the header.
pub fn pareto_csv(front: &[ParetoPoint]) -> String {
    let mut s = String::from("force_limit_n,cam_size_m,follower_force_n,feasible");
    if let Some(p) = front.first() {
        for (k, _) in &p.variables {
            s.push_str(&format!(",{}_si", k.replace('-', "_")));
        }
    }
    s.push('\n');
    for p in front {
        // A figure that was not evaluated is an empty cell, never NaN.
        let cell = |v: f64| {
            if v.is_finite() {
                v.to_string()
            } else {
                String::new()
            }
        };
        s.push_str(&format!(
            "{},{},{},{}",
            p.force_limit_n,
            cell(p.cam_size_m),
            cell(p.follower_force_n),
            p.feasible
        ));
        for (_, v) in &p.variables {
            s.push_str(&format!(",{v}"));
        }
        s.push('\n');
    }
    s
}

/// The front as a chart.
pub fn pareto_chart(front: &[ParetoPoint], design: &str) -> Chart {
    let pts: Vec<(f64, f64)> = front
        .iter()
        .filter(|p| p.feasible)
        .map(|p| (p.follower_force_n, 1e3 * p.cam_size_m))
        .collect();
    Chart {
        title: format!("{design}: cam size against peak follower force (Pareto front)"),
        x_label: "peak follower force (N)".into(),
        y_label: "cam outer radius (mm)".into(),
        series: vec![
            Series::line("Pareto front", pts.clone()),
            Series::points("optimized designs", pts),
        ],
        equal_aspect: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::optimize::limits_from_checks;
    use crate::stages::analysis::Analysis;

    /// The continuation's inner points are as good as a full optimization (the design's multi-start)
    /// at the same force limit: the cam no larger than 1e-8 relative above it, and the force within
    /// the limit; along the front the cam grows as the force limit falls.
    #[test]
    fn inner_points_match_the_full_optimization_at_their_force_limit() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let a = Analysis::full(&d).unwrap();
        let (limits, _) = limits_from_checks(&d, &a);
        let spec = OptimizeSpec::from_design(&d);
        let front = pareto_front(&d, &a.trajectories, &spec, &limits, 4).unwrap();
        assert_eq!(front.len(), 4);
        let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
        let size_first = OptimizeSpec {
            terms: vec![
                (ObjectiveTerm::CamSize, 1.0),
                (ObjectiveTerm::FollowerForce, 0.0),
            ],
            ..spec.clone()
        };
        for p in &front[1..3] {
            assert!(p.feasible);
            assert!(
                p.follower_force_n <= p.force_limit_n * (1.0 + 1e-6),
                "{p:?}"
            );
            let lim = LoadLimits {
                follower_force_allow_n: Some(
                    limits
                        .follower_force_allow_n
                        .map_or(p.force_limit_n, |x| x.min(p.force_limit_n)),
                ),
                ..limits.clone()
            };
            let full = optimize(&d, &a.trajectories, &size_first, &lim, quiet.clone()).unwrap();
            let full_size = term_value(&full, ObjectiveTerm::CamSize);
            assert!(
                p.cam_size_m <= full_size * (1.0 + 1e-8),
                "{} vs {full_size}",
                p.cam_size_m
            );
        }
        for w in front.windows(2) {
            assert!(
                w[1].cam_size_m >= w[0].cam_size_m * (1.0 - 1e-9),
                "{front:?}"
            );
        }
    }
}
