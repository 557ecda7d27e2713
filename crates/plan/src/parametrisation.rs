//! The paper's parametrisation: one polynomial in time per DOF and the decision vector
//! q = (coefficients, T, T1, T2, S_g).
//!
//! Degrees: cubic for the three wrist joints, quintic for the arm's base and shoulder joints as
//! the paper has it, and two documented changes: quintic also for the elbow (theta_3), which
//! has to reach the grasp pose and move with it while the base passes, and quintic for the base
//! (x, y, phi). The cubic base cannot do the paper's cases: at rest at t = 0 the base velocity
//! is (2 c_x2 tau + 3 c_x3 tau^2, 2 c_y2 tau + 3 c_y3 tau^2) / T, whose direction is that of a
//! vector moving on a straight line, so the heading turns monotonically; starting at heading
//! pi/6 (the start pose's, or the non-holonomic rows fail at once), rising 3+ m to the grasping
//! area and coming down to (8, 0) within pi/4 of heading 0 is then impossible within the
//! non-holonomic band (the path overshoots x = 8 and arrives heading about -120 deg).
//!
//! One change of *scaling*, not of the function space: the coefficients multiply powers of the
//! normalised time tau = t / T, i.e. theta_i(t) = sum_k c_ik (t/T)^k, which is the paper's
//! sum_k a_ik t^k with a_ik = c_ik / T^k. With T around 20 s the raw t^5 basis spans six orders
//! of magnitude and neither solver converges reliably on it; with tau every coefficient is a
//! joint displacement of order one.

use std::ops::Range;

/// The most samples the flat parametrisation gives the grasp windows by default. These windows
/// (0.1-0.5 s) span at most about one knot interval at 14 control points, and their rows
/// depend on every control point (a sample at a fraction of [T1, T2] may fall in any span as
/// T1 and T2 move; Ipopt sees them narrowed since `nlp::focus`), so they made up the dense
/// part of the factorisation: 20 instead of 28
/// samples at 14 control points took the median flat planning time from 230 to 82 s with
/// every plan verified (crate README, "Planning time"); 10 left case 3's twist free enough
/// between samples to verify 0.79 against rho 0.99.
pub const FLAT_GRASP_SAMPLES: usize = 20;

pub use crate::flat::FlatSpline;

/// Degrees of freedom: x, y, phi, theta_1..theta_6.
pub const DOF: usize = 9;

/// Polynomial degree per DOF as shipped (the paper's with the changes above). The planner
/// builds its seeds at these degrees; [`PaperPolynomials`] may raise them.
pub const DEGREES: [usize; DOF] = [5, 5, 5, 5, 5, 5, 3, 3, 3];

/// The highest degree [`PaperPolynomials`] accepts: beyond it the monomial basis in tau is
/// ill-conditioned (tau^k and tau^(k+1) differ by little on most of [0, 1]).
pub const MAX_DEGREE: usize = 9;

/// The degrees of the paper's polynomials. One polynomial per DOF over [0, T] has to produce
/// the grasp twist on [T1, T2] and the fast drive around it, so its degree bounds how sharply
/// the base may slow down at the grasp and speed up after it (crate README, "Higher
/// degrees"). At least [`DEGREES`] per DOF: the seeds are those polynomials, raised to these
/// degrees with zero top coefficients, so a plan starts from the same trajectory whatever
/// the degrees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PaperPolynomials {
    /// x, y, phi, theta_1..theta_6.
    pub degrees: [usize; DOF],
}

impl Default for PaperPolynomials {
    fn default() -> Self {
        Self { degrees: DEGREES }
    }
}

/// How the trajectory of the nine DOF is parametrised by the decision vector.
///
/// An enum rather than a trait object: the set is closed and chosen by the scenario, the choice
/// travels inside the trajectory file (serde) so a file says how to evaluate itself, it is
/// `Copy` so every group carries it by value, and the per-sample inner loops dispatch
/// statically. It also keeps the paper's code path literally the code it was, so its results
/// stay bit-identical (`tests/paper_bit_identity.rs`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Parametrisation {
    /// The paper's: one polynomial in tau = t/T per DOF, degrees [`DEGREES`] unless raised.
    /// Files written before the degrees were a choice (`{"kind": "paper"}`) load with
    /// [`DEGREES`].
    Paper(PaperPolynomials),
    /// B-splines in tau for x, y and the arm, the heading derived from the base velocity
    /// ([`crate::flat`]).
    Flat(FlatSpline),
}

/// Where each piece of the decision vector lives, for one [`Parametrisation`]: the per-DOF
/// blocks, then T, T1, T2, S_g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DecisionLayout {
    parametrisation: Parametrisation,
    offsets: [usize; DOF + 1],
}

impl Default for Parametrisation {
    /// The paper's polynomials at [`DEGREES`].
    fn default() -> Self {
        Parametrisation::Paper(PaperPolynomials::default())
    }
}

impl Default for DecisionLayout {
    /// The paper's parametrisation.
    fn default() -> Self {
        Self::new(Parametrisation::default())
    }
}

impl DecisionLayout {
    pub fn new(parametrisation: Parametrisation) -> Self {
        let sizes: [usize; DOF] = match parametrisation {
            Parametrisation::Paper(p) => std::array::from_fn(|i| p.degrees[i] + 1),
            Parametrisation::Flat(f) => f.block_sizes(),
        };
        let mut offsets = [0; DOF + 1];
        for i in 0..DOF {
            offsets[i + 1] = offsets[i] + sizes[i];
        }
        Self {
            parametrisation,
            offsets,
        }
    }
    pub fn parametrisation(&self) -> Parametrisation {
        self.parametrisation
    }
    /// The decision variables of DOF `dof`'s own block (polynomial coefficients for the paper).
    pub fn coefficients(&self, dof: usize) -> Range<usize> {
        self.offsets[dof]..self.offsets[dof + 1]
    }
    /// The non-time columns DOF `dof`'s position or rate at `sample` may depend on, for any
    /// admissible timing 0 <= T1 <= T2 <= T (the structural sparsity of a sampled row).
    /// For the paper every coefficient of the DOF; for B-splines only the control points whose
    /// support meets the range of tau = t/T the sample can take (t = w1 T1 + w2 T2 + w3 T is
    /// linear in (T1/T, T2/T), which lie in the triangle 0 <= T1/T <= T2/T <= 1, so the range is
    /// spanned by its values at the three vertices): an approach sample at fraction s touches
    /// tau in [0, s], a depart sample [s, 1], the start and the end only their own spans.
    pub fn columns(&self, dof: usize, sample: &SampleTime) -> Vec<usize> {
        match &self.parametrisation {
            Parametrisation::Paper(_) => self.coefficients(dof).collect(),
            Parametrisation::Flat(f) => {
                let [w1, w2, w3] = sample.weights;
                let vertices = [w3, w2 + w3, w1 + w2 + w3];
                let lo = vertices.iter().copied().fold(f64::INFINITY, f64::min);
                let mut hi = vertices.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                // A positive offset moves tau up by offset / T, by how much depends on T.
                if sample.offset_s > 0.0 {
                    hi = 1.0;
                }
                f.columns(&self.offsets, dof, lo.clamp(0.0, 1.0), hi.clamp(0.0, 1.0))
            }
        }
    }
    /// Box bounds of the block variables: +-`abs` for every coefficient or control point; the
    /// flat base's start-ray distances d2, d3 at least [`crate::flat::MIN_RAY_M`].
    pub fn block_bounds(&self, abs: f64, lower: &mut [f64], upper: &mut [f64]) {
        lower[..self.num_coefficients()].fill(-abs);
        upper[..self.num_coefficients()].fill(abs);
        if let Parametrisation::Flat(_) = self.parametrisation {
            let d = self.offsets[0];
            lower[d] = crate::flat::MIN_RAY_M;
            lower[d + 1] = crate::flat::MIN_RAY_M;
        }
    }
    /// A decision vector of this parametrisation from one of the paper's at [`DEGREES`] (the
    /// planner builds its seeds as those polynomials): for the paper's the same polynomials,
    /// padded with zero coefficients up to their degrees; for B-splines a least-squares fit of
    /// every DOF to the polynomial's path sampled at 10 n instants (the heading follows from
    /// the fitted base), with the same timing.
    pub fn from_paper(&self, paper_x: &[f64]) -> Vec<f64> {
        match &self.parametrisation {
            Parametrisation::Paper(_) => {
                PolynomialTrajectory::from_decision(&DecisionLayout::default(), paper_x)
                    .to_decision(self)
            }
            Parametrisation::Flat(f) => {
                let paper = DecisionLayout::default();
                let polynomial = PolynomialTrajectory::from_decision(&paper, paper_x);
                let big_t = polynomial.timing.duration_s;
                let mut x = vec![0.0; self.len()];
                let state = |tau: f64| polynomial.state(tau * big_t).0;
                f.fit_base(
                    &self.offsets,
                    &|tau| {
                        let q = state(tau);
                        [q[0], q[1]]
                    },
                    &mut x,
                );
                for dof in 3..DOF {
                    f.fit_joint(&self.offsets, dof, &|tau| state(tau)[dof], &mut x);
                }
                for k in 0..4 {
                    x[self.duration() + k] = paper_x[paper.duration() + k];
                }
                x
            }
        }
    }
    /// Set arm joint `joint` (0..6) of `x` to the polynomial `c` in tau (c_0 its start value,
    /// of at most the joint's degree): copied for the paper, the coefficients above c's degree
    /// zero; fitted (at rest at the start) for B-splines.
    pub fn set_joint_polynomial(&self, x: &mut [f64], joint: usize, c: &[f64]) {
        let dof = 3 + joint;
        match &self.parametrisation {
            Parametrisation::Paper(_) => pad_into(&mut x[self.coefficients(dof)], c),
            Parametrisation::Flat(f) => f.fit_joint(&self.offsets, dof, &|tau| horner(c, tau).0, x),
        }
    }
    /// Samples per interval for the path rows given the scenario's `m`: `m` for the paper at
    /// the shipped degrees, m (d / 5)^2 rounded up at raised ones (d the highest degree), since
    /// the derivative of a polynomial of degree d on [0, 1] can reach 2 d^2 times its largest
    /// value (Markov's inequality), so a higher degree can leave its band between samples
    /// spaced for degree 5 (measured on case 4 at
    /// degree 7: with m = 10 stage 1 met the non-holonomic rows at the samples and the 1 kHz
    /// check found 0.35 m/s of slip between them; with this rule's 20, 0.037 m/s after stage 1,
    /// which the later stages remove: the plan passes the check). For B-splines at least two
    /// per control point, for the same reason (measured on case 1 with n = 16 and m = 10:
    /// stages 1-4 met every row at the samples while the 1 kHz check found the base speed 0.47
    /// m/s and the joint rates 1.1 rad/s above their limits between them).
    pub fn samples_per_interval(&self, m: usize) -> usize {
        match &self.parametrisation {
            Parametrisation::Paper(p) => {
                let top = |d: &[usize; DOF]| d.iter().copied().max().unwrap_or(1).pow(2);
                (m * top(&p.degrees)).div_ceil(top(&DEGREES))
            }
            Parametrisation::Flat(f) => m.max(2 * f.control_points),
        }
    }
    /// Samples of the grasp twist rows on [T1, T2] and of the lead-in and hold windows given
    /// the scenario's `m`: as every interval's for the paper; for B-splines two per control
    /// point up to [`FLAT_GRASP_SAMPLES`], and never fewer than `m`.
    pub fn grasp_samples(&self, m: usize) -> usize {
        match &self.parametrisation {
            Parametrisation::Paper(_) => m,
            Parametrisation::Flat(f) => m.max((2 * f.control_points).min(FLAT_GRASP_SAMPLES)),
        }
    }
    /// How far inside the rate limit the rate rows sit at the samples: 0 for the paper; 8% of
    /// the limit for B-splines, whose rates overshoot the samples' between them (measured on
    /// case 1 with 10 control points and 20 samples per interval: all five stages converged at
    /// T = 6.82 s with every rate row met, and the 1 kHz check found a joint rate 0.195 rad/s,
    /// 6.2% of pi rad/s, above the limit).
    pub fn rate_sampling_margin_radps(&self, limit_radps: f64) -> f64 {
        match &self.parametrisation {
            Parametrisation::Paper(_) => 0.0,
            Parametrisation::Flat(_) => 0.08 * limit_radps,
        }
    }
    pub fn num_coefficients(&self) -> usize {
        self.offsets[DOF]
    }
    /// Index of T (total duration).
    pub fn duration(&self) -> usize {
        self.offsets[DOF]
    }
    pub fn t1(&self) -> usize {
        self.offsets[DOF] + 1
    }
    pub fn t2(&self) -> usize {
        self.offsets[DOF] + 2
    }
    pub fn sg(&self) -> usize {
        self.offsets[DOF] + 3
    }
    pub fn len(&self) -> usize {
        self.offsets[DOF] + 4
    }
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Columns of the time variables in the order (T1, T2, T) used by `SampleTime`.
    pub fn time_columns(&self) -> [usize; 3] {
        [self.t1(), self.t2(), self.duration()]
    }
}

/// One of the three intervals the paper samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Interval {
    /// [0, T1]
    Approach,
    /// [T1, T2]: the gripper closes while moving along n_g.
    Grasp,
    /// [T2, T]
    Depart,
}

pub const ALL_INTERVALS: [Interval; 3] = [Interval::Approach, Interval::Grasp, Interval::Depart];

/// A sample time as a fixed linear combination t = w1 T1 + w2 T2 + w3 T + offset of the time
/// variables (the offset places the hold samples a fixed time after T2), moved back for the
/// lead-in's samples by a share of a window whose length depends on S_g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleTime {
    pub weights: [f64; 3],
    /// Seconds added to the combination: 0 for the samples of the three intervals.
    pub offset_s: f64,
    /// The lead-in's samples only (weights (1, 0, 0)): t = T1 - (k / m) x the window's length.
    pub lead: Option<LeadStep>,
}

/// The lead-in's length max(`min_s`, `distance_m` / S_g): the learned model's gripper comes
/// from afar on its straight line, and what the fingers need of that line before T1 is a
/// distance, so a slow grasp needs a longer window than a fast one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeadWindow {
    pub min_s: f64,
    pub distance_m: f64,
}

impl LeadWindow {
    /// No lead-in rows at all (the paper's formulation).
    pub fn is_off(&self) -> bool {
        self.min_s <= 0.0 && self.distance_m <= 0.0
    }

    /// The length (s) at `sg_mps` and its partial in S_g: 0 where the time floor governs, so
    /// that above S_g = distance / min_s the window is the fixed time it was before the
    /// distance existed, partials included.
    pub fn length_s(&self, sg_mps: f64) -> (f64, f64) {
        let by_distance = self.distance_m / sg_mps;
        if by_distance > self.min_s {
            (by_distance, -by_distance / sg_mps)
        } else {
            (self.min_s, 0.0)
        }
    }
}

/// Sample k of m of a lead-in window (k = 1..=m, m at the window's start).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeadStep {
    pub k: f64,
    pub m: f64,
    pub window: LeadWindow,
}

impl SampleTime {
    /// The j-th of m uniform samples (end points included) of an interval.
    pub fn uniform(interval: Interval, j: usize, m: usize) -> Self {
        let s = if m > 1 {
            j as f64 / (m - 1) as f64
        } else {
            0.0
        };
        Self::fraction(interval, s)
    }

    /// The instant at fraction `s` in [0, 1] of an interval.
    pub fn fraction(interval: Interval, s: f64) -> Self {
        let weights = match interval {
            Interval::Approach => [s, 0.0, 0.0],
            Interval::Grasp => [1.0 - s, s, 0.0],
            Interval::Depart => [0.0, 1.0 - s, s],
        };
        Self {
            weights,
            offset_s: 0.0,
            lead: None,
        }
    }

    pub fn at_t2() -> Self {
        Self::after_t2(0.0)
    }

    /// The instant `offset_s` seconds after T2 (the hold period's samples).
    pub fn after_t2(offset_s: f64) -> Self {
        Self {
            weights: [0.0, 1.0, 0.0],
            offset_s,
            lead: None,
        }
    }

    /// Sample `k` of `m` of the lead-in `window` before T1: T1 - (k / m) x its length.
    pub fn lead_in(k: usize, m: usize, window: LeadWindow) -> Self {
        Self {
            weights: [1.0, 0.0, 0.0],
            offset_s: 0.0,
            lead: Some(LeadStep {
                k: k as f64,
                m: m as f64,
                window,
            }),
        }
    }

    pub fn at_end() -> Self {
        Self {
            weights: [0.0, 0.0, 1.0],
            offset_s: 0.0,
            lead: None,
        }
    }

    /// The instant for (T1, T2, T) = `times` and S_g, and its partial in S_g (non-zero only
    /// for a lead-in sample whose window is set by its distance).
    pub fn instant(&self, times: [f64; 3], sg_mps: f64) -> (f64, f64) {
        let t = (0..3).map(|k| self.weights[k] * times[k]).sum::<f64>() + self.offset_s;
        match &self.lead {
            None => (t, 0.0),
            Some(step) => {
                let (length_s, d_length) = step.window.length_s(sg_mps);
                (t - length_s * step.k / step.m, -d_length * step.k / step.m)
            }
        }
    }

    /// Whether the instant depends on S_g (a lead-in whose window has a distance), so that
    /// the rows at it need the S_g column in their structure.
    pub fn moves_with_sg(&self) -> bool {
        self.lead.is_some_and(|step| step.window.distance_m > 0.0)
    }

    pub fn time(&self, timing: &Timing) -> f64 {
        let times = [timing.t1_s, timing.t2_s, timing.duration_s];
        self.instant(times, timing.sg_mps).0
    }
}

/// The scalar decision variables.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Timing {
    pub duration_s: f64,
    pub t1_s: f64,
    pub t2_s: f64,
    pub sg_mps: f64,
}

/// A trajectory: the nine polynomials (in tau = t / T) and the timing. Evaluation here uses
/// only this plain description, which is what the independent check and the output rely on.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PolynomialTrajectory {
    /// The decision blocks per DOF: coefficients[i][k] multiplies tau^k for DOF i (paper).
    pub coefficients: Vec<Vec<f64>>,
    pub timing: Timing,
    /// How `coefficients` are evaluated (absent in files written before the choice existed:
    /// the paper's).
    #[serde(default)]
    pub parametrisation: Parametrisation,
}

impl PolynomialTrajectory {
    pub fn from_decision(layout: &DecisionLayout, x: &[f64]) -> Self {
        let coefficients = (0..DOF)
            .map(|i| x[layout.coefficients(i)].to_vec())
            .collect();
        Self {
            coefficients,
            timing: Timing {
                duration_s: x[layout.duration()],
                t1_s: x[layout.t1()],
                t2_s: x[layout.t2()],
                sg_mps: x[layout.sg()],
            },
            parametrisation: layout.parametrisation(),
        }
    }

    /// The decision vector in `layout`; a polynomial of lower degree than the layout's is
    /// padded with zero coefficients.
    pub fn to_decision(&self, layout: &DecisionLayout) -> Vec<f64> {
        let mut x = vec![0.0; layout.len()];
        for i in 0..DOF {
            pad_into(&mut x[layout.coefficients(i)], &self.coefficients[i]);
        }
        x[layout.duration()] = self.timing.duration_s;
        x[layout.t1()] = self.timing.t1_s;
        x[layout.t2()] = self.timing.t2_s;
        x[layout.sg()] = self.timing.sg_mps;
        x
    }

    /// Positions and velocities at time t (seconds).
    pub fn state(&self, t: f64) -> ([f64; DOF], [f64; DOF]) {
        if let Parametrisation::Flat(f) = &self.parametrisation {
            let layout = DecisionLayout::new(self.parametrisation);
            let x = self.to_decision(&layout);
            let big_t = self.timing.duration_s;
            let s = f.evaluate(&x, &layout.offsets, t / big_t, big_t, [0.0; 3], false);
            return (s.q, s.qd);
        }
        let big_t = self.timing.duration_s;
        let tau = t / big_t;
        let mut q = [0.0; DOF];
        let mut qd = [0.0; DOF];
        for i in 0..DOF {
            let (p, dp, _) = horner(&self.coefficients[i], tau);
            q[i] = p;
            qd[i] = dp / big_t;
        }
        (q, qd)
    }
}

impl PolynomialTrajectory {
    /// Arm joint accelerations (rad/s^2) at time t.
    pub fn arm_acceleration(&self, t_s: f64) -> [f64; 6] {
        let big_t = self.timing.duration_s;
        let tau = t_s / big_t;
        if let Parametrisation::Flat(f) = &self.parametrisation {
            let layout = DecisionLayout::new(self.parametrisation);
            let x = self.to_decision(&layout);
            return f.arm_acceleration(&x, &layout.offsets, tau, big_t);
        }
        std::array::from_fn(|j| {
            let c = &self.coefficients[3 + j];
            let second: f64 = c
                .iter()
                .enumerate()
                .skip(2)
                .map(|(k, ck)| (k * (k - 1)) as f64 * ck * tau.powi(k as i32 - 2))
                .sum();
            second / (big_t * big_t)
        })
    }
}

/// `block` set to the coefficients `c` followed by zeros (`c` no longer than `block`).
fn pad_into(block: &mut [f64], c: &[f64]) {
    block[..c.len()].copy_from_slice(c);
    block[c.len()..].fill(0.0);
}

/// p(tau), p'(tau), p''(tau).
fn horner(c: &[f64], tau: f64) -> (f64, f64, f64) {
    let (mut p, mut dp, mut ddp) = (0.0, 0.0, 0.0);
    for &a in c.iter().rev() {
        ddp = ddp * tau + 2.0 * dp;
        dp = dp * tau + p;
        p = p * tau + a;
    }
    (p, dp, ddp)
}

/// State at one sample time together with its exact derivatives with respect to the decision
/// vector: dq_i/dc_ik = tau^k, dqd_i/dc_ik = k tau^(k-1) / T, plus the time variables through
/// tau = t/T and the 1/T factor of the velocity.
#[derive(Debug, Clone)]
pub struct SampleState {
    pub tau: f64,
    pub q: [f64; DOF],
    pub qd: [f64; DOF],
    /// dq_i / d(T1, T2, T)
    pub dq_dtime: [[f64; 3]; DOF],
    pub dqd_dtime: [[f64; 3]; DOF],
    /// dt / dS_g of the sample's instant: non-zero only on a lead-in window set by its
    /// distance, whose samples have weight 1 on T1, so that d/dS_g = (d/dT1) x dt/dS_g.
    pub dt_dsg: f64,
    duration_s: f64,
    /// B-splines: per DOF the (column, dq/dcolumn, dqd/dcolumn) terms; None for the paper,
    /// whose partials are the powers of tau computed in `accumulate`.
    terms: Option<[Vec<(usize, f64, f64)>; DOF]>,
}

impl SampleState {
    pub fn evaluate(layout: &DecisionLayout, x: &[f64], sample: &SampleTime) -> Self {
        let big_t = x[layout.duration()];
        let times = [x[layout.t1()], x[layout.t2()], big_t];
        let (t, dt_dsg) = sample.instant(times, x[layout.sg()]);
        let tau = t / big_t;
        // d tau / d(T1, T2, T)
        let dtau = [
            sample.weights[0] / big_t,
            sample.weights[1] / big_t,
            sample.weights[2] / big_t - t / (big_t * big_t),
        ];
        if let Parametrisation::Flat(f) = &layout.parametrisation {
            let s = f.evaluate(x, &layout.offsets, tau, big_t, dtau, true);
            return Self {
                tau,
                q: s.q,
                qd: s.qd,
                dq_dtime: s.dq_dtime,
                dqd_dtime: s.dqd_dtime,
                dt_dsg,
                duration_s: big_t,
                terms: Some(s.terms),
            };
        }
        let mut q = [0.0; DOF];
        let mut qd = [0.0; DOF];
        let mut dq_dtime = [[0.0; 3]; DOF];
        let mut dqd_dtime = [[0.0; 3]; DOF];
        for i in 0..DOF {
            let (p, dp, ddp) = horner(&x[layout.coefficients(i)], tau);
            q[i] = p;
            qd[i] = dp / big_t;
            for k in 0..3 {
                dq_dtime[i][k] = dp * dtau[k];
                dqd_dtime[i][k] = ddp * dtau[k] / big_t;
            }
            dqd_dtime[i][2] -= dp / (big_t * big_t);
        }
        Self {
            tau,
            q,
            qd,
            dq_dtime,
            dqd_dtime,
            dt_dsg,
            duration_s: big_t,
            terms: None,
        }
    }

    /// Add d r / d x to `row` (length = decision vector) for a row r with partials
    /// dr/dq and dr/dqd at this sample.
    pub fn accumulate(
        &self,
        layout: &DecisionLayout,
        dr_dq: &[f64; DOF],
        dr_dqd: &[f64; DOF],
        row: &mut [f64],
    ) {
        let time_cols = layout.time_columns();
        if let Some(terms) = &self.terms {
            for i in 0..DOF {
                let (a, b) = (dr_dq[i], dr_dqd[i]);
                if a == 0.0 && b == 0.0 {
                    continue;
                }
                for &(col, dq, dqd) in &terms[i] {
                    row[col] += a * dq + b * dqd;
                }
                for k in 0..3 {
                    row[time_cols[k]] += a * self.dq_dtime[i][k] + b * self.dqd_dtime[i][k];
                }
                self.accumulate_sg_shift(layout, i, a, b, row);
            }
            return;
        }
        for i in 0..DOF {
            let (a, b) = (dr_dq[i], dr_dqd[i]);
            if a == 0.0 && b == 0.0 {
                continue;
            }
            let range = layout.coefficients(i);
            let mut power = 1.0; // tau^k
            let mut power_prev = 0.0; // tau^(k-1), 0 for k = 0
            for (k, col) in range.enumerate() {
                row[col] += a * power + b * k as f64 * power_prev / self.duration_s;
                power_prev = power;
                power *= self.tau;
            }
            for k in 0..3 {
                row[time_cols[k]] += a * self.dq_dtime[i][k] + b * self.dqd_dtime[i][k];
            }
            self.accumulate_sg_shift(layout, i, a, b, row);
        }
    }

    /// The S_g partial through the instant of a lead-in sample set by its distance: the T1
    /// partial (the sample's weight on T1 is 1) times dt / dS_g. Nothing for other samples, so
    /// their rows stay the arithmetic they were.
    fn accumulate_sg_shift(
        &self,
        layout: &DecisionLayout,
        dof: usize,
        a: f64,
        b: f64,
        row: &mut [f64],
    ) {
        if self.dt_dsg != 0.0 {
            row[layout.sg()] +=
                (a * self.dq_dtime[dof][0] + b * self.dqd_dtime[dof][0]) * self.dt_dsg;
        }
    }
}

/// The second and third derivatives in tau of the polynomial with coefficients c.
fn second_and_third_derivative(c: &[f64], tau: f64) -> (f64, f64) {
    let (mut second, mut third) = (0.0, 0.0);
    for (k, ck) in c.iter().enumerate().skip(2) {
        let kf = k as f64;
        second += kf * (kf - 1.0) * ck * tau.powi(k as i32 - 2);
        if k >= 3 {
            third += kf * (kf - 1.0) * (kf - 2.0) * ck * tau.powi(k as i32 - 3);
        }
    }
    (second, third)
}

/// Second time derivatives of the nine DOF at one sample with their exact partials, for the
/// acceleration-limit rows. Separate from [`SampleState`] so that no other row pays for it
/// (and the paper's rows stay literally the code they were).
#[derive(Debug, Clone)]
pub struct SampleAcceleration {
    pub qdd: [f64; DOF],
    /// dqdd_i / d(T1, T2, T)
    pub dqdd_dtime: [[f64; 3]; DOF],
    /// Per DOF the (column, dqdd/dcolumn) terms.
    terms: [Vec<(usize, f64)>; DOF],
}

impl SampleAcceleration {
    /// For the paper qdd_i = (second tau-derivative of p_i) / T^2, whose partial in c_ik is
    /// k (k-1) tau^(k-2) / T^2; for the flat parametrisation [`FlatSpline`]'s second
    /// derivatives (the heading's at tau = 0 is its limit there, the base being at rest).
    pub fn evaluate(layout: &DecisionLayout, x: &[f64], sample: &SampleTime) -> Self {
        debug_assert!(
            sample.lead.is_none(),
            "the acceleration rows have no S_g partial through a lead-in sample's instant"
        );
        let big_t = x[layout.duration()];
        let times = [x[layout.t1()], x[layout.t2()], big_t];
        let (t, _) = sample.instant(times, x[layout.sg()]);
        let tau = t / big_t;
        let dtau = [
            sample.weights[0] / big_t,
            sample.weights[1] / big_t,
            sample.weights[2] / big_t - t / (big_t * big_t),
        ];
        if let Parametrisation::Flat(f) = &layout.parametrisation {
            let a = f.evaluate_acceleration(x, &layout.offsets, tau, big_t, dtau);
            return Self {
                qdd: a.qdd,
                dqdd_dtime: a.dqdd_dtime,
                terms: a.terms,
            };
        }
        let (t2, t3) = (big_t * big_t, big_t * big_t * big_t);
        let mut qdd = [0.0; DOF];
        let mut dqdd_dtime = [[0.0; 3]; DOF];
        let mut terms: [Vec<(usize, f64)>; DOF] = Default::default();
        for i in 0..DOF {
            let range = layout.coefficients(i);
            let (second, third) = second_and_third_derivative(&x[range.clone()], tau);
            qdd[i] = second / t2;
            for k in 0..3 {
                dqdd_dtime[i][k] = third * dtau[k] / t2;
            }
            dqdd_dtime[i][2] -= 2.0 * second / t3;
            terms[i] = range
                .enumerate()
                .skip(2)
                .map(|(k, col)| {
                    let kf = k as f64;
                    (col, kf * (kf - 1.0) * tau.powi(k as i32 - 2) / t2)
                })
                .collect();
        }
        Self {
            qdd,
            dqdd_dtime,
            terms,
        }
    }

    /// Add d r / d x to `row` for a row r with partials dr/dqdd at this sample.
    pub fn accumulate(&self, layout: &DecisionLayout, dr_dqdd: &[f64; DOF], row: &mut [f64]) {
        let time_cols = layout.time_columns();
        for i in 0..DOF {
            let a = dr_dqdd[i];
            if a == 0.0 {
                continue;
            }
            for &(col, d) in &self.terms[i] {
                row[col] += a * d;
            }
            for k in 0..3 {
                row[time_cols[k]] += a * self.dqdd_dtime[i][k];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    pub(crate) fn random_decision(rng: &mut ChaCha8Rng, layout: &DecisionLayout) -> Vec<f64> {
        let mut x: Vec<f64> = (0..layout.len())
            .map(|_| rng.gen_range(-1.0..1.0))
            .collect();
        x[layout.duration()] = rng.gen_range(8.0..20.0);
        x[layout.t1()] = rng.gen_range(2.0..4.0);
        x[layout.t2()] = rng.gen_range(4.5..6.0);
        x
    }

    #[test]
    fn reparametrisation_matches_raw_time_polynomial() {
        // theta(t) = sum c_k (t/T)^k equals sum a_k t^k with a_k = c_k / T^k.
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let layout = DecisionLayout::default();
        let x = random_decision(&mut rng, &layout);
        let traj = PolynomialTrajectory::from_decision(&layout, &x);
        let big_t = traj.timing.duration_s;
        let t = 3.7;
        let (q, qd) = traj.state(t);
        for i in 0..DOF {
            let c = &traj.coefficients[i];
            let raw: f64 = c
                .iter()
                .enumerate()
                .map(|(k, ck)| ck / big_t.powi(k as i32) * t.powi(k as i32))
                .sum();
            let raw_d: f64 = c
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, ck)| k as f64 * ck / big_t.powi(k as i32) * t.powi(k as i32 - 1))
                .sum();
            assert!((q[i] - raw).abs() < 1e-12);
            assert!((qd[i] - raw_d).abs() < 1e-12);
        }
        assert_eq!(traj.to_decision(&layout), x);
    }

    /// Every partial of q and qd at `sample` against central differences, and every column
    /// with a non-zero difference inside the structure the layout declares for the sample.
    fn assert_sample_partials(
        layout: &DecisionLayout,
        x: &[f64],
        sample: &SampleTime,
        label: &str,
    ) {
        let s = SampleState::evaluate(layout, x, sample);
        for dof in 0..DOF {
            for velocity in [false, true] {
                let mut dr_dq = [0.0; DOF];
                let mut dr_dqd = [0.0; DOF];
                if velocity {
                    dr_dqd[dof] = 1.0;
                } else {
                    dr_dq[dof] = 1.0;
                }
                let mut row = vec![0.0; layout.len()];
                s.accumulate(layout, &dr_dq, &dr_dqd, &mut row);
                let of = |x: &[f64]| {
                    let state = SampleState::evaluate(layout, x, sample);
                    if velocity {
                        state.qd[dof]
                    } else {
                        state.q[dof]
                    }
                };
                let what = format!("{label} {sample:?} dof {dof} vel {velocity}");
                assert_row_matches_differences(layout, x, sample, dof, &row, of, &what);
            }
        }
    }

    /// `row` (the partials of `of` w.r.t. x) against central differences of `of`, and every
    /// column with a non-zero difference inside the structure the layout declares for DOF `dof`
    /// at `sample` (its columns or the time columns).
    fn assert_row_matches_differences(
        layout: &DecisionLayout,
        x: &[f64],
        sample: &SampleTime,
        dof: usize,
        row: &[f64],
        of: impl Fn(&[f64]) -> f64,
        what: &str,
    ) {
        let cols = layout.columns(dof, sample);
        for (col, analytic) in row.iter().enumerate() {
            let h = 1e-6;
            let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
            xp[col] += h;
            xm[col] -= h;
            let fd = (of(&xp) - of(&xm)) / (2.0 * h);
            assert!(
                (analytic - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                "{what} col {col}: {analytic} vs {fd}"
            );
            let structural = cols.contains(&col)
                || layout.time_columns().contains(&col)
                || (sample.moves_with_sg() && col == layout.sg());
            assert!(
                structural || fd.abs() < 1e-9,
                "{what} col {col} missing from the structure"
            );
        }
    }

    #[test]
    fn sample_derivatives_match_finite_differences() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let layout = DecisionLayout::default();
        let x = random_decision(&mut rng, &layout);
        for interval in ALL_INTERVALS {
            assert_sample_partials(&layout, &x, &SampleTime::uniform(interval, 3, 7), "paper");
        }
    }

    fn raised_layout() -> DecisionLayout {
        DecisionLayout::new(Parametrisation::Paper(PaperPolynomials {
            degrees: [7, 7, 7, 7, 7, 7, 5, 5, 5],
        }))
    }

    /// Raised degrees: the sample partials, the top coefficients' columns included, match
    /// central differences.
    #[test]
    fn raised_degree_sample_derivatives_match_finite_differences() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        let layout = raised_layout();
        assert_eq!(layout.coefficients(0).len(), 8);
        assert_eq!(layout.coefficients(8).len(), 6);
        let x = random_decision(&mut rng, &layout);
        for interval in ALL_INTERVALS {
            assert_sample_partials(&layout, &x, &SampleTime::uniform(interval, 3, 7), "raised");
        }
    }

    /// A seed built at the shipped degrees, carried into raised degrees, is the same trajectory
    /// to the last bit (zero top coefficients), with the same timing; at the shipped degrees
    /// the carry is the identity.
    #[test]
    fn raised_degrees_carry_a_seed_exactly() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        let paper = DecisionLayout::default();
        let x = random_decision(&mut rng, &paper);
        assert_eq!(paper.from_paper(&x), x);
        let raised = raised_layout();
        let y = raised.from_paper(&x);
        assert_eq!(y.len(), raised.len());
        let a = PolynomialTrajectory::from_decision(&paper, &x);
        let b = PolynomialTrajectory::from_decision(&raised, &y);
        assert_eq!(a.timing, b.timing);
        for k in 0..=200 {
            let t = a.timing.duration_s * k as f64 / 200.0;
            assert_eq!(a.state(t), b.state(t), "t = {t}");
        }
    }

    /// Files written before the degrees were a choice say `{"kind": "paper"}` and load with
    /// the shipped degrees; raised degrees survive a round trip.
    #[test]
    fn paper_parametrisation_files_load_with_and_without_degrees() {
        let old: Parametrisation = serde_json::from_str(r#"{"kind": "paper"}"#).unwrap();
        assert_eq!(old, Parametrisation::default());
        let raised = raised_layout().parametrisation();
        let text = serde_json::to_string(&raised).unwrap();
        assert_eq!(
            serde_json::from_str::<Parametrisation>(&text).unwrap(),
            raised
        );
    }

    pub(crate) fn flat_layout(n: usize) -> DecisionLayout {
        DecisionLayout::new(Parametrisation::Flat(FlatSpline {
            control_points: n,
            start_xy_m: [0.0, 0.0],
            start_yaw_rad: std::f64::consts::FRAC_PI_6,
        }))
    }

    /// A flat decision vector whose base drives ~8 m forwards with a bend, arm near a working
    /// pose, timing as in `random_decision`.
    pub(crate) fn random_flat_decision(rng: &mut ChaCha8Rng, layout: &DecisionLayout) -> Vec<f64> {
        let mut x = random_decision(rng, layout);
        let n = layout.coefficients(3).len();
        let xb = layout.coefficients(0).start;
        x[xb] = rng.gen_range(0.3..1.0);
        x[xb + 1] = rng.gen_range(1.2..2.0);
        for i in 4..n {
            let s = i as f64 / (n - 1) as f64;
            x[xb + 2 + i - 4] = 8.0 * s + rng.gen_range(-0.2..0.2);
            x[layout.coefficients(1).start + i - 4] =
                3.0 * (std::f64::consts::PI * s).sin() + rng.gen_range(-0.2..0.2);
        }
        x
    }

    #[test]
    fn flat_sample_derivatives_match_finite_differences() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for n in [8, 15] {
            let layout = flat_layout(n);
            let x = random_flat_decision(&mut rng, &layout);
            let samples = ALL_INTERVALS
                .iter()
                .flat_map(|&iv| [1, 4, 6].map(|j| SampleTime::uniform(iv, j, 7)))
                .chain([SampleTime::at_t2(), SampleTime::at_end()]);
            for sample in samples {
                assert_sample_partials(&layout, &x, &sample, &format!("flat n {n}"));
            }
        }
    }

    #[test]
    fn flat_base_has_no_lateral_velocity_on_a_dense_grid() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let layout = flat_layout(12);
        let x = random_flat_decision(&mut rng, &layout);
        let traj = PolynomialTrajectory::from_decision(&layout, &x);
        let big_t = traj.timing.duration_s;
        let steps = (big_t * 1000.0).ceil() as usize;
        let mut worst = 0.0f64;
        let mut fastest = 0.0f64;
        for k in 0..=steps {
            let (q, qd) = traj.state(big_t * k as f64 / steps as f64);
            let (s, c) = q[2].sin_cos();
            worst = worst.max((qd[0] * s - qd[1] * c).abs());
            fastest = fastest.max(qd[0].hypot(qd[1]));
        }
        assert!(fastest > 0.3, "the base moves ({fastest} m/s)");
        assert!(worst <= 1e-9, "lateral velocity {worst:e} m/s");
    }

    #[test]
    fn flat_base_starts_at_rest_along_the_start_heading() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let layout = flat_layout(10);
        let x = random_flat_decision(&mut rng, &layout);
        let traj = PolynomialTrajectory::from_decision(&layout, &x);
        let phi0 = std::f64::consts::FRAC_PI_6;
        let (q, qd) = traj.state(0.0);
        assert_eq!(q[2], phi0);
        assert_eq!([q[0], q[1], qd[0], qd[1], qd[2]], [0.0; 5]);
        // phi(t) -> phi0 as O(t^2) and the yaw rate -> 0 as t -> 0.
        let mut previous = f64::INFINITY;
        for e in 1..=6 {
            let t = 10f64.powi(-e);
            let (q, qd) = traj.state(t);
            let err = (q[2] - phi0).abs();
            assert!(err <= 1e3 * t * t + 1e-15, "t {t}: heading error {err:e}");
            assert!(err <= previous, "t {t}: heading error grows");
            assert!(qd[2].abs() <= 1e3 * t, "t {t}: yaw rate {}", qd[2]);
            assert!(qd[0].hypot(qd[1]) > 0.0);
            previous = err;
        }
    }

    #[test]
    fn flat_fit_of_a_paper_seed_keeps_timing_and_follows_the_path() {
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        let paper = DecisionLayout::default();
        let mut xp = random_decision(&mut rng, &paper);
        // At rest at the start, small higher coefficients: a path a spline of 20 points follows.
        for dof in 0..DOF {
            let r = paper.coefficients(dof);
            xp[r.start + 1] = 0.0;
        }
        xp[paper.coefficients(0).start] = 0.0;
        xp[paper.coefficients(1).start] = 0.0;
        let layout = flat_layout(20);
        let xf = layout.from_paper(&xp);
        let (tp, tf) = (
            PolynomialTrajectory::from_decision(&paper, &xp),
            PolynomialTrajectory::from_decision(&layout, &xf),
        );
        assert_eq!(tp.timing, tf.timing);
        for k in 0..=50 {
            let t = tp.timing.duration_s * k as f64 / 50.0;
            let (a, b) = (tp.state(t).0, tf.state(t).0);
            for dof in 3..DOF {
                assert!(
                    (a[dof] - b[dof]).abs() < 1e-2,
                    "dof {dof} at {t}: {} vs {}",
                    a[dof],
                    b[dof]
                );
            }
        }
        let (q0, qd0) = tf.state(0.0);
        assert_eq!(qd0, [0.0; DOF]);
        for dof in 3..DOF {
            assert_eq!(q0[dof], xp[paper.coefficients(dof).start]);
        }
    }

    /// Every partial of qdd at `sample` against central differences, the structure declared
    /// for the sample covering it, and qdd itself against a central difference in time of qd.
    fn assert_acceleration_partials(
        layout: &DecisionLayout,
        x: &[f64],
        sample: &SampleTime,
        label: &str,
    ) {
        let a = SampleAcceleration::evaluate(layout, x, sample);
        let traj = PolynomialTrajectory::from_decision(layout, x);
        let t = sample.time(&traj.timing);
        let h_t = 1e-5;
        // Second-order one-sided at t = 0 (nothing before the start), central elsewhere.
        let rate = |t: f64| traj.state(t).1;
        let (qd_0, qd_1, qd_2, qd_m) = (rate(t), rate(t + h_t), rate(t + 2.0 * h_t), rate(t - h_t));
        for dof in 0..DOF {
            let in_time = if t <= 0.0 {
                (-3.0 * qd_0[dof] + 4.0 * qd_1[dof] - qd_2[dof]) / (2.0 * h_t)
            } else {
                (qd_1[dof] - qd_m[dof]) / (2.0 * h_t)
            };
            assert!(
                (a.qdd[dof] - in_time).abs() < 1e-5 * (1.0 + in_time.abs()),
                "{label} {sample:?} dof {dof}: qdd {} vs d qd/dt {in_time}",
                a.qdd[dof]
            );
            let mut dr = [0.0; DOF];
            dr[dof] = 1.0;
            let mut row = vec![0.0; layout.len()];
            a.accumulate(layout, &dr, &mut row);
            let of = |x: &[f64]| SampleAcceleration::evaluate(layout, x, sample).qdd[dof];
            let what = format!("{label} {sample:?} qdd dof {dof}");
            assert_row_matches_differences(layout, x, sample, dof, &row, of, &what);
        }
    }

    #[test]
    fn acceleration_derivatives_match_finite_differences() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let paper = DecisionLayout::default();
        let x = random_decision(&mut rng, &paper);
        let samples: Vec<SampleTime> = ALL_INTERVALS
            .iter()
            .flat_map(|&iv| [1, 4, 6].map(|j| SampleTime::uniform(iv, j, 7)))
            .chain([SampleTime::after_t2(0.07), SampleTime::at_end()])
            .chain([SampleTime::fraction(Interval::Approach, 0.0)])
            .collect();
        for sample in &samples {
            assert_acceleration_partials(&paper, &x, sample, "paper");
        }
        for n in [8, 15] {
            let layout = flat_layout(n);
            let x = random_flat_decision(&mut rng, &layout);
            for sample in &samples {
                assert_acceleration_partials(&layout, &x, sample, &format!("flat n {n}"));
            }
        }
    }

    /// A lead-in sample sits k / m of max(min_s, distance / S_g) before T1: at slow S_g its
    /// window covers the distance, at fast S_g it is the time floor with no S_g partial; its
    /// state's partials, the S_g column included, match central differences on both sides.
    #[test]
    fn lead_in_samples_cover_the_distance_at_slow_grasps() {
        let window = LeadWindow {
            min_s: 0.5,
            distance_m: 0.04,
        };
        let sample = SampleTime::lead_in(2, 4, window);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for layout in [DecisionLayout::default(), flat_layout(10)] {
            let mut x = match layout.parametrisation {
                Parametrisation::Paper(_) => random_decision(&mut rng, &layout),
                Parametrisation::Flat(_) => random_flat_decision(&mut rng, &layout),
            };
            for (sg, back_s) in [(0.02, 1.0), (0.05, 0.4), (0.1, 0.25), (0.4, 0.25)] {
                x[layout.sg()] = sg;
                let traj = PolynomialTrajectory::from_decision(&layout, &x);
                let t = sample.time(&traj.timing);
                assert!(
                    (traj.timing.t1_s - t - back_s).abs() < 1e-12,
                    "S_g {sg}: {t}"
                );
                let s = SampleState::evaluate(&layout, &x, &sample);
                let expected = if sg < 0.08 { back_s / sg } else { 0.0 };
                assert!((s.dt_dsg - expected).abs() < 1e-9, "S_g {sg}: {}", s.dt_dsg);
                assert_eq!(s.q, traj.state(t).0);
                assert_sample_partials(&layout, &x, &sample, &format!("lead-in at S_g {sg}"));
            }
        }
        assert!(!SampleTime::lead_in(
            1,
            4,
            LeadWindow {
                distance_m: 0.0,
                ..window
            }
        )
        .moves_with_sg());
    }

    #[test]
    fn hold_samples_sit_a_fixed_time_after_t2() {
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let layout = flat_layout(10);
        let x = random_flat_decision(&mut rng, &layout);
        let traj = PolynomialTrajectory::from_decision(&layout, &x);
        let sample = SampleTime::after_t2(0.15);
        assert_eq!(sample.time(&traj.timing), traj.timing.t2_s + 0.15);
        let s = SampleState::evaluate(&layout, &x, &sample);
        assert_eq!(s.q, traj.state(traj.timing.t2_s + 0.15).0);
        assert_sample_partials(&layout, &x, &sample, "hold");
    }
}
