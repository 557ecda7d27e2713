//! The physical lower bound on T that any parametrisation is compared with: the base has to
//! pass through the grasping area A_g (its arm mount inside the sector for some heading) and end
//! within the goal tolerance, at no more than its speed limit. The least time to drive the
//! shortest such route bounds T from below: at the speed limit throughout, or, with a base
//! acceleration limit, from rest (every scenario starts there) with the speed ramped at that
//! limit (and ramped down again for a goal at rest). It ignores the yaw rate, the path's
//! curvature and the arm.

use robot::GraspingArea;
use serde::{Deserialize, Serialize};

/// The shortest route start -> a base position of A_g -> the goal disk, and the time at the
/// base speed limit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RouteBound {
    /// Shortest route found on the grid (m): an upper bound on the true minimum.
    pub grid_length_m: f64,
    /// `grid_length_m` minus the grid's worst-case error: a guaranteed lower bound on the
    /// route length (m).
    pub length_m: f64,
    /// The least time to drive `length_m` (s; [`BaseMotion::travel_time_s`]): a lower bound on T.
    #[serde(rename = "T_s")]
    pub duration_s: f64,
    /// The base position (x, y) and heading of the grid's shortest route inside A_g.
    pub via: [f64; 3],
}

/// What bounds the base's motion along the route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseMotion {
    pub speed_mps: f64,
    /// Largest |(xddot, yddot)|, which bounds the rate of the speed; `None`: unlimited.
    pub acceleration_mps2: Option<f64>,
    /// The base ends at rest (a goal at rest).
    pub to_rest: bool,
}

impl BaseMotion {
    /// At the speed limit, no acceleration limit.
    pub fn at_speed(speed_mps: f64) -> Self {
        Self {
            speed_mps,
            acceleration_mps2: None,
            to_rest: false,
        }
    }

    /// Least time to cover `length_m` from rest: speed ramped up at the acceleration limit to
    /// the speed limit (or as far as the distance allows), cruise, and the mirror ramp down
    /// when it ends at rest. The time is increasing in the length, so a lower bound on the
    /// length gives one on the time.
    pub fn travel_time_s(&self, length_m: f64) -> f64 {
        let v = self.speed_mps;
        let Some(a) = self.acceleration_mps2 else {
            return length_m / v;
        };
        let ramps = if self.to_rest { 2.0 } else { 1.0 };
        let ramp_length_m = ramps * v * v / (2.0 * a);
        if length_m >= ramp_length_m {
            length_m / v + ramps * v / (2.0 * a)
        } else {
            let peak_mps = (2.0 * a * length_m / ramps).sqrt();
            ramps * peak_mps / a
        }
    }
}

/// The bound for a planning problem, computed when the problem was built.
pub fn for_problem(problem: &crate::PlanningProblem) -> RouteBound {
    problem.route_bound
}

/// The bound for a scenario's start, goal disk and base limits through its grasping area.
pub fn for_scenario(sc: &crate::Scenario, area: &GraspingArea) -> RouteBound {
    shortest_route(
        area,
        sc.start.base_xy_m,
        sc.goal.base_xy_m,
        sc.goal.position_tolerance_m,
        BaseMotion {
            speed_mps: sc.limits.base_speed_mps,
            acceleration_mps2: sc.limits.base_acceleration_mps2,
            to_rest: sc.goal.at_rest,
        },
    )
}

/// Grid search over the mount points of the A_g sector (polar grid) and the base heading; the
/// base position is the mount point minus the rotated mount offset. The route length is
/// 2-Lipschitz in the base position, so subtracting twice the largest distance from any
/// admissible base position to its nearest grid point gives a guaranteed lower bound.
pub fn shortest_route(
    area: &GraspingArea,
    start_xy_m: [f64; 2],
    goal_xy_m: [f64; 2],
    goal_tolerance_m: f64,
    motion: BaseMotion,
) -> RouteBound {
    const RADIAL: usize = 100;
    const ANGULAR: usize = 200;
    let (r_in, r_out) = (area.inner_radius_m, area.outer_radius_m);
    let (mid, half) = (area.bearing_mid_rad, area.half_width_rad);
    let dr = (r_out - r_in) / RADIAL as f64;
    let da = 2.0 * half / ANGULAR as f64;
    let [ox, oy] = area.mount_offset_m;
    let offset = ox.hypot(oy);
    // The heading matters only through the mount offset.
    let yaws = if offset > 0.0 { 360 } else { 1 };
    let dyaw = std::f64::consts::TAU / yaws as f64;
    // Largest distance of any point of the sector (and heading) from its nearest grid point.
    let cell = 0.5 * (dr * dr + (r_out * da).powi(2)).sqrt() + 0.5 * offset * dyaw;
    // Every problem computes this bound when it is built (7.2M route lengths): the headings'
    // sines and cosines come from a table and the distances from a plain square root.
    let dist = |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    let headings: Vec<(f64, f64)> = (0..yaws).map(|k| (dyaw * k as f64).sin_cos()).collect();
    let mut best = (f64::INFINITY, [0.0; 3]);
    for i in 0..=RADIAL {
        let r = r_in + dr * i as f64;
        for j in 0..=ANGULAR {
            let bearing = mid - half + da * j as f64;
            let m = [
                area.center_m[0] + r * bearing.cos(),
                area.center_m[1] + r * bearing.sin(),
            ];
            for (k, &(s, c)) in headings.iter().enumerate() {
                let yaw = dyaw * k as f64;
                let b = [m[0] - (c * ox - s * oy), m[1] - (s * ox + c * oy)];
                let length = dist(start_xy_m, b) + (dist(b, goal_xy_m) - goal_tolerance_m).max(0.0);
                if length < best.0 {
                    best = (length, [b[0], b[1], yaw]);
                }
            }
        }
    }
    let length_m = (best.0 - 2.0 * cell).max(0.0);
    RouteBound {
        grid_length_m: best.0,
        length_m,
        duration_s: motion.travel_time_s(length_m),
        via: best.1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(center: [f64; 2]) -> GraspingArea {
        GraspingArea {
            center_m: center,
            inner_radius_m: 0.4,
            outer_radius_m: 0.8,
            bearing_mid_rad: -std::f64::consts::FRAC_PI_2,
            half_width_rad: 0.5,
            mount_offset_m: [0.0, 0.0],
            samples: 1,
            reachable_samples: 1,
        }
    }

    #[test]
    fn an_area_on_the_straight_line_costs_no_detour() {
        // Sector below (3, 0.5) reaching down to y = -0.3: the line y = 0 crosses it.
        let b = shortest_route(
            &area([3.0, 0.5]),
            [0.0, 0.0],
            [8.0, 0.0],
            0.5,
            BaseMotion::at_speed(2.0),
        );
        assert!((b.grid_length_m - 7.5).abs() < 1e-6, "{b:?}");
        assert!(b.length_m <= 7.5 && b.length_m > 7.45);
        assert!((b.duration_s - b.length_m / 2.0).abs() < 1e-12);
    }

    #[test]
    fn an_area_off_the_line_costs_the_detour_to_its_nearest_point() {
        // Midway between start and goal (no goal tolerance), the sector's lowest point (4, 3.2)
        // is the shortest detour by symmetry (the arc curves away from the line more than the
        // ellipse of equal route length through that point).
        let b = shortest_route(
            &area([4.0, 4.0]),
            [0.0, 0.0],
            [8.0, 0.0],
            0.0,
            BaseMotion::at_speed(2.0),
        );
        let expected = 2.0 * (16.0f64 + 3.2 * 3.2).sqrt();
        assert!(
            (b.grid_length_m - expected).abs() < 1e-3,
            "{b:?} vs {expected}"
        );
        assert!(b.length_m <= expected);
    }

    /// The ramp times against a direct integration of the fastest admissible speed profile
    /// (full acceleration, cruise at the limit, full braking just in time), for routes long
    /// and short enough to reach the speed limit or not, to rest or not.
    #[test]
    fn travel_time_matches_the_integrated_fastest_profile() {
        let fastest = |m: BaseMotion, length: f64| {
            let a = m.acceleration_mps2.unwrap();
            let dt = 1e-5;
            let (mut t, mut x, mut v) = (0.0f64, 0.0f64, 0.0f64);
            let mut braking = false;
            // Ends where the route ends, or, to rest, where the braking stops the base.
            while if m.to_rest {
                !(braking && v == 0.0)
            } else {
                x < length
            } {
                // Brake once the braking distance at the current speed reaches the end.
                braking |= m.to_rest && x + v * v / (2.0 * a) >= length;
                let acc = if braking {
                    -a
                } else if v < m.speed_mps {
                    a
                } else {
                    0.0
                };
                let v_next = (v + acc * dt).clamp(0.0, m.speed_mps);
                x += 0.5 * (v + v_next) * dt;
                v = v_next;
                t += dt;
            }
            t
        };
        // 2 m/s at 0.5 m/s^2: ramp 4 m (8 m to rest).
        let limited = |to_rest| BaseMotion {
            speed_mps: 2.0,
            acceleration_mps2: Some(0.5),
            to_rest,
        };
        for to_rest in [false, true] {
            let m = limited(to_rest);
            // One route reaches the speed limit, one does not.
            for length in [2.0, 9.3] {
                let exact = m.travel_time_s(length);
                let integrated = fastest(m, length);
                assert!(
                    (exact - integrated).abs() < 2e-3,
                    "to rest {to_rest}, {length} m: {exact} vs {integrated}"
                );
            }
        }
        // 9.3 m: 4.65 s at 2 m/s, 2 s more for the ramp from rest, 4 s with the ramp down.
        assert!((limited(false).travel_time_s(9.3) - 6.65).abs() < 1e-12);
        assert!((limited(true).travel_time_s(9.3) - 8.65).abs() < 1e-12);
        assert!((BaseMotion::at_speed(2.0).travel_time_s(9.3) - 4.65).abs() < 1e-12);
    }
}
