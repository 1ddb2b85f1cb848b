//! The inertia of the hip linkage as a moment at the hip (docs/theory.md, "Linkage inertia").
//!
//! The linkage has one degree of freedom: given theta4, the loop fixes r2 and theta3 (the cam only
//! decides when each theta4 is reached). Its moving parts are the follower (roller and slide block, mass
//! m_f, translating with the roller centre A = r2 u + e n), the coupler AB (a uniform bar of mass m_3 and
//! length r3: centre G = (A + B) / 2, I_G = m_3 r3^2 / 12) and the crank HB on the leg (a uniform bar of
//! mass m_4 about the hip pivot: I_H = m_4 r4^2 / 3). The cam turns at constant speed and adds no moment.
//!
//! With the kinematic coefficients ' = d/dtheta4 (A' = r2' u, B' = r4 (-sin theta4, cos theta4),
//! A'' = r2'' u, B'' = -r4 (cos theta4, sin theta4), G = (A + B) / 2) the kinetic energy is
//! T = J(theta4) theta4_dot^2 / 2 with
//!
//! ```text
//! J = m_f r2'^2 + m_3 |G'|^2 + I_G theta3'^2 + I_H
//! ```
//!
//! and Lagrange's equation gives the moment the drive spends on the linkage besides the leg's:
//!
//! ```text
//! M_inertia = J theta4_ddot + (1/2) J'(theta4) theta4_dot^2,
//! J' = 2 (m_f r2' r2'' + m_3 G' . G'' + I_G theta3' theta3'').
//! ```
//!
//! Its work over a stride is zero (T is periodic); gravity on the links is left out (a 0.1 kg link
//! 50 mm from its pivot: 0.05 N*m, against hip moments of tens to hundreds of N*m).

use serde::Serialize;

use super::SliderCrank;
use crate::core::scalar::Real;
use crate::math::kinematics::error::AssemblyFailure;

/// The links' cross-section, material and the follower's mass: the masses follow from the link lengths,
/// so a change of r3 or r4 changes them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LinkBars {
    /// Width of the coupler and crank bars, m.
    pub width_m: f64,
    /// Thickness of the coupler and crank bars, m.
    pub thickness_m: f64,
    /// Density of the bars' material, kg/m^3.
    pub density_kg_per_m3: f64,
    /// Roller, stud and slide block moving with the roller centre, kg.
    pub follower_mass_kg: f64,
}

impl Default for LinkBars {
    /// The links of a design that writes no `[<cam>.links]` (assumed, the study gives none): steel bars
    /// (7850 kg/m^3, Shigley Table A-5) 1/2 in wide and 1/4 in thick, a 0.1 kg follower (a 15 to 20 mm
    /// stud roller with its slide block).
    fn default() -> Self {
        Self {
            width_m: 0.5 * crate::core::units::INCH_M,
            thickness_m: 0.25 * crate::core::units::INCH_M,
            density_kg_per_m3: 7850.0,
            follower_mass_kg: 0.1,
        }
    }
}

impl LinkBars {
    /// Mass of a bar of length `length_m`, kg.
    pub fn bar_mass_kg<T: Real>(&self, length_m: T) -> T {
        length_m * (self.density_kg_per_m3 * self.width_m * self.thickness_m)
    }
}

impl<T: Real> SliderCrank<T> {
    /// The generalized inertia J(theta4) of the linkage about theta4 and dJ/dtheta4 (module doc),
    /// kg*m^2 and kg*m^2/rad, from the loop's derivatives with respect to theta4 at theta4
    /// (`derivatives_wrt_theta4`).
    pub fn generalized_inertia_from(
        &self,
        bars: &LinkBars,
        theta4_rad: T,
        k: &super::LoopJet<T>,
    ) -> (T, T) {
        self.generalized_inertia_at(bars, theta4_rad.sin_cos(), self.theta2_rad.sin_cos(), k)
    }

    /// [`Self::generalized_inertia_from`] from (sin theta4, cos theta4) and (sin theta2, cos theta2),
    /// for a caller that has them already.
    pub fn generalized_inertia_at(
        &self,
        bars: &LinkBars,
        (s4, c4): (T, T),
        (s2, c2): (f64, f64),
        k: &super::LoopJet<T>,
    ) -> (T, T) {
        let [_, r2_1, r2_2, _] = k.r2_m;
        let [_, t3_1, t3_2, _] = k.theta3_rad;
        let r4 = self.r4_m;
        // G' and G'' (A' = r2' u, B' = r4 (-sin, cos); A'' = r2'' u, B'' = -r4 (cos, sin)).
        let g1 = [(r2_1 * c2 - r4 * s4) * 0.5, (r2_1 * s2 + r4 * c4) * 0.5];
        let g2 = [(r2_2 * c2 - r4 * c4) * 0.5, (r2_2 * s2 - r4 * s4) * 0.5];
        let m_f = T::constant(bars.follower_mass_kg);
        let m3 = bars.bar_mass_kg(self.r3_m);
        let i_g = m3 * self.r3_m * self.r3_m / 12.0;
        let i_h = bars.bar_mass_kg(r4) * r4 * r4 / 3.0;
        let j = m_f * r2_1 * r2_1 + m3 * (g1[0] * g1[0] + g1[1] * g1[1]) + i_g * t3_1 * t3_1 + i_h;
        let dj =
            (m_f * r2_1 * r2_2 + m3 * (g1[0] * g2[0] + g1[1] * g2[1]) + i_g * t3_1 * t3_2) * 2.0;
        (j, dj)
    }

    /// The moment at the hip that accelerates the linkage (module doc), N*m, for the crank angle
    /// theta4 and its time derivatives (rad/s, rad/s^2): added to the leg's hip moment, it is what the
    /// cam must deliver.
    pub fn inertia_moment_n_m(
        &self,
        bars: &LinkBars,
        theta4_rad: T,
        rate_rad_s: T,
        acceleration_rad_s2: T,
    ) -> Result<T, AssemblyFailure> {
        let k = self.derivatives_wrt_theta4(theta4_rad)?;
        Ok(self.inertia_moment_from(bars, theta4_rad, &k, rate_rad_s, acceleration_rad_s2))
    }

    /// [`Self::inertia_moment_n_m`] from the loop's derivatives with respect to theta4 at theta4, for a
    /// caller that has them already (the optimizer's rows).
    pub fn inertia_moment_from(
        &self,
        bars: &LinkBars,
        theta4_rad: T,
        k: &super::LoopJet<T>,
        rate_rad_s: T,
        acceleration_rad_s2: T,
    ) -> T {
        self.inertia_moment_at(
            bars,
            theta4_rad.sin_cos(),
            self.theta2_rad.sin_cos(),
            k,
            rate_rad_s,
            acceleration_rad_s2,
        )
    }

    /// [`Self::inertia_moment_from`] from (sin theta4, cos theta4) and (sin theta2, cos theta2), for a
    /// caller that has them already (the optimizer's rows, from the sines of theta4 - theta2 and
    /// theta2).
    pub fn inertia_moment_at(
        &self,
        bars: &LinkBars,
        sin_cos_theta4: (T, T),
        sin_cos_theta2: (f64, f64),
        k: &super::LoopJet<T>,
        rate_rad_s: T,
        acceleration_rad_s2: T,
    ) -> T {
        let (j, dj) = self.generalized_inertia_at(bars, sin_cos_theta4, sin_cos_theta2, k);
        j * acceleration_rad_s2 + dj * 0.5 * rate_rad_s * rate_rad_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::kinematics::slider_crank::test_support::*;
    use crate::math::kinematics::Branch;

    const BARS: LinkBars = LinkBars {
        width_m: 0.0127,
        thickness_m: 0.00635,
        density_kg_per_m3: 7850.0,
        follower_mass_kg: 0.08,
    };

    /// Positions of the follower, the coupler's centre and the coupler angle at theta4, from the closed
    /// form (not from the kinematic coefficients).
    fn parts(sc: &SliderCrank, th4: f64) -> ([f64; 2], [f64; 2], f64) {
        let p = sc.closed_form(th4).unwrap();
        let (s2, c2) = sc.theta2_rad.sin_cos();
        let e = sc.guide_offset_m;
        let a = [p.r2_m * c2 - e * s2, p.r2_m * s2 + e * c2];
        let b = [
            a[0] + sc.r3_m * p.theta3_rad.cos(),
            a[1] + sc.r3_m * p.theta3_rad.sin(),
        ];
        (a, [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])], p.theta3_rad)
    }

    /// Virtual power along a motion theta4(t) = th0 + A sin(w t): M_inertia theta4_dot equals
    /// sum (m a . v + I alpha omega) with velocities and accelerations by central differences in time
    /// of the closed-form positions, to 1e-5 of the size of its terms.
    #[test]
    fn inertia_moment_is_the_rate_of_kinetic_energy() {
        for branch in [Branch::Outward, Branch::Inward] {
            let sc = reference(branch);
            let (th0, amp, w) = (0.1, 0.35, 5.7);
            let theta = |t: f64| th0 + amp * (w * t).sin();
            let h = 1e-5;
            for t in [0.03, 0.21, 0.4, 0.77, 1.05] {
                let (th, rate, acc) = (
                    theta(t),
                    amp * w * (w * t).cos(),
                    -amp * w * w * (w * t).sin(),
                );
                let m = sc.inertia_moment_n_m(&BARS, th, rate, acc).unwrap();
                let at = |dt: f64| parts(&sc, theta(t + dt));
                let (p0, pm, pp) = (at(0.0), at(-h), at(h));
                let vel = |i: usize, k: usize| {
                    let pick = |x: &([f64; 2], [f64; 2], f64)| if i == 0 { x.0[k] } else { x.1[k] };
                    (
                        (pick(&pp) - pick(&pm)) / (2.0 * h),
                        (pick(&pp) - 2.0 * pick(&p0) + pick(&pm)) / (h * h),
                    )
                };
                let m3 = BARS.bar_mass_kg(sc.r3_m);
                let i_g = m3 * sc.r3_m * sc.r3_m / 12.0;
                let i_h = BARS.bar_mass_kg(sc.r4_m) * sc.r4_m * sc.r4_m / 3.0;
                let mut power = 0.0;
                for k in 0..2 {
                    let (va, aa) = vel(0, k);
                    let (vg, ag) = vel(1, k);
                    power += BARS.follower_mass_kg * va * aa + m3 * vg * ag;
                }
                let w3 = (pp.2 - pm.2) / (2.0 * h);
                let a3 = (pp.2 - 2.0 * p0.2 + pm.2) / (h * h);
                power += i_g * w3 * a3 + i_h * rate * acc;
                // The two terms of M theta4_dot can nearly cancel: scale by their sizes.
                let k = sc.derivatives_wrt_theta4(th).unwrap();
                let (j, dj) = sc.generalized_inertia_from(&BARS, th, &k);
                let scale = (j * acc * rate).abs() + (0.5 * dj * rate.powi(3)).abs();
                assert!(
                    (m * rate - power).abs() <= 1e-5 * scale,
                    "{branch:?} t = {t}: {} vs {power}",
                    m * rate
                );
            }
        }
    }

    /// The kinetic energy is periodic: over one cycle of a periodic motion the inertia moment does no
    /// net work (trapezoid rule on 4000 points, spectrally accurate for a smooth periodic integrand),
    /// while its peak is not zero.
    #[test]
    fn no_net_work_over_a_cycle() {
        let sc = reference(Branch::Outward);
        let (th0, amp, w) = (0.05, 0.4, std::f64::consts::TAU / 1.1);
        let n = 4000;
        let dt = 1.1 / n as f64;
        let (mut work, mut peak) = (0.0, 0.0f64);
        for i in 0..n {
            let t = i as f64 * dt;
            let rate = amp * w * (w * t).cos();
            let m = sc
                .inertia_moment_n_m(
                    &BARS,
                    th0 + amp * (w * t).sin(),
                    rate,
                    -amp * w * w * (w * t).sin(),
                )
                .unwrap();
            work += m * rate * dt;
            peak = peak.max((m * rate).abs());
        }
        assert!(peak > 1e-3, "{peak}");
        assert!(work.abs() < 1e-9 * peak, "{work} J against {peak} W");
    }
}
