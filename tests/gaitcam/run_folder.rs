//! `gaitcam run`: one run, one consistent folder. The folder is swapped in whole, so a re-run leaves no
//! file of the previous design, a killed run leaves the previous complete folder, concurrent runs do
//! not mix files, and a folder that holds anything gaitcam did not write (by its manifest), or the
//! run's own inputs, is refused, not deleted; no lock file is left beside it.

use crate::common::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

const MARKER: &str = ".gaitcam-run";

fn run_args<'a>(design: &'a str, out: &'a Path, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["run", design, "--quiet", "--out", out.to_str().unwrap()];
    v.extend_from_slice(extra);
    v
}

/// Every file under `dir` with its bytes, by relative path.
fn contents(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    files_in(dir)
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p.strip_prefix(dir).unwrap().to_path_buf(), bytes)
        })
        .collect()
}

/// The files the folder's manifest lists (`<sha256> <bytes> <name>`), plus the manifest itself.
fn manifest_files(dir: &Path) -> Vec<PathBuf> {
    let text = std::fs::read_to_string(dir.join(MARKER)).unwrap();
    let mut v: Vec<PathBuf> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| PathBuf::from(l.splitn(3, ' ').nth(2).unwrap()))
        .collect();
    v.push(PathBuf::from(MARKER));
    v.sort();
    v
}

/// Temporary folders (and lock files) of runs beside `out`.
fn temporaries(out: &Path) -> Vec<String> {
    let prefix = format!(".{}.gaitcam-", out.file_name().unwrap().to_string_lossy());
    beside(out)
        .into_iter()
        .filter(|n| n.starts_with(&prefix))
        .collect()
}

/// Every name in the folder that holds `out`, sorted.
fn beside(out: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

#[test]
fn killed_then_infeasible_reruns_leave_one_complete_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    let design = "designs/thesis_foot_release.toml";
    let first = gaitcam(&run_args(design, &out, &[]));
    assert_eq!(first.code, 0, "{}", first.stderr);
    let complete = contents(&out);
    assert_eq!(
        complete.keys().cloned().collect::<Vec<_>>(),
        manifest_files(&out)
    );
    assert!(complete.contains_key(Path::new("drawings/hip_cam_left_mm.dxf")));

    // kill -9 while the run writes its files: the previous folder stays complete.
    let mut child = Command::new(env!("CARGO_BIN_EXE_gaitcam"))
        .args(run_args(design, &out, &[]))
        .current_dir(repo())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    loop {
        if !temporaries(&out).is_empty() || child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_micros(200));
    }
    let _ = child.kill();
    let _ = child.wait();
    let killed_while_writing = !temporaries(&out).is_empty();
    eprintln!("killed while writing: {killed_while_writing}");
    // Either the kill came before the swap (the previous folder) or after it (the same bytes again).
    assert_eq!(contents(&out), complete);

    // A re-run that turns infeasible: no file of the previous design remains, nor a temporary folder.
    let infeasible = gaitcam(&run_args(design, &out, &["--set", "hip-cam.r3=1 in"]));
    assert_eq!(infeasible.code, 1, "{}", infeasible.stderr);
    assert!(
        infeasible.stdout.contains("INFEASIBLE"),
        "{}",
        infeasible.stdout
    );
    let now = contents(&out);
    assert_eq!(
        now.keys().cloned().collect::<Vec<_>>(),
        manifest_files(&out)
    );
    assert!(!now.contains_key(Path::new("drawings/hip_cam_left_mm.dxf")));
    assert!(!now.contains_key(Path::new("cam_points_left.csv")));
    assert!(now.len() < complete.len());
    assert_eq!(temporaries(&out), Vec::<String>::new());
}

#[test]
fn concurrent_runs_to_one_folder_do_not_mix() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("shared");
    let spawn = |design: &str| {
        Command::new(env!("CARGO_BIN_EXE_gaitcam"))
            .args(run_args(design, &out, &[]))
            .current_dir(repo())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let a = spawn("designs/thesis_foot_release.toml");
    let b = spawn("designs/reference_exact.toml");
    for child in [a, b] {
        let o = child.wait_with_output().unwrap();
        assert!(
            matches!(o.status.code(), Some(0 | 1)),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    // The folder is one run's, whole: the manifest's files and nothing else, all of one design.
    let files = contents(&out);
    assert_eq!(
        files.keys().cloned().collect::<Vec<_>>(),
        manifest_files(&out)
    );
    let manifest = String::from_utf8(files[Path::new(MARKER)].clone()).unwrap();
    let design: serde_json::Value =
        serde_json::from_slice(&files[Path::new("design.json")]).unwrap();
    let name = design["name"].as_str().unwrap();
    assert!(manifest.contains(&format!("design {name},")), "{manifest}");
    let optimized = files
        .keys()
        .filter(|p| p.to_string_lossy().ends_with("_optimized.toml"))
        .collect::<Vec<_>>();
    assert_eq!(
        optimized,
        [&PathBuf::from(format!("{name}_optimized.toml"))]
    );
    assert_eq!(temporaries(&out), Vec::<String>::new());
}

#[test]
fn a_folder_that_is_not_a_run_folder_is_refused_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("thesis");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("chapter3.tex"), "precious").unwrap();
    let r = gaitcam(&run_args(
        "designs/thesis_foot_release.toml",
        &out,
        &["--set", "hip-cam.r3=1 in"],
    ));
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("is not a gaitcam run folder") && r.stderr.contains("chapter3.tex"),
        "{}",
        r.stderr
    );
    assert_eq!(contents(&out).len(), 1);
    assert_eq!(temporaries(&out), Vec::<String>::new());
}

#[test]
fn out_without_a_folder_name_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let r = gaitcam_in(dir.path(), &["run", "--quiet", "--out", "."]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("must end in a folder name"),
        "{}",
        r.stderr
    );
    assert!(files_in(dir.path()).is_empty());
}

/// Issue 25 item 1: `gaitcam run designs/reference_exact.toml --out scratch; echo notes >
/// scratch/notes.txt; mkdir scratch/cad; gaitcam run ... --out scratch` left neither, with exit 0.
/// Item 19: a drawing hand-edited in CAD was deleted too. Each is refused, before any work, naming it.
#[test]
fn rerun_keeps_a_users_file_and_refuses_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("scratch");
    let design = "designs/reference_exact.toml";
    let first = gaitcam(&run_args(design, &out, &[]));
    assert_eq!(first.code, 0, "{}", first.stderr);
    assert_eq!(beside(&out), ["scratch"], "no lock file beside the folder");
    std::fs::write(out.join("notes.txt"), "notes\n").unwrap();
    std::fs::create_dir(out.join("cad")).unwrap();
    let before = contents(&out);
    let refused = |entry: &str, why: &str| {
        let r = gaitcam(&run_args(design, &out, &[]));
        assert_eq!(r.code, 2, "{}", r.stderr);
        let named = out.join(entry).display().to_string();
        assert!(
            r.stderr.contains(&format!("{named} {why}"))
                && r.stderr.contains("nothing was deleted: move it out"),
            "{}",
            r.stderr
        );
        assert_eq!(beside(&out), ["scratch"], "nothing left beside the folder");
    };
    refused("cad", "is a folder that gaitcam did not write");
    std::fs::remove_dir(out.join("cad")).unwrap();
    refused("notes.txt", "was not written by gaitcam");
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    let drawing = out.join("drawings/hip_cam_left_mm.dxf");
    let mut edited = std::fs::read(&drawing).unwrap();
    edited.extend_from_slice(b"999\nEOF\n");
    std::fs::write(&drawing, &edited).unwrap();
    refused(
        "drawings/hip_cam_left_mm.dxf",
        "has changed since gaitcam wrote it",
    );
    let mut now = contents(&out);
    assert_eq!(
        now.remove(Path::new("drawings/hip_cam_left_mm.dxf")),
        Some(edited)
    );
    let mut was = before;
    was.remove(Path::new("notes.txt"));
    was.remove(Path::new("drawings/hip_cam_left_mm.dxf"));
    assert_eq!(now, was, "nothing else changed");
}

/// Issue 25 item 19: a folder without gaitcam's marker whose files' names were a run's (a report.html
/// of the user's own, a drawing edited in CAD) was replaced with exit 0.
#[test]
fn a_folder_without_marker_holding_a_users_report_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("study");
    std::fs::create_dir_all(out.join("drawings")).unwrap();
    std::fs::write(out.join("report.html"), "<p>my own report</p>").unwrap();
    std::fs::write(out.join("drawings/hip_cam_left_mm.dxf"), "0\nEOF\n").unwrap();
    let before = contents(&out);
    let r = gaitcam(&run_args("designs/reference_exact.toml", &out, &[]));
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("is not a gaitcam run folder") && r.stderr.contains("drawings"),
        "{}",
        r.stderr
    );
    assert_eq!(contents(&out), before);
    assert_eq!(beside(&out), ["study"]);
}

/// Issue 25 item 19: `gaitcam run out/reference_exact_optimized.toml --out out` deleted the very
/// design file it was started from; a design reading its gait data from the folder is refused too.
#[test]
fn run_refuses_a_design_inside_its_output_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let first = gaitcam(&run_args("designs/reference_exact.toml", &out, &[]));
    assert_eq!(first.code, 0, "{}", first.stderr);
    let before = contents(&out);
    let optimized = out.join("reference_exact_optimized.toml");
    assert!(before.contains_key(Path::new("reference_exact_optimized.toml")));
    // Also when --out names the folder another way.
    for out_arg in [out.clone(), dir.path().join("out/../out")] {
        let r = gaitcam(&run_args(optimized.to_str().unwrap(), &out_arg, &[]));
        assert_eq!(r.code, 2, "{}", r.stderr);
        assert!(
            r.stderr.contains(&format!(
                "it holds {}, an input of this run",
                optimized.display()
            )),
            "{}",
            r.stderr
        );
        assert_eq!(contents(&out), before);
    }
    // A design outside the folder whose gait data lie inside it.
    std::fs::copy(
        repo().join("tests/data/hand_walk.mot"),
        dir.path().join("walk.mot"),
    )
    .unwrap();
    let data = out.join("walk.mot");
    std::fs::copy(repo().join("tests/data/hand_walk.mot"), &data).unwrap();
    let text = thesis_with("data = \"winter\"", "data = \"out/walk.mot\"")
        .replace("shift-samples = 25", "shift-samples = 13");
    let design = dir.path().join("walk.toml");
    std::fs::write(&design, text).unwrap();
    let r = gaitcam(&run_args(design.to_str().unwrap(), &out, &[]));
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(
        r.stderr.contains("walk.mot, an input of this run"),
        "{}",
        r.stderr
    );
    assert!(data.is_file());
    assert_eq!(beside(&out), ["out", "walk.mot", "walk.toml"]);
}
