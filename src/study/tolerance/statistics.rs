//! Order statistics of the Monte Carlo: quantiles (linear interpolation between order statistics,
//! Hyndman and Fan's type 7, the default of R and numpy), and a histogram.

use serde::Serialize;

/// Quantiles of one figure over the samples, in the unit its field name says.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quantiles {
    /// Smallest value.
    pub min: f64,
    /// 5 % quantile.
    pub p5: f64,
    /// Median.
    pub p50: f64,
    /// 95 % quantile.
    pub p95: f64,
    /// 99 % quantile.
    pub p99: f64,
    /// Largest value.
    pub max: f64,
    /// Mean (summed in sample order).
    pub mean: f64,
}

impl Quantiles {
    /// The quantiles of `values` (NaN for every figure when there are none).
    pub fn of(values: &[f64]) -> Self {
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mean = if values.is_empty() {
            f64::NAN
        } else {
            values.iter().sum::<f64>() / values.len() as f64
        };
        Quantiles {
            min: quantile_sorted(&sorted, 0.0),
            p5: quantile_sorted(&sorted, 0.05),
            p50: quantile_sorted(&sorted, 0.5),
            p95: quantile_sorted(&sorted, 0.95),
            p99: quantile_sorted(&sorted, 0.99),
            max: quantile_sorted(&sorted, 1.0),
            mean,
        }
    }

    /// Every figure multiplied by `factor` (a unit change).
    pub fn scaled(&self, factor: f64) -> Self {
        Quantiles {
            min: self.min * factor,
            p5: self.p5 * factor,
            p50: self.p50 * factor,
            p95: self.p95 * factor,
            p99: self.p99 * factor,
            max: self.max * factor,
            mean: self.mean * factor,
        }
    }
}

/// The p-quantile of sorted values, type 7: h = (n - 1) p, x_floor(h) + (h - floor h)(x_ceil(h) -
/// x_floor(h)). NaN for no values.
pub fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = (n - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(n - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// (largest |value|, its index); (0, 0) for no values.
pub fn peak_abs(values: &[f64]) -> (f64, usize) {
    values.iter().enumerate().fold(
        (0.0, 0),
        |(m, at), (k, v)| {
            if v.abs() > m {
                (v.abs(), k)
            } else {
                (m, at)
            }
        },
    )
}

/// A histogram of values on [0, upper] in equal bins; the last bin is closed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histogram {
    /// Width of a bin, in the unit of the field holding the histogram.
    pub bin_width: f64,
    /// Samples in each bin, from 0 up.
    pub counts: Vec<usize>,
}

impl Histogram {
    /// `bins` bins from 0 to the largest value (one bin of width 0 when every value is 0).
    pub fn of(values: &[f64], bins: usize) -> Self {
        let upper = values.iter().copied().fold(0.0, f64::max);
        let bins = bins.max(1);
        let mut counts = vec![0; bins];
        if upper <= 0.0 {
            counts[0] = values.len();
            return Histogram {
                bin_width: 0.0,
                counts,
            };
        }
        let width = upper / bins as f64;
        for &v in values {
            let k = ((v / width) as usize).min(bins - 1);
            counts[k] += 1;
        }
        Histogram {
            bin_width: width,
            counts,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn type_7_quantiles_match_numpy() {
        // numpy.quantile([3, 1, 4, 1, 5], [0.05, 0.5, 0.95, 0.99]) = [1, 3, 4.8, 4.96].
        let q = Quantiles::of(&[3.0, 1.0, 4.0, 1.0, 5.0]);
        assert_eq!((q.min, q.p5, q.p50, q.max), (1.0, 1.0, 3.0, 5.0));
        assert!((q.p95 - 4.8).abs() < 1e-15 && (q.p99 - 4.96).abs() < 1e-15);
        assert!((q.mean - 2.8).abs() < 1e-15);
        assert!(Quantiles::of(&[]).p50.is_nan());
    }

    #[test]
    fn histogram_counts_every_value_once() {
        let h = Histogram::of(&[0.0, 0.1, 0.5, 0.99, 1.0], 4);
        assert_eq!(h.counts, vec![2, 0, 1, 2]);
        assert_eq!(h.bin_width, 0.25);
        assert_eq!(Histogram::of(&[0.0, 0.0], 4).counts, vec![2, 0, 0, 0]);
    }
}
