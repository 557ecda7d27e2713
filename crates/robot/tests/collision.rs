//! Sphere signed distances against analytic cases and finite differences.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot::{
    BoxObstacle, CollisionModel, JointVector, Partner, RobotError, RobotModel, ARM_START, DOF,
};

fn table() -> BoxObstacle {
    BoxObstacle {
        name: "table".into(),
        center_m: [1.0, 0.2, 0.375],
        yaw_rad: 0.4,
        half_extents_m: [0.3, 0.4, 0.375],
    }
}

/// The UR "ready" pose: upper arm up, forearm forward, gripper pointing down.
fn ready(x: f64, y: f64, yaw: f64) -> JointVector<f64> {
    JointVector::from_column_slice(&[x, y, yaw, 0.0, -1.57, 1.57, -1.57, -1.57, 0.0])
}

#[test]
fn box_signed_distance_matches_analytic_values() {
    let b = BoxObstacle {
        name: "b".into(),
        center_m: [0.0, 0.0, 0.0],
        yaw_rad: std::f64::consts::FRAC_PI_2,
        half_extents_m: [2.0, 1.0, 0.5],
    };
    // Rotated 90 deg: the 2 m half extent lies along world y.
    let (d, n) = b.signed_distance(&Vector3::new(1.5, 0.0, 0.0));
    assert!((d - 0.5).abs() < 1e-12 && (n - Vector3::x()).norm() < 1e-12);
    let (d, n) = b.signed_distance(&Vector3::new(0.0, -2.25, 0.0));
    assert!((d - 0.25).abs() < 1e-12 && (n + Vector3::y()).norm() < 1e-12);
    // Corner region: Euclidean distance to the corner.
    let (d, _) = b.signed_distance(&Vector3::new(2.0, 3.0, 1.5));
    assert!((d - (1.0f64 + 1.0 + 1.0).sqrt()).abs() < 1e-12);
    // Inside: minus the distance to the nearest face.
    let (d, n) = b.signed_distance(&Vector3::new(0.0, 0.0, 0.4));
    assert!((d + 0.1).abs() < 1e-12 && (n - Vector3::z()).norm() < 1e-12);
}

#[test]
fn base_sphere_to_wall_distance_is_analytic() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let wall = BoxObstacle {
        name: "wall".into(),
        center_m: [3.0, 0.0, 1.0],
        yaw_rad: 0.0,
        half_extents_m: [0.5, 5.0, 1.0],
    };
    let mut data = model.data();
    let mut out = Vec::new();
    let q = ready(1.0, 0.0, 0.0);
    spheres.obstacle_distances(&model, &q, std::slice::from_ref(&wall), &mut data, &mut out);
    let base_min = out
        .iter()
        .filter(|d| spheres.spheres()[d.sphere].link == "base_link")
        .map(|d| d.value_m)
        .fold(f64::INFINITY, f64::min);
    // Front column of base spheres at x = 1.0 + 0.3, radius 0.181; the wall face at x = 2.5.
    assert!((base_min - (2.5 - 1.3 - 0.181)).abs() < 1e-12, "{base_min}");
    // Moving the base toward the wall shrinks that distance one for one: gradient -1 in x.
    let nearest = out
        .iter()
        .filter(|d| spheres.spheres()[d.sphere].link == "base_link")
        .min_by(|a, b| a.value_m.total_cmp(&b.value_m))
        .unwrap();
    assert!((nearest.gradient[0] + 1.0).abs() < 1e-12);
}

#[test]
fn base_spheres_bound_the_footprint_box() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let mut data = model.data();
    model.forward_kinematics(&ready(0.0, 0.0, 0.0), &mut data);
    // Every corner and face centre of the 0.80 x 0.60 x 0.45 m box lies in some base sphere.
    for x in [-0.4, 0.0, 0.4] {
        for y in [-0.3, 0.0, 0.3] {
            for z in [0.0, 0.225, 0.45] {
                let p = Vector3::new(x, y, z);
                let covered = (0..spheres.spheres().len()).any(|i| {
                    let s = &spheres.spheres()[i];
                    s.link == "base_link"
                        && (spheres.sphere_center(&data, i) - p).norm() <= s.radius_m + 1e-9
                });
                assert!(covered, "{p:?} not covered");
            }
        }
    }
}

#[test]
fn distance_gradients_match_finite_differences() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let obstacles = [table()];
    let mut data = model.data();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let h = 1e-6;
    for _ in 0..10 {
        let q = random_configuration(&mut rng);
        let eval = |q: &JointVector<f64>, data: &mut robot::KinematicsData<f64>| {
            let mut out = Vec::new();
            spheres.obstacle_distances(&model, q, &obstacles, data, &mut out);
            spheres.self_distances(&model, q, data, &mut out);
            out
        };
        let base = eval(&q, &mut data);
        for i in 0..DOF {
            let (mut qp, mut qm) = (q, q);
            qp[i] += h;
            qm[i] -= h;
            let (p, m) = (eval(&qp, &mut data), eval(&qm, &mut data));
            for ((d, dp), dm) in base.iter().zip(&p).zip(&m) {
                let fd = (dp.value_m - dm.value_m) / (2.0 * h);
                // Skip the few rows whose nearest box feature switches inside the stencil.
                if (dp.gradient - dm.gradient).norm() > 1e-3 {
                    continue;
                }
                assert!(
                    (fd - d.gradient[i]).abs() < 1e-6,
                    "joint {i}: fd {fd} vs {}",
                    d.gradient[i]
                );
            }
        }
    }
}

#[test]
fn ready_pose_is_free_and_folding_the_arm_into_the_base_is_not() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let mut data = model.data();
    let mut out = Vec::new();
    spheres.self_distances(&model, &ready(0.0, 0.0, 0.0), &mut data, &mut out);
    let min = out.iter().map(|d| d.value_m).fold(f64::INFINITY, f64::min);
    assert!(min > 0.0, "ready pose self distance {min}");
    // Shoulder lift pushed down so the upper arm lies on the base deck (it points back over the
    // base at q1 = pi, since the DH arm extends along -x).
    let mut folded = ready(0.0, 0.0, 0.0);
    folded[3] = 0.0;
    folded[4] = 0.3;
    out.clear();
    spheres.self_distances(&model, &folded, &mut data, &mut out);
    let min = out.iter().map(|d| d.value_m).fold(f64::INFINITY, f64::min);
    assert!(min < 0.0, "folded arm self distance {min}");
}

#[test]
fn bad_collision_files_name_the_problem() {
    let model = RobotModel::builtin();
    let unknown =
        "version = 1\n[[spheres]]\nlink = \"nope\"\ncenter_m = [0, 0, 0]\nradius_m = 0.1\n";
    let e = CollisionModel::from_toml_str(unknown, "f.toml", &model).unwrap_err();
    assert!(matches!(e, RobotError::CollisionFile { .. }) && e.to_string().contains("`nope`"));
    let version = "version = 7\nspheres = []\n";
    let e = CollisionModel::from_toml_str(version, "f.toml", &model).unwrap_err();
    assert!(e.to_string().contains("version = 7"), "{e}");
    let radius =
        "version = 1\n[[spheres]]\nlink = \"base_link\"\ncenter_m = [0, 0, 0]\nradius_m = -1\n";
    let e = CollisionModel::from_toml_str(radius, "f.toml", &model).unwrap_err();
    assert!(e.to_string().contains("radius_m = -1"), "{e}");
}

/// Base within 0.5 m of the origin, arm joints anywhere in +-3 rad.
fn random_configuration(rng: &mut ChaCha8Rng) -> JointVector<f64> {
    JointVector::from_fn(|i, _| match i {
        0 | 1 => rng.gen_range(-0.5..0.5),
        _ => rng.gen_range(-3.0..3.0),
    })
}

#[test]
fn clearance_agrees_with_the_row_functions() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let obstacles = [table()];
    let mut data = model.data();
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    let margin = 0.05;
    for _ in 0..200 {
        let q = random_configuration(&mut rng);
        let (mut obs, mut own) = (Vec::new(), Vec::new());
        spheres.obstacle_distances(&model, &q, &obstacles, &mut data, &mut obs);
        spheres.self_distances(&model, &q, &mut data, &mut own);
        let c = spheres.clearance(&model, &q, &obstacles, margin, margin, &mut data);
        let min =
            |v: &[robot::SignedDistance]| v.iter().map(|d| d.value_m).fold(f64::INFINITY, f64::min);
        let shortfall = |v: &[robot::SignedDistance]| {
            v.iter().map(|d| (margin - d.value_m).max(0.0)).sum::<f64>()
        };
        assert_eq!(c.min_obstacle_m, min(&obs));
        assert_eq!(c.min_self_m, min(&own));
        assert!((c.obstacle_shortfall_m - shortfall(&obs)).abs() < 1e-12);
        assert!((c.self_shortfall_m - shortfall(&own)).abs() < 1e-12);
        let (fast_obstacle, fast_self) =
            spheres.shortfall(&model, &q, &obstacles, margin, margin, &mut data);
        assert!((fast_obstacle - c.obstacle_shortfall_m).abs() < 1e-12);
        assert!(
            (fast_self - c.self_shortfall_m).abs() < 1e-12,
            "{fast_self} vs {}",
            c.self_shortfall_m
        );
        // The base's spheres and the arm's split the obstacle sum exactly in two.
        let prepared: Vec<_> = obstacles.iter().map(BoxObstacle::prepared).collect();
        let mut centers = Vec::new();
        spheres.sphere_centers(&data, &mut centers);
        let part = |joints| spheres.obstacle_shortfall(&data, &centers, &prepared, margin, joints);
        let (base, arm) = (part(0..ARM_START), part(ARM_START..DOF));
        assert!((base + arm - c.obstacle_shortfall_m).abs() < 1e-12);
        for (i, s) in spheres.spheres().iter().enumerate() {
            let d = obstacles[0].signed_distance(&centers[i]).0;
            assert_eq!(prepared[0].signed_distance(&centers[i]), d);
            let alone = (margin - (prepared[0].signed_distance(&centers[i]) - s.radius_m)).max(0.0);
            assert!(alone <= part(s.joint..s.joint + 1) + 1e-15);
        }
    }
}

#[test]
fn upper_arm_over_the_base_deck_is_clear_and_lying_on_it_is_not() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let mut data = model.data();
    let mut out = Vec::new();
    // Upper arm horizontal (q2 = 0) pointing back over the base (the DH arm extends along -x):
    // its spheres' bottoms sit 4 mm above the 0.45 m deck.
    let mut over = ready(0.0, 0.0, 0.0);
    over[3] = 0.0;
    over[4] = 0.0;
    over[5] = -1.2;
    spheres.self_distances(&model, &over, &mut data, &mut out);
    let base_box: Vec<_> = out
        .iter()
        .filter(|d| d.partner == robot::Partner::Box)
        .collect();
    assert!(!base_box.is_empty());
    let min = base_box
        .iter()
        .map(|d| d.value_m)
        .fold(f64::INFINITY, f64::min);
    assert!(min > 0.0 && min < 0.01, "upper arm over the deck: {min}");
    // Lowered by 10 deg it presses into the deck.
    over[4] = 0.17;
    out.clear();
    spheres.self_distances(&model, &over, &mut data, &mut out);
    let min = out
        .iter()
        .filter(|d| d.partner == robot::Partner::Box)
        .map(|d| d.value_m)
        .fold(f64::INFINITY, f64::min);
    assert!(min < 0.0, "{min}");
}

/// The on-demand gradients are the per-pair formula (J_a - J_b)^T n of the point Jacobians,
/// to the bit (the planner's iterates must not depend on how the gradients are organised), and
/// the values and order are those of the full queries.
#[test]
fn distance_values_and_gradients_on_demand_match_the_per_pair_formula() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    assert!(!spheres.boxes().is_empty());
    let obstacles = [table()];
    let mut data = model.data();
    let mut buffers = robot::DistanceBuffers::default();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..5 {
        let q = random_configuration(&mut rng);
        let (mut obs, mut own) = (Vec::new(), Vec::new());
        spheres.obstacle_distances(&model, &q, &obstacles, &mut data, &mut obs);
        spheres.self_distances(&model, &q, &mut data, &mut own);
        spheres.distance_values(&model, &q, &obstacles, &mut data, &mut buffers);
        assert_eq!(buffers.obstacle.len(), obs.len());
        assert_eq!(buffers.own.len(), own.len());
        let all = buffers.obstacle.iter().chain(&buffers.own);
        for (v, full) in all.zip(obs.iter().chain(&own)) {
            assert_eq!(
                (v.sphere, v.other, v.partner),
                (full.sphere, full.other, full.partner)
            );
            assert_eq!(v.value_m, full.value_m);
            let s = &spheres.spheres()[v.sphere];
            let c = spheres.sphere_center(&data, v.sphere);
            let js = model.point_jacobian(&data, s.joint, &c);
            let expected = match v.partner {
                Partner::Obstacle => js.transpose() * v.normal,
                Partner::Sphere => {
                    let b = &spheres.spheres()[v.other];
                    let cb = spheres.sphere_center(&data, v.other);
                    (js - model.point_jacobian(&data, b.joint, &cb)).transpose() * v.normal
                }
                Partner::Box => {
                    let joint = spheres.boxes()[v.other].joint;
                    (js - model.point_jacobian(&data, joint, &c)).transpose() * v.normal
                }
            };
            let g = spheres.distance_gradient(&model, &data, &buffers, v);
            assert_eq!(g, expected);
            assert_eq!(full.gradient, expected);
        }
    }
}

/// `kept` is `all` with some distances left out, in `all`'s order and with the same bits; every
/// one left out is at or above `threshold`.
fn assert_kept_in_order<'a>(
    all: impl IntoIterator<Item = &'a robot::DistanceValue>,
    kept: impl IntoIterator<Item = &'a robot::NearDistance>,
    threshold: f64,
    order: &str,
) {
    let mut kept = kept.into_iter().peekable();
    for d in all {
        match kept.peek() {
            Some(v) if (v.sphere, v.other, v.partner) == (d.sphere, d.other, d.partner) => {
                assert_eq!(v.value_m, d.value_m);
                kept.next();
            }
            _ => assert!(
                d.value_m >= threshold - 1e-12,
                "{} left out below {threshold}",
                d.value_m
            ),
        }
    }
    assert!(kept.next().is_none(), "the kept distances are in {order}");
}

/// Every distance below the threshold comes out of `near_distances` with the bits of
/// `distance_values`, in the same order per obstacle and for the self pairs; every one left
/// out is at or above the threshold; none is left out without a threshold.
#[test]
fn near_distances_are_the_small_distances_to_the_bit() {
    let model = RobotModel::builtin();
    let spheres = CollisionModel::builtin(&model);
    let obstacles = [
        table(),
        BoxObstacle {
            name: "post".into(),
            center_m: [0.2, -0.6, 0.6],
            yaw_rad: -1.1,
            half_extents_m: [0.05, 0.05, 0.6],
        },
    ];
    let n = obstacles.len();
    let mut data = model.data();
    let mut buffers = robot::DistanceBuffers::default();
    let mut near = robot::NearDistances::default();
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let (mut left_out, mut kept) = (0, 0);
    for trial in 0..300 {
        let q = random_configuration(&mut rng);
        spheres.distance_values(&model, &q, &obstacles, &mut data, &mut buffers);
        let threshold = if trial == 0 {
            f64::INFINITY
        } else {
            rng.gen_range(-0.05..0.3)
        };
        spheres.near_distances(&model, &q, &obstacles, threshold, &mut data, &mut near);
        for k in 0..n {
            let all: Vec<_> = buffers.obstacle.iter().skip(k).step_by(n).collect();
            let kept_k: Vec<_> = near.obstacle.iter().filter(|d| d.other == k).collect();
            assert_eq!(kept_k.len() + near.obstacle_far[k], all.len());
            assert_kept_in_order(all, kept_k, threshold, "sphere order");
        }
        assert_eq!(near.own.len() + near.own_far, buffers.own.len());
        assert_kept_in_order(&buffers.own, &near.own, threshold, "the rows' order");
        if trial == 0 {
            assert_eq!(near.own_far + near.obstacle_far.iter().sum::<usize>(), 0);
        }
        left_out += near.own_far + near.obstacle_far.iter().sum::<usize>();
        kept += near.own.len() + near.obstacle.len();
    }
    // The bounds are worth having: most pairs are left out at these thresholds.
    assert!(left_out > kept, "{left_out} left out, {kept} kept");
}
