//! The grasp twist (S_g n_g, 0), within the bands of the grasp-velocity rows, extended beyond
//! [T1, T2]: a lead-in over [T1 - max(t_lead, d_lead / S_g), T1] and a hold over
//! [T2, T2 + t_hold], in which the speed along n_g follows the success model's [`HoldSpeed`].
//!
//! Why: the learned success model labels a grasp by a simulation in which the gripper arrives
//! on a straight line along n_g at S_g and, once closed, keeps moving so for the simulator's
//! hold period (`lift_duration_s`, 0.15 s) while lifting the part; the probability rho is only
//! valid for a plan that does the same. Without the hold a fast plan may accelerate away right
//! after T2 (measured on flat case 1: the base 1.12 -> 1.99 m/s and arm rates to 2.94 rad/s
//! within the hold, 55 of 1000 physics rollouts dropped the part). Without the lead-in the
//! gripper may sweep in sideways and from above until T1 (measured on the demo's case 1 plan:
//! 2 cm/s across n_g, 2-10 cm/s downwards and 0.1-0.3 rad/s of roll in the second before T1),
//! and the fingers knock parts the straight approach of the model would have grasped; what
//! the fingers need of that approach is a distance, so slow grasps get a longer lead-in (flat
//! cases 1 and 6 held to S_g <= 0.03 m/s, 0.5 s = 15 mm of lead-in: verified 0.153 and 0.837
//! against rho 0.969; with 40 mm case 6 verified 0.996). With S_g
//! kept through the hold where the model's gripper stops (P3, 4 mm ahead of a fixture), flat
//! case 5 verified 0.928 against rho 0.991 at S_g 0.19 m/s: the simulator alone, the palm kept
//! at S_g, gives 0.901 there against 0.999 with the stop (1000 offsets at medium sigma).

use super::{
    bound_violation, ConstraintGroup, GraspVelocity, PointConstraint, PointRows, SampledGroup,
};
use crate::parametrisation::{DecisionLayout, LeadWindow, SampleTime, Timing};
use crate::probability::HoldSpeed;
use crate::trajectory::JointTrajectory;

/// Which side of the grasp interval the window lies on, and how long it is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Window {
    /// [T1 - length(S_g), T1]: the lead-in.
    LeadIn(LeadWindow),
    /// [T2, T2 + t]: the hold, a time (the simulator's hold period).
    Hold { length_s: f64 },
}

/// The grasp twist rows at `m` instants T2 + k t / m, or T1 - k length(S_g) / m (k = 1..=m; T1
/// and T2 are samples of the grasp interval's rows), and one row that keeps the window inside
/// [0, T]: T - T2 >= t for the hold, T1 >= length(S_g) for the lead-in.
pub struct GraspHold {
    twist: SampledGroup<GraspVelocity>,
    window: Window,
    /// The samples' times after T2 (the hold), s.
    offsets_s: Vec<f64>,
    speed: HoldSpeed,
    layout: DecisionLayout,
}

impl GraspHold {
    /// The hold over [T2, T2 + `window_s`].
    pub fn hold(twist: GraspVelocity, window_s: f64, m: usize, layout: DecisionLayout) -> Self {
        let m = m.max(1);
        let offsets_s: Vec<f64> = (1..=m).map(|k| window_s * k as f64 / m as f64).collect();
        let samples = offsets_s.iter().map(|&o| SampleTime::after_t2(o)).collect();
        Self {
            twist: SampledGroup::at_samples(twist, samples, layout),
            window: Window::Hold { length_s: window_s },
            offsets_s,
            speed: HoldSpeed::KeepSg,
            layout,
        }
    }

    /// The lead-in over [T1 - length(S_g), T1]; its speed along n_g is S_g, at which the
    /// simulator's gripper arrives.
    pub fn lead_in(
        twist: GraspVelocity,
        window: LeadWindow,
        m: usize,
        layout: DecisionLayout,
    ) -> Self {
        let m = m.max(1);
        let samples = (1..=m).map(|k| SampleTime::lead_in(k, m, window)).collect();
        Self {
            twist: SampledGroup::at_samples(twist, samples, layout),
            window: Window::LeadIn(window),
            offsets_s: Vec::new(),
            speed: HoldSpeed::KeepSg,
            layout,
        }
    }

    /// The hold with the speed along n_g of `speed` instead of S_g. The lead-in keeps S_g: the
    /// simulator's gripper arrives at it.
    pub fn with_speed(mut self, speed: HoldSpeed) -> Self {
        if let Window::Hold { .. } = self.window {
            self.speed = speed;
        }
        self
    }

    /// S_g minus the target speed along n_g `after_s` into the window, which turns the twist
    /// rows' first row (v . n_g - S_g) into v . n_g - target, and its derivative in S_g.
    fn target_shift(&self, sg_mps: f64, after_s: f64) -> (f64, f64) {
        let (target, d_target) = self.speed.target_mps(sg_mps, after_s);
        (sg_mps - target, 1.0 - d_target)
    }

    /// The twist rows' first row of each sample from v . n_g - S_g to v . n_g - target, and
    /// its S_g partial; nothing to do when the target is S_g (the values stay bit for bit).
    fn shift_to_target(&self, sg_mps: f64, values: &mut [f64], mut jacobian: Option<&mut [f64]>) {
        if self.speed == HoldSpeed::KeepSg {
            return;
        }
        let r = self.twist.constraint.rows();
        let n = self.layout.len();
        for (k, &after_s) in self.offsets_s.iter().enumerate() {
            let (shift, d_shift) = self.target_shift(sg_mps, after_s);
            values[k * r] += shift;
            if let Some(j) = jacobian.as_deref_mut() {
                j[k * r * n + self.layout.sg()] += d_shift;
            }
        }
    }

    /// The window's start and end on a trajectory with this timing.
    fn span(&self, timing: &Timing) -> (f64, f64) {
        match self.window {
            Window::Hold { length_s } => (timing.t2_s, timing.t2_s + length_s),
            Window::LeadIn(w) => (timing.t1_s - w.length_s(timing.sg_mps).0, timing.t1_s),
        }
    }

    /// The value at `x` of the row that keeps the window inside [0, T], and its partials.
    /// The lead-in's row is T1 - (length - min_s) >= min_s, which is T1 >= min_s itself
    /// wherever the time floor governs.
    fn inside_row(&self, x: &[f64]) -> (f64, Vec<(usize, f64)>) {
        let l = &self.layout;
        match self.window {
            Window::Hold { .. } => (
                x[l.duration()] - x[l.t2()],
                vec![(l.duration(), 1.0), (l.t2(), -1.0)],
            ),
            Window::LeadIn(w) => {
                let (length_s, d_length) = w.length_s(x[l.sg()]);
                let mut partials = vec![(l.t1(), 1.0)];
                if w.distance_m > 0.0 {
                    partials.push((l.sg(), -d_length));
                }
                (x[l.t1()] - (length_s - w.min_s), partials)
            }
        }
    }
}

impl ConstraintGroup for GraspHold {
    fn name(&self) -> &str {
        match self.window {
            Window::Hold { .. } => "grasp_hold",
            Window::LeadIn(_) => "grasp_lead_in",
        }
    }
    fn num_rows(&self) -> usize {
        self.twist.num_rows() + 1
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let last = self.twist.num_rows();
        self.twist.bounds(&mut lower[..last], &mut upper[..last]);
        lower[last] = match self.window {
            Window::Hold { length_s } => length_s,
            Window::LeadIn(w) => w.min_s,
        };
        upper[last] = f64::INFINITY;
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        let mut out = self.twist.sparsity();
        let l = &self.layout;
        let mut last = match self.window {
            Window::Hold { .. } => vec![l.duration(), l.t2()],
            Window::LeadIn(w) if w.distance_m > 0.0 => vec![l.t1(), l.sg()],
            Window::LeadIn(_) => vec![l.t1()],
        };
        last.sort_unstable();
        out.push(last);
        out
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], jacobian: Option<&mut [f64]>) {
        let last = self.twist.num_rows();
        let n = self.layout.len();
        let (inside_value, inside) = self.inside_row(x);
        values[last] = inside_value;
        let sg = x[self.layout.sg()];
        match jacobian {
            Some(j) => {
                let (twist_rows, inside_row) = j.split_at_mut(last * n);
                self.twist
                    .evaluate(x, &mut values[..last], Some(&mut *twist_rows));
                self.shift_to_target(sg, &mut values[..last], Some(twist_rows));
                inside_row.fill(0.0);
                for (c, w) in inside {
                    inside_row[c] = w;
                }
            }
            None => {
                self.twist.evaluate(x, &mut values[..last], None);
                self.shift_to_target(sg, &mut values[..last], None);
            }
        }
    }
    /// The twist rows on the dense grid over the window; a window that leaves [0, T] (by more
    /// than 1 microsecond) fails outright (infinite violation).
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        let timing = trajectory.timing();
        let (start, end) = self.span(&timing);
        if start < -1e-6 || end > timing.duration_s + 1e-6 {
            return f64::INFINITY;
        }
        let (start, end) = (start.max(0.0), end.min(timing.duration_s));
        let twist = &self.twist.constraint;
        let r = twist.rows();
        let (mut lo, mut hi) = (vec![0.0; r], vec![0.0; r]);
        twist.bounds(&mut lo, &mut hi);
        let mut rows = PointRows::new(r);
        let steps = (((end - start) * rate_hz).ceil() as usize).max(1);
        let mut worst = 0.0f64;
        for k in 0..=steps {
            let t = start + (end - start) * k as f64 / steps as f64;
            let (q, qd) = trajectory.state(t);
            twist.evaluate_values(&q, &qd, timing.sg_mps, &mut rows);
            if let Window::Hold { .. } = self.window {
                rows.values[0] += self.target_shift(timing.sg_mps, t - timing.t2_s).0;
            }
            worst = worst.max(bound_violation(&rows.values, &lo, &hi));
        }
        worst
    }
    fn check_tolerance(&self) -> f64 {
        self.twist.constraint.check_tolerance()
    }
}
