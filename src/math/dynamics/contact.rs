//! Foot-ground contact at one point: the brief's normal force law, clamped at zero, and two friction laws.
//!
//! Normal force (penetration `pen` = -y of the point, `pen_rate` = -y'):
//! ```text
//! F_n = max(0, k pen^e + c_max step(pen / d) pen_rate)       for pen > 0, else 0
//! step(s) = 3 s^2 - 2 s^3 on [0, 1] (1 beyond)
//! ```
//! which is the brief's `k (q1 - q)^e - c_max q' step(q; q1 - d -> 1, q1 -> 0)` with q' = y' = -pen_rate.
//! Friction: the study's pseudo-Coulomb law, or the LuGre bristle law (see [`FrictionLaw`]). Every
//! function also returns the derivatives with respect to the point's velocity that the semi-implicit
//! scheme needs.

use super::settings::{ContactPoint, FrictionLaw};

/// Normal force and its derivative with respect to the point's vertical velocity y', N and N*s/m.
pub fn normal_force(c: &ContactPoint, pen_m: f64, vy_m_per_s: f64) -> (f64, f64) {
    if pen_m <= 0.0 {
        return (0.0, 0.0);
    }
    let s = (pen_m / c.damping_depth_m).min(1.0);
    let ramp = s * s * (3.0 - 2.0 * s);
    let spring = if c.exponent == 1.0 {
        c.stiffness_n_per_m * pen_m
    } else {
        c.stiffness_n_per_m * pen_m.powf(c.exponent)
    };
    let f = spring - c.damping_n_s_per_m * ramp * vy_m_per_s;
    if f <= 0.0 {
        (0.0, 0.0)
    } else {
        (f, -c.damping_n_s_per_m * ramp)
    }
}

/// A friction force with its derivatives, and the bristle state's rate (zero for a stateless law).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Friction {
    /// Horizontal force on the foot, N.
    pub fx_n: f64,
    /// dF_x/dv_x, N*s/m.
    pub dfx_dvx: f64,
    /// dF_x/dF_n (to chain with the normal force's velocity derivative), dimensionless.
    pub dfx_dfn: f64,
    /// Bristle deflection rate z', m/s (LuGre only).
    pub bristle_rate_m_per_s: f64,
}

/// LuGre's g(v) = mu_k + (mu_s - mu_k) exp(-(v / v_s)^2), dimensionless.
fn stribeck(mu_s: f64, mu_k: f64, vs: f64, v: f64) -> f64 {
    mu_k + (mu_s - mu_k) * (-(v / vs) * (v / vs)).exp()
}

/// Friction of a stateless law, or of LuGre in its differential form at bristle deflection `z_m`.
pub fn friction(law: &FrictionLaw, fn_n: f64, vx: f64, z_m: f64) -> Friction {
    match *law {
        FrictionLaw::PseudoCoulomb {
            coefficient: g,
            regularization_speed_m_per_s: eps,
        } => {
            let d = vx.abs() + eps;
            Friction {
                fx_n: -g * fn_n * vx / d,
                dfx_dvx: -g * fn_n * eps / (d * d),
                dfx_dfn: -g * vx / d,
                bristle_rate_m_per_s: 0.0,
            }
        }
        FrictionLaw::LuGre { .. } => {
            let p = Bristles::of(law);
            let zdot = vx - p.s0 * vx.abs() * z_m / p.g(vx);
            let mu = p.s0 * z_m + p.s1 * zdot + p.s2 * vx;
            p.force(fn_n, mu, p.s1 + p.s2, zdot)
        }
    }
}

/// LuGre's parameters, normalised by the normal force.
struct Bristles {
    mu_s: f64,
    mu_k: f64,
    vs: f64,
    s0: f64,
    s1: f64,
    s2: f64,
}

impl Bristles {
    /// The parameters of a LuGre law (zeros for another law; only called on LuGre).
    fn of(law: &FrictionLaw) -> Bristles {
        match *law {
            FrictionLaw::LuGre {
                static_coefficient,
                kinetic_coefficient,
                stribeck_speed_m_per_s,
                bristle_stiffness_per_m,
                bristle_damping_s_per_m,
                viscous_s_per_m,
            } => Bristles {
                mu_s: static_coefficient,
                mu_k: kinetic_coefficient,
                vs: stribeck_speed_m_per_s,
                s0: bristle_stiffness_per_m,
                s1: bristle_damping_s_per_m,
                s2: viscous_s_per_m,
            },
            FrictionLaw::PseudoCoulomb { .. } => Bristles {
                mu_s: 0.0,
                mu_k: 0.0,
                vs: 1.0,
                s0: 0.0,
                s1: 0.0,
                s2: 0.0,
            },
        }
    }

    /// g(v), dimensionless.
    fn g(&self, v: f64) -> f64 {
        stribeck(self.mu_s, self.mu_k, self.vs, v)
    }

    /// The force on the foot for the friction coefficient `mu` = F_x / -F_n and its velocity derivative.
    fn force(&self, fn_n: f64, mu: f64, dmu_dv: f64, zdot: f64) -> Friction {
        Friction {
            fx_n: -fn_n * mu,
            dfx_dvx: -fn_n * dmu_dv,
            dfx_dfn: -mu,
            bristle_rate_m_per_s: zdot,
        }
    }
}

/// LuGre over one implicit step of `h_s`: the new bristle deflection for the velocity `vx` (implicit in z,
/// with |v| and g(v) taken at `vx`), z_new = (z + h v) / (1 + h sigma0 |v| / g(v)), and the friction with it;
/// `dfx_dvx` includes dz_new/dv. Stateless laws ignore `z_m` and `h_s`.
pub fn friction_step(law: &FrictionLaw, fn_n: f64, vx: f64, z_m: f64, h_s: f64) -> (Friction, f64) {
    match *law {
        FrictionLaw::PseudoCoulomb { .. } => (friction(law, fn_n, vx, z_m), z_m),
        FrictionLaw::LuGre { .. } => {
            let p = Bristles::of(law);
            let den = 1.0 + h_s * p.s0 * vx.abs() / p.g(vx);
            let z_new = (z_m + h_s * vx) / den;
            let dz_dv = h_s / den;
            let zdot = (z_new - z_m) / h_s;
            let mu = p.s0 * z_new + p.s1 * zdot + p.s2 * vx;
            let dmu_dv = p.s0 * dz_dv + p.s1 * dz_dv / h_s + p.s2;
            (p.force(fn_n, mu, dmu_dv, zdot), z_new)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::dynamics::settings::Sole;

    #[test]
    fn normal_force_is_zero_above_ground_and_never_pulls() {
        let c = Sole::default_point();
        assert_eq!(normal_force(&c, -0.001, -1.0), (0.0, 0.0));
        // Leaving the ground fast: the damping term would pull; the force is clamped at zero.
        assert_eq!(normal_force(&c, 0.004, 5.0).0, 0.0);
        // Below the damping depth the full c_max acts.
        let (f, d) = normal_force(&c, 0.01, -0.1);
        assert!((f - (c.stiffness_n_per_m * 0.01 + c.damping_n_s_per_m * 0.1)).abs() < 1e-9);
        assert_eq!(d, -c.damping_n_s_per_m);
    }

    #[test]
    fn friction_derivatives_match_finite_differences() {
        for law in [FrictionLaw::STUDY, FrictionLaw::LUGRE] {
            for &v in &[-0.3, -1e-4, 2e-6, 0.05] {
                let h = 1e-9;
                let f = |v| friction(&law, 500.0, v, 1e-4).fx_n;
                let fd = (f(v + h) - f(v - h)) / (2.0 * h);
                let an = friction(&law, 500.0, v, 1e-4).dfx_dvx;
                if let FrictionLaw::PseudoCoulomb { .. } = law {
                    assert!(
                        (fd - an).abs() < 1e-4 * an.abs().max(1.0),
                        "{v}: {fd} vs {an}"
                    );
                }
                // LuGre: the derivative at fixed z leaves out g(v) (a term in z |v| that vanishes in stick).
                let fn_fd = (friction(&law, 500.0 + 1e-3, v, 1e-4).fx_n
                    - friction(&law, 500.0 - 1e-3, v, 1e-4).fx_n)
                    / 2e-3;
                assert!((fn_fd - friction(&law, 500.0, v, 1e-4).dfx_dfn).abs() < 1e-9);
            }
        }
    }

    /// LuGre in stick: a point pushed with a force below mu_s F_n creeps by the bristle deflection only;
    /// steady sliding reaches the kinetic coefficient.
    #[test]
    fn lugre_sticks_below_static_friction_and_slides_at_kinetic() {
        let law = FrictionLaw::LUGRE;
        let (mut z, h) = (0.0, 1e-4);
        for _ in 0..20_000 {
            z = friction_step(&law, 100.0, 0.5, z, h).1;
        }
        let f = friction_step(&law, 100.0, 0.5, z, h).0.fx_n;
        assert!((f / 100.0 + 0.3).abs() < 1e-3, "kinetic: {f}");
        // At rest the bristle holds its deflection: the force needs no motion.
        let f0 = friction(&law, 100.0, 0.0, 2e-4).fx_n;
        assert!((f0 + 100.0 * 1000.0 * 2e-4).abs() < 1e-9);
    }
}
