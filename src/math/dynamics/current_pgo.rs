//! The older prototype, the "current PGO" (brief section 1): one degree of freedom per leg, the hip driven
//! through a crank-rocker four-bar whose crank is the upper gear, the knee by the knee cam in the face of
//! the lower gear, and one leg moved at a time. Equations in `docs/dynamics.md`, "The current PGO".
//!
//! **Hip.** The four-bar of [`crate::math::kinematics::FourBar`] (ground a1, crank a2, coupler a3, rocker a4, open
//! branch), its rocker fixed to the thigh: hip = theta4 - beta, beta the rocker angle at zero hip. The crank
//! at drive phase p (one revolution per leg cycle) stands at theta2(p) = theta2_e + 2 pi (p - p_min), so the
//! rocker's extended limit position (theta2_e, its least theta4) falls where the design's hip fit is least.
//!
//! **Knee and ankle.** The knee follows the design's knee fit at the same drive phase (the knee cam turns
//! with the crank); the ankle is fixed on the footplate; no release.
//!
//! **One leg at a time.** The model's cycle lasts two gait strides, 2T: leg 0's drive turns its revolution
//! in the first half while leg 1's is held, then the other way round. A drive at rest stands at p = 0, its
//! leg's heel strike in the data. Within its half the drive follows the cycloidal start-stop law
//! p(u) = u - sin(2 pi u) / (2 pi), u = 2 f (f the fraction of the 2T cycle): its speed, a raised cosine,
//! averages one revolution per T (the hip cam's speed) and starts and stops with zero speed and
//! acceleration, so every joint angle has continuous velocity and acceleration.
//!
//! **Fit.** The engine walks Fourier series: each leg's composite hip and knee angle over the 2T cycle is
//! sampled at [`FIT_SAMPLES`] points and fitted with harmonics 1..[`FIT_HARMONICS`] (`gait::fit`); leg 1
//! is leg 0 shifted by half the cycle.

use std::f64::consts::{PI, TAU};

use serde::Serialize;

use super::motion::LegSeries;
use super::DynamicsError;
use crate::core::tolerance;
use crate::math::gait::fit::fit_period;
use crate::math::gait::{FourierSeries, HarmonicSelection, PeriodConvention};
use crate::math::kinematics::{
    golden_section_min, wrap_angle_rad, AssemblyFailure, FourBar, FourBarBranch, GrashofClass,
};

/// Samples of each composite angle over the 2T cycle for its Fourier fit.
pub const FIT_SAMPLES: usize = 4096;
/// Harmonics of the 2T cycle kept: the cycloidal start and stop leave a jump in the jerk, so the
/// coefficients fall as 1/k^4; with 60 harmonics the built-in design's fitted angles are within 1.6e-6 rad
/// of the exact ones, their rates within 3.2e-4 rad/s and their accelerations within 0.13 rad/s^2 (0.06 % of
/// the knee's peak, 212 rad/s^2) (`fitted_angles_match_the_four_bar_and_its_finite_differences`).
pub const FIT_HARMONICS: u32 = 60;
/// Crank positions scanned by the synthesis over the free link (the crank length).
pub const SYNTHESIS_SCAN: usize = 2000;

/// The rocker length of the synthesized four-bar, m: assumed, the hip cam drive's crank r4 (2.6 in).
pub const SYNTHESIS_ROCKER_M: f64 = 2.6 * 0.0254;
/// Time ratio of the synthesized four-bar, extension over flexion stroke (assumed). Winter's hip flexes over
/// a third of the stride (time ratio about 2), which a crank-rocker of its swing reaches only with
/// transmission angles of a few degrees; at 1.1 the best transmission angle is about 50 deg (table in
/// `docs/dynamics.md`).
pub const SYNTHESIS_TIME_RATIO: f64 = 1.1;

/// The current PGO's hip four-bar: link lengths and the rocker's zero. The brief gives no dimensions: a
/// design that does not give them gets the [`synthesize`]d linkage for its hip fit (assumed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FourBarHip {
    /// Ground link |O2 O4|, m.
    pub ground_m: f64,
    /// Crank |O2 A| (the upper gear's pin radius), m.
    pub crank_m: f64,
    /// Coupler |AB|, m.
    pub coupler_m: f64,
    /// Rocker |O4 B|, fixed to the thigh, m.
    pub rocker_m: f64,
    /// Rocker angle theta4 at zero hip flexion, rad, counter-clockwise from O2 -> O4.
    pub rocker_zero_rad: f64,
}

/// A limit position of the rocker: crank and coupler in line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LimitPosition {
    /// Crank angle theta2, rad.
    pub crank_rad: f64,
    /// Rocker angle theta4, rad.
    pub rocker_rad: f64,
}

/// Which link of a four-bar that is not a crank-rocker to change, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkageProblem {
    /// The link: "ground", "crank", "coupler" or "rocker".
    pub link: &'static str,
    /// What is wrong, with the numbers.
    pub message: String,
}

impl FourBarHip {
    /// The linkage, on the open branch (the pin B above the ground line O2 O4).
    pub fn four_bar(&self) -> FourBar {
        FourBar {
            a1_m: self.ground_m,
            a2_m: self.crank_m,
            a3_m: self.coupler_m,
            a4_m: self.rocker_m,
            branch: FourBarBranch::Open,
        }
    }

    /// `None` for a Grashof crank-rocker (the crank the shortest link, s + l < p + q: the crank turns
    /// fully), else the link to change: the crank when another link is shorter, the longest link when
    /// s + l >= p + q.
    pub fn crank_rocker_problem(&self) -> Option<LinkageProblem> {
        let links = [
            ("ground", self.ground_m),
            ("crank", self.crank_m),
            ("coupler", self.coupler_m),
            ("rocker", self.rocker_m),
        ];
        let mut sorted = links;
        sorted.sort_by(|a, b| a.1.total_cmp(&b.1));
        let mm = |v: f64| format!("{:.1} mm", 1e3 * v);
        let all = format!(
            "ground {}, crank {}, coupler {}, rocker {}",
            mm(self.ground_m),
            mm(self.crank_m),
            mm(self.coupler_m),
            mm(self.rocker_m)
        );
        match self.four_bar().grashof() {
            GrashofClass::CrankRocker => None,
            GrashofClass::TripleRocker | GrashofClass::ChangePoint => Some(LinkageProblem {
                link: sorted[3].0,
                message: format!(
                    "the four-bar ({all}) is not Grashof: shortest + longest = {} is not less than the other two, {}, so the crank cannot turn fully",
                    mm(sorted[0].1 + sorted[3].1),
                    mm(sorted[1].1 + sorted[2].1)
                ),
            }),
            _ => Some(LinkageProblem {
                link: "crank",
                message: format!(
                    "the four-bar ({all}) is not a crank-rocker: the {} is the shortest link, the crank must be",
                    sorted[0].0
                ),
            }),
        }
    }

    /// The rocker's two limit positions, extended (|O2 B| = a3 + a2, the least theta4) and folded
    /// (|O2 B| = a3 - a2, the largest), by the law of cosines in the triangle O2 O4 B (B above the ground
    /// line): with L = |O2 B|,
    /// theta2 = gamma2(L) (extended) or pi + gamma2(L) (folded), cos gamma2 = (a1^2 + L^2 - a4^2) / (2 a1 L);
    /// theta4 = pi - gamma4(L), cos gamma4 = (a1^2 + a4^2 - L^2) / (2 a1 a4).
    pub fn limit_positions(&self) -> [LimitPosition; 2] {
        let (a1, a2, a3, a4) = (self.ground_m, self.crank_m, self.coupler_m, self.rocker_m);
        let at = |l: f64, crank_offset: f64| {
            let g2 = ((a1 * a1 + l * l - a4 * a4) / (2.0 * a1 * l))
                .clamp(-1.0, 1.0)
                .acos();
            let g4 = ((a1 * a1 + a4 * a4 - l * l) / (2.0 * a1 * a4))
                .clamp(-1.0, 1.0)
                .acos();
            LimitPosition {
                crank_rad: wrap_angle_rad(g2 + crank_offset),
                rocker_rad: PI - g4,
            }
        };
        [at(a3 + a2, 0.0), at(a3 - a2, PI)]
    }

    /// The rocker's swing, folded minus extended theta4, rad.
    pub fn swing_rad(&self) -> f64 {
        let [e, f] = self.limit_positions();
        f.rocker_rad - e.rocker_rad
    }

    /// The share of a counter-clockwise crank revolution during which the rocker turns from its extended to
    /// its folded position (hip flexion): (theta2_f - theta2_e) mod 2 pi / 2 pi. The time ratio of the
    /// strokes is (1 - share) / share.
    pub fn flexion_share(&self) -> f64 {
        let [e, f] = self.limit_positions();
        (f.crank_rad - e.crank_rad).rem_euclid(TAU) / TAU
    }

    /// Smallest transmission angle's distance from 90 deg, rad: the extremes of mu occur with the crank
    /// along the ground line, cos mu = (a3^2 + a4^2 - (a1 -+ a2)^2) / (2 a3 a4) (Norton, ch. 4).
    pub fn transmission_deviation_rad(&self) -> f64 {
        let (a1, a2, a3, a4) = (self.ground_m, self.crank_m, self.coupler_m, self.rocker_m);
        let mu = |d: f64| {
            ((a3 * a3 + a4 * a4 - d * d) / (2.0 * a3 * a4))
                .clamp(-1.0, 1.0)
                .acos()
        };
        (mu(a1 - a2) - PI / 2.0)
            .abs()
            .max((mu(a1 + a2) - PI / 2.0).abs())
    }

    /// The hip angle theta4(theta2) - beta at the crank angle `crank_rad` (closed form, open branch), rad.
    pub fn hip_rad(&self, crank_rad: f64) -> Result<f64, AssemblyFailure> {
        let pose = self.four_bar().closed_form(crank_rad)?;
        Ok(wrap_angle_rad(pose.theta4_rad - self.rocker_zero_rad))
    }
}

/// A hip range to reach: the least and largest angle of a hip fit and where in the stride they fall.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HipRange {
    /// Least hip flexion, rad.
    pub min_rad: f64,
    /// Its stride fraction.
    pub min_at: f64,
    /// Largest hip flexion, rad.
    pub max_rad: f64,
    /// Its stride fraction.
    pub max_at: f64,
}

impl HipRange {
    /// The extremes of `hip` (rad): a scan of [`FIT_SAMPLES`] phases, refined by golden-section search.
    pub fn of(hip: &FourierSeries) -> HipRange {
        let (min_at, min_rad) = extremum(|t| hip.value(t));
        let (max_at, max) = extremum(|t| -hip.value(t));
        HipRange {
            min_rad,
            min_at,
            max_rad: -max,
            max_at,
        }
    }

    /// The share of the stride from the least to the largest angle (the flexion stroke).
    pub fn flexion_share(&self) -> f64 {
        (self.max_at - self.min_at).rem_euclid(1.0)
    }
}

/// The least value of a smooth periodic function on [0, 1) and where.
fn extremum(f: impl Fn(f64) -> f64) -> (f64, f64) {
    let step = 1.0 / FIT_SAMPLES as f64;
    let best = (0..FIT_SAMPLES)
        .map(|i| i as f64 * step)
        .min_by(|a, b| f(*a).total_cmp(&f(*b)))
        .unwrap_or(0.0);
    let t = golden_section_min(&f, best - step, best + step, tolerance::STRIDE_FRACTION);
    (t.rem_euclid(1.0), f(t))
}

/// Why no crank-rocker was synthesized.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SynthesisError {
    /// The flexion stroke must take less than half the cycle (time ratio above 1) and more than none.
    #[error(
        "flexion share {0} is outside (0, 0.5): the synthesis makes the flexion the quick stroke"
    )]
    Share(f64),
    /// The swing must lie in (0, 180) deg.
    #[error("swing {0} rad is outside (0, pi)")]
    Swing(f64),
    /// No crank length gave a crank-rocker.
    #[error("no crank-rocker with this swing and time ratio")]
    None,
}

/// A crank-rocker whose rocker of length `rocker_m` swings through `range` (least to largest) with the
/// flexion stroke taking `share` of a crank revolution (two-position synthesis with a time
/// ratio, Norton ch. 3): the limit pins B_e, B_f lie on the rocker's circle, the chord between them
/// c = 2 a4 sin(phi/2); O2 sees B_e and B_f at distances L_e = a3 + a2, L_f = a3 - a2 under the angle
/// alpha = pi - 2 pi share, so c^2 = 2 a3^2 (1 - cos alpha) + 2 a2^2 (1 + cos alpha). The crank a2 is free in
/// (0, c/2): it is scanned ([`SYNTHESIS_SCAN`]) and refined by golden section for the transmission angle
/// closest to 90 deg; a1 = |O2 O4|, O4 the point at a4 from both pins on the side that gives the share.
/// Then beta = theta4_e - hip_min.
pub fn synthesize(
    range: &HipRange,
    rocker_m: f64,
    share: f64,
) -> Result<FourBarHip, SynthesisError> {
    let swing = range.max_rad - range.min_rad;
    if !(share > 0.0 && share < 0.5) {
        return Err(SynthesisError::Share(share));
    }
    if !(swing > 0.0 && swing < PI) {
        return Err(SynthesisError::Swing(swing));
    }
    let alpha = PI - TAU * share;
    let chord = 2.0 * rocker_m * (0.5 * swing).sin();
    let candidate = |a2: f64| -> Option<FourBarHip> {
        let a3_sq =
            (chord * chord - 2.0 * a2 * a2 * (1.0 + alpha.cos())) / (2.0 * (1.0 - alpha.cos()));
        if a3_sq <= a2 * a2 {
            return None;
        }
        let a3 = a3_sq.sqrt();
        let be = nalgebra::Vector2::new(a3 + a2, 0.0);
        let bf = (a3 - a2) * nalgebra::Vector2::new(alpha.cos(), alpha.sin());
        let mid = 0.5 * (be + bf);
        let half = 0.5 * (bf - be).norm();
        let h = (rocker_m * rocker_m - half * half).max(0.0).sqrt();
        let normal = nalgebra::Vector2::new(-(bf - be).y, (bf - be).x) / (2.0 * half);
        [mid + h * normal, mid - h * normal]
            .into_iter()
            .map(|o4| FourBarHip {
                ground_m: o4.norm(),
                crank_m: a2,
                coupler_m: a3,
                rocker_m,
                rocker_zero_rad: 0.0,
            })
            .find(|c| {
                c.crank_rocker_problem().is_none()
                    && (c.flexion_share() - share).abs() < 1e-9
                    && (c.swing_rad() - swing).abs() < 1e-9
            })
    };
    let cost = |a2: f64| candidate(a2).map_or(f64::INFINITY, |c| c.transmission_deviation_rad());
    let step = 0.5 * chord / SYNTHESIS_SCAN as f64;
    let best = (1..SYNTHESIS_SCAN)
        .map(|i| i as f64 * step)
        .filter(|a2| cost(*a2).is_finite())
        .min_by(|a, b| cost(*a).total_cmp(&cost(*b)))
        .ok_or(SynthesisError::None)?;
    let mut a2 = golden_section_min(&cost, best - step, best + step, tolerance::LENGTH_M);
    if !cost(a2).is_finite() || cost(a2) > cost(best) {
        a2 = best;
    }
    let mut hip = candidate(a2).ok_or(SynthesisError::None)?;
    hip.rocker_zero_rad = hip.limit_positions()[0].rocker_rad - range.min_rad;
    Ok(hip)
}

/// The four-bar of a design's current PGO: the given one, or (`None`) the synthesis for the hip fit
/// `hip_fit` (rad) with a [`SYNTHESIS_ROCKER_M`] rocker; `true` when synthesized.
pub fn resolve_four_bar(
    given: Option<FourBarHip>,
    hip_fit: &FourierSeries,
) -> Result<(FourBarHip, bool), SynthesisError> {
    match given {
        Some(h) => Ok((h, false)),
        None => Ok((
            synthesize(
                &HipRange::of(hip_fit),
                SYNTHESIS_ROCKER_M,
                1.0 / (1.0 + SYNTHESIS_TIME_RATIO),
            )?,
            true,
        )),
    }
}

/// The drive phase of leg 0 at fraction `f` of the 2T cycle: the cycloidal law p = u - sin(2 pi u)/(2 pi),
/// u = 2 f, in the first half (dp/du = 1 - cos 2 pi u: zero speed and acceleration at both ends); at rest
/// (p = 0) in the second.
pub fn drive_phase(f: f64) -> f64 {
    let f = f.rem_euclid(1.0);
    if f >= 0.5 {
        return 0.0;
    }
    let u = 2.0 * f;
    u - (TAU * u).sin() / TAU
}

/// The current PGO's legs over its 2T cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct CurrentPgoLegs {
    /// Both legs' fitted series over the 2T cycle (leg 1 is leg 0 half a cycle later).
    pub legs: [LegSeries; 2],
    /// One leg's series at constant drive speed over one revolution (hip by the four-bar, the knee fit):
    /// the gait the drive shapes, for the sole inclination.
    pub drive: LegSeries,
    /// The hip fit's range the crank is phased to.
    pub range: HipRange,
}

/// The exact (unfitted) hip and knee of leg 0 at fraction `f` of the 2T cycle, rad.
pub fn exact_angles(
    hip: &FourBarHip,
    range: &HipRange,
    knee: &FourierSeries,
    f: f64,
) -> Result<[f64; 2], AssemblyFailure> {
    let p = drive_phase(f);
    Ok([hip.hip_rad(crank_angle_rad(hip, range, p))?, knee.value(p)])
}

/// theta2(p) = theta2_e + 2 pi (p - p_min).
fn crank_angle_rad(hip: &FourBarHip, range: &HipRange, p: f64) -> f64 {
    hip.limit_positions()[0].crank_rad + TAU * (p - range.min_at)
}

/// The legs of the current PGO from its four-bar and the design's hip and knee fits (rad). Fails only
/// for a linkage that does not assemble (validation admits crank-rockers only, which always do).
pub fn current_pgo_legs(
    hip: &FourBarHip,
    hip_fit: &FourierSeries,
    knee_fit: &FourierSeries,
) -> Result<CurrentPgoLegs, DynamicsError> {
    let range = HipRange::of(hip_fit);
    let n = FIT_SAMPLES;
    let mut samples = [Vec::with_capacity(n), Vec::with_capacity(n)];
    let mut drive = Vec::with_capacity(n);
    for i in 0..n {
        let f = i as f64 / n as f64;
        let [h, k] = exact_angles(hip, &range, knee_fit, f)?;
        samples[0].push(h);
        samples[1].push(k);
        drive.push(hip.hip_rad(crank_angle_rad(hip, &range, f))?);
    }
    let fit = |x: &[f64]| {
        fit_period(
            x,
            PeriodConvention::Exact,
            &HarmonicSelection::up_to(FIT_HARMONICS),
        )
        .map(|f| f.series)
    };
    let leg = LegSeries {
        hip: fit(&samples[0])?,
        knee: fit(&samples[1])?,
        ankle: FourierSeries::default(),
    };
    let other = LegSeries {
        hip: leg.hip.phase_shifted(0.5),
        knee: leg.knee.phase_shifted(0.5),
        ankle: FourierSeries::default(),
    };
    Ok(CurrentPgoLegs {
        legs: [leg, other],
        drive: LegSeries {
            hip: fit(&drive)?,
            knee: knee_fit.clone(),
            ankle: FourierSeries::default(),
        },
        range,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};
    use crate::stages::trajectory::joint_trajectories;

    /// The built-in design's hip and knee fits of the data leg, rad.
    fn builtin_fits() -> (FourierSeries, FourierSeries) {
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let rad = |f| {
            let t = joint_trajectories(&d, f).unwrap().given;
            t.fit.series.scaled(t.sign.to_radians())
        };
        (rad(&d.gait.hip), rad(&d.gait.knee))
    }

    /// Crank-rockers of various proportions (ground, crank, coupler, rocker), mm.
    const LINKAGES: [[f64; 4]; 4] = [
        [100.0, 25.0, 90.0, 60.0],
        [80.0, 28.0, 70.0, 66.0],
        [120.0, 20.0, 110.0, 50.0],
        [60.0, 15.0, 70.0, 40.0],
    ];

    fn linkage(l: [f64; 4]) -> FourBarHip {
        FourBarHip {
            ground_m: 1e-3 * l[0],
            crank_m: 1e-3 * l[1],
            coupler_m: 1e-3 * l[2],
            rocker_m: 1e-3 * l[3],
            rocker_zero_rad: 0.3,
        }
    }

    /// The rocker's extremes over a dense crank scan equal the law-of-cosines limit positions, and the
    /// crank angles where they occur; every scanned pose closes the loop equations.
    #[test]
    fn limit_positions_are_the_extremes_of_the_closed_form() {
        for l in LINKAGES {
            let hip = linkage(l);
            assert!(hip.crank_rocker_problem().is_none(), "{l:?}");
            let fb = hip.four_bar();
            let n = 20_000;
            let (mut lo, mut hi) = ((0.0, f64::INFINITY), (0.0, f64::NEG_INFINITY));
            for i in 0..n {
                let t2 = TAU * i as f64 / n as f64;
                let pose = fb.closed_form(t2).unwrap();
                let r = fb.loop_residual_m(t2, pose.theta3_rad, pose.theta4_rad);
                assert!(r.norm() < 1e-14, "{l:?} at {t2}: {r}");
                if pose.theta4_rad < lo.1 {
                    lo = (t2, pose.theta4_rad);
                }
                if pose.theta4_rad > hi.1 {
                    hi = (t2, pose.theta4_rad);
                }
            }
            let [e, f] = hip.limit_positions();
            // theta4 is quadratic in theta2 near a limit: a scan step of 3e-4 rad misses it by < 1e-7 rad.
            assert!((lo.1 - e.rocker_rad).abs() < 1e-6, "{l:?}: {lo:?} {e:?}");
            assert!((hi.1 - f.rocker_rad).abs() < 1e-6, "{l:?}: {hi:?} {f:?}");
            assert!(wrap_angle_rad(lo.0 - e.crank_rad).abs() < 2e-3, "{l:?}");
            assert!(wrap_angle_rad(hi.0 - f.crank_rad).abs() < 2e-3, "{l:?}");
            assert!(e.rocker_rad < f.rocker_rad);
        }
    }

    /// A hip range of Winter-like proportions: 40 deg of swing, flexion over 37 % of the cycle.
    fn range() -> HipRange {
        HipRange {
            min_rad: -12f64.to_radians(),
            min_at: 0.52,
            max_rad: 28f64.to_radians(),
            max_at: 0.89,
        }
    }

    /// The synthesized rocker swings through the range (scan of the closed form) with the flexion taking
    /// the range's share of the revolution.
    #[test]
    fn synthesis_reaches_the_hip_range_with_its_time_ratio() {
        let r = range();
        let hip = synthesize(&r, 0.066, r.flexion_share()).unwrap();
        assert!(hip.crank_rocker_problem().is_none(), "{hip:?}");
        assert!((hip.flexion_share() - 0.37).abs() < 1e-9);
        let n = 20_000;
        let angles: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let t2 = TAU * i as f64 / n as f64;
                (t2, hip.hip_rad(t2).unwrap())
            })
            .collect();
        let lo = angles.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        let hi = angles.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        assert!((lo.1 - r.min_rad).abs() < 1e-6 && (hi.1 - r.max_rad).abs() < 1e-6);
        // Counter-clockwise from the least to the largest angle: the flexion stroke.
        assert!(((hi.0 - lo.0).rem_euclid(TAU) / TAU - 0.37).abs() < 1e-3);
        assert!(matches!(
            synthesize(&r, 0.066, 0.6),
            Err(SynthesisError::Share(_))
        ));
    }

    /// The linkage synthesized for the built-in design (printed for docs/dynamics.md) reaches its range.
    #[test]
    fn builtin_design_synthesis_reaches_its_hip_range() {
        let (hip_fit, _) = builtin_fits();
        let r = HipRange::of(&hip_fit);
        let s = resolve_four_bar(None, &hip_fit).unwrap().0;
        eprintln!(
            "synthesis: ground {:.4} mm, crank {:.4} mm, coupler {:.4} mm, rocker {:.4} mm, zero {:.4} deg; range {:.3}..{:.3} deg at {:.4}, {:.4}; transmission within {:.2} deg of 90",
            1e3 * s.ground_m,
            1e3 * s.crank_m,
            1e3 * s.coupler_m,
            1e3 * s.rocker_m,
            s.rocker_zero_rad.to_degrees(),
            r.min_rad.to_degrees(),
            r.max_rad.to_degrees(),
            r.min_at,
            r.max_at,
            s.transmission_deviation_rad().to_degrees()
        );
        let [e, f] = s.limit_positions();
        assert!((e.rocker_rad - s.rocker_zero_rad - r.min_rad).abs() < 1e-12);
        assert!((f.rocker_rad - s.rocker_zero_rad - r.max_rad).abs() < 1e-9);
        assert!((s.flexion_share() - 1.0 / (1.0 + SYNTHESIS_TIME_RATIO)).abs() < 1e-9);
        // Norton's guideline: a transmission angle of at least 40 deg (within 50 deg of 90).
        assert!(s.transmission_deviation_rad() < 50f64.to_radians(), "{s:?}");
        // Winter's hip: least near 50 to 55 %, largest near 85 to 90 % of the stride.
        assert!(
            (0.45..0.6).contains(&r.min_at) && (0.8..0.95).contains(&r.max_at),
            "{r:?}"
        );
    }

    /// The fitted series against the four-bar: the angle at points between the fit's samples, the rate
    /// and acceleration against central differences of the exact angle.
    #[test]
    fn fitted_angles_match_the_four_bar_and_its_finite_differences() {
        let (hip_fit, knee_fit) = builtin_fits();
        let hip = resolve_four_bar(None, &hip_fit).unwrap().0;
        let legs = current_pgo_legs(&hip, &hip_fit, &knee_fit).unwrap();
        let stride_s = 2.0 * 1.1;
        let exact = |f: f64| exact_angles(&hip, &legs.range, &knee_fit, f).unwrap();
        let h = 1e-4;
        let (mut worst, mut peak_acc) = ([0.0f64; 3], [0.0f64; 2]);
        for i in 0..997 {
            let f = (i as f64 + 0.37) / 997.0;
            let j = legs.legs[0].angles(f * stride_s, stride_s);
            let (m, c, p) = (exact(f - h), exact(f), exact(f + h));
            for (k, a) in [j.hip, j.knee].iter().enumerate() {
                let rate = (p[k] - m[k]) / (2.0 * h * stride_s);
                let acc = (p[k] - 2.0 * c[k] + m[k]) / (h * h * stride_s * stride_s);
                worst[0] = worst[0].max((a.value_rad - c[k]).abs());
                worst[1] = worst[1].max((a.rate_rad_per_s - rate).abs());
                worst[2] = worst[2].max((a.acceleration_rad_per_s2 - acc).abs());
                peak_acc[k] = peak_acc[k].max(acc.abs());
            }
            // The other leg is the same drive half a cycle later.
            let o = legs.legs[1].angles((f + 0.5) * stride_s, stride_s);
            assert!((o.hip.value_rad - j.hip.value_rad).abs() < 1e-12);
        }
        eprintln!("fit error: angle {:.2e} rad, rate {:.2e} rad/s, acceleration {:.2e} rad/s^2 (peak {:.1}, {:.1})", worst[0], worst[1], worst[2], peak_acc[0], peak_acc[1]);
        assert!(worst[0] < 2e-6, "{worst:?}");
        assert!(worst[1] < 1e-3, "{worst:?}");
        assert!(worst[2] < 1e-3 * peak_acc[0].max(peak_acc[1]), "{worst:?}");
        // Held: leg 0 stands still in the second half of the cycle, at its drive's heel-strike pose.
        let held = legs.legs[0].angles(0.75 * stride_s, stride_s);
        assert!(held.hip.rate_rad_per_s.abs() < 1e-3);
        assert!((held.hip.value_rad - exact(0.0)[0]).abs() < 2e-6);
    }

    #[test]
    fn drive_phase_starts_and_stops_at_rest() {
        assert_eq!(drive_phase(0.0), 0.0);
        assert_eq!(drive_phase(0.7), 0.0);
        assert!((drive_phase(0.25) - 0.5).abs() < 1e-15);
        // Zero speed at both ends: p(u) = u - sin(2 pi u) / (2 pi) ~ (2 pi)^2 u^3 / 6 near u = 0.
        let e = 1e-3;
        assert!(drive_phase(e) < 1e-7 && (1.0 - drive_phase(0.5 - e)) < 1e-7);
    }

    #[test]
    fn linkages_that_are_not_crank_rockers_name_the_link() {
        // Non-Grashof: 100 + 80 > 60 + 70: the longest link, the ground.
        let p = linkage([100.0, 80.0, 60.0, 70.0])
            .crank_rocker_problem()
            .unwrap();
        assert_eq!(p.link, "ground");
        assert!(p.message.contains("not Grashof"), "{}", p.message);
        // Grashof but the rocker is shortest: a rocker-crank.
        let p = linkage([100.0, 40.0, 90.0, 25.0])
            .crank_rocker_problem()
            .unwrap();
        assert_eq!(p.link, "crank");
        assert!(
            p.message.contains("the rocker is the shortest"),
            "{}",
            p.message
        );
    }
}
