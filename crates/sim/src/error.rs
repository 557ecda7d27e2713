//! The one error type of the crate: every variant names what was wrong so that the CLI can print
//! it as is.

use std::path::PathBuf;

/// Why a simulator could not be built or a rollout could not be run.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A numeric input outside its allowed range (a parameter, a speed, an offset, a part property).
    #[error("{field} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Name of the field or argument, as the user wrote it.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range in words.
        allowed: &'static str,
    },
    /// An input that is not a range problem (inconsistent axes, an empty mesh...).
    #[error("invalid {field}: {reason}")]
    Invalid {
        /// Name of the field.
        field: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// A built-in part name that does not exist.
    #[error("unknown part {name:?}: expected P1, P2, P3 or a part file (.json)")]
    UnknownPart {
        /// The name given.
        name: String,
    },
    /// A mesh or part file that could not be read or parsed.
    #[error("cannot read {path}: {reason}")]
    File {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        reason: String,
    },
}

/// Checks `lo <= value <= hi` (and finiteness), naming the field on failure.
pub(crate) fn check_range(
    field: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: &'static str,
) -> Result<(), SimError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(SimError::OutOfRange {
            field,
            value,
            allowed,
        })
    }
}
