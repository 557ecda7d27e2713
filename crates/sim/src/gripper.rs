//! Geometry of the parallel-jaw gripper (Robotiq 2F-85 from its datasheet) and its closing profile.
//!
//! All lengths are in the gripper TCP frame G: origin at the centre between the pads, z the
//! approach direction (palm to fingertips), y the closing direction.

/// Full opening between the pads (m): the 2F-85 stroke.
pub const STROKE_M: f64 = 0.085;
/// Closing speeds the 2F-85 can be commanded to (m/s, rate at which the opening shrinks).
pub const CLOSING_SPEED_RANGE_MPS: (f64, f64) = (0.02, 0.15);
/// Pad size along G x (across the finger) (m).
pub const PAD_WIDTH_M: f64 = 0.022;
/// Pad size along G z (along the approach) (m).
pub const PAD_LENGTH_M: f64 = 0.022;
/// Pad thickness along G y (m).
pub const PAD_THICKNESS_M: f64 = 0.008;
/// Gap between the rear edge of the pads and the palm face (m); the palm face sits
/// `PAD_LENGTH_M / 2 + PALM_GAP_M` behind the TCP.
pub const PALM_GAP_M: f64 = 0.02;
/// Palm block size (x, y, z) (m): as wide as the fully open fingers, 30 mm deep.
pub const PALM_SIZE_M: [f64; 3] = [0.06, STROKE_M + 2.0 * PAD_THICKNESS_M, 0.03];

/// When the fingers close: fully open until `t1_s`, then the opening shrinks at `closing_speed_mps`
/// until the pads stop on the part or meet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosingProfile {
    /// T1, the time closing starts (s).
    pub t1_s: f64,
    /// Rate at which the opening shrinks (m/s), S_c.
    pub closing_speed_mps: f64,
}

impl ClosingProfile {
    /// The profile of SPEC section 1: closing starts so that the opening equals the part width at
    /// the grasp exactly at `t2_s`: T2 - T1 = (stroke - width) / S_c.
    pub fn timed_for_contact_at(t2_s: f64, width_at_grasp_m: f64, closing_speed_mps: f64) -> Self {
        Self {
            t1_s: t2_s - (STROKE_M - width_at_grasp_m) / closing_speed_mps,
            closing_speed_mps,
        }
    }

    /// Commanded opening at time `t_s` (m), what the fingers do when nothing is in their way.
    pub fn opening_m(&self, t_s: f64) -> f64 {
        let closed = (t_s - self.t1_s).max(0.0) * self.closing_speed_mps;
        (STROKE_M - closed).max(0.0)
    }

    /// Commanded rate of change of the opening at `t_s` (m/s, negative while closing). It stays
    /// at -S_c once the pads are stopped, which is what makes them squeeze: the finger motors
    /// push in proportion to the speed they are denied.
    pub fn opening_rate_mps(&self, t_s: f64) -> f64 {
        if t_s >= self.t1_s {
            -self.closing_speed_mps
        } else {
            0.0
        }
    }
}
