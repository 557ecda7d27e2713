//! Joint limits of the flat parametrisation's arm on its control points.
//!
//! A clamped B-spline lies inside the convex hull of its control points at every instant (the
//! basis functions are non-negative and sum to one), so arm control points within the limits
//! keep the joint within them everywhere, not only at the samples. The sampled rows with their
//! 0.02 rad margin (measured for the paper's polynomials) were not enough for the B-splines:
//! flat case 1 with the learned P1 model and the hold rows converged through stage 5
//! (T = 8.27 s) and the 1 kHz check found a joint 4.3 mrad beyond its limit between samples.
//! The bound is conservative by the control polygon's distance from the curve, which shrinks
//! with the square of the knot spacing.

use super::{ConstraintGroup, JointLimits, SampledGroup};
use crate::parametrisation::{DecisionLayout, ALL_INTERVALS};
use crate::trajectory::JointTrajectory;

/// lower_k <= P_ki <= upper_k for every arm joint k and control point i >= 2 (P0 = P1 = the
/// start, held by the start rows). The dense check is the sampled joint-limit group's, against
/// the limits themselves (no sampling margin), so it stays independent of the hull argument.
pub struct ControlPointLimits {
    limits_rad: [(f64, f64); 6],
    columns: Vec<(usize, usize)>,
    check: SampledGroup<JointLimits>,
}

impl ControlPointLimits {
    pub fn new(limits_rad: [(f64, f64); 6], layout: DecisionLayout) -> Self {
        let columns = (0..6)
            .flat_map(|k| layout.coefficients(3 + k).skip(2).map(move |c| (k, c)))
            .collect();
        let check = SampledGroup::new(
            JointLimits {
                limits_rad,
                sampling_margin_rad: 0.0,
            },
            &ALL_INTERVALS,
            2,
            layout,
        );
        Self {
            limits_rad,
            columns,
            check,
        }
    }
}

impl ConstraintGroup for ControlPointLimits {
    fn name(&self) -> &str {
        "joint_limits"
    }
    fn num_rows(&self) -> usize {
        self.columns.len()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        for (r, &(k, _)) in self.columns.iter().enumerate() {
            lower[r] = self.limits_rad[k].0;
            upper[r] = self.limits_rad[k].1;
        }
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        self.columns.iter().map(|&(_, c)| vec![c]).collect()
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let n = x.len();
        for (r, &(_, c)) in self.columns.iter().enumerate() {
            values[r] = x[c];
        }
        if let Some(j) = jacobian {
            j.fill(0.0);
            for (r, &(_, c)) in self.columns.iter().enumerate() {
                j[r * n + c] = 1.0;
            }
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        self.check.dense_violation(trajectory, rate_hz)
    }
    /// 1 mrad, the sampled group's tolerance beyond its (here zero) margin.
    fn check_tolerance(&self) -> f64 {
        self.check.check_tolerance()
    }
}
