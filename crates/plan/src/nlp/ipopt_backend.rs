//! Ipopt 3.11 (Debian's coinor-libipopt-dev) through the `ipopt` crate: sparse Jacobian
//! triplets, L-BFGS Hessian approximation (the exact Hessian of the trajectory program is not
//! worth its cost, see the shared solver notes). `ipopt` 0.6 prints two `dbg!` lines to stderr
//! per solve; they come from the crate, not from us.

use std::cell::Cell;
use std::time::Instant;

use ipopt::{BasicProblem, ConstrainedProblem, Index, Ipopt, Number, SolveStatus as Ips};

use super::{finish, NlpProblem, NlpSolution, NlpSolver, SolveStatus, SolverSettings, StallWatch};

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
/// README, "Planning time").
const ROWS_WITHOUT_MATCHING: usize = 700;

struct Adapter<'a> {
    problem: &'a dyn NlpProblem,
    x0: &'a [f64],
    structure: Vec<(usize, usize)>,
    iterations: Cell<usize>,
    stall: Cell<Option<StallWatch>>,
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
        self.problem.jacobian_values(x, vals);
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
        let adapter = Adapter {
            problem,
            x0,
            structure: problem.jacobian_structure(),
            iterations: Cell::new(0),
            stall: Cell::new(settings.stall.map(StallWatch::new)),
        };
        let large = problem.num_constraints() >= ROWS_WITHOUT_MATCHING;
        let mut ipopt = match Ipopt::new(adapter) {
            Ok(i) => i,
            Err(e) => {
                return finish(
                    problem,
                    x0.to_vec(),
                    SolveStatus::Failed(format!("ipopt create: {e:?}")),
                    0,
                    settings,
                    started,
                    self.name(),
                )
            }
        };
        let options: [(&str, ipopt::IpoptOption); 10] = [
            ("print_level", 0.into()),
            ("sb", "yes".into()),
            ("hessian_approximation", "limited-memory".into()),
            ("max_iter", (settings.max_iterations as i32).into()),
            ("tol", settings.objective_tolerance.into()),
            (
                "constr_viol_tol",
                (0.5 * settings.constraint_tolerance).into(),
            ),
            (
                "acceptable_constr_viol_tol",
                (0.5 * settings.constraint_tolerance).into(),
            ),
            ("max_cpu_time", settings.max_time_s.into()),
            ("mu_strategy", "adaptive".into()),
            ("bound_push", 1e-6.into()),
        ];
        for (name, value) in options {
            if ipopt.set_option(name, value).is_none() {
                return finish(
                    problem,
                    x0.to_vec(),
                    SolveStatus::Failed(format!("ipopt rejected option {name}")),
                    0,
                    settings,
                    started,
                    self.name(),
                );
            }
        }
        if large && ipopt.set_option("mumps_permuting_scaling", 0).is_none() {
            return finish(
                problem,
                x0.to_vec(),
                SolveStatus::Failed("ipopt rejected option mumps_permuting_scaling".into()),
                0,
                settings,
                started,
                self.name(),
            );
        }
        ipopt.set_intermediate_callback(Some(|p: &mut Adapter, data| {
            let iteration = data.iter_count.max(0) as usize;
            p.iterations.set(iteration);
            tracing::trace!(
                iteration,
                objective = data.obj_value,
                inf_pr = data.inf_pr,
                inf_du = data.inf_du,
                mu = data.mu,
                "ipopt iterate"
            );
            let Some(mut watch) = p.stall.get() else {
                return true;
            };
            let stalled = watch.stalled(iteration, data.obj_value, data.inf_pr);
            p.stall.set(Some(watch));
            !stalled
        }));
        let result = ipopt.solve();
        let x = result.solver_data.solution.primal_variables.to_vec();
        let iterations = result.solver_data.problem.iterations.get();
        let claimed = match result.status {
            Ips::SolveSucceeded | Ips::SolvedToAcceptableLevel => SolveStatus::Converged,
            Ips::MaximumIterationsExceeded => SolveStatus::IterationLimit,
            // The only stop this adapter requests is the stall rule's.
            Ips::UserRequestedStop => SolveStatus::Stalled,
            Ips::MaximumCpuTimeExceeded => SolveStatus::TimeLimit,
            Ips::InfeasibleProblemDetected => SolveStatus::Infeasible,
            other => SolveStatus::Failed(format!("ipopt: {other:?}")),
        };
        finish(
            problem,
            x,
            claimed,
            iterations,
            settings,
            started,
            self.name(),
        )
    }
}
