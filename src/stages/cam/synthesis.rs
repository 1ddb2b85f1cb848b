//! Cam synthesis: the prescribed hip angle theta4(t) becomes the follower position r2 and coupler angle
//! theta3 at every sample (Newton, warm-started along the cycle, checked against the closed form of the
//! design's branch), and from their analytic derivatives the pitch curve, its curvature, the groove's
//! flanks, the pressure angle, the transmission angle and the follower's motion.

use super::geometry::{pitch_jet_at, pressure_angle_rad, radius_of};
use super::CamSettings;
use crate::core::legs::Leg;
use crate::math::gait::series::turn_phasors;
use crate::math::kinematics::slider_crank::SynthesisCycle;
use crate::math::kinematics::{transmission_angle_rad, AssemblyFailure, Jet, SynthesisFailure};
use crate::stages::trajectory::LegTrajectory;
use serde::Serialize;
use std::f64::consts::TAU;

/// One sample of a synthesized cam. Angles in rad, lengths in m, time derivatives per second.
#[derive(Debug, Clone, Serialize)]
pub struct CamPoint {
    /// Stride fraction t in [0, 1].
    pub stride_fraction: f64,
    /// Time from t = 0 (the data leg's heel strike; the other leg's heel strike is its
    /// `heel_strike_fraction` later), s.
    pub time_s: f64,
    /// Cam angle phi = theta2 + 2 pi t of the roller in the cam's frame, rad.
    pub cam_angle_rad: f64,
    /// Crank angle theta4 (hip flexion + crank offset), rad.
    pub theta4_rad: f64,
    /// Hip angular velocity, rad/s.
    pub hip_velocity_rad_s: f64,
    /// Hip angular acceleration, rad/s^2.
    pub hip_acceleration_rad_s2: f64,
    /// Follower position r2 (Newton), m.
    pub r2_m: f64,
    /// Coupler angle theta3 (Newton), rad.
    pub theta3_rad: f64,
    /// Newton iterations at this sample.
    pub newton_iterations: u32,
    /// Loop residual at the Newton solution, m.
    pub newton_residual_m: f64,
    /// |r2 (Newton) - r2 (closed form)|, m.
    pub closed_form_difference_m: f64,
    /// [dr2/dphi, d2r2/dphi2, d3r2/dphi3]: m/rad, m/rad^2, m/rad^3.
    pub r2_phi_derivatives: [f64; 3],
    /// Follower velocity, acceleration, jerk along the guide: m/s, m/s^2, m/s^3.
    pub follower_time_derivatives: [f64; 3],
    /// Pressure angle, rad (signed).
    pub pressure_angle_rad: f64,
    /// Transmission angle between coupler and crank, rad in [0, pi].
    pub transmission_angle_rad: f64,
    /// Pitch-curve point in the cam frame, m.
    pub pitch_m: [f64; 2],
    /// Signed curvature of the pitch curve, 1/m (positive convex).
    pub pitch_curvature_per_m: f64,
    /// Signed radius of curvature of the pitch curve, m (positive convex).
    pub pitch_radius_of_curvature_m: f64,
    /// Inner flank point (towards the cam centre), m.
    pub inner_flank_m: [f64; 2],
    /// Outer flank point, m.
    pub outer_flank_m: [f64; 2],
    /// Signed radius of curvature of the inner flank curve, m (positive convex as a curve).
    pub inner_flank_radius_m: f64,
    /// Signed radius of curvature of the outer flank curve, m.
    pub outer_flank_radius_m: f64,
    /// Inner flank regularity factor 1 - kappa rho_f; not positive means a cusp (undercut).
    pub inner_flank_factor: f64,
    /// Outer flank regularity factor 1 + kappa rho_f; not positive means a cusp (undercut).
    pub outer_flank_factor: f64,
}

/// Why a leg's cam could not be synthesized: the design is infeasible (an outcome, exit 1).
#[derive(Debug, Clone, Serialize, thiserror::Error)]
pub enum Infeasible {
    /// Newton or assembly failed at a sample.
    #[error("{leg} leg: synthesis failed at stride fraction {stride_fraction:.4}: {failure}")]
    Synthesis {
        /// The leg.
        leg: Leg,
        /// Where.
        stride_fraction: f64,
        /// The kinematic diagnostic.
        failure: SynthesisFailure,
    },
    /// The loop assembles but sits at a singular position (coupler normal to the guide).
    #[error("{leg} leg: at stride fraction {stride_fraction:.4}: {failure}")]
    Singular {
        /// The leg.
        leg: Leg,
        /// Where.
        stride_fraction: f64,
        /// The kinematic diagnostic.
        failure: AssemblyFailure,
    },
    /// The follower position goes through or beyond the cam centre.
    #[error("{leg} leg: r2 = {r2_m:.5} m at stride fraction {stride_fraction:.4}: the roller would pass the cam centre")]
    NonPositiveRadius {
        /// The leg.
        leg: Leg,
        /// Where.
        stride_fraction: f64,
        /// The value.
        r2_m: f64,
    },
}

impl std::fmt::Display for Leg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The stride fractions of the samples: periodic t = i/N, or the study's closed t = i/(N-1).
pub fn stride_fractions(settings: &CamSettings) -> Vec<f64> {
    let m = turn_divisions(settings);
    (0..settings.samples).map(|i| i as f64 / m as f64).collect()
}

/// M with the samples at t = i/M: N periodic, N - 1 closed.
fn turn_divisions(settings: &CamSettings) -> usize {
    match settings.sampling {
        crate::core::sampling::Sampling::Periodic => settings.samples,
        crate::core::sampling::Sampling::Closed => settings.samples - 1,
    }
}

/// Synthesizes one leg's cam at the settings' samples.
///
/// One pass over the samples t = i/M. The table of phasors e^{2 pi i r/M} (`turn_phasors`, about
/// 2 sqrt(M) `sin_cos` in all) gives the hip series and its derivatives on the grid
/// (`FourierSeries::derivatives_on_grid`) and the cam's rotation by 2 pi t; `SynthesisCycle` solves the
/// loop by Newton from the previous sample and keeps the closed form it checked against, from which
/// `SliderCrank::r2_jet_at` takes r2's derivatives. The results are those of `CamSettings::theta4_jet`,
/// `SliderCrank::synthesize_cycle` and `SliderCrank::loop_jet` sample by sample, to round-off, with the
/// same outcome on failure: a Newton or assembly failure anywhere in the cycle is reported before a
/// singular or non-positive sample.
pub fn synthesize_points(
    settings: &CamSettings,
    traj: &LegTrajectory,
) -> Result<Vec<CamPoint>, Infeasible> {
    let link = &settings.linkage;
    let leg = traj.leg;
    let m = turn_divisions(settings);
    let phasors = turn_phasors(m);
    let series_jets = traj
        .fit
        .series
        .derivatives_on_grid(&phasors, settings.samples);
    // As `CamSettings::theta4_jet`: the series in degrees, times sign pi/180, plus the crank offset.
    let to_rad = traj.sign.to_radians();
    let guide = link.theta2_rad.sin_cos();
    let mut cycle = SynthesisCycle::new(link, settings.first_guess, &settings.newton);
    let mut points = Vec::with_capacity(settings.samples);
    let mut first_infeasible = None;
    for (i, series_jet) in series_jets.iter().enumerate() {
        let t = i as f64 / m as f64;
        let mut jet = series_jet.map(|d| to_rad * d);
        jet[0] += settings.crank_offset_rad;
        let sample = cycle
            .solve(jet[0])
            .map_err(|failure| Infeasible::Synthesis {
                leg,
                stride_fraction: t,
                failure,
            })?;
        if first_infeasible.is_some() {
            continue;
        }
        let sol = &sample.solution;
        let newton = NewtonRecord {
            r2_m: sol.r2_m,
            theta3_rad: sol.theta3_rad,
            iterations: sol.iterations,
            residual_m: sol.residual_m,
        };
        let r2t = link.r2_jet_at(&sample.pose, jet);
        let rotation = settings.phased_rotation(phasors[i % m]);
        match build_point(settings, leg, t, rotation, guide, jet, newton, r2t) {
            Ok(p) => points.push(p),
            Err(e) => first_infeasible = Some(e),
        }
    }
    match first_infeasible {
        Some(e) => Err(e),
        None => Ok(points),
    }
}

/// Newton's result at one sample.
#[derive(Debug, Clone, Copy)]
struct NewtonRecord {
    r2_m: f64,
    theta3_rad: f64,
    iterations: u32,
    residual_m: f64,
}

/// The cam point at any stride fraction t from the closed form alone (no Newton): for exports that
/// need the exact pitch curve and flanks between the samples.
pub fn point_at(
    settings: &CamSettings,
    traj: &LegTrajectory,
    t: f64,
) -> Result<CamPoint, Infeasible> {
    let link = &settings.linkage;
    let jet = settings.theta4_jet(traj, t);
    let pose = link
        .closed_form(jet[0])
        .map_err(|failure| Infeasible::Singular {
            leg: traj.leg,
            stride_fraction: t,
            failure,
        })?;
    let record = NewtonRecord {
        r2_m: pose.r2_m,
        theta3_rad: pose.theta3_rad,
        iterations: 0,
        residual_m: 0.0,
    };
    let r2t = link.loop_jet(jet).map(|lj| lj.r2_m);
    let rotation = settings.phased_rotation((TAU * t).sin_cos());
    let guide = link.theta2_rad.sin_cos();
    build_point(settings, traj.leg, t, rotation, guide, jet, record, r2t)
}

/// One cam point at t from the crank-angle jet, the loop solution and r2's jet in t there, with the
/// cam's rotation (sin (2 pi t + phase), cos (2 pi t + phase)) and the guide direction (sin theta2,
/// cos theta2).
#[allow(clippy::too_many_arguments)]
fn build_point(
    settings: &CamSettings,
    leg: Leg,
    t: f64,
    rotation: (f64, f64),
    guide: (f64, f64),
    jet: [f64; 4],
    sol: NewtonRecord,
    r2t: Result<Jet, AssemblyFailure>,
) -> Result<CamPoint, Infeasible> {
    let link = &settings.linkage;
    let period = settings.stride_period_s;
    let (w1, w2, w3) = (TAU, TAU * TAU, TAU * TAU * TAU);
    let rho_f = settings.roller_radius_m;
    let r2t = r2t.map_err(|failure| Infeasible::Singular {
        leg,
        stride_fraction: t,
        failure,
    })?;
    if sol.r2_m <= 0.0 {
        return Err(Infeasible::NonPositiveRadius {
            leg,
            stride_fraction: t,
            r2_m: sol.r2_m,
        });
    }
    // Derivatives with respect to t (stride fraction) -> phi (= 2 pi t) and -> time (= t * period).
    let r2_phi = [r2t[1] / w1, r2t[2] / w2, r2t[3] / w3];
    let follower = [
        r2t[1] / period,
        r2t[2] / (period * period),
        r2t[3] / period.powi(3),
    ];
    let s = TAU * t;
    let pj = pitch_jet_at(
        rotation,
        [sol.r2_m, r2_phi[0], r2_phi[1]],
        guide,
        link.guide_offset_m,
    );
    let (kappa, pi, po) = pj.curvature_and_flanks(rho_f);
    let (fi, fo) = (1.0 - kappa * rho_f, 1.0 + kappa * rho_f);
    Ok(CamPoint {
        stride_fraction: t,
        time_s: t * period,
        cam_angle_rad: settings.zero_mark_cam_angle_rad() + s,
        theta4_rad: jet[0],
        hip_velocity_rad_s: jet[1] / period,
        hip_acceleration_rad_s2: jet[2] / (period * period),
        r2_m: sol.r2_m,
        theta3_rad: sol.theta3_rad,
        newton_iterations: sol.iterations,
        newton_residual_m: sol.residual_m,
        closed_form_difference_m: (sol.r2_m - r2t[0]).abs(),
        r2_phi_derivatives: r2_phi,
        follower_time_derivatives: follower,
        pressure_angle_rad: pressure_angle_rad(sol.r2_m, r2_phi[0], link.guide_offset_m),
        transmission_angle_rad: transmission_angle_rad(sol.theta3_rad, jet[0]),
        pitch_m: [pj.p[0], pj.p[1]],
        pitch_curvature_per_m: kappa,
        pitch_radius_of_curvature_m: radius_of(kappa),
        inner_flank_m: [pi[0], pi[1]],
        outer_flank_m: [po[0], po[1]],
        inner_flank_radius_m: radius_of(kappa / fi),
        outer_flank_radius_m: radius_of(kappa / fo),
        inner_flank_factor: fi,
        outer_flank_factor: fo,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource, Override};
    use crate::math::kinematics::{wrap_angle_rad, SynthesisGuess};
    use crate::stages::trajectory::hip_trajectories;

    fn settings_and_legs(text: &str, overrides: &[&str]) -> (CamSettings, [LegTrajectory; 2]) {
        let src = DesignSource {
            name: "design.toml".into(),
            base_dir: ".".into(),
            text: text.into(),
        };
        let o: Vec<Override> = overrides.iter().map(|s| s.parse().unwrap()).collect();
        let d = load_design(&src, &o).unwrap();
        let traj = hip_trajectories(&d).unwrap();
        (CamSettings::from_design(&d), [traj.given, traj.opposite])
    }

    /// The one-pass synthesis gives what evaluating sample by sample did, to round-off: the crank-angle
    /// jet from `CamSettings::theta4_jet`, Newton by `solve_newton` warm-started from the previous
    /// sample (the same iteration counts), and every figure of the point as `point_at` computes it from
    /// the closed form, `loop_jet` and `sin_cos(2 pi t)`.
    #[test]
    fn one_pass_synthesis_matches_the_sample_by_sample_computation() {
        let thesis = include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/thesis_foot_release.toml"
        ));
        let exact = include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/reference_exact.toml"
        ));
        for (text, overrides) in [
            (thesis, &[][..]),
            (
                thesis,
                &["hip-cam.samples=3600", "hip-cam.sampling=periodic"][..],
            ),
            (exact, &["hip-cam.guide-offset=6 mm"][..]),
        ] {
            let (s, legs) = settings_and_legs(text, overrides);
            for traj in &legs {
                let points = synthesize_points(&s, traj).unwrap();
                let ts = stride_fractions(&s);
                assert_eq!(points.len(), ts.len());
                let mut guess = s.first_guess;
                for (p, &t) in points.iter().zip(&ts) {
                    let jet = s.theta4_jet(traj, t);
                    assert!((p.theta4_rad - jet[0]).abs() <= 1e-14, "t = {t}");
                    let newton = s.linkage.solve_newton(jet[0], guess, &s.newton).unwrap();
                    assert_eq!(p.newton_iterations, newton.iterations, "t = {t}");
                    assert!((p.r2_m - newton.r2_m).abs() <= 1e-15, "t = {t}");
                    assert!(wrap_angle_rad(p.theta3_rad - newton.theta3_rad).abs() <= 1e-14);
                    assert!(p.closed_form_difference_m <= 1e-14);
                    guess = SynthesisGuess {
                        r2_m: p.r2_m,
                        theta3_rad: p.theta3_rad,
                    };
                    let reference = point_at(&s, traj, t).unwrap();
                    let (a, b) = (
                        serde_json::to_value(p).unwrap(),
                        serde_json::to_value(&reference).unwrap(),
                    );
                    for (key, value) in a.as_object().unwrap() {
                        if key.starts_with("newton") || key == "closed_form_difference_m" {
                            continue;
                        }
                        let numbers = |v: &serde_json::Value| -> Vec<f64> {
                            match v {
                                serde_json::Value::Array(xs) => {
                                    xs.iter().map(|x| x.as_f64().unwrap()).collect()
                                }
                                x => vec![x.as_f64().unwrap_or(f64::INFINITY)],
                            }
                        };
                        // Curvatures to 1e-9 1/m absolute, radii of curvature as curvatures: near
                        // an inflection P' x P'' cancels, and only an absolute bound is round-off.
                        let radius = key.ends_with("radius_m") || key.contains("radius_of");
                        let per_m = key.ends_with("per_m");
                        let (xs, ys) = (numbers(value), numbers(&b[key]));
                        let scale = xs.iter().chain(&ys).fold(0.0f64, |m, v| m.max(v.abs()));
                        for (&x, &y) in xs.iter().zip(&ys) {
                            let close = if radius {
                                (1.0 / x - 1.0 / y).abs() <= 1e-9
                            } else if per_m {
                                (x - y).abs() <= 1e-9
                            } else {
                                x == y || (x - y).abs() <= 1e-11 * scale + 1e-15
                            };
                            assert!(close, "t = {t}, {key}: {x} vs {y}");
                        }
                    }
                }
            }
        }
    }
}
