//! How the palm (the gripper TCP frame) moves relative to the nominal part during a rollout.

use rapier3d::math::{Pose, Vector};

/// A palm motion: the TCP pose at every time, relative to T2, in the nominal part frame.
///
/// Kept as an enum so that a planned gripper motion can later be replayed beside the SPEC's
/// constant-speed approach without touching the rollout loop, which only asks for poses and a
/// speed bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PalmMotion {
    /// SPEC section 1: the TCP moves along the approach vector at constant speed with a fixed
    /// orientation, passing the grasp pose at T2 = 0. After T2 it keeps moving along n_g while
    /// its speed ramps down to zero over `stop_time_s`, and rises at `lift_speed_mps` for
    /// `lift_duration_s`. (Running on at full speed would drive the lower finger of a plate grasp
    /// into the plate's fixture a few millimetres past the grasp pose.)
    ConstantApproach {
        /// TCP pose at T2.
        grasp_pose: Pose,
        /// Unit approach vector n_g.
        approach: Vector,
        /// S_g (m/s).
        speed_mps: f32,
        /// Time over which the approach speed ramps down to zero after T2 (s).
        stop_time_s: f32,
        /// Vertical lift speed (m/s).
        lift_speed_mps: f32,
        /// How long the lift lasts (s).
        lift_duration_s: f32,
    },
}

impl PalmMotion {
    /// TCP pose at time `t_s` (relative to T2).
    pub fn tcp_pose(&self, t_s: f64) -> Pose {
        match *self {
            PalmMotion::ConstantApproach {
                grasp_pose,
                approach,
                speed_mps,
                stop_time_s,
                lift_speed_mps,
                lift_duration_s,
            } => {
                let t = t_s as f32;
                let along = if t <= 0.0 {
                    speed_mps * t
                } else {
                    let tr = t.min(stop_time_s);
                    speed_mps * (tr - tr * tr / (2.0 * stop_time_s))
                };
                let lift_t = t.clamp(0.0, lift_duration_s);
                let shift = approach * along + Vector::Z * (lift_speed_mps * lift_t);
                Pose::from_parts(grasp_pose.translation + shift, grasp_pose.rotation)
            }
        }
    }

    /// An upper bound on the TCP's linear speed before T2 (m/s), for the start-time search. The
    /// palm does not rotate.
    pub fn approach_speed_bound_mps(&self) -> f32 {
        match *self {
            PalmMotion::ConstantApproach { speed_mps, .. } => speed_mps,
        }
    }
}
