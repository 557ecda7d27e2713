use std::path::PathBuf;

use crate::LabelError;

#[derive(Debug, thiserror::Error)]
pub enum LearnError {
    #[error("invalid {field} = {value}: allowed {allowed}")]
    InvalidParameter {
        field: &'static str,
        value: String,
        allowed: &'static str,
    },
    #[error(transparent)]
    Labeller(#[from] LabelError),
    #[error("SVM training failed: {0}")]
    Training(String),
    #[error(
        "no learned pair at S_g = {sg_mps} m/s, S_c = {sc_mps} m/s in the model (grid: {grid})"
    )]
    NoSuchPair {
        sg_mps: f64,
        sc_mps: f64,
        grid: String,
    },
    #[error(transparent)]
    ModelFile(#[from] ModelFileError),
}

/// Reading, writing or resuming a model file.
#[derive(Debug, thiserror::Error)]
pub enum ModelFileError {
    #[error("cannot read model file {path}: {source}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write model file {path}: {source}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(
        "model file {path} is truncated (unexpected end of data at line {line}, column {column})"
    )]
    Truncated {
        path: PathBuf,
        line: usize,
        column: usize,
    },
    #[error("model file {path} is not a valid movegrasp model: {message}")]
    Corrupt { path: PathBuf, message: String },
    #[error("model file {path} has version {found}; this build reads version {expected}")]
    WrongVersion {
        path: PathBuf,
        found: u64,
        expected: u32,
    },
    #[error("cannot resume {path}: its {field} differs from this build's ({found} in the file, {wanted} requested); use another output path or delete the file")]
    Incompatible {
        path: PathBuf,
        field: &'static str,
        found: String,
        wanted: String,
    },
}
