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

#[test]
fn a_segment_through_an_obstacle_comes_out_collision_free() {
    let f = fixture();
    let seg = segment(
        [-1.0, -1.57, 1.57, -1.57, -1.57, 0.0],
        [1.0, -1.57, 1.57, -1.57, -1.57, 0.0],
        60,
        0.05,
        0.0,
    );
    // A box around the wrist where it passes at q1 = 0.
    let mut data = f.model.data();
    let mut q = JointVector::zeros();
    q.fixed_rows_mut::<ARM_DOF>(3).copy_from_slice(&seg.arm[30]);
    f.model.forward_kinematics(&q, &mut data);
    // Centred on the gripper body, 0.115 m behind the TCP.
    let p = data
        .tcp
        .transform_point(&nalgebra::Vector3::new(0.0, 0.0, -0.115));
    let obstacles = [BoxObstacle {
        name: "post".into(),
        center_m: [p.x, p.y, p.z],
        yaw_rad: 0.0,
        half_extents_m: [0.04, 0.04, 0.04],
    }];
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
