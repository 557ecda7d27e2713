//! Part offsets and the box they are sampled from.
//!
//! The active learner, the classifier and the success depth all work in the *scaled* offset space:
//! each axis of the sampling box mapped to [-1, 1] (SPEC section 2). Distances are measured there,
//! so that a millimetre and a degree are comparable through the ranges the user chose.

use serde::{Deserialize, Serialize};

use crate::LearnError;

/// Offset of the actual part from its nominal pose, in the approach frame (dx along n_g, dy to its
/// left, dphi counter-clockwise seen from above).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Offset {
    pub dx_m: f64,
    pub dy_m: f64,
    pub dphi_rad: f64,
}

/// A point of the scaled offset space, each coordinate in [-1, 1] inside the sampling box.
pub type ScaledPoint = [f64; 3];

/// Half-widths of the sampling box: offsets are sampled in [-dx_max_m, dx_max_m] x ... .
///
/// The box must contain the whole success region: offsets outside it count as failures when a
/// probability is computed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OffsetBounds {
    pub dx_max_m: f64,
    pub dy_max_m: f64,
    pub dphi_max_rad: f64,
}

impl OffsetBounds {
    /// +-40 mm, +-40 mm, +-50 deg: 3.3 standard deviations of SPEC's high uncertainty (12 mm,
    /// 15 deg), so at most ~0.3% of that Gaussian falls outside the box (and counts as failure).
    pub const DEFAULT: OffsetBounds = OffsetBounds {
        dx_max_m: 0.040,
        dy_max_m: 0.040,
        dphi_max_rad: 50.0 * std::f64::consts::PI / 180.0,
    };

    /// Validated constructor: every half-width finite and positive.
    pub fn new(dx_max_m: f64, dy_max_m: f64, dphi_max_rad: f64) -> Result<Self, LearnError> {
        for (field, value) in [
            ("dx_max_m", dx_max_m),
            ("dy_max_m", dy_max_m),
            ("dphi_max_rad", dphi_max_rad),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(LearnError::InvalidParameter {
                    field,
                    value: value.to_string(),
                    allowed: "finite and > 0",
                });
            }
        }
        if dphi_max_rad > std::f64::consts::PI {
            return Err(LearnError::InvalidParameter {
                field: "dphi_max_rad",
                value: dphi_max_rad.to_string(),
                allowed: "(0, pi]",
            });
        }
        Ok(Self {
            dx_max_m,
            dy_max_m,
            dphi_max_rad,
        })
    }

    pub fn validate(&self) -> Result<(), LearnError> {
        Self::new(self.dx_max_m, self.dy_max_m, self.dphi_max_rad).map(|_| ())
    }

    fn half_widths(&self) -> [f64; 3] {
        [self.dx_max_m, self.dy_max_m, self.dphi_max_rad]
    }

    pub fn scale(&self, offset: &Offset) -> ScaledPoint {
        let h = self.half_widths();
        [
            offset.dx_m / h[0],
            offset.dy_m / h[1],
            offset.dphi_rad / h[2],
        ]
    }

    pub fn unscale(&self, p: &ScaledPoint) -> Offset {
        let h = self.half_widths();
        Offset {
            dx_m: p[0] * h[0],
            dy_m: p[1] * h[1],
            dphi_rad: p[2] * h[2],
        }
    }
}

/// True when a scaled point lies in the sampling box.
pub fn in_box(p: &ScaledPoint) -> bool {
    p.iter().all(|c| c.abs() <= 1.0)
}

pub(crate) fn dist2(a: &ScaledPoint, b: &ScaledPoint) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

pub(crate) fn norm(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}
