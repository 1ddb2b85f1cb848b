//! `gaitcam export`: the manufacturing drawings (DXF, SVG) and CSV points of each leg's cam (the hip
//! cams, and the knee cams of a design with a `[knee-cam]`), and on request the interchange formats,
//! written as one set. [`draw_cams`] draws both joints' cams; `gaitcam run` draws its `drawings/` with it
//! too, under the same bore and keyway (`export::bore::drawing_options`).

use crate::design::Design;
use crate::export::bore::{drawing_options, BoreSource};
use crate::export::marks::BORE_CHECK_ID;
use crate::export::{
    export_cams, opensim, with_knee_cams, DrawingChecks, DrawingUnits, Export, ExportError,
    ExportOptions, KeyStandard,
};
use crate::io::output::{
    check_folder_target, replace_folder, OutputFile, WriteError, DRAWINGS_FOLDER_SUFFIX,
};
use crate::stages::analysis::{Analysis, AnalysisError, Scope};
use crate::stages::cam::CamStage;
use std::path::{Path, PathBuf};

/// What to export and where.
#[derive(Debug, Clone)]
pub struct ExportRequest {
    /// The drawings' settings; their bore and keyway are decided by `bore_m` and `keyway`.
    pub options: ExportOptions,
    /// The bore diameter, m, when given (else decided: `export::bore`).
    pub bore_m: Option<f64>,
    /// The keyway standard, when given (else the bore's).
    pub keyway: Option<KeyStandard>,
    /// Also the OpenSim storage of the device's hip moment (`device_hip_moment.sto`).
    pub hip_moment_sto: bool,
    /// The output folder (default [`drawings_out_dir`]).
    pub out_dir: Option<PathBuf>,
    /// Replace an earlier export there.
    pub force: bool,
}

/// Why an export could not run (bad input or internal failure; exit 2).
#[derive(Debug, thiserror::Error)]
pub enum ExportJobError {
    /// The output folder holds an earlier export and `force` was not given.
    #[error("{}: exists; --force replaces it", .0.display())]
    Exists(PathBuf),
    /// The design could not be analysed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A drawing failed for a reason that is not the design's (a bug or a bad setting).
    #[error(transparent)]
    Export(#[from] ExportError),
    /// The files could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// What an export did.
#[derive(Debug)]
pub struct Exported {
    /// The bore drawn, m, and where it came from (`None` when no cam could be drawn).
    pub bore: Option<(f64, BoreSource)>,
    /// The drawings' units.
    pub units: DrawingUnits,
    /// The fit figures and the files written (`None` when nothing was written).
    pub written: Option<(String, Vec<(PathBuf, usize)>)>,
    /// What failed or could not be made, one line each.
    pub problems: Vec<String>,
    /// Every drawing made, and none marked NOT FOR MANUFACTURE.
    pub passes: bool,
}

impl Exported {
    /// Where the bore came from, for people (nothing when it was given).
    pub fn bore_note(&self) -> Option<String> {
        let (bore_m, source) = self.bore?;
        let bore = length(bore_m, self.units);
        match source {
            BoreSource::Given => None,
            BoreSource::StrengthCheck => {
                Some(format!("bore {bore} (from the cam shaft's strength check)"))
            }
            BoreSource::Default => Some(format!(
                "bore {bore} (the default: the strength checks were not evaluated)"
            )),
        }
    }

    /// The fit figures, then each file written with its size.
    pub fn text(&self) -> Option<String> {
        let (curves, files) = self.written.as_ref()?;
        let mut text = curves.clone();
        for (path, bytes) in files {
            text.push_str(&format!("  {} ({bytes} bytes)\n", path.display()));
        }
        Some(text)
    }
}

/// The default output folder of a design's drawings: `outputs/<design-name>-drawings/`, beside the run
/// folder (whose `drawings/` is the run's own).
pub fn drawings_out_dir(design: &Design) -> PathBuf {
    PathBuf::from("outputs").join(format!("{}{DRAWINGS_FOLDER_SUFFIX}", design.name))
}

/// The drawings of the cams of `stage` (the hip cams) and of the analysis' knee cams, each marked by its
/// checks (`DrawingChecks`).
pub fn draw_cams(
    design: &Design,
    analysis: &Analysis,
    stage: &CamStage,
    options: &ExportOptions,
) -> Result<Export, ExportError> {
    let checks = DrawingChecks::of(analysis);
    let hip = export_cams(design, &analysis.trajectories, stage, &checks, options)?;
    with_knee_cams(design, analysis.knee.as_ref(), &checks, options, hip)
}

/// Exports `design`'s cams as `request` asks. Refused before any work: a target that is not a folder,
/// or an earlier export without `force`. The strength checks always run: the cam shaft's least diameter
/// checks the bore, and the cam part's checks (follower, contact, shaft) mark a drawing that fails them;
/// the `.sto` needs the loads.
pub fn export(design: &Design, request: &ExportRequest) -> Result<Exported, ExportJobError> {
    let out_dir = request
        .out_dir
        .clone()
        .unwrap_or_else(|| drawings_out_dir(design));
    check_folder_target(&out_dir)?;
    if !request.force && holds_anything(&out_dir) {
        return Err(ExportJobError::Exists(out_dir));
    }
    let analysis = Analysis::of(design, &Scope::full())?;
    let units = request.options.units;
    let mut exported = Exported {
        bore: None,
        units,
        written: None,
        problems: Vec::new(),
        passes: false,
    };
    let stage = match &analysis.cams {
        Ok(s) => s,
        Err(infeasible) => {
            let line = format!("infeasible design, no cam to draw: {infeasible}");
            exported.problems.push(line);
            return Ok(exported);
        }
    };
    let (options, source) = drawing_options(
        design,
        &analysis,
        request.options.clone(),
        request.bore_m,
        request.keyway,
    );
    exported.bore = Some((options.bore_diameter_m, source));
    let mut export = match draw_cams(design, &analysis, stage, &options) {
        Ok(e) => e,
        Err(e) if e.is_design_outcome() => {
            exported.problems.push(format!("drawings NOT MADE: {e}"));
            return Ok(exported);
        }
        Err(e) => return Err(e.into()),
    };
    if request.hip_moment_sto {
        let Some(loads) = analysis.loads.loads() else {
            let why = analysis
                .loads
                .walking_check()
                .and_then(|c| c.note)
                .unwrap_or_else(|| "no loads".into());
            let line = format!("{} NOT MADE: {why}", opensim::MOMENT_FILE);
            exported.problems.push(line);
            return Ok(exported);
        };
        export.files.push((
            opensim::MOMENT_FILE.to_string(),
            opensim::device_hip_moment_sto(design, &stage.settings, loads).into_bytes(),
        ));
    }
    // One set: written into a temporary folder beside the target and swapped in whole, so that a refused,
    // failed or killed export leaves the earlier set as it was.
    let files: Vec<OutputFile> = export
        .files
        .iter()
        .map(|(name, bytes)| OutputFile {
            name: name.clone(),
            bytes: bytes.clone(),
        })
        .collect();
    let about = format!(
        "gaitcam export of design {}, hash {}",
        design.name, design.content_hash
    );
    let written = replace_folder(&out_dir, &files, &about)?;
    let sizes = written
        .into_iter()
        .zip(&files)
        .map(|(path, f)| (path, f.bytes.len()))
        .collect();
    exported.written = Some((export.curves_text(), sizes));
    exported.passes = true;
    for leg in export.legs.iter().filter(|l| !l.verdict.passes()) {
        exported.passes = false;
        exported.problems.push(format!(
            "{} drawn marked {}: {}",
            leg.label(),
            leg.verdict.heading(),
            leg.verdict.lines(units).join("; ")
        ));
    }
    if let Some(least) = export
        .legs
        .iter()
        .flat_map(|l| &l.verdict.failed)
        .filter(|c| c.id == BORE_CHECK_ID)
        .map(|c| c.limit)
        .reduce(f64::max)
    {
        exported.problems.push(format!(
            "bore {} below the cam shaft's least diameter {} (gaitcam check: shaft.diameter)",
            length(options.bore_diameter_m, units),
            length(least, units)
        ));
    }
    if let Some(Err(infeasible)) = analysis.knee.as_ref().map(|k| &k.cams) {
        exported.passes = false;
        let line = format!("knee cams NOT DRAWN: infeasible: {infeasible}");
        exported.problems.push(line);
    }
    Ok(exported)
}

/// True when `dir` is a folder with anything in it.
fn holds_anything(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut entries| entries.next().is_some())
}

/// A length in the drawing's units: "31.55 mm", "1.2421 in".
fn length(value_m: f64, units: DrawingUnits) -> String {
    format!(
        "{:.*} {}",
        units.decimals(),
        value_m * units.per_metre(),
        units.name()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::{load_design, DesignSource};

    /// Issue 26: the bore, keyway and knee-cam drawings were decided in `cli/export.rs` and again in
    /// `pipeline/mod.rs`. `gaitcam export` and `gaitcam run` now draw through one decision
    /// (`export::bore::drawing_options`, `draw_cams`): for the same design, every file of the export is
    /// byte for byte the run's `drawings/` file of the same name, the bore the strength checks selected.
    #[test]
    fn export_and_run_draw_the_same_bore() {
        let source = DesignSource::builtin();
        let design = load_design(&source, &[]).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let request = ExportRequest {
            options: ExportOptions::default(),
            bore_m: None,
            keyway: None,
            hip_moment_sto: false,
            out_dir: Some(dir.path().join("drawings")),
            force: false,
        };
        let exported = export(&design, &request).unwrap();
        let (bore_m, source_of_bore) = exported.bore.unwrap();
        assert_eq!(source_of_bore, BoreSource::StrengthCheck);
        assert_ne!(bore_m, ExportOptions::default().bore_diameter_m);
        let run_dir = dir.path().join("run");
        crate::jobs::run::run(&design, &source, &[], &run_dir, &mut |_| {}).unwrap();
        let (_, files) = exported.written.unwrap();
        assert!(files
            .iter()
            .any(|(p, _)| p.extension().is_some_and(|e| e == "dxf")));
        for (path, _) in &files {
            let name = path.file_name().unwrap();
            let from_run = std::fs::read(run_dir.join("drawings").join(name)).unwrap();
            assert!(
                std::fs::read(path).unwrap() == from_run,
                "{}",
                path.display()
            );
        }
    }
}
