//! The grasping area A_g: a conservative region of base poses from which IK reaches the grasp.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::{GraspingArea, GraspingAreaError, GraspingAreaSettings, IkSettings, RobotModel};

/// Side grasp of a part on a 0.75 m table at (3, 4): approach along world x, fingers closing
/// along world y, 0.04 m above the table top.
fn side_grasp(z: f64) -> Isometry3<f64> {
    let r = Matrix3::from_columns(&[
        -nalgebra::Vector3::z(),
        nalgebra::Vector3::y(),
        nalgebra::Vector3::x(),
    ]);
    Isometry3::from_parts(
        Translation3::new(3.0, 4.0, z),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

/// Computed once for all tests of this file.
fn area() -> (RobotModel, GraspingArea) {
    static AREA: std::sync::OnceLock<GraspingArea> = std::sync::OnceLock::new();
    let model = RobotModel::builtin();
    let area = AREA
        .get_or_init(|| {
            GraspingArea::compute(&model, &side_grasp(0.79), &GraspingAreaSettings::default())
                .expect("the side grasp is reachable")
        })
        .clone();
    (model, area)
}

fn reaches(model: &RobotModel, base: [f64; 3]) -> bool {
    model
        .solve_arm_ik(
            base,
            &side_grasp(0.79),
            &[0.0, -1.2, 1.6, -0.4, 1.57, 0.0],
            &IkSettings::default(),
        )
        .is_ok()
}

#[test]
fn area_contains_only_base_poses_from_which_ik_succeeds() {
    let (model, area) = area();
    assert!(area.outer_radius_m > area.inner_radius_m + 0.1, "{area:?}");
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let (mut inside, mut tried) = (0, 0);
    while inside < 150 {
        tried += 1;
        let base = [
            rng.gen_range(1.5..4.5),
            rng.gen_range(2.5..5.5),
            rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
        ];
        if area.contains(base) {
            inside += 1;
            assert!(
                reaches(&model, base),
                "A_g contains {base:?} but IK fails there"
            );
        } else if !reaches(&model, base) {
            // Fine: unreachable and excluded. (Reachable but excluded is the conservative margin.)
        }
        assert!(tried < 100_000);
    }
}

#[test]
fn base_poses_where_ik_fails_are_outside_and_most_reachable_ones_inside() {
    let (model, area) = area();
    let mut rng = ChaCha8Rng::seed_from_u64(32);
    let (mut reachable, mut reachable_inside) = (0, 0);
    for _ in 0..300 {
        let base = [
            rng.gen_range(1.8..4.2),
            rng.gen_range(2.8..5.2),
            rng.gen_range(-std::f64::consts::PI..std::f64::consts::PI),
        ];
        if reaches(&model, base) {
            reachable += 1;
            reachable_inside += area.contains(base) as usize;
        } else {
            assert!(
                !area.contains(base),
                "IK fails at {base:?} yet A_g contains it"
            );
        }
    }
    // An inner approximation, but not a uselessly small one (measured: 73 of 107).
    let share = reachable_inside as f64 / reachable as f64;
    assert!(
        reachable > 30 && share > 0.6,
        "{reachable_inside}/{reachable} reachable poses inside"
    );
}

#[test]
fn row_gradients_match_finite_differences() {
    let (_, area) = area();
    let h = 1e-7;
    let mut rng = ChaCha8Rng::seed_from_u64(33);
    for _ in 0..50 {
        let base = [
            rng.gen_range(2.0..4.0),
            rng.gen_range(3.0..5.0),
            rng.gen_range(-3.0..3.0),
        ];
        let rows = area.rows(base);
        for k in 0..3 {
            let (mut p, mut m) = (base, base);
            p[k] += h;
            m[k] -= h;
            for ((r, rp), rm) in rows.iter().zip(area.rows(p)).zip(area.rows(m)) {
                let fd = (rp.value_m - rm.value_m) / (2.0 * h);
                assert!(
                    (fd - r.gradient[k]).abs() < 1e-6,
                    "d/d{k}: {fd} vs {}",
                    r.gradient[k]
                );
            }
        }
    }
}

#[test]
fn a_grasp_far_above_the_robot_has_no_area() {
    let model = RobotModel::builtin();
    let err = GraspingArea::compute(&model, &side_grasp(3.0), &GraspingAreaSettings::default())
        .unwrap_err();
    assert!(
        matches!(err, GraspingAreaError::Unreachable { .. }),
        "{err}"
    );
}

#[test]
fn bad_settings_name_the_field() {
    let model = RobotModel::builtin();
    let settings = GraspingAreaSettings {
        sample_step_m: -1.0,
        ..Default::default()
    };
    let err = GraspingArea::compute(&model, &side_grasp(0.79), &settings).unwrap_err();
    assert!(err.to_string().contains("sample_step_m = -1"), "{err}");
}
