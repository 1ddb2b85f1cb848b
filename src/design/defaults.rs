//! The defaults of the design's own settings types: what a design file gets for a key it does not write,
//! one `Default` per type, each value once (docs/design-file.md lists them). The readers start from
//! `T::default()` and override what the file gives. The defaults of the engineering modules' settings
//! (`ShaftSpec`, `Material::default_cam`, `LinkBars`, ...) are written on those types, in their modules.

use super::types::{
    CamDrive, CamSynthesisSpec, GlobalMethod, ObjectiveTerm, OptimizeSettings, SolverSpec,
};
use crate::core::sampling::Sampling;
use crate::core::tolerance;
use crate::core::units::INCH_M;
use crate::math::kinematics::LinkBars;

/// Low-discrepancy starts of the multi-start global phase besides the starting design, by default
/// (docs/optimize.md: enough for the reference design to reach the same optimum from every seed).
pub const DEFAULT_STARTS: usize = 8;

/// The optimizer's variables when `[optimize] variables` is not written; their bounds follow from the
/// design's values (`DesignVariable::default_bounds`), so `OptimizeSettings::default()` has none.
pub const DEFAULT_VARIABLE_KEYS: [&str; 3] = ["r1", "r3", "r4"];

impl Default for SolverSpec {
    /// `[solver]`: the vector loop's Newton iteration stops below `tolerance::LOOP_RESIDUAL_M` or after
    /// `tolerance::LOOP_MAX_ITERATIONS` steps.
    fn default() -> Self {
        Self {
            residual_tolerance_m: tolerance::LOOP_RESIDUAL_M,
            max_iterations: tolerance::LOOP_MAX_ITERATIONS,
        }
    }
}

impl Default for CamSynthesisSpec {
    /// A 5 mm rim, the default link bars (`LinkBars::default`), periodic sampling, and Newton's first
    /// guess r2 = 1 in, theta3 = 150 deg (the study's reference linkage starts there).
    fn default() -> Self {
        Self {
            rim_width_m: 0.005,
            link_bars: LinkBars::default(),
            sampling: Sampling::Periodic,
            first_guess_r2_m: INCH_M,
            first_guess_theta3_rad: 150f64.to_radians(),
        }
    }
}

impl Default for CamDrive {
    /// `[knee-cam.drive]`: the knee cam turns with the hip cam's shaft (ratio 1), in phase with it.
    fn default() -> Self {
        Self {
            ratio: 1.0,
            phase_rad: 0.0,
        }
    }
}

impl Default for OptimizeSettings {
    /// `[optimize]` without keys: no variables of its own (`DEFAULT_VARIABLE_KEYS`), the cam size as the objective, multi-start with 8 starts
    /// and seed 7; the swarm (when chosen) 24 particles x 40 iterations.
    fn default() -> Self {
        Self {
            variables: Vec::new(),
            choose_roller: false,
            choose_foot_release_motor: false,
            choose_worm_set: false,
            choose_hip_motor: false,
            objective: vec![(ObjectiveTerm::CamSize, 1.0)],
            seed: 7,
            global: GlobalMethod::Multistart,
            starts: DEFAULT_STARTS,
            particles: 24,
            iterations: 40,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{load_design, DesignSource};
    use super::*;
    use crate::math::strength::{FollowerSpec, Material, ShaftSpec};

    /// Issue 26: the readers start from the settings types' `Default`. The reference design without its
    /// `[solver]`, `[optimize]` and its cam's sampling keys gets exactly the types' defaults (and its
    /// shaft, links, follower factor and materials, which it never writes).
    #[test]
    fn a_design_that_writes_no_key_gets_the_types_defaults() {
        let mut source = DesignSource::builtin();
        let mut table: toml::Table = toml::from_str(&source.text).unwrap();
        table.remove("solver");
        table.remove("optimize");
        let cam = table["hip-cam"].as_table_mut().unwrap();
        for key in ["sampling", "first-guess-r2", "first-guess-theta3"] {
            assert!(cam.remove(key).is_some(), "{key}");
        }
        source.text = toml::to_string(&table).unwrap();
        let d = load_design(&source, &[]).unwrap();

        let solver = SolverSpec::default();
        assert_eq!(d.solver.residual_tolerance_m, solver.residual_tolerance_m);
        assert_eq!(d.solver.max_iterations, solver.max_iterations);
        let o = OptimizeSettings::default();
        assert_eq!(
            format!(
                "{:?}",
                (d.optimize.seed, d.optimize.global, d.optimize.starts)
            ),
            format!("{:?}", (o.seed, o.global, o.starts))
        );
        assert_eq!(
            (d.optimize.particles, d.optimize.iterations),
            (o.particles, o.iterations)
        );
        assert_eq!(
            format!("{:?}", d.optimize.objective),
            format!("{:?}", o.objective)
        );
        let names: Vec<&str> = d
            .optimize
            .variables
            .iter()
            .map(|v| v.variable.key())
            .collect();
        assert_eq!(names, DEFAULT_VARIABLE_KEYS);
        let s = CamSynthesisSpec::default();
        let got = &d.hip_cam.synthesis;
        assert_eq!(got.rim_width_m, s.rim_width_m);
        assert_eq!(got.link_bars, s.link_bars);
        assert_eq!(got.sampling, s.sampling);
        assert_eq!(got.first_guess_r2_m, s.first_guess_r2_m);
        assert_eq!(got.first_guess_theta3_rad, s.first_guess_theta3_rad);
        assert_eq!(d.hip_cam.shaft, ShaftSpec::default());
        let f = FollowerSpec::default();
        assert_eq!(d.hip_cam.follower_safety_factor, f.safety_factor);
        assert_eq!(d.hip_cam.roller_material, f.roller_material);
        assert_eq!(d.hip_cam.cam_material, Material::default_cam());
    }
}
