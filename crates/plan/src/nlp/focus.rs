//! A narrower Jacobian structure for Ipopt: the entries that can be non-zero near one point.
//!
//! Why: with B-spline trajectories a row sampled at a fraction of [T1, T2] may touch any
//! control point of its DOFs as T1, T2 and T move, so its structural columns are every control
//! point, while at one timing it touches four per DOF. MUMPS factors the declared structure,
//! and the grasp-window rows declared that way made one dense front (292k doubles of factor for
//! 70k Jacobian non-zeros; 95% of Ipopt's time on flat case 2 in the search direction: plan
//! README, "Planning time"). The focus keeps, per row and column block, the columns within a
//! margin of those non-zero at the point. Every Jacobian evaluation checks the entries left
//! out; a non-negligible one means the iterate has moved out of the focus, and the backend ends
//! that run and starts again from its last iterate with a structure focused there.

use std::collections::HashMap;

use super::NlpProblem;

/// Columns kept on each side of a row's non-zero columns within a block: two control points
/// let a sample drift two knot spans before the structure has to be rebuilt.
pub(crate) const FOCUS_MARGIN: usize = 2;

/// Partials at most this large count as zero. The B-spline terms that vanish analytically
/// come out as rounding, 1e-20 to 1e-17 (measured on flat case 2), and would otherwise end
/// every solve after one iteration; leaving out a partial this small moves a linearised row by
/// 1e-10 per unit step, four orders below the constraint tolerance.
const NEGLIGIBLE: f64 = 1e-10;

/// A subset of a problem's full Jacobian structure (indices into it, in its order).
pub(crate) struct Focus {
    kept: Vec<usize>,
    left_out: Vec<usize>,
}

impl Focus {
    /// The structure near `x`, or `None` when the problem declares no column blocks or the
    /// focus would keep every entry.
    pub(crate) fn near(
        problem: &dyn NlpProblem,
        full: &[(usize, usize)],
        x: &[f64],
        margin: usize,
    ) -> Option<Self> {
        let blocks = problem.column_blocks();
        if blocks.is_empty() {
            return None;
        }
        let mut block_of = vec![None; problem.num_variables()];
        for (b, range) in blocks.iter().enumerate() {
            for c in range.clone() {
                block_of[c] = Some(b);
            }
        }
        let mut values = vec![0.0; full.len()];
        problem.jacobian_values(x, &mut values);
        // Per (row, block): the first and last column with a non-negligible partial at x.
        let mut span: HashMap<(usize, usize), (usize, usize)> = HashMap::new();
        for (&(r, c), &v) in full.iter().zip(&values) {
            if let (Some(b), true) = (block_of[c], v.abs() > NEGLIGIBLE) {
                let e = span.entry((r, b)).or_insert((c, c));
                e.0 = e.0.min(c);
                e.1 = e.1.max(c);
            }
        }
        let (mut kept, mut left_out) = (Vec::new(), Vec::new());
        for (k, &(r, c)) in full.iter().enumerate() {
            // Columns outside every block, and blocks a row does not touch at x at all (its
            // dependence may appear anywhere), stay whole.
            let keep = block_of[c].is_none_or(|b| {
                span.get(&(r, b))
                    .is_none_or(|&(lo, hi)| c + margin >= lo && c <= hi + margin)
            });
            if keep {
                kept.push(k);
            } else {
                left_out.push(k);
            }
        }
        (!left_out.is_empty()).then_some(Self { kept, left_out })
    }

    /// The structure Ipopt sees: the kept entries of `full`.
    pub(crate) fn structure(&self, full: &[(usize, usize)]) -> Vec<(usize, usize)> {
        self.kept.iter().map(|&k| full[k]).collect()
    }

    /// Copies the kept entries of a full Jacobian into `focused`; true when an entry left out
    /// is not negligible (the focus no longer holds at this point).
    pub(crate) fn gather(&self, full_values: &[f64], focused: &mut [f64]) -> bool {
        for (out, &k) in focused.iter_mut().zip(&self.kept) {
            *out = full_values[k];
        }
        // A non-finite partial is no rounding either: the run stops, and once the refocusing
        // is used up the full structure shows it to Ipopt, which rejects the point.
        self.left_out.iter().any(|&k| {
            let v = full_values[k];
            !v.is_finite() || v.abs() > NEGLIGIBLE
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nlp::NlpSolver;

    /// Rows r = 0..3 of g_r(x) = x_r * x_{r+1} + x_6 over one block of six columns (0..6) and
    /// one free column (6): structurally every row depends on the whole block.
    struct Banded;

    impl NlpProblem for Banded {
        fn num_variables(&self) -> usize {
            7
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(-10.0);
            u.fill(10.0);
        }
        fn objective(&self, _x: &[f64]) -> f64 {
            0.0
        }
        fn objective_gradient(&self, _x: &[f64], g: &mut [f64]) {
            g.fill(0.0);
        }
        fn num_constraints(&self) -> usize {
            3
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(0.0);
            u.fill(0.0);
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            for (r, v) in g.iter_mut().enumerate() {
                *v = x[r] * x[r + 1] + x[6];
            }
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            (0..3).flat_map(|r| (0..7).map(move |c| (r, c))).collect()
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            v.fill(0.0);
            for r in 0..3 {
                v[r * 7 + r] = x[r + 1];
                v[r * 7 + r + 1] = x[r];
                v[r * 7 + 6] = 1.0;
            }
        }
        fn column_blocks(&self) -> Vec<std::ops::Range<usize>> {
            let block = 0..6;
            vec![block]
        }
    }

    #[test]
    fn the_focus_keeps_the_margin_around_each_rows_non_zeros_and_detects_leaving_it() {
        let full = Banded.jacobian_structure();
        let x = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.0];
        let focus = Focus::near(&Banded, &full, &x, 1).expect("a narrower structure");
        // Row 0 touches columns 0, 1: keeps 0..=2 and the free column; row 1: 0..=3; row 2: 1..=4.
        let expected: Vec<(usize, usize)> = [(0, 0..3), (1, 0..4), (2, 1..5)]
            .into_iter()
            .flat_map(|(r, cols)| cols.map(move |c| (r, c)).chain([(r, 6)]))
            .collect();
        assert_eq!(focus.structure(&full), expected);
        let mut full_values = vec![0.0; full.len()];
        let mut focused = vec![0.0; expected.len()];
        Banded.jacobian_values(&x, &mut full_values);
        assert!(!focus.gather(&full_values, &mut focused));
        for (v, &(r, c)) in focused.iter().zip(&focus.structure(&full)) {
            assert_eq!(*v, full_values[r * 7 + c]);
        }
        // A partial that appears outside the focus is reported, rounding is not.
        full_values[2 * 7 + 5] = 1e-17;
        assert!(!focus.gather(&full_values, &mut focused));
        full_values[2 * 7 + 5] = 1e-6;
        assert!(focus.gather(&full_values, &mut focused));
        full_values[2 * 7 + 5] = f64::NAN;
        assert!(focus.gather(&full_values, &mut focused));
        // A margin as wide as the block keeps everything: no focus.
        assert!(Focus::near(&Banded, &full, &x, 6).is_none());
    }

    /// min (t - 4.3)^2 + 0.01 |w|^2 s.t. sum_i B(t - i) w_i = 1 with the bump
    /// B(u) = (1 - u^2)^2 on |u| < 1: the row touches the two w_i next to t, so as t travels
    /// from 0.5 to 4.3 its non-zeros leave any focus taken at the start.
    struct MovingBump;

    fn bump(u: f64) -> (f64, f64) {
        if u.abs() < 1.0 {
            let a = 1.0 - u * u;
            (a * a, -4.0 * u * a)
        } else {
            (0.0, 0.0)
        }
    }

    impl NlpProblem for MovingBump {
        fn num_variables(&self) -> usize {
            7
        }
        fn variable_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l.fill(-10.0);
            u.fill(10.0);
        }
        fn objective(&self, x: &[f64]) -> f64 {
            (x[6] - 4.3).powi(2) + 0.01 * x[..6].iter().map(|w| w * w).sum::<f64>()
        }
        fn objective_gradient(&self, x: &[f64], g: &mut [f64]) {
            for i in 0..6 {
                g[i] = 0.02 * x[i];
            }
            g[6] = 2.0 * (x[6] - 4.3);
        }
        fn num_constraints(&self) -> usize {
            1
        }
        fn constraint_bounds(&self, l: &mut [f64], u: &mut [f64]) {
            l[0] = 1.0;
            u[0] = 1.0;
        }
        fn constraints(&self, x: &[f64], g: &mut [f64]) {
            g[0] = (0..6).map(|i| bump(x[6] - i as f64).0 * x[i]).sum();
        }
        fn jacobian_structure(&self) -> Vec<(usize, usize)> {
            (0..7).map(|c| (0, c)).collect()
        }
        fn jacobian_values(&self, x: &[f64], v: &mut [f64]) {
            v[6] = 0.0;
            for i in 0..6 {
                let (b, db) = bump(x[6] - i as f64);
                v[i] = b;
                v[6] += db * x[i];
            }
        }
        fn column_blocks(&self) -> Vec<std::ops::Range<usize>> {
            let block = 0..6;
            vec![block]
        }
    }

    #[test]
    fn ipopt_refocuses_when_the_rows_dependence_moves_along_its_block() {
        let x0 = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5];
        let full = MovingBump.jacobian_structure();
        let start = Focus::near(&MovingBump, &full, &x0, FOCUS_MARGIN).expect("a focus");
        // At t = 0.5 the row touches w_0 and w_1: w_4 and w_5 are left out.
        assert_eq!(
            start.structure(&full),
            vec![(0, 0), (0, 1), (0, 2), (0, 3), (0, 6)]
        );
        let solution = crate::nlp::IpoptSolver.solve(&MovingBump, &x0, &Default::default());
        assert!(solution.converged(), "{:?}", solution.status);
        let x = &solution.x;
        let mut g = [0.0];
        MovingBump.constraints(x, &mut g);
        assert!((g[0] - 1.0).abs() < 1e-6, "row {}", g[0]);
        // Stationarity of the Lagrangian with every partial, the ones the start's focus lacked
        // included: grad f = lambda grad g.
        let (mut gf, mut gg) = ([0.0; 7], [0.0; 7]);
        MovingBump.objective_gradient(x, &mut gf);
        MovingBump.jacobian_values(x, &mut gg);
        let lambda = gf[4] / gg[4];
        for c in 0..7 {
            assert!(
                (gf[c] - lambda * gg[c]).abs() < 1e-5,
                "column {c}: {} vs {}",
                gf[c],
                lambda * gg[c]
            );
        }
        assert!((x[6] - 4.3).abs() < 0.05, "t = {}", x[6]);
    }
}
