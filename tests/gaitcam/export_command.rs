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
use gaitcam::cam::{run_cam_stage, CamSettings};
use gaitcam::design::{load_design, DesignSource};
use gaitcam::export::{
    cam_drawing, dxf_entity_counts, file_stem, ContourForm, DrawingUnits, ExportOptions,
};
use gaitcam::trajectory::{hip_trajectories, Leg};
use std::path::Path;
use std::process::Command;

const DESIGN: &str = "designs/thesis_foot_release.toml";

/// What the DXF files must contain, per file name, as the checker reads it.
fn expectations(units: DrawingUnits, form: ContourForm) -> serde_json::Value {
    let design = load_design(&DesignSource::from_path(&repo().join(DESIGN)).unwrap(), &[]).unwrap();
    let traj = hip_trajectories(&design).unwrap();
    let settings = CamSettings::from_design(&design);
    let stage = run_cam_stage(&settings, &traj, &Leg::BOTH).unwrap();
    let options = ExportOptions {
        units,
        contour: form,
        ..Default::default()
    };
    let mut files = serde_json::Map::new();
    for cam in &stage.legs {
        let sheet = cam_drawing(&design, &settings, traj.leg(cam.leg), cam, &options).unwrap();
        files.insert(
            format!("{}.dxf", file_stem(cam.leg, units)),
            serde_json::json!({
                "layers": dxf_entity_counts(&sheet.drawing, form),
                "outer_radius": cam.cam_outer_radius_m * units.per_metre(),
                "design_hash": design.content_hash,
                "chordal_tolerance": options.chordal_tolerance_m * units.per_metre(),
            }),
        );
    }
    serde_json::Value::Object(files)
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
    assert_eq!(r.code, 0, "{}", r.stderr);
    let mut names: Vec<String> = files_in(&out)
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().to_string())
        .collect();
    names.sort();
    assert_eq!(
        names,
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

    // Existing files are not overwritten without --force, and nothing is touched.
    let again = export(&out, &[]);
    assert_eq!(again.code, 2, "{}", again.stdout);
    assert!(
        again.stderr.contains("exists; pass --force"),
        "{}",
        again.stderr
    );
    let forced = export(&out, &["--force"]);
    assert_eq!(forced.code, 0, "{}", forced.stderr);
    let after: Vec<Vec<u8>> = files_in(&out)
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    assert_eq!(before, after, "identical input gives byte-identical files");
    assert_eq!(files_in(&out).len(), 6, "no temporary files left");

    // Only the formats asked for.
    let only = dir.path().join("only");
    let r = export(&only, &["--format", "dxf", "--units", "in"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(files_in(&only).len(), 2);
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
        assert_eq!(r.code, 0, "{}", r.stderr);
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
    assert_eq!(r.code, 0, "{}", r.stderr);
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
        assert_eq!(r.code, 0, "{}", r.stderr);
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
