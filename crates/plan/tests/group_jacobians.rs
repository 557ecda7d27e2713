//! Every constraint group's Jacobian against central finite differences, at random decision
//! vectors of the real 9-DOF model.

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use plan::groups::*;
use plan::kinematics::Kinematics;
use plan::parametrisation::{
    DecisionLayout, FlatSpline, Interval, LeadWindow, Parametrisation, ALL_INTERVALS, DOF,
};
use plan::probability::{HoldSpeed, LogisticStandIn};
use plan::scenario::UncertaintySpec;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_decision_in(rng: &mut ChaCha8Rng, layout: &DecisionLayout) -> Vec<f64> {
    let mut x: Vec<f64> = (0..layout.len())
        .map(|_| rng.gen_range(-0.6..0.6))
        .collect();
    // A base that moves a few metres, arm near a typical working pose.
    for k in layout.coefficients(0) {
        x[k] *= 5.0;
    }
    for k in layout.coefficients(1) {
        x[k] *= 5.0;
    }
    let home = [0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
    for j in 0..6 {
        x[layout.coefficients(3 + j).start] += home[j];
    }
    x[layout.duration()] = rng.gen_range(10.0..20.0);
    x[layout.t1()] = rng.gen_range(3.0..5.0);
    x[layout.t2()] = rng.gen_range(5.5..7.0);
    x[layout.sg()] = rng.gen_range(0.1..0.5);
    x
}

fn assert_jacobian(group: &dyn ConstraintGroup, seeds: u64, tolerance: f64) {
    assert_jacobian_in(group, &DecisionLayout::default(), seeds, tolerance);
}

fn assert_jacobian_in(
    group: &dyn ConstraintGroup,
    layout: &DecisionLayout,
    seeds: u64,
    tolerance: f64,
) {
    let mut rng = ChaCha8Rng::seed_from_u64(seeds);
    for _ in 0..3 {
        let x = random_decision_in(&mut rng, layout);
        let err = jacobian_error(group, &x, 1e-6);
        assert!(err < tolerance, "{}: Jacobian error {err:e}", group.name());
    }
}

/// Max |analytic - central difference| / (1 + |fd|), and the declared columns cover the
/// non-zeros.
fn jacobian_error(group: &dyn ConstraintGroup, x: &[f64], h: f64) -> f64 {
    let m = group.num_rows();
    let n = x.len();
    let mut values = vec![0.0; m];
    let mut jac = vec![0.0; m * n];
    group.evaluate(x, &mut values, Some(&mut jac));
    let sparsity = group.sparsity();
    assert_eq!(
        sparsity.len(),
        m,
        "{}: one sparsity row per constraint row",
        group.name()
    );
    let mut worst = 0.0f64;
    for c in 0..n {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[c] += h;
        xm[c] -= h;
        let (mut vp, mut vm) = (vec![0.0; m], vec![0.0; m]);
        group.evaluate(&xp, &mut vp, None);
        group.evaluate(&xm, &mut vm, None);
        for r in 0..m {
            let fd = (vp[r] - vm[r]) / (2.0 * h);
            if !sparsity[r].contains(&c) {
                assert!(
                    fd.abs() < 1e-9,
                    "{}: row {r} column {c} missing from the structure",
                    group.name()
                );
            }
            worst = worst.max((jac[r * n + c] - fd).abs() / (1.0 + fd.abs()));
        }
    }
    worst
}

fn target() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(3.0, 4.0, 0.79),
        UnitQuaternion::from_euler_angles(0.3, 1.2, -0.4),
    )
}

#[test]
fn path_groups_match_finite_differences() {
    let m = 5;
    assert_jacobian(
        &SampledGroup::new(
            NonHolonomic {
                band_mps: 0.02,
                check_slack: 1.5,
            },
            &ALL_INTERVALS,
            m,
            DecisionLayout::default(),
        ),
        1,
        1e-6,
    );
    assert_jacobian(
        &SampledGroup::new(
            JointLimits {
                limits_rad: [(-6.0, 6.0); 6],
                sampling_margin_rad: 0.02,
            },
            &ALL_INTERVALS,
            m,
            DecisionLayout::default(),
        ),
        2,
        1e-6,
    );
    assert_jacobian(
        &SampledGroup::new(
            JointRates {
                limit_radps: std::f64::consts::PI,
                sampling_margin_radps: 0.0,
            },
            &ALL_INTERVALS,
            m,
            DecisionLayout::default(),
        ),
        3,
        1e-6,
    );
    assert_jacobian(
        &SampledGroup::new(
            BaseSpeed { limit_mps: 2.0 },
            &ALL_INTERVALS,
            m,
            DecisionLayout::default(),
        ),
        4,
        1e-6,
    );
}

#[test]
fn point_groups_match_finite_differences() {
    let mut start = [0.0; DOF];
    start[2] = 0.5;
    assert_jacobian(&StartState::new(start, DecisionLayout::default()), 5, 1e-7);
    assert_jacobian(
        &GoalRegionGroup::new([8.0, 0.0], 0.0, 0.5, 0.78, false, DecisionLayout::default()),
        6,
        1e-6,
    );
    assert_jacobian(
        &GoalRegionGroup::new([8.0, 0.0], 0.0, 0.5, 0.78, true, DecisionLayout::default()),
        7,
        1e-6,
    );
    assert_jacobian(
        &TimingOrder::new([0.3, 2.25], DecisionLayout::default()),
        8,
        1e-7,
    );
    let posture = [0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
    for at_rest in [false, true] {
        assert_jacobian(
            &DepartPosture::new(
                posture,
                vec![1, 2, 3],
                0.5,
                at_rest,
                DecisionLayout::default(),
            ),
            10,
            1e-7,
        );
    }
    let model = LogisticStandIn::for_uncertainty(&UncertaintySpec {
        sigma_r_m: 0.007,
        sigma_phi_rad: 0.1745,
        gamma: 0.96,
    });
    assert_jacobian(
        &UncertaintyThreshold::new(0.96, 0.045, Arc::new(model), DecisionLayout::default()),
        9,
        1e-6,
    );
}

#[test]
fn kinematic_groups_match_finite_differences() {
    let kin = Kinematics::builtin();
    assert_jacobian(
        &GraspPose::new(target(), kin.clone(), DecisionLayout::default()),
        10,
        1e-6,
    );
    let v = GraspVelocity::new(Vector3::new(0.6, 0.8, 0.0), 0.01, 0.02, 1.5, kin.clone());
    assert_jacobian(
        &SampledGroup::new(v, &[Interval::Grasp], 5, DecisionLayout::default()),
        11,
        1e-6,
    );
    let c = CollisionAvoidance::new(vec![table()], 0.01, kin);
    assert_jacobian(
        &SampledGroup::new(c, &ALL_INTERVALS, 3, DecisionLayout::default()),
        12,
        1e-5,
    );
}

/// Raised polynomial degrees: the path, kinematic and collision groups' Jacobians, the top
/// coefficients' columns included, match central differences.
#[test]
fn groups_match_finite_differences_with_raised_degrees() {
    use plan::parametrisation::PaperPolynomials;
    let l = DecisionLayout::new(Parametrisation::Paper(PaperPolynomials {
        degrees: [7, 7, 7, 7, 7, 7, 5, 5, 5],
    }));
    let kin = Kinematics::builtin();
    let nh = NonHolonomic {
        band_mps: 0.02,
        check_slack: 1.5,
    };
    assert_jacobian_in(&SampledGroup::new(nh, &ALL_INTERVALS, 5, l), &l, 21, 1e-6);
    assert_jacobian_in(&GraspPose::new(target(), kin.clone(), l), &l, 22, 1e-6);
    let v = GraspVelocity::new(Vector3::new(0.6, 0.8, 0.0), 0.01, 0.02, 1.5, kin.clone());
    assert_jacobian_in(
        &SampledGroup::new(v, &[Interval::Grasp], 5, l),
        &l,
        23,
        1e-6,
    );
    let c = CollisionAvoidance::new(vec![table()], 0.01, kin);
    assert_jacobian_in(&SampledGroup::new(c, &ALL_INTERVALS, 3, l), &l, 24, 1e-5);
}

/// A rotated table near the paths of the random decision vectors.
fn table() -> robot::BoxObstacle {
    robot::BoxObstacle {
        name: "table".into(),
        center_m: [3.2, 4.2, 0.375],
        yaw_rad: 0.3,
        half_extents_m: [0.3, 0.3, 0.375],
    }
}

fn flat_layout(n: usize) -> DecisionLayout {
    DecisionLayout::new(Parametrisation::Flat(FlatSpline {
        control_points: n,
        start_xy_m: [0.0, 0.0],
        start_yaw_rad: std::f64::consts::FRAC_PI_6,
    }))
}

/// A flat decision vector: the base drives ~8 m forwards past (3, 3), arm near a working pose.
fn random_flat_decision(rng: &mut ChaCha8Rng, layout: &DecisionLayout) -> Vec<f64> {
    let mut x: Vec<f64> = (0..layout.len())
        .map(|_| rng.gen_range(-0.6..0.6))
        .collect();
    let n = layout.coefficients(3).len();
    let xb = layout.coefficients(0).start;
    x[xb] = rng.gen_range(0.3..1.0);
    x[xb + 1] = rng.gen_range(1.2..2.0);
    for i in 4..n {
        let s = i as f64 / (n - 1) as f64;
        x[xb + 2 + i - 4] = 8.0 * s + rng.gen_range(-0.2..0.2);
        x[layout.coefficients(1).start + i - 4] =
            3.0 * (std::f64::consts::PI * s).sin() + rng.gen_range(-0.2..0.2);
    }
    let home = [0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
    for (j, h) in home.iter().enumerate() {
        for k in layout.coefficients(3 + j) {
            x[k] += h;
        }
    }
    x[layout.duration()] = rng.gen_range(10.0..20.0);
    x[layout.t1()] = rng.gen_range(3.0..5.0);
    x[layout.t2()] = rng.gen_range(5.5..7.0);
    x[layout.sg()] = rng.gen_range(0.1..0.5);
    x
}

fn assert_flat_jacobian(group: &dyn ConstraintGroup, layout: &DecisionLayout, seed: u64, tol: f64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..2 {
        let x = random_flat_decision(&mut rng, layout);
        let err = jacobian_error(group, &x, 1e-6);
        assert!(err < tol, "flat {}: Jacobian error {err:e}", group.name());
    }
}

/// Every group laid out for the flat parametrisation: exact Jacobians (the heading's partials
/// through the base control points included) and structural columns that cover the
/// non-zeros (per-sample B-spline supports).
#[test]
fn every_group_matches_finite_differences_with_the_flat_parametrisation() {
    let l = flat_layout(12);
    let m = 5;
    let kin = Kinematics::builtin();
    let sampled: Vec<(Box<dyn ConstraintGroup>, f64)> = vec![
        (
            Box::new(SampledGroup::new(
                NonHolonomic {
                    band_mps: 0.02,
                    check_slack: 1.5,
                },
                &ALL_INTERVALS,
                m,
                l,
            )),
            1e-6,
        ),
        (
            Box::new(SampledGroup::new(
                JointLimits {
                    limits_rad: [(-6.0, 6.0); 6],
                    sampling_margin_rad: 0.02,
                },
                &ALL_INTERVALS,
                m,
                l,
            )),
            1e-6,
        ),
        (
            Box::new(SampledGroup::new(
                JointRates {
                    limit_radps: std::f64::consts::PI,
                    sampling_margin_radps: 0.25,
                },
                &ALL_INTERVALS,
                m,
                l,
            )),
            1e-6,
        ),
        (
            Box::new(SampledGroup::new(
                BaseSpeed { limit_mps: 2.0 },
                &ALL_INTERVALS,
                m,
                l,
            )),
            1e-6,
        ),
        (
            Box::new(StartState::new(
                [0.0, 0.0, 0.5, 0.0, -1.2, 1.6, -0.4, 1.57, 0.0],
                l,
            )),
            1e-7,
        ),
        (
            Box::new(GoalRegionGroup::new([8.0, 0.0], 0.0, 0.5, 0.78, false, l)),
            1e-6,
        ),
        (Box::new(TimingOrder::new([0.3, 2.25], l)), 1e-7),
        (
            Box::new(DepartPosture::new(
                [0.0, -1.2, 1.6, -0.4, 1.57, 0.0],
                vec![0, 1, 2, 3, 4, 5],
                0.3,
                true,
                l,
            )),
            1e-7,
        ),
        (Box::new(GraspPose::new(target(), kin.clone(), l)), 1e-6),
        (
            Box::new(SampledGroup::new(
                GraspVelocity::new(Vector3::new(0.6, 0.8, 0.0), 0.01, 0.02, 1.5, kin.clone()),
                &[Interval::Grasp],
                m,
                l,
            )),
            1e-6,
        ),
    ];
    for (k, (group, tol)) in sampled.iter().enumerate() {
        assert_flat_jacobian(group.as_ref(), &l, 20 + k as u64, *tol);
    }
    let c = CollisionAvoidance::new(vec![table()], 0.01, kin);
    assert_flat_jacobian(&SampledGroup::new(c, &ALL_INTERVALS, 3, l), &l, 40, 1e-5);
    // The B-spline rows are sparse: an approach sample near the start touches none of the
    // control points of the last spans.
    let g = SampledGroup::new(
        JointLimits {
            limits_rad: [(-6.0, 6.0); 6],
            sampling_margin_rad: 0.02,
        },
        &[Interval::Approach],
        m,
        l,
    );
    let first = &g.sparsity()[6]; // sample 1 (fraction 0.25), joint 1
    assert!(first.len() < l.coefficients(3).len(), "{first:?}");
}

/// The acceleration limits and the hold after T2 with both parametrisations: exact Jacobians
/// (second derivatives of q through the coefficients and T, T1, T2; the flat heading's through
/// the base control points) and structural columns that cover the non-zeros.
#[test]
fn acceleration_and_hold_groups_match_finite_differences() {
    let bounds = AccelerationBounds {
        base_linear_mps2: Some(1.0),
        heading_radps2: Some(2.0),
        joint_radps2: Some(3.0),
    };
    let kin = Kinematics::builtin();
    let twist = || GraspVelocity::new(Vector3::new(0.6, 0.8, 0.0), 0.01, 0.02, 1.5, kin.clone());
    let paper = DecisionLayout::default();
    assert_jacobian(&AccelerationLimits::new(bounds, 5, 0.0, paper), 50, 1e-6);
    assert_jacobian(&GraspHold::hold(twist(), 0.15, 4, paper), 51, 1e-6);
    let l = flat_layout(12);
    assert_flat_jacobian(&AccelerationLimits::new(bounds, 5, 0.08, l), &l, 52, 1e-6);
    assert_flat_jacobian(&GraspHold::hold(twist(), 0.15, 4, l), &l, 53, 1e-6);
    // A stop over 20 mm: at the tests' S_g (0.1-0.5 m/s) the hold's samples fall on both
    // sides of the stop.
    let stop = HoldSpeed::StopWithin { advance_m: 0.02 };
    assert_jacobian(
        &GraspHold::hold(twist(), 0.15, 4, paper).with_speed(stop),
        56,
        1e-6,
    );
    assert_flat_jacobian(
        &GraspHold::hold(twist(), 0.15, 4, l).with_speed(stop),
        &l,
        57,
        1e-6,
    );
    // The lead-in as a time (no distance), then set by its distance at every S_g the tests
    // draw (0.1 / 0.05 = 2 m/s is above them): the samples' instants then move with S_g.
    for (window, seed) in [(lead(0.3, 0.0), 54), (lead(0.05, 0.1), 58)] {
        assert_jacobian(&GraspHold::lead_in(twist(), window, 4, paper), seed, 1e-6);
        assert_flat_jacobian(
            &GraspHold::lead_in(twist(), window, 4, l),
            &l,
            seed + 10,
            1e-6,
        );
    }
    // One limit alone gives its rows only: 6 joint rows at 3 x 5 samples.
    let joints = AccelerationBounds {
        joint_radps2: Some(3.0),
        ..Default::default()
    };
    assert_eq!(
        AccelerationLimits::new(joints, 5, 0.0, paper).num_rows(),
        90
    );
}

/// The independent check of the acceleration rows on a known motion: the paper's polynomials
/// with x(t) = a t^2 / 2 (a = 0.8 m/s^2), y = 0, the heading turning at a constant 0.3 rad/s^2
/// and joint 1 at 1.5 rad/s^2. Limits above every acceleration pass; each limit below its
/// quantity fails by exactly the ratio minus one.
#[test]
fn acceleration_check_measures_known_accelerations() {
    use plan::parametrisation::{PolynomialTrajectory, Timing};
    let big_t = 10.0;
    let mut coefficients: Vec<Vec<f64>> = plan::parametrisation::DEGREES
        .iter()
        .map(|d| vec![0.0; d + 1])
        .collect();
    // q(t) = c2 (t/T)^2 has acceleration 2 c2 / T^2.
    coefficients[0][2] = 0.8 * big_t * big_t / 2.0;
    coefficients[2][2] = 0.3 * big_t * big_t / 2.0;
    coefficients[3][2] = 1.5 * big_t * big_t / 2.0;
    let trajectory = PolynomialTrajectory {
        coefficients,
        timing: Timing {
            duration_s: big_t,
            t1_s: 4.0,
            t2_s: 5.0,
            sg_mps: 0.3,
        },
        parametrisation: Parametrisation::default(),
    };
    let layout = DecisionLayout::default();
    let check = |bounds: AccelerationBounds| {
        AccelerationLimits::new(bounds, 10, 0.0, layout).dense_violation(&trajectory, 1000.0)
    };
    let loose = AccelerationBounds {
        base_linear_mps2: Some(0.81),
        heading_radps2: Some(0.31),
        joint_radps2: Some(1.51),
    };
    assert_eq!(check(loose), 0.0);
    for (bounds, expected) in [
        (
            AccelerationBounds {
                base_linear_mps2: Some(0.4),
                ..loose
            },
            1.0,
        ),
        (
            AccelerationBounds {
                heading_radps2: Some(0.2),
                ..loose
            },
            0.5,
        ),
        (
            AccelerationBounds {
                joint_radps2: Some(1.0),
                ..loose
            },
            0.5,
        ),
    ] {
        let v = check(bounds);
        assert!((v - expected).abs() < 1e-6, "{bounds:?}: {v} vs {expected}");
    }
}

/// A group's row values at `x` with their lower and upper bounds.
fn rows_at(g: &dyn ConstraintGroup, x: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = g.num_rows();
    let (mut lo, mut hi, mut val) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    g.bounds(&mut lo, &mut hi);
    g.evaluate(x, &mut val, None);
    (val, lo, hi)
}

/// A lead-in of at least `min_s` and at least `distance_m` of travel at S_g.
fn lead(min_s: f64, distance_m: f64) -> LeadWindow {
    LeadWindow { min_s, distance_m }
}

/// The grasp twist rows along n_g = x with the scenarios' default bands.
fn twist_along_x() -> GraspVelocity {
    GraspVelocity::new(
        Vector3::new(1.0, 0.0, 0.0),
        0.01,
        0.02,
        1.5,
        Kinematics::builtin(),
    )
}

/// The base at the origin and the arm at rest in a home posture, the paper's polynomials.
fn resting_arm(
    timing: plan::parametrisation::Timing,
) -> plan::parametrisation::PolynomialTrajectory {
    let mut coefficients: Vec<Vec<f64>> = plan::parametrisation::DEGREES
        .iter()
        .map(|d| vec![0.0; d + 1])
        .collect();
    for (j, h) in [0.0, -1.2, 1.6, -0.4, 1.57, 0.0].iter().enumerate() {
        coefficients[3 + j][0] = *h;
    }
    plan::parametrisation::PolynomialTrajectory {
        coefficients,
        timing,
        parametrisation: Parametrisation::default(),
    }
}

/// The hold rows see the gripper after T2: a trajectory whose arm is still at T2 but swings
/// right after it passes the grasp-interval rows and fails the hold's dense check, and one that
/// ends before the hold is over fails it outright.
#[test]
fn hold_check_sees_the_motion_after_t2() {
    use plan::parametrisation::Timing;
    let hold = GraspHold::hold(twist_along_x(), 0.15, 5, DecisionLayout::default());
    let big_t = 10.0;
    let timing = |t2_s: f64| Timing {
        duration_s: big_t,
        t1_s: t2_s - 1.0,
        t2_s,
        sg_mps: 0.0,
    };
    // At rest with S_g = 0: the twist is held exactly.
    let still = resting_arm(timing(5.0));
    assert_eq!(hold.dense_violation(&still, 1000.0), 0.0);
    // The shoulder pan accelerating from rest at T1 = T2 = 0 (its rate grows as 2 c2 t / T^2:
    // 0.3 rad/s after 0.15 s): at rest through the grasp interval, moving in the hold.
    let mut swinging = still.clone();
    swinging.coefficients[3][2] = 100.0;
    swinging.timing = timing(0.0);
    swinging.timing.t1_s = 0.0;
    let grasp = SampledGroup::new(
        twist_along_x(),
        &[Interval::Grasp],
        5,
        DecisionLayout::default(),
    );
    assert_eq!(grasp.dense_violation(&swinging, 1000.0), 0.0);
    assert!(hold.dense_violation(&swinging, 1000.0) > hold.check_tolerance());
    let mut short = still.clone();
    short.timing = timing(big_t - 0.1);
    assert_eq!(hold.dense_violation(&short, 1000.0), f64::INFINITY);
}

/// A hold whose model stops the gripper (P3's 4 mm) fails a gripper that keeps S_g through it,
/// which the hold of a model keeping S_g passes; the stopping hold's sampled rows see it too.
#[test]
fn stopping_hold_fails_a_gripper_that_keeps_sg() {
    use plan::parametrisation::Timing;
    let (big_t, sg) = (10.0, 0.1);
    let hold = |speed: HoldSpeed| {
        GraspHold::hold(twist_along_x(), 0.15, 5, DecisionLayout::default()).with_speed(speed)
    };
    // The base driving along x at S_g, the arm at rest: the TCP moves at S_g along n_g = x.
    let mut cruising = resting_arm(Timing {
        duration_s: big_t,
        t1_s: 4.0,
        t2_s: 5.0,
        sg_mps: sg,
    });
    cruising.coefficients[0][1] = sg * big_t;
    let keep = hold(HoldSpeed::KeepSg);
    let stop = hold(HoldSpeed::StopWithin { advance_m: 0.004 });
    assert!(keep.dense_violation(&cruising, 1000.0) < 1e-9);
    // At rest after 80 ms, the band allows 0 m/s along n_g: 0.1 m/s is 0.1 beyond it.
    let v = stop.dense_violation(&cruising, 1000.0);
    assert!((v - sg).abs() < 1e-6, "{v}");
    let layout = DecisionLayout::default();
    let x = cruising.to_decision(&layout);
    let rows = |g: &GraspHold| {
        let (val, lo, hi) = rows_at(g, &x);
        bound_violation(&val, &lo, &hi)
    };
    assert!(rows(&keep) < 1e-9);
    assert!((rows(&stop) - sg).abs() < 1e-6);
}

/// The flat arm's joint limits on its control points: limits set to the control points' own
/// extremes (the tightest the rows allow) and the 1 kHz check finds every joint within them at
/// every instant (the convex hull property), while limits 0.01 rad inside them fail.
#[test]
fn control_point_limits_hold_the_whole_flat_arm() {
    use plan::parametrisation::PolynomialTrajectory;
    let l = flat_layout(10);
    let mut rng = ChaCha8Rng::seed_from_u64(60);
    let x = random_flat_decision(&mut rng, &l);
    let hull: [(f64, f64); 6] = std::array::from_fn(|k| {
        l.coefficients(3 + k)
            .map(|c| x[c])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
    });
    let group = ControlPointLimits::new(hull, l);
    assert_flat_jacobian(&group, &l, 61, 1e-9);
    let m = group.num_rows();
    let (mut lo, mut hi, mut v) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    group.bounds(&mut lo, &mut hi);
    group.evaluate(&x, &mut v, None);
    assert_eq!(bound_violation(&v, &lo, &hi), 0.0);
    let trajectory = PolynomialTrajectory::from_decision(&l, &x);
    assert_eq!(group.dense_violation(&trajectory, 1000.0), 0.0);
    let inside = hull.map(|(a, b)| (a + 0.01, b - 0.01));
    let tight = ControlPointLimits::new(inside, l);
    assert!(tight.dense_violation(&trajectory, 1000.0) > tight.check_tolerance());
}

/// The flat base's speed on its velocity control points: exact Jacobian (through the start
/// ray's d2, d3, the free control points and T), the hull's largest speed at or above the
/// largest speed the 1 kHz grid finds (the convex hull property), and a limit at the hull's
/// largest speed passes the check; the paper's polynomials get no such group.
#[test]
fn control_point_base_speed_bounds_the_flat_base_everywhere() {
    use plan::parametrisation::PolynomialTrajectory;
    assert!(ControlPointBaseSpeed::new(2.0, DecisionLayout::default()).is_none());
    let l = flat_layout(12);
    let group = ControlPointBaseSpeed::new(2.0, l).unwrap();
    assert_eq!(group.num_rows(), 10);
    assert_flat_jacobian(&group, &l, 62, 1e-8);
    let mut rng = ChaCha8Rng::seed_from_u64(63);
    for _ in 0..5 {
        let x = random_flat_decision(&mut rng, &l);
        let mut v = vec![0.0; group.num_rows()];
        group.evaluate(&x, &mut v, None);
        let hull_max_mps = v.iter().copied().fold(0.0, f64::max).sqrt();
        let trajectory = PolynomialTrajectory::from_decision(&l, &x);
        let dense_max_mps = SampledGroup::new(BaseSpeed { limit_mps: 0.0 }, &ALL_INTERVALS, 2, l)
            .dense_violation(&trajectory, 1000.0)
            .sqrt();
        assert!(
            dense_max_mps <= hull_max_mps * (1.0 + 1e-12) && dense_max_mps > 0.5 * hull_max_mps,
            "dense {dense_max_mps} m/s, hull {hull_max_mps} m/s"
        );
        let at_hull = ControlPointBaseSpeed::new(hull_max_mps, l).unwrap();
        // Zero but for rounding where the curve touches the hull (its end points).
        assert!(at_hull.dense_violation(&trajectory, 1000.0) < 1e-12);
    }
}

/// The grasp-velocity band lies below S_g along n_g (rho is imposed at S_g and falls with the
/// gripper's speed) and is symmetric across n_g: the base driving straight moves the TCP by the
/// base's velocity, so its rows are known in closed form.
#[test]
fn grasp_velocity_band_never_lets_the_gripper_approach_faster_than_sg() {
    let (c, s) = (0.6, 0.8);
    let twist = GraspVelocity::new(
        Vector3::new(c, s, 0.0),
        0.01,
        0.02,
        1.5,
        Kinematics::builtin(),
    );
    let (mut lower, mut upper) = ([0.0; 6], [0.0; 6]);
    twist.bounds(&mut lower, &mut upper);
    assert_eq!((lower[0], upper[0]), (-0.02, 0.0));
    assert_eq!((lower[1], upper[1]), (-0.01, 0.01));
    assert_eq!((lower[3], upper[3]), (-0.02, 0.02));
    let q = [1.0, 2.0, 0.3, 0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
    let inside = |speed_mps: f64, sg: f64| {
        // The base translating at `speed_mps` along world x.
        let mut qd = [0.0; DOF];
        qd[0] = speed_mps;
        let mut rows = PointRows::new(6);
        twist.evaluate_values(&q, &qd, sg, &mut rows);
        assert!((rows.values[0] - (speed_mps * c - sg)).abs() < 1e-12);
        assert!((rows.values[1] + speed_mps * s).abs() < 1e-12, "across n_g");
        assert!(rows.values[2].abs() < 1e-12 && rows.values[3..].iter().all(|w| w.abs() < 1e-12));
        (0..6).all(|k| lower[k] <= rows.values[k] && rows.values[k] <= upper[k])
    };
    // A base moving along x also moves the TCP across n_g (0.8 of its speed), within the
    // +-0.01 m/s band below 0.0125 m/s.
    let v = 0.012;
    assert!(inside(v, v * c), "exactly S_g along n_g");
    assert!(
        inside(v, v * c + 0.015),
        "slower than S_g by less than twice the band"
    );
    assert!(!inside(v, v * c - 0.001), "faster than S_g");
    assert!(!inside(v, v * c + 0.021), "slower than the band allows");
    assert!(!inside(0.013, 0.013 * c), "beyond the band across n_g");
}

/// The lead-in rows see the gripper before T1: an arm at rest at the grasp instant but swinging
/// into it passes the grasp-interval rows and fails the lead-in's dense check, and a lead-in
/// that would start before t = 0 fails outright.
#[test]
fn lead_in_check_sees_the_motion_before_t1() {
    use plan::parametrisation::Timing;
    let lead_in = GraspHold::lead_in(
        twist_along_x(),
        lead(0.15, 0.0),
        5,
        DecisionLayout::default(),
    );
    assert_eq!(lead_in.name(), "grasp_lead_in");
    let at = |t_s: f64| Timing {
        duration_s: 10.0,
        t1_s: t_s,
        t2_s: t_s,
        sg_mps: 0.0,
    };
    let still = resting_arm(at(5.0));
    assert_eq!(lead_in.dense_violation(&still, 1000.0), 0.0);
    // The shoulder pan's rate (c1 + 2 c2 tau) / T vanishes at tau = 0.5 (t = 5 s) and is
    // 0.3 rad/s 0.15 s before it.
    let mut swinging = still.clone();
    swinging.coefficients[3][1] = -100.0;
    swinging.coefficients[3][2] = 100.0;
    let grasp = SampledGroup::new(
        twist_along_x(),
        &[Interval::Grasp],
        5,
        DecisionLayout::default(),
    );
    assert!(grasp.dense_violation(&swinging, 1000.0) < 1e-12);
    assert!(lead_in.dense_violation(&swinging, 1000.0) > lead_in.check_tolerance());
    let mut early = still.clone();
    early.timing = at(0.1);
    assert_eq!(lead_in.dense_violation(&early, 1000.0), f64::INFINITY);
}

/// A lead-in set by its distance sees a slow grasp's approach where a time alone does not: the
/// base drives along n_g = x at v(t) = S_g + k (t - T1)^2 (arm at rest), so the gripper is
/// k dt^2 faster than S_g dt before T1. With S_g = 0.1 m/s and k = 0.1 m/s^3 that is 2.5e-4
/// m/s at 50 ms (inside the check's tolerance) and 0.025 m/s at 0.5 s = 50 mm / S_g (outside
/// it). A T1 shorter than the window fails outright, on the dense grid and on the row that
/// keeps the window inside [0, T].
#[test]
fn lead_in_set_by_distance_sees_a_slow_grasps_approach() {
    use plan::parametrisation::Timing;
    let (big_t, t1, sg, k) = (10.0, 4.0, 0.1, 0.1);
    let timing = Timing {
        duration_s: big_t,
        t1_s: t1,
        t2_s: 5.0,
        sg_mps: sg,
    };
    let mut approach = resting_arm(timing);
    // x(tau) = S_g T tau + (k / 3) ((T tau - T1)^3 + T1^3), a cubic in tau.
    approach.coefficients[0][1] = sg * big_t + k * big_t * t1 * t1;
    approach.coefficients[0][2] = -k * big_t * big_t * t1;
    approach.coefficients[0][3] = k / 3.0 * big_t.powi(3);
    let layout = DecisionLayout::default();
    let by_time = GraspHold::lead_in(twist_along_x(), lead(0.05, 0.0), 10, layout);
    let by_distance = GraspHold::lead_in(twist_along_x(), lead(0.05, 0.05), 10, layout);
    assert!(by_time.dense_violation(&approach, 1000.0) < by_time.check_tolerance());
    let v = by_distance.dense_violation(&approach, 1000.0);
    assert!((v - k * 0.25).abs() < 1e-6, "{v}");
    // The sampled rows see it too: the last sample, 0.5 s before T1.
    let rows = |g: &GraspHold, x: &[f64]| {
        let (val, lo, hi) = rows_at(g, x);
        bound_violation(&val, &lo, &hi)
    };
    let x = approach.to_decision(&layout);
    assert!(rows(&by_time, &x) < by_time.check_tolerance());
    assert!((rows(&by_distance, &x) - k * 0.25).abs() < 1e-6);
    // T1 = 0.4 s < 0.5 s: the window would start before t = 0.
    let mut early = approach.clone();
    early.timing.t1_s = 0.4;
    assert_eq!(by_distance.dense_violation(&early, 1000.0), f64::INFINITY);
    let (val, lo, _) = rows_at(&by_distance, &early.to_decision(&layout));
    let n = val.len();
    assert!(
        (lo[n - 1] - val[n - 1] - 0.1).abs() < 1e-12,
        "{} {}",
        lo[n - 1],
        val[n - 1]
    );
}

/// The depart posture's independent check on a known motion: the shoulder lift from -1.2 rad
/// with q(t) = -1.2 + 0.8 (t/T)^2 ends at -0.4 rad moving at 1.6 / T rad/s. It is measured on
/// the trajectory's final state against the band, and with `at_rest` against the rate too.
#[test]
fn depart_posture_check_measures_the_final_state() {
    use plan::parametrisation::{PolynomialTrajectory, Timing};
    let big_t = 10.0;
    let mut coefficients: Vec<Vec<f64>> = plan::parametrisation::DEGREES
        .iter()
        .map(|d| vec![0.0; d + 1])
        .collect();
    coefficients[4][0] = -1.2;
    coefficients[4][2] = 0.8;
    let trajectory = PolynomialTrajectory {
        coefficients,
        timing: Timing {
            duration_s: big_t,
            t1_s: 4.0,
            t2_s: 5.0,
            sg_mps: 0.3,
        },
        parametrisation: Parametrisation::default(),
    };
    let posture = [0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
    let layout = DecisionLayout::default();
    let check = |joints: Vec<usize>, band: f64, at_rest: bool| {
        DepartPosture::new(posture, joints, band, at_rest, layout)
            .dense_violation(&trajectory, 1000.0)
    };
    // 0.8 rad from the posture: 0.3 rad beyond a 0.5 rad band, none beyond 0.8 rad.
    assert!((check(vec![1], 0.5, false) - 0.3).abs() < 1e-12);
    assert!(check(vec![1], 0.8 + 1e-9, false) == 0.0);
    // At rest: the final rate 2 x 0.8 / T.
    assert!((check(vec![1], 0.9, true) - 1.6 / big_t).abs() < 1e-12);
    // Joints the rows leave out do not count (the pan joint is at 0, the posture's value).
    assert_eq!(check(vec![0], 0.0, true), 0.0);
    // The rows on the decision vector give the same final state.
    let x = trajectory.to_decision(&layout);
    let group = DepartPosture::new(posture, vec![1], 0.5, true, layout);
    let mut values = vec![0.0; group.num_rows()];
    group.evaluate(&x, &mut values, None);
    assert!((values[0] + 0.4).abs() < 1e-12 && (values[1] - 1.6 / big_t).abs() < 1e-12);
}

/// The flat base's no-reversing rows: exact Jacobian; a base driving forwards past the table
/// meets them and the dense grid sees no reversal; one that drives 4 m out along its start
/// ray and comes back to 2 m breaks a row and the dense grid sees the reversal (-cos = 1);
/// wherever the rows hold, on randomly bent forward paths, the dense grid agrees (the convex
/// hull argument); the paper's polynomials get no such group.
#[test]
fn forward_motion_rows_exclude_reversal_everywhere() {
    use plan::parametrisation::PolynomialTrajectory;
    assert!(ForwardMotion::new(DecisionLayout::default()).is_none());
    let l = flat_layout(12);
    let group = ForwardMotion::new(l).unwrap();
    // Pairs of the 10 velocity control points no more than 3 apart: 7 x 3 + 2 + 1.
    assert_eq!(group.num_rows(), 24);
    assert_flat_jacobian(&group, &l, 64, 1e-8);
    let (mut lower, mut upper) = (vec![0.0; 24], vec![0.0; 24]);
    group.bounds(&mut lower, &mut upper);
    let rows = |x: &[f64]| {
        let mut v = vec![0.0; 24];
        group.evaluate(x, &mut v, None);
        v
    };
    let holds = |v: &[f64]| v.iter().zip(&lower).all(|(v, lo)| v >= lo);

    let mut rng = ChaCha8Rng::seed_from_u64(65);
    let forward = random_flat_decision(&mut rng, &l);
    assert!(holds(&rows(&forward)));
    let trajectory = PolynomialTrajectory::from_decision(&l, &forward);
    assert!(group.dense_violation(&trajectory, 1000.0) <= group.check_tolerance());

    let mut back = forward.clone();
    let (xb, yb) = (l.coefficients(0).start, l.coefficients(1).start);
    let (s, c) = std::f64::consts::FRAC_PI_6.sin_cos();
    back[xb] = 0.5;
    back[xb + 1] = 1.0;
    let along = [1.8, 2.8, 3.6, 4.0, 3.6, 2.8, 2.2, 2.0];
    for (i, d) in along.iter().enumerate() {
        back[xb + 2 + i] = d * c;
        back[yb + i] = d * s;
    }
    assert!(!holds(&rows(&back)));
    let reversing = PolynomialTrajectory::from_decision(&l, &back);
    assert!(group.dense_violation(&reversing, 1000.0) > 0.99);

    let mut agreed = 0;
    for _ in 0..40 {
        let mut x = random_flat_decision(&mut rng, &l);
        // The free x control points (x_4..x_11) and then every y one (y_4..y_11): adjacent.
        assert_eq!(yb, xb + 10);
        for v in &mut x[xb + 2..yb + 8] {
            *v += rng.gen_range(-0.3..0.3);
        }
        if holds(&rows(&x)) {
            agreed += 1;
            let trajectory = PolynomialTrajectory::from_decision(&l, &x);
            assert!(group.dense_violation(&trajectory, 1000.0) <= group.check_tolerance());
        }
    }
    assert!(agreed >= 10, "only {agreed} of 40 bent paths met the rows");
}
