//! One candidate design, evaluated for the optimizer: per-sample constraint values and objective terms
//! from the closed form of the vector loop (exact; the final design is re-checked by the full Newton
//! synthesis and every check).
//!
//! Every constraint is scaled to read "g <= 0" with g of order one:
//!
//! ```text
//! assembly          (c / r3)^2 - (1 - m)^2                 (m = tolerance::ASSEMBLY_MARGIN)
//! pressure angle    +-alpha / alpha_max - 1
//! flank curvature   +-kappa rho_f (k + 1) - 1               (|flank radius| >= k rho_f on both flanks)
//! transmission      1 - mu / mu_min,  mu / mu_max - 1
//! least r2          1 - r2 / r2_min                         (from the strength checks)
//! follower force    |N| / N_allow - 1                       (rating over safety factor; the leg's M(t)
//!                                                            plus the linkage's inertia moment)
//! contact stress    F / F_flat - (1 -+ rho_f kappa)         (Hertz p <= p_allow on both flanks; F = |N|
//!                                                            and F = the load case's simulated force)
//! ```
//!
//! The contact rows are Hertz line contact rearranged (docs/strength.md, 3): p^2 = F / (pi l c R_eff)
//! with R_eff = rho_f (1 -+ rho_f kappa) on the inner/outer flank, so p <= p_allow exactly when
//! F <= F_flat (1 -+ rho_f kappa), F_flat = pi l c p_allow^2 rho_f being the force that brings a roller on
//! a flat track to the allowable. Linear in kappa, and defined even where a step crosses an undercut.
//!
//! The flank rule follows from the offset curvatures (docs/theory.md, 3.3): kappa / (1 - kappa rho_f) and
//! kappa / (1 + kappa rho_f) both within 1 / (k rho_f) in magnitude, with no cusp, exactly when
//! |kappa| <= 1 / ((k + 1) rho_f).

use super::samples::Samples;
use crate::core::legs::LegMap;
use crate::core::loads::{JointMoment, LegLoads};
use crate::core::scalar::Real;
use crate::design::ObjectiveTerm;
use crate::math::kinematics::{transmission_angle_rad, SliderCrank};
use crate::stages::cam::geometry::{pitch_jet_at, pressure_angle_rad};
use crate::stages::cam::CamSettings;
use serde::Serialize;
use std::f64::consts::TAU;

/// Which rule a constraint row belongs to. Each is named (in JSON and text) by the id of the check
/// that `gaitcam cam` / `gaitcam check` reports for the same rule ([`Group::id`]); a rule over both
/// flanks is named by the ids' common prefix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum Group {
    /// The loop assembles on the design's branch (no check of its own: synthesis is infeasible).
    #[serde(rename = "assembly")]
    Assembly,
    /// |pressure angle| within the limit.
    #[serde(rename = "pressure_angle")]
    PressureAngle,
    /// Flank radii of curvature within the limit (no undercut), both flanks.
    #[serde(rename = "flank_curvature")]
    FlankCurvature,
    /// Transmission angle above its minimum.
    #[serde(rename = "transmission_angle.min")]
    TransmissionMin,
    /// Transmission angle below its maximum.
    #[serde(rename = "transmission_angle.max")]
    TransmissionMax,
    /// r2 at least the least cam-centre to roller-centre distance.
    #[serde(rename = "shaft.r2_min")]
    LeastRadius,
    /// Peak follower force within the follower's rating over the safety factor.
    #[serde(rename = "follower.capacity")]
    FollowerForce,
    /// Hertz pressure of the load-path force within the allowable, both flanks.
    #[serde(rename = "contact")]
    ContactStress,
    /// Hertz pressure of the load case's simulated follower force within the allowable, both flanks.
    #[serde(rename = "contact.simulated_force")]
    ContactSimulated,
}

impl std::fmt::Display for Group {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.id())
    }
}

impl Group {
    /// The name of the rule: the check id of `gaitcam cam` / `gaitcam check` for the same rule (or the
    /// ids' common prefix for a rule over both flanks, `flank_curvature` and `contact`).
    pub fn id(self) -> &'static str {
        match self {
            Group::Assembly => "assembly",
            Group::PressureAngle => "pressure_angle",
            Group::FlankCurvature => "flank_curvature",
            Group::TransmissionMin => "transmission_angle.min",
            Group::TransmissionMax => "transmission_angle.max",
            Group::LeastRadius => "shaft.r2_min",
            Group::FollowerForce => "follower.capacity",
            Group::ContactStress => "contact",
            Group::ContactSimulated => "contact.simulated_force",
        }
    }

    /// The check ids of the same rule (both flanks' for a rule over both flanks).
    pub fn check_ids(self) -> &'static [&'static str] {
        match self {
            Group::Assembly => &[],
            Group::PressureAngle => &["pressure_angle"],
            Group::FlankCurvature => &["flank_curvature.inner", "flank_curvature.outer"],
            Group::TransmissionMin => &["transmission_angle.min"],
            Group::TransmissionMax => &["transmission_angle.max"],
            Group::LeastRadius => &["shaft.r2_min"],
            Group::FollowerForce => &["follower.capacity"],
            Group::ContactStress => &["contact.inner_flank", "contact.outer_flank"],
            Group::ContactSimulated => &["contact.simulated_force"],
        }
    }

    /// The group's place in [`Group::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// Every group, in report order.
    pub const ALL: [Group; 9] = [
        Group::Assembly,
        Group::PressureAngle,
        Group::FlankCurvature,
        Group::TransmissionMin,
        Group::TransmissionMax,
        Group::LeastRadius,
        Group::FollowerForce,
        Group::ContactStress,
        Group::ContactSimulated,
    ];
}

/// Loads and strength limits the optimizer honours (from the strength checks).
#[derive(Debug, Clone, Default, Serialize)]
pub struct LoadLimits {
    /// Least r2, m (shaft radius + hub wall + roller radius + clearance).
    pub r2_min_m: Option<f64>,
    /// Each leg's moment at the cam's joint over the stride (the analysis' load history: the walking
    /// dynamics' curve, or the load case's envelope or curve; the knee's for a knee cam), by leg. A leg
    /// without one carries no moment.
    #[serde(rename = "hip_moment")]
    pub moments: LegMap<JointMoment>,
    /// Allowed follower normal force (rating / safety factor), N.
    pub follower_force_allow_n: Option<f64>,
    /// The Hertz contact limit, when the roller's width and an allowable pressure are known.
    pub contact: Option<ContactLimit>,
}

/// The Hertz contact limit of the roller on the flanks (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactLimit {
    /// F_flat = pi l c p_allow^2 rho_f: the force bringing the roller on a flat track to the allowable, N.
    pub flat_track_force_n: f64,
    /// The load case's simulated follower force, applied at every phase, N.
    pub simulated_force_n: Option<f64>,
}

impl LoadLimits {
    /// Every leg's joint moment from the loads `loads`.
    pub fn with_loads(mut self, loads: &LegLoads) -> Self {
        self.moments = loads
            .iter()
            .map(|(leg, h)| (leg, h.moment.clone()))
            .collect();
        self
    }
}

impl ContactLimit {
    /// The limit for a roller of `roller_radius_m` and contact length `width_m`, with the compliance sum
    /// c = sum (1 - nu^2) / E of the two materials and the allowable pressure.
    pub fn new(
        roller_radius_m: f64,
        width_m: f64,
        compliance_per_pa: f64,
        allowable_pa: f64,
        simulated_force_n: Option<f64>,
    ) -> Self {
        ContactLimit {
            flat_track_force_n: crate::math::strength::hertz::flat_track_force_n(
                allowable_pa,
                width_m,
                roller_radius_m,
                compliance_per_pa,
            ),
            simulated_force_n,
        }
    }
}

/// Per-sample values of one candidate, both legs concatenated: `f64`, or dual numbers carrying the
/// exact derivatives with respect to the design variables (`core::scalar`, `derivatives`).
#[derive(Debug, Clone)]
pub struct Evaluation<T = f64> {
    /// Constraint values g (<= 0 feasible), one per row.
    pub g: Vec<T>,
    /// The group of each row.
    pub groups: Vec<Group>,
    /// Stride fraction of each row's sample.
    pub at: Vec<f64>,
    /// Per objective term: the value at every sample (SI: m, N, rad).
    pub terms: Vec<Vec<T>>,
}

impl Evaluation {
    /// The largest value of objective term `j` over the samples.
    pub fn peak(&self, j: usize) -> f64 {
        self.terms[j]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Why a candidate cannot be evaluated: the loop does not assemble (or sits at a singularity) at a
/// sample. `amount` measures how far (|c|/r3 - 1 + margin), for the global phase's penalty.
#[derive(Debug, Clone, Copy)]
pub struct NoAssembly {
    /// How far from assembling.
    pub amount: f64,
}

/// The continuous design variables of a candidate in the scalar of the evaluation: the linkage and the
/// crank offset (`f64` values, or dual numbers seeded with their derivatives).
#[derive(Debug, Clone, Copy)]
pub struct Candidate<T> {
    /// The slider crank.
    pub linkage: SliderCrank<T>,
    /// Crank offset theta4 - hip flexion, rad.
    pub crank_offset_rad: T,
}

impl Candidate<f64> {
    /// The candidate of a settings set.
    pub fn of(s: &CamSettings) -> Self {
        Candidate {
            linkage: s.linkage,
            crank_offset_rad: s.crank_offset_rad,
        }
    }
}

/// Evaluates a candidate over both legs' samples.
pub fn evaluate(
    s: &CamSettings,
    samples: &Samples,
    limits: &LoadLimits,
    terms: &[ObjectiveTerm],
) -> Result<Evaluation, NoAssembly> {
    evaluate_candidate(s, &Candidate::of(s), samples, limits, terms)
}

/// Evaluates the candidate `p` (the settings `s` give everything else) over both legs' samples, in the
/// scalar `T` of the candidate: with dual numbers every row carries its derivatives.
pub fn evaluate_candidate<T: Real>(
    s: &CamSettings,
    p: &Candidate<T>,
    samples: &Samples,
    limits: &LoadLimits,
    terms: &[ObjectiveTerm],
) -> Result<Evaluation<T>, NoAssembly> {
    let link = &p.linkage;
    let rho_f = s.roller_radius_m;
    let k1 = s.limits.flank_curvature_ratio_min + 1.0;
    let margin = 1.0 - crate::core::tolerance::ASSEMBLY_MARGIN;
    let guide = link.theta2_rad.sin_cos();
    let hip_on_guide = link.hip_on_guide_m();
    let cap = samples.len();
    // Rows per sample: assembly, 2 pressure angle, 2 flank curvature, 2 transmission, then the least r2,
    // the follower force and the contact rows where their limits are known.
    let contact_rows = limits
        .contact
        .map_or(0, |c| 2 * (1 + usize::from(c.simulated_force_n.is_some())));
    let rows = 7
        + usize::from(limits.r2_min_m.is_some())
        + usize::from(limits.follower_force_allow_n.is_some())
        + contact_rows;
    let mut ev = Evaluation {
        g: Vec::with_capacity(cap * rows),
        groups: Vec::with_capacity(cap * rows),
        at: Vec::with_capacity(cap * rows),
        terms: vec![Vec::with_capacity(cap); terms.len()],
    };
    let mut worst = f64::NEG_INFINITY;
    for leg in &samples.legs {
        for sample in &leg.points {
            let t = sample.t;
            // theta4 = hip flexion + crank offset (`CamSettings::theta4_jet`) with its derivatives in t
            // (data: no derivatives in the design variables).
            let hip = sample.hip_rad;
            let theta4 = p.crank_offset_rad + hip[0];
            // The pin offset c = H_n + r4 sin(theta4 - theta2) - e (`SliderCrank::pin_offset_m`) from
            // the sine the loop's derivatives read too.
            let sin_cos_d = (theta4 - link.theta2_rad).sin_cos();
            let c = (hip_on_guide.0 + link.r4_m * sin_cos_d.0 - link.guide_offset_m) / link.r3_m;
            worst = worst.max(c.value().abs() - margin);
            if c.value().abs() >= margin {
                continue;
            }
            // The loop's derivatives with respect to theta4, once: composed with the hip's jet for the
            // follower's motion, and as the kinematic coefficients of the linkage's inertia.
            let Ok(wrt_theta4) = link.derivatives_wrt_theta4_at(theta4, sin_cos_d, hip_on_guide)
            else {
                worst = worst.max(0.0);
                continue;
            };
            let lj = crate::math::kinematics::LoopJet {
                r2_m: crate::math::kinematics::compose_jet(wrt_theta4.r2_m, hip),
                theta3_rad: crate::math::kinematics::compose_jet(wrt_theta4.theta3_rad, hip),
            };
            let r2 = lj.r2_m;
            let r2_phi = [r2[1] / TAU, r2[2] / (TAU * TAU)];
            let pj = pitch_jet_at(
                sample.rotation,
                [r2[0], r2_phi[0], r2_phi[1]],
                guide,
                link.guide_offset_m,
            );
            let (kappa, _, outer_flank) = pj.curvature_and_flanks(rho_f);
            let alpha = pressure_angle_rad(r2[0], r2_phi[0], link.guide_offset_m);
            let mu = transmission_angle_rad(lj.theta3_rad[0], theta4);
            let mut push = |g: T, grp: Group| {
                ev.g.push(g);
                ev.groups.push(grp);
                ev.at.push(t);
            };
            push(c * c - margin * margin, Group::Assembly);
            let amax = s.limits.pressure_angle_max_rad;
            push(alpha / amax - 1.0, Group::PressureAngle);
            push(-alpha / amax - 1.0, Group::PressureAngle);
            push(kappa * rho_f * k1 - 1.0, Group::FlankCurvature);
            push(-kappa * rho_f * k1 - 1.0, Group::FlankCurvature);
            push(
                -(mu / s.limits.transmission_angle_min_rad) + 1.0,
                Group::TransmissionMin,
            );
            push(
                mu / s.limits.transmission_angle_max_rad - 1.0,
                Group::TransmissionMax,
            );
            if let Some(r2_min) = limits.r2_min_m {
                push(-(r2[0] / r2_min) + 1.0, Group::LeastRadius);
            }
            // Follower normal force under the leg's hip moment and the linkage's own inertia (which
            // follows the candidate's link lengths): the strength module's per-sample statics, with the
            // angles' sines and cosines from the closed form instead of trigonometry (docs/optimize.md,
            // "Exact derivatives"): d = theta4 - theta2 and psi = theta3 - theta2 with sin psi = c / r3,
            // cos psi = s sqrt(1 - (c / r3)^2), so theta4 = d + theta2 and theta3 - theta4 = psi - d.
            let (sin_d, cos_d) = sin_cos_d;
            let (sin2, cos2) = guide;
            let sin_cos_theta4 = (sin_d * cos2 + cos_d * sin2, cos_d * cos2 - sin_d * sin2);
            let cos_psi = (-(c * c) + 1.0).sqrt() * link.branch.sign();
            let sin_34 = c * cos_d - cos_psi * sin_d;
            let slope = r2_phi[0] - link.guide_offset_m;
            let cos_alpha = r2[0] / (r2[0] * r2[0] + slope * slope).sqrt();
            let period = s.stride_period_s;
            let inertia = link.inertia_moment_at(
                &s.link_bars,
                sin_cos_theta4,
                guide,
                &wrt_theta4,
                T::constant(hip[1] / period),
                T::constant(hip[2] / (period * period)),
            );
            let force = crate::math::strength::load_path::normal_force_magnitude_from_n(
                sample.drive_moment_n_m(inertia),
                link.r4_m,
                cos_psi,
                sin_34,
                cos_alpha,
            );
            if let Some(allow) = limits.follower_force_allow_n {
                push(force / allow - 1.0, Group::FollowerForce);
            }
            if let Some(c) = &limits.contact {
                let rk = kappa * rho_f;
                for ratio in [-rk + 1.0, rk + 1.0] {
                    push(force / c.flat_track_force_n - ratio, Group::ContactStress);
                    if let Some(f_sim) = c.simulated_force_n {
                        push(
                            -ratio + f_sim / c.flat_track_force_n,
                            Group::ContactSimulated,
                        );
                    }
                }
            }
            let outer = crate::core::scalar::norm(&outer_flank) + s.rim_width_m;
            for (j, term) in terms.iter().enumerate() {
                ev.terms[j].push(match term {
                    ObjectiveTerm::CamSize => outer,
                    ObjectiveTerm::FollowerForce => force,
                    ObjectiveTerm::PressureAngle => alpha.abs(),
                });
            }
        }
    }
    if worst >= 0.0 {
        return Err(NoAssembly { amount: worst });
    }
    Ok(ev)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::legs::Leg;
    use crate::design::Design;
    use crate::design::{load_design, DesignSource};
    use crate::stages::analysis::Analysis;
    use crate::stages::cam::{run_cam_stage, stride_fractions};
    use crate::stages::drive::DriveStage;
    use crate::stages::trajectory::{hip_trajectories, HipTrajectories};

    /// The reference design with a 3 mm guide offset (so that the offset terms count) and `more`
    /// overrides, its settings, trajectories, strength checks on the synthesized cams, the loads they
    /// read and the distinct stride fractions.
    fn offset_reference(
        more: &[&str],
    ) -> (
        Design,
        CamSettings,
        HipTrajectories,
        DriveStage,
        LegLoads,
        Vec<f64>,
    ) {
        let mut set = vec!["hip-cam.guide-offset=3 mm".parse().unwrap()];
        set.extend(more.iter().map(|o| o.parse().unwrap()));
        let d = load_design(&DesignSource::builtin(), &set).unwrap();
        let s = CamSettings::from_design(&d);
        let a = Analysis::full(&d).unwrap();
        let loads = a.loads.loads().unwrap().clone();
        let ts: Vec<f64> = stride_fractions(&s)
            .into_iter()
            .filter(|&t| t < 1.0)
            .collect();
        (d, s, a.trajectories, a.drive.unwrap(), loads, ts)
    }

    /// The optimizer's one-line follower force equals the peak normal force of the strength module's
    /// vector statics (strength::load_path) on the synthesized cams, to 1e-9 relative, under the
    /// simulated loads and under the load case's envelope.
    #[test]
    fn follower_force_agrees_with_the_strength_statics() {
        for more in [&[][..], &["load-case.use=override"][..]] {
            let (_, s, traj, drive, loads, ts) = offset_reference(more);
            let limits = LoadLimits::default().with_loads(&loads);
            for leg in Leg::BOTH {
                let ev = evaluate(
                    &s,
                    &Samples::new(&[traj.leg(leg)], &ts, &limits),
                    &limits,
                    &[ObjectiveTerm::FollowerForce],
                )
                .unwrap();
                let statics = drive.leg(leg).unwrap().hip_drive.normal_force_peak_n.value;
                assert!(
                    (ev.peak(0) - statics).abs() <= 1e-9 * statics,
                    "{more:?} {leg:?}: {} vs {statics}",
                    ev.peak(0)
                );
            }
        }
    }

    /// The contact rows are the strength module's Hertz check rearranged: with the allowable set to the
    /// strength report's peak pressure on a leg, the largest contact row is zero (the peak sits exactly on
    /// the limit), for the load-path force and for the load case's simulated force alike.
    #[test]
    fn contact_rows_agree_with_the_hertz_check() {
        let (d, s, traj, drive, loads, ts) = offset_reference(&["load-case.use=override"]);
        let c = &d.hip_cam;
        let stated = d.load_case.as_ref().unwrap().follower_force_peak_n;
        let compliance = c.cam_material.compliance_per_pa() + c.roller_material.compliance_per_pa();
        for leg in Leg::BOTH {
            let r = drive.leg(leg).unwrap();
            let peak = [&r.contact.inner_flank, &r.contact.outer_flank]
                .iter()
                .filter_map(|p| p.as_ref().map(|p| p.max_pressure_pa))
                .fold(0.0, f64::max);
            let simulated = r.check("contact.simulated_force").unwrap().value;
            for (allow, group) in [
                (peak, Group::ContactStress),
                (simulated, Group::ContactSimulated),
            ] {
                let limits = LoadLimits {
                    contact: Some(ContactLimit::new(
                        s.roller_radius_m,
                        r.contact.roller_width_m,
                        compliance,
                        allow,
                        Some(stated),
                    )),
                    ..LoadLimits::default()
                }
                .with_loads(&loads);
                let samples = Samples::new(&[traj.leg(leg)], &ts, &limits);
                let ev = evaluate(&s, &samples, &limits, &[ObjectiveTerm::CamSize]).unwrap();
                let worst =
                    ev.g.iter()
                        .zip(&ev.groups)
                        .filter(|(_, g)| **g == group)
                        .map(|(v, _)| *v)
                        .fold(f64::NEG_INFINITY, f64::max);
                assert!(worst.abs() < 1e-9, "{leg:?} {group:?}: {worst}");
            }
        }
    }

    #[test]
    fn every_constraint_is_named_by_the_checks_it_stands_for() {
        // The ids a user reads in `gaitcam cam` / `gaitcam check` for the same rules.
        let (_, _, _, drive, _, _) = offset_reference(&["load-case.use=override"]);
        let d = load_design(&DesignSource::builtin(), &[]).unwrap();
        let traj = hip_trajectories(&d).unwrap();
        let stage = run_cam_stage(&CamSettings::from_design(&d), &traj, &Leg::BOTH).unwrap();
        let mut ids: Vec<String> = stage.legs[0].checks.iter().map(|c| c.id.clone()).collect();
        let strength = drive.legs.values().next().unwrap();
        ids.extend(strength.checks.iter().map(|c| c.id.clone()));
        // A check the design cannot evaluate (its roller is not in the catalog) keeps its id.
        ids.extend(strength.not_evaluated.iter().map(|c| c.id.clone()));
        for g in Group::ALL {
            for id in g.check_ids() {
                assert!(
                    ids.iter().any(|x| x == id),
                    "{g:?}: no check {id} in {ids:?}"
                );
                assert!(id.starts_with(g.id()), "{g:?}: {id} vs {}", g.id());
            }
            assert_eq!(serde_json::to_value(g).unwrap(), g.id());
            assert_eq!(Group::ALL[g.index()], g);
        }
    }
}
