//! A two-objective Pareto front, cam size against peak follower force, by the epsilon-constraint
//! method (Haimes et al., 1971): minimise the cam size subject to peak force <= epsilon for epsilons
//! between the force at the smallest cam and the least force any design reaches.
//!
//! The two ends are full optimizations (the design's global phase). The points between them are a
//! continuation from the least-force end: each epsilon is a little looser than the one before, so the
//! previous point's optimum is feasible and close to the next; the local method starts there
//! (`continuation::optimize_from`), one point after the other.

use super::continuation::{optimize_from, optimum_point};
use super::{
    optimize, LoadLimits, OptimizeError, OptimizeOutcome, OptimizeSpec, Progress, Status, Term,
};
use crate::design::Design;
use crate::plot::{Chart, Series};
use serde::Serialize;
use std::sync::Arc;

/// One design on the front.
#[derive(Debug, Clone, Serialize)]
pub struct ParetoPoint {
    /// The force limit epsilon of this point, N.
    pub force_limit_n: f64,
    /// Cam outer radius, m; left out of the JSON (an empty CSV cell) when not evaluated (the point's
    /// linkage does not assemble).
    #[serde(skip_serializing_if = "crate::output::finite::not_finite")]
    pub cam_size_m: f64,
    /// Peak follower force, N; left out when not evaluated, as the cam size.
    #[serde(skip_serializing_if = "crate::output::finite::not_finite")]
    pub follower_force_n: f64,
    /// The variables (design-file key, SI value).
    pub variables: Vec<(&'static str, f64)>,
    /// Feasible.
    pub feasible: bool,
}

fn term_value(o: &OptimizeOutcome, t: Term) -> f64 {
    o.optimum
        .objective_terms
        .iter()
        .find(|x| x.term == t)
        .map_or(f64::NAN, |x| x.value_si)
}

fn point(o: &OptimizeOutcome, eps: f64) -> ParetoPoint {
    ParetoPoint {
        force_limit_n: eps,
        cam_size_m: term_value(o, Term::CamSize),
        follower_force_n: term_value(o, Term::FollowerForce),
        variables: o
            .optimum
            .variables
            .iter()
            .map(|v| (v.name, v.value_si))
            .collect(),
        feasible: !matches!(o.result, Status::Infeasible { .. }),
    }
}

/// The front with `points` designs (at least 2), from the smallest cam to the least follower force.
///
/// `traj`: the design's trajectories (from its analysis).
pub fn pareto_front(
    design: &Design,
    traj: &crate::trajectory::HipTrajectories,
    spec: &OptimizeSpec,
    limits: &LoadLimits,
    points: usize,
) -> Result<Vec<ParetoPoint>, OptimizeError> {
    let quiet: Arc<dyn Fn(Progress) + Send + Sync> = Arc::new(|_| {});
    // Both terms are tracked in every run; the weight of the force term is tiny in the size runs.
    let with = |terms: Vec<(Term, f64)>| OptimizeSpec {
        terms,
        ..spec.clone()
    };
    let size_first = with(vec![(Term::CamSize, 1.0), (Term::FollowerForce, 0.0)]);
    let force_first = with(vec![(Term::FollowerForce, 1.0), (Term::CamSize, 0.0)]);
    // The two ends (independent, seeded runs in parallel), then the points between them from the
    // least-force end up, each from the one before.
    let (smallest, least_force) = rayon::join(
        || optimize(design, traj, &size_first, limits, quiet.clone()),
        || optimize(design, traj, &force_first, limits, quiet.clone()),
    );
    let (smallest, least_force) = (smallest?, least_force?);
    let (f_hi, f_lo) = (
        term_value(&smallest, Term::FollowerForce),
        term_value(&least_force, Term::FollowerForce),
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
    use crate::analysis::Analysis;
    use crate::design::{load_design, DesignSource};
    use crate::optimize::limits_from_checks;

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
            terms: vec![(Term::CamSize, 1.0), (Term::FollowerForce, 0.0)],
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
            let full_size = term_value(&full, Term::CamSize);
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
