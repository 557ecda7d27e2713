//! The planner's copies of the simulator's geometry: the part boxes the part clearance check
//! keeps the gripper out of, and the gripper boxes it moves, equal the simulator's own.

use plan::part_clearance::GRIPPER_BOXES_G;
use plan::scenario::PartKind;
use sim::gripper::{PAD_LENGTH_M, PAD_THICKNESS_M, PAD_WIDTH_M, PALM_GAP_M, PALM_SIZE_M, STROKE_M};

#[test]
fn part_bounding_boxes_are_the_simulators() {
    for kind in [PartKind::P1, PartKind::P2, PartKind::P3] {
        let model = sim::PartModel::builtin(verify::builtin_part(kind));
        let [lo, hi] = model.fingerprint().bounding_box_p_m;
        let (centre, half) = kind.bounding_box_in_part_m();
        for k in 0..3 {
            assert!(
                (centre[k] - half[k] - lo[k]).abs() < 1e-4,
                "{kind:?} axis {k}: {lo:?}"
            );
            assert!(
                (centre[k] + half[k] - hi[k]).abs() < 1e-4,
                "{kind:?} axis {k}: {hi:?}"
            );
        }
    }
}

#[test]
fn gripper_boxes_are_the_simulators_fully_open() {
    let pad_y = STROKE_M / 2.0 + PAD_THICKNESS_M / 2.0;
    let palm_z = -(PAD_LENGTH_M / 2.0 + PALM_GAP_M + PALM_SIZE_M[2] / 2.0);
    let expected = [
        (
            [0.0, pad_y, 0.0],
            [PAD_WIDTH_M / 2.0, PAD_THICKNESS_M / 2.0, PAD_LENGTH_M / 2.0],
        ),
        (
            [0.0, -pad_y, 0.0],
            [PAD_WIDTH_M / 2.0, PAD_THICKNESS_M / 2.0, PAD_LENGTH_M / 2.0],
        ),
        (
            [0.0, 0.0, palm_z],
            [
                PALM_SIZE_M[0] / 2.0,
                PALM_SIZE_M[1] / 2.0,
                PALM_SIZE_M[2] / 2.0,
            ],
        ),
    ];
    for ((c, h), (ec, eh)) in GRIPPER_BOXES_G.iter().zip(expected) {
        for k in 0..3 {
            assert!((c[k] - ec[k]).abs() < 1e-9, "{c:?} against {ec:?}");
            assert!((h[k] - eh[k]).abs() < 1e-9, "{h:?} against {eh:?}");
        }
    }
}
