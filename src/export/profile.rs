//! The exact curves of one leg's cam (pitch curve, inner and outer flank) as closed functions of the
//! stride fraction, and their biarc chains.
//!
//! The exact point at any stride fraction t comes from the synthesis in closed form
//! ([`crate::stages::cam::point_at`]). The pitch curve's unit tangent T (direction of growing t) follows from the
//! flank construction itself: the inner flank is P + rho J T, so T = -J (P_inner - P) / rho. A flank is a
//! true offset of the pitch curve, so where its regularity factor 1 -+ kappa rho is positive (no cusp,
//! which the cam checks report) its tangent is T as well.

use super::biarc::{fit_closed, max_joint_angle_rad, CurveSample, FitFailure, Segment};
use super::ExportError;
use crate::core::legs::Leg;
use crate::core::scalar::V2;
use crate::core::tolerance;
use crate::stages::cam::{point_at, CamPoint, CamSettings, Infeasible};
use crate::stages::trajectory::LegTrajectory;
use serde::Serialize;

/// Why a cam curve has no point and tangent at a stride fraction.
#[derive(Debug, Clone, thiserror::Error)]
pub enum CurveError {
    /// The cam cannot be synthesized there.
    #[error(transparent)]
    Synthesis(#[from] Infeasible),
    /// A flank with a cusp (an undercut): its regularity factor 1 -+ kappa rho is not positive.
    #[error("the {curve} has a cusp (undercut): regularity factor {factor:.4}")]
    Cusp {
        /// The curve's name ([`Curve::name`]).
        curve: &'static str,
        /// Its regularity factor there.
        factor: f64,
    },
}

/// Which curve of the groove.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Curve {
    /// The roller centre's path (construction geometry).
    Pitch,
    /// The groove flank towards the cam centre.
    InnerFlank,
    /// The groove flank away from the cam centre.
    OuterFlank,
}

impl Curve {
    /// All three, in drawing order.
    pub const ALL: [Curve; 3] = [Curve::InnerFlank, Curve::OuterFlank, Curve::Pitch];

    /// "pitch", "inner flank", "outer flank".
    pub fn name(self) -> &'static str {
        match self {
            Curve::Pitch => "pitch curve",
            Curve::InnerFlank => "inner flank",
            Curve::OuterFlank => "outer flank",
        }
    }

    /// The curve's name in file names: `pitch`, `inner_flank`, `outer_flank`.
    pub fn slug(self) -> &'static str {
        match self {
            Curve::Pitch => "pitch",
            Curve::InnerFlank => "inner_flank",
            Curve::OuterFlank => "outer_flank",
        }
    }

    /// This curve's point of a cam point, m.
    pub fn point_of(self, p: &CamPoint) -> [f64; 2] {
        match self {
            Curve::Pitch => p.pitch_m,
            Curve::InnerFlank => p.inner_flank_m,
            Curve::OuterFlank => p.outer_flank_m,
        }
    }

    /// The point of this curve and the unit tangent (growing t) at a cam point; the roller radius
    /// `rho_m` recovers the tangent.
    pub fn point_and_tangent(self, p: &CamPoint, rho_m: f64) -> Result<(V2, V2), CurveError> {
        let pitch = V2::new(p.pitch_m[0], p.pitch_m[1]);
        let inner = V2::new(p.inner_flank_m[0], p.inner_flank_m[1]);
        let d = (inner - pitch) / rho_m;
        let tangent = V2::new(d[1], -d[0]);
        let (point, factor) = match self {
            Curve::Pitch => (pitch, 1.0),
            Curve::InnerFlank => (inner, p.inner_flank_factor),
            Curve::OuterFlank => (
                V2::new(p.outer_flank_m[0], p.outer_flank_m[1]),
                p.outer_flank_factor,
            ),
        };
        if factor <= 0.0 {
            return Err(CurveError::Cusp {
                curve: self.name(),
                factor,
            });
        }
        Ok((point, tangent))
    }

    /// The exact curve at stride fraction t, metres.
    pub fn exact(self, settings: &CamSettings, traj: &LegTrajectory, t: f64) -> CurveSample {
        let p = point_at(settings, traj, t)?;
        self.point_and_tangent(&p, settings.roller_radius_m)
    }
}

/// One curve of a leg's cam as arcs and lines, metres.
#[derive(Debug, Clone)]
pub struct FittedCurve {
    /// Which curve.
    pub curve: Curve,
    /// The closed chain, in the direction of growing t (counter-clockwise about the cam centre).
    pub segments: Vec<Segment>,
    /// Largest sampled distance of the exact curve from the chain, m.
    pub max_deviation_m: f64,
    /// Largest angle between consecutive segments' tangents, rad.
    pub max_joint_angle_rad: f64,
}

impl FittedCurve {
    /// Number of arcs.
    pub fn arcs(&self) -> usize {
        self.segments.iter().filter(|s| s.is_arc()).count()
    }

    /// Number of lines.
    pub fn lines(&self) -> usize {
        self.segments.len() - self.arcs()
    }
}

/// Fits one curve of a leg's cam within `chordal_tolerance_m`.
pub fn fit_curve(
    settings: &CamSettings,
    traj: &LegTrajectory,
    curve: Curve,
    chordal_tolerance_m: f64,
) -> Result<FittedCurve, ExportError> {
    let exact = |t: f64| curve.exact(settings, traj, t);
    let leg: Leg = traj.leg;
    let chain = fit_closed(&exact, chordal_tolerance_m, tolerance::CURVE_CLOSURE_M).map_err(
        |failure: FitFailure| ExportError::Fit {
            leg,
            curve: curve.name(),
            failure,
        },
    )?;
    Ok(FittedCurve {
        curve,
        max_joint_angle_rad: max_joint_angle_rad(&chain.segments),
        segments: chain.segments,
        max_deviation_m: chain.max_deviation,
    })
}
