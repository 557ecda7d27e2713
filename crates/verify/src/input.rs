//! The part of a plan that verification reads: the validated scenario, the grasp timing and
//! speeds from the summary, and the 100 Hz joint samples (positions and velocities). Nothing
//! else of the trajectory file is used, so changes to how the planner builds the trajectory
//! (e.g. STOMP splicing) do not matter as long as those samples keep their meaning.

use std::path::Path;

use plan::output::{TrajectoryFile, TrajectorySample, TRAJECTORY_FILE_VERSION};
use plan::Scenario;

use crate::error::{invalid, VerifyError};

/// Tolerance on S_c at the gripper's range ends: the planner's S_c = (0.085 - w) / (T2 - T1)
/// is computed from the times, which meet their bound to the solver's constraint tolerance, so
/// it may land slightly outside the datasheet range (the first full `reproduce` had a plan at
/// 0.15 + 2.9e-9 m/s, which a 1e-9 tolerance rejected). 1e-6 m/s is 7 ppm of the range's top,
/// far below anything the simulation resolves; the replay closes at the clamped value.
const SC_ROUNDING_MPS: f64 = 1e-6;
const SC_RANGE_MPS: (f64, f64) = (0.02, 0.15);

/// A planned grasp as verification sees it.
#[derive(Debug, Clone)]
pub struct PlannedGrasp {
    /// The scenario's name (for reports).
    pub name: String,
    pub scenario: Scenario,
    /// Joint samples at the control rate: t_s from 0 to T, positions and velocities.
    pub samples: Vec<TrajectorySample>,
    /// Closing starts (s from the start of the trajectory).
    pub t1_s: f64,
    /// Grasp pose reached (s).
    pub t2_s: f64,
    /// Planned gripper speed along n_g (m/s).
    pub sg_mps: f64,
    /// Closing speed (m/s): T2 - T1 = (0.085 - w) / S_c.
    pub sc_mps: f64,
    /// The planner's success probability rho_sigma(S_g, S_c).
    pub rho: f64,
}

/// Reads a trajectory file, checking its version before anything else so that an old or
/// foreign file gets a version error rather than a missing-field one.
pub fn load_trajectory_file(path: &Path) -> Result<TrajectoryFile, VerifyError> {
    let text = std::fs::read_to_string(path).map_err(|e| VerifyError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let parse = |message: String| VerifyError::Parse {
        path: path.to_path_buf(),
        message,
    };
    let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| parse(e.to_string()))?;
    let version = value
        .get("version")
        .ok_or_else(|| parse("no `version` field".into()))?;
    if version.as_u64() != Some(u64::from(TRAJECTORY_FILE_VERSION)) {
        return Err(VerifyError::Version {
            path: path.to_path_buf(),
            found: version.to_string(),
            expected: TRAJECTORY_FILE_VERSION,
        });
    }
    serde_json::from_value(value).map_err(|e| parse(e.to_string()))
}

impl PlannedGrasp {
    /// The grasp of a successful plan. A failed plan (status not `planned`, or the independent
    /// check failed) is refused: its motion is not what a robot would run.
    pub fn from_file(file: &TrajectoryFile, path: &Path) -> Result<Self, VerifyError> {
        let summary = &file.summary;
        let failed = || VerifyError::FailedPlan {
            path: path.to_path_buf(),
            status: summary.status.clone(),
            check: if summary.check_passed {
                "passed"
            } else {
                "failed"
            },
        };
        if summary.status != "planned" || !summary.check_passed {
            return Err(failed());
        }
        let metrics = summary.metrics.as_ref().ok_or_else(failed)?;
        let grasp = Self {
            name: summary.scenario.clone(),
            scenario: file.scenario.clone(),
            samples: file.trajectory.samples.clone(),
            t1_s: metrics.t1_s,
            t2_s: metrics.t2_s,
            sg_mps: metrics.sg_mps,
            sc_mps: metrics.sc_mps,
            rho: metrics.rho,
        };
        grasp.validate()?;
        Ok(grasp)
    }

    /// Checks what the replay relies on: the scenario, ordered finite samples covering
    /// [0, T2], 0 <= T1 < T2, S_c in the gripper's range and consistent with T2 - T1, rho a
    /// probability.
    pub fn validate(&self) -> Result<(), VerifyError> {
        self.scenario
            .validate()
            .map_err(|e| invalid("scenario", e, "a valid scenario"))?;
        let s = &self.samples;
        if s.len() < 2 {
            return Err(invalid(
                "trajectory.samples",
                format!("{} samples", s.len()),
                "at least 2",
            ));
        }
        for (i, p) in s.iter().enumerate() {
            let finite =
                p.t_s.is_finite() && p.position.iter().chain(&p.velocity).all(|v| v.is_finite());
            if !finite {
                return Err(invalid(
                    "trajectory.samples",
                    format!("sample {i}"),
                    "finite time, positions and velocities",
                ));
            }
            if i > 0 && p.t_s <= s[i - 1].t_s {
                return Err(invalid(
                    "trajectory.samples.t_s",
                    format!("{} after {} (sample {i})", p.t_s, s[i - 1].t_s),
                    "strictly increasing times",
                ));
            }
        }
        let (first, last) = (s[0].t_s, s[s.len() - 1].t_s);
        if !(self.t1_s.is_finite() && self.t1_s >= first && self.t1_s < self.t2_s) {
            return Err(invalid(
                "T1_s",
                self.t1_s,
                format!("{first} <= T1 < T2 = {}", self.t2_s),
            ));
        }
        if !(self.t2_s.is_finite() && self.t2_s <= last) {
            return Err(invalid(
                "T2_s",
                self.t2_s,
                format!("T1 < T2 <= T = {last} (the last sample)"),
            ));
        }
        let (lo, hi) = SC_RANGE_MPS;
        if !(self.sc_mps >= lo - SC_ROUNDING_MPS && self.sc_mps <= hi + SC_ROUNDING_MPS) {
            return Err(invalid(
                "sc_mps",
                self.sc_mps,
                "0.02 to 0.15 m/s (Robotiq 2F-85)",
            ));
        }
        let closing_m = self.scenario.closing_distance_m();
        let implied = closing_m / (self.t2_s - self.t1_s);
        if (implied - self.sc_mps).abs() > 1e-6 * implied.max(1.0) {
            return Err(invalid(
                "sc_mps",
                self.sc_mps,
                format!("(0.085 - w) / (T2 - T1) = {implied} m/s"),
            ));
        }
        if !(self.sg_mps.is_finite() && self.sg_mps > 0.0) {
            return Err(invalid("sg_mps", self.sg_mps, "a speed > 0 m/s"));
        }
        if !(0.0..=1.0).contains(&self.rho) {
            return Err(invalid("rho", self.rho, "a probability in [0, 1]"));
        }
        Ok(())
    }

    /// S_c clamped into the gripper's range (it may sit a rounding error outside).
    pub(crate) fn closing_speed_mps(&self) -> f64 {
        self.sc_mps.clamp(SC_RANGE_MPS.0, SC_RANGE_MPS.1)
    }
}
