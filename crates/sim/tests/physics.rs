//! Physics checks of the grasp rollouts: outcomes that follow from the geometry and the speeds.

use sim::cases::{agreement_grid, learning_box_grid, run_cases, RolloutCase};
use sim::{BuiltinPart, GraspSimulator, OutcomeKind, PartOffset, SimParams};

fn simulator(part: BuiltinPart) -> GraspSimulator {
    GraspSimulator::builtin(part, SimParams::default()).expect("default parameters are valid")
}

fn lateral(dy_mm: f64) -> PartOffset {
    PartOffset::new(0.0, dy_mm / 1e3, 0.0)
}

/// Largest d (on a `step_mm` grid) such that every lateral offset in [-d, d] succeeds.
fn largest_lateral_success_mm(sim: &GraspSimulator, sg: f64, sc: f64, step_mm: f64) -> f64 {
    let mut best = -step_mm;
    for k in 0..40 {
        let d = k as f64 * step_mm;
        let both = [lateral(d), lateral(-d)];
        let outcomes = sim.rollout_batch(sg, sc, &both).expect("valid inputs");
        if !outcomes.iter().all(|o| o.success) {
            break;
        }
        best = d;
    }
    best
}

#[test]
fn zero_offset_succeeds_for_every_part_at_moderate_speeds() {
    for part in BuiltinPart::ALL {
        let sim = simulator(part);
        let width = sim.part().width_at_grasp_m();
        for (sg, sc) in [(0.1, 0.1), (0.3, 0.1), (0.2, 0.05)] {
            let o = sim.rollout(sg, sc, PartOffset::default()).unwrap();
            assert_eq!(
                o.outcome,
                OutcomeKind::Success,
                "{part:?} sg {sg} sc {sc}: {o:?}"
            );
            // The pads squeeze the part with the set grip force and stop at its width.
            assert!((o.grip_force_n - 50.0).abs() < 15.0, "{part:?}: grip {o:?}");
            assert!(
                (o.final_gap_m - width).abs() < 1.5e-3,
                "{part:?}: gap {o:?}"
            );
            // It rose with the gripper and did not move in the pads.
            let p = sim.params();
            let lift = p.lift_speed_mps * p.lift_duration_s;
            assert!((o.lift_m - lift).abs() < 3e-3, "{part:?}: lift {o:?}");
            assert!(o.slip_m < 5e-3);
            // T2 - T1 follows SPEC section 1, not the full-closure time.
            assert!((-o.t1_s - (0.085 - width) / sc).abs() < 1e-12);
        }
    }
}

#[test]
fn large_lateral_offset_fails() {
    // Beyond half the free opening (P1, P2) or past the plate's side edge (P3) the pads miss or
    // strike the part.
    for (part, dy_mm) in [
        (BuiltinPart::P1, 30.0),
        (BuiltinPart::P2, 35.0),
        (BuiltinPart::P3, 60.0),
    ] {
        let sim = simulator(part);
        for dy in [dy_mm, -dy_mm] {
            let o = sim.rollout(0.1, 0.1, lateral(dy)).unwrap();
            assert!(!o.success, "{part:?} dy {dy} mm: {o:?}");
        }
    }
}

#[test]
fn largest_lateral_offset_shrinks_with_gripper_speed_and_grows_with_closing_speed() {
    for part in [BuiltinPart::P1, BuiltinPart::P2] {
        let sim = simulator(part);
        let by_sg: Vec<f64> = [0.1, 0.3, 0.6]
            .iter()
            .map(|sg| largest_lateral_success_mm(&sim, *sg, 0.1, 2.0))
            .collect();
        let by_sc: Vec<f64> = [0.05, 0.1, 0.15]
            .iter()
            .map(|sc| largest_lateral_success_mm(&sim, 0.3, *sc, 2.0))
            .collect();
        println!("{part:?}: by S_g {by_sg:?}, by S_c {by_sc:?}");
        assert!(
            by_sg.windows(2).all(|w| w[1] <= w[0]) && by_sg[2] < by_sg[0],
            "{part:?}: largest dy vs S_g 0.1, 0.3, 0.6 = {by_sg:?} mm"
        );
        assert!(
            by_sc.windows(2).all(|w| w[1] >= w[0]) && by_sc[2] > by_sc[0],
            "{part:?}: largest dy vs S_c 0.05, 0.1, 0.15 = {by_sc:?} mm"
        );
        if part != BuiltinPart::P1 {
            // A round part struck by a fingertip glances into the gripper: no simple estimate.
            continue;
        }
        // Kinematic estimate for the block: a part shifted by dy meets the nearer pad, which
        // moves at S_c / 2, dy / (S_c / 2) before T2, when the gripper is S_g times that short of
        // the grasp pose; once that exceeds half the pad length plus half the block's depth
        // (11 + 20 mm) the fingertip strikes the block's near face instead. It can never exceed
        // half the free opening.
        let free_half_mm = (85.0 - 40.0) / 2.0;
        let sg_cases = [0.1, 0.3, 0.6].map(|sg| (sg, 0.1));
        let sc_cases = [0.05, 0.1, 0.15].map(|sc| (0.3, sc));
        let measured = by_sg.iter().chain(&by_sc);
        for ((sg, sc), got) in sg_cases.iter().chain(&sc_cases).zip(measured) {
            let estimate = f64::min(free_half_mm, 31.0 * sc / (2.0 * sg));
            assert!(
                (got - estimate).abs() <= 3.0,
                "P1 sg {sg} sc {sc}: largest dy {got} mm vs estimate {estimate:.1} mm"
            );
        }
    }
    // The plate is grasped across its thickness: a lateral offset slides the pads along its
    // edge, so the limit is the plate's half-width plus most of a pad, whatever the speeds.
    let sim = simulator(BuiltinPart::P3);
    let slow = largest_lateral_success_mm(&sim, 0.1, 0.1, 4.0);
    let fast = largest_lateral_success_mm(&sim, 0.4, 0.1, 4.0);
    assert!(fast <= slow, "P3: {fast} mm at S_g 0.4 vs {slow} mm at 0.1");
    assert!((32.0..=52.0).contains(&slow), "P3: {slow} mm");
}

#[test]
fn part_left_alone_stays_put() {
    for part in BuiltinPart::ALL {
        let drift = simulator(part).rest_drift_m(2.0).unwrap();
        assert!(drift < 1e-4, "{part:?} drifted {drift} m in 2 s");
    }
}

#[test]
fn parallel_batch_is_bit_identical_to_serial() {
    let sim = simulator(BuiltinPart::P1);
    let offsets: Vec<PartOffset> = (0..16)
        .map(|i| {
            PartOffset::new(
                -0.01 + 0.002 * i as f64,
                0.003 * (i % 5) as f64 - 0.006,
                0.02 * i as f64 - 0.15,
            )
        })
        .collect();
    let parallel = sim.rollout_batch(0.3, 0.1, &offsets).unwrap();
    let serial: Vec<_> = offsets
        .iter()
        .map(|o| sim.rollout(0.3, 0.1, *o).unwrap())
        .collect();
    assert_eq!(parallel, serial);
    assert!(parallel.iter().any(|o| o.success) && parallel.iter().any(|o| !o.success));
}

#[test]
fn early_stop_changes_no_label() {
    // The same cells run to the end of the hold: stopping at a strike or at an ungrasped part
    // must not change any label, and must save steps.
    let full = SimParams {
        early_stop: false,
        ..SimParams::default()
    };
    let cells: Vec<_> = agreement_grid().into_iter().step_by(5).collect();
    let early = run_cases(&cells, SimParams::default(), true).unwrap();
    let long = run_cases(&cells, full, true).unwrap();
    for (c, (a, b)) in cells.iter().zip(early.iter().zip(&long)) {
        assert_eq!(a.outcome, b.outcome, "{c:?}");
        assert!(a.steps <= b.steps);
    }
    assert!(early.iter().any(|o| o.stopped_early));
    assert!(long.iter().all(|o| !o.stopped_early));
}

/// Labels at the default timestep vs a 4x finer one on `cells`: (agreeing, cells).
fn timestep_agreement(cells: &[RolloutCase]) -> (usize, usize) {
    let base = SimParams::default();
    let fine = SimParams {
        dt_s: base.dt_s / 4.0,
        ..base
    };
    let a = run_cases(cells, base, true).unwrap();
    let b = run_cases(cells, fine, true).unwrap();
    let agreeing = a
        .iter()
        .zip(&b)
        .filter(|(x, y)| x.success == y.success)
        .count();
    (agreeing, cells.len())
}

#[test]
fn labels_agree_with_a_four_times_finer_timestep_on_a_small_grid() {
    let cells: Vec<_> = agreement_grid().into_iter().step_by(9).collect();
    let (agreeing, cells) = timestep_agreement(&cells);
    assert!(cells >= 40);
    assert!(
        agreeing as f64 >= 0.95 * cells as f64,
        "{agreeing} of {cells} cells agree"
    );
}

/// The full 378-cell grid and the 1350-cell learning box against the 99% target
/// (`cargo test -p sim --release -- --ignored`); the README has the measured figures and why
/// the box misses it (labels that do not converge as the timestep shrinks).
#[test]
#[ignore]
fn labels_agree_with_a_four_times_finer_timestep_on_the_full_grids() {
    let (grid_agreeing, grid_cells) = timestep_agreement(&agreement_grid());
    let (box_agreeing, box_cells) = timestep_agreement(&learning_box_grid());
    println!(
        "agreement grid {grid_agreeing}/{grid_cells}, learning box {box_agreeing}/{box_cells}"
    );
    assert!(
        grid_agreeing as f64 >= 0.99 * grid_cells as f64
            && box_agreeing as f64 >= 0.99 * box_cells as f64,
        "agreement grid {grid_agreeing}/{grid_cells}, learning box {box_agreeing}/{box_cells}"
    );
}

#[test]
fn a_plate_held_at_its_edge_stays_still_in_the_pads() {
    // P3 is held 15 mm from its edge with 105 mm of plate beyond the pads. With stiff contacts
    // (1000 Hz) at 1/240 s it chatters in the pads and its far corner swings by 5-6 mm in these
    // cells (0.1 mm at 1/960 s); the default contacts keep the swing small at the default step.
    let sim = simulator(BuiltinPart::P3);
    let offsets = [
        PartOffset::new(0.02, 0.02, 0.0),
        PartOffset::new(0.02, -0.02, 0.0),
        PartOffset::new(0.02, 0.0, 50f64.to_radians()),
        PartOffset::new(0.02, 0.03, 0.0),
        PartOffset::default(),
    ];
    for o in sim.rollout_batch(0.3, 0.12, &offsets).unwrap() {
        assert_eq!(o.outcome, OutcomeKind::Success, "{o:?}");
        assert!(o.slip_m < 0.002, "{o:?}");
    }
}

#[test]
fn a_simulator_can_be_shared_across_threads() {
    fn shareable<T: Send + Sync>(_: &T) {}
    shareable(&simulator(BuiltinPart::P2));
}
