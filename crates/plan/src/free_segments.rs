//! STOMP on the plan's free segments (paper Sec. V-B, last paragraph): the arm's motion over
//! [0, T1] (approach) and [T2 + t_after, T] (depart) is sampled from the polynomial, refined by
//! [`crate::stomp::refine`] with the base held on its polynomial path, and spliced back as
//! [`ArmNodes`]. The grasp interval, the hold after it, the base and the states at 0, T1 and T2
//! are the polynomial's, and so is the state at T unless the depart is sent to a carry posture.

use std::time::Instant;

use robot::BoxObstacle;
use serde::{Deserialize, Serialize};

use crate::parametrisation::PolynomialTrajectory;
use crate::part_clearance::gripper_points_g;
use crate::scenario::RefinementSpec;
use crate::stomp::{refine, ArmSegment, GripperKeepOut, SegmentReport, StompError, StompProblem};
use crate::trajectory::SplicedTrajectory;

/// Which free segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FreeSegment {
    /// [0, T1]
    Approach,
    /// [T2 + t_after, T]: t_after covers the hold and the fingers still closing after T2
    Depart,
}

/// One segment's STOMP figures for the plan summary.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SegmentRecord {
    pub segment: FreeSegment,
    pub start_s: f64,
    pub end_s: f64,
    /// STOMP timesteps (the two at each end fixed).
    pub nodes: usize,
    /// Wall time of STOMP on this segment (s).
    pub time_s: f64,
    #[serde(flatten)]
    pub report: SegmentReport,
}

/// Segments shorter than this are left to the polynomial (too few timesteps to move).
const MIN_SEGMENT_S: f64 = 0.05;

/// Spacing of the gripper points STOMP keeps off the part (m): 80 points on the pads and palm,
/// coarse beside the check's 5.5 mm, because STOMP evaluates them at every timestep of every
/// rollout; the margin (`gripper_clearance_margin_m`, 20 mm) is as wide as the widest gap
/// between them (the palm's, 20 mm).
const KEEP_OUT_POINT_SPACING_M: f64 = 0.025;

/// STOMP on both free segments of `polynomial`; the spliced trajectory and the per-segment
/// records. The approach ends `lead_s` before T1 (the lead-in's length at the plan's S_g)
/// and the depart starts `depart_after_t2_s` after T2: the lead-in rows fix the gripper's
/// twist before T1, and after T2 the hold rows and the fingers still closing need the
/// polynomial's grasp motion. With `depart_end` the
/// depart segment ends at rest in that arm posture instead of the polynomial's state at T:
/// stages 1-4 leave the arm after T2 to its limits and rates only, and a polynomial folded
/// into the base at T gives STOMP fixed end timesteps it cannot clear. Deterministic: the
/// approach uses `settings.seed`, the depart `settings.seed + 1`. On the approach `part` is one
/// more obstacle: the fingers close around it only after the lead-in, and an approach that
/// STOMP bent over it (paper case 6 at degrees 9,9,9,7,7,7,5,5,5) knocked the part in 876 of
/// 1000 rollouts ([`crate::part_clearance`]). The spheres do not cover the pads, so the open
/// gripper's own points are kept off it too: an approach whose pads STOMP brought within 0.3 mm
/// of the part (paper case 4 at 9,9,9,7,6,6,5,5,5) knocked it in 147 of 1000; with the
/// keep-out that case plans at T = 16.52 s instead of 19.01 and verifies 0.996.
pub fn refine_free_segments(
    polynomial: &PolynomialTrajectory,
    problem: &StompProblem,
    part: &BoxObstacle,
    spec: &RefinementSpec,
    lead_s: f64,
    depart_after_t2_s: f64,
    depart_end: Option<[f64; 6]>,
) -> Result<(SplicedTrajectory, Vec<SegmentRecord>), StompError> {
    let timing = polynomial.timing;
    let mut spliced = SplicedTrajectory::plain(polynomial.clone());
    let mut records = Vec::new();
    let gripper_points = gripper_points_g(KEEP_OUT_POINT_SPACING_M);
    for (segment, a, b, seed_offset) in [
        (FreeSegment::Approach, 0.0, timing.t1_s - lead_s, 0),
        (
            FreeSegment::Depart,
            timing.t2_s + depart_after_t2_s,
            timing.duration_s,
            1,
        ),
    ] {
        if b - a < MIN_SEGMENT_S {
            continue;
        }
        let started = Instant::now();
        let [lo, hi] = spec.stomp_nodes_range;
        let n = ((b - a) * spec.stomp_nodes_per_s).round() as usize;
        let n = n.clamp(lo, hi);
        let (base, mut arm) = SplicedTrajectory::sample_segment(polynomial, a, b, n);
        let end = depart_end.filter(|_| segment == FreeSegment::Depart);
        if let Some(q) = end {
            // STOMP holds two timesteps at each end: both at the posture, at rest.
            arm[n - 2] = q;
            arm[n - 1] = q;
        }
        let input = ArmSegment {
            dt_s: (b - a) / (n - 1) as f64,
            base,
            arm,
        };
        let mut settings = spec.stomp_settings.clone();
        settings.seed = settings.seed.wrapping_add(seed_offset);
        let with_part: Vec<BoxObstacle>;
        let approach: StompProblem;
        let segment_problem = match segment {
            FreeSegment::Approach => {
                with_part = problem.obstacles.iter().chain([part]).cloned().collect();
                approach = StompProblem {
                    obstacles: &with_part,
                    gripper_keep_out: Some(GripperKeepOut {
                        part,
                        points_tcp: &gripper_points,
                    }),
                    ..*problem
                };
                &approach
            }
            FreeSegment::Depart => problem,
        };
        let (refined, report) = refine(&input, segment_problem, &settings)?;
        let nodes = match end {
            Some(q) => SplicedTrajectory::nodes_joining_to_rest(polynomial, a, b, refined.arm, q),
            None => SplicedTrajectory::nodes_joining(polynomial, a, b, refined.arm),
        };
        match segment {
            FreeSegment::Approach => spliced.approach = Some(nodes),
            FreeSegment::Depart => spliced.depart = Some(nodes),
        }
        records.push(SegmentRecord {
            segment,
            start_s: a,
            end_s: b,
            nodes: n,
            time_s: started.elapsed().as_secs_f64(),
            report,
        });
    }
    Ok((spliced, records))
}
