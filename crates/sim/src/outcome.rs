//! What a rollout reports: the label and the measured quantities it came from, and the optional
//! per-step trace.

use serde::{Deserialize, Serialize};

/// Offset of the actual part from its nominal pose, in the approach frame (SPEC section 1).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PartOffset {
    /// Along the approach vector n_g (m) (its horizontal direction).
    pub dx_m: f64,
    /// To the left of n_g, z up (m).
    pub dy_m: f64,
    /// Yaw, counter-clockwise seen from above, about the part frame's vertical axis (rad).
    pub dphi_rad: f64,
}

impl PartOffset {
    /// An offset from its three components.
    pub fn new(dx_m: f64, dy_m: f64, dphi_rad: f64) -> Self {
        Self {
            dx_m,
            dy_m,
            dphi_rad,
        }
    }
}

/// The label of a rollout: success or the way it failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutcomeKind {
    /// Grasped at the grasp time (both pads pressing on it at T2 + settle), still held and lifted
    /// at the end of the hold, and moved less than the slip threshold relative to the gripper in
    /// between.
    Success,
    /// The gripper struck the table or the fixture (a crash, whatever became of the part), or the
    /// part was not grasped and the gripper pushed or tipped it (moved or tilted past the knock
    /// thresholds by the grasp time).
    Knocked,
    /// Not grasped, and the part stayed where it was: the pads closed beside it or on nothing.
    Missed,
    /// Grasped, held and lifted at the end, but it moved more than the slip threshold relative to
    /// the gripper after the grasp.
    Slipped,
    /// Grasped at the grasp time but no longer held and lifted at the end of the hold.
    Dropped,
}

/// Result of one rollout. Times are relative to T2 (the grasp pose time), so T1 is negative.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RolloutOutcome {
    /// `outcome == Success`.
    pub success: bool,
    /// The label.
    pub outcome: OutcomeKind,
    /// Gripper speed along n_g (m/s).
    pub sg_mps: f64,
    /// Closing speed (m/s).
    pub sc_mps: f64,
    /// The part offset simulated.
    pub offset: PartOffset,
    /// Both pads pressed on the part at the grasp time (T2 + settle).
    pub grasped: bool,
    /// A pad pushed on the table or fixture, or the palm overlapped one.
    pub struck_support: bool,
    /// How far the part's origin had moved from where it lay, at the grasp time (m).
    pub part_displacement_m: f64,
    /// How far the part had tilted from upright, at the grasp time (rad).
    pub part_tilt_rad: f64,
    /// Largest motion of a part-fixed point relative to the gripper from the grasp time on (m).
    pub slip_m: f64,
    /// Rise of the part's origin at the last simulated step (m).
    pub lift_m: f64,
    /// Opening between the pads at the last simulated step (m).
    pub final_gap_m: f64,
    /// Mean contact force of the two pads on the part at the last simulated step (N).
    pub grip_force_n: f64,
    /// T1 = -(stroke - width) / S_c (s).
    pub t1_s: f64,
    /// Time fully open to fully shut, stroke / S_c (the paper's grasp time), for comparison (s).
    pub full_closure_s: f64,
    /// Time the simulation started: the first moment the gripper came within the start clearance
    /// of the part (s).
    pub start_s: f64,
    /// Time of the last simulated step (s).
    pub end_s: f64,
    /// Physics steps simulated.
    pub steps: u32,
    /// The rollout stopped before the end of the hold because its label was decided: the gripper
    /// struck a support, or the part was not grasped at the grasp time.
    pub stopped_early: bool,
}

/// A rigid pose as plain numbers, for files.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseRecord {
    /// Position (m).
    pub position_m: [f32; 3],
    /// Orientation as a unit quaternion (x, y, z, w).
    pub rotation_xyzw: [f32; 4],
}

impl From<&rapier3d::math::Pose> for PoseRecord {
    fn from(p: &rapier3d::math::Pose) -> Self {
        Self {
            position_m: p.translation.to_array(),
            rotation_xyzw: p.rotation.to_array(),
        }
    }
}

/// State of the scene after one physics step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TraceFrame {
    /// Time relative to T2 (s).
    pub t_s: f64,
    /// Part frame P in the world.
    pub part: PoseRecord,
    /// Gripper TCP frame G (the palm body) in the world.
    pub palm: PoseRecord,
    /// The two finger bodies (origin at the pad's inner face centre): +y side first.
    pub fingers: [PoseRecord; 2],
    /// Opening between the pads (m).
    pub opening_m: f64,
    /// Contact force of each pad on the part (N).
    pub pad_forces_n: [f64; 2],
}

/// Per-step trace of one rollout (a file format: `version` 1). The world frame is the nominal
/// part frame: z up, the table top at z = 0 (or the fixture top for a part on a fixture).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Format version, 1.
    pub version: u32,
    /// Part name.
    pub part: String,
    /// Physics timestep (s).
    pub dt_s: f64,
    /// Every step, in order.
    pub frames: Vec<TraceFrame>,
    /// The rollout's result.
    pub outcome: RolloutOutcome,
}
