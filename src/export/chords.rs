//! Chord polylines: a smooth closed plane curve as straight chords whose sagitta (the largest distance
//! of the curve from its chord) stays within a tolerance, for CAM software that mishandles arcs.
//!
//! A chord of length c across a curve of radius of curvature R has the sagitta
//!
//! ```text
//! s = R - sqrt(R^2 - c^2 / 4)  ~  c^2 / (8 R),
//! ```
//!
//! so the error falls with the square of the chord (against the cube for the biarcs of [`super::biarc`]):
//! a chord polyline needs many more vertices for the same tolerance. **Construction**: the parameter range
//! is cut into `INITIAL_CHORDS` equal pieces; on each, the distance of the exact curve from the chord is
//! measured at `SAGITTA_SAMPLES` interior points, and a piece whose largest distance exceeds
//! `TOLERANCE_SHARE` of the tolerance (a margin for a maximum between the samples) is halved, until it
//! fits. Every vertex lies on the exact curve; the test suite re-measures every chord densely against the
//! full tolerance.

use super::biarc::{FitFailure, Segment};
use super::profile::CurveError;
use crate::core::scalar::V2;

/// The sagitta is measured at this many points inside each chord's parameter interval.
const SAGITTA_SAMPLES: usize = 24;

/// A chord is accepted when its sampled sagitta is at most this share of the tolerance.
const TOLERANCE_SHARE: f64 = 0.8;

/// Equal pieces before subdivision.
const INITIAL_CHORDS: usize = 64;

/// Subdivision stops, and the fit fails, below this parameter interval (2^-30 of the range).
const MIN_INTERVAL: f64 = 1.0 / (1u64 << 30) as f64;

/// A closed chord polyline: vertices on the curve in parameter order, the last chord back to the first.
#[derive(Debug, Clone)]
pub struct ChordPolyline {
    /// Vertices (on the exact curve), in the curve's units.
    pub vertices: Vec<V2>,
    /// Largest sampled distance of the curve from its chords, in the curve's units.
    pub max_sagitta: f64,
}

impl ChordPolyline {
    /// The chords as line segments, the last one closing the polyline.
    pub fn segments(&self) -> Vec<Segment> {
        let n = self.vertices.len();
        (0..n)
            .map(|i| Segment::Line {
                a: self.vertices[i],
                b: self.vertices[(i + 1) % n],
            })
            .collect()
    }
}

/// Chords of the closed curve `point(s)`, s in [0, 1] (point(1) = point(0)), within `tolerance`.
pub fn chord_closed(
    point: &dyn Fn(f64) -> Result<V2, CurveError>,
    tolerance: f64,
) -> Result<ChordPolyline, FitFailure> {
    let eval = |s: f64| point(s).map_err(|reason| FitFailure::Evaluation { at: s, reason });
    let mut out = ChordPolyline {
        vertices: Vec::new(),
        max_sagitta: 0.0,
    };
    // Pieces still to fit, last first: (s_start, p_start, s_end, p_end).
    let mut pending: Vec<(f64, V2, f64, V2)> = Vec::new();
    let first = eval(0.0)?;
    let mut nodes = vec![(0.0, first)];
    for i in 1..INITIAL_CHORDS {
        let s = i as f64 / INITIAL_CHORDS as f64;
        nodes.push((s, eval(s)?));
    }
    nodes.push((1.0, first));
    for w in nodes.windows(2).rev() {
        pending.push((w[0].0, w[0].1, w[1].0, w[1].1));
    }
    while let Some((sa, pa, sb, pb)) = pending.pop() {
        let chord = Segment::Line { a: pa, b: pb };
        let mut sagitta: f64 = 0.0;
        for k in 1..=SAGITTA_SAMPLES {
            let s = sa + (sb - sa) * k as f64 / (SAGITTA_SAMPLES + 1) as f64;
            sagitta = sagitta.max(chord.distance_to(eval(s)?));
        }
        if sagitta <= TOLERANCE_SHARE * tolerance {
            out.vertices.push(pa);
            out.max_sagitta = out.max_sagitta.max(sagitta);
            continue;
        }
        if sb - sa < MIN_INTERVAL {
            return Err(FitFailure::NoFit {
                at: sa,
                deviation: sagitta,
                interval: sb - sa,
            });
        }
        let sm = 0.5 * (sa + sb);
        let pm = eval(sm)?;
        pending.push((sm, pm, sb, pb));
        pending.push((sa, pa, sm, pm));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A circle of radius R: every chord's sagitta is R (1 - cos(dphi / 2)) in closed form, so the
    /// polyline must need about pi / acos(1 - tol / R) chords, and each must be within the tolerance.
    #[test]
    fn chords_of_a_circle_meet_the_closed_form_sagitta() {
        let r = 50.0;
        let tol = 0.01;
        let circle = |s: f64| Ok(V2::new(r * (TAU * s).cos(), r * (TAU * s).sin()));
        let poly = chord_closed(&circle, tol).unwrap();
        for seg in poly.segments() {
            let (a, b) = (seg.start(), seg.end());
            let half = 0.5 * (b - a).norm() / r;
            let sagitta = r * (1.0 - (1.0 - half * half).sqrt());
            assert!(sagitta <= tol, "sagitta {sagitta}");
            assert!((a.norm() - r).abs() < 1e-12);
        }
        // Equal pieces halve together: 64 * 2^k chords, the fewest with sagitta <= 0.8 tol.
        let needed = TAU / (2.0 * (1.0 - 0.8 * tol / r).acos());
        assert!(
            poly.vertices.len() as f64 >= needed,
            "{}",
            poly.vertices.len()
        );
        assert!((poly.vertices.len() as f64) < 2.0 * needed + 64.0);
    }

    #[test]
    fn an_unevaluable_curve_is_reported_with_its_parameter() {
        let bad = |s: f64| {
            if s > 0.5 {
                Err(CurveError::Cusp {
                    curve: "test curve",
                    factor: -0.5,
                })
            } else {
                Ok(V2::new(s, 0.0))
            }
        };
        let e = chord_closed(&bad, 1e-3).unwrap_err();
        assert!(
            matches!(
                e,
                FitFailure::Evaluation {
                    reason: CurveError::Cusp { .. },
                    ..
                }
            ),
            "{e:?}"
        );
        let e = e.to_string();
        assert!(
            e.starts_with("the curve cannot be evaluated at parameter 0.5"),
            "{e}"
        );
        assert!(
            e.ends_with(": the test curve has a cusp (undercut): regularity factor -0.5000"),
            "{e}"
        );
    }
}
