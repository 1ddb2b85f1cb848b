//! The loads a walk puts on the drive: one [`LoadHistory`] per leg, for the strength checks and the
//! optimizer (docs/dynamics.md, "Loads on the drive").
//!
//! The hip drive carries the whole hip joint moment: the user's muscles do not act, and the hip pivot
//! carries force but no moment. With theta4 the hip flexion angle (brief section 2) and the engine's
//! hip moment conjugate to flexion (`inverse`), the drive's moment on the leg in the sense of theta4 is
//! the engine's hip moment itself, M(t) = M_h(t), and M dtheta4/dt is the engine's hip power.
//!
//! The samples are the engine's output samples of the last simulated stride, [(n - 1) T, n T), at the
//! cam's clock t = (time - (n - 1) T) / T (both legs' series take the same argument). The first strides
//! settle the walk from its start; the last one is the steady state the drive is sized for.

use crate::core::legs::Joint;
use crate::core::loads::{JointMoment, LoadHistory, LoadSource, MomentSample};
use crate::math::dynamics::inverse::Sample;
use crate::math::dynamics::Simulation;

/// The hip's loads of both legs, in the order of the model's `leg_order`, from the last simulated stride.
pub fn load_histories(sim: &Simulation) -> [LoadHistory; 2] {
    joint_load_histories(sim, Joint::Hip)
}

/// One joint's loads of both legs (the hip's for the hip cam, the knee's for a knee cam), in the order of
/// the model's `leg_order`, from the last simulated stride: the engine's moment of that joint, conjugate to
/// its flexion (`inverse`), so that M dtheta4/dt is the engine's joint power.
pub fn joint_load_histories(sim: &Simulation, joint: Joint) -> [LoadHistory; 2] {
    let j = match joint {
        Joint::Hip => 0,
        Joint::Knee => 1,
    };
    let stride = sim.model.stride_s;
    let from = (sim.settings.strides.max(1) - 1) as f64 * stride;
    let to = from + stride;
    // A sample counts when its stride fraction lies in [0, 1) to within the time grid's rounding.
    let eps = 1e-9;
    let last: Vec<(f64, &Sample)> = sim
        .samples
        .iter()
        .map(|s| ((s.t_s - from) / stride, s))
        .filter(|(f, _)| *f >= -eps && *f < 1.0 - eps)
        .map(|(f, s)| (f.max(0.0), s))
        .collect();
    [0, 1].map(|l| {
        let samples = last
            .iter()
            .map(|(f, s)| MomentSample {
                stride_fraction: *f,
                moment_n_m: s.legs[l].moments_n_m[j],
            })
            .collect();
        let peak =
            |g: &dyn Fn(&Sample) -> f64| last.iter().map(|(_, s)| g(s).abs()).fold(0.0, f64::max);
        LoadHistory {
            source: LoadSource::Simulated {
                variant: sim.model.variant.name(),
                leg: sim.model.leg_order[l],
                joint,
                from_s: from,
                to_s: to,
            },
            moment: JointMoment::Curve { samples },
            follower_force_peak_n: None,
            power_peak_w: Some(peak(&|s| s.legs[l].powers_w[j])).filter(|p| *p > 0.0),
            ground_force_peak_n: peak(&|s| s.legs[l].ground_force_n.y),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::math::dynamics::{settings::Variant, Outcome};
    use crate::stages::walk::simulate;

    fn foot_release_walk() -> Simulation {
        let mut d = load_design(&DesignSource::builtin(), &[]).unwrap();
        d.dynamics.variant = Variant::FootRelease;
        match simulate(&d).unwrap() {
            Outcome::Walked(s) => *s,
            Outcome::NotWalking(e) => panic!("{e}"),
        }
    }

    /// The history's hip moment is the engine's joint moment at the same samples, on both legs, and the
    /// history reads back the engine's value between samples by linear interpolation.
    #[test]
    fn the_hip_moment_is_the_engines_joint_moment() {
        let sim = foot_release_walk();
        let histories = load_histories(&sim);
        let stride = sim.model.stride_s;
        let from = 4.0 * stride;
        for (l, h) in histories.iter().enumerate() {
            h.validate().unwrap();
            let JointMoment::Curve { samples } = &h.moment else {
                panic!("a curve");
            };
            // Every output sample of the last stride, once: 2 ms over 1.1 s.
            let expected: Vec<_> = sim
                .samples
                .iter()
                .filter(|s| s.t_s >= from - 1e-9 && s.t_s < from + stride - 1e-9)
                .collect();
            assert_eq!(samples.len(), expected.len());
            assert!(samples.len() >= 500);
            for (m, s) in samples.iter().zip(&expected) {
                assert_eq!(m.moment_n_m, s.legs[l].moments_n_m[0]);
                assert!((m.stride_fraction - (s.t_s - from) / stride).abs() < 1e-12);
                // At a sample, the curve returns the sample.
                let back = h.moment.moment_at_n_m(m.stride_fraction);
                assert!((back - s.legs[l].moments_n_m[0]).abs() < 1e-9);
            }
            let peak_power = expected
                .iter()
                .map(|s| s.legs[l].powers_w[0].abs())
                .fold(0.0, f64::max);
            assert_eq!(h.power_peak_w, Some(peak_power));
            let LoadSource::Simulated { variant, leg, .. } = h.source else {
                panic!("simulated");
            };
            assert_eq!((variant, leg), ("foot-release", sim.model.leg_order[l]));
            // A straight-legged PGO: the hip moment is hundreds of N*m (docs/dynamics.md).
            assert!(h.moment.peak_n_m() > 200.0, "{}", h.moment.peak_n_m());
            assert!(h.ground_force_peak_n > 700.0);
        }
    }
}
