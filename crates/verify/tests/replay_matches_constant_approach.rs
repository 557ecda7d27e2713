//! A planned motion that is exactly the simulator's constant approach (base driving straight
//! along n_g at S_g with the arm frozen at the grasp configuration, after T2 moving on like the
//! simulator's grasp strategy does) must, once sampled at 100 Hz, interpolated, put through FK and replayed,
//! give the labels of the simulator's own constant-approach rollout.

use std::path::Path;

use nalgebra::Vector3;
use plan::output::TrajectorySample;
use plan::Scenario;
use robot::{IkSettings, RobotModel};
use sim::math::{Pose, Vector};
use sim::{
    BuiltinPart, GraspSimulator, GraspStrategy, OutcomeKind, PalmMotion, PartOffset, SimParams,
};
use verify::{build_replay, builtin_part, hold_speed, PlannedGrasp, ReplaySettings};

const T2_S: f64 = 3.0;
const T_S: f64 = 4.0;
const RATE_HZ: f64 = 100.0;

fn scenario(file: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets/scenarios")
        .join(file);
    Scenario::from_file(&path).expect("shipped scenario")
}

/// Distance travelled along n_g at time tau after T2, and its rate: constant S_g, except
/// that a strategy with a hold advance d decelerates uniformly to rest over d after T2.
fn along(tau: f64, sg: f64, hold_advance_m: Option<f64>) -> (f64, f64) {
    match hold_advance_m {
        Some(d) if tau > 0.0 => {
            let stop_s = 2.0 * d / sg;
            let r = tau.min(stop_s);
            (sg * (r - r * r / (2.0 * stop_s)), sg * (1.0 - r / stop_s))
        }
        _ => (sg * tau, sg),
    }
}

/// A base position behind the grasp from which the arm reaches it, and that configuration (all
/// nine DOFs); n_g and the horizontal direction to its left.
struct Reach {
    base_xy: [f64; 2],
    q: [f64; 9],
    n_g: Vector3<f64>,
    left: Vector3<f64>,
}

fn reach(scenario: &Scenario, robot: &RobotModel) -> Reach {
    let grasp_pose = scenario.grasp_pose_world();
    let yaw = scenario.part.yaw_rad;
    let n_g = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
    let left = Vector3::new(-yaw.sin(), yaw.cos(), 0.0);
    let target = grasp_pose.translation.vector;
    let (base_xy, arm) = [0.6, 0.5, 0.7, 0.4]
        .iter()
        .flat_map(|back| [0.0, 0.15, -0.15].map(|side| (*back, side)))
        .find_map(|(back, side)| {
            let xy = target - n_g * back + left * side;
            robot
                .solve_arm_ik(
                    [xy.x, xy.y, yaw],
                    &grasp_pose,
                    &[0.0, -1.2, 1.6, -0.4, 1.57, 0.0],
                    &IkSettings::default(),
                )
                .ok()
                .map(|q| ([xy.x, xy.y], q))
        })
        .expect("a base pose from which the arm reaches the grasp");
    Reach {
        base_xy,
        q: arm.as_slice().try_into().unwrap(),
        n_g,
        left,
    }
}

/// Samples at 100 Hz over [0, `t_s`] of the arm frozen as in `q`, on a base at heading `yaw`
/// whose position and velocity in the plane are `base(t)`.
fn frozen_arm_samples(
    q: [f64; 9],
    yaw: f64,
    t_s: f64,
    base: impl Fn(f64) -> ([f64; 2], [f64; 2]),
) -> Vec<TrajectorySample> {
    let steps = (t_s * RATE_HZ).round() as usize;
    (0..=steps)
        .map(|k| {
            let t = k as f64 / RATE_HZ;
            let (xy, v) = base(t);
            let mut position = q;
            position[..2].copy_from_slice(&xy);
            position[2] = yaw;
            let mut velocity = [0.0; 9];
            velocity[..2].copy_from_slice(&v);
            TrajectorySample {
                t_s: t,
                position,
                velocity,
                gripper_opening_m: 0.085,
            }
        })
        .collect()
}

/// The straight-drive plan for a scenario at (S_g, S_c).
fn straight_drive(scenario: &Scenario, robot: &RobotModel, sg: f64, sc: f64) -> PlannedGrasp {
    let Reach {
        base_xy, q, n_g, ..
    } = reach(scenario, robot);
    let yaw = scenario.part.yaw_rad;
    let hold_advance_m = GraspStrategy::builtin(builtin_part(scenario.part.kind)).hold_advance_m;
    let samples = frozen_arm_samples(q, yaw, T_S, |t| {
        let (s, v) = along(t - T2_S, sg, hold_advance_m);
        (
            [base_xy[0] + n_g.x * s, base_xy[1] + n_g.y * s],
            [n_g.x * v, n_g.y * v],
        )
    });
    let width = scenario.part.kind.width_at_grasp_m();
    PlannedGrasp {
        name: scenario.name.clone(),
        scenario: scenario.clone(),
        samples,
        t1_s: T2_S - (0.085 - width) / sc,
        t2_s: T2_S,
        sg_mps: sg,
        sc_mps: sc,
        rho: 0.5,
    }
}

/// 45 offsets: three along the approach (`dx_mm`), five across, three yaws.
fn offsets(dx_mm: [f64; 3]) -> Vec<PartOffset> {
    let mut v = Vec::new();
    for dx in dx_mm {
        for dy in [-15.0, -5.0, 0.0, 5.0, 15.0] {
            for dphi in [-10.0f64, 0.0, 10.0] {
                v.push(PartOffset::new(dx * 1e-3, dy * 1e-3, dphi.to_radians()));
            }
        }
    }
    v
}

/// Labels differing between the built-in constant approach and the replayed plan, of 45.
fn differing(file: &str, sg: f64, sc: f64, dx_mm: [f64; 3]) -> (usize, Vec<OutcomeKind>) {
    let scenario = scenario(file);
    let robot = RobotModel::builtin();
    let grasp = straight_drive(&scenario, &robot, sg, sc);
    let params = SimParams::default();
    let replay = build_replay(&grasp, &robot, &ReplaySettings::default(), &params).unwrap();
    assert!(
        (replay.tcp_speed_at_t2_mps - sg).abs() < 1e-3 * sg + 1e-4,
        "replayed TCP speed {} vs S_g {sg}",
        replay.tcp_speed_at_t2_mps
    );
    let simulator = GraspSimulator::builtin(builtin_part(scenario.part.kind), params).unwrap();
    let mut differ = 0;
    let mut labels = Vec::new();
    for offset in offsets(dx_mm) {
        let built_in = simulator.rollout(sg, sc, offset).unwrap().outcome;
        let replayed = simulator
            .rollout_motion(&replay.motion, &replay.closing, offset)
            .unwrap()
            .outcome;
        if built_in != replayed {
            differ += 1;
            eprintln!("{file} {sg}/{sc} {offset:?}: built-in {built_in:?}, replayed {replayed:?}");
        }
        labels.push(built_in);
    }
    (differ, labels)
}

/// Tolerance: at most 1 of 45 labels may differ per part and speed pair. The replayed motion
/// is the same to float rounding (FK of an IK solution, f64 -> f32), but the simulation's
/// start-time search then lands on a slightly different first step, and cells where a
/// fingertip just meets the part's near face flip under such changes (sim README, timestep
/// agreement).
const ALLOWED_DIFFERENCES: usize = 1;

#[test]
fn replayed_straight_drive_gives_the_constant_approach_labels() {
    // The plate P3 tolerates +-10 mm along the approach at every yaw here; 24 mm nearer, its
    // lower finger strikes the fixture.
    let near = [-10.0, 0.0, 10.0];
    for (file, sg, sc, dx_mm) in [
        ("case1.toml", 0.3, 0.1, near),
        ("case1.toml", 0.1, 0.1, near),
        ("case2.toml", 0.3, 0.1, near),
        // Part yaw pi/2: the replay lives in the part's frame, whatever the part's yaw.
        ("case6.toml", 0.1, 0.1, near),
        ("case3.toml", 0.2, 0.1, [-24.0, 0.0, 10.0]),
    ] {
        let (differ, labels) = differing(file, sg, sc, dx_mm);
        let successes = labels
            .iter()
            .filter(|k| **k == OutcomeKind::Success)
            .count();
        eprintln!("{file} {sg}/{sc}: {differ} of 45 labels differ, {successes} successes");
        // The grid must hold both successes and failures, or agreement would say little.
        assert!(
            successes > 0 && successes < labels.len(),
            "{file} {sg}/{sc}: {successes} of {} successes",
            labels.len()
        );
        assert!(
            differ <= ALLOWED_DIFFERENCES,
            "{file} at {sg}/{sc}: {differ} of 45 labels differ"
        );
    }
}

/// The hold rows' target speed along n_g (`plan::probability::HoldSpeed`, from the strategy by
/// `verify::hold_speed` as the CLI takes it) integrates to the simulator's palm path after T2
/// for every built-in strategy: S_g for P1 and P2, P3's stop within 4 mm.
#[test]
fn the_planners_hold_follows_the_simulated_palm() {
    for part in [BuiltinPart::P1, BuiltinPart::P2, BuiltinPart::P3] {
        let strategy = GraspStrategy::builtin(part);
        let speed = hold_speed(&strategy);
        assert_eq!(
            matches!(speed, plan::probability::HoldSpeed::StopWithin { .. }),
            part == BuiltinPart::P3
        );
        for sg in [0.02, 0.19, 0.6] {
            let palm = PalmMotion::ConstantApproach {
                grasp_pose: Pose::IDENTITY,
                approach: Vector::X,
                speed_mps: sg as f32,
                hold_advance_m: strategy.hold_advance_m.map(|d| d as f32),
                lift_speed_mps: 0.0,
                lift_duration_s: 0.15,
            };
            let dt = 1e-5;
            let mut planned_m = 0.0;
            for k in 1..=15_000 {
                planned_m += speed.target_mps(sg, (k as f64 - 0.5) * dt).0 * dt;
                if k % 1000 == 0 {
                    let t = k as f64 * dt;
                    let simulated_m = f64::from(palm.tcp_pose(t).translation.x);
                    assert!(
                        (planned_m - simulated_m).abs() < 1e-6,
                        "{part:?} at S_g {sg}, {t} s after T2: planned {planned_m} m, simulated {simulated_m} m"
                    );
                }
            }
        }
    }
}

/// A gripper that sweeps sideways through the part 4.5 s before T1, leaves and then comes in
/// straight is replayed from before the sweep (the gripper is within reach of the part there),
/// and the sweep knocks the nominal part; the same plan from 2 s on, the approach alone,
/// grasps it. Until session 21 the replay started at T1 - 2 s whatever came before.
#[test]
fn an_early_pass_through_the_part_is_replayed_and_knocks_it() {
    let scenario = scenario("case1.toml");
    let robot = RobotModel::builtin();
    let Reach {
        base_xy,
        q,
        n_g,
        left,
    } = reach(&scenario, &robot);
    let (sg, sc) = (0.15, 0.1);
    let t2_s = 6.0;
    let start = -sg * (t2_s - 2.0);
    // Along n_g and to the left of the grasp pose, and their rates: [0, 1] s across the
    // grasp pose from 0.4 m left to 0.4 m right, [1, 2] s back out to `start` behind it,
    // then straight in at S_g.
    let path = |t: f64| -> ([f64; 2], [f64; 2]) {
        if t < 1.0 {
            ([0.0, 0.4 - 0.8 * t], [0.0, -0.8])
        } else if t < 2.0 {
            ([start * (t - 1.0), -0.4 * (2.0 - t)], [start, 0.4])
        } else {
            ([sg * (t - t2_s), 0.0], [sg, 0.0])
        }
    };
    let base = |t: f64| {
        let ([s, l], [ds, dl]) = path(t);
        let xy = |a: f64, b: f64, c: [f64; 2]| {
            [c[0] + n_g.x * a + left.x * b, c[1] + n_g.y * a + left.y * b]
        };
        (xy(s, l, base_xy), xy(ds, dl, [0.0, 0.0]))
    };
    let samples = frozen_arm_samples(q, scenario.part.yaw_rad, t2_s + 1.0, base);
    let width = scenario.part.kind.width_at_grasp_m();
    let t1_s = t2_s - (0.085 - width) / sc;
    let grasp = |samples: Vec<TrajectorySample>| PlannedGrasp {
        name: scenario.name.clone(),
        scenario: scenario.clone(),
        samples,
        t1_s,
        t2_s,
        sg_mps: sg,
        sc_mps: sc,
        rho: 0.5,
    };
    let params = SimParams::default();
    let simulator = GraspSimulator::builtin(builtin_part(scenario.part.kind), params).unwrap();
    let label = |grasp: &PlannedGrasp| {
        let replay = build_replay(grasp, &robot, &ReplaySettings::default(), &params).unwrap();
        let outcome = simulator
            .rollout_motion(
                &replay.motion,
                &replay.closing,
                PartOffset::new(0.0, 0.0, 0.0),
            )
            .unwrap()
            .outcome;
        (replay.from_s, outcome)
    };
    let (from_s, outcome) = label(&grasp(samples.clone()));
    assert!(
        from_s < 0.5,
        "the replay starts at {from_s} s, after the sweep began"
    );
    assert_eq!(outcome, OutcomeKind::Knocked);
    let approach_only: Vec<_> = samples.into_iter().filter(|s| s.t_s >= 2.0).collect();
    let (from_s, outcome) = label(&grasp(approach_only));
    assert!((from_s - (t1_s - 2.0)).abs() < 1e-9, "{from_s}");
    assert_eq!(outcome, OutcomeKind::Success);
}
