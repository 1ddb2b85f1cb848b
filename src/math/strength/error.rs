//! Bad input to the strength checks. A check that fails is not an error (see `check`).

/// Why the strength checks could not run: bad input, never a failing check.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StrengthError {
    /// A field of the input is missing, not finite or out of range.
    #[error("{field}: {message}")]
    Input {
        /// Field path, e.g. `shaft.span_m`.
        field: String,
        /// What is wrong, with the value found.
        message: String,
    },
    /// A mechanism state from the cam synthesis cannot be analysed.
    #[error("mechanism state {index} (stride fraction {stride_fraction}): {message}")]
    State {
        /// Index of the state in the slice.
        index: usize,
        /// Its stride fraction.
        stride_fraction: f64,
        /// What is wrong.
        message: String,
    },
    /// The loads are malformed (a hip-moment curve, a peak out of range).
    #[error(transparent)]
    Loads(#[from] crate::core::loads::LoadError),
}

impl StrengthError {
    /// An input error for `field`.
    pub fn input(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Input {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// `value` must be finite and > 0.
pub(crate) fn positive(field: &str, value: f64) -> Result<(), StrengthError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(StrengthError::input(
            field,
            format!("must be finite and > 0, got {value}"),
        ))
    }
}

/// `value` must be finite and >= 0.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<(), StrengthError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(StrengthError::input(
            field,
            format!("must be finite and >= 0, got {value}"),
        ))
    }
}

/// `value` must be finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<(), StrengthError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(StrengthError::input(
            field,
            format!("must be finite, got {value}"),
        ))
    }
}

/// An optional value, if present, must be finite and > 0.
pub(crate) fn positive_opt(field: &str, value: Option<f64>) -> Result<(), StrengthError> {
    value.map_or(Ok(()), |v| positive(field, v))
}
