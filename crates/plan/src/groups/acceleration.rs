//! Optional acceleration limits (issue #8, "optional acceleration limits"): the base's linear
//! acceleration, its heading acceleration and the six arm joints' accelerations, bounded at the
//! samples of all three intervals.

use super::{interval_span, ConstraintGroup};
use crate::parametrisation::{DecisionLayout, SampleAcceleration, SampleTime, ALL_INTERVALS, DOF};
use crate::trajectory::JointTrajectory;

/// Which accelerations are bounded, and by how much (`None`: that limit is off).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AccelerationBounds {
    /// |(xddot, yddot)|: the acceleration of the base's origin in the plane, i.e. its forward
    /// and its centripetal acceleration together (what a part held by the arm feels from the
    /// base), m/s^2.
    pub base_linear_mps2: Option<f64>,
    /// |phiddot|, rad/s^2.
    pub heading_radps2: Option<f64>,
    /// |thetaddot_k| for each arm joint, rad/s^2.
    pub joint_radps2: Option<f64>,
}

impl AccelerationBounds {
    pub fn any(&self) -> bool {
        self.base_linear_mps2.is_some()
            || self.heading_radps2.is_some()
            || self.joint_radps2.is_some()
    }
}

/// One bounded quantity of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Row {
    /// (xddot^2 + yddot^2) / limit^2 <= (1 - margin)^2.
    BaseLinear(f64),
    /// |phiddot| / limit <= 1 - margin.
    Heading(f64),
    /// |thetaddot_k| / limit <= 1 - margin.
    Joint(usize, f64),
}

/// The acceleration rows at m samples of each interval, every row normalised by its limit. At
/// the samples the bound sits `sampling_margin` (a fraction of the limit) inside, as the rate
/// rows do for B-splines; the dense check compares with the limits themselves.
pub struct AccelerationLimits {
    rows: Vec<Row>,
    samples: Vec<SampleTime>,
    sampling_margin: f64,
    layout: DecisionLayout,
}

impl AccelerationLimits {
    pub fn new(
        bounds: AccelerationBounds,
        m: usize,
        sampling_margin: f64,
        layout: DecisionLayout,
    ) -> Self {
        let mut rows = Vec::new();
        if let Some(a) = bounds.base_linear_mps2 {
            rows.push(Row::BaseLinear(a));
        }
        if let Some(a) = bounds.heading_radps2 {
            rows.push(Row::Heading(a));
        }
        if let Some(a) = bounds.joint_radps2 {
            rows.extend((0..6).map(|k| Row::Joint(k, a)));
        }
        let samples = ALL_INTERVALS
            .into_iter()
            .flat_map(|iv| (0..m).map(move |j| SampleTime::uniform(iv, j, m)))
            .collect();
        Self {
            rows,
            samples,
            sampling_margin,
            layout,
        }
    }

    fn dofs(row: Row) -> Vec<usize> {
        match row {
            Row::BaseLinear(_) => vec![0, 1],
            Row::Heading(_) => vec![2],
            Row::Joint(k, _) => vec![3 + k],
        }
    }

    /// Normalised value and its partials in qdd.
    fn row_value(row: Row, qdd: &[f64; DOF]) -> (f64, [f64; DOF]) {
        let mut d = [0.0; DOF];
        match row {
            Row::BaseLinear(a) => {
                let a2 = a * a;
                d[0] = 2.0 * qdd[0] / a2;
                d[1] = 2.0 * qdd[1] / a2;
                ((qdd[0] * qdd[0] + qdd[1] * qdd[1]) / a2, d)
            }
            Row::Heading(a) => {
                d[2] = 1.0 / a;
                (qdd[2] / a, d)
            }
            Row::Joint(k, a) => {
                d[3 + k] = 1.0 / a;
                (qdd[3 + k] / a, d)
            }
        }
    }

    /// The magnitude of row `row`'s quantity as a fraction of its limit.
    fn fraction_of_limit(row: Row, qdd: &[f64; DOF]) -> f64 {
        match row {
            Row::BaseLinear(a) => qdd[0].hypot(qdd[1]) / a,
            Row::Heading(a) => qdd[2].abs() / a,
            Row::Joint(k, a) => qdd[3 + k].abs() / a,
        }
    }
}

impl ConstraintGroup for AccelerationLimits {
    fn name(&self) -> &str {
        "acceleration_limits"
    }
    fn num_rows(&self) -> usize {
        self.rows.len() * self.samples.len()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let inner = 1.0 - self.sampling_margin;
        for (i, row) in self.rows.iter().cycle().take(self.num_rows()).enumerate() {
            match row {
                Row::BaseLinear(_) => {
                    lower[i] = f64::NEG_INFINITY;
                    upper[i] = inner * inner;
                }
                _ => {
                    lower[i] = -inner;
                    upper[i] = inner;
                }
            }
        }
    }
    fn sparsity(&self) -> Vec<Vec<usize>> {
        self.samples
            .iter()
            .flat_map(|sample| {
                self.rows.iter().map(move |&row| {
                    let mut cols: Vec<usize> = Self::dofs(row)
                        .into_iter()
                        .flat_map(|d| self.layout.columns(d, sample))
                        .chain(self.layout.time_columns())
                        .collect();
                    cols.sort_unstable();
                    cols.dedup();
                    cols
                })
            })
            .collect()
    }
    fn evaluate(&self, x: &[f64], values: &mut [f64], mut jacobian: Option<&mut [f64]>) {
        let n = self.layout.len();
        let r = self.rows.len();
        if let Some(j) = jacobian.as_deref_mut() {
            j.fill(0.0);
        }
        for (s, sample) in self.samples.iter().enumerate() {
            let acc = SampleAcceleration::evaluate(&self.layout, x, sample);
            for (k, &row) in self.rows.iter().enumerate() {
                let (v, d) = Self::row_value(row, &acc.qdd);
                values[s * r + k] = v;
                if let Some(j) = jacobian.as_deref_mut() {
                    acc.accumulate(
                        &self.layout,
                        &d,
                        &mut j[(s * r + k) * n..(s * r + k + 1) * n],
                    );
                }
            }
        }
    }
    /// The independent re-check: on the dense grid the accelerations are central differences
    /// (one-sided at 0 and T) of the trajectory's own velocities over 0.1 ms, not the
    /// analytic second derivatives the rows use, and each is compared with its limit.
    fn dense_violation(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        let timing = trajectory.timing();
        let big_t = timing.duration_s;
        let h = 1e-4;
        let mut worst = 0.0f64;
        for (a, b) in ALL_INTERVALS.map(|iv| interval_span(iv, &timing)) {
            let steps = (((b - a) * rate_hz).ceil() as usize).max(1);
            for k in 0..=steps {
                let t = a + (b - a) * k as f64 / steps as f64;
                let (lo, hi) = ((t - h).max(0.0), (t + h).min(big_t));
                let (qd_lo, qd_hi) = (trajectory.state(lo).1, trajectory.state(hi).1);
                let qdd: [f64; DOF] = std::array::from_fn(|i| (qd_hi[i] - qd_lo[i]) / (hi - lo));
                for &row in &self.rows {
                    let f = Self::fraction_of_limit(row, &qdd);
                    worst = worst.max(if f.is_finite() {
                        f - 1.0
                    } else {
                        f64::INFINITY
                    });
                }
            }
        }
        worst.max(0.0)
    }
    /// 2% of each limit between samples.
    fn check_tolerance(&self) -> f64 {
        0.02
    }
}
