//! Library errors of the planner. A solve that did not converge is not an error: it is a
//! `SolveStatus` in the stage record; errors are bad input and impossible requests.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    #[error("cannot read {path}: {message}")]
    Io { path: PathBuf, message: String },
    #[error("scenario does not parse: {message}")]
    Parse { message: String },
    #[error("field `{field}` = {value} is out of range: allowed {allowed}")]
    InvalidField {
        field: String,
        value: String,
        allowed: String,
    },
    #[error("robot model: {0}")]
    Robot(String),
    #[error("infeasible scenario: {0}")]
    Infeasible(String),
}
