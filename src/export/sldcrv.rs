//! SolidWorks curve files (`.sldcrv`, read by Insert > Curve > Curve Through XYZ Points and by the API's
//! `IModelDoc2::InsertCurveFile`): plain text, one point per line, its X, Y and Z separated by spaces,
//! in the units of the document that opens it (no header, no comments, no units in the file: the file
//! name says them). Each of a leg's three curves (inner flank, outer flank, pitch curve) gets its own
//! file: the exact points at the design's samples, in the cam's frame of the drawing, z = 0, with the
//! fixed precision of the CSV points ([`super::DrawingUnits::point_decimals`]). A closed sampling's
//! repeated last point (t = 1, the first point again) is left out: tick "Closed curve" in the dialog.
//! Lines end in CR LF, as files written by SolidWorks on Windows do. Format: `docs/export.md`.

use super::profile::Curve;
use super::DrawingUnits;
use crate::core::tolerance;
use crate::core::units::decimal::fixed;
use crate::stages::cam::CamLeg;

/// The file text of one curve of one leg's cam.
pub fn sldcrv_text(cam: &CamLeg, curve: Curve, units: DrawingUnits) -> String {
    let k = units.per_metre();
    let d = units.point_decimals() as u32;
    let mut out = String::new();
    for p in distinct_points(cam) {
        let [x, y] = curve.point_of(p);
        let cells = [x * k, y * k, 0.0].map(|v| fixed(v, d));
        out.push_str(&cells.join(" "));
        out.push_str("\r\n");
    }
    out
}

/// The cam's points without a closed sampling's repeat of the first at t = 1.
pub fn distinct_points(cam: &CamLeg) -> &[crate::stages::cam::CamPoint] {
    let n = cam.points.len();
    match (cam.points.first(), cam.points.last()) {
        (Some(a), Some(b))
            if n > 1
                && (b.stride_fraction - a.stride_fraction - 1.0).abs()
                    < tolerance::STRIDE_FRACTION =>
        {
            &cam.points[..n - 1]
        }
        _ => &cam.points,
    }
}
