//! Every constraint group's Jacobian against central finite differences, at random decision
//! vectors of the real 9-DOF model.

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use plan::groups::*;
use plan::kinematics::Kinematics;
use plan::parametrisation::{DecisionLayout, Interval, ALL_INTERVALS, DOF};
use plan::probability::LogisticStandIn;
use plan::scenario::UncertaintySpec;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_decision(rng: &mut ChaCha8Rng) -> Vec<f64> {
    let layout = DecisionLayout::default();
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
    let mut rng = ChaCha8Rng::seed_from_u64(seeds);
    for _ in 0..3 {
        let x = random_decision(&mut rng);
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
    let table = robot::BoxObstacle {
        name: "table".into(),
        center_m: [3.2, 4.2, 0.375],
        yaw_rad: 0.3,
        half_extents_m: [0.3, 0.3, 0.375],
    };
    let c = CollisionAvoidance::new(vec![table], 0.01, kin);
    assert_jacobian(
        &SampledGroup::new(c, &ALL_INTERVALS, 3, DecisionLayout::default()),
        12,
        1e-5,
    );
}
