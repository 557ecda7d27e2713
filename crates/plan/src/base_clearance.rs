//! The mobile base's own clearance to the obstacles: the collision rows of stage 5 restricted
//! to the spheres that only the base moves. With the arm's collision rows confined to the grasp
//! window (`ArmCollisionScope::GraspWindow`), these rows keep the base path itself clear on the
//! whole trajectory, and STOMP is left to clear the arm on the free segments.

use robot::{SignedDistance, ARM_START};

use crate::groups::{PointConstraint, PointRows};
use crate::kinematics::Kinematics;
use crate::parametrisation::DOF;

/// One row per obstacle: the soft-min m - ln(sum exp(-k (d - m)))/k of the base spheres'
/// signed distances (never above the true minimum), >= the margin. The check uses the minimum.
pub struct BaseClearance {
    pub obstacles: Vec<robot::BoxObstacle>,
    pub margin_m: f64,
    /// k of the soft-min (1/m), as the full collision rows use.
    pub sharpness_per_m: f64,
    kinematics: Kinematics,
    /// Indices of the spheres attached to the base (joints x, y, yaw).
    base_spheres: Vec<usize>,
}

impl BaseClearance {
    pub fn new(obstacles: Vec<robot::BoxObstacle>, margin_m: f64, kinematics: Kinematics) -> Self {
        let base_spheres = kinematics
            .collision()
            .spheres()
            .iter()
            .enumerate()
            .filter(|(_, s)| s.joint < ARM_START)
            .map(|(i, _)| i)
            .collect();
        Self {
            obstacles,
            margin_m,
            sharpness_per_m: 300.0,
            kinematics,
            base_spheres,
        }
    }

    /// Base-sphere distances to obstacle k.
    fn distances(&self, q: &[f64; DOF]) -> Vec<Vec<SignedDistance>> {
        let (mut obstacle, mut own) = (Vec::new(), Vec::new());
        self.kinematics
            .distances(q, &self.obstacles, &mut obstacle, &mut own);
        let mut per = vec![Vec::new(); self.obstacles.len()];
        for d in obstacle {
            if self.base_spheres.binary_search(&d.sphere).is_ok() {
                per[d.other].push(d);
            }
        }
        per
    }
}

impl PointConstraint for BaseClearance {
    fn name(&self) -> &'static str {
        "base_clearance"
    }
    fn rows(&self) -> usize {
        self.obstacles.len()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(self.margin_m);
        upper.fill(f64::INFINITY);
    }
    fn row_dofs(&self, _row: usize) -> Vec<usize> {
        vec![0, 1, 2]
    }
    fn evaluate(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        for (k, of_k) in self.distances(q).iter().enumerate() {
            if of_k.is_empty() {
                out.values[k] = f64::MAX;
                continue;
            }
            let m = of_k.iter().map(|d| d.value_m).fold(f64::INFINITY, f64::min);
            let mut sum = 0.0;
            let mut grad = [0.0; DOF];
            for d in of_k {
                let w = (-self.sharpness_per_m * (d.value_m - m)).exp();
                sum += w;
                for c in 0..3 {
                    grad[c] += w * d.gradient[c];
                }
            }
            out.values[k] = m - sum.ln() / self.sharpness_per_m;
            for c in 0..3 {
                out.d_q[k][c] = grad[c] / sum;
            }
        }
    }
    fn exact_values(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        for (k, of_k) in self.distances(q).iter().enumerate() {
            out.values[k] = of_k.iter().map(|d| d.value_m).fold(f64::MAX, f64::min);
        }
    }
    /// 2 mm, as the full collision rows.
    fn check_tolerance(&self) -> f64 {
        2e-3
    }
}
