//! Biarc fitting: a smooth closed plane curve as a chain of circular arcs (and lines where an arc
//! degenerates), within a chordal tolerance, tangent-continuous (G1) everywhere.
//!
//! CNC and CAM software machine arcs and lines best (G02/G03/G01 directly, no spline evaluation, no
//! chattering micro-segments), and a biarc chain follows a smooth curve with O(h^3) error, so far fewer
//! entities are needed than with straight chords (O(h^2)).
//!
//! **Construction** (Bolton 1975; Meek and Walton 1992; the equal-parameter biarc of R. Juckett,
//! "Biarc interpolation", 2010): given end points p1, p2 with unit tangents t1, t2, v = p2 - p1, the two
//! arcs meet at
//!
//! ```text
//! pm = (p1 + p2 + d (t1 - t2)) / 2,   d = ( -v.(t1 + t2) + sqrt( (v.(t1 + t2))^2 + 2 (1 - t1.t2) v.v ) ) / ( 2 (1 - t1.t2) )
//! ```
//!
//! (d = v.v / (4 v.t2) when t1 = t2). The first arc leaves p1 along t1, the second arrives at p2 along t2,
//! and both share one tangent at pm, so the chain is G1 at every joint by construction. An arc from p
//! with unit tangent t to q turns the tangent by 2 atan2(t x w, t . w), w = q - p, and has signed radius
//! |w|^2 / (2 (J t) . w).
//!
//! **Adaptive subdivision**: the parameter range is cut into equal intervals; on each, a biarc is fitted
//! between the exact end points and tangents, and its distance from the exact curve is measured at
//! `DEVIATION_SAMPLES` interior points; an interval whose deviation exceeds the tolerance (times
//! `TOLERANCE_SHARE`, a margin for the maximum falling between samples) is halved, until it fits or the
//! interval is shorter than `MIN_INTERVAL` (then the fit fails with the place and the deviation).

use super::profile::CurveError;
use crate::core::scalar::V2;
use crate::core::tolerance;
use std::f64::consts::TAU;

/// Deviation is measured at this many points inside each interval.
const DEVIATION_SAMPLES: usize = 24;

/// An interval is accepted when its sampled deviation is at most this share of the tolerance: the
/// largest deviation may fall between the samples; the test suite re-measures every chain at 200 points
/// per segment against the full tolerance.
const TOLERANCE_SHARE: f64 = 0.8;

/// Equal intervals before adaptive subdivision (a cam flank turns once; 16 pieces keep every biarc's
/// turning angle small).
const INITIAL_INTERVALS: usize = 16;

/// Subdivision stops, and the fit fails, below this parameter interval (2^-30 of the range).
const MIN_INTERVAL: f64 = 1.0 / (1u64 << 30) as f64;

/// One piece of a contour: a straight line or a circular arc, in the units of the curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// Straight line from `a` to `b`.
    Line {
        /// Start point.
        a: V2,
        /// End point.
        b: V2,
    },
    /// Circular arc about `center`, from polar angle `start_rad` through the signed `sweep_rad`
    /// (positive counter-clockwise).
    Arc {
        /// Centre.
        center: V2,
        /// Radius (positive).
        radius: f64,
        /// Polar angle of the start point about the centre, rad.
        start_rad: f64,
        /// Signed angle swept, rad (positive counter-clockwise), |sweep| < 2 pi.
        sweep_rad: f64,
    },
}

impl Segment {
    /// The point at fraction u in [0, 1] along the segment.
    pub fn point(&self, u: f64) -> V2 {
        match *self {
            Segment::Line { a, b } => a + (b - a) * u,
            Segment::Arc {
                center,
                radius,
                start_rad,
                sweep_rad,
            } => {
                let ang = start_rad + u * sweep_rad;
                center + V2::new(ang.cos(), ang.sin()) * radius
            }
        }
    }

    /// Start point.
    pub fn start(&self) -> V2 {
        self.point(0.0)
    }

    /// End point.
    pub fn end(&self) -> V2 {
        self.point(1.0)
    }

    /// Unit tangent at fraction u, in the direction of travel.
    pub fn tangent(&self, u: f64) -> V2 {
        match *self {
            Segment::Line { a, b } => (b - a).normalize(),
            Segment::Arc {
                start_rad,
                sweep_rad,
                ..
            } => {
                let ang = start_rad + u * sweep_rad;
                V2::new(-ang.sin(), ang.cos()) * sweep_rad.signum()
            }
        }
    }

    /// Length.
    pub fn length(&self) -> f64 {
        match *self {
            Segment::Line { a, b } => (b - a).norm(),
            Segment::Arc {
                radius, sweep_rad, ..
            } => radius * sweep_rad.abs(),
        }
    }

    /// The shortest distance from `p` to the segment.
    pub fn distance_to(&self, p: V2) -> f64 {
        match *self {
            Segment::Line { a, b } => {
                let d = b - a;
                let len2 = d.norm_squared();
                let u = if len2 > 0.0 {
                    ((p - a).dot(&d) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (a + d * u - p).norm()
            }
            Segment::Arc {
                center,
                radius,
                start_rad,
                sweep_rad,
            } => {
                let w = p - center;
                let ang = w[1].atan2(w[0]);
                // Angle of p from the start, measured in the sweep's direction, in [0, 2 pi).
                let along = ((ang - start_rad) * sweep_rad.signum()).rem_euclid(TAU);
                if along <= sweep_rad.abs() {
                    (w.norm() - radius).abs()
                } else {
                    (self.start() - p).norm().min((self.end() - p).norm())
                }
            }
        }
    }

    /// The same segment with every length multiplied by `k` (k > 0; about the origin).
    pub fn scaled(&self, k: f64) -> Segment {
        match *self {
            Segment::Line { a, b } => Segment::Line { a: a * k, b: b * k },
            Segment::Arc {
                center,
                radius,
                start_rad,
                sweep_rad,
            } => Segment::Arc {
                center: center * k,
                radius: radius * k,
                start_rad,
                sweep_rad,
            },
        }
    }

    /// True for an arc.
    pub fn is_arc(&self) -> bool {
        matches!(self, Segment::Arc { .. })
    }
}

/// Rotation by 90 degrees counter-clockwise.
fn perp(v: V2) -> V2 {
    V2::new(-v[1], v[0])
}

/// 2-D cross product a x b.
fn cross(a: V2, b: V2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// The arc that leaves `p` along the unit tangent `t` and ends at `q`; a line when it turns by less than
/// `tolerance::ARC_DEGENERATE_RAD`; `None` when p = q.
pub fn arc_from_tangent(p: V2, t: V2, q: V2) -> Option<Segment> {
    let w = q - p;
    if w.norm() == 0.0 {
        return None;
    }
    let turn = 2.0 * cross(t, w).atan2(t.dot(&w));
    if turn.abs() < tolerance::ARC_DEGENERATE_RAD {
        return Some(Segment::Line { a: p, b: q });
    }
    let n = perp(t);
    let signed_radius = w.norm_squared() / (2.0 * n.dot(&w));
    let center = p + n * signed_radius;
    let r = p - center;
    Some(Segment::Arc {
        center,
        radius: signed_radius.abs(),
        start_rad: r[1].atan2(r[0]),
        sweep_rad: turn,
    })
}

/// The reverse of a segment (same points, opposite direction of travel).
fn reversed(s: Segment) -> Segment {
    match s {
        Segment::Line { a, b } => Segment::Line { a: b, b: a },
        Segment::Arc {
            center,
            radius,
            start_rad,
            sweep_rad,
        } => Segment::Arc {
            center,
            radius,
            start_rad: start_rad + sweep_rad,
            sweep_rad: -sweep_rad,
        },
    }
}

/// The equal-parameter biarc from (p1, t1) to (p2, t2) (unit tangents): one or two segments, G1 at
/// the joint. `None` when the tangents make the construction singular (the chord normal to both
/// tangents, or coincident end points); the caller subdivides.
pub fn biarc(p1: V2, t1: V2, p2: V2, t2: V2) -> Option<Vec<Segment>> {
    let v = p2 - p1;
    let vv = v.norm_squared();
    if vv == 0.0 {
        return None;
    }
    let vt = v.dot(&(t1 + t2));
    // d = (-vt + sqrt(vt^2 + 2 (1 - t1.t2) v.v)) / (2 (1 - t1.t2)), rationalised: stable as t1 -> t2
    // (where it becomes v.v / (4 v.t2)) and free of cancellation.
    let root = (vt * vt + 2.0 * (1.0 - t1.dot(&t2)) * vv).sqrt();
    let d = vv / (vt + root);
    if !(d.is_finite() && d > 0.0) {
        return None;
    }
    let pm = (p1 + p2 + (t1 - t2) * d) * 0.5;
    let first = arc_from_tangent(p1, t1, pm);
    let second = arc_from_tangent(p2, -t2, pm).map(reversed);
    let out: Vec<Segment> = [first, second].into_iter().flatten().collect();
    (!out.is_empty()).then_some(out)
}

/// The fitted chain and how well it fits.
#[derive(Debug, Clone)]
pub struct FittedChain {
    /// The segments in order; the end of each is the start of the next, the last ends at the first's start.
    pub segments: Vec<Segment>,
    /// Largest sampled distance from the exact curve to the chain, in the curve's units.
    pub max_deviation: f64,
}

/// Why a curve could not be fitted.
#[derive(Debug, Clone, thiserror::Error)]
pub enum FitFailure {
    /// The curve is not smooth enough there (a cusp or a tangent reversal).
    #[error("no biarc fits within the tolerance near parameter {at:.6} (deviation {deviation:.3e} after subdivision to {interval:.1e})")]
    NoFit {
        /// Curve parameter.
        at: f64,
        /// Deviation of the last attempt, in the curve's units.
        deviation: f64,
        /// Parameter interval reached.
        interval: f64,
    },
    /// The curve does not close: its end is this far from its start.
    #[error("the curve does not close: its end is {gap:.3e} from its start")]
    NotClosed {
        /// Distance between the ends, in the curve's units.
        gap: f64,
    },
    /// The curve evaluation failed.
    #[error("the curve cannot be evaluated at parameter {at:.6}: {reason}")]
    Evaluation {
        /// Curve parameter.
        at: f64,
        /// Why.
        reason: CurveError,
    },
}

/// A point and unit tangent of the curve at a parameter, or why it cannot be evaluated there.
pub type CurveSample = Result<(V2, V2), CurveError>;

/// Fits a closed curve `curve(s) -> (point, unit tangent)` over s in [0, 1] (the curve must close:
/// curve(1) = curve(0)) with a G1 chain of arcs and lines whose distance from the curve stays within
/// `tolerance` (same units as the curve). `closure_gap` is the largest admissible |curve(1) - curve(0)|.
pub fn fit_closed(
    curve: &dyn Fn(f64) -> CurveSample,
    tolerance: f64,
    closure_gap: f64,
) -> Result<FittedChain, FitFailure> {
    let eval = |s: f64| curve(s).map_err(|reason| FitFailure::Evaluation { at: s, reason });
    let start = eval(0.0)?;
    let end = eval(1.0)?;
    let gap = (end.0 - start.0).norm();
    if gap > closure_gap {
        return Err(FitFailure::NotClosed { gap });
    }
    let mut out = FittedChain {
        segments: Vec::new(),
        max_deviation: 0.0,
    };
    let mut a = (0.0, start);
    for i in 1..=INITIAL_INTERVALS {
        let s = i as f64 / INITIAL_INTERVALS as f64;
        // The last end is the start itself, bit for bit: the chain closes exactly.
        let b = (
            s,
            if i == INITIAL_INTERVALS {
                start
            } else {
                eval(s)?
            },
        );
        fit_interval(&eval, a, b, tolerance, &mut out)?;
        a = b;
    }
    Ok(out)
}

type Node = (f64, (V2, V2));

/// Fits [a, b], halving it until the biarc is within tolerance; appends to `out`.
fn fit_interval(
    eval: &dyn Fn(f64) -> Result<(V2, V2), FitFailure>,
    a: Node,
    b: Node,
    tolerance: f64,
    out: &mut FittedChain,
) -> Result<(), FitFailure> {
    let (sa, (pa, ta)) = a;
    let (sb, (pb, tb)) = b;
    let mut deviation = f64::INFINITY;
    if let Some(chain) = biarc(pa, ta, pb, tb) {
        deviation = 0.0;
        for k in 1..=DEVIATION_SAMPLES {
            let s = sa + (sb - sa) * k as f64 / (DEVIATION_SAMPLES + 1) as f64;
            let p = eval(s)?.0;
            let d = chain
                .iter()
                .map(|seg| seg.distance_to(p))
                .fold(f64::INFINITY, f64::min);
            deviation = deviation.max(d);
        }
        if deviation <= TOLERANCE_SHARE * tolerance {
            out.max_deviation = out.max_deviation.max(deviation);
            out.segments.extend(chain);
            return Ok(());
        }
    }
    if sb - sa < MIN_INTERVAL {
        return Err(FitFailure::NoFit {
            at: sa,
            deviation,
            interval: sb - sa,
        });
    }
    let sm = 0.5 * (sa + sb);
    let m = (sm, eval(sm)?);
    fit_interval(eval, a, m, tolerance, out)?;
    fit_interval(eval, m, b, tolerance, out)
}

/// Largest angle between the end tangent of each segment and the start tangent of the next, the last
/// joined to the first (a closed chain), rad.
pub fn max_joint_angle_rad(chain: &[Segment]) -> f64 {
    let n = chain.len();
    (0..n)
        .map(|i| {
            let (a, b) = (chain[i].tangent(1.0), chain[(i + 1) % n].tangent(0.0));
            cross(a, b).atan2(a.dot(&b)).abs()
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An ellipse (semi-axes 50 and 30) is fitted within 0.01, G1 at every joint, closed, and every
    /// point of the exact ellipse lies within the tolerance of the chain (sampled 20 000 times).
    #[test]
    fn ellipse_fits_within_tolerance_and_is_tangent_continuous() {
        let (a, b) = (50.0, 30.0);
        let curve = |s: f64| {
            let th = TAU * s;
            let p = V2::new(a * th.cos(), b * th.sin());
            let d = V2::new(-a * th.sin(), b * th.cos());
            Ok((p, d.normalize()))
        };
        let tol = 0.01;
        let fit = fit_closed(&curve, tol, 1e-9).unwrap();
        assert!(fit.max_deviation <= tol);
        assert!(
            max_joint_angle_rad(&fit.segments) < 1e-9,
            "{}",
            max_joint_angle_rad(&fit.segments)
        );
        for (i, s) in fit.segments.iter().enumerate() {
            let next = fit.segments[(i + 1) % fit.segments.len()];
            assert!((s.end() - next.start()).norm() < 1e-12);
        }
        let worst = (0..20_000)
            .map(|k| {
                let p = curve(k as f64 / 20_000.0).unwrap().0;
                fit.segments
                    .iter()
                    .map(|s| s.distance_to(p))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        assert!(worst <= tol, "{worst}");
        // O(h^3) convergence: an ellipse of this size needs only a few dozen arcs.
        assert!(fit.segments.len() < 100, "{}", fit.segments.len());
    }

    /// A circle is reproduced by arcs of its own radius, and a straight piece becomes a line.
    #[test]
    fn circle_gives_arcs_of_its_radius_and_a_straight_chord_a_line() {
        let chain = biarc(
            V2::new(1.0, 0.0),
            V2::new(0.0, 1.0),
            V2::new(0.0, 1.0),
            V2::new(-1.0, 0.0),
        )
        .unwrap();
        for s in &chain {
            match *s {
                Segment::Arc { center, radius, .. } => {
                    assert!(center.norm() < 1e-12 && (radius - 1.0).abs() < 1e-12);
                }
                Segment::Line { .. } => panic!("a circle gave a line"),
            }
        }
        let line = biarc(
            V2::new(0.0, 0.0),
            V2::new(1.0, 0.0),
            V2::new(2.0, 0.0),
            V2::new(1.0, 0.0),
        )
        .unwrap();
        assert!(line.iter().all(|s| !s.is_arc()));
        assert!((line.iter().map(Segment::length).sum::<f64>() - 2.0).abs() < 1e-12);
    }

    /// Distance to an arc: radial inside its sweep, to the nearer end outside it.
    #[test]
    fn distance_to_an_arc() {
        let arc = Segment::Arc {
            center: V2::zeros(),
            radius: 1.0,
            start_rad: 0.0,
            sweep_rad: -1.0,
        };
        assert!((arc.distance_to(V2::new(0.5, -0.1)) - (1.0 - 0.5f64.hypot(0.1))).abs() < 1e-12);
        // Above the x axis is outside a clockwise sweep from angle 0.
        let p = V2::new(0.0, 1.0);
        assert!((arc.distance_to(p) - (arc.start() - p).norm()).abs() < 1e-12);
    }
}
