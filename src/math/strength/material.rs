//! Materials of the cam, the roller and the cam shaft, and the allowable contact stress for a hardness.
//!
//! The allowable Hertz stress of a cam track follows RBC Bearings' rule for cam-follower tracks: "for
//! infinite life the ultimate tensile strength of track and roller must be at least equal to the maximum
//! contact stress", with the tensile strength for a Rockwell C hardness from RBC's Table 1 (track capacity
//! adjustment factors, RBC cam follower catalog, section 2.2). A material may instead state its allowable
//! contact stress directly (for example from AGMA 2001 for gear steels, or a test).

use serde::Serialize;

use super::error::{positive, positive_opt, StrengthError};

use crate::core::units::PA_PER_PSI;

/// RBC Bearings, cam follower catalog, Table 1 "Track Capacity Adjustment Factors": track hardness (HRC),
/// material (ultimate tensile) strength (ksi), track-capacity factor relative to HRC 40. The catalog PDF
/// (1413.06.08) prints 0.79 at HRC 36, RBC's web page 0.76; the smaller is used.
pub const RBC_TRACK_TABLE: [(f64, f64, f64); 10] = [
    (26.0, 128.0, 0.45),
    (32.0, 146.0, 0.61),
    (36.0, 165.0, 0.76),
    (40.0, 182.0, 1.00),
    (44.0, 204.0, 1.24),
    (47.0, 229.0, 1.50),
    (50.0, 247.0, 1.78),
    (53.0, 266.0, 2.09),
    (56.0, 281.0, 2.42),
    (58.0, 298.0, 2.78),
];

/// A structural material. Strengths are optional because not every check needs every one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Material {
    /// Name, free text ("AISI 4140, through-hardened 50 HRC").
    pub name: String,
    /// Young's modulus E, in Pa (steel 200 to 210 GPa).
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio nu (steel 0.28 to 0.30).
    pub poisson: f64,
    /// Surface hardness, Rockwell C. Needed for the track-capacity scaling of the follower selection and
    /// for the allowable contact stress when `allowable_contact_stress_pa` is not given. Default: none.
    pub hardness_hrc: Option<f64>,
    /// Tensile yield strength S_y, in Pa (shaft static check). Default: none.
    pub yield_strength_pa: Option<f64>,
    /// Ultimate tensile strength S_ut, in Pa (shaft fatigue check). Default: none.
    pub ultimate_strength_pa: Option<f64>,
    /// Fully corrected endurance limit S_e of the part, in Pa (Marin factors applied; shaft fatigue check).
    /// Default: none (fatigue not checked).
    pub endurance_limit_pa: Option<f64>,
    /// Allowable Hertz contact stress, in Pa; overrides the value derived from `hardness_hrc`. Default: none.
    pub allowable_contact_stress_pa: Option<f64>,
}

/// An allowable contact stress and where it comes from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ContactAllowable {
    /// Allowable Hertz pressure, in Pa.
    pub stress_pa: f64,
    /// Its source.
    pub source: String,
}

impl Material {
    /// Bearing steel of a cam-follower outer ring: SAE 52100 (SUJ2), E = 208 GPa, nu = 0.3, 58 HRC
    /// (catalogs give 58 to 64 HRC), yield 2030 MPa. E and nu: SKF and IKO catalogs (208 GPa, 0.3).
    pub fn bearing_steel() -> Self {
        Self {
            name: "bearing steel SAE 52100 (SUJ2), 58 HRC".to_string(),
            youngs_modulus_pa: 208e9,
            poisson: 0.3,
            hardness_hrc: Some(58.0),
            yield_strength_pa: Some(2030e6),
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        }
    }

    /// Case-carburised AISI 8620 at 58 HRC (Shigley, Table A-5: E = 207 GPa, nu = 0.292): a usual roller-cam
    /// material; the default cam material (`hip-cam.cam-material`) when a design names none.
    pub fn default_cam() -> Self {
        Self {
            name: "AISI 8620 carburised, case 58 HRC (default)".into(),
            youngs_modulus_pa: 207e9,
            poisson: 0.292,
            hardness_hrc: Some(58.0),
            yield_strength_pa: None,
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        }
    }

    /// AISI 1045 cold drawn (Shigley, Table A-20: S_y = 530 MPa, S_ut = 630 MPa); endurance limit 230 MPa =
    /// 0.5 S_ut x k_a 0.817 (machined) x k_b 0.895 (d about 21 mm); the default shaft material
    /// (`hip-cam.shaft.material`).
    pub fn default_shaft() -> Self {
        Self {
            name: "AISI 1045 cold drawn (default)".into(),
            youngs_modulus_pa: 207e9,
            poisson: 0.292,
            hardness_hrc: None,
            yield_strength_pa: Some(530e6),
            ultimate_strength_pa: Some(630e6),
            endurance_limit_pa: Some(230e6),
            allowable_contact_stress_pa: None,
        }
    }

    /// Checks the fields (`field` prefixes the field paths in errors).
    pub fn validate(&self, field: &str) -> Result<(), StrengthError> {
        positive(
            &format!("{field}.youngs_modulus_pa"),
            self.youngs_modulus_pa,
        )?;
        if !(self.poisson.is_finite() && self.poisson > -1.0 && self.poisson < 0.5) {
            return Err(StrengthError::input(
                format!("{field}.poisson"),
                format!("must lie in (-1, 0.5), got {}", self.poisson),
            ));
        }
        if let Some(h) = self.hardness_hrc {
            if !(h.is_finite() && (0.0..=75.0).contains(&h)) {
                return Err(StrengthError::input(
                    format!("{field}.hardness_hrc"),
                    format!("must lie in [0, 75] HRC, got {h}"),
                ));
            }
        }
        positive_opt(
            &format!("{field}.yield_strength_pa"),
            self.yield_strength_pa,
        )?;
        positive_opt(
            &format!("{field}.ultimate_strength_pa"),
            self.ultimate_strength_pa,
        )?;
        positive_opt(
            &format!("{field}.endurance_limit_pa"),
            self.endurance_limit_pa,
        )?;
        positive_opt(
            &format!("{field}.allowable_contact_stress_pa"),
            self.allowable_contact_stress_pa,
        )
    }

    /// The plane-strain compliance (1 - nu^2) / E, in 1/Pa.
    pub fn compliance_per_pa(&self) -> f64 {
        (1.0 - self.poisson * self.poisson) / self.youngs_modulus_pa
    }

    /// The allowable contact stress: the stated value, else the track tensile strength for the hardness
    /// from RBC's Table 1 (linear interpolation, HRC 26 to 58; above 58 the HRC 58 value, conservative).
    /// `None` when neither is available (hardness absent or below HRC 26).
    pub fn contact_allowable(&self) -> Option<ContactAllowable> {
        if let Some(s) = self.allowable_contact_stress_pa {
            return Some(ContactAllowable {
                stress_pa: s,
                source: format!("stated allowable of {}", self.name),
            });
        }
        let hrc = self.hardness_hrc?;
        let ksi = rbc_track_strength_ksi(hrc)?;
        let clamped = if hrc > RBC_TRACK_TABLE[RBC_TRACK_TABLE.len() - 1].0 {
            " (table ends at HRC 58; HRC 58 value used)"
        } else {
            ""
        };
        Some(ContactAllowable {
            stress_pa: ksi * 1000.0 * PA_PER_PSI,
            source: format!(
                "RBC cam follower catalog, sec. 2.2: allowable contact stress = track tensile strength, \
                 {ksi:.1} ksi at HRC {hrc}{clamped}"
            ),
        })
    }
}

/// Track tensile strength for a Rockwell C hardness from `RBC_TRACK_TABLE`, in ksi: linear interpolation,
/// the HRC 58 value above HRC 58, `None` below HRC 26.
pub fn rbc_track_strength_ksi(hrc: f64) -> Option<f64> {
    interpolate_clamped_above(&RBC_TRACK_TABLE.map(|(h, s, _)| (h, s)), hrc)
}

/// Linear interpolation in a table of (x, y) with increasing x: the last y above the table, `None` below it.
pub(crate) fn interpolate_clamped_above(table: &[(f64, f64)], x: f64) -> Option<f64> {
    let first = table.first()?;
    let last = table.last()?;
    if x < first.0 {
        return None;
    }
    if x >= last.0 {
        return Some(last.1);
    }
    table
        .windows(2)
        .find(|w| x >= w[0].0 && x <= w[1].0)
        .map(|w| {
            let f = (x - w[0].0) / (w[1].0 - w[0].0);
            w[0].1 + f * (w[1].1 - w[0].1)
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steel(hrc: Option<f64>) -> Material {
        Material {
            name: "steel".into(),
            youngs_modulus_pa: 207e9,
            poisson: 0.3,
            hardness_hrc: hrc,
            yield_strength_pa: None,
            ultimate_strength_pa: None,
            endurance_limit_pa: None,
            allowable_contact_stress_pa: None,
        }
    }

    #[test]
    fn psi_is_exact() {
        // 1 psi = 6894.757293168 Pa (NIST SP 811).
        assert!((PA_PER_PSI - 6_894.757_293_168).abs() < 1e-6);
    }

    #[test]
    fn rbc_table_rows_and_interpolation() {
        // RBC Table 1: HRC 40 -> 182 ksi, HRC 58 -> 298 ksi; halfway between 40 and 44 -> 193 ksi.
        assert_eq!(rbc_track_strength_ksi(40.0), Some(182.0));
        assert_eq!(rbc_track_strength_ksi(58.0), Some(298.0));
        assert!((rbc_track_strength_ksi(42.0).unwrap() - 193.0).abs() < 1e-12);
        assert_eq!(rbc_track_strength_ksi(62.0), Some(298.0));
        assert_eq!(rbc_track_strength_ksi(20.0), None);
    }

    #[test]
    fn allowable_from_hardness_or_stated() {
        let a = steel(Some(40.0)).contact_allowable().unwrap();
        // 182 ksi = 1254.85 MPa.
        assert!((a.stress_pa - 182_000.0 * 6_894.757_293_168).abs() < 1.0);
        assert!(a.source.contains("RBC"));
        let mut m = steel(None);
        assert_eq!(m.contact_allowable(), None);
        m.allowable_contact_stress_pa = Some(1.5e9);
        assert_eq!(m.contact_allowable().unwrap().stress_pa, 1.5e9);
    }

    #[test]
    fn validation_names_the_field() {
        let mut m = steel(Some(40.0));
        m.poisson = 0.6;
        let e = m.validate("cam.material").unwrap_err();
        assert!(e.to_string().starts_with("cam.material.poisson"), "{e}");
    }
}
