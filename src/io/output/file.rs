//! One file, written atomically: an exclusively created temporary file in the target's folder
//! (tempfile), then renamed over the target.

use super::WriteError;
use crate::io::input::non_regular_kind;
use std::io::Write;
use std::path::Path;

/// Checks that `path` may be written: it does not exist, or it is a regular file (not a symbolic link,
/// even a dangling one, nor a device, FIFO, socket or folder) and `overwrite` is true. Reads metadata
/// only (`symlink_metadata`, which does not follow links).
pub fn check_target(path: &Path, overwrite: bool) -> Result<(), WriteError> {
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(WriteError::io(path)(e)),
        Ok(m) if !m.file_type().is_file() => Err(WriteError::NotRegular {
            path: path.to_path_buf(),
            kind: non_regular_kind(m.file_type()).unwrap_or("not a regular file"),
        }),
        Ok(_) if !overwrite => Err(WriteError::Exists {
            path: path.to_path_buf(),
        }),
        Ok(_) => Ok(()),
    }
}

/// Permissions of a new file: read and write for everyone the umask allows (as `File::create`).
fn builder<'a>() -> tempfile::Builder<'a, 'a> {
    let mut b = tempfile::Builder::new();
    b.prefix(".gaitcam-").suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o666));
    }
    b
}

/// Writes `bytes` to `path` atomically, creating parent folders. With `overwrite = false` an existing
/// file is an error; a target that is not a regular file is always an error ([`check_target`]).
///
/// The temporary file is created with a random name and `O_EXCL` in the target's folder, so a planted
/// name or symbolic link cannot redirect the write; on failure it is removed.
pub fn write_atomic(path: &Path, bytes: &[u8], overwrite: bool) -> Result<(), WriteError> {
    let io = WriteError::io(path);
    check_target(path, overwrite)?;
    let dir = match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => {
            std::fs::create_dir_all(dir).map_err(WriteError::io(path))?;
            dir
        }
        None => Path::new("."),
    };
    let mut tmp = builder().tempfile_in(dir).map_err(WriteError::io(path))?;
    tmp.write_all(bytes).map_err(WriteError::io(path))?;
    tmp.as_file().sync_all().map_err(WriteError::io(path))?;
    let persisted = if overwrite {
        tmp.persist(path)
    } else {
        tmp.persist_noclobber(path)
    };
    match persisted {
        Ok(_) => Ok(()),
        Err(e) if !overwrite && e.error.kind() == std::io::ErrorKind::AlreadyExists => {
            Err(WriteError::Exists {
                path: path.to_path_buf(),
            })
        }
        Err(e) => Err(io(e.error)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names_in(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn writes_then_refuses_to_overwrite() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("sub/a.txt");
        write_atomic(&p, b"one", false).unwrap();
        assert!(matches!(
            write_atomic(&p, b"two", false),
            Err(WriteError::Exists { .. })
        ));
        write_atomic(&p, b"two", true).unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        // No temporary file is left behind.
        assert_eq!(names_in(&dir.path().join("sub")), ["a.txt"]);
    }

    #[cfg(unix)]
    #[test]
    fn new_files_are_readable_by_others_as_with_file_create() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let (ours, std_create) = (dir.path().join("a"), dir.path().join("b"));
        write_atomic(&ours, b"x", false).unwrap();
        std::fs::File::create(&std_create).unwrap();
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&ours), mode(&std_create));
    }

    #[cfg(unix)]
    #[test]
    fn symlink_target_refused_and_its_file_untouched() {
        let dir = tempfile::tempdir().unwrap();
        let victim = dir.path().join("victim.txt");
        std::fs::write(&victim, b"keep").unwrap();
        let link = dir.path().join("plot.svg");
        std::os::unix::fs::symlink(&victim, &link).unwrap();
        for overwrite in [false, true] {
            let e = write_atomic(&link, b"svg", overwrite).unwrap_err();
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
        assert_eq!(std::fs::read(&victim).unwrap(), b"keep");
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(names_in(dir.path()), ["plot.svg", "victim.txt"]);
    }

    #[cfg(unix)]
    #[test]
    fn dangling_symlink_counts_as_existing_even_with_force() {
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("cam.dxf");
        std::os::unix::fs::symlink(dir.path().join("nowhere"), &link).unwrap();
        assert!(!link.exists(), "Path::exists follows the link: false");
        for overwrite in [false, true] {
            assert!(matches!(
                check_target(&link, overwrite),
                Err(WriteError::NotRegular {
                    kind: "a symbolic link",
                    ..
                })
            ));
            assert!(write_atomic(&link, b"dxf", overwrite).is_err());
        }
        assert!(!dir.path().join("nowhere").exists());
    }

    /// Makes a FIFO at `path` (with the `mkfifo` program: no libc binding needed), for tests of targets
    /// that are not regular files.
    #[cfg(unix)]
    fn mkfifo(path: &std::path::Path) {
        let made = std::process::Command::new("mkfifo")
            .arg(path)
            .status()
            .expect("mkfifo runs");
        assert!(made.success(), "mkfifo {}", path.display());
    }

    #[cfg(unix)]
    #[test]
    fn fifo_target_refused_without_blocking_or_replacing() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe.svg");
        mkfifo(&fifo);
        let e = write_atomic(&fifo, b"svg", true).unwrap_err();
        assert!(
            matches!(e, WriteError::NotRegular { kind: "a FIFO", .. }),
            "{e}"
        );
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo());
        assert_eq!(names_in(dir.path()), ["pipe.svg"]);
    }

    #[test]
    fn folder_target_refused() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_atomic(dir.path(), b"x", true).unwrap_err();
        assert!(
            matches!(
                e,
                WriteError::NotRegular {
                    kind: "a folder",
                    ..
                }
            ),
            "{e}"
        );
    }

    /// A device is refused from its metadata alone: this test only reads `/dev/null`'s metadata
    /// (`check_target` never opens or writes the target).
    #[cfg(unix)]
    #[test]
    fn device_target_refused() {
        let e = check_target(Path::new("/dev/null"), true).unwrap_err();
        assert!(
            matches!(
                e,
                WriteError::NotRegular {
                    kind: "a device",
                    ..
                }
            ),
            "{e}"
        );
    }
}
