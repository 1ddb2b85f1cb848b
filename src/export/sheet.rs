//! The layout of one leg's cam drawing: machined contours, construction geometry, marks, dimensions and
//! the title block, placed relative to the heel-strike direction phi0 = theta2 so that the layout turns
//! with the cam.
//!
//! The direction of rotation is taken from the synthesis, not assumed: in the cam's frame the roller
//! centre runs round the pitch curve as t grows; the curve's signed (shoelace) area is positive when it
//! runs counter-clockwise, and the cam then turns clockwise relative to the ground (brief section 3: the
//! roller's polar angle in the cam frame is phi = theta2 + 2 pi t while the cam turns the other way).

use super::biarc::Segment;
use super::drawing::{text_width, Drawing, Entity, Layer};
use super::keyway::{keyway_for_bore, KeyStandard, Keyway};
use super::profile::{fit_curve, Curve, FittedCurve};
use super::{DrawingUnits, ExportError, ExportOptions};
use crate::core::scalar::V2;
use crate::design::Design;
use crate::stages::cam::{point_at, CamLeg, CamPoint, CamSettings};
use crate::stages::trajectory::LegTrajectory;
use std::f64::consts::{PI, TAU};

/// Lengths of the layout, metres (ISO 128 / ISO 3098 practice for a 1:1 part drawing).
mod size {
    /// Title and heading text height (ISO 3098: 3.5 mm).
    pub const TITLE_TEXT_M: f64 = 3.5e-3;
    /// Body and dimension text height (ISO 3098: 2.5 mm).
    pub const TEXT_M: f64 = 2.5e-3;
    /// Line pitch of the title block, in text heights.
    pub const LINE_PITCH: f64 = 1.7;
    /// Arrowhead length (ISO 129: about 3 mm) and half width.
    pub const ARROW_LENGTH_M: f64 = 3.0e-3;
    /// Arrowhead half width (a 1:3 head).
    pub const ARROW_HALF_WIDTH_M: f64 = 0.5e-3;
    /// Centre lines and marks run this far beyond the cam's outer circle.
    pub const OVERSHOOT_M: f64 = 6.0e-3;
    /// The heel-strike mark runs this far beyond the cam's outer circle.
    pub const MARK_OVERSHOOT_M: f64 = 12.0e-3;
    /// Gap between a line's end and its text.
    pub const TEXT_GAP_M: f64 = 1.5e-3;
    /// The rotation arrow runs at this distance outside the outer circle.
    pub const ROTATION_ARROW_GAP_M: f64 = 4.0e-3;
    /// Gap between the drawing and the title block.
    pub const TITLE_GAP_M: f64 = 12.0e-3;
}

/// Where things sit, as angles from the heel-strike direction phi0, rad.
mod place {
    use std::f64::consts::PI;
    /// The rotation arrow runs between these two angles.
    pub const ROTATION_ARROW_FROM: f64 = 150.0 * PI / 180.0;
    /// End of the rotation arrow (its sense comes from the synthesis).
    pub const ROTATION_ARROW_TO: f64 = 110.0 * PI / 180.0;
    /// Direction of the outer-radius dimension.
    pub const OUTER_RADIUS_DIM: f64 = 210.0 * PI / 180.0;
    /// Direction of the bore's diameter dimension.
    pub const BORE_DIM: f64 = 135.0 * PI / 180.0;
}

/// One leg's drawing and what went into it.
#[derive(Debug, Clone)]
pub struct CamSheet {
    /// The drawing, in drawing units.
    pub drawing: Drawing,
    /// The fitted curves (metres): inner flank, outer flank, pitch curve.
    pub curves: Vec<FittedCurve>,
    /// The keyway drawn, if any.
    pub keyway: Option<Keyway>,
    /// -1 when the cam turns clockwise in the drawing, +1 counter-clockwise (from the synthesis).
    pub rotation_sign: f64,
    /// Title (part, leg, design), for the SVG's title element.
    pub title: String,
}

/// Unit vector at angle a.
fn dir(a: f64) -> V2 {
    V2::new(a.cos(), a.sin())
}

/// Rotation by 90 degrees counter-clockwise.
fn perp(v: V2) -> V2 {
    V2::new(-v[1], v[0])
}

/// Signed area of a closed polygon (shoelace), positive when counter-clockwise.
pub fn signed_area(points: &[[f64; 2]]) -> f64 {
    let n = points.len();
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
}

/// A number with the drawing's decimals.
fn num(value_m: f64, units: DrawingUnits) -> String {
    format!("{:.*}", units.decimals(), value_m * units.per_metre())
}

/// Draws one leg's cam.
pub fn cam_drawing(
    design: &Design,
    settings: &CamSettings,
    traj: &LegTrajectory,
    cam: &CamLeg,
    options: &ExportOptions,
) -> Result<CamSheet, ExportError> {
    let units = options.units;
    let leg = cam.leg;
    // The keyway's line (the shaft's key at heel strike points along the guide); the t = 0 line is
    // `phase` ahead of it on a knee cam ([`CamSettings::zero_mark_cam_angle_rad`]), on it for a hip cam.
    let phi0 = settings.linkage.theta2_rad;
    let phi_t0 = settings.zero_mark_cam_angle_rad();
    let r_out = cam.cam_outer_radius_m;
    let mut d = Drawing::new(units);

    // Machined contours and the construction curve.
    let mut curves = Vec::new();
    for curve in Curve::ALL {
        let fit = fit_curve(settings, traj, curve, options.chordal_tolerance_m)?;
        let layer = if curve == Curve::Pitch {
            Layer::Pitch
        } else {
            Layer::Groove
        };
        d.add_si(layer, Entity::Contour(fit.segments.clone()));
        curves.push(fit);
    }
    d.add_si(
        Layer::Outline,
        Entity::Circle {
            center: V2::zeros(),
            radius: r_out,
        },
    );
    let keyway = bore(&mut d, cam, options, phi0)?;

    // Centre lines through the cam centre.
    let reach = r_out + size::OVERSHOOT_M;
    for a in [0.0, PI / 2.0] {
        d.add_si(
            Layer::Center,
            Entity::Line {
                a: -dir(a) * reach,
                b: dir(a) * reach,
            },
        );
    }

    // Timing and heel-strike marks: the follower guide's direction at t = 0 (the keyway's line) and at this
    // leg's own heel strike, each with the roller's place across the groove. The data leg's heel strike is
    // t = 0: one mark.
    let own = cam.heel_strike_fraction;
    let at_heel_strike = point_at(settings, traj, own)
        .ok()
        .or_else(|| cam.heel_strike_point().cloned());
    let mut marks: Vec<(f64, Option<CamPoint>, String)> = Vec::new();
    if own == 0.0 {
        marks.push((
            phi_t0,
            cam.points.first().cloned(),
            "t = 0  HEEL STRIKE".into(),
        ));
    } else {
        marks.push((phi_t0, cam.points.first().cloned(), "t = 0".into()));
        let phi = at_heel_strike.as_ref().map_or(phi_t0, |p| p.cam_angle_rad);
        marks.push((phi, at_heel_strike, format!("t = {own:.3}  HEEL STRIKE")));
    }
    let mark_end = r_out + size::MARK_OVERSHOOT_M;
    for (phi, point, label) in &marks {
        let u = dir(*phi);
        d.add_si(
            Layer::Annotation,
            Entity::Line {
                a: u * cam.groove_outer_radius_m,
                b: u * mark_end,
            },
        );
        radial_text(
            &mut d,
            Layer::Annotation,
            *phi,
            mark_end + size::TEXT_GAP_M,
            label,
            size::TEXT_M,
        );
        if let Some(p) = point {
            d.add_si(
                Layer::Annotation,
                Entity::Line {
                    a: V2::from(p.inner_flank_m),
                    b: V2::from(p.outer_flank_m),
                },
            );
        }
    }

    // Direction of rotation, from the synthesis: the roller runs round the pitch curve one way in the cam
    // frame, the cam turns the other way.
    let pitch: Vec<[f64; 2]> = cam.points.iter().map(|p| p.pitch_m).collect();
    let rotation_sign = -signed_area(&pitch).signum();
    let ra = r_out + size::ROTATION_ARROW_GAP_M;
    let (from, to) = (
        phi0 + place::ROTATION_ARROW_FROM,
        phi0 + place::ROTATION_ARROW_TO,
    );
    let (start, end) = if rotation_sign < 0.0 {
        (from.max(to), from.min(to))
    } else {
        (from.min(to), from.max(to))
    };
    let shaft = Segment::Arc {
        center: V2::zeros(),
        radius: ra,
        start_rad: start,
        sweep_rad: end - start,
    };
    d.add_si(Layer::Annotation, Entity::Arc(shaft));
    arrowhead(&mut d, Layer::Annotation, shaft.end(), shaft.tangent(1.0));
    let turns = if rotation_sign < 0.0 {
        "CLOCKWISE"
    } else {
        "COUNTER-CLOCKWISE"
    };
    radial_text(
        &mut d,
        Layer::Annotation,
        0.5 * (start + end),
        ra + size::TEXT_GAP_M,
        &format!("CAM TURNS {turns}"),
        size::TEXT_M,
    );

    // Dimensions: outer radius and bore diameter, as lines, arrowheads and text.
    let a = phi0 + place::OUTER_RADIUS_DIM;
    d.add_si(
        Layer::Dimension,
        Entity::Line {
            a: V2::zeros(),
            b: dir(a) * r_out,
        },
    );
    arrowhead(&mut d, Layer::Dimension, dir(a) * r_out, dir(a));
    radial_text(
        &mut d,
        Layer::Dimension,
        a,
        r_out + size::TEXT_GAP_M,
        &format!("R{}", num(r_out, units)),
        size::TEXT_M,
    );
    let rb = 0.5 * options.bore_diameter_m;
    let b = phi0 + place::BORE_DIM;
    d.add_si(
        Layer::Dimension,
        Entity::Line {
            a: -dir(b) * rb,
            b: dir(b) * rb,
        },
    );
    arrowhead(&mut d, Layer::Dimension, dir(b) * rb, dir(b));
    arrowhead(&mut d, Layer::Dimension, -dir(b) * rb, -dir(b));
    radial_text(
        &mut d,
        Layer::Dimension,
        b,
        rb + size::TEXT_GAP_M,
        &format!("Ø{}", num(options.bore_diameter_m, units)),
        size::TEXT_M,
    );

    let title = format!(
        "{} {} cam, {} leg",
        design.name,
        settings.joint.name(),
        leg.name()
    );
    title_block(
        &mut d, design, settings, cam, options, keyway, &curves, turns,
    );
    Ok(CamSheet {
        drawing: d,
        curves,
        keyway,
        rotation_sign,
        title,
    })
}

/// The bore with its keyway on the heel-strike line (so the key also times the cam), or a plain bore
/// with a timing notch mark.
fn bore(
    d: &mut Drawing,
    cam: &CamLeg,
    options: &ExportOptions,
    phi0: f64,
) -> Result<Option<Keyway>, ExportError> {
    let rb = 0.5 * options.bore_diameter_m;
    let keyway = match options.keyway {
        KeyStandard::None => None,
        standard => Some(keyway_for_bore(standard, options.bore_diameter_m).ok_or(
            ExportError::NoKey {
                standard,
                units: options.units,
                bore_diameter_m: options.bore_diameter_m,
            },
        )?),
    };
    let top = keyway.map_or(rb, |k| k.top_from_center_m);
    if top >= cam.base_circle_radius_m {
        return Err(ExportError::BoreTooLarge {
            leg: cam.leg,
            units: options.units,
            bore_diameter_m: options.bore_diameter_m,
            keyway_top_m: top,
            base_circle_radius_m: cam.base_circle_radius_m,
        });
    }
    let (u, n) = (dir(phi0), perp(dir(phi0)));
    match keyway {
        Some(k) => {
            let hw = 0.5 * k.width_m;
            let wall = (rb * rb - hw * hw).sqrt();
            let delta = hw.atan2(wall);
            let (a1, a2) = (u * wall + n * hw, u * wall - n * hw);
            let (b1, b2) = (u * top + n * hw, u * top - n * hw);
            let arc = Segment::Arc {
                center: V2::zeros(),
                radius: rb,
                start_rad: phi0 + delta,
                sweep_rad: TAU - 2.0 * delta,
            };
            let contour = vec![
                arc,
                Segment::Line { a: a2, b: b2 },
                Segment::Line { a: b2, b: b1 },
                Segment::Line { a: b1, b: a1 },
            ];
            d.add_si(Layer::Bore, Entity::Contour(contour));
        }
        None => {
            d.add_si(
                Layer::Bore,
                Entity::Circle {
                    center: V2::zeros(),
                    radius: rb,
                },
            );
            d.add_si(
                Layer::Annotation,
                Entity::Line {
                    a: u * (rb - size::ARROW_LENGTH_M),
                    b: u * (rb + size::ARROW_LENGTH_M),
                },
            );
        }
    }
    Ok(keyway)
}

/// A filled arrowhead with its tip at `tip`, pointing along the unit vector `towards`.
fn arrowhead(d: &mut Drawing, layer: Layer, tip: V2, towards: V2) {
    let back = tip - towards * size::ARROW_LENGTH_M;
    let side = perp(towards) * size::ARROW_HALF_WIDTH_M;
    d.add_si(layer, Entity::Triangle([tip, back + side, back - side]));
}

/// Text along the ray at angle `a`, starting `r_m` from the centre and reading outwards, turned half a
/// revolution where it would otherwise read upside down.
fn radial_text(d: &mut Drawing, layer: Layer, a: f64, r_m: f64, text: &str, height: f64) {
    let u = dir(a);
    let w = text_width(text, height);
    let (at, rotation_rad) = if u[0] < -f64::EPSILON {
        (u * (r_m + w) + perp(u) * (0.5 * height), a + PI)
    } else {
        (u * r_m - perp(u) * (0.5 * height), a)
    };
    d.add_si(
        layer,
        Entity::Text {
            at,
            height,
            rotation_rad: rotation_rad.rem_euclid(TAU),
            text: text.to_string(),
        },
    );
}

/// The title block under the drawing: part, leg, design, hash, units, scale, rotation, roller, bore,
/// keyway, fit. No dates: the same design gives the same file.
#[allow(clippy::too_many_arguments)]
fn title_block(
    d: &mut Drawing,
    design: &Design,
    settings: &CamSettings,
    cam: &CamLeg,
    options: &ExportOptions,
    keyway: Option<Keyway>,
    curves: &[FittedCurve],
    turns: &str,
) {
    let units = options.units;
    let u = units.name();
    let k = units.per_metre();
    let Some([lo, _]) = d.extents(&Layer::ALL) else {
        return;
    };
    let x = lo[0] / k;
    let mut y = lo[1] / k - size::TITLE_GAP_M;
    let flank = |c: Curve| {
        curves
            .iter()
            .find(|f| f.curve == c)
            .map_or(0, |f| f.segments.len())
    };
    let line = if settings.cam_phase_rad == 0.0 {
        "ON THE t = 0 LINE".to_string()
    } else {
        format!(
            "{:.2} DEG BEHIND THE t = 0 LINE (DRIVE PHASE)",
            settings.cam_phase_rad.to_degrees()
        )
    };
    let key = match keyway {
        Some(kw) => format!(
            "KEYWAY FOR {} KEY, {}: WIDTH {}, TOP {} FROM CENTRE, {line}",
            kw.key,
            standard_name(kw.standard),
            num(kw.width_m, units),
            num(kw.top_from_center_m, units)
        ),
        None => format!("NO KEYWAY: TIMING MARK {line}"),
    };
    let lines = [
        (
            size::TITLE_TEXT_M,
            format!(
                "{} CAM - {} LEG",
                settings.joint.name().to_uppercase(),
                cam.leg.name().to_uppercase()
            ),
        ),
        (
            size::TEXT_M,
            format!(
                "DESIGN {}   DESIGN HASH {}",
                design.name, design.content_hash
            ),
        ),
        (
            size::TEXT_M,
            format!(
                "UNITS: {}   SCALE 1:1   VIEW AS SYNTHESIZED, NOT MIRRORED",
                u.to_uppercase()
            ),
        ),
        (
            size::TEXT_M,
            format!(
                "CAM TURNS {turns}, ONE REVOLUTION PER STRIDE; t = 0 AT CAM ANGLE {:.2} DEG; {} HEEL STRIKE AT t = {:.3}",
                settings.zero_mark_cam_angle_rad().to_degrees(),
                cam.leg.name().to_uppercase(),
                cam.heel_strike_fraction
            ),
        ),
        (
            size::TEXT_M,
            format!(
                "GROOVE FOR ROLLER Ø{}: FLANKS = PITCH CURVE OFFSET BY THE ROLLER RADIUS",
                num(2.0 * settings.roller_radius_m, units)
            ),
        ),
        (
            size::TEXT_M,
            format!(
                "OUTER RADIUS R{}   BORE Ø{}",
                num(cam.cam_outer_radius_m, units),
                num(options.bore_diameter_m, units)
            ),
        ),
        (size::TEXT_M, key),
        (
            size::TEXT_M,
            format!(
                "FLANKS: {} + {} ARCS AND LINES WITHIN {} {} OF THE EXACT CURVES",
                flank(Curve::InnerFlank),
                flank(Curve::OuterFlank),
                tolerance_text(options.chordal_tolerance_m, units),
                u.to_uppercase()
            ),
        ),
        (
            size::TEXT_M,
            format!("MADE BY GAITCAM {}", env!("CARGO_PKG_VERSION")),
        ),
    ];
    for (h, text) in lines {
        y -= size::LINE_PITCH * h;
        d.add_si(
            Layer::Annotation,
            Entity::Text {
                at: V2::new(x, y),
                height: h,
                rotation_rad: 0.0,
                text,
            },
        );
    }
}

/// The chordal tolerance in drawing units with enough digits to show it (0.01 mm, 0.0004 in).
pub(super) fn tolerance_text(tol_m: f64, units: DrawingUnits) -> String {
    let v = tol_m * units.per_metre();
    let s = format!("{v:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The standard's name for the title block.
fn standard_name(s: KeyStandard) -> &'static str {
    match s {
        KeyStandard::AnsiB17_1 => "ANSI B17.1",
        KeyStandard::Din6885 => "DIN 6885-1",
        KeyStandard::None => "NONE",
    }
}
