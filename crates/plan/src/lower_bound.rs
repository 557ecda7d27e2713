//! The physical lower bound on T that any parametrisation is compared with: the base has to
//! pass through the grasping area A_g (its arm mount inside the sector for some heading) and end
//! within the goal tolerance, at no more than its speed limit. The shortest such route, divided
//! by the speed limit, bounds T from below (it ignores starting at rest, accelerations, the yaw
//! rate and the arm).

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
    /// `length_m` at the speed limit (s): a lower bound on T.
    #[serde(rename = "T_s")]
    pub duration_s: f64,
    /// The base position (x, y) and heading of the grid's shortest route inside A_g.
    pub via: [f64; 3],
}

/// The bound for a planning problem: its grasping area, start, goal disk and base speed limit.
pub fn for_problem(problem: &crate::PlanningProblem) -> RouteBound {
    let sc = &problem.scenario;
    shortest_route(
        &problem.grasp_area,
        sc.start.base_xy_m,
        sc.goal.base_xy_m,
        sc.goal.position_tolerance_m,
        sc.limits.base_speed_mps,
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
    speed_mps: f64,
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
    let dist = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    let mut best = (f64::INFINITY, [0.0; 3]);
    for i in 0..=RADIAL {
        let r = r_in + dr * i as f64;
        for j in 0..=ANGULAR {
            let bearing = mid - half + da * j as f64;
            let m = [
                area.center_m[0] + r * bearing.cos(),
                area.center_m[1] + r * bearing.sin(),
            ];
            for k in 0..yaws {
                let yaw = dyaw * k as f64;
                let (s, c) = yaw.sin_cos();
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
        duration_s: length_m / speed_mps,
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
        let b = shortest_route(&area([3.0, 0.5]), [0.0, 0.0], [8.0, 0.0], 0.5, 2.0);
        assert!((b.grid_length_m - 7.5).abs() < 1e-6, "{b:?}");
        assert!(b.length_m <= 7.5 && b.length_m > 7.45);
        assert!((b.duration_s - b.length_m / 2.0).abs() < 1e-12);
    }

    #[test]
    fn an_area_off_the_line_costs_the_detour_to_its_nearest_point() {
        // Midway between start and goal (no goal tolerance), the sector's lowest point (4, 3.2)
        // is the shortest detour by symmetry (the arc curves away from the line more than the
        // ellipse of equal route length through that point).
        let b = shortest_route(&area([4.0, 4.0]), [0.0, 0.0], [8.0, 0.0], 0.0, 2.0);
        let expected = 2.0 * (16.0f64 + 3.2 * 3.2).sqrt();
        assert!(
            (b.grid_length_m - expected).abs() < 1e-3,
            "{b:?} vs {expected}"
        );
        assert!(b.length_m <= expected);
    }
}
