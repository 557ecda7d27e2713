//! The grasping area A_g: base poses from which the arm can reach the grasp pose. Written as
//! two smooth inequalities on (x, y, yaw): the distance from the UR5 shoulder (which does not
//! move with theta_1) to the wrist-3 origin the grasp pose fixes must lie within an annulus of
//! the arm's reach.

use nalgebra::{Isometry3, Vector3};

use crate::groups::BaseRegion;
use crate::kinematics::Kinematics;
use crate::parametrisation::DOF;

#[derive(Debug, Clone, PartialEq)]
pub struct ArmReachArea {
    /// Shoulder-lift joint origin in the base frame (x, y, z).
    shoulder_in_base: Vector3<f64>,
    /// Wrist-3 joint origin in the world, fixed by the grasp pose.
    wrist_world: Vector3<f64>,
    pub min_reach_m: f64,
    pub max_reach_m: f64,
}

impl ArmReachArea {
    /// `reach_fraction` of the upper-arm plus forearm length bounds the shoulder-to-wrist
    /// distance from above (0.95 keeps the elbow off its singular stretch); 0.2 m from below.
    pub fn compute(
        kinematics: &Kinematics,
        grasp_pose: &Isometry3<f64>,
        reach_fraction: f64,
    ) -> Self {
        // Any configuration: the offsets are fixed transforms of the chain.
        let q = [0.0; DOF];
        let qv = robot::JointVector::from_column_slice(&q);
        let mut data = kinematics.model().data::<f64>();
        kinematics.model().forward_kinematics(&qv, &mut data);
        let shoulder_in_base = data.joint_frames[robot::ARM_START + 1].translation;
        let wrist = data.joint_frames[robot::DOF - 1].to_isometry();
        let tcp = data.tcp.to_isometry();
        let tcp_in_wrist = wrist.inverse() * tcp;
        let wrist_world = (grasp_pose * tcp_in_wrist.inverse()).translation.vector;
        // Upper arm and forearm lengths: distances between the shoulder, elbow and wrist-1 origins.
        let p = |i: usize| data.joint_frames[i].translation;
        let links = (p(robot::ARM_START + 2) - p(robot::ARM_START + 1)).norm()
            + (p(robot::ARM_START + 3) - p(robot::ARM_START + 2)).norm();
        Self {
            shoulder_in_base,
            wrist_world,
            min_reach_m: 0.2,
            max_reach_m: reach_fraction * links,
        }
    }

    /// Shoulder position in the world for a base pose.
    fn shoulder(&self, base: [f64; 3]) -> (Vector3<f64>, Vector3<f64>) {
        let (s, c) = base[2].sin_cos();
        let l = self.shoulder_in_base;
        let p = Vector3::new(
            base[0] + c * l.x - s * l.y,
            base[1] + s * l.x + c * l.y,
            l.z,
        );
        let dp_dyaw = Vector3::new(-s * l.x - c * l.y, c * l.x - s * l.y, 0.0);
        (p, dp_dyaw)
    }

    /// Shoulder-to-wrist distance at a base pose (m).
    pub fn reach_distance(&self, base: [f64; 3]) -> f64 {
        (self.shoulder(base).0 - self.wrist_world).norm()
    }
}

impl BaseRegion for ArmReachArea {
    fn rows(&self) -> usize {
        2
    }

    fn evaluate(&self, base: [f64; 3], values: &mut [f64], gradients: &mut [[f64; 3]]) {
        let (p, dp_dyaw) = self.shoulder(base);
        let d = p - self.wrist_world;
        let d2 = d.norm_squared();
        let g = [2.0 * d.x, 2.0 * d.y, 2.0 * d.dot(&dp_dyaw)];
        values[0] = d2 - self.max_reach_m * self.max_reach_m;
        gradients[0] = g;
        values[1] = self.min_reach_m * self.min_reach_m - d2;
        gradients[1] = [-g[0], -g[1], -g[2]];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    #[test]
    fn gradients_match_finite_differences_and_ik_agrees_inside() {
        let kin = Kinematics::builtin();
        let grasp = Isometry3::from_parts(
            Translation3::new(3.0, 4.0, 0.79),
            UnitQuaternion::from_euler_angles(0.0, std::f64::consts::FRAC_PI_2, 0.0),
        );
        let area = ArmReachArea::compute(&kin, &grasp, 0.95);
        let base = [2.6, 3.3, 0.4];
        let (mut v, mut g) = ([0.0; 2], [[0.0; 3]; 2]);
        area.evaluate(base, &mut v, &mut g);
        for k in 0..3 {
            let h = 1e-6;
            let (mut bp, mut bm) = (base, base);
            bp[k] += h;
            bm[k] -= h;
            let (mut vp, mut vm, mut gg) = ([0.0; 2], [0.0; 2], [[0.0; 3]; 2]);
            area.evaluate(bp, &mut vp, &mut gg);
            area.evaluate(bm, &mut vm, &mut gg);
            for r in 0..2 {
                let fd = (vp[r] - vm[r]) / (2.0 * h);
                assert!(
                    (g[r][k] - fd).abs() < 1e-6,
                    "row {r} var {k}: {} vs {fd}",
                    g[r][k]
                );
            }
        }
        // The wrist point is where FK of an IK solution puts the wrist-3 origin.
        let ik = kin.model().solve_arm_ik(
            base,
            &grasp,
            &[0.0, -1.2, 1.6, -0.4, 1.57, 0.0],
            &robot::IkSettings::default(),
        );
        if let Ok(q) = ik {
            let mut data = kin.model().data::<f64>();
            kin.model().forward_kinematics(&q, &mut data);
            let w = data.joint_frames[robot::DOF - 1].translation;
            assert!((w - area.wrist_world).norm() < 1e-9);
            let s = data.joint_frames[robot::ARM_START + 1].translation;
            assert!(((s - w).norm() - area.reach_distance(base)).abs() < 1e-9);
        }
        // Far away: outside.
        area.evaluate([0.0, 0.0, 0.0], &mut v, &mut g);
        assert!(v[0] > 0.0);
    }
}
