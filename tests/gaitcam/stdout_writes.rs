//! Writing results to standard output is checked: a full device is an error (exit 2, with a message),
//! a reader that closed the pipe (`| head`) is not (quiet, the command's own exit code).

use crate::common::*;
use std::process::{Command, Stdio};

fn gaitcam_to(stdout: Stdio, args: &[&str]) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_gaitcam"))
        .args(args)
        .current_dir(repo())
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// `> /dev/full`: every write fails with "no space left on device" (nothing is created or replaced).
#[cfg(unix)]
#[test]
fn results_to_a_full_device_fail_with_exit_2() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("note: no /dev/full here, skipping");
        return;
    };
    for args in [
        &["cam", "designs/reference_exact.toml", "--format", "csv"][..],
        &["fit", "--format", "csv"][..],
    ] {
        let o = gaitcam_to(full.try_clone().unwrap().into(), args)
            .wait_with_output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains("cannot write the results to standard output"),
            "{stderr}"
        );
    }
}

#[test]
fn a_closed_pipe_is_quiet_and_keeps_the_exit_code() {
    for (args, code) in [
        (&["fit", "--quiet", "--format", "csv"][..], 0),
        (
            &[
                "cam",
                "--quiet",
                "designs/thesis_foot_release.toml",
                "--format",
                "csv",
            ][..],
            1,
        ),
    ] {
        // The reader goes away before the command writes anything.
        let mut child = gaitcam_to(Stdio::piped(), args);
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}
