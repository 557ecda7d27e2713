//! The gripper against the part before its straight approach: a check of the plan, not a
//! constraint of the NLP.
//!
//! The collision rows keep the robot's spheres off the obstacles (the table); the part is not
//! one of them, since the fingers close around it, and the sphere model does not cover the
//! pads. From the lead-in on (T1 - L) the twist rows hold the gripper on its straight line along
//! n_g; before that only STOMP's approach cost (which has had the part as an obstacle since
//! session 20, [`crate::free_segments`]) keeps it off. Paper case 6 at degrees
//! 9,9,9,7,7,7,5,5,5 (learned P1 model), before that cost, had STOMP bend the open pads 12 mm
//! into the part's box 1.2 s before T1 and back out for the lead-in: the plan passed every other
//! check and verified 0.123 (876 of 1000 rollouts knocked the part). This check fails such a
//! plan: on the dense grid over [0, T1 - L] the simulator's pads and palm, fully open, stay out
//! of the part's bounding box at its nominal pose.
//!
//! Why the nominal box and not one widened by the pose uncertainty: over 346 saved plans of
//! sessions 17-20 (each with its verification), the nominal box fails three, all at raised
//! degrees: that one, and two (session 18, base at degree 7) whose pads cut 24 and 9 mm into
//! the part 2.8 and 4.7 s before T1, before the window `movegrasp verify` then replayed (from
//! T1 - 2 s), so their verifications (0.991, 0.992) never saw it (since session 21 the replay
//! starts before such passes and they verify 0.000). Widened by 2 sigma_r, it also
//! failed three plans whose pads passed 4-13 mm from the nominal box and which verified 0.992
//! to 0.995.

use nalgebra::{Point3, Vector3};
use robot::BoxObstacle;

use crate::check::GroupCheck;
use crate::kinematics::Kinematics;
use crate::parametrisation::LeadWindow;
use crate::trajectory::JointTrajectory;

/// Name of the check that [`part_clearance_check`] reports.
pub const PART_CLEARANCE: &str = "part_clearance";

/// Penetration accepted (m): the surface points are at most 5.5 mm apart, so an edge of the
/// part's box can reach that far between them.
pub const PART_CLEARANCE_TOLERANCE_M: f64 = 3e-3;

/// The simulator's 2F-85 in the TCP frame G (`sim::gripper`: z the approach, y the closing
/// direction), fully open: (centre, half extents) of the two pads (22 x 8 x 22 mm, inner faces
/// 42.5 mm from the TCP) and of the palm (60 x 101 x 30 mm, its face 31 mm behind the TCP).
pub const GRIPPER_BOXES_G: [([f64; 3], [f64; 3]); 3] = [
    ([0.0, 0.0465, 0.0], [0.011, 0.004, 0.011]),
    ([0.0, -0.0465, 0.0], [0.011, 0.004, 0.011]),
    ([0.0, 0.0, -0.046], [0.030, 0.0505, 0.015]),
];

/// Largest spacing of the surface points on the gripper's boxes (m).
const POINT_SPACING_M: f64 = 0.0055;

/// Points on the faces of a box with half extents `h` centred at `c`, at most `spacing_m`
/// apart along each edge.
fn surface_points(c: [f64; 3], h: [f64; 3], spacing_m: f64) -> Vec<Vector3<f64>> {
    let steps: [usize; 3] = std::array::from_fn(|k| (2.0 * h[k] / spacing_m).ceil() as usize);
    let at = |k: usize, i: usize| c[k] - h[k] + 2.0 * h[k] * i as f64 / steps[k] as f64;
    let mut points = Vec::new();
    for i in 0..=steps[0] {
        for j in 0..=steps[1] {
            for l in 0..=steps[2] {
                let on_face =
                    i == 0 || i == steps[0] || j == 0 || j == steps[1] || l == 0 || l == steps[2];
                if on_face {
                    points.push(Vector3::new(at(0, i), at(1, j), at(2, l)));
                }
            }
        }
    }
    points
}

/// The gripper's surface points in G, at most `spacing_m` apart along each edge.
pub fn gripper_points_g(spacing_m: f64) -> Vec<Vector3<f64>> {
    GRIPPER_BOXES_G
        .iter()
        .flat_map(|&(c, h)| surface_points(c, h, spacing_m))
        .collect()
}

/// The deepest any gripper point reaches into `part` on the dense grid over [0, T1 - L] at
/// `rate_hz`; 0 when the gripper stays outside, or when the lead-in starts at t = 0.
pub fn part_clearance_check(
    trajectory: &dyn JointTrajectory,
    rate_hz: f64,
    kinematics: &Kinematics,
    part: &BoxObstacle,
    lead: LeadWindow,
) -> GroupCheck {
    let part = part.prepared();
    let timing = trajectory.timing();
    let end = timing.t1_s - lead.length_s(timing.sg_mps).0;
    let points = gripper_points_g(POINT_SPACING_M);
    // Every point lies within `reach` of the TCP and the box's signed distance changes by at
    // most the distance moved, so where the TCP is farther than that from the part no point
    // is inside it and the instant cannot change `deepest` (margin far above the rounding).
    let reach = points.iter().map(|p| p.norm()).fold(0.0, f64::max) + 1e-9;
    let mut deepest = 0.0f64;
    if end > 0.0 {
        let steps = (end * rate_hz).ceil().max(1.0) as usize;
        for k in 0..=steps {
            let q = trajectory.state(end * k as f64 / steps as f64).0;
            if q.iter().any(|v| !v.is_finite()) {
                deepest = f64::INFINITY;
                break;
            }
            let tcp = kinematics.tcp_pose(&q);
            if part.signed_distance(&tcp.translation.vector) > reach {
                continue;
            }
            for p in &points {
                let d = part.signed_distance(&(tcp * Point3::from(*p)).coords);
                deepest = deepest.max(-d);
            }
        }
    }
    GroupCheck {
        group: PART_CLEARANCE.to_string(),
        max_violation: deepest,
        tolerance: PART_CLEARANCE_TOLERANCE_M,
        passed: deepest <= PART_CLEARANCE_TOLERANCE_M,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parametrisation::{Timing, DOF};

    #[test]
    fn surface_points_cover_every_face_within_the_spacing() {
        let points = gripper_points_g(POINT_SPACING_M);
        for &(c, h) in &GRIPPER_BOXES_G {
            // Every point of the +x face is within half a spacing diagonal of a sample.
            for a in 0..=10 {
                for b in 0..=10 {
                    let p = Vector3::new(
                        c[0] + h[0],
                        c[1] - h[1] + 2.0 * h[1] * a as f64 / 10.0,
                        c[2] - h[2] + 2.0 * h[2] * b as f64 / 10.0,
                    );
                    let nearest = points
                        .iter()
                        .map(|s| (s - p).norm())
                        .fold(f64::INFINITY, f64::min);
                    assert!(nearest <= POINT_SPACING_M / 2.0 * 2f64.sqrt() + 1e-12);
                }
            }
        }
    }

    /// The robot standing still at one configuration for 10 s, T1 at 5 s.
    struct Still([f64; DOF]);

    impl JointTrajectory for Still {
        fn timing(&self) -> Timing {
            Timing {
                duration_s: 10.0,
                t1_s: 5.0,
                t2_s: 5.5,
                sg_mps: 0.1,
            }
        }
        fn state(&self, _t_s: f64) -> ([f64; DOF], [f64; DOF]) {
            (self.0, [0.0; DOF])
        }
    }

    fn box_at(centre: Vector3<f64>, half: f64) -> BoxObstacle {
        BoxObstacle {
            name: "part".into(),
            center_m: centre.into(),
            yaw_rad: 0.0,
            half_extents_m: [half; 3],
        }
    }

    /// A part box around the gripper's TCP fails (the pads are in it); the same box 0.2 m
    /// ahead of the TCP along the approach passes with no violation; a lead-in that starts at
    /// t = 0 leaves nothing to check.
    #[test]
    fn a_part_at_the_gripper_fails_and_one_ahead_of_it_passes() {
        let kinematics = Kinematics::builtin();
        let q = [0.0, 0.0, 0.0, 0.0, -1.2, 1.6, -0.4, 1.57, 0.0];
        let tcp = kinematics.tcp_pose(&q);
        let lead = LeadWindow {
            min_s: 0.5,
            distance_m: 0.0,
        };
        let around = box_at(tcp.translation.vector, 0.06);
        let c = part_clearance_check(&Still(q), 1000.0, &kinematics, &around, lead);
        assert!(!c.passed && c.max_violation > 0.009, "{c:?}");
        let ahead = box_at(tcp * Vector3::new(0.0, 0.0, 0.2), 0.03);
        let c = part_clearance_check(&Still(q), 1000.0, &kinematics, &ahead, lead);
        assert!(c.passed && c.max_violation == 0.0, "{c:?}");
        let whole = LeadWindow {
            min_s: 5.0,
            distance_m: 0.0,
        };
        let c = part_clearance_check(&Still(q), 1000.0, &kinematics, &around, whole);
        assert!(c.passed && c.max_violation == 0.0, "{c:?}");
    }
}
