//! The planned gripper motion relative to the part: joint states interpolated from the plan's
//! samples, the TCP by forward kinematics, expressed in the nominal part frame with times
//! relative to T2, which is how the simulator's sampled palm motion takes it.

use nalgebra::Isometry3;
use plan::output::TrajectorySample;
use robot::{JointVector, RobotModel, DOF};
use serde::{Deserialize, Serialize};
use sim::math::{Pose, Rotation, Vector};
use sim::{ClosingProfile, PalmMotion, SimParams};

use crate::error::{invalid, VerifyError};
use crate::input::PlannedGrasp;

/// What the gripper does after T2, for the simulator's hold period.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum HoldMotion {
    /// The planned motion with the simulator's lift (`SimParams::lift_speed_mps` for
    /// `lift_duration_s`) added on top. The plan has no lift of its own after T2, and the
    /// success label (the same one rho was learned from) requires the part to rise 10 mm.
    #[default]
    PlannedWithLift,
    /// The planned motion exactly as planned: a grasp counts as a success only if the plan
    /// itself happens to lift the part.
    Planned,
}

/// How the planned motion is turned into a palm motion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReplaySettings {
    /// The replay starts this long before T1 (or at t = 0), so that a gripper sweeping in from
    /// the side before closing starts meets the part in the simulation too (s). Default 2.
    pub approach_lead_s: f64,
    /// Spacing of the FK samples handed to the simulator, which interpolates linearly between
    /// them (s). Default 0.002: the simulator's own test shows a 2 ms copy of its constant
    /// approach gives its labels.
    pub step_s: f64,
    pub hold: HoldMotion,
}

impl Default for ReplaySettings {
    fn default() -> Self {
        Self {
            approach_lead_s: 2.0,
            step_s: 0.002,
            hold: HoldMotion::default(),
        }
    }
}

impl ReplaySettings {
    pub fn validate(&self) -> Result<(), VerifyError> {
        if !(self.approach_lead_s.is_finite() && (0.0..=60.0).contains(&self.approach_lead_s)) {
            return Err(invalid(
                "approach_lead_s",
                self.approach_lead_s,
                "0 to 60 s",
            ));
        }
        if !(self.step_s.is_finite() && (1e-4..=0.01).contains(&self.step_s)) {
            return Err(invalid("step_s", self.step_s, "0.0001 to 0.01 s"));
        }
        Ok(())
    }
}

/// A planned grasp ready for the simulator.
#[derive(Debug, Clone)]
pub struct Replay {
    pub motion: PalmMotion,
    pub closing: ClosingProfile,
    /// First and last replayed instants, in trajectory time (s).
    pub from_s: f64,
    pub to_s: f64,
    /// TCP speed along n_g at T2 measured on the replayed poses (m/s): equals the plan's S_g when
    /// the grasp-velocity rows hold.
    pub tcp_speed_at_t2_mps: f64,
}

/// Joint positions at `t_s` by cubic Hermite interpolation of the samples' positions and
/// velocities (exact for polynomials up to degree 3 between samples); held at the ends.
pub fn joint_positions_at(samples: &[TrajectorySample], t_s: f64) -> [f64; DOF] {
    let last = samples.len() - 1;
    if t_s <= samples[0].t_s {
        return samples[0].position;
    }
    if t_s >= samples[last].t_s {
        return samples[last].position;
    }
    let i = samples.partition_point(|s| s.t_s <= t_s).clamp(1, last) - 1;
    let (a, b) = (&samples[i], &samples[i + 1]);
    let h = b.t_s - a.t_s;
    let s = (t_s - a.t_s) / h;
    let (s2, s3) = (s * s, s * s * s);
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    std::array::from_fn(|j| {
        h00 * a.position[j]
            + h10 * h * a.velocity[j]
            + h01 * b.position[j]
            + h11 * h * b.velocity[j]
    })
}

/// The planned TCP poses in the nominal part frame from `approach_lead_s` before T1 to the end
/// of the hold, and the closing profile from T1 and S_c.
pub fn build_replay(
    grasp: &PlannedGrasp,
    robot: &RobotModel,
    settings: &ReplaySettings,
    sim_params: &SimParams,
) -> Result<Replay, VerifyError> {
    settings.validate()?;
    let hold_s = sim_params.lift_duration_s;
    let from_s = (grasp.t1_s - settings.approach_lead_s).max(grasp.samples[0].t_s);
    let to_s = grasp.t2_s + hold_s;
    if from_s >= grasp.t2_s {
        return Err(invalid(
            "T2_s",
            grasp.t2_s,
            "a grasp time after the first sample",
        ));
    }
    let part_inverse = grasp.scenario.part_pose_world().inverse();
    let steps = ((to_s - from_s) / settings.step_s).ceil() as usize;
    let mut times_s = Vec::with_capacity(steps + 1);
    let mut poses = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let t = (from_s + k as f64 * settings.step_s).min(to_s);
        if times_s.last().is_some_and(|&l: &f64| t - grasp.t2_s <= l) {
            continue;
        }
        let q = JointVector::from_column_slice(&joint_positions_at(&grasp.samples, t));
        let mut tcp = part_inverse * robot.tcp_pose(&q);
        if settings.hold == HoldMotion::PlannedWithLift && t > grasp.t2_s {
            tcp.translation.vector.z +=
                sim_params.lift_speed_mps * (t - grasp.t2_s).min(sim_params.lift_duration_s);
        }
        times_s.push(t - grasp.t2_s);
        poses.push(to_sim_pose(&tcp));
    }
    let motion = PalmMotion::sampled(times_s, poses)?;
    let h = 1e-3;
    let speed = (motion.tcp_pose(0.0).translation - motion.tcp_pose(-h).translation).length();
    let closing = ClosingProfile {
        t1_s: grasp.t1_s - grasp.t2_s,
        closing_speed_mps: grasp.closing_speed_mps(),
    };
    Ok(Replay {
        motion,
        closing,
        from_s,
        to_s,
        tcp_speed_at_t2_mps: f64::from(speed) / h,
    })
}

/// nalgebra f64 isometry to the simulator's f32 pose (coordinates near the part, so f32 keeps
/// them to well under a micrometre).
fn to_sim_pose(iso: &Isometry3<f64>) -> Pose {
    let t = iso.translation.vector;
    let q = iso.rotation.quaternion();
    Pose::from_parts(
        Vector::new(t.x as f32, t.y as f32, t.z as f32),
        Rotation::from_xyzw(q.i as f32, q.j as f32, q.k as f32, q.w as f32).normalize(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, q: f64, v: f64) -> TrajectorySample {
        let mut position = [0.0; DOF];
        let mut velocity = [0.0; DOF];
        position[4] = q;
        velocity[4] = v;
        TrajectorySample {
            t_s: t,
            position,
            velocity,
            gripper_opening_m: 0.085,
        }
    }

    #[test]
    fn hermite_is_exact_on_a_cubic_and_holds_at_the_ends() {
        let f = |t: f64| 0.3 - 0.5 * t + 1.2 * t * t - 0.7 * t * t * t;
        let df = |t: f64| -0.5 + 2.4 * t - 2.1 * t * t;
        let samples: Vec<_> = (0..=10)
            .map(|k| {
                let t = k as f64 * 0.1;
                sample(t, f(t), df(t))
            })
            .collect();
        for k in 0..=97 {
            let t = 0.013 + k as f64 * 0.01;
            let q = joint_positions_at(&samples, t)[4];
            assert!((q - f(t)).abs() < 1e-12, "t = {t}: {q} vs {}", f(t));
        }
        assert_eq!(joint_positions_at(&samples, -1.0)[4], f(0.0));
        assert_eq!(joint_positions_at(&samples, 2.0)[4], f(1.0));
    }
}
