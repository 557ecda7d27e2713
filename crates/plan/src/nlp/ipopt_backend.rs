//! Ipopt 3.11 (Debian's coinor-libipopt-dev) through the `ipopt` crate: sparse Jacobian
//! triplets, L-BFGS Hessian approximation (the exact Hessian of the trajectory program is not
//! worth its cost, see the shared solver notes). `ipopt` 0.6 prints two `dbg!` lines to stderr
//! per solve; they come from the crate, not from us.

use std::cell::Cell;
use std::time::Instant;

use ipopt::{BasicProblem, ConstrainedProblem, Index, Ipopt, Number, SolveStatus as Ips};

use super::{finish, NlpProblem, NlpSolution, NlpSolver, SolveStatus, SolverSettings};

#[derive(Debug, Clone, Copy, Default)]
pub struct IpoptSolver;

/// Debian's Ipopt uses the sequential MUMPS, whose global state is not thread-safe: two solves
/// at once abort the process ("Attempt to DEALLOCATE unallocated 'load_flops'", measured here).
/// Every Ipopt solve in the process holds this lock.
static IPOPT_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

struct Adapter<'a> {
    problem: &'a dyn NlpProblem,
    x0: &'a [f64],
    structure: Vec<(usize, usize)>,
    iterations: Cell<usize>,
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
        };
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
        ipopt.set_intermediate_callback(Some(|p: &mut Adapter, data| {
            p.iterations.set(data.iter_count.max(0) as usize);
            true
        }));
        let result = ipopt.solve();
        let x = result.solver_data.solution.primal_variables.to_vec();
        let iterations = result.solver_data.problem.iterations.get();
        let claimed = match result.status {
            Ips::SolveSucceeded | Ips::SolvedToAcceptableLevel => SolveStatus::Converged,
            Ips::MaximumIterationsExceeded => SolveStatus::IterationLimit,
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
