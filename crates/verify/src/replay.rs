//! The planned gripper motion relative to the part: joint states interpolated from the plan's
//! samples, the TCP by forward kinematics, expressed in the nominal part frame with times
//! relative to T2, which is how the simulator's sampled palm motion takes it.

use nalgebra::Isometry3;
use plan::output::TrajectorySample;
use robot::{JointVector, RobotModel, DOF};
use serde::{Deserialize, Serialize};
use sim::math::{Pose, Rotation, Vector};
use sim::{ClosingProfile, PalmMotion, SimParams};

use plan::part_clearance::GRIPPER_BOXES_G;
use plan::scenario::PartKind;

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
    /// The replay starts at least this long before T1 (or at t = 0), so that a gripper
    /// sweeping in from the side before closing starts meets the part in the simulation too
    /// (s). Default 2.
    pub approach_lead_s: f64,
    /// The replay starts earlier still, before the first instant at which the gripper comes
    /// within reach of a part offset by up to this many sigma_r (see [`replay_start_s`]), so
    /// that nothing the gripper does near the part goes unsimulated. Default 4 (a position
    /// offset beyond 4 sigma_r has probability exp(-8) = 3e-4).
    pub offset_sigmas: f64,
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
            offset_sigmas: 4.0,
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
        if !(self.offset_sigmas.is_finite() && (0.0..=10.0).contains(&self.offset_sigmas)) {
            return Err(invalid("offset_sigmas", self.offset_sigmas, "0 to 10"));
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

/// How far the TCP can be from the part frame's origin while the gripper still touches the
/// part (m): the farthest corner of the simulator's pads and palm (fully open) from the TCP,
/// plus the farthest corner of the part's bounding box from its origin, plus the position
/// offset covered.
pub fn contact_reach_m(part: PartKind, offset_m: f64) -> f64 {
    let farthest = |(c, h): ([f64; 3], [f64; 3])| {
        (0..8)
            .map(|corner| {
                let p: [f64; 3] =
                    std::array::from_fn(|k| c[k] + if corner >> k & 1 == 1 { h[k] } else { -h[k] });
                (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
            })
            .fold(0.0, f64::max)
    };
    let gripper = GRIPPER_BOXES_G
        .into_iter()
        .map(farthest)
        .fold(0.0, f64::max);
    gripper + farthest(part.bounding_box_in_part_m()) + offset_m
}

/// Where the replay starts: `lead_from_s` (T1 - `approach_lead_s`), unless the gripper comes
/// within `reach_m` of the part before it; then the sample before the first such instant (the
/// first sample if the trajectory starts within reach). `tcp_distance_m[i]` is the TCP's distance
/// to the part's origin at `sample_times_s[i]`. Why the first and not the last approach: a
/// gripper that passes the part, leaves and comes back may knock it on the first pass.
pub fn replay_start_s(
    sample_times_s: &[f64],
    tcp_distance_m: &[f64],
    reach_m: f64,
    lead_from_s: f64,
) -> f64 {
    let first_near = sample_times_s
        .iter()
        .zip(tcp_distance_m)
        .take_while(|(&t, _)| t < lead_from_s)
        .position(|(_, &d)| d <= reach_m);
    match first_near {
        None => lead_from_s,
        Some(i) => sample_times_s[i.saturating_sub(1)],
    }
}

/// The planned TCP poses in the nominal part frame from [`replay_start_s`] (at least
/// `approach_lead_s` before T1) to the end of the hold, and the closing profile from T1 and S_c.
pub fn build_replay(
    grasp: &PlannedGrasp,
    robot: &RobotModel,
    settings: &ReplaySettings,
    sim_params: &SimParams,
) -> Result<Replay, VerifyError> {
    settings.validate()?;
    let hold_s = sim_params.lift_duration_s;
    let part_inverse = grasp.scenario.part_pose_world().inverse();
    let tcp_in_part =
        |q: &[f64; DOF]| part_inverse * robot.tcp_pose(&JointVector::from_column_slice(q));
    let lead_from_s = (grasp.t1_s - settings.approach_lead_s).max(grasp.samples[0].t_s);
    let reach_m = contact_reach_m(
        grasp.scenario.part.kind,
        settings.offset_sigmas * grasp.scenario.uncertainty.sigma_r_m,
    );
    let (times_s, tcp_m): (Vec<f64>, Vec<_>) = grasp
        .samples
        .iter()
        .take_while(|s| s.t_s < lead_from_s)
        .map(|s| (s.t_s, tcp_in_part(&s.position).translation.vector))
        .unzip();
    let distances_m: Vec<f64> = tcp_m.iter().map(|p| p.norm()).collect();
    // Between two samples the TCP comes no closer than the nearer of them minus the travel
    // between them: the largest such travel widens the reach.
    let travel_m = tcp_m
        .windows(2)
        .map(|w| (w[1] - w[0]).norm())
        .fold(0.0, f64::max);
    let from_s = replay_start_s(&times_s, &distances_m, reach_m + travel_m, lead_from_s);
    let to_s = grasp.t2_s + hold_s;
    if from_s >= grasp.t2_s {
        return Err(invalid(
            "T2_s",
            grasp.t2_s,
            "a grasp time after the first sample",
        ));
    }
    let steps = ((to_s - from_s) / settings.step_s).ceil() as usize;
    let mut times_s = Vec::with_capacity(steps + 1);
    let mut poses = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let t = (from_s + k as f64 * settings.step_s).min(to_s);
        if times_s.last().is_some_and(|&l: &f64| t - grasp.t2_s <= l) {
            continue;
        }
        let mut tcp = tcp_in_part(&joint_positions_at(&grasp.samples, t));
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

    /// The reach is the farthest gripper corner (the palm's, (30, 50.5, -61) mm from the TCP)
    /// plus the farthest part corner (P1: (20, 20, 80) mm from its origin) and the offset.
    #[test]
    fn contact_reach_adds_the_farthest_corners_and_the_offset() {
        let palm = (0.030f64.powi(2) + 0.0505f64.powi(2) + 0.061f64.powi(2)).sqrt();
        let p1 = (0.020f64.powi(2) + 0.020f64.powi(2) + 0.080f64.powi(2)).sqrt();
        let reach = contact_reach_m(PartKind::P1, 0.028);
        assert!((reach - (palm + p1 + 0.028)).abs() < 1e-12, "{reach}");
        assert!(contact_reach_m(PartKind::P2, 0.0) > contact_reach_m(PartKind::P1, 0.0));
    }

    /// The replay starts at T1 - lead unless the gripper is within reach earlier, and then
    /// before its first approach, also when it left again.
    #[test]
    fn replay_starts_before_the_first_approach_within_reach() {
        let times: Vec<f64> = (0..=500).map(|k| k as f64 * 0.01).collect();
        let far = vec![1.0; times.len()];
        assert_eq!(replay_start_s(&times, &far, 0.2, 3.0), 3.0);
        let mut passes = far.clone();
        for d in &mut passes[100..=150] {
            *d = 0.15;
        }
        assert_eq!(replay_start_s(&times, &passes, 0.2, 3.0), times[99]);
        assert_eq!(replay_start_s(&times, &passes, 0.1, 3.0), 3.0);
        let mut from_start = far.clone();
        from_start[0] = 0.05;
        assert_eq!(replay_start_s(&times, &from_start, 0.2, 3.0), 0.0);
        let mut late = far;
        for d in &mut late[300..] {
            *d = 0.05;
        }
        assert_eq!(replay_start_s(&times, &late, 0.2, 3.0), 3.0);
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
