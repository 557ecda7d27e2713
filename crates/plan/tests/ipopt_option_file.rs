//! Ipopt reads an options file after the options the backend sets, and the file's values win:
//! the backend reads none unless `MOVEGRASP_IPOPT_OPTION_FILE` names one. Its own test binary,
//! since it changes the working directory and the environment of the process.

use plan::nlp::{IpoptSolver, NlpProblem, NlpSolver, SolveStatus, SolverSettings};

/// min (x - 3)^2 + (y - 2)^2 s.t. x + y <= 1: the projection of (3, 2), at (1, 0).
struct HalfPlaneProjection;

impl NlpProblem for HalfPlaneProjection {
    fn num_variables(&self) -> usize {
        2
    }
    fn variable_bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower.fill(-10.0);
        upper.fill(10.0);
    }
    fn objective(&self, x: &[f64]) -> f64 {
        (x[0] - 3.0).powi(2) + (x[1] - 2.0).powi(2)
    }
    fn objective_gradient(&self, x: &[f64], gradient: &mut [f64]) {
        gradient[0] = 2.0 * (x[0] - 3.0);
        gradient[1] = 2.0 * (x[1] - 2.0);
    }
    fn num_constraints(&self) -> usize {
        1
    }
    fn constraint_bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        lower[0] = -1e20;
        upper[0] = 1.0;
    }
    fn constraints(&self, x: &[f64], values: &mut [f64]) {
        values[0] = x[0] + x[1];
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (0, 1)]
    }
    fn jacobian_values(&self, _x: &[f64], values: &mut [f64]) {
        values.fill(1.0);
    }
}

#[test]
fn a_stray_ipopt_opt_is_ignored_and_a_named_one_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ipopt.opt");
    std::fs::write(&file, "max_iter 1\n").unwrap();
    std::env::set_current_dir(dir.path()).unwrap();
    let settings = SolverSettings::default();
    let solve = || IpoptSolver.solve(&HalfPlaneProjection, &[0.0, 0.0], &settings);

    let ignored = solve();
    assert_eq!(ignored.status, SolveStatus::Converged);
    assert!((ignored.x[0] - 1.0).abs() < 1e-6 && ignored.x[1].abs() < 1e-6);
    assert!(ignored.iterations > 1, "{}", ignored.iterations);

    std::env::set_var(plan::nlp::IPOPT_OPTION_FILE_VARIABLE, &file);
    let named = solve();
    std::env::remove_var(plan::nlp::IPOPT_OPTION_FILE_VARIABLE);
    assert_eq!(named.status, SolveStatus::IterationLimit);
    assert_eq!(named.iterations, 1);
}
