//! NLopt's SLSQP (bundled NLopt 2.9 through the `nlopt` crate, vendored with faster
//! least-squares kernels that give the same bits: `vendor/nlopt/VENDORED.md`): dense row-major
//! Jacobians.
//! Its slsqp.c corrupts memory when equality rows outnumber variables (shared solver notes), so
//! such a problem is refused before NLopt sees it.

use std::time::Instant;

use nlopt::{Algorithm, FailState, Nlopt, SuccessState, Target};

use super::{
    count_equalities, finish, NlpProblem, NlpSolution, NlpSolver, SolveStatus, SolverSettings,
};

#[derive(Debug, Clone, Copy, Default)]
pub struct SlsqpSolver;

/// One side of a row in SLSQP's `c(x) <= 0` / `c(x) = 0` form: sign * (g_row - bound).
#[derive(Clone, Copy)]
struct RowMap {
    row: usize,
    bound: f64,
    sign: f64,
}

struct Rows<'a> {
    problem: &'a dyn NlpProblem,
    structure: Vec<(usize, usize)>,
}

impl Rows<'_> {
    fn fill(&self, maps: &[RowMap], result: &mut [f64], x: &[f64], gradient: Option<&mut [f64]>) {
        let m = self.problem.num_constraints();
        let n = x.len();
        // Jacobian first: a program that caches per x (TrajectoryProgram) then serves the rows
        // from the same evaluation.
        let jacobian = gradient.is_some().then(|| {
            let mut values = vec![0.0; self.structure.len()];
            self.problem.jacobian_values(x, &mut values);
            values
        });
        let mut g = vec![0.0; m];
        self.problem.constraints(x, &mut g);
        for (k, map) in maps.iter().enumerate() {
            result[k] = map.sign * (g[map.row] - map.bound);
        }
        if let (Some(grad), Some(values)) = (gradient, jacobian) {
            let mut dense = vec![0.0; m * n];
            for (&(r, c), v) in self.structure.iter().zip(&values) {
                dense[r * n + c] += v;
            }
            for (k, map) in maps.iter().enumerate() {
                for j in 0..n {
                    grad[k * n + j] = map.sign * dense[map.row * n + j];
                }
            }
        }
    }
}

impl NlpSolver for SlsqpSolver {
    fn name(&self) -> &'static str {
        "slsqp"
    }

    fn solve(
        &self,
        problem: &dyn NlpProblem,
        x0: &[f64],
        settings: &SolverSettings,
    ) -> NlpSolution {
        let started = Instant::now();
        let n = problem.num_variables();
        let m = problem.num_constraints();
        let equalities = count_equalities(problem);
        if equalities > n {
            return finish(
                problem,
                x0.to_vec(),
                SolveStatus::TooManyEqualities {
                    equalities,
                    variables: n,
                },
                0,
                settings,
                started,
                self.name(),
            );
        }
        let (mut gl, mut gu) = (vec![0.0; m], vec![0.0; m]);
        problem.constraint_bounds(&mut gl, &mut gu);
        let mut eq = Vec::new();
        let mut ineq = Vec::new();
        for i in 0..m {
            if gl[i] == gu[i] {
                eq.push(RowMap {
                    row: i,
                    bound: gl[i],
                    sign: 1.0,
                });
                continue;
            }
            if gu[i].is_finite() && gu[i] < 1e19 {
                ineq.push(RowMap {
                    row: i,
                    bound: gu[i],
                    sign: 1.0,
                });
            }
            if gl[i].is_finite() && gl[i] > -1e19 {
                ineq.push(RowMap {
                    row: i,
                    bound: gl[i],
                    sign: -1.0,
                });
            }
        }
        let objective = |x: &[f64], grad: Option<&mut [f64]>, evaluations: &mut usize| {
            *evaluations += 1;
            if let Some(g) = grad {
                problem.objective_gradient(x, g);
            }
            problem.objective(x)
        };
        let mut opt = Nlopt::new(Algorithm::Slsqp, n, objective, Target::Minimize, 0usize);
        let (mut xl, mut xu) = (vec![0.0; n], vec![0.0; n]);
        problem.variable_bounds(&mut xl, &mut xu);
        let setup = (|| {
            opt.set_lower_bounds(&xl)?;
            opt.set_upper_bounds(&xu)?;
            // SLSQP counts function evaluations, several per iteration.
            let evaluations = settings
                .max_evaluations
                .unwrap_or(3 * settings.max_iterations);
            opt.set_maxeval(evaluations as u32)?;
            opt.set_maxtime(settings.max_time_s)?;
            opt.set_ftol_rel(settings.objective_tolerance)?;
            opt.set_xtol_rel(1e-10)?;
            let tol = 0.5 * settings.constraint_tolerance;
            if !eq.is_empty() {
                let rows = Rows {
                    problem,
                    structure: problem.jacobian_structure(),
                };
                let maps = eq.clone();
                opt.add_equality_mconstraint(
                    maps.len(),
                    move |r: &mut [f64], x: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
                        rows.fill(&maps, r, x, g)
                    },
                    (),
                    &vec![tol; eq.len()],
                )?;
            }
            if !ineq.is_empty() {
                let rows = Rows {
                    problem,
                    structure: problem.jacobian_structure(),
                };
                let maps = ineq.clone();
                opt.add_inequality_mconstraint(
                    maps.len(),
                    move |r: &mut [f64], x: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
                        rows.fill(&maps, r, x, g)
                    },
                    (),
                    &vec![tol; ineq.len()],
                )?;
            }
            Ok::<(), FailState>(())
        })();
        if let Err(e) = setup {
            return finish(
                problem,
                x0.to_vec(),
                SolveStatus::Failed(format!("nlopt setup: {e:?}")),
                0,
                settings,
                started,
                self.name(),
            );
        }
        let mut x = x0.to_vec();
        // NLopt rejects a start outside the bounds; project it.
        for i in 0..n {
            x[i] = x[i].clamp(xl[i], xu[i]);
        }
        let outcome = opt.optimize(&mut x);
        let evaluations = opt.recover_user_data();
        let claimed = match outcome {
            Ok((SuccessState::Success, _))
            | Ok((SuccessState::FtolReached, _))
            | Ok((SuccessState::XtolReached, _)) => SolveStatus::Converged,
            Ok((SuccessState::MaxEvalReached, _)) => SolveStatus::IterationLimit,
            Ok((SuccessState::MaxTimeReached, _)) => SolveStatus::TimeLimit,
            Ok((s, _)) => SolveStatus::Failed(format!("slsqp: {s:?}")),
            Err((e, _)) => SolveStatus::Failed(format!("slsqp: {e:?}")),
        };
        finish(
            problem,
            x,
            claimed,
            evaluations,
            settings,
            started,
            self.name(),
        )
    }
}
