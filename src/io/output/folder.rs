//! One output folder, replaced whole: every file written into a fresh temporary folder beside the
//! target, then swapped in (the old folder renamed away, the new one renamed in, the old one's files
//! removed), under an exclusive lock on the folder that holds the target (the directory itself: no lock
//! file), so that two runs cannot interleave.
//!
//! A folder is replaced only when it is ours: it holds the marker [`MARKER_FILE`], and every entry in it
//! is a file of that manifest with the size and SHA-256 gaitcam wrote (or a folder holding only such
//! files); or it is an empty folder. Anything else (a file of the user's, a changed drawing, an extra
//! folder, a symbolic link, a folder without a marker that is not empty) refuses the write, naming the
//! entry; nothing is deleted.
//!
//! A run killed before the swap leaves the previous folder complete, plus a temporary folder that the
//! next write beside it removes (the files its manifest names, nothing else).

use super::manifest::{self, is_plain_name, manifest_text, remove_listed, Ownership};
use super::WriteError;
pub use manifest::MARKER_FILE;
use std::collections::BTreeSet;
use std::ffi::{OsStr, OsString};
use std::fs::File;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// Temporary folders of new and of replaced runs: `.<name>` + the tag + random characters.
const NEW_TAG: &str = ".gaitcam-new-";
const OLD_TAG: &str = ".gaitcam-old-";
/// The lock file an older gaitcam left beside a folder: removed when found empty.
const LEGACY_LOCK_TAG: &str = ".gaitcam-lock";
/// Random characters tempfile appends to a temporary folder's name.
const RANDOM_CHARS: usize = 6;

/// How many bytes the names beside an output folder add to the folder's own name (`.<name>` + the
/// longest tag + the random characters): a folder name may be at most 255 bytes minus this.
pub const FOLDER_NAME_EXTRA_BYTES: usize = 1 + NEW_TAG.len() + RANDOM_CHARS;

/// What `gaitcam export` appends to the design's name for its default output folder
/// (`outputs/<design-name>-drawings/`, beside the run folder `outputs/<design-name>/`): the design's name
/// leaves room for it.
pub const DRAWINGS_FOLDER_SUFFIX: &str = "-drawings";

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

/// The folder `path` names, as written but without a trailing `.` (`x/.` is `x`): what is replaced, and
/// the path that messages name.
fn folder_of(path: &Path) -> PathBuf {
    path.components().collect()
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
    split(path)?;
    match std::fs::symlink_metadata(folder_of(path)) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(WriteError::io(path)(e)),
        Ok(m) if m.file_type().is_dir() => Ok(()),
        Ok(m) if m.file_type().is_file() => Err(WriteError::BadFolder {
            path: path.to_path_buf(),
            reason: "is a file, not a folder: refusing to replace it".into(),
        }),
        Ok(m) => Err(WriteError::NotRegular {
            path: path.to_path_buf(),
            kind: crate::io::input::non_regular_kind(m.file_type()).unwrap_or("not a folder"),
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

/// Checks, before any work, that `path` can be replaced as an output folder: [`check_folder_target`],
/// and what stands there is nothing, an empty folder, or a gaitcam folder exactly as its manifest says
/// ([`WriteError::NotOurs`] otherwise, naming the first entry that is not). Writes nothing.
/// [`replace_folder`] checks again, under its lock.
pub fn check_replaceable(path: &Path) -> Result<(), WriteError> {
    check_folder_target(path)?;
    manifest::ownership(&folder_of(path)).map(|_| ())
}

/// Refuses ([`WriteError::InputInside`]) when one of `inputs` (the files a run reads) lies inside the
/// folder `path` that the run would replace, comparing canonical paths (symbolic links resolved). Inputs
/// that cannot be resolved, and a folder that does not exist yet, hold nothing.
pub fn refuse_inputs_inside(path: &Path, inputs: &[PathBuf]) -> Result<(), WriteError> {
    split(path)?;
    let Ok(folder) = folder_of(path).canonicalize() else {
        return Ok(());
    };
    for input in inputs {
        if input.canonicalize().is_ok_and(|i| i.starts_with(&folder)) {
            return Err(WriteError::InputInside {
                folder: path.to_path_buf(),
                input: input.clone(),
            });
        }
    }
    Ok(())
}

/// Writes `files` as the folder `path`, replacing a previous gaitcam folder there whole; `about` is a
/// line for the manifest (the design). Returns the paths written, in order. See the module
/// documentation: a folder that is not ours is refused, and a failed write (a full disk) leaves the
/// previous folder, or nothing, and no temporary folder.
pub fn replace_folder(
    path: &Path,
    files: &[OutputFile],
    about: &str,
) -> Result<Vec<PathBuf>, WriteError> {
    check_folder_target(path)?;
    let (parent, name) = split(path)?;
    let target = folder_of(path);
    checked_names(files)?;
    let created = create_parents(&parent)?;
    let written = (|| {
        let _lock = lock(&parent)?;
        remove_stale(&parent, name);
        // Refuse before writing anything; checked again just before the swap.
        manifest::ownership(&target)?;
        let new = builder(&tagged(name, NEW_TAG), 0o777)
            .tempdir_in(&parent)
            .map_err(WriteError::io(&parent))?;
        write_new(
            &new.path().join(MARKER_FILE),
            manifest_text(about, files).as_bytes(),
        )?;
        for f in files {
            let p = new.path().join(&f.name);
            if let Some(dir) = p.parent() {
                std::fs::create_dir_all(dir).map_err(WriteError::io(dir))?;
            }
            write_new(&p, &f.bytes)?;
        }
        swap_in(&target, &parent, name, new)
    })();
    if written.is_err() {
        // Deepest first: the folders this call made for the target's parent, now empty again.
        for dir in created.iter().rev() {
            let _ = std::fs::remove_dir(dir);
        }
    }
    written?;
    Ok(files.iter().map(|f| path.join(&f.name)).collect())
}

/// Creates `dir` and the folders above it; returns those it made, outermost first.
fn create_parents(dir: &Path) -> Result<Vec<PathBuf>, WriteError> {
    let missing: Vec<PathBuf> = dir
        .ancestors()
        .take_while(|a| !a.as_os_str().is_empty() && std::fs::symlink_metadata(a).is_err())
        .map(Path::to_path_buf)
        .collect();
    std::fs::create_dir_all(dir).map_err(WriteError::io(dir))?;
    Ok(missing.into_iter().rev().collect())
}

/// Every file name a plain relative path inside the folder, printable, none twice.
fn checked_names(files: &[OutputFile]) -> Result<(), WriteError> {
    let mut names = BTreeSet::new();
    for f in files {
        if !is_plain_name(&f.name) || !names.insert(f.name.as_str()) {
            return Err(WriteError::BadName {
                name: f.name.clone(),
            });
        }
    }
    Ok(())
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

/// An exclusive lock on the folder `dir` itself (the directory, opened for reading), held until the
/// returned handle is dropped: writes beside each other in `dir` take turns, and no lock file is left.
fn lock(dir: &Path) -> Result<File, WriteError> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(windows)]
    {
        // FILE_FLAG_BACKUP_SEMANTICS: the flag Windows needs to open a directory.
        use std::os::windows::fs::OpenOptionsExt;
        options.custom_flags(0x0200_0000);
    }
    let file = options.open(dir).map_err(WriteError::io(dir))?;
    fs4::FileExt::lock(&file).map_err(WriteError::io(dir))?;
    Ok(file)
}

/// Removes what killed runs on this target left behind: temporary folders (the tag and the random
/// part), of which only the files their manifest names go (a half-written last file included), and
/// the empty lock file of an older gaitcam. Runs under the lock, so no live run owns them.
fn remove_stale(parent: &Path, name: &OsStr) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    let tags = [tagged(name, NEW_TAG), tagged(name, OLD_TAG)];
    let legacy_lock = tagged(name, LEGACY_LOCK_TAG);
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let p = entry.path();
        let Ok(file_type) = entry.file_type() else {
            continue;
        };
        if file_name == legacy_lock {
            if file_type.is_file() && entry.metadata().is_ok_and(|m| m.len() == 0) {
                let _ = std::fs::remove_file(&p);
            }
            continue;
        }
        let bytes = file_name.as_encoded_bytes();
        let is_temp = tags.iter().any(|t| {
            let t = t.as_encoded_bytes();
            bytes.len() == t.len() + RANDOM_CHARS
                && bytes.starts_with(t)
                && bytes[t.len()..].iter().all(u8::is_ascii_alphanumeric)
        });
        if !is_temp || !file_type.is_dir() {
            continue;
        }
        match manifest::read_marker(&p) {
            // No marker: removed only when empty.
            Ok(None) => remove_listed(&p, &[]),
            Ok(Some(text)) => match manifest::listed_names(&text) {
                Some(names) => remove_listed(&p, &names),
                None => remove_if_only_the_marker(&p),
            },
            Err(_) => remove_if_only_the_marker(&p),
        }
    }
}

/// Removes the temporary folder `dir` when it holds nothing but a marker that does not parse: a run
/// killed while it wrote the marker, which it writes before any file. Anything more is left alone.
fn remove_if_only_the_marker(dir: &Path) {
    let only_the_marker = std::fs::read_dir(dir).is_ok_and(|entries| {
        entries
            .map(|e| e.map(|e| e.file_name()))
            .collect::<Result<Vec<_>, _>>()
            .is_ok_and(|names| names == [OsString::from(MARKER_FILE)])
    });
    if only_the_marker {
        remove_listed(dir, &[]);
    }
}

/// Renames the finished folder `new` to `path`; a previous folder there, checked again to be ours, is
/// renamed away first and its files removed after.
fn swap_in(
    path: &Path,
    parent: &Path,
    name: &OsStr,
    new: tempfile::TempDir,
) -> Result<(), WriteError> {
    check_folder_target(path)?;
    let previous = match manifest::ownership(path)? {
        Ownership::Absent => {
            std::fs::rename(new.path(), path).map_err(WriteError::io(path))?;
            let _ = new.keep();
            return Ok(());
        }
        Ownership::Empty => Vec::new(),
        Ownership::Ours(m) => m.names().map(str::to_string).collect(),
    };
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
    // Only what the manifest names: a file that appeared since the check stays (in the old folder).
    remove_listed(&old, &previous);
    Ok(())
}
