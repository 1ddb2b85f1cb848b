//! Angles of the linkages: wrapping to (-pi, pi], the transmission angle, and the chord between two
//! directions of a link. Generic in the scalar where the optimizer differentiates through them.

use crate::core::scalar::Real;

/// Wraps an angle to (-pi, pi], in radians.
/// (Generic in the scalar: the whole turns taken off are constants, so a dual number keeps its
/// derivatives.)
pub fn wrap_angle_rad<T: Real>(angle_rad: T) -> T {
    use std::f64::consts::{PI, TAU};
    let w = angle_rad - TAU * ((angle_rad.value() + PI) / TAU).floor();
    // floor puts w in [-pi, pi); move the closed end to +pi.
    if w.value() <= -PI {
        w + TAU
    } else {
        w
    }
}

/// Transmission angle mu between coupler and crank: the angle between the vectors B - A (coupler, direction
/// theta3) and B - H (crank, direction theta4), mu = |wrap(theta3 - theta4)| in [0, pi].
///
/// It is the interior angle at the pin B of the triangle A B H (for the four-bar, H is the rocker pivot O4
/// and theta4 the rocker angle). mu = 0 or pi is a toggle (coupler and crank collinear: the coupler force
/// has no moment about H); mu = pi/2 transmits best. The usual design rule keeps mu within 40 deg to
/// 140 deg (Norton, *Design of Machinery*, ch. 4, transmission angle); `min(mu, pi - mu)` is the acute form
/// some texts quote.
pub fn transmission_angle_rad<T: Real>(theta3_rad: T, theta4_rad: T) -> T {
    wrap_angle_rad(theta3_rad - theta4_rad).abs()
}

/// Distance, in metres, between two directions of a link of length `length_m`: the chord
/// |length (e^{i a} - e^{i b})| = 2 length |sin((a - b) / 2)|, which ignores whole turns.
pub(crate) fn chord_m(length_m: f64, a_rad: f64, b_rad: f64) -> f64 {
    2.0 * length_m * (0.5 * (a_rad - b_rad)).sin().abs()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_angle_range_and_identity() {
        assert_eq!(wrap_angle_rad(PI), PI);
        assert_eq!(wrap_angle_rad(-PI), PI);
        assert!((wrap_angle_rad(3.0 * PI) - PI).abs() < 1e-15);
        assert!((wrap_angle_rad(0.5 + 4.0 * PI) - 0.5).abs() < 1e-14);
        assert!((wrap_angle_rad(-0.5 - 6.0 * PI) + 0.5).abs() < 1e-14);
        assert_eq!(wrap_angle_rad(0.0), 0.0);
    }
}
