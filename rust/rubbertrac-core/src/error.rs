//! The crate's one error type.
//!
//! Every variant names the offending argument and carries its value, so that the Python binding
//! can raise a `ValueError` subclass whose message is useful without a traceback into Rust.

use std::fmt;

/// A failure of a kernel, raised before any numerical work is done where the input is at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A scalar parameter lies outside its domain (`dx <= 0`, `D` outside (2, 3), ...).
    #[error("{name} must be {expected}, got {value}")]
    InvalidParameter {
        /// Argument name as the user typed it.
        name: &'static str,
        /// The offending value, formatted.
        value: String,
        /// The domain, in words (`"> 0"`, `"in (2, 3)"`).
        expected: &'static str,
    },
    /// Array data are unusable: empty, non-finite where finite values are required, wrong length.
    #[error("{name}: {reason}")]
    InvalidData {
        /// Argument name.
        name: &'static str,
        /// What is wrong, with the values involved.
        reason: String,
    },
    /// The data are valid but too few (or too smooth) for the statistic asked for.
    #[error("{name}: {reason}")]
    InsufficientData {
        /// Argument name.
        name: &'static str,
        /// What is missing, with the counts involved.
        reason: String,
    },
    /// An iterative method failed to meet its tolerance.
    #[error("{method} did not converge: {reason}")]
    NoConvergence {
        /// The method that failed.
        method: &'static str,
        /// Why, with the residual or iteration count.
        reason: String,
    },
}

/// `Result` with the crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A parameter outside its domain.
    pub fn parameter(name: &'static str, value: impl fmt::Display, expected: &'static str) -> Self {
        Error::InvalidParameter { name, value: value.to_string(), expected }
    }

    /// Unusable array data.
    pub fn data(name: &'static str, reason: impl Into<String>) -> Self {
        Error::InvalidData { name, reason: reason.into() }
    }

    /// Too few data for the statistic.
    pub fn insufficient(name: &'static str, reason: impl Into<String>) -> Self {
        Error::InsufficientData { name, reason: reason.into() }
    }
}

/// Checks that a spacing, length or scale is finite and strictly positive.
pub fn check_positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::parameter(name, value, "finite and > 0"))
    }
}

/// Checks that a value is finite.
pub fn check_finite(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::parameter(name, value, "finite"))
    }
}

/// Checks the fractal dimension of a profile, 2 < D < 3 (Hurst exponent H = 3 − D in (0, 1)).
pub fn check_fractal_dimension(name: &'static str, d: f64) -> Result<f64> {
    if d.is_finite() && d > 2.0 && d < 3.0 {
        Ok(d)
    } else {
        Err(Error::parameter(name, d, "in the open interval (2, 3)"))
    }
}

/// Largest admissible |height| (metres): sums of squares of up to 10⁸ heights cannot overflow,
/// and no physical surface comes near it.
pub const MAX_ABS_HEIGHT: f64 = 1e100;

/// Checks that no value is ±inf (NaN is allowed: it marks a dropout) or beyond
/// [`MAX_ABS_HEIGHT`] in magnitude.
pub fn check_no_infinity(name: &'static str, z: &[f64]) -> Result<()> {
    // One pass; NaN compares false and passes.
    match z.iter().position(|v| v.abs() > MAX_ABS_HEIGHT) {
        None => Ok(()),
        Some(i) if z[i].is_infinite() => {
            Err(Error::data(name, format!("value {} at index {i}; dropouts must be NaN, not infinite", z[i])))
        }
        Some(i) => Err(Error::data(
            name,
            format!(
                "value {} at index {i} exceeds {MAX_ABS_HEIGHT:e} in magnitude; heights are in metres",
                z[i]
            ),
        )),
    }
}

/// Checks that a row-major `rows × cols` array has the length it claims and is not empty.
pub fn check_shape(name: &'static str, len: usize, rows: usize, cols: usize) -> Result<()> {
    if rows == 0 || cols == 0 {
        return Err(Error::data(name, format!("empty array of shape ({rows}, {cols})")));
    }
    if rows.checked_mul(cols) != Some(len) {
        return Err(Error::data(name, format!("{len} values do not fill shape ({rows}, {cols})")));
    }
    Ok(())
}
