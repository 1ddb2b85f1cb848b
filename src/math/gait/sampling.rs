//! How a gait table samples its stride, read from its `cycle_percent` column instead of assumed:
//! *closed* (the last row, at first + 100 %, repeats the first: Winter's 51 rows from 0 % to 100 %) or
//! *open* (N rows in equal steps, the next stride's first row not repeated: 0 % to 98 %). The period
//! conventions take one stride from each: `exact` (closed) drops the repeated last row, `thesis` (open,
//! and the study's choice for Winter's closed table) keeps every row.

use super::data::GaitTable;
use super::error::GaitError;
use super::fit::PeriodConvention;

/// The column that holds each row's place in the stride, in percent.
pub const CYCLE_COLUMN: &str = "cycle_percent";

/// Steps of `cycle_percent` may differ from their mean by this fraction of it: tables round their
/// percentages (to 0.01 % at a 1 % step is 1 %), a gap or a repeated row is 100 %.
pub const CYCLE_STEP_RELATIVE: f64 = 0.01;

/// How the rows cover one stride.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StrideSampling {
    /// The last row repeats the first one stride later (first + 100 %).
    Closed,
    /// Equal steps, the row at first + 100 % left out.
    Open,
}

impl StrideSampling {
    /// The period convention that takes exactly one stride of samples like these.
    pub fn convention(self) -> PeriodConvention {
        match self {
            StrideSampling::Closed => PeriodConvention::Exact,
            StrideSampling::Open => PeriodConvention::Thesis,
        }
    }
}

impl std::fmt::Display for StrideSampling {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            StrideSampling::Closed => "closed (the last row repeats the first)",
            StrideSampling::Open => "open (no row repeats the first)",
        })
    }
}

impl GaitTable {
    /// The table's sampling, from `cycle_percent`; `None` without that column. An error when the
    /// column does not increase in equal steps or its rows do not cover exactly one stride.
    pub fn sampling(&self) -> Result<Option<StrideSampling>, GaitError> {
        let Ok(cycle) = self.column(CYCLE_COLUMN) else {
            return Ok(None);
        };
        let bad = |reason: String| Err(GaitError::CycleColumn { reason });
        let n = cycle.len();
        if n < 2 {
            return bad(format!("{n} row: cannot tell the step"));
        }
        let span = cycle[n - 1] - cycle[0];
        let step = span / (n - 1) as f64;
        if step <= 0.0 {
            return bad(format!(
                "must increase, but runs from {} to {}",
                cycle[0],
                cycle[n - 1]
            ));
        }
        let tolerance = CYCLE_STEP_RELATIVE * step;
        if let Some(i) = (1..n).find(|&i| (cycle[i] - cycle[i - 1] - step).abs() > tolerance) {
            return bad(format!(
                "must increase in equal steps of {step:.4} %, but row {} ({}) follows row {i} ({})",
                i + 1,
                cycle[i],
                cycle[i - 1]
            ));
        }
        if (span - 100.0).abs() <= tolerance {
            Ok(Some(StrideSampling::Closed))
        } else if (span + step - 100.0).abs() <= tolerance {
            Ok(Some(StrideSampling::Open))
        } else {
            bad(format!(
                "rows from {} % to {} % in steps of {step:.4} % do not cover one stride (closed: the last row at first + 100 %; open: one step before it)",
                cycle[0],
                cycle[n - 1]
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(percents: &[f64]) -> GaitTable {
        let mut csv = String::from("cycle_percent,hip_deg\n");
        for p in percents {
            csv.push_str(&format!("{p},1\n"));
        }
        GaitTable::from_csv_str(&csv).unwrap()
    }

    fn steps(n: usize, step: f64) -> Vec<f64> {
        (0..n).map(|i| i as f64 * step).collect()
    }

    #[test]
    fn winter_is_closed_and_its_open_half_is_open() {
        assert_eq!(
            GaitTable::winter().sampling().unwrap(),
            Some(StrideSampling::Closed)
        );
        assert_eq!(
            table(&steps(50, 2.0)).sampling().unwrap(),
            Some(StrideSampling::Open)
        );
        assert_eq!(
            table(&steps(51, 2.0)).sampling().unwrap(),
            Some(StrideSampling::Closed)
        );
        // Rounded percentages (100/30 % to two decimals) are still equal steps.
        let rounded: Vec<f64> = (0..30)
            .map(|i| (i as f64 * 100.0 / 30.0 * 100.0).round() / 100.0)
            .collect();
        assert_eq!(
            table(&rounded).sampling().unwrap(),
            Some(StrideSampling::Open)
        );
        let plain = GaitTable::from_csv_str("hip_deg\n1\n2\n3\n").unwrap();
        assert_eq!(plain.sampling().unwrap(), None);
    }

    #[test]
    fn uneven_decreasing_or_partial_strides_are_refused() {
        let mut gap = steps(51, 2.0);
        gap.remove(10);
        let mut repeat = steps(50, 2.0);
        repeat.insert(5, 10.0);
        let cases: [(Vec<f64>, &str); 4] = [
            (gap, "equal steps"),
            (repeat, "equal steps"),
            (steps(51, 2.0).into_iter().rev().collect(), "must increase"),
            (steps(26, 2.0), "do not cover one stride"),
        ];
        for (percents, fragment) in cases {
            let e = table(&percents).sampling().unwrap_err().to_string();
            assert!(e.contains("cycle_percent") && e.contains(fragment), "{e}");
        }
    }
}
