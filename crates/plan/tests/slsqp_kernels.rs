//! The vendored NLopt (`vendor/nlopt`) computes SLSQP's least-squares subproblem with kernels
//! that run four independent dot products at a time, and builds at -O3. Both are meant to give
//! the very bits of upstream NLopt 2.9.1. The reference fingerprints below were recorded with
//! the crates.io `nlopt` 0.8.1 (upstream NLopt 2.9.1, its own build flags) running this same
//! program (2026-12-17), so a kernel that reorders a single addition fails here. The sizes
//! exercise the four-wide blocks and their remainders: NNLS adds and deletes columns, and the
//! equality rows take LSEI's and HFTI's Householder paths.

use nlopt::{Algorithm, Nlopt, Target};

/// min sum (x_i - t_i)^2 + 0.1 x_i x_{i+1 mod n}
/// s.t. a_r . x + 0.05 x_{r mod n}^2 <= b_r (r < m), sum x = 0.5, x0 - x1 = 0.2,
/// x2^2 + x3 = 0.5: convex, with t, a, b from a fixed linear congruential stream.
struct KernelProgram {
    n: usize,
    target: Vec<f64>,
    rows: Vec<(Vec<f64>, f64)>,
}

impl KernelProgram {
    fn new(n: usize, inequalities: usize) -> Self {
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

    fn objective(&self, x: &[f64], grad: Option<&mut [f64]>) -> f64 {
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
    fn inequalities(&self, c: &mut [f64], x: &[f64], grad: Option<&mut [f64]>) {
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

    fn equalities(&self, c: &mut [f64], x: &[f64], grad: Option<&mut [f64]>) {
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
fn solve(program: &KernelProgram) -> (Vec<f64>, f64, usize) {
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
fn fingerprint(x: &[f64], objective: f64) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in x.iter().chain(std::iter::once(&objective)) {
        for byte in v.to_bits().to_le_bytes() {
            h ^= u64::from(byte);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

#[test]
fn vendored_slsqp_gives_upstream_nlopts_bits() {
    // (n, inequality rows, upstream's objective bits, evaluations, rows active, fingerprint)
    let references = [
        (
            23,
            157,
            0x4031_f80e_63bd_7790u64,
            10,
            17,
            0xbe4d_7032_6d91_94a8u64,
        ),
        (
            60,
            400,
            0x4048_e808_c2fe_3cda,
            31,
            52,
            0xccf5_35fe_7724_c8ab,
        ),
        (
            110,
            1300,
            0x405f_e42b_67ca_aec5,
            21,
            97,
            0x096f_5ceb_e415_589d,
        ),
    ];
    for (n, m, objective_bits, evaluations, active, reference) in references {
        let program = KernelProgram::new(n, m);
        let (x, objective, used) = solve(&program);
        // The solution itself: feasible, the equalities met, many rows active.
        let mut c = vec![0.0; m];
        program.inequalities(&mut c, &x, None);
        assert!(c.iter().all(|v| *v <= 1e-9), "n {n}: a row violated");
        let mut e = [0.0; 3];
        program.equalities(&mut e, &x, None);
        assert!(e.iter().all(|v| v.abs() <= 1e-9), "n {n}: {e:?}");
        let rows_active = c.iter().filter(|v| v.abs() < 1e-8).count();
        assert_eq!(rows_active, active, "n {n}");
        // And upstream's bits.
        assert_eq!(used, evaluations, "n {n}: evaluations");
        assert_eq!(
            objective.to_bits(),
            objective_bits,
            "n {n}: f = {objective}"
        );
        assert_eq!(fingerprint(&x, objective), reference, "n {n}");
    }
}
