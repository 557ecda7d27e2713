//! FK + 6x9 TCP Jacobian per call, one core. Baseline in the same run: the same chain written as
//! a product of nalgebra isometries (FK only, no Jacobian), the textbook way.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use num_dual::DualSVec64;
use robot::{JointVector, RobotModel};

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

fn isometry_chain(q: &JointVector<f64>) -> Isometry3<f64> {
    let mut t = Isometry3::from_parts(
        Translation3::new(q[0], q[1], 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), q[2]),
    ) * Isometry3::translation(0.25, 0.0, 0.45);
    for i in 0..6 {
        t = t
            * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), q[3 + i])
            * Isometry3::translation(DH_A[i], 0.0, DH_D[i])
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), DH_ALPHA[i]);
    }
    t * Isometry3::translation(0.0, 0.0, 0.150)
}

fn kinematics(c: &mut Criterion) {
    let model = RobotModel::builtin();
    let q = JointVector::from_column_slice(&[1.0, 2.0, 0.3, 0.1, -1.2, 1.5, -0.4, 1.2, 0.3]);
    let mut data = model.data::<f64>();
    c.bench_function("fk_jacobian_f64", |b| {
        b.iter(|| {
            model.tcp_pose_and_jacobian(black_box(&q), &mut data);
            black_box(&data.jacobian);
        })
    });
    c.bench_function("baseline_isometry_chain_fk_only", |b| {
        b.iter(|| black_box(isometry_chain(black_box(&q))))
    });
    let mut dual = model.data::<DualSVec64<9>>();
    let qd = q.map(DualSVec64::<9>::from_re);
    c.bench_function("fk_jacobian_dual9", |b| {
        b.iter(|| {
            model.tcp_pose_and_jacobian(black_box(&qd), &mut dual);
            black_box(&dual.jacobian);
        })
    });
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
