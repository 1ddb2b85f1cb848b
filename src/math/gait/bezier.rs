//! Key-point trajectories from cubic Bezier segments (the study's method for arm and shoulder motion):
//! a few estimated positions joined smoothly, resampled over one stride and then Fourier-fitted.
//!
//! Control points P_j = (x_j, y_j), x the stride fraction and y the angle, come in groups of four sharing end
//! points (3m + 1 points, m segments). Segment i runs through P_{3i}..P_{3i+3}:
//!
//! ```text
//! B(u) = (1-u)^3 P0 + 3u(1-u)^2 P1 + 3u^2(1-u) P2 + u^3 P3,   u in [0, 1]
//! ```
//!
//! y is a function of x only when every x(u) is monotone: x'(u) = 3 [(1-u)^2 d0 + 2u(1-u) d1 + u^2 d2]
//! with d_j = x_{j+1} - x_j is a quadratic in Bernstein form, non-negative on [0, 1] exactly when
//! d0 >= 0, d2 >= 0 and d1 >= -sqrt(d0 d2). The curve runs from x = 0 to x = 1 and is treated as periodic;
//! give the last point the first one's y for a closed trajectory.

use super::data::GaitTable;
use super::error::GaitError;
use super::fit::{fit_period, Fit, HarmonicSelection, PeriodConvention};
use super::sampling::CYCLE_COLUMN;
use crate::core::tolerance::{BEZIER_MAX_ITERATIONS, BEZIER_PARAMETER};

/// Points per stride at which the study resampled its Bezier trajectories before fitting (brief section 2).
pub const BEZIER_RESAMPLE_POINTS: usize = 100;

/// A validated chain of cubic Bezier segments y(x) over one stride, x in [0, 1].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct BezierCurve {
    points: Vec<[f64; 2]>,
}

impl BezierCurve {
    /// Checks and wraps control points `[x, y]`: 3m + 1 of them (m >= 1), finite, first x = 0, last x = 1,
    /// segment end points with strictly increasing x, and every segment monotone in x (module docs).
    pub fn new(points: Vec<[f64; 2]>) -> Result<Self, GaitError> {
        let count = points.len();
        if count < 4 || (count - 1) % 3 != 0 {
            return Err(GaitError::BezierPointCount { got: count });
        }
        if let Some(index) = points
            .iter()
            .position(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            let [x, y] = points[index];
            return Err(GaitError::BezierNonFinite { index, x, y });
        }
        let (first, last) = (points[0][0], points[count - 1][0]);
        if first != 0.0 || last != 1.0 {
            return Err(GaitError::BezierEnds { first, last });
        }
        for (segment, chunk) in points.windows(4).step_by(3).enumerate() {
            let xs = [chunk[0][0], chunk[1][0], chunk[2][0], chunk[3][0]];
            if xs[3] <= xs[0] {
                return Err(GaitError::BezierNotIncreasing {
                    index: 3 * segment + 3,
                    x: xs[3],
                    previous: xs[0],
                });
            }
            let (d0, d1, d2) = (xs[1] - xs[0], xs[2] - xs[1], xs[3] - xs[2]);
            if d0 < 0.0 || d2 < 0.0 || (d1 < 0.0 && d1 * d1 > d0 * d2) {
                return Err(GaitError::BezierNotMonotone { segment, xs });
            }
        }
        Ok(Self { points })
    }

    /// The control points `[x, y]`.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// Number of cubic segments m.
    pub fn segments(&self) -> usize {
        (self.points.len() - 1) / 3
    }

    /// y at stride fraction x (taken modulo 1): finds the segment, solves x(u) = x for u by Newton steps
    /// kept inside a shrinking bisection bracket, and returns y(u).
    pub fn y_at(&self, x: f64) -> f64 {
        let x = x.rem_euclid(1.0);
        let starts = self.segments();
        let segment = (1..starts)
            .take_while(|&i| self.points[3 * i][0] <= x)
            .last()
            .unwrap_or(0);
        let p = &self.points[3 * segment..3 * segment + 4];
        let xs = [p[0][0], p[1][0], p[2][0], p[3][0]];
        let ys = [p[0][1], p[1][1], p[2][1], p[3][1]];
        let u = solve_parameter(&xs, x);
        cubic(&ys, u)
    }

    /// y at x = i/n for i = 0..n-1: one period of n equispaced samples, without the repeated end point.
    pub fn resample(&self, n: usize) -> Vec<f64> {
        (0..n).map(|i| self.y_at(i as f64 / n as f64)).collect()
    }
}

impl GaitTable {
    /// A closed table of a key-point curve: `cycle_percent` 0, 100/n, ..., 100 and `column` = y at
    /// x = i/n for i = 0..=n (the last row, x = 1, repeats the first: y is periodic).
    pub fn from_bezier(curve: &BezierCurve, n: usize, column: &str) -> Self {
        let mut y = curve.resample(n);
        y.push(curve.y_at(1.0));
        let cycle = (0..=n).map(|i| 100.0 * i as f64 / n as f64).collect();
        GaitTable::from_parts(
            vec![CYCLE_COLUMN.to_string(), column.to_string()],
            vec![cycle, y],
        )
    }
}

/// Resamples `curve` at `n_samples` points (the study used [`BEZIER_RESAMPLE_POINTS`]) and fits a Fourier
/// series by least squares in the exact convention, the n points being one period (none is dropped: the
/// resampling already omits x = 1).
pub fn fit_bezier(
    curve: &BezierCurve,
    n_samples: usize,
    selection: &HarmonicSelection,
) -> Result<Fit, GaitError> {
    fit_period(
        &curve.resample(n_samples),
        PeriodConvention::Exact,
        selection,
    )
}

/// Bernstein form of a cubic with coefficients `c` at u.
fn cubic(c: &[f64; 4], u: f64) -> f64 {
    let v = 1.0 - u;
    v * v * v * c[0] + 3.0 * u * v * (v * c[1] + u * c[2]) + u * u * u * c[3]
}

/// d/du of [`cubic`]: 3 [(1-u)^2 (c1 - c0) + 2u(1-u)(c2 - c1) + u^2 (c3 - c2)].
fn cubic_derivative(c: &[f64; 4], u: f64) -> f64 {
    let v = 1.0 - u;
    3.0 * (v * v * (c[1] - c[0]) + 2.0 * u * v * (c[2] - c[1]) + u * u * (c[3] - c[2]))
}

/// u in [0, 1] with x(u) = x for a monotone segment with x0 <= x <= x3 (clamped otherwise).
fn solve_parameter(xs: &[f64; 4], x: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    let mut u = ((x - xs[0]) / (xs[3] - xs[0])).clamp(0.0, 1.0);
    for _ in 0..BEZIER_MAX_ITERATIONS {
        let f = cubic(xs, u) - x;
        if f.abs() <= BEZIER_PARAMETER || hi - lo <= BEZIER_PARAMETER {
            break;
        }
        if f < 0.0 {
            lo = u;
        } else {
            hi = u;
        }
        let slope = cubic_derivative(xs, u);
        let newton = u - f / slope;
        u = if slope > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn straight_control_polygon_reproduces_the_line() {
        // Points on y = 2x + 1 with uneven x spacing, so x(u) is not linear in u.
        let line = |x: f64| [x, 2.0 * x + 1.0];
        let xs = [0.0, 0.05, 0.3, 0.4, 0.41, 0.9, 1.0];
        let curve = BezierCurve::new(xs.iter().map(|&x| line(x)).collect()).unwrap();
        assert_eq!(curve.segments(), 2);
        for i in 0..=200 {
            let x = i as f64 / 200.0 * 0.999;
            assert!((curve.y_at(x) - (2.0 * x + 1.0)).abs() < 1e-12, "x = {x}");
        }
        assert_eq!(curve.resample(4).len(), 4);
        assert!((curve.resample(4)[2] - 2.0).abs() < 1e-12);
    }

    /// Four quarter-wave segments with end tangents of sin(2 pi x): a C1 curve within about 0.3 % of the
    /// sine. Its fit with harmonics 1..=9 on 100 points is sin(2 pi t) to that accuracy.
    #[test]
    fn sine_like_bezier_fits_with_small_error() {
        let slope = TAU / 12.0; // dy over one third of a quarter wave, x spacing 1/12
        let mut points = vec![[0.0, 0.0]];
        for q in 0..4 {
            let x0 = q as f64 / 4.0;
            let y3 = [1.0, 0.0, -1.0, 0.0][q];
            let (y1, y2) = match q {
                0 => (slope, 1.0),
                1 => (1.0, slope),
                2 => (-slope, -1.0),
                _ => (-1.0, -slope),
            };
            points.push([x0 + 1.0 / 12.0, y1]);
            points.push([x0 + 2.0 / 12.0, y2]);
            points.push([x0 + 0.25, y3]);
        }
        let curve = BezierCurve::new(points).unwrap();
        for i in 0..100 {
            let x = i as f64 / 100.0;
            assert!((curve.y_at(x) - (TAU * x).sin()).abs() < 0.03, "x = {x}");
        }
        let fit = fit_bezier(&curve, BEZIER_RESAMPLE_POINTS, &HarmonicSelection::up_to(9)).unwrap();
        assert_eq!(fit.samples, 100);
        assert_eq!(fit.convention, PeriodConvention::Exact);
        assert!(fit.report.max_error < 1e-3, "{}", fit.report.max_error);
        assert!((fit.series.terms[0].sin - 1.0).abs() < 0.03);
        assert!(fit.series.terms[0].cos.abs() < 1e-9);
    }

    #[test]
    fn invalid_control_points_are_reported() {
        let m = |p: Vec<[f64; 2]>| BezierCurve::new(p).unwrap_err().to_string();
        let ok = vec![[0.0, 0.0], [0.2, 1.0], [0.6, 1.0], [1.0, 0.0]];
        assert!(BezierCurve::new(ok.clone()).is_ok());
        assert!(m(ok[..3].to_vec()).contains("3m+1 control points (4, 7, 10, ...), got 3"));
        let mut p = ok.clone();
        p.push([1.0, 0.0]);
        assert!(m(p).contains("got 5"));
        let mut p = ok.clone();
        p[3][0] = 0.9;
        assert!(m(p).contains("from x = 0 to x = 1, got x = 0 to x = 0.9"));
        let mut p = ok.clone();
        p[1][1] = f64::NAN;
        assert!(m(p).contains("point 1 is (0.2, NaN)"));
        let mut p = vec![
            [0.0, 0.0],
            [0.2, 0.0],
            [0.4, 0.0],
            [0.6, 0.0],
            [0.7, 0.0],
            [0.8, 0.0],
            [1.0, 0.0],
        ];
        p[3][0] = 0.0;
        let text = m(p);
        assert!(text.contains("point 3 has x = 0 after x = 0"), "{text}");
        let text = m(vec![[0.0, 0.0], [1.5, 0.0], [-0.5, 0.0], [1.0, 0.0]]);
        assert!(
            text.contains("segment 0 (control points 0..=3) is not monotone"),
            "{text}"
        );
        // An inner dip that x'(u) >= 0 still allows: d = (0.4, -0.1, 0.7), 0.01 <= 0.28.
        assert!(BezierCurve::new(vec![[0.0, 0.0], [0.4, 0.0], [0.3, 0.0], [1.0, 0.0]]).is_ok());
    }

    /// Closed form at the ends of a cubic Bezier: B(0) = P0, B(1) = P3, B'(0) = 3 (P1 - P0),
    /// B'(1) = 3 (P3 - P2), so dy/dx at a segment's ends is the slope of the control polygon's end legs.
    /// Checked by one-sided differences of y_at on every segment of a three-segment curve.
    #[test]
    fn the_curve_passes_through_its_end_points_with_the_control_polygons_tangents() {
        let p = vec![
            [0.0, 10.0],
            [0.1, 14.0],
            [0.25, 20.0],
            [0.3, 18.0],
            [0.4, 15.0],
            [0.55, -6.0],
            [0.7, -8.0],
            [0.8, -9.0],
            [0.9, 8.0],
            [1.0, 10.0],
        ];
        let curve = BezierCurve::new(p.clone()).unwrap();
        let h = 1e-6;
        for s in 0..3 {
            let (p0, p1, p2, p3) = (p[3 * s], p[3 * s + 1], p[3 * s + 2], p[3 * s + 3]);
            assert!(
                (curve.y_at(p0[0]) - p0[1]).abs() < 1e-12,
                "segment {s} start"
            );
            assert!(
                (curve.y_at(p3[0] - 1e-13) - p3[1]).abs() < 1e-9,
                "segment {s} end"
            );
            let start = (curve.y_at(p0[0] + h) - curve.y_at(p0[0])) / h;
            let end = (curve.y_at(p3[0] - 1e-13) - curve.y_at(p3[0] - h)) / h;
            let polygon_start = (p1[1] - p0[1]) / (p1[0] - p0[0]);
            let polygon_end = (p3[1] - p2[1]) / (p3[0] - p2[0]);
            let close = |a: f64, b: f64| (a - b).abs() < 1e-3 * b.abs().max(1.0);
            assert!(close(start, polygon_start), "{s}: {start} {polygon_start}");
            assert!(close(end, polygon_end), "{s}: {end} {polygon_end}");
        }
        // x = 1 is the stride's end, taken modulo 1: the start again (the curve closes).
        assert_eq!(curve.y_at(1.0), 10.0);
    }

    /// Key points sampled off a known series f(t) = 10 + 20 cos(2 pi t) + 5 sin(4 pi t): 20 segments
    /// with end points on f and inner control points along its tangents (cubic Hermite in Bezier form,
    /// P1 = P0 + (h/3)(1, f'), P2 = P3 - (h/3)(1, f'); its error is at most h^4 max|f(4)| / 384,
    /// 2.5e-3 deg for h = 0.05), resampled on 100 points and fitted: the series comes back within that.
    #[test]
    fn key_points_off_a_fourier_series_fit_back_to_it() {
        let f = |t: f64| 10.0 + 20.0 * (TAU * t).cos() + 5.0 * (2.0 * TAU * t).sin();
        let df = |t: f64| -20.0 * TAU * (TAU * t).sin() + 10.0 * TAU * (2.0 * TAU * t).cos();
        let m = 20;
        let h = 1.0 / m as f64;
        let mut points = vec![[0.0, f(0.0)]];
        for i in 0..m {
            let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
            points.push([a + h / 3.0, f(a) + h / 3.0 * df(a)]);
            points.push([b - h / 3.0, f(b) - h / 3.0 * df(b)]);
            points.push([b, f(b)]);
        }
        points[3 * m][0] = 1.0;
        let curve = BezierCurve::new(points).unwrap();
        let fit = fit_bezier(&curve, BEZIER_RESAMPLE_POINTS, &HarmonicSelection::up_to(3)).unwrap();
        let bound = h.powi(4) * (20.0 * TAU.powi(4) + 5.0 * (2.0 * TAU).powi(4)) / 384.0;
        assert!((fit.series.mean - 10.0).abs() < bound);
        let t = &fit.series.terms;
        assert!(
            (t[0].cos - 20.0).abs() < bound && t[0].sin.abs() < bound,
            "{t:?}"
        );
        assert!(
            t[1].cos.abs() < bound && (t[1].sin - 5.0).abs() < bound,
            "{t:?}"
        );
        assert!(t[2].cos.abs() < bound && t[2].sin.abs() < bound, "{t:?}");
        assert!(fit.report.max_error < bound);
    }

    #[test]
    fn parameter_solve_inverts_a_nonlinear_x() {
        let xs = [0.0, 0.0, 0.9, 1.0];
        for i in 0..=50 {
            let u = i as f64 / 50.0;
            let x = cubic(&xs, u);
            assert!((solve_parameter(&xs, x) - u).abs() < 1e-9, "u = {u}");
        }
    }
}
