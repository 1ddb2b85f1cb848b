//! OpenSim Storage files (`.mot` motion, `.sto` storage): read as gait data, and written.
//!
//! The format (OpenSim documentation, "Storage (.sto) Files" and "Motion (.mot) Files"): a header of
//! lines, the first the data's name, then `key=value` lines (`version=1`, `nRows=`, `nColumns=` counting
//! the time column, `inDegrees=yes|no`; older files `datarows N`, `datacolumns N`), ended by a line
//! `endheader`; then one line of column labels and `nRows` lines of numbers, tab-separated (any
//! whitespace is read), `time` first. OpenSim takes a file without `inDegrees` to be in radians.
//!
//! As gait data ([`GaitTable::from_storage_str`]) a file must hold one stride, its first row at a heel
//! strike and its last at the next one (the closed sampling of the CSV tables). The hip, knee and ankle
//! angles are read from the columns of OpenSim's usual names ([`JOINT_COLUMNS`]: `hip_flexion_r`,
//! `knee_angle_r`, `ankle_angle_r`) into `hip_deg`, `knee_deg` and `ankle_deg` (degrees), and each row's
//! place in the stride is cycle_percent = 100 (time - time_0) / (time_last - time_0). Unequal time steps
//! (a `.sto` may have them) are resampled linearly onto as many equal steps, so that the table is what
//! the Fourier fits expect: equal steps from 0 % to 100 % of a stride (equal steps are kept as they are:
//! the interpolation weights are then 0, or a rounding of the times away from it).

use super::data::GaitTable;
use super::error::GaitError;
use super::sampling::CYCLE_COLUMN;
use crate::core::units::decimal::fixed;

/// (OpenSim column, gait table column, joint): the columns read as gait data.
pub const JOINT_COLUMNS: [(&str, &str, &str); 3] = [
    ("hip_flexion_r", "hip_deg", "hip"),
    ("knee_angle_r", "knee_deg", "knee"),
    ("ankle_angle_r", "ankle_deg", "ankle"),
];

/// Decimals of the numbers gaitcam writes: 1 us of time, 1e-6 deg, 1e-6 N*m.
pub const STORAGE_DECIMALS: u32 = 6;

/// A Storage file's content.
#[derive(Debug, Clone, PartialEq)]
pub struct Storage {
    /// The name on the first header line.
    pub name: String,
    /// `inDegrees`: `Some(true)` for yes, `Some(false)` for no, `None` when the header does not say.
    pub in_degrees: Option<bool>,
    /// Column labels, `time` first.
    pub labels: Vec<String>,
    /// The rows, as many numbers as labels each.
    pub rows: Vec<Vec<f64>>,
}

fn bad(line: usize, reason: impl Into<String>) -> GaitError {
    GaitError::Storage {
        line,
        reason: reason.into(),
    }
}

impl Storage {
    /// Parses Storage text (module docs); errors name the line.
    pub fn parse(text: &str) -> Result<Self, GaitError> {
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim()));
        let mut name = String::new();
        let (mut rows_declared, mut columns_declared, mut in_degrees) = (None, None, None);
        let mut ended = false;
        for (n, line) in lines.by_ref() {
            if line == "endheader" {
                ended = true;
                break;
            }
            let (key, value) = match line.split_once('=') {
                Some((k, v)) => (k.trim(), v.trim()),
                None => match line.split_once(char::is_whitespace) {
                    Some((k, v)) if k == "datarows" || k == "datacolumns" => (k, v.trim()),
                    _ => {
                        if n == 1 {
                            name = line.to_string();
                        }
                        continue;
                    }
                },
            };
            let count = || {
                value
                    .parse::<usize>()
                    .map_err(|_| bad(n, format!("{key} must be a whole number, got {value:?}")))
            };
            match key {
                "nRows" | "datarows" => rows_declared = Some(count()?),
                "nColumns" | "datacolumns" => columns_declared = Some(count()?),
                "inDegrees" => {
                    in_degrees = Some(match value {
                        "yes" => true,
                        "no" => false,
                        other => {
                            return Err(bad(
                                n,
                                format!("inDegrees must be yes or no, got {other:?}"),
                            ))
                        }
                    })
                }
                _ => {}
            }
        }
        if !ended {
            return Err(bad(0, "no endheader line"));
        }
        let Some((label_line, labels)) = lines.find(|(_, l)| !l.is_empty()) else {
            return Err(bad(0, "no column labels after endheader"));
        };
        let labels: Vec<String> = labels.split_whitespace().map(str::to_string).collect();
        if labels.len() > super::data::MAX_COLUMNS {
            return Err(bad(
                label_line,
                format!(
                    "{} column labels; at most {} are read",
                    labels.len(),
                    super::data::MAX_COLUMNS
                ),
            ));
        }
        if labels.first().map(String::as_str) != Some("time") {
            return Err(bad(
                label_line,
                format!("the first column must be time, got {:?}", labels[0]),
            ));
        }
        if let Some(c) = columns_declared.filter(|&c| c != labels.len()) {
            return Err(bad(
                label_line,
                format!("nColumns={c} but {} column labels", labels.len()),
            ));
        }
        let mut rows = Vec::new();
        for (n, line) in lines.filter(|(_, l)| !l.is_empty()) {
            let row = line
                .split_whitespace()
                .map(|cell| match cell.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(bad(n, format!("{cell:?} is not a finite number"))),
                })
                .collect::<Result<Vec<f64>, _>>()?;
            if row.len() != labels.len() {
                return Err(bad(
                    n,
                    format!("{} numbers for {} columns", row.len(), labels.len()),
                ));
            }
            rows.push(row);
        }
        if let Some(r) = rows_declared.filter(|&r| r != rows.len()) {
            return Err(bad(0, format!("nRows={r} but {} data rows", rows.len())));
        }
        Ok(Storage {
            name,
            in_degrees,
            labels,
            rows,
        })
    }

    /// The Storage text: name, `version=1`, `nRows`, `nColumns`, `inDegrees` (when known), `endheader`,
    /// the labels and the rows, tab-separated, every number with [`STORAGE_DECIMALS`] decimals.
    pub fn text(&self) -> String {
        let mut out = format!(
            "{}\nversion=1\nnRows={}\nnColumns={}\n",
            self.name,
            self.rows.len(),
            self.labels.len()
        );
        if let Some(d) = self.in_degrees {
            out.push_str(if d {
                "inDegrees=yes\n"
            } else {
                "inDegrees=no\n"
            });
        }
        out.push_str("endheader\n");
        out.push_str(&self.labels.join("\t"));
        out.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row.iter().map(|&v| fixed(v, STORAGE_DECIMALS)).collect();
            out.push_str(&cells.join("\t"));
            out.push('\n');
        }
        out
    }

    /// The values of one column.
    pub fn column(&self, label: &str) -> Option<Vec<f64>> {
        let i = self.labels.iter().position(|l| l == label)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

impl GaitTable {
    /// Gait data from Storage text (module docs): `cycle_percent`, `hip_deg`, `knee_deg`, `ankle_deg`.
    pub fn from_storage_str(text: &str) -> Result<Self, GaitError> {
        let storage = Storage::parse(text)?;
        let time = storage.column("time").unwrap_or_default();
        let n = time.len();
        if n < 3 {
            return Err(bad(
                0,
                format!("{n} data rows: one stride needs at least 3"),
            ));
        }
        if let Some(i) = (1..n).find(|&i| time[i] <= time[i - 1]) {
            return Err(bad(
                0,
                format!(
                    "time must increase: row {} has {} after {}",
                    i + 1,
                    time[i],
                    time[i - 1]
                ),
            ));
        }
        let (t0, span) = (time[0], time[n - 1] - time[0]);
        let percent: Vec<f64> = time.iter().map(|t| 100.0 * (t - t0) / span).collect();
        let to_deg = if storage.in_degrees == Some(true) {
            1.0
        } else {
            180.0 / std::f64::consts::PI
        };
        let mut columns = vec![CYCLE_COLUMN.to_string()];
        let equal: Vec<f64> = (0..n).map(|i| 100.0 * i as f64 / (n - 1) as f64).collect();
        let mut data = vec![equal.clone()];
        for (opensim, column, joint) in JOINT_COLUMNS {
            let values = storage.column(opensim).ok_or_else(|| {
                bad(
                    0,
                    format!(
                        "no column {opensim:?} (the {joint} angle, OpenSim's name for it); columns: {}",
                        storage.labels.join(", ")
                    ),
                )
            })?;
            let degrees: Vec<f64> = values.iter().map(|v| v * to_deg).collect();
            let limit = super::data::ANGLE_CELL_MAX_DEG;
            if let Some(row) = degrees.iter().position(|d| d.abs() > limit) {
                return Err(bad(
                    0,
                    format!(
                        "data row {}, column {opensim}: {:.4e} deg is outside the plausible range -{limit} .. {limit} deg of a joint angle",
                        row + 1,
                        degrees[row]
                    ),
                ));
            }
            data.push(resample(&percent, &degrees, &equal));
            columns.push(column.to_string());
        }
        Ok(GaitTable::from_parts(columns, data))
    }
}

/// y at each of `at` by linear interpolation of (x, y), x increasing and covering `at`.
fn resample(x: &[f64], y: &[f64], at: &[f64]) -> Vec<f64> {
    let mut j = 0;
    at.iter()
        .map(|&a| {
            while j + 2 < x.len() && x[j + 1] <= a {
                j += 1;
            }
            let u = (a - x[j]) / (x[j + 1] - x[j]);
            y[j] + u * (y[j + 1] - y[j])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const HAND: &str = "walk\nversion=1\nnRows=3\nnColumns=4\ninDegrees=yes\nendheader\n\
        time\thip_flexion_r\tknee_angle_r\tankle_angle_r\n0.0\t20\t5\t1\n0.5\t-10\t60\t-15\n1.0\t20\t5\t1\n";

    #[test]
    fn a_storage_file_becomes_a_closed_gait_table() {
        let t = GaitTable::from_storage_str(HAND).unwrap();
        assert_eq!(
            t.columns(),
            ["cycle_percent", "hip_deg", "knee_deg", "ankle_deg"]
        );
        assert_eq!(t.column("cycle_percent").unwrap(), [0.0, 50.0, 100.0]);
        assert_eq!(t.joint("knee").unwrap(), [5.0, 60.0, 5.0]);
    }

    #[test]
    fn radians_uneven_times_and_missing_columns() {
        // No inDegrees: radians, as OpenSim assumes. Times 0, 0.25, 1: resampled onto 0, 50, 100 %.
        let text =
            "q\nnRows=3\nnColumns=4\nendheader\ntime hip_flexion_r knee_angle_r ankle_angle_r\n\
            0 0 0 0\n0.25 1 1 1\n1 4 4 4\n";
        let t = GaitTable::from_storage_str(text).unwrap();
        let hip = t.joint("hip").unwrap();
        // At 50 %: between 25 % (1 rad) and 100 % (4 rad): 1 + 3 * (25 / 75) = 2 rad.
        assert!((hip[1] - 2.0_f64.to_degrees()).abs() < 1e-9, "{hip:?}");
        let e = GaitTable::from_storage_str(&HAND.replace("knee_angle_r", "knee_r"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("\"knee_angle_r\"") && e.contains("knee angle"),
            "{e}"
        );
        let e = GaitTable::from_storage_str(&HAND.replace("nRows=3", "nRows=4")).unwrap_err();
        assert!(e.to_string().contains("nRows=4 but 3 data rows"), "{e}");
        let e = GaitTable::from_storage_str(&HAND.replace("endheader", "end")).unwrap_err();
        assert!(e.to_string().contains("endheader"), "{e}");
    }

    #[test]
    fn written_text_parses_back() {
        let s = Storage {
            name: "m".into(),
            in_degrees: Some(true),
            labels: vec!["time".into(), "a".into()],
            rows: vec![vec![0.0, -0.1 - 0.2], vec![1.0, 2.0]],
        };
        let text = s.text();
        assert!(text.contains("0.000000\t-0.300000\n"), "{text}");
        let back = Storage::parse(&text).unwrap();
        assert_eq!(back.labels, s.labels);
        assert_eq!(back.rows[0][1], -0.3);
    }
}
