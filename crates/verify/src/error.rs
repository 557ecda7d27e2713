//! What can go wrong between a trajectory file and a verification report.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum VerifyError {
    #[error("cannot read {path}: {message}")]
    Io { path: PathBuf, message: String },
    #[error("{path} is not a trajectory file: {message}")]
    Parse { path: PathBuf, message: String },
    #[error(
        "{path}: trajectory file version {found} is not supported: expected version {expected} \
         (re-run `movegrasp plan --out`)"
    )]
    Version {
        path: PathBuf,
        found: String,
        expected: u32,
    },
    #[error("{path}: the plan did not succeed (status `{status}`, independent check {check}); there is nothing to verify")]
    FailedPlan {
        path: PathBuf,
        status: String,
        check: &'static str,
    },
    /// A field of the plan or of the settings is outside what verification can use.
    #[error("invalid {field} = {value}: {allowed}")]
    Invalid {
        field: &'static str,
        value: String,
        allowed: String,
    },
    #[error("robot model: {0}")]
    Robot(String),
    #[error("simulator: {0}")]
    Sim(#[from] sim::SimError),
}

pub(crate) fn invalid(
    field: &'static str,
    value: impl ToString,
    allowed: impl Into<String>,
) -> VerifyError {
    VerifyError::Invalid {
        field,
        value: value.to_string(),
        allowed: allowed.into(),
    }
}
