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

/// Check that `value` is finite and strictly positive; name `field` otherwise.
pub fn positive(field: &str, value: f64) -> Result<f64, FlexlabError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(FlexlabError::invalid(
            field,
            format!("must be > 0, got {value}"),
        ))
    }
}
