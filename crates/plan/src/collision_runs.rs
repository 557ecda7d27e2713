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

/// The smallest distance of each kind (obstacle k, then self) at `q`, with its pair.
fn minima(
    kinematics: &Kinematics,
    obstacles: &[robot::BoxObstacle],
    q: &[f64; DOF],
) -> Vec<(f64, String)> {
    let collision = kinematics.collision();
    let spheres = collision.spheres();
    let n = obstacles.len();
    kinematics.with_distance_values(q, obstacles, true, |d, _| {
        let mut out: Vec<(f64, String)> = (0..n)
            .map(|k| (f64::INFINITY, obstacles[k].name.clone()))
            .collect();
        out.push((f64::INFINITY, String::new()));
        for (i, v) in d.obstacle.iter().enumerate() {
            let k = i % n;
            if v.value_m < out[k].0 {
                out[k] = (
                    v.value_m,
                    format!("{} - {}", spheres[v.sphere].link, obstacles[k].name),
                );
            }
        }
        for v in &d.own {
            if v.value_m < out[n].0 {
                let other = match v.partner {
                    robot::Partner::Sphere => spheres[v.other].link.clone(),
                    robot::Partner::Box => collision.boxes()[v.other].link.clone(),
                    robot::Partner::Obstacle => obstacles[v.other].name.clone(),
                };
                out[n] = (v.value_m, format!("{} - {}", spheres[v.sphere].link, other));
            }
        }
        out
    })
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
    let mut out = Vec::new();
    for interval in ALL_INTERVALS {
        let (a, b) = span(interval, &timing);
        let steps = (((b - a) * rate_hz).ceil() as usize).max(1);
        let mut open: Vec<Option<CollisionRun>> = vec![None; kinds];
        for k in 0..=steps {
            let t = a + (b - a) * k as f64 / steps as f64;
            let (q, _) = trajectory.state(t);
            for (kind, (d, pair)) in minima(kinematics, obstacles, &q).into_iter().enumerate() {
                if d < margin_m {
                    let run = open[kind].get_or_insert_with(|| CollisionRun {
                        kind: obstacles
                            .get(kind)
                            .map_or("self".to_string(), |o| o.name.clone()),
                        interval,
                        start_s: t,
                        end_s: t,
                        worst_s: t,
                        worst_distance_m: d,
                        shortfall_m: margin_m - d,
                        pair: pair.clone(),
                    });
                    run.end_s = t;
                    if d < run.worst_distance_m {
                        run.worst_s = t;
                        run.worst_distance_m = d;
                        run.shortfall_m = margin_m - d;
                        run.pair = pair;
                    }
                } else if let Some(run) = open[kind].take() {
                    out.push(run);
                }
            }
        }
        out.extend(open.into_iter().flatten());
    }
    out
}
