//! Validation: the raw TOML table becomes a checked [`Design`] or a list of every problem.

use super::catalog_fields::DriveCatalogs;
use super::defaults::DEFAULT_VARIABLE_KEYS;
use super::problems::{DesignError, Problems};
use super::reader::Section;
use super::strength_fields as sf;
use super::types::*;
use super::{DesignSource, SCHEMA_VERSION};
use crate::core::legs::Leg;
use crate::core::units::Dimension::*;
use crate::math::gait::FitMethod;
use crate::math::gait::{
    GaitTable, HarmonicSelection, PeriodConvention, StrideSampling, BEZIER_RESAMPLE_POINTS,
};
use crate::math::strength::{FollowerSpec, Material};
use sha2::{Digest, Sha256};
use toml::Table;

/// The most synthesis samples per stride (`hip-cam.samples`): see its check for the memory it takes.
pub const MAX_CAM_SAMPLES: i64 = 100_000;

/// The most particle-swarm evaluations (particles x iterations) per roller candidate; the default is
/// 24 x 40 = 960. 1e9 was accepted before.
pub const MAX_SWARM_EVALUATIONS: u64 = 100_000;

/// What the optimizer appends to a design's name for the optimized design (`<name>_optimized.toml`).
pub const OPTIMIZED_NAME_SUFFIX: &str = "_optimized";

/// The longest design name, in bytes: the 255-byte file-name limit, less what the folders beside an
/// output folder add (`output::FOLDER_NAME_EXTRA_BYTES`), less [`OPTIMIZED_NAME_SUFFIX`] (the optimized
/// design's name must pass this check too) and export's `output::DRAWINGS_FOLDER_SUFFIX` (the optimized
/// design's drawings have a folder of their own).
pub const MAX_NAME_BYTES: usize = 255
    - crate::io::output::FOLDER_NAME_EXTRA_BYTES
    - OPTIMIZED_NAME_SUFFIX.len()
    - crate::io::output::DRAWINGS_FOLDER_SUFFIX.len();

/// Builds the checked design from a parsed table.
pub(super) fn validate(table: &Table, source: &DesignSource) -> Result<Design, DesignError> {
    let mut p = Problems::default();
    let root = Section::root(table);

    let version = root.integer("schema-version", None, 1..=i64::MAX, &mut p);
    if version != SCHEMA_VERSION && root.has("schema-version") {
        p.push(
            "schema-version",
            format!("this gaitcam reads schema-version {SCHEMA_VERSION}, got {version}"),
        );
    }
    let default_name = std::path::Path::new(&source.name)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "design".to_string());
    let name = root.string("name", Some(&default_name), &mut p);
    check_name(&name, &mut p);
    let description = root.string("description", Some(""), &mut p);

    let gait = gait_spec(&root, source, &mut p);
    let body = body_spec(&root, &mut p);
    let (catalog_source, catalog, drive) =
        super::catalog_fields::catalog(&root, &source.base_dir, &mut p);
    let (hip_cam, diameter_given) = hip_cam_spec(&root, &drive, &mut p);
    let limits = limits_spec(&root, &mut p);
    let knee_cam = super::cam_fields::knee_cam_spec(&root, &limits, &mut p);
    let solver = solver_spec(&root, &mut p);
    let load_case = load_case_spec(&root, &source.base_dir, &mut p);
    knee_load_needed(knee_cam.as_ref(), load_case.as_ref(), &mut p);
    let foot_release = foot_release_spec(&root, &drive, &mut p);
    let optimize = optimize_spec(&root, &hip_cam, &mut p);
    let tolerances = super::tolerances::tolerances_spec(&root, &mut p);
    let dynamics = super::dynamics_fields::dynamics_spec(
        &root,
        foot_release.as_ref(),
        gait.as_ref().map(|g| 1.0 - g.toe_off_fraction),
        &mut p,
    );
    let hip_cam = sf::named_follower(hip_cam, diameter_given, &catalog, &mut p);
    root.finish(&mut p);

    // A missing section is one problem, not one per field inside it.
    let missing: Vec<String> =
        p.0.iter()
            .filter(|x| x.message == "missing section")
            .map(|x| format!("{}.", x.path))
            .collect();
    p.0.retain(|x| !missing.iter().any(|m| x.path.starts_with(m.as_str())));
    if !p.is_empty() {
        return Err(DesignError {
            source_name: source.name.clone(),
            problems: p.0,
        });
    }
    let mut design = Design {
        name,
        description,
        gait: gait.expect("no problems implies a gait spec"),
        body,
        hip_cam,
        knee_cam,
        limits,
        solver,
        load_case,
        foot_release,
        optimize,
        tolerances,
        dynamics,
        catalog_source,
        catalog,
        motor_catalog_source: drive.motor_source,
        worm_catalog_source: drive.worm_source,
        motor_catalog: drive.motors,
        worm_catalog: drive.worm_sets,
        content_hash: String::new(),
    };
    design.content_hash = content_hash(&design);
    Ok(design)
}

/// SHA-256 of the resolved design's JSON (first 16 hex digits): equal designs give equal hashes,
/// whatever their units or formatting in the file.
fn content_hash(design: &Design) -> String {
    let json = serde_json::to_string(design).unwrap_or_default();
    let digest = Sha256::digest(json.as_bytes());
    digest.iter().take(8).map(|b| format!("{b:02x}")).collect()
}

fn gait_spec(root: &Section, source: &DesignSource, p: &mut Problems) -> Option<GaitSpec> {
    let g = root.section("gait", true, p)?;
    let data_text = g.string("data", Some("winter"), p);
    let (data, table) = if data_text == "winter" {
        (DataSource::Winter, Some(GaitTable::winter()))
    } else {
        let path = source.base_dir.join(&data_text);
        let kind = if crate::math::gait::data::is_storage_path(&path) {
            DataSource::Storage
        } else {
            DataSource::Csv
        };
        match GaitTable::from_path(&path) {
            Ok(t) => (kind(path.display().to_string()), Some(t)),
            Err(e) => {
                p.push(g.path_of("data"), format!("\"{data_text}\": {e}"));
                (kind(data_text.clone()), None)
            }
        }
    };
    // "open" and "closed" say what the conventions do; "thesis" and "exact" are the older names.
    let period_given = g.has("period");
    let period = g.choice(
        "period",
        &[
            ("closed", PeriodConvention::Exact),
            ("open", PeriodConvention::Thesis),
            ("exact", PeriodConvention::Exact),
            ("thesis", PeriodConvention::Thesis),
        ],
        Some(PeriodConvention::Exact),
        p,
    );
    // Walking strides last about 1 s; an orthosis walks slower, a test rig faster: anything outside
    // 0.1 s .. 60 s is a typing error, and a vanishing period makes the velocities infinite.
    let stride_period_s = g.positive_within(
        "stride-period",
        Time,
        Some(1.1),
        (0.1, 60.0),
        "0.1 s .. 60 s",
        p,
    );
    // Winter (1991): stance lasts about 62 % of the stride at natural cadence.
    let toe_off_fraction = g.number("toe-off", Some(0.62), p);
    if toe_off_fraction.is_finite() && !(toe_off_fraction > 0.0 && toe_off_fraction < 1.0) {
        p.push(
            g.path_of("toe-off"),
            format!("must be a stride fraction in (0, 1), got {toe_off_fraction}"),
        );
    }

    let hip = joint_fit(&g, "hip", "hip_deg", None, p);
    let knee = joint_fit(&g, "knee", "knee_deg", Some(&[1, 2, 3, 4, 5, 6, 8]), p);
    let ankle = joint_fit(&g, "ankle", "ankle_deg", Some(&[1, 2, 3, 4, 5, 7, 9]), p);
    let data_leg = g
        .choice(
            "data-leg",
            &[("left", Leg::Left), ("right", Leg::Right)],
            Some(Leg::STUDY_DATA_LEG),
            p,
        )
        .unwrap_or(Leg::STUDY_DATA_LEG);
    let opposite_leg = opposite_leg(&g, p);
    g.finish(p);

    let table = table?;
    let (mut period, hip, knee, ankle) = (period?, hip?, knee?, ankle?);
    // The data say whether their last row repeats the first: without a `period`, the convention that
    // takes one stride of them; "closed" (exact) on open data would drop a real sample.
    match table.sampling() {
        Err(e) => p.push("gait.data", e.to_string()),
        Ok(Some(sampling)) if !period_given => period = sampling.convention(),
        Ok(Some(StrideSampling::Open)) if period == PeriodConvention::Exact => p.push(
            "gait.period",
            format!(
                "\"{}\" drops the last row as a repeat of the first, but the data's cycle_percent shows {}: write period = \"open\", or leave it out",
                g.raw_text("period").trim_matches('"'),
                StrideSampling::Open
            ),
        ),
        Ok(_) => {}
    }
    // Checks that need the data: the column exists, harmonics are below N/2.
    let n = match period {
        PeriodConvention::Thesis => table.len(),
        PeriodConvention::Exact => table.len().saturating_sub(1),
    };
    for (key, fit) in [("hip", &hip), ("knee", &knee), ("ankle", &ankle)] {
        // A designed trajectory is resampled on its own points and needs no data column.
        let n = if fit.key_points.is_some() {
            BEZIER_RESAMPLE_POINTS
        } else {
            n
        };
        if fit.key_points.is_none() {
            if let Err(e) = table.column(&fit.column) {
                p.push(format!("gait.{key}.column"), e.to_string());
            }
        }
        if let (Some(_), OppositeLeg::SampleShift { .. }) = (&fit.key_points, opposite_leg) {
            p.push(
                "gait.opposite-leg.method",
                format!("\"sample-shift\" shifts the data table's samples, but gait.{key} is designed by key-points: use method = \"phase-shift\""),
            );
        }
        if let HarmonicSelection::Explicit(ks) = &fit.selection {
            for &k in ks {
                if 2 * k as usize >= n {
                    p.push(
                        format!("gait.{key}.harmonics"),
                        format!("harmonic {k} is at or above N/2 = {} for N = {n} samples ({period} convention)", n as f64 / 2.0),
                    );
                }
            }
        }
    }
    if let OppositeLeg::SampleShift { shift_samples } = opposite_leg {
        if shift_samples >= n.max(1) {
            p.push(
                "gait.opposite-leg.shift-samples",
                format!("must be below the sample count {n}, got {shift_samples}"),
            );
        }
    }
    Some(GaitSpec {
        data,
        table,
        period,
        stride_period_s,
        toe_off_fraction,
        hip,
        knee,
        ankle,
        data_leg,
        opposite_leg,
    })
}

/// A joint's fit. With `default_harmonics` the section is optional (absent: that column, those harmonics).
fn joint_fit(
    g: &Section,
    key: &str,
    default_column: &str,
    default_harmonics: Option<&[u32]>,
    p: &mut Problems,
) -> Option<JointFit> {
    let Some(j) = g.section(key, default_harmonics.is_none(), p) else {
        return default_harmonics.map(|ks| JointFit {
            column: default_column.to_string(),
            selection: HarmonicSelection::Explicit(ks.to_vec()),
            method: FitMethod::LeastSquares,
            negate: false,
            key_points: None,
        });
    };
    let column = j.string("column", Some(default_column), p);
    let harmonics = j.integer_list("harmonics", p).or_else(|| {
        (!j.has("max-error"))
            .then(|| default_harmonics.map(<[u32]>::to_vec))
            .flatten()
    });
    let max_error = j
        .has("max-error")
        .then(|| j.positive("max-error", Angle, None, p));
    let selection = match (harmonics, max_error) {
        (Some(ks), None) => {
            if ks.is_empty() {
                p.push(j.path_of("harmonics"), "must list at least one harmonic");
            }
            let mut sorted = ks.clone();
            sorted.sort_unstable();
            sorted.dedup();
            if sorted.len() != ks.len() {
                p.push(
                    j.path_of("harmonics"),
                    format!("lists a harmonic twice: {ks:?}"),
                );
            }
            Some(HarmonicSelection::Explicit(ks))
        }
        (None, Some(e)) => Some(HarmonicSelection::MaxError(e.to_degrees())),
        (Some(_), Some(_)) => {
            p.push(j.path(), "give either harmonics or max-error, not both");
            None
        }
        (None, None) => {
            if !p
                .0
                .iter()
                .any(|x| x.path.starts_with(&j.path_of("harmonics")))
            {
                p.push(j.path(), "missing field: harmonics (e.g. [1, 2, 3, 5, 8, 10]) or max-error (e.g. \"0.2 deg\")");
            }
            None
        }
    };
    let method = j.choice(
        "method",
        &[
            ("least-squares", FitMethod::LeastSquares),
            ("minimax", FitMethod::Minimax),
        ],
        Some(FitMethod::LeastSquares),
        p,
    );
    let negate = j.boolean("negate", false, p);
    // Some(None): key points given, with problems (already reported).
    let key_points = j
        .has("key-points")
        .then(|| super::key_points::key_points(&j, "key-points", p));
    j.finish(p);
    Some(JointFit {
        column,
        selection: selection?,
        method: method?,
        negate,
        key_points: key_points.map_or(Some(None), |k| k.map(Some))?,
    })
}

fn opposite_leg(g: &Section, p: &mut Problems) -> OppositeLeg {
    let Some(o) = g.section("opposite-leg", false, p) else {
        return OppositeLeg::PhaseShift { phase_shift: 0.5 };
    };
    #[derive(Clone, Copy)]
    enum M {
        Sample,
        Phase,
    }
    let method = o.choice(
        "method",
        &[("sample-shift", M::Sample), ("phase-shift", M::Phase)],
        Some(M::Phase),
        p,
    );
    let leg = match method {
        Some(M::Sample) => OppositeLeg::SampleShift {
            shift_samples: o.integer("shift-samples", None, 0..=100_000, p) as usize,
        },
        _ => {
            let f = o.number("phase-shift", Some(0.5), p);
            if f.is_finite() && !(0.0..1.0).contains(&f) {
                p.push(
                    o.path_of("phase-shift"),
                    format!("must be a stride fraction in [0, 1), got {f}"),
                );
            }
            OppositeLeg::PhaseShift { phase_shift: f }
        }
    };
    o.finish(p);
    leg
}

fn body_spec(root: &Section, p: &mut Problems) -> BodySpec {
    // Default: greater-trochanter height 0.530 H for H = 1.755 m (Winter's anthropometric proportions).
    let default_leg = 0.530 * 1.755;
    let Some(b) = root.section("body", false, p) else {
        return BodySpec {
            leg_length_m: default_leg,
        };
    };
    let leg_length_m = b.positive("leg-length", Length, Some(default_leg), p);
    b.finish(p);
    BodySpec { leg_length_m }
}

/// The design's name names its output folder (`outputs/<name>/`, with temporary folders beside it), the
/// export's (`outputs/<name>-drawings/`) and the optimized design file (`<name>_optimized.toml`): a file-name-safe word that stays inside the
/// outputs folder (not `.` or `..`, nor hidden: a leading `.` is kept for gaitcam's own temporary
/// folders) and whose derived names fit the file system's 255-byte limit.
fn check_name(name: &str, p: &mut Problems) {
    let max_bytes = MAX_NAME_BYTES;
    let message = if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.')
    {
        "must be a non-empty file-name-safe word (letters, digits, _ - .)".to_string()
    } else if name.starts_with('.') {
        "must not start with \".\" (\".\" and \"..\" would leave the outputs folder; a hidden name is kept for gaitcam's temporary folders)".to_string()
    } else if name.len() > max_bytes {
        format!(
            "must be at most {max_bytes} bytes, so that the names derived from it (its output folders {name_} and {name_}-drawings with the folders beside them, {name_}_optimized.toml and the optimized design's own folders) fit the 255-byte file-name limit; got {} bytes",
            name.len(),
            name_ = "<name>"
        )
    } else {
        return;
    };
    let shown: String = name.chars().take(40).collect();
    let ellipsis = if shown.len() < name.len() { "..." } else { "" };
    p.push("name", format!("{message}, got \"{shown}{ellipsis}\""));
}

/// The `[hip-cam]` section, and whether `roller-diameter` was written (a named `follower` supplies it).
fn hip_cam_spec(root: &Section, drive: &DriveCatalogs, p: &mut Problems) -> (HipCamSpec, bool) {
    let empty = Table::new();
    let c = root
        .section("hip-cam", true, p)
        .unwrap_or_else(|| Section::absent(&root.path_of("hip-cam"), &empty));
    let g = super::cam_fields::cam_geometry(&c, p);
    let d = FollowerSpec::default();
    let spec = HipCamSpec {
        linkage: g.linkage,
        follower: c.has("follower").then(|| c.string("follower", None, p)),
        roller_diameter_m: g.roller_diameter_m,
        roller_width_m: c
            .has("roller-width")
            .then(|| c.positive("roller-width", Length, None, p)),
        follower_safety_factor: c.number("follower-safety-factor", Some(d.safety_factor), p),
        cam_material: sf::material(&c, "cam-material", Material::default_cam(), p),
        roller_material: sf::material(&c, "roller-material", d.roller_material, p),
        shaft: sf::shaft(&c, p),
        reducer: c.section("reducer", false, p).map(|w| sf::worm(&w, p)),
        motor: match c.str_value("motor") {
            Some(_) => None,
            None => c
                .section("motor", false, p)
                .map(|m| sf::motor(&m, crate::math::strength::MotorKind::Dc, p)),
        },
        gearmotor: super::drive_fields::hip_gearmotor(&c, drive, p),
        synthesis: g.synthesis,
    };
    let diameter_given = c.has("roller-diameter");
    c.finish(p);
    (spec, diameter_given)
}

fn limits_spec(root: &Section, p: &mut Problems) -> KinematicLimits {
    let empty = Table::new();
    let l = root
        .section("limits", false, p)
        .unwrap_or_else(|| Section::absent(&root.path_of("limits"), &empty));
    limits_of(&l, &KinematicLimits::default(), p)
}

/// Reads a limits section (`[limits]`, `[knee-cam.limits]`): each key absent takes `defaults`' value.
pub(super) fn limits_of(
    l: &Section,
    defaults: &KinematicLimits,
    p: &mut Problems,
) -> KinematicLimits {
    let angle =
        |key: &str, default: f64, p: &mut Problems| l.positive(key, Angle, Some(default), p);
    let limits = KinematicLimits {
        pressure_angle_max_rad: angle("pressure-angle-max", defaults.pressure_angle_max_rad, p),
        flank_curvature_ratio_min: l.number(
            "flank-curvature-ratio-min",
            Some(defaults.flank_curvature_ratio_min),
            p,
        ),
        transmission_angle_min_rad: angle(
            "transmission-angle-min",
            defaults.transmission_angle_min_rad,
            p,
        ),
        transmission_angle_max_rad: angle(
            "transmission-angle-max",
            defaults.transmission_angle_max_rad,
            p,
        ),
    };
    if limits.flank_curvature_ratio_min.is_finite() && limits.flank_curvature_ratio_min < 1.0 {
        p.push(
            l.path_of("flank-curvature-ratio-min"),
            format!(
                "must be at least 1 (a flank radius below the roller radius undercuts), got {}",
                limits.flank_curvature_ratio_min
            ),
        );
    }
    if limits.transmission_angle_min_rad >= limits.transmission_angle_max_rad {
        p.push(
            l.path_of("transmission-angle-min"),
            "must be below transmission-angle-max",
        );
    }
    l.finish(p);
    limits
}

fn solver_spec(root: &Section, p: &mut Problems) -> SolverSpec {
    let empty = Table::new();
    let s = root
        .section("solver", false, p)
        .unwrap_or_else(|| Section::absent(&root.path_of("solver"), &empty));
    let d = SolverSpec::default();
    let spec = SolverSpec {
        residual_tolerance_m: s.positive(
            "residual-tolerance",
            Length,
            Some(d.residual_tolerance_m),
            p,
        ),
        max_iterations: s.integer(
            "max-iterations",
            Some(i64::from(d.max_iterations)),
            1..=10_000,
            p,
        ) as u32,
    };
    s.finish(p);
    spec
}

/// A knee cam's strength checks read a knee moment: a load case that overrides the simulated loads must
/// state one (`knee-moment-peak`), and one stated without a `[knee-cam]` has nothing to load.
fn knee_load_needed(knee: Option<&KneeCamSpec>, lc: Option<&LoadCase>, p: &mut Problems) {
    let Some(lc) = lc else { return };
    match (knee.is_some(), lc.knee_moment_peak_n_m.is_some()) {
        (true, false) if lc.use_ == LoadCaseUse::Override => p.push(
            "load-case.knee-moment-peak",
            "missing: the design has a [knee-cam] and its load case overrides the simulated loads (use = \"override\"), so the knee cam's strength checks need a peak knee moment, e.g. knee-moment-peak = \"40 N*m\"",
        ),
        (false, true) => p.push(
            "load-case.knee-moment-peak",
            "the design has no [knee-cam] for it to load",
        ),
        _ => {}
    }
}

fn load_case_spec(
    root: &Section,
    base_dir: &std::path::Path,
    p: &mut Problems,
) -> Option<LoadCase> {
    let l = root.section("load-case", false, p)?;
    let use_ = l
        .choice(
            "use",
            &[
                ("override", LoadCaseUse::Override),
                ("compare", LoadCaseUse::Compare),
            ],
            Some(LoadCaseUse::Override),
            p,
        )
        .unwrap_or(LoadCaseUse::Override);
    let mut lc = LoadCase {
        use_,
        hip_moment_peak_n_m: l.positive("hip-moment-peak", Torque, None, p),
        hip_moment_curve: l
            .has("hip-moment-curve")
            .then(|| l.string("hip-moment-curve", None, p)),
        hip_power_peak_w: l
            .has("hip-power-peak")
            .then(|| l.positive("hip-power-peak", Power, None, p)),
        follower_force_peak_n: l.positive("follower-force-peak", Force, None, p),
        ground_force_peak_n: l.positive("ground-force-peak", Force, None, p),
        hip_moment_samples: Vec::new(),
        knee_moment_peak_n_m: l
            .has("knee-moment-peak")
            .then(|| l.positive("knee-moment-peak", Torque, None, p)),
    };
    if let Some(rel) = &lc.hip_moment_curve {
        let path = base_dir.join(rel);
        match crate::io::input::read_text(&path) {
            Ok(text) => match crate::core::loads::parse_hip_moment_csv(&text) {
                Ok(s) => lc.hip_moment_samples = s,
                Err(e) => p.push(
                    "load-case.hip-moment-curve",
                    format!("{}: {e}", path.display()),
                ),
            },
            Err(e) => p.push(
                "load-case.hip-moment-curve",
                format!("cannot read \"{}\": {e}", path.display()),
            ),
        }
    }
    l.finish(p);
    Some(lc)
}

fn foot_release_spec(
    root: &Section,
    drive: &DriveCatalogs,
    p: &mut Problems,
) -> Option<FootRelease> {
    let f = root.section("foot-release", false, p)?;
    let mm = 1e-3;
    let stroke_m = f.positive("stroke", Length, Some(30.0 * mm), p);
    let plate_stack_m = f.positive("plate-stack", Length, Some(100.0 * mm), p);
    let release_fraction = f.number("release-fraction", Some(0.36), p);
    if release_fraction.is_finite() && !(release_fraction > 0.0 && release_fraction < 1.0) {
        p.push(
            f.path_of("release-fraction"),
            format!("must be a stride fraction in (0, 1), got {release_fraction}"),
        );
    }
    if stroke_m >= plate_stack_m {
        p.push(
            f.path_of("stroke"),
            format!("must be less than the plate stack ({plate_stack_m} m), got {stroke_m} m"),
        );
    }
    // Default: twice the design ground force, as the study loaded the footplate.
    let ground = root
        .section("load-case", false, p)
        .map(|l| l.quantity("ground-force-peak", Force, Some(f64::NAN), p))
        .unwrap_or(f64::NAN);
    let test_ground_force_n = f.positive(
        "test-ground-force",
        Force,
        ground.is_finite().then_some(2.0 * ground),
        p,
    );
    let wheel_running_torque_peak_n_m = f.positive("wheel-running-torque-peak", Torque, None, p);
    let geometry = sf::foot_release_geometry(&f, stroke_m, plate_stack_m, p);
    let (worm, worm_from_catalog) = super::drive_fields::foot_release_worm(&f, drive, p);
    let (motor, motor_from_catalog) = super::drive_fields::foot_release_motor(&f, drive, p);
    // Oriental Motor's margin for step motors, 1.5 to 2 (strength::step_motor); the study's overload
    // factor was 2.56 (brief sec. 5), 2 asked here.
    let mut factor = |key: &str, default: f64| {
        let v = f.number(key, Some(default), p);
        if v.is_finite() && v < 1.0 {
            p.push(
                f.path_of(key),
                format!("a safety factor must be >= 1, got {v}"),
            );
        }
        v
    };
    let motor_safety_factor = factor(
        "motor-safety-factor",
        crate::math::strength::step_motor::STEP_MOTOR_SAFETY_FACTOR,
    );
    let worm_overload_safety_factor = factor("worm-overload-safety-factor", 2.0);
    f.finish(p);
    Some(FootRelease {
        stroke_m,
        plate_stack_m,
        release_fraction,
        test_ground_force_n,
        wheel_running_torque_peak_n_m,
        geometry,
        worm,
        worm_from_catalog,
        motor,
        motor_from_catalog,
        motor_safety_factor,
        worm_overload_safety_factor,
    })
}

/// The objective an engineer may ask for that the linkage cannot change.
const MOTOR_TORQUE: &str = "motor-torque";
const MOTOR_TORQUE_FIXED: &str = "the peak motor torque cannot be an objective of the link lengths: by \
    virtual work the cam torque is T = M dtheta4/dphi (docs/optimize.md), fixed by the hip trajectory and \
    the load case whatever r1, r3, r4, guide offset or crank offset (the motor torque is T over the \
    reducer's ratio and efficiency); minimise follower-force or cam-size, or change the gait, the load or \
    the reducer";

fn optimize_spec(root: &Section, cam: &HipCamSpec, p: &mut Problems) -> OptimizeSettings {
    let empty = Table::new();
    let o = root
        .section("optimize", false, p)
        .unwrap_or_else(|| Section::absent(&root.path_of("optimize"), &empty));
    let d = OptimizeSettings::default();
    let names: Vec<String> = match o.string_list("variables", p) {
        Some(v) => v,
        None => DEFAULT_VARIABLE_KEYS.map(String::from).to_vec(),
    };
    let mut variables = Vec::new();
    let mut choose_roller = false;
    let mut drive_parts: Vec<String> = Vec::new();
    let b = o.section("bounds", false, p);
    for name in &names {
        match name.as_str() {
            "roller" => {
                choose_roller = true;
                continue;
            }
            "foot-release-motor" | "worm-set" | "hip-motor" => {
                drive_parts.push(name.clone());
                continue;
            }
            _ => {}
        }
        let Some(var) = DesignVariable::ALL
            .iter()
            .copied()
            .find(|v| v.key() == name)
        else {
            let mut known: Vec<&str> = DesignVariable::ALL.iter().map(|v| v.key()).collect();
            known.extend(["roller", "foot-release-motor", "worm-set", "hip-motor"]);
            p.push(
                o.path_of("variables"),
                format!("unknown variable \"{name}\"; known: {}", known.join(", ")),
            );
            continue;
        };
        let current = match var {
            DesignVariable::R1 => cam.linkage.r1_m,
            DesignVariable::R3 => cam.linkage.r3_m,
            DesignVariable::R4 => cam.linkage.r4_m,
            DesignVariable::GuideOffset => cam.linkage.guide_offset_m,
            DesignVariable::CrankOffset => cam.linkage.crank_offset_rad,
        };
        let dim = if var.is_length() { Length } else { Angle };
        // The default bounds stay inside the field's plausible range, so that the optimized design
        // reads back (a bound of 1.6 r1 would pass 2 m for an r1 near it).
        let sign = if var.is_length() && !matches!(var, DesignVariable::GuideOffset) {
            super::ranges::Sign::Positive
        } else {
            super::ranges::Sign::Signed
        };
        let plausible = super::ranges::range_of(&format!("hip-cam.{}", var.key()), Some(dim), sign);
        let (lo, hi) = var.default_bounds(current);
        let default = (lo.max(plausible.lo_si), hi.min(plausible.hi_si));
        let (lower, upper) = match &b {
            Some(b) if b.has(var.key()) => b.quantity_pair(var.key(), dim, p).unwrap_or(default),
            // Defaults derived from a value already reported as bad are not checked again.
            _ => {
                variables.push(VariableBounds {
                    variable: var,
                    lower: default.0,
                    upper: default.1,
                    given: false,
                });
                continue;
            }
        };
        if lower.is_finite() && upper.is_finite() && lower >= upper {
            p.push(
                format!("optimize.bounds.{}", var.key()),
                format!("lower bound must be below the upper bound, got {lower} .. {upper} (SI)"),
            );
        }
        if var.is_length() && !matches!(var, DesignVariable::GuideOffset) && lower <= 0.0 {
            p.push(
                format!("optimize.bounds.{}", var.key()),
                format!("a link length's lower bound must be > 0, got {lower} m"),
            );
        }
        variables.push(VariableBounds {
            variable: var,
            lower,
            upper,
            given: true,
        });
    }
    if let Some(b) = b {
        b.finish(p);
    }
    let mut objective = Vec::new();
    if let Some(w) = o.section("weights", false, p) {
        if w.has(MOTOR_TORQUE) {
            p.push(w.path_of(MOTOR_TORQUE), MOTOR_TORQUE_FIXED);
        }
        for term in ObjectiveTerm::ALL {
            if w.has(term.key()) {
                let v = w.number(term.key(), None, p);
                if v.is_finite() && v < 0.0 {
                    p.push(
                        format!("optimize.weights.{}", term.key()),
                        format!("must be >= 0, got {v}"),
                    );
                }
                if v > 0.0 {
                    objective.push((term, v));
                }
            }
        }
        w.finish(p);
        if o.has("objective") {
            p.push(
                o.path_of("objective"),
                "give either objective or weights, not both",
            );
        }
        if objective.is_empty() {
            p.push("optimize.weights", "needs at least one positive weight");
        }
    } else if o.str_value("objective") == Some(MOTOR_TORQUE) {
        p.push(o.path_of("objective"), MOTOR_TORQUE_FIXED);
    } else {
        let options: Vec<(&str, ObjectiveTerm)> =
            ObjectiveTerm::ALL.iter().map(|t| (t.key(), *t)).collect();
        let default_term = d.objective[0].0;
        let term = o
            .choice("objective", &options, Some(default_term), p)
            .unwrap_or(default_term);
        objective.push((term, 1.0));
    }
    if choose_roller && variables.is_empty() {
        p.push(
            o.path_of("variables"),
            "\"roller\" needs at least one continuous variable beside it (r1, r3, r4, guide-offset, crank-offset)",
        );
    }
    let settings = OptimizeSettings {
        variables,
        choose_roller,
        choose_foot_release_motor: drive_parts.iter().any(|n| n == "foot-release-motor"),
        choose_worm_set: drive_parts.iter().any(|n| n == "worm-set"),
        choose_hip_motor: drive_parts.iter().any(|n| n == "hip-motor"),
        objective,
        seed: o.integer("seed", Some(d.seed as i64), 0..=i64::MAX, p) as u64,
        global: o
            .choice(
                "global",
                &[
                    (GlobalMethod::Multistart.key(), GlobalMethod::Multistart),
                    (GlobalMethod::Swarm.key(), GlobalMethod::Swarm),
                ],
                Some(d.global),
                p,
            )
            .unwrap_or(d.global),
        starts: o.integer("starts", Some(d.starts as i64), 0..=1000, p) as usize,
        particles: o.integer("particles", Some(d.particles as i64), 2..=10_000, p) as usize,
        iterations: o.integer("iterations", Some(d.iterations as i64), 1..=100_000, p) as u64,
    };
    let budget = settings.particles as u64 * settings.iterations;
    if budget > MAX_SWARM_EVALUATIONS {
        p.push(
            o.path_of("iterations"),
            format!(
                "particles x iterations is {budget} evaluations per roller candidate; at most {MAX_SWARM_EVALUATIONS} (about a minute each in a release build), got {} x {}",
                settings.particles, settings.iterations
            ),
        );
    }
    o.finish(p);
    settings
}
