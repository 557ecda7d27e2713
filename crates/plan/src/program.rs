//! A trajectory program: minimise T over the decision vector subject to a list of constraint
//! groups. This is the NLP one refinement stage (or the no-sequencing baseline) hands a solver.

use std::sync::{Arc, Mutex};

use crate::groups::ConstraintGroup;
use crate::nlp::NlpProblem;
use crate::parametrisation::{DecisionLayout, Parametrisation, DOF};

/// Box bounds of the decision vector.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableBounds {
    /// |c_ik| <= this for every block variable (a joint displacement in rad or m), within
    /// the parametrisation's own bounds ([`DecisionLayout::block_bounds`]).
    pub coefficient_abs: f64,
    pub duration_s: [f64; 2],
    pub sg_mps: [f64; 2],
}

/// What a program minimises.
#[derive(Debug, Clone, PartialEq)]
pub enum Objective {
    /// T, the paper's objective in every stage.
    Duration,
    /// sum_i w_i (x_i - target_i)^2: the feasibility phase of stage 5, which looks for the
    /// collision-free point nearest the previous stage's result before T is minimised again.
    Proximal { target: Vec<f64>, weights: Vec<f64> },
}

pub struct TrajectoryProgram {
    pub layout: DecisionLayout,
    pub groups: Vec<Arc<dyn ConstraintGroup>>,
    bounds: VariableBounds,
    objective: Objective,
    row_offsets: Vec<usize>,
    /// Per group, per row: the structural columns.
    sparsity: Vec<Vec<Vec<usize>>>,
    /// The last decision vector evaluated and what was computed there.
    cache: Mutex<EvaluationCache>,
}

/// Both solvers ask for the rows and the Jacobian at the same x in separate calls (Ipopt's
/// eval_g then eval_jac_g; SLSQP once per constraint block, i.e. twice per x), and every row
/// needs the kinematics of its samples: the program evaluates each x once and serves the
/// repeated calls from here.
#[derive(Default)]
struct EvaluationCache {
    x: Vec<f64>,
    values: Option<Vec<f64>>,
    jacobian: Option<Vec<f64>>,
    /// Scratch for one group's dense Jacobian.
    dense: Vec<f64>,
}

impl EvaluationCache {
    fn at(&mut self, x: &[f64]) {
        if self.x != x {
            self.x.clear();
            self.x.extend_from_slice(x);
            self.values = None;
            self.jacobian = None;
        }
    }
}

impl TrajectoryProgram {
    pub fn new(
        layout: DecisionLayout,
        groups: Vec<Arc<dyn ConstraintGroup>>,
        bounds: VariableBounds,
    ) -> Self {
        let mut row_offsets = vec![0];
        for g in &groups {
            row_offsets.push(row_offsets.last().unwrap() + g.num_rows());
        }
        let sparsity = groups.iter().map(|g| g.sparsity()).collect();
        Self {
            layout,
            groups,
            bounds,
            objective: Objective::Duration,
            row_offsets,
            sparsity,
            cache: Mutex::default(),
        }
    }

    /// The same rows with another objective.
    pub fn with_objective(mut self, objective: Objective) -> Self {
        self.objective = objective;
        self
    }

    pub fn group_names(&self) -> Vec<String> {
        self.groups.iter().map(|g| g.name().to_string()).collect()
    }

    /// Largest row violation of each group at x.
    pub fn group_violations(&self, x: &[f64]) -> Vec<(String, f64)> {
        self.groups
            .iter()
            .map(|g| {
                let m = g.num_rows();
                let (mut lo, mut hi, mut v) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
                g.bounds(&mut lo, &mut hi);
                g.evaluate(x, &mut v, None);
                (
                    g.name().to_string(),
                    crate::groups::bound_violation(&v, &lo, &hi),
                )
            })
            .collect()
    }
}

impl NlpProblem for TrajectoryProgram {
    fn num_variables(&self) -> usize {
        self.layout.len()
    }

    fn variable_bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        let l = &self.layout;
        l.block_bounds(self.bounds.coefficient_abs, lower, upper);
        lower[l.duration()] = self.bounds.duration_s[0];
        upper[l.duration()] = self.bounds.duration_s[1];
        lower[l.t1()] = 0.0;
        upper[l.t1()] = self.bounds.duration_s[1];
        lower[l.t2()] = 0.0;
        upper[l.t2()] = self.bounds.duration_s[1];
        lower[l.sg()] = self.bounds.sg_mps[0];
        upper[l.sg()] = self.bounds.sg_mps[1];
    }

    fn objective(&self, x: &[f64]) -> f64 {
        match &self.objective {
            Objective::Duration => x[self.layout.duration()],
            Objective::Proximal { target, weights } => x
                .iter()
                .zip(target.iter().zip(weights))
                .map(|(v, (t, w))| w * (v - t) * (v - t))
                .sum(),
        }
    }

    fn objective_gradient(&self, x: &[f64], gradient: &mut [f64]) {
        match &self.objective {
            Objective::Duration => {
                gradient.fill(0.0);
                gradient[self.layout.duration()] = 1.0;
            }
            Objective::Proximal { target, weights } => {
                for (i, g) in gradient.iter_mut().enumerate() {
                    *g = 2.0 * weights[i] * (x[i] - target[i]);
                }
            }
        }
    }

    fn num_constraints(&self) -> usize {
        *self.row_offsets.last().unwrap()
    }

    fn constraint_bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        for (k, g) in self.groups.iter().enumerate() {
            let (a, b) = (self.row_offsets[k], self.row_offsets[k + 1]);
            g.bounds(&mut lower[a..b], &mut upper[a..b]);
        }
    }

    fn constraints(&self, x: &[f64], values: &mut [f64]) {
        let mut cache = self.cache.lock().unwrap_or_else(|p| p.into_inner());
        cache.at(x);
        if let Some(v) = &cache.values {
            values.copy_from_slice(v);
            return;
        }
        for (k, g) in self.groups.iter().enumerate() {
            let (a, b) = (self.row_offsets[k], self.row_offsets[k + 1]);
            g.evaluate(x, &mut values[a..b], None);
        }
        cache.values = Some(values.to_vec());
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        let mut s = Vec::new();
        for (k, g) in self.groups.iter().enumerate() {
            for r in 0..g.num_rows() {
                for &c in &self.sparsity[k][r] {
                    s.push((self.row_offsets[k] + r, c));
                }
            }
        }
        s
    }

    fn jacobian_values(&self, x: &[f64], values: &mut [f64]) {
        let mut guard = self.cache.lock().unwrap_or_else(|p| p.into_inner());
        let cache = &mut *guard;
        cache.at(x);
        if let Some(j) = &cache.jacobian {
            values.copy_from_slice(j);
            return;
        }
        let n = self.layout.len();
        let mut rows = vec![0.0; self.num_constraints()];
        let mut at = 0;
        for (k, g) in self.groups.iter().enumerate() {
            let (a, b) = (self.row_offsets[k], self.row_offsets[k + 1]);
            let m = b - a;
            cache.dense.resize(m * n, 0.0);
            let dense = &mut cache.dense[..m * n];
            g.evaluate(x, &mut rows[a..b], Some(dense));
            for r in 0..m {
                for &c in &self.sparsity[k][r] {
                    values[at] = dense[r * n + c];
                    at += 1;
                }
            }
        }
        cache.values = Some(rows);
        cache.jacobian = Some(values.to_vec());
    }

    /// The control points of each DOF with B-splines; none for the paper's polynomials, whose
    /// every coefficient acts at every instant.
    fn column_blocks(&self) -> Vec<std::ops::Range<usize>> {
        match self.layout.parametrisation() {
            Parametrisation::Paper(_) => Vec::new(),
            Parametrisation::Flat(_) => (0..DOF)
                .map(|d| self.layout.coefficients(d))
                .filter(|r| !r.is_empty())
                .collect(),
        }
    }
}
