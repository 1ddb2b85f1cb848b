//! `gaitcam run`: one run, one consistent folder. The folder is swapped in whole, so a re-run leaves no
//! file of the previous design, a killed run leaves the previous complete folder, concurrent runs do
//! not mix files, and a folder that is not a gaitcam run folder is refused, not deleted.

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

/// The files the folder's manifest lists, plus the manifest itself.
fn manifest_files(dir: &Path) -> Vec<PathBuf> {
    let text = std::fs::read_to_string(dir.join(MARKER)).unwrap();
    let mut v: Vec<PathBuf> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(PathBuf::from)
        .collect();
    v.push(PathBuf::from(MARKER));
    v.sort();
    v
}

/// Temporary folders of runs beside `out`.
fn temporaries(out: &Path) -> Vec<String> {
    let prefix = format!(".{}.gaitcam-", out.file_name().unwrap().to_string_lossy());
    std::fs::read_dir(out.parent().unwrap())
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.starts_with(&prefix) && !n.ends_with("-lock"))
        .collect()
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
