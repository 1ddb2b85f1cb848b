//! Helpers: run the binary, write temporary design files.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The result of one command.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `gaitcam` with `args` in `dir`.
pub fn gaitcam_in(dir: &Path, args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_gaitcam"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("gaitcam runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).to_string(),
        stderr: String::from_utf8_lossy(&out.stderr).to_string(),
    }
}

/// Runs `gaitcam` with `args` in the repository root.
pub fn gaitcam(args: &[&str]) -> Run {
    gaitcam_in(&repo(), args)
}

/// The repository root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The reference design's text.
pub fn thesis_text() -> String {
    std::fs::read_to_string(repo().join("designs/thesis_foot_release.toml")).unwrap()
}

/// Writes `text` to `name` in a new temporary folder; returns the folder (kept alive) and the path.
pub fn temp_file(name: &str, text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

/// The reference design with one line replaced (`from` must occur exactly once).
pub fn thesis_with(from: &str, to: &str) -> String {
    let text = thesis_text();
    assert_eq!(
        text.matches(from).count(),
        1,
        "{from:?} must occur once in the reference design"
    );
    text.replace(from, to)
}

/// Files in a folder (recursively), if it exists.
pub fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(files_in(&p));
            } else {
                out.push(p);
            }
        }
    }
    out
}

/// Makes a FIFO at `path` (with the `mkfifo` program).
#[cfg(unix)]
pub fn mkfifo(path: &Path) {
    let made = Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo runs");
    assert!(made.success(), "mkfifo {}", path.display());
}

/// A tool a test needs is missing: the test fails, saying what to install (never a silent "ok" that ran
/// nothing). `.ci/run` installs every such tool; tests/interop/README.md lists them.
#[track_caller]
pub fn missing(what: &str) -> ! {
    panic!(
        "{what} is required by this test and was not found; install it (`bash .ci/run` does: see \
         tests/interop/README.md) and run the tests again"
    );
}

/// `gaitcam run` with `args` (a design and `--set`s; `--quiet` is added) into a fresh temporary folder:
/// the folder's guard, the run folder inside it, and the run.
pub fn run_in_temp(args: &[&str]) -> (tempfile::TempDir, PathBuf, Run) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let mut all = vec!["run", "--quiet", "--out", out.to_str().unwrap()];
    all.extend_from_slice(args);
    let r = gaitcam(&all);
    (dir, out, r)
}
