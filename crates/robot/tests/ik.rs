//! Arm IK round trips and honest failures.

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::{IkError, IkSettings, JointVector, RobotModel, ARM_START};

fn rotation_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    a.rotation.angle_to(&b.rotation)
}

#[test]
fn fk_of_ik_reproduces_random_reachable_poses() {
    let model = RobotModel::builtin();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let settings = IkSettings::default();
    let mut solved = 0;
    for _ in 0..100 {
        let base = [
            rng.gen_range(-3.0..3.0),
            rng.gen_range(-3.0..3.0),
            rng.gen_range(-3.1..3.1),
        ];
        let mut q = JointVector::zeros();
        q.fixed_rows_mut::<3>(0).copy_from_slice(&base);
        for k in 0..6 {
            q[ARM_START + k] = rng.gen_range(-3.1..3.1);
        }
        let target = model.tcp_pose(&q);
        let seed = [0.0, -1.5, 1.5, -1.5, -1.5, 0.0];
        let sol = model
            .solve_arm_ik(base, &target, &seed, &settings)
            .expect("the pose came from FK, so it is reachable");
        let reached = model.tcp_pose(&sol);
        let dp = (reached.translation.vector - target.translation.vector).norm();
        assert!(dp <= 1e-9, "position error {dp:e} m");
        assert!(rotation_error(&reached, &target) <= 1e-9);
        // The base is not moved and every joint is within limits.
        assert_eq!(&sol.as_slice()[..3], &base);
        for (v, j) in sol.iter().zip(model.joints()).skip(ARM_START) {
            assert!(*v >= j.lower && *v <= j.upper);
        }
        solved += 1;
    }
    assert_eq!(solved, 100);
}

#[test]
fn unreachable_poses_are_reported_not_approximated() {
    let model = RobotModel::builtin();
    let settings = IkSettings::default();
    // 2 m from the mount: beyond the UR5's ~0.85 m reach plus the gripper.
    let target =
        Isometry3::from_parts(Translation3::new(2.5, 0.0, 0.6), UnitQuaternion::identity());
    match model.solve_arm_ik([0.0, 0.0, 0.0], &target, &[0.0; 6], &settings) {
        Err(IkError::NoSolution {
            attempts,
            position_error_m,
            ..
        }) => {
            assert_eq!(attempts, 1 + settings.restarts);
            assert!(position_error_m > 0.5, "{position_error_m}");
        }
        Ok(q) => panic!("claimed a solution {q:?} for an unreachable pose"),
    }
}
