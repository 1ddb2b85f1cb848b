//! The marker of a gaitcam folder, `.gaitcam-run`: the manifest of every file gaitcam wrote into it,
//! each with its size and SHA-256, and the check that a folder is still exactly that (nothing added,
//! nothing changed) before it may be replaced.
//!
//! ```text
//! # gaitcam folder manifest 2 (design reference_exact, hash 1f0c...): ...
//! # sha256 bytes name
//! 5d41402abc4b2a76b9719d911017c592... 1234 design.json
//! ```
//!
//! An older gaitcam wrote the names alone, under the header `# gaitcam run folder`: such a manifest
//! still names the files of a temporary folder (for the clean-up of a killed run), but a folder it
//! describes cannot be checked for changes and is never replaced.

use super::{Foreign, OutputFile, WriteError};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Component, Path};

/// The marker and manifest of a gaitcam folder: which files gaitcam wrote, with their checksums.
pub const MARKER_FILE: &str = ".gaitcam-run";

/// The first line of a manifest, up to the folder's description.
const HEADER: &str = "# gaitcam folder manifest 2";
/// The first line of an older gaitcam's manifest (names only).
const LEGACY_HEADER: &str = "# gaitcam run folder";
/// The largest manifest read: 4 MiB (a run's has about 60 lines of 100 bytes).
const MANIFEST_MAX_BYTES: u64 = 4 * 1024 * 1024;

/// What gaitcam wrote into a folder: file names (relative, `/`-separated) with their size and SHA-256
/// (hex).
#[derive(Debug, Default)]
pub(super) struct Manifest {
    files: BTreeMap<String, (u64, String)>,
}

impl Manifest {
    /// The names of the files, sorted.
    pub(super) fn names(&self) -> impl Iterator<Item = &str> {
        self.files.keys().map(String::as_str)
    }

    /// True when some file lies inside the folder `prefix` (relative, without the trailing `/`).
    fn holds_folder(&self, prefix: &str) -> bool {
        let prefix = format!("{prefix}/");
        self.files.keys().any(|n| n.starts_with(&prefix))
    }
}

/// The text of the marker file of a folder holding `files`; `about` describes it (the design).
pub(super) fn manifest_text(about: &str, files: &[OutputFile]) -> String {
    let mut s = format!(
        "{HEADER} ({about}): gaitcam replaces this folder whole, and only while it holds these files, unchanged, and nothing else; keep your own files elsewhere.\n# sha256 bytes name\n"
    );
    for f in files {
        s.push_str(&format!(
            "{} {} {}\n",
            hex(&Sha256::digest(&f.bytes)),
            f.bytes.len(),
            f.name
        ));
    }
    s
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// True when `name` is a plain relative path inside a folder, printable, and not the marker itself.
pub(super) fn is_plain_name(name: &str) -> bool {
    !name.is_empty()
        && name != MARKER_FILE
        && !name.chars().any(char::is_control)
        && Path::new(name)
            .components()
            .all(|c| matches!(c, Component::Normal(_)))
}

/// Why a folder's marker is not a manifest this gaitcam can check.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ManifestError {
    /// An older gaitcam's manifest, names without checksums.
    #[error(
        "an older gaitcam wrote it, without checksums: check the folder and delete it yourself"
    )]
    Legacy,
    /// Not a gaitcam manifest at all.
    #[error("its first line is not a gaitcam manifest's")]
    NotManifest,
    /// A line that is not `<sha256> <bytes> <name>` of a file inside the folder.
    #[error("line {line}: {problem}")]
    Line {
        /// The line number, from 1.
        line: usize,
        /// What is wrong with it.
        problem: LineProblem,
    },
    /// The marker could not be read (the reader's message: its I/O error is neither `Clone` nor `Eq`).
    #[error("{0}")]
    Unreadable(String),
}

/// What is wrong with one line of a manifest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum LineProblem {
    /// Fewer than three fields.
    #[error("expected \"<sha256> <bytes> <name>\"")]
    Fields,
    /// The size is not a whole number.
    #[error("the size is not a number")]
    Size,
    /// The checksum is not 64 lower-case hex digits.
    #[error("the SHA-256 is not 64 hex digits")]
    Sha256,
    /// A name outside the folder, empty, or with control characters.
    #[error("the name is not a file inside the folder")]
    Name,
    /// A name listed before.
    #[error("the name is listed twice")]
    Twice,
}

/// Parses a manifest's text; the error says what is wrong with it.
pub(super) fn parse(text: &str) -> Result<Manifest, ManifestError> {
    let mut lines = text.lines();
    let first = lines.next().unwrap_or("");
    if first.starts_with(LEGACY_HEADER) {
        return Err(ManifestError::Legacy);
    }
    if !first.starts_with(HEADER) {
        return Err(ManifestError::NotManifest);
    }
    let mut m = Manifest::default();
    for (i, line) in lines.enumerate() {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let bad = |problem| ManifestError::Line {
            line: i + 2,
            problem,
        };
        let mut parts = line.splitn(3, ' ');
        let (sha, size, name) = match (parts.next(), parts.next(), parts.next()) {
            (Some(s), Some(b), Some(n)) => (s, b, n),
            _ => return Err(bad(LineProblem::Fields)),
        };
        let size: u64 = size.parse().map_err(|_| bad(LineProblem::Size))?;
        let is_hex = |b: u8| b.is_ascii_digit() || (b'a'..=b'f').contains(&b);
        if sha.len() != 64 || !sha.bytes().all(is_hex) {
            return Err(bad(LineProblem::Sha256));
        }
        if !is_plain_name(name) {
            return Err(bad(LineProblem::Name));
        }
        if m.files
            .insert(name.to_string(), (size, sha.to_string()))
            .is_some()
        {
            return Err(bad(LineProblem::Twice));
        }
    }
    Ok(m)
}

/// The names an older or a current manifest lists, checksums or not (for removing the temporary
/// folder of a killed run, whose last file may be half written).
pub(super) fn listed_names(text: &str) -> Option<Vec<String>> {
    let mut lines = text.lines();
    let first = lines.next()?;
    let legacy = first.starts_with(LEGACY_HEADER);
    if !legacy && !first.starts_with(HEADER) {
        return None;
    }
    let mut names = Vec::new();
    for line in lines.filter(|l| !l.is_empty() && !l.starts_with('#')) {
        let name = if legacy {
            line
        } else {
            line.splitn(3, ' ').nth(2)?
        };
        if !is_plain_name(name) {
            return None;
        }
        names.push(name.to_string());
    }
    Some(names)
}

/// The folder's marker, read: `Ok(None)` when there is none, `Err` (entry and reason) when it is not a
/// regular file or not a manifest this gaitcam can check.
pub(super) fn read_marker(dir: &Path) -> Result<Option<String>, WriteError> {
    let path = dir.join(MARKER_FILE);
    let refuse = |why| WriteError::NotOurs {
        path: dir.to_path_buf(),
        entry: MARKER_FILE.to_string(),
        why,
    };
    match std::fs::symlink_metadata(&path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(WriteError::io(&path)(e)),
        Ok(m) if !m.file_type().is_file() => Err(refuse(Foreign::NotRegular(
            crate::io::input::non_regular_kind(m.file_type()).unwrap_or("not a regular file"),
        ))),
        Ok(_) => crate::io::input::read_text_limited(&path, MANIFEST_MAX_BYTES)
            .map(Some)
            .map_err(|e| {
                refuse(Foreign::BadManifest(ManifestError::Unreadable(
                    e.to_string(),
                )))
            }),
    }
}

/// What stands at an output folder's place, when it may be replaced.
#[derive(Debug)]
pub(super) enum Ownership {
    /// Nothing.
    Absent,
    /// An empty folder.
    Empty,
    /// A gaitcam folder, exactly as its manifest says.
    Ours(Manifest),
}

/// Whether the folder `dir` may be replaced (see the module documentation): `Err(NotOurs)` naming the
/// first entry that shows it may not. Reads every file of the manifest that is present to compare its
/// SHA-256.
pub(super) fn ownership(dir: &Path) -> Result<Ownership, WriteError> {
    if std::fs::symlink_metadata(dir).is_err() {
        return Ok(Ownership::Absent);
    }
    let refuse = |entry: String, why| WriteError::NotOurs {
        path: dir.to_path_buf(),
        entry,
        why,
    };
    let Some(text) = read_marker(dir)? else {
        return match sorted_entries(dir)?.first() {
            None => Ok(Ownership::Empty),
            Some(e) => Err(refuse(
                e.file_name().to_string_lossy().into_owned(),
                Foreign::NoMarker,
            )),
        };
    };
    let manifest =
        parse(&text).map_err(|why| refuse(MARKER_FILE.into(), Foreign::BadManifest(why)))?;
    match foreign_entry(dir, dir, &manifest)? {
        Some((entry, why)) => Err(refuse(entry, why)),
        None => Ok(Ownership::Ours(manifest)),
    }
}

fn sorted_entries(dir: &Path) -> Result<Vec<std::fs::DirEntry>, WriteError> {
    let mut entries = std::fs::read_dir(dir)
        .map_err(WriteError::io(dir))?
        .collect::<Result<Vec<_>, _>>()
        .map_err(WriteError::io(dir))?;
    entries.sort_by_key(|e| e.file_name());
    Ok(entries)
}

/// The first entry of the folder `dir` (under `root`, in name order) that the manifest does not account
/// for: a file it does not list, or one whose size or SHA-256 differs; a folder holding none of its
/// files; a symbolic link or any other kind of file. `None` when there is none.
pub(super) fn foreign_entry(
    root: &Path,
    dir: &Path,
    manifest: &Manifest,
) -> Result<Option<(String, Foreign)>, WriteError> {
    for e in sorted_entries(dir)? {
        let p = e.path();
        let rel = p
            .strip_prefix(root)
            .unwrap_or(&p)
            .components()
            .map(|c| c.as_os_str().to_string_lossy())
            .collect::<Vec<_>>()
            .join("/");
        if dir == root && rel == MARKER_FILE {
            continue;
        }
        let file_type = e.file_type().map_err(WriteError::io(&p))?;
        let why = if file_type.is_dir() {
            if !manifest.holds_folder(&rel) {
                Some(Foreign::Folder)
            } else if let Some(found) = foreign_entry(root, &p, manifest)? {
                return Ok(Some(found));
            } else {
                None
            }
        } else if let Some(kind) = crate::io::input::non_regular_kind(file_type) {
            Some(Foreign::NotRegular(kind))
        } else {
            match manifest.files.get(&rel) {
                None => Some(Foreign::Unlisted),
                Some((size, sha)) => (!same_content(&p, *size, sha)?).then_some(Foreign::Changed),
            }
        };
        if let Some(why) = why {
            return Ok(Some((rel, why)));
        }
    }
    Ok(None)
}

/// True when the regular file `path` has `size` bytes and the SHA-256 `sha` (hex).
fn same_content(path: &Path, size: u64, sha: &str) -> Result<bool, WriteError> {
    let io = WriteError::io(path);
    let file = std::fs::File::open(path).map_err(WriteError::io(path))?;
    if file.metadata().map_err(WriteError::io(path))?.len() != size {
        return Ok(false);
    }
    let mut hasher = Sha256::new();
    std::io::copy(&mut file.take(size + 1), &mut hasher).map_err(io)?;
    Ok(hex(&hasher.finalize()) == sha)
}

/// Removes the files `names` from the folder `dir` (regular files only), its marker, then every folder
/// that is left empty, and `dir` itself when it is empty: anything else stays.
pub(super) fn remove_listed(dir: &Path, names: &[String]) {
    let mut folders = std::collections::BTreeSet::new();
    for name in names {
        let p = dir.join(name);
        if std::fs::symlink_metadata(&p).is_ok_and(|m| m.file_type().is_file()) {
            let _ = std::fs::remove_file(&p);
        }
        let mut parent = Path::new(name.as_str()).parent();
        while let Some(f) = parent.filter(|f| !f.as_os_str().is_empty()) {
            folders.insert(f.to_path_buf());
            parent = f.parent();
        }
    }
    let marker = dir.join(MARKER_FILE);
    if std::fs::symlink_metadata(&marker).is_ok_and(|m| m.file_type().is_file()) {
        let _ = std::fs::remove_file(&marker);
    }
    // Deepest first: `drawings/knee` before `drawings`.
    let mut folders: Vec<_> = folders.into_iter().collect();
    folders.sort_by_key(|f| std::cmp::Reverse(f.components().count()));
    for f in folders {
        let _ = std::fs::remove_dir(dir.join(f));
    }
    let _ = std::fs::remove_dir(dir);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The manifest's problems were strings; typed now, each says what it said, with its line.
    #[test]
    fn a_bad_manifest_line_is_a_typed_error_naming_the_line() {
        let text = format!(
            "{HEADER} (design x)\n# comment\n{} 3 a.json\nnot-a-sha 3 b.json\n",
            "0".repeat(64)
        );
        let e = parse(&text).unwrap_err();
        assert_eq!(
            e,
            ManifestError::Line {
                line: 4,
                problem: LineProblem::Sha256
            }
        );
        assert_eq!(e.to_string(), "line 4: the SHA-256 is not 64 hex digits");
        let e = parse(&format!("{LEGACY_HEADER}\na.json\n")).unwrap_err();
        assert_eq!(e, ManifestError::Legacy);
        assert_eq!(parse("hello\n").unwrap_err(), ManifestError::NotManifest);
    }
}
