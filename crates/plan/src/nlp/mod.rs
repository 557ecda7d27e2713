//! Nonlinear programs and the solvers behind one trait. A program states its variables with
//! bounds, an objective with gradient, and constraint rows `lower <= g(x) <= upper` with a sparse
//! Jacobian (structure once, values per call). Backends translate that to their own interface;
//! every result is re-checked here so a status never claims more than the numbers show.

mod dense_ipm;
mod focus;
mod ipopt_backend;
mod slsqp_backend;

pub use dense_ipm::DenseIpmSolver;
pub use ipopt_backend::{IpoptSolver, IPOPT_OPTION_FILE_VARIABLE};
pub use slsqp_backend::SlsqpSolver;

use serde::{Deserialize, Serialize};

/// A smooth NLP: minimise f(x) s.t. x_l <= x <= x_u, g_l <= g(x) <= g_u.
/// Rows with g_l == g_u are equalities.
pub trait NlpProblem: Sync {
    fn num_variables(&self) -> usize;
    fn variable_bounds(&self, lower: &mut [f64], upper: &mut [f64]);
    fn objective(&self, x: &[f64]) -> f64;
    fn objective_gradient(&self, x: &[f64], gradient: &mut [f64]);
    fn num_constraints(&self) -> usize;
    fn constraint_bounds(&self, lower: &mut [f64], upper: &mut [f64]);
    fn constraints(&self, x: &[f64], values: &mut [f64]);
    /// (row, column) of every structurally non-zero Jacobian entry, in the order
    /// `jacobian_values` fills them.
    fn jacobian_structure(&self) -> Vec<(usize, usize)>;
    fn jacobian_values(&self, x: &[f64], values: &mut [f64]);
    /// Ranges of columns ordered along the trajectory (the B-spline control points of one
    /// DOF), along which a row's dependence moves as the timing changes; a backend may narrow
    /// the structure to a neighbourhood of each row's current columns in them (`focus`).
    /// Empty (the default): the full structure always.
    fn column_blocks(&self) -> Vec<std::ops::Range<usize>> {
        Vec::new()
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct SolverSettings {
    pub max_iterations: usize,
    /// Largest bound or row violation accepted as feasible.
    pub constraint_tolerance: f64,
    /// Relative objective tolerance (Ipopt `tol` and the dense method's scaled optimality
    /// error, SLSQP `ftol_rel`).
    pub objective_tolerance: f64,
    pub max_time_s: f64,
    /// Interior-point backends (Ipopt, the dense method): end the solve as
    /// [`SolveStatus::Stalled`], at its best feasible iterate, once its feasible iterates have
    /// not lowered the objective for this many iterations (`None`: run to the iteration
    /// limit). The dense method moves to its next barrier problem instead while its barrier
    /// parameter is large (`dense_ipm`).
    pub stall: Option<StallRule>,
    /// Interior-point backends (Ipopt, the dense method): end the solve as
    /// [`SolveStatus::NoFeasibleProgress`] once its iterates, away from the feasible region,
    /// have stopped approaching it (`None`: run on).
    #[serde(default)]
    pub infeasible_stall: Option<InfeasibleStallRule>,
    /// SLSQP only: the function evaluations it may use (`None`: 3 x `max_iterations`, as it
    /// needs several per iteration).
    #[serde(default)]
    pub max_evaluations: Option<usize>,
    /// Ipopt only: how it solves the augmented system of its L-BFGS Hessian.
    #[serde(default)]
    pub low_rank_solve: LowRankSolve,
}

/// How Ipopt solves its augmented (KKT) system when the Hessian is the L-BFGS approximation
/// sigma I + V M V^T (Ipopt's `limited_memory_aug_solver`).
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum LowRankSolve {
    /// Factor the system with sigma I and apply the low-rank part by the Sherman-Morrison
    /// formula: two back-solves per stored pair per iteration (Ipopt's default).
    #[default]
    ShermanMorrison,
    /// Factor one system extended by the low-rank part's columns: no extra back-solves, a
    /// slightly larger factor.
    Extended,
}

impl LowRankSolve {
    /// The value of Ipopt's `limited_memory_aug_solver`.
    pub fn ipopt_value(self) -> &'static str {
        match self {
            Self::ShermanMorrison => "sherman-morrison",
            Self::Extended => "extended",
        }
    }
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            max_iterations: 1000,
            constraint_tolerance: 1e-6,
            objective_tolerance: 1e-8,
            max_time_s: 30.0,
            stall: None,
            infeasible_stall: None,
            max_evaluations: None,
            low_rank_solve: LowRankSolve::ShermanMorrison,
        }
    }
}

/// When an interior-point solve has stopped making progress. With the L-BFGS Hessian Ipopt
/// often reaches the optimum's neighbourhood within ~100 iterations and then wanders there
/// (objective within 0.3%, primal infeasibility between 1e-9 and 0.3) until its iteration
/// limit; started from its best feasible iterate, SLSQP then converges in 5-30 evaluations
/// (plan crate README, "Planning time").
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct StallRule {
    /// Iterations without a new best objective among feasible iterates (every row and bound
    /// within the solve's constraint tolerance, measured on the program, not Ipopt's scaled
    /// infeasibility).
    pub iterations: usize,
}

impl StallRule {
    /// Relative objective decrease that counts as progress: on these programs (T of 5-40 s)
    /// 1e-4 is under 4 ms of trajectory time, and the polish that follows a stall converges to
    /// the optimum itself. With 1e-6 the wandering iterates kept finding "progress" of a few
    /// microseconds and the rule seldom fired (session 18's trace).
    const PROGRESS: f64 = 1e-4;
}

/// The progress record a solve keeps for its [`StallRule`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct StallWatch {
    rule: StallRule,
    feasible_tolerance: f64,
    best: f64,
    best_iteration: Option<usize>,
}

impl StallWatch {
    pub(crate) fn new(rule: StallRule, feasible_tolerance: f64) -> Self {
        Self {
            rule,
            feasible_tolerance,
            best: f64::INFINITY,
            best_iteration: None,
        }
    }

    /// Records one accepted iterate with its measured violation; true when the solve has
    /// stalled and should stop here.
    pub(crate) fn stalled(&mut self, iteration: usize, objective: f64, violation: f64) -> bool {
        // A NaN violation is not feasible.
        let feasible = violation <= self.feasible_tolerance;
        if !feasible || !objective.is_finite() {
            return false;
        }
        let margin = StallRule::PROGRESS * self.best.abs().max(1.0);
        if self.best_iteration.is_none() || objective < self.best - margin {
            self.best = objective;
            self.best_iteration = Some(iteration);
            return false;
        }
        self.best_iteration
            .is_some_and(|b| iteration >= b + self.rule.iterations)
    }
}

/// When an interior-point solve has stopped approaching the feasible region. Ipopt with the
/// L-BFGS Hessian sometimes drives T to its upper bound within ~30 iterations and then spends
/// the rest of its budget with the violation between 1 and 10 (the paper parametrisation's
/// stage 1 on four of the six cases: 500 iterations, 4-8 s, before SLSQP solves the stage from
/// its seed in under a second). Such a solve usually ends where it ends anyway, at a point too
/// far from feasible for the caller to use, and stopping it early changes nothing but the
/// time; the exception measured is a solve that came near only in its last iterations (paper
/// case 6's stage 5: within 4e-4 at its 490th; plan crate README, "Planning time", session
/// 22). A solve that met a feasible iterate and then left the feasible region for good ends
/// the same way, at that iterate, as it would at the iteration limit.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct InfeasibleStallRule {
    /// Iterations in which the measured violation does not fall below half of its level, the
    /// lowest violation at which it last did.
    pub iterations: usize,
    /// An iterate this near holds the rule off and restarts its count: a solve that is this
    /// near may end usefully (the caller polishes such a point). One that has come near and
    /// left again is judged from where it left: paper case 4's stage 5 met its best feasible
    /// iterate at its 47th and then held a violation of 0.09 to its 500th, 6 s in all, where
    /// the rule now ends it at its 198th with the same best point (session 23).
    pub above_violation: f64,
}

impl InfeasibleStallRule {
    /// What counts as approaching: the violation halves. Solves that do reach the feasible
    /// region may first creep for a while (flat stage 3: 2.49 -> 2.46 over ~70 iterations,
    /// then feasible in ~50); a finer factor does not tell them apart better (measured with
    /// 0.7, 0.9 and 0.99: the longest creep is ~105 iterations in every measure).
    const PROGRESS_FACTOR: f64 = 0.5;
}

/// The progress record a solve keeps for its [`InfeasibleStallRule`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct InfeasibleStallWatch {
    rule: InfeasibleStallRule,
    level: f64,
    level_iteration: Option<usize>,
}

impl InfeasibleStallWatch {
    pub(crate) fn new(rule: InfeasibleStallRule) -> Self {
        Self {
            rule,
            level: f64::INFINITY,
            level_iteration: None,
        }
    }

    /// Records one accepted iterate's measured violation; true when the solve should stop.
    pub(crate) fn stalled(&mut self, iteration: usize, violation: f64) -> bool {
        if violation <= self.rule.above_violation {
            // Near: the count starts afresh from the next iterate that is not.
            self.level = f64::INFINITY;
            self.level_iteration = None;
            return false;
        }
        // A NaN violation is neither near nor progress.
        if self.level_iteration.is_none()
            || violation < InfeasibleStallRule::PROGRESS_FACTOR * self.level
        {
            if violation.is_finite() {
                self.level = violation;
                self.level_iteration = Some(iteration);
            }
            return false;
        }
        self.level_iteration
            .is_some_and(|l| iteration >= l + self.rule.iterations)
    }
}

/// How a solve ended. Only `Converged` is a solution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolveStatus {
    /// The backend reported local optimality and the re-check found every row and bound within
    /// the constraint tolerance.
    Converged,
    /// The backend reported success but the re-check found a violation above tolerance.
    ConvergedInfeasible,
    IterationLimit,
    /// Stopped by its [`StallRule`]: feasible iterates, no progress in the objective.
    Stalled,
    /// Stopped by its [`InfeasibleStallRule`]: away from feasible, no longer approaching it
    /// (the point returned is the best feasible iterate if the solve met one).
    NoFeasibleProgress,
    TimeLimit,
    /// The backend declared the problem locally infeasible.
    Infeasible,
    /// More equality rows than variables: refused before calling the backend.
    TooManyEqualities {
        equalities: usize,
        variables: usize,
    },
    /// Any other backend failure, with its own name for it.
    Failed(String),
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct NlpSolution {
    pub x: Vec<f64>,
    pub objective: f64,
    pub status: SolveStatus,
    /// Ipopt iterations; SLSQP objective evaluations (it does not report iterations).
    pub iterations: usize,
    /// Largest violation of a bound or row at `x`, measured here.
    pub max_violation: f64,
    pub solve_time_s: f64,
    pub backend: String,
}

impl NlpSolution {
    pub fn converged(&self) -> bool {
        self.status == SolveStatus::Converged
    }
}

pub trait NlpSolver: Sync {
    fn name(&self) -> &'static str;
    fn solve(&self, problem: &dyn NlpProblem, x0: &[f64], settings: &SolverSettings)
        -> NlpSolution;
}

/// Largest violation of variable bounds and constraint rows at `x`.
pub fn max_violation(problem: &dyn NlpProblem, x: &[f64]) -> f64 {
    let mut g = vec![0.0; problem.num_constraints()];
    problem.constraints(x, &mut g);
    Bounds::of(problem).violation(x, &g)
}

/// A program's variable and row bounds, read once.
pub(crate) struct Bounds {
    x_lower: Vec<f64>,
    x_upper: Vec<f64>,
    g_lower: Vec<f64>,
    g_upper: Vec<f64>,
}

impl Bounds {
    pub(crate) fn of(problem: &dyn NlpProblem) -> Self {
        let (n, m) = (problem.num_variables(), problem.num_constraints());
        let (mut x_lower, mut x_upper) = (vec![0.0; n], vec![0.0; n]);
        problem.variable_bounds(&mut x_lower, &mut x_upper);
        let (mut g_lower, mut g_upper) = (vec![0.0; m], vec![0.0; m]);
        problem.constraint_bounds(&mut g_lower, &mut g_upper);
        Self {
            x_lower,
            x_upper,
            g_lower,
            g_upper,
        }
    }

    /// Largest violation of a bound at `x` or of a row by its values `g` there (infinite
    /// when a row value is not finite).
    pub(crate) fn violation(&self, x: &[f64], g: &[f64]) -> f64 {
        let mut worst = 0.0f64;
        for ((v, l), u) in x.iter().zip(&self.x_lower).zip(&self.x_upper) {
            worst = worst.max(l - v).max(v - u);
        }
        for ((v, l), u) in g.iter().zip(&self.g_lower).zip(&self.g_upper) {
            if !v.is_finite() {
                return f64::INFINITY;
            }
            worst = worst.max(l - v).max(v - u);
        }
        worst
    }
}

/// Number of equality rows (g_l == g_u).
pub fn count_equalities(problem: &dyn NlpProblem) -> usize {
    let m = problem.num_constraints();
    let (mut gl, mut gu) = (vec![0.0; m], vec![0.0; m]);
    problem.constraint_bounds(&mut gl, &mut gu);
    gl.iter().zip(&gu).filter(|(l, u)| l == u).count()
}

/// Shared ending of every backend: re-check feasibility and downgrade a claimed success that
/// the numbers do not support.
pub(crate) fn finish(
    problem: &dyn NlpProblem,
    x: Vec<f64>,
    claimed: SolveStatus,
    iterations: usize,
    settings: &SolverSettings,
    started: std::time::Instant,
    backend: &str,
) -> NlpSolution {
    let violation = max_violation(problem, &x);
    let objective = problem.objective(&x);
    let status = match claimed {
        // A NaN violation is not feasible either.
        SolveStatus::Converged
            if !matches!(
                violation.partial_cmp(&settings.constraint_tolerance),
                Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
            ) =>
        {
            SolveStatus::ConvergedInfeasible
        }
        s => s,
    };
    NlpSolution {
        x,
        objective,
        status,
        iterations,
        max_violation: violation,
        solve_time_s: started.elapsed().as_secs_f64(),
        backend: backend.to_string(),
    }
}

#[cfg(test)]
pub(crate) mod test_problems {
    use super::NlpProblem;

    /// Hock-Schittkowski 71: min x1 x4 (x1 + x2 + x3) + x3, x1 x2 x3 x4 >= 25,
    /// sum x_i^2 = 40, 1 <= x_i <= 5. Optimum f* = 17.0140172891.
    pub struct Hs071;

    impl NlpProblem for Hs071 {
        fn num_variables(&self) -> usize {
            4
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(1.0);
            u.fill(5.0);
        }
        fn objective(&self, x: &[f64]) -> f64 {
            x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]
        }
        fn objective_gradient(&self, x: &[f64], g: &mut [f64]) {
            g[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
            g[1] = x[0] * x[3];
            g[2] = x[0] * x[3] + 1.0;
            g[3] = x[0] * (x[0] + x[1] + x[2]);
        }
        fn num_constraints(&self) -> usize {
            2
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l[0] = 25.0;
            u[0] = f64::INFINITY;
            l[1] = 40.0;
            u[1] = 40.0;
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            g[0] = x[0] * x[1] * x[2] * x[3];
            g[1] = x.iter().map(|v| v * v).sum();
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            (0..2).flat_map(|r| (0..4).map(move |c| (r, c))).collect()
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            v[0] = x[1] * x[2] * x[3];
            v[1] = x[0] * x[2] * x[3];
            v[2] = x[0] * x[1] * x[3];
            v[3] = x[0] * x[1] * x[2];
            for i in 0..4 {
                v[4 + i] = 2.0 * x[i];
            }
        }
    }

    /// Closest point to (a, b) on the unit circle with x >= 0.2: a known optimum
    /// (a, b) / |(a, b)| when that lies in x >= 0.2. Sparse Jacobian with one zero left out.
    pub struct CircleProjection {
        pub target: [f64; 2],
    }

    impl NlpProblem for CircleProjection {
        fn num_variables(&self) -> usize {
            2
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(-10.0);
            u.fill(10.0);
        }
        fn objective(&self, x: &[f64]) -> f64 {
            (x[0] - self.target[0]).powi(2) + (x[1] - self.target[1]).powi(2)
        }
        fn objective_gradient(&self, x: &[f64], g: &mut [f64]) {
            g[0] = 2.0 * (x[0] - self.target[0]);
            g[1] = 2.0 * (x[1] - self.target[1]);
        }
        fn num_constraints(&self) -> usize {
            2
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l[0] = 1.0;
            u[0] = 1.0;
            l[1] = 0.2;
            u[1] = f64::INFINITY;
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            g[0] = x[0] * x[0] + x[1] * x[1];
            g[1] = x[0];
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            vec![(0, 0), (0, 1), (1, 0)]
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            v[0] = 2.0 * x[0];
            v[1] = 2.0 * x[1];
            v[2] = 1.0;
        }
    }

    /// Three equalities on two variables: the guard case.
    pub struct OverDetermined;

    impl NlpProblem for OverDetermined {
        fn num_variables(&self) -> usize {
            2
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(-1.0);
            u.fill(1.0);
        }
        fn objective(&self, x: &[f64]) -> f64 {
            x[0] + x[1]
        }
        fn objective_gradient(&self, _x: &[f64], g: &mut [f64]) {
            g.fill(1.0);
        }
        fn num_constraints(&self) -> usize {
            3
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.copy_from_slice(&[0.1, 0.2, 0.3]);
            u.copy_from_slice(&[0.1, 0.2, 0.3]);
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            g[0] = x[0];
            g[1] = x[1];
            g[2] = x[0] + x[1] * x[1];
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            vec![(0, 0), (1, 1), (2, 0), (2, 1)]
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            v.copy_from_slice(&[1.0, 1.0, 1.0, 2.0 * x[1]]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::test_problems::*;
    use super::*;

    fn solvers() -> Vec<Box<dyn NlpSolver>> {
        vec![
            Box::new(IpoptSolver),
            Box::new(SlsqpSolver),
            Box::new(DenseIpmSolver),
        ]
    }

    #[test]
    fn hs071_known_optimum_both_backends() {
        for s in solvers() {
            let sol = s.solve(&Hs071, &[1.0, 5.0, 5.0, 1.0], &SolverSettings::default());
            assert!(sol.converged(), "{}: {:?}", s.name(), sol.status);
            assert!(
                (sol.objective - 17.014_017_289_1).abs() < 1e-6,
                "{}: f = {}",
                s.name(),
                sol.objective
            );
            let expected = [1.0, 4.743, 3.82115, 1.37941];
            for (a, b) in sol.x.iter().zip(expected) {
                assert!((a - b).abs() < 1e-3, "{}: x = {:?}", s.name(), sol.x);
            }
        }
    }

    /// Both ways of solving the L-BFGS augmented system reach HS071's optimum: the option
    /// reaches Ipopt (an unknown value would fail the solve) and changes only the linear
    /// algebra, not the problem.
    #[test]
    fn hs071_known_optimum_with_either_low_rank_solve() {
        for low_rank_solve in [LowRankSolve::ShermanMorrison, LowRankSolve::Extended] {
            let settings = SolverSettings {
                low_rank_solve,
                ..SolverSettings::default()
            };
            let sol = IpoptSolver.solve(&Hs071, &[1.0, 5.0, 5.0, 1.0], &settings);
            assert!(sol.converged(), "{low_rank_solve:?}: {:?}", sol.status);
            assert!(
                (sol.objective - 17.014_017_289_1).abs() < 1e-6,
                "{low_rank_solve:?}: f = {}",
                sol.objective
            );
        }
    }

    #[test]
    fn circle_projection_known_optimum_both_backends() {
        for s in solvers() {
            let p = CircleProjection { target: [2.0, 1.0] };
            let sol = s.solve(&p, &[0.5, 0.5], &SolverSettings::default());
            assert!(sol.converged(), "{}: {:?}", s.name(), sol.status);
            let r = 5f64.sqrt();
            assert!(
                (sol.x[0] - 2.0 / r).abs() < 1e-4 && (sol.x[1] - 1.0 / r).abs() < 1e-4,
                "{}: {:?}",
                s.name(),
                sol
            );
            // Active inequality: the optimum moves to x = 0.2 on the circle.
            let p = CircleProjection {
                target: [-2.0, 1.0],
            };
            let sol = s.solve(&p, &[0.5, 0.5], &SolverSettings::default());
            assert!(sol.converged(), "{}: {:?}", s.name(), sol.status);
            assert!((sol.x[0] - 0.2).abs() < 1e-4, "{}: {:?}", s.name(), sol.x);
            assert!((sol.x[1] - (1.0f64 - 0.04).sqrt()).abs() < 1e-4);
        }
    }

    #[test]
    fn over_determined_equalities_are_refused_or_reported_never_solved() {
        for s in solvers() {
            let sol = s.solve(&OverDetermined, &[0.0, 0.0], &SolverSettings::default());
            assert!(!sol.converged(), "{}: {:?}", s.name(), sol.status);
        }
        let sol = SlsqpSolver.solve(&OverDetermined, &[0.0, 0.0], &SolverSettings::default());
        assert_eq!(
            sol.status,
            SolveStatus::TooManyEqualities {
                equalities: 3,
                variables: 2
            }
        );
    }

    /// The watch stops only after `iterations` feasible iterates without a new best, counts
    /// progress only where the iterate is feasible, and restarts on progress.
    #[test]
    fn stall_watch_stops_only_after_stagnation_at_feasible_iterates() {
        let rule = StallRule { iterations: 3 };
        let mut w = StallWatch::new(rule, 1e-3);
        // Infeasible: never a stall, however flat the objective.
        assert!((0..20).all(|k| !w.stalled(k, 10.0, 0.5)));
        // Steady progress at feasible iterates: never a stall.
        assert!((20..40).all(|k| !w.stalled(k, 100.0 - k as f64, 1e-4)));
        // Flat from iteration 40 (best at 39 = 61): stops at 39 + 3.
        assert!(!w.stalled(40, 61.0, 1e-4));
        assert!(!w.stalled(41, 61.5, 1e-5));
        // A lower objective at an infeasible iterate is not progress ...
        assert!(!w.stalled(41, 50.0, 0.1));
        assert!(w.stalled(42, 61.0, 1e-4));
        // ... and a feasible one is.
        let mut w = StallWatch::new(rule, 1e-3);
        assert!(!w.stalled(0, 5.0, 0.0));
        assert!(!w.stalled(2, 5.0, 0.0));
        assert!(!w.stalled(2, 4.0, 0.0));
        assert!(
            !w.stalled(4, 4.0 - 1e-5, 0.0),
            "below the progress margin (1e-4 relative), not progress"
        );
        assert!(w.stalled(5, 4.0, 0.0));
        // A NaN violation or objective neither counts nor stops.
        let mut w = StallWatch::new(rule, 1e-3);
        assert!((0..10).all(|k| !w.stalled(k, f64::NAN, 0.0) && !w.stalled(k, 1.0, f64::NAN)));
    }

    /// Through Ipopt: HS071's objective rises from 16 at the start to 17.014 at the optimum, so
    /// with a tolerance that makes every iterate feasible the rule stops it as stalled after
    /// its first iterations; without the rule, or at the default tolerance, where only iterates
    /// next to the optimum are feasible, it converges.
    #[test]
    fn ipopt_reports_a_stall_as_stalled_and_only_then() {
        let x0 = [1.0, 5.0, 5.0, 1.0];
        let rule = Some(StallRule { iterations: 3 });
        let loose = SolverSettings {
            stall: rule,
            constraint_tolerance: 1e10,
            ..Default::default()
        };
        let sol = IpoptSolver.solve(&Hs071, &x0, &loose);
        assert_eq!(sol.status, SolveStatus::Stalled);
        assert!(
            sol.iterations >= 3 && sol.iterations < 10,
            "{}",
            sol.iterations
        );
        let strict = SolverSettings {
            stall: rule,
            ..Default::default()
        };
        for settings in [strict, SolverSettings::default()] {
            let sol = IpoptSolver.solve(&Hs071, &x0, &settings);
            assert!(sol.converged(), "{:?}", sol.status);
            assert!((sol.objective - 17.0140172891).abs() < 1e-6);
        }
    }

    /// The infeasible watch stops only after `iterations` iterates without the violation
    /// halving, restarts its count when it halves, never stops a solve while it is within
    /// `above_violation`, and counts afresh once it has left that again.
    #[test]
    fn infeasible_watch_stops_only_where_the_violation_has_stopped_halving() {
        let rule = InfeasibleStallRule {
            iterations: 3,
            above_violation: 1e-3,
        };
        let mut w = InfeasibleStallWatch::new(rule);
        // Halving at every iterate: never a stop.
        assert!((0..30).all(|k| !w.stalled(k, 1e6 * 0.4f64.powi(k as i32))));
        let mut w = InfeasibleStallWatch::new(rule);
        assert!(!w.stalled(0, 8.0));
        assert!(!w.stalled(1, 5.0), "not halved, but within the window");
        assert!(!w.stalled(2, 3.9), "halved: the window restarts at 2");
        assert!(!w.stalled(4, 2.5));
        assert!(w.stalled(5, 2.0), "2.0 is not below half of 3.9");
        // Near (<= 1e-3): never a stop while near, and a fresh window after leaving.
        let mut w = InfeasibleStallWatch::new(rule);
        assert!(!w.stalled(0, 8.0));
        assert!(!w.stalled(1, 7.0));
        assert!((2..40).all(|k| !w.stalled(k, 1e-3)));
        assert!(!w.stalled(40, 5.0), "left at 40: the window starts there");
        assert!(!w.stalled(42, 5.0));
        assert!(w.stalled(43, 5.0), "three iterates from 40 without halving");
        // NaN neither counts as progress nor as near.
        let mut w = InfeasibleStallWatch::new(rule);
        assert!(!w.stalled(0, 4.0));
        assert!(!w.stalled(1, f64::NAN));
        assert!(!w.stalled(2, f64::NAN));
        assert!(w.stalled(3, f64::NAN));
    }

    /// min x s.t. x^2 <= -1 has no feasible point: Ipopt's iterates stay at violation >= 1.
    struct NoFeasiblePoint;

    impl NlpProblem for NoFeasiblePoint {
        fn num_variables(&self) -> usize {
            1
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l[0] = -10.0;
            u[0] = 10.0;
        }
        fn objective(&self, x: &[f64]) -> f64 {
            x[0]
        }
        fn objective_gradient(&self, _x: &[f64], g: &mut [f64]) {
            g[0] = 1.0;
        }
        fn num_constraints(&self) -> usize {
            1
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l[0] = f64::NEG_INFINITY;
            u[0] = -1.0;
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            g[0] = x[0] * x[0];
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            vec![(0, 0)]
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            v[0] = 2.0 * x[0];
        }
    }

    /// Through Ipopt: the rule ends a solve that cannot approach feasibility after its window,
    /// as `NoFeasibleProgress` and at a point far from feasible, and leaves HS071, whose
    /// violation falls from 12 at the start to 0, to converge as it does without the rule.
    #[test]
    fn ipopt_ends_a_solve_that_stopped_approaching_feasibility_and_only_then() {
        let rule = Some(InfeasibleStallRule {
            iterations: 4,
            above_violation: 1e-3,
        });
        let settings = SolverSettings {
            infeasible_stall: rule,
            ..Default::default()
        };
        let sol = IpoptSolver.solve(&NoFeasiblePoint, &[3.0], &settings);
        assert_eq!(sol.status, SolveStatus::NoFeasibleProgress);
        assert!(sol.max_violation >= 1.0, "{}", sol.max_violation);
        assert!(
            sol.iterations >= 4 && sol.iterations < 20,
            "{}",
            sol.iterations
        );
        let without = IpoptSolver.solve(&NoFeasiblePoint, &[3.0], &SolverSettings::default());
        assert_ne!(without.status, SolveStatus::NoFeasibleProgress);
        assert!(!without.converged(), "{:?}", without.status);
        let x0 = [1.0, 5.0, 5.0, 1.0];
        let with_rule = IpoptSolver.solve(&Hs071, &x0, &settings);
        let plain = IpoptSolver.solve(&Hs071, &x0, &SolverSettings::default());
        assert!(with_rule.converged(), "{:?}", with_rule.status);
        assert_eq!(with_rule.x, plain.x);
        assert_eq!(with_rule.iterations, plain.iterations);
    }

    /// HS071 with every point Ipopt evaluates its Jacobian at recorded.
    struct RecordedHs071 {
        points: std::sync::Mutex<Vec<Vec<f64>>>,
    }

    impl NlpProblem for RecordedHs071 {
        fn num_variables(&self) -> usize {
            Hs071.num_variables()
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            Hs071.variable_bounds(l, u)
        }
        fn objective(&self, x: &[f64]) -> f64 {
            Hs071.objective(x)
        }
        fn objective_gradient(&self, x: &[f64], g: &mut [f64]) {
            Hs071.objective_gradient(x, g)
        }
        fn num_constraints(&self) -> usize {
            Hs071.num_constraints()
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            Hs071.constraint_bounds(l, u)
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            Hs071.constraints(x, g)
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            Hs071.jacobian_structure()
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            self.points.lock().unwrap().push(x.to_vec());
            Hs071.jacobian_values(x, v)
        }
    }

    /// An Ipopt solve that ends at its iteration limit returns the feasible iterate with the
    /// lowest objective among those it met (measured on the program), not its last iterate;
    /// with no feasible iterate it returns the last. The limits are chosen around the first
    /// iterates that meet a 1e-2 tolerance on HS071.
    #[test]
    fn ipopt_ends_an_unconverged_solve_at_its_best_feasible_iterate() {
        let x0 = [1.0, 5.0, 5.0, 1.0];
        let mut saw_best_before_last = false;
        let mut saw_none_feasible = false;
        for limit in 1..12 {
            let problem = RecordedHs071 {
                points: std::sync::Mutex::new(Vec::new()),
            };
            let settings = SolverSettings {
                max_iterations: limit,
                constraint_tolerance: 1e-2,
                ..Default::default()
            };
            let sol = IpoptSolver.solve(&problem, &x0, &settings);
            if sol.converged() {
                break;
            }
            assert_eq!(sol.status, SolveStatus::IterationLimit, "limit {limit}");
            let points = problem.points.into_inner().unwrap();
            let best = points
                .iter()
                .filter(|x| max_violation(&Hs071, x) <= settings.constraint_tolerance)
                .min_by(|a, b| Hs071.objective(a).total_cmp(&Hs071.objective(b)));
            match best {
                Some(best) => {
                    assert_eq!(&sol.x, best, "limit {limit}");
                    assert!(sol.max_violation <= settings.constraint_tolerance);
                    saw_best_before_last |= points.last() != Some(best);
                }
                None => {
                    assert!(sol.max_violation > settings.constraint_tolerance);
                    saw_none_feasible = true;
                }
            }
        }
        assert!(
            saw_none_feasible,
            "no limit ended before the first feasible iterate"
        );
        assert!(
            saw_best_before_last,
            "the best feasible iterate was always the last"
        );
    }

    #[test]
    fn iteration_limit_is_reported() {
        let settings = SolverSettings {
            max_iterations: 2,
            ..Default::default()
        };
        let sol = IpoptSolver.solve(&Hs071, &[1.0, 5.0, 5.0, 1.0], &settings);
        assert_eq!(sol.status, SolveStatus::IterationLimit);
    }

    /// SLSQP's evaluation budget: 3 x max_iterations unless `max_evaluations` says otherwise.
    #[test]
    fn slsqp_stops_at_its_evaluation_budget() {
        let x0 = [1.0, 5.0, 5.0, 1.0];
        let free = SlsqpSolver.solve(&Hs071, &x0, &SolverSettings::default());
        assert!(free.converged(), "{:?}", free.status);
        assert!(free.iterations > 4, "{}", free.iterations);
        let budget = SolverSettings {
            max_evaluations: Some(4),
            ..Default::default()
        };
        let sol = SlsqpSolver.solve(&Hs071, &x0, &budget);
        assert_eq!(sol.status, SolveStatus::IterationLimit);
        assert_eq!(sol.iterations, 4);
    }
}
