//! Self-intersection of a closed polyline (a groove flank sampled along the cycle).
//!
//! A flank that crosses itself cannot be machined: the groove would cut through its own wall. Segments are
//! swept in order of their smallest x; each pair of non-adjacent segments whose x-ranges overlap is tested
//! for a proper crossing with the orientation test (de Berg et al., Computational Geometry, sec. 2.1).
//! A flank that winds once around the cam centre with a polar angle that grows at every step cannot
//! cross itself; that is tested first, in O(n), and the sweep runs only when it fails.

/// A crossing of segment `i` (from point i to i+1) with segment `j`, at fractions along each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// First segment index.
    pub i: usize,
    /// Second segment index (j > i).
    pub j: usize,
    /// The crossing point.
    pub point: [f64; 2],
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Records the crossing of segments `i` and `j`, if they cross.
fn push_crossing(
    si: ([f64; 2], [f64; 2]),
    sj: ([f64; 2], [f64; 2]),
    i: usize,
    j: usize,
    out: &mut Vec<Crossing>,
) {
    if let Some(point) = crossing(si.0, si.1, sj.0, sj.1) {
        out.push(Crossing {
            i: i.min(j),
            j: i.max(j),
            point,
        });
    }
}

/// Proper crossing point of segments ab and cd, if any (touching at an end point does not count).
fn crossing(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<[f64; 2]> {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        let s = d1 / (d1 - d2);
        Some([a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])])
    } else {
        None
    }
}

/// Every proper crossing of non-adjacent segments of the closed polyline through `points`
/// (the last point joins the first; a repeated closing point is ignored).
///
/// The answer is that of the sweep (`sweep_crossings`), found in O(n) for the usual flank. When the
/// polyline winds once around the cam centre O with its polar angle increasing at every step
/// (`winds_once_counter_clockwise`), no two of its non-adjacent segments meet: there is no crossing.
/// A closed sampling repeats the first sample at t = 1 up to round-off, so the last segment is 1e-17 m
/// long with a direction that is noise; then the test is made without the last vertex, which leaves only
/// the two segments at that vertex that can cross anything (the others are segments of the polyline
/// without it, and adjacent in one exactly when in the other), and they are tested against every other
/// segment with the sweep's own x-range filter and crossing test. Otherwise the sweep runs.
pub fn self_crossings(points: &[[f64; 2]]) -> Vec<Crossing> {
    let mut pts = points;
    if pts.len() > 1 && pts.first() == pts.last() {
        pts = &pts[..pts.len() - 1];
    }
    let n = pts.len();
    if n < 4 {
        return Vec::new();
    }
    if winds_once_counter_clockwise(pts) {
        return Vec::new();
    }
    if !winds_once_counter_clockwise(&pts[..n - 1]) {
        return sweep_crossings(pts);
    }
    // Only pairs with segment n - 2 (p[n-2] -> p[n-1]) or n - 1 (p[n-1] -> p[0]) are left: the same
    // x-range filter and crossing test as the sweep, so the same answer.
    let seg = |i: usize| (pts[i], pts[(i + 1) % n]);
    let x_range = |i: usize| {
        let (a, b) = seg(i);
        (a[0].min(b[0]), a[0].max(b[0]))
    };
    let mut out = Vec::new();
    for i in [n - 2, n - 1] {
        let (lo, hi) = x_range(i);
        for j in 0..n {
            let adjacent = (i + 1) % n == j || (j + 1) % n == i;
            if j == i || adjacent {
                continue;
            }
            let (lo_j, hi_j) = x_range(j);
            if lo_j > hi || lo > hi_j {
                continue;
            }
            push_crossing(seg(i), seg(j), i, j, &mut out);
        }
    }
    out.sort_by_key(|c| (c.i, c.j));
    out
}

/// Smallest sine of the polar angle of one step that `winds_once_counter_clockwise` accepts. Far above
/// the rounding of a cross product (about 1e-16 relative), so the sign of every step is certain and no
/// two segments the test declares apart are within the rounding of the sweep's own orientation tests;
/// far below the step of any sampling gaitcam uses (2 pi / 1e6 = 6e-6 rad at the largest sample count).
const MIN_STEP_SIN: f64 = 1e-9;

/// True when the closed polyline through `points` (at least 3) turns counter-clockwise about the origin O
/// at every step and winds around it exactly once; then no two of its non-adjacent segments have a point
/// in common.
///
/// Tested, for every segment p_i -> p_{i+1} (indices mod n): p_i x p_{i+1} >= `MIN_STEP_SIN` |p_i| |p_{i+1}|,
/// i.e. the polar angle grows by some Delta_i in (0, pi); and exactly one step goes from y < 0 to y >= 0,
/// i.e. sum Delta_i = 2 pi. (With every Delta_i in (0, pi) such a step is exactly one whose angle interval
/// (phi_i, phi_i + Delta_i] contains a multiple of 2 pi, and (phi_0, phi_0 + 2 pi w] contains w of them
/// for a curve that winds w times around O.)
///
/// Proof of the claim. Segment i lies in the closed sector S_i of apex O spanned by p_i and p_{i+1},
/// whose directions are the arc A_i = [phi_i, phi_{i+1}] of the unwrapped polar angle, and it avoids O
/// (p_i and p_{i+1} are not parallel). Since the Delta_i are positive and sum to 2 pi, the arcs tile one
/// turn [phi_0, phi_0 + 2 pi] in order, each meeting only its two neighbours and only at an end point:
/// for non-adjacent i < j, phi_{i+1} < phi_j and phi_{j+1} < phi_i + 2 pi, because at least one arc with
/// positive Delta lies between them on either side. So non-adjacent sectors share only O, which neither
/// segment contains, and the segments are disjoint: no crossing at all, proper or touching.
fn winds_once_counter_clockwise(points: &[[f64; 2]]) -> bool {
    let n = points.len();
    let mut upward = 0usize;
    let mut a = match points.last() {
        Some(&last) if n >= 3 => last,
        _ => return false,
    };
    for &b in points {
        let cross = a[0] * b[1] - a[1] * b[0];
        let norms2 = (a[0] * a[0] + a[1] * a[1]) * (b[0] * b[0] + b[1] * b[1]);
        if !(cross > 0.0 && cross * cross >= MIN_STEP_SIN * MIN_STEP_SIN * norms2) {
            return false;
        }
        upward += usize::from(a[1] < 0.0 && b[1] >= 0.0);
        a = b;
    }
    upward == 1
}

/// Every proper crossing of non-adjacent segments of the closed polyline through `pts` (no repeated
/// closing point, at least 4 points): segments are swept in order of their smallest x (ties by index);
/// each is tested against the later ones whose x-range starts before its own ends.
fn sweep_crossings(pts: &[[f64; 2]]) -> Vec<Crossing> {
    let n = pts.len();
    let seg = |i: usize| (pts[i], pts[(i + 1) % n]);
    // (xmin, xmax, index), sorted by xmin then index: the keys once, not in every comparison.
    let mut order: Vec<(f64, f64, usize)> = (0..n)
        .map(|i| {
            let (a, b) = seg(i);
            (a[0].min(b[0]), a[0].max(b[0]), i)
        })
        .collect();
    order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.2.cmp(&b.2)));
    let mut out = Vec::new();
    for (k, &(_, hi, i)) in order.iter().enumerate() {
        for &(lo_j, _, j) in &order[k + 1..] {
            if lo_j > hi {
                break;
            }
            let adjacent = (i + 1) % n == j || (j + 1) % n == i;
            if adjacent {
                continue;
            }
            push_crossing(seg(i), seg(j), i, j, &mut out);
        }
    }
    out.sort_by_key(|c| (c.i, c.j));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn a_circle_does_not_cross_itself() {
        let pts: Vec<[f64; 2]> = (0..200)
            .map(|i| TAU * i as f64 / 200.0)
            .map(|a| [a.cos(), a.sin()])
            .collect();
        assert!(self_crossings(&pts).is_empty());
    }

    #[test]
    fn a_figure_eight_crosses_once() {
        let pts: Vec<[f64; 2]> = (0..200)
            .map(|i| TAU * i as f64 / 200.0)
            .map(|a| [a.sin(), (2.0 * a).sin() / 2.0])
            .collect();
        let c = self_crossings(&pts);
        assert_eq!(c.len(), 1, "{c:?}");
        assert!(c[0].point[0].abs() < 1e-9 && c[0].point[1].abs() < 1e-9);
    }

    /// Star-shaped, wavy, with an inner loop, sampled closed or periodic, shifted off the origin (where the
    /// O(n) test fails and the sweep runs) or with a kink at the seam: always the sweep's answer.
    #[test]
    fn the_winding_test_gives_the_sweep_s_answer() {
        let curve =
            |n: usize, closed: bool, (wave, lobe): (f64, f64), shift: f64, seam: [f64; 2]| {
                let m = if closed { n - 1 } else { n };
                let mut pts: Vec<[f64; 2]> = (0..n)
                    .map(|i| TAU * i as f64 / m as f64)
                    .map(|a| {
                        let r = 1.0 + wave * (7.0 * a).sin() + lobe * a.cos();
                        [shift + r * a.cos(), r * a.sin()]
                    })
                    .collect();
                let last = pts.len() - 1;
                pts[last] = if seam[0].is_nan() {
                    // A fish tail: the last point beyond the middle of the first segment, outwards.
                    let (a, b) = (pts[0], pts[1]);
                    [0.51 * (a[0] + b[0]), 0.51 * (a[1] + b[1])]
                } else {
                    [pts[last][0] + seam[0], pts[last][1] + seam[1]]
                };
                pts
            };
        let (mut crossings, mut certified, mut seam_crossings) = (0, 0, 0);
        for n in [8, 101, 360, 1001] {
            for closed in [false, true] {
                for wave in [(0.0, 0.0), (0.2, 0.0), (0.9, 0.0), (0.0, 2.0), (0.3, 1.5)] {
                    for shift in [0.0, 0.5, 3.0] {
                        for seam in [
                            [0.0, 0.0],
                            [1e-17, -1e-17],
                            [1e-3, -2e-2],
                            [-0.2, 0.05],
                            [f64::NAN; 2],
                        ] {
                            let pts = curve(n, closed, wave, shift, seam);
                            let fast = self_crossings(&pts);
                            let mut trimmed = pts.as_slice();
                            if trimmed.first() == trimmed.last() {
                                trimmed = &trimmed[..trimmed.len() - 1];
                            }
                            assert_eq!(
                                fast,
                                sweep_crossings(trimmed),
                                "{n} {closed} {wave:?} {shift} {seam:?}"
                            );
                            crossings += fast.len();
                            if winds_once_counter_clockwise(&trimmed[..trimmed.len() - 1]) {
                                certified += 1;
                                seam_crossings += fast.len();
                            }
                        }
                    }
                }
            }
        }
        assert!(
            crossings > seam_crossings && seam_crossings > 0 && certified > 100,
            "{crossings} {seam_crossings} {certified}"
        );
    }

    #[test]
    fn winding_twice_or_clockwise_is_not_certified() {
        let turn = |k: f64, n: usize| -> Vec<[f64; 2]> {
            (0..n)
                .map(|i| k * TAU * i as f64 / n as f64)
                .map(|a| [a.cos(), a.sin()])
                .collect()
        };
        assert!(winds_once_counter_clockwise(&turn(1.0, 50)));
        assert!(!winds_once_counter_clockwise(&turn(2.0, 50)));
        assert!(!winds_once_counter_clockwise(&turn(-1.0, 50)));
    }

    /// A limacon r = 1 + 2 cos(a) has an inner loop: one crossing at the origin... and the
    /// offset-style loop of an undercut flank looks the same.
    #[test]
    fn a_limacon_with_an_inner_loop_crosses_itself() {
        let pts: Vec<[f64; 2]> = (0..401)
            .map(|i| TAU * (i as f64 + 0.5) / 401.0)
            .map(|a| {
                let r = 1.0 + 2.0 * a.cos();
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        assert_eq!(self_crossings(&pts).len(), 1);
    }
}
