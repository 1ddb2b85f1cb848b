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
