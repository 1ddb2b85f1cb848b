//! The chord DXF: the cam drawing with its groove flanks and pitch curve as closed LWPOLYLINEs of
//! straight chords ([`super::chords`]) within a chord tolerance, for CAM software that mishandles arcs.
//! Everything else is the drawing of [`super::sheet`] (the keyed bore, also an LWPOLYLINE, keeps its
//! arcs as bulges); the title block's fit line names the chords and their tolerance.

use super::chords::{chord_closed, ChordPolyline};
use super::drawing::{Drawing, Entity, Layer};
use super::profile::Curve;
use super::sheet::{tolerance_text, CamSheet};
use super::{DrawingUnits, ExportError};
use crate::core::scalar::V2;
use crate::stages::cam::CamSettings;
use crate::stages::trajectory::LegTrajectory;

/// The chords of one curve of a leg's cam, metres.
#[derive(Debug, Clone)]
pub struct ChordCurve {
    /// Which curve.
    pub curve: Curve,
    /// The polyline.
    pub polyline: ChordPolyline,
}

/// The chords of every curve of a leg's cam (in [`Curve::ALL`]'s order) within `tolerance_m`.
pub fn chord_curves(
    settings: &CamSettings,
    traj: &LegTrajectory,
    tolerance_m: f64,
) -> Result<Vec<ChordCurve>, ExportError> {
    Curve::ALL
        .iter()
        .map(|&curve| {
            let point = |t: f64| curve.exact(settings, traj, t).map(|(p, _)| p);
            let polyline =
                chord_closed(&point, tolerance_m).map_err(|failure| ExportError::Fit {
                    leg: traj.leg,
                    curve: curve.name(),
                    failure,
                })?;
            Ok(ChordCurve { curve, polyline })
        })
        .collect()
}

/// The sheet's drawing with the groove and pitch contours replaced by the chords.
pub fn chord_drawing(
    sheet: &CamSheet,
    chords: &[ChordCurve],
    tolerance_m: f64,
    units: DrawingUnits,
) -> Drawing {
    let k = units.per_metre();
    let mut replacements = chords.iter();
    let count = |c: Curve| {
        chords
            .iter()
            .find(|x| x.curve == c)
            .map_or(0, |x| x.polyline.vertices.len())
    };
    let fit_line = format!(
        "FLANKS: {} + {} CHORDS (LWPOLYLINE) WITHIN {} {} OF THE EXACT CURVES",
        count(Curve::InnerFlank),
        count(Curve::OuterFlank),
        tolerance_text(tolerance_m, units),
        units.name().to_uppercase()
    );
    let mut d = Drawing::new(units);
    for (layer, entity) in &sheet.drawing.entities {
        let e = match entity {
            Entity::Contour(_) if matches!(layer, Layer::Groove | Layer::Pitch) => {
                match replacements.next() {
                    Some(c) => {
                        Entity::Contour(c.polyline.segments().iter().map(|s| s.scaled(k)).collect())
                    }
                    None => entity.clone(),
                }
            }
            Entity::Text {
                at,
                height,
                rotation_rad,
                text,
            } if text.starts_with("FLANKS: ") => Entity::Text {
                at: *at,
                height: *height,
                rotation_rad: *rotation_rad,
                text: fit_line.clone(),
            },
            other => other.clone(),
        };
        d.entities.push((*layer, e));
    }
    d
}

/// Distance of `p` from the closed polyline through `vertices` (the tests measure chords with it).
pub fn distance_to_polyline(vertices: &[V2], p: V2) -> f64 {
    let n = vertices.len();
    (0..n)
        .map(|i| {
            super::biarc::Segment::Line {
                a: vertices[i],
                b: vertices[(i + 1) % n],
            }
            .distance_to(p)
        })
        .fold(f64::INFINITY, f64::min)
}
