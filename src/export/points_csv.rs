//! One leg's cam as CSV points at the design's samples: cam angle, pitch point, inner and outer flank
//! point, in the drawing's units (named in the header). Numbers have a fixed precision
//! ([`DrawingUnits::point_decimals`]: 6 decimals in mm, 7 in inches, 1 nm or 2.5 nm; the cam angle
//! 6 decimals of a degree), far below any machining or inspection resolution.

use super::DrawingUnits;
use crate::stages::cam::CamLeg;

/// Decimals of the cam angle in degrees.
pub const ANGLE_DECIMALS: usize = 6;

/// The CSV text of one leg's points.
pub fn points_csv(cam: &CamLeg, units: DrawingUnits) -> String {
    let u = units.name();
    let k = units.per_metre();
    let decimals = units.point_decimals();
    let mut w = csv::Writer::from_writer(Vec::new());
    let header = [
        "cam_angle_deg".to_string(),
        format!("pitch_x_{u}"),
        format!("pitch_y_{u}"),
        format!("inner_flank_x_{u}"),
        format!("inner_flank_y_{u}"),
        format!("outer_flank_x_{u}"),
        format!("outer_flank_y_{u}"),
    ];
    let _ = w.write_record(&header);
    for p in &cam.points {
        let row = [
            p.cam_angle_rad.to_degrees(),
            p.pitch_m[0] * k,
            p.pitch_m[1] * k,
            p.inner_flank_m[0] * k,
            p.inner_flank_m[1] * k,
            p.outer_flank_m[0] * k,
            p.outer_flank_m[1] * k,
        ];
        let _ = w.write_record(
            row.iter()
                .enumerate()
                .map(|(i, v)| format!("{v:.*}", if i == 0 { ANGLE_DECIMALS } else { decimals })),
        );
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}
