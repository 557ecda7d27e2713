//! How the palm (the gripper TCP frame) moves relative to the nominal part during a rollout.

use rapier3d::math::{Pose, Vector};

use crate::error::SimError;

/// A palm motion: the TCP pose at every time, relative to T2 (the planned grasp time), in the
/// nominal part frame (the part at its nominal pose with zero yaw, z up, resting surface at z = 0).
#[derive(Debug, Clone, PartialEq)]
pub enum PalmMotion {
    /// SPEC section 1: the TCP moves along the approach vector at constant speed with a fixed
    /// orientation, passing the grasp pose at T2 = 0. After T2 it keeps moving along n_g at the
    /// same speed and rises at `lift_speed_mps` for `lift_duration_s`, which ends the rollout.
    /// A strategy whose supports stand in the way (the plate's fixture, 24 mm ahead of the lower
    /// finger) sets `hold_advance_m`: the approach speed then falls uniformly to zero over that
    /// distance instead.
    ConstantApproach {
        /// TCP pose at T2.
        grasp_pose: Pose,
        /// Unit approach vector n_g.
        approach: Vector,
        /// S_g (m/s).
        speed_mps: f32,
        /// How far the TCP may still advance along n_g after T2 (m), decelerating uniformly;
        /// `None`: it keeps moving at S_g through the hold.
        hold_advance_m: Option<f32>,
        /// Vertical lift speed (m/s).
        lift_speed_mps: f32,
        /// How long the lift lasts (s).
        lift_duration_s: f32,
    },
    /// A recorded or planned motion: TCP poses at increasing times, interpolated linearly
    /// (rotations by slerp) and held at the ends. The rollout ends at the last sample. Build it
    /// with [`PalmMotion::sampled`].
    Sampled {
        /// Sample times relative to T2 (s), strictly increasing.
        times_s: Vec<f64>,
        /// TCP pose at each time.
        poses: Vec<Pose>,
    },
}

impl PalmMotion {
    /// A sampled motion, checked: at least two samples, finite, strictly increasing times, finite
    /// poses with unit quaternions. Each quaternion is taken with the sign nearer its
    /// predecessor: q and -q are one rotation, but a palm pose whose sign flips between steps
    /// reads as a full turn in one step to the kinematic body (measured: a plan's TCP
    /// orientations converted from rotation matrices flip sign where the matrix's diagonal
    /// vanishes, as at a part yaw of pi/2, and 97% of its verification rollouts knocked the part).
    pub fn sampled(times_s: Vec<f64>, mut poses: Vec<Pose>) -> Result<Self, SimError> {
        if times_s.len() < 2 || times_s.len() != poses.len() {
            return Err(SimError::Invalid {
                field: "times_s",
                reason: format!(
                    "need at least two samples and one pose per time ({} times, {} poses)",
                    times_s.len(),
                    poses.len()
                ),
            });
        }
        if times_s.iter().any(|t| !t.is_finite()) || times_s.windows(2).any(|w| w[1] <= w[0]) {
            return Err(SimError::Invalid {
                field: "times_s",
                reason: "times must be finite and strictly increasing".into(),
            });
        }
        if let Some(i) = poses
            .iter()
            .position(|p| !p.is_finite() || (p.rotation.length() - 1.0).abs() > 1e-3)
        {
            return Err(SimError::Invalid {
                field: "poses",
                reason: format!("pose {i} is not finite or its rotation is not a unit quaternion"),
            });
        }
        for i in 1..poses.len() {
            if poses[i].rotation.dot(poses[i - 1].rotation) < 0.0 {
                poses[i].rotation = -poses[i].rotation;
            }
        }
        Ok(Self::Sampled { times_s, poses })
    }

    /// TCP pose at time `t_s` (relative to T2).
    pub fn tcp_pose(&self, t_s: f64) -> Pose {
        match self {
            PalmMotion::ConstantApproach {
                grasp_pose,
                approach,
                speed_mps,
                hold_advance_m,
                lift_speed_mps,
                lift_duration_s,
            } => {
                let t = t_s as f32;
                let along = match hold_advance_m {
                    Some(d) if t > 0.0 => {
                        // Uniform deceleration from S_g to rest over the distance d.
                        let stop_s = 2.0 * d / speed_mps;
                        let tr = t.min(stop_s);
                        speed_mps * (tr - tr * tr / (2.0 * stop_s))
                    }
                    _ => speed_mps * t,
                };
                let lift_t = t.clamp(0.0, *lift_duration_s);
                let shift = *approach * along + Vector::Z * (lift_speed_mps * lift_t);
                Pose::from_parts(grasp_pose.translation + shift, grasp_pose.rotation)
            }
            PalmMotion::Sampled { times_s, poses } => {
                let i = times_s.partition_point(|t| *t <= t_s);
                if i == 0 {
                    return poses[0];
                }
                if i == times_s.len() {
                    return poses[i - 1];
                }
                let s = (t_s - times_s[i - 1]) / (times_s[i] - times_s[i - 1]);
                poses[i - 1].lerp(&poses[i], s as f32)
            }
        }
    }

    /// An upper bound on the speed of any point within `reach_m` of the TCP (m/s), for the
    /// start-time search.
    pub(crate) fn speed_bound_mps(&self, reach_m: f32) -> f32 {
        match self {
            PalmMotion::ConstantApproach {
                speed_mps,
                lift_speed_mps,
                ..
            } => speed_mps + lift_speed_mps,
            PalmMotion::Sampled { times_s, poses } => times_s
                .windows(2)
                .zip(poses.windows(2))
                .map(|(t, p)| {
                    let linear = (p[1].translation - p[0].translation).length();
                    let angle = p[0].rotation.angle_between(p[1].rotation);
                    (linear + angle * reach_m) / (t[1] - t[0]) as f32
                })
                .fold(0.0, f32::max),
        }
    }

    /// Where the start-time search begins (s): far enough back that the gripper is clear of any
    /// part, or the first sample.
    pub(crate) fn search_from_s(&self) -> f64 {
        match self {
            PalmMotion::ConstantApproach { speed_mps, .. } => -2.0 / f64::from(*speed_mps),
            PalmMotion::Sampled { times_s, .. } => times_s[0],
        }
    }

    /// When the rollout ends (s after T2).
    pub(crate) fn end_s(&self) -> f64 {
        match self {
            PalmMotion::ConstantApproach {
                lift_duration_s, ..
            } => f64::from(*lift_duration_s),
            PalmMotion::Sampled { times_s, .. } => times_s[times_s.len() - 1],
        }
    }

    /// The TCP's speed arriving at T2 (m/s): S_g for the constant approach.
    pub(crate) fn speed_at_t2_mps(&self) -> f64 {
        match self {
            PalmMotion::ConstantApproach { speed_mps, .. } => f64::from(*speed_mps),
            PalmMotion::Sampled { .. } => {
                let h = 1e-3;
                f64::from((self.tcp_pose(0.0).translation - self.tcp_pose(-h).translation).length())
                    / h
            }
        }
    }
}
