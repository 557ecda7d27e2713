//! Forward kinematics and Jacobian of the mobile UR5 against an independent DH computation,
//! finite differences and dual numbers.

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use num_dual::{jacobian, DualSVec64};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::{JointVector, RobotModel, DOF};

const DH_D: [f64; 6] = [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823];
const DH_A: [f64; 6] = [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0];
const DH_ALPHA: [f64; 6] = [
    std::f64::consts::FRAC_PI_2,
    0.0,
    0.0,
    std::f64::consts::FRAC_PI_2,
    -std::f64::consts::FRAC_PI_2,
    0.0,
];
const MOUNT: [f64; 3] = [0.25, 0.0, 0.45];
const TCP_M: f64 = 0.150;

/// TCP pose written from the textbook DH product, independently of the URDF loader.
fn dh_tcp(q: &JointVector<f64>) -> Isometry3<f64> {
    let mut t = Isometry3::from_parts(
        Translation3::new(q[0], q[1], 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), q[2]),
    ) * Isometry3::translation(MOUNT[0], MOUNT[1], MOUNT[2]);
    for i in 0..6 {
        t = t
            * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), q[3 + i])
            * Isometry3::translation(DH_A[i], 0.0, DH_D[i])
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), DH_ALPHA[i]);
    }
    t * Isometry3::translation(0.0, 0.0, TCP_M)
}

fn random_q(rng: &mut ChaCha8Rng) -> JointVector<f64> {
    JointVector::from_fn(|i, _| match i {
        0 | 1 => rng.gen_range(-5.0..5.0),
        _ => rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
    })
}

#[test]
fn flange_at_zero_matches_the_published_dh_value() {
    let model = RobotModel::builtin();
    let tcp = model.tcp_pose(&JointVector::zeros());
    // Notes: arm alone at q = 0 puts the flange at (-0.81725, -0.19145, -0.005491); the TCP is
    // 0.150 m further along the flange z axis, which points along -y there.
    let expected = Vector3::new(
        MOUNT[0] - 0.81725,
        MOUNT[1] - 0.19145 - TCP_M,
        MOUNT[2] - 0.005491,
    );
    assert!((tcp.translation.vector - expected).norm() < 1e-12, "{tcp}");
}

#[test]
fn fk_matches_independent_dh_product_at_random_configurations() {
    let model = RobotModel::builtin();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut data = model.data::<f64>();
    for _ in 0..200 {
        let q = random_q(&mut rng);
        model.tcp_pose_and_jacobian(&q, &mut data);
        let dh = dh_tcp(&q);
        let dp = (data.tcp.translation - dh.translation.vector).norm();
        let dr = (data.tcp.rotation - dh.rotation.to_rotation_matrix().matrix()).norm();
        assert!(dp < 1e-12 && dr < 1e-12, "q = {q:?}: dp {dp:e} dr {dr:e}");
    }
}

#[test]
fn link_frames_follow_the_chain() {
    let model = RobotModel::builtin();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut data = model.data::<f64>();
    let q = random_q(&mut rng);
    model.forward_kinematics(&q, &mut data);
    let index = |name: &str| model.links().iter().position(|l| l.name == name).unwrap();
    let tcp = data.link_frames[index("gripper_tcp")];
    assert!((tcp.translation - data.tcp.translation).norm() < 1e-15);
    // The base link sits on the floor at (x, y) with heading yaw.
    let base = data.link_frames[index("base_link")];
    assert!((base.translation - Vector3::new(q[0], q[1], 0.0)).norm() < 1e-15);
    let yaw = base.rotation[(1, 0)].atan2(base.rotation[(0, 0)]);
    assert!((yaw - q[2]).abs() < 1e-12);
    // The arm mount is fixed on the base at the documented offset.
    let mount = data.link_frames[index("arm_base_link")];
    let expected = base.transform_point(&Vector3::from(MOUNT));
    assert!((mount.translation - expected).norm() < 1e-12);
    assert_eq!(data.link_frames.len(), model.links().len());
}

/// Small orientation difference as a world-frame rotation vector: the skew part of
/// `to * from^T` (accurate to third order, unlike an acos-based axis-angle at tiny angles).
fn rotation_vector(from: &Matrix3<f64>, to: &Matrix3<f64>) -> Vector3<f64> {
    let r = to * from.transpose();
    0.5 * Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    )
}

#[test]
fn jacobian_matches_central_finite_differences() {
    let model = RobotModel::builtin();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut data = model.data::<f64>();
    let h = 1e-6;
    for _ in 0..50 {
        let q = random_q(&mut rng);
        model.tcp_pose_and_jacobian(&q, &mut data);
        let jac = data.jacobian;
        for i in 0..DOF {
            let mut qp = q;
            let mut qm = q;
            qp[i] += h;
            qm[i] -= h;
            model.tcp_pose_and_jacobian(&qp, &mut data);
            let (pp, rp) = (data.tcp.translation, data.tcp.rotation);
            model.tcp_pose_and_jacobian(&qm, &mut data);
            let (pm, rm) = (data.tcp.translation, data.tcp.rotation);
            let lin = (pp - pm) / (2.0 * h);
            let ang = rotation_vector(&rm, &rp) / (2.0 * h);
            let err_lin = (lin - jac.fixed_view::<3, 1>(0, i)).abs().max();
            let err_ang = (ang - jac.fixed_view::<3, 1>(3, i)).abs().max();
            assert!(
                err_lin <= 1e-7 && err_ang <= 1e-7,
                "column {i}: {err_lin:e} {err_ang:e}"
            );
        }
    }
}

#[test]
fn dual_number_gradients_equal_the_analytic_jacobian() {
    let model = RobotModel::builtin();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut f64_data = model.data::<f64>();
    let mut dual_data = model.data::<DualSVec64<DOF>>();
    for _ in 0..20 {
        let q = random_q(&mut rng);
        model.tcp_pose_and_jacobian(&q, &mut f64_data);
        // Position and the rotation matrix, differentiated through the generic chain.
        let (values, jac) = jacobian(
            |qd: nalgebra::SVector<DualSVec64<DOF>, DOF>| {
                model.tcp_pose_and_jacobian(&qd, &mut dual_data);
                let t = dual_data.tcp;
                nalgebra::SVector::<_, 12>::from_iterator(
                    t.translation.iter().chain(t.rotation.iter()).copied(),
                )
            },
            &q,
        );
        assert!((values.fixed_rows::<3>(0) - f64_data.tcp.translation).norm() < 1e-15);
        let analytic = f64_data.jacobian;
        for i in 0..DOF {
            let dp = jac.fixed_view::<3, 1>(0, i);
            assert!((dp - analytic.fixed_view::<3, 1>(0, i)).abs().max() < 1e-13);
            // dR/dq_i = [omega_i]x R, so omega_i follows from dR R^T.
            let dr = Matrix3::from_iterator(jac.column(i).iter().skip(3).copied());
            let w = dr * f64_data.tcp.rotation.transpose();
            let omega = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
            assert!((omega - analytic.fixed_view::<3, 1>(3, i)).abs().max() < 1e-13);
        }
    }
}

#[test]
fn point_jacobian_of_the_tcp_equals_the_linear_rows() {
    let model = RobotModel::builtin();
    let mut data = model.data::<f64>();
    let q = random_q(&mut ChaCha8Rng::seed_from_u64(5));
    model.tcp_pose_and_jacobian(&q, &mut data);
    let p = data.tcp.translation;
    let jp = model.point_jacobian(&data, DOF - 1, &p);
    assert!((jp - data.jacobian.fixed_rows::<3>(0)).abs().max() < 1e-15);
}
