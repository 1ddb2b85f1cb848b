//! Truncated Fourier series in the stride fraction, the form of every gait trajectory in gaitcam.
//!
//! ```text
//! theta(t) = mean + sum_k ( a_k cos(2 pi k t) + b_k sin(2 pi k t) ),   t = stride fraction, period 1
//! ```
//!
//! The series is in the units of the data it was fitted to (degrees for the gait tables). Value and the
//! first three derivatives with respect to t are analytic; derivatives with respect to time follow by the
//! chain rule (divide the j-th derivative by the stride period to the power j).

use serde::{Deserialize, Serialize};

/// One harmonic term `cos * cos(2 pi k t) + sin * sin(2 pi k t)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Harmonic {
    /// Harmonic number k >= 1 (cycles per stride).
    pub k: u32,
    /// Cosine coefficient a_k, data units.
    pub cos: f64,
    /// Sine coefficient b_k, data units.
    pub sin: f64,
}

impl Harmonic {
    /// Amplitude sqrt(a_k^2 + b_k^2), data units.
    pub fn amplitude(&self) -> f64 {
        self.cos.hypot(self.sin)
    }

    /// Angular frequency 2 pi k, radians per unit stride fraction.
    fn omega(&self) -> f64 {
        std::f64::consts::TAU * f64::from(self.k)
    }
}

/// A periodic function of the stride fraction t (period 1): mean plus harmonic terms.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FourierSeries {
    /// Constant term, data units.
    pub mean: f64,
    /// Harmonic terms; the fits return them sorted by k ascending, with distinct k.
    pub terms: Vec<Harmonic>,
}

impl FourierSeries {
    /// theta(t) = mean + sum_k (a_k cos(2 pi k t) + b_k sin(2 pi k t)).
    pub fn value(&self, t: f64) -> f64 {
        self.terms.iter().fold(self.mean, |acc, h| {
            let (s, c) = (h.omega() * t).sin_cos();
            acc + h.cos * c + h.sin * s
        })
    }

    /// Value and first three derivatives with respect to t, with w = 2 pi k:
    ///
    /// ```text
    /// theta'   = sum  w   (-a sin(wt) + b cos(wt))
    /// theta''  = sum -w^2 ( a cos(wt) + b sin(wt))
    /// theta''' = sum  w^3 ( a sin(wt) - b cos(wt))
    /// ```
    pub fn derivatives(&self, t: f64) -> [f64; 4] {
        let mut d = [self.mean, 0.0, 0.0, 0.0];
        for h in &self.terms {
            let w = h.omega();
            let (s, c) = (w * t).sin_cos();
            let even = h.cos * c + h.sin * s;
            let odd = h.sin * c - h.cos * s;
            d[0] += even;
            d[1] += w * odd;
            d[2] -= w * w * even;
            d[3] -= w * w * w * odd;
        }
        d
    }

    /// `derivatives(t)` at the equispaced t_i = i/M, i = 0..count, from `phasors` = `turn_phasors(M)`,
    /// the table of (sin 2 pi r/M, cos 2 pi r/M): cos(2 pi k t_i) and sin(2 pi k t_i) are the entry
    /// r = k i mod M, found by adding k to each term's index per sample, so a cycle of samples needs no
    /// `sin_cos` beyond the table's. The table is within about 3e-16 of the exact values (see
    /// `turn_phasors`), where `derivatives` rounds its argument 2 pi k t first: the results agree to
    /// round-off.
    /// `count` may exceed M (a closed sampling ends with t = 1, entry 0 again).
    pub fn derivatives_on_grid(&self, phasors: &[(f64, f64)], count: usize) -> Vec<[f64; 4]> {
        let m = phasors.len();
        if m == 0 {
            return Vec::new();
        }
        // Per term: [index step k mod M, w, w^2, w^3, a, b] and the index of the current sample.
        let terms: Vec<(usize, [f64; 5])> = self
            .terms
            .iter()
            .map(|h| {
                let w = h.omega();
                (h.k as usize % m, [w, w * w, w * w * w, h.cos, h.sin])
            })
            .collect();
        let mut index = vec![0usize; terms.len()];
        (0..count)
            .map(|_| {
                let mut d = [self.mean, 0.0, 0.0, 0.0];
                for ((step, [w, w2, w3, a, b]), r) in terms.iter().zip(index.iter_mut()) {
                    let (s, c) = phasors[*r];
                    let even = a * c + b * s;
                    let odd = b * c - a * s;
                    d[0] += even;
                    d[1] += w * odd;
                    d[2] -= w2 * even;
                    d[3] -= w3 * odd;
                    *r += step;
                    if *r >= m {
                        *r -= m;
                    }
                }
                d
            })
            .collect()
    }

    /// The series shifted in phase, s'(t) = s(t + dt), exactly: with c = cos(2 pi k dt), s = sin(2 pi k dt)
    /// each harmonic becomes a'_k = a_k c + b_k s, b'_k = b_k c - a_k s. `dt = 0.5` is half a stride (the
    /// opposite leg). Quarter-turn phases use exact sines and cosines (0, +-1).
    pub fn phase_shifted(&self, dt: f64) -> Self {
        let terms = self
            .terms
            .iter()
            .map(|h| {
                let (s, c) = turn_sin_cos(f64::from(h.k) * dt);
                Harmonic {
                    k: h.k,
                    cos: h.cos * c + h.sin * s,
                    sin: h.sin * c - h.cos * s,
                }
            })
            .collect();
        Self {
            mean: self.mean,
            terms,
        }
    }

    /// The series of -theta(t).
    pub fn negated(&self) -> Self {
        self.scaled(-1.0)
    }

    /// The series of f * theta(t) (for example f = pi/180 to convert degrees to radians).
    pub fn scaled(&self, f: f64) -> Self {
        Self {
            mean: f * self.mean,
            terms: self
                .terms
                .iter()
                .map(|h| Harmonic {
                    k: h.k,
                    cos: f * h.cos,
                    sin: f * h.sin,
                })
                .collect(),
        }
    }

    /// Amplitude sqrt(a_k^2 + b_k^2) of harmonic k, zero when the series does not contain it.
    pub fn amplitude(&self, k: u32) -> f64 {
        self.terms
            .iter()
            .filter(|h| h.k == k)
            .map(Harmonic::amplitude)
            .sum()
    }

    /// The harmonic numbers of the terms, in term order.
    pub fn harmonics(&self) -> Vec<u32> {
        self.terms.iter().map(|h| h.k).collect()
    }
}

/// (sin 2 pi r/M, cos 2 pi r/M) for r = 0..M: the phasors of M equispaced points of one period, from
/// about 2 sqrt(M) `sin_cos`: in blocks of B = ceil(sqrt(M)) entries, r = jB + q,
/// e^{2 pi i r/M} = e^{2 pi i jB/M} e^{2 pi i q/M}, one complex multiplication of two factors that are
/// correct to about one ulp (`root_of_unity`), so every entry is within about 3e-16 of the exact value
/// (`sin_cos(2 pi r/M)` is off by up to 4.4e-16 near a whole turn from rounding its argument).
pub fn turn_phasors(m: usize) -> Vec<(f64, f64)> {
    let block = ((m as f64).sqrt().ceil() as usize).max(1);
    let offsets: Vec<(f64, f64)> = (0..block.min(m)).map(|q| root_of_unity(q, m)).collect();
    let mut out = Vec::with_capacity(m);
    for start in (0..m).step_by(block) {
        let (sb, cb) = root_of_unity(start, m);
        out.push((sb, cb));
        for &(so, co) in &offsets[1..block.min(m - start)] {
            out.push((sb * co + cb * so, cb * co - sb * so));
        }
    }
    out
}

/// (sin 2 pi r/M, cos 2 pi r/M) for r < M, from the nearest quarter turn: with q = round(4 r / M) and
/// f = (4 r - q M) / M in [-1/2, 1/2] (the numerator an exact integer), 2 pi r/M = q pi/2 + f pi/2, and
/// (sin, cos) of f pi/2, |f pi/2| <= pi/4, turned by q quarter turns (exact sign changes). That argument
/// is off by about 1e-16 at most, where 2 pi (r/M) is off by up to 4.4e-16 near a whole turn; exact at
/// quarter turns.
fn root_of_unity(r: usize, m: usize) -> (f64, f64) {
    let (r, m) = (r as i64, m as i64);
    let q = (4 * r + m / 2) / m;
    let f = (4 * r - q * m) as f64 / m as f64;
    let (s, c) = (std::f64::consts::FRAC_PI_2 * f).sin_cos();
    match q % 4 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// (sin, cos) of 2 pi x for x in turns, after reducing x to [0, 1); exact at multiples of a quarter turn.
fn turn_sin_cos(turns: f64) -> (f64, f64) {
    let x = turns.rem_euclid(1.0);
    let quarter = 4.0 * x;
    if quarter.fract() == 0.0 {
        // `quarter` is 0, 1, 2 or 3 here.
        return [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][quarter as usize];
    }
    (std::f64::consts::TAU * x).sin_cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn series_strategy() -> impl Strategy<Value = FourierSeries> {
        (
            -50.0..50.0f64,
            proptest::collection::vec((1u32..=12, -10.0..10.0f64, -10.0..10.0f64), 1..6),
        )
            .prop_map(|(mean, terms)| FourierSeries {
                mean,
                terms: terms
                    .into_iter()
                    .map(|(k, cos, sin)| Harmonic { k, cos, sin })
                    .collect(),
            })
    }

    /// Bound on |d^j theta / dt^j|: sum over terms of w^j (|a| + |b|) (plus |mean| for j = 0).
    fn scale(series: &FourierSeries, order: i32) -> f64 {
        let terms: f64 = series
            .terms
            .iter()
            .map(|h| h.omega().powi(order) * (h.cos.abs() + h.sin.abs()))
            .sum();
        terms + if order == 0 { series.mean.abs() } else { 0.0 }
    }

    proptest! {
        /// Each analytic derivative matches the central difference of the one below it. Step h = 1e-5:
        /// truncation error h^2 w^2 / 6 < 7e-8 relative for k <= 12, round-off about 1e-16 / h = 1e-11.
        #[test]
        fn derivatives_match_central_differences(series in series_strategy(), t in 0.0..1.0f64) {
            let h = 1e-5;
            let d = series.derivatives(t);
            let plus = series.derivatives(t + h);
            let minus = series.derivatives(t - h);
            prop_assert!((d[0] - series.value(t)).abs() <= 1e-12 * scale(&series, 0));
            for j in 0..3 {
                let difference = (plus[j] - minus[j]) / (2.0 * h);
                let tolerance = 1e-6 * scale(&series, j as i32 + 1);
                prop_assert!(
                    (difference - d[j + 1]).abs() <= tolerance,
                    "order {}: analytic {} vs difference {}", j + 1, d[j + 1], difference
                );
            }
        }

        /// On a grid the series agrees with `derivatives` to round-off, terms in any order, M below
        /// or above the harmonics, one sample past the period.
        #[test]
        fn derivatives_on_grid_match_derivatives(mut series in series_strategy(), m in 1usize..200) {
            let phasors = turn_phasors(m);
            for _ in 0..2 {
                let grid = series.derivatives_on_grid(&phasors, m + 1);
                prop_assert_eq!(grid.len(), m + 1);
                for (i, b) in grid.iter().enumerate() {
                    let a = series.derivatives(i as f64 / m as f64);
                    for j in 0..4 {
                        let tolerance = 1e-13 * scale(&series, j as i32);
                        prop_assert!((a[j] - b[j]).abs() <= tolerance, "i = {}, order {}: {} vs {}", i, j, a[j], b[j]);
                    }
                }
                series.terms.reverse();
            }
        }

        #[test]
        fn turn_phasors_are_sin_cos(m in 1usize..5000) {
            let phasors = turn_phasors(m);
            prop_assert_eq!(phasors.len(), m);
            for (r, &(s, c)) in phasors.iter().enumerate() {
                let (es, ec) = root_of_unity(r, m);
                prop_assert!((s - es).abs() <= 6e-16 && (c - ec).abs() <= 6e-16, "r = {}: {:?} vs {:?}", r, (s, c), (es, ec));
                let (ts, tc) = (std::f64::consts::TAU * (r as f64 / m as f64)).sin_cos();
                prop_assert!((s - ts).abs() <= 1.2e-15 && (c - tc).abs() <= 1.2e-15, "r = {}: {:?} vs {:?}", r, (s, c), (ts, tc));
            }
        }

        #[test]
        fn phase_shift_is_a_time_shift(series in series_strategy(), t in 0.0..1.0f64, dt in -2.0..2.0f64) {
            let shifted = series.phase_shifted(dt);
            prop_assert!((shifted.value(t) - series.value(t + dt)).abs() <= 1e-12 * scale(&series, 0));
        }

        #[test]
        fn negated_and_scaled(series in series_strategy(), t in 0.0..1.0f64, f in -3.0..3.0f64) {
            prop_assert_eq!(series.negated().value(t), -series.value(t));
            prop_assert!((series.scaled(f).value(t) - f * series.value(t)).abs() <= 1e-12 * scale(&series, 0));
        }
    }

    #[test]
    fn roots_of_unity_are_exact_at_quarter_turns() {
        assert_eq!(root_of_unity(0, 400), (0.0, 1.0));
        assert_eq!(root_of_unity(100, 400), (1.0, 0.0));
        assert_eq!(root_of_unity(200, 400), (0.0, -1.0));
        assert_eq!(root_of_unity(300, 400), (-1.0, 0.0));
        assert_eq!(turn_phasors(400)[0], (0.0, 1.0));
    }

    #[test]
    fn half_stride_shift_is_exact_sign_flip_of_odd_harmonics() {
        let s = FourierSeries {
            mean: 1.0,
            terms: vec![
                Harmonic {
                    k: 1,
                    cos: 2.0,
                    sin: 3.0,
                },
                Harmonic {
                    k: 2,
                    cos: 4.0,
                    sin: 5.0,
                },
            ],
        };
        let shifted = s.phase_shifted(0.5);
        assert_eq!(
            shifted.terms[0],
            Harmonic {
                k: 1,
                cos: -2.0,
                sin: -3.0
            }
        );
        assert_eq!(
            shifted.terms[1],
            Harmonic {
                k: 2,
                cos: 4.0,
                sin: 5.0
            }
        );
        assert_eq!(s.amplitude(1), 13f64.sqrt());
        assert_eq!(s.amplitude(7), 0.0);
    }
}
