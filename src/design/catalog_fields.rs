//! The catalogs a design uses: `[strength] catalog` (rollers), `motor-catalog` and `worm-catalog`, each
//! a path relative to the design file or, without the key, the built-in file of `designs/catalogs/`.
//! The files are read by `io::catalog` (serde); a catalog that cannot be read or parsed is a problem at
//! its key, with the path and the catalog's own message (row and field), and the built-in catalog stands
//! in so the rest of the design is still checked.

use super::problems::Problems;
use super::reader::Section;
use crate::io::catalog::motors::MotorCatalog;
use crate::io::catalog::read::CatalogError;
use crate::io::catalog::rollers::FollowerCatalog;
use crate::io::catalog::worm_sets::WormSetCatalog;
use toml::Table;

/// The built-in roller follower catalog (`designs/catalogs/rollers.toml`).
pub const BUILTIN_CATALOG: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/catalogs/rollers.toml"
));
/// The built-in motor catalog (`designs/catalogs/motors.toml`).
pub const BUILTIN_MOTORS: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/catalogs/motors.toml"
));
/// The built-in worm-set catalog (`designs/catalogs/worm_sets.toml`).
pub const BUILTIN_WORM_SETS: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/designs/catalogs/worm_sets.toml"
));

/// The drive catalogs a design uses.
#[derive(Debug, Clone, Default)]
pub struct DriveCatalogs {
    /// Motors.
    pub motors: MotorCatalog,
    /// Worm sets.
    pub worm_sets: WormSetCatalog,
    /// Where the motors came from.
    pub motor_source: String,
    /// Where the worm sets came from.
    pub worm_source: String,
}

fn read_or_builtin<T>(
    s: &Section,
    key: &str,
    builtin: (&str, &str),
    base_dir: &std::path::Path,
    parse: impl Fn(&str) -> Result<T, CatalogError>,
    p: &mut Problems,
) -> (T, String) {
    let fallback = || parse(builtin.1).expect("built-in catalog parses");
    if !s.has(key) {
        return (fallback(), format!("built-in {}", builtin.0));
    }
    let rel = s.string(key, None, p);
    let path = base_dir.join(&rel);
    // The same bounded, regular-file-only reader as every other input (a FIFO blocked, /dev/zero
    // read without bound).
    match crate::io::input::read_text(&path).map(|t| parse(&t)) {
        Ok(Ok(c)) => (c, path.display().to_string()),
        Ok(Err(e)) => {
            p.push(s.path_of(key), format!("{}: {e}", path.display()));
            (fallback(), rel)
        }
        Err(e) => {
            p.push(
                s.path_of(key),
                format!("cannot read \"{}\": {e}", path.display()),
            );
            (fallback(), rel)
        }
    }
}

/// The motor and worm-set catalogs of `[strength]` (paths relative to the design file) or the built-in ones.
pub fn drive_catalogs(s: &Section, base_dir: &std::path::Path, p: &mut Problems) -> DriveCatalogs {
    let (motors, ms) = read_or_builtin(
        s,
        "motor-catalog",
        ("designs/catalogs/motors.toml", BUILTIN_MOTORS),
        base_dir,
        MotorCatalog::from_toml_str,
        p,
    );
    let (worm_sets, ws) = read_or_builtin(
        s,
        "worm-catalog",
        ("designs/catalogs/worm_sets.toml", BUILTIN_WORM_SETS),
        base_dir,
        WormSetCatalog::from_toml_str,
        p,
    );
    DriveCatalogs {
        motors,
        worm_sets,
        motor_source: ms,
        worm_source: ws,
    }
}

/// The roller catalog: `[strength] catalog` (a path relative to the design file) or the built-in one;
/// with the drive catalogs.
pub fn catalog(
    root: &Section,
    base_dir: &std::path::Path,
    p: &mut Problems,
) -> (String, FollowerCatalog, DriveCatalogs) {
    let empty = Table::new();
    let s = root
        .section("strength", false, p)
        .unwrap_or_else(|| Section::absent(&root.path_of("strength"), &empty));
    let (rollers, source) = read_or_builtin(
        &s,
        "catalog",
        ("designs/catalogs/rollers.toml", BUILTIN_CATALOG),
        base_dir,
        FollowerCatalog::from_toml_str,
        p,
    );
    let drive = drive_catalogs(&s, base_dir, p);
    s.finish(p);
    (source, rollers, drive)
}

#[cfg(test)]
mod tests {
    use super::super::{load_design, DesignSource};

    /// A motor catalog with gearmotors only and a design naming a step motor: the design is refused at
    /// `foot-release.motor` (the reader took the catalog's first step motor as a stand-in and panicked
    /// on an empty list).
    #[test]
    fn a_catalog_without_step_motors_refuses_the_named_one_without_a_panic() {
        let dir = tempfile::tempdir().unwrap();
        let gearmotors = super::BUILTIN_MOTORS
            .split("\n[[")
            .filter(|part| !part.starts_with("step-motor]]"))
            .collect::<Vec<_>>()
            .join("\n[[");
        std::fs::write(dir.path().join("m.toml"), gearmotors).unwrap();
        let mut source = DesignSource::builtin();
        source.base_dir = dir.path().to_path_buf();
        source
            .text
            .push_str("\n[strength]\nmotor-catalog = \"m.toml\"\n");
        let e = load_design(&source, &[]).unwrap_err();
        let p = e
            .problems
            .iter()
            .find(|p| p.path == "foot-release.motor")
            .unwrap_or_else(|| panic!("{e}"));
        assert!(
            p.message
                .starts_with("\"AM23-150-2\" is not in the step motor catalog"),
            "{}",
            p.message
        );
    }
}
