//! The vendored NLopt (`vendor/nlopt`) computes SLSQP's least-squares subproblem with kernels
//! that run four independent dot products at a time, and builds at -O3. Both are meant to give
//! the very bits of upstream NLopt 2.9.1. The reference fingerprints below were recorded with
//! the crates.io `nlopt` 0.8.1 (upstream NLopt 2.9.1, its own build flags) running this same
//! program (2026-12-17): reversing the order of one Householder dot product changes all three
//! fingerprints (tried). The dual values only choose NNLS's next column, so a change in their
//! rounding shows here only if it changes a choice (reversing their order did not, on this
//! program); the planner's bit-identical plans cover them too (`vendor/nlopt/VENDORED.md`).
//! The sizes exercise the four-wide blocks and their remainders; NNLS adds and deletes columns,
//! and the equality rows take LSEI's Householder path.

#[path = "support/kernel_program.rs"]
mod kernel_program;

use kernel_program::{fingerprint, solve, KernelProgram};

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
