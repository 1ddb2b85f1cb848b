//! The dyad, two links joined at a pin: where it closes between two points (circle-circle intersection)
//! and whether it can; the 2-D cross product that says its side.

use super::AssemblyFailure;
use crate::core::tolerance;
use nalgebra::Vector2;

/// 2-D cross product a x b = a_x b_y - a_y b_x (positive when b is counter-clockwise from a).
pub(crate) fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Closes a dyad: the point B at distance `from_a_m` from A and `from_p_m` from P, on the side `side`
/// (+1: left of the directed line A -> P, i.e. (P - A) x (B - A) > 0; -1: right).
///
/// Circle-circle intersection with d = |P - A|, e = (P - A) / d, e_perp = e rotated by +90 deg:
/// a = (from_a^2 - from_p^2 + d^2) / (2 d), h = sqrt(from_a^2 - a^2), B = A + a e + side h e_perp.
/// Assembly needs |from_a - from_p| <= d <= from_a + from_p.
pub(crate) fn close_dyad(
    a: &Vector2<f64>,
    p: &Vector2<f64>,
    from_a_m: f64,
    from_p_m: f64,
    side: f64,
) -> Result<Vector2<f64>, AssemblyFailure> {
    let ap = p - a;
    let d = ap.norm();
    check_dyad(d, from_a_m, from_p_m)?;
    let e = ap / d;
    let e_perp = Vector2::new(-e[1], e[0]);
    let along = (from_a_m * from_a_m - from_p_m * from_p_m + d * d) / (2.0 * d);
    let h = (from_a_m * from_a_m - along * along).max(0.0).sqrt();
    Ok(a + e * along + e_perp * (side * h))
}

/// Whether a dyad of links `from_a_m` and `from_p_m` can join two points `distance_m` apart:
/// |from_a - from_p| <= distance <= from_a + from_p (and distance > `tolerance::LENGTH_M`, else the
/// direction of the dyad is undefined). NaN fails as too short.
pub(crate) fn check_dyad(
    distance_m: f64,
    from_a_m: f64,
    from_p_m: f64,
) -> Result<(), AssemblyFailure> {
    let reach = from_a_m + from_p_m;
    let min = (from_a_m - from_p_m).abs();
    if distance_m.is_nan() || distance_m > reach {
        return Err(AssemblyFailure::DyadTooShort {
            distance_m,
            reach_m: reach,
        });
    }
    if distance_m < min || distance_m <= tolerance::LENGTH_M {
        return Err(AssemblyFailure::DyadTooClose {
            distance_m,
            min_m: min,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dyad_3_4_5_triangle() {
        // A = (0, 0), P = (5, 0), |AB| = 3, |PB| = 4: B = (9/5, +-12/5).
        let a = Vector2::new(0.0, 0.0);
        let p = Vector2::new(5.0, 0.0);
        let left = close_dyad(&a, &p, 3.0, 4.0, 1.0).unwrap();
        let right = close_dyad(&a, &p, 3.0, 4.0, -1.0).unwrap();
        assert!((left - Vector2::new(1.8, 2.4)).norm() < 1e-15);
        assert!((right - Vector2::new(1.8, -2.4)).norm() < 1e-15);
        assert!(cross(&(p - a), &(left - a)) > 0.0);
    }

    #[test]
    fn dyad_failures_carry_numbers() {
        let a = Vector2::new(0.0, 0.0);
        let far = close_dyad(&a, &Vector2::new(8.0, 0.0), 3.0, 4.0, 1.0).unwrap_err();
        assert_eq!(
            far,
            AssemblyFailure::DyadTooShort {
                distance_m: 8.0,
                reach_m: 7.0
            }
        );
        let near = close_dyad(&a, &Vector2::new(0.5, 0.0), 3.0, 4.0, 1.0).unwrap_err();
        assert_eq!(
            near,
            AssemblyFailure::DyadTooClose {
                distance_m: 0.5,
                min_m: 1.0
            }
        );
        assert!(near.to_string().contains(
            "the pivots are 500.0 mm too close (distance 500.0 mm < |coupler - crank| = 1000.0 mm)"
        ));
        assert!(far
            .to_string()
            .contains("coupler + crank are 1000.0 mm short of the pivot distance"));
    }
}
