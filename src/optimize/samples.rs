//! The stride samples at which the optimizer evaluates every candidate, with what no candidate changes
//! read once: each leg's hip jet theta4(t), theta4', theta4'', theta4''' (the Fourier series), the cam's
//! rotation (sin, cos) of 2 pi t, and the leg's hip load at t (an envelope's peak, or the load curve
//! interpolated). An evaluation then costs the linkage and the cam alone; the values are the same numbers
//! the series and the curve give at each call.

use super::evaluate::LoadLimits;
use crate::core::loads::JointMomentAt;
use crate::stages::trajectory::LegTrajectory;
use std::f64::consts::TAU;

/// One sample of one leg.
#[derive(Debug, Clone, Copy)]
pub struct SamplePoint {
    /// Stride fraction t.
    pub t: f64,
    /// Hip flexion and its first three derivatives in t (`LegTrajectory::theta4`), rad.
    pub hip_rad: [f64; 4],
    /// (sin, cos) of the cam's rotation 2 pi t.
    pub rotation: (f64, f64),
    /// The leg's hip load at t; `None` for a leg that carries none.
    pub load: Option<JointMomentAt>,
}

/// One leg's samples.
#[derive(Debug, Clone)]
pub struct LegSamples {
    /// The leg.
    pub leg: crate::core::legs::Leg,
    /// The samples in order of t.
    pub points: Vec<SamplePoint>,
}

/// Every leg's samples, in the order of the legs given.
#[derive(Debug, Clone)]
pub struct Samples {
    /// The legs.
    pub legs: Vec<LegSamples>,
}

impl Samples {
    /// The samples of `legs` at the stride fractions `ts`, with the hip loads of `limits`.
    pub fn new(legs: &[&LegTrajectory], ts: &[f64], limits: &LoadLimits) -> Self {
        Samples {
            legs: legs
                .iter()
                .map(|traj| {
                    let leg = traj.leg;
                    let load = limits.moments.get(leg);
                    LegSamples {
                        leg,
                        points: ts
                            .iter()
                            .map(|&t| SamplePoint {
                                t,
                                hip_rad: traj.theta4(t),
                                rotation: (TAU * t).sin_cos(),
                                load: load.map(|m| m.at(t)),
                            })
                            .collect(),
                    }
                })
                .collect(),
        }
    }

    /// The number of samples over all legs.
    pub fn len(&self) -> usize {
        self.legs.iter().map(|l| l.points.len()).sum()
    }

    /// True when there is no sample.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl SamplePoint {
    /// The moment the cam must deliver here with the linkage's inertia moment `inertia_n_m`
    /// (`strength::load_path::drive_moment_at_n_m`), N*m; a leg without a load carries the inertia
    /// alone.
    pub fn drive_moment_n_m<T: crate::core::scalar::Real>(&self, inertia_n_m: T) -> T {
        match self.load {
            Some(load) => crate::math::strength::load_path::drive_moment_at_n_m(load, inertia_n_m),
            None => inertia_n_m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::legs::Leg;
    use crate::design::{load_design, DesignSource};
    use crate::stages::trajectory::hip_trajectories;

    /// Each cached value is what its source gives at the sample, bit for bit: the series' jet, the
    /// rotation and the load (here the load case's curve and the walking dynamics' curve).
    #[test]
    fn every_cached_value_is_its_source_at_the_sample() {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let traj = hip_trajectories(&d).unwrap();
        let a = crate::stages::analysis::Analysis::full(&d).unwrap();
        let limits = LoadLimits::default().with_loads(a.loads.loads().unwrap());
        let legs = [traj.leg(Leg::Right), traj.leg(Leg::Left)];
        let ts: Vec<f64> = (0..100).map(|i| i as f64 / 100.0).collect();
        let s = Samples::new(&legs, &ts, &limits);
        assert_eq!(s.len(), 200);
        for (ls, traj) in s.legs.iter().zip(legs) {
            let m = &limits.moments[ls.leg];
            for (p, &t) in ls.points.iter().zip(&ts) {
                assert_eq!(p.hip_rad, traj.theta4(t));
                assert_eq!(p.rotation, (TAU * t).sin_cos());
                let inertia = 0.25;
                assert_eq!(
                    p.drive_moment_n_m(inertia),
                    crate::math::strength::load_path::drive_moment_n_m(m, t, inertia)
                );
            }
        }
        let none = Samples::new(&legs, &ts, &LoadLimits::default());
        assert_eq!(none.legs[0].points[3].drive_moment_n_m(0.5), 0.5);
    }
}
