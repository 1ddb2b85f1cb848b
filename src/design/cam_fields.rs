//! The fields every cam-modulated slider crank has, read by one reader for `[hip-cam]` and `[knee-cam]`,
//! and the rest of the `[knee-cam]` section: its limits and its drive from the hip cam's shaft.

use super::problems::Problems;
use super::reader::Section;
use super::strength_fields as sf;
use super::types::{
    CamDrive, CamGeometrySpec, CamLinkageSpec, CamSynthesisSpec, KinematicLimits, KneeCamSpec,
};
use super::validate::MAX_CAM_SAMPLES;
use crate::core::sampling::Sampling;
use crate::core::units::Dimension::*;
use crate::math::kinematics::Branch;
use crate::math::strength::FollowerSpec;
use toml::Table;

/// Reads the linkage, roller and sampling fields of a cam section (`[hip-cam]` or `[knee-cam]`):
/// `samples`, `r1`, `r3`, `r4`, `theta1`, `theta2`, `guide-offset`, `branch`, `crank-offset`,
/// `roller-diameter`, `rim-width`, `[links]`, `sampling`, `first-guess-r2`, `first-guess-theta3`.
/// Defaults are documented in `docs/design-file.md`.
pub(super) fn cam_geometry(c: &Section, p: &mut Problems) -> CamGeometrySpec {
    let linkage = CamLinkageSpec {
        // `run` holds about 25 KB a sample (its files about 5 KB a sample) and its optimizer's time grows
        // with them: 100 000 samples (0.0036 deg of cam angle) need about 2.5 GB; 1 000 000 needed 17 GB.
        samples: c.integer("samples", Some(360), 8..=MAX_CAM_SAMPLES, p) as usize,
        r1_m: c.positive("r1", Length, None, p),
        r3_m: c.positive("r3", Length, None, p),
        r4_m: c.positive("r4", Length, None, p),
        theta1_rad: c.quantity("theta1", Angle, None, p),
        theta2_rad: c.quantity("theta2", Angle, None, p),
        guide_offset_m: c.quantity("guide-offset", Length, Some(0.0), p),
        branch: c
            .choice(
                "branch",
                &[("outward", Branch::Outward), ("inward", Branch::Inward)],
                Some(Branch::Outward),
                p,
            )
            .unwrap_or(Branch::Outward),
        crank_offset_rad: c.quantity("crank-offset", Angle, Some(0.0), p),
    };
    let roller_diameter_m = c.positive(
        "roller-diameter",
        Length,
        Some(FollowerSpec::default().roller_diameter_m),
        p,
    );
    let d = CamSynthesisSpec::default();
    let synthesis = CamSynthesisSpec {
        rim_width_m: c.positive("rim-width", Length, Some(d.rim_width_m), p),
        link_bars: sf::link_bars(c, p),
        sampling: c
            .choice(
                "sampling",
                &[
                    ("periodic", Sampling::Periodic),
                    ("closed", Sampling::Closed),
                ],
                Some(d.sampling),
                p,
            )
            .unwrap_or(d.sampling),
        first_guess_r2_m: c.positive("first-guess-r2", Length, Some(d.first_guess_r2_m), p),
        first_guess_theta3_rad: c.quantity(
            "first-guess-theta3",
            Angle,
            Some(d.first_guess_theta3_rad),
            p,
        ),
    };
    CamGeometrySpec {
        linkage,
        roller_diameter_m,
        synthesis,
    }
}

/// The `[knee-cam]` section, if the design has one: the same linkage fields as `[hip-cam]`
/// ([`cam_geometry`]), `[knee-cam.limits]` with the keys of `[limits]` (each defaulting to the design's),
/// and `[knee-cam.drive]` (`ratio`, `phase`).
pub(super) fn knee_cam_spec(
    root: &Section,
    design_limits: &KinematicLimits,
    p: &mut Problems,
) -> Option<KneeCamSpec> {
    let c = root.section("knee-cam", false, p)?;
    let geometry = cam_geometry(&c, p);
    let empty = Table::new();
    let limits = c
        .section("limits", false, p)
        .unwrap_or_else(|| Section::absent(&c.path_of("limits"), &empty));
    let limits = super::validate::limits_of(&limits, design_limits, p);
    let drive = drive_spec(&c, p);
    c.finish(p);
    Some(KneeCamSpec {
        geometry,
        limits,
        drive,
    })
}

/// `[knee-cam.drive]`: `ratio` (knee cam revolutions per hip cam revolution, default 1) and `phase` (the
/// knee cam's shaft ahead of the hip cam's, default 0 deg).
fn drive_spec(c: &Section, p: &mut Problems) -> CamDrive {
    let empty = Table::new();
    let s = c
        .section("drive", false, p)
        .unwrap_or_else(|| Section::absent(&c.path_of("drive"), &empty));
    let d = CamDrive::default();
    let ratio = s.number("ratio", Some(d.ratio), p);
    // A cam profile is one function of its angle: a knee cam turning r times a stride repeats its motion
    // r times a revolution, which only a knee curve of period 1/r could do; one turning once in k strides
    // would need the synthesis over k strides. Neither is implemented: the ratio must be 1.
    if ratio.is_finite() && ratio != 1.0 {
        p.push(
            s.path_of("ratio"),
            format!("only 1 (the knee cam turns with the hip cam's shaft, one revolution a stride) is implemented, got {ratio}"),
        );
    }
    let phase_rad = s.quantity("phase", Angle, Some(d.phase_rad), p);
    s.finish(p);
    CamDrive { ratio, phase_rad }
}
