//! The set of files of a cam stage's cams: per leg the drawings (DXF, SVG), the CSV points and the
//! interchange files the options ask for, named `<joint>_cam_<leg>_<units>`; after them the hip cams'
//! device motion (`.mot`).

use super::exported::leg_export;
use super::marks::marked_cam_drawing;
use super::profile::Curve;
use super::sheet::CamSheet;
use super::{
    chord_dxf, cmm, dxf_bytes, opensim, points_csv, sldcrv, svg_string, ContourForm, DrawingChecks,
    DrawingUnits, Export, ExportError, ExportOptions,
};
use crate::core::legs::{Joint, Leg};
use crate::design::Design;
use crate::stages::cam::{CamLeg, CamStage};
use crate::stages::trajectory::{HipTrajectories, LegTrajectory};

/// The file names of one leg's hip cam drawings: `hip_cam_<leg>_<units>.dxf`, `.svg`,
/// `hip_cam_<leg>_<units>_points.csv`.
pub fn file_stem(leg: Leg, units: DrawingUnits) -> String {
    joint_file_stem(Joint::Hip, leg, units)
}

/// The file names of one joint's cam drawings: `<joint>_cam_<leg>_<units>` (`knee_cam_right_mm.dxf`).
pub fn joint_file_stem(joint: Joint, leg: Leg, units: DrawingUnits) -> String {
    format!("{}_cam_{}_{}", joint.name(), leg.name(), units.name())
}

/// Draws every leg's cam of the cam stage (a hip or a knee cam stage: the files are named after its
/// joint) and returns the files with the fit figures. The device motion (`.mot`) is the hip cams'. A cam
/// that fails a check of `checks` (or its bore the cam shaft's least diameter), or whose checks are not
/// all evaluated, is drawn with the "NOT FOR MANUFACTURE" note ([`super::marks`]) in every drawing (DXF, SVG,
/// chord DXF).
pub fn export_cams(
    design: &Design,
    traj: &HipTrajectories,
    stage: &CamStage,
    checks: &DrawingChecks,
    options: &ExportOptions,
) -> Result<Export, ExportError> {
    options.validate()?;
    let mut out = Export {
        files: Vec::new(),
        legs: Vec::new(),
    };
    for cam in &stage.legs {
        let (sheet, verdict) = marked_cam_drawing(
            design,
            &stage.settings,
            traj.leg(cam.leg),
            cam,
            checks,
            options,
        )?;
        let stem = joint_file_stem(cam.joint, cam.leg, options.units);
        if options.formats.dxf {
            out.files.push((
                format!("{stem}.dxf"),
                dxf_bytes(
                    &sheet.drawing,
                    options.contour,
                    &guid_seed(design, cam),
                    cam.leg,
                )?,
            ));
        }
        if options.formats.svg {
            out.files.push((
                format!("{stem}.svg"),
                svg_string(&sheet.drawing, &sheet.title).into_bytes(),
            ));
        }
        if options.formats.csv {
            out.files.push((
                format!("{stem}_points.csv"),
                points_csv(cam, options.units).into_bytes(),
            ));
        }
        interchange_files(
            design,
            traj.leg(cam.leg),
            stage,
            cam,
            &sheet,
            options,
            &mut out,
        )?;
        out.legs.push(leg_export(cam, &sheet, verdict));
    }
    if options.formats.opensim && stage.settings.joint == Joint::Hip {
        out.files.push((
            opensim::MOTION_FILE.to_string(),
            opensim::device_motion_mot(design, traj, stage)?.into_bytes(),
        ));
    }
    Ok(out)
}

/// What the DXF's fixed GUIDs are made from: the design's hash for a hip cam (as always), the hash and
/// the joint for another joint's cam, so that the knee cam's file is not the hip cam's by its GUIDs.
fn guid_seed(design: &Design, cam: &CamLeg) -> String {
    match cam.joint {
        Joint::Hip => design.content_hash.clone(),
        joint => format!("{} {}", design.content_hash, joint.name()),
    }
}

/// One leg's interchange files (SolidWorks curves, CMM point lists, chord DXF), as `options` asks.
fn interchange_files(
    design: &Design,
    traj: &LegTrajectory,
    stage: &CamStage,
    cam: &CamLeg,
    sheet: &CamSheet,
    options: &ExportOptions,
    out: &mut Export,
) -> Result<(), ExportError> {
    let stem = joint_file_stem(cam.joint, cam.leg, options.units);
    if options.formats.sldcrv {
        for curve in Curve::ALL {
            out.files.push((
                format!("{stem}_{}.sldcrv", curve.slug()),
                sldcrv::sldcrv_text(cam, curve, options.units).into_bytes(),
            ));
        }
    }
    if options.formats.cmm {
        for curve in [Curve::InnerFlank, Curve::OuterFlank] {
            let points = cmm::cmm_points(&stage.settings, traj, curve, options.cmm_spacing_m)
                .map_err(|failure| ExportError::Fit {
                    leg: cam.leg,
                    curve: curve.name(),
                    failure,
                })?;
            out.files.push((
                format!("{stem}_{}_cmm.csv", curve.slug()),
                cmm::cmm_csv(&points, options.units, options.cmm_decimals).into_bytes(),
            ));
        }
    }
    if options.formats.chord_dxf {
        let chords = chord_dxf::chord_curves(&stage.settings, traj, options.chord_tolerance_m)?;
        let drawing =
            chord_dxf::chord_drawing(sheet, &chords, options.chord_tolerance_m, options.units);
        out.files.push((
            format!("{stem}_chords.dxf"),
            dxf_bytes(
                &drawing,
                ContourForm::Polyline,
                &guid_seed(design, cam),
                cam.leg,
            )?,
        ));
    }
    Ok(())
}

/// The files only: (file name, bytes) for every leg, for callers that just write them.
pub fn export_files(
    design: &Design,
    traj: &HipTrajectories,
    stage: &CamStage,
    checks: &DrawingChecks,
    options: &ExportOptions,
) -> Result<Vec<(String, Vec<u8>)>, ExportError> {
    Ok(export_cams(design, traj, stage, checks, options)?.files)
}
