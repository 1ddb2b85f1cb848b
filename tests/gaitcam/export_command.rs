//! `gaitcam export`: the drawings of the reference design's cams, checked by other programs.
//!
//! - DXF: `tests/interop/check_dxf.py` (ezdxf) loads and audits every file, checks units, layers, entity
//!   counts (against the library's own count of what it wrote), closed groove contours and extents.
//! - SVG: rendered by `rsvg-convert` (librsvg, the renderer of GNOME, ImageMagick and Wikipedia) to a
//!   PNG, which must have the drawing's true size and show the cam's outer circle where it should be.
//! - CSV: read back, same numbers, units in the header.
//!
//! When the environment variable CI is set, a missing python3/ezdxf or rsvg-convert fails the test;
//! otherwise that part is skipped with a note.

use crate::common::*;
use gaitcam::core::legs::Leg;
use gaitcam::design::{load_design, DesignSource};
use gaitcam::export::drawing::{Entity, Layer};
use gaitcam::export::{
    dxf_entity_counts, file_stem, marked_cam_drawing, ContourForm, DrawingChecks, DrawingUnits,
    ExportOptions, KeyStandard,
};
use gaitcam::stages::analysis::Analysis;
use gaitcam::stages::cam::{run_cam_stage, CamSettings};
use gaitcam::stages::trajectory::hip_trajectories;
use std::path::Path;
use std::process::Command;

const DESIGN: &str = "designs/thesis_foot_release.toml";

/// A design whose cams pass every check their drawings answer for: the reference design with the
/// optimizer's link lengths (`gaitcam optimize designs/reference_exact.toml`), a 16 mm roller and a light
/// stated load case that the roller, its contact and a 14 mm shaft carry.
const PASSING: (&str, &[&str]) = (
    "designs/reference_exact.toml",
    &[
        "load-case.use=override",
        "load-case.follower-force-peak=\"800 N\"",
        "load-case.hip-moment-peak=\"8 N*m\"",
        "load-case.hip-power-peak=\"20 W\"",
        "hip-cam.roller-diameter=\"16 mm\"",
        "hip-cam.r1=\"7.5375 in\"",
        "hip-cam.r3=\"5.92 in\"",
        "hip-cam.r4=\"2.0842 in\"",
        "hip-cam.first-guess-r2=\"60.1 mm\"",
        "hip-cam.first-guess-theta3=\"-70 deg\"",
    ],
);

/// What the DXF files must contain, per file name, as the checker reads it: the drawings as `gaitcam
/// export` makes them (the bore from the shaft check, the NOT FOR MANUFACTURE note of the design's
/// failed checks, whose texts the checker reads on the NOTES layer).
fn expectations(units: DrawingUnits, form: ContourForm) -> serde_json::Value {
    let design = load_design(&DesignSource::from_path(&repo().join(DESIGN)).unwrap(), &[]).unwrap();
    let analysis = Analysis::full(&design).unwrap();
    let traj = &analysis.trajectories;
    let stage = analysis.feasible_cams().unwrap();
    let bore = gaitcam::stages::drive::bore_diameter_m(&design, analysis.drive.as_ref().unwrap());
    let options = ExportOptions {
        units,
        contour: form,
        bore_diameter_m: bore,
        keyway: KeyStandard::for_bore(bore),
        ..Default::default()
    };
    let checks = DrawingChecks::of(&analysis);
    let mut files = serde_json::Map::new();
    for cam in &stage.legs {
        let (sheet, verdict) = marked_cam_drawing(
            &design,
            &stage.settings,
            traj.leg(cam.leg),
            cam,
            &checks,
            &options,
        )
        .unwrap();
        assert!(!verdict.passes(), "the design fails its pressure angle");
        files.insert(
            format!("{}.dxf", file_stem(cam.leg, units)),
            serde_json::json!({
                "layers": dxf_entity_counts(&sheet.drawing, form),
                "outer_radius": cam.cam_outer_radius_m * units.per_metre(),
                "design_hash": design.content_hash,
                "chordal_tolerance": options.chordal_tolerance_m * units.per_metre(),
                "notes": note_texts(&sheet.drawing),
            }),
        );
    }
    serde_json::Value::Object(files)
}

/// The texts on a drawing's NOTES layer, in order.
fn note_texts(d: &gaitcam::export::drawing::Drawing) -> Vec<String> {
    d.on(Layer::Notes)
        .filter_map(|e| match e {
            Entity::Text { text, .. } => Some(text.clone()),
            _ => None,
        })
        .collect()
}

fn export(out: &Path, extra: &[&str]) -> Run {
    let mut args = vec!["export", DESIGN, "--out", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    gaitcam(&args)
}

#[test]
fn export_writes_both_legs_refuses_to_overwrite_and_repeats_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cams");
    let r = export(&out, &[]);
    // The thesis cams fail their checks: drawn, marked NOT FOR MANUFACTURE, exit 1.
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert_eq!(
        drawing_names(&out),
        [
            "hip_cam_left_mm.dxf",
            "hip_cam_left_mm.svg",
            "hip_cam_left_mm_points.csv",
            "hip_cam_right_mm.dxf",
            "hip_cam_right_mm.svg",
            "hip_cam_right_mm_points.csv"
        ]
    );
    assert!(r.stdout.contains("right leg inner flank:"), "{}", r.stdout);
    let before: Vec<Vec<u8>> = files_in(&out)
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();

    // An earlier export is not replaced without --force, and nothing is touched.
    let again = export(&out, &[]);
    assert_eq!(again.code, 2, "{}", again.stdout);
    assert!(
        again.stderr.contains("exists; --force replaces it"),
        "{}",
        again.stderr
    );
    let forced = export(&out, &["--force"]);
    assert_eq!(forced.code, 1, "{}", forced.stderr);
    let after: Vec<Vec<u8>> = files_in(&out)
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    assert_eq!(before, after, "identical input gives byte-identical files");
    assert_eq!(drawing_names(&out).len(), 6, "no temporary files left");

    // Only the formats asked for.
    let only = dir.path().join("only");
    let r = export(&only, &["--format", "dxf", "--units", "in"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert_eq!(drawing_names(&only).len(), 2);
    assert!(only.join("hip_cam_left_in.dxf").is_file());

    // Bad options are bad input.
    let bad = export(&dir.path().join("bad"), &["--tolerance", "0.01"]);
    assert_eq!(bad.code, 2);
    assert!(bad.stderr.contains("--tolerance"), "{}", bad.stderr);
}

#[test]
fn dxf_files_pass_the_ezdxf_checker() {
    let python_ok = Command::new("python3")
        .args(["-c", "import ezdxf"])
        .output()
        .is_ok_and(|o| o.status.success());
    let dir = tempfile::tempdir().unwrap();
    let mut expect = serde_json::Map::new();
    let mut dirs = Vec::new();
    for (units, form, flags) in [
        (DrawingUnits::Mm, ContourForm::Arcs, vec!["--units", "mm"]),
        (
            DrawingUnits::In,
            ContourForm::Polyline,
            vec!["--units", "in", "--contour", "polyline"],
        ),
    ] {
        let out = dir.path().join(units.name());
        let mut args = vec!["--format", "dxf,csv"];
        args.extend(flags);
        let r = export(&out, &args);
        assert_eq!(r.code, 1, "drawn, marked: {}", r.stderr);
        if let serde_json::Value::Object(m) = expectations(units, form) {
            expect.extend(m);
        }
        dirs.push(out);
    }
    if !python_ok {
        missing("python3 with ezdxf (`python3 -m pip install ezdxf`)");
    }
    let expect_path = dir.path().join("expect.json");
    std::fs::write(&expect_path, serde_json::to_string_pretty(&expect).unwrap()).unwrap();
    let out = Command::new("python3")
        .arg(repo().join("tests/interop/check_dxf.py"))
        .arg("--expect")
        .arg(&expect_path)
        .args(&dirs)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}");
    assert!(
        out.status.success(),
        "ezdxf checker failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("4 of 4 DXF files pass"), "{stdout}");
}

/// The viewBox of an SVG: x, y, width, height (drawing units), and its width attribute (number, unit).
fn svg_box(svg: &str) -> ([f64; 4], f64, String) {
    let attr = |name: &str| {
        let start = svg.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        svg[start..].split('"').next().unwrap().to_string()
    };
    let vb: Vec<f64> = attr("viewBox")
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect();
    let width = attr("width");
    let unit = width
        .trim_start_matches(|c: char| c.is_ascii_digit() || c == '.')
        .to_string();
    let number: f64 = width.trim_end_matches(unit.as_str()).parse().unwrap();
    ([vb[0], vb[1], vb[2], vb[3]], number, unit)
}

#[test]
fn svg_files_render_at_true_scale_with_the_cam_in_place() {
    let have_rsvg = Command::new("rsvg-convert")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cams");
    let r = export(&out, &["--format", "svg,csv"]);
    assert_eq!(r.code, 1, "drawn, marked: {}", r.stderr);
    let design = load_design(&DesignSource::from_path(&repo().join(DESIGN)).unwrap(), &[]).unwrap();
    let traj = hip_trajectories(&design).unwrap();
    let stage = run_cam_stage(&CamSettings::from_design(&design), &traj, &Leg::BOTH).unwrap();

    for cam in &stage.legs {
        // CSV: the synthesis's numbers to the stated 6 decimals in mm, units in the header.
        let csv_path = out.join(format!(
            "{}_points.csv",
            file_stem(cam.leg, DrawingUnits::Mm)
        ));
        let mut reader = csv::Reader::from_path(&csv_path).unwrap();
        assert_eq!(reader.headers().unwrap().get(1), Some("pitch_x_mm"));
        let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
        assert_eq!(rows.len(), cam.points.len());
        for (row, p) in rows.iter().zip(&cam.points) {
            let x: f64 = row[3].parse().unwrap();
            assert!((x - p.inner_flank_m[0] * 1e3).abs() <= 0.5e-6, "{x}");
        }

        let svg_path = out.join(format!("{}.svg", file_stem(cam.leg, DrawingUnits::Mm)));
        let svg = std::fs::read_to_string(&svg_path).unwrap();
        for layer in [
            "CAM-GROOVE",
            "CAM-OUTLINE",
            "CAM-BORE",
            "PITCH",
            "CENTER",
            "ANNOTATION",
            "DIMENSION",
        ] {
            assert!(
                svg.contains(&format!("id=\"{layer}\"")),
                "layer group {layer} missing"
            );
        }
        let (vb, width, unit) = svg_box(&svg);
        assert_eq!(unit, "mm");
        assert!(
            (width - vb[2]).abs() < 1e-9,
            "one user unit is one millimetre"
        );
        if !have_rsvg {
            missing("rsvg-convert (Debian package librsvg2-bin)");
        }
        // 10 px per mm.
        let dpi = 254.0;
        let png = dir.path().join(format!("{}.png", cam.leg.name()));
        let r = Command::new("rsvg-convert")
            .args(["-d", "254", "-p", "254", "-b", "white", "-o"])
            .arg(&png)
            .arg(&svg_path)
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let decoder =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&png).unwrap()));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        let px_per_mm = dpi / 25.4;
        assert!(
            (f64::from(info.width) - vb[2] * px_per_mm).abs() <= 1.0,
            "true scale: {} px for {} mm",
            info.width,
            vb[2]
        );
        let channels = info.line_size / info.width as usize;
        let dark = |x: i64, y: i64| {
            if x < 0 || y < 0 || x >= i64::from(info.width) || y >= i64::from(info.height) {
                return false;
            }
            let i = y as usize * info.line_size + x as usize * channels;
            buf[i..i + 3].iter().any(|&c| c < 128)
        };
        // The cam centre (drawing origin) in pixels, and its outer circle all round.
        let (cx, cy) = (-vb[0] * px_per_mm, -vb[1] * px_per_mm);
        let r_px = cam.cam_outer_radius_m * 1e3 * px_per_mm;
        let mut hits = 0;
        for k in 0..360 {
            let a = (k as f64).to_radians();
            let hit = (-3..=3).any(|dr| {
                let rr = r_px + f64::from(dr);
                dark(
                    (cx + rr * a.cos()).round() as i64,
                    (cy - rr * a.sin()).round() as i64,
                )
            });
            hits += usize::from(hit);
        }
        assert!(
            hits >= 355,
            "{} leg: outer circle found at {hits} of 360 angles",
            cam.leg.name()
        );
        // Both flanks cross every ray between the base circle and the groove's outer radius.
        let (r0, r1) = (
            cam.base_circle_radius_m * 1e3 * px_per_mm - 3.0,
            cam.groove_outer_radius_m * 1e3 * px_per_mm + 3.0,
        );
        for k in 0..36 {
            // Off the centre lines (0, 90, 180, 270 deg), which run along such a ray.
            let a = (5.0 + 10.0 * k as f64).to_radians();
            let crossings = (r0 as i64..=r1 as i64)
                .map(|rr| {
                    dark(
                        (cx + rr as f64 * a.cos()).round() as i64,
                        (cy - rr as f64 * a.sin()).round() as i64,
                    )
                })
                .collect::<Vec<_>>()
                .windows(2)
                .filter(|w| !w[0] && w[1])
                .count();
            assert!(
                crossings >= 2,
                "{} leg: only {crossings} dark runs on the ray at {} deg",
                cam.leg.name(),
                5 + 10 * k
            );
        }
        // Not mirrored: the heel-strike mark runs out along phi0 = theta2, and the rotation arrow sits
        // 130 deg counter-clockwise from it (docs/export.md), not at either mirror image.
        let phi0 = stage.settings.linkage.theta2_rad;
        let at = |a: f64, r_mm: f64| {
            let rr = (cam.cam_outer_radius_m * 1e3 + r_mm) * px_per_mm;
            (-2..=2).any(|d| {
                let rr = rr + f64::from(d);
                dark(
                    (cx + rr * a.cos()).round() as i64,
                    (cy - rr * a.sin()).round() as i64,
                )
            })
        };
        assert!(at(phi0, 9.0), "heel-strike mark missing at phi0");
        let arrow = phi0 + 130f64.to_radians();
        assert!(at(arrow, 4.0), "rotation arrow missing");
        assert!(
            !at(-arrow, 4.0) && !at(std::f64::consts::PI - arrow, 4.0),
            "drawing looks mirrored"
        );
    }
}

#[test]
fn run_includes_the_drawings() {
    let dir = tempfile::tempdir().unwrap();
    let r = gaitcam(&[
        "run",
        DESIGN,
        "--out",
        dir.path().to_str().unwrap(),
        "--quiet",
    ]);
    assert!(r.code <= 1, "{}", r.stderr);
    for leg in Leg::BOTH {
        let stem = file_stem(leg, DrawingUnits::Mm);
        for ext in [".dxf", ".svg", "_points.csv"] {
            let f = dir.path().join("drawings").join(format!("{stem}{ext}"));
            assert!(f.is_file(), "{} missing; stdout: {}", f.display(), r.stdout);
        }
    }
    assert!(r.stdout.contains("cam drawings: 6 files"), "{}", r.stdout);
}

/// Issue 11 item 14: the bore is a preferred metric size with a metric key; an inch bore gets an inch key.
#[test]
fn a_metric_bore_from_the_preferred_sizes_gets_a_metric_keyway() {
    let dir = tempfile::tempdir().unwrap();
    let keyway_line = |args: &[&str], name: &str| {
        let out = dir.path().join(name);
        let mut all = vec!["export", "--format", "svg", "--out", out.to_str().unwrap()];
        all.extend_from_slice(args);
        let r = gaitcam(&all);
        // The reference cams fail their follower check: drawn, marked, exit 1.
        assert_eq!(r.code, 1, "{}", r.stderr);
        let svg = std::fs::read_to_string(out.join("hip_cam_left_mm.svg")).unwrap();
        (
            r.stderr,
            svg.lines()
                .find(|l| l.contains("KEYWAY FOR"))
                .unwrap_or("")
                .to_string(),
        )
    };
    // The study's load case: its 7245 N bends the shaft, the least 26.73 mm, the selected (preferred)
    // 28 mm is the bore, an 8 x 7 mm key.
    let (note, metric) = keyway_line(&["--set", "load-case.use=override"], "metric");
    assert!(note.contains("bore 28.00 mm"), "{note}");
    assert!(metric.contains("8 x 7 mm KEY, DIN 6885-1"), "{metric}");
    // The simulated loads of the foot-release PGO: the least 31.55 mm, 32 mm selected, a 10 x 8 mm key.
    let (note, metric) = keyway_line(&[], "simulated");
    assert!(note.contains("bore 32.00 mm"), "{note}");
    assert!(metric.contains("10 x 8 mm KEY, DIN 6885-1"), "{metric}");
    let (_, inch) = keyway_line(&["--bore", "0.75 in"], "inch");
    assert!(inch.contains("3/16 x 3/16 in KEY"), "{inch}");
}

/// The file names of an export folder, without gaitcam's marker (`.gaitcam-run`), sorted.
fn drawing_names(out: &Path) -> Vec<String> {
    let mut names: Vec<String> = files_in(out)
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().to_string())
        .filter(|n| n != ".gaitcam-run")
        .collect();
    names.sort();
    names
}

/// Every file of an export folder with its bytes.
fn contents(out: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    files_in(out)
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p.file_name().unwrap().to_string_lossy().to_string(), bytes)
        })
        .collect()
}

/// The texts of the NOTES layer of a DXF file, read back by the `dxf` crate, with their heights.
fn dxf_notes(path: &Path) -> Vec<(String, f64)> {
    let d = dxf::Drawing::load_file(path).unwrap();
    d.entities()
        .filter(|e| e.common.layer == "NOTES")
        .filter_map(|e| match &e.specific {
            dxf::entities::EntityType::Text(t) => Some((t.value.clone(), t.text_height)),
            _ => None,
        })
        .collect()
}

/// The texts of the NOTES group of an SVG file, and whether the group is red.
fn svg_notes(path: &Path) -> (Vec<String>, bool) {
    let svg = std::fs::read_to_string(path).unwrap();
    let Some(start) = svg
        .find("id=\"NOTES\"")
        .map(|i| svg[..i].rfind("<g").unwrap())
    else {
        return (Vec::new(), false);
    };
    let group = &svg[start..start + svg[start..].find("</g>").unwrap()];
    // Every text of the group is filled red.
    let red = group.matches("<text").count() == group.matches("<text fill=\"#d00000\"").count();
    let texts = group
        .split("<text")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').unwrap() + 1..];
            body[..body.find("</text>").unwrap()].trim().to_string()
        })
        .collect();
    (texts, red)
}

/// Issue 25 item 2: the thesis design's cams fail their pressure angle (34.85 deg, limit 30) and
/// transmission angle (35.45 deg, least 40) and their follower; `export` drew them with exit 0 and no
/// mark. Now each drawing carries the NOT FOR MANUFACTURE note naming its leg's failed checks, in the DXF
/// (read back) and in red in the SVG, the failures are listed on stderr and the exit is 1; `--force`
/// writes the drawings again, still marked. A design whose cams pass has no note and exits 0.
#[test]
fn a_failing_cam_is_drawn_marked_not_for_manufacture_and_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cams");
    let r = export(&out, &[]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    let mut all_lines = Vec::new();
    for leg in Leg::BOTH {
        let stem = file_stem(leg, DrawingUnits::Mm);
        let notes = dxf_notes(&out.join(format!("{stem}.dxf")));
        assert!(notes.len() >= 2, "{leg:?}: {notes:?}");
        assert!(
            notes[0].0.starts_with("NOT FOR MANUFACTURE: FAILS "),
            "{notes:?}"
        );
        assert!((notes[0].1 - 7.0).abs() < 1e-9, "a large heading: 7 mm");
        let lines: Vec<String> = notes[1..].iter().map(|n| n.0.clone()).collect();
        // stderr lists the same lines for this leg.
        let listed = r
            .stderr
            .lines()
            .find(|l| l.contains(&format!("{} leg drawn marked", leg.name())))
            .unwrap_or_else(|| panic!("{}", r.stderr));
        for l in &lines {
            assert!(listed.contains(l.as_str()), "{l} not in {listed}");
        }
        let (svg_texts, red) = svg_notes(&out.join(format!("{stem}.svg")));
        assert!(red, "the SVG's note is red");
        assert_eq!(
            svg_texts,
            notes.iter().map(|n| n.0.clone()).collect::<Vec<_>>()
        );
        all_lines.extend(lines);
    }
    for want in [
        "pressure_angle: 34.85 deg, above the limit 30.00 deg",
        "transmission_angle.min: 35.45 deg, below the least 40.00 deg",
        "follower.diameter: 15.24 mm, below the least 35.00 mm",
    ] {
        assert!(all_lines.iter().any(|l| l == want), "{want}: {all_lines:?}");
    }
    // Only the cam's own checks: the foot-release motor fails too, but it is not part of the cam.
    assert!(
        all_lines.iter().all(|l| !l.starts_with("motor.")),
        "{all_lines:?}"
    );

    // --force replaces the set and keeps the mark.
    let before = contents(&out);
    let forced = export(&out, &["--force"]);
    assert_eq!(forced.code, 1, "{}", forced.stderr);
    assert!(forced.stderr.contains("NOT FOR MANUFACTURE"));
    assert_eq!(contents(&out), before);

    // A design whose cams pass every check: no note, no NOTES layer, exit 0.
    let passing = dir.path().join("passing");
    let mut args = vec![
        "export",
        PASSING.0,
        "--out",
        passing.to_str().unwrap(),
        "--format",
        "dxf,svg",
    ];
    for s in PASSING.1 {
        args.extend(["--set", *s]);
    }
    let ok = gaitcam(&args);
    assert_eq!(ok.code, 0, "{}", ok.stderr);
    assert!(!ok.stderr.contains("NOT FOR MANUFACTURE"), "{}", ok.stderr);
    for leg in Leg::BOTH {
        let stem = file_stem(leg, DrawingUnits::Mm);
        let dxf_text = std::fs::read_to_string(passing.join(format!("{stem}.dxf"))).unwrap();
        assert!(!dxf_text.contains("NOT FOR MANUFACTURE") && !dxf_text.contains("NOTES"));
        let svg = std::fs::read_to_string(passing.join(format!("{stem}.svg"))).unwrap();
        assert!(!svg.contains("NOT FOR MANUFACTURE") && !svg.contains("NOTES"));
    }
}

/// Issue 25 item 3: `--bore "10 mm"` was drawn without a word, though the cam shaft needs at least
/// 31.55 mm (the thesis design's simulated loads, right leg; 30.08 mm left). It is drawn marked (a
/// `bore.diameter` line in both files), with the message in mm and exit 1; a bore of at least the least
/// diameter adds no line.
#[test]
fn a_bore_below_the_shafts_least_diameter_is_marked() {
    let dir = tempfile::tempdir().unwrap();
    let small = dir.path().join("small");
    let r = export(&small, &["--bore", "10 mm", "--format", "dxf,svg"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("bore 10.00 mm below the cam shaft's least diameter 31.55 mm"),
        "{}",
        r.stderr
    );
    // Each leg's own shaft: the right leg's carries more than the left's.
    for (leg, least) in [(Leg::Right, "31.55"), (Leg::Left, "30.08")] {
        let line = format!("bore.diameter: 10.00 mm, below the least {least} mm");
        let stem = file_stem(leg, DrawingUnits::Mm);
        let notes = dxf_notes(&small.join(format!("{stem}.dxf")));
        assert!(notes.iter().any(|n| n.0 == line), "{notes:?}");
        let (svg_texts, _) = svg_notes(&small.join(format!("{stem}.svg")));
        assert!(svg_texts.contains(&line), "{svg_texts:?}");
    }
    // In inches, the same check in inches.
    let inch = dir.path().join("inch");
    let r = export(
        &inch,
        &["--bore", "10 mm", "--units", "in", "--format", "dxf"],
    );
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("bore 0.3937 in below the cam shaft's least diameter 1.2421 in"),
        "{}",
        r.stderr
    );
    // 32 mm (the preferred size the shaft check selected) is no failure of the bore.
    let enough = dir.path().join("enough");
    let r = export(&enough, &["--bore", "32 mm", "--format", "dxf"]);
    assert!(!r.stderr.contains("bore.diameter"), "{}", r.stderr);
    let notes = dxf_notes(&enough.join("hip_cam_left_mm.dxf"));
    assert!(notes.iter().all(|n| !n.0.starts_with("bore.")), "{notes:?}");
}

/// Issue 25 item 3: a bore too large for the cam was reported in metres ("diameter 0.060000 m"); the
/// message now gives the sizes in the drawing's units, and nothing is written.
#[test]
fn a_too_large_bore_is_reported_in_millimetres() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("big");
    let r = export(&out, &["--bore", "60 mm"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(r.stderr.contains("drawings NOT MADE"), "{}", r.stderr);
    assert!(
        r.stderr.contains("the bore (diameter 60.00 mm"),
        "{}",
        r.stderr
    );
    assert!(!r.stderr.contains("0.060000 m"), "{}", r.stderr);
    assert!(files_in(&out).is_empty());
    let r = export(&out, &["--bore", "60 mm", "--units", "in"]);
    assert_eq!(r.code, 1, "{}", r.stderr);
    assert!(
        r.stderr.contains("the bore (diameter 2.3622 in"),
        "{}",
        r.stderr
    );
}

/// Temporary folders gaitcam left beside `out` (not its lock file).
fn temporaries(out: &Path) -> Vec<String> {
    let prefix = format!(".{}.gaitcam-", out.file_name().unwrap().to_string_lossy());
    std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with(&prefix) && !n.ends_with("-lock"))
        .collect()
}

/// Issue 25 item 19: an export's drawings are one set. Without --force an earlier export is refused
/// (exit 2) and left as it was; an export that fails after its analysis leaves the earlier set; with --force the set is replaced
/// whole (a file of the earlier set that the new one does not write is gone, no temporary folder stays);
/// and kill -9 at any moment of `export --force` leaves the earlier set or the new one, never a mix,
/// and no leftover that stops the next export.
#[test]
fn export_force_replaces_the_set_whole() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cams");
    let first = export(&out, &["--quiet"]);
    assert!(first.code <= 1, "{}", first.stderr);
    let earlier = contents(&out);
    assert_eq!(drawing_names(&out).len(), 6);

    let refused = export(&out, &["--quiet"]);
    assert_eq!(refused.code, 2, "{}", refused.stderr);
    assert!(
        refused.stderr.contains("exists; --force replaces it"),
        "{}",
        refused.stderr
    );
    assert_eq!(contents(&out), earlier);

    // A roller so large that a flank has a cusp: no drawing can be made, the earlier set stays.
    let failed = export(
        &out,
        &[
            "--quiet",
            "--force",
            "--set",
            "hip-cam.roller-diameter=2 in",
        ],
    );
    assert_eq!(failed.code, 1, "{}", failed.stderr);
    assert_eq!(contents(&out), earlier);

    // Replaced whole: the DXF files only now, the SVG and CSV files of the earlier set gone.
    let only_dxf = [
        "--quiet",
        "--force",
        "--format",
        "dxf",
        "--tolerance",
        "0.005 mm",
    ];
    let replaced = export(&out, &only_dxf);
    assert!(replaced.code <= 1, "{}", replaced.stderr);
    assert_eq!(
        drawing_names(&out),
        ["hip_cam_left_mm.dxf", "hip_cam_right_mm.dxf"]
    );
    let newer = contents(&out);
    assert_ne!(newer["hip_cam_left_mm.dxf"], earlier["hip_cam_left_mm.dxf"]);
    assert_eq!(temporaries(&out), Vec::<String>::new());

    // A file of the user's own in the export folder: refused with --force too, naming it, and kept.
    std::fs::write(out.join("notes.txt"), "my notes").unwrap();
    let foreign = export(&out, &["--quiet", "--force"]);
    assert_eq!(foreign.code, 2, "{}", foreign.stderr);
    assert!(foreign.stderr.contains("notes.txt"), "{}", foreign.stderr);
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "my notes"
    );
    assert_eq!(contents(&out), {
        let mut with_notes = newer.clone();
        with_notes.insert("notes.txt".into(), b"my notes".to_vec());
        with_notes
    });
    std::fs::remove_file(out.join("notes.txt")).unwrap();

    // kill -9 during export --force, alternating between the two sets: each kill leaves one of them
    // whole.
    let args = vec![
        "export",
        DESIGN,
        "--out",
        out.to_str().unwrap(),
        "--quiet",
        "--force",
    ];
    let started = std::time::Instant::now();
    assert!(gaitcam(&args).code <= 1);
    let duration = started.elapsed();
    let sets = [earlier.clone(), newer.clone()];
    assert!(contents(&out) == sets[0]);
    let mut kills_while_writing = 0;
    for k in 0..12u32 {
        let mut a = args.clone();
        if k % 2 == 0 {
            a.extend(&only_dxf[2..]);
        }
        // What earlier kills left beside the folder (the next export removes it).
        let stale = temporaries(&out);
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_gaitcam"))
            .args(&a)
            .current_dir(repo())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Half the kills come the moment the new set's temporary folder appears (while it is being
        // written), the others at times spread over one export's duration.
        let at = if k % 4 < 2 {
            std::time::Duration::MAX
        } else {
            duration.mul_f64(0.1 * f64::from(k))
        };
        let t0 = std::time::Instant::now();
        let writing = || temporaries(&out).iter().any(|t| !stale.contains(t));
        while t0.elapsed() < at && child.try_wait().unwrap().is_none() {
            if writing() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_micros(100));
        }
        kills_while_writing += usize::from(writing());
        let _ = child.kill();
        let _ = child.wait();
        let now = contents(&out);
        assert!(
            sets.contains(&now),
            "kill {k}: a mixed set: {:?}",
            now.keys().collect::<Vec<_>>()
        );
    }
    eprintln!("{kills_while_writing} of 12 kills while the new set was being written");
    // No leftover stops the next export, and none stays after it.
    let after = gaitcam(&args);
    assert!(after.code <= 1, "{}", after.stderr);
    assert_eq!(contents(&out), sets[0]);
    assert_eq!(temporaries(&out), Vec::<String>::new());
}

/// Issue 25 item 19: a run folder's `drawings/` is the run's own, so `export` without `--out` writes
/// beside the run folder, into `outputs/<design-name>-drawings/`, and a run there afterwards is not
/// stopped by it.
#[test]
fn export_writes_beside_the_run_folder_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let design = repo().join(DESIGN);
    let r = gaitcam_in(
        dir.path(),
        &[
            "export",
            design.to_str().unwrap(),
            "--format",
            "dxf",
            "--quiet",
        ],
    );
    assert_eq!(r.code, 1, "drawn, marked: {}", r.stderr);
    let drawings = dir.path().join("outputs/thesis_foot_release-drawings");
    assert_eq!(
        drawing_names(&drawings),
        ["hip_cam_left_mm.dxf", "hip_cam_right_mm.dxf"]
    );
    assert!(!dir.path().join("outputs/thesis_foot_release").exists());
}
