//! A cam profile as a smooth periodic function r2(psi) of the cam-frame angle, from a synthesized cam or
//! a CSV table, with trigonometric (Fourier) interpolation between the samples.
//!
//! **Convention.** psi is the angle of the roller in the cam's frame measured from the heel-strike mark:
//! psi = 0 where the roller sits at heel strike (t = 0) of the design the cam was made for, and
//! psi = 2 pi t for that design's own guide. gaitcam's cam tables (`cam_points_<leg>.csv`, written by
//! `cam::points_csv`) give the cam angle phi = theta2 + 2 pi t instead (brief section 3: the pitch
//! curve is the polar curve (r2(phi), phi) for a guide through the cam centre), so reading a table takes
//! psi = phi - theta2 with theta2 the guide direction of the design the cam was made for. r2 is the
//! follower position along that guide (the roller centre's distance from the cam centre when the guide
//! passes through it).
//!
//! **Interpolation.** N samples y_k at psi_k = psi_0 + 2 pi k / N (one revolution, no repeated end) have
//! the discrete Fourier coefficients c_j = (1/N) sum_k y_k e^{-2 pi i j k / N} (rustfft). The trigonometric
//! interpolant, with x = psi - psi_0,
//!
//! ```text
//!     r2(psi) = a_0 + sum_{j=1}^{M} (a_j cos(j x) + b_j sin(j x)),   a_j = 2 Re c_j, b_j = -2 Im c_j,
//! ```
//!
//! M = floor(N / 2), with the Nyquist term of even N halved (a_{N/2} = Re c_{N/2}, b_{N/2} = 0), passes
//! through every sample and is the unique such trigonometric polynomial of degree below N/2 (plus the
//! real Nyquist cosine): spectrally accurate for a smooth cam (Trefethen, *Spectral Methods in MATLAB*,
//! ch. 3). A closed table whose last sample repeats the first (t = 0 and t = 1) has its repeat dropped.

use std::f64::consts::{PI, TAU};

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use crate::core::tolerance;
use crate::core::units::{to_si, Dimension};

/// Why samples cannot make a cam profile (bad input).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// Fewer than three samples per revolution.
    #[error("a cam profile needs at least 3 samples per revolution, got {samples}")]
    TooFewSamples {
        /// Samples given (after dropping a repeated end).
        samples: usize,
    },
    /// Angle and radius lists of different lengths.
    #[error("{angles} cam angles but {radii} radii")]
    LengthMismatch {
        /// Number of angles.
        angles: usize,
        /// Number of radii.
        radii: usize,
    },
    /// A NaN or infinite value.
    #[error("sample {index}: {what} is not a finite number ({value})")]
    NonFinite {
        /// Index of the sample (0-based).
        index: usize,
        /// "cam angle" or "r2".
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// r2 at or below zero: the roller would pass the cam centre.
    #[error("sample {index}: r2 = {r2_m} m must be > 0")]
    NonPositiveRadius {
        /// Index of the sample (0-based).
        index: usize,
        /// The value, in metres.
        r2_m: f64,
    },
    /// The cam angles do not grow from sample to sample.
    #[error("sample {index}: cam angles must increase from sample to sample")]
    NotIncreasing {
        /// Index of the sample (0-based).
        index: usize,
    },
    /// The cam angles are not a uniform grid over one revolution.
    #[error(
        "sample {index}: cam angle {found_deg:.6} deg is not on the uniform grid of {samples} samples per \
         revolution (expected {expected_deg:.6} deg, tolerance {tolerance_deg:.1e} deg); the samples must \
         cover one revolution at equal steps"
    )]
    NotUniform {
        /// Index of the sample (0-based).
        index: usize,
        /// Samples per revolution.
        samples: usize,
        /// The grid angle expected, psi in degrees.
        expected_deg: f64,
        /// The angle found, psi in degrees.
        found_deg: f64,
        /// `tolerance::CAM_ANGLE_GRID_RAD` in degrees.
        tolerance_deg: f64,
    },
    /// The table closes the revolution (last angle = first + 360 deg) but r2 differs there.
    #[error(
        "the last sample repeats the first cam angle (+360 deg) but r2 differs by {difference_m:.3e} m \
         (more than {tolerance_m:.0e} m): the cam is not closed"
    )]
    OpenEnd {
        /// |r2_last - r2_first|, in metres.
        difference_m: f64,
        /// `tolerance::PROFILE_MATCH_M`.
        tolerance_m: f64,
    },
    /// The CSV could not be read.
    #[error("cam table: {0}")]
    Csv(String),
    /// A required CSV column is missing.
    #[error("cam table: no {wanted} column (found: {found})")]
    MissingColumn {
        /// What was looked for.
        wanted: &'static str,
        /// The header as read.
        found: String,
    },
    /// A CSV field that is not a number.
    #[error("cam table, line {line}, column {column}: \"{text}\" is not a number")]
    BadNumber {
        /// Line in the file (1 is the header).
        line: usize,
        /// Column name.
        column: String,
        /// The field.
        text: String,
    },
    /// A CSV field that is a number, but NaN, infinite or outside the plausible range of its column.
    #[error("cam table, line {line}, column {column}: \"{text}\" is not {allowed}")]
    CellOutOfRange {
        /// Line in the file (1 is the header).
        line: usize,
        /// Column name.
        column: String,
        /// The field.
        text: String,
        /// What the column holds.
        allowed: &'static str,
    },
}

/// The plausible cam angles of a cam table, in degrees: one revolution from any start within a turn.
pub const CAM_TABLE_ANGLE_MAX_DEG: f64 = 720.0;
/// The plausible radii r2 of a cam table, in metres (the largest link of an orthosis, `design::ranges`).
pub const CAM_TABLE_RADIUS_MAX_M: f64 = 2.0;

/// A cam profile r2(psi): the samples over one revolution and their trigonometric interpolant.
#[derive(Debug, Clone, PartialEq)]
pub struct CamProfile {
    /// psi of the first sample, in radians.
    start_rad: f64,
    /// r2 at psi_0 + 2 pi k / N, in metres.
    samples_m: Vec<f64>,
    /// Cosine coefficients a_0..a_M, in metres.
    cos_m: Vec<f64>,
    /// Sine coefficients b_0..b_M (b_0 = 0), in metres.
    sin_m: Vec<f64>,
    /// For more than [`EXACT_JET_MAX_SAMPLES`] samples: the interpolant on a finer grid, read in O(1).
    table: Option<JetTable>,
}

/// Up to this many samples per revolution, [`CamProfile::jet`] sums the series (O(N) a call: a
/// study that evaluates the profile at every sample is O(N^2), 17 million terms at this size). Above
/// it, the series is evaluated once on a grid [`JET_TABLE_REFINEMENT`] times finer by inverse FFT
/// (O(N log N)) and read between grid points by quintic Hermite interpolation (O(1) a call), so that
/// a study over N samples is linear in N.
pub const EXACT_JET_MAX_SAMPLES: usize = 4096;

/// Grid refinement of the jet table: L = 8 N points per revolution. Quintic Hermite interpolation of
/// a harmonic of order j on a grid of step h errs by about (j h)^6 / 46080 of its amplitude in value
/// (O(h^6)), (j h)^5 / 1920 in slope; at the highest harmonic N / 2, j h = pi / 8 and the value error
/// is below 1e-7 of that harmonic's amplitude, which for a cam made by synthesis is itself far below
/// a micrometre (the test `large_profiles_read_the_table_to_1e_12_m` measures it).
pub const JET_TABLE_REFINEMENT: usize = 8;

/// The interpolant r2 and its first two derivatives on the grid x_k = 2 pi k / L.
#[derive(Debug, Clone, PartialEq)]
struct JetTable {
    /// [r2, r2', r2''] at x_k, in m, m/rad, m/rad^2.
    nodes: Vec<[f64; 3]>,
    /// Grid step 2 pi / L, in radians.
    step_rad: f64,
}

impl JetTable {
    /// The series a_j, b_j evaluated on L = refinement x N points by three inverse FFTs:
    /// p(x) = Re sum_j d_j e^{i j x} with d_j = a_j - i b_j, p' from i j d_j, p'' from -j^2 d_j.
    fn new(cos_m: &[f64], sin_m: &[f64], n: usize) -> Self {
        let l = JET_TABLE_REFINEMENT * n;
        let ifft = FftPlanner::new().plan_fft_inverse(l);
        let mut columns = [(); 3].map(|_| vec![Complex::new(0.0, 0.0); l]);
        for (j, (&a, &b)) in cos_m.iter().zip(sin_m).enumerate() {
            let d = Complex::new(a, -b);
            let jf = j as f64;
            columns[0][j] = d;
            columns[1][j] = d * Complex::new(0.0, jf);
            columns[2][j] = d * -(jf * jf);
        }
        for c in &mut columns {
            ifft.process(c);
        }
        let nodes = (0..l)
            .map(|k| [columns[0][k].re, columns[1][k].re, columns[2][k].re])
            .collect();
        JetTable {
            nodes,
            step_rad: TAU / l as f64,
        }
    }

    /// [p, p', p''] at x in [0, 2 pi): the quintic Hermite interpolant of the two neighbouring nodes'
    /// values, slopes and curvatures, and its derivatives.
    fn jet(&self, x: f64) -> [f64; 3] {
        let l = self.nodes.len();
        let u = x / self.step_rad;
        let k = (u.floor() as usize).min(l - 1);
        let t = (u - k as f64).clamp(0.0, 1.0);
        let (f0, f1) = (self.nodes[k], self.nodes[(k + 1) % l]);
        let h = self.step_rad;
        // Basis: value, slope (x h), curvature (x h^2) at each end, and their t-derivatives.
        let (t2, t3) = (t * t, t * t * t);
        let (t4, t5) = (t3 * t, t3 * t2);
        let b = [
            1.0 - 10.0 * t3 + 15.0 * t4 - 6.0 * t5,
            t - 6.0 * t3 + 8.0 * t4 - 3.0 * t5,
            0.5 * (t2 - 3.0 * t3 + 3.0 * t4 - t5),
            10.0 * t3 - 15.0 * t4 + 6.0 * t5,
            -4.0 * t3 + 7.0 * t4 - 3.0 * t5,
            0.5 * (t3 - 2.0 * t4 + t5),
        ];
        let db = [
            -30.0 * t2 + 60.0 * t3 - 30.0 * t4,
            1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t4,
            0.5 * (2.0 * t - 9.0 * t2 + 12.0 * t3 - 5.0 * t4),
            30.0 * t2 - 60.0 * t3 + 30.0 * t4,
            -12.0 * t2 + 28.0 * t3 - 15.0 * t4,
            0.5 * (3.0 * t2 - 8.0 * t3 + 5.0 * t4),
        ];
        let ddb = [
            -60.0 * t + 180.0 * t2 - 120.0 * t3,
            -36.0 * t + 96.0 * t2 - 60.0 * t3,
            0.5 * (2.0 - 18.0 * t + 36.0 * t2 - 20.0 * t3),
            60.0 * t - 180.0 * t2 + 120.0 * t3,
            -24.0 * t + 84.0 * t2 - 60.0 * t3,
            0.5 * (6.0 * t - 24.0 * t2 + 20.0 * t3),
        ];
        let w = [
            f0[0],
            h * f0[1],
            h * h * f0[2],
            f1[0],
            h * f1[1],
            h * h * f1[2],
        ];
        let dot = |basis: &[f64; 6]| basis.iter().zip(&w).map(|(b, w)| b * w).sum::<f64>();
        [dot(&b), dot(&db) / h, dot(&ddb) / (h * h)]
    }
}

impl CamProfile {
    /// A profile from N samples at psi_0 + 2 pi k / N, k = 0..N-1 (one revolution, no repeated end).
    pub fn from_uniform(start_rad: f64, samples_m: Vec<f64>) -> Result<Self, ProfileError> {
        if !start_rad.is_finite() {
            return Err(ProfileError::NonFinite {
                index: 0,
                what: "cam angle",
                value: start_rad,
            });
        }
        check_radii(&samples_m)?;
        let n = samples_m.len();
        if n < 3 {
            return Err(ProfileError::TooFewSamples { samples: n });
        }
        let mut buffer: Vec<Complex<f64>> =
            samples_m.iter().map(|&y| Complex::new(y, 0.0)).collect();
        FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
        let scale = 1.0 / n as f64;
        let m = n / 2;
        let mut cos_m = Vec::with_capacity(m + 1);
        let mut sin_m = Vec::with_capacity(m + 1);
        for (j, c) in buffer.iter().take(m + 1).enumerate() {
            let c = *c * scale;
            // The mean and the Nyquist term of even N appear once in the real form, all others twice.
            let w = if j == 0 || 2 * j == n { 1.0 } else { 2.0 };
            cos_m.push(w * c.re);
            sin_m.push(if j == 0 || 2 * j == n { 0.0 } else { -w * c.im });
        }
        let table = (n > EXACT_JET_MAX_SAMPLES).then(|| JetTable::new(&cos_m, &sin_m, n));
        Ok(CamProfile {
            start_rad,
            samples_m,
            cos_m,
            sin_m,
            table,
        })
    }

    /// A profile from samples (psi_k, r2_k) that cover one revolution at equal steps, psi increasing.
    ///
    /// When the last angle is the first plus 2 pi (a closed table, t = 0 and t = 1), the repeat is dropped
    /// (its r2 must equal the first within `tolerance::PROFILE_MATCH_M`). Every angle must lie within
    /// `tolerance::CAM_ANGLE_GRID_RAD` of psi_0 + 2 pi k / N and is then taken at that grid point.
    pub fn from_samples(psi_rad: &[f64], r2_m: &[f64]) -> Result<Self, ProfileError> {
        if psi_rad.len() != r2_m.len() {
            return Err(ProfileError::LengthMismatch {
                angles: psi_rad.len(),
                radii: r2_m.len(),
            });
        }
        for (index, &value) in psi_rad.iter().enumerate() {
            if !value.is_finite() {
                return Err(ProfileError::NonFinite {
                    index,
                    what: "cam angle",
                    value,
                });
            }
        }
        check_radii(r2_m)?;
        if let Some(index) = (1..psi_rad.len()).find(|&i| psi_rad[i] <= psi_rad[i - 1]) {
            return Err(ProfileError::NotIncreasing { index });
        }
        let mut n = psi_rad.len();
        if n >= 2 && (psi_rad[n - 1] - psi_rad[0] - TAU).abs() <= tolerance::CAM_ANGLE_GRID_RAD {
            let difference_m = (r2_m[n - 1] - r2_m[0]).abs();
            if difference_m > tolerance::PROFILE_MATCH_M {
                return Err(ProfileError::OpenEnd {
                    difference_m,
                    tolerance_m: tolerance::PROFILE_MATCH_M,
                });
            }
            n -= 1;
        }
        if n < 3 {
            return Err(ProfileError::TooFewSamples { samples: n });
        }
        let step = TAU / n as f64;
        for (index, &psi) in psi_rad.iter().take(n).enumerate() {
            let expected = psi_rad[0] + step * index as f64;
            if (psi - expected).abs() > tolerance::CAM_ANGLE_GRID_RAD {
                return Err(ProfileError::NotUniform {
                    index,
                    samples: n,
                    expected_deg: expected.to_degrees(),
                    found_deg: psi.to_degrees(),
                    tolerance_deg: tolerance::CAM_ANGLE_GRID_RAD.to_degrees(),
                });
            }
        }
        Self::from_uniform(psi_rad[0], r2_m[..n].to_vec())
    }

    /// A profile from a CSV table with a cam angle column `cam_angle_deg` (or `cam_angle_rad`) and a
    /// radius column `r2_m`, `r2_mm` or `r2_in` (units may also be written `r2 (mm)` or `r2 [mm]`; other
    /// columns are ignored, `#` starts a comment line). The cam angle is phi = theta2 + 2 pi t as gaitcam
    /// writes it; `theta2_design_rad` is the guide direction of the design the cam was made for, so that
    /// psi = phi - theta2. Angles that jump back by more than 180 deg are unwrapped.
    pub fn from_csv(text: &str, theta2_design_rad: f64) -> Result<Self, ProfileError> {
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(text.as_bytes());
        let header: Vec<String> = reader
            .headers()
            .map_err(|e| ProfileError::Csv(e.to_string()))?
            .iter()
            .map(normalize_header)
            .collect();
        let find = |names: &[(&'static str, &'static str)]| {
            names.iter().find_map(|&(name, unit)| {
                header
                    .iter()
                    .position(|h| h == name)
                    .map(|i| (i, unit, name))
            })
        };
        let found = header.join(", ");
        let (angle_col, angle_unit, angle_name) =
            find(&[("cam_angle_deg", "deg"), ("cam_angle_rad", "rad")]).ok_or_else(|| {
                ProfileError::MissingColumn {
                    wanted: "cam_angle_deg",
                    found: found.clone(),
                }
            })?;
        let (r2_col, r2_unit, r2_name) = find(&[("r2_m", "m"), ("r2_mm", "mm"), ("r2_in", "in")])
            .ok_or(ProfileError::MissingColumn {
            wanted: "r2_m, r2_mm or r2_in",
            found,
        })?;
        let mut psi = Vec::new();
        let mut r2 = Vec::new();
        let mut turns = 0.0;
        for record in reader.records() {
            let record = record.map_err(|e| ProfileError::Csv(e.to_string()))?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let number = |col: usize, name: &str| {
                let text = record.get(col).unwrap_or("");
                text.parse::<f64>().map_err(|_| ProfileError::BadNumber {
                    line,
                    column: name.to_string(),
                    text: text.to_string(),
                })
            };
            // Every cell finite and plausible, named by line and column (1e300 and NaN were read).
            let within = |col: usize, name: &str, si: f64, ok: bool, allowed: &'static str| {
                if si.is_finite() && ok {
                    return Ok(si);
                }
                Err(ProfileError::CellOutOfRange {
                    line,
                    column: name.to_string(),
                    text: crate::core::units::excerpt(record.get(col).unwrap_or("")),
                    allowed: if si.is_finite() {
                        allowed
                    } else {
                        "a finite number"
                    },
                })
            };
            let angle = to_si(number(angle_col, angle_name)?, angle_unit, Dimension::Angle)
                .unwrap_or(f64::NAN);
            let angle = within(
                angle_col,
                angle_name,
                angle,
                angle.abs() <= CAM_TABLE_ANGLE_MAX_DEG.to_radians(),
                "a cam angle within -720 deg .. 720 deg",
            )?;
            let radius =
                to_si(number(r2_col, r2_name)?, r2_unit, Dimension::Length).unwrap_or(f64::NAN);
            let radius = within(
                r2_col,
                r2_name,
                radius,
                radius <= CAM_TABLE_RADIUS_MAX_M,
                "a radius r2 of at most 2 m",
            )?;
            let mut p = angle - theta2_design_rad + turns;
            if let Some(&prev) = psi.last() {
                if p < prev - PI {
                    turns += TAU;
                    p += TAU;
                }
            }
            psi.push(p);
            r2.push(radius);
        }
        Self::from_samples(&psi, &r2)
    }

    /// The table `cam_angle_deg,r2_m` of the samples (phi = theta2 + psi), readable by `from_csv`.
    pub fn to_csv(&self, theta2_design_rad: f64) -> String {
        let mut out = String::from("cam_angle_deg,r2_m\n");
        for (k, r2) in self.samples_m.iter().enumerate() {
            let phi = theta2_design_rad + self.sample_angle_rad(k);
            out.push_str(&format!("{},{}\n", phi.to_degrees(), r2));
        }
        out
    }

    /// Samples per revolution N.
    pub fn len(&self) -> usize {
        self.samples_m.len()
    }

    /// Always false: a profile has at least three samples.
    pub fn is_empty(&self) -> bool {
        self.samples_m.is_empty()
    }

    /// The samples r2_k, in metres.
    pub fn samples_m(&self) -> &[f64] {
        &self.samples_m
    }

    /// psi_k = psi_0 + 2 pi k / N, in radians.
    pub fn sample_angle_rad(&self, k: usize) -> f64 {
        self.start_rad + TAU * k as f64 / self.len() as f64
    }

    /// r2(psi), in metres.
    pub fn r2_m(&self, psi_rad: f64) -> f64 {
        self.jet(psi_rad)[0]
    }

    /// [r2, dr2/dpsi, d2r2/dpsi2] at psi, in m, m/rad, m/rad^2 (derivatives of the interpolant).
    /// Exact sum of the series up to [`EXACT_JET_MAX_SAMPLES`] samples, the jet table above.
    pub fn jet(&self, psi_rad: f64) -> [f64; 3] {
        let x = (psi_rad - self.start_rad).rem_euclid(TAU);
        if let Some(table) = &self.table {
            return table.jet(x);
        }
        self.series_jet(x)
    }

    /// The series summed at x = psi - psi_0 in [0, 2 pi).
    fn series_jet(&self, x: f64) -> [f64; 3] {
        let (s1, c1) = x.sin_cos();
        let (mut s, mut c) = (0.0, 1.0);
        let mut out = [self.cos_m[0], 0.0, 0.0];
        for j in 1..self.cos_m.len() {
            // cos(j x), sin(j x) by the angle-addition recurrence.
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
            let (a, b) = (self.cos_m[j], self.sin_m[j]);
            let jf = j as f64;
            out[0] += a * c + b * s;
            out[1] += jf * (b * c - a * s);
            out[2] -= jf * jf * (a * c + b * s);
        }
        out
    }
}

/// Every r2 finite and positive.
fn check_radii(r2_m: &[f64]) -> Result<(), ProfileError> {
    for (index, &r2) in r2_m.iter().enumerate() {
        if !r2.is_finite() {
            return Err(ProfileError::NonFinite {
                index,
                what: "r2",
                value: r2,
            });
        }
        if r2 <= 0.0 {
            return Err(ProfileError::NonPositiveRadius { index, r2_m: r2 });
        }
    }
    Ok(())
}

/// "R2 (mm)", "r2 [mm]", "r2_mm" -> "r2_mm".
fn normalize_header(h: &str) -> String {
    let mut out = String::new();
    for ch in h.trim().to_ascii_lowercase().chars() {
        match ch {
            '(' | '[' => {
                if !out.ends_with('_') {
                    out.push('_');
                }
            }
            ')' | ']' => {}
            ' ' => {
                if !out.ends_with('_') {
                    out.push('_');
                }
            }
            c => out.push(c),
        }
    }
    out.trim_end_matches('_').to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A band-limited test cam: r2 = 0.05 + 0.01 cos x - 0.004 sin 2x + 0.002 cos 5x + 0.001 sin 7x m.
    fn band_limited(x: f64) -> [f64; 3] {
        let terms = [
            (0, 0.05, 0.0),
            (1, 0.01, 0.0),
            (2, 0.0, -0.004),
            (5, 0.002, 0.0),
            (7, 0.0, 0.001),
        ];
        let mut out = [0.0; 3];
        for (j, a, b) in terms {
            let jf = f64::from(j);
            let (s, c) = (jf * x).sin_cos();
            out[0] += a * c + b * s;
            out[1] += jf * (b * c - a * s);
            out[2] -= jf * jf * (a * c + b * s);
        }
        out
    }

    fn sampled(n: usize, start: f64) -> CamProfile {
        let ys = (0..n)
            .map(|k| band_limited(start + TAU * k as f64 / n as f64)[0])
            .collect();
        CamProfile::from_uniform(start, ys).unwrap()
    }

    #[test]
    fn exact_at_the_samples() {
        // Arbitrary (not band-limited) positive data, odd and even N.
        for n in [7usize, 8, 100, 101] {
            let ys: Vec<f64> = (0..n)
                .map(|k| 0.04 + 0.01 * ((k * k) as f64 * 0.37).sin())
                .collect();
            let p = CamProfile::from_uniform(0.3, ys.clone()).unwrap();
            for (k, y) in ys.iter().enumerate() {
                let v = p.r2_m(p.sample_angle_rad(k));
                assert!((v - y).abs() < 1e-15, "n {n}, k {k}: {v} vs {y}");
                // A whole turn later too (the profile is periodic).
                assert!((p.r2_m(p.sample_angle_rad(k) + TAU) - y).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn band_limited_function_interpolated_to_1e_12() {
        // Degree 7 < N/2 for N = 16 (even) and 15 (odd): the interpolant is the function itself.
        for n in [15usize, 16, 64] {
            let p = sampled(n, -1.2);
            for i in 0..997 {
                let x = -3.0 + 9.0 * i as f64 / 997.0;
                let (got, want) = (p.jet(x), band_limited(x));
                assert!(
                    (got[0] - want[0]).abs() < 1e-12,
                    "n {n}, x {x}: {got:?} vs {want:?}"
                );
                assert!((got[1] - want[1]).abs() < 1e-12, "d1, n {n}, x {x}");
                assert!((got[2] - want[2]).abs() < 1e-11, "d2, n {n}, x {x}");
            }
        }
    }

    #[test]
    fn closed_table_drops_the_repeat_and_csv_round_trips() {
        let n = 20;
        let theta2 = -PI / 2.0;
        let psi: Vec<f64> = (0..=n).map(|k| TAU * k as f64 / n as f64).collect();
        let r2: Vec<f64> = psi.iter().map(|&x| band_limited(x)[0]).collect();
        let p = CamProfile::from_samples(&psi, &r2).unwrap();
        assert_eq!(p.len(), n);
        let q = CamProfile::from_csv(&p.to_csv(theta2), theta2).unwrap();
        assert_eq!(q.len(), n);
        for x in [0.0, 0.1, 2.0, 5.5] {
            assert!((p.r2_m(x) - q.r2_m(x)).abs() < 1e-15);
        }
        // Units in the header, millimetres, extra columns, angles wrapped to (-180, 180].
        let mut text = String::from("stride_fraction, Cam angle (deg), R2 [mm]\n");
        for k in 0..n {
            let phi = (theta2 + p.sample_angle_rad(k)).to_degrees();
            let phi = if phi > 180.0 { phi - 360.0 } else { phi };
            text.push_str(&format!(
                "{},{},{}\n",
                k as f64 / n as f64,
                phi,
                1e3 * p.samples_m()[k]
            ));
        }
        let w = CamProfile::from_csv(&text, theta2).unwrap();
        for x in [0.0, 1.0, 4.0] {
            assert!((p.r2_m(x) - w.r2_m(x)).abs() < 1e-14, "{x}");
        }
    }

    #[test]
    fn bad_tables_are_reported() {
        let open = [0.0, 1.0, 2.0, TAU];
        let e = CamProfile::from_samples(&open, &[0.05, 0.05, 0.05, 0.06]).unwrap_err();
        assert!(matches!(e, ProfileError::OpenEnd { .. }), "{e}");
        let e = CamProfile::from_samples(&[0.0, 1.0, 2.5, 4.0], &[0.05; 4]).unwrap_err();
        assert!(
            matches!(e, ProfileError::NotUniform { index: 1, .. }),
            "{e}"
        );
        let e = CamProfile::from_samples(&[0.0, 2.0, 1.0], &[0.05; 3]).unwrap_err();
        assert_eq!(e, ProfileError::NotIncreasing { index: 2 });
        let e = CamProfile::from_uniform(0.0, vec![0.05, -0.01, 0.05]).unwrap_err();
        assert!(matches!(
            e,
            ProfileError::NonPositiveRadius { index: 1, .. }
        ));
        let e = CamProfile::from_csv("angle,r2_m\n0,0.05\n", 0.0).unwrap_err();
        assert!(e.to_string().contains("no cam_angle_deg column"), "{e}");
        let e = CamProfile::from_csv("cam_angle_deg,r2_m\n0,abc\n", 0.0).unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }

    #[test]
    fn large_profiles_read_the_table_to_1e_12_m() {
        // A cam-like profile (mean 70 mm, a few harmonics of millimetres, a small high-order ripple)
        // just above the exact-sum limit, odd and even N: table against the series summed directly.
        for n in [EXACT_JET_MAX_SAMPLES + 1, 2 * EXACT_JET_MAX_SAMPLES] {
            let f = |x: f64| {
                0.07 + 0.008 * x.sin()
                    + 0.003 * (2.0 * x + 0.4).cos()
                    + 0.0005 * (7.0 * x).sin()
                    + 1e-6 * (300.0 * x).cos()
            };
            let ys = (0..n).map(|k| f(0.2 + TAU * k as f64 / n as f64)).collect();
            let p = CamProfile::from_uniform(0.2, ys).unwrap();
            assert!(p.table.is_some());
            let mut worst = [0.0f64; 3];
            for i in 0..4001 {
                let psi = -1.0 + 8.0 * i as f64 / 4001.0;
                let x = (psi - 0.2).rem_euclid(TAU);
                let (fast, exact) = (p.jet(psi), p.series_jet(x));
                for d in 0..3 {
                    worst[d] = worst[d].max((fast[d] - exact[d]).abs());
                }
            }
            assert!(worst[0] < 1e-12, "n {n}: value error {worst:?}");
            assert!(worst[1] < 1e-10, "n {n}: slope error {worst:?}");
            assert!(worst[2] < 1e-7, "n {n}: curvature error {worst:?}");
            // At the samples the table reproduces the data.
            for k in (0..n).step_by(97) {
                assert!((p.r2_m(p.sample_angle_rad(k)) - p.samples_m()[k]).abs() < 1e-12);
            }
        }
    }
}
