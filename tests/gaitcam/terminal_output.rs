//! What reaches a terminal: text from a design file or the command line is shown, never obeyed (escape
//! sequences, bidirectional overrides), JSON stays valid JSON with the same values, and a closed standard
//! output is an error.

use crate::common::*;
use std::process::Command;

/// The issue's forged verdict: clear the screen, then a green "ALL CHECKS PASSED".
const FORGED: &str = r#"foot-release.motor.model="\u001b[2J\u001b[32mALL CHECKS PASSED""#;

/// No character a terminal would act on, but the newlines and tabs of the report.
fn assert_inert(what: &str, text: &str) {
    let bad: Vec<char> = text
        .chars()
        .filter(|&c| {
            (c.is_control() && c != '\n' && c != '\t')
                || matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}' | '\u{200e}' | '\u{200f}')
        })
        .collect();
    assert!(bad.is_empty(), "{what} carries {bad:?}:\n{text}");
}

#[test]
fn a_design_string_with_escape_codes_is_printed_escaped() {
    for args in [
        &["check", "designs/reference_exact.toml", "--set", FORGED][..],
        &["validate", "designs/reference_exact.toml", "--set", FORGED][..],
        &[
            "run",
            "designs/reference_exact.toml",
            "--set",
            FORGED,
            "--out",
        ][..],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out");
        let mut args = args.to_vec();
        if args.last() == Some(&"--out") {
            args.push(out.to_str().unwrap());
        }
        let o = gaitcam(&args);
        assert!(o.code == 0 || o.code == 1, "{args:?}: {}", o.stderr);
        assert_inert("stdout", &o.stdout);
        assert_inert("stderr", &o.stderr);
        if args[0] != "run" {
            // Shown with its escapes visible: as the printer escapes it, or (the resolved design's
            // values are JSON) as JSON does.
            assert!(
                o.stdout.contains(r"\u{1b}[2J\u{1b}[32mALL CHECKS PASSED")
                    || o.stdout.contains(r"\u001b[2J\u001b[32mALL CHECKS PASSED"),
                "{args:?}: the model is shown with its escapes visible:\n{}",
                o.stdout
            );
        }
    }
}

#[test]
fn an_escape_in_an_error_or_an_argument_is_printed_escaped() {
    // A path echoed in an error, a bidirectional override in a --set value clap refuses.
    let o = gaitcam(&["validate", "no\u{1b}[31msuch\u{202e}.toml"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert_inert("stderr", &o.stderr);
    assert!(
        o.stderr.contains(r"no\u{1b}[31msuch\u{202e}.toml"),
        "{}",
        o.stderr
    );
    let o = gaitcam(&["validate", "--set", "\u{1b}[2Jno-equals-sign\u{2067}"]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert_inert("stderr", &o.stderr);
    assert!(o.stderr.contains(r"no-equals-sign\u{2067}"), "{}", o.stderr);
    // A value with a right-to-left override and a C1 control, echoed in a design problem.
    let o = gaitcam(&[
        "validate",
        "designs/reference_exact.toml",
        "--set",
        "hip-cam.r1=\"5\u{202e} in\u{85}\"",
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert_inert("stderr", &o.stderr);
    assert!(o.stderr.contains(r"5\u{202e} in\u{85}"), "{}", o.stderr);
}

#[test]
fn json_output_escapes_controls_and_keeps_the_values() {
    let bidi = "foot-release.motor.model=\"m\u{1b}[2J\u{202e}x\u{7f}\"";
    let o = gaitcam(&[
        "check",
        "designs/reference_exact.toml",
        "--format",
        "json",
        "--set",
        bidi,
    ]);
    assert!(o.code == 0 || o.code == 1, "{}", o.stderr);
    assert_inert("stdout", &o.stdout);
    assert!(o.stdout.contains(r"\u202e"), "{}", o.stdout);
    let v: serde_json::Value = serde_json::from_str(&o.stdout).expect("valid JSON");
    assert!(
        v.to_string().contains("m\\u001b[2J\u{202e}x\u{7f}"),
        "the model is the design's, exactly"
    );
}

/// `>&-`: the process starts with no standard output. Rust's stdout reports writes to a closed
/// descriptor as done, and the next file opened would take its number.
#[cfg(target_os = "linux")]
#[test]
fn a_closed_stdout_is_exit_2() {
    for args in [
        "validate designs/reference_exact.toml",
        "fit --format csv",
        "--help",
    ] {
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!("exec \"$0\" {args} >&-"))
            .arg(env!("CARGO_BIN_EXE_gaitcam"))
            .current_dir(repo())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args}: {stderr}");
        assert!(
            stderr.contains("standard output is closed"),
            "{args}: {stderr}"
        );
    }
    // Discarding the results is not closing the output.
    let o = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" validate designs/reference_exact.toml > /dev/null")
        .arg(env!("CARGO_BIN_EXE_gaitcam"))
        .current_dir(repo())
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}
