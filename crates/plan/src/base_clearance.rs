//! The mobile base's own clearance to the obstacles: the collision rows of stage 5 restricted
//! to the spheres that only the base moves. With the arm's collision rows confined to the grasp
//! window (`ArmCollisionScope::GraspWindow`), these rows keep the base path itself clear on the
//! whole trajectory, and STOMP is left to clear the arm on the free segments. The same rows
//! sit in stages 1-4 with `refinement.base_clearance_early` (the flat default), so that the
//! base path stage 5 starts from already keeps out of the table.

use robot::ARM_START;

use crate::groups::{soft_min, PointConstraint, PointRows};
use crate::kinematics::Kinematics;
use crate::parametrisation::DOF;

/// One row per obstacle: the soft-min m - ln(sum exp(-k (d - m)))/k of the base spheres'
/// signed distances (never above the true minimum), >= the margin. The dense check evaluates the
/// same soft-min, so it is at least as strict as the true minimum.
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

    /// The soft-min rows, with their partials when `partials` is set: obstacle k's row over
    /// the base spheres' distances to it (sphere-major: every n-th distance from k).
    fn soft_min_rows(&self, q: &[f64; DOF], out: &mut PointRows, partials: bool) {
        let n = self.obstacles.len();
        self.kinematics
            .with_distance_values(q, &self.obstacles, false, |d, gradient| {
                let gradient = partials.then_some(gradient);
                for k in 0..n {
                    let of_k = d.obstacle.iter().skip(k).step_by(n);
                    let of_k = of_k.filter(|d| self.base_spheres.binary_search(&d.sphere).is_ok());
                    if of_k.clone().next().is_none() {
                        out.values[k] = f64::MAX;
                        continue;
                    }
                    let (v, g) = soft_min(of_k, self.sharpness_per_m, gradient);
                    out.values[k] = v;
                    // Base spheres move with x, y and yaw only: the other partials are zero.
                    out.d_q[k][..3].copy_from_slice(&g[..3]);
                }
            });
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
        self.soft_min_rows(q, out, true);
    }
    fn evaluate_values(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        self.soft_min_rows(q, out, false);
    }
    /// 2 mm, as the full collision rows.
    fn check_tolerance(&self) -> f64 {
        2e-3
    }
}
