//! The human body of the walking model: a Hanavan-type segment table scaled to the design's body mass and
//! stature, reduced to the segments the sagittal model moves (brief section 7).
//!
//! Shapes (uniform density within a segment, each segment's mass from the table): thigh, shank, foot,
//! upper arm and forearm are frusta of circular section (proximal and distal radii from the table); the
//! two torso parts are elliptical cylinders whose smaller semi-axis is the sagittal depth; the head is an
//! ellipsoid (vertical semi-axis half its length); a hand is a sphere. Head, trunk and arms (hanging
//! straight down from the top of the upper torso) form one rigid upper body whose bottom is the hip joint.
//! Masses scale by one factor to the body mass, lengths by stature / table stature; inertias follow.

use crate::core::units::{INCH_M, LBF_N, STANDARD_GRAVITY_M_PER_S2};
use serde::Serialize;

/// The embedded table: Hanavan-type segments of a 50th percentile male (73.5 kg, 1.755 m).
pub const HANAVAN_CSV: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/data/hanavan_50th_percentile_male.csv"
));
/// Stature of the person the table describes, m.
pub const TABLE_STATURE_M: f64 = 1.755;
/// Heel contact point behind the ankle at the table's stature, m (brief section 7, modelling notes).
pub const HEEL_BEHIND_ANKLE_M: f64 = 0.045;
/// Metatarsal heads ahead of the ankle at the table's stature, m (brief section 7, modelling notes).
pub const METATARSALS_AHEAD_OF_ANKLE_M: f64 = 0.155;
/// Stature range over which geometric scaling of an adult table is accepted, m.
pub const STATURE_RANGE_M: (f64, f64) = (1.3, 2.2);
/// Body-mass index range over which mass scaling of the table is accepted, kg/m^2.
pub const BODY_MASS_INDEX_RANGE: (f64, f64) = (15.0, 40.0);

/// One row of the segment table, in SI units.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableRow {
    /// Segment name as in the table.
    pub segment: String,
    /// First cross-section half-axis (proximal radius for frusta), m.
    pub radius_a_m: f64,
    /// Second cross-section half-axis (distal radius for frusta), m.
    pub radius_b_m: f64,
    /// Segment length, m.
    pub length_m: f64,
    /// Segment mass, kg (the table's weight / standard gravity).
    pub mass_kg: f64,
}

/// Why a body could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BodyError {
    /// The table text is malformed or lacks a segment.
    #[error("segment table: {0}")]
    Table(String),
    /// Stature or mass outside what the table can be scaled to.
    #[error("{field}: {reason}")]
    Scaling {
        /// The design field.
        field: &'static str,
        /// Why.
        reason: String,
    },
}

/// Reads the segment table (inches, pounds-force) into SI rows.
pub fn parse_table(text: &str) -> Result<Vec<TableRow>, BodyError> {
    let mut rows = Vec::new();
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    for (i, record) in reader.records().enumerate() {
        let record = record.map_err(|e| BodyError::Table(e.to_string()))?;
        let number = |j: usize| -> Result<f64, BodyError> {
            let cell = record.get(j).unwrap_or("");
            cell.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v > 0.0)
                .ok_or_else(|| {
                    BodyError::Table(format!(
                        "row {}: column {} is not a positive number: \"{cell}\"",
                        i + 1,
                        j + 1
                    ))
                })
        };
        rows.push(TableRow {
            segment: record.get(0).unwrap_or("").to_string(),
            radius_a_m: number(1)? * INCH_M,
            radius_b_m: number(2)? * INCH_M,
            length_m: number(3)? * INCH_M,
            mass_kg: number(4)? * LBF_N / STANDARD_GRAVITY_M_PER_S2,
        });
    }
    Ok(rows)
}

/// A limb segment: mass, length, centre of mass and inertia.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Segment {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Length from proximal to distal joint, m.
    pub length_m: f64,
    /// Centre of mass from the proximal end along the segment, m.
    pub com_from_proximal_m: f64,
    /// Moment of inertia about the centre of mass, sagittal (medio-lateral) axis, kg*m^2.
    pub inertia_kg_m2: f64,
}

/// The foot: a frustum along the foot axis, heel end behind the ankle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Foot {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Length heel to toe, m.
    pub length_m: f64,
    /// Centre of mass ahead of the ankle along the foot axis, m.
    pub com_ahead_of_ankle_m: f64,
    /// Centre of mass below the ankle, perpendicular to the foot axis, m.
    pub com_below_ankle_m: f64,
    /// Moment of inertia about the centre of mass, kg*m^2.
    pub inertia_kg_m2: f64,
    /// Heel contact point behind the ankle, m.
    pub heel_behind_ankle_m: f64,
    /// Metatarsal heads ahead of the ankle, m.
    pub metatarsals_ahead_of_ankle_m: f64,
}

/// Head, trunk and arms as one rigid upright body standing on the hip joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct UpperBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Centre of mass above the hip joint, m.
    pub com_above_hip_m: f64,
    /// Moment of inertia about the centre of mass, kg*m^2.
    pub inertia_kg_m2: f64,
}

/// The scaled body.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Body {
    /// Body mass, kg.
    pub mass_kg: f64,
    /// Stature, m.
    pub stature_m: f64,
    /// Factor applied to every table mass.
    pub mass_scale: f64,
    /// Factor applied to every table length (stature / table stature).
    pub length_scale: f64,
    /// Head, trunk and arms.
    pub upper_body: UpperBody,
    /// One thigh.
    pub thigh: Segment,
    /// One shank.
    pub shank: Segment,
    /// One foot.
    pub foot: Foot,
    /// Ankle joint above the sole line, m: stature minus head, torso, thigh and shank lengths.
    pub ankle_height_m: f64,
}

impl Body {
    /// Hip joint to sole with the leg straight, m.
    pub fn leg_length_m(&self) -> f64 {
        self.thigh.length_m + self.shank.length_m + self.ankle_height_m
    }
}

/// Centre of mass from the first end and inertia about the centre of mass (transverse axis) of a solid
/// frustum of circular section, radius `r0` at z = 0 to `r1` at z = `length`, of mass `mass`.
///
/// ```text
/// lambda(z) = rho(z)^2,  z_c = int z lambda / int lambda,
/// I = m * int lambda (rho^2/4 + (z - z_c)^2) dz / int lambda dz      (thin discs, Steiner)
/// ```
/// The integrands are polynomials of degree at most 4 in z, so 5-point Gauss-Legendre is exact.
pub fn frustum(r0: f64, r1: f64, length: f64, mass: f64) -> (f64, f64) {
    const NODES: [f64; 5] = [
        -0.906_179_845_938_664,
        -0.538_469_310_105_683,
        0.0,
        0.538_469_310_105_683,
        0.906_179_845_938_664,
    ];
    const WEIGHTS: [f64; 5] = [
        0.236_926_885_056_189,
        0.478_628_670_499_366,
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
    ];
    let at = |x: f64| {
        let z = 0.5 * (x + 1.0) * length;
        let rho = r0 + (r1 - r0) * z / length;
        (z, rho)
    };
    let (mut m0, mut m1) = (0.0, 0.0);
    for (x, w) in NODES.iter().zip(WEIGHTS) {
        let (z, rho) = at(*x);
        m0 += w * rho * rho;
        m1 += w * rho * rho * z;
    }
    let zc = m1 / m0;
    let mut i = 0.0;
    for (x, w) in NODES.iter().zip(WEIGHTS) {
        let (z, rho) = at(*x);
        i += w * rho * rho * (rho * rho / 4.0 + (z - zc) * (z - zc));
    }
    (zc, mass * i / m0)
}

/// Builds the body of `mass_kg` and `stature_m` from the table rows.
pub fn build_body(rows: &[TableRow], mass_kg: f64, stature_m: f64) -> Result<Body, BodyError> {
    if !(STATURE_RANGE_M.0..=STATURE_RANGE_M.1).contains(&stature_m) {
        return Err(BodyError::Scaling {
            field: "dynamics.body.stature",
            reason: format!(
                "{stature_m} m is outside {} to {} m, where the adult segment table scales geometrically",
                STATURE_RANGE_M.0, STATURE_RANGE_M.1
            ),
        });
    }
    let bmi = mass_kg / (stature_m * stature_m);
    if !(BODY_MASS_INDEX_RANGE.0..=BODY_MASS_INDEX_RANGE.1).contains(&bmi) {
        return Err(BodyError::Scaling {
            field: "dynamics.body.mass",
            reason: format!(
                "{mass_kg} kg at {stature_m} m is a body-mass index of {bmi:.1} kg/m^2, outside {} to {}, where the table's mass distribution holds",
                BODY_MASS_INDEX_RANGE.0, BODY_MASS_INDEX_RANGE.1
            ),
        });
    }
    let row = |name: &str| {
        rows.iter()
            .find(|r| r.segment == name)
            .ok_or_else(|| BodyError::Table(format!("no segment \"{name}\"")))
    };
    let (head, upper_torso, lower_torso) = (row("head")?, row("upper_torso")?, row("lower_torso")?);
    let (hand, upper_arm, forearm) = (row("hand")?, row("upper_arm")?, row("forearm")?);
    let (upper_leg, lower_leg, foot) = (row("upper_leg")?, row("lower_leg")?, row("foot")?);
    let paired = [hand, upper_arm, forearm, upper_leg, lower_leg, foot];
    let table_mass = head.mass_kg
        + upper_torso.mass_kg
        + lower_torso.mass_kg
        + 2.0 * paired.iter().map(|r| r.mass_kg).sum::<f64>();
    let ms = mass_kg / table_mass;
    let ls = stature_m / TABLE_STATURE_M;
    let m = |r: &TableRow| r.mass_kg * ms;
    let len = |r: &TableRow| r.length_m * ls;
    let limb = |r: &TableRow| {
        let (zc, inertia) = frustum(r.radius_a_m * ls, r.radius_b_m * ls, len(r), m(r));
        Segment {
            mass_kg: m(r),
            length_m: len(r),
            com_from_proximal_m: zc,
            inertia_kg_m2: inertia,
        }
    };

    // Upper body: (mass, CoM height above the hip, own inertia) of each part.
    let depth = |r: &TableRow| r.radius_a_m.min(r.radius_b_m) * ls;
    let y_lower = len(lower_torso);
    let y_shoulder = y_lower + len(upper_torso);
    let cylinder = |r: &TableRow, bottom: f64| {
        let (b, l) = (depth(r), len(r));
        (m(r), bottom + l / 2.0, m(r) * (b * b / 4.0 + l * l / 12.0))
    };
    let head_c = len(head) / 2.0;
    let (arm, fore) = (limb(upper_arm), limb(forearm));
    let hand_r = hand.radius_a_m * ls;
    let y_wrist = y_shoulder - arm.length_m - fore.length_m;
    let parts = [
        cylinder(lower_torso, 0.0),
        cylinder(upper_torso, y_lower),
        (
            m(head),
            y_shoulder + head_c,
            m(head) * (depth(head).powi(2) + head_c * head_c) / 5.0,
        ),
        (
            2.0 * arm.mass_kg,
            y_shoulder - arm.com_from_proximal_m,
            2.0 * arm.inertia_kg_m2,
        ),
        (
            2.0 * fore.mass_kg,
            y_shoulder - arm.length_m - fore.com_from_proximal_m,
            2.0 * fore.inertia_kg_m2,
        ),
        (
            2.0 * m(hand),
            y_wrist - hand_r,
            2.0 * 0.4 * m(hand) * hand_r * hand_r,
        ),
    ];
    let mu: f64 = parts.iter().map(|p| p.0).sum();
    let yu = parts.iter().map(|p| p.0 * p.1).sum::<f64>() / mu;
    let iu = parts
        .iter()
        .map(|p| p.2 + p.0 * (p.1 - yu) * (p.1 - yu))
        .sum();

    let thigh = limb(upper_leg);
    let shank = limb(lower_leg);
    let ankle_height_m =
        stature_m - (len(head) + len(upper_torso) + y_lower + thigh.length_m + shank.length_m);
    if ankle_height_m <= 0.0 {
        return Err(BodyError::Table(format!(
            "head, torso and leg lengths add up to more than the stature ({stature_m} m): no room for the ankle"
        )));
    }
    let f = limb(foot);
    let heel = HEEL_BEHIND_ANKLE_M * ls;
    let heel_radius = foot.radius_a_m * ls;
    let foot = Foot {
        mass_kg: f.mass_kg,
        length_m: f.length_m,
        com_ahead_of_ankle_m: f.com_from_proximal_m - heel,
        com_below_ankle_m: ankle_height_m - heel_radius,
        inertia_kg_m2: f.inertia_kg_m2,
        heel_behind_ankle_m: heel,
        metatarsals_ahead_of_ankle_m: METATARSALS_AHEAD_OF_ANKLE_M * ls,
    };
    Ok(Body {
        mass_kg,
        stature_m,
        mass_scale: ms,
        length_scale: ls,
        upper_body: UpperBody {
            mass_kg: mu,
            com_above_hip_m: yu,
            inertia_kg_m2: iu,
        },
        thigh,
        shank,
        foot,
        ankle_height_m,
    })
}

/// The body of the embedded table at `mass_kg` and `stature_m`.
pub fn hanavan_body(mass_kg: f64, stature_m: f64) -> Result<Body, BodyError> {
    build_body(&parse_table(HANAVAN_CSV)?, mass_kg, stature_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cylinder (r0 = r1): CoM at the middle, I = m (r^2/4 + L^2/12).
    #[test]
    fn frustum_of_equal_radii_is_a_cylinder() {
        let (zc, i) = frustum(0.05, 0.05, 0.4, 3.0);
        assert!((zc - 0.2).abs() < 1e-15);
        assert!((i - 3.0 * (0.05f64.powi(2) / 4.0 + 0.16 / 12.0)).abs() < 1e-15);
    }

    /// A cone (r1 = 0): CoM at L/4 from the base, I = 3/80 m (4 r^2 + L^2) about the CoM.
    #[test]
    fn frustum_to_a_point_is_a_cone() {
        let (r, l, m) = (0.05, 0.4, 2.0);
        let (zc, i) = frustum(r, 0.0, l, m);
        assert!((zc - l / 4.0).abs() < 1e-14);
        assert!((i - 3.0 / 80.0 * m * (4.0 * r * r + l * l)).abs() < 1e-14);
    }

    #[test]
    fn scaled_body_has_the_design_mass_and_stature() {
        let b = hanavan_body(73.5, 1.755).unwrap();
        let total =
            b.upper_body.mass_kg + 2.0 * (b.thigh.mass_kg + b.shank.mass_kg + b.foot.mass_kg);
        assert!((total - 73.5).abs() < 1e-12);
        // The table adds up to 159.16 lbf = 72.19 kg: the masses are scaled up by 1.8 %.
        assert!((b.mass_scale - 73.5 / (159.16 * LBF_N / STANDARD_GRAVITY_M_PER_S2)).abs() < 1e-9);
        // 12.5 + 7.9 + 15.6 + 15.1 + 15.1 in = 66.2 in; the ankle is the rest of 1.755 m.
        assert!((b.ankle_height_m - (1.755 - 66.2 * INCH_M)).abs() < 1e-12);
        let tall = hanavan_body(73.5, 1.9).unwrap();
        assert!((tall.thigh.length_m / b.thigh.length_m - 1.9 / 1.755).abs() < 1e-12);
    }

    #[test]
    fn statures_and_masses_the_table_cannot_scale_are_refused() {
        assert!(matches!(
            hanavan_body(73.5, 0.9),
            Err(BodyError::Scaling {
                field: "dynamics.body.stature",
                ..
            })
        ));
        assert!(matches!(
            hanavan_body(300.0, 1.755),
            Err(BodyError::Scaling {
                field: "dynamics.body.mass",
                ..
            })
        ));
    }
}
