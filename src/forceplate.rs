//! Force-plate processing (brief section 8): the 8-channel recording of the footplate standing on a force
//! plate (Z1..Z4 vertical, X12, X34, Y14, Y23 horizontal, volts), calibrated by a known weight, gives the
//! vertical and the friction force over time.
//!
//! ```text
//! c = W / mean(Z1 + Z2 + Z3 + Z4) of the calibration recording     (N/V)
//! F_vertical = c (Z1 + Z2 + Z3 + Z4),   F_friction = c sqrt((X12 + X34)^2 + (Y14 + Y23)^2)
//! ```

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

/// The calibration coefficient c = W / mean(Z1 + Z2 + Z3 + Z4), N/V.
pub fn calibration_n_per_v(calibration: &Recording, weight_n: f64) -> Result<f64, ForcePlateError> {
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
    Ok(weight_n / mean)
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
    /// Mean vertical force over the first tenth of the recording (the preload), N.
    pub preload_n: f64,
    /// Least vertical force, N.
    pub vertical_min_n: f64,
    /// Largest friction force, N.
    pub friction_max_n: f64,
    /// Whether the vertical force dropped below the preload (the release made clearance).
    pub dropped_below_preload: bool,
}
/// Processed forces for people: the calibration, the samples, the vertical force against its preload and
/// the largest friction force (`c`: N/V; `weight_n`: the calibration weight).
pub fn forces_text(c: f64, weight_n: f64, f: &Forces) -> String {
    format!(
        "calibration {:.3} N/V ({:.1} N on the plate); {} samples over {:.3} s\nvertical force: preload {:.1} N, least {:.1} N{}; friction force: largest {:.1} N",
        c,
        weight_n,
        f.times_s.len(),
        f.times_s.last().unwrap_or(&0.0) - f.times_s[0],
        f.preload_n,
        f.vertical_min_n,
        if f.dropped_below_preload { " (dropped below the preload: the release made clearance)" } else { " (never below the preload)" },
        f.friction_max_n
    )
}

/// Vertical and friction force of every sample.
pub fn process(rec: &Recording, coefficient_n_per_v: f64) -> Forces {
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
    let head = (vertical.len() / 10).max(1);
    let preload = vertical[..head].iter().sum::<f64>() / head as f64;
    let vmin = vertical.iter().copied().fold(f64::INFINITY, f64::min);
    Forces {
        coefficient_n_per_v: c,
        times_s: rec.times_s.clone(),
        preload_n: preload,
        vertical_min_n: vmin,
        friction_max_n: friction.iter().copied().fold(0.0, f64::max),
        dropped_below_preload: vmin < preload - 1e-9 * preload.abs().max(1.0),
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
pub fn chart(title: &str, f: &Forces) -> crate::plot::Chart {
    use crate::plot::{Chart, Series};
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
        let w = 130.0 * crate::units::LBF_N;
        let c = calibration_n_per_v(&parse_recording("cal", cal).unwrap(), w).unwrap();
        assert!((c - w / 2.0).abs() < 1e-9);
        let rec = "# a comment\nt_s,Z1,Z2,Z3,Z4,X12,X34,Y14,Y23,extra\n0,0.25,0.25,0.25,0.25,0.1,0.2,0.15,0.25,9\n0.01,0.1,0.1,0.1,0.1,0,0,0,0,9\n";
        let f = process(&parse_recording("rec", rec).unwrap(), c);
        assert!((f.vertical_n[0] - w / 2.0).abs() < 1e-9);
        assert!((f.friction_n[0] - c * 0.5).abs() < 1e-9);
        assert!((f.vertical_n[1] - 0.4 * c).abs() < 1e-9);
        assert!(f.dropped_below_preload);
        assert!(csv(&f).starts_with("t_s,vertical_n,friction_n\n0.0000,289.134,144.567\n"));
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
