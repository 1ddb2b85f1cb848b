//! The files a design was read from: the design file itself and every file it names (gait data,
//! hip-moment curve, roller, motor and worm-set catalogs), so that a run can refuse to replace a folder
//! that holds one of them.

use super::{DataSource, Design, DesignSource, BUILTIN_NAME};
use std::path::PathBuf;

impl DesignSource {
    /// The design file's path; `None` for the built-in design.
    pub fn path(&self) -> Option<PathBuf> {
        (self.name != BUILTIN_NAME).then(|| PathBuf::from(&self.name))
    }
}

impl Design {
    /// The design file (unless built in) and every file the design read, as paths from the current
    /// folder; built-in tables and catalogs are not files.
    pub fn input_files(&self, source: &DesignSource) -> Vec<PathBuf> {
        let mut files: Vec<PathBuf> = source.path().into_iter().collect();
        if let DataSource::Csv(p) | DataSource::Storage(p) = &self.gait.data {
            files.push(PathBuf::from(p));
        }
        if let Some(curve) = self
            .load_case
            .as_ref()
            .and_then(|l| l.hip_moment_curve.as_ref())
        {
            files.push(source.base_dir.join(curve));
        }
        for catalog in [
            &self.catalog_source,
            &self.motor_catalog_source,
            &self.worm_catalog_source,
        ] {
            if !catalog.starts_with("built-in ") {
                files.push(PathBuf::from(catalog));
            }
        }
        files
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{builtin_design_text, load_design};

    #[test]
    fn a_design_lists_itself_and_every_file_it_reads() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let repo = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        std::fs::copy(repo.join("tests/data/hand_walk.mot"), d.join("walk.mot")).unwrap();
        for c in ["rollers", "motors", "worm_sets"] {
            let from = repo.join(format!("designs/catalogs/{c}.toml"));
            std::fs::copy(from, d.join(format!("{c}.toml"))).unwrap();
        }
        std::fs::write(
            d.join("curve.csv"),
            "stride_fraction,hip_moment_n_m\n0,1\n0.5,-2\n1,1\n",
        )
        .unwrap();
        let text = builtin_design_text()
            .replace("data = \"winter\"", "data = \"walk.mot\"")
            .replace("shift-samples = 25", "shift-samples = 13")
            .replace(
                "[load-case]\n",
                "[load-case]\nhip-moment-curve = \"curve.csv\"\n",
            )
            + "\n[strength]\ncatalog = \"rollers.toml\"\nmotor-catalog = \"motors.toml\"\nworm-catalog = \"worm_sets.toml\"\n";
        let path = d.join("d.toml");
        std::fs::write(&path, text).unwrap();
        let source = DesignSource::from_path(&path).unwrap();
        let design = load_design(&source, &[]).unwrap();
        let names: Vec<String> = design
            .input_files(&source)
            .iter()
            .map(|p| {
                assert!(p.is_file(), "{}", p.display());
                p.strip_prefix(d).unwrap().display().to_string()
            })
            .collect();
        assert_eq!(
            names,
            [
                "d.toml",
                "walk.mot",
                "curve.csv",
                "rollers.toml",
                "motors.toml",
                "worm_sets.toml"
            ]
        );
        let builtin = DesignSource::builtin();
        let design = load_design(&builtin, &[]).unwrap();
        assert!(design.input_files(&builtin).is_empty());
    }
}
