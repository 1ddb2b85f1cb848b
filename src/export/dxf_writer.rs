//! The drawing as DXF, release R2000 (AC1015), with the `dxf` crate.
//!
//! Why R2000: it is the oldest release that has `$INSUNITS` (so CAD/CAM software opens the file at true
//! scale instead of guessing), LWPOLYLINE and true-colour/lineweight-free layers, and it is the release
//! every reader still opens (AutoCAD, DraftSight, LibreCAD, QCAD, FreeCAD, Fusion, SolidWorks, Inkscape,
//! ezdxf, most CAM packages). The crate's default, R12, has no units header and fails ezdxf's strict
//! reader (`docs/export.md`).
//!
//! Reproducibility: the crate stamps the creation and update dates with the clock and the two GUIDs with
//! random numbers. Both are replaced: dates by the DXF epoch (no date), GUIDs by a SHA-256 of the design's
//! content hash, leg and units. The date fields can only be set through the crate's own reader (their
//! types belong to a crate gaitcam does not depend on), so a header with these values is parsed.

use super::biarc::Segment;
use super::drawing::{Drawing, Entity, Layer, LinePattern};
use super::{ContourForm, DrawingUnits, ExportError};
use crate::core::legs::Leg;
use crate::core::scalar::V2;
use dxf::entities::{self as de, EntityType};
use dxf::enums::{AcadVersion, Units};
use dxf::tables::{Layer as DxfLayer, LineType};
use dxf::{Color, Point};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;

/// A closed contour in LWPOLYLINE form: flag bit 1 = closed.
const LWPOLYLINE_CLOSED: i32 = 1;

/// Line patterns, metres: (name, description, dash/gap lengths; gaps negative). ISO 128-20 type 02
/// (dashed, 12 mm dash, 3 mm gap scaled down to 6/2 for a part drawing) and type 04 (long dash, dot).
const DASHED: (&str, &str, [f64; 2]) = ("DASHED", "Dashed __ __ __", [6.0e-3, -2.0e-3]);
const CENTER: (&str, &str, [f64; 4]) = (
    "CENTER",
    "Center ____ _ ____ _",
    [12.0e-3, -2.0e-3, 2.0e-3, -2.0e-3],
);

/// The DXF file of a drawing.
pub fn dxf_bytes(
    drawing: &Drawing,
    form: ContourForm,
    content_hash: &str,
    leg: Leg,
) -> Result<Vec<u8>, ExportError> {
    let err = |e: dxf::DxfError| ExportError::Dxf {
        leg,
        reason: e.to_string(),
    };
    let mut d = dxf::Drawing::new();
    fix_header(&mut d, content_hash, leg, drawing.units).map_err(err)?;
    d.header.version = AcadVersion::R2000;
    d.header.default_drawing_units = match drawing.units {
        DrawingUnits::Mm => Units::Millimeters,
        DrawingUnits::In => Units::Inches,
    };
    d.header.drawing_units = match drawing.units {
        DrawingUnits::Mm => dxf::enums::DrawingUnits::Metric,
        DrawingUnits::In => dxf::enums::DrawingUnits::English,
    };
    if let Some([lo, hi]) = drawing.extents(&Layer::ALL) {
        d.header.minimum_drawing_extents = Point::new(lo[0], lo[1], 0.0);
        d.header.maximum_drawing_extents = Point::new(hi[0], hi[1], 0.0);
        // The limits are the sheet: the drawing's extents in model space, a page of its size in paper
        // space (the crate's default, 12 x 9 units, made LibreCAD print the mm drawing on a 12 x 9 mm
        // page).
        d.header.minimum_drawing_limits = Point::new(lo[0], lo[1], 0.0);
        d.header.maximum_drawing_limits = Point::new(hi[0], hi[1], 0.0);
        d.header.paperspace_minimum_drawing_limits = Point::origin();
        d.header.paperspace_maximum_drawing_limits = Point::new(hi[0] - lo[0], hi[1] - lo[1], 0.0);
    }
    let k = drawing.units.per_metre();
    d.add_line_type(line_type(DASHED.0, DASHED.1, &DASHED.2, k));
    d.add_line_type(line_type(CENTER.0, CENTER.1, &CENTER.2, k));
    for layer in Layer::ALL {
        if !layer.always_listed() && drawing.on(layer).next().is_none() {
            continue;
        }
        let style = layer.style();
        d.add_layer(DxfLayer {
            name: layer.name().to_string(),
            color: Color::from_index(style.aci),
            line_type_name: match style.pattern {
                LinePattern::Continuous => "CONTINUOUS",
                LinePattern::Dashed => DASHED.0,
                LinePattern::Center => CENTER.0,
            }
            .to_string(),
            ..Default::default()
        });
    }
    let model_space = complete_structure(&mut d);
    for (layer, entity) in &drawing.entities {
        for specific in dxf_entities(entity, form) {
            let mut e = de::Entity::new(specific);
            e.common.layer = layer.name().to_string();
            e.common.__owner_handle = model_space;
            d.add_entity(e);
        }
    }
    let mut bytes = Vec::new();
    d.save(&mut bytes).map_err(err)?;
    finish(&bytes).ok_or_else(|| ExportError::Dxf {
        leg,
        reason: "unexpected DXF text from the dxf crate".into(),
    })
}

/// Mends four defects of the crate's R2000 output that ezdxf's recovering reader reports and AutoCAD-based
/// readers may reject: TABLE heads without handle and owner, table records (APPID, LAYER, ...) without
/// their table as owner, ENDBLK sharing its BLOCK's handle, and the root dictionary without its owner (0). New handles continue from $HANDSEED, which is then moved on. Works on
/// the code/value line pairs; everything else passes through unchanged.
fn finish(bytes: &[u8]) -> Option<Vec<u8>> {
    let text = std::str::from_utf8(bytes).ok()?;
    let lines: Vec<&str> = text.split("\r\n").collect();
    let pairs: Vec<(String, String)> = lines
        .chunks_exact(2)
        .map(|c| (c[0].trim().to_string(), c[1].to_string()))
        .collect();
    let seed_at = pairs
        .iter()
        .position(|p| p.0 == "9" && p.1 == "$HANDSEED")?
        + 1;
    let mut next = u64::from_str_radix(&pairs.get(seed_at)?.1, 16).ok()?;
    let mut fresh = || {
        let h = format!("{next:X}");
        next += 1;
        h
    };
    let mut out: Vec<(String, String)> = Vec::with_capacity(pairs.len() + 64);
    let mut in_objects = false;
    let mut root_done = false;
    // The handle of the TABLE being copied: the owner of its records (APPID, LAYER, LTYPE, ...), which
    // the crate writes without one.
    let mut table: Option<String> = None;
    let mut i = 0;
    while i < pairs.len() {
        let (code, value) = pairs[i].clone();
        out.push((code.clone(), value.clone()));
        match (code.as_str(), value.as_str()) {
            ("0", "TABLE") if pairs.get(i + 1).is_some_and(|p| p.0 == "2") => {
                out.push(pairs[i + 1].clone());
                let handle = fresh();
                out.push(("5".into(), handle.clone()));
                out.push(("330".into(), "0".into()));
                table = Some(handle);
                i += 1;
            }
            ("0", "ENDTAB") => table = None,
            ("0", _)
                if table.is_some()
                    && pairs.get(i + 1).is_some_and(|p| p.0 == "5")
                    && pairs.get(i + 2).is_none_or(|p| p.0 != "330") =>
            {
                out.push(pairs[i + 1].clone());
                out.push(("330".into(), table.clone().unwrap_or_default()));
                i += 1;
            }
            ("0", "ENDBLK") if pairs.get(i + 1).is_some_and(|p| p.0 == "5") => {
                out.push(("5".into(), fresh()));
                i += 1;
            }
            ("2", "OBJECTS") => in_objects = true,
            ("0", "DICTIONARY")
                if in_objects && !root_done && pairs.get(i + 1).is_some_and(|p| p.0 == "5") =>
            {
                out.push(pairs[i + 1].clone());
                out.push(("330".into(), "0".into()));
                root_done = true;
                i += 1;
            }
            _ => {}
        }
        i += 1;
    }
    let seed = format!("{next:X}");
    let mut s = String::with_capacity(text.len() + 1024);
    for (k, (code, value)) in out.iter().enumerate() {
        let value = if k == seed_at {
            seed.as_str()
        } else {
            value.as_str()
        };
        s.push_str(&format!("{code:>3}\r\n{value}\r\n"));
    }
    Some(s.into_bytes())
}

/// How many DXF entities of each type each layer gets: what a reader must find in the file.
pub fn dxf_entity_counts(
    drawing: &Drawing,
    form: ContourForm,
) -> BTreeMap<String, BTreeMap<String, usize>> {
    let mut out: BTreeMap<String, BTreeMap<String, usize>> = BTreeMap::new();
    for (layer, entity) in &drawing.entities {
        for e in dxf_entities(entity, form) {
            let name = match e {
                EntityType::Line(_) => "LINE",
                EntityType::Arc(_) => "ARC",
                EntityType::Circle(_) => "CIRCLE",
                EntityType::LwPolyline(_) => "LWPOLYLINE",
                EntityType::Solid(_) => "SOLID",
                EntityType::Text(_) => "TEXT",
                _ => "OTHER",
            };
            *out.entry(layer.name().to_string())
                .or_default()
                .entry(name.to_string())
                .or_default() += 1;
        }
    }
    out
}

/// A line type with its dashes scaled to drawing units (`k` per metre).
fn line_type(name: &str, description: &str, pattern_m: &[f64], k: f64) -> LineType {
    let lengths: Vec<f64> = pattern_m.iter().map(|x| x * k).collect();
    LineType {
        name: name.to_string(),
        description: description.to_string(),
        alignment_code: i32::from(b'A'),
        element_count: lengths.len() as i32,
        total_pattern_length: lengths.iter().map(|x| x.abs()).sum(),
        complex_line_type_element_types: vec![0; lengths.len()],
        dash_dot_space_lengths: lengths,
        ..Default::default()
    }
}

/// What an R2000 reader expects beyond the crate's defaults (ezdxf, "Minimal DXF content"): the
/// *Model_Space and *Paper_Space blocks owned by their block records, and the root dictionary with its
/// ACAD_GROUP entry. Returns the handle of the model space block record, the owner of every entity.
fn complete_structure(d: &mut dxf::Drawing) -> dxf::Handle {
    let records: Vec<(String, dxf::Handle)> = d
        .block_records()
        .map(|r| (r.name.to_uppercase(), r.handle))
        .collect();
    let record = |name: &str| {
        records
            .iter()
            .find(|r| r.0 == name)
            .map_or(dxf::Handle::empty(), |r| r.1)
    };
    let (model, paper) = (record("*MODEL_SPACE"), record("*PAPER_SPACE"));
    for (name, owner) in [("*Model_Space", model), ("*Paper_Space", paper)] {
        d.add_block(dxf::Block {
            name: name.to_string(),
            layer: "0".to_string(),
            __owner_handle: owner,
            ..Default::default()
        });
    }
    // The crate adds a block record for every block it is given: keep the first of each name.
    let mut seen = Vec::new();
    let mut i = 0;
    while i < d.block_records().count() {
        let name = d
            .block_records()
            .nth(i)
            .map(|r| r.name.to_uppercase())
            .unwrap_or_default();
        if seen.contains(&name) {
            d.remove_block_record(i);
        } else {
            seen.push(name);
            i += 1;
        }
    }
    let root = d
        .add_object(dxf::objects::Object::new(
            dxf::objects::ObjectType::Dictionary(Default::default()),
        ))
        .common
        .handle;
    let mut group =
        dxf::objects::Object::new(dxf::objects::ObjectType::Dictionary(Default::default()));
    group.common.__owner_handle = root;
    let group = d.add_object(group).common.handle;
    if let Some(dxf::objects::ObjectType::Dictionary(dict)) =
        d.objects_mut().next().map(|o| &mut o.specific)
    {
        dict.value_handles.insert("ACAD_GROUP".to_string(), group);
    }
    model
}

/// Dates and GUIDs that do not change from run to run.
fn fix_header(
    d: &mut dxf::Drawing,
    content_hash: &str,
    leg: Leg,
    units: DrawingUnits,
) -> Result<(), dxf::DxfError> {
    let guid = |what: &str| {
        let h = Sha256::digest(
            format!(
                "gaitcam {what} {content_hash} {} {}",
                leg.name(),
                units.name()
            )
            .as_bytes(),
        );
        let x: String = h.iter().take(16).map(|b| format!("{b:02X}")).collect();
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &x[0..8],
            &x[8..12],
            &x[12..16],
            &x[16..20],
            &x[20..32]
        )
    };
    let text = format!(
        "  0\nSECTION\n  2\nHEADER\n  9\n$TDCREATE\n 40\n0.0\n  9\n$TDUCREATE\n 40\n0.0\n  9\n$TDUPDATE\n 40\n0.0\n  9\n$TDUUPDATE\n 40\n0.0\n  9\n$FINGERPRINTGUID\n  2\n{}\n  9\n$VERSIONGUID\n  2\n{}\n  0\nENDSEC\n  0\nEOF\n",
        guid("fingerprint"),
        guid("version")
    );
    let fixed = dxf::Drawing::load(&mut text.as_bytes())?;
    d.header.creation_date = fixed.header.creation_date;
    d.header.creation_date_universal = fixed.header.creation_date_universal;
    d.header.update_date = fixed.header.update_date;
    d.header.update_date_universal = fixed.header.update_date_universal;
    d.header.fingerprint_guid = fixed.header.fingerprint_guid;
    d.header.version_guid = fixed.header.version_guid;
    Ok(())
}

fn point(v: V2) -> Point {
    Point::new(v[0], v[1], 0.0)
}

/// Degrees in [0, 360).
fn deg(a_rad: f64) -> f64 {
    a_rad.to_degrees().rem_euclid(360.0)
}

/// One segment as a LINE or ARC (DXF arcs run counter-clockwise from start to end angle).
fn segment_entity(s: &Segment) -> EntityType {
    match *s {
        Segment::Line { a, b } => EntityType::Line(de::Line::new(point(a), point(b))),
        Segment::Arc {
            center,
            radius,
            start_rad,
            sweep_rad,
        } => {
            let (from, to) = if sweep_rad >= 0.0 {
                (start_rad, start_rad + sweep_rad)
            } else {
                (start_rad + sweep_rad, start_rad)
            };
            EntityType::Arc(de::Arc::new(point(center), radius, deg(from), deg(to)))
        }
    }
}

/// The DXF entities of one drawing entity.
fn dxf_entities(e: &Entity, form: ContourForm) -> Vec<EntityType> {
    match e {
        Entity::Line { a, b } => vec![EntityType::Line(de::Line::new(point(*a), point(*b)))],
        Entity::Arc(s) => vec![segment_entity(s)],
        Entity::Circle { center, radius } => {
            vec![EntityType::Circle(de::Circle::new(point(*center), *radius))]
        }
        Entity::Contour(segs) => match form {
            ContourForm::Arcs => segs.iter().map(segment_entity).collect(),
            ContourForm::Polyline => {
                let vertices = segs
                    .iter()
                    .map(|s| {
                        let p = s.start();
                        // Bulge = tan(sweep / 4), positive counter-clockwise.
                        let bulge = match *s {
                            Segment::Arc { sweep_rad, .. } => (0.25 * sweep_rad).tan(),
                            Segment::Line { .. } => 0.0,
                        };
                        dxf::LwPolylineVertex {
                            x: p[0],
                            y: p[1],
                            bulge,
                            ..Default::default()
                        }
                    })
                    .collect();
                vec![EntityType::LwPolyline(de::LwPolyline {
                    flags: LWPOLYLINE_CLOSED,
                    vertices,
                    ..Default::default()
                })]
            }
        },
        Entity::Triangle([a, b, c]) => vec![EntityType::Solid(de::Solid::new(
            point(*a),
            point(*b),
            point(*c),
            point(*c),
        ))],
        Entity::Text {
            at,
            height,
            rotation_rad,
            text,
        } => {
            let mut t = de::Text {
                location: point(*at),
                text_height: *height,
                value: text.replace('Ø', "%%c"),
                ..Default::default()
            };
            t.rotation = deg(*rotation_rad);
            vec![EntityType::Text(t)]
        }
    }
}
