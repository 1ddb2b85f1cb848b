//! [`StrengthInput`]: everything the strength checks need besides the mechanism states, SI, and its
//! validation by field path.

use super::error::{self, positive, StrengthError};
use super::follower::FollowerSpec;
use super::foot_release::FootReleaseInput;
use super::load_path::HipLinkage;
use super::material::Material;
use super::motor::Motor;
use super::shaft::ShaftSpec;
use super::shared_shaft::SharedShaft;
use super::worm::WormGeometry;
use crate::core::loads::LoadHistory;
use crate::io::catalog::motors::Gearmotor;
use crate::io::catalog::rollers::FollowerCatalog;

/// Everything the strength checks need besides the mechanism states (SI units throughout).
#[derive(Debug, Clone, PartialEq)]
pub struct StrengthInput {
    /// Duration of one stride, in s.
    pub stride_period_s: f64,
    /// Crank length and guide offset of the hip linkage.
    pub hip_linkage: HipLinkage,
    /// The loads of one stride: the hip moment (a peak or a curve), a simulated follower force.
    pub loads: LoadHistory,
    /// The cam's material (hardness for the track capacity and the allowable contact stress).
    pub cam_material: Material,
    /// The design's roller follower.
    pub follower: FollowerSpec,
    /// The roller-follower catalog (`FollowerCatalog::from_toml_str`).
    pub catalog: FollowerCatalog,
    /// The cam shaft.
    pub shaft: ShaftSpec,
    /// The hip drive's worm reducer (motor -> cam shaft). None: motor demand not computed.
    pub hip_reducer: Option<WormGeometry>,
    /// The hip drive's motor behind `hip_reducer`. None: motor not checked.
    pub hip_motor: Option<Motor>,
    /// A gearmotor on the cam shaft (module `hip_motor`). None: not checked.
    pub hip_gearmotor: Option<Gearmotor>,
    /// The foot-release drive, if the design has one.
    pub foot_release: Option<FootReleaseInput>,
    /// The other cams on the cam's shaft (the knee cam on the hip cam's) and whether this cam's checks
    /// include the shaft's drive (module `shared_shaft`). Default: alone on its shaft, with its drive.
    pub shared_shaft: SharedShaft,
}

impl StrengthInput {
    /// Checks every field; errors name the field path.
    pub fn validate(&self) -> Result<(), StrengthError> {
        positive("stride_period_s", self.stride_period_s)?;
        positive(
            "hip_linkage.crank_length_m",
            self.hip_linkage.crank_length_m,
        )?;
        error::finite(
            "hip_linkage.guide_offset_m",
            self.hip_linkage.guide_offset_m,
        )?;
        self.loads.validate()?;
        self.cam_material.validate("cam_material")?;
        self.follower.validate()?;
        self.shaft.validate()?;
        if let Some(w) = &self.hip_reducer {
            w.validate("hip_reducer")?;
        }
        if let Some(m) = &self.hip_motor {
            m.validate("hip_motor")?;
        }
        if let Some(f) = &self.foot_release {
            f.validate()?;
        }
        Ok(())
    }
}
