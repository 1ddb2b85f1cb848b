//! Writes never replace what is not a regular file of ours: symbolic links (dangling too), FIFOs and
//! devices are refused, and left as they were.

use crate::common::*;
use std::path::Path;

#[cfg(unix)]
#[test]
fn fit_plot_to_a_symlink_or_fifo_is_refused_and_left_alone() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let victim = dir.path().join("victim.txt");
    std::fs::write(&victim, "keep").unwrap();
    let link = dir.path().join("link.svg");
    std::os::unix::fs::symlink(&victim, &link).unwrap();
    let fifo = dir.path().join("fifo.svg");
    mkfifo(&fifo);
    for (target, kind) in [(&link, "a symbolic link"), (&fifo, "a FIFO")] {
        let r = gaitcam(&["fit", "--quiet", "--plot", target.to_str().unwrap()]);
        assert_eq!(r.code, 2, "{}", r.stderr);
        assert!(
            r.stderr.contains(kind) && r.stderr.contains("refusing to replace it"),
            "{}",
            r.stderr
        );
    }
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo());
    let mut names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["fifo.svg", "link.svg", "victim.txt"],
        "no temporary file left"
    );
}

/// `/dev/full` is refused from its metadata, before anything is created in `/dev` (run as root, the old
/// code replaced the device node with an SVG).
#[cfg(unix)]
#[test]
fn fit_plot_to_a_device_is_refused_and_the_device_kept() {
    use std::os::unix::fs::FileTypeExt;
    let dev = Path::new("/dev/full");
    if !std::fs::symlink_metadata(dev).is_ok_and(|m| m.file_type().is_char_device()) {
        eprintln!("note: no /dev/full character device here, skipping");
        return;
    }
    let r = gaitcam(&["fit", "--quiet", "--plot", "/dev/full"]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("is a device"), "{}", r.stderr);
    assert!(std::fs::symlink_metadata(dev)
        .unwrap()
        .file_type()
        .is_char_device());
}

#[cfg(unix)]
#[test]
fn export_force_does_not_pass_a_dangling_symlink() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("drawings");
    std::fs::create_dir(&out).unwrap();
    let link = out.join("hip_cam_left_mm.dxf");
    let pointee = dir.path().join("elsewhere.dxf");
    std::os::unix::fs::symlink(&pointee, &link).unwrap();
    for force in [&[][..], &["--force"][..]] {
        let mut args = vec![
            "export",
            "designs/thesis_foot_release.toml",
            "--quiet",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(force);
        let r = gaitcam(&args);
        assert_eq!(r.code, 2, "{force:?}: {}", r.stderr);
        // Without --force the folder is an earlier export; with it, the link is not gaitcam's file.
        let why = if force.is_empty() {
            "exists; --force replaces it"
        } else {
            "hip_cam_left_mm.dxf"
        };
        assert!(r.stderr.contains(why), "{}", r.stderr);
    }
    assert!(!pointee.exists(), "the write did not go through the link");
    assert_eq!(files_in(&out), [link], "refused before writing anything");
}
