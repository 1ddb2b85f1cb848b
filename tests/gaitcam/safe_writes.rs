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

/// `bash -c 'trap "" XFSZ; ulimit -f KIB; exec gaitcam ARGS'`: every file gaitcam writes is limited to
/// `limit_kib` KiB, a write past it fails with EFBIG (the signal ignored), as on a full disk.
#[cfg(unix)]
fn gaitcam_with_file_limit(limit_kib: u64, args: &[&str]) -> Run {
    let out = std::process::Command::new("bash")
        .arg("-c")
        .arg("trap '' XFSZ; ulimit -f \"$1\"; shift; exec \"$@\"")
        .arg("bash")
        .arg(limit_kib.to_string())
        .arg(env!("CARGO_BIN_EXE_gaitcam"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("bash runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).to_string(),
        stderr: String::from_utf8_lossy(&out.stderr).to_string(),
    }
}

/// Every file under `dir` with its bytes, by relative path.
fn contents(dir: &Path) -> std::collections::BTreeMap<std::path::PathBuf, Vec<u8>> {
    files_in(dir)
        .into_iter()
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p.strip_prefix(dir).unwrap().to_path_buf(), bytes)
        })
        .collect()
}

/// The files of the manifest in the order written, with their sizes.
fn written_sizes(dir: &Path) -> Vec<(String, u64)> {
    std::fs::read_to_string(dir.join(".gaitcam-run"))
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let mut parts = l.splitn(3, ' ').skip(1);
            let size = parts.next().unwrap().parse().unwrap();
            (parts.next().unwrap().to_string(), size)
        })
        .collect()
}

/// Issue 25 item 19: `cam --plot DIR` and `simulate --plot DIR` wrote their files one by one, so a
/// full disk left a partial set (new files beside old ones). Now the set is written whole, or the
/// previous folder (or nothing) stays, with no temporary folder beside it.
#[cfg(unix)]
#[test]
fn a_plot_set_is_written_whole_or_not_at_all() {
    let commands: [(&str, &[&str], &[&str]); 2] = [
        (
            "cam",
            &["cam", "designs/reference_exact.toml", "--quiet"],
            &["--samples", "180"],
        ),
        (
            "simulate",
            &["simulate", "designs/reference_exact.toml", "--quiet"],
            &["--strides", "4"],
        ),
    ];
    for (what, args, other) in commands {
        let dir = tempfile::tempdir().unwrap();
        let plots = dir.path().join("plots");
        let plot_args = |extra: &[&str]| {
            let mut v = args.to_vec();
            v.extend_from_slice(&["--plot", plots.to_str().unwrap()]);
            v.extend_from_slice(extra);
            v.into_iter().map(str::to_string).collect::<Vec<_>>()
        };
        let run = |extra: &[&str], limit: Option<u64>| {
            let owned = plot_args(extra);
            let a: Vec<&str> = owned.iter().map(String::as_str).collect();
            match limit {
                Some(kib) => gaitcam_with_file_limit(kib, &a),
                None => gaitcam(&a),
            }
        };
        let first = run(&[], None);
        assert!(first.code <= 1, "{what}: {}", first.stderr);
        let previous = contents(&plots);
        // A limit that the first file written fits in, and a later one does not.
        let sizes = written_sizes(&plots);
        let limit_kib = sizes[0].1.div_ceil(1024).max(1);
        assert!(
            sizes[1..].iter().any(|(_, s)| *s > 1024 * limit_kib),
            "{what}: no file larger than {limit_kib} KiB after the first: {sizes:?}"
        );
        // Over the previous set (another sampling: other bytes), then into a new folder.
        let failed = run(other, Some(limit_kib));
        assert_eq!(failed.code, 2, "{what}: {}", failed.stderr);
        assert!(
            failed.stderr.contains("File too large"),
            "{what}: {}",
            failed.stderr
        );
        assert_eq!(
            contents(&plots),
            previous,
            "{what}: the previous set, whole"
        );
        std::fs::remove_dir_all(&plots).unwrap();
        let failed = run(other, Some(limit_kib));
        assert_eq!(failed.code, 2, "{what}: {}", failed.stderr);
        assert!(files_in(dir.path()).is_empty(), "{what}: nothing written");
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().flatten().collect();
        assert!(left.is_empty(), "{what}: no temporary folder: {left:?}");
        // Without the limit, the new set replaces the folder whole.
        assert!(run(other, None).code <= 1);
        assert_ne!(contents(&plots), previous, "{what}");
    }
}

/// A plot folder holding a file of the user's is refused, as `run`'s is, and the file kept.
#[test]
fn a_plot_folder_holding_a_users_file_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let plots = dir.path().join("plots");
    std::fs::create_dir(&plots).unwrap();
    std::fs::write(plots.join("cam_profile_left.svg"), "<svg>mine</svg>").unwrap();
    for args in [
        &["cam", "--quiet", "--plot"][..],
        &["simulate", "--quiet", "--plot"][..],
    ] {
        let mut a = args.to_vec();
        a.push(plots.to_str().unwrap());
        let r = gaitcam(&a);
        assert_eq!(r.code, 2, "{args:?}: {}", r.stderr);
        assert!(
            r.stderr.contains("cam_profile_left.svg is not gaitcam's"),
            "{}",
            r.stderr
        );
    }
    assert_eq!(
        std::fs::read_to_string(plots.join("cam_profile_left.svg")).unwrap(),
        "<svg>mine</svg>"
    );
    assert_eq!(files_in(dir.path()).len(), 1);
}
