//! No output carries a non-finite number (issue 25 item 17): the documented commands on designs whose
//! figures overflow or vanish (a huge stated hip moment, a tiny coupler) print and write no NaN, no inf and
//! no null where the reference design has a number; a quantity that cannot be evaluated says so.

use crate::common::*;
use std::collections::BTreeSet;

/// Designs at the edge of what validates: each `--set` is a value a plausible range still allows (or, if
/// the design's ranges refuse it, the refusal names the field).
const EDGE_DESIGNS: [(&str, &str); 3] = [
    // The case: a stated hip moment that overflows every stress and life formula.
    ("load-case.hip-moment-peak", "\"1e100 N*m\""),
    // A coupler a plausible range allows that is far too short to assemble: the synthesis fails in
    // closed form, with no Newton residual (it was NaN, written as null, in cam.json and optimize.json).
    ("hip-cam.r3", "\"5 mm\""),
    // A long crank: every figure large, none beyond a plausible orthosis.
    ("hip-cam.r4", "\"300 mm\""),
];

/// Every token that is a non-finite number as Rust or serde would write it.
fn non_finite_tokens(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '+' || c == '.'))
        .filter(|t| {
            let t = t.trim_start_matches(['-', '+']);
            t == "NaN" || t == "inf" || t == "Infinity" || t == "nan"
        })
        .map(str::to_string)
        .collect()
}

/// Keys that hold a number somewhere in `v`.
fn number_keys(v: &serde_json::Value, out: &mut BTreeSet<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                if x.is_number() {
                    out.insert(k.clone());
                }
                number_keys(x, out);
            }
        }
        serde_json::Value::Array(a) => a.iter().for_each(|x| number_keys(x, out)),
        _ => {}
    }
}

/// Numbers documented as null where undefined (docs/strength.md): a check's safety factor for a zero
/// demand, its margin for a zero limit.
const NULLABLE: [&str; 2] = ["margin", "safety_factor"];

/// Paths of nulls under a key that holds a number in the reference document.
fn nulls_for_numbers(
    v: &serde_json::Value,
    numbers: &BTreeSet<String>,
    path: &str,
    out: &mut Vec<String>,
) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let p = format!("{path}.{k}");
                if x.is_null() && numbers.contains(k) && !NULLABLE.contains(&k.as_str()) {
                    out.push(p.clone());
                }
                nulls_for_numbers(x, numbers, &p, out);
            }
        }
        serde_json::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                nulls_for_numbers(x, numbers, &format!("{path}[{i}]"), out);
            }
        }
        _ => {}
    }
}

fn assert_clean(what: &str, text: &str, reference_json: Option<&str>) {
    let bad = non_finite_tokens(text);
    assert!(bad.is_empty(), "{what}: {bad:?} in\n{text}");
    if let Some(reference) = reference_json {
        let (Ok(r), Ok(v)) = (
            serde_json::from_str::<serde_json::Value>(reference),
            serde_json::from_str::<serde_json::Value>(text),
        ) else {
            return;
        };
        let mut numbers = BTreeSet::new();
        number_keys(&r, &mut numbers);
        let mut nulls = Vec::new();
        nulls_for_numbers(&v, &numbers, "", &mut nulls);
        assert!(nulls.is_empty(), "{what}: null for a number at {nulls:?}");
    }
}

/// The commands whose output is checked, on the reference design with one field changed.
const COMMANDS: [&[&str]; 7] = [
    &["check", "--format", "json"],
    &["optimize", "--format", "json"],
    &["optimize"],
    &["check"],
    &["cam", "--format", "json"],
    &["cam", "--format", "csv"],
    &["study", "step-length", "--format", "json"],
];

#[test]
fn no_output_carries_a_non_finite_number() {
    let design = "designs/reference_exact.toml";
    for (field, value) in EDGE_DESIGNS {
        let set = format!("{field}={value}");
        for command in COMMANDS {
            let mut args = command.to_vec();
            let at = if args[0] == "study" { 2 } else { 1 };
            args.insert(at, design);
            let reference = gaitcam(&args);
            args.extend(["--set", &set]);
            let o = gaitcam(&args);
            let what = format!("{args:?}");
            if o.code == 2 {
                // Refused: only as a design error that names the field.
                assert!(
                    o.stderr.contains(field),
                    "{what}: exit 2 without naming {field}: {}",
                    o.stderr
                );
                continue;
            }
            assert!(o.code == 0 || o.code == 1, "{what}: {}", o.stderr);
            assert_clean(
                &format!("{what} stdout"),
                &o.stdout,
                Some(&reference.stdout),
            );
            assert_clean(&format!("{what} stderr"), &o.stderr, None);
        }
        // The main job's files.
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("run");
        let o = gaitcam(&["run", design, "--set", &set, "--out", out.to_str().unwrap()]);
        if o.code == 2 {
            assert!(o.stderr.contains(field), "run {set}: {}", o.stderr);
            continue;
        }
        assert!(o.code == 0 || o.code == 1, "run {set}: {}", o.stderr);
        assert_clean(&format!("run {set} stdout"), &o.stdout, None);
        for file in files_in(&out) {
            let name = file.display().to_string();
            if name.ends_with(".json") || name.ends_with(".csv") {
                let text = std::fs::read_to_string(&file).unwrap();
                assert_clean(&name, &text, None);
            }
        }
    }
}
