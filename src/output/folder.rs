//! One run's output folder, replaced whole: every file written into a fresh temporary folder beside the
//! target, then swapped in (the old folder renamed away, the new one renamed in, the old one removed),
//! under an exclusive lock on a lock file beside the target so that two runs cannot interleave.
//!
//! A run killed before the swap leaves the previous folder complete, plus a temporary folder that the
//! next run on the same target removes. A folder is replaced only when it is ours: it holds the marker
//! [`MARKER_FILE`], or every file in it is one this run writes (an older gaitcam's run, or `gaitcam
//! export` into `drawings/`). Anything else is refused, never deleted.

use super::WriteError;
use std::collections::BTreeSet;
use std::ffi::{OsStr, OsString};
use std::fs::File;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// The marker and manifest of a gaitcam run folder: which files the run wrote.
pub const MARKER_FILE: &str = ".gaitcam-run";

/// Temporary folders of new and of replaced runs, and the lock file: `.<name>` + the tag.
const NEW_TAG: &str = ".gaitcam-new-";
const OLD_TAG: &str = ".gaitcam-old-";
const LOCK_TAG: &str = ".gaitcam-lock";
/// Random characters tempfile appends to a temporary folder's name.
const RANDOM_CHARS: usize = 6;

/// How many bytes the names beside an output folder add to the folder's own name (`.<name>` + the
/// longest tag + the random characters): a folder name may be at most 255 bytes minus this.
pub const FOLDER_NAME_EXTRA_BYTES: usize = 1 + NEW_TAG.len() + RANDOM_CHARS;

/// Longest file name of the common file systems (ext4, XFS, APFS, NTFS), in bytes.
const NAME_MAX_BYTES: usize = 255;

/// One output file: its name inside the output folder and its bytes.
#[derive(Debug, Clone)]
pub struct OutputFile {
    /// File name, relative to the output folder (`/` separates a subfolder).
    pub name: String,
    /// Contents.
    pub bytes: Vec<u8>,
}

/// The folder that holds `path` and `path`'s own name.
fn split(path: &Path) -> Result<(PathBuf, &OsStr), WriteError> {
    let bad = |reason: &str| WriteError::BadFolder {
        path: path.to_path_buf(),
        reason: reason.to_string(),
    };
    let mut components = path.components();
    let name = match components.next_back() {
        Some(Component::Normal(name)) => name,
        _ => {
            return Err(bad(
                "the output folder must end in a folder name (not ., .. or /)",
            ))
        }
    };
    if name.len() + FOLDER_NAME_EXTRA_BYTES > NAME_MAX_BYTES {
        return Err(bad(&format!(
            "the output folder's name is {} bytes; at most {} are allowed",
            name.len(),
            NAME_MAX_BYTES - FOLDER_NAME_EXTRA_BYTES
        )));
    }
    let parent = components.as_path();
    let parent = if parent.as_os_str().is_empty() {
        PathBuf::from(".")
    } else {
        parent.to_path_buf()
    };
    Ok((parent, name))
}

/// `.<name><tag>`.
fn tagged(name: &OsStr, tag: &str) -> OsString {
    let mut s = OsString::from(".");
    s.push(name);
    s.push(tag);
    s
}

/// Checks, before any work, that `path` can become a run folder: its name is a folder name of
/// allowed length, and it does not exist or is a folder (not a symbolic link, file or device).
pub fn check_folder_target(path: &Path) -> Result<(), WriteError> {
    // `dir/link/.` would look through the link: look at `dir/link` itself.
    let (parent, name) = split(path)?;
    match std::fs::symlink_metadata(parent.join(name)) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(WriteError::io(path)(e)),
        Ok(m) if m.file_type().is_dir() => Ok(()),
        Ok(m) if m.file_type().is_file() => Err(WriteError::BadFolder {
            path: path.to_path_buf(),
            reason: "is a file, not a folder: refusing to replace it".into(),
        }),
        Ok(m) => Err(WriteError::NotRegular {
            path: path.to_path_buf(),
            kind: super::non_regular_kind(m.file_type()).unwrap_or("not a folder"),
        }),
    }
}

/// A file or folder builder with the permissions `File::create` and `create_dir` give (what the umask
/// allows), not tempfile's owner-only default.
fn builder(prefix: &OsStr, mode: u32) -> tempfile::Builder<'_, 'static> {
    let mut b = tempfile::Builder::new();
    b.prefix(prefix).rand_bytes(RANDOM_CHARS);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(mode));
    }
    #[cfg(not(unix))]
    let _ = mode;
    b
}

/// Writes `files` as the folder `path`, replacing a previous run's folder whole; `about` is a line for
/// the manifest (the design). Returns the paths written, in order. See the module documentation.
pub fn replace_folder(
    path: &Path,
    files: &[OutputFile],
    about: &str,
) -> Result<Vec<PathBuf>, WriteError> {
    check_folder_target(path)?;
    let (parent, name) = split(path)?;
    let target = parent.join(name);
    let names = checked_names(files)?;
    std::fs::create_dir_all(&parent).map_err(WriteError::io(&parent))?;
    let _lock = lock(&parent.join(tagged(name, LOCK_TAG)))?;
    remove_stale(&parent, name);
    let new = builder(&tagged(name, NEW_TAG), 0o777)
        .tempdir_in(&parent)
        .map_err(WriteError::io(&parent))?;
    write_new(
        &new.path().join(MARKER_FILE),
        manifest(about, files).as_bytes(),
    )?;
    for f in files {
        let p = new.path().join(&f.name);
        if let Some(dir) = p.parent() {
            std::fs::create_dir_all(dir).map_err(WriteError::io(dir))?;
        }
        write_new(&p, &f.bytes)?;
    }
    swap_in(&target, &parent, name, new, &names)?;
    Ok(files.iter().map(|f| path.join(&f.name)).collect())
}

/// The text of the marker file.
fn manifest(about: &str, files: &[OutputFile]) -> String {
    let mut s = format!(
        "# gaitcam run folder ({about}): the next `gaitcam run` to this folder replaces it whole; keep no other files here.\n"
    );
    for f in files {
        s.push_str(&f.name);
        s.push('\n');
    }
    s
}

/// The files' names, each a plain relative path inside the folder.
fn checked_names(files: &[OutputFile]) -> Result<BTreeSet<String>, WriteError> {
    let mut names = BTreeSet::new();
    for f in files {
        let plain = !f.name.is_empty()
            && f.name != MARKER_FILE
            && Path::new(&f.name)
                .components()
                .all(|c| matches!(c, Component::Normal(_)));
        if !plain || !names.insert(f.name.clone()) {
            return Err(WriteError::BadName {
                name: f.name.clone(),
            });
        }
    }
    Ok(names)
}

/// Creates `path` (it must not exist), writes and syncs it.
fn write_new(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let io = WriteError::io(path);
    (|| {
        let mut f = File::create_new(path)?;
        f.write_all(bytes)?;
        f.sync_all()
    })()
    .map_err(io)
}

/// An exclusive lock on the lock file beside the folder, held until the returned file is dropped.
fn lock(path: &Path) -> Result<File, WriteError> {
    super::check_target(path, true)?;
    let file = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(path)
        .map_err(WriteError::io(path))?;
    fs4::FileExt::lock(&file).map_err(WriteError::io(path))?;
    Ok(file)
}

/// Removes the temporary folders that killed runs on this target left behind (ours only: the tag, the
/// random part, and a marker inside or nothing at all). Runs under the lock, so no live run owns them.
fn remove_stale(parent: &Path, name: &OsStr) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    let tags = [tagged(name, NEW_TAG), tagged(name, OLD_TAG)];
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let bytes = file_name.as_encoded_bytes();
        let is_temp = tags.iter().any(|t| {
            let t = t.as_encoded_bytes();
            bytes.len() == t.len() + RANDOM_CHARS
                && bytes.starts_with(t)
                && bytes[t.len()..].iter().all(u8::is_ascii_alphanumeric)
        });
        let p = entry.path();
        let is_dir = entry.file_type().is_ok_and(|t| t.is_dir());
        if is_temp && is_dir && (p.join(MARKER_FILE).is_file() || is_empty(&p)) {
            let _ = std::fs::remove_dir_all(&p);
        }
    }
}

fn is_empty(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut e| e.next().is_none())
}

/// Renames the finished folder `new` to `path`; a previous folder there is renamed away first (if it is
/// ours) and removed after.
fn swap_in(
    path: &Path,
    parent: &Path,
    name: &OsStr,
    new: tempfile::TempDir,
    names: &BTreeSet<String>,
) -> Result<(), WriteError> {
    check_folder_target(path)?;
    if std::fs::symlink_metadata(path).is_err() {
        std::fs::rename(new.path(), path).map_err(WriteError::io(path))?;
        let _ = new.keep();
        return Ok(());
    }
    if let Some(foreign) = foreign_entry(path, path, names)? {
        return Err(WriteError::NotOurs {
            path: path.to_path_buf(),
            marker: MARKER_FILE,
            foreign,
        });
    }
    let old = builder(&tagged(name, OLD_TAG), 0o700)
        .tempdir_in(parent)
        .map_err(WriteError::io(parent))?
        .keep();
    if let Err(e) = std::fs::rename(path, &old) {
        let _ = std::fs::remove_dir(&old);
        return Err(WriteError::io(path)(e));
    }
    if let Err(e) = std::fs::rename(new.path(), path) {
        let _ = std::fs::rename(&old, path);
        return Err(WriteError::io(path)(e));
    }
    let _ = new.keep();
    let _ = std::fs::remove_dir_all(&old);
    Ok(())
}

/// The first entry of the folder `dir` (under `root`) that shows it is not a gaitcam run folder: none
/// when it holds the marker, or when every entry is a regular file among `names` or a
/// folder that holds some of them.
fn foreign_entry(
    root: &Path,
    dir: &Path,
    names: &BTreeSet<String>,
) -> Result<Option<String>, WriteError> {
    if dir == root && std::fs::symlink_metadata(root.join(MARKER_FILE)).is_ok_and(|m| m.is_file()) {
        return Ok(None);
    }
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .map_err(WriteError::io(dir))?
        .flatten()
        .collect();
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let p = e.path();
        let rel = p.strip_prefix(root).unwrap_or(&p);
        let rel_name = rel
            .components()
            .map(|c| c.as_os_str().to_string_lossy())
            .collect::<Vec<_>>()
            .join("/");
        let file_type = e.file_type().map_err(WriteError::io(&p))?;
        let prefix = format!("{rel_name}/");
        if file_type.is_dir() && names.iter().any(|n| n.starts_with(&prefix)) {
            if let Some(f) = foreign_entry(root, &p, names)? {
                return Ok(Some(f));
            }
        } else if !(file_type.is_file() && names.contains(&rel_name)) {
            return Ok(Some(rel_name));
        }
    }
    Ok(None)
}
