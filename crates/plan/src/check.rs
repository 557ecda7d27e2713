//! Independent check of a trajectory: every constraint group re-evaluated on the trajectory
//! itself (any [`JointTrajectory`]: the NLP's polynomial or the STOMP-spliced plan), path constraints on a dense grid (>= 1 kHz) rather than at the
//! solver's samples, and the worst violation of each group reported.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::groups::ConstraintGroup;
use crate::trajectory::JointTrajectory;

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct GroupCheck {
    pub group: String,
    /// Worst violation beyond the group's bounds (0 when satisfied everywhere), in row units.
    pub max_violation: f64,
    /// Largest violation accepted.
    pub tolerance: f64,
    pub passed: bool,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CheckReport {
    pub rate_hz: f64,
    pub groups: Vec<GroupCheck>,
    pub passed: bool,
}

impl CheckReport {
    pub fn failed_groups(&self) -> Vec<&str> {
        self.groups
            .iter()
            .filter(|g| !g.passed)
            .map(|g| g.group.as_str())
            .collect()
    }
}

pub fn check_trajectory(
    groups: &[Arc<dyn ConstraintGroup>],
    trajectory: &dyn JointTrajectory,
    rate_hz: f64,
) -> CheckReport {
    let groups: Vec<GroupCheck> = groups
        .iter()
        .map(|g| {
            let v = g.dense_violation(trajectory, rate_hz);
            let tolerance = g.check_tolerance();
            GroupCheck {
                group: g.name().to_string(),
                max_violation: v,
                tolerance,
                passed: v <= tolerance,
            }
        })
        .collect();
    let passed = groups.iter().all(|g| g.passed);
    CheckReport {
        rate_hz,
        groups,
        passed,
    }
}
