//! The grasp strategy as data: where the gripper TCP must be, relative to the part, at the grasp,
//! and the direction it comes from.

use rapier3d::math::{Pose, Rotation, Vector};
use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::part::BuiltinPart;

/// Approach vector and grasp pose of a grasp strategy, in the part frame P.
///
/// The simulator places the nominal part with zero yaw, so B and P have the same axes there and
/// `approach_b` is n_g in B as SPEC section 5 defines it (the part's x axis for P1-P3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspStrategy {
    /// Approach vector n_g: the gripper moves along it at S_g (unit vector, not vertical).
    pub approach_b: [f64; 3],
    /// TCP (centre between the pads) at the grasp, in P (m).
    pub tcp_position_p_m: [f64; 3],
    /// Gripper z axis (palm to fingertips) at the grasp, in P (unit vector).
    pub tcp_z_axis_p: [f64; 3],
    /// Gripper y axis (finger closing direction) at the grasp, in P (unit vector, orthogonal to z).
    /// This is what sets the roll: fingers closing horizontally (P1, P2) or across a plate (P3).
    pub tcp_y_axis_p: [f64; 3],
    /// During the hold the gripper keeps moving along n_g at S_g while it lifts (SPEC section 1).
    /// Where a support stands in the way, this is how far it may still advance after T2 (m),
    /// decelerating uniformly to rest. Absent (the default): it never slows down.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_advance_m: Option<f64>,
}

/// P3's lower finger ends 34 mm short of the plate's centre at the grasp (TCP 45 mm back, pad
/// half-length 11 mm), 24 mm before the 20 mm fixture: kept moving, it strikes the fixture before
/// the lift (0.12 m/s) raises it over the fixture's top. It may advance 4 mm, so it still clears
/// the fixture when the part lies up to 20 mm nearer than nominal (about 17 mm at 15 deg of yaw,
/// where the fixture's corner turns toward the finger).
const P3_HOLD_ADVANCE_M: f64 = 0.004;

impl GraspStrategy {
    /// The side grasps of SPEC section 5 and the helper conventions.
    pub fn builtin(part: BuiltinPart) -> Self {
        let (tcp, y_axis, hold_advance_m) = match part {
            BuiltinPart::P1 => ([0.0, 0.0, 0.040], [0.0, 1.0, 0.0], None),
            BuiltinPart::P2 => ([0.0, 0.0, 0.050], [0.0, 1.0, 0.0], None),
            BuiltinPart::P3 => (
                [-0.045, 0.0, 0.004],
                [0.0, 0.0, 1.0],
                Some(P3_HOLD_ADVANCE_M),
            ),
        };
        Self {
            approach_b: [1.0, 0.0, 0.0],
            tcp_position_p_m: tcp,
            tcp_z_axis_p: [1.0, 0.0, 0.0],
            tcp_y_axis_p: y_axis,
            hold_advance_m,
        }
    }

    /// Checks the axes (unit, orthogonal, approach not vertical) and the position (finite, within
    /// 1 m of the part).
    pub fn validate(&self) -> Result<(), SimError> {
        let unit = |field: &'static str, v: [f64; 3]| -> Result<(), SimError> {
            let n = norm(v);
            if n.is_finite() && (n - 1.0).abs() < 1e-3 {
                Ok(())
            } else {
                Err(SimError::Invalid {
                    field,
                    reason: format!("{v:?} must be a unit vector (length {n})"),
                })
            }
        };
        unit("approach_b", self.approach_b)?;
        unit("tcp_z_axis_p", self.tcp_z_axis_p)?;
        unit("tcp_y_axis_p", self.tcp_y_axis_p)?;
        if dot(self.tcp_z_axis_p, self.tcp_y_axis_p).abs() > 1e-3 {
            return Err(SimError::Invalid {
                field: "tcp_y_axis_p",
                reason: "must be orthogonal to tcp_z_axis_p".into(),
            });
        }
        let horizontal = self.approach_b[0].hypot(self.approach_b[1]);
        if horizontal < 0.1 {
            return Err(SimError::Invalid {
                field: "approach_b",
                reason: "must not be (nearly) vertical: offsets dx, dy are taken along it and to \
                         its left"
                    .into(),
            });
        }
        if self
            .tcp_position_p_m
            .iter()
            .any(|c| !c.is_finite() || c.abs() > 1.0)
        {
            return Err(SimError::Invalid {
                field: "tcp_position_p_m",
                reason: format!("{:?} must be finite and within 1 m", self.tcp_position_p_m),
            });
        }
        if let Some(d) = self.hold_advance_m {
            if !(d.is_finite() && d > 0.0 && d <= 1.0) {
                return Err(SimError::OutOfRange {
                    field: "hold_advance_m",
                    value: d,
                    allowed: "more than 0, at most 1 m",
                });
            }
        }
        Ok(())
    }

    /// The TCP pose at the grasp, in P (call `validate` first).
    pub fn tcp_pose_p(&self) -> Pose {
        let z = vec3(self.tcp_z_axis_p).normalize();
        let y = (vec3(self.tcp_y_axis_p) - z * vec3(self.tcp_y_axis_p).dot(z)).normalize();
        let x = y.cross(z);
        let rotation = Rotation::from_mat3(&rapier3d::math::Matrix::from_cols(x, y, z));
        Pose::from_parts(vec3(self.tcp_position_p_m), rotation)
    }

    /// Unit approach vector.
    pub fn approach(&self) -> Vector {
        vec3(self.approach_b).normalize()
    }
}

pub(crate) fn vec3(v: [f64; 3]) -> Vector {
    Vector::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

fn norm(v: [f64; 3]) -> f64 {
    dot(v, v).sqrt()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
