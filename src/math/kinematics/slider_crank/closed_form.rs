//! Closed-form synthesis (theta4 given: r2 and theta3 on a `Branch`), its derivatives up to third order
//! with respect to theta4, and the loop jets: the same derivatives in any parameter by the chain rule.

use serde::Serialize;
use std::ops::Mul;

use super::{Branch, LoopPose, SliderCrank};
use crate::core::scalar::Real;
use crate::core::tolerance;
use crate::math::kinematics::error::AssemblyFailure;
use crate::math::kinematics::wrap_angle_rad;

/// A scalar and its first three derivatives with respect to one parameter: [f, f', f'', f'''].
pub type Jet<T = f64> = [T; 4];

/// r2 and theta3 with their first three derivatives with respect to one parameter (theta4 itself, or the
/// stride fraction or time when built by `SliderCrank::loop_jet`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoopJet<T = f64> {
    /// [r2, r2', r2'', r2'''], in metres per unit of the parameter to the power k.
    pub r2_m: Jet<T>,
    /// [theta3, theta3', theta3'', theta3'''], in radians per unit of the parameter to the power k.
    pub theta3_rad: Jet<T>,
}

/// The closed form of the design's branch at one crank angle with its intermediate quantities
/// (`SliderCrank::branch_pose`), for callers that go on to Newton's branch check and the derivatives: one
/// `sin_cos` of d = theta4 - theta2 and one square root serve all three.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BranchPose<T = f64> {
    /// Crank angle theta4, in radians.
    pub theta4_rad: T,
    /// sin(theta4 - theta2).
    pub sin_d: T,
    /// cos(theta4 - theta2).
    pub cos_d: T,
    /// c = r1 sin(theta1 - theta2) + r4 sin(theta4 - theta2) - e = r3 sin(theta3 - theta2), in metres.
    pub c_m: T,
    /// g = sqrt(r3^2 - c^2) = s r3 cos(theta3 - theta2) >= 0, in metres.
    pub g_m: T,
    /// r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - s g, in metres.
    pub r2_m: T,
}

/// Faa di Bruno's formula to third order: the derivatives of y(t) = f(x(t)).
///
/// `f` = [f, df/dx, d2f/dx2, d3f/dx3] at x(t), `x` = [x, x', x'', x'''] (derivatives in t):
/// y' = f' x', y'' = f'' x'^2 + f' x'', y''' = f''' x'^3 + 3 f'' x' x'' + f' x'''.
/// The inner jet's scalar `X` may be `f64` where only f depends on the design variables (the
/// optimizer's hip jet: its time derivatives are data), which spares the dual products of constants.
pub fn compose_jet<T: Real + Mul<X, Output = T>, X: Copy>(f: Jet<T>, x: [X; 4]) -> Jet<T> {
    [
        f[0],
        f[1] * x[1],
        f[2] * x[1] * x[1] + f[1] * x[2],
        f[3] * x[1] * x[1] * x[1] + f[2] * 3.0 * x[1] * x[2] + f[1] * x[3],
    ]
}

impl SliderCrank {
    /// Closed-form synthesis on the design's branch (see `closed_form_on`).
    pub fn closed_form(&self, theta4_rad: f64) -> Result<LoopPose, AssemblyFailure> {
        self.closed_form_on(theta4_rad, self.branch)
    }

    /// Closed-form synthesis: r2 and theta3 for the crank angle theta4 on `branch`.
    ///
    /// On n: r3 sin(theta3 - theta2) = c(theta4) (`pin_offset_m`), so assembly needs |c| <= r3; then
    /// cos(theta3 - theta2) = s sqrt(1 - (c/r3)^2) with s = +1 `Outward`, -1 `Inward`, and on u:
    /// r2 = r1 cos(theta1 - theta2) + r4 cos(theta4 - theta2) - r3 cos(theta3 - theta2).
    /// With theta1 = theta2 = -90 deg and e = 0 (the reference layout) c = r4 cos theta4, so the loop fails
    /// to assemble exactly when |r4 cos theta4| > r3.
    pub fn closed_form_on(
        &self,
        theta4_rad: f64,
        branch: Branch,
    ) -> Result<LoopPose, AssemblyFailure> {
        let c = self.pin_offset_m(theta4_rad);
        if c.is_nan() || c.abs() > self.r3_m {
            return Err(AssemblyFailure::PinBeyondCoupler {
                c_abs_m: c.abs(),
                r3_m: self.r3_m,
            });
        }
        let sg = branch.sign() * (self.r3_m * self.r3_m - c * c).sqrt();
        let r2 = self.r1_m * (self.theta1_rad - self.theta2_rad).cos()
            + self.r4_m * (theta4_rad - self.theta2_rad).cos()
            - sg;
        Ok(LoopPose {
            theta4_rad,
            r2_m: r2,
            theta3_rad: wrap_angle_rad(self.theta2_rad + c.atan2(sg)),
        })
    }
}

impl<T: Real> SliderCrank<T> {
    /// r2 and theta3 with their first three derivatives with respect to theta4, on the design's branch.
    ///
    /// With d = theta4 - theta2, c = r1 sin(theta1 - theta2) + r4 sin d - e (c' = r4 cos d,
    /// c'' = -r4 sin d, c''' = -r4 cos d), p = r1 cos(theta1 - theta2) + r4 cos d, g = sqrt(r3^2 - c^2):
    /// r2 = p - s g, where differentiating g^2 = r3^2 - c^2 gives
    /// g g' = -c c', g g'' + g'^2 = -(c'^2 + c c''), g g''' + 3 g' g'' = -(3 c' c'' + c c''').
    /// For psi = theta3 - theta2 (r3 sin psi = c, r3 cos psi = s g):
    /// psi' = c' / (s g), psi'' = (c'' + c psi'^2) / (s g),
    /// psi''' = (c''' + 3 c psi' psi'' + s g psi'^3) / (s g).
    /// At |c| = r3 (g = 0, coupler perpendicular to the guide) the derivatives are unbounded:
    /// `AssemblyFailure::CouplerNormalToGuide`.
    pub fn derivatives_wrt_theta4(&self, theta4_rad: T) -> Result<LoopJet<T>, AssemblyFailure> {
        let sin_cos_d = (theta4_rad - self.theta2_rad).sin_cos();
        self.derivatives_wrt_theta4_at(theta4_rad, sin_cos_d, self.hip_on_guide_m())
    }

    /// `derivatives_wrt_theta4` from (sin d, cos d), d = theta4 - theta2, and H in the guide's frame
    /// (`hip_on_guide_m`), for a caller that has them already (the optimizer's rows: the pin offset's
    /// test of assembly reads the same sine, and H is one per candidate).
    pub fn derivatives_wrt_theta4_at(
        &self,
        theta4_rad: T,
        sin_cos_d: (T, T),
        hip_on_guide_m: (T, T),
    ) -> Result<LoopJet<T>, AssemblyFailure> {
        let pose = self.branch_pose_with(theta4_rad, sin_cos_d, hip_on_guide_m)?;
        let (r2, [c1, c2, c3]) = self.r2_wrt_theta4(&pose)?;
        let c = pose.c_m;
        let sg = pose.g_m * self.branch.sign();
        let psi1 = c1 / sg;
        let psi2 = (c2 + c * psi1 * psi1) / sg;
        let psi3 = (c3 + c * 3.0 * psi1 * psi2 + sg * psi1 * psi1 * psi1) / sg;
        Ok(LoopJet {
            r2_m: r2,
            theta3_rad: [
                wrap_angle_rad(c.atan2(sg) + self.theta2_rad),
                psi1,
                psi2,
                psi3,
            ],
        })
    }

    /// The closed form of the design's branch at theta4, from (sin d, cos d), d = theta4 - theta2, with
    /// c and g kept (see `BranchPose`): the arithmetic of `closed_form` without theta3 (no `atan2`).
    pub fn branch_pose(
        &self,
        theta4_rad: T,
        sin_cos_d: (T, T),
    ) -> Result<BranchPose<T>, AssemblyFailure> {
        self.branch_pose_with(theta4_rad, sin_cos_d, self.hip_on_guide_m())
    }

    /// H in the guide's frame: (r1 sin(theta1 - theta2), r1 cos(theta1 - theta2)), in metres.
    pub fn hip_on_guide_m(&self) -> (T, T) {
        let (s, c) = (self.theta1_rad - self.theta2_rad).sin_cos();
        (self.r1_m * s, self.r1_m * c)
    }

    /// `branch_pose` with H in the guide's frame (`hip_on_guide_m`) given.
    pub(super) fn branch_pose_with(
        &self,
        theta4_rad: T,
        (sin_d, cos_d): (T, T),
        (hip_n_m, hip_u_m): (T, T),
    ) -> Result<BranchPose<T>, AssemblyFailure> {
        let c = hip_n_m + self.r4_m * sin_d - self.guide_offset_m;
        if c.value().is_nan() || c.value().abs() > self.r3_m.value() {
            return Err(AssemblyFailure::PinBeyondCoupler {
                c_abs_m: c.value().abs(),
                r3_m: self.r3_m.value(),
            });
        }
        let g = (self.r3_m * self.r3_m - c * c).sqrt();
        let r2 = hip_u_m + self.r4_m * cos_d - g * self.branch.sign();
        Ok(BranchPose {
            theta4_rad,
            sin_d,
            cos_d,
            c_m: c,
            g_m: g,
            r2_m: r2,
        })
    }

    /// [r2, dr2/dtheta4, d2r2/dtheta4^2, d3r2/dtheta4^3] at a branch pose (the r2 half of
    /// `derivatives_wrt_theta4`, whose doc gives the equations), and [c', c'', c'''] for theta3's half.
    fn r2_wrt_theta4(&self, pose: &BranchPose<T>) -> Result<(Jet<T>, [T; 3]), AssemblyFailure> {
        let (c, g) = (pose.c_m, pose.g_m);
        if g.value() <= tolerance::LENGTH_M {
            return Err(AssemblyFailure::CouplerNormalToGuide {
                c_abs_m: c.value().abs(),
                r3_m: self.r3_m.value(),
            });
        }
        let (r4, sin_d, cos_d) = (self.r4_m, pose.sin_d, pose.cos_d);
        let (c1, c2, c3) = (r4 * cos_d, -r4 * sin_d, -r4 * cos_d);
        let (p1, p2, p3) = (-r4 * sin_d, -r4 * cos_d, r4 * sin_d);
        let g1 = -c * c1 / g;
        let g2 = -(c1 * c1 + c * c2 + g1 * g1) / g;
        let g3 = -(c1 * 3.0 * c2 + c * c3 + g1 * 3.0 * g2) / g;
        let s = self.branch.sign();
        Ok((
            [pose.r2_m, p1 - g1 * s, p2 - g2 * s, p3 - g3 * s],
            [c1, c2, c3],
        ))
    }

    /// r2(t) with its first three derivatives in any parameter t, from the branch pose at theta4(t) and
    /// the jet theta4 = [th, th', th'', th''']: the r2 half of `loop_jet` without solving the closed form
    /// again. `AssemblyFailure::CouplerNormalToGuide` as in `derivatives_wrt_theta4`.
    pub fn r2_jet_at(
        &self,
        pose: &BranchPose<T>,
        theta4: Jet<T>,
    ) -> Result<Jet<T>, AssemblyFailure> {
        Ok(compose_jet(self.r2_wrt_theta4(pose)?.0, theta4))
    }

    /// r2(t) and theta3(t) with derivatives in any parameter t, from theta4(t) = [th, th', th'', th'''].
    ///
    /// The chain rule (`compose_jet`, Faa di Bruno) applied to `derivatives_wrt_theta4`:
    /// r2' = r2_th th', r2'' = r2_thth th'^2 + r2_th th'',
    /// r2''' = r2_ththth th'^3 + 3 r2_thth th' th'' + r2_th th''', and likewise for theta3. With t the stride fraction these are the follower's displacement, velocity,
    /// acceleration and jerk per stride; divide by the stride period to the power k for time.
    pub fn loop_jet(&self, theta4: Jet<T>) -> Result<LoopJet<T>, AssemblyFailure> {
        let d = self.derivatives_wrt_theta4(theta4[0])?;
        Ok(LoopJet {
            r2_m: compose_jet(d.r2_m, theta4),
            theta3_rad: compose_jet(d.theta3_rad, theta4),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::slider_crank::test_support::*;
    use crate::math::kinematics::transmission_angle_rad;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    #[test]
    fn reference_design_at_theta4_zero_by_hand() {
        // theta1 = theta2 = -90 deg, e = 0, theta4 = 0:
        // c = r1 sin(0) + r4 sin(0 + 90 deg) - 0 = r4 = 2.6 in,
        // g = sqrt(r3^2 - c^2) = sqrt(3.7^2 - 2.6^2) in = sqrt(13.69 - 6.76) in = sqrt(6.93) in = 2.632489 in,
        // p = r1 cos(0) + r4 cos(90 deg) = 5 in.
        // Outward: r2 = 5 - 2.632489 = 2.367511 in = 0.060135 m, theta3 = -90 deg + atan2(2.6, 2.632489).
        // Inward:  r2 = 5 + 2.632489 = 7.632489 in = 0.193865 m, theta3 = -90 deg + atan2(2.6, -2.632489).
        let g_in = 6.93f64.sqrt();
        let out = reference(Branch::Outward).closed_form(0.0).unwrap();
        assert!((out.r2_m - (5.0 - g_in) * IN).abs() < 1e-15, "{out:?}");
        assert!((out.r2_m - 0.060135).abs() < 1e-6);
        assert!((out.theta3_rad - (-PI / 2.0 + 2.6f64.atan2(g_in))).abs() < 1e-15);
        assert!((out.theta3_rad.to_degrees() + 45.3558).abs() < 1e-4);
        let inw = reference(Branch::Inward).closed_form(0.0).unwrap();
        assert!((inw.r2_m - (5.0 + g_in) * IN).abs() < 1e-15, "{inw:?}");
        assert!((inw.r2_m - 0.193865).abs() < 1e-6);
        assert!((inw.theta3_rad - (-PI / 2.0 + 2.6f64.atan2(-g_in))).abs() < 1e-15);
        assert!((inw.theta3_rad.to_degrees() - 45.3558).abs() < 1e-4);
    }

    #[test]
    fn reference_transmission_angle_by_hand() {
        // Triangle A B H at theta4 = 0 (outward): |AB| = 3.7, |HB| = 2.6, |AH| = r1 - r2 = sqrt(6.93) in;
        // law of cosines at B: cos mu = (3.7^2 + 2.6^2 - 6.93) / (2 * 3.7 * 2.6) = 13.52 / 19.24.
        let pose = reference(Branch::Outward).closed_form(0.0).unwrap();
        let mu_hand = (13.52f64 / 19.24).acos();
        assert!((pose.transmission_angle_rad() - mu_hand).abs() < 1e-12);
        assert!((mu_hand.to_degrees() - 45.3558).abs() < 1e-4);
        // Collinear links: 0 and pi.
        assert_eq!(transmission_angle_rad(0.3, 0.3), 0.0);
        assert!((transmission_angle_rad(0.3 + PI, 0.3) - PI).abs() < 1e-15);
    }

    #[test]
    fn derivatives_at_the_limit_of_assembly_are_reported() {
        // r4 = r3 and theta4 = 0 give c = r3: the pose exists, dr2/dtheta4 does not.
        let sc = SliderCrank {
            r4_m: 3.7 * IN,
            ..reference(Branch::Outward)
        };
        assert!(sc.closed_form(0.0).is_ok());
        assert!(matches!(
            sc.derivatives_wrt_theta4(0.0),
            Err(AssemblyFailure::CouplerNormalToGuide { .. })
        ));
    }

    #[test]
    fn compose_jet_matches_exact_derivatives() {
        // y = sin(x(t)), x = t^3: y' = 3 t^2 cos u, y'' = 6 t cos u - 9 t^4 sin u,
        // y''' = 6 cos u - 54 t^3 sin u - 27 t^6 cos u, with u = t^3.
        let t: f64 = 0.7;
        let u = t.powi(3);
        let (su, cu) = u.sin_cos();
        let y = compose_jet([su, cu, -su, -cu], [u, 3.0 * t * t, 6.0 * t, 6.0]);
        let exact = [
            su,
            3.0 * t * t * cu,
            6.0 * t * cu - 9.0 * t.powi(4) * su,
            6.0 * cu - 54.0 * u * su - 27.0 * t.powi(6) * cu,
        ];
        for k in 0..4 {
            assert!((y[k] - exact[k]).abs() < 1e-14, "order {k}");
        }
    }

    proptest! {
        #[test]
        fn closed_form_closes_the_loop((sc, theta4) in feasible_case()) {
            let pose = sc.closed_form(theta4).unwrap();
            let res = sc.loop_residual_m(pose.r2_m, pose.theta3_rad, theta4);
            prop_assert!(res.amax() < 1e-15, "residual {res:?}");
            let cos_sign = (pose.theta3_rad - sc.theta2_rad).cos().signum();
            prop_assert_eq!(cos_sign, sc.branch.sign());
        }

        #[test]
        fn derivatives_wrt_theta4_match_central_differences((sc, theta4) in feasible_case()) {
            let h = 1e-5;
            let jet = sc.derivatives_wrt_theta4(theta4).unwrap();
            let at = |x: f64| sc.derivatives_wrt_theta4(x).unwrap();
            let r2 = |k: usize| move |x: f64| at(x).r2_m[k];
            let th3 = |k: usize| move |x: f64| at(x).theta3_rad[k];
            let d_th3 = (wrap_angle_rad(at(theta4 + h).theta3_rad[0] - at(theta4 - h).theta3_rad[0])) / (2.0 * h);
            for k in 1..4 {
                assert_fd(central(r2(k - 1), theta4, h), jet.r2_m[k], sc.r3_m, &format!("d{k} r2"))?;
            }
            assert_fd(d_th3, jet.theta3_rad[1], 1.0, "d1 theta3")?;
            for k in 2..4 {
                assert_fd(central(th3(k - 1), theta4, h), jet.theta3_rad[k], 1.0, &format!("d{k} theta3"))?;
            }
        }

        #[test]
        fn chain_rule_matches_central_differences_in_t(t in 0.0..1.0f64, inward in any::<bool>()) {
            let sc = reference(if inward { Branch::Inward } else { Branch::Outward });
            let h = 1e-5;
            let jet = sc.loop_jet(theta4_jet(t)).unwrap();
            let at = |x: f64| sc.loop_jet(theta4_jet(x)).unwrap();
            for k in 1..4 {
                let fd_r2 = central(|x| at(x).r2_m[k - 1], t, h);
                assert_fd(fd_r2, jet.r2_m[k], sc.r3_m, &format!("d{k} r2/dt{k}"))?;
                let fd_th3 = if k == 1 {
                    wrap_angle_rad(at(t + h).theta3_rad[0] - at(t - h).theta3_rad[0]) / (2.0 * h)
                } else {
                    central(|x| at(x).theta3_rad[k - 1], t, h)
                };
                assert_fd(fd_th3, jet.theta3_rad[k], 1.0, &format!("d{k} theta3/dt{k}"))?;
            }
        }
    }
}
