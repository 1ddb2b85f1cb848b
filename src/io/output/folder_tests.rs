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
    assert!(manifest.contains("design a"), "{manifest}");
    // sha256("a") and one byte.
    let sha_a = "ca978112ca1bbdcafac231b39a23dc4da786eff8147c4e72b9807785afee48bb";
    assert!(
        manifest.contains(&format!("\n{sha_a} 1 drawings/hip_cam_left_mm.dxf\n")),
        "{manifest}"
    );
    // The infeasible re-run writes two files: nothing else of the first run may remain.
    replace_folder(
        &out,
        &[file("design.json", "b"), file("cam.json", "b")],
        "b",
    )
    .unwrap();
    assert_eq!(tree(&out), [MARKER_FILE, "cam.json", "design.json"]);
    assert_eq!(std::fs::read(out.join("cam.json")).unwrap(), b"b");
    // Beside the folder: nothing, neither a lock file nor a temporary folder.
    assert_eq!(
        tree(&dir.path().join("outputs")),
        [
            "design/",
            "design/.gaitcam-run",
            "design/cam.json",
            "design/design.json"
        ]
    );
}

/// Issue 25 item 1: `echo notes > scratch/notes.txt; mkdir scratch/cad`, then a re-run deleted both.
#[test]
fn rerun_keeps_a_users_file_and_refuses_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("scratch");
    replace_folder(&out, &run_a(), "a").unwrap();
    std::fs::write(out.join("notes.txt"), "notes").unwrap();
    let before = tree(dir.path());
    let e = replace_folder(&out, &run_a(), "a again").unwrap_err();
    assert!(
        matches!(&e, WriteError::NotOurs { entry, why: Foreign::Unlisted, .. } if entry == "notes.txt"),
        "{e}"
    );
    let text = e.to_string();
    assert!(
        text.contains("notes.txt was not written by gaitcam")
            && text.contains("nothing was deleted: move it out, or choose another output folder"),
        "{text}"
    );
    assert_eq!(tree(dir.path()), before);
    assert!(matches!(
        check_replaceable(&out),
        Err(WriteError::NotOurs { .. })
    ));

    // A folder of the user's (empty, or with files), in the run folder or inside one of its folders.
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    for cad in ["cad", "drawings/cad"] {
        std::fs::create_dir(out.join(cad)).unwrap();
        let e = replace_folder(&out, &run_a(), "a again").unwrap_err();
        assert!(
            matches!(&e, WriteError::NotOurs { entry, why: Foreign::Folder, .. } if entry == cad),
            "{e}"
        );
        assert!(out.join(cad).is_dir());
        std::fs::remove_dir(out.join(cad)).unwrap();
    }
    // Once the user's entries are gone, the folder is ours again.
    replace_folder(&out, &run_a(), "a again").unwrap();
}

/// Issue 25 item 19: a drawing hand-edited in CAD, in a run folder, was deleted by the next run.
#[test]
fn a_changed_file_of_the_manifest_is_refused_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    replace_folder(&out, &run_a(), "a").unwrap();
    let drawing = out.join("drawings/hip_cam_left_mm.dxf");
    // The same size ("a" -> "b"), then another size: either way a change.
    for edit in ["b", "edited in CAD"] {
        std::fs::write(&drawing, edit).unwrap();
        let e = replace_folder(&out, &run_a(), "a").unwrap_err();
        assert!(
            matches!(&e, WriteError::NotOurs { entry, why: Foreign::Changed, .. }
                if entry == "drawings/hip_cam_left_mm.dxf"),
            "{e}"
        );
        assert!(
            e.to_string().contains("has changed since gaitcam wrote it"),
            "{e}"
        );
        assert_eq!(std::fs::read_to_string(&drawing).unwrap(), edit);
    }
}

/// A file of the manifest that the user deleted is no reason to refuse: nothing of the user's is lost.
#[test]
fn a_file_deleted_from_a_run_folder_does_not_stop_the_next_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    replace_folder(&out, &run_a(), "a").unwrap();
    std::fs::remove_file(out.join("drawings/hip_cam_left_mm.dxf")).unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    assert!(out.join("drawings/hip_cam_left_mm.dxf").is_file());
}

#[cfg(unix)]
#[test]
fn a_symbolic_link_in_a_run_folder_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    replace_folder(&out, &run_a(), "a").unwrap();
    // In place of a file of the manifest: the link, not its target, is what the folder holds.
    std::fs::remove_file(out.join("cam.json")).unwrap();
    std::fs::write(dir.path().join("cam.json"), "a").unwrap();
    std::os::unix::fs::symlink(dir.path().join("cam.json"), out.join("cam.json")).unwrap();
    let e = replace_folder(&out, &run_a(), "a").unwrap_err();
    assert!(
        matches!(&e, WriteError::NotOurs { entry, why: Foreign::NotRegular("a symbolic link"), .. }
            if entry == "cam.json"),
        "{e}"
    );
    assert!(std::fs::symlink_metadata(out.join("cam.json"))
        .unwrap()
        .file_type()
        .is_symlink());
}

#[test]
fn a_marker_that_is_not_a_manifest_this_gaitcam_can_check_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    replace_folder(&out, &run_a(), "a").unwrap();
    let marker = out.join(MARKER_FILE);
    let good = std::fs::read_to_string(&marker).unwrap();
    let older = "# gaitcam run folder (design a): the next `gaitcam run` to this folder replaces it whole; keep no other files here.\ndesign.json\ncam.json\ndrawings/hip_cam_left_mm.dxf\n";
    for (text, says) in [
        (older, "an older gaitcam wrote it"),
        ("my notes\n", "not a gaitcam manifest"),
        (&good.replace(" 1 cam.json", " x cam.json"), "line "),
        (
            &good.replace("1 cam.json", "1 ../cam.json"),
            "not a file inside the folder",
        ),
    ] {
        std::fs::write(&marker, text).unwrap();
        let e = replace_folder(&out, &run_a(), "a").unwrap_err();
        assert!(
            matches!(&e, WriteError::NotOurs { entry, why: Foreign::BadManifest(_), .. } if entry == MARKER_FILE),
            "{e}"
        );
        assert!(e.to_string().contains(says), "{e}");
        assert_eq!(std::fs::read_to_string(&marker).unwrap(), text);
    }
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
        matches!(&e, WriteError::NotOurs { entry, why: Foreign::NoMarker, .. } if entry == "design.json"),
        "{e}"
    );
    assert!(e.to_string().contains("not a gaitcam run folder"), "{e}");
    assert_eq!(
        tree(dir.path()),
        [
            "mine/",
            "mine/design.json",
            "mine/drawings/",
            "mine/drawings/thesis.pdf"
        ]
    );
}

/// Issue 25 item 19: a folder without the marker whose files' names are a run's (a `report.html` of
/// the user's own, drawings) was replaced with exit 0.
#[test]
fn a_folder_without_marker_holding_a_users_report_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("report.html"), "my own report").unwrap();
    let run = [file("design.json", "a"), file("report.html", "generated")];
    let e = replace_folder(&out, &run, "a").unwrap_err();
    assert!(
        matches!(&e, WriteError::NotOurs { entry, why: Foreign::NoMarker, .. } if entry == "report.html"),
        "{e}"
    );
    assert_eq!(
        std::fs::read_to_string(out.join("report.html")).unwrap(),
        "my own report"
    );
    assert_eq!(tree(dir.path()), ["o/", "o/report.html"]);
}

#[test]
fn an_empty_folder_of_its_own_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir_all(out.join("notes")).unwrap();
    let e = replace_folder(&out, &run_a(), "a").unwrap_err();
    assert!(
        matches!(&e, WriteError::NotOurs { entry, .. } if entry == "notes"),
        "{e}"
    );
    assert!(out.join("notes").is_dir());
}

#[test]
fn an_empty_folder_is_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir(&out).unwrap();
    check_replaceable(&out).unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    assert!(out.join(MARKER_FILE).is_file());
}

/// What a run killed with -9 leaves beside its folder: `.o.gaitcam-new-XXXXXX` (its marker, written
/// first, and the files up to the one it was writing, maybe half written) or, between the two renames,
/// `.o.gaitcam-old-XXXXXX` (the previous run's folder); an older gaitcam also left `.o.gaitcam-lock`.
#[test]
fn stale_temporary_folders_of_killed_runs_are_removed_and_others_kept() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let stale_new = dir.path().join(".o.gaitcam-new-AbC123");
    let stale_old = dir.path().join(".o.gaitcam-old-xYz789");
    let older_new = dir.path().join(".o.gaitcam-new-OLD123");
    let empty_new = dir.path().join(".o.gaitcam-new-000000");
    let not_ours = dir.path().join(".o.gaitcam-new-keepme"); // no marker, not empty
    let with_mine = dir.path().join(".o.gaitcam-old-mine00"); // a marker, and a file it does not list
    let other_target = dir.path().join(".o2.gaitcam-new-AbC123");
    for d in [
        &stale_new,
        &stale_old,
        &older_new,
        &not_ours,
        &with_mine,
        &other_target,
        &empty_new,
    ] {
        std::fs::create_dir(d).unwrap();
    }
    let full = [file("cam.json", "complete"), file("drawings/a.dxf", "d")];
    let manifest = super::manifest::manifest_text("a", &full);
    for d in [&stale_new, &stale_old, &with_mine, &other_target] {
        std::fs::write(d.join(MARKER_FILE), &manifest).unwrap();
        std::fs::write(d.join("cam.json"), "half").unwrap();
    }
    std::fs::create_dir(stale_old.join("drawings")).unwrap();
    std::fs::write(stale_old.join("drawings/a.dxf"), "d").unwrap();
    std::fs::write(
        older_new.join(MARKER_FILE),
        "# gaitcam run folder (design a): the next `gaitcam run` to this folder replaces it whole; keep no other files here.\ncam.json\n",
    )
    .unwrap();
    std::fs::write(older_new.join("cam.json"), "half").unwrap();
    std::fs::write(not_ours.join("data.csv"), "mine").unwrap();
    std::fs::write(with_mine.join("mine.txt"), "mine").unwrap();
    let legacy_lock = dir.path().join(".o.gaitcam-lock");
    std::fs::write(&legacy_lock, "").unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    let left: Vec<PathBuf> = [
        &stale_new,
        &stale_old,
        &older_new,
        &empty_new,
        &not_ours,
        &with_mine,
        &other_target,
        &legacy_lock,
    ]
    .into_iter()
    .filter(|d| d.exists())
    .cloned()
    .collect();
    assert_eq!(left, [not_ours, with_mine.clone(), other_target]);
    // Of the folder holding a file it does not list, only that file is left.
    assert_eq!(tree(&with_mine), ["mine.txt"]);
}

/// Issue 25 item 1: `.<name>.gaitcam-lock` was left beside every output folder, refused runs included.
#[test]
fn no_lock_file_is_left_beside_the_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    replace_folder(&out, &run_a(), "a").unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    std::fs::write(out.join("notes.txt"), "notes").unwrap();
    assert!(replace_folder(&out, &run_a(), "a").is_err());
    let beside = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect::<Vec<_>>();
    assert_eq!(beside, ["o"]);
}

/// The lock is the folder that holds the target: a write waits while another holds it.
#[test]
fn a_write_waits_for_the_lock_on_the_folder_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let held = std::fs::File::open(dir.path()).unwrap();
    fs4::FileExt::lock(&held).unwrap();
    let writer = std::thread::spawn(move || replace_folder(&out, &run_a(), "a").map(|_| ()));
    std::thread::sleep(std::time::Duration::from_millis(300));
    assert!(!writer.is_finished(), "the write did not wait for the lock");
    assert!(!dir.path().join("o").exists());
    fs4::FileExt::unlock(&held).unwrap();
    writer.join().unwrap().unwrap();
    assert!(dir.path().join("o").join(MARKER_FILE).is_file());
}

/// Issue 25 item 19: `gaitcam run out/reference_exact_optimized.toml --out out` deleted its own design.
#[test]
fn inputs_inside_the_folder_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    replace_folder(&out, &[file("d_optimized.toml", "x")], "a").unwrap();
    let inside = out.join("d_optimized.toml");
    let outside = dir.path().join("data.csv");
    std::fs::write(&outside, "x").unwrap();
    refuse_inputs_inside(&out, std::slice::from_ref(&outside)).unwrap();
    // Written relative to another folder, or through `out/.`.
    for (folder, input) in [
        (out.clone(), dir.path().join("out/../out/d_optimized.toml")),
        (out.join("."), inside.clone()),
    ] {
        let e = refuse_inputs_inside(&folder, &[outside.clone(), input.clone()]).unwrap_err();
        assert!(
            matches!(&e, WriteError::InputInside { input: i, .. } if *i == input),
            "{e}"
        );
        assert!(e.to_string().contains("an input of this run"), "{e}");
    }
    #[cfg(unix)]
    {
        let link = dir.path().join("link.toml");
        std::os::unix::fs::symlink(&inside, &link).unwrap();
        assert!(refuse_inputs_inside(&out, &[link]).is_err());
    }
    // A folder that does not exist yet holds nothing.
    refuse_inputs_inside(&dir.path().join("new"), &[inside]).unwrap();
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
    // Nor a folder it made to hold the target.
    assert!(replace_folder(&dir.path().join("new/deeper/o"), &clash, "b").is_err());
    assert_eq!(tree(dir.path()), before);
}

#[test]
fn names_outside_the_folder_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    for bad in ["../x", "/etc/x", "", ".", "a/../b", MARKER_FILE, "a\nb"] {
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

/// A run killed while it wrote its marker (the first file of a new folder) leaves a temporary folder
/// holding a half manifest alone: the next run removes it (`export_force_replaces_the_set_whole` found
/// one left after its kills), whether or not its first lines parse; a file it does not list stays.
#[test]
fn a_temporary_folder_holding_a_half_written_marker_alone_is_removed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let half = dir.path().join(".o.gaitcam-new-Half01");
    let half_and_more = dir.path().join(".o.gaitcam-new-Half02");
    let full = [file("cam.json", "complete")];
    let manifest = super::manifest::manifest_text("a", &full);
    let empty_marker = dir.path().join(".o.gaitcam-new-Half03");
    for (d, cut) in [(&half, 3), (&half_and_more, 3), (&empty_marker, usize::MAX)] {
        std::fs::create_dir(d).unwrap();
        let bytes = manifest.len().checked_div(cut).unwrap_or(0);
        std::fs::write(d.join(MARKER_FILE), &manifest[..bytes]).unwrap();
    }
    std::fs::write(half_and_more.join("mine.txt"), "mine").unwrap();
    replace_folder(&out, &run_a(), "a").unwrap();
    assert!(!half.exists(), "the half-written temporary folder stays");
    assert!(
        !empty_marker.exists(),
        "the folder with an empty marker stays"
    );
    assert!(half_and_more.join("mine.txt").is_file());
}
