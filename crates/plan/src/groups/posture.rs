//! The arm's carry posture at T (a departure from the paper; crate README, "Stage 5 and its
//! seed").
//!
//! Stages 1-4 carry no collision rows, and after T2 nothing but the joint limits and rates
//! constrains the arm, so their results fold the arm through itself or into the base at T
//! (measured: case 1 shoulder - forearm -0.089 m, case 6 shoulder - wrist 2 -0.100 m), which
//! stage 5 then has to undo. These rows hold chosen arm joints at T within a band of a known
//! collision-free posture (the start's), so every stage ends the depart near it.

use super::point::POINT_CHECK_TOLERANCE;
use super::{rows_at_end, ConstraintGroup, PointRows};
use crate::parametrisation::{DecisionLayout, SampleTime, DOF};
use crate::trajectory::JointTrajectory;

/// |theta_k(T) - posture_k| <= band for each arm joint k in `joints` (0-based arm indices, so
/// DOF 3 + k), and with `at_rest` thetadot_k(T) = 0 for the same joints.
pub struct DepartPosture {
    posture_rad: [f64; 6],
    joints: Vec<usize>,
    band_rad: f64,
    at_rest: bool,
    layout: DecisionLayout,
}

impl DepartPosture {
    /// `joints` must be distinct arm indices below 6 and `band_rad` non-negative (the
    /// scenario validates both).
    pub fn new(
        posture_rad: [f64; 6],
        joints: Vec<usize>,
        band_rad: f64,
        at_rest: bool,
        layout: DecisionLayout,
    ) -> Self {
        assert!(joints.iter().all(|&k| k < 6), "arm joint index below 6");
        assert!(band_rad >= 0.0, "non-negative band");
        Self {
            posture_rad,
            joints,
            band_rad,
            at_rest,
            layout,
        }
    }

    /// Row values at the final state (q, qd), with their partials when `out` is given.
    fn rows_at(&self, q: &[f64; DOF], qd: &[f64; DOF], out: &mut PointRows) {
        let n = self.joints.len();
        for (r, &k) in self.joints.iter().enumerate() {
            out.values[r] = q[3 + k];
            out.d_q[r][3 + k] = 1.0;
            if self.at_rest {
                out.values[n + r] = qd[3 + k];
                out.d_qd[n + r][3 + k] = 1.0;
            }
        }
    }
}

impl ConstraintGroup for DepartPosture {
    fn name(&self) -> &str {
        "depart_posture"
    }
    fn num_rows(&self) -> usize {
        self.joints.len() * if self.at_rest { 2 } else { 1 }
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let n = self.joints.len();
        for (r, &k) in self.joints.iter().enumerate() {
            lower[r] = self.posture_rad[k] - self.band_rad;
            upper[r] = self.posture_rad[k] + self.band_rad;
            if self.at_rest {
                lower[n + r] = 0.0;
                upper[n + r] = 0.0;
            }
        }
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let l = &self.layout;
        let end = SampleTime::at_end();
        let cols = |k: usize| {
            let mut c = l.columns(3 + k, &end);
            c.extend(l.time_columns());
            c.sort_unstable();
            c.dedup();
            c
        };
        let mut rows: Vec<Vec<usize>> = self.joints.iter().map(|&k| cols(k)).collect();
        if self.at_rest {
            rows.extend(self.joints.iter().map(|&k| cols(k)));
        }
        rows
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        rows_at_end(
            &self.layout,
            x,
            |q, qd, rows| self.rows_at(q, qd, rows),
            values,
            jacobian,
        );
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, _rate_hz: f64) -> f64 {
        // The trajectory's own final state, in rad and rad/s (not the decision vector).
        let (q, qd) = trajectory.state(trajectory.duration_s());
        self.joints
            .iter()
            .map(|&k| {
                let off = ((q[3 + k] - self.posture_rad[k]).abs() - self.band_rad).max(0.0);
                if self.at_rest {
                    off.max(qd[3 + k].abs())
                } else {
                    off
                }
            })
            .fold(0.0, f64::max)
    }
    fn check_tolerance(&self) -> f64 {
        POINT_CHECK_TOLERANCE
    }
}
