//! Golden-section search for the least value of a unimodal function on an interval.

/// Golden-section search for the least value of `f` on [a, b], down to an interval of `tol`; returns the
/// interval's middle. For a unimodal `f` this brackets the minimum (Press et al., *Numerical Recipes*,
/// 10.2); the synthesis scans that use it refine their best scan point in the intervals beside it.
pub fn golden_section_min(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > tol {
        if f1 <= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
    }
    0.5 * (a + b)
}
