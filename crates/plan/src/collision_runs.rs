//! Where a trajectory collides: the runs of a dense grid on which the robot's true smallest
//! distance to an obstacle, or between two of its own bodies, is below the collision margin,
//! each with its interval, start, end, the instant and size of its worst shortfall and the pair
//! of bodies there. Stage 5 records these at its seed (stage 4's result), which says what the
//! collision rows ask of it before it starts.

use serde::{Deserialize, Serialize};

use crate::kinematics::Kinematics;
use crate::parametrisation::{Interval, Timing, ALL_INTERVALS, DOF};
use crate::trajectory::JointTrajectory;

/// One run of consecutive grid points below the margin for one kind of contact.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CollisionRun {
    /// The obstacle's name, or `self`.
    pub kind: String,
    pub interval: Interval,
    pub start_s: f64,
    pub end_s: f64,
    /// Instant of the smallest distance in the run.
    pub worst_s: f64,
    /// True signed distance there (m; negative = penetration).
    pub worst_distance_m: f64,
    /// Margin minus that distance (m).
    pub shortfall_m: f64,
    /// The two bodies (links, or link and obstacle) at the worst instant.
    pub pair: String,
}

/// The bodies of one distance: a robot sphere and an obstacle, sphere or robot box.
#[derive(Clone, Copy)]
struct PairRef {
    sphere: usize,
    other: usize,
    partner: robot::Partner,
}

impl PairRef {
    fn name(&self, kinematics: &Kinematics, obstacles: &[robot::BoxObstacle]) -> String {
        let collision = kinematics.collision();
        let link = &collision.spheres()[self.sphere].link;
        let other = match self.partner {
            robot::Partner::Sphere => &collision.spheres()[self.other].link,
            robot::Partner::Box => &collision.boxes()[self.other].link,
            robot::Partner::Obstacle => &obstacles[self.other].name,
        };
        format!("{link} - {other}")
    }
}

/// Distances are computed exactly only where a bound does not put them this far (m) beyond
/// the margin: every run's distances are below the margin, so the minima of the pairs kept
/// are the true minima wherever they matter (far more than the bound's rounding).
const NEAR_M: f64 = 1e-6;

/// The smallest distance of each kind (obstacle k, then self) at `q` with its pair, among the
/// distances that may be below `margin_m`; infinity for a kind with none below it (the first
/// pair of a tie, in the order of the collision rows).
fn minima(
    kinematics: &Kinematics,
    obstacles: &[robot::BoxObstacle],
    margin_m: f64,
    q: &[f64; DOF],
) -> Vec<(f64, Option<PairRef>)> {
    let n = obstacles.len();
    kinematics.with_near_distances(q, obstacles, margin_m + NEAR_M, |near| {
        let mut out = vec![(f64::INFINITY, None); n + 1];
        let kinds = near
            .obstacle
            .iter()
            .map(|d| (d.other, d))
            .chain(near.own.iter().map(|d| (n, d)));
        for (kind, d) in kinds {
            if d.value_m < out[kind].0 {
                let pair = PairRef {
                    sphere: d.sphere,
                    other: d.other,
                    partner: d.partner,
                };
                out[kind] = (d.value_m, Some(pair));
            }
        }
        out
    })
}

/// A run still open on the grid, its worst pair not yet named.
struct OpenRun {
    start_s: f64,
    end_s: f64,
    worst_s: f64,
    worst_distance_m: f64,
    pair: Option<PairRef>,
}

fn span(interval: Interval, t: &Timing) -> (f64, f64) {
    match interval {
        Interval::Approach => (0.0, t.t1_s),
        Interval::Grasp => (t.t1_s, t.t2_s),
        Interval::Depart => (t.t2_s, t.duration_s),
    }
}

/// Every run below `margin_m` on a grid at `rate_hz` over the three intervals.
pub fn collision_runs(
    kinematics: &Kinematics,
    obstacles: &[robot::BoxObstacle],
    margin_m: f64,
    trajectory: &dyn JointTrajectory,
    rate_hz: f64,
) -> Vec<CollisionRun> {
    let timing = trajectory.timing();
    let kinds = obstacles.len() + 1;
    let kind_name = |kind: usize| {
        obstacles
            .get(kind)
            .map_or("self".to_string(), |o| o.name.clone())
    };
    let mut out = Vec::new();
    for interval in ALL_INTERVALS {
        let (a, b) = span(interval, &timing);
        let steps = (((b - a) * rate_hz).ceil() as usize).max(1);
        let mut open: Vec<Option<OpenRun>> = (0..kinds).map(|_| None).collect();
        let close = |kind: usize, run: OpenRun| CollisionRun {
            kind: kind_name(kind),
            interval,
            start_s: run.start_s,
            end_s: run.end_s,
            worst_s: run.worst_s,
            worst_distance_m: run.worst_distance_m,
            shortfall_m: margin_m - run.worst_distance_m,
            pair: run
                .pair
                .map_or_else(String::new, |p| p.name(kinematics, obstacles)),
        };
        for k in 0..=steps {
            let t = a + (b - a) * k as f64 / steps as f64;
            let (q, _) = trajectory.state(t);
            for (kind, (d, pair)) in minima(kinematics, obstacles, margin_m, &q)
                .into_iter()
                .enumerate()
            {
                if d < margin_m {
                    let run = open[kind].get_or_insert(OpenRun {
                        start_s: t,
                        end_s: t,
                        worst_s: t,
                        worst_distance_m: d,
                        pair,
                    });
                    run.end_s = t;
                    if d < run.worst_distance_m {
                        run.worst_s = t;
                        run.worst_distance_m = d;
                        run.pair = pair;
                    }
                } else if let Some(run) = open[kind].take() {
                    out.push(close(kind, run));
                }
            }
        }
        for (kind, run) in open.into_iter().enumerate() {
            if let Some(run) = run {
                out.push(close(kind, run));
            }
        }
    }
    out
}
