//! Force-plate processing (brief section 8): the 8-channel recording of the footplate standing on a force
//! plate (Z1..Z4 vertical, X12, X34, Y14, Y23 horizontal, volts), calibrated by a known weight, gives the
//! vertical and the friction force over time.
//!
//! ```text
//! c = W / mean(Z1 + Z2 + Z3 + Z4) of the calibration recording     (N/V)
//! F_vertical = c (Z1 + Z2 + Z3 + Z4),   F_friction = c sqrt((X12 + X34)^2 + (Y14 + Y23)^2)
//! ```
//!
//! The release made clearance when the vertical force falls below a threshold under the preload P (the
//! mean over the first tenth of the samples): P - k sigma, sigma the standard deviation of those samples
//! (the recording's own noise) and k = [`CLEARANCE_NOISE_SIGMAS`], or P less a stated drop.

use serde::Serialize;

/// The channels, in the order a recording must name them (a `t_s` column first).
pub const CHANNELS: [&str; 8] = ["Z1", "Z2", "Z3", "Z4", "X12", "X34", "Y14", "Y23"];

/// Why a recording could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{what}: {reason}")]
pub struct ForcePlateError {
    /// Which file or value.
    pub what: String,
    /// Why.
    pub reason: String,
}

/// A recording: times and the eight channels per sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// Sample times, s.
    pub times_s: Vec<f64>,
    /// Channel voltages per sample, in [`CHANNELS`] order, V.
    pub volts: Vec<[f64; 8]>,
}

/// Reads a CSV recording: `#` comments, a header naming `t_s` and every channel (any order, other columns
/// ignored), finite numbers, times increasing.
pub fn parse_recording(what: &str, text: &str) -> Result<Recording, ForcePlateError> {
    let err = |reason: String| ForcePlateError {
        what: what.to_string(),
        reason,
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader.headers().map_err(|e| err(e.to_string()))?.clone();
    let col = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            err(format!(
                "no column \"{name}\" (columns: {})",
                header.iter().collect::<Vec<_>>().join(", ")
            ))
        })
    };
    let t_col = col("t_s")?;
    let cols: Vec<usize> = CHANNELS.iter().map(|c| col(c)).collect::<Result<_, _>>()?;
    let mut rec = Recording {
        times_s: Vec::new(),
        volts: Vec::new(),
    };
    for (i, row) in reader.records().enumerate() {
        let row = row.map_err(|e| err(e.to_string()))?;
        let num = |j: usize| -> Result<f64, ForcePlateError> {
            let cell = row.get(j).unwrap_or("");
            cell.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    err(format!(
                        "row {}: \"{}\" is not a finite number",
                        i + 1,
                        cell.chars().take(20).collect::<String>()
                    ))
                })
        };
        let t = num(t_col)?;
        if rec.times_s.last().is_some_and(|&p| t <= p) {
            return Err(err(format!("row {}: time {t} s does not increase", i + 1)));
        }
        let mut v = [0.0; 8];
        for (k, &c) in cols.iter().enumerate() {
            v[k] = num(c)?;
        }
        rec.times_s.push(t);
        rec.volts.push(v);
    }
    if rec.times_s.is_empty() {
        return Err(err("no samples".into()));
    }
    Ok(rec)
}

/// The calibration coefficient c = W / mean(Z1 + Z2 + Z3 + Z4), N/V. A weight pressing on the plate gives
/// a positive sum: a weight that is not positive, or a calibration recording whose vertical channels sum
/// to zero or less on average, is refused (a negative coefficient would turn every load upside down).
pub fn calibration_n_per_v(calibration: &Recording, weight_n: f64) -> Result<f64, ForcePlateError> {
    if !(weight_n > 0.0 && weight_n.is_finite()) {
        return Err(ForcePlateError {
            what: "calibration weight".into(),
            reason: format!("must be a force > 0 N, got {weight_n} N"),
        });
    }
    let mean = calibration
        .volts
        .iter()
        .map(|v| v[0] + v[1] + v[2] + v[3])
        .sum::<f64>()
        / calibration.volts.len() as f64;
    if mean == 0.0 || !mean.is_finite() {
        return Err(ForcePlateError {
            what: "calibration recording".into(),
            reason: "the vertical channels sum to zero on average: no load was recorded".into(),
        });
    }
    if mean < 0.0 {
        return Err(ForcePlateError {
            what: "calibration recording".into(),
            reason: format!(
                "the vertical channels Z1 + Z2 + Z3 + Z4 sum to {mean:.6} V on average, negative: a weight on the plate gives a positive sum, so the coefficient would be negative ({:.3} N/V); check the channels' sign and wiring",
                weight_n / mean
            ),
        });
    }
    Ok(weight_n / mean)
}

/// The default threshold's distance below the preload, in standard deviations of the preload window's
/// noise. The least of n samples of Gaussian noise lies about sqrt(2 ln n) sigma below its mean: 4.3 sigma
/// for 10 000 samples, 5.3 sigma for a million; at 6 sigma a flat recording of a million samples is
/// called a clearance with a chance of about 1e-3, while a release that lifts the foot drops the force by
/// hundreds of newtons, far more than 6 sigma of a force plate's noise.
pub const CLEARANCE_NOISE_SIGMAS: f64 = 6.0;

/// The share of the recording, from its start, that is the preload window (the footplate standing still
/// before the release).
pub const PRELOAD_WINDOW_FRACTION: f64 = 0.1;

/// How the clearance threshold is set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "from", rename_all = "kebab-case")]
pub enum ThresholdRule {
    /// [`CLEARANCE_NOISE_SIGMAS`] standard deviations of the preload window's noise below the preload.
    Noise,
    /// A stated drop below the preload, N (`forceplate --clearance-drop`).
    StatedDrop {
        /// The drop, N.
        drop_n: f64,
    },
}

/// The processed recording.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Forces {
    /// The calibration coefficient, N/V.
    pub coefficient_n_per_v: f64,
    /// Sample times, s.
    pub times_s: Vec<f64>,
    /// Vertical force, N.
    pub vertical_n: Vec<f64>,
    /// Friction (horizontal) force, N.
    pub friction_n: Vec<f64>,
    /// Samples of the preload window (the first [`PRELOAD_WINDOW_FRACTION`] of the recording, at least one).
    pub preload_samples: usize,
    /// Mean vertical force over the preload window (the preload), N.
    pub preload_n: f64,
    /// Sample standard deviation of the vertical force over the preload window (its noise), N; 0 when
    /// the window holds one sample.
    pub preload_noise_n: f64,
    /// How the threshold was set.
    pub threshold_rule: ThresholdRule,
    /// The clearance threshold: the vertical force must fall below it for the release to have made
    /// clearance, N.
    pub threshold_n: f64,
    /// Least vertical force, N.
    pub vertical_min_n: f64,
    /// When the vertical force first fell below the threshold, s (`None`: it never did).
    pub below_threshold_from_s: Option<f64>,
    /// Largest friction force, N.
    pub friction_max_n: f64,
}

impl Forces {
    /// Whether the vertical force fell below the threshold (the release made clearance).
    pub fn made_clearance(&self) -> bool {
        self.below_threshold_from_s.is_some()
    }
}

/// Processed forces for people: the calibration, the samples, the vertical force against its preload and
/// the threshold (and how it was set), the verdict and the largest friction force (`c`: N/V; `weight_n`:
/// the calibration weight).
pub fn forces_text(c: f64, weight_n: f64, f: &Forces) -> String {
    let rule = match f.threshold_rule {
        ThresholdRule::Noise => format!(
            "the preload less {CLEARANCE_NOISE_SIGMAS:.0} standard deviations of its noise, {CLEARANCE_NOISE_SIGMAS:.0} x {:.3} N{}",
            f.preload_noise_n,
            if f.preload_samples < 2 {
                " (one sample in the preload window: its noise is unknown, give --clearance-drop)"
            } else {
                ""
            }
        ),
        ThresholdRule::StatedDrop { drop_n } => {
            format!("the preload less the stated drop, {drop_n:.1} N (--clearance-drop)")
        }
    };
    let verdict = match f.below_threshold_from_s {
        Some(t) => format!("below the threshold from t = {t:.4} s: the release made clearance"),
        None => "never below the threshold: no clearance".to_string(),
    };
    format!(
        "calibration {:.3} N/V ({:.1} N on the plate); {} samples over {:.3} s\nvertical force: preload {:.1} N (mean of the first {} samples, noise {:.3} N standard deviation), least {:.1} N\nclearance threshold {:.1} N: {rule}\n{verdict}; friction force: largest {:.1} N",
        c,
        weight_n,
        f.times_s.len(),
        f.times_s.last().unwrap_or(&0.0) - f.times_s[0],
        f.preload_n,
        f.preload_samples,
        f.preload_noise_n,
        f.vertical_min_n,
        f.threshold_n,
        f.friction_max_n
    )
}

/// Vertical and friction force of every sample, and the clearance verdict: the release made clearance
/// when the vertical force falls below the threshold, the preload P (the mean over the preload window)
/// less k sigma (sigma the window's sample standard deviation, k = [`CLEARANCE_NOISE_SIGMAS`]) or less a
/// stated drop; never closer to P than [`crate::core::tolerance::RELATIVE`] |P|.
pub fn process(rec: &Recording, coefficient_n_per_v: f64, rule: ThresholdRule) -> Forces {
    let c = coefficient_n_per_v;
    let vertical: Vec<f64> = rec
        .volts
        .iter()
        .map(|v| c * (v[0] + v[1] + v[2] + v[3]))
        .collect();
    let friction: Vec<f64> = rec
        .volts
        .iter()
        .map(|v| c * (v[4] + v[5]).hypot(v[6] + v[7]))
        .collect();
    let head = ((PRELOAD_WINDOW_FRACTION * vertical.len() as f64) as usize).max(1);
    let window = &vertical[..head];
    let preload = window.iter().sum::<f64>() / head as f64;
    let noise = if head < 2 {
        0.0
    } else {
        (window.iter().map(|v| (v - preload).powi(2)).sum::<f64>() / (head - 1) as f64).sqrt()
    };
    let drop = match rule {
        ThresholdRule::Noise => CLEARANCE_NOISE_SIGMAS * noise,
        ThresholdRule::StatedDrop { drop_n } => drop_n,
    };
    let threshold = preload - drop.max(crate::core::tolerance::RELATIVE * preload.abs());
    let vmin = vertical.iter().copied().fold(f64::INFINITY, f64::min);
    let below = vertical
        .iter()
        .position(|&v| v < threshold)
        .map(|i| rec.times_s[i]);
    Forces {
        coefficient_n_per_v: c,
        times_s: rec.times_s.clone(),
        preload_samples: head,
        preload_n: preload,
        preload_noise_n: noise,
        threshold_rule: rule,
        threshold_n: threshold,
        vertical_min_n: vmin,
        below_threshold_from_s: below,
        friction_max_n: friction.iter().copied().fold(0.0, f64::max),
        vertical_n: vertical,
        friction_n: friction,
    }
}

/// The forces as CSV: `t_s,vertical_n,friction_n`, fixed precision.
pub fn csv(f: &Forces) -> String {
    let mut out = String::from("t_s,vertical_n,friction_n\n");
    for ((t, v), r) in f.times_s.iter().zip(&f.vertical_n).zip(&f.friction_n) {
        out.push_str(&format!("{t:.4},{v:.3},{r:.3}\n"));
    }
    out
}

/// The forces over time as a chart.
pub fn chart(title: &str, f: &Forces) -> crate::io::plot::Chart {
    use crate::io::plot::{Chart, Series};
    let pts = |y: &[f64]| f.times_s.iter().copied().zip(y.iter().copied()).collect();
    Chart {
        title: title.to_string(),
        x_label: "time (s)".into(),
        y_label: "force (N)".into(),
        series: vec![
            Series::line("vertical", pts(&f.vertical_n)),
            Series::line("friction", pts(&f.friction_n)),
            Series::dashed(
                "preload",
                vec![
                    (f.times_s[0], f.preload_n),
                    (*f.times_s.last().unwrap_or(&0.0), f.preload_n),
                ],
            ),
            Series::dashed(
                format!("clearance threshold {:.1} N", f.threshold_n),
                vec![
                    (f.times_s[0], f.threshold_n),
                    (*f.times_s.last().unwrap_or(&0.0), f.threshold_n),
                ],
            )
            .warning(),
        ],
        equal_aspect: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic recording with a known answer: 130 lbf (578.269 N) gives sum(Z) = 2 V, so c = 289.134 N/V; a
    /// recording with sum(Z) = 1 V and horizontal sums 0.3 V and 0.4 V gives 289.134 N vertical and
    /// c x 0.5 V friction.
    #[test]
    fn synthetic_recording_gives_its_known_forces() {
        let cal = "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n0,0.5,0.5,0.5,0.5,0,0,0,0\n0.1,0.4,0.6,0.5,0.5,0,0,0,0\n";
        let w = 130.0 * crate::core::units::LBF_N;
        let c = calibration_n_per_v(&parse_recording("cal", cal).unwrap(), w).unwrap();
        assert!((c - w / 2.0).abs() < 1e-9);
        let rec = "# a comment\nt_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23,extra\n0,0.25,0.25,0.25,0.25,0.1,0.2,0.15,0.25,9\n0.01,0.1,0.1,0.1,0.1,0,0,0,0,9\n";
        let f = process(
            &parse_recording("rec", rec).unwrap(),
            c,
            ThresholdRule::Noise,
        );
        assert!((f.vertical_n[0] - w / 2.0).abs() < 1e-9);
        assert!((f.friction_n[0] - c * 0.5).abs() < 1e-9);
        assert!((f.vertical_n[1] - 0.4 * c).abs() < 1e-9);
        assert!(f.made_clearance());
        assert!(csv(&f).starts_with("t_s,vertical_n,friction_n\n0.0000,289.134,144.567\n"));
    }

    /// A recording of `n` samples at 1 kHz whose four vertical channels each read `z(i)` V plus Gaussian
    /// noise of 1 mV standard deviation (seeded), horizontal channels zero.
    fn noisy(n: usize, z: impl Fn(usize) -> f64) -> Recording {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha12Rng::seed_from_u64(25);
        let mut gauss = || {
            // Box-Muller.
            let (u, v): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        Recording {
            times_s: (0..n).map(|i| i as f64 * 1e-3).collect(),
            volts: (0..n)
                .map(|i| {
                    let mut v = [0.0; 8];
                    for ch in v.iter_mut().take(4) {
                        *ch = z(i) + 1e-3 * gauss();
                    }
                    v
                })
                .collect(),
        }
    }

    /// 130 lbf on the plate reads 2 V: c = 289.134 N/V.
    fn c() -> f64 {
        130.0 * crate::core::units::LBF_N / 2.0
    }

    /// Issue 25 item 10: four channels at 1 V plus 1 mV of noise, about 1156.5 N +- a few N, never drop
    /// below the preload by more than the noise: no clearance. The threshold is 6 sigma below the preload,
    /// sigma = c x 2 mV (four channels' independent noise add as sqrt(4) x 1 mV) = 0.578 N by hand.
    #[test]
    fn a_flat_noisy_recording_made_no_clearance() {
        let rec = noisy(20_000, |_| 1.0);
        let f = process(&rec, c(), ThresholdRule::Noise);
        assert!(f.vertical_min_n < f.preload_n - 1.0, "the noise dips");
        assert!(!f.made_clearance(), "{}", forces_text(c(), 578.269, &f));
        let sigma = c() * 2e-3;
        assert!(
            (f.preload_noise_n / sigma - 1.0).abs() < 0.05,
            "{}",
            f.preload_noise_n
        );
        assert!((f.preload_n - 4.0 * c()).abs() < 0.1, "{}", f.preload_n);
        assert_eq!(f.preload_samples, 2000);
        assert_eq!(f.threshold_n, f.preload_n - 6.0 * f.preload_noise_n);
        let text = forces_text(c(), 578.269, &f);
        assert!(
            text.contains("never below the threshold: no clearance"),
            "{text}"
        );
        assert!(
            text.contains(&format!("clearance threshold {:.1} N", f.threshold_n)),
            "{text}"
        );
        assert!(
            text.contains("6 standard deviations of its noise"),
            "{text}"
        );
    }

    /// Issue 25 item 10: a sine of 14.3 N about 130 N (never below 115.7 N), ten periods long: the preload
    /// window holds one period, its noise is the sine's own (14.3 / sqrt 2 = 10.1 N), and the threshold
    /// (about 130 - 6 x 10.1 = 69 N) lies far below the sine: no clearance.
    #[test]
    fn a_sine_above_its_threshold_made_no_clearance() {
        let n = 10_000;
        let volts = |i: usize| {
            let f = 130.0 + 14.3 * (std::f64::consts::TAU * 10.0 * i as f64 / n as f64).sin();
            f / (4.0 * c())
        };
        let rec = Recording {
            times_s: (0..n).map(|i| i as f64 * 1e-3).collect(),
            volts: (0..n)
                .map(|i| [volts(i), volts(i), volts(i), volts(i), 0.0, 0.0, 0.0, 0.0])
                .collect(),
        };
        let f = process(&rec, c(), ThresholdRule::Noise);
        assert!(
            f.vertical_min_n > 115.69 && f.vertical_min_n < 115.71,
            "{}",
            f.vertical_min_n
        );
        assert!((f.preload_n - 130.0).abs() < 0.01, "{}", f.preload_n);
        assert!(
            (f.preload_noise_n - 14.3 / 2f64.sqrt()).abs() < 0.01,
            "{}",
            f.preload_noise_n
        );
        assert!(!f.made_clearance(), "{}", forces_text(c(), 578.269, &f));
        // A stated drop of 10 N: the sine's dips of 14.3 N below its mean are a clearance.
        let stated = process(&rec, c(), ThresholdRule::StatedDrop { drop_n: 10.0 });
        assert_eq!(stated.threshold_n, stated.preload_n - 10.0);
        assert!(stated.made_clearance());
        assert!(forces_text(c(), 578.269, &stated).contains("the stated drop, 10.0 N"));
    }

    /// A release that lifts the plate (the noisy 1156 N preload down to 289 N from sample 12 000) made
    /// clearance, from the first sample below the threshold.
    #[test]
    fn a_noisy_recording_that_drops_made_clearance_when_it_drops() {
        let rec = noisy(20_000, |i| if i < 12_000 { 1.0 } else { 0.25 });
        let f = process(&rec, c(), ThresholdRule::Noise);
        assert!(f.made_clearance());
        assert_eq!(f.below_threshold_from_s, Some(12.0));
        assert!(forces_text(c(), 578.269, &f)
            .contains("from t = 12.0000 s: the release made clearance"));
    }

    /// Issue 25 items 10 and 12: a calibration whose vertical channels sum negative, or a weight that is
    /// not positive, is refused.
    #[test]
    fn a_negative_or_zero_calibration_is_refused() {
        let neg = parse_recording(
            "cal",
            "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n0,-0.5,-0.5,-0.5,-0.5,0,0,0,0\n",
        )
        .unwrap();
        let e = calibration_n_per_v(&neg, 578.269).unwrap_err().to_string();
        assert!(e.contains("-2.000000 V") && e.contains("negative"), "{e}");
        let pos = parse_recording(
            "cal",
            "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n0,0.5,0.5,0.5,0.5,0,0,0,0\n",
        )
        .unwrap();
        for w in [0.0, -578.269, f64::NAN] {
            let e = calibration_n_per_v(&pos, w).unwrap_err().to_string();
            assert!(
                e.contains("calibration weight") && e.contains("> 0 N"),
                "{e}"
            );
        }
    }

    #[test]
    fn malformed_recordings_name_what_is_wrong() {
        let e = parse_recording("rec.csv", "t_s,Z1\n0,1\n").unwrap_err();
        assert!(e.to_string().contains("no column \"Z2\""), "{e}");
        let e = parse_recording(
            "rec.csv",
            "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n0,1,1,1,1,0,0,0,x\n",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("row 1") && e.to_string().contains("\"x\""),
            "{e}"
        );
        let e = parse_recording(
            "rec.csv",
            "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n1,1,1,1,1,0,0,0,0\n0.5,1,1,1,1,0,0,0,0\n",
        )
        .unwrap_err();
        assert!(e.to_string().contains("does not increase"), "{e}");
        let zero = parse_recording(
            "cal",
            "t_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23\n0,0,0,0,0,0,0,0,0\n",
        )
        .unwrap();
        assert!(calibration_n_per_v(&zero, 500.0).is_err());
    }
}
