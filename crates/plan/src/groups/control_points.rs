//! Limits of the flat parametrisation on its control points: the arm's joint limits and the
//! base's speed limit, both held at every instant rather than at the samples.
//!
//! A clamped B-spline lies inside the convex hull of its control points at every instant (the
//! basis functions are non-negative and sum to one), so arm control points within the limits
//! keep the joint within them everywhere, not only at the samples. The sampled rows with their
//! 0.02 rad margin (measured for the paper's polynomials) were not enough for the B-splines:
//! flat case 1 with the learned P1 model and the hold rows converged through stage 5
//! (T = 8.27 s) and the 1 kHz check found a joint 4.3 mrad beyond its limit between samples.
//! The bound is conservative by the control polygon's distance from the curve, which shrinks
//! with the square of the knot spacing.

use super::{BaseSpeed, ConstraintGroup, JointLimits, SampledGroup};
use crate::flat::{FlatSpline, VelocityControlPoint, DEGREE};
use crate::parametrisation::{DecisionLayout, Parametrisation, ALL_INTERVALS};
use crate::trajectory::JointTrajectory;

/// lower_k <= P_ki <= upper_k for every arm joint k and control point i >= 2 (P0 = P1 = the
/// start, held by the start rows). The dense check is the sampled joint-limit group's, against
/// the limits themselves (no sampling margin), so it stays independent of the hull argument.
pub struct ControlPointLimits {
    limits_rad: [(f64, f64); 6],
    columns: Vec<(usize, usize)>,
    check: SampledGroup<JointLimits>,
}

impl ControlPointLimits {
    pub fn new(limits_rad: [(f64, f64); 6], layout: DecisionLayout) -> Self {
        let columns = (0..6)
            .flat_map(|k| layout.coefficients(3 + k).skip(2).map(move |c| (k, c)))
            .collect();
        let check = SampledGroup::new(
            JointLimits {
                limits_rad,
                sampling_margin_rad: 0.0,
            },
            &ALL_INTERVALS,
            2,
            layout,
        );
        Self {
            limits_rad,
            columns,
            check,
        }
    }
}

impl ConstraintGroup for ControlPointLimits {
    fn name(&self) -> &str {
        "joint_limits"
    }
    fn num_rows(&self) -> usize {
        self.columns.len()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        for (r, &(k, _)) in self.columns.iter().enumerate() {
            lower[r] = self.limits_rad[k].0;
            upper[r] = self.limits_rad[k].1;
        }
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        self.columns.iter().map(|&(_, c)| vec![c]).collect()
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let n = x.len();
        for (r, &(_, c)) in self.columns.iter().enumerate() {
            values[r] = x[c];
        }
        if let Some(j) = jacobian {
            j.fill(0.0);
            for (r, &(_, c)) in self.columns.iter().enumerate() {
                j[r * n + c] = 1.0;
            }
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        self.check.dense_violation(trajectory, rate_hz)
    }
    /// 1 mrad, the sampled group's tolerance beyond its (here zero) margin.
    fn check_tolerance(&self) -> f64 {
        self.check.check_tolerance()
    }
}

/// |V_i|^2 / T^2 <= v_max^2 for every velocity control point V_i (in tau) of the flat base: the
/// base velocity in m/s is the B-spline on the points V_i / T, so it stays in their convex hull
/// and the speed within v_max at every instant. The sampled speed rows let flat case 1 (learned
/// P1 model, session 9) overshoot between samples: stage 5 converged and the 1 kHz check found
/// v^2 0.1045 m^2/s^2 above v_max^2 = 4 (2.026 m/s), beyond its 2% tolerance. The bound is
/// exact when the base cruises straight at the limit (every V_i on it) and conservative where
/// the path turns. The dense check is the sampled speed group's, independent of the hull.
pub struct ControlPointBaseSpeed {
    limit_mps: f64,
    velocity: BaseVelocityPoints,
    check: SampledGroup<BaseSpeed>,
}

/// The flat base's velocity control points V_i (in tau) as functions of the decision vector,
/// for the groups that bound them: where the base blocks and T sit.
struct BaseVelocityPoints {
    offsets: [usize; 2],
    duration_column: usize,
    decision_len: usize,
    spline: FlatSpline,
}

impl BaseVelocityPoints {
    /// `None` for the paper's polynomials, which have no control points.
    fn new(layout: DecisionLayout) -> Option<Self> {
        let Parametrisation::Flat(spline) = layout.parametrisation() else {
            return None;
        };
        Some(Self {
            offsets: [layout.coefficients(0).start, layout.coefficients(1).start],
            duration_column: layout.duration(),
            decision_len: layout.len(),
            spline,
        })
    }

    /// V_1..V_{n-2} (V_0 = 0: the start at rest).
    fn count(&self) -> usize {
        self.spline.control_points - 2
    }

    fn at(&self, x: &[f64]) -> Vec<VelocityControlPoint> {
        self.spline.base_velocity_control_points(x, self.offsets)
    }

    /// The structural columns of each point (in its partials' order).
    fn point_columns(&self) -> Vec<Vec<usize>> {
        self.at(&vec![1.0; self.decision_len])
            .iter()
            .map(|v| v.partials.iter().map(|(c, _)| *c).collect())
            .collect()
    }
}

impl ControlPointBaseSpeed {
    /// `None` for the paper's polynomials, which have no control points.
    pub fn new(limit_mps: f64, layout: DecisionLayout) -> Option<Self> {
        Some(Self {
            limit_mps,
            velocity: BaseVelocityPoints::new(layout)?,
            check: SampledGroup::new(BaseSpeed { limit_mps }, &ALL_INTERVALS, 2, layout),
        })
    }
}

impl ConstraintGroup for ControlPointBaseSpeed {
    fn name(&self) -> &str {
        "base_speed"
    }
    fn num_rows(&self) -> usize {
        self.velocity.count()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(f64::NEG_INFINITY);
        upper.fill(self.limit_mps * self.limit_mps);
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let mut rows = self.velocity.point_columns();
        for cols in &mut rows {
            cols.push(self.velocity.duration_column);
        }
        rows
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], mut jacobian: Option<&mut [f64]>) {
        let n = x.len();
        let t_column = self.velocity.duration_column;
        let big_t = x[t_column];
        let points = self.velocity.at(x);
        if let Some(j) = jacobian.as_deref_mut() {
            j.fill(0.0);
        }
        for (r, v) in points.iter().enumerate() {
            let [vx, vy] = v.value_per_tau;
            let squared = vx * vx + vy * vy;
            values[r] = squared / (big_t * big_t);
            if let Some(j) = jacobian.as_deref_mut() {
                for (c, [dx, dy]) in &v.partials {
                    j[r * n + c] += 2.0 * (vx * dx + vy * dy) / (big_t * big_t);
                }
                j[r * n + t_column] = -2.0 * squared / big_t.powi(3);
            }
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        self.check.dense_violation(trajectory, rate_hz)
    }
    fn check_tolerance(&self) -> f64 {
        self.check.check_tolerance()
    }
}

/// Smallest dot product of two velocity control points of one span, as a speed (m/s): the
/// floor of [`ForwardMotion`]'s rows, v_floor^2. It keeps them away from zero (a point at
/// zero would let the curve pass through rest) while still letting the base slow to a crawl.
pub const FORWARD_SPEED_FLOOR_MPS: f64 = 0.05;

/// The flat base never reverses: V_a . V_b / T^2 >= v_floor^2 for every two velocity control
/// points that shape one span of the velocity curve (|a - b| <= p - 1). Pairwise acute, the p
/// points of a span lie in an open half-plane, so their convex hull, and with it the velocity
/// on the span, excludes zero: no instant after the start is at rest, the direction of travel
/// turns continuously and the heading derived from it (always forwards) cannot flip by pi.
/// Without it, flat case 6 with the learned model (session 10) stopped and reversed on a
/// straight line 3 ms after T2, where the heading flipped by pi while its rate formula read 0
/// on both sides, and verified 0 of 1000; flat case 3 slowed to near rest and its heading rate
/// reached 3280 rad/s between samples. The start (V_0 = 0, at rest) takes no row: on the
/// first span the velocity is a positive combination of V_1..V_3 for tau > 0.
///
/// The dense check is independent of the hull: on the grid, the largest -cos of the angle
/// between each velocity and the last one of non-zero speed before it (1 for a reversal,
/// at most 0 for any path that turns by less than pi/2 in one step).
pub struct ForwardMotion {
    pairs: Vec<(usize, usize)>,
    velocity: BaseVelocityPoints,
}

/// Speed below which a grid velocity has no direction (the start at rest).
const DIRECTIONLESS_MPS: f64 = 1e-9;

impl ForwardMotion {
    /// `None` for the paper's polynomials, whose heading is a DOF of its own.
    pub fn new(layout: DecisionLayout) -> Option<Self> {
        let velocity = BaseVelocityPoints::new(layout)?;
        // Velocity control points V_1..V_{n-2} are entries 0..n-3 of the list.
        let count = velocity.count();
        let pairs = (0..count)
            .flat_map(|a| (a + 1..count.min(a + DEGREE)).map(move |b| (a, b)))
            .collect();
        Some(Self { pairs, velocity })
    }
}

impl ConstraintGroup for ForwardMotion {
    fn name(&self) -> &str {
        "forward_motion"
    }
    fn num_rows(&self) -> usize {
        self.pairs.len()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(FORWARD_SPEED_FLOOR_MPS * FORWARD_SPEED_FLOOR_MPS);
        upper.fill(f64::INFINITY);
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let points = self.velocity.point_columns();
        self.pairs
            .iter()
            .map(|&(a, b)| {
                let mut cols = [points[a].as_slice(), &points[b]].concat();
                cols.push(self.velocity.duration_column);
                cols.sort_unstable();
                cols.dedup();
                cols
            })
            .collect()
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], mut jacobian: Option<&mut [f64]>) {
        let n = x.len();
        let t_column = self.velocity.duration_column;
        let big_t = x[t_column];
        let points = self.velocity.at(x);
        if let Some(j) = jacobian.as_deref_mut() {
            j.fill(0.0);
        }
        for (r, &(a, b)) in self.pairs.iter().enumerate() {
            let [ax, ay] = points[a].value_per_tau;
            let [bx, by] = points[b].value_per_tau;
            let dot = ax * bx + ay * by;
            values[r] = dot / (big_t * big_t);
            if let Some(j) = jacobian.as_deref_mut() {
                for (c, [dx, dy]) in &points[a].partials {
                    j[r * n + c] += (dx * bx + dy * by) / (big_t * big_t);
                }
                for (c, [dx, dy]) in &points[b].partials {
                    j[r * n + c] += (ax * dx + ay * dy) / (big_t * big_t);
                }
                j[r * n + t_column] = -2.0 * dot / big_t.powi(3);
            }
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        let duration = trajectory.duration_s();
        let steps = (duration * rate_hz).ceil().max(1.0) as usize;
        let mut worst = 0.0f64;
        let mut last: Option<[f64; 2]> = None;
        for k in 0..=steps {
            let (_, qd) = trajectory.state(duration * k as f64 / steps as f64);
            let v = [qd[0], qd[1]];
            let speed = v[0].hypot(v[1]);
            if !speed.is_finite() {
                return f64::INFINITY;
            }
            if speed < DIRECTIONLESS_MPS {
                continue;
            }
            if let Some(u) = last {
                let cos = (u[0] * v[0] + u[1] * v[1]) / (u[0].hypot(u[1]) * speed);
                worst = worst.max(-cos);
            }
            last = Some(v);
        }
        worst
    }
    /// Any turn of the direction of travel by pi/2 or more within one grid step fails.
    fn check_tolerance(&self) -> f64 {
        0.0
    }
}
