//! Groups evaluated at fixed instants or on the scalar variables: start state, goal region,
//! the ordering of T1, T2, T with the closing-time rule, and the success-probability threshold.

use std::sync::Arc;

/// What the check accepts at an exact instant: the solvers' feasibility tolerance used by the
/// shipped scenarios (1e-5, in each row's units).
pub const POINT_CHECK_TOLERANCE: f64 = 1e-5;

use super::{point_group_violation, rows_at_end, ConstraintGroup, PointRows};
use crate::parametrisation::{DecisionLayout, Parametrisation, SampleTime, DOF};
use crate::probability::SuccessProbability;
use crate::trajectory::JointTrajectory;

/// Theta(0) = start and Thetadot(0) = 0 (at rest). In tau the start velocity is c_i1 / T, so the
/// rest rows are written as c_i1 = 0, the same condition without the 1/T factor.
pub struct StartState {
    pub start: [f64; DOF],
    layout: DecisionLayout,
}

impl StartState {
    pub fn new(start: [f64; DOF], layout: DecisionLayout) -> Self {
        Self { start, layout }
    }
}

impl StartState {
    /// The DOFs with start rows: all nine for the paper; the arm for B-splines, whose base
    /// starts at the start pose, at rest and along its heading by construction.
    fn dofs(&self) -> std::ops::Range<usize> {
        match self.layout.parametrisation() {
            Parametrisation::Paper(_) => 0..DOF,
            Parametrisation::Flat(_) => 3..DOF,
        }
    }
}

impl ConstraintGroup for StartState {
    fn name(&self) -> &str {
        "start"
    }
    fn num_rows(&self) -> usize {
        2 * self.dofs().len()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let d = self.dofs().len();
        for (r, i) in self.dofs().enumerate() {
            lower[r] = self.start[i];
            upper[r] = self.start[i];
            lower[d + r] = 0.0;
            upper[d + r] = 0.0;
        }
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let c0 = |i: usize| self.layout.coefficients(i).start;
        match self.layout.parametrisation() {
            Parametrisation::Paper(_) => (0..DOF)
                .map(|i| vec![c0(i)])
                .chain((0..DOF).map(|i| vec![c0(i) + 1]))
                .collect(),
            // Rest: P1 - P0 = 0 (the velocity at tau = 0 is proportional to it).
            Parametrisation::Flat(_) => self
                .dofs()
                .map(|i| vec![c0(i)])
                .chain(self.dofs().map(|i| vec![c0(i), c0(i) + 1]))
                .collect(),
        }
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let n = self.layout.len();
        if let Parametrisation::Flat(_) = self.layout.parametrisation() {
            let d = self.dofs().len();
            for (r, i) in self.dofs().enumerate() {
                let c0 = self.layout.coefficients(i).start;
                values[r] = x[c0];
                values[d + r] = x[c0 + 1] - x[c0];
            }
            if let Some(j) = jacobian {
                j.fill(0.0);
                for (r, i) in self.dofs().enumerate() {
                    let c0 = self.layout.coefficients(i).start;
                    j[r * n + c0] = 1.0;
                    j[(d + r) * n + c0] = -1.0;
                    j[(d + r) * n + c0 + 1] = 1.0;
                }
            }
            return;
        }
        for i in 0..DOF {
            let c0 = self.layout.coefficients(i).start;
            values[i] = x[c0];
            values[DOF + i] = x[c0 + 1];
        }
        if let Some(j) = jacobian {
            j.fill(0.0);
            for i in 0..DOF {
                let c0 = self.layout.coefficients(i).start;
                j[i * n + c0] = 1.0;
                j[(DOF + i) * n + c0 + 1] = 1.0;
            }
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, _rate_hz: f64) -> f64 {
        // Measured on the physical quantities, velocity in rad/s or m/s.
        let (q, qd) = trajectory.state(0.0);
        (0..DOF)
            .map(|i| (q[i] - self.start[i]).abs().max(qd[i].abs()))
            .fold(0.0, f64::max)
    }
    fn check_tolerance(&self) -> f64 {
        POINT_CHECK_TOLERANCE
    }
}

/// Base within `position_tolerance` of the goal position and `yaw_tolerance` of its heading at
/// T; optionally the robot at rest there.
pub struct GoalRegionGroup {
    pub goal_xy_m: [f64; 2],
    pub goal_yaw_rad: f64,
    pub position_tolerance_m: f64,
    pub yaw_tolerance_rad: f64,
    pub at_rest: bool,
    layout: DecisionLayout,
}

impl GoalRegionGroup {
    pub fn new(
        goal_xy_m: [f64; 2],
        goal_yaw_rad: f64,
        position_tolerance_m: f64,
        yaw_tolerance_rad: f64,
        at_rest: bool,
        layout: DecisionLayout,
    ) -> Self {
        Self {
            goal_xy_m,
            goal_yaw_rad,
            position_tolerance_m,
            yaw_tolerance_rad,
            at_rest,
            layout,
        }
    }

    fn rows_at(&self, q: &[f64; DOF], qd: &[f64; DOF], out: &mut PointRows) {
        let dx = q[0] - self.goal_xy_m[0];
        let dy = q[1] - self.goal_xy_m[1];
        out.values[0] = dx * dx + dy * dy;
        out.d_q[0][0] = 2.0 * dx;
        out.d_q[0][1] = 2.0 * dy;
        out.values[1] = q[2];
        out.d_q[1][2] = 1.0;
        if self.at_rest {
            for i in 0..DOF {
                out.values[2 + i] = qd[i];
                out.d_qd[2 + i][i] = 1.0;
            }
        }
    }
}

impl ConstraintGroup for GoalRegionGroup {
    fn name(&self) -> &str {
        "goal"
    }
    fn num_rows(&self) -> usize {
        if self.at_rest {
            2 + DOF
        } else {
            2
        }
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = f64::NEG_INFINITY;
        upper[0] = self.position_tolerance_m * self.position_tolerance_m;
        lower[1] = self.goal_yaw_rad - self.yaw_tolerance_rad;
        upper[1] = self.goal_yaw_rad + self.yaw_tolerance_rad;
        for i in 2..self.num_rows() {
            lower[i] = 0.0;
            upper[i] = 0.0;
        }
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let l = &self.layout;
        let with_times = |dofs: &[usize]| {
            let mut c: Vec<usize> = dofs
                .iter()
                .flat_map(|&d| l.columns(d, &SampleTime::at_end()))
                .chain(l.time_columns())
                .collect();
            c.sort_unstable();
            c
        };
        let mut rows = vec![with_times(&[0, 1]), with_times(&[2])];
        if self.at_rest {
            rows.extend((0..DOF).map(|d| with_times(&[d])));
        }
        rows
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        rows_at_end(
            &self.layout,
            x,
            |q, qd, rows| self.rows_at(q, qd, rows),
            values,
            jacobian,
        );
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, _rate_hz: f64) -> f64 {
        // In metres and radians rather than the squared-distance row.
        let (q, qd) = trajectory.state(trajectory.duration_s());
        let d = ((q[0] - self.goal_xy_m[0]).powi(2) + (q[1] - self.goal_xy_m[1]).powi(2)).sqrt();
        let mut worst = (d - self.position_tolerance_m)
            .max((q[2] - self.goal_yaw_rad).abs() - self.yaw_tolerance_rad)
            .max(0.0);
        if self.at_rest {
            worst = qd.iter().fold(worst, |w, v| w.max(v.abs()));
        }
        worst
    }
    fn check_tolerance(&self) -> f64 {
        POINT_CHECK_TOLERANCE
    }
}

/// 0 <= T1 < T2 <= T with the closing-time rule T2 - T1 = (0.085 - w) / S_c and S_c within the
/// gripper's range, i.e. T2 - T1 in [(0.085 - w) / S_c,max, (0.085 - w) / S_c,min].
/// T1 >= 0 and the range of T are variable bounds; these rows are T2 - T1 and T - T2.
pub struct TimingOrder {
    pub grasp_duration_range_s: [f64; 2],
    layout: DecisionLayout,
}

impl TimingOrder {
    pub fn new(grasp_duration_range_s: [f64; 2], layout: DecisionLayout) -> Self {
        Self {
            grasp_duration_range_s,
            layout,
        }
    }
}

impl ConstraintGroup for TimingOrder {
    fn name(&self) -> &str {
        "timing"
    }
    fn num_rows(&self) -> usize {
        2
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = self.grasp_duration_range_s[0];
        upper[0] = self.grasp_duration_range_s[1];
        lower[1] = 0.0;
        upper[1] = f64::INFINITY;
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let l = &self.layout;
        let mut a = vec![l.t1(), l.t2()];
        a.sort_unstable();
        let mut b = vec![l.t2(), l.duration()];
        b.sort_unstable();
        vec![a, b]
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let l = &self.layout;
        values[0] = x[l.t2()] - x[l.t1()];
        values[1] = x[l.duration()] - x[l.t2()];
        if let Some(j) = jacobian {
            let n = l.len();
            j.fill(0.0);
            j[l.t2()] = 1.0;
            j[l.t1()] = -1.0;
            j[n + l.duration()] = 1.0;
            j[n + l.t2()] = -1.0;
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, _rate_hz: f64) -> f64 {
        let t1 = trajectory.timing().t1_s;
        let paper = Self::new(self.grasp_duration_range_s, DecisionLayout::default());
        point_group_violation(&paper, trajectory, 0.0).max(-t1)
    }
    fn check_tolerance(&self) -> f64 {
        POINT_CHECK_TOLERANCE
    }
}

/// gamma - rho_sigma(S_g, S_c) <= 0 with S_c = (0.085 - w) / (T2 - T1); written as the row
/// rho >= gamma. The grasp-velocity band keeps the gripper's speed along n_g at or below S_g,
/// so the guarantee holds for the executed approach too.
pub struct UncertaintyThreshold {
    pub gamma: f64,
    pub closing_distance_m: f64,
    pub model: Arc<dyn SuccessProbability>,
    layout: DecisionLayout,
}

impl UncertaintyThreshold {
    pub fn new(
        gamma: f64,
        closing_distance_m: f64,
        model: Arc<dyn SuccessProbability>,
        layout: DecisionLayout,
    ) -> Self {
        Self {
            gamma,
            closing_distance_m,
            model,
            layout,
        }
    }
}

impl ConstraintGroup for UncertaintyThreshold {
    fn name(&self) -> &str {
        "uncertainty"
    }
    fn num_rows(&self) -> usize {
        1
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = self.gamma;
        upper[0] = f64::INFINITY;
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let l = &self.layout;
        let mut c = vec![l.t1(), l.t2(), l.sg()];
        c.sort_unstable();
        vec![c]
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let l = &self.layout;
        let duration = (x[l.t2()] - x[l.t1()]).max(1e-9);
        let sc = self.closing_distance_m / duration;
        let (rho, grad) = self.model.evaluate(x[l.sg()], sc);
        values[0] = rho;
        if let Some(j) = jacobian {
            j.fill(0.0);
            let dsc_dduration = -self.closing_distance_m / (duration * duration);
            j[l.sg()] = grad[0];
            j[l.t2()] = grad[1] * dsc_dduration;
            j[l.t1()] = -grad[1] * dsc_dduration;
        }
    }
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, _rate_hz: f64) -> f64 {
        let paper = Self::new(
            self.gamma,
            self.closing_distance_m,
            self.model.clone(),
            DecisionLayout::default(),
        );
        point_group_violation(&paper, trajectory, 0.0)
    }
    fn check_tolerance(&self) -> f64 {
        POINT_CHECK_TOLERANCE
    }
}
