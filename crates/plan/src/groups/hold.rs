//! The hold after the grasp: over [T2, T2 + t_hold] the gripper keeps the grasp twist
//! (S_g n_g, 0) within the bands of the grasp-velocity rows.
//!
//! Why: the learned success model labels a grasp by a simulation in which the gripper, once
//! closed, keeps moving at S_g along n_g for the simulator's hold period (`lift_duration_s`,
//! 0.15 s) while lifting the part; the probability rho is only valid for a plan that does the
//! same. Without these rows a fast plan may accelerate away right after T2 (measured on flat
//! case 1: the base 1.12 -> 1.99 m/s and arm rates to 2.94 rad/s within the hold, 55 of 1000
//! physics rollouts dropped the part).

use super::{
    bound_violation, ConstraintGroup, GraspVelocity, PointConstraint, PointRows, SampledGroup,
};
use crate::parametrisation::{DecisionLayout, SampleTime};
use crate::trajectory::JointTrajectory;

/// The grasp twist rows at `m` instants T2 + k t_hold / m (k = 1..=m; T2 itself is a sample of
/// the grasp interval's rows) and one row T - T2 >= t_hold (the trajectory lasts through the
/// hold).
pub struct GraspHold {
    twist: SampledGroup<GraspVelocity>,
    hold_s: f64,
    layout: DecisionLayout,
}

impl GraspHold {
    pub fn new(twist: GraspVelocity, hold_s: f64, m: usize, layout: DecisionLayout) -> Self {
        let m = m.max(1);
        let samples = (1..=m)
            .map(|k| SampleTime::after_t2(hold_s * k as f64 / m as f64))
            .collect();
        Self {
            twist: SampledGroup::at_samples(twist, samples, layout),
            hold_s,
            layout,
        }
    }

    pub fn hold_s(&self) -> f64 {
        self.hold_s
    }
}

impl ConstraintGroup for GraspHold {
    fn name(&self) -> &str {
        "grasp_hold"
    }
    fn num_rows(&self) -> usize {
        self.twist.num_rows() + 1
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let last = self.twist.num_rows();
        self.twist.bounds(&mut lower[..last], &mut upper[..last]);
        lower[last] = self.hold_s;
        upper[last] = f64::INFINITY;
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let mut out = self.twist.sparsity();
        let mut last = vec![self.layout.t2(), self.layout.duration()];
        last.sort_unstable();
        out.push(last);
        out
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let last = self.twist.num_rows();
        let n = self.layout.len();
        values[last] = x[self.layout.duration()] - x[self.layout.t2()];
        match jacobian {
            Some(j) => {
                let (twist_rows, duration_row) = j.split_at_mut(last * n);
                self.twist
                    .evaluate(x, &mut values[..last], Some(twist_rows));
                duration_row.fill(0.0);
                duration_row[self.layout.duration()] = 1.0;
                duration_row[self.layout.t2()] = -1.0;
            }
            None => self.twist.evaluate(x, &mut values[..last], None),
        }
    }
    /// The twist rows on the dense grid over [T2, T2 + t_hold]; a trajectory that ends before
    /// the hold is over (by more than 1 microsecond) fails outright (infinite violation).
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        let timing = trajectory.timing();
        if timing.duration_s - timing.t2_s < self.hold_s - 1e-6 {
            return f64::INFINITY;
        }
        let twist = &self.twist.constraint;
        let r = twist.rows();
        let (mut lo, mut hi) = (vec![0.0; r], vec![0.0; r]);
        twist.bounds(&mut lo, &mut hi);
        let mut rows = PointRows::new(r);
        let end = (timing.t2_s + self.hold_s).min(timing.duration_s);
        let steps = (((end - timing.t2_s) * rate_hz).ceil() as usize).max(1);
        let mut worst = 0.0f64;
        for k in 0..=steps {
            let t = timing.t2_s + (end - timing.t2_s) * k as f64 / steps as f64;
            let (q, qd) = trajectory.state(t);
            twist.evaluate_values(&q, &qd, timing.sg_mps, &mut rows);
            worst = worst.max(bound_violation(&rows.values, &lo, &hi));
        }
        worst
    }
    fn check_tolerance(&self) -> f64 {
        self.twist.constraint.check_tolerance()
    }
}
