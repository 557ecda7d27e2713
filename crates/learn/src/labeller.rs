//! The source of success / failure labels for part offsets at one (S_g, S_c) pair.
//!
//! The physics simulator is the real labeller; analytic oracles (regions known in closed form) let
//! the learning be tested against exact answers.

use serde::{Deserialize, Serialize};

use crate::Offset;

/// Labels a batch of offsets for one (S_g, S_c) pair: `true` = grasp success.
///
/// Implementations must be deterministic (same offset and speeds, same label) and may label the
/// batch in parallel.
pub trait Labeller: Sync {
    fn label_batch(
        &self,
        sg_mps: f64,
        sc_mps: f64,
        offsets: &[Offset],
    ) -> Result<Vec<bool>, LabelError>;

    /// What produced the labels, stored in the model file so that a resumed build cannot mix two
    /// different labellers.
    fn describe(&self) -> LabellerInfo;
}

/// Identity of a labeller: recorded in the model file's metadata.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LabellerInfo {
    /// "physics" or the oracle's name.
    pub kind: String,
    /// Part name (e.g. "P1").
    pub part: String,
    /// Grasp strategy name.
    pub strategy: String,
    /// Every parameter that changes a label (simulator parameters, oracle geometry).
    pub parameters: serde_json::Value,
}

#[derive(Debug, thiserror::Error)]
#[error("labelling {count} offsets at S_g = {sg_mps} m/s, S_c = {sc_mps} m/s failed: {message}")]
pub struct LabelError {
    pub sg_mps: f64,
    pub sc_mps: f64,
    pub count: usize,
    pub message: String,
}
