//! Hertz contact stress between the roller and the cam flank at every phase, against the allowable for the
//! cam's hardness.
//!
//! The roller (radius R) is captured in a groove whose two flanks are the pitch curve offset by R along
//! its normal. With the pitch curvature kappa (> 0 convex, see `DriveState`), the flank on the cam-centre
//! side of the pitch curve (the *inner* flank, loaded when N > 0) has radius of curvature 1/kappa - R and
//! the *outer* flank -(1/kappa + R) (concave where the pitch curve is convex). The curvature sum of the
//! contact, 1/R + 1/rho_flank, is then 1 / R_eff with
//!
//! ```text
//!     inner flank: R_eff = R (1 - R kappa)        outer flank: R_eff = R (1 + R kappa)
//! ```
//!
//! R_eff <= 0 means the flank is undercut (the roller is larger than a convex pitch radius): no true
//! contact, reported as a failing check. The stress is the Hertz line-contact pressure (`hertz`) with the
//! roller width as contact length, the roller's and the cam's E and nu, and the force |N| of the load path.
//! Under a load envelope both flanks are checked at every phase with |N|; under a curve only the loaded one.

use serde::Serialize;

use super::check::{Check, CheckList, Location};
use super::hertz::line_contact;
use super::load_path::PhaseLoads;
use super::material::Material;

/// Which groove flank.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Flank {
    /// The flank on the cam-centre side of the pitch curve (loaded when the cam pushes outward, N > 0).
    Inner,
    /// The flank away from the cam centre (loaded when N < 0).
    Outer,
}

impl Flank {
    /// `inner` or `outer`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Inner => "inner",
            Self::Outer => "outer",
        }
    }

    /// R_eff / R = 1 - R kappa (inner) or 1 + R kappa (outer).
    pub fn radius_ratio(self, roller_radius_m: f64, pitch_curvature_per_m: f64) -> f64 {
        match self {
            Self::Inner => 1.0 - roller_radius_m * pitch_curvature_per_m,
            Self::Outer => 1.0 + roller_radius_m * pitch_curvature_per_m,
        }
    }
}

/// The contact at one phase on one flank.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactPhase {
    /// Stride fraction.
    pub stride_fraction: f64,
    /// Time since heel strike, in s.
    pub time_s: f64,
    /// The flank.
    pub flank: Flank,
    /// Contact force |N|, in N.
    pub force_n: f64,
    /// Effective radius R_eff, in m (<= 0: undercut).
    pub effective_radius_m: f64,
    /// Hertz pressure, in Pa (0 when undercut).
    pub max_pressure_pa: f64,
    /// Half-width of the contact band, in m.
    pub half_width_m: f64,
}

/// The peak on one flank.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlankPeak {
    /// Largest Hertz pressure, in Pa.
    pub max_pressure_pa: f64,
    /// The phase where it occurs.
    pub at: ContactPhase,
}

/// The roller-on-flank contact over the cycle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactReport {
    /// Roller diameter, in m.
    pub roller_diameter_m: f64,
    /// Contact length (roller width), in m.
    pub roller_width_m: f64,
    /// Where the width comes from.
    pub roller_width_source: String,
    /// The allowable Hertz pressure, in Pa (`None`: no hardness or allowable given).
    pub allowable_pa: Option<f64>,
    /// Where the allowable comes from.
    pub allowable_source: String,
    /// Peak on the inner flank.
    pub inner_flank: Option<FlankPeak>,
    /// Peak on the outer flank.
    pub outer_flank: Option<FlankPeak>,
    /// Every loaded phase and flank.
    pub phases: Vec<ContactPhase>,
}

/// What the contact analysis needs besides the phases.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSetup<'a> {
    /// Roller diameter, in m.
    pub roller_diameter_m: f64,
    /// Roller width, in m.
    pub roller_width_m: f64,
    /// Where the width comes from.
    pub roller_width_source: String,
    /// Cam material.
    pub cam: &'a Material,
    /// Roller material.
    pub roller: &'a Material,
    /// Both flanks at every phase (load envelope).
    pub envelope: bool,
    /// The simulated peak follower force of the load case, in N.
    pub simulated_force_n: Option<f64>,
}

const METHOD: &str = "Hertz line contact, p = sqrt(F / (pi l R_eff c)), c = sum (1 - nu^2) / E \
                      (Shigley MED 10th ed. eqs. 3-73, 3-74); R_eff = R (1 -/+ R kappa) for the inner/outer flank";

/// The allowable contact pressure of a cam and roller pair, in Pa, and where it comes from: the lower of
/// the two materials' allowables (`Material::contact_allowable`), the cam's alone when the roller has none,
/// the roller's when the cam has none; `None` when neither has one.
pub fn allowable_pa(cam: &Material, roller: &Material) -> Option<(f64, String)> {
    match (cam.contact_allowable(), roller.contact_allowable()) {
        (Some(c), Some(r)) if r.stress_pa < c.stress_pa => {
            Some((r.stress_pa, format!("roller: {}", r.source)))
        }
        (Some(c), _) => Some((c.stress_pa, format!("cam: {}", c.source))),
        (None, Some(r)) => Some((
            r.stress_pa,
            format!(
                "roller only (cam has no hardness or allowable): {}",
                r.source
            ),
        )),
        (None, None) => None,
    }
}

/// Hertz stress at every phase and the contact checks (module doc).
pub fn analyse_contact(phases: &[PhaseLoads], setup: &ContactSetup) -> (ContactReport, CheckList) {
    let r = 0.5 * setup.roller_diameter_m;
    let l = setup.roller_width_m;
    let compliance = setup.cam.compliance_per_pa() + setup.roller.compliance_per_pa();
    let mut out = CheckList::default();
    let mut rows = Vec::new();
    for p in phases {
        let f = p.normal_force_n.abs();
        if f == 0.0 {
            continue;
        }
        let flanks: &[Flank] = if setup.envelope {
            &[Flank::Inner, Flank::Outer]
        } else if p.normal_force_n > 0.0 {
            &[Flank::Inner]
        } else {
            &[Flank::Outer]
        };
        for &flank in flanks {
            let ratio = flank.radius_ratio(r, p.pitch_curvature_per_m);
            let r_eff = r * ratio;
            let hertz = (ratio > 0.0)
                .then(|| line_contact(f, l, 1.0 / r_eff, compliance))
                .flatten();
            rows.push(ContactPhase {
                stride_fraction: p.stride_fraction,
                time_s: p.time_s,
                flank,
                force_n: f,
                effective_radius_m: r_eff,
                max_pressure_pa: hertz.map_or(0.0, |h| h.max_pressure_pa),
                half_width_m: hertz.map_or(0.0, |h| h.half_width_m),
            });
        }
    }
    let allowable = allowable_pa(setup.cam, setup.roller);
    let peak_of = |flank: Flank| -> Option<FlankPeak> {
        rows.iter()
            .filter(|c| c.flank == flank && c.effective_radius_m > 0.0)
            .max_by(|a, b| a.max_pressure_pa.total_cmp(&b.max_pressure_pa))
            .map(|c| FlankPeak {
                max_pressure_pa: c.max_pressure_pa,
                at: *c,
            })
    };
    let inner = peak_of(Flank::Inner);
    let outer = peak_of(Flank::Outer);
    for (flank, peak) in [(Flank::Inner, inner), (Flank::Outer, outer)] {
        let id = format!("contact.{}_flank", flank.name());
        // Undercut where the flank is loaded.
        let worst = rows
            .iter()
            .filter(|c| c.flank == flank)
            .min_by(|a, b| a.effective_radius_m.total_cmp(&b.effective_radius_m));
        if let Some(w) = worst.filter(|w| w.effective_radius_m <= 0.0) {
            let rk = 1.0 - w.effective_radius_m / r;
            out.push(
                Check::at_most(format!("{id}.undercut"), rk, 1.0, "1")
                    .describe(format!("roller radius / convex radius of the pitch curve behind the {} flank", flank.name()))
                    .method("undercut when R / rho_pitch >= 1 (R_eff = R (1 - R/rho) <= 0)")
                    .at(Location::stride(w.stride_fraction, w.time_s))
                    .note("the flank is undercut where it is loaded; the contact stress there is unbounded"),
            );
        }
        let Some(peak) = peak else { continue };
        match &allowable {
            Some((limit, source)) => {
                let mut c = Check::at_most(id, peak.max_pressure_pa, *limit, "Pa")
                    .describe(format!(
                        "Hertz pressure on the {} flank: {:.0} N, R_eff = {:.2} mm, width {:.1} mm",
                        flank.name(),
                        peak.at.force_n,
                        peak.at.effective_radius_m * 1e3,
                        l * 1e3
                    ))
                    .method(METHOD)
                    .at(Location::stride(peak.at.stride_fraction, peak.at.time_s))
                    .note(format!("allowable from {source}"));
                if setup.envelope {
                    c = c.note("load envelope: |M| peak applied at every phase, both flanks checked");
                }
                out.push(c);
            }
            None => out.skip(id, "no allowable contact stress: give the cam material's hardness-hrc or allowable-contact-stress"),
        }
    }
    if let Some(f_sim) = setup.simulated_force_n {
        let sharpest = rows
            .iter()
            .filter(|c| c.effective_radius_m > 0.0)
            .min_by(|a, b| a.effective_radius_m.total_cmp(&b.effective_radius_m));
        match (sharpest, &allowable) {
            (Some(s), Some((limit, source))) => {
                let p = line_contact(f_sim, l, 1.0 / s.effective_radius_m, compliance)
                    .map_or(0.0, |h| h.max_pressure_pa);
                out.push(
                    Check::at_most("contact.simulated_force", p, *limit, "Pa")
                        .describe(format!(
                            "Hertz pressure of the load case's simulated follower force {f_sim:.0} N on the sharpest \
                             loaded flank curvature of the cycle (R_eff = {:.2} mm, {} flank)",
                            s.effective_radius_m * 1e3,
                            s.flank.name()
                        ))
                        .method(METHOD)
                        .at(Location::stride(s.stride_fraction, s.time_s))
                        .note(format!("envelope of force and curvature; allowable from {source}")),
                );
            }
            (None, _) => out.skip(
                "contact.simulated_force",
                "no loaded flank with a positive effective radius",
            ),
            (_, None) => out.skip("contact.simulated_force", "no allowable contact stress"),
        }
    }
    let report = ContactReport {
        roller_diameter_m: setup.roller_diameter_m,
        roller_width_m: l,
        roller_width_source: setup.roller_width_source.clone(),
        allowable_pa: allowable.as_ref().map(|a| a.0),
        allowable_source: allowable.map_or_else(|| "none".to_string(), |a| a.1),
        inner_flank: inner,
        outer_flank: outer,
        phases: rows,
    };
    (report, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A circle of radius rho about O as pitch curve: inner flank radius rho - R, outer rho + R (concave).
    /// R = 7.5 mm, rho = 30 mm (kappa = 33.33 1/m): inner 1/R + 1/22.5 mm -> R_eff = 5.625 mm = R (1 - 0.25);
    /// outer 1/R - 1/37.5 mm -> R_eff = 9.375 mm = R (1 + 0.25).
    #[test]
    fn flank_radii_of_a_circular_pitch_curve() {
        let (r, rho) = (0.0075, 0.030);
        let k = 1.0 / rho;
        let inner = r * Flank::Inner.radius_ratio(r, k);
        let outer = r * Flank::Outer.radius_ratio(r, k);
        assert!((1.0 / inner - (1.0 / r + 1.0 / (rho - r))).abs() < 1e-9);
        assert!((1.0 / outer - (1.0 / r - 1.0 / (rho + r))).abs() < 1e-9);
        assert!((inner - 0.005_625).abs() < 1e-15 && (outer - 0.009_375).abs() < 1e-15);
        // Concave pitch curve (kappa < 0): the outer flank is the convex one.
        assert!(Flank::Outer.radius_ratio(r, -1.0 / 0.005) < 0.0);
    }
}
