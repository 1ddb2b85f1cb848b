//! Inputs are read from regular files only, with a size limit: a FIFO (which blocked forever) and
//! `/dev/zero` (which grew past 4 GB) are refused at once, with the field or option that named them.

use crate::common::*;

/// Refused with exit 2 and every fragment in the message.
fn refused(args: &[&str], fragments: &[&str]) {
    let r = gaitcam(args);
    assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
    for f in fragments {
        assert!(r.stderr.contains(f), "expected {f:?} in:\n{}", r.stderr);
    }
}

#[cfg(unix)]
#[test]
fn design_file_inputs_that_are_not_regular_files_are_refused_by_field() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("angles.csv");
    mkfifo(&fifo);
    let gait = dir.path().join("gait.toml");
    std::fs::write(
        &gait,
        thesis_with("data = \"winter\"", "data = \"angles.csv\""),
    )
    .unwrap();
    refused(
        &["validate", gait.to_str().unwrap()],
        &["gait.data", "it is a FIFO, not a regular file"],
    );
    let moment = dir.path().join("moment.toml");
    std::fs::write(
        &moment,
        thesis_with(
            "[load-case]\n",
            "[load-case]\nhip-moment-curve = \"/dev/zero\"\n",
        ),
    )
    .unwrap();
    refused(
        &["validate", moment.to_str().unwrap()],
        &[
            "load-case.hip-moment-curve",
            "it is a device, not a regular file",
        ],
    );
    refused(
        &["validate", fifo.to_str().unwrap()],
        &["cannot read the design file", "a FIFO"],
    );
}

#[cfg(unix)]
#[test]
fn command_line_inputs_that_are_not_regular_files_are_refused_by_option() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("cam.csv");
    mkfifo(&fifo);
    let fifo = fifo.to_str().unwrap();
    refused(
        &["fit", "--data", fifo, "--joint", "hip_deg"],
        &["--data: cannot read gait data file", "a FIFO"],
    );
    refused(
        &["fit", "--data", "/dev/zero", "--joint", "hip_deg"],
        &["--data:", "a device"],
    );
    refused(
        &[
            "study",
            "forward",
            "designs/reference_exact.toml",
            "--cam",
            fifo,
        ],
        &["--cam: cannot read", "a FIFO"],
    );
}

/// The reference design with `[strength] <key> = "<path>"` (the design has no `[strength]` section).
fn with_strength_path(key: &str, path: &str) -> String {
    format!("{}\n[strength]\n{key} = \"{path}\"\n", thesis_text())
}

/// Issue 25, item 13: a motor or worm catalog path bypassed the bounded reader: `/dev/zero` read 12.7 GB
/// in 63 s and a FIFO blocked forever. Every catalog path, and a link to a device, is refused at once.
#[cfg(unix)]
#[test]
fn a_catalog_path_to_dev_zero_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("motors.toml");
    mkfifo(&fifo);
    let link = dir.path().join("worms.toml");
    std::os::unix::fs::symlink("/dev/urandom", &link).unwrap();
    for key in ["motor-catalog", "worm-catalog", "catalog"] {
        for (target, kind) in [
            ("/dev/zero", "a device"),
            ("/dev/urandom", "a device"),
            (fifo.to_str().unwrap(), "a FIFO"),
            (link.to_str().unwrap(), "a device"),
        ] {
            let design = dir.path().join("d.toml");
            std::fs::write(&design, with_strength_path(key, target)).unwrap();
            refused(
                &["validate", design.to_str().unwrap()],
                &[
                    &format!("strength.{key}"),
                    &format!("it is {kind}, not a regular file"),
                ],
            );
        }
    }
}

/// The reference design reading its gait data from `data.csv` in a temporary folder holding `csv`.
fn with_gait_csv(csv: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("data.csv"), csv).unwrap();
    let design = dir.path().join("d.toml");
    std::fs::write(
        &design,
        thesis_with("data = \"winter\"", "data = \"data.csv\""),
    )
    .unwrap();
    (dir, design)
}

/// Winter's table with one cell of `hip_deg` on data line `row` replaced by `cell`.
fn winter_with_hip_cell(row: usize, cell: &str) -> String {
    let text =
        std::fs::read_to_string(repo().join("data/winter_natural_cadence_angles.csv")).unwrap();
    let mut data_row = 0;
    let mut header: Vec<String> = Vec::new();
    text.lines()
        .map(|line| {
            if line.starts_with('#') || line.trim().is_empty() {
                return line.to_string();
            }
            if header.is_empty() {
                header = line.split(',').map(|c| c.trim().to_string()).collect();
                return line.to_string();
            }
            data_row += 1;
            if data_row != row {
                return line.to_string();
            }
            let hip = header.iter().position(|h| h == "hip_deg").unwrap();
            let mut cells: Vec<String> = line.split(',').map(str::to_string).collect();
            cells[hip] = cell.to_string();
            cells.join(",")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Issue 25, item 21: gait data cells of NaN or 1e300 were accepted; each is refused naming its line
/// and column.
#[test]
fn a_gait_cell_of_nan_is_refused_naming_row_and_column() {
    for (cell, fragment) in [
        ("NaN", "NaN is not a finite number"),
        (
            "1e300",
            "1.000e300 is outside the plausible range -360 .. 360 deg of a joint angle",
        ),
        (
            "-400",
            "-400 is outside the plausible range -360 .. 360 deg",
        ),
    ] {
        let (_dir, design) = with_gait_csv(&winter_with_hip_cell(7, cell));
        let r = gaitcam(&["validate", design.to_str().unwrap()]);
        assert_eq!(r.code, 2, "{cell}: {}", r.stderr);
        assert!(r.stderr.contains("gait.data"), "{cell}: {}", r.stderr);
        assert!(r.stderr.contains("column hip_deg"), "{cell}: {}", r.stderr);
        assert!(r.stderr.contains("line "), "{cell}: {}", r.stderr);
        assert!(
            r.stderr.contains(fragment),
            "{cell}: expected {fragment:?} in {}",
            r.stderr
        );
    }
}

/// Issue 25, item 21: a header of 100 001 columns took more than 20 s (every name compared with every
/// earlier one); it is refused from its length.
#[test]
fn a_gait_header_of_100001_columns_is_refused_from_its_length() {
    let header: Vec<String> = (0..100_001).map(|i| format!("c{i}")).collect();
    let row = vec!["0"; 100_001].join(",");
    let csv = format!("{}\n{row}\n", header.join(","));
    let (_dir, design) = with_gait_csv(&csv);
    refused(
        &["validate", design.to_str().unwrap()],
        &["gait.data", "100001 columns; at most 1000 are read"],
    );
}

/// Issue 25, item 21: a cam-point table (`study forward --cam`) with a cell of 1e300 or NaN is refused
/// naming its line and column.
#[test]
fn a_cam_table_cell_of_1e300_is_refused_naming_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    for (column, cell) in [(1, "1e300"), (1, "NaN"), (0, "1e300"), (0, "inf")] {
        // A round cam of 70 mm, one row a degree; data line 5 (line 6 of the file) altered.
        let mut lines = vec!["cam_angle_deg,r2_mm".to_string()];
        for k in 0..360 {
            let mut cells = [format!("{}", k as f64 - 90.0), "70".to_string()];
            if k == 4 {
                cells[column] = cell.to_string();
            }
            lines.push(cells.join(","));
        }
        let bad = dir.path().join("bad.csv");
        std::fs::write(&bad, lines.join("\n")).unwrap();
        let r = gaitcam(&[
            "study",
            "forward",
            "designs/reference_exact.toml",
            "--cam",
            bad.to_str().unwrap(),
        ]);
        assert_eq!(r.code, 2, "{cell}: {}", r.stderr);
        let name = ["cam_angle_deg", "r2_mm"][column];
        assert!(
            r.stderr
                .contains(&format!("line 6, column {name}: \"{cell}\" is not")),
            "{cell}: {}",
            r.stderr
        );
    }
}

/// Issue 25, item 21: a hip-moment curve with a moment of 1e300 N*m was read.
#[test]
fn a_hip_moment_curve_cell_of_1e300_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("m.csv"),
        "stride_fraction,hip_moment_n_m\n0,1\n0.5,1e300\n1,1\n",
    )
    .unwrap();
    let design = dir.path().join("d.toml");
    std::fs::write(
        &design,
        thesis_with(
            "[load-case]\n",
            "[load-case]\nhip-moment-curve = \"m.csv\"\n",
        ),
    )
    .unwrap();
    refused(
        &["validate", design.to_str().unwrap()],
        &[
            "load-case.hip-moment-curve",
            "line 3",
            "outside the plausible range",
        ],
    );
}
