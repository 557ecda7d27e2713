//! STOMP on free segments: it lowers cost and path length, keeps the boundary states bit for bit,
//! routes around obstacles, and is deterministic.

use plan::stomp::{refine, ArmSegment, StompError, StompProblem, StompSettings, StompStart};
use robot::{BoxObstacle, CollisionModel, JointVector, RobotModel, ARM_DOF};

const START: [f64; ARM_DOF] = [0.0, -1.57, 1.57, -1.57, -1.57, 0.0];
const END: [f64; ARM_DOF] = [1.0, -1.2, 1.2, -1.5, -1.57, 0.5];
const PI: f64 = std::f64::consts::PI;

/// A straight joint-space move from `a` to `b` over `n` steps of `dt`, plus `wiggle` rad of
/// oscillation that vanishes (with its slope) at both ends.
fn segment(a: [f64; ARM_DOF], b: [f64; ARM_DOF], n: usize, dt: f64, wiggle: f64) -> ArmSegment {
    let arm = (0..n)
        .map(|i| {
            let s = i as f64 / (n - 1) as f64;
            let window = 16.0 * s * s * (1.0 - s) * (1.0 - s);
            std::array::from_fn(|j| {
                a[j] + (b[j] - a[j]) * s + wiggle * window * (3.0 * PI * s + j as f64).sin()
            })
        })
        .collect();
    ArmSegment {
        dt_s: dt,
        base: vec![[0.0, 0.0, 0.0]; n],
        arm,
    }
}

struct Fixture {
    model: RobotModel,
    collision: CollisionModel,
}

fn fixture() -> Fixture {
    let model = RobotModel::builtin();
    let collision = CollisionModel::builtin(&model);
    Fixture { model, collision }
}

fn problem<'a>(f: &'a Fixture, obstacles: &'a [BoxObstacle]) -> StompProblem<'a> {
    StompProblem {
        model: &f.model,
        collision: &f.collision,
        obstacles,
        rate_limits: [PI; ARM_DOF],
        joint_limits_rad: StompProblem::model_limits(&f.model),
        gripper_keep_out: None,
    }
}

fn assert_ends_identical(before: &ArmSegment, after: &ArmSegment) {
    let n = before.arm.len();
    for i in [0, 1, n - 2, n - 1] {
        for j in 0..ARM_DOF {
            assert_eq!(
                before.arm[i][j].to_bits(),
                after.arm[i][j].to_bits(),
                "timestep {i} joint {j}"
            );
        }
    }
    assert_eq!(before.base, after.base);
}

#[test]
fn oscillating_motion_gets_cheaper_and_shorter_with_identical_ends() {
    let f = fixture();
    let bad = segment(START, END, 60, 0.05, 0.4);
    // The sampling alone, from the oscillating input, and with the straight start. Measured:
    // cost 71.1 -> 38.4 and 5.3, path 4.19 -> 3.19 and 1.24 rad.
    for straight_start in [false, true] {
        let settings = StompSettings {
            straight_start,
            ..Default::default()
        };
        let (good, report) = refine(&bad, &problem(&f, &[]), &settings).unwrap();
        assert!(report.cost_after < 0.6 * report.cost_before, "{report:?}");
        assert!(
            report.path_length_after_rad < 0.9 * report.path_length_before_rad,
            "{report:?}"
        );
        let expected = if straight_start {
            StompStart::Straight
        } else {
            StompStart::Polynomial
        };
        assert_eq!(report.start, expected);
        assert_ends_identical(&bad, &good);
    }
}

/// The arm swung about q1 from -1 to 1 rad over 3 s, 60 timesteps.
fn q1_sweep() -> ArmSegment {
    segment(
        [-1.0, -1.57, 1.57, -1.57, -1.57, 0.0],
        [1.0, -1.57, 1.57, -1.57, -1.57, 0.0],
        60,
        0.05,
        0.0,
    )
}

/// The TCP frame with the base at `base` and the arm at `arm`.
fn tcp_at(f: &Fixture, base: &[f64; 3], arm: &[f64; ARM_DOF]) -> robot::Frame<f64> {
    let mut data = f.model.data();
    let mut q = JointVector::zeros();
    q.fixed_rows_mut::<3>(0).copy_from_slice(base);
    q.fixed_rows_mut::<ARM_DOF>(3).copy_from_slice(arm);
    f.model.forward_kinematics(&q, &mut data);
    data.tcp
}

/// A cube of half extent `half_m` centred at `point` of the TCP frame `tcp`.
fn cube_at(name: &str, tcp: &robot::Frame<f64>, point: [f64; 3], half_m: f64) -> BoxObstacle {
    let p = tcp.transform_point(&nalgebra::Vector3::from(point));
    BoxObstacle {
        name: name.into(),
        center_m: [p.x, p.y, p.z],
        yaw_rad: 0.0,
        half_extents_m: [half_m; 3],
    }
}

/// Signed distance from `part` of the nearest of the open gripper's 5.5 mm points (the
/// check's) with the TCP at `tcp`.
fn gripper_distance(part: &BoxObstacle, tcp: &robot::Frame<f64>) -> f64 {
    let prepared = part.prepared();
    plan::part_clearance::gripper_points_g(0.0055)
        .iter()
        .map(|g| prepared.signed_distance(&tcp.transform_point(g)))
        .fold(f64::INFINITY, f64::min)
}

/// STOMP's problem with `part` as the gripper's keep-out, on STOMP's own 25 mm points.
fn with_keep_out<'a>(
    f: &'a Fixture,
    part: &'a BoxObstacle,
    points: &'a [nalgebra::Vector3<f64>],
) -> StompProblem<'a> {
    StompProblem {
        gripper_keep_out: Some(plan::stomp::GripperKeepOut {
            part,
            points_tcp: points,
        }),
        ..problem(f, &[])
    }
}

#[test]
fn a_segment_through_an_obstacle_comes_out_collision_free() {
    let f = fixture();
    let seg = q1_sweep();
    // A box around the gripper body, 0.115 m behind the TCP, where it passes at q1 = 0.
    let tcp = tcp_at(&f, &[0.0; 3], &seg.arm[30]);
    let obstacles = [cube_at("post", &tcp, [0.0, 0.0, -0.115], 0.04)];
    let (refined, report) =
        refine(&seg, &problem(&f, &obstacles), &StompSettings::default()).unwrap();
    assert!(report.clearance_before_m < 0.0, "{report:?}");
    assert!(report.clearance_after_m > 0.0, "{report:?}");
    assert_ends_identical(&seg, &refined);
}

#[test]
fn the_same_seed_gives_the_same_result() {
    let f = fixture();
    let bad = segment(START, END, 30, 0.1, 0.3);
    // From the input itself: the straight start alone would not depend on the seed.
    let settings = StompSettings {
        max_iterations: 20,
        straight_start: false,
        ..Default::default()
    };
    let a = refine(&bad, &problem(&f, &[]), &settings).unwrap();
    let b = refine(&bad, &problem(&f, &[]), &settings).unwrap();
    assert_eq!(a, b);
    let other = refine(
        &bad,
        &problem(&f, &[]),
        &StompSettings {
            seed: 1,
            ..settings
        },
    )
    .unwrap();
    assert_ne!(a.0, other.0);
}

#[test]
fn bad_settings_and_segments_are_named() {
    let f = fixture();
    let seg = segment(START, END, 30, 0.1, 0.0);
    let settings = StompSettings {
        noise_decay: 1.5,
        ..Default::default()
    };
    let e = refine(&seg, &problem(&f, &[]), &settings).unwrap_err();
    assert!(
        matches!(
            e,
            StompError::BadSetting {
                field: "noise_decay",
                ..
            }
        ),
        "{e}"
    );
    let short = segment(START, END, 4, 0.1, 0.0);
    let e = refine(&short, &problem(&f, &[]), &StompSettings::default()).unwrap_err();
    assert!(e.to_string().contains("4 timesteps"), "{e}");
}

#[test]
fn refined_joints_stay_inside_their_limits() {
    let f = fixture();
    // Joint 1 swings past 1.05 rad in the input; the refined segment keeps to the range.
    let bad = segment(START, END, 40, 0.1, 1.0);
    let mut problem = problem(&f, &[]);
    problem.joint_limits_rad[0] = (-0.1, 1.05);
    assert!(bad.arm.iter().any(|p| p[0] > 1.05));
    for straight_start in [false, true] {
        let settings = StompSettings {
            straight_start,
            ..Default::default()
        };
        let (refined, _) = refine(&bad, &problem, &settings).unwrap();
        for p in &refined.arm {
            for (v, (lo, hi)) in p.iter().zip(problem.joint_limits_rad) {
                assert!((lo..=hi).contains(v), "{v} outside [{lo}, {hi}]");
            }
        }
        assert_ends_identical(&bad, &refined);
    }
}

/// The collision spheres do not cover the pads: a small box where a pad passes is invisible
/// to them, and STOMP leaves the sweep through it. With the box as the gripper's keep-out the
/// refined sweep keeps the open gripper's pads and palm off it (distances measured on the
/// check's 5.5 mm points, not the 25 mm ones STOMP uses).
#[test]
fn the_open_gripper_keeps_off_its_keep_out_box() {
    let f = fixture();
    let seg = q1_sweep();
    // A 20 mm cube on one pad where the sweep passes at q1 = 0.
    let part = cube_at(
        "part",
        &tcp_at(&f, &[0.0; 3], &seg.arm[30]),
        [0.0, 0.0465, 0.0],
        0.01,
    );
    let nearest = |arm: &[[f64; ARM_DOF]]| {
        arm.iter()
            .map(|a| gripper_distance(&part, &tcp_at(&f, &[0.0; 3], a)))
            .fold(f64::INFINITY, f64::min)
    };
    let points = plan::part_clearance::gripper_points_g(0.025);
    let settings = StompSettings::default();
    let (plain, _) = refine(&seg, &problem(&f, &[]), &settings).unwrap();
    let (refined, _) = refine(&seg, &with_keep_out(&f, &part, &points), &settings).unwrap();
    let through = nearest(&plain.arm);
    assert!(through < 0.0, "{through}");
    let clear = nearest(&refined.arm);
    assert!(clear > 0.5 * settings.gripper_clearance_margin_m, "{clear}");
    assert_ends_identical(&seg, &refined);
}

/// The base carries the gripper 0.1-0.2 m between STOMP's timesteps, so a pad can pass
/// through the part between two timesteps that both keep clear of it. Here the base drives at
/// 2 m/s, 0.3 m between timesteps, with the arm held still, and a 20 mm cube sits on a pad's
/// path halfway between two timesteps, more than the margin from every one: STOMP still moves
/// the gripper off it.
#[test]
fn the_keep_out_holds_between_timesteps_too() {
    let f = fixture();
    let n = 30;
    let mut seg = segment(START, START, n, 0.15, 0.0);
    seg.base = (0..n).map(|i| [0.3 * i as f64 - 4.35, 0.0, 0.0]).collect();
    let halfway = [0.5 * (seg.base[14][0] + seg.base[15][0]), 0.0, 0.0];
    let part = cube_at(
        "part",
        &tcp_at(&f, &halfway, &START),
        [0.0, 0.0465, 0.0],
        0.01,
    );
    // Along the path, 40 configurations per interval.
    let nearest_along = |arm: &[[f64; ARM_DOF]]| {
        let mut d = f64::INFINITY;
        for i in 0..n - 1 {
            for k in 0..40 {
                let s = k as f64 / 40.0;
                let lerp = |a: f64, b: f64| a + s * (b - a);
                let base = std::array::from_fn(|j| lerp(seg.base[i][j], seg.base[i + 1][j]));
                let q = std::array::from_fn(|j| lerp(arm[i][j], arm[i + 1][j]));
                d = d.min(gripper_distance(&part, &tcp_at(&f, &base, &q)));
            }
        }
        d
    };
    let settings = StompSettings::default();
    let margin = settings.gripper_clearance_margin_m;
    let at_timesteps = (0..n)
        .map(|i| gripper_distance(&part, &tcp_at(&f, &seg.base[i], &seg.arm[i])))
        .fold(f64::INFINITY, f64::min);
    assert!(at_timesteps > margin, "{at_timesteps}");
    assert!(nearest_along(&seg.arm) < 0.0);
    let points = plan::part_clearance::gripper_points_g(0.025);
    let (refined, _) = refine(&seg, &with_keep_out(&f, &part, &points), &settings).unwrap();
    let clear = nearest_along(&refined.arm);
    assert!(clear > 0.5 * margin, "{clear}");
    assert_ends_identical(&seg, &refined);
}
