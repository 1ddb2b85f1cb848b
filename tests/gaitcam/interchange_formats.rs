//! `gaitcam export --format sldcrv,cmm,mot,sto,chord-dxf`: every interchange file opened by a second
//! reader. The SolidWorks curves, CMM lists and OpenSim files by small parsers written here to the
//! published formats (not gaitcam's own readers); the chord DXF by ezdxf (`tests/interop/
//! check_chord_dxf.py`, against the exact flank points of the points CSV). OpenSim files as gait input:
//! a file written by hand (`tests/data/hand_walk.mot`: hip = 10 + 20 cos(2 pi t) deg, knee =
//! 30 - 25 cos(2 pi t) + 5 sin(4 pi t) deg, ankle = 5 sin(2 pi t) deg, 26 rows over 1.2 s, 4 decimals),
//! and the device's own `.mot` fitted again.

use crate::common::*;
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

const DESIGN: &str = "designs/thesis_foot_release.toml";

fn export_all(out: &Path) -> Run {
    gaitcam(&[
        "export",
        DESIGN,
        "--out",
        out.to_str().unwrap(),
        "--format",
        "csv,sldcrv,cmm,mot,sto,chord-dxf",
        "--spacing",
        "0.5 mm",
        "--decimals",
        "4",
        "--chord-tolerance",
        "0.01 mm",
    ])
}

/// An OpenSim Storage file read to the published format: header to `endheader` (`key=value` lines), one
/// tab-separated label line, then rows; the header's counts must match what follows.
struct StorageFile {
    header: HashMap<String, String>,
    labels: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_storage(text: &str) -> StorageFile {
    let mut lines = text.lines();
    let mut header = HashMap::new();
    for line in lines.by_ref() {
        if line == "endheader" {
            break;
        }
        if let Some((k, v)) = line.split_once('=') {
            header.insert(k.to_string(), v.to_string());
        }
    }
    let labels: Vec<String> = lines
        .next()
        .unwrap()
        .split('\t')
        .map(String::from)
        .collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split('\t').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(header["version"], "1");
    assert_eq!(header["inDegrees"], "yes");
    assert_eq!(header["nRows"].parse::<usize>().unwrap(), rows.len());
    assert_eq!(header["nColumns"].parse::<usize>().unwrap(), labels.len());
    assert_eq!(labels[0], "time");
    assert!(rows.iter().all(|r| r.len() == labels.len()));
    StorageFile {
        header,
        labels,
        rows,
    }
}

#[test]
fn interchange_files_open_in_readers_written_to_their_formats() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    let r = export_all(&out);
    // The thesis cams fail their checks: the files are written, the chord DXF marked, exit 1.
    assert_eq!(r.code, 1, "{}", r.stderr);
    for leg in ["right", "left"] {
        // SolidWorks curves: "x y z" per line, z = 0, CR LF, one point per distinct sample.
        for curve in ["inner_flank", "outer_flank", "pitch"] {
            let text =
                std::fs::read_to_string(out.join(format!("hip_cam_{leg}_mm_{curve}.sldcrv")))
                    .unwrap();
            let lines: Vec<&str> = text.split_terminator("\r\n").collect();
            assert_eq!(lines.len(), 100, "{leg} {curve}");
            for l in &lines {
                let xyz: Vec<f64> = l.split(' ').map(|c| c.parse().unwrap()).collect();
                assert_eq!(xyz.len(), 3, "{l}");
                assert_eq!(xyz[2], 0.0);
                assert!(xyz[0].hypot(xyz[1]) < 100.0, "{l}: millimetres");
            }
        }
        // CMM lists: fixed 4 decimals, points 0.5 mm apart (to the adjustment and the chord/arc
        // difference), unit normals.
        for flank in ["inner_flank", "outer_flank"] {
            let text =
                std::fs::read_to_string(out.join(format!("hip_cam_{leg}_mm_{flank}_cmm.csv")))
                    .unwrap();
            let mut lines = text.lines();
            assert_eq!(lines.next().unwrap(), "point,x_mm,y_mm,z_mm,i,j,k");
            let rows: Vec<Vec<f64>> = lines
                .map(|l| {
                    let cells: Vec<&str> = l.split(',').collect();
                    assert_eq!(cells.len(), 7, "{l}");
                    for c in &cells[1..] {
                        let (_, decimals) = c.split_once('.').unwrap();
                        assert_eq!(decimals.len(), 4, "{c} in {l}");
                        assert_ne!(*c, "-0.0000");
                    }
                    cells[1..].iter().map(|c| c.parse().unwrap()).collect()
                })
                .collect();
            let n = rows.len();
            for i in 0..n {
                let (a, b) = (&rows[i], &rows[(i + 1) % n]);
                let gap = (b[0] - a[0]).hypot(b[1] - a[1]);
                assert!(
                    (gap - 0.5).abs() < 0.01,
                    "{leg} {flank} point {i}: gap {gap}"
                );
                assert!((a[3].hypot(a[4]) - 1.0).abs() < 2e-4);
            }
        }
    }
    let mot = read_storage(&std::fs::read_to_string(out.join("device_motion.mot")).unwrap());
    assert_eq!(
        mot.labels,
        [
            "time",
            "hip_flexion_r",
            "knee_angle_r",
            "ankle_angle_r",
            "hip_flexion_l",
            "knee_angle_l",
            "ankle_angle_l"
        ]
    );
    // One stride of the design: 1.1 s, 101 rows.
    assert_eq!(mot.rows.len(), 101);
    assert!((mot.rows[100][0] - 1.1).abs() < 1e-9);
    // The cam closes: the hip at the end of the stride is the hip at its start.
    assert!((mot.rows[100][1] - mot.rows[0][1]).abs() < 1e-5);
    let sto = read_storage(&std::fs::read_to_string(out.join("device_hip_moment.sto")).unwrap());
    assert_eq!(
        sto.labels,
        ["time", "hip_flexion_r_moment", "hip_flexion_l_moment"]
    );
    // The reference design's loads are the walk of its foot-release PGO: the right hip's moment peaks
    // at 466.3 N*m over the simulated samples, a little less at the file's 101 rows.
    let right_peak = sto.rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    assert!(right_peak > 400.0 && right_peak <= 466.4, "{right_peak}");
    assert!(sto.rows.iter().all(|r| r[1] != r[2]));
    assert!(sto.header.contains_key("nRows"));
}

#[test]
fn chord_dxf_passes_ezdxf_against_the_points_csv() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    let r = export_all(&out);
    // The thesis cams fail their checks: the files are written, the chord DXF marked, exit 1.
    assert_eq!(r.code, 1, "{}", r.stderr);
    let python_ok = Command::new("python3")
        .args(["-c", "import ezdxf"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !python_ok {
        missing("python3 with ezdxf (`python3 -m pip install ezdxf`)");
    }
    let run = Command::new("python3")
        .arg(repo().join("tests/interop/check_chord_dxf.py"))
        .arg("0.01")
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(stdout.contains("2 of 2 chord DXF files pass"), "{stdout}");
}

/// The hand-written file: the fit recovers its series to the rounding of its 4 decimals.
#[test]
fn a_hand_written_mot_file_is_gait_input() {
    let r = gaitcam(&[
        "fit",
        "--data",
        "tests/data/hand_walk.mot",
        "--joint",
        "knee",
        "--harmonics",
        "1,2,3",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let j: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(j["samples"], 25);
    assert!((j["mean_deg"].as_f64().unwrap() - 30.0).abs() < 1e-4);
    let terms = j["terms"].as_array().unwrap();
    assert!((terms[0]["cos_deg"].as_f64().unwrap() + 25.0).abs() < 1e-4);
    assert!((terms[1]["sin_deg"].as_f64().unwrap() - 5.0).abs() < 1e-4);
    assert!(terms[2]["amplitude_deg"].as_f64().unwrap() < 1e-4);
    // As a design's data: the design validates and its hip fit reads hip_flexion_r.
    let text = thesis_with("data = \"winter\"", "data = \"walk.mot\"");
    let (dir, design) = temp_file(
        "walk.toml",
        &text.replace("shift-samples = 25", "shift-samples = 13"),
    );
    std::fs::copy(
        repo().join("tests/data/hand_walk.mot"),
        dir.path().join("walk.mot"),
    )
    .unwrap();
    let r = gaitcam(&["validate", design.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}{}", r.stdout, r.stderr);
}

#[test]
fn a_mot_file_without_a_joint_column_is_refused_by_name() {
    let text = std::fs::read_to_string(repo().join("tests/data/hand_walk.mot")).unwrap();
    let (_dir, path) = temp_file("bad.mot", &text.replace("ankle_angle_r", "ankle_r"));
    let r = gaitcam(&["fit", "--data", path.to_str().unwrap()]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("--data") && r.stderr.contains("\"ankle_angle_r\""),
        "{}",
        r.stderr
    );
}

/// Round trip through the command line: the device's `.mot`, fitted with the design's hip harmonics,
/// is a 6-harmonic series to the file's 6 decimals (the forward solve reproduces the series the cam was
/// synthesized from: `device_motion_reads_back_as_the_hip_series` compares the coefficients).
#[test]
fn the_device_motion_fits_back_to_its_series() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x");
    assert_eq!(
        export_all(&out).code,
        1,
        "written, the cams marked as failing"
    );
    let mot = out.join("device_motion.mot");
    let r = gaitcam(&[
        "fit",
        "--data",
        mot.to_str().unwrap(),
        "--joint",
        "hip",
        "--harmonics",
        "1,2,3,5,8,10",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let j: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(j["samples"], 100);
    assert!(j["max_error_deg"].as_f64().unwrap() < 1e-5, "{}", r.stdout);
}
