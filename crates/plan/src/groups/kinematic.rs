//! Groups that need the robot's kinematics: the grasp pose at T2, the gripper velocity on
//! [T1, T2], the grasping area A_g and collisions.

use nalgebra::{Isometry3, Matrix3, Vector3, Vector6};
use robot::DistanceValue;

use super::{point_group_violation, ConstraintGroup, PointConstraint, PointRows};
use crate::kinematics::{Kinematics, TcpJacobian};
use crate::parametrisation::{DecisionLayout, SampleState, SampleTime, DOF};
use crate::trajectory::JointTrajectory;

/// Orientation error between R and the target R_d: e = 1/2 sum_k r_k x r_dk over the columns
/// (zero iff R = R_d near the solution), with de/dt = L omega, L = 1/2 sum_k S(r_dk) S(r_k).
fn orientation_error(r: &Matrix3<f64>, rd: &Matrix3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    let mut e = Vector3::zeros();
    let mut l = Matrix3::zeros();
    for k in 0..3 {
        let rk: Vector3<f64> = r.column(k).into();
        let rdk: Vector3<f64> = rd.column(k).into();
        e += 0.5 * rk.cross(&rdk);
        l += 0.5 * rdk.cross_matrix() * rk.cross_matrix();
    }
    (e, l)
}

/// FK(Theta(T2)) = grasp pose: three position rows (m) and three orientation-error rows, all
/// equalities (nine DOF against six rows: the parametrisation can meet them exactly), and one
/// inequality tr(R_d^T R) >= 2 (rotation error <= 60 deg): the orientation error vector is
/// sin(angle) times the axis, zero also at a half turn, and without this row a solver can
/// "meet" the grasp pose with the gripper pointing backwards.
pub struct GraspPose {
    pub target: Isometry3<f64>,
    kinematics: Kinematics,
    layout: DecisionLayout,
}

impl GraspPose {
    pub fn new(target: Isometry3<f64>, kinematics: Kinematics, layout: DecisionLayout) -> Self {
        Self {
            target,
            kinematics,
            layout,
        }
    }

    /// Position error (m) and orientation error angle (rad) at T2.
    pub fn pose_error(&self, trajectory: &dyn JointTrajectory) -> (f64, f64) {
        let (q, _) = trajectory.state(trajectory.timing().t2_s);
        let pose = self.kinematics.tcp_pose(&q);
        let dp = (pose.translation.vector - self.target.translation.vector).norm();
        let dr = (self.target.rotation.inverse() * pose.rotation).angle();
        (dp, dr)
    }
}

impl ConstraintGroup for GraspPose {
    fn name(&self) -> &str {
        "grasp_pose"
    }
    fn num_rows(&self) -> usize {
        7
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[..6].fill(0.0);
        upper[..6].fill(0.0);
        lower[6] = 2.0;
        upper[6] = f64::INFINITY;
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        vec![(0..self.layout.len()).collect(); 7]
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let state = SampleState::evaluate(&self.layout, x, &SampleTime::at_t2());
        let TcpJacobian {
            pose,
            jacobian: jac,
        } = self.kinematics.tcp_pose_and_jacobian(&state.q);
        let dp = pose.translation.vector - self.target.translation.vector;
        let r = pose.rotation.to_rotation_matrix().into_inner();
        let rd = self.target.rotation.to_rotation_matrix().into_inner();
        let (e, l) = orientation_error(&r, &rd);
        for k in 0..3 {
            values[k] = dp[k];
            values[3 + k] = e[k];
        }
        // d tr(R_d^T R)/dt = sum_k r_dk . (omega x r_k) = 2 e . omega.
        values[6] = (rd.transpose() * r).trace();
        if let Some(j) = jacobian {
            let n = self.layout.len();
            j.fill(0.0);
            let lw = l * jac.fixed_rows::<3>(3);
            let tw = 2.0 * e.transpose() * jac.fixed_rows::<3>(3);
            for k in 0..7 {
                let mut dr_dq = [0.0; DOF];
                for c in 0..DOF {
                    dr_dq[c] = match k {
                        0..=2 => jac[(k, c)],
                        3..=5 => lw[(k - 3, c)],
                        _ => tw[c],
                    };
                }
                state.accumulate(
                    &self.layout,
                    &dr_dq,
                    &[0.0; DOF],
                    &mut j[k * n..(k + 1) * n],
                );
            }
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, _rate_hz: f64) -> f64 {
        let paper = Self::new(
            self.target,
            self.kinematics.clone(),
            DecisionLayout::default(),
        );
        point_group_violation(&paper, trajectory, trajectory.timing().t2_s)
    }
    /// 0.1 mm / 0.1 mrad.
    fn check_tolerance(&self) -> f64 {
        1e-4
    }
}

/// d(J(q) qd)/dq_j for the geometric world-frame Jacobian of a chain x, y (prismatic along the
/// world axes), yaw, theta_1..6 (revolute). With z_i the i-th angular column (the joint axis):
/// for revolute j <= i: dJ_i/dq_j = (z_j x Jv_i, z_j x z_i); for j > i: (z_i x Jv_j, 0); the
/// prismatic columns are constant. Exact, from the Jacobian alone.
pub fn twist_partials(
    jac: &nalgebra::SMatrix<f64, 6, DOF>,
    qd: &[f64; DOF],
) -> [Vector6<f64>; DOF] {
    let mut out = [Vector6::zeros(); DOF];
    let v = |i: usize| Vector3::new(jac[(0, i)], jac[(1, i)], jac[(2, i)]);
    let z = |i: usize| Vector3::new(jac[(3, i)], jac[(4, i)], jac[(5, i)]);
    for (j, slot) in out.iter_mut().enumerate().skip(2) {
        let zj = z(j);
        let vj = v(j);
        let mut dv = Vector3::zeros();
        let mut dw = Vector3::zeros();
        for (i, &rate) in qd.iter().enumerate().skip(2) {
            if rate == 0.0 {
                continue;
            }
            if i >= j {
                dv += rate * zj.cross(&v(i));
                dw += rate * zj.cross(&z(i));
            } else {
                dv += rate * z(i).cross(&vj);
            }
        }
        *slot = Vector6::new(dv.x, dv.y, dv.z, dw.x, dw.y, dw.z);
    }
    out
}

/// J(Theta) Thetadot = (S_g n_g, 0) on [T1, T2], as bands. A band because the polynomials
/// cannot hold a constant TCP twist exactly over an interval while the base moves; the
/// violation is reported. The linear rows are taken in the grasp frame (n_g, then the
/// horizontal and the vertical across it), and the band along n_g lies **below** S_g:
/// S_g - 2 band <= v . n_g <= S_g. The guarantee rho_sigma(S_g, S_c) >= gamma is imposed at
/// S_g, and rho falls with the gripper's speed, so a gripper that may approach faster than S_g
/// (a band centred on it) would be held to a rho above the one it gets (measured on the demo
/// before this: T2 passed at 0.1215 m/s against S_g 0.1107, rho 0.948 there against 0.960).
/// Across n_g the band is +-band, and the angular rows are +-band per world axis.
#[derive(Clone)]
pub struct GraspVelocity {
    /// Rows: n_g, the horizontal unit vector across it, the vertical across both.
    grasp_frame: Matrix3<f64>,
    pub linear_band_mps: f64,
    pub angular_band_radps: f64,
    pub check_slack: f64,
    kinematics: Kinematics,
}

impl GraspVelocity {
    /// `approach` is n_g, a unit vector with a horizontal component (the grasp strategies
    /// approach horizontally).
    pub fn new(
        approach: Vector3<f64>,
        linear_band_mps: f64,
        angular_band_radps: f64,
        check_slack: f64,
        kinematics: Kinematics,
    ) -> Self {
        let n = approach.normalize();
        let across = Vector3::z().cross(&n).normalize();
        let up = n.cross(&across);
        Self {
            grasp_frame: Matrix3::from_rows(&[n.transpose(), across.transpose(), up.transpose()]),
            linear_band_mps,
            angular_band_radps,
            check_slack,
            kinematics,
        }
    }

    /// The TCP twist's rows: linear velocity in the grasp frame minus (S_g, 0, 0), then the
    /// world angular velocity.
    fn twist_rows(&self, twist: &Vector6<f64>, sg: f64) -> [f64; 6] {
        let mut rows: [f64; 6] = self.in_grasp_frame(*twist).into();
        rows[0] -= sg;
        rows
    }

    /// A world twist (or its derivative) with its linear part turned into the grasp frame.
    fn in_grasp_frame(&self, twist: Vector6<f64>) -> Vector6<f64> {
        let v = self.grasp_frame * twist.fixed_rows::<3>(0);
        Vector6::new(v.x, v.y, v.z, twist[3], twist[4], twist[5])
    }
}

impl PointConstraint for GraspVelocity {
    fn name(&self) -> &'static str {
        "grasp_velocity"
    }
    fn uses_sg(&self) -> bool {
        true
    }
    fn rows(&self) -> usize {
        6
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = -2.0 * self.linear_band_mps;
        upper[0] = 0.0;
        for k in 1..6 {
            let b = if k < 3 {
                self.linear_band_mps
            } else {
                self.angular_band_radps
            };
            lower[k] = -b;
            upper[k] = b;
        }
    }
    fn evaluate(&self, q: &[f64; DOF], qd: &[f64; DOF], sg: f64, out: &mut PointRows) {
        let TcpJacobian { jacobian: jac, .. } = self.kinematics.tcp_pose_and_jacobian(q);
        let qd_v = nalgebra::SVector::<f64, DOF>::from_column_slice(qd);
        let rows = self.twist_rows(&(jac * qd_v), sg);
        let partials = twist_partials(&jac, qd).map(|p| self.in_grasp_frame(p));
        let columns: [Vector6<f64>; DOF] =
            std::array::from_fn(|c| self.in_grasp_frame(jac.column(c).into_owned()));
        for k in 0..6 {
            out.values[k] = rows[k];
            out.d_sg[k] = if k == 0 { -1.0 } else { 0.0 };
            for c in 0..DOF {
                out.d_q[k][c] = partials[c][k];
                out.d_qd[k][c] = columns[c][k];
            }
        }
    }
    fn evaluate_values(&self, q: &[f64; DOF], qd: &[f64; DOF], sg: f64, out: &mut PointRows) {
        let TcpJacobian { jacobian: jac, .. } = self.kinematics.tcp_pose_and_jacobian(q);
        let twist = jac * nalgebra::SVector::<f64, DOF>::from_column_slice(qd);
        out.values[..6].copy_from_slice(&self.twist_rows(&twist, sg));
    }
    fn check_tolerance(&self) -> f64 {
        (self.check_slack - 1.0) * self.linear_band_mps.min(self.angular_band_radps)
    }
}

/// The joint gradient of one collision distance, formed on demand.
pub(crate) type DistanceGradient<'a> = dyn Fn(&DistanceValue) -> [f64; DOF] + 'a;

/// Smooth lower bound of min_i d_i: m - ln(sum_i exp(-k (d_i - m))) / k with m = min_i d_i.
/// It never exceeds the true minimum and undershoots it by at most ln(N) / k (less when only a
/// few distances are near the minimum), so a satisfied row guarantees the true clearance.
/// The gradient (sum_i w_i grad d_i / sum_i w_i) is formed only when `gradient` is given: the
/// constraint values of the NLP and the dense check need the value alone. Every weight counts,
/// however small: leaving out the negligible ones changes the rows in their last bits, and
/// that alone sent stage 5 of case 1 to another local optimum (measured: T 51.90 s instead of
/// 46.69 s, 438 Ipopt iterations instead of 167).
pub(crate) fn soft_min<'a>(
    distances: impl Iterator<Item = &'a DistanceValue> + Clone,
    sharpness: f64,
    gradient: Option<&DistanceGradient>,
) -> (f64, [f64; DOF]) {
    let m = distances
        .clone()
        .map(|d| d.value_m)
        .fold(f64::INFINITY, f64::min);
    let mut sum = 0.0;
    let mut grad = [0.0; DOF];
    for d in distances {
        let w = (-sharpness * (d.value_m - m)).exp();
        sum += w;
        if let Some(g) = gradient {
            let gd = g(d);
            for c in 0..DOF {
                grad[c] += w * gd[c];
            }
        }
    }
    for g in &mut grad {
        *g /= sum;
    }
    (m - sum.ln() / sharpness, grad)
}

/// A lower bound of the soft-min of [`soft_min`] over a set of distances of which `near` are
/// known and `far` more are only known to be at least `threshold`: each far distance adds at
/// most exp(-k threshold) to the sum of exp(-k d) whose -ln / k the soft-min is.
fn soft_min_lower_bound(
    near: impl Iterator<Item = f64> + Clone,
    far: usize,
    threshold: f64,
    sharpness: f64,
) -> f64 {
    let m = near.clone().fold(threshold, f64::min);
    let sum: f64 = near.map(|d| (-sharpness * (d - m)).exp()).sum::<f64>()
        + far as f64 * (-sharpness * (threshold - m)).exp();
    if sum == 0.0 {
        // Nothing at all: the row is the empty set's, which holds.
        return f64::INFINITY;
    }
    m - sum.ln() / sharpness
}

/// Self and external collisions on the sphere model: one row per obstacle (the soft-min over
/// every sphere) and one row for self-collision (the soft-min over the non-adjacent pairs),
/// each at least the margin. The dense check evaluates the same soft-min rows, skipping the
/// instants where a bound proves them satisfied ([`PointConstraint::provably_satisfied`]).
pub struct CollisionAvoidance {
    pub obstacles: Vec<robot::BoxObstacle>,
    pub margin_m: f64,
    /// k of the soft-min (1/m): 300 bounds the undershoot by ln(N)/300, about 2 cm for the
    /// 400-odd self pairs, far less when one pair dominates.
    pub sharpness_per_m: f64,
    kinematics: Kinematics,
}

impl CollisionAvoidance {
    /// How far beyond the margin (m) a pair must provably be for the dense check to bound it
    /// instead of computing it: at k = 300 /m each such pair weighs below exp(-30) against the
    /// nearest, so the bound of a clear instant stays within 1e-10 m of the row itself.
    const CULL_M: f64 = 0.1;
    /// Clearance of a row's bound over the margin (m) that proves the row satisfied.
    const PROOF_MARGIN_M: f64 = 1e-9;

    pub fn new(obstacles: Vec<robot::BoxObstacle>, margin_m: f64, kinematics: Kinematics) -> Self {
        Self {
            obstacles,
            margin_m,
            sharpness_per_m: 300.0,
            kinematics,
        }
    }

    /// The soft-min rows, with their partials when `partials` is set.
    fn soft_min_rows(&self, q: &[f64; DOF], out: &mut PointRows, partials: bool) {
        let n = self.obstacles.len();
        self.kinematics
            .with_distance_values(q, &self.obstacles, true, |d, gradient| {
                let gradient = partials.then_some(gradient);
                for k in 0..n {
                    // Sphere-major: obstacle k's distances are every n-th from k.
                    let of_k = d.obstacle.iter().skip(k).step_by(n);
                    let (v, g) = soft_min(of_k, self.sharpness_per_m, gradient);
                    out.values[k] = v;
                    out.d_q[k] = g;
                }
                if d.own.is_empty() {
                    out.values[n] = f64::MAX;
                } else {
                    let (v, g) = soft_min(d.own.iter(), self.sharpness_per_m, gradient);
                    out.values[n] = v;
                    out.d_q[n] = g;
                }
            });
    }
}

impl PointConstraint for CollisionAvoidance {
    fn name(&self) -> &'static str {
        "collision"
    }
    fn rows(&self) -> usize {
        self.obstacles.len() + 1
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(self.margin_m);
        upper.fill(f64::INFINITY);
    }
    fn evaluate(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        self.soft_min_rows(q, out, true);
    }
    fn evaluate_values(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        self.soft_min_rows(q, out, false);
    }
    /// Pairs farther than [`CollisionAvoidance::CULL_M`] beyond the margin are bounded, not
    /// computed; a row counts as satisfied when its bound clears the margin by
    /// [`CollisionAvoidance::PROOF_MARGIN_M`], far more than the rounding of either side.
    fn provably_satisfied(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64) -> bool {
        let threshold = self.margin_m + Self::CULL_M;
        let required = self.margin_m + Self::PROOF_MARGIN_M;
        let k = self.sharpness_per_m;
        self.kinematics
            .with_near_distances(q, &self.obstacles, threshold, |near| {
                let obstacles_clear = (0..self.obstacles.len()).all(|o| {
                    let of_o = near
                        .obstacle
                        .iter()
                        .filter(move |d| d.other == o)
                        .map(|d| d.value_m);
                    soft_min_lower_bound(of_o, near.obstacle_far[o], threshold, k) >= required
                });
                obstacles_clear
                    && soft_min_lower_bound(
                        near.own.iter().map(|d| d.value_m),
                        near.own_far,
                        threshold,
                        k,
                    ) >= required
            })
    }
    /// 2 mm of clearance lost between samples.
    fn check_tolerance(&self) -> f64 {
        2e-3
    }
}

/// Smooth inequalities g(x, y, yaw) <= 0 on the base pose that describe the grasping area A_g.
pub trait BaseRegion: Send + Sync {
    fn rows(&self) -> usize;
    /// Values and gradients w.r.t. (x, y, yaw).
    fn evaluate(&self, base: [f64; 3], values: &mut [f64], gradients: &mut [[f64; 3]]);
}

/// The base inside the grasping area A_g at every sample of [T1, T2].
pub struct GraspAreaMembership {
    pub region: std::sync::Arc<dyn BaseRegion>,
}

impl PointConstraint for GraspAreaMembership {
    fn name(&self) -> &'static str {
        "grasp_area"
    }
    fn row_dofs(&self, _row: usize) -> Vec<usize> {
        vec![0, 1, 2]
    }
    fn rows(&self) -> usize {
        self.region.rows()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(f64::NEG_INFINITY);
        upper.fill(0.0);
    }
    fn evaluate(&self, q: &[f64; DOF], _qd: &[f64; DOF], _sg: f64, out: &mut PointRows) {
        let r = self.region.rows();
        let mut grads = vec![[0.0; 3]; r];
        self.region
            .evaluate([q[0], q[1], q[2]], &mut out.values, &mut grads);
        for k in 0..r {
            out.d_q[k][..3].copy_from_slice(&grads[k]);
        }
    }
    fn check_tolerance(&self) -> f64 {
        1e-3
    }
}

/// The robot crate's A_g: an annulus sector of arm-mount positions, 2 or 3 rows in metres.
impl BaseRegion for robot::GraspingArea {
    fn rows(&self) -> usize {
        robot::GraspingArea::rows(self, [self.center_m[0], self.center_m[1], 0.0]).len()
    }

    fn evaluate(&self, base: [f64; 3], values: &mut [f64], gradients: &mut [[f64; 3]]) {
        for (k, row) in robot::GraspingArea::rows(self, base)
            .into_iter()
            .enumerate()
        {
            values[k] = row.value_m;
            gradients[k] = row.gradient;
        }
    }
}
