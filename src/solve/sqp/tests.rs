//! Tests of the SQP method on small problems with known solutions.

use super::*;

/// Powell's example of the Maratos effect (Nocedal & Wright, Example 15.4): min 2 (x^2 + y^2 - 1) - x
/// on the unit circle (two inequalities), optimum (1, 0), multiplier of the circle 3/2. Started on the
/// circle far from the optimum, steps along the circle leave a second-order violation that the merit
/// function punishes; a bound (y >= -0.2, active nowhere near the optimum) is there so that the
/// correction has bounds to respect.
struct Maratos;
impl SmoothProblem for Maratos {
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-2.0, -0.2], vec![2.0, 2.0])
    }
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        let c = x[0] * x[0] + x[1] * x[1] - 1.0;
        Some((2.0 * c - x[0], vec![c, -c]))
    }
}

/// The second-order correction lets the trust region grow along the circle: the optimum is reached
/// in few iterations (without the correction the radius stays small and the run takes many times more).
#[test]
fn maratos_example_converges_quickly() {
    let t = 2.0f64;
    let r = solve(&Maratos, &[t.cos(), t.sin()], &SqpSettings::default());
    assert_eq!(r.stop, SqpStop::Converged, "{r:?}");
    assert!(
        (r.x[0] - 1.0).abs() < 1e-6 && r.x[1].abs() < 1e-6,
        "{:?}",
        r.x
    );
    assert!(r.iterations <= 25, "{} iterations", r.iterations);
}

/// min x + y s.t. x^2 + y^2 <= 1: optimum (-1/sqrt 2, -1/sqrt 2), multiplier 1/sqrt 2.
struct Disc;
impl SmoothProblem for Disc {
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-3.0; 2], vec![3.0; 2])
    }
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        Some((x[0] + x[1], vec![x[0] * x[0] + x[1] * x[1] - 1.0]))
    }
}

#[test]
fn linear_objective_on_a_disc() {
    let r = solve(&Disc, &[2.0, 0.5], &SqpSettings::default());
    assert_eq!(r.stop, SqpStop::Converged, "{r:?}");
    let s = -std::f64::consts::FRAC_1_SQRT_2;
    assert!(
        (r.x[0] - s).abs() < 1e-6 && (r.x[1] - s).abs() < 1e-6,
        "{:?}",
        r.x
    );
    assert!((r.multipliers[0] + s).abs() < 1e-5, "{:?}", r.multipliers);
}

/// Rosenbrock on the unit disc (Wolfram/Mathworks test problem): optimum near (0.7864, 0.6177).
struct RosenDisc;
impl SmoothProblem for RosenDisc {
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-2.0; 2], vec![2.0; 2])
    }
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        let f = 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2);
        Some((f, vec![x[0] * x[0] + x[1] * x[1] - 1.0]))
    }
}

#[test]
fn rosenbrock_on_the_disc() {
    let r = solve(&RosenDisc, &[-1.0, 0.0], &SqpSettings::default());
    assert_eq!(
        r.stop,
        SqpStop::Converged,
        "{:?} at {:?}, stat {} infeas {} iters {}",
        r.stop,
        r.x,
        r.stationarity,
        r.infeasibility,
        r.iterations
    );
    // KKT point by hand: on the circle x^2 + y^2 = 1, grad f parallel to -(x, y).
    let (x, y) = (r.x[0], r.x[1]);
    assert!((x * x + y * y - 1.0).abs() < 1e-8);
    let gx = -400.0 * x * (y - x * x) - 2.0 * (1.0 - x);
    let gy = 200.0 * (y - x * x);
    assert!(
        (gx * y - gy * x).abs() < 1e-5,
        "gradient not normal to the circle"
    );
    assert!(
        (x - 0.786_415).abs() < 1e-5 && (y - 0.617_698).abs() < 1e-5,
        "{x} {y}"
    );
}

/// A bound-constrained quadratic: min (x - 2)^2 + (y + 1)^2 on [0, 1]^2 -> (1, 0).
struct Boxed;
impl SmoothProblem for Boxed {
    fn dimension(&self) -> usize {
        2
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![0.0; 2], vec![1.0; 2])
    }
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        Some(((x[0] - 2.0).powi(2) + (x[1] + 1.0).powi(2), vec![]))
    }
}

#[test]
fn bounds_are_respected_and_active() {
    let r = solve(&Boxed, &[0.5, 0.5], &SqpSettings::default());
    assert_eq!(r.stop, SqpStop::Converged);
    assert!(
        (r.x[0] - 1.0).abs() < 1e-9 && r.x[1].abs() < 1e-9,
        "{:?}",
        r.x
    );
}

/// An infeasible problem ends at the least infeasible point: x >= 2 and x <= 1.
struct Infeasible;
impl SmoothProblem for Infeasible {
    fn dimension(&self) -> usize {
        1
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![-5.0], vec![5.0])
    }
    fn evaluate(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        Some((x[0] * x[0], vec![2.0 - x[0], x[0] - 1.0]))
    }
}

#[test]
fn an_infeasible_problem_is_not_converged() {
    let r = solve(&Infeasible, &[0.0], &SqpSettings::default());
    assert_ne!(r.stop, SqpStop::Converged);
    assert!(r.infeasibility >= 0.5 - 1e-6, "{r:?}");
}

/// The damped BFGS update by hand. With B = I, s = (1, 0) and y = (2, 0) (s'y = 2 >= 0.2 s'Bs = 0.2) it is
/// the plain update, which meets the secant condition B+ s = y; with y = (-1, 0) (negative curvature)
/// theta = 0.8 / (1 + 1) = 0.4 gives r = 0.4 y + 0.6 B s = (0.2, 0) and B+ s = r, still positive
/// definite. A linear variable's row and column stay zero.
#[test]
fn damped_bfgs_by_hand() {
    use super::linearization::damped_bfgs;
    use nalgebra::{DMatrix, DVector};
    let linear = [false, false, true];
    let mut b = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 1.0, 0.0]));
    let s = DVector::from_vec(vec![1.0, 0.0, 0.3]);
    damped_bfgs(
        &mut b,
        &s,
        &DVector::from_vec(vec![2.0, 0.0, 0.0]),
        &linear,
        false,
    );
    let bs = &b * DVector::from_vec(vec![1.0, 0.0, 0.0]);
    assert!((bs[0] - 2.0).abs() < 1e-15 && bs[1].abs() < 1e-15, "{b}");
    assert!(b.row(2).iter().chain(b.column(2).iter()).all(|v| *v == 0.0));
    let mut b = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 1.0, 0.0]));
    damped_bfgs(
        &mut b,
        &s,
        &DVector::from_vec(vec![-1.0, 0.0, 0.0]),
        &linear,
        false,
    );
    assert!(
        (b[(0, 0)] - 0.2).abs() < 1e-15 && (b[(1, 1)] - 1.0).abs() < 1e-15,
        "{b}"
    );
}

/// Both Hessian models reach the same KKT point of Rosenbrock on the unit disc.
#[test]
fn both_hessian_models_agree_on_rosenbrock() {
    let settings = |h| SqpSettings {
        hessian: h,
        ..SqpSettings::default()
    };
    let a = solve(
        &RosenDisc,
        &[-1.0, 0.0],
        &settings(super::HessianModel::Bfgs),
    );
    let b = solve(
        &RosenDisc,
        &[-1.0, 0.0],
        &settings(super::HessianModel::FiniteDifferences),
    );
    assert_eq!(a.stop, SqpStop::Converged);
    assert_eq!(b.stop, SqpStop::Converged);
    for j in 0..2 {
        assert!((a.x[j] - b.x[j]).abs() < 1e-6, "{:?} vs {:?}", a.x, b.x);
    }
}

/// An inconsistent linearisation within the trust region: rows x >= 1 and y >= 1 at the origin
/// (g = (1, 1), J = -I), trust radius 0.1, objective gradient (1, 0), B = I. No step satisfies them,
/// so the subproblem relaxes them by one variable delta (s_i = delta g_i, priced at nu sum g_i = 2 nu):
/// by hand the step is (0.1, 0.1), the trust region's corner, with delta = 0.9 (both rows then hold
/// with equality), and the largest slack is 0.9.
#[test]
fn an_inconsistent_linearisation_is_relaxed_by_hand() {
    use nalgebra::{DMatrix, DVector};
    let grad = DVector::from_column_slice(&[1.0, 0.0]);
    let jac = -DMatrix::<f64>::identity(2, 2);
    let b = DMatrix::<f64>::identity(2, 2);
    let g = [1.0, 1.0];
    let model = subproblem::QpModel {
        grad: &grad,
        g: &g,
        jac: &jac,
        b: &b,
        nu: 10.0,
    };
    let lo = [-5.0, -5.0];
    let hi = [5.0, 5.0];
    let step = subproblem::subproblem(&model, 0.1, (&[0.0, 0.0], &lo, &hi), &[]).unwrap();
    assert!(
        (step.d[0] - 0.1).abs() < 1e-12 && (step.d[1] - 0.1).abs() < 1e-12,
        "{:?}",
        step.d
    );
    assert!((step.slack - 0.9).abs() < 1e-12, "{}", step.slack);
}
