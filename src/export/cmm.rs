//! Point lists for a coordinate measuring machine (CMM): each groove flank as points equally spaced by
//! arc length, each with the flank's nominal surface normal, so the CMM can compensate its probe radius
//! along it.
//!
//! **Arc length.** The exact flank P(t) ([`crate::stages::cam::point_at`]) is sampled at `ARC_TABLE_SAMPLES`
//! equal steps of t and its length tabulated as the sum of chords, s_j = sum |P(t_i) - P(t_{i-1})|
//! (a chord of length c on radius R is shorter than its arc by c^3 / (24 R^2): below 1e-9 of the flank's
//! length for these tables). The flank of length L gets n = max(3, round(L / spacing)) points at
//! s_k = k L / n (the spacing is adjusted by less than half a step so that the closed flank divides
//! evenly); t_k comes from linear interpolation in the table, and the point itself is the exact P(t_k),
//! so every point lies on the nominal flank.
//!
//! **Normal.** A flank is the pitch curve offset by the roller radius rho along its normal:
//! P_flank = P_pitch -+ rho n. The unit normal written is N = (P_pitch - P_flank) / rho: it points out of
//! the cam's material into the groove (away from the centre on the inner flank, towards it on the outer),
//! the side the probe touches from.
//!
//! **File.** CSV, header `point,x_<u>,y_<u>,z_<u>,i,j,k`, one point per row counter-clockwise about the
//! cam centre from the heel-strike (t = 0) point, coordinates in the drawing's units and the normal's
//! direction cosines, every number with the chosen fixed decimals ([`crate::core::units::decimal`]).

use super::biarc::FitFailure;
use super::profile::Curve;
use super::DrawingUnits;
use crate::core::units::decimal::fixed;
use crate::stages::cam::{point_at, CamSettings};
use crate::stages::trajectory::LegTrajectory;

/// Steps of t in the arc-length table.
pub const ARC_TABLE_SAMPLES: usize = 20_000;

/// One measured point: position and unit outward (into the groove) normal, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CmmPoint {
    /// Stride fraction of the point.
    pub stride_fraction: f64,
    /// Point on the flank, m.
    pub point_m: [f64; 2],
    /// Unit normal, out of the material into the groove.
    pub normal: [f64; 2],
}

/// The points of one flank at `spacing_m` (adjusted to divide the flank evenly); an error names the
/// stride fraction where the flank cannot be evaluated.
pub fn cmm_points(
    settings: &CamSettings,
    traj: &LegTrajectory,
    flank: Curve,
    spacing_m: f64,
) -> Result<Vec<CmmPoint>, FitFailure> {
    let rho = settings.roller_radius_m;
    let at = |t: f64| -> Result<CmmPoint, FitFailure> {
        let p = point_at(settings, traj, t).map_err(|e| FitFailure::Evaluation {
            at: t,
            reason: e.into(),
        })?;
        let q = flank.point_of(&p);
        let n = [(p.pitch_m[0] - q[0]) / rho, (p.pitch_m[1] - q[1]) / rho];
        let len = n[0].hypot(n[1]);
        Ok(CmmPoint {
            stride_fraction: t,
            point_m: q,
            normal: [n[0] / len, n[1] / len],
        })
    };
    let mut table = Vec::with_capacity(ARC_TABLE_SAMPLES + 1);
    let mut length = 0.0;
    let mut previous = at(0.0)?.point_m;
    table.push(0.0);
    for j in 1..=ARC_TABLE_SAMPLES {
        let q = at(j as f64 / ARC_TABLE_SAMPLES as f64)?.point_m;
        length += (q[0] - previous[0]).hypot(q[1] - previous[1]);
        table.push(length);
        previous = q;
    }
    let n = ((length / spacing_m).round() as usize).max(3);
    let mut points = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let s = length * k as f64 / n as f64;
        while j + 1 < ARC_TABLE_SAMPLES && table[j + 1] <= s {
            j += 1;
        }
        let span = table[j + 1] - table[j];
        let u = if span > 0.0 {
            (s - table[j]) / span
        } else {
            0.0
        };
        points.push(at((j as f64 + u) / ARC_TABLE_SAMPLES as f64)?);
    }
    Ok(points)
}

/// The CSV text of a flank's points in `units` with `decimals` decimals (module docs).
pub fn cmm_csv(points: &[CmmPoint], units: DrawingUnits, decimals: u32) -> String {
    let u = units.name();
    let k = units.per_metre();
    let mut out = format!("point,x_{u},y_{u},z_{u},i,j,k\n");
    for (index, p) in points.iter().enumerate() {
        let cells = [
            p.point_m[0] * k,
            p.point_m[1] * k,
            0.0,
            p.normal[0],
            p.normal[1],
            0.0,
        ]
        .map(|v| fixed(v, decimals));
        out.push_str(&format!("{},{}\n", index + 1, cells.join(",")));
    }
    out
}
