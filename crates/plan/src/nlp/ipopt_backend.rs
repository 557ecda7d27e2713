//! Ipopt 3.11 (Debian's coinor-libipopt-dev) through the `ipopt` crate: sparse Jacobian
//! triplets, L-BFGS Hessian approximation (the exact Hessian of the trajectory program is not
//! worth its cost, see the shared solver notes). `ipopt` 0.6 prints two `dbg!` lines to stderr
//! per solve; they come from the crate, not from us.

use std::cell::{Cell, RefCell};
use std::time::Instant;

use ipopt::{BasicProblem, ConstrainedProblem, Index, Ipopt, Number, SolveStatus as Ips};

use super::focus::{Focus, FOCUS_MARGIN};
use super::{
    finish, Bounds, InfeasibleStallWatch, NlpProblem, NlpSolution, NlpSolver, SolveStatus,
    SolverSettings, StallWatch,
};

#[derive(Debug, Clone, Copy, Default)]
pub struct IpoptSolver;

/// Debian's Ipopt uses the sequential MUMPS, whose global state is not thread-safe: two solves
/// at once abort the process ("Attempt to DEALLOCATE unallocated 'load_flops'", measured here).
/// Every Ipopt solve in the process holds this lock.
static IPOPT_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Programs with at least this many rows are factorised without MUMPS's maximum-weight
/// matching (`mumps_permuting_scaling` 0 instead of Ipopt's automatic choice, which picks the
/// matching with its scaling). On the planner's KKT systems (52 variables, 500-900 dense
/// inequality rows) the factorisation cost grows about as the cube of the rows with the
/// matching (13, 33 and 59 ms per iteration at 492, 620 and 801 rows); without it the
/// 800-900-row programs (stage 5, the no-sequencing baseline) take about half the time. The
/// smaller programs keep the matching: without it, stage 1 of case 3 (492 rows) failed from
/// all four of its seeds where it converges with the matching in 105 iterations (plan crate
/// README, "Planning time"). The same programs are ordered by approximate minimum degree
/// (`mumps_pivot_order` 0) rather than by MUMPS's automatic choice: the flat parametrisation's
/// programs (110 variables, 1000-1400 rows) then plan the six cases in a median 11.1 instead
/// of 14.9 CPU-s, while with the paper's 492-row stage 1 the ordering sent case 1 to a T of
/// 44.19 s instead of 37.22 (session 25).
const ROWS_WITHOUT_MATCHING: usize = 700;

/// Ipopt reads an options file (by default `ipopt.opt` in the working directory) after the
/// options set here, and its values win: a stray file would silently change every plan
/// (measured: `max_iter 3` in it turned every stage into SLSQP's). Only the file this
/// variable names is read, for diagnostics such as `file_print_level`.
pub const IPOPT_OPTION_FILE_VARIABLE: &str = "MOVEGRASP_IPOPT_OPTION_FILE";

/// Times a solve may end because its iterate left the focused structure and start again with
/// one focused at its last iterate; after that it runs on the full structure.
const MAX_REFOCUS: usize = 4;

struct Adapter<'a> {
    problem: &'a dyn NlpProblem,
    x0: &'a [f64],
    /// The structure Ipopt sees: the full one, or its focus near `x0`.
    structure: Vec<(usize, usize)>,
    focus: Option<Focus>,
    /// Scratch for the full Jacobian when a focus gathers from it.
    full_values: RefCell<Vec<f64>>,
    /// A Jacobian evaluation found a non-negligible partial outside the focus.
    left_focus: Cell<bool>,
    /// Iterations of the earlier runs of this solve (the stall rule counts across runs).
    iteration_offset: usize,
    iterations: Cell<usize>,
    stall: Cell<Option<StallWatch>>,
    infeasible_stall: Cell<Option<InfeasibleStallWatch>>,
    /// The callback stopped the run for the infeasible stall rule (not the feasible one).
    stopped_infeasible: Cell<bool>,
    /// The point of the last Jacobian evaluation: Ipopt evaluates the Jacobian only at accepted
    /// iterates (its optimality test needs it before the intermediate callback), so in the
    /// callback this is the current iterate.
    last_jacobian_x: RefCell<Vec<f64>>,
    /// The point and row values of the last constraint evaluation: Ipopt evaluates the rows
    /// at the trial point it then accepts, so the iterate's values are usually these.
    last_constraints: RefCell<(Vec<f64>, Vec<f64>)>,
    bounds: Bounds,
    /// Largest row or bound violation of a feasible iterate.
    feasible_tolerance: f64,
    best_feasible: RefCell<Option<BestIterate>>,
}

/// The feasible iterate with the lowest objective a solve has met so far.
#[derive(Debug, Clone)]
struct BestIterate {
    objective: f64,
    x: Vec<f64>,
}

impl BasicProblem for Adapter<'_> {
    fn num_variables(&self) -> usize {
        self.problem.num_variables()
    }
    fn bounds(&self, x_l: &mut [Number], x_u: &mut [Number]) -> bool {
        self.problem.variable_bounds(x_l, x_u);
        clamp_infinite(x_l);
        clamp_infinite(x_u);
        true
    }
    fn initial_point(&self, x: &mut [Number]) -> bool {
        x.copy_from_slice(self.x0);
        true
    }
    fn objective(&self, x: &[Number], _new_x: bool, obj: &mut Number) -> bool {
        *obj = self.problem.objective(x);
        obj.is_finite()
    }
    fn objective_grad(&self, x: &[Number], _new_x: bool, grad_f: &mut [Number]) -> bool {
        self.problem.objective_gradient(x, grad_f);
        grad_f.iter().all(|v| v.is_finite())
    }
}

impl ConstrainedProblem for Adapter<'_> {
    fn num_constraints(&self) -> usize {
        self.problem.num_constraints()
    }
    fn num_constraint_jacobian_non_zeros(&self) -> usize {
        self.structure.len()
    }
    fn constraint(&self, x: &[Number], _new_x: bool, g: &mut [Number]) -> bool {
        self.problem.constraints(x, g);
        let mut last = self.last_constraints.borrow_mut();
        last.0.copy_from_slice(x);
        last.1.copy_from_slice(g);
        g.iter().all(|v| v.is_finite())
    }
    fn constraint_bounds(&self, g_l: &mut [Number], g_u: &mut [Number]) -> bool {
        self.problem.constraint_bounds(g_l, g_u);
        clamp_infinite(g_l);
        clamp_infinite(g_u);
        true
    }
    fn constraint_jacobian_indices(&self, rows: &mut [Index], cols: &mut [Index]) -> bool {
        for (k, &(r, c)) in self.structure.iter().enumerate() {
            rows[k] = r as Index;
            cols[k] = c as Index;
        }
        true
    }
    fn constraint_jacobian_values(&self, x: &[Number], _new_x: bool, vals: &mut [Number]) -> bool {
        self.last_jacobian_x.borrow_mut().copy_from_slice(x);
        match &self.focus {
            None => self.problem.jacobian_values(x, vals),
            Some(focus) => {
                let mut full = self.full_values.borrow_mut();
                self.problem.jacobian_values(x, &mut full);
                if focus.gather(&full, vals) {
                    self.left_focus.set(true);
                }
            }
        }
        vals.iter().all(|v| v.is_finite())
    }
    // L-BFGS is selected below; Ipopt never calls these, the trait still requires them.
    fn num_hessian_non_zeros(&self) -> usize {
        0
    }
    fn hessian_indices(&self, _rows: &mut [Index], _cols: &mut [Index]) -> bool {
        true
    }
    fn hessian_values(
        &self,
        _x: &[Number],
        _new_x: bool,
        _obj_factor: Number,
        _lambda: &[Number],
        _vals: &mut [Number],
    ) -> bool {
        true
    }
}

impl Adapter<'_> {
    /// The current iterate's measured violation, keeping the iterate when it is the best
    /// feasible one so far.
    fn record_if_feasible(&self) -> f64 {
        let x = self.last_jacobian_x.borrow();
        if !x.iter().all(|v| v.is_finite()) {
            // No Jacobian evaluated yet (or at a non-finite point): nothing to measure.
            return f64::INFINITY;
        }
        let violation = {
            let mut last = self.last_constraints.borrow_mut();
            if last.0 != *x {
                last.0.copy_from_slice(&x);
                self.problem.constraints(&x, &mut last.1);
            }
            self.bounds.violation(&x, &last.1)
        };
        if violation <= self.feasible_tolerance {
            let objective = self.problem.objective(&x);
            let mut best = self.best_feasible.borrow_mut();
            if best.as_ref().is_none_or(|b| objective < b.objective) {
                *best = Some(BestIterate {
                    objective,
                    x: x.clone(),
                });
            }
        }
        violation
    }
}

/// Ipopt's own infinity is 1e19; pass that rather than IEEE infinity.
fn clamp_infinite(v: &mut [f64]) {
    for x in v {
        *x = x.clamp(-1e19, 1e19);
    }
}

impl NlpSolver for IpoptSolver {
    fn name(&self) -> &'static str {
        "ipopt"
    }

    fn solve(
        &self,
        problem: &dyn NlpProblem,
        x0: &[f64],
        settings: &SolverSettings,
    ) -> NlpSolution {
        let _serial = IPOPT_LOCK
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        let started = Instant::now();
        let full = problem.jacobian_structure();
        let mut x_start = x0.to_vec();
        let mut iterations = 0;
        let mut stall = settings
            .stall
            .map(|rule| StallWatch::new(rule, settings.constraint_tolerance));
        let mut infeasible_stall = settings.infeasible_stall.map(InfeasibleStallWatch::new);
        let mut best_feasible = None;
        let mut refocus = 0;
        loop {
            let focus = (refocus <= MAX_REFOCUS)
                .then(|| Focus::near(problem, &full, &x_start, FOCUS_MARGIN))
                .flatten();
            let budget = Budget {
                iterations: settings.max_iterations.saturating_sub(iterations),
                time_s: settings.max_time_s - started.elapsed().as_secs_f64(),
            };
            let start = RunStart {
                x0: &x_start,
                focus,
                iteration_offset: iterations,
                stall,
                infeasible_stall,
                best_feasible: best_feasible.take(),
                budget,
            };
            let run = match run_once(problem, &full, start, settings) {
                Ok(run) => run,
                Err(why) => {
                    return finish(
                        problem,
                        x_start,
                        SolveStatus::Failed(why),
                        iterations,
                        settings,
                        started,
                        self.name(),
                    )
                }
            };
            iterations += run.iterations;
            stall = run.stall;
            infeasible_stall = run.infeasible_stall;
            best_feasible = run.best_feasible;
            let claimed = if run.left_focus {
                let out_of_time = started.elapsed().as_secs_f64() >= settings.max_time_s;
                if iterations < settings.max_iterations && !out_of_time {
                    tracing::debug!(
                        iterations,
                        refocus,
                        "ipopt iterate left the focused Jacobian structure; refocusing"
                    );
                    refocus += 1;
                    x_start = run.x;
                    continue;
                }
                if out_of_time {
                    SolveStatus::TimeLimit
                } else {
                    SolveStatus::IterationLimit
                }
            } else {
                run.status
            };
            // A solve that ends without passing Ipopt's optimality test returns the best
            // feasible iterate it met rather than wherever its last iterate wandered to.
            let x = match (&claimed, best_feasible) {
                (SolveStatus::Converged, _) | (_, None) => run.x,
                (_, Some(best)) => best.x,
            };
            return finish(
                problem,
                x,
                claimed,
                iterations,
                settings,
                started,
                self.name(),
            );
        }
    }
}

/// What is left of a solve's iteration and time limits for its next run.
struct Budget {
    iterations: usize,
    time_s: f64,
}

/// Where one Ipopt run of a solve starts.
struct RunStart<'a> {
    x0: &'a [f64],
    focus: Option<Focus>,
    /// Iterations of the solve's earlier runs.
    iteration_offset: usize,
    stall: Option<StallWatch>,
    infeasible_stall: Option<InfeasibleStallWatch>,
    best_feasible: Option<BestIterate>,
    budget: Budget,
}

struct Run {
    x: Vec<f64>,
    status: SolveStatus,
    iterations: usize,
    stall: Option<StallWatch>,
    infeasible_stall: Option<InfeasibleStallWatch>,
    best_feasible: Option<BestIterate>,
    /// Ended (or would have been wrong to trust) because the iterate left the focus.
    left_focus: bool,
}

/// One Ipopt run from `start.x0` on `full` or its focus.
fn run_once(
    problem: &dyn NlpProblem,
    full: &[(usize, usize)],
    start: RunStart,
    settings: &SolverSettings,
) -> Result<Run, String> {
    let RunStart {
        x0,
        focus,
        iteration_offset,
        stall,
        infeasible_stall,
        best_feasible,
        budget,
    } = start;
    let structure = match &focus {
        Some(f) => f.structure(full),
        None => full.to_vec(),
    };
    tracing::debug!(
        non_zeros = structure.len(),
        structural = full.len(),
        "ipopt run"
    );
    let adapter = Adapter {
        problem,
        x0,
        structure,
        focus,
        full_values: RefCell::new(vec![0.0; full.len()]),
        left_focus: Cell::new(false),
        iteration_offset,
        iterations: Cell::new(0),
        stall: Cell::new(stall),
        infeasible_stall: Cell::new(infeasible_stall),
        stopped_infeasible: Cell::new(false),
        last_jacobian_x: RefCell::new(vec![f64::NAN; problem.num_variables()]),
        last_constraints: RefCell::new((
            vec![f64::NAN; problem.num_variables()],
            vec![f64::NAN; problem.num_constraints()],
        )),
        bounds: Bounds::of(problem),
        feasible_tolerance: settings.constraint_tolerance,
        best_feasible: RefCell::new(best_feasible),
    };
    let large = problem.num_constraints() >= ROWS_WITHOUT_MATCHING;
    let mut ipopt = Ipopt::new(adapter).map_err(|e| format!("ipopt create: {e:?}"))?;
    let option_file = std::env::var(IPOPT_OPTION_FILE_VARIABLE).unwrap_or_default();
    let options: [(&str, ipopt::IpoptOption); 12] = [
        ("option_file_name", option_file.as_str().into()),
        ("print_level", 0.into()),
        ("sb", "yes".into()),
        ("hessian_approximation", "limited-memory".into()),
        (
            "limited_memory_aug_solver",
            settings.low_rank_solve.ipopt_value().into(),
        ),
        ("max_iter", (budget.iterations as i32).into()),
        ("tol", settings.objective_tolerance.into()),
        (
            "constr_viol_tol",
            (0.5 * settings.constraint_tolerance).into(),
        ),
        (
            "acceptable_constr_viol_tol",
            (0.5 * settings.constraint_tolerance).into(),
        ),
        ("max_cpu_time", budget.time_s.max(1e-3).into()),
        ("mu_strategy", "adaptive".into()),
        ("bound_push", 1e-6.into()),
    ];
    for (name, value) in options {
        if ipopt.set_option(name, value).is_none() {
            return Err(format!("ipopt rejected option {name}"));
        }
    }
    if large {
        for name in ["mumps_permuting_scaling", "mumps_pivot_order"] {
            if ipopt.set_option(name, 0).is_none() {
                return Err(format!("ipopt rejected option {name}"));
            }
        }
    }
    ipopt.set_intermediate_callback(Some(|p: &mut Adapter, data| {
        let iteration = p.iteration_offset + data.iter_count.max(0) as usize;
        p.iterations.set(data.iter_count.max(0) as usize);
        if p.left_focus.get() {
            return false;
        }
        let violation = p.record_if_feasible();
        tracing::trace!(
            iteration,
            objective = data.obj_value,
            violation,
            inf_pr = data.inf_pr,
            inf_du = data.inf_du,
            mu = data.mu,
            "ipopt iterate"
        );
        if let Some(mut watch) = p.infeasible_stall.get() {
            let stalled = watch.stalled(iteration, violation);
            p.infeasible_stall.set(Some(watch));
            if stalled {
                p.stopped_infeasible.set(true);
                return false;
            }
        }
        let Some(mut watch) = p.stall.get() else {
            return true;
        };
        let stalled = watch.stalled(iteration, data.obj_value, violation);
        p.stall.set(Some(watch));
        !stalled
    }));
    let result = ipopt.solve();
    let x = result.solver_data.solution.primal_variables.to_vec();
    let adapter = &result.solver_data.problem;
    let status = match result.status {
        Ips::SolveSucceeded | Ips::SolvedToAcceptableLevel => SolveStatus::Converged,
        Ips::MaximumIterationsExceeded => SolveStatus::IterationLimit,
        // The adapter stops a solve for a stall rule or for leaving the focus (below).
        Ips::UserRequestedStop if adapter.stopped_infeasible.get() => {
            SolveStatus::NoFeasibleProgress
        }
        Ips::UserRequestedStop => SolveStatus::Stalled,
        Ips::MaximumCpuTimeExceeded => SolveStatus::TimeLimit,
        Ips::InfeasibleProblemDetected => SolveStatus::Infeasible,
        other => SolveStatus::Failed(format!("ipopt: {other:?}")),
    };
    let best_feasible = adapter.best_feasible.borrow().clone();
    let run = Run {
        x,
        status,
        iterations: adapter.iterations.get(),
        stall: adapter.stall.get(),
        infeasible_stall: adapter.infeasible_stall.get(),
        best_feasible,
        left_focus: adapter.left_focus.get(),
    };
    Ok(run)
}
