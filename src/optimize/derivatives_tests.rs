//! The optimizer's exact first derivatives (dual numbers through the loop closure, the pitch curve and
//! the statics: `problem::CamProblem::first_order`) against central differences of its values, and its
//! values against the f64 evaluation to round-off.

use super::problem::CamProblem;
use super::{build_problem, limits_from_checks, OptimizeSpec};
use crate::design::{load_design, DesignSource};
use crate::solve::sqp::SmoothProblem;
use crate::stages::analysis::Analysis;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha12Rng;

/// The built-in design with all five continuous variables, the given overrides, and the analysis the
/// problem borrows its trajectories from.
fn five_variable_design(more: &[&str]) -> (crate::design::Design, OptimizeSpec, Analysis) {
    let mut set = vec![
        "optimize.variables=[\"r1\", \"r3\", \"r4\", \"guide-offset\", \"crank-offset\"]"
            .parse()
            .unwrap(),
    ];
    set.extend(more.iter().map(|o| o.parse().unwrap()));
    let d = load_design(&DesignSource::builtin(), &set).unwrap();
    let spec = OptimizeSpec::from_design(&d);
    let a = Analysis::full(&d).unwrap();
    (d, spec, a)
}

/// Random points of the box near the start where the linkage assembles, lifted to the epigraph.
fn feasible_points(p: &CamProblem, xi0: &[f64], count: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha12Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    while out.len() < count {
        let xi: Vec<f64> = xi0
            .iter()
            .map(|v| (v + rng.random_range(-0.15..0.15)).clamp(0.0, 1.0))
            .collect();
        if let Ok(ev) = p.evaluate_design(&xi) {
            let mut x = p.lift(&xi, &ev);
            // Off the epigraph's own active set: zeta a little above the peaks.
            for z in &mut x[xi.len()..] {
                *z *= 1.01;
            }
            out.push(x);
        }
    }
    out
}

/// Every entry of the exact Jacobian agrees with central differences of the values to 1e-6 of the
/// row's largest entry, at random points, for the simulated loads (the hip moment curve) and for the
/// load case's envelope; the gradient of the objective is exact (it is linear).
#[test]
fn exact_jacobian_matches_central_differences() {
    for more in [&[][..], &["load-case.use=override"][..]] {
        let (d, spec, a) = five_variable_design(more);
        let (limits, _) = limits_from_checks(&d, &a);
        let (p, xi0) = build_problem(&d, &spec, &limits, &a.trajectories).unwrap();
        assert!(p.has_derivatives());
        let h = 1e-6;
        let mut worst = 0.0f64;
        for x in feasible_points(&p, &xi0, 6, 11) {
            let fo = p.first_order(&x).unwrap();
            for j in 0..x.len() {
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[j] += h;
                xm[j] -= h;
                let (fp, gp) = p.evaluate(&xp).unwrap();
                let (fm, gm) = p.evaluate(&xm).unwrap();
                assert!((fo.grad[j] - (fp - fm) / (2.0 * h)).abs() < 1e-9);
                for i in 0..gp.len() {
                    let fd = (gp[i] - gm[i]) / (2.0 * h);
                    let row = fo.jac.row(i).amax().max(1e-3);
                    let err = (fo.jac[(i, j)] - fd).abs() / row;
                    worst = worst.max(err);
                    assert!(
                        err < 1e-6,
                        "{more:?} row {i} column {j}: exact {} vs differences {fd}",
                        fo.jac[(i, j)]
                    );
                }
            }
        }
        assert!(worst > 0.0);
    }
}

/// The dual-number evaluation's values are the f64 evaluation's exactly (one code path, and every dual
/// operation computes its value by the f64 operation).
#[test]
fn exact_values_are_the_f64_values() {
    let (d, spec, a) = five_variable_design(&["hip-cam.guide-offset=2 mm"]);
    let (limits, _) = limits_from_checks(&d, &a);
    let (p, xi0) = build_problem(&d, &spec, &limits, &a.trajectories).unwrap();
    for x in feasible_points(&p, &xi0, 4, 3) {
        let fo = p.first_order(&x).unwrap();
        let (f, g) = p.evaluate(&x).unwrap();
        assert_eq!(fo.f.to_bits(), f.to_bits());
        assert_eq!(fo.g.len(), g.len());
        for (a, b) in fo.g.iter().zip(&g) {
            assert_eq!(a, b);
        }
    }
}
