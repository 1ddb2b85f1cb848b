//! Gait data tables: joint angles sampled over one stride, read from CSV.
//!
//! Format: lines starting with `#` are comments, the first other line is the header (column names), every
//! further line is one sample with one number per column. Angles are in degrees, as tabulated in the
//! sources; the Fourier fit works in the data's units and later stages convert to radians.
//! [`GaitTable::winter`] is Winter's natural-cadence table (51 samples, 0 % to 100 % of a stride, the last
//! repeating the first), embedded in the library.

use std::path::Path;

use super::error::GaitError;

/// Winter (1991), *The Biomechanics and Motor Control of Human Gait*, Table 3.32(b): sagittal hip, knee and
/// ankle angles at natural cadence, degrees, 51 samples from 0 % to 100 % of a stride.
const WINTER_CSV: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/data/winter_natural_cadence_angles.csv"
));

/// The most columns a gait table may have: a gait table has a handful (cycle_percent, hip_deg, knee_deg,
/// ankle_deg, perhaps both legs and a few more joints); the bound keeps the work on a header small.
pub const MAX_COLUMNS: usize = 1000;

/// The largest magnitude of a joint angle in a gait table (a column whose name ends in `_deg`), in
/// degrees: one turn either way.
pub const ANGLE_CELL_MAX_DEG: f64 = 360.0;

/// The largest magnitude of any other cell (cycle_percent, a time, a column the design does not read).
pub const CELL_MAX_ABS: f64 = 1e6;

/// The largest magnitude a cell of `column` may have: [`ANGLE_CELL_MAX_DEG`] for an angle in degrees
/// (`*_deg`), else [`CELL_MAX_ABS`].
pub fn cell_limit(column: &str) -> f64 {
    if column.ends_with("_deg") {
        ANGLE_CELL_MAX_DEG
    } else {
        CELL_MAX_ABS
    }
}

/// A finite cell within its column's limit ([`cell_limit`]), or the error naming its line and column.
pub(super) fn check_cell(line: u64, column: &str, value: f64) -> Result<(), GaitError> {
    let limit = cell_limit(column);
    if value.abs() <= limit {
        return Ok(());
    }
    Err(GaitError::CellOutOfRange {
        line,
        column: column.to_string(),
        value,
        limit,
    })
}

/// A table of gait samples, stored column by column; every column has the same length.
#[derive(Debug, Clone, PartialEq)]
pub struct GaitTable {
    columns: Vec<String>,
    data: Vec<Vec<f64>>,
}

/// The column name for a joint: `"hip"` -> `"hip_deg"`, `"knee"` -> `"knee_deg"`, `"ankle"` ->
/// `"ankle_deg"`; any other name is taken as a column name as it is.
pub fn joint_column(name: &str) -> &str {
    match name {
        "hip" => "hip_deg",
        "knee" => "knee_deg",
        "ankle" => "ankle_deg",
        other => other,
    }
}

impl GaitTable {
    /// Parses CSV text (see the module docs for the format). Cells are trimmed; every cell must be a finite
    /// number, every row must have as many cells as the header, and there must be at least one row.
    pub fn from_csv_str(text: &str) -> Result<Self, GaitError> {
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .flexible(true)
            .has_headers(false)
            .from_reader(text.as_bytes());
        let mut records = reader.records();
        let header = match records.next() {
            Some(record) => record.map_err(csv_error)?,
            None => {
                return Err(GaitError::EmptyData {
                    what: "no header line".to_string(),
                })
            }
        };
        // A header of 100 001 columns took over 20 s (each name compared with every earlier one).
        if header.len() > MAX_COLUMNS {
            return Err(GaitError::TooManyColumns {
                columns: header.len(),
                limit: MAX_COLUMNS,
            });
        }
        let columns: Vec<String> = header.iter().map(str::to_string).collect();
        let mut seen = std::collections::HashSet::with_capacity(columns.len());
        for name in &columns {
            if !seen.insert(name.as_str()) {
                return Err(GaitError::DuplicateColumn { name: name.clone() });
            }
        }
        let mut data = vec![Vec::new(); columns.len()];
        for record in records {
            let record = record.map_err(csv_error)?;
            let line = record.position().map_or(0, csv::Position::line);
            if record.len() != columns.len() {
                return Err(GaitError::RaggedRow {
                    line,
                    expected: columns.len(),
                    got: record.len(),
                });
            }
            for ((cell, column), values) in record.iter().zip(&columns).zip(&mut data) {
                let value: f64 = cell.parse().map_err(|_| GaitError::NonNumeric {
                    line,
                    column: column.clone(),
                    text: cell.to_string(),
                })?;
                if !value.is_finite() {
                    return Err(GaitError::NonFiniteCell {
                        line,
                        column: column.clone(),
                        value,
                    });
                }
                check_cell(line, column, value)?;
                values.push(value);
            }
        }
        if data.first().is_none_or(Vec::is_empty) {
            return Err(GaitError::EmptyData {
                what: "a header but no data rows".to_string(),
            });
        }
        Ok(Self { columns, data })
    }

    /// Reads and parses a gait data file: an OpenSim Storage file when its name ends in `.mot` or `.sto`
    /// ([`GaitTable::from_storage_str`]), else CSV. A missing or unreadable file is an error naming the path.
    pub fn from_path(path: &Path) -> Result<Self, GaitError> {
        let text = crate::io::input::read_text(path).map_err(|source| GaitError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        if is_storage_path(path) {
            Self::from_storage_str(&text)
        } else {
            Self::from_csv_str(&text)
        }
    }

    /// A table from its columns (names and equally long sample columns), for readers of other formats.
    pub(super) fn from_parts(columns: Vec<String>, data: Vec<Vec<f64>>) -> Self {
        Self { columns, data }
    }

    /// Winter's natural-cadence sagittal angles (columns `cycle_percent`, `hip_deg`, `knee_deg`,
    /// `ankle_deg`; 51 rows from 0 % to 100 % of a stride), embedded in the library.
    pub fn winter() -> Self {
        Self::from_csv_str(WINTER_CSV).expect("the embedded Winter table is valid CSV")
    }

    /// The header names, in file order.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Number of samples (rows).
    pub fn len(&self) -> usize {
        self.data.first().map_or(0, Vec::len)
    }

    /// True when the table has no rows (never the case for a parsed table).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The samples of one column, by its exact header name.
    pub fn column(&self, name: &str) -> Result<&[f64], GaitError> {
        self.columns
            .iter()
            .position(|c| c == name)
            .map(|i| self.data[i].as_slice())
            .ok_or_else(|| GaitError::UnknownColumn {
                name: name.to_string(),
                available: self.columns.clone(),
            })
    }

    /// The samples of a joint by any column name, or by its short name (`hip`, `knee`, `ankle`, see
    /// [`joint_column`]) when no column has that name: a column literally named `hip` is chosen by
    /// `hip`.
    pub fn joint(&self, name: &str) -> Result<&[f64], GaitError> {
        self.column(self.joint_column(name))
    }

    /// The column a joint name reads: the column of that name if there is one, else [`joint_column`].
    pub fn joint_column<'a>(&self, name: &'a str) -> &'a str {
        if self.columns.iter().any(|c| c == name) {
            name
        } else {
            joint_column(name)
        }
    }
}

/// True for a file name ending in `.mot` or `.sto` (any case): an OpenSim Storage file.
pub fn is_storage_path(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("mot") || e.eq_ignore_ascii_case("sto"))
}

fn csv_error(error: csv::Error) -> GaitError {
    GaitError::Csv {
        line: error.position().map_or(0, csv::Position::line),
        message: error.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(text: &str) -> String {
        GaitTable::from_csv_str(text).unwrap_err().to_string()
    }

    #[test]
    fn winter_table_has_51_rows_and_the_expected_end_points() {
        let table = GaitTable::winter();
        assert_eq!(
            table.columns(),
            ["cycle_percent", "hip_deg", "knee_deg", "ankle_deg"]
        );
        assert_eq!(table.len(), 51);
        let hip = table.joint("hip").unwrap();
        assert_eq!(hip[0], 19.33);
        assert_eq!(hip[50], 19.01);
        assert_eq!(table.column("cycle_percent").unwrap()[50], 100.0);
    }

    #[test]
    fn comments_blank_cells_spacing_and_joint_names() {
        let table = GaitTable::from_csv_str("# c\na, b\n# mid\n1, 2\n 3 ,4\n").unwrap();
        assert_eq!(table.column("b").unwrap(), [2.0, 4.0]);
        assert_eq!(joint_column("knee"), "knee_deg");
        assert_eq!(joint_column("elbow_deg"), "elbow_deg");
    }

    /// `--joint hip` read `hip_deg` even when the file had a column named `hip`.
    #[test]
    fn a_column_literally_named_like_a_joint_is_chosen() {
        let table = GaitTable::from_csv_str("hip,hip_deg\n1,2\n").unwrap();
        assert_eq!(table.joint("hip").unwrap(), [1.0]);
        assert_eq!(table.joint("hip_deg").unwrap(), [2.0]);
        let aliased = GaitTable::from_csv_str("hip_deg\n2\n").unwrap();
        assert_eq!(aliased.joint("hip").unwrap(), [2.0]);
    }

    #[test]
    fn ragged_row_names_line_and_counts() {
        let m = message("# c\na,b\n1,2\n3\n");
        assert!(m.contains("line 4"), "{m}");
        assert!(m.contains("expected 2 columns"), "{m}");
        assert!(m.contains("got 1"), "{m}");
    }

    #[test]
    fn non_numeric_cell_names_line_column_and_text() {
        let m = message("a,b\n1,2\n3,x7\n");
        assert!(m.contains("line 3, column b"), "{m}");
        assert!(m.contains("\"x7\""), "{m}");
    }

    #[test]
    fn nan_cell_is_rejected() {
        let m = message("a,b\n1,NaN\n");
        assert!(m.contains("line 2, column b"), "{m}");
        assert!(m.contains("not a finite number"), "{m}");
    }

    #[test]
    fn empty_data_and_duplicate_columns() {
        assert!(message("# only comments\n").contains("no header"));
        assert!(message("a,b\n").contains("no data rows"));
        assert!(message("a,a\n1,2\n").contains("\"a\" twice"));
    }

    #[test]
    fn unknown_column_lists_available_ones() {
        let m = GaitTable::winter().joint("elbow").unwrap_err().to_string();
        assert!(m.contains("\"elbow\""), "{m}");
        assert!(
            m.contains("cycle_percent, hip_deg, knee_deg, ankle_deg"),
            "{m}"
        );
    }

    #[test]
    fn missing_file_names_the_path() {
        let path = Path::new("/nonexistent/gaitcam/angles.csv");
        let m = GaitTable::from_path(path).unwrap_err().to_string();
        assert!(m.contains("/nonexistent/gaitcam/angles.csv"), "{m}");
    }
}
