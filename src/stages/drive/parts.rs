//! Drive parts chosen from the catalogs: for each part of the drive train (the foot release's step motor
//! and worm set, the hip gearmotor) the smallest catalog entry that passes every check of that part, with
//! the catalog it came from and the figures of it that are assumed.
//!
//! - **Worm set**: the foot-release checks `worm.foot_release.*` (strict self-locking, momentary overload
//!   with the required safety factor, catalog rating) with the design's step motor; a rating outside its
//!   method's range (AGMA) is not held against a set.
//! - **Step motor**: every `motor.foot_release.*` check passes *and is evaluated* (a motor without a
//!   pull-out curve or rotor inertia is never named adequate), with the given worm set.
//! - **Both** (the optimizer's `worm-set` and `foot-release-motor` together): the smallest worm set for
//!   which a catalog motor is adequate, with the smallest such motor.
//! - **Hip gearmotor**: `strength::hip_motor` against every leg's demand.
//!
//! The parts do not depend on the hip linkage (the foot release has its own geometry; the cam torque is
//! T = M dtheta4/dphi whatever the links), so a choice made on the starting design holds for the optimum.

use crate::design::Design;
use crate::math::strength::foot_release_drive::foot_release_checks;
use crate::math::strength::hip_motor::HipDemand;
use crate::math::strength::{
    FootReleaseInput, StepMotor, StrengthError, StrengthReport, WormGeometry,
};
use rayon::prelude::*;
use serde::Serialize;

/// A drive part the catalogs can supply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PartRole {
    /// The foot release's step motor (`foot-release.motor`).
    FootReleaseMotor,
    /// The foot release's worm set (`foot-release.worm`).
    WormSet,
    /// The hip gearmotor on the cam shaft (`hip-cam.motor`).
    HipMotor,
}

impl PartRole {
    /// Every part the optimizer can choose from its catalog.
    pub const ALL: [PartRole; 3] = [
        PartRole::FootReleaseMotor,
        PartRole::WormSet,
        PartRole::HipMotor,
    ];

    /// The optimizer's variable name, also used in reports.
    pub fn key(self) -> &'static str {
        match self {
            PartRole::FootReleaseMotor => "foot-release-motor",
            PartRole::WormSet => "worm-set",
            PartRole::HipMotor => "hip-motor",
        }
    }
}

/// One catalog entry rated for a part.
#[derive(Debug, Clone, Serialize)]
pub struct PartTrial {
    /// Catalog name.
    pub name: String,
    /// Passes every check of the part.
    pub adequate: bool,
    /// The failed or unevaluated checks, in words (empty when adequate).
    pub shortfalls: Vec<String>,
}

/// The catalog's answer for one part.
#[derive(Debug, Clone, Serialize)]
pub struct PartChoice {
    /// Which part.
    pub role: PartRole,
    /// The catalog file it comes from.
    pub catalog: String,
    /// The design's part (model or designation), if it names one.
    pub in_design: Option<String>,
    /// The smallest adequate catalog entry, if any.
    pub smallest_adequate: Option<String>,
    /// Where its figures come from.
    pub source: Option<String>,
    /// Its assumed figures.
    pub assumed: Vec<String>,
    /// Every entry tried, smallest first.
    pub trials: Vec<PartTrial>,
}

/// The failed checks of `prefix`, and (with `unevaluated`) those not evaluated.
fn shortfalls(
    list: &crate::core::check::CheckList,
    prefix: &str,
    unevaluated: bool,
) -> Vec<String> {
    let mut out: Vec<String> = list
        .checks
        .iter()
        .filter(|c| c.id.starts_with(prefix) && !c.pass)
        .map(|c| {
            format!(
                "{} fails ({:.3} against {:.3} {})",
                c.id, c.value, c.limit, c.unit
            )
        })
        .collect();
    out.extend(
        list.not_evaluated
            .iter()
            .filter(|n| unevaluated && n.id.starts_with(prefix))
            .map(|n| format!("{} not evaluated: {}", n.id, n.reason)),
    );
    out
}

fn foot_input(d: &Design) -> Option<FootReleaseInput> {
    super::foot_release_input(d)
}

/// Every catalog step motor with the worm set `worm`.
fn motor_trials(d: &Design, worm: &WormGeometry) -> Result<Vec<PartTrial>, StrengthError> {
    let Some(base) = foot_input(d) else {
        return Ok(Vec::new());
    };
    // Each trial runs the whole foot-release check (its release motion a few million operations): in
    // parallel, in catalog order.
    d.motor_catalog
        .step_motors
        .par_iter()
        .map(|m| {
            let mut f = base.clone();
            f.worm = worm.clone();
            f.motor = StepMotor::from(m);
            let (_, list) = foot_release_checks(&f, d.gait.stride_period_s)?;
            let s = shortfalls(&list, "motor.foot_release", true);
            Ok(PartTrial {
                name: m.model.clone(),
                adequate: s.is_empty(),
                shortfalls: s,
            })
        })
        .collect()
}

/// Every catalog worm set with the design's step motor.
fn worm_trials(d: &Design) -> Result<Vec<PartTrial>, StrengthError> {
    let Some(base) = foot_input(d) else {
        return Ok(Vec::new());
    };
    d.worm_catalog
        .sets
        .par_iter()
        .map(|e| {
            let mut f = base.clone();
            f.worm = WormGeometry::from(e);
            let (_, list) = foot_release_checks(&f, d.gait.stride_period_s)?;
            let s = shortfalls(&list, "worm.foot_release", false);
            Ok(PartTrial {
                name: e.designation.clone(),
                adequate: s.is_empty(),
                shortfalls: s,
            })
        })
        .collect()
}

fn motor_choice(d: &Design, trials: Vec<PartTrial>) -> PartChoice {
    let pick = trials
        .iter()
        .find(|t| t.adequate)
        .and_then(|t| d.motor_catalog.step_motor(&t.name));
    PartChoice {
        role: PartRole::FootReleaseMotor,
        catalog: d.motor_catalog_source.clone(),
        in_design: d.foot_release.as_ref().map(|f| f.motor.model.clone()),
        smallest_adequate: pick.map(|m| m.model.clone()),
        source: pick.map(|m| m.source.clone()),
        assumed: pick.map(|m| m.assumed.clone()).unwrap_or_default(),
        trials,
    }
}

fn worm_choice(d: &Design, trials: Vec<PartTrial>, pick: Option<&str>) -> PartChoice {
    let pick = pick.and_then(|n| d.worm_catalog.set_named(n));
    PartChoice {
        role: PartRole::WormSet,
        catalog: d.worm_catalog_source.clone(),
        in_design: d.foot_release.as_ref().map(|f| f.worm.designation.clone()),
        smallest_adequate: pick.map(|e| e.designation.clone()),
        source: pick.map(|e| e.source.clone()),
        assumed: pick.map(|e| e.assumed.clone()).unwrap_or_default(),
        trials,
    }
}

/// The foot release's worm set and step motor: each alone (`both = false`: the motor with the design's
/// worm set, the worm set with the design's motor) or together (module doc).
pub fn foot_release_parts(d: &Design, both: bool) -> Result<Vec<PartChoice>, StrengthError> {
    let Some(f) = &d.foot_release else {
        return Ok(Vec::new());
    };
    let worms = worm_trials(d)?;
    if !both {
        let first = worms.iter().find(|t| t.adequate).map(|t| t.name.clone());
        return Ok(vec![
            worm_choice(d, worms, first.as_deref()),
            motor_choice(d, motor_trials(d, &f.worm)?),
        ]);
    }
    for t in worms.iter().filter(|t| t.adequate) {
        let set = WormGeometry::from(
            d.worm_catalog
                .set_named(&t.name)
                .expect("trial from catalog"),
        );
        let motors = motor_trials(d, &set)?;
        if motors.iter().any(|m| m.adequate) {
            let name = t.name.clone();
            return Ok(vec![
                worm_choice(d, worms, Some(&name)),
                motor_choice(d, motors),
            ]);
        }
    }
    // No worm set has an adequate motor: the smallest adequate set, and the motors rated with it.
    let first = worms.iter().find(|t| t.adequate).map(|t| t.name.clone());
    let set = first
        .as_deref()
        .and_then(|n| d.worm_catalog.set_named(n))
        .map_or_else(|| f.worm.clone(), WormGeometry::from);
    let motors = motor_trials(d, &set)?;
    Ok(vec![
        worm_choice(d, worms, first.as_deref()),
        motor_choice(d, motors),
    ])
}

/// The hip gearmotor for the demands of every leg.
pub fn hip_motor_part(d: &Design, demands: &[&HipDemand]) -> PartChoice {
    let trials: Vec<PartTrial> = d
        .motor_catalog
        .gearmotors
        .iter()
        .map(|g| {
            let s: Vec<String> = demands
                .iter()
                .flat_map(|dm| {
                    crate::math::strength::hip_motor::check_gearmotor(g, dm, "")
                        .checks
                        .into_iter()
                        .filter(|c| !c.pass)
                        .map(|c| {
                            format!(
                                "{} fails ({:.3} against {:.3} {})",
                                c.id, c.value, c.limit, c.unit
                            )
                        })
                })
                .collect::<std::collections::BTreeSet<String>>()
                .into_iter()
                .collect();
            PartTrial {
                name: g.model.clone(),
                adequate: s.is_empty(),
                shortfalls: s,
            }
        })
        .collect();
    let pick = trials
        .iter()
        .find(|t| t.adequate)
        .and_then(|t| d.motor_catalog.gearmotor(&t.name));
    PartChoice {
        role: PartRole::HipMotor,
        catalog: d.motor_catalog_source.clone(),
        in_design: d
            .hip_cam
            .gearmotor
            .as_ref()
            .map(|g| g.model.clone())
            .or_else(|| d.hip_cam.motor.as_ref().map(|m| m.model.clone())),
        smallest_adequate: pick.map(|g| g.model.clone()),
        source: pick.map(|g| g.source.clone()),
        assumed: pick.map(|g| g.assumed.clone()).unwrap_or_default(),
        trials,
    }
}

/// The part choices `gaitcam check` reports: for every drive part whose checks fail (and for a hip drive
/// that names no motor), the smallest adequate catalog part.
pub fn parts_for_report(
    d: &Design,
    legs: &[&StrengthReport],
) -> Result<Vec<PartChoice>, StrengthError> {
    let mut out = Vec::new();
    let failed = |prefix: &str| {
        legs.iter()
            .any(|r| r.checks.iter().any(|c| c.id.starts_with(prefix) && !c.pass))
    };
    if d.foot_release.is_some() && (failed("worm.foot_release") || failed("motor.foot_release")) {
        for c in foot_release_parts(d, false)? {
            let prefix = match c.role {
                PartRole::WormSet => "worm.foot_release",
                _ => "motor.foot_release",
            };
            if failed(prefix) {
                out.push(c);
            }
        }
    }
    let hip_named = d.hip_cam.gearmotor.is_some() || d.hip_cam.motor.is_some();
    if !hip_named || failed("motor.hip") {
        let demands: Vec<&HipDemand> = legs.iter().map(|r| &r.hip_drive.demand).collect();
        out.push(hip_motor_part(d, &demands));
    }
    Ok(out)
}

/// The report's text for the drive stage's foot-release operating cases and part choices.
pub fn parts_text(s: &super::DriveStage) -> String {
    let mut t = String::new();
    let first = s.legs.iter_in(crate::core::legs::Leg::BY_NAME).next();
    if let Some(f) = first.and_then(|(_, r)| r.foot_release.as_ref()) {
        if let (Some(c), Some(st)) = (&f.operating, &f.step) {
            t.push_str(&format!(
                "foot release: running {:.3} N*m at the worm ({:.0} rpm, V_s {:.2} m/s, f {:.4}, eta {:.3}); starting {:.3} N*m (f {:.3}, eta {:.3}); holding {} ; {:.0} full steps for the stroke, peak {:.0} steps/s, worm acceleration {:.0} rad/s^2\n",
                c.running.worm_torque_n_m,
                c.running.worm_speed_rad_s * 60.0 / std::f64::consts::TAU,
                c.running.sliding_speed_m_s,
                c.running.friction_coefficient,
                c.running.forward_efficiency,
                c.starting.worm_torque_n_m,
                c.starting.friction_coefficient,
                c.starting.forward_efficiency,
                if c.holding.self_locking {
                    "self-locked, no motor torque".to_string()
                } else {
                    format!("{:.3} N*m (the set does not self-lock)", c.holding.worm_torque_n_m)
                },
                st.steps_for_stroke,
                st.step_rate_peak_hz,
                st.worm_acceleration_rad_s2,
            ));
        }
    }
    for p in &s.parts {
        match &p.smallest_adequate {
            Some(name) => t.push_str(&format!(
                "{}: smallest adequate catalog part: {name} (from {}; figures: {}{})\n",
                p.role.key(),
                p.catalog,
                p.source.as_deref().unwrap_or("-"),
                if p.assumed.is_empty() {
                    String::new()
                } else {
                    format!("; assumed: {}", p.assumed.join(", "))
                }
            )),
            None => {
                t.push_str(&format!(
                    "{}: no catalog part is adequate ({}):\n",
                    p.role.key(),
                    p.catalog
                ));
                for tr in &p.trials {
                    t.push_str(&format!("  {}: {}\n", tr.name, tr.shortfalls.join("; ")));
                }
            }
        }
    }
    t
}
