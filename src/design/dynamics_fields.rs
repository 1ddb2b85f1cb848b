//! The `[dynamics]` section: body, sole and contact, friction law, integrator and windows of the walking
//! model. Every default is the dynamics module's own ([`DynamicsSettings::default`]).

use super::problems::Problems;
use super::reader::Section;
use crate::core::units::Dimension::*;
use crate::math::dynamics::body::{
    HEEL_BEHIND_ANKLE_M, METATARSALS_AHEAD_OF_ANKLE_M, TABLE_STATURE_M,
};
use crate::math::dynamics::current_pgo::FourBarHip;
use crate::math::dynamics::settings::{
    ContactPoint, DynamicsSettings, FrictionLaw, Integrator, Orthosis, Sole, Variant,
};
use toml::Value;

/// Most contact points a sole may have.
pub const MAX_POINTS: i64 = 50;
/// Fewest strides a run may simulate: the first is discarded, and a stance ends in the stride after it starts.
pub const MIN_STRIDES: i64 = 3;
/// Most strides a run may simulate.
pub const MAX_STRIDES: i64 = 50;
/// Smallest and largest fixed step, s.
pub const STEP_RANGE_S: (f64, f64) = (1e-6, 2e-3);

fn in_range(s: &Section, key: &str, v: f64, lo: f64, hi: f64, what: &str, p: &mut Problems) {
    if v.is_finite() && !(lo..=hi).contains(&v) {
        p.push(
            s.path_of(key),
            format!("must be {what}, got {}", s.raw_text(key)),
        );
    }
}

/// Reads `[dynamics]` and `[pgo]` (absent: every default). The PGO's plate stack, stroke and release
/// duration are the `[foot-release]` section's; the release must fit in the swing (`swing_fraction`).
pub(super) fn dynamics_spec(
    root: &Section,
    foot_release: Option<&super::types::FootRelease>,
    swing_fraction: Option<f64>,
    p: &mut Problems,
) -> DynamicsSettings {
    let d0 = DynamicsSettings::default();
    let (orthosis, pgo_variant) = pgo_spec(root, foot_release, swing_fraction, p);
    let Some(d) = root.section("dynamics", false, p) else {
        return DynamicsSettings {
            orthosis,
            pgo_variant,
            ..d0
        };
    };
    let (mass, stature) = match d.section("body", false, p) {
        Some(b) => {
            let m = b.positive("mass", Mass, Some(d0.body_mass_kg), p);
            let h = b.positive("stature", Length, Some(d0.stature_m), p);
            let (lo, hi) = crate::math::dynamics::body::STATURE_RANGE_M;
            in_range(
                &b,
                "stature",
                h,
                lo,
                hi,
                &format!(
                    "from {lo} m to {hi} m, where the adult segment table scales geometrically"
                ),
                p,
            );
            let (blo, bhi) = crate::math::dynamics::body::BODY_MASS_INDEX_RANGE;
            if m.is_finite() && h.is_finite() && h > 0.0 && !(blo..=bhi).contains(&(m / (h * h))) {
                p.push(b.path_of("mass"), format!("{} at {} is a body-mass index of {:.1} kg/m^2, outside {blo} to {bhi}, where the table's mass distribution holds", b.raw_text("mass"), b.raw_text("stature"), m / (h * h)));
            }
            b.finish(p);
            (m, h)
        }
        None => (d0.body_mass_kg, d0.stature_m),
    };
    let scale = stature / TABLE_STATURE_M;
    let sole = sole_spec(&d, scale, p);
    let friction = friction_spec(&d, p);
    let variant = d
        .choice(
            "variant",
            &Variant::ALL.map(|v| (v.name(), v)),
            Some(d0.variant),
            p,
        )
        .unwrap_or(d0.variant);
    let integrator = d.choice(
        "integrator",
        &[
            ("semi-implicit", Integrator::SemiImplicit),
            ("radau", Integrator::Radau),
        ],
        Some(d0.integrator),
        p,
    );
    let step = d.positive("step", Time, Some(d0.step_s), p);
    in_range(
        &d,
        "step",
        step,
        STEP_RANGE_S.0,
        STEP_RANGE_S.1,
        "from 1e-6 s to 2 ms",
        p,
    );
    let output = d.positive("output-interval", Time, Some(d0.output_interval_s), p);
    in_range(
        &d,
        "output-interval",
        output,
        1e-4,
        0.02,
        "from 0.1 ms to 20 ms",
        p,
    );
    let rtol = d.number("relative-tolerance", Some(d0.relative_tolerance), p);
    in_range(
        &d,
        "relative-tolerance",
        rtol,
        1e-12,
        1e-3,
        "from 1e-12 to 1e-3",
        p,
    );
    let atol = d.number("absolute-tolerance", Some(d0.absolute_tolerance), p);
    in_range(
        &d,
        "absolute-tolerance",
        atol,
        1e-14,
        1e-3,
        "from 1e-14 to 1e-3",
        p,
    );
    let strides = d.integer(
        "strides",
        Some(d0.strides as i64),
        MIN_STRIDES..=MAX_STRIDES,
        p,
    ) as usize;
    let window = d.positive("study-window", Time, Some(d0.study_window_s), p);
    in_range(
        &d,
        "study-window",
        window,
        0.1,
        20.0,
        "from 0.1 s to 20 s",
        p,
    );
    d.finish(p);
    DynamicsSettings {
        body_mass_kg: mass,
        stature_m: stature,
        sole,
        friction,
        integrator: integrator.unwrap_or(d0.integrator),
        step_s: step,
        relative_tolerance: rtol,
        absolute_tolerance: atol,
        output_interval_s: output,
        strides,
        study_window_s: window,
        variant,
        pgo_variant,
        orthosis,
    }
}

/// Reads `[pgo]`: the PGO variant the design is (whose walk gives the loads), the orthosis' masses and
/// when the release starts. Default variant: foot release when the design has a `[foot-release]`
/// section, else knee release (hip and knee cams, no release).
fn pgo_spec(
    root: &Section,
    foot_release: Option<&super::types::FootRelease>,
    swing_fraction: Option<f64>,
    p: &mut Problems,
) -> (Orthosis, Variant) {
    let o0 = Orthosis::default();
    let mut variant = if foot_release.is_some() {
        Variant::FootRelease
    } else {
        Variant::KneeRelease
    };
    let mut o = Orthosis {
        plate_stack_m: foot_release.map_or(o0.plate_stack_m, |f| f.plate_stack_m),
        stroke_m: foot_release.map_or(o0.stroke_m, |f| f.stroke_m),
        release_fraction: foot_release.map_or(o0.release_fraction, |f| f.release_fraction),
        ..o0
    };
    if let Some(s) = root.section("pgo", false, p) {
        let pgo_variants: Vec<(&str, Variant)> = Variant::ALL
            .iter()
            .filter(|v| v.hip_cam())
            .map(|v| (v.name(), *v))
            .collect();
        if let Some(v) = s.choice("variant", &pgo_variants, Some(variant), p) {
            variant = v;
            if v.releases() && foot_release.is_none() && s.has("variant") {
                p.push(
                    s.path_of("variant"),
                    format!(
                        "the {} PGO retracts the footplate in swing: the design needs a [foot-release] section (stroke, release-fraction) for its stroke and timing",
                        v.name()
                    ),
                );
            }
        }
        let mass = |key: &str, default: f64, p: &mut Problems| {
            let v = s.quantity(key, Mass, Some(default), p);
            in_range(&s, key, v, 0.0, 50.0, "from 0 to 50 kg", p);
            v
        };
        o.thigh_mass_kg = mass("thigh-mass", o0.thigh_mass_kg, p);
        o.shank_mass_kg = mass("shank-mass", o0.shank_mass_kg, p);
        o.footplate_mass_kg = mass("footplate-mass", o0.footplate_mass_kg, p);
        o.drive_mass_kg = mass("drive-mass", o0.drive_mass_kg, p);
        o.release_start_fraction = s.number("release-start", Some(o0.release_start_fraction), p);
        in_range(
            &s,
            "release-start",
            o.release_start_fraction,
            0.0,
            0.999_999,
            "a stride fraction in [0, 1)",
            p,
        );
        o.four_bar_hip = four_bar_hip_spec(&s, p);
        s.finish(p);
    }
    if let Some(swing) = swing_fraction.filter(|w| w.is_finite()) {
        if o.release_fraction.is_finite() && o.release_fraction > swing {
            p.push(
                "foot-release.release-fraction",
                format!(
                    "the release ({}) lasts longer than the swing ({swing:.2} of the stride, from gait.toe-off)",
                    o.release_fraction
                ),
            );
        }
    }
    (o, variant)
}

/// The current PGO's four-bar keys in `[pgo]`: all or none.
pub const FOUR_BAR_KEYS: [&str; 5] = [
    "four-bar-ground",
    "four-bar-crank",
    "four-bar-coupler",
    "four-bar-rocker",
    "four-bar-zero",
];

/// Reads the current PGO's hip four-bar from `[pgo]`: none of its keys, `None` (synthesized for the hip
/// fit); any of them, all five. A linkage that is not a crank-rocker is reported at the link to change.
fn four_bar_hip_spec(s: &Section, p: &mut Problems) -> Option<FourBarHip> {
    if FOUR_BAR_KEYS.iter().all(|k| s.raw_value(k).is_none()) {
        return None;
    }
    let len = |key: &str, p: &mut Problems| s.positive(key, Length, None, p);
    let hip = FourBarHip {
        ground_m: len(FOUR_BAR_KEYS[0], p),
        crank_m: len(FOUR_BAR_KEYS[1], p),
        coupler_m: len(FOUR_BAR_KEYS[2], p),
        rocker_m: len(FOUR_BAR_KEYS[3], p),
        rocker_zero_rad: s.quantity(FOUR_BAR_KEYS[4], Angle, None, p),
    };
    let lengths = [hip.ground_m, hip.crank_m, hip.coupler_m, hip.rocker_m];
    if lengths.iter().all(|v| v.is_finite() && *v > 0.0) {
        if let Some(problem) = hip.crank_rocker_problem() {
            p.push(
                s.path_of(&format!("four-bar-{}", problem.link)),
                problem.message,
            );
        }
    }
    in_range(
        s,
        FOUR_BAR_KEYS[4],
        hip.rocker_zero_rad,
        -std::f64::consts::PI,
        std::f64::consts::PI,
        "from -180 deg to 180 deg",
        p,
    );
    Some(hip)
}

/// One value per point: a single quantity for all, or a list of one per point.
fn per_point(
    s: &Section,
    key: &str,
    dim: crate::core::units::Dimension,
    default: f64,
    n: usize,
    p: &mut Problems,
) -> Vec<f64> {
    match s.raw_value(key) {
        Some(Value::Array(items)) => {
            if items.len() != n {
                p.push(
                    s.path_of(key),
                    format!("lists {} values for {n} points", items.len()),
                );
            }
            items
                .iter()
                .enumerate()
                .map(|(i, v)| match v {
                    Value::String(t) => match crate::core::units::parse_si(t, dim) {
                        Ok(v) => super::reader::plausible_at(
                            &format!("{}[{i}]", s.path_of(key)),
                            Some(dim),
                            super::ranges::Sign::Signed,
                            v,
                            &crate::core::units::excerpt(t.trim()),
                            p,
                        ),
                        Err(e) => {
                            p.push(format!("{}[{i}]", s.path_of(key)), e.to_string());
                            f64::NAN
                        }
                    },
                    other => {
                        p.push(
                            format!("{}[{i}]", s.path_of(key)),
                            format!(
                                "expected a {dim} such as \"{}\", got {}",
                                dim.example(),
                                super::reader::show(other)
                            ),
                        );
                        f64::NAN
                    }
                })
                .collect()
        }
        _ => vec![s.quantity(key, dim, Some(default), p); n],
    }
}

fn sole_spec(d: &Section, scale: f64, p: &mut Problems) -> Sole {
    let empty = toml::Table::new();
    let s = d
        .section("sole", false, p)
        .unwrap_or_else(|| Section::absent(&d.path_of("sole"), &empty));
    let n = s.integer(
        "points",
        Some(crate::math::dynamics::settings::DEFAULT_POINTS as i64),
        1..=MAX_POINTS,
        p,
    ) as usize;
    let n = n.max(1);
    let heel = s.quantity("heel", Length, Some(HEEL_BEHIND_ANKLE_M * scale), p);
    let meta = s.quantity(
        "metatarsals",
        Length,
        Some(METATARSALS_AHEAD_OF_ANKLE_M * scale),
        p,
    );
    if heel.is_finite() && meta.is_finite() && heel + meta <= 0.0 {
        p.push(
            s.path_of("metatarsals"),
            format!(
                "must lie ahead of the heel point ({} behind the ankle), got {}",
                s.raw_text("heel"),
                s.raw_text("metatarsals")
            ),
        );
    }
    let inclination = match s.str_value("inclination") {
        Some("auto") | None => None,
        Some(_) => {
            let v = s.quantity("inclination", Angle, None, p);
            if v.is_finite() && v.abs() > 30f64.to_radians() {
                p.push(
                    s.path_of("inclination"),
                    format!(
                        "must be within 30 deg of the foot axis, got {}",
                        s.raw_text("inclination")
                    ),
                );
            }
            Some(v)
        }
    };
    let point = Sole::default_point();
    let k = per_point(&s, "stiffness", Stiffness, point.stiffness_n_per_m, n, p);
    let c = per_point(&s, "damping", Damping, point.damping_n_s_per_m, n, p);
    let e = s.number("exponent", Some(point.exponent), p);
    in_range(&s, "exponent", e, 1.0, 3.0, "from 1 (linear) to 3", p);
    let depth = s.positive("damping-depth", Length, Some(point.damping_depth_m), p);
    for (i, v) in k.iter().enumerate() {
        if v.is_finite() && !(v.is_normal() && *v > 0.0) {
            p.push(
                s.path_of("stiffness"),
                format!("must be > 0 at every point, got {v} N/m at point {}", i + 1),
            );
        }
    }
    for (i, v) in c.iter().enumerate() {
        if v.is_finite() && *v < 0.0 {
            p.push(
                s.path_of("damping"),
                format!(
                    "must be >= 0 at every point, got {v} N*s/m at point {}",
                    i + 1
                ),
            );
        }
    }
    s.finish(p);
    let mut sole = Sole::evenly(n, heel, meta, point);
    for (i, pt) in sole.points.iter_mut().enumerate() {
        *pt = ContactPoint {
            along_sole_m: pt.along_sole_m,
            stiffness_n_per_m: k.get(i).copied().unwrap_or(f64::NAN),
            damping_n_s_per_m: c.get(i).copied().unwrap_or(f64::NAN),
            exponent: e,
            damping_depth_m: depth,
        };
    }
    sole.inclination_rad = inclination;
    sole
}

fn friction_spec(d: &Section, p: &mut Problems) -> FrictionLaw {
    let Some(f) = d.section("friction", false, p) else {
        return FrictionLaw::STUDY;
    };
    #[derive(Clone, Copy)]
    enum L {
        Study,
        LuGre,
    }
    let law = f.choice(
        "law",
        &[("pseudo-coulomb", L::Study), ("lugre", L::LuGre)],
        Some(L::Study),
        p,
    );
    let out = match law {
        Some(L::LuGre) => {
            let FrictionLaw::LuGre {
                static_coefficient: ms0,
                kinetic_coefficient: mk0,
                stribeck_speed_m_per_s: vs0,
                bristle_stiffness_per_m: s00,
                bristle_damping_s_per_m: s10,
                ..
            } = FrictionLaw::LUGRE
            else {
                unreachable!("LUGRE is the LuGre law")
            };
            let ms = f.number("static-coefficient", Some(ms0), p);
            let mk = f.number("kinetic-coefficient", Some(mk0), p);
            in_range(
                &f,
                "kinetic-coefficient",
                mk,
                0.01,
                2.0,
                "from 0.01 to 2",
                p,
            );
            if ms.is_finite() && mk.is_finite() && !(ms >= mk && ms <= 2.0) {
                p.push(
                    f.path_of("static-coefficient"),
                    format!(
                        "must be at least the kinetic coefficient ({mk}) and at most 2, got {ms}"
                    ),
                );
            }
            let vs = f.positive("stribeck-speed", Speed, Some(vs0), p);
            let defl = f.positive("stick-deflection", Length, Some(ms0 / s00), p);
            in_range(
                &f,
                "stick-deflection",
                defl,
                1e-6,
                0.01,
                "from 1 um to 10 mm",
                p,
            );
            let tau = f.quantity("bristle-damping-time", Time, Some(s10 / s00), p);
            in_range(
                &f,
                "bristle-damping-time",
                tau,
                0.0,
                0.1,
                "from 0 to 0.1 s",
                p,
            );
            let s0 = ms / defl;
            FrictionLaw::LuGre {
                static_coefficient: ms,
                kinetic_coefficient: mk,
                stribeck_speed_m_per_s: vs,
                bristle_stiffness_per_m: s0,
                bristle_damping_s_per_m: s0 * tau,
                viscous_s_per_m: 0.0,
            }
        }
        _ => {
            let FrictionLaw::PseudoCoulomb {
                coefficient: g0,
                regularization_speed_m_per_s: e0,
            } = FrictionLaw::STUDY
            else {
                unreachable!("STUDY is the pseudo-Coulomb law")
            };
            let g = f.number("coefficient", Some(g0), p);
            in_range(&f, "coefficient", g, 0.0, 2.0, "from 0 to 2", p);
            let e = f.positive("regularization-speed", Speed, Some(e0), p);
            in_range(
                &f,
                "regularization-speed",
                e,
                1e-8,
                1.0,
                "from 1e-8 m/s to 1 m/s",
                p,
            );
            FrictionLaw::PseudoCoulomb {
                coefficient: g,
                regularization_speed_m_per_s: e,
            }
        }
    };
    f.finish(p);
    out
}
