//! Typed errors. Nothing in the core panics on user input: constructors validate and return
//! these, naming the offending field.

use thiserror::Error;

/// An error from validating user input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FlexlabError {
    /// A field has an invalid value; `field` is its path, e.g. `segments[0].flexure.length`.
    #[error("{field}: {reason}")]
    Invalid {
        /// Path of the offending field.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl FlexlabError {
    /// An `Invalid` error for `field`.
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        FlexlabError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }
}

/// Check that `value` is finite; name `field` otherwise.
/// `field` is formatted only on error (pass `format_args!` for a composed name).
pub fn finite(field: impl std::fmt::Display, value: f64) -> Result<f64, FlexlabError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(FlexlabError::invalid(
            field.to_string(),
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// Largest magnitude (and, for [`positive`] values, the inverse of the smallest) accepted
/// for a length or a stiffness: the non-dimensional groups F L²/EI, M L/EI of values beyond
/// it overflow or underflow in f64. Any physical quantity in any sensible unit is far inside.
pub const MAX_MAGNITUDE: f64 = 1e100;

/// Check that `value` is finite and strictly positive, within 1/[`MAX_MAGNITUDE`] …
/// [`MAX_MAGNITUDE`]; name `field` otherwise.
pub fn positive(field: &str, value: f64) -> Result<f64, FlexlabError> {
    finite(field, value)?;
    if value <= 0.0 {
        return Err(FlexlabError::invalid(
            field,
            format!("must be > 0, got {value}"),
        ));
    }
    if !(1.0 / MAX_MAGNITUDE..=MAX_MAGNITUDE).contains(&value) {
        return Err(FlexlabError::invalid(
            field,
            format!("must be between 1e-100 and 1e100 (choose units nearer 1), got {value:e}"),
        ));
    }
    Ok(value)
}
