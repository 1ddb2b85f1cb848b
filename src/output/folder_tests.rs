//! One run's folder: replaced whole, only when it is ours, stale temporary folders removed.

use super::*;
use std::path::{Path, PathBuf};

fn file(name: &str, text: &str) -> OutputFile {
    OutputFile {
        name: name.into(),
        bytes: text.as_bytes().to_vec(),
    }
}

/// Every entry under `dir`, relative, sorted (folders end in `/`).
fn tree(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            let rel = p.strip_prefix(root).unwrap().to_string_lossy().to_string();
            if e.file_type().unwrap().is_dir() {
                out.push(format!("{rel}/"));
                walk(root, &p, out);
            } else {
                out.push(rel);
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

fn run_a() -> Vec<OutputFile> {
    vec![
        file("design.json", "a"),
        file("cam.json", "a"),
        file("drawings/hip_cam_left_mm.dxf", "a"),
    ]
}

#[test]
fn a_smaller_run_leaves_no_file_of_the_previous_one() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("outputs/design");
    let written = replace_folder(&out, &run_a(), "design a").unwrap();
    assert_eq!(written[2], out.join("drawings/hip_cam_left_mm.dxf"));
    assert_eq!(
        tree(&out),
        [
            MARKER_FILE,
            "cam.json",
            "design.json",
            "drawings/",
            "drawings/hip_cam_left_mm.dxf"
        ]
    );
    let manifest = std::fs::read_to_string(out.join(MARKER_FILE)).unwrap();
    assert!(manifest.contains("design a") && manifest.contains("drawings/hip_cam_left_mm.dxf\n"));
    // The infeasible re-run writes two files: nothing else of the first run may remain.
    replace_folder(
        &out,
        &[file("design.json", "b"), file("cam.json", "b")],
        "b",
    )
    .unwrap();
    assert_eq!(tree(&out), [MARKER_FILE, "cam.json", "design.json"]);
    assert_eq!(std::fs::read(out.join("cam.json")).unwrap(), b"b");
    // Beside the folder: only the lock file, no temporary folder.
    assert_eq!(
        tree(&dir.path().join("outputs")),
        [
            ".design.gaitcam-lock",
            "design/",
            "design/.gaitcam-run",
            "design/cam.json",
            "design/design.json"
        ]
    );
}

#[test]
fn a_folder_that_is_not_ours_is_refused_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("mine");
    std::fs::create_dir_all(out.join("drawings")).unwrap();
    std::fs::write(out.join("design.json"), "old").unwrap();
    std::fs::write(out.join("drawings/thesis.pdf"), "precious").unwrap();
    let e = replace_folder(&out, &run_a(), "a").unwrap_err();
    assert!(
        matches!(&e, WriteError::NotOurs { foreign, .. } if foreign == "drawings/thesis.pdf"),
        "{e}"
    );
    assert!(e.to_string().contains("not a gaitcam run folder"), "{e}");
    assert_eq!(
        tree(&out),
        ["design.json", "drawings/", "drawings/thesis.pdf"]
    );
    assert_eq!(
        tree(dir.path()),
        [
            ".mine.gaitcam-lock",
            "mine/",
            "mine/design.json",
            "mine/drawings/",
            "mine/drawings/thesis.pdf"
        ]
    );
}

#[test]
fn an_empty_folder_of_its_own_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir_all(out.join("notes")).unwrap();
    let e = replace_folder(&out, &run_a(), "a").unwrap_err();
    assert!(
        matches!(&e, WriteError::NotOurs { foreign, .. } if foreign == "notes"),
        "{e}"
    );
    assert!(out.join("notes").is_dir());
}

#[test]
fn an_empty_folder_and_one_of_files_this_run_writes_are_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir(&out).unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    // An older gaitcam's folder (no marker), or `gaitcam export`'s drawings: only names this run writes.
    std::fs::remove_file(out.join(MARKER_FILE)).unwrap();
    replace_folder(&out, &run_a(), "a again").unwrap();
    assert!(out.join(MARKER_FILE).is_file());
}

#[test]
fn stale_temporary_folders_of_killed_runs_are_removed_and_others_kept() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let stale_new = dir.path().join(".o.gaitcam-new-AbC123");
    let stale_old = dir.path().join(".o.gaitcam-old-xYz789");
    let empty_new = dir.path().join(".o.gaitcam-new-000000");
    let not_ours = dir.path().join(".o.gaitcam-new-keepme"); // no marker, not empty
    let other_target = dir.path().join(".o2.gaitcam-new-AbC123");
    for d in [&stale_new, &stale_old, &not_ours, &other_target, &empty_new] {
        std::fs::create_dir(d).unwrap();
    }
    for d in [&stale_new, &stale_old, &other_target] {
        std::fs::write(d.join(MARKER_FILE), "").unwrap();
        std::fs::write(d.join("cam.json"), "half").unwrap();
    }
    std::fs::write(not_ours.join("data.csv"), "mine").unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    let left: Vec<PathBuf> = [&stale_new, &stale_old, &empty_new, &not_ours, &other_target]
        .into_iter()
        .filter(|d| d.exists())
        .cloned()
        .collect();
    assert_eq!(left, [not_ours, other_target]);
}

#[test]
fn a_failed_write_leaves_the_previous_folder_and_no_temporary_one() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    replace_folder(&out, &run_a(), "a").unwrap();
    let before = tree(dir.path());
    // A file and a folder of the same name: the second write fails part-way through the run.
    let clash = [file("x", "1"), file("x/y", "2")];
    assert!(replace_folder(&out, &clash, "b").is_err());
    assert_eq!(tree(dir.path()), before);
    assert_eq!(std::fs::read(out.join("cam.json")).unwrap(), b"a");
}

#[test]
fn names_outside_the_folder_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    for bad in ["../x", "/etc/x", "", ".", "a/../b", MARKER_FILE] {
        let e = replace_folder(&dir.path().join("o"), &[file(bad, "")], "a").unwrap_err();
        assert!(matches!(e, WriteError::BadName { .. }), "{bad}: {e}");
    }
    let twice = [file("a", ""), file("a", "")];
    assert!(replace_folder(&dir.path().join("o"), &twice, "a").is_err());
    assert!(!dir.path().join("o").exists());
}

#[test]
fn folder_paths_without_a_name_or_too_long_are_refused() {
    for p in [".", "..", "/", "a/.."] {
        assert!(
            matches!(
                check_folder_target(Path::new(p)),
                Err(WriteError::BadFolder { .. })
            ),
            "{p}"
        );
    }
    let longest = "n".repeat(255 - FOLDER_NAME_EXTRA_BYTES);
    assert!(check_folder_target(&std::env::temp_dir().join(&longest)).is_ok());
    let e = check_folder_target(&std::env::temp_dir().join(format!("{longest}n"))).unwrap_err();
    assert!(e.to_string().contains("at most 235 are allowed"), "{e}");
}

#[test]
fn the_longest_allowed_name_can_be_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("n".repeat(255 - FOLDER_NAME_EXTRA_BYTES));
    replace_folder(&out, &run_a(), "a").unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    assert!(out.join(MARKER_FILE).is_file());
}

#[cfg(unix)]
#[test]
fn symlinked_or_file_targets_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real");
    std::fs::create_dir(&real).unwrap();
    let link = dir.path().join("link");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let e = replace_folder(&link, &run_a(), "a").unwrap_err();
    assert!(
        matches!(
            e,
            WriteError::NotRegular {
                kind: "a symbolic link",
                ..
            }
        ),
        "{e}"
    );
    let f = dir.path().join("f");
    std::fs::write(&f, "x").unwrap();
    assert!(matches!(
        replace_folder(&f, &run_a(), "a"),
        Err(WriteError::BadFolder { .. })
    ));
    assert!(tree(&real).is_empty());
    assert_eq!(std::fs::read(&f).unwrap(), b"x");
}

/// `dir/x/.` names the folder `dir/x`: it is the one replaced (a rename onto `dir/x/.` fails), and a
/// symbolic link written as `link/.` is still a link.
#[cfg(unix)]
#[test]
fn a_trailing_dot_names_the_folder_before_it() {
    let dir = tempfile::tempdir().unwrap();
    let dotted = dir.path().join("x/.");
    replace_folder(&dotted, &run_a(), "a").unwrap();
    replace_folder(&dotted, &run_a(), "a").unwrap();
    assert!(dir.path().join("x").join(MARKER_FILE).is_file());
    let real = dir.path().join("real");
    std::fs::create_dir(&real).unwrap();
    std::os::unix::fs::symlink(&real, dir.path().join("link")).unwrap();
    let e = replace_folder(&dir.path().join("link/."), &run_a(), "a").unwrap_err();
    assert!(
        matches!(
            e,
            WriteError::NotRegular {
                kind: "a symbolic link",
                ..
            }
        ),
        "{e}"
    );
}
