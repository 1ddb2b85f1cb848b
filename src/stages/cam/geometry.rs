//! The pitch curve in the cam's own frame, its derivatives, curvature, flanks and pressure angle.
//!
//! The cam turns clockwise at constant speed, one revolution per stride; in the cam's frame the roller
//! centre is at polar angle phi = theta2 + 2 pi t (brief section 3). With s = 2 pi t, R(s) the rotation by
//! s and q(s) = r2(s) u + e n the roller centre in the ground frame,
//!
//! ```text
//! P(s)   = R(s) q
//! P'(s)  = R(s) ( (r2' - e) u + r2 n )
//! P''(s) = R(s) ( (r2'' - r2) u + 2 r2' n - e n )     (J u = n, J n = -u)
//! ```
//!
//! where ' is d/ds = d/dphi. The signed curvature kappa = (P' x P'') / |P'|^3 is positive where the pitch
//! curve is convex (it runs counter-clockwise about O as phi grows); the radius of curvature is 1/kappa.
//! The groove's flanks are the true offsets of the pitch curve by the roller radius rho_f along its unit
//! normal: inner flank P + rho_f J T (towards the centre), outer flank P - rho_f J T, with T = P'/|P'|.
//! Their curvatures are kappa / (1 - kappa rho_f) (inner) and kappa / (1 + kappa rho_f) (outer); a flank
//! whose factor 1 -+ kappa rho_f is not positive has a cusp (undercut).

use nalgebra::Vector2;

use crate::core::scalar::norm;
use crate::core::scalar::Real;

/// Rotation by 90 degrees: J (x, y) = (-y, x).
pub fn perp<T: Real>(v: Vector2<T>) -> Vector2<T> {
    Vector2::new(-v[1], v[0])
}

/// Rotation of v by the angle a.
pub fn rotate(v: Vector2<f64>, a: f64) -> Vector2<f64> {
    let (s, c) = a.sin_cos();
    Vector2::new(c * v[0] - s * v[1], s * v[0] + c * v[1])
}

/// The pitch curve and its first two derivatives with respect to the cam angle, in the cam frame
/// (`f64`, or dual numbers carrying derivatives in the design variables: `core::scalar`).
#[derive(Debug, Clone, Copy)]
pub struct PitchJet<T: Real = f64> {
    /// P, metres.
    pub p: Vector2<T>,
    /// dP/dphi, metres per radian.
    pub dp: Vector2<T>,
    /// d2P/dphi2, metres per radian squared.
    pub ddp: Vector2<T>,
}

/// The pitch-curve jet at s = 2 pi t from r2 and its derivatives with respect to phi.
///
/// `r2` = [r2, dr2/dphi, d2r2/dphi2] in m, m/rad, m/rad^2; `theta2` the guide direction; `e` the offset.
pub fn pitch_jet<T: Real>(s: f64, r2: [T; 3], theta2: f64, e: T) -> PitchJet<T> {
    pitch_jet_at(s.sin_cos(), r2, theta2.sin_cos(), e)
}

/// `pitch_jet` from (sin s, cos s) and (sin theta2, cos theta2) instead of the angles: for a cycle of
/// samples whose rotations and guide direction are known already.
pub fn pitch_jet_at<T: Real>(
    (sin_s, cos_s): (f64, f64),
    r2: [T; 3],
    (sin_theta2, cos_theta2): (f64, f64),
    e: T,
) -> PitchJet<T> {
    // a u + b n with u = (cos theta2, sin theta2), n = J u = (-sin theta2, cos theta2): the guide's
    // directions are data, so only a and b carry derivatives.
    let on_guide = |a: T, b: T| {
        Vector2::new(
            a * cos_theta2 - b * sin_theta2,
            a * sin_theta2 + b * cos_theta2,
        )
    };
    let q = on_guide(r2[0], e);
    let dq = on_guide(r2[1] - e, r2[0]);
    let ddq = on_guide(r2[2] - r2[0], r2[1] * 2.0 - e);
    let rotate =
        |v: Vector2<T>| Vector2::new(v[0] * cos_s - v[1] * sin_s, v[0] * sin_s + v[1] * cos_s);
    PitchJet {
        p: rotate(q),
        dp: rotate(dq),
        ddp: rotate(ddq),
    }
}

impl<T: Real> PitchJet<T> {
    /// Signed curvature (P' x P'') / |P'|^3, 1/m; positive where convex.
    pub fn curvature_per_m(&self) -> T {
        let cross = self.dp[0] * self.ddp[1] - self.dp[1] * self.ddp[0];
        cross / norm(&self.dp).powi(3)
    }

    /// Unit tangent in the direction of growing phi.
    pub fn tangent(&self) -> Vector2<T> {
        self.dp / norm(&self.dp)
    }

    /// Unit normal towards the cam centre side (the left of the tangent).
    pub fn inward_normal(&self) -> Vector2<T> {
        perp(self.tangent())
    }

    /// Inner flank point: the pitch point moved one roller radius along the inward normal.
    pub fn inner_flank(&self, roller_radius_m: f64) -> Vector2<T> {
        self.p + self.inward_normal() * T::constant(roller_radius_m)
    }

    /// Outer flank point: the pitch point moved one roller radius along the outward normal.
    pub fn outer_flank(&self, roller_radius_m: f64) -> Vector2<T> {
        self.p - self.inward_normal() * T::constant(roller_radius_m)
    }

    /// `curvature_per_m`, `inner_flank` and `outer_flank` together, with |P'| computed once.
    pub fn curvature_and_flanks(&self, roller_radius_m: f64) -> (T, Vector2<T>, Vector2<T>) {
        let speed = norm(&self.dp);
        let cross = self.dp[0] * self.ddp[1] - self.dp[1] * self.ddp[0];
        let normal = perp(self.dp / speed) * T::constant(roller_radius_m);
        (cross / speed.powi(3), self.p + normal, self.p - normal)
    }
}

/// Pressure angle of a translating roller follower: the angle between the pitch curve's normal at the
/// roller centre and the follower's direction of motion, tan(alpha) = (dr2/dphi - e) / r2
/// (Norton, Design of Machinery, sec. 8.8, for an offset follower; e = 0 gives the brief's
/// tan(alpha) = (dr2/dphi) / r2). Signed: positive while the follower moves outwards.
pub fn pressure_angle_rad<T: Real>(r2_m: T, dr2_dphi_m: T, e_m: T) -> T {
    (dr2_dphi_m - e_m).atan2(r2_m)
}

/// Radius of curvature from a signed curvature: infinite for a straight piece.
pub fn radius_of(kappa_per_m: f64) -> f64 {
    if kappa_per_m == 0.0 {
        f64::INFINITY
    } else {
        1.0 / kappa_per_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A circular pitch curve (r2 constant, e = 0) has curvature 1/r2 everywhere.
    #[test]
    fn circle_has_its_radius_as_radius_of_curvature() {
        for i in 0..16 {
            let s = TAU * i as f64 / 16.0;
            let j = pitch_jet(s, [0.05, 0.0, 0.0], -1.2, 0.0);
            assert!((radius_of(j.curvature_per_m()) - 0.05).abs() < 1e-15);
            assert!((j.p.norm() - 0.05).abs() < 1e-15);
            // Flanks of a circle are concentric circles.
            assert!((j.inner_flank(0.0076).norm() - (0.05 - 0.0076)).abs() < 1e-15);
            assert!((j.outer_flank(0.0076).norm() - (0.05 + 0.0076)).abs() < 1e-15);
        }
    }

    /// An offset guide with constant r2 is still a circle, of radius sqrt(r2^2 + e^2).
    #[test]
    fn offset_circle() {
        let (r2, e) = (0.04, 0.01);
        let j = pitch_jet(0.7, [r2, 0.0, 0.0], 0.3, e);
        let r = r2.hypot(e);
        assert!((radius_of(j.curvature_per_m()) - r).abs() < 1e-14);
        assert!((j.p.norm() - r).abs() < 1e-15);
    }
}
