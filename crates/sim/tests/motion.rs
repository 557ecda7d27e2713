//! A sampled palm motion replays like the motion it was sampled from.

use sim::gripper::STROKE_M;
use sim::{
    BuiltinPart, ClosingProfile, GraspSimulator, GraspStrategy, PalmMotion, PartOffset, SimError,
    SimParams,
};

/// P1's simulator and its built-in constant approach at `sg`.
fn p1_constant_approach(sg: f64) -> (GraspSimulator, PalmMotion) {
    let sim = GraspSimulator::builtin(BuiltinPart::P1, SimParams::default()).unwrap();
    let p = *sim.params();
    let strategy = GraspStrategy::builtin(BuiltinPart::P1);
    let constant = PalmMotion::ConstantApproach {
        grasp_pose: strategy.tcp_pose_p(),
        approach: strategy.approach(),
        speed_mps: sg as f32,
        hold_advance_m: strategy.hold_advance_m.map(|d| d as f32),
        lift_speed_mps: p.lift_speed_mps as f32,
        lift_duration_s: p.lift_duration_s as f32,
    };
    (sim, constant)
}

#[test]
fn a_sampled_copy_of_the_constant_approach_gives_the_same_labels() {
    let (sg, sc) = (0.3, 0.1);
    let (sim, constant) = p1_constant_approach(sg);
    // 2 ms samples from 1 s before T2 to the end of the hold.
    let times: Vec<f64> = (0..=575).map(|i| -1.0 + 0.002 * i as f64).collect();
    let poses = times.iter().map(|t| constant.tcp_pose(*t)).collect();
    let sampled = PalmMotion::sampled(times, poses).unwrap();
    let closing = ClosingProfile::timed_for_contact_at(0.0, 0.040, sc);
    assert!((closing.t1_s + (STROKE_M - 0.040) / sc).abs() < 1e-12);
    let mut successes = 0;
    for dy_mm in [0.0, 3.0, -3.0, 12.0, 25.0] {
        let offset = PartOffset::new(0.0, dy_mm / 1e3, 0.0);
        let reference = sim.rollout(sg, sc, offset).unwrap();
        let replay = sim.rollout_motion(&sampled, &closing, offset).unwrap();
        assert_eq!(replay.outcome, reference.outcome, "dy {dy_mm} mm");
        assert!((replay.sg_mps - sg).abs() < 1e-3, "{}", replay.sg_mps);
        assert!((replay.lift_m - reference.lift_m).abs() < 1e-3);
        successes += usize::from(replay.success);
    }
    assert!((1..5).contains(&successes));
}

/// q and -q are one rotation: a sampled motion whose quaternions alternate in sign (what a
/// matrix-to-quaternion conversion gives near a zero diagonal) replays like the same motion
/// with consistent signs, and its interpolated poses never flip.
#[test]
fn quaternion_signs_of_the_samples_do_not_change_the_replay() {
    let (sg, sc) = (0.1, 0.1);
    let (sim, constant) = p1_constant_approach(sg);
    let times: Vec<f64> = (0..=115).map(|i| -1.0 + 0.01 * i as f64).collect();
    let poses: Vec<_> = times.iter().map(|t| constant.tcp_pose(*t)).collect();
    let flipped = poses
        .iter()
        .enumerate()
        .map(|(i, pose)| {
            let mut pose = *pose;
            if i % 2 == 1 {
                pose.rotation = -pose.rotation;
            }
            pose
        })
        .collect();
    let consistent = PalmMotion::sampled(times.clone(), poses).unwrap();
    let alternating = PalmMotion::sampled(times, flipped).unwrap();
    let first = alternating.tcp_pose(-1.0).rotation;
    for k in 0..=1150 {
        let t = -1.0 + 0.001 * k as f64;
        assert!(
            alternating.tcp_pose(t).rotation.dot(first) > 0.999,
            "at {t} s"
        );
    }
    let closing = ClosingProfile::timed_for_contact_at(0.0, 0.040, sc);
    for dy_mm in [0.0, 5.0, -12.0] {
        let offset = PartOffset::new(0.0, dy_mm / 1e3, 0.0);
        let a = sim.rollout_motion(&consistent, &closing, offset).unwrap();
        let b = sim.rollout_motion(&alternating, &closing, offset).unwrap();
        assert_eq!(a.outcome, b.outcome, "dy {dy_mm} mm");
    }
}

#[test]
fn bad_sampled_motions_are_refused() {
    let pose = GraspStrategy::builtin(BuiltinPart::P1).tcp_pose_p();
    assert!(matches!(
        PalmMotion::sampled(vec![0.0, 0.0], vec![pose, pose]),
        Err(SimError::Invalid {
            field: "times_s",
            ..
        })
    ));
    assert!(PalmMotion::sampled(vec![0.0], vec![pose]).is_err());
    let sim = GraspSimulator::builtin(BuiltinPart::P1, SimParams::default()).unwrap();
    let short = PalmMotion::sampled(vec![-1.0, 0.01], vec![pose, pose]).unwrap();
    let closing = ClosingProfile::timed_for_contact_at(0.0, 0.040, 0.1);
    assert!(matches!(
        sim.rollout_motion(&short, &closing, PartOffset::default()),
        Err(SimError::Invalid {
            field: "times_s",
            ..
        })
    ));
    let too_fast = ClosingProfile {
        closing_speed_mps: 0.5,
        ..closing
    };
    let long = PalmMotion::sampled(vec![-1.0, 0.5], vec![pose, pose]).unwrap();
    assert!(matches!(
        sim.rollout_motion(&long, &too_fast, PartOffset::default()),
        Err(SimError::OutOfRange {
            field: "closing_speed_mps",
            ..
        })
    ));
}
