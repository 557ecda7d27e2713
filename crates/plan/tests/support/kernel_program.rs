//! The program the SLSQP kernel test (`tests/slsqp_kernels.rs`) and benchmark
//! (`benches/slsqp.rs`) solve: sized to run every SLSQP kernel of the vendored NLopt on its
//! four-wide blocks and its remainders.

use nlopt::{Algorithm, Nlopt, Target};

/// min sum (x_i - t_i)^2 + 0.1 x_i x_{i+1 mod n}
/// s.t. a_r . x + 0.05 x_{r mod n}^2 <= b_r (r < m), sum x = 0.5, x0 - x1 = 0.2,
/// x2^2 + x3 = 0.5: convex, with t, a, b from a fixed linear congruential stream.
pub struct KernelProgram {
    n: usize,
    target: Vec<f64>,
    rows: Vec<(Vec<f64>, f64)>,
}

impl KernelProgram {
    pub fn new(n: usize, inequalities: usize) -> Self {
        let mut state: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        };
        let target = (0..n).map(|_| 2.0 * next()).collect();
        let rows = (0..inequalities)
            .map(|_| {
                let a: Vec<f64> = (0..n).map(|_| next()).collect();
                (a, 1.0 + 0.5 * next())
            })
            .collect();
        Self { n, target, rows }
    }

    pub fn objective(&self, x: &[f64], grad: Option<&mut [f64]>) -> f64 {
        let n = self.n;
        let mut f = 0.0;
        for i in 0..n {
            let d = x[i] - self.target[i];
            f += d * d + 0.1 * x[i] * x[(i + 1) % n];
        }
        if let Some(g) = grad {
            for i in 0..n {
                g[i] = 2.0 * (x[i] - self.target[i]) + 0.1 * (x[(i + 1) % n] + x[(i + n - 1) % n]);
            }
        }
        f
    }

    /// In NLopt's c(x) <= 0 form.
    pub fn inequalities(&self, c: &mut [f64], x: &[f64], grad: Option<&mut [f64]>) {
        let n = self.n;
        for (r, (a, b)) in self.rows.iter().enumerate() {
            let k = r % n;
            c[r] = a.iter().zip(x).map(|(ai, xi)| ai * xi).sum::<f64>() + 0.05 * x[k] * x[k] - b;
        }
        if let Some(g) = grad {
            for (r, (a, _)) in self.rows.iter().enumerate() {
                let row = &mut g[r * n..(r + 1) * n];
                row.copy_from_slice(a);
                row[r % n] += 0.1 * x[r % n];
            }
        }
    }

    pub fn equalities(&self, c: &mut [f64], x: &[f64], grad: Option<&mut [f64]>) {
        let n = self.n;
        c[0] = x.iter().sum::<f64>() - 0.5;
        c[1] = x[0] - x[1] - 0.2;
        c[2] = x[2] * x[2] + x[3] - 0.5;
        if let Some(g) = grad {
            g.fill(0.0);
            g[..n].fill(1.0);
            g[n] = 1.0;
            g[n + 1] = -1.0;
            g[2 * n + 2] = 2.0 * x[2];
            g[2 * n + 3] = 1.0;
        }
    }
}

/// SLSQP from x = 0 (ftol_rel 1e-8, row tolerances 1e-10): x, objective, evaluations.
pub fn solve(program: &KernelProgram) -> (Vec<f64>, f64, usize) {
    let n = program.n;
    let m = program.rows.len();
    let evaluations = std::cell::Cell::new(0usize);
    let mut opt = Nlopt::new(
        Algorithm::Slsqp,
        n,
        |x: &[f64], g: Option<&mut [f64]>, _: &mut ()| {
            evaluations.set(evaluations.get() + 1);
            program.objective(x, g)
        },
        Target::Minimize,
        (),
    );
    opt.add_inequality_mconstraint(
        m,
        |c: &mut [f64], x: &[f64], g: Option<&mut [f64]>, _: &mut ()| program.inequalities(c, x, g),
        (),
        &vec![1e-10; m],
    )
    .unwrap();
    opt.add_equality_mconstraint(
        3,
        |c: &mut [f64], x: &[f64], g: Option<&mut [f64]>, _: &mut ()| program.equalities(c, x, g),
        (),
        &[1e-10; 3],
    )
    .unwrap();
    opt.set_ftol_rel(1e-8).unwrap();
    opt.set_maxeval(500).unwrap();
    let mut x = vec![0.0; n];
    let (_, objective) = opt
        .optimize(&mut x)
        .unwrap_or_else(|(state, f)| panic!("SLSQP ended {state:?} at f = {f}"));
    (x, objective, evaluations.get())
}

/// FNV-1a over the IEEE-754 bits of x and the objective.
pub fn fingerprint(x: &[f64], objective: f64) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in x.iter().chain(std::iter::once(&objective)) {
        for byte in v.to_bits().to_le_bytes() {
            h ^= u64::from(byte);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}
