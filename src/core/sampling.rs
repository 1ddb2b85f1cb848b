//! How a stride is sampled: periodic (the cam's samples) or closed (the study's 101 samples).

use serde::Serialize;

/// How the stride is sampled for synthesis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sampling {
    /// t = i / N, i = 0..N-1 (the last sample is not t = 1).
    Periodic,
    /// t = i / (N - 1), i = 0..N-1, from t = 0 to t = 1 inclusive (the study's 101 samples).
    Closed,
}
