//! What a plan hands on: the trajectory sampled at the control rate (JSON and CSV) and its
//! metrics as the paper's Tables I-III report them.

use std::io::Write;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::PlanError;
use crate::parametrisation::{PolynomialTrajectory, DOF};
use crate::scenario::GRIPPER_FULL_OPENING_M;
use crate::trajectory::JointTrajectory;

pub const TRAJECTORY_FILE_VERSION: u32 = 2;

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct TrajectorySample {
    pub t_s: f64,
    /// x, y (m), phi, theta_1..6 (rad).
    pub position: [f64; DOF],
    pub velocity: [f64; DOF],
    /// Commanded finger opening: fully open until T1, shrinking at S_c until it meets the part
    /// width at T2, held there after.
    pub gripper_opening_m: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct SampledTrajectory {
    pub control_rate_hz: f64,
    pub samples: Vec<TrajectorySample>,
}

/// Finger opening command at time t.
pub fn gripper_opening_m(t: f64, t1: f64, t2: f64, width_m: f64) -> f64 {
    if t <= t1 {
        GRIPPER_FULL_OPENING_M
    } else if t >= t2 {
        width_m
    } else {
        let s = (t - t1) / (t2 - t1);
        GRIPPER_FULL_OPENING_M + s * (width_m - GRIPPER_FULL_OPENING_M)
    }
}

impl SampledTrajectory {
    pub fn sample(trajectory: &dyn JointTrajectory, rate_hz: f64, width_m: f64) -> Self {
        let t = &trajectory.timing();
        let steps = (t.duration_s * rate_hz).floor() as usize;
        let mut times: Vec<f64> = (0..=steps).map(|k| k as f64 / rate_hz).collect();
        if times.last().is_some_and(|&last| last < t.duration_s - 1e-9) {
            times.push(t.duration_s);
        }
        let samples = times
            .into_iter()
            .map(|ts| {
                let (q, qd) = trajectory.state(ts);
                TrajectorySample {
                    t_s: ts,
                    position: q,
                    velocity: qd,
                    gripper_opening_m: gripper_opening_m(ts, t.t1_s, t.t2_s, width_m),
                }
            })
            .collect();
        Self {
            control_rate_hz: rate_hz,
            samples,
        }
    }

    pub fn to_csv(&self) -> String {
        const NAMES: [&str; DOF] = [
            "x", "y", "phi", "theta1", "theta2", "theta3", "theta4", "theta5", "theta6",
        ];
        let mut s = String::from("t_s");
        for n in NAMES {
            s.push_str(&format!(",{n}"));
        }
        for n in NAMES {
            s.push_str(&format!(",{n}_dot"));
        }
        s.push_str(",gripper_opening_m\n");
        for p in &self.samples {
            s.push_str(&format!("{:.6}", p.t_s));
            for v in p.position.iter().chain(&p.velocity) {
                s.push_str(&format!(",{v:.9}"));
            }
            s.push_str(&format!(",{:.6}\n", p.gripper_opening_m));
        }
        s
    }
}

/// Metrics of one trajectory, the columns of the paper's Tables I-III.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PlanMetrics {
    #[serde(rename = "T_s")]
    pub duration_s: f64,
    #[serde(rename = "T1_s")]
    pub t1_s: f64,
    #[serde(rename = "T2_s")]
    pub t2_s: f64,
    /// T2 - T1: from fully open to touching the part.
    pub grasp_time_s: f64,
    /// 0.085 m / S_c: fully open to fully shut, what the paper's Table III reports.
    pub full_closure_time_s: f64,
    pub avg_base_speed_mps: f64,
    pub sg_mps: f64,
    pub sc_mps: f64,
    /// rho_sigma(S_g, S_c): the probability the plan guarantees.
    pub rho: f64,
    pub pose_error_mm: f64,
    pub orientation_error_rad: f64,
    /// Lateral slip of the base, integral of |xdot sin(phi) - ydot cos(phi)| dt over [0, T] on the
    /// dense grid (m).
    pub nonholonomic_violation_m: f64,
    /// Mean of |xdot sin(phi) - ydot cos(phi)| over [0, T] (m/s).
    pub nonholonomic_mean_mps: f64,
    /// Largest |xdot sin(phi) - ydot cos(phi)| on the dense grid (m/s).
    pub nonholonomic_max_mps: f64,
    /// How long before T1 the lead-in rows hold the gripper on the grasp twist (0: none).
    #[serde(default)]
    pub lead_in_s: f64,
    /// The straight approach along n_g at S_g that ends at T2, lead-in and grasp segment
    /// together: what the learned model's rollouts assume of the gripper's path to the part.
    #[serde(default)]
    pub straight_approach_m: f64,
}

/// Base-motion metrics on a dense grid at `rate_hz`: (avg speed, slip integral, mean, max).
pub fn base_motion_metrics(trajectory: &dyn JointTrajectory, rate_hz: f64) -> (f64, f64, f64, f64) {
    let big_t = trajectory.duration_s();
    let steps = ((big_t * rate_hz).ceil() as usize).max(1);
    let dt = big_t / steps as f64;
    let (mut dist, mut slip, mut worst) = (0.0, 0.0, 0.0f64);
    for k in 0..=steps {
        let w = if k == 0 || k == steps { 0.5 } else { 1.0 };
        let (q, qd) = trajectory.state(k as f64 * dt);
        let lateral = (qd[0] * q[2].sin() - qd[1] * q[2].cos()).abs();
        dist += w * dt * (qd[0] * qd[0] + qd[1] * qd[1]).sqrt();
        slip += w * dt * lateral;
        worst = worst.max(lateral);
    }
    (dist / big_t, slip, slip / big_t, worst)
}

/// Write `contents` to `path` atomically (temporary file in the same directory, then rename).
pub fn write_atomically(path: &Path, contents: &[u8]) -> Result<(), PlanError> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let io = |e: std::io::Error| PlanError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    let file_name = path
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{file_name}.tmp{}", std::process::id()));
    {
        let mut f = std::fs::File::create(&tmp).map_err(io)?;
        f.write_all(contents).map_err(io)?;
        f.sync_all().map_err(io)?;
    }
    std::fs::rename(&tmp, path).map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parametrisation::{Timing, DEGREES};

    fn straight_line(speed: f64, heading: f64, big_t: f64) -> PolynomialTrajectory {
        let mut coefficients: Vec<Vec<f64>> = DEGREES.iter().map(|d| vec![0.0; d + 1]).collect();
        coefficients[0][1] = speed * heading.cos() * big_t;
        coefficients[1][1] = speed * heading.sin() * big_t;
        coefficients[2][0] = heading;
        PolynomialTrajectory {
            coefficients,
            timing: Timing {
                duration_s: big_t,
                t1_s: 1.0,
                t2_s: 2.0,
                sg_mps: 0.1,
            },
            parametrisation: Default::default(),
        }
    }

    #[test]
    fn straight_drive_along_heading_has_no_slip_and_known_speed() {
        let (avg, slip, mean, worst) = base_motion_metrics(&straight_line(0.8, 0.3, 10.0), 1000.0);
        assert!((avg - 0.8).abs() < 1e-9);
        assert!(slip < 1e-12 && mean < 1e-12 && worst < 1e-12);
    }

    #[test]
    fn sideways_drive_slips_by_its_distance() {
        // Heading 90 deg off the direction of travel: all motion is lateral.
        let mut traj = straight_line(0.5, 0.0, 4.0);
        traj.coefficients[2][0] = std::f64::consts::FRAC_PI_2;
        let (_, slip, mean, worst) = base_motion_metrics(&traj, 1000.0);
        assert!((slip - 2.0).abs() < 1e-9, "slip = {slip}");
        assert!((mean - 0.5).abs() < 1e-9 && (worst - 0.5).abs() < 1e-9);
    }

    #[test]
    fn gripper_command_opens_closes_and_holds() {
        assert_eq!(gripper_opening_m(0.5, 1.0, 2.0, 0.04), 0.085);
        assert!((gripper_opening_m(1.5, 1.0, 2.0, 0.04) - 0.0625).abs() < 1e-12);
        assert_eq!(gripper_opening_m(3.0, 1.0, 2.0, 0.04), 0.04);
        let s = SampledTrajectory::sample(&straight_line(0.5, 0.0, 4.005), 100.0, 0.04);
        assert_eq!(s.samples.len(), 402);
        assert!((s.samples.last().unwrap().t_s - 4.005).abs() < 1e-12);
        let csv = s.to_csv();
        assert_eq!(csv.lines().count(), 403);
        assert_eq!(csv.lines().next().unwrap().split(',').count(), 20);
    }
}

/// The summary of one planning run (the CLI's `--json` output and the head of the trajectory
/// file).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlanSummary {
    pub scenario: String,
    pub method: String,
    /// "planned": every stage converged and the independent check passed; "failed" otherwise.
    pub status: String,
    #[serde(flatten)]
    pub metrics: Option<PlanMetrics>,
    /// Worst dense-check violation per group.
    pub max_violation: std::collections::BTreeMap<String, f64>,
    pub check_passed: bool,
    pub failed_groups: Vec<String>,
    pub stages: Vec<crate::planner::StageRecord>,
    /// Stages of a failed first sequence before the retry (empty when none ran).
    pub retried_stages: Vec<crate::planner::StageRecord>,
    pub solve_time_s: f64,
    pub probability_model: String,
    /// Scope of the arm's collision rows in the stage 5 of this result.
    #[serde(default = "default_scope")]
    pub stage5_arm_collisions: crate::scenario::ArmCollisionScope,
    /// The grasp-window stage 5 (its record, T, STOMP run and failed check groups) when it did
    /// not give the plan and stage 5 ran again with every collision row.
    #[serde(default)]
    pub grasp_window: Option<crate::planner::GraspWindowAttempt>,
    /// With `grasp_window_fallback`: the all-intervals stage 5 tried first, when it gave no
    /// plan and the grasp window then did.
    #[serde(default)]
    pub all_intervals_stage: Option<crate::planner::StageRecord>,
    /// STOMP on the free segments: per segment cost, joint-space path length, peak joint rate
    /// and obstacle clearance before and after, and time; `null` with `--no-stomp`.
    #[serde(default)]
    pub stomp: Option<crate::planner::StompRun>,
    /// The trajectory parametrisation of this result (`paper` or `flat` with its control
    /// points).
    #[serde(default)]
    pub parametrisation: crate::parametrisation::Parametrisation,
}

fn default_scope() -> crate::scenario::ArmCollisionScope {
    crate::scenario::ArmCollisionScope::AllIntervals
}

impl PlanSummary {
    pub fn from_outcome(
        scenario: &str,
        outcome: &crate::planner::PlanOutcome,
        model: &str,
    ) -> Self {
        let (max_violation, failed_groups, check_passed) = match &outcome.check {
            Some(c) => (
                c.groups
                    .iter()
                    .map(|g| (g.group.clone(), g.max_violation))
                    .collect(),
                c.failed_groups().into_iter().map(String::from).collect(),
                c.passed,
            ),
            None => (Default::default(), Vec::new(), false),
        };
        Self {
            scenario: scenario.to_string(),
            method: outcome.method.clone(),
            status: if outcome.succeeded {
                "planned"
            } else {
                "failed"
            }
            .to_string(),
            metrics: outcome.metrics.clone(),
            max_violation,
            check_passed,
            failed_groups,
            stages: outcome.stages.clone(),
            retried_stages: outcome.retried_stages.clone(),
            solve_time_s: outcome.solve_time_s,
            probability_model: model.to_string(),
            stage5_arm_collisions: outcome.stage5_arm_collisions,
            grasp_window: outcome.grasp_window.clone(),
            all_intervals_stage: outcome.all_intervals_stage.clone(),
            stomp: outcome.stomp.clone(),
            parametrisation: outcome
                .trajectory
                .as_ref()
                .map(|t| t.parametrisation)
                .unwrap_or_default(),
        }
    }
}

/// The trajectory file `--out` writes.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TrajectoryFile {
    pub version: u32,
    pub summary: PlanSummary,
    /// The validated scenario the plan solved (robot paths resolved), so that a consumer such as
    /// physics verification knows the part, its pose, the grasp strategy and sigma without the
    /// scenario file.
    pub scenario: crate::scenario::Scenario,
    /// The last stage's polynomial (the NLP's solution).
    pub polynomial: PolynomialTrajectory,
    /// The final trajectory: the polynomial with the STOMP arm nodes of the free segments
    /// (absent when STOMP did not run or its result was not kept). `trajectory.samples` are
    /// sampled from it.
    #[serde(default)]
    pub spliced: Option<crate::trajectory::SplicedTrajectory>,
    pub trajectory: SampledTrajectory,
}
