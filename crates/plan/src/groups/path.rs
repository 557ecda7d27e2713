//! Pointwise path constraints that need no kinematics: the base's non-holonomic band, joint
//! position limits, joint rates and base speed.

use super::{PointConstraint, PointRows};
use crate::parametrisation::DOF;

/// |xdot sin(phi) - ydot cos(phi)| <= band: the lateral velocity of a differential-drive base.
/// A band, not an equality: cubic x, y, phi cannot make it vanish at every sample (see the crate
/// README); the actual violation is measured densely and reported.
pub struct NonHolonomic {
    pub band_mps: f64,
    pub check_slack: f64,
}

impl PointConstraint for NonHolonomic {
    fn name(&self) -> &'static str {
        "nonholonomic"
    }
    fn row_dofs(&self, _row: usize) -> Vec<usize> {
        vec![0, 1, 2]
    }
    fn rows(&self) -> usize {
        1
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = -self.band_mps;
        upper[0] = self.band_mps;
    }
    fn evaluate(&self, q: &[f64; DOF], qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        let (s, c) = q[2].sin_cos();
        out.values[0] = qd[0] * s - qd[1] * c;
        out.d_q[0][2] = qd[0] * c + qd[1] * s;
        out.d_qd[0][0] = s;
        out.d_qd[0][1] = -c;
    }
    fn check_tolerance(&self) -> f64 {
        (self.check_slack - 1.0) * self.band_mps
    }
}

/// Arm joint positions within the model's limits. At the samples the rows use the limits
/// narrowed by `sampling_margin_rad`, so that the polynomial's bulge between samples stays
/// within the true limits, which is what the dense check compares with.
pub struct JointLimits {
    /// (lower, upper) for theta_1..theta_6.
    pub limits_rad: [(f64, f64); 6],
    pub sampling_margin_rad: f64,
}

impl PointConstraint for JointLimits {
    fn name(&self) -> &'static str {
        "joint_limits"
    }
    fn row_dofs(&self, row: usize) -> Vec<usize> {
        vec![3 + row]
    }
    fn rows(&self) -> usize {
        6
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        for k in 0..6 {
            lower[k] = self.limits_rad[k].0 + self.sampling_margin_rad;
            upper[k] = self.limits_rad[k].1 - self.sampling_margin_rad;
        }
    }
    fn evaluate(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        for k in 0..6 {
            out.values[k] = q[3 + k];
            out.d_q[k][3 + k] = 1.0;
        }
    }
    /// The dense check evaluates the same (narrowed) rows: it gives the margin back, i.e.
    /// compares with the true limits, plus 1 mrad.
    fn check_tolerance(&self) -> f64 {
        self.sampling_margin_rad + 1e-3
    }
}

/// |rate| <= limit for the base yaw and the six arm joints. At the samples the rows use the
/// limit narrowed by `sampling_margin_radps` (0 for the paper's polynomials; see
/// [`crate::parametrisation::DecisionLayout::rate_sampling_margin_radps`]), and the dense check
/// gives it back.
pub struct JointRates {
    pub limit_radps: f64,
    pub sampling_margin_radps: f64,
}

impl PointConstraint for JointRates {
    fn name(&self) -> &'static str {
        "joint_rates"
    }
    fn row_dofs(&self, row: usize) -> Vec<usize> {
        vec![2 + row]
    }
    fn rows(&self) -> usize {
        7
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(-(self.limit_radps - self.sampling_margin_radps));
        upper.fill(self.limit_radps - self.sampling_margin_radps);
    }
    fn evaluate(&self, _q: &[f64; DOF], qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        for k in 0..7 {
            out.values[k] = qd[2 + k];
            out.d_qd[k][2 + k] = 1.0;
        }
    }
    /// 1% of the limit between samples, beyond the sampling margin.
    fn check_tolerance(&self) -> f64 {
        self.sampling_margin_radps + 0.01 * self.limit_radps
    }
}

/// xdot^2 + ydot^2 <= v_max^2.
pub struct BaseSpeed {
    pub limit_mps: f64,
}

impl PointConstraint for BaseSpeed {
    fn name(&self) -> &'static str {
        "base_speed"
    }
    fn row_dofs(&self, _row: usize) -> Vec<usize> {
        vec![0, 1]
    }
    fn rows(&self) -> usize {
        1
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = f64::NEG_INFINITY;
        upper[0] = self.limit_mps * self.limit_mps;
    }
    fn evaluate(&self, _q: &[f64; DOF], qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        out.values[0] = qd[0] * qd[0] + qd[1] * qd[1];
        out.d_qd[0][0] = 2.0 * qd[0];
        out.d_qd[0][1] = 2.0 * qd[1];
    }
    /// In squared speed: 2% of v_max^2 (about 1% in speed).
    fn check_tolerance(&self) -> f64 {
        0.02 * self.limit_mps * self.limit_mps
    }
}
