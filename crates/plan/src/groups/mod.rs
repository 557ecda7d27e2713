//! Constraint groups as objects (the Drake pattern): each group owns its rows, their bounds and
//! their exact Jacobian with respect to the decision vector. A refinement stage is a list of
//! groups; the no-sequencing baseline is the same list all at once.
//!
//! Path constraints are written once, pointwise in (Theta, Thetadot, S_g), as a
//! [`PointConstraint`]; [`SampledGroup`] imposes one at the paper's m samples per interval and
//! chains its partials through the polynomial parametrisation, and the independent check
//! evaluates the same definition on a dense grid of the plain trajectory.

mod acceleration;
mod control_points;
mod hold;
mod kinematic;
mod path;
mod point;
mod posture;

pub use acceleration::{AccelerationBounds, AccelerationLimits};
pub use control_points::{
    ControlPointBaseSpeed, ControlPointLimits, ForwardMotion, FORWARD_SPEED_FLOOR_MPS,
};
pub use hold::GraspHold;
pub(crate) use kinematic::soft_min;
pub use kinematic::{
    twist_partials, BaseRegion, CollisionAvoidance, GraspAreaMembership, GraspPose, GraspVelocity,
};
pub use path::{BaseSpeed, JointLimits, JointRates, NonHolonomic};
pub use point::{GoalRegionGroup, StartState, TimingOrder, UncertaintyThreshold};
pub use posture::DepartPosture;

use crate::parametrisation::{DecisionLayout, Interval, SampleState, SampleTime, Timing, DOF};
use crate::trajectory::{tangent_polynomial, JointTrajectory};

/// A block of constraint rows `lower <= g(x) <= upper`.
pub trait ConstraintGroup: Send + Sync {
    fn name(&self) -> &str;
    fn num_rows(&self) -> usize;
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]);
    /// For each row, the decision-vector columns it may depend on (sorted, unique): the
    /// sparsity pattern handed to the solver.
    fn sparsity(&self) -> Vec<Vec<usize>>;
    /// Row values and, when asked, the dense row-major Jacobian (num_rows x decision length).
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>);
    /// Worst violation of the group's constraint on the trajectory beyond its bounds: on a dense
    /// grid at `rate_hz` for path constraints, at the exact instant for point constraints.
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64;
    /// Dense violation the independent check still accepts, in the rows' units.
    fn check_tolerance(&self) -> f64;
}

/// The rows of a group of the final state (one row per entry of `values`) and, when asked,
/// their Jacobian through the end sample's chain rule: goal region and depart posture.
pub(crate) fn rows_at_end(
    layout: &DecisionLayout,
    x: &[f64],
    rows_at: impl FnOnce(&[f64; DOF], &[f64; DOF], &mut PointRows),
    values: &mut [f64],
    jacobian: Option<&mut [f64]>,
) {
    let state = SampleState::evaluate(layout, x, &SampleTime::at_end());
    let mut rows = PointRows::new(values.len());
    rows_at(&state.q, &state.qd, &mut rows);
    values.copy_from_slice(&rows.values);
    if let Some(j) = jacobian {
        let n = layout.len();
        j.fill(0.0);
        for (r, row) in j.chunks_exact_mut(n).enumerate() {
            state.accumulate(layout, &rows.d_q[r], &rows.d_qd[r], row);
        }
    }
}

/// Values and partials of a pointwise constraint at one instant.
#[derive(Debug, Clone)]
pub struct PointRows {
    pub values: Vec<f64>,
    pub d_q: Vec<[f64; DOF]>,
    pub d_qd: Vec<[f64; DOF]>,
    pub d_sg: Vec<f64>,
}

impl PointRows {
    pub fn new(rows: usize) -> Self {
        Self {
            values: vec![0.0; rows],
            d_q: vec![[0.0; DOF]; rows],
            d_qd: vec![[0.0; DOF]; rows],
            d_sg: vec![0.0; rows],
        }
    }

    fn clear(&mut self) {
        self.values.fill(0.0);
        self.d_q.iter_mut().for_each(|r| *r = [0.0; DOF]);
        self.d_qd.iter_mut().for_each(|r| *r = [0.0; DOF]);
        self.d_sg.fill(0.0);
    }
}

/// A constraint on (Theta(t), Thetadot(t), S_g) at one instant.
pub trait PointConstraint: Send + Sync {
    fn name(&self) -> &'static str;
    fn rows(&self) -> usize;
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]);
    /// Values and partials; `out` has `rows()` rows and arrives zeroed.
    fn evaluate(&self, q: &[f64; DOF], qd: &[f64; DOF], sg_mps: f64, out: &mut PointRows);
    /// Row values only (`out`'s partials may be left as they are): what the constraint values
    /// of the NLP and the dense check need. Default: [`PointConstraint::evaluate`]; a
    /// constraint whose partials cost more than its values gives a cheaper form.
    fn evaluate_values(&self, q: &[f64; DOF], qd: &[f64; DOF], sg_mps: f64, out: &mut PointRows) {
        self.evaluate(q, qd, sg_mps, out);
    }
    fn check_tolerance(&self) -> f64;
    /// True only when every row at this state provably lies within its bounds, by a bound
    /// cheaper than the rows: the dense check then takes the instant's violation as 0, the
    /// value the rows give there, without evaluating them. Default: never.
    fn provably_satisfied(&self, _q: &[f64; DOF], _qd: &[f64; DOF], _sg_mps: f64) -> bool {
        false
    }
    /// DOFs (indices into Theta) whose position or rate row `row` depends on.
    fn row_dofs(&self, _row: usize) -> Vec<usize> {
        (0..DOF).collect()
    }
    /// Whether any row depends on S_g.
    fn uses_sg(&self) -> bool {
        false
    }
}

/// Violation of `values` beyond `[lower, upper]`.
pub fn bound_violation(values: &[f64], lower: &[f64], upper: &[f64]) -> f64 {
    values
        .iter()
        .zip(lower.iter().zip(upper))
        .map(|(v, (l, u))| {
            if v.is_finite() {
                (l - v).max(v - u).max(0.0)
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}

/// A [`PointConstraint`] imposed at m uniform samples of each of the given intervals.
pub struct SampledGroup<C: PointConstraint> {
    pub constraint: C,
    intervals: Vec<Interval>,
    samples: Vec<SampleTime>,
    layout: DecisionLayout,
}

impl<C: PointConstraint> SampledGroup<C> {
    /// The constraint at the given instants only, belonging to no interval: for a group that
    /// owns those instants and checks them densely itself (the hold after T2).
    pub fn at_samples(constraint: C, samples: Vec<SampleTime>, layout: DecisionLayout) -> Self {
        Self {
            constraint,
            intervals: Vec::new(),
            samples,
            layout,
        }
    }

    pub fn new(constraint: C, intervals: &[Interval], m: usize, layout: DecisionLayout) -> Self {
        let samples = intervals
            .iter()
            .flat_map(|&iv| (0..m).map(move |j| SampleTime::uniform(iv, j, m)))
            .collect();
        Self {
            constraint,
            intervals: intervals.to_vec(),
            samples,
            layout,
        }
    }

    /// The m uniform samples of each interval plus `extra` instants (sample refinement: the
    /// planner adds the instants where the dense check found the rows violated between samples).
    pub fn with_extra_samples(
        constraint: C,
        intervals: &[Interval],
        m: usize,
        extra: &[SampleTime],
        layout: DecisionLayout,
    ) -> Self {
        let mut group = Self::new(constraint, intervals, m, layout);
        group.samples.extend_from_slice(extra);
        group
    }

    /// Instants (as interval fractions) of the worst violation of each run of dense-grid
    /// points at `rate_hz` where the rows are beyond their bounds by more than the check's
    /// tolerance (so: empty exactly when this group passes the independent check).
    pub fn dense_violation_instants(
        &self,
        trajectory: &dyn JointTrajectory,
        rate_hz: f64,
    ) -> Vec<SampleTime> {
        let r = self.constraint.rows();
        let (mut lo, mut hi) = (vec![0.0; r], vec![0.0; r]);
        self.constraint.bounds(&mut lo, &mut hi);
        let mut rows = PointRows::new(r);
        let mut out = Vec::new();
        let timing = trajectory.timing();
        for &interval in &self.intervals {
            let (a, b) = self.interval_span(interval, &timing);
            let steps = (((b - a) * rate_hz).ceil() as usize).max(1);
            let mut run: Option<(f64, usize)> = None;
            for k in 0..=steps {
                let t = a + (b - a) * k as f64 / steps as f64;
                let (q, qd) = trajectory.state(t);
                let v = self.checked_violation(&q, &qd, timing.sg_mps, &mut rows, &lo, &hi);
                if v > self.constraint.check_tolerance() {
                    if run.is_none_or(|(w, _)| v > w) {
                        run = Some((v, k));
                    }
                } else if let Some((_, j)) = run.take() {
                    out.push(SampleTime::fraction(interval, j as f64 / steps as f64));
                }
            }
            if let Some((_, j)) = run {
                out.push(SampleTime::fraction(interval, j as f64 / steps as f64));
            }
        }
        out
    }

    /// How far the rows are beyond their bounds at the one instant `t_s`, as the dense check
    /// measures them there.
    pub fn violation_at(&self, trajectory: &dyn JointTrajectory, t_s: f64) -> f64 {
        let r = self.constraint.rows();
        let (mut lo, mut hi) = (vec![0.0; r], vec![0.0; r]);
        self.constraint.bounds(&mut lo, &mut hi);
        let mut rows = PointRows::new(r);
        let (q, qd) = trajectory.state(t_s);
        self.checked_violation(&q, &qd, trajectory.timing().sg_mps, &mut rows, &lo, &hi)
    }

    /// The rows' violation at one state of the dense check (`rows` is scratch).
    fn checked_violation(
        &self,
        q: &[f64; DOF],
        qd: &[f64; DOF],
        sg_mps: f64,
        rows: &mut PointRows,
        lower: &[f64],
        upper: &[f64],
    ) -> f64 {
        if self.constraint.provably_satisfied(q, qd, sg_mps) {
            return 0.0;
        }
        rows.clear();
        self.constraint.evaluate_values(q, qd, sg_mps, rows);
        bound_violation(&rows.values, lower, upper)
    }

    fn interval_span(&self, interval: Interval, t: &Timing) -> (f64, f64) {
        interval_span(interval, t)
    }
}

/// [start, end] of an interval in seconds.
pub(crate) fn interval_span(interval: Interval, t: &Timing) -> (f64, f64) {
    match interval {
        Interval::Approach => (0.0, t.t1_s),
        Interval::Grasp => (t.t1_s, t.t2_s),
        Interval::Depart => (t.t2_s, t.duration_s),
    }
}

impl<C: PointConstraint> ConstraintGroup for SampledGroup<C> {
    fn name(&self) -> &str {
        self.constraint.name()
    }

    fn num_rows(&self) -> usize {
        self.constraint.rows() * self.samples.len()
    }

    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let r = self.constraint.rows();
        for s in 0..self.samples.len() {
            self.constraint.bounds(
                &mut lower[s * r..(s + 1) * r],
                &mut upper[s * r..(s + 1) * r],
            );
        }
    }

    fn sparsity(&self) -> Vec<Vec<usize>> {
        let r = self.constraint.rows();
        let per_row = |sample: &SampleTime| -> Vec<Vec<usize>> {
            (0..r)
                .map(|k| {
                    let mut cols: Vec<usize> = self
                        .constraint
                        .row_dofs(k)
                        .into_iter()
                        .flat_map(|d| self.layout.columns(d, sample))
                        .chain(self.layout.time_columns())
                        .collect();
                    if self.constraint.uses_sg() || sample.moves_with_sg() {
                        cols.push(self.layout.sg());
                    }
                    cols.sort_unstable();
                    cols.dedup();
                    cols
                })
                .collect()
        };
        self.samples.iter().flat_map(per_row).collect()
    }

    fn evaluate(&self, x: &[f64], values: &mut [f64], mut jacobian: Option<&mut [f64]>) {
        let r = self.constraint.rows();
        let n = self.layout.len();
        let sg = x[self.layout.sg()];
        let mut rows = PointRows::new(r);
        if let Some(j) = jacobian.as_deref_mut() {
            j.fill(0.0);
        }
        for (s, sample) in self.samples.iter().enumerate() {
            let state = SampleState::evaluate(&self.layout, x, sample);
            rows.clear();
            if jacobian.is_some() {
                self.constraint.evaluate(&state.q, &state.qd, sg, &mut rows);
            } else {
                self.constraint
                    .evaluate_values(&state.q, &state.qd, sg, &mut rows);
            }
            values[s * r..(s + 1) * r].copy_from_slice(&rows.values);
            if let Some(j) = jacobian.as_deref_mut() {
                for k in 0..r {
                    let row = &mut j[(s * r + k) * n..(s * r + k + 1) * n];
                    state.accumulate(&self.layout, &rows.d_q[k], &rows.d_qd[k], row);
                    row[self.layout.sg()] += rows.d_sg[k];
                }
            }
        }
    }

    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        let r = self.constraint.rows();
        let (mut lo, mut hi) = (vec![0.0; r], vec![0.0; r]);
        self.constraint.bounds(&mut lo, &mut hi);
        let mut rows = PointRows::new(r);
        let mut worst = 0.0f64;
        let timing = trajectory.timing();
        for &interval in &self.intervals {
            let (a, b) = self.interval_span(interval, &timing);
            let steps = (((b - a) * rate_hz).ceil() as usize).max(1);
            for k in 0..=steps {
                let t = a + (b - a) * k as f64 / steps as f64;
                let (q, qd) = trajectory.state(t);
                worst =
                    worst.max(self.checked_violation(&q, &qd, timing.sg_mps, &mut rows, &lo, &hi));
            }
        }
        worst
    }

    fn check_tolerance(&self) -> f64 {
        self.constraint.check_tolerance()
    }
}

/// Exact-instant violation for groups that are not sampled over time: their rows depend only
/// on the state at `t_s` and on the timing, so they are evaluated on the trajectory's tangent
/// polynomial there. `group` must be laid out for the paper's parametrisation (groups of
/// another parametrisation pass their paper twin: same rows, paper layout).
pub(crate) fn point_group_violation(
    group: &dyn ConstraintGroup,
    trajectory: &dyn JointTrajectory,
    t_s: f64,
) -> f64 {
    let layout = DecisionLayout::default();
    let x = tangent_polynomial(trajectory, t_s).to_decision(&layout);
    let m = group.num_rows();
    let (mut lo, mut hi, mut v) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    group.bounds(&mut lo, &mut hi);
    group.evaluate(&x, &mut v, None);
    bound_violation(&v, &lo, &hi)
}
