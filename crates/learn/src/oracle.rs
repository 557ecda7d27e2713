//! Analytic labellers: success regions known in closed form, for testing the learning against exact
//! distances and probabilities.

use serde::{Deserialize, Serialize};

use crate::{LabelError, Labeller, LabellerInfo, Offset};

/// Success iff the offset lies in an axis-aligned ellipsoid, optionally shrinking as the gripper
/// outruns its closing (the ratio S_g / S_c), which mimics the monotone trends of the physics:
/// non-increasing in S_g, non-decreasing in S_c.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EllipsoidOracle {
    pub center: Offset,
    /// Semi-axes at zero speed ratio.
    pub semi_axes: Offset,
    /// Semi-axes are multiplied by 1 / (1 + (S_g / S_c) / ratio_scale); `None` = speed independent.
    pub ratio_scale: Option<f64>,
}

impl EllipsoidOracle {
    pub fn semi_axes_at(&self, sg_mps: f64, sc_mps: f64) -> Offset {
        let s = match self.ratio_scale {
            Some(k) => 1.0 / (1.0 + (sg_mps / sc_mps) / k),
            None => 1.0,
        };
        Offset {
            dx_m: self.semi_axes.dx_m * s,
            dy_m: self.semi_axes.dy_m * s,
            dphi_rad: self.semi_axes.dphi_rad * s,
        }
    }

    /// (x - c)^T A^-2 (x - c): <= 1 inside.
    pub fn level(&self, sg_mps: f64, sc_mps: f64, o: &Offset) -> f64 {
        let a = self.semi_axes_at(sg_mps, sc_mps);
        ((o.dx_m - self.center.dx_m) / a.dx_m).powi(2)
            + ((o.dy_m - self.center.dy_m) / a.dy_m).powi(2)
            + ((o.dphi_rad - self.center.dphi_rad) / a.dphi_rad).powi(2)
    }

    pub fn is_success(&self, sg_mps: f64, sc_mps: f64, o: &Offset) -> bool {
        self.level(sg_mps, sc_mps, o) <= 1.0
    }
}

impl Labeller for EllipsoidOracle {
    fn label_batch(
        &self,
        sg_mps: f64,
        sc_mps: f64,
        offsets: &[Offset],
    ) -> Result<Vec<bool>, LabelError> {
        if !(sg_mps > 0.0 && sc_mps > 0.0) {
            return Err(LabelError {
                sg_mps,
                sc_mps,
                count: offsets.len(),
                message: "speeds must be > 0".into(),
            });
        }
        Ok(offsets
            .iter()
            .map(|o| self.is_success(sg_mps, sc_mps, o))
            .collect())
    }

    fn describe(&self) -> LabellerInfo {
        LabellerInfo {
            kind: "ellipsoid-oracle".into(),
            part: "analytic".into(),
            strategy: "analytic".into(),
            parameters: serde_json::to_value(self).unwrap_or(serde_json::Value::Null),
        }
    }
}
