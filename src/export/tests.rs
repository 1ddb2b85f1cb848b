//! Accuracy and reproducibility of the drawings of the reference design's cams.
//!
//! The chains are re-measured here independently of the fitter: every exported piece against the exact
//! flank (20 000 points of the exact curve to the chain, and 200 points of every piece to the exact
//! curve), the tangent jump at every joint, and the drawn direction of rotation against the synthesis.

use super::biarc::Segment;
use super::drawing::{Entity, Layer};
use super::*;
use crate::core::legs::Leg;
use crate::core::scalar::V2;
use crate::design::{load_design, Design, DesignSource};
use crate::stages::cam::{run_cam_stage, CamSettings, CamStage};
use crate::stages::trajectory::{hip_trajectories, HipTrajectories};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// The built-in reference design, its trajectories and cams, made once for every export test.
pub(super) fn reference() -> &'static (Design, HipTrajectories, CamStage) {
    static R: OnceLock<(Design, HipTrajectories, CamStage)> = OnceLock::new();
    R.get_or_init(|| {
        let design = load_design(&DesignSource::builtin(), &[]).unwrap();
        let traj = hip_trajectories(&design).unwrap();
        let stage = run_cam_stage(&CamSettings::from_design(&design), &traj, &Leg::BOTH).unwrap();
        (design, traj, stage)
    })
}

/// Check results in which every cam of `stage` passed every check and its strength was evaluated (with
/// no shaft sizes, so the bore is not checked): drawings without a mark.
pub(super) fn all_passed(stage: &CamStage) -> DrawingChecks {
    DrawingChecks {
        cams: stage
            .legs
            .iter()
            .map(|c| marks::CamChecks {
                joint: c.joint,
                leg: c.leg,
                failed: Vec::new(),
                not_evaluated: Vec::new(),
                shaft: None,
            })
            .collect(),
    }
}

fn sheet(leg: Leg, options: &ExportOptions) -> CamSheet {
    let (design, traj, stage) = reference();
    cam_drawing(
        design,
        &stage.settings,
        traj.leg(leg),
        stage.leg(leg).unwrap(),
        options,
    )
    .unwrap()
}

/// The groove contours as drawn (drawing units): inner flank first, then outer.
fn groove(sheet: &CamSheet) -> Vec<Vec<Segment>> {
    sheet
        .drawing
        .on(Layer::Groove)
        .filter_map(|e| match e {
            Entity::Contour(s) => Some(s.clone()),
            _ => None,
        })
        .collect()
}

/// Half-width of the search window along the exact polygon (1 % of its edges; a chain piece is far
/// shorter).
const WINDOW: usize = 200;

fn distance_to_chain(chain: &[Segment], p: V2) -> f64 {
    chain
        .iter()
        .map(|s| s.distance_to(p))
        .fold(f64::INFINITY, f64::min)
}

/// Every point of the exact flanks lies within the chordal tolerance of the drawn arcs and lines, and
/// every point of the drawn arcs and lines within the tolerance of the exact flank; consecutive pieces are
/// tangent within 1e-6 rad, the last to the first included.
#[test]
fn exported_flanks_are_within_the_chordal_tolerance_and_tangent_continuous() {
    let options = ExportOptions::default();
    let (_, traj, stage) = reference();
    for leg in Leg::BOTH {
        let s = sheet(leg, &options);
        let chains = groove(&s);
        assert_eq!(chains.len(), 2);
        let k = options.units.per_metre();
        let tol = options.chordal_tolerance_m * k;
        for (chain, curve) in chains.iter().zip([Curve::InnerFlank, Curve::OuterFlank]) {
            let n = 20_000;
            let exact: Vec<V2> = (0..n)
                .map(|i| {
                    curve
                        .exact(&stage.settings, traj.leg(leg), i as f64 / n as f64)
                        .unwrap()
                        .0
                        * k
                })
                .collect();
            let to_chain = exact
                .iter()
                .map(|p| distance_to_chain(chain, *p))
                .fold(0.0, f64::max);
            // Chain to curve: the exact curve as a 20 000-gon is within 1e-9 mm of the curve here. Both run
            // the same way round, so each chain point's nearest edge is searched near the previous one's.
            let edge = |i: usize| Segment::Line {
                a: exact[i % n],
                b: exact[(i + 1) % n],
            };
            let mut at = (0..n)
                .min_by(|&i, &j| {
                    edge(i)
                        .distance_to(chain[0].start())
                        .total_cmp(&edge(j).distance_to(chain[0].start()))
                })
                .unwrap();
            let mut to_curve: f64 = 0.0;
            for p in chain
                .iter()
                .flat_map(|seg| (0..=200).map(move |j| seg.point(j as f64 / 200.0)))
            {
                let (best, d) = (at + n - WINDOW..=at + n + WINDOW)
                    .map(|i| (i % n, edge(i).distance_to(p)))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .unwrap();
                at = best;
                to_curve = to_curve.max(d);
            }
            assert!(
                to_chain <= tol,
                "{leg:?} {curve:?}: curve to chain {to_chain} > {tol}"
            );
            assert!(
                to_curve <= tol,
                "{leg:?} {curve:?}: chain to curve {to_curve} > {tol}"
            );
            let joint = biarc::max_joint_angle_rad(chain);
            println!("{leg:?} {curve:?}: {} pieces, curve to chain {to_chain:.3e} mm, chain to curve {to_curve:.3e} mm, tangent jump {joint:.1e} rad", chain.len());
            assert!(joint < 1e-6, "{leg:?} {curve:?}: tangent jump {joint} rad");
            for (i, seg) in chain.iter().enumerate() {
                let next = chain[(i + 1) % chain.len()];
                assert!((seg.end() - next.start()).norm() < 1e-9, "gap at joint {i}");
            }
        }
    }
}

/// The arrow's sense is the synthesis': the roller's polar angle in the cam frame grows with t
/// (phi = theta2 + 2 pi t), so the cam turns the other way, clockwise, as the cam report says.
#[test]
fn drawn_direction_of_rotation_matches_the_synthesis() {
    let (_, _, stage) = reference();
    for leg in Leg::BOTH {
        let cam = stage.leg(leg).unwrap();
        let angles: Vec<f64> = cam
            .points
            .iter()
            .map(|p| p.pitch_m[1].atan2(p.pitch_m[0]))
            .collect();
        let turn: f64 = angles
            .windows(2)
            .map(|w| {
                (w[1] - w[0] + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI
            })
            .sum();
        assert!(
            turn > 0.0,
            "roller runs counter-clockwise round the cam frame"
        );
        let s = sheet(leg, &ExportOptions::default());
        let arrows: Vec<f64> = s
            .drawing
            .on(Layer::Annotation)
            .filter_map(|e| match e {
                Entity::Arc(Segment::Arc { sweep_rad, .. }) => Some(*sweep_rad),
                _ => None,
            })
            .collect();
        assert_eq!(arrows.len(), 1);
        assert!(arrows[0] < 0.0, "arrow must run clockwise");
        assert_eq!(s.rotation_sign, -1.0);
        let report = stage.report("x");
        assert!(report
            .legs
            .iter()
            .all(|l| l.rotation.starts_with("clockwise")));
        let texts: Vec<&str> = s
            .drawing
            .on(Layer::Annotation)
            .filter_map(|e| match e {
                Entity::Text { text, .. } => Some(text.as_str()),
                _ => None,
            })
            .collect();
        assert!(texts.contains(&"CAM TURNS CLOCKWISE"), "{texts:?}");
    }
}

/// Same input, same bytes (no dates, no random GUIDs); DXF, SVG and CSV for both legs.
#[test]
fn identical_input_gives_identical_files() {
    let (design, traj, stage) = reference();
    let checks = all_passed(stage);
    let a = export_files(design, traj, stage, &checks, &ExportOptions::default()).unwrap();
    let b = export_files(design, traj, stage, &checks, &ExportOptions::default()).unwrap();
    let names: Vec<&str> = a.iter().map(|f| f.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "hip_cam_right_mm.dxf",
            "hip_cam_right_mm.svg",
            "hip_cam_right_mm_points.csv",
            "hip_cam_left_mm.dxf",
            "hip_cam_left_mm.svg",
            "hip_cam_left_mm_points.csv"
        ]
    );
    assert_eq!(a, b);
    let dxf = String::from_utf8_lossy(&a[0].1);
    assert!(dxf.contains("AC1015"), "R2000");
}

/// The crate's own reader finds what was written: units, every entity on its layer.
#[test]
fn dxf_reads_back_with_units_and_entities() {
    let (design, _, _) = reference();
    for (units, code) in [
        (DrawingUnits::Mm, dxf::enums::Units::Millimeters),
        (DrawingUnits::In, dxf::enums::Units::Inches),
    ] {
        for form in [ContourForm::Arcs, ContourForm::Polyline] {
            let options = ExportOptions {
                units,
                contour: form,
                ..Default::default()
            };
            let s = sheet(Leg::Right, &options);
            let bytes = dxf_bytes(&s.drawing, form, &design.content_hash, Leg::Right).unwrap();
            let back = dxf::Drawing::load(&mut bytes.as_slice()).unwrap();
            assert_eq!(back.header.default_drawing_units, code);
            let mut counts: std::collections::BTreeMap<String, usize> = Default::default();
            for e in back.entities() {
                *counts.entry(e.common.layer.clone()).or_default() += 1;
            }
            let expected = dxf_entity_counts(&s.drawing, form);
            for (layer, types) in &expected {
                assert_eq!(
                    counts.get(layer).copied().unwrap_or(0),
                    types.values().sum::<usize>(),
                    "{layer}"
                );
            }
        }
    }
}

/// The reference design's drawing of `leg` with the default options, and its DXF bytes.
fn default_dxf(leg: Leg) -> (CamSheet, Vec<u8>) {
    let (design, _, _) = reference();
    let options = ExportOptions::default();
    let s = sheet(leg, &options);
    let bytes = dxf_bytes(&s.drawing, options.contour, &design.content_hash, leg).unwrap();
    (s, bytes)
}

/// The limits are the sheet: LibreCAD printed the mm drawing on the crate's default 12 x 9 mm page.
#[test]
fn dxf_limits_are_the_sheet() {
    let (s, bytes) = default_dxf(Leg::Left);
    let h = dxf::Drawing::load(&mut bytes.as_slice()).unwrap().header;
    let [lo, hi] = s.drawing.extents(&Layer::ALL).unwrap();
    let near = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
    assert!(near(h.minimum_drawing_limits.x, lo[0]) && near(h.minimum_drawing_limits.y, lo[1]));
    assert!(near(h.maximum_drawing_limits.x, hi[0]) && near(h.maximum_drawing_limits.y, hi[1]));
    assert!(near(h.maximum_drawing_extents.x, hi[0]));
    let page = h.paperspace_maximum_drawing_limits;
    assert!(near(page.x, hi[0] - lo[0]) && near(page.y, hi[1] - lo[1]));
    assert!(
        page.x > 100.0 && page.y > 100.0,
        "a cam sheet in mm: {page:?}"
    );
}

/// Annotation was ACI 5, dark blue, nearly invisible on a CAD program's black background.
#[test]
fn annotation_colour_reads_on_dark_and_light_backgrounds() {
    let aci = Layer::Annotation.style().aci;
    assert_ne!(aci, 5);
    let (_, bytes) = default_dxf(Leg::Right);
    let back = dxf::Drawing::load(&mut bytes.as_slice()).unwrap();
    let layer = back.layers().find(|l| l.name == "ANNOTATION").unwrap();
    assert_eq!(layer.color.index(), Some(aci));
}

/// Every table record (APPID, LAYER, LTYPE, ...) is owned by its table (the crate wrote none).
#[test]
fn dxf_table_records_are_owned_by_their_table() {
    let (_, bytes) = default_dxf(Leg::Right);
    let text = String::from_utf8(bytes).unwrap();
    let lines: Vec<&str> = text.split("\r\n").map(str::trim).collect();
    let pairs: Vec<(&str, &str)> = lines.chunks_exact(2).map(|c| (c[0], c[1])).collect();
    let (mut table, mut records) = (None, 0);
    for (i, &(code, value)) in pairs.iter().enumerate() {
        match (code, value) {
            ("0", "TABLE") => table = Some(pairs[i + 2].1),
            ("0", "ENDTAB") => table = None,
            ("0", kind) if table.is_some() => {
                records += 1;
                assert_eq!(pairs[i + 1].0, "5", "{kind}");
                assert_eq!(
                    pairs[i + 2],
                    ("330", table.unwrap()),
                    "{kind} {}",
                    pairs[i + 1].1
                );
            }
            _ => {}
        }
    }
    assert!(records >= 20, "{records} table records");
}

/// The inch drawing is the millimetre drawing divided by 25.4, entity for entity.
#[test]
fn inch_drawing_is_the_mm_drawing_scaled() {
    let mm = sheet(Leg::Left, &ExportOptions::default());
    let inch = sheet(
        Leg::Left,
        &ExportOptions {
            units: DrawingUnits::In,
            ..Default::default()
        },
    );
    let outline = |s: &CamSheet| {
        s.drawing.on(Layer::Outline).find_map(|e| match e {
            Entity::Circle { radius, .. } => Some(*radius),
            _ => None,
        })
    };
    let (a, b) = (outline(&mm).unwrap(), outline(&inch).unwrap());
    assert!((a / 25.4 - b).abs() < 1e-12);
    assert_eq!(groove(&mm)[0].len(), groove(&inch)[0].len());
}

/// CSV: units in the header; values to their stated precision (no `-86.39999999999999`); one row per
/// design sample.
#[test]
fn csv_round_trips() {
    let (_, _, stage) = reference();
    let cam = stage.leg(Leg::Right).unwrap();
    let text = points_csv(cam, DrawingUnits::Mm);
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(
        header,
        [
            "cam_angle_deg",
            "pitch_x_mm",
            "pitch_y_mm",
            "inner_flank_x_mm",
            "inner_flank_y_mm",
            "outer_flank_x_mm",
            "outer_flank_y_mm"
        ]
    );
    let rows: Vec<Vec<f64>> = r
        .records()
        .map(|rec| rec.unwrap().iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), stage.settings.samples);
    for (row, p) in rows.iter().zip(&cam.points) {
        assert!((row[0] - p.cam_angle_rad.to_degrees()).abs() <= 0.5e-6);
        assert!((row[1] - p.pitch_m[0] * 1e3).abs() <= 0.5e-6);
        assert!((row[6] - p.outer_flank_m[1] * 1e3).abs() <= 0.5e-6);
    }
    for line in text.lines().skip(1) {
        for (i, cell) in line.split(',').enumerate() {
            let decimals = cell.split_once('.').map_or(0, |(_, d)| d.len());
            assert_eq!(decimals, 6, "column {i}: {cell}");
        }
    }
}

/// A bore that leaves no wall inside the base circle is refused, naming the sizes.
#[test]
fn oversized_bore_is_refused() {
    let (design, traj, stage) = reference();
    let options = ExportOptions {
        bore_diameter_m: 0.05,
        keyway: KeyStandard::Din6885,
        ..Default::default()
    };
    let e = export_files(design, traj, stage, &all_passed(stage), &options).unwrap_err();
    assert!(matches!(e, ExportError::BoreTooLarge { .. }), "{e}");
    let bad = ExportOptions {
        chordal_tolerance_m: f64::NAN,
        ..Default::default()
    };
    assert!(matches!(
        bad.validate(),
        Err(ExportError::Option {
            field: "chordal_tolerance_m",
            ..
        })
    ));
}

/// Issue 11 item 12: each drawing marks its own leg's heel strike. The data leg (the study's left) strikes
/// at t = 0; the right leg 26/51 of a stride later (the study's 25-of-51 shift), so its mark is that
/// fraction of a revolution from the t = 0 line, which it keeps as the keyway's timing line.
#[test]
fn each_cam_drawing_marks_its_own_legs_heel_strike() {
    let (_, traj, stage) = reference();
    let texts = |s: &CamSheet| -> Vec<(String, f64)> {
        s.drawing
            .on(Layer::Annotation)
            .filter_map(|e| match e {
                Entity::Text {
                    text, rotation_rad, ..
                } => Some((text.clone(), *rotation_rad)),
                _ => None,
            })
            .collect()
    };
    let same_line = |a: f64, b: f64| (a - b).rem_euclid(PI).min(PI - (a - b).rem_euclid(PI)) < 1e-9;
    let phi0 = stage.settings.linkage.theta2_rad;
    for leg in Leg::BOTH {
        let s = sheet(leg, &ExportOptions::default());
        let marks: Vec<(String, f64)> = texts(&s)
            .into_iter()
            .filter(|(t, _)| t.ends_with("HEEL STRIKE"))
            .collect();
        assert_eq!(marks.len(), 1, "{leg:?}: {marks:?}");
        let own = traj.leg(leg).heel_strike_fraction;
        let phi = crate::stages::cam::point_at(&stage.settings, traj.leg(leg), own)
            .unwrap()
            .cam_angle_rad;
        assert!(same_line(marks[0].1, phi), "{leg:?}: {marks:?} vs {phi}");
        if leg == traj.data_leg {
            assert_eq!(marks[0].0, "t = 0  HEEL STRIKE");
        } else {
            assert!((own - 26.0 / 51.0).abs() < 1e-12);
            assert_eq!(marks[0].0, "t = 0.510  HEEL STRIKE");
            let turned = (phi - phi0).abs().rem_euclid(2.0 * PI);
            assert!((turned - 2.0 * PI * own).abs() < 1e-9, "{phi} {phi0}");
            assert!(texts(&s)
                .iter()
                .any(|(t, r)| t == "t = 0" && same_line(*r, phi0)));
        }
    }
    assert_eq!(traj.data_leg, Leg::Left);
}

/// Issue 25 item 2: a cam that fails a check is drawn with a "NOT FOR MANUFACTURE" note on the NOTES
/// layer naming the failed checks with value and limit, in the DXF (read back by the `dxf` crate) and in
/// red in the SVG; a passing cam's files have neither the note nor the layer.
#[test]
fn a_failing_cam_is_drawn_with_the_not_for_manufacture_note() {
    let (design, traj, stage) = reference();
    let passed = all_passed(stage);
    let mut failing = passed.clone();
    let angle = crate::core::check::Check::at_most(
        "pressure_angle",
        34.85f64.to_radians(),
        30f64.to_radians(),
        "rad",
    );
    failing.cams[0].failed.push(angle);
    let marked_leg = failing.cams[0].leg;
    let options = ExportOptions::default();
    let plain = export_cams(design, traj, stage, &passed, &options).unwrap();
    let marked = export_cams(design, traj, stage, &failing, &options).unwrap();
    assert!(plain.legs.iter().all(|l| l.verdict.passes()));
    for ((name, a), (_, b)) in plain.files.iter().zip(&marked.files) {
        let is_marked_leg = name.contains(marked_leg.name());
        let text = String::from_utf8_lossy(b);
        let mark = "NOT FOR MANUFACTURE: FAILS 1 CHECK";
        let line = "pressure_angle: 34.85 deg, above the limit 30.00 deg";
        assert!(
            !String::from_utf8_lossy(a).contains("NOT FOR MANUFACTURE"),
            "{name}"
        );
        if name.ends_with(".csv") || !is_marked_leg {
            assert_eq!(a, b, "{name}: unchanged");
            continue;
        }
        assert!(text.contains(mark) && text.contains(line), "{name}");
        if name.ends_with(".svg") {
            let at = text.find(mark).unwrap();
            let group = text[..at].rfind("<g ").unwrap();
            assert!(text[group..at].contains("id=\"NOTES\""), "{name}");
            assert!(text[group..at].contains("fill=\"#d00000\""), "red: {name}");
        }
        if name.ends_with(".dxf") {
            let d = dxf::Drawing::load(&mut b.as_slice()).unwrap();
            assert!(d.layers().any(|l| l.name == "NOTES"));
            let notes: Vec<(String, f64)> = d
                .entities()
                .filter(|e| e.common.layer == "NOTES")
                .filter_map(|e| match &e.specific {
                    dxf::entities::EntityType::Text(t) => Some((t.value.clone(), t.text_height)),
                    _ => None,
                })
                .collect();
            assert_eq!(notes.len(), 2, "{notes:?}");
            assert_eq!(notes[0].0, mark);
            assert!((notes[0].1 - 7.0).abs() < 1e-9, "twice the title's height");
            assert_eq!(notes[1].0, line);
            let plain = dxf::Drawing::load(&mut a.as_slice()).unwrap();
            assert!(plain.layers().all(|l| l.name != "NOTES"));
        }
    }
}
