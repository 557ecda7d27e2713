//! Inverse kinematics of the TCP pose over the six arm joints with the base held fixed.
//!
//! Levenberg-Marquardt damped least squares on the 6x6 arm Jacobian: the damping grows when a step
//! fails to reduce the pose error and shrinks when it succeeds, so far from the solution it behaves
//! like a short gradient step and near it like Newton's method (quadratic convergence to 1e-12).
//! A fixed list of UR5 configurations (shoulder left/right, elbow up/down, wrist flipped) is tried
//! after the caller's seed, so the result is deterministic.

use nalgebra::{Isometry3, Matrix3, Matrix6, Vector3, Vector6};

use crate::frame::Frame;
use crate::{JointVector, RobotModel, ARM_DOF, ARM_START};

/// Settings of [`RobotModel::solve_arm_ik`], with documented defaults.
#[derive(Clone, Debug)]
pub struct IkSettings {
    /// Converged when the TCP position error is below this (m). Default 1e-12.
    pub position_tolerance_m: f64,
    /// Converged when the TCP orientation error is below this (rad). Default 1e-12.
    pub orientation_tolerance_rad: f64,
    /// Iterations per start. Default 100.
    pub max_iterations: usize,
    /// How many of the built-in restarts to try after the seed fails. Default 8 (all of them).
    pub restarts: usize,
}

impl Default for IkSettings {
    fn default() -> Self {
        Self {
            position_tolerance_m: 1e-12,
            orientation_tolerance_rad: 1e-12,
            max_iterations: 100,
            restarts: 8,
        }
    }
}

/// IK did not find joint values within limits that reach the pose.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IkError {
    #[error("no arm configuration reaches the TCP pose after {attempts} starts: best residual {position_error_m:.3e} m, {orientation_error_rad:.3e} rad")]
    NoSolution {
        attempts: usize,
        position_error_m: f64,
        orientation_error_rad: f64,
    },
}

/// Arm starts tried after the seed (rad): the UR5's eight IK branches, roughly. Public so a
/// caller can enumerate the branches (one IK solve per start, `restarts: 0`).
pub const ARM_IK_STARTS: [[f64; ARM_DOF]; 8] = {
    use std::f64::consts::{FRAC_PI_2 as H, PI};
    [
        [0.0, -1.2, 1.6, -0.4, H, 0.0],
        [0.0, -1.9, -1.6, 0.4, H, 0.0],
        [PI, -1.2, 1.6, -0.4, H, 0.0],
        [PI, -1.9, -1.6, 0.4, H, 0.0],
        [0.0, -1.2, 1.6, -0.4, -H, PI],
        [0.0, -1.9, -1.6, 0.4, -H, PI],
        [H, -1.5, 1.0, -1.0, H, 0.0],
        [-H, -1.5, 1.0, -1.0, H, 0.0],
    ]
};

/// Pose error (position; orientation as a world rotation vector) from `current` to `target`.
fn pose_error(current: &Frame<f64>, target: &Frame<f64>) -> Vector6<f64> {
    let dp = target.translation - current.translation;
    let dr = rotation_log(&(target.rotation * current.rotation.transpose()));
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// Rotation vector of `r` (axis times angle). Uses atan2 of the skew and symmetric parts, which
/// stays accurate at the tiny angles where IK converges (an acos of the trace would not).
pub(crate) fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    let skew = 0.5
        * Vector3::new(
            r[(2, 1)] - r[(1, 2)],
            r[(0, 2)] - r[(2, 0)],
            r[(1, 0)] - r[(0, 1)],
        );
    let sin = skew.norm();
    let cos = 0.5 * (r.trace() - 1.0);
    let angle = sin.atan2(cos);
    if angle < 1e-3 {
        // angle / sin(angle) = 1 + angle^2 / 6 + ...
        skew * (1.0 + angle * angle / 6.0)
    } else if angle < std::f64::consts::FRAC_PI_2 {
        skew * (angle / sin)
    } else {
        // Near pi the skew part vanishes; the axis comes from the symmetric part
        // (R + R^T) / 2 - cos I = (1 - cos) a a^T, its sign from the skew part.
        let sym = 0.5 * (r + r.transpose()) - Matrix3::identity() * cos;
        let k = (0..3)
            .max_by(|&i, &j| sym[(i, i)].total_cmp(&sym[(j, j)]))
            .unwrap_or(0);
        let mut axis = sym.column(k).into_owned().normalize();
        if axis.dot(&skew) < 0.0 {
            axis = -axis;
        }
        axis * angle
    }
}

impl RobotModel {
    /// Arm joint values that put the TCP at `target` with the base at `(x_m, y_m, yaw_rad)`.
    ///
    /// `seed` gives the arm's starting values (e.g. the previous solution). The answer is
    /// wrapped into each joint's limits, nearest to the seed; a pose that cannot be reached
    /// within limits is an [`IkError`], never a best effort.
    pub fn solve_arm_ik(
        &self,
        base: [f64; 3],
        target: &Isometry3<f64>,
        seed: &[f64; ARM_DOF],
        settings: &IkSettings,
    ) -> Result<JointVector<f64>, IkError> {
        let target = Frame::from_isometry(target);
        let mut data = self.data::<f64>();
        let starts =
            std::iter::once(*seed).chain(ARM_IK_STARTS.iter().copied().take(settings.restarts));
        let mut best = (f64::INFINITY, f64::INFINITY);
        let mut attempts = 0;
        for start in starts {
            attempts += 1;
            let mut q = JointVector::zeros();
            q.fixed_rows_mut::<3>(0).copy_from_slice(&base);
            q.fixed_rows_mut::<ARM_DOF>(ARM_START)
                .copy_from_slice(&start);
            let (q, err) = self.levenberg_marquardt(q, &target, settings, &mut data);
            let (ep, er) = (err.fixed_rows::<3>(0).norm(), err.fixed_rows::<3>(3).norm());
            if ep <= settings.position_tolerance_m && er <= settings.orientation_tolerance_rad {
                if let Some(q) = self.wrap_into_limits(q, seed) {
                    return Ok(q);
                }
            }
            if ep + er < best.0 + best.1 {
                best = (ep, er);
            }
        }
        Err(IkError::NoSolution {
            attempts,
            position_error_m: best.0,
            orientation_error_rad: best.1,
        })
    }

    fn levenberg_marquardt(
        &self,
        mut q: JointVector<f64>,
        target: &Frame<f64>,
        settings: &IkSettings,
        data: &mut crate::KinematicsData<f64>,
    ) -> (JointVector<f64>, Vector6<f64>) {
        self.tcp_pose_and_jacobian(&q, data);
        let mut err = pose_error(&data.tcp, target);
        let mut lambda = 1e-3;
        for _ in 0..settings.max_iterations {
            if err.fixed_rows::<3>(0).norm() <= settings.position_tolerance_m
                && err.fixed_rows::<3>(3).norm() <= settings.orientation_tolerance_rad
            {
                break;
            }
            let j: Matrix6<f64> = data
                .jacobian
                .fixed_columns::<ARM_DOF>(ARM_START)
                .into_owned();
            let jt = j.transpose();
            let mut improved = false;
            for _ in 0..10 {
                let lhs = jt * j + Matrix6::identity() * lambda;
                let Some(chol) = lhs.cholesky() else {
                    lambda *= 10.0;
                    continue;
                };
                let mut dq = chol.solve(&(jt * err));
                // Long steps leave the region where the linearisation means anything.
                let norm = dq.norm();
                if norm > 0.5 {
                    dq *= 0.5 / norm;
                }
                let mut trial = q;
                for k in 0..ARM_DOF {
                    trial[ARM_START + k] += dq[k];
                }
                self.tcp_pose_and_jacobian(&trial, data);
                let trial_err = pose_error(&data.tcp, target);
                if trial_err.norm() < err.norm() {
                    q = trial;
                    err = trial_err;
                    lambda = (lambda / 10.0).max(1e-12);
                    improved = true;
                    break;
                }
                lambda *= 10.0;
            }
            if !improved {
                break;
            }
        }
        // Leave `data` describing `q`.
        self.tcp_pose_and_jacobian(&q, data);
        (q, err)
    }

    /// Adds whole turns to revolute joints so each lies within its limits, as close to the seed
    /// as possible; `None` if some joint cannot be brought inside.
    fn wrap_into_limits(
        &self,
        mut q: JointVector<f64>,
        seed: &[f64; ARM_DOF],
    ) -> Option<JointVector<f64>> {
        use std::f64::consts::TAU;
        for k in 0..ARM_DOF {
            let info = &self.joints()[ARM_START + k];
            let v = q[ARM_START + k];
            // Candidate equal angles v + n * 2 pi, nearest the seed first.
            let n0 = ((seed[k] - v) / TAU).round();
            let candidate = [n0, n0 - 1.0, n0 + 1.0, n0 - 2.0, n0 + 2.0]
                .iter()
                .map(|n| v + n * TAU)
                .filter(|a| *a >= info.lower && *a <= info.upper)
                .min_by(|a, b| (a - seed[k]).abs().total_cmp(&(b - seed[k]).abs()))?;
            q[ARM_START + k] = candidate;
        }
        Some(q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_error_is_zero_at_the_target_and_signed_toward_it() {
        let a = Frame {
            rotation: Matrix3::identity(),
            translation: Vector3::new(1.0, 2.0, 3.0),
        };
        assert_eq!(pose_error(&a, &a), Vector6::zeros());
        let b = Frame {
            rotation: *nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3).matrix(),
            translation: Vector3::new(1.5, 2.0, 3.0),
        };
        let e = pose_error(&a, &b);
        assert!((e - Vector6::new(0.5, 0.0, 0.0, 0.0, 0.0, 0.3)).norm() < 1e-12);
    }

    #[test]
    fn rotation_log_is_exact_from_tiny_to_large_angles() {
        let axis = nalgebra::Unit::new_normalize(Vector3::new(0.3, -0.5, 0.8));
        for angle in [
            1e-14,
            1e-9,
            1e-4,
            0.1,
            1.0,
            3.0,
            std::f64::consts::PI - 2.7e-6,
        ] {
            let r = *nalgebra::Rotation3::from_axis_angle(&axis, angle).matrix();
            let v = rotation_log(&r);
            assert!(
                (v - axis.into_inner() * angle).norm() <= 1e-15 + 1e-12 * angle,
                "{angle}"
            );
        }
    }
}
