//! Tests of the walking model against independent things: a closed form, conservation laws, a second
//! integrator, periodicity, and the study's and Winter's figures.

use super::integrate::{radau, semi_implicit};
use super::inverse::{contact_power, energy, sample};
use super::model::{HipState, WalkingModel};
use super::motion::LegSeries;
use super::settings::{ContactPoint, DynamicsSettings, FrictionLaw, Sole};
use super::*;
use crate::core::legs::Leg;
use crate::core::units::STANDARD_GRAVITY_M_PER_S2 as G;
use crate::design::{load_design, Design, DesignSource};
use crate::math::gait::FourierSeries;
use crate::stages::walk::{simulate, walking_model};

fn design(name: &str) -> Design {
    let text = match name {
        "thesis" => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/thesis_foot_release.toml"
        )),
        _ => include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/reference_exact.toml"
        )),
    };
    let src = DesignSource {
        name: format!("{name}.toml"),
        base_dir: ".".into(),
        text: text.into(),
    };
    load_design(&src, &[]).unwrap()
}

fn walked(d: &Design) -> Simulation {
    match simulate(d).unwrap() {
        Outcome::Walked(s) => *s,
        Outcome::NotWalking(d) => panic!("{d}"),
    }
}

/// A body whose joints stand still at zero on one contact point below the hip: a mass on a spring-damper.
fn standing_point_mass(c: ContactPoint) -> WalkingModel {
    let zero = || FourierSeries {
        mean: 0.0,
        terms: vec![],
    };
    let leg = || LegSeries {
        hip: zero(),
        knee: zero(),
        ankle: zero(),
    };
    WalkingModel {
        body: body::hanavan_body(73.5, 1.755).unwrap(),
        leg_order: [Leg::Left, Leg::Right],
        legs: [leg(), leg()],
        leg_phase: [0.0, 0.5],
        sole: Sole {
            inclination_rad: Some(0.0),
            points: vec![c],
        },
        inclination_rad: 0.0,
        friction: FrictionLaw::PseudoCoulomb {
            coefficient: 0.0,
            regularization_speed_m_per_s: 1e-5,
        },
        stride_s: 1.0,
        variant: settings::Variant::Normal,
        orthosis: None,
    }
}

/// Dropped at 0.5 m/s onto its point (both feet, so 2k and 2c): the penetration follows the damped
/// oscillator's closed form p(t) = p_s + e^(-zeta w t) (A cos w_d t + B sin w_d t) while the force pushes.
#[test]
fn point_mass_drop_matches_the_spring_damper_closed_form() {
    let c = ContactPoint {
        along_sole_m: 0.0,
        stiffness_n_per_m: 20_000.0,
        damping_n_s_per_m: 300.0,
        exponent: 1.0,
        damping_depth_m: 1e-9,
    };
    let model = standing_point_mass(c);
    let (m, k, cd) = (73.5, 2.0 * c.stiffness_n_per_m, 2.0 * c.damping_n_s_per_m);
    let (w, zeta) = ((k / m).sqrt(), cd / (2.0 * (k * m).sqrt()));
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let (ps, v0) = (m * G / k, 0.5);
    let (a, b) = (-ps, (v0 - zeta * w * ps) / wd);
    let exact = |t: f64| ps + (-zeta * w * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin());
    let leg = model.body.leg_length_m();
    let start = HipState {
        x_m: 0.0,
        y_m: leg,
        vx_m_per_s: 0.0,
        vy_m_per_s: -v0,
    };
    let settings = DynamicsSettings {
        step_s: 1e-5,
        output_interval_s: 1e-3,
        ..DynamicsSettings::default()
    };
    let fixed = semi_implicit(&model, &settings, start, 0.3).unwrap();
    let reference = radau(&model, &settings, start, 0.3).unwrap();
    for hist in [&fixed, &reference] {
        for (t, s) in hist.times_s.iter().zip(&hist.states) {
            let pen = leg - s[1];
            assert!(
                (pen - exact(*t)).abs() < 5e-5,
                "t = {t}: {pen} vs {}",
                exact(*t)
            );
        }
    }
}

/// Over a steady stride the ground's vertical impulse carries the weight, M g T, and the horizontal one
/// vanishes (the motion repeats, so the momentum does).
#[test]
fn impulse_balances_over_a_steady_stride() {
    // Sampled at every step: the friction force switches within microseconds where a foot's slip
    // reverses, which a 2 ms sampling would alias.
    let mut d = design("exact");
    d.dynamics.output_interval_s = d.dynamics.step_s;
    let sim = walked(&d);
    let t = sim.model.stride_s;
    let weight = sim.model.mass_kg() * G;
    for k in 1..sim.settings.strides {
        let s: Vec<&inverse::Sample> = sim
            .samples
            .iter()
            .filter(|s| s.t_s >= k as f64 * t - 1e-9 && s.t_s <= (k + 1) as f64 * t + 1e-9)
            .collect();
        let (mut jx, mut jy) = (0.0, 0.0);
        for w in s.windows(2) {
            let dt = w[1].t_s - w[0].t_s;
            let f = |x: &inverse::Sample| x.legs[0].ground_force_n + x.legs[1].ground_force_n;
            jx += 0.5 * dt * (f(w[0]).x + f(w[1]).x);
            jy += 0.5 * dt * (f(w[0]).y + f(w[1]).y);
        }
        assert!(
            (jy / (weight * t) - 1.0).abs() < 0.005,
            "stride {k}: vertical impulse {jy} vs {}",
            weight * t
        );
        // The fore-aft force switches sign within microseconds where a loaded point's slip reverses
        // (regularisation speed 1e-5 m/s), which even a sampling at every step aliases: the horizontal
        // balance holds to about 0.35 % of M g T, the vertical to 1e-7.
        assert!(
            jx.abs() / (weight * t) < 0.005,
            "stride {k}: horizontal impulse {jx}"
        );
    }
}

/// Virtual power: the joints' power equals the rate of change of the mechanical energy less the power
/// of the ground forces (the balance torque does no work on the upright torso), at every sample.
#[test]
fn joint_powers_balance_energy_rate_and_contact_power() {
    let sim = walked(&design("exact"));
    for s in sim.samples.iter().step_by(7) {
        let joints: f64 = s.legs.iter().flat_map(|l| l.powers_w).sum();
        let (_, rate) = energy(&sim.model, s);
        let residual = joints - (rate - contact_power(s));
        assert!(
            residual.abs() < 1e-8 * (1.0 + rate.abs() + joints.abs()),
            "t = {}: {residual}",
            s.t_s
        );
    }
}

/// The fixed-step scheme against the adaptive Radau reference: every force sample within 0.2 % of body
/// weight over two strides.
#[test]
fn semi_implicit_agrees_with_the_radau_reference() {
    let d = design("exact");
    let model = walking_model(&d).unwrap();
    let settings = DynamicsSettings {
        strides: 2,
        ..d.dynamics.clone()
    };
    let start = model.start(false);
    let duration = 2.0 * model.stride_s;
    let a = semi_implicit(&model, &settings, start, duration).unwrap();
    let b = radau(&model, &settings, start, duration).unwrap();
    assert_eq!(a.times_s.len(), b.times_s.len());
    let weight = model.mass_kg() * G;
    let (mut worst_y, mut worst_x, mut flips): (f64, f64, usize) = (0.0, 0.0, 0);
    let eps = 1e-5;
    for ((t, x), y) in a.times_s.iter().zip(&a.states).zip(&b.states) {
        let (sa, sb) = (sample(&model, *t, x), sample(&model, *t, y));
        let n = model.points();
        for l in 0..2 {
            let d = sa.legs[l].ground_force_n - sb.legs[l].ground_force_n;
            worst_y = worst_y.max(d.y.abs() / weight);
            // Where a loaded point's slip is within a few eps of zero the regularised friction switches
            // sign within microseconds: there the fore-aft force of two integrators cannot agree sample by
            // sample, only in the impulse (tested above).
            let switching = sa.points[l * n..(l + 1) * n]
                .iter()
                .chain(&sb.points[l * n..(l + 1) * n])
                .any(|p| p.force.y > 0.0 && p.velocity.x.abs() < 1e3 * eps);
            if switching {
                flips += 1;
            } else {
                worst_x = worst_x.max(d.x.abs() / weight);
            }
        }
    }
    eprintln!(
        "vertical {:.4} %, fore-aft {:.4} % of body weight ({flips} switching samples left out)",
        100.0 * worst_y,
        100.0 * worst_x
    );
    assert!(
        worst_y < 0.002,
        "largest vertical force difference {:.4} % of body weight",
        100.0 * worst_y
    );
    assert!(
        worst_x < 0.002,
        "largest fore-aft force difference {:.4} % of body weight",
        100.0 * worst_x
    );
}

/// After the first stride the walk repeats: the hip's height and velocity at each stride's start, and each
/// stride's peak ground force.
#[test]
fn strides_after_the_first_repeat() {
    let sim = walked(&design("exact"));
    let per = (sim.model.stride_s / sim.settings.output_interval_s).round() as usize;
    let at = |k: usize| &sim.samples[k * per];
    for k in 3..sim.settings.strides {
        let (a, b) = (at(2), at(k));
        assert!((a.hip.y_m - b.hip.y_m).abs() < 1e-6, "stride {k}: height");
        assert!(
            (a.hip.vx_m_per_s - b.hip.vx_m_per_s).abs() < 1e-5,
            "stride {k}: forward speed"
        );
        assert!(
            (a.hip.vy_m_per_s - b.hip.vy_m_per_s).abs() < 1e-5,
            "stride {k}: vertical speed"
        );
    }
    let peaks: Vec<f64> = sim
        .stances
        .iter()
        .map(|c| c.peak_vertical_force_n)
        .collect();
    for p in &peaks {
        assert!((p / peaks[0] - 1.0).abs() < 1e-3, "{peaks:?}");
    }
}

/// Normal walking with the defaults against the study's simulated figures (brief section 7) and Winter's
/// measured vertical force curve (data/winter_normal_grf.csv).
#[test]
fn normal_walking_reaches_the_studys_figures() {
    let f = walked(&design("exact")).figures;
    assert!(
        (f.peak_vertical_force_n / 849.5 - 1.0).abs() < 0.10,
        "peak vertical {}",
        f.peak_vertical_force_n
    );
    assert!(
        (58.0..=66.0).contains(&f.stance_percent),
        "stance {}",
        f.stance_percent
    );
    assert!(
        (f.step_length_m / 0.4673 - 1.0).abs() < 0.05,
        "step {}",
        f.step_length_m
    );
    assert!(
        (f.stride_length_m.unwrap() / 1.0429 - 1.0).abs() < 0.05,
        "stride {:?}",
        f.stride_length_m
    );
    assert!(
        f.vertical_force_rms_vs_winter_bw < 0.12,
        "RMS {}",
        f.vertical_force_rms_vs_winter_bw
    );
}

/// The upper body's own equation of motion closes: the hip forces from both thighs, gravity and its
/// acceleration balance (an independent check of the recursion's force chain).
#[test]
fn upper_body_force_balance_closes() {
    let sim = walked(&design("exact"));
    let mu = sim.model.body.upper_body.mass_kg;
    for s in sim.samples.iter().step_by(11) {
        let hip: nalgebra::Vector2<f64> = s.legs.iter().map(|l| l.hip_force_n).sum();
        let residual = mu * s.hip_acceleration + hip + nalgebra::Vector2::new(0.0, mu * G);
        assert!(
            residual.norm() < 1e-8 * (1.0 + hip.norm()),
            "t = {}: {residual}",
            s.t_s
        );
    }
}

/// Too soft a contact lets the body sink: an outcome with the time and the cause, not a panic.
#[test]
fn body_falling_through_the_floor_is_reported_with_its_time() {
    let mut d = design("exact");
    for p in &mut d.dynamics.sole.points {
        p.stiffness_n_per_m = 50.0;
        p.damping_n_s_per_m = 0.0;
    }
    match simulate(&d).unwrap() {
        Outcome::NotWalking(NotWalking::Diverged(div)) => {
            assert!(div.cause.contains("fell through the floor"), "{div}");
            assert!(div.time_s > 0.0);
        }
        Outcome::NotWalking(other) => panic!("not a divergence: {other}"),
        Outcome::Walked(_) => panic!("a 50 N/m sole cannot carry the body"),
    }
}

/// Issue 25 item 18: three strides (the documented minimum) leave one stance of each foot wholly inside
/// the steady window: the stride length is not evaluated, with the reason, and no figure is NaN (it
/// printed "stride length NaN"); four strides give two stances of one foot, and the stride.
#[test]
fn a_walk_of_three_strides_reports_stride_length_not_evaluated() {
    let mut d = design("exact");
    d.dynamics.strides = 3;
    let sim = walked(&d);
    let f = &sim.figures;
    assert_eq!(f.stride_length_m, None);
    assert_eq!(f.not_evaluated.len(), 1);
    assert_eq!(f.not_evaluated[0].figure, "stride_length_m");
    assert!(
        f.not_evaluated[0]
            .reason
            .starts_with("not evaluated, because"),
        "{}",
        f.not_evaluated[0].reason
    );
    assert_eq!(f.first_non_finite(), None);
    let text = crate::render::text::walk::text("exact", &sim);
    assert!(!text.contains("NaN"), "{text}");
    assert!(text.contains("simulated stride length"), "{text}");
    assert!(text.contains("not evaluated, because"), "{text}");
    let json = serde_json::to_value(crate::render::text::walk::json("exact", &sim)).unwrap();
    assert!(json["figures"]["stride_length_m"].is_null());
    assert_eq!(
        json["figures"]["not_evaluated"][0]["figure"],
        "stride_length_m"
    );
    d.dynamics.strides = 4;
    let four = walked(&d);
    assert!(four.figures.stride_length_m.is_some_and(|s| s > 0.9));
    assert!(four.figures.not_evaluated.is_empty());
}

/// Issue 25 item 18: a sole without damping bounces (contacts of about 0.12 s, no stance), and a 990 N/m
/// sole lets the body sink onto its soles (one contact through the whole window): neither walks, and
/// neither is a walk with NaN figures.
#[test]
fn a_walk_without_a_stance_does_not_walk() {
    let mut bouncing = design("exact");
    for p in &mut bouncing.dynamics.sole.points {
        p.damping_n_s_per_m = 0.0;
    }
    bouncing.dynamics.variant = settings::Variant::FootRelease;
    match simulate(&bouncing).unwrap() {
        Outcome::NotWalking(NotWalking::NoStance {
            longest_contact_s,
            stance_min_s,
            never_lifts: false,
            ..
        }) => assert!(longest_contact_s > 0.0 && longest_contact_s < stance_min_s),
        Outcome::NotWalking(other) => panic!("{other}"),
        Outcome::Walked(s) => panic!("walked: {:?}", s.figures),
    }
    let mut sinking = design("exact");
    for p in &mut sinking.dynamics.sole.points {
        p.stiffness_n_per_m = 990.0;
    }
    sinking.dynamics.variant = settings::Variant::FootRelease;
    match simulate(&sinking).unwrap() {
        Outcome::NotWalking(
            why @ NotWalking::NoStance {
                never_lifts: true, ..
            },
        ) => assert!(why.to_string().contains("never leaves the ground"), "{why}"),
        Outcome::NotWalking(other) => panic!("{other}"),
        Outcome::Walked(s) => panic!("walked: {:?}", s.figures),
    }
}

/// Issue 25 item 12: dynamics.csv wrote 2751 cells of "-0.0000" for the built-in design (a value just
/// below zero rounded by `{:.4}`); its cells are written from the rounded integer, so none carries the
/// sign of a zero, and every cell still reads back within half a unit of its last decimal.
#[test]
fn dynamics_csv_has_no_negative_zero() {
    let sim = walked(&design("exact"));
    let csv = crate::render::text::walk::csv(&sim);
    let negative_zero = csv
        .split([',', '\n'])
        .filter(|c| c.starts_with('-') && c[1..].chars().all(|ch| ch == '0' || ch == '.'))
        .count();
    assert_eq!(negative_zero, 0);
    let first = csv.lines().nth(1).unwrap();
    let t: f64 = first.split(',').next().unwrap().parse().unwrap();
    assert!((t - sim.samples[0].t_s).abs() <= 0.5e-4, "{first}");
}

/// Issue 26: the engine and the kinematics know nothing of design files, stages or anything above
/// them. Every non-test line of `src/math/dynamics/` and `src/math/kinematics/` imports only `core`,
/// `io` and `math` (a file's `#[cfg(test)]` module and its test files may import anything).
#[test]
fn the_engine_and_the_kinematics_import_nothing_above_math() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/math");
    let above = [
        "design", "stages", "study", "optimize", "export", "render", "pipeline", "jobs", "solve",
        "cli",
    ];
    let mut files = Vec::new();
    let mut dirs = vec![root.join("dynamics"), root.join("kinematics")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    assert!(files.len() > 20, "{files:?}");
    let mut found = Vec::new();
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if name == "tests.rs" || name.ends_with("_tests.rs") || name == "test_support.rs" {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        for (i, line) in code.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue;
            }
            if above.iter().any(|m| line.contains(&format!("crate::{m}"))) {
                found.push(format!("{}:{}: {}", path.display(), i + 1, line.trim()));
            }
        }
    }
    assert!(found.is_empty(), "{found:#?}");
}

/// Issue 26: contacts and joint figures carry a typed `Leg`, which `dynamics.json` writes as the
/// string it replaces ("right", "left"), and NoStance names its foot the same way.
#[test]
fn contacts_and_joint_figures_name_their_legs_as_before() {
    let contact = figures::Contact {
        leg: Leg::Right,
        start_s: 1.0,
        end_s: 1.5,
        peak_vertical_force_n: 800.0,
        peak_propulsive_force_n: 150.0,
        peak_braking_force_n: 120.0,
        slip_m: 0.0,
        start_fraction: 0.0,
        complete: true,
    };
    assert_eq!(
        serde_json::to_string(&contact).unwrap(),
        r#"{"leg":"right","start_s":1.0,"end_s":1.5,"peak_vertical_force_n":800.0,"peak_propulsive_force_n":150.0,"peak_braking_force_n":120.0,"slip_m":0.0,"start_fraction":0.0}"#
    );
    let joint = figures::JointFigures {
        leg: Leg::Left,
        joint: "ankle",
        moment_peak_n_m: 1.0,
        moment_mean_abs_n_m: 0.5,
        power_peak_w: 2.0,
        power_mean_w: 0.0,
        power_mean_abs_w: 1.0,
    };
    let json = serde_json::to_string(&joint).unwrap();
    assert!(
        json.starts_with(r#"{"leg":"left","joint":"ankle","#),
        "{json}"
    );
    let why = NotWalking::NoStance {
        leg: Leg::Left,
        from_s: 1.1,
        to_s: 5.5,
        longest_contact_s: 0.1,
        stance_min_s: 0.275,
        never_lifts: false,
    };
    assert!(serde_json::to_string(&why)
        .unwrap()
        .starts_with(r#"{"kind":"no-stance","leg":"left","#));
    assert!(
        why.to_string()
            .contains("the left foot's longest ground contact"),
        "{why}"
    );
}
