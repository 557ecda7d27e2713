//! A primal-dual interior-point method with dense linear algebra, for programs with few
//! variables and many inequality rows (the planner's: 52-130 variables, 500-1400 rows).
//!
//! Why not Ipopt alone: Ipopt hands its KKT system, of the size of variables plus twice the
//! rows, to MUMPS, which spends 95% of a solve there (13-59 ms per iteration on the paper
//! parametrisation's 492-801 rows, plan README "Planning time"). With a quasi-Newton Hessian
//! every row's slack can be eliminated first: what is left is one positive definite system of
//! the size of the variables, `B + Sigma_x + J^T Sigma_s J`, formed in O(rows x non-zeros per
//! row^2) and factored by Cholesky, so no inertia correction is ever needed.
//!
//! The method follows Ipopt's (Wächter and Biegler 2006) where it can: slacks for the rows,
//! a log barrier on every finite bound, the primal-dual bound multipliers, the
//! fraction-to-the-boundary rule, the monotone barrier update, gradient-based scaling,
//! Ipopt's scaled optimality error with its "acceptable" second test, and its filter line
//! search with second-order corrections. It departs where dense quasi-Newton makes it
//! simpler: a damped BFGS matrix of the Lagrangian's Hessian (Powell's damping keeps it
//! positive definite) instead of L-BFGS, and no feasibility restoration: a line search that
//! cannot progress ends the solve, whose caller has a fallback. Instead, the rows violated at
//! the start point get elastic variables (an l1 penalty, as in Ipopt's restoration problem),
//! which take the violation so that the slacks need not cross their bands in one step: the
//! grasp rows stage 3 adds are violated by 0.3 where their band is 0.02 wide, and without the
//! elastic variables every step there was 1e-4 to 1e-2 of the Newton step.

use std::time::Instant;

use nalgebra::{DMatrix, DVector};

use super::{
    finish, Bounds, InfeasibleStallWatch, NlpProblem, NlpSolution, NlpSolver, SolveStatus,
    SolverSettings, StallWatch,
};

#[derive(Debug, Clone, Copy, Default)]
pub struct DenseIpmSolver;

/// Bounds at or beyond this magnitude are absent (Ipopt's convention).
const INFINITE_BOUND: f64 = 1e19;
/// Largest gradient entry of the objective or a row at the start point after scaling
/// (Ipopt's `nlp_scaling_max_gradient`).
const MAX_GRADIENT: f64 = 100.0;
/// Initial barrier parameter (Ipopt's `mu_init`).
const MU_INIT: f64 = 0.1;
/// Monotone barrier update: mu <- max(tol / 10, min(KAPPA_MU mu, mu^THETA_MU)) once the
/// barrier problem is solved to KAPPA_EPSILON mu (Ipopt's defaults).
const KAPPA_MU: f64 = 0.2;
const THETA_MU: f64 = 1.5;
const KAPPA_EPSILON: f64 = 10.0;
/// Least fraction-to-the-boundary parameter (Ipopt's `tau_min`).
const TAU_MIN: f64 = 0.99;
/// Push of the start point into its bounds, absolute and as a fraction of the interval
/// (Ipopt's `bound_push`, `bound_frac`).
const BOUND_PUSH: f64 = 1e-2;
const BOUND_FRAC: f64 = 1e-2;
/// Scale of the optimality error's dual parts (Ipopt's `s_max`).
const S_MAX: f64 = 100.0;
/// Ipopt's acceptable test: this scaled error for this many consecutive iterations.
const ACCEPTABLE_TOL: f64 = 1e-6;
const ACCEPTABLE_ITERATIONS: usize = 15;
/// The smallest step tried.
const MIN_STEP: f64 = 1e-12;
/// Second-order corrections per rejected step, and the violation decrease each must make
/// (Ipopt's `max_soc`, `kappa_soc`).
const MAX_SOC: usize = 4;
const SOC_PROGRESS: f64 = 0.99;
/// Regularisation of the equality rows' Schur complement.
const EQUALITY_REGULARISATION: f64 = 1e-10;
/// Objective weight of the elastic variables (scaled units): an exact penalty once it exceeds
/// the rows' multipliers, as in Ipopt's restoration phase.
const ELASTIC_PENALTY: f64 = 1000.0;
/// A solve whose feasible iterates stall (`SolverSettings::stall`) while mu is above this
/// moves to the next barrier problem instead of ending: the barrier's optimum is then far from
/// the NLP's (paper case 2's stage 5 stalled at mu = 0.1 and T = 33.29 s, the NLP's optimum
/// 27.57 s, which SLSQP's polish then took 0.9 s to reach; now the solve gets there itself).
const STALL_MU: f64 = 1e-3;
/// Bound multipliers are kept within this factor of mu / distance (Ipopt's `kappa_Sigma`).
const KAPPA_SIGMA: f64 = 1e10;

impl NlpSolver for DenseIpmSolver {
    fn name(&self) -> &'static str {
        "dense_ipm"
    }

    fn solve(
        &self,
        problem: &dyn NlpProblem,
        x0: &[f64],
        settings: &SolverSettings,
    ) -> NlpSolution {
        let started = Instant::now();
        if let Some(why) = unsupported_bounds(problem) {
            return finish(
                problem,
                x0.to_vec(),
                SolveStatus::Failed(why),
                0,
                settings,
                started,
                self.name(),
            );
        }
        let mut ipm = Ipm::new(problem, x0, settings);
        let (x, status, iterations) = ipm.run(started);
        finish(
            problem,
            x,
            status,
            iterations,
            settings,
            started,
            self.name(),
        )
    }
}

/// Why the method cannot take the problem's variable bounds, if it cannot: a barrier needs
/// an interior, so a variable fixed by equal bounds (or with crossed ones) is refused rather
/// than divided by zero.
fn unsupported_bounds(problem: &dyn NlpProblem) -> Option<String> {
    let n = problem.num_variables();
    let (mut lower, mut upper) = (vec![0.0; n], vec![0.0; n]);
    problem.variable_bounds(&mut lower, &mut upper);
    let j = (0..n).find(|&j| lower[j].partial_cmp(&upper[j]) != Some(std::cmp::Ordering::Less))?;
    Some(format!(
        "dense_ipm: variable {j} has bounds [{}, {}] with no interior",
        lower[j], upper[j]
    ))
}

/// The Jacobian's structure by rows, with each entry's place in the problem's value order.
struct SparseRows {
    start: Vec<usize>,
    column: Vec<usize>,
    slot: Vec<usize>,
}

impl SparseRows {
    fn new(m: usize, structure: &[(usize, usize)]) -> Self {
        let mut order: Vec<usize> = (0..structure.len()).collect();
        order.sort_by_key(|&k| structure[k]);
        let mut start = vec![0; m + 1];
        for &(r, _) in structure {
            start[r + 1] += 1;
        }
        for r in 0..m {
            start[r + 1] += start[r];
        }
        Self {
            start,
            column: order.iter().map(|&k| structure[k].1).collect(),
            slot: order,
        }
    }

    fn row(&self, r: usize) -> std::ops::Range<usize> {
        self.start[r]..self.start[r + 1]
    }
}

/// One side of a box: its finite bounds, if any.
#[derive(Clone, Copy)]
struct Side {
    lower: Option<f64>,
    upper: Option<f64>,
}

impl Side {
    fn new(lower: f64, upper: f64) -> Self {
        Self {
            lower: (lower > -INFINITE_BOUND).then_some(lower),
            upper: (upper < INFINITE_BOUND).then_some(upper),
        }
    }

    /// `v` moved into the box by Ipopt's push rule.
    fn pushed(self, v: f64) -> f64 {
        match (self.lower, self.upper) {
            (Some(l), Some(u)) => {
                let pl = (BOUND_PUSH * l.abs().max(1.0)).min(BOUND_FRAC * (u - l));
                let pu = (BOUND_PUSH * u.abs().max(1.0)).min(BOUND_FRAC * (u - l));
                if l + pl <= u - pu {
                    v.clamp(l + pl, u - pu)
                } else {
                    0.5 * (l + u)
                }
            }
            (Some(l), None) => v.max(l + BOUND_PUSH * l.abs().max(1.0)),
            (None, Some(u)) => v.min(u - BOUND_PUSH * u.abs().max(1.0)),
            (None, None) => v,
        }
    }

    /// Barrier term -mu (ln(v - l) + ln(u - v)).
    fn barrier(self, v: f64, mu: f64) -> f64 {
        let mut b = 0.0;
        if let Some(l) = self.lower {
            b -= mu * (v - l).ln();
        }
        if let Some(u) = self.upper {
            b -= mu * (u - v).ln();
        }
        b
    }

    /// Derivative of [`Side::barrier`].
    fn barrier_gradient(self, v: f64, mu: f64) -> f64 {
        let mut d = 0.0;
        if let Some(l) = self.lower {
            d -= mu / (v - l);
        }
        if let Some(u) = self.upper {
            d += mu / (u - v);
        }
        d
    }

    /// Largest step in (0, 1] along `dv` that keeps `v` a fraction `tau` of its distance from
    /// each bound.
    fn max_step(self, v: f64, dv: f64, tau: f64) -> f64 {
        let mut a = 1.0f64;
        if let Some(l) = self.lower {
            if dv < 0.0 {
                a = a.min(-tau * (v - l) / dv);
            }
        }
        if let Some(u) = self.upper {
            if dv > 0.0 {
                a = a.min(tau * (u - v) / dv);
            }
        }
        a
    }
}

/// Multipliers of one box's lower and upper bounds (zero where a bound is absent).
#[derive(Clone, Copy, Default)]
struct BoundDuals {
    lower: f64,
    upper: f64,
}

impl BoundDuals {
    fn initial(side: Side) -> Self {
        Self {
            lower: if side.lower.is_some() { 1.0 } else { 0.0 },
            upper: if side.upper.is_some() { 1.0 } else { 0.0 },
        }
    }

    /// The primal-dual diagonal z_l / (v - l) + z_u / (u - v).
    fn sigma(self, side: Side, v: f64) -> f64 {
        let mut s = 0.0;
        if let Some(l) = side.lower {
            s += self.lower / (v - l);
        }
        if let Some(u) = side.upper {
            s += self.upper / (u - v);
        }
        s
    }

    /// Newton steps of the multipliers for a primal step `dv`.
    fn step(self, side: Side, v: f64, dv: f64, mu: f64) -> Self {
        let mut d = Self::default();
        if let Some(l) = side.lower {
            let gap = v - l;
            d.lower = mu / gap - self.lower - self.lower / gap * dv;
        }
        if let Some(u) = side.upper {
            let gap = u - v;
            d.upper = mu / gap - self.upper + self.upper / gap * dv;
        }
        d
    }

    fn max_step(self, d: Self, tau: f64) -> f64 {
        let mut a = 1.0f64;
        if d.lower < 0.0 {
            a = a.min(-tau * self.lower / d.lower);
        }
        if d.upper < 0.0 {
            a = a.min(-tau * self.upper / d.upper);
        }
        a
    }

    /// `self + alpha d`, then kept within [mu / (KAPPA_SIGMA gap), KAPPA_SIGMA mu / gap].
    fn advanced(self, d: Self, alpha: f64, side: Side, v: f64, mu: f64) -> Self {
        let keep = |z: f64, gap: f64| z.clamp(mu / (KAPPA_SIGMA * gap), KAPPA_SIGMA * mu / gap);
        let mut out = Self::default();
        if let Some(l) = side.lower {
            out.lower = keep(self.lower + alpha * d.lower, v - l);
        }
        if let Some(u) = side.upper {
            out.upper = keep(self.upper + alpha * d.upper, u - v);
        }
        out
    }

    /// Largest deviation of the complementarity products from `mu`.
    fn complementarity(self, side: Side, v: f64, mu: f64) -> f64 {
        let mut c = 0.0f64;
        if let Some(l) = side.lower {
            c = c.max(((v - l) * self.lower - mu).abs());
        }
        if let Some(u) = side.upper {
            c = c.max(((u - v) * self.upper - mu).abs());
        }
        c
    }

    fn l1(self) -> f64 {
        self.lower + self.upper
    }

    /// Their contribution to the gradient of the Lagrangian: -z_l + z_u.
    fn net(self) -> f64 {
        self.upper - self.lower
    }
}

/// The program in scaled units, with its structure by rows.
struct Scaled<'a> {
    problem: &'a dyn NlpProblem,
    n: usize,
    m: usize,
    objective_scale: f64,
    row_scale: Vec<f64>,
    x_side: Vec<Side>,
    /// Scaled row bounds; equality rows have their value in `equality`.
    row_side: Vec<Side>,
    equality: Vec<Option<f64>>,
    rows: SparseRows,
    bounds: Bounds,
    values: Vec<f64>,
}

/// Derivatives at a point, scaled.
struct Derivatives {
    gradient: DVector<f64>,
    /// Jacobian values in [`SparseRows`] order.
    jacobian: Vec<f64>,
}

impl<'a> Scaled<'a> {
    fn new(problem: &'a dyn NlpProblem, x0: &[f64]) -> Self {
        let (n, m) = (problem.num_variables(), problem.num_constraints());
        let bounds = Bounds::of(problem);
        let rows = SparseRows::new(m, &problem.jacobian_structure());
        let mut values = vec![0.0; rows.slot.len()];
        problem.jacobian_values(x0, &mut values);
        let mut gradient = vec![0.0; n];
        problem.objective_gradient(x0, &mut gradient);
        let scale_of = |largest: f64| {
            if largest.is_finite() && largest > MAX_GRADIENT {
                MAX_GRADIENT / largest
            } else {
                1.0
            }
        };
        let objective_scale = scale_of(gradient.iter().fold(0.0, |a, g| a.max(g.abs())));
        let row_scale: Vec<f64> = (0..m)
            .map(|r| {
                scale_of(
                    rows.row(r)
                        .fold(0.0, |a, k| a.max(values[rows.slot[k]].abs())),
                )
            })
            .collect();
        let x_side = (0..n)
            .map(|j| Side::new(bounds.x_lower[j], bounds.x_upper[j]))
            .collect();
        let mut row_side = Vec::with_capacity(m);
        let mut equality = Vec::with_capacity(m);
        for r in 0..m {
            let (l, u, d) = (bounds.g_lower[r], bounds.g_upper[r], row_scale[r]);
            if l == u {
                equality.push(Some(l * d));
                row_side.push(Side::new(f64::NEG_INFINITY, f64::INFINITY));
            } else {
                equality.push(None);
                row_side.push(Side::new(
                    if l > -INFINITE_BOUND { l * d } else { l },
                    if u < INFINITE_BOUND { u * d } else { u },
                ));
            }
        }
        Self {
            problem,
            n,
            m,
            objective_scale,
            row_scale,
            x_side,
            row_side,
            equality,
            rows,
            bounds,
            values,
        }
    }

    /// Scaled objective and rows at `x`; `None` if any is not finite.
    fn values_at(&self, x: &[f64]) -> Option<(f64, Vec<f64>)> {
        let f = self.problem.objective(x) * self.objective_scale;
        let mut g = vec![0.0; self.m];
        self.problem.constraints(x, &mut g);
        for (v, d) in g.iter_mut().zip(&self.row_scale) {
            *v *= d;
        }
        (f.is_finite() && g.iter().all(|v| v.is_finite())).then_some((f, g))
    }

    fn derivatives_at(&mut self, x: &[f64]) -> Option<Derivatives> {
        let mut values = std::mem::take(&mut self.values);
        self.problem.jacobian_values(x, &mut values);
        let mut jacobian = vec![0.0; values.len()];
        for r in 0..self.m {
            let d = self.row_scale[r];
            for k in self.rows.row(r) {
                jacobian[k] = values[self.rows.slot[k]] * d;
            }
        }
        self.values = values;
        let mut gradient = vec![0.0; self.n];
        self.problem.objective_gradient(x, &mut gradient);
        let gradient = DVector::from_vec(gradient) * self.objective_scale;
        (gradient.iter().all(|v| v.is_finite()) && jacobian.iter().all(|v| v.is_finite()))
            .then_some(Derivatives { gradient, jacobian })
    }

    /// J^T w.
    fn transpose_times(&self, jacobian: &[f64], w: &[f64]) -> DVector<f64> {
        let mut out = DVector::zeros(self.n);
        for (r, &wr) in w.iter().enumerate() {
            if wr != 0.0 {
                for k in self.rows.row(r) {
                    out[self.rows.column[k]] += jacobian[k] * wr;
                }
            }
        }
        out
    }

    /// J_r . v for one row.
    fn row_times(&self, jacobian: &[f64], r: usize, v: &DVector<f64>) -> f64 {
        self.rows
            .row(r)
            .map(|k| jacobian[k] * v[self.rows.column[k]])
            .sum()
    }

    /// The measured (unscaled) violation of `x` with scaled rows `g`.
    fn violation(&self, x: &[f64], g: &[f64]) -> f64 {
        let unscaled: Vec<f64> = g.iter().zip(&self.row_scale).map(|(v, d)| v / d).collect();
        self.bounds.violation(x, &unscaled)
    }
}

/// The primal-dual iterate.
#[derive(Clone)]
struct Iterate {
    x: DVector<f64>,
    /// Row slacks (an equality row's holds its value).
    s: Vec<f64>,
    /// Row multipliers.
    y: Vec<f64>,
    z: Vec<BoundDuals>,
    v: Vec<BoundDuals>,
    /// Elastic variables of the rows violated at the start (zero elsewhere) and their
    /// multipliers.
    e: Vec<f64>,
    w: Vec<f64>,
    f: f64,
    g: Vec<f64>,
}

struct Ipm<'a> {
    scaled: Scaled<'a>,
    settings: &'a SolverSettings,
    x0: Vec<f64>,
    /// Per row: +1 if it has an elastic variable for a violation above its upper bound, -1
    /// below its lower, 0 none (set at the start point).
    elastic: Vec<f64>,
}

/// The Newton direction of one iteration.
struct Direction {
    dx: DVector<f64>,
    ds: Vec<f64>,
    dy: Vec<f64>,
    dz: Vec<BoundDuals>,
    dv: Vec<BoundDuals>,
    de: Vec<f64>,
    dw: Vec<f64>,
}

impl<'a> Ipm<'a> {
    fn new(problem: &'a dyn NlpProblem, x0: &[f64], settings: &'a SolverSettings) -> Self {
        Self {
            scaled: Scaled::new(problem, x0),
            settings,
            x0: x0.to_vec(),
            elastic: Vec::new(),
        }
    }

    fn is_equality(&self, r: usize) -> bool {
        self.scaled.equality[r].is_some()
    }

    /// Row residuals c = g - s - sign e.
    fn residual(&self, it: &Iterate) -> Vec<f64> {
        (0..self.scaled.m)
            .map(|r| it.g[r] - it.s[r] - self.elastic[r] * it.e[r])
            .collect()
    }

    /// The filter's violation: the l1 norm of the row residuals.
    fn theta(&self, it: &Iterate) -> f64 {
        self.residual(it).iter().map(|c| c.abs()).sum()
    }

    fn barrier_objective(&self, it: &Iterate, mu: f64) -> f64 {
        let sc = &self.scaled;
        let (x, s) = (&it.x, &it.s);
        let mut phi = it.f;
        for r in 0..sc.m {
            if self.elastic[r] != 0.0 {
                phi += ELASTIC_PENALTY * it.e[r] - mu * it.e[r].ln();
            }
        }
        for (j, side) in sc.x_side.iter().enumerate() {
            phi += side.barrier(x[j], mu);
        }
        for (r, side) in sc.row_side.iter().enumerate() {
            if !self.is_equality(r) {
                phi += side.barrier(s[r], mu);
            }
        }
        phi
    }

    fn start(&mut self) -> Option<Iterate> {
        let sc = &self.scaled;
        let x = DVector::from_iterator(
            sc.n,
            self.x0
                .iter()
                .zip(&sc.x_side)
                .map(|(v, side)| side.pushed(*v)),
        );
        let (f, g) = sc.values_at(x.as_slice())?;
        let s = (0..sc.m)
            .map(|r| match sc.equality[r] {
                Some(value) => value,
                None => sc.row_side[r].pushed(g[r]),
            })
            .collect::<Vec<f64>>();
        // Rows violated at the start get an elastic variable that absorbs the violation, so
        // that the slacks need not cross their bands in one step.
        let tolerance = 0.5 * self.settings.constraint_tolerance;
        let mut elastic = vec![0.0; sc.m];
        let mut e = vec![0.0; sc.m];
        for r in 0..sc.m {
            if self.is_equality(r) {
                continue;
            }
            let side = sc.row_side[r];
            let d = sc.row_scale[r];
            if side.upper.is_some_and(|u| g[r] > u + tolerance * d) {
                elastic[r] = 1.0;
            } else if side.lower.is_some_and(|l| g[r] < l - tolerance * d) {
                elastic[r] = -1.0;
            }
            e[r] = elastic[r] * (g[r] - s[r]);
        }
        let w = elastic.iter().map(|&sign| sign.abs()).collect();
        self.elastic = elastic;
        let sc = &self.scaled;
        Some(Iterate {
            e,
            w,
            z: sc
                .x_side
                .iter()
                .map(|&side| BoundDuals::initial(side))
                .collect(),
            v: sc
                .row_side
                .iter()
                .enumerate()
                .map(|(r, &side)| {
                    if self.is_equality(r) {
                        BoundDuals::default()
                    } else {
                        BoundDuals::initial(side)
                    }
                })
                .collect(),
            x,
            s,
            y: vec![0.0; sc.m],
            f,
            g,
        })
    }

    /// Ipopt's scaled optimality error of the barrier problem at `mu` (0: the NLP's), from the
    /// gradient of the Lagrangian grad f + J^T y at the iterate.
    fn optimality_error(&self, it: &Iterate, grad_lagrangian: &DVector<f64>, mu: f64) -> f64 {
        let sc = &self.scaled;
        let mut dual = grad_lagrangian.clone();
        let mut complementarity = 0.0f64;
        let mut multipliers = 0.0;
        for j in 0..sc.n {
            dual[j] += it.z[j].net();
            complementarity =
                complementarity.max(it.z[j].complementarity(sc.x_side[j], it.x[j], mu));
            multipliers += it.z[j].l1();
        }
        let mut dual_inf = dual.amax();
        let mut primal_inf = 0.0f64;
        for r in 0..sc.m {
            primal_inf = primal_inf.max((it.g[r] - it.s[r] - self.elastic[r] * it.e[r]).abs());
            multipliers += it.y[r].abs();
            if self.elastic[r] != 0.0 {
                dual_inf =
                    dual_inf.max((ELASTIC_PENALTY - self.elastic[r] * it.y[r] - it.w[r]).abs());
                complementarity = complementarity.max((it.e[r] * it.w[r] - mu).abs());
                multipliers += it.w[r];
            }
            if !self.is_equality(r) {
                dual_inf = dual_inf.max((-it.y[r] + it.v[r].net()).abs());
                complementarity =
                    complementarity.max(it.v[r].complementarity(sc.row_side[r], it.s[r], mu));
                multipliers += it.v[r].l1();
            }
        }
        let s_d = (multipliers / (sc.n + sc.m).max(1) as f64).max(S_MAX) / S_MAX;
        (dual_inf / s_d).max(primal_inf).max(complementarity / s_d)
    }

    /// The reduced Newton system at `it` (with the gradient of its Lagrangian) and the
    /// quasi-Newton matrix `b`; `None` if it could not be factored even with a
    /// regularisation.
    fn reduced_system(
        &self,
        it: &Iterate,
        d: &Derivatives,
        grad_lagrangian: &DVector<f64>,
        b: &DMatrix<f64>,
        mu: f64,
    ) -> Option<ReducedSystem> {
        let sc = &self.scaled;
        let (n, m) = (sc.n, sc.m);
        // B's lower triangle (its rank-one updates leave it symmetric only to rounding) on
        // both sides; the rows' terms are accumulated into the upper one below.
        let mut h = b.clone();
        h.fill_upper_triangle_with_lower_triangle();
        let mut rhs = -grad_lagrangian;
        let mut sigma_x = vec![0.0; n];
        for j in 0..n {
            sigma_x[j] = it.z[j].sigma(sc.x_side[j], it.x[j]);
            h[(j, j)] += sigma_x[j];
            rhs[j] -= sc.x_side[j].barrier_gradient(it.x[j], mu);
        }
        let mut sigma_s = vec![0.0; m];
        let mut r_s = vec![0.0; m];
        let mut sigma_e = vec![0.0; m];
        let mut r_e = vec![0.0; m];
        let mut sigma_row = vec![0.0; m];
        let mut offset = vec![0.0; m];
        let mut equalities = Vec::new();
        for r in 0..m {
            if self.is_equality(r) {
                equalities.push(r);
                continue;
            }
            let side = sc.row_side[r];
            sigma_s[r] = it.v[r].sigma(side, it.s[r]);
            r_s[r] = -it.y[r] + side.barrier_gradient(it.s[r], mu);
            // dy = sigma_row (J dx + c) + offset, after eliminating the slack and the
            // elastic variable: their diagonals combine harmonically.
            let sign = self.elastic[r];
            if sign != 0.0 {
                sigma_e[r] = it.w[r] / it.e[r];
                r_e[r] = ELASTIC_PENALTY - sign * it.y[r] - mu / it.e[r];
                sigma_row[r] = 1.0 / (1.0 / sigma_s[r] + 1.0 / sigma_e[r]);
                offset[r] = sigma_row[r] * (r_s[r] / sigma_s[r] + sign * r_e[r] / sigma_e[r]);
            } else {
                sigma_row[r] = sigma_s[r];
                offset[r] = r_s[r];
            }
            let range = sc.rows.row(r);
            for k in range.clone() {
                rhs[sc.rows.column[k]] -= d.jacobian[k] * offset[r];
            }
            let sr = sigma_row[r];
            if sr == 0.0 {
                continue;
            }
            // sigma J_r J_r^T into the upper triangle, column by column (contiguous in the
            // column-major storage; a row's columns are sorted, so entries k <= a are those
            // with column ck <= ca).
            let columns = &sc.rows.column[range.clone()];
            let values = &d.jacobian[range];
            let storage = h.as_mut_slice();
            for (p, (&ca, &ja)) in columns.iter().zip(values).enumerate() {
                let va = sr * ja;
                let column = &mut storage[ca * n..ca * n + n];
                for (&ck, &jk) in columns[..=p].iter().zip(&values[..=p]) {
                    column[ck] += va * jk;
                }
            }
        }
        h.fill_lower_triangle_with_upper_triangle();
        let cholesky = regularised_cholesky(h)?;
        let equality = if equalities.is_empty() {
            None
        } else {
            // [H J_E^T; J_E -delta I] [dx; dy_E] = [rhs; -c_E] through the Schur complement.
            let k = equalities.len();
            let mut je = DMatrix::zeros(n, k);
            for (e, &r) in equalities.iter().enumerate() {
                for idx in sc.rows.row(r) {
                    je[(sc.rows.column[idx], e)] += d.jacobian[idx];
                }
            }
            let h_inv_je = cholesky.solve(&je);
            let mut schur = je.tr_mul(&h_inv_je);
            for e in 0..k {
                schur[(e, e)] += EQUALITY_REGULARISATION;
            }
            let schur = regularised_cholesky(schur)?;
            Some(EqualityBlock {
                rows: equalities,
                je,
                h_inv_je,
                schur,
            })
        };
        Some(ReducedSystem {
            cholesky,
            equality,
            sigma_s,
            r_s,
            sigma_e,
            r_e,
            sigma_row,
            offset,
            rhs,
        })
    }

    /// The direction of `system` for row residuals `c` (the iterate's, or a second-order
    /// correction's).
    fn direction(
        &self,
        it: &Iterate,
        d: &Derivatives,
        system: &ReducedSystem,
        c: &[f64],
        mu: f64,
    ) -> Direction {
        let sc = &self.scaled;
        let (n, m) = (sc.n, sc.m);
        let mut rhs = system.rhs.clone();
        for r in 0..m {
            let w = system.sigma_row[r] * c[r];
            if w != 0.0 && !self.is_equality(r) {
                for k in sc.rows.row(r) {
                    rhs[sc.rows.column[k]] -= d.jacobian[k] * w;
                }
            }
        }
        let mut dx = system.cholesky.solve(&rhs);
        let mut dy = vec![0.0; m];
        if let Some(eq) = &system.equality {
            let mut rhs_e = eq.je.tr_mul(&dx);
            for (e, &r) in eq.rows.iter().enumerate() {
                rhs_e[e] += c[r];
            }
            let dy_e = eq.schur.solve(&rhs_e);
            dx -= &eq.h_inv_je * &dy_e;
            for (e, &r) in eq.rows.iter().enumerate() {
                dy[r] = dy_e[e];
            }
        }
        let mut ds = vec![0.0; m];
        let mut de = vec![0.0; m];
        let mut dw = vec![0.0; m];
        for r in 0..m {
            if self.is_equality(r) {
                continue;
            }
            let linear = sc.row_times(&d.jacobian, r, &dx) + c[r];
            dy[r] = system.sigma_row[r] * linear + system.offset[r];
            let sign = self.elastic[r];
            if sign == 0.0 {
                ds[r] = linear;
            } else {
                ds[r] = (dy[r] - system.r_s[r]) / system.sigma_s[r];
                de[r] = (sign * dy[r] - system.r_e[r]) / system.sigma_e[r];
                dw[r] = mu / it.e[r] - it.w[r] - system.sigma_e[r] * de[r];
            }
        }
        let dz = (0..n)
            .map(|j| it.z[j].step(sc.x_side[j], it.x[j], dx[j], mu))
            .collect();
        let dv = (0..m)
            .map(|r| {
                if self.is_equality(r) {
                    BoundDuals::default()
                } else {
                    it.v[r].step(sc.row_side[r], it.s[r], ds[r], mu)
                }
            })
            .collect();
        Direction {
            dx,
            ds,
            dy,
            dz,
            dv,
            de,
            dw,
        }
    }

    /// Runs the method from the start point; (point, status, iterations).
    fn run(&mut self, started: Instant) -> (Vec<f64>, SolveStatus, usize) {
        let settings = self.settings;
        let Some(mut it) = self.start() else {
            return (
                self.x0.clone(),
                SolveStatus::Failed("dense_ipm: not finite at the start point".into()),
                0,
            );
        };
        let n = self.scaled.n;
        let tol = settings.objective_tolerance;
        let feasible_tol = 0.5 * settings.constraint_tolerance;
        let mut stall = settings
            .stall
            .map(|rule| StallWatch::new(rule, settings.constraint_tolerance));
        let mut infeasible_stall = settings.infeasible_stall.map(InfeasibleStallWatch::new);
        let mut best: Option<(f64, Vec<f64>)> = None;
        let mut mu = MU_INIT;
        let theta0 = self.theta(&it);
        let mut filter = Filter::new(theta0);
        let mut b = DMatrix::<f64>::identity(n, n);
        let mut b_scaled = false;
        let mut previous: Option<(DVector<f64>, DVector<f64>)> = None;
        let mut acceptable_run = 0;
        let mut iteration = 0;
        loop {
            let Some(d) = self.scaled.derivatives_at(it.x.as_slice()) else {
                return self.ending(
                    &it,
                    best,
                    SolveStatus::Failed("dense_ipm: derivatives not finite".into()),
                    iteration,
                );
            };
            // Damped BFGS update with the gradient of the Lagrangian at the new multipliers.
            let grad_lagrangian = self.scaled.transpose_times(&d.jacobian, &it.y) + &d.gradient;
            if let Some((x_old, grad_old_at_new_y)) = previous.take() {
                let step = &it.x - x_old;
                let change = &grad_lagrangian - grad_old_at_new_y;
                update_bfgs(&mut b, &step, &change, &mut b_scaled);
            }
            let violation = self.scaled.violation(it.x.as_slice(), &it.g);
            let objective = it.f / self.scaled.objective_scale;
            if violation <= settings.constraint_tolerance
                && best.as_ref().is_none_or(|(o, _)| objective < *o)
            {
                best = Some((objective, it.x.as_slice().to_vec()));
            }
            tracing::trace!(
                iteration,
                objective,
                violation,
                mu,
                theta = self.theta(&it),
                elastic = it.e.iter().sum::<f64>(),
                "dense_ipm iterate"
            );
            let error = self.optimality_error(&it, &grad_lagrangian, 0.0);
            if violation <= feasible_tol && error <= tol {
                return self.ending(&it, None, SolveStatus::Converged, iteration);
            }
            acceptable_run = if violation <= feasible_tol && error <= ACCEPTABLE_TOL {
                acceptable_run + 1
            } else {
                0
            };
            if acceptable_run >= ACCEPTABLE_ITERATIONS {
                return self.ending(&it, None, SolveStatus::Converged, iteration);
            }
            if infeasible_stall
                .as_mut()
                .is_some_and(|w| w.stalled(iteration, violation))
            {
                return self.ending(&it, best, SolveStatus::NoFeasibleProgress, iteration);
            }
            if stall
                .as_mut()
                .is_some_and(|w| w.stalled(iteration, objective, violation))
            {
                if mu > STALL_MU {
                    // Stalled on a barrier problem whose optimum lies far from the NLP's: on to
                    // the next barrier problem, with a fresh watch.
                    mu = (tol / 10.0).max((KAPPA_MU * mu).min(mu.powf(THETA_MU)));
                    filter = Filter::new(theta0);
                    stall = settings
                        .stall
                        .map(|rule| StallWatch::new(rule, settings.constraint_tolerance));
                } else {
                    return self.ending(&it, best, SolveStatus::Stalled, iteration);
                }
            }
            if iteration >= settings.max_iterations {
                return self.ending(&it, best, SolveStatus::IterationLimit, iteration);
            }
            if started.elapsed().as_secs_f64() >= settings.max_time_s {
                return self.ending(&it, best, SolveStatus::TimeLimit, iteration);
            }
            // Monotone barrier update, possibly several times at once; each new barrier
            // problem starts with an empty filter.
            while mu > tol / 10.0
                && self.optimality_error(&it, &grad_lagrangian, mu) <= KAPPA_EPSILON * mu
            {
                mu = (tol / 10.0).max((KAPPA_MU * mu).min(mu.powf(THETA_MU)));
                filter = Filter::new(theta0);
            }
            let mut next = None;
            for fresh in [false, true] {
                if fresh {
                    // The step failed with the accumulated B: try once from the identity.
                    if !b_scaled {
                        break;
                    }
                    b = DMatrix::identity(n, n);
                    b_scaled = false;
                    filter = Filter::new(theta0);
                }
                let Some(system) = self.reduced_system(&it, &d, &grad_lagrangian, &b, mu) else {
                    continue;
                };
                next = self.line_search(&it, &d, &system, mu, &mut filter);
                if next.is_some() {
                    break;
                }
            }
            let Some(next) = next else {
                return self.ending(
                    &it,
                    best,
                    SolveStatus::Failed("dense_ipm: no acceptable step".into()),
                    iteration,
                );
            };
            let grad_old_at_new_y = self.scaled.transpose_times(&d.jacobian, &next.y) + &d.gradient;
            previous = Some((it.x.clone(), grad_old_at_new_y));
            it = next;
            iteration += 1;
        }
    }

    /// The trial iterate `it + alpha_primal dir` (duals by `alpha_dual`), with its values;
    /// `None` if they are not finite.
    fn trial(
        &self,
        it: &Iterate,
        dir: &Direction,
        alpha_primal: f64,
        alpha_dual: f64,
        mu: f64,
    ) -> Option<Iterate> {
        let sc = &self.scaled;
        let x = &it.x + alpha_primal * &dir.dx;
        let s: Vec<f64> = (0..sc.m)
            .map(|r| {
                if self.is_equality(r) {
                    it.s[r]
                } else {
                    it.s[r] + alpha_primal * dir.ds[r]
                }
            })
            .collect();
        let (f, g) = sc.values_at(x.as_slice())?;
        let e = (0..sc.m)
            .map(|r| it.e[r] + alpha_primal * dir.de[r])
            .collect();
        let w = (0..sc.m)
            .map(|r| {
                if self.elastic[r] == 0.0 {
                    0.0
                } else {
                    let gap = it.e[r] + alpha_primal * dir.de[r];
                    (it.w[r] + alpha_dual * dir.dw[r])
                        .clamp(mu / (KAPPA_SIGMA * gap), KAPPA_SIGMA * mu / gap)
                }
            })
            .collect();
        let z = (0..sc.n)
            .map(|j| it.z[j].advanced(dir.dz[j], alpha_dual, sc.x_side[j], x[j], mu))
            .collect();
        let v = (0..sc.m)
            .map(|r| {
                if self.is_equality(r) {
                    BoundDuals::default()
                } else {
                    it.v[r].advanced(dir.dv[r], alpha_dual, sc.row_side[r], s[r], mu)
                }
            })
            .collect();
        let y =
            it.y.iter()
                .zip(&dir.dy)
                .map(|(y, dy)| y + alpha_primal * dy)
                .collect();
        Some(Iterate {
            x,
            s,
            y,
            z,
            v,
            e,
            w,
            f,
            g,
        })
    }

    /// Largest primal and dual steps by the fraction-to-the-boundary rule.
    fn max_steps(&self, it: &Iterate, dir: &Direction, tau: f64) -> (f64, f64) {
        let sc = &self.scaled;
        let mut alpha_primal = 1.0f64;
        let mut alpha_dual = 1.0f64;
        for j in 0..sc.n {
            alpha_primal = alpha_primal.min(sc.x_side[j].max_step(it.x[j], dir.dx[j], tau));
            alpha_dual = alpha_dual.min(it.z[j].max_step(dir.dz[j], tau));
        }
        for r in 0..sc.m {
            if !self.is_equality(r) {
                alpha_primal = alpha_primal.min(sc.row_side[r].max_step(it.s[r], dir.ds[r], tau));
                alpha_dual = alpha_dual.min(it.v[r].max_step(dir.dv[r], tau));
            }
            if self.elastic[r] != 0.0 {
                if dir.de[r] < 0.0 {
                    alpha_primal = alpha_primal.min(-tau * it.e[r] / dir.de[r]);
                }
                if dir.dw[r] < 0.0 {
                    alpha_dual = alpha_dual.min(-tau * it.w[r] / dir.dw[r]);
                }
            }
        }
        (alpha_primal, alpha_dual)
    }

    /// Ipopt's filter line search with second-order corrections, by backtracking from the
    /// fraction-to-the-boundary step; `None` when no step down to the least is acceptable.
    fn line_search(
        &self,
        it: &Iterate,
        d: &Derivatives,
        system: &ReducedSystem,
        mu: f64,
        filter: &mut Filter,
    ) -> Option<Iterate> {
        let sc = &self.scaled;
        let tau = TAU_MIN.max(1.0 - mu);
        let c = self.residual(it);
        let dir = self.direction(it, d, system, &c, mu);
        let (alpha_max, alpha_dual) = self.max_steps(it, &dir, tau);
        let theta = self.theta(it);
        let phi = self.barrier_objective(it, mu);
        let mut slope = 0.0;
        for j in 0..sc.n {
            slope += (d.gradient[j] + sc.x_side[j].barrier_gradient(it.x[j], mu)) * dir.dx[j];
        }
        for r in 0..sc.m {
            if !self.is_equality(r) {
                slope += sc.row_side[r].barrier_gradient(it.s[r], mu) * dir.ds[r];
            }
            if self.elastic[r] != 0.0 {
                slope += (ELASTIC_PENALTY - mu / it.e[r]) * dir.de[r];
            }
        }
        let alpha_min = filter.least_step(theta, slope);
        let mut alpha = alpha_max;
        let mut first = true;
        while alpha >= alpha_min {
            if let Some(trial) = self.trial(it, &dir, alpha, alpha_dual, mu) {
                let phi_trial = self.barrier_objective(&trial, mu);
                match filter.judge(theta, phi, slope, alpha, self.theta(&trial), phi_trial) {
                    Some(kind) => {
                        filter.accept(kind, theta, phi);
                        tracing::trace!(alpha, alpha_max, alpha_dual, "dense_ipm step");
                        return Some(trial);
                    }
                    None if first && self.theta(&trial) >= theta => {
                        if let Some(corrected) = self.second_order_correction(
                            it, d, system, &c, &trial, alpha, mu, tau, filter, theta, phi, slope,
                        ) {
                            return Some(corrected);
                        }
                    }
                    None => {}
                }
            }
            first = false;
            alpha *= 0.5;
        }
        None
    }

    /// Ipopt's second-order corrections after a rejected first trial: up to `MAX_SOC` solves
    /// with the residual of the trial point, each accepted by the filter or abandoned once
    /// the violation stops falling.
    #[allow(clippy::too_many_arguments)]
    fn second_order_correction(
        &self,
        it: &Iterate,
        d: &Derivatives,
        system: &ReducedSystem,
        c: &[f64],
        first_trial: &Iterate,
        alpha: f64,
        mu: f64,
        tau: f64,
        filter: &mut Filter,
        theta: f64,
        phi: f64,
        slope: f64,
    ) -> Option<Iterate> {
        // The correction keeps the iterate's slacks and asks the linearisation to remove the
        // trial point's residual as well: c_soc = alpha c + c(trial) with the trial's x and
        // the iterate's s.
        let mut c_soc: Vec<f64> = c.to_vec();
        let mut alpha_soc = alpha;
        let mut trial_theta = self.theta(first_trial);
        let mut trial_c = self.residual(first_trial);
        for _ in 0..MAX_SOC {
            for (c, t) in c_soc.iter_mut().zip(&trial_c) {
                *c = alpha_soc * *c + t;
            }
            let dir = self.direction(it, d, system, &c_soc, mu);
            let (a, a_dual) = self.max_steps(it, &dir, tau);
            let trial = self.trial(it, &dir, a, a_dual, mu)?;
            let phi_trial = self.barrier_objective(&trial, mu);
            if let Some(kind) =
                filter.judge(theta, phi, slope, alpha, self.theta(&trial), phi_trial)
            {
                filter.accept(kind, theta, phi);
                tracing::trace!(alpha = a, "dense_ipm corrected step");
                return Some(trial);
            }
            if self.theta(&trial) > SOC_PROGRESS * trial_theta {
                return None;
            }
            trial_theta = self.theta(&trial);
            trial_c = self.residual(&trial);
            alpha_soc = a;
        }
        None
    }

    /// The point a solve returns: the iterate when converged, else its best feasible one.
    fn ending(
        &self,
        it: &Iterate,
        best: Option<(f64, Vec<f64>)>,
        status: SolveStatus,
        iterations: usize,
    ) -> (Vec<f64>, SolveStatus, usize) {
        let x = match best {
            Some((_, x)) if status != SolveStatus::Converged => x,
            _ => it.x.as_slice().to_vec(),
        };
        (x, status, iterations)
    }
}

/// The factored reduced system of one iteration and what its directions need.
struct ReducedSystem {
    cholesky: nalgebra::Cholesky<f64, nalgebra::Dyn>,
    equality: Option<EqualityBlock>,
    sigma_s: Vec<f64>,
    r_s: Vec<f64>,
    sigma_e: Vec<f64>,
    r_e: Vec<f64>,
    /// dy = sigma_row (J dx + c) + offset on every inequality row.
    sigma_row: Vec<f64>,
    offset: Vec<f64>,
    /// The right-hand side without the row residuals' part.
    rhs: DVector<f64>,
}

/// The equality rows' Schur complement.
struct EqualityBlock {
    rows: Vec<usize>,
    je: DMatrix<f64>,
    h_inv_je: DMatrix<f64>,
    schur: nalgebra::Cholesky<f64, nalgebra::Dyn>,
}

/// Cholesky of a symmetric matrix that should be positive definite, with a growing multiple
/// of the identity added when rounding makes it fail.
fn regularised_cholesky(h: DMatrix<f64>) -> Option<nalgebra::Cholesky<f64, nalgebra::Dyn>> {
    let scale = (0..h.nrows()).fold(1.0f64, |a, i| a.max(h[(i, i)].abs()));
    let mut delta = 0.0;
    for _ in 0..6 {
        let mut k = h.clone();
        for i in 0..k.nrows() {
            k[(i, i)] += delta;
        }
        if let Some(c) = nalgebra::Cholesky::new(k) {
            return Some(c);
        }
        delta = if delta == 0.0 {
            1e-12 * scale
        } else {
            100.0 * delta
        };
    }
    None
}

/// What a filter acceptance was: an objective step (Armijo, the filter unchanged) or a
/// violation step (the filter grows).
#[derive(Clone, Copy)]
enum StepKind {
    Objective,
    Violation,
}

/// Ipopt's filter of (violation, barrier objective) pairs for one barrier problem.
struct Filter {
    entries: Vec<(f64, f64)>,
    theta_max: f64,
    theta_min: f64,
}

impl Filter {
    const GAMMA_THETA: f64 = 1e-5;
    const GAMMA_PHI: f64 = 1e-8;
    const DELTA: f64 = 1.0;
    const S_THETA: f64 = 1.1;
    const S_PHI: f64 = 2.3;
    const ETA_PHI: f64 = 1e-8;
    const GAMMA_ALPHA: f64 = 0.05;

    fn new(theta0: f64) -> Self {
        Self {
            entries: Vec::new(),
            theta_max: 1e4 * theta0.max(1.0),
            theta_min: 1e-4 * theta0.max(1.0),
        }
    }

    fn switching(theta: f64, slope: f64, alpha: f64) -> bool {
        slope < 0.0 && alpha * (-slope).powf(Self::S_PHI) > Self::DELTA * theta.powf(Self::S_THETA)
    }

    /// Ipopt's least step before restoration.
    fn least_step(&self, theta: f64, slope: f64) -> f64 {
        let mut a = Self::GAMMA_THETA;
        if slope < 0.0 {
            a = a.min(Self::GAMMA_PHI * theta / -slope);
            if theta <= self.theta_min {
                a = a.min(Self::DELTA * theta.powf(Self::S_THETA) / (-slope).powf(Self::S_PHI));
            }
        }
        (Self::GAMMA_ALPHA * a).max(MIN_STEP)
    }

    /// Whether the trial is acceptable, and as what.
    fn judge(
        &self,
        theta: f64,
        phi: f64,
        slope: f64,
        alpha: f64,
        theta_trial: f64,
        phi_trial: f64,
    ) -> Option<StepKind> {
        if !phi_trial.is_finite() || theta_trial > self.theta_max {
            return None;
        }
        if self
            .entries
            .iter()
            .any(|&(t, p)| theta_trial >= t && phi_trial >= p)
        {
            return None;
        }
        if theta <= self.theta_min && Self::switching(theta, slope, alpha) {
            return (phi_trial <= phi + Self::ETA_PHI * alpha * slope)
                .then_some(StepKind::Objective);
        }
        (theta_trial <= (1.0 - Self::GAMMA_THETA) * theta
            || phi_trial <= phi - Self::GAMMA_PHI * theta)
            .then_some(StepKind::Violation)
    }

    fn accept(&mut self, kind: StepKind, theta: f64, phi: f64) {
        if let StepKind::Violation = kind {
            let entry = (
                (1.0 - Self::GAMMA_THETA) * theta,
                phi - Self::GAMMA_PHI * theta,
            );
            self.entries
                .retain(|&(t, p)| !(t >= entry.0 && p >= entry.1));
            self.entries.push(entry);
        }
    }
}

/// Powell-damped BFGS update of `b` with the step and the change of the Lagrangian's
/// gradient; before the first update `b` is scaled to y^T y / s^T y (Nocedal and Wright 6.20).
fn update_bfgs(
    b: &mut DMatrix<f64>,
    step: &DVector<f64>,
    change: &DVector<f64>,
    scaled: &mut bool,
) {
    let ss = step.dot(step);
    if ss <= 0.0 || !ss.is_finite() {
        return;
    }
    let sy = step.dot(change);
    if !*scaled && sy > 0.0 {
        let gamma = change.dot(change) / sy;
        if gamma.is_finite() && gamma > 0.0 {
            *b *= gamma;
            *scaled = true;
        }
    }
    let bs = &*b * step;
    let sbs = step.dot(&bs);
    if sbs <= 0.0 || !sbs.is_finite() {
        return;
    }
    let theta = if sy >= 0.2 * sbs {
        1.0
    } else {
        0.8 * sbs / (sbs - sy)
    };
    let r = theta * change + (1.0 - theta) * &bs;
    let sr = step.dot(&r);
    if sr <= 0.0 || !sr.is_finite() {
        return;
    }
    b.ger(-1.0 / sbs, &bs, &bs, 1.0);
    b.ger(1.0 / sr, &r, &r, 1.0);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// min x + y inside a regular polygon of `sides` facets at distance 1 from the origin, one
    /// row per facet: many inequality rows and few variables, as the planner's programs.
    struct Polygon {
        sides: usize,
    }

    impl Polygon {
        fn normal(&self, k: usize) -> (f64, f64) {
            let angle = 2.0 * std::f64::consts::PI * k as f64 / self.sides as f64;
            (angle.cos(), angle.sin())
        }
    }

    impl NlpProblem for Polygon {
        fn num_variables(&self) -> usize {
            2
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(-10.0);
            u.fill(10.0);
        }
        fn objective(&self, x: &[f64]) -> f64 {
            x[0] + x[1]
        }
        fn objective_gradient(&self, _x: &[f64], g: &mut [f64]) {
            g.fill(1.0);
        }
        fn num_constraints(&self) -> usize {
            self.sides
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(f64::NEG_INFINITY);
            u.fill(1.0);
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            for (k, v) in g.iter_mut().enumerate() {
                let (a, b) = self.normal(k);
                *v = a * x[0] + b * x[1];
            }
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            (0..self.sides).flat_map(|k| [(k, 0), (k, 1)]).collect()
        }
        fn jacobian_values(&self, _x: &[f64], v: &mut [f64]) {
            for k in 0..self.sides {
                let (a, b) = self.normal(k);
                v[2 * k] = a;
                v[2 * k + 1] = b;
            }
        }
    }

    /// From a start that violates half of the 400 rows by up to 6, the elastic rows take the
    /// violation and the solve ends at the known vertex, (-1/sqrt 2, -1/sqrt 2), where the
    /// facet of normal 225 degrees touches.
    #[test]
    fn many_rows_from_far_outside_reach_the_known_optimum() {
        let polygon = Polygon { sides: 400 };
        let sol = DenseIpmSolver.solve(&polygon, &[5.0, 5.0], &SolverSettings::default());
        assert!(sol.converged(), "{:?}", sol.status);
        let corner = -std::f64::consts::FRAC_1_SQRT_2;
        assert!((sol.x[0] - corner).abs() < 1e-5, "{:?}", sol.x);
        assert!((sol.x[1] - corner).abs() < 1e-5, "{:?}", sol.x);
        assert!(sol.max_violation <= 1e-6, "{}", sol.max_violation);
        assert!(sol.iterations < 100, "{}", sol.iterations);
    }

    /// A variable fixed by equal bounds has no interior for the barrier: refused with a
    /// status that names it, never a division by zero.
    #[test]
    fn a_variable_without_interior_is_refused_by_name() {
        struct Fixed;
        impl NlpProblem for Fixed {
            fn num_variables(&self) -> usize {
                2
            }
            fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
                l.copy_from_slice(&[-1.0, 0.5]);
                u.copy_from_slice(&[1.0, 0.5]);
            }
            fn objective(&self, x: &[f64]) -> f64 {
                x[0] * x[0] + x[1]
            }
            fn objective_gradient(&self, x: &[f64], g: &mut [f64]) {
                g.copy_from_slice(&[2.0 * x[0], 1.0]);
            }
            fn num_constraints(&self) -> usize {
                0
            }
            fn constraint_bounds(&self, _l: &mut [f64], _u: &mut [f64]) {}
            fn constraints(&self, _x: &[f64], _g: &mut [f64]) {}
            fn jacobian_structure(&self) -> Vec<(usize, usize)> {
                Vec::new()
            }
            fn jacobian_values(&self, _x: &[f64], _v: &mut [f64]) {}
        }
        let sol = DenseIpmSolver.solve(&Fixed, &[0.3, 0.5], &SolverSettings::default());
        match &sol.status {
            SolveStatus::Failed(why) => assert!(why.contains("variable 1"), "{why}"),
            other => panic!("{other:?}"),
        }
        assert!(!sol.converged());
    }

    /// The reduced system's direction solves the full primal-dual Newton system it stands
    /// for: on a row with a slack and an elastic variable, the linearised row, the slack's and
    /// the elastic variable's stationarity hold to rounding.
    #[test]
    fn the_eliminated_direction_satisfies_the_full_newton_equations() {
        let polygon = Polygon { sides: 12 };
        let settings = SolverSettings::default();
        let mut ipm = Ipm::new(&polygon, &[2.0, 0.5], &settings);
        let it = ipm.start().unwrap();
        assert!(ipm.elastic.iter().any(|&e| e != 0.0));
        let mut scaled = Scaled::new(&polygon, &[2.0, 0.5]);
        let d = scaled.derivatives_at(it.x.as_slice()).unwrap();
        let b = DMatrix::identity(2, 2) * 3.0;
        let mu = 0.05;
        let grad_lagrangian = scaled.transpose_times(&d.jacobian, &it.y) + &d.gradient;
        let system = ipm
            .reduced_system(&it, &d, &grad_lagrangian, &b, mu)
            .unwrap();
        let c = ipm.residual(&it);
        let dir = ipm.direction(&it, &d, &system, &c, mu);
        // (B + Sigma_x) dx + J^T dy = -(grad f + J^T y) - barrier gradient.
        let mut lhs = &b * &dir.dx + scaled.transpose_times(&d.jacobian, &dir.dy);
        let mut rhs = -(scaled.transpose_times(&d.jacobian, &it.y) + &d.gradient);
        for j in 0..2 {
            let side = scaled.x_side[j];
            lhs[j] += it.z[j].sigma(side, it.x[j]) * dir.dx[j];
            rhs[j] -= side.barrier_gradient(it.x[j], mu);
        }
        assert!((lhs - rhs).amax() < 1e-9);
        for r in 0..polygon.sides {
            let side = scaled.row_side[r];
            let sign = ipm.elastic[r];
            // J dx - ds - sign de = -c.
            let linear = scaled.row_times(&d.jacobian, r, &dir.dx) - dir.ds[r] - sign * dir.de[r];
            assert!(
                (linear + c[r]).abs() < 1e-9,
                "row {r}: {linear} vs {}",
                -c[r]
            );
            // Sigma_s ds - dy = y - barrier gradient of s.
            let slack = it.v[r].sigma(side, it.s[r]) * dir.ds[r] - dir.dy[r];
            let expected = it.y[r] - side.barrier_gradient(it.s[r], mu);
            assert!((slack - expected).abs() < 1e-9, "row {r}");
            if sign != 0.0 {
                // Sigma_e de - sign dy = -(rho - sign y - mu / e).
                let elastic = it.w[r] / it.e[r] * dir.de[r] - sign * dir.dy[r];
                let expected = -(ELASTIC_PENALTY - sign * it.y[r] - mu / it.e[r]);
                assert!(
                    (elastic - expected).abs() < 1e-6 * expected.abs().max(1.0),
                    "row {r}"
                );
            }
        }
    }
}
