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
    /// This report with one more group's result.
    pub fn with(mut self, group: GroupCheck) -> Self {
        self.passed &= group.passed;
        self.groups.push(group);
        self
    }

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

/// Name of the check that [`continuity_check`] reports.
pub const CONTINUITY: &str = "continuity";

/// The motion between neighbouring points of the dense grid, by finite differences of the
/// positions alone: the base's displacement over a step within `base_speed_mps` x dt and each
/// of the yaw and the six arm joints within `rate_limit_radps` x dt (the yaw's step wrapped to
/// (-pi, pi], since headings 2 pi apart are one pose). Every other group reads rates from the
/// trajectory's derivatives, which cannot see a jump in the positions: the flat base's heading
/// is the direction of travel, so where the base stops and reverses along a straight line it
/// flips by pi at one instant while its yaw-rate formula stays 0 on both sides (measured:
/// flat case 6 with the learned model passed every other group and verified 0 of 1000, the
/// replayed gripper sweeping at 38 m/s). The violation is the largest finite-difference rate
/// beyond its limit as a fraction of that limit; `tolerance` is that fraction's allowance.
pub fn continuity_check(
    trajectory: &dyn JointTrajectory,
    rate_hz: f64,
    base_speed_mps: f64,
    rate_limit_radps: f64,
    tolerance: f64,
) -> GroupCheck {
    let duration = trajectory.duration_s();
    let steps = (duration * rate_hz).ceil().max(1.0) as usize;
    let dt = duration / steps as f64;
    let mut worst = 0.0f64;
    let mut previous = trajectory.state(0.0).0;
    for k in 1..=steps {
        let q = trajectory.state(k as f64 * dt).0;
        if q.iter().any(|v| !v.is_finite()) {
            // f64::max would skip a NaN: a non-finite position fails the check outright.
            worst = f64::INFINITY;
            break;
        }
        let moved = (q[0] - previous[0]).hypot(q[1] - previous[1]);
        worst = worst.max(moved / dt / base_speed_mps - 1.0);
        let yaw = (q[2] - previous[2] + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        worst = worst.max(yaw.abs() / dt / rate_limit_radps - 1.0);
        for j in 3..q.len() {
            worst = worst.max((q[j] - previous[j]).abs() / dt / rate_limit_radps - 1.0);
        }
        previous = q;
    }
    let max_violation = worst.max(0.0);
    GroupCheck {
        group: CONTINUITY.to_string(),
        max_violation,
        tolerance,
        passed: max_violation <= tolerance,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parametrisation::{Timing, DOF};

    /// Positions given as a function of time (velocities are not read by the check).
    struct Path<F: Fn(f64) -> [f64; DOF] + Send + Sync>(F);

    impl<F: Fn(f64) -> [f64; DOF] + Send + Sync> JointTrajectory for Path<F> {
        fn timing(&self) -> Timing {
            Timing {
                duration_s: 10.0,
                t1_s: 4.0,
                t2_s: 4.5,
                sg_mps: 0.1,
            }
        }
        fn state(&self, t_s: f64) -> ([f64; DOF], [f64; DOF]) {
            ((self.0)(t_s), [0.0; DOF])
        }
    }

    const V: f64 = 2.0;
    const W: f64 = std::f64::consts::PI;

    fn check(path: impl Fn(f64) -> [f64; DOF] + Send + Sync) -> GroupCheck {
        continuity_check(&Path(path), 1000.0, V, W, 0.01)
    }

    /// Smooth motion at 90% of every limit passes with no violation; the base at 1.1 x its
    /// speed, a joint at 1.05 x its rate fail by those fractions; a pi flip of the heading
    /// fails, a 2 pi jump (the same pose) does not.
    #[test]
    fn continuity_sees_position_jumps_and_finite_difference_rates() {
        let smooth = |t: f64| {
            let mut q = [0.0; DOF];
            q[0] = 0.9 * V * t * 0.6;
            q[1] = 0.9 * V * t * 0.8;
            for (j, v) in q.iter_mut().enumerate().skip(2) {
                *v = 0.9 * W * (t + j as f64).sin();
            }
            q
        };
        let c = check(smooth);
        assert!(c.passed && c.max_violation == 0.0, "{c:?}");

        let fast_base = check(|t| [1.1 * V * t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert!(!fast_base.passed);
        assert!(
            (fast_base.max_violation - 0.1).abs() < 1e-9,
            "{fast_base:?}"
        );
        let fast_joint = check(|t| [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.05 * W * t, 0.0, 0.0]);
        assert!(
            (fast_joint.max_violation - 0.05).abs() < 1e-9,
            "{fast_joint:?}"
        );

        let step = |jump: f64| {
            move |t: f64| {
                let mut q = [0.0; DOF];
                q[2] = 0.3 + if t > 4.5003 { jump } else { 0.0 };
                q
            }
        };
        let flipped = check(step(-std::f64::consts::PI));
        assert!(!flipped.passed, "{flipped:?}");
        assert!(flipped.max_violation > 900.0, "{flipped:?}");
        let wrapped = check(step(std::f64::consts::TAU));
        assert!(wrapped.passed, "{wrapped:?}");
        let nan = check(|t| [if t > 5.0 { f64::NAN } else { 0.0 }; DOF]);
        assert!(!nan.passed);
    }
}
