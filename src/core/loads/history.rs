//! The load history of one stride (the joint moment, the follower force) and its reading from a CSV
//! table.

use serde::Serialize;

use crate::core::legs::{Joint, Leg, LegMap};
use crate::core::tolerance;

/// Bad load data (a field out of range, a malformed hip-moment CSV).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// A field is missing, not finite or out of range.
    #[error("{field}: {message}")]
    Input {
        /// Field path, e.g. `hip_load.samples[3].stride_fraction`.
        field: String,
        /// What is wrong, with the value found.
        message: String,
    },
    /// A hip-moment CSV is malformed.
    #[error("hip-moment CSV, line {line}: {message}")]
    MomentCsv {
        /// 1-based line number (1 = header).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A hip-moment CSV whose rows each read, but whose curve as a whole is not one (no line to blame:
    /// never "line 0").
    #[error("hip-moment CSV: {message}")]
    MomentCurve {
        /// What is wrong with the curve.
        message: String,
    },
}

impl LoadError {
    /// An input error for `field`.
    pub fn input(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Input {
            field: field.into(),
            message: message.into(),
        }
    }
}

fn positive(field: &str, value: f64) -> Result<(), LoadError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(LoadError::input(
            field,
            format!("must be finite and > 0, got {value}"),
        ))
    }
}

fn finite(field: &str, value: f64) -> Result<(), LoadError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(LoadError::input(
            field,
            format!("must be finite, got {value}"),
        ))
    }
}

/// Where a load history's figures came from (reported beside every load-reading check).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum LoadSource {
    /// The design file's `[load-case]`: a peak hip moment applied at every phase.
    LoadCaseEnvelope,
    /// The design file's `[load-case]`: its peak knee moment (`knee-moment-peak`, the design's own
    /// figure: the study states none) applied at every phase of a knee cam.
    LoadCaseKneeEnvelope,
    /// The design file's `[load-case]` with a hip-moment curve read from this file.
    LoadCaseCurve {
        /// The CSV file, as the design names it.
        file: String,
    },
    /// The walking dynamics of the design's PGO: the engine's hip joint moment on one leg.
    Simulated {
        /// The PGO variant walked (`dynamics::settings::Variant::name`).
        variant: &'static str,
        /// The leg (serialised "right" or "left").
        leg: Leg,
        /// The joint whose moment it is (serialised "hip" or "knee"); left out of the JSON for the hip.
        #[serde(skip_serializing_if = "is_hip")]
        joint: Joint,
        /// Start of the simulated stride the samples come from, s.
        from_s: f64,
        /// End of that stride, s.
        to_s: f64,
    },
}

fn is_hip(joint: &Joint) -> bool {
    *joint == Joint::Hip
}

impl LoadSource {
    /// The joint whose moment the history holds: the hip, or the knee for a knee cam's.
    pub fn joint(&self) -> Joint {
        match self {
            LoadSource::Simulated { joint, .. } => *joint,
            LoadSource::LoadCaseKneeEnvelope => Joint::Knee,
            _ => Joint::Hip,
        }
    }

    /// True when the figures are the design file's load case.
    pub fn is_load_case(&self) -> bool {
        !matches!(self, LoadSource::Simulated { .. })
    }
}

impl std::fmt::Display for LoadSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LoadSource::LoadCaseEnvelope => {
                f.write_str("the design's load case (peak hip moment at every phase)")
            }
            LoadSource::LoadCaseKneeEnvelope => f.write_str(
                "the design's load case (its knee-moment-peak at every phase, an assumed figure: the study states no knee moment)",
            ),
            LoadSource::LoadCaseCurve { file } => {
                write!(f, "the design's load case (hip-moment curve {file})")
            }
            LoadSource::Simulated {
                variant,
                leg,
                joint,
                from_s,
                to_s,
            } => write!(
                f,
                "the walking dynamics of the {variant} PGO ({leg} {joint} joint moment, stride from {from_s:.3} s to {to_s:.3} s)",
                leg = leg.name(),
                joint = joint.name()
            ),
        }
    }
}

/// The loads of one stride: one vocabulary for every check and constraint that reads a load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadHistory {
    /// Where the figures came from.
    pub source: LoadSource,
    /// The moment at the cam's joint over the stride (a peak at every phase, or a curve): the hip's for
    /// the hip cam, the knee's (conjugate to knee flexion, the sense of its theta4) for a knee cam; its
    /// `source` names the joint.
    #[serde(rename = "hip_moment")]
    pub moment: JointMoment,
    /// Peak cam-follower contact force of a simulation of the whole mechanism, in N, when the source
    /// gives one (the study's 7245 N): checked beside the force the load path derives from the hip moment.
    pub follower_force_peak_n: Option<f64>,
    /// Peak power at the cam's joint (the hip's, or a knee cam's knee), in W, when the source gives one.
    #[serde(rename = "hip_power_peak_w")]
    pub power_peak_w: Option<f64>,
    /// Peak vertical ground force on one foot, in N.
    pub ground_force_peak_n: f64,
}

impl LoadHistory {
    /// Checks every figure; errors name the field.
    pub fn validate(&self) -> Result<(), LoadError> {
        self.moment.validate()?;
        if let Some(f) = self.follower_force_peak_n {
            positive("follower_force_simulated_n", f)?;
        }
        if let Some(p) = self.power_peak_w {
            positive("hip_power_peak_w", p)?;
        }
        finite("ground_force_peak_n", self.ground_force_peak_n)
    }
}

/// The loads of both legs: one history per leg, always both (serialised as a [`LegMap`], keyed by the
/// legs' names).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LegLoads(LegMap<LoadHistory>);

impl LegLoads {
    /// The loads of `first` and of the other leg: `histories[0]` is `first`'s, `histories[1]` the other's.
    pub fn of_first_and_other(first: Leg, histories: [LoadHistory; 2]) -> Self {
        let [a, b] = histories;
        LegLoads([(first, a), (first.other(), b)].into_iter().collect())
    }

    /// The loads of one leg.
    pub fn of(&self, leg: Leg) -> &LoadHistory {
        &self.0[leg]
    }

    /// Both legs' histories, in [`Leg::BOTH`] order.
    pub fn iter(&self) -> impl Iterator<Item = (Leg, &LoadHistory)> + '_ {
        self.0.iter()
    }

    /// Both legs' histories, in the order `order` ([`Leg::BY_NAME`]: the JSON's, and today's texts').
    pub fn iter_in(&self, order: [Leg; 2]) -> impl Iterator<Item = (Leg, &LoadHistory)> + '_ {
        self.0.iter_in(order)
    }
}

/// One sample of a joint-moment curve (a hip-moment curve of the hip cam, the knee's of a knee cam).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MomentSample {
    /// Stride fraction in [0, 1].
    pub stride_fraction: f64,
    /// The joint moment M (drive on leg, sense of theta4), in N*m.
    #[serde(rename = "hip_moment_n_m")]
    pub moment_n_m: f64,
}

/// A joint moment at one stride fraction ([`JointMoment::at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointMomentAt {
    /// An envelope's |M| = `peak_n_m` (sign unknown), N*m.
    Envelope {
        /// Peak joint moment, N*m.
        peak_n_m: f64,
    },
    /// A curve's M(t), N*m.
    Moment {
        /// The moment, N*m.
        moment_n_m: f64,
    },
}

/// The moment at a cam's joint over the stride (the hip's, or a knee cam's knee): a peak applied at every
/// phase, or a curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum JointMoment {
    /// |M| = `peak_n_m` at every phase (an envelope: signs and flanks unknown).
    Envelope {
        /// Peak joint moment, in N*m (> 0).
        peak_n_m: f64,
    },
    /// M(t) by periodic linear interpolation of the samples (stride fractions increasing in [0, 1]).
    Curve {
        /// The samples.
        samples: Vec<MomentSample>,
    },
}

impl JointMoment {
    /// Checks the load.
    pub fn validate(&self) -> Result<(), LoadError> {
        match self {
            Self::Envelope { peak_n_m } => positive("hip_load.peak_n_m", *peak_n_m),
            Self::Curve { samples } => {
                if samples.len() < 2 {
                    return Err(LoadError::input(
                        "hip_load.samples",
                        "needs at least 2 samples",
                    ));
                }
                for (i, s) in samples.iter().enumerate() {
                    finite(
                        &format!("hip_load.samples[{i}].hip_moment_n_m"),
                        s.moment_n_m,
                    )?;
                    let t = s.stride_fraction;
                    if !(0.0..=1.0).contains(&t) {
                        return Err(LoadError::input(
                            format!("hip_load.samples[{i}].stride_fraction"),
                            format!("must lie in [0, 1], got {t}"),
                        ));
                    }
                    if i > 0 && t <= samples[i - 1].stride_fraction {
                        return Err(LoadError::input(
                            format!("hip_load.samples[{i}].stride_fraction"),
                            format!(
                                "must increase, got {t} after {}",
                                samples[i - 1].stride_fraction
                            ),
                        ));
                    }
                }
                Ok(())
            }
        }
    }

    /// The same load `phase` later in the stride: M'(t) = M(t - phase) (an envelope is unchanged).
    /// A curve's samples move to (t + phase) mod 1 and are sorted; a sample landing on another's
    /// fraction (a curve closed at both 0 and 1) is dropped.
    pub fn shifted(&self, phase: f64) -> Self {
        match self {
            Self::Envelope { .. } => self.clone(),
            Self::Curve { samples } => {
                let mut moved: Vec<MomentSample> = samples
                    .iter()
                    .map(|s| MomentSample {
                        stride_fraction: (s.stride_fraction + phase).rem_euclid(1.0),
                        moment_n_m: s.moment_n_m,
                    })
                    .collect();
                moved.sort_by(|a, b| a.stride_fraction.total_cmp(&b.stride_fraction));
                moved.dedup_by(|b, a| {
                    b.stride_fraction - a.stride_fraction <= tolerance::STRIDE_FRACTION
                });
                Self::Curve { samples: moved }
            }
        }
    }

    /// The load at stride fraction t: the envelope's peak, or the curve's value there.
    pub fn at(&self, t: f64) -> JointMomentAt {
        match self {
            Self::Envelope { peak_n_m } => JointMomentAt::Envelope {
                peak_n_m: *peak_n_m,
            },
            Self::Curve { .. } => JointMomentAt::Moment {
                moment_n_m: self.moment_at_n_m(t),
            },
        }
    }

    /// True for an envelope.
    pub fn is_envelope(&self) -> bool {
        matches!(self, Self::Envelope { .. })
    }

    /// M at stride fraction t (periodic, period 1): the peak for an envelope, else linear interpolation
    /// between neighbouring samples, across the end of the stride between the last and the first.
    pub fn moment_at_n_m(&self, t: f64) -> f64 {
        match self {
            Self::Envelope { peak_n_m } => *peak_n_m,
            Self::Curve { samples } => {
                let t = t - t.floor();
                let n = samples.len();
                let (lo, hi) = match samples.iter().position(|s| s.stride_fraction > t) {
                    Some(0) | None => {
                        let last = samples[n - 1];
                        let first = samples[0];
                        let t0 = last.stride_fraction;
                        let t1 = first.stride_fraction + 1.0;
                        let tt = if t < first.stride_fraction {
                            t + 1.0
                        } else {
                            t
                        };
                        return lerp(tt, t0, last.moment_n_m, t1, first.moment_n_m);
                    }
                    Some(k) => (samples[k - 1], samples[k]),
                };
                lerp(
                    t,
                    lo.stride_fraction,
                    lo.moment_n_m,
                    hi.stride_fraction,
                    hi.moment_n_m,
                )
            }
        }
    }

    /// The largest |M|.
    pub fn peak_n_m(&self) -> f64 {
        match self {
            Self::Envelope { peak_n_m } => *peak_n_m,
            Self::Curve { samples } => samples
                .iter()
                .map(|s| s.moment_n_m.abs())
                .fold(0.0, f64::max),
        }
    }
}

fn lerp(t: f64, t0: f64, y0: f64, t1: f64, y1: f64) -> f64 {
    if t1 - t0 <= tolerance::STRIDE_FRACTION {
        return y0;
    }
    y0 + (y1 - y0) * (t - t0) / (t1 - t0)
}

/// The largest magnitude of a hip moment in a hip-moment curve, N*m: the largest torque a design file
/// may state (`design` ranges), a hundred times a walking adult's peak hip moment.
pub const HIP_MOMENT_CELL_MAX_N_M: f64 = 10_000.0;

/// Reads a hip-moment curve from CSV text: a header `stride_fraction,hip_moment_n_m`, then one row per
/// sample (stride fraction in [0, 1], increasing; moment in N*m, sense of theta4). Other columns are errors.
pub fn parse_hip_moment_csv(text: &str) -> Result<Vec<MomentSample>, LoadError> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| LoadError::MomentCsv {
            line: 1,
            message: e.to_string(),
        })?
        .clone();
    let expected = ["stride_fraction", "hip_moment_n_m"];
    if headers.len() != 2 || headers.iter().zip(expected).any(|(h, e)| h != e) {
        return Err(LoadError::MomentCsv {
            line: 1,
            message: format!(
                "header must be exactly \"stride_fraction,hip_moment_n_m\", got \"{}\"",
                headers.iter().collect::<Vec<_>>().join(",")
            ),
        });
    }
    let mut samples = Vec::new();
    for (i, record) in reader.records().enumerate() {
        let line = i + 2;
        let record = record.map_err(|e| LoadError::MomentCsv {
            line,
            message: e.to_string(),
        })?;
        let number = |k: usize| -> Result<f64, LoadError> {
            let text = record.get(k).unwrap_or("");
            text.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| LoadError::MomentCsv {
                    line,
                    message: format!("{}: expected a finite number, got \"{text}\"", expected[k]),
                })
        };
        let (stride_fraction, hip_moment_n_m) = (number(0)?, number(1)?);
        // A hip moment of 1e300 N*m was read (and ended in non-finite outputs).
        if hip_moment_n_m.abs() > HIP_MOMENT_CELL_MAX_N_M {
            return Err(LoadError::MomentCsv {
                line,
                message: format!(
                    "{}: {hip_moment_n_m:.4e} N*m is outside the plausible range -{HIP_MOMENT_CELL_MAX_N_M} .. {HIP_MOMENT_CELL_MAX_N_M} N*m",
                    expected[1]
                ),
            });
        }
        samples.push(MomentSample {
            stride_fraction,
            moment_n_m: hip_moment_n_m,
        });
    }
    JointMoment::Curve {
        samples: samples.clone(),
    }
    .validate()
    .map_err(|e| LoadError::MomentCurve {
        message: e.to_string(),
    })?;
    Ok(samples)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_interpolates_periodically() {
        let load = JointMoment::Curve {
            samples: vec![
                MomentSample {
                    stride_fraction: 0.1,
                    moment_n_m: 10.0,
                },
                MomentSample {
                    stride_fraction: 0.5,
                    moment_n_m: -30.0,
                },
                MomentSample {
                    stride_fraction: 0.9,
                    moment_n_m: 50.0,
                },
            ],
        };
        load.validate().unwrap();
        assert!((load.moment_at_n_m(0.3) + 10.0).abs() < 1e-12);
        // Across the end: 0.9 -> 50, 1.1 -> 10, so t = 0.0 (= 1.0) -> 30 and t = 0.95 -> 40.
        assert!((load.moment_at_n_m(0.0) - 30.0).abs() < 1e-12);
        assert!((load.moment_at_n_m(0.95) - 40.0).abs() < 1e-12);
        assert!((load.moment_at_n_m(1.0) - 30.0).abs() < 1e-12);
        assert_eq!(load.peak_n_m(), 50.0);
        assert!(!load.is_envelope());
    }

    /// M'(t) = M(t - phase) at every t, across the end of the stride; a curve closed at 0 and 1 keeps
    /// one sample there; an envelope is unchanged.
    #[test]
    fn a_shifted_curve_is_the_curve_later() {
        let load = JointMoment::Curve {
            samples: [(0.0, 4.0), (0.3, -2.0), (0.7, 6.0), (1.0, 4.0)]
                .map(|(t, m)| MomentSample {
                    stride_fraction: t,
                    moment_n_m: m,
                })
                .to_vec(),
        };
        let phase = 0.45;
        let later = load.shifted(phase);
        later.validate().unwrap();
        let JointMoment::Curve { samples } = &later else {
            panic!("a curve");
        };
        assert_eq!(samples.len(), 3);
        for i in 0..200 {
            let t = i as f64 / 200.0;
            let expected = load.moment_at_n_m(t - phase);
            assert!((later.moment_at_n_m(t) - expected).abs() < 1e-12, "t = {t}");
        }
        let envelope = JointMoment::Envelope { peak_n_m: 77.5 };
        assert_eq!(envelope.shifted(phase), envelope);
    }

    /// Issue 26: the simulated source's leg and joint are typed (`Leg`, `Joint`) and serialise as the
    /// strings they replace, the hip's joint left out; its text names them the same way.
    #[test]
    fn a_simulated_source_names_its_leg_and_joint_as_before() {
        let source = |joint| LoadSource::Simulated {
            variant: "foot-release",
            leg: Leg::Left,
            joint,
            from_s: 4.4,
            to_s: 5.5,
        };
        assert_eq!(
            serde_json::to_string(&source(Joint::Hip)).unwrap(),
            r#"{"kind":"simulated","variant":"foot-release","leg":"left","from_s":4.4,"to_s":5.5}"#
        );
        assert_eq!(
            serde_json::to_string(&source(Joint::Knee)).unwrap(),
            r#"{"kind":"simulated","variant":"foot-release","leg":"left","joint":"knee","from_s":4.4,"to_s":5.5}"#
        );
        assert_eq!(source(Joint::Knee).joint(), Joint::Knee);
        assert!(source(Joint::Knee)
            .to_string()
            .contains("(left knee joint moment, stride from 4.400 s to 5.500 s)"));
    }

    #[test]
    fn csv_reads_and_rejects() {
        let s =
            parse_hip_moment_csv("stride_fraction,hip_moment_n_m\n0,1.5\n0.5,-2\n1,1.5\n").unwrap();
        assert_eq!(s.len(), 3);
        assert_eq!(s[1].moment_n_m, -2.0);
        let e = parse_hip_moment_csv("t,moment\n0,1\n").unwrap_err();
        assert!(matches!(e, LoadError::MomentCsv { line: 1, .. }), "{e}");
        let e = parse_hip_moment_csv("stride_fraction,hip_moment_n_m\n0,1\n0.5,abc\n").unwrap_err();
        assert!(
            e.to_string().contains("line 3") && e.to_string().contains("abc"),
            "{e}"
        );
        let e = parse_hip_moment_csv("stride_fraction,hip_moment_n_m\n0.5,1\n0.2,1\n").unwrap_err();
        assert!(e.to_string().contains("must increase"), "{e}");
    }

    /// Issue 25 item 12: a curve whose rows each read but that is not a curve blamed "line 0".
    #[test]
    fn a_curve_error_names_no_line_zero() {
        let e = parse_hip_moment_csv("stride_fraction,hip_moment_n_m\n0.5,1\n0.2,1\n").unwrap_err();
        assert!(matches!(e, LoadError::MomentCurve { .. }), "{e}");
        assert!(!e.to_string().contains("line 0"), "{e}");
    }
}
