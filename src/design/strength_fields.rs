//! The design-file sections that configure the strength and drive checks: materials, the roller
//! follower, the cam shaft, worm sets, motors and the foot-release crank-slider (docs/strength.md, 9).

use super::problems::Problems;
use super::reader::Section;
use super::types::HipCamSpec;
use crate::core::units::Dimension::*;
use crate::io::catalog::rollers::FollowerCatalog;
use crate::math::strength::shaft;
use crate::math::strength::{
    FootReleaseGeometry, Material, Motor, MotorKind, ShaftSpec, ShaftSupports, WheelMaterial,
    WormGeometry,
};
use toml::Table;

fn optional(
    s: &Section,
    key: &str,
    dim: crate::core::units::Dimension,
    p: &mut Problems,
) -> Option<f64> {
    s.has(key).then(|| s.positive(key, dim, None, p))
}

/// A material table; `defaults` supplies what the file leaves out.
pub fn material(parent: &Section, key: &str, defaults: Material, p: &mut Problems) -> Material {
    let Some(m) = parent.section(key, false, p) else {
        return defaults;
    };
    let out = Material {
        name: m.string("name", Some(&defaults.name), p),
        youngs_modulus_pa: m.positive(
            "youngs-modulus",
            Pressure,
            Some(defaults.youngs_modulus_pa),
            p,
        ),
        poisson: m.number("poisson", Some(defaults.poisson), p),
        hardness_hrc: if m.has("hardness-hrc") {
            Some(m.number("hardness-hrc", None, p))
        } else {
            defaults.hardness_hrc
        },
        yield_strength_pa: optional(&m, "yield-strength", Pressure, p)
            .or(defaults.yield_strength_pa),
        ultimate_strength_pa: optional(&m, "ultimate-strength", Pressure, p)
            .or(defaults.ultimate_strength_pa),
        endurance_limit_pa: optional(&m, "endurance-limit", Pressure, p)
            .or(defaults.endurance_limit_pa),
        allowable_contact_stress_pa: optional(&m, "allowable-contact-stress", Pressure, p)
            .or(defaults.allowable_contact_stress_pa),
    };
    if out.poisson.is_finite() && !(0.0..0.5).contains(&out.poisson) {
        p.push(
            m.path_of("poisson"),
            format!("must be in [0, 0.5), got {}", out.poisson),
        );
    }
    m.finish(p);
    out
}

/// The `[hip-cam.shaft]` section.
/// Reads `[hip-cam.links]`: the bars of the coupler and the crank and the follower's moving mass, for
/// the linkage's inertia at the hip. Defaults: `LinkBars::default()`.
pub fn link_bars(cam: &Section, p: &mut Problems) -> crate::math::kinematics::LinkBars {
    let empty = Table::new();
    let s = cam
        .section("links", false, p)
        .unwrap_or_else(|| Section::absent(&cam.path_of("links"), &empty));
    // Zero masses are allowed: a massless linkage, the quasi-static load path alone.
    let non_negative = |key: &str, dim, default: f64, p: &mut Problems| {
        let v = s.quantity(key, dim, Some(default), p);
        if v < 0.0 {
            p.push(
                s.path_of(key),
                format!("must be finite and >= 0, got {}", s.raw_text(key)),
            );
        }
        v
    };
    let d = crate::math::kinematics::LinkBars::default();
    let bars = crate::math::kinematics::LinkBars {
        width_m: s.positive("width", Length, Some(d.width_m), p),
        thickness_m: s.positive("thickness", Length, Some(d.thickness_m), p),
        density_kg_per_m3: non_negative("density", Density, d.density_kg_per_m3, p),
        follower_mass_kg: non_negative("follower-mass", Mass, d.follower_mass_kg, p),
    };
    s.finish(p);
    bars
}

pub fn shaft(cam: &Section, p: &mut Problems) -> ShaftSpec {
    let empty = Table::new();
    let s = cam
        .section("shaft", false, p)
        .unwrap_or_else(|| Section::absent(&cam.path_of("shaft"), &empty));
    let d = ShaftSpec::default();
    let material = material(&s, "material", d.material, p);
    let supports = match s.section("supports", false, p) {
        None => d.supports,
        Some(t) => {
            #[derive(Clone, Copy)]
            enum K {
                Between,
                Overhung,
            }
            let kind = t.choice(
                "kind",
                &[("between", K::Between), ("overhung", K::Overhung)],
                Some(K::Between),
                p,
            );
            let out = match kind {
                Some(K::Overhung) => ShaftSupports::Overhung {
                    overhang_m: t.positive("overhang", Length, None, p),
                },
                _ => {
                    let span_m = t.positive("span", Length, Some(shaft::DEFAULT_SPAN_M), p);
                    let cam_position_m = t.positive("cam-position", Length, Some(0.5 * span_m), p);
                    if cam_position_m >= span_m {
                        p.push(t.path_of("cam-position"), format!("must lie between the bearings (< span {span_m} m), got {cam_position_m} m"));
                    }
                    ShaftSupports::Between {
                        span_m,
                        cam_position_m,
                    }
                }
            };
            t.finish(p);
            out
        }
    };
    let spec = ShaftSpec {
        material,
        supports,
        safety_factor: s.number("safety-factor", Some(d.safety_factor), p),
        bending_stress_concentration: s.number(
            "keyseat-kf",
            Some(d.bending_stress_concentration),
            p,
        ),
        torsion_stress_concentration: s.number(
            "keyseat-kfs",
            Some(d.torsion_stress_concentration),
            p,
        ),
        hub_wall_m: s.positive("hub-wall", Length, Some(d.hub_wall_m), p),
        clearance_m: s.positive("clearance", Length, Some(d.clearance_m), p),
        diameter_m: optional(&s, "diameter", Length, p),
    };
    s.finish(p);
    spec
}

/// A worm set table (`[foot-release.worm]`, `[hip-cam.reducer]`).
pub fn worm(w: &Section, p: &mut Problems) -> WormGeometry {
    let wheel = w.string("wheel-material", Some("bronze"), p);
    let wheel_material = WheelMaterial::from_name(&wheel);
    let set = WormGeometry {
        designation: w.string("catalog-name", Some(""), p),
        wheel_teeth: w.integer("wheel-teeth", None, 1..=10_000, p) as u32,
        starts: w.integer("starts", Some(1), 1..=16, p) as u32,
        wheel_pitch_diameter_m: w.positive("wheel-pitch-diameter", Length, None, p),
        worm_pitch_diameter_m: w.positive("worm-pitch-diameter", Length, None, p),
        // Worm normal pressure angles in use run from 14.5 to 30 deg; 45 deg or more is a typing
        // error (a value in radians written as degrees, say), refused here by field path rather than
        // reported later under an internal name.
        normal_pressure_angle_rad: w.positive_within(
            "pressure-angle",
            Angle,
            None,
            (f64::MIN_POSITIVE, 45f64.to_radians()),
            "0 deg .. 45 deg",
            p,
        ),
        friction_coefficient: w.number("friction-coefficient", None, p),
        center_distance_m: optional(w, "center-distance", Length, p),
        face_width_m: optional(w, "face-width", Length, p),
        wheel_material,
        bending_stress_factor_pa: optional(w, "bending-stress-factor", Pressure, p),
        catalog_output_torque_n_m: optional(w, "catalog-output-torque", Torque, p),
        catalog_speed_rad_s: optional(w, "catalog-speed", AngularSpeed, p),
    };
    if set.friction_coefficient.is_finite()
        && !(set.friction_coefficient > 0.0 && set.friction_coefficient < 1.0)
    {
        p.push(
            w.path_of("friction-coefficient"),
            format!("must be in (0, 1), got {}", set.friction_coefficient),
        );
    }
    // Centre distance = (wheel pitch diameter + worm pitch diameter) / 2.
    if let Some(cd) = set.center_distance_m {
        let expected = 0.5 * (set.wheel_pitch_diameter_m + set.worm_pitch_diameter_m);
        if (cd - expected).abs() > crate::core::tolerance::WORM_CENTER_DISTANCE_M {
            p.push(
                w.path_of("center-distance"),
                format!(
                    "{} does not equal (wheel-pitch-diameter + worm-pitch-diameter) / 2 = {:.4} mm",
                    w.raw_text("center-distance"),
                    expected * 1e3
                ),
            );
        }
    }
    w.finish(p);
    set
}

/// A motor table.
pub fn motor(m: &Section, default_kind: MotorKind, p: &mut Problems) -> Motor {
    let kind = m
        .choice(
            "kind",
            &[("step", MotorKind::Step), ("dc", MotorKind::Dc)],
            Some(default_kind),
            p,
        )
        .unwrap_or(default_kind);
    let motor = Motor {
        model: m.string("model", Some(""), p),
        kind,
        rated_torque_n_m: m.positive("rated-torque", Torque, None, p),
        peak_torque_n_m: optional(m, "peak-torque", Torque, p),
        max_speed_rad_s: optional(m, "max-speed", AngularSpeed, p),
        rated_power_w: optional(m, "rated-power", Power, p),
    };
    m.finish(p);
    motor
}

/// The foot-release crank-slider: the file's values, or the default geometry for the stroke.
pub fn foot_release_geometry(
    f: &Section,
    stroke_m: f64,
    plate_stack_m: f64,
    p: &mut Problems,
) -> FootReleaseGeometry {
    let default =
        FootReleaseGeometry::from_stroke(stroke_m, plate_stack_m).unwrap_or(FootReleaseGeometry {
            crank_radius_m: f64::NAN,
            rod_length_m: f64::NAN,
            offset_m: 0.0,
            extended_crank_angle_rad: 0.0,
            stroke_m,
            plate_stack_m,
        });
    FootReleaseGeometry {
        crank_radius_m: f.positive("crank-radius", Length, Some(default.crank_radius_m), p),
        rod_length_m: f.positive("rod-length", Length, Some(default.rod_length_m), p),
        offset_m: f.quantity("offset", Length, Some(0.0), p),
        extended_crank_angle_rad: f.quantity("extended-crank-angle", Angle, Some(0.0), p),
        stroke_m,
        plate_stack_m,
    }
}

/// Resolves `[hip-cam] follower`, a catalog designation: the roller diameter (and, unless given, the
/// width) come from the entry; a `roller-diameter` written beside it must agree with the entry's.
pub fn named_follower(
    mut spec: HipCamSpec,
    diameter_given: bool,
    catalog: &FollowerCatalog,
    p: &mut Problems,
) -> HipCamSpec {
    let Some(name) = spec.follower.clone() else {
        return spec;
    };
    let Some(e) = catalog.entry_named(&name) else {
        let names: Vec<&str> = catalog
            .followers
            .iter()
            .map(|e| e.designation.as_str())
            .collect();
        p.push(
            "hip-cam.follower",
            format!(
                "\"{name}\" is not in the roller catalog; it has: {}",
                names.join(", ")
            ),
        );
        return spec;
    };
    if diameter_given
        && (spec.roller_diameter_m - e.roller_diameter_m).abs()
            >= crate::core::tolerance::CATALOG_DIAMETER_M
    {
        p.push(
            "hip-cam.roller-diameter",
            format!(
                "{:.3} mm disagrees with the follower \"{name}\" ({:.3} mm); give one of the two",
                1e3 * spec.roller_diameter_m,
                1e3 * e.roller_diameter_m
            ),
        );
    }
    spec.roller_diameter_m = e.roller_diameter_m;
    spec
}
