//! NLopt's SLSQP (the vendored copy, `vendor/nlopt/VENDORED.md`) on the kernel test's program at
//! the size of the flat parametrisation's programs (110 variables, 1300 inequality rows) and at
//! 60 x 400, one core. No baseline runs in the same process: upstream NLopt cannot be linked
//! beside the vendored copy, so the before/after figures come from binaries built at the two
//! commits (`VENDORED.md`); every run here checks that it computed the same bits as upstream.

use criterion::{black_box, criterion_group, criterion_main, Criterion};

#[path = "../tests/support/kernel_program.rs"]
mod kernel_program;

use kernel_program::{fingerprint, solve, KernelProgram};

fn slsqp(c: &mut Criterion) {
    let mut group = c.benchmark_group("slsqp");
    group.sample_size(10);
    // (n, inequality rows, upstream NLopt 2.9.1's fingerprint: tests/slsqp_kernels.rs)
    for (n, m, upstream) in [
        (60, 400, 0xccf5_35fe_7724_c8abu64),
        (110, 1300, 0x096f_5ceb_e415_589d),
    ] {
        let program = KernelProgram::new(n, m);
        let (x, f, _) = solve(&program);
        assert_eq!(
            fingerprint(&x, f),
            upstream,
            "{n} x {m}: not upstream's bits"
        );
        group.bench_function(format!("{n}x{m}"), |b| {
            b.iter(|| black_box(solve(&program)))
        });
    }
    group.finish();
}

criterion_group!(benches, slsqp);
criterion_main!(benches);
