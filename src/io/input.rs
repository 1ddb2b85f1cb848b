//! Reading input files (design files, gait data, hip-moment curves, cam point tables, catalogs): from
//! regular files only and at most [`INPUT_MAX_BYTES`], so that a FIFO cannot block a run forever and
//! `/dev/zero` or a runaway file cannot exhaust the memory.

use std::io::Read;
use std::path::Path;

/// The largest input file gaitcam reads: 128 MiB (a gait table of a million rows is about 40 MB).
pub const INPUT_MAX_BYTES: u64 = 128 * 1024 * 1024;

/// Why an input file could not be read. The message does not repeat the path: the caller says which
/// file (and which field) it is.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// A FIFO, a device, a socket or a folder.
    #[error("it is {kind}, not a regular file")]
    NotRegular {
        /// What it is, in words.
        kind: &'static str,
    },
    /// Larger than the limit.
    #[error("it is larger than the {limit_bytes}-byte limit for input files")]
    TooLarge {
        /// The limit.
        limit_bytes: u64,
    },
    /// Not UTF-8 text.
    #[error("it is not UTF-8 text")]
    NotText,
    /// What the operating system said.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

/// Reads the regular file `path` as text, refusing anything else and anything over `limit_bytes`.
///
/// The type is checked before opening (opening a FIFO would block) and again on the open file; the
/// read itself stops one byte past the limit, so a file that grows while being read is refused too.
pub fn read_text_limited(path: &Path, limit_bytes: u64) -> Result<String, ReadError> {
    // `metadata` follows symbolic links: a link to a regular file is read.
    let check = |m: &std::fs::Metadata| match non_regular_kind(m.file_type()) {
        Some(kind) => Err(ReadError::NotRegular { kind }),
        None if m.len() > limit_bytes => Err(ReadError::TooLarge { limit_bytes }),
        None => Ok(()),
    };
    check(&std::fs::metadata(path)?)?;
    let file = std::fs::File::open(path)?;
    check(&file.metadata()?)?;
    let mut bytes = Vec::new();
    file.take(limit_bytes + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit_bytes {
        return Err(ReadError::TooLarge { limit_bytes });
    }
    String::from_utf8(bytes).map_err(|_| ReadError::NotText)
}

/// [`read_text_limited`] with [`INPUT_MAX_BYTES`].
pub fn read_text(path: &Path) -> Result<String, ReadError> {
    read_text_limited(path, INPUT_MAX_BYTES)
}

/// What a file that is not a regular file is, in words ("a symbolic link", "a device", "a FIFO", "a
/// socket", "a folder"); `None` for a regular file.
pub fn non_regular_kind(file_type: std::fs::FileType) -> Option<&'static str> {
    if file_type.is_file() {
        return None;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if file_type.is_char_device() || file_type.is_block_device() {
            return Some("a device");
        }
        if file_type.is_fifo() {
            return Some("a FIFO");
        }
        if file_type.is_socket() {
            return Some("a socket");
        }
    }
    Some(if file_type.is_symlink() {
        "a symbolic link"
    } else if file_type.is_dir() {
        "a folder"
    } else {
        "not a regular file"
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_a_regular_file_up_to_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.csv");
        std::fs::write(&p, "12345").unwrap();
        assert_eq!(read_text_limited(&p, 5).unwrap(), "12345");
        assert!(matches!(
            read_text_limited(&p, 4),
            Err(ReadError::TooLarge { limit_bytes: 4 })
        ));
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("data.csv");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(made.success());
        let e = read_text(&fifo).unwrap_err();
        assert!(matches!(e, ReadError::NotRegular { kind: "a FIFO" }), "{e}");
    }

    /// `/dev/zero` never ends: refused from its type before a byte is read.
    #[cfg(unix)]
    #[test]
    fn an_endless_device_is_refused() {
        let e = read_text(Path::new("/dev/zero")).unwrap_err();
        assert!(
            matches!(e, ReadError::NotRegular { kind: "a device" }),
            "{e}"
        );
    }

    #[test]
    fn a_folder_and_binary_data_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        assert!(matches!(
            read_text(dir.path()),
            Err(ReadError::NotRegular { kind: "a folder" })
        ));
        let p = dir.path().join("b");
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert!(matches!(read_text(&p), Err(ReadError::NotText)));
    }
}
