//! Rigorous proof that an SVM's decision value f stays positive on a whole ball: the cheap path
//! of the query-time test "predicted success and SD(p) >= D_FT" ([`crate::is_deep_success`]).
//! A proven ball skips the search for f's minimum on the sphere, which costs tens of SVM
//! evaluations per offset, so the share of offsets proven here sets the cost of every rho.
//!
//! All bounds are Taylor expansions of f along the rays p + s u (|u| = 1, 0 <= s <= R) whose
//! lower-order terms come exactly from the support vectors at p, where the learner's large
//! cancelling weights (C = 1000, sum |w| ~ 1e5) cancel, and whose remainder sums |w| times the
//! supremum of a Gaussian's derivative. A kernel along a ray is c exp(-y^2) with c <= 1 and
//! y = sqrt(gamma) (s - a), and its n-th derivative in s is gamma^(n/2) c H_n(y) exp(-y^2) up to
//! sign (H_n the physicists' Hermite polynomials), so the remainder of order n needs
//! sup_y |H_n(y) exp(-y^2)|. The higher the order, the smaller the remainder's R^n once R is
//! small against the kernel width: where D_FT is a few hundredths of the scaled box (most of the
//! P2 and P3 pairs), the third-order remainder alone exceeds f and only orders four and five
//! prove the ball.

use crate::classifier::SvmBoundary;
use crate::offset::norm;
use crate::ScaledPoint;

/// sup_y |H_n(y) exp(-y^2)| for n = 3, 4, 5, rounded up (3.9036, 12 at y = 0, 32.7139).
const HERMITE_SUP: [f64; 3] = [3.91, 12.0, 32.72];

/// The unique entries (i <= j <= k) of a symmetric 3-tensor of order three, each with the number
/// of index permutations it stands for (the weights of its squared Frobenius norm).
const ORDER3: [([usize; 3], f64); 10] = [
    ([0, 0, 0], 1.0),
    ([0, 0, 1], 3.0),
    ([0, 0, 2], 3.0),
    ([0, 1, 1], 3.0),
    ([0, 1, 2], 6.0),
    ([0, 2, 2], 3.0),
    ([1, 1, 1], 1.0),
    ([1, 1, 2], 3.0),
    ([1, 2, 2], 3.0),
    ([2, 2, 2], 1.0),
];

/// As [`ORDER3`], for order four.
const ORDER4: [([usize; 4], f64); 15] = [
    ([0, 0, 0, 0], 1.0),
    ([0, 0, 0, 1], 4.0),
    ([0, 0, 0, 2], 4.0),
    ([0, 0, 1, 1], 6.0),
    ([0, 0, 1, 2], 12.0),
    ([0, 0, 2, 2], 6.0),
    ([0, 1, 1, 1], 4.0),
    ([0, 1, 1, 2], 12.0),
    ([0, 1, 2, 2], 12.0),
    ([0, 2, 2, 2], 4.0),
    ([1, 1, 1, 1], 1.0),
    ([1, 1, 1, 2], 4.0),
    ([1, 1, 2, 2], 6.0),
    ([1, 2, 2, 2], 4.0),
    ([2, 2, 2, 2], 1.0),
];

/// One support vector's distance to a query point and its unweighted kernel there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct KernelTerm {
    pub(crate) distance: f64,
    pub(crate) kernel: f64,
}

/// Bounds of the directional derivatives of order three and four at p, from the weighted kernel
/// moments k_i = w_i exp(-gamma |d_i|^2), d_i = x_i - p: with A = sum k_i, s = sum k_i d_i,
/// M = sum k_i d_i d_i^T and the tensors C, Q of sum k_i d_i^(x3), d_i^(x4),
/// D_u^3 f = 8 gamma^3 C[u,u,u] - 12 gamma^2 s.u and
/// D_u^4 f = 16 gamma^4 Q[u,u,u,u] - 48 gamma^3 M[u,u] + 12 gamma^2 A; each tensor's value on a
/// unit vector is at most its Frobenius norm.
struct DerivativeBounds {
    third: f64,
    fourth: f64,
}

impl SvmBoundary {
    /// Rigorous check that f > 0 on the whole ball of radius R = `radius` around `p`. `f`, `grad`
    /// and `kernels` are what [`Self::value_gradient_and_kernels`] returned at `p`. `false` means
    /// "not proven", not "fails".
    ///
    /// Taylor bounds along every ray, tried in turn, each cheap one first:
    /// - third order, f(p + s u) >= f - |grad f| R + min(lambda_min(H), 0) R^2 / 2 - L3 R^3 / 6,
    ///   with H the Hessian at p and L3 = 3.91 gamma^1.5 sum |w_i|; lambda_min is bounded below
    ///   by Gershgorin's discs and by -|H|_F, whichever is higher. With the wide kernels and
    ///   large weights the learner picks (gamma 2-12, sum |w| ~ 5e4 on P1) the weights cancel in
    ///   H, so this proves 2.4 x as many Monte-Carlo offsets as the second-order bound below;
    /// - fourth and fifth order: the same with the exact third (and fourth) directional
    ///   derivative bounded at p ([`DerivativeBounds`]) and the remainder 12 gamma^2 sum |w| R^4 / 24
    ///   (32.72 gamma^2.5 sum |w| R^5 / 120): they prove the larger balls of P2 and P3;
    /// - second order, f(p + u) >= f - |grad f| R - M R^2 / 2, M bounding the Hessian's norm over
    ///   the ball per support vector; it proves points the others miss where R is large.
    pub(crate) fn positive_on_ball(
        &self,
        p: &ScaledPoint,
        radius: f64,
        f: f64,
        grad: &[f64; 3],
        kernels: &[KernelTerm],
    ) -> bool {
        if f <= 0.0 {
            return false;
        }
        let g = self.hyperparams.gamma;
        let slack = f - norm(grad) * radius;
        if slack <= 0.0 {
            return false;
        }
        let half_r2 = 0.5 * radius * radius;
        let abs_weights: f64 = self.weights.iter().map(|w| w.abs()).sum();
        let third = HERMITE_SUP[0] * g.powf(1.5) * abs_weights * radius.powi(3) / 6.0;
        let second_order = slack + self.hessian_lambda_min_bound(p, kernels).min(0.0) * half_r2;
        if second_order - third > 0.0 {
            return true;
        }
        let d = self.derivative_bounds(p, kernels);
        let cubic = second_order - d.third * radius.powi(3) / 6.0;
        let fourth = HERMITE_SUP[1] * g * g * abs_weights * radius.powi(4) / 24.0;
        if cubic - fourth > 0.0 {
            return true;
        }
        let fifth = HERMITE_SUP[2] * g.powf(2.5) * abs_weights * radius.powi(5) / 120.0;
        if cubic - d.fourth * radius.powi(4) / 24.0 - fifth > 0.0 {
            return true;
        }
        slack - self.hessian_norm_sup_on_ball(radius, kernels) * half_r2 > 0.0
    }

    /// Sum over the support vectors of |w_i| times the largest Hessian norm of its kernel on the
    /// ball of radius `radius` around p.
    ///
    /// The Hessian of exp(-g s), s = |d|^2, has norm 2 g e^{-t} max(1, |2t - 1|) with t = g s.
    /// That factor h(t) falls on [0, 1], rises on [1, 1.5], falls after: its maximum over an
    /// interval is at an end or at t = 1.5. Its exponentials follow from the kernel at p by
    /// exp(-g (r +- R)^2) = exp(-g r^2) exp(-+2 g r R) exp(-g R^2).
    fn hessian_norm_sup_on_ball(&self, radius: f64, kernels: &[KernelTerm]) -> f64 {
        let g = self.hyperparams.gamma;
        let shape = |t: f64| (2.0 * t - 1.0).abs().max(1.0);
        let e_r2 = (-g * radius * radius).exp();
        let mut m = 0.0;
        for (term, w) in kernels.iter().zip(&self.weights) {
            let r = term.distance;
            let cross = (-2.0 * g * r * radius).exp();
            let hi = g * (r + radius).powi(2);
            let mut hmax = term.kernel * cross * e_r2 * shape(hi);
            let lo = if r > radius {
                let lo = g * (r - radius).powi(2);
                // Far vectors: exp(2 g r R) would overflow where the product underflows.
                let e_lo = if cross > f64::MIN_POSITIVE {
                    term.kernel * e_r2 / cross
                } else {
                    (-lo).exp()
                };
                hmax = hmax.max(e_lo * shape(lo));
                lo
            } else {
                hmax = hmax.max(1.0);
                0.0
            };
            if lo < 1.5 && hi > 1.5 {
                hmax = hmax.max(2.0 * (-1.5f64).exp());
            }
            m += 2.0 * g * w.abs() * hmax;
        }
        m
    }

    /// A lower bound of the smallest eigenvalue of f's Hessian at `p`,
    /// H = sum_i w_i k_i (4 gamma^2 d_i d_i^T - 2 gamma I), d_i = x_i - p: the larger of
    /// Gershgorin's bound and -|H|_F.
    fn hessian_lambda_min_bound(&self, p: &ScaledPoint, kernels: &[KernelTerm]) -> f64 {
        let g = self.hyperparams.gamma;
        let mut h = [[0.0; 3]; 3];
        for ((x, w), term) in self.support_vectors.iter().zip(&self.weights).zip(kernels) {
            let k = w * term.kernel;
            let d = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
            for i in 0..3 {
                for j in 0..3 {
                    h[i][j] += k * 4.0 * g * g * d[i] * d[j];
                }
                h[i][i] -= k * 2.0 * g;
            }
        }
        let frobenius = h.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
        let gershgorin = (0..3)
            .map(|i| {
                h[i][i]
                    - (0..3)
                        .filter(|&j| j != i)
                        .map(|j| h[i][j].abs())
                        .sum::<f64>()
            })
            .fold(f64::INFINITY, f64::min);
        gershgorin.max(-frobenius)
    }

    /// Bounds of |D_u^3 f| and |D_u^4 f| at `p` over all unit u, in one pass over the support
    /// vectors.
    fn derivative_bounds(&self, p: &ScaledPoint, kernels: &[KernelTerm]) -> DerivativeBounds {
        let g = self.hyperparams.gamma;
        let mut a = 0.0;
        let mut s = [0.0; 3];
        let mut m = [[0.0; 3]; 3];
        let mut c = [0.0; ORDER3.len()];
        let mut q = [0.0; ORDER4.len()];
        for ((x, w), term) in self.support_vectors.iter().zip(&self.weights).zip(kernels) {
            let k = w * term.kernel;
            let d = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
            a += k;
            for i in 0..3 {
                s[i] += k * d[i];
                for j in 0..3 {
                    m[i][j] += k * d[i] * d[j];
                }
            }
            for (entry, ([i, j, l], _)) in c.iter_mut().zip(&ORDER3) {
                *entry += k * d[*i] * d[*j] * d[*l];
            }
            for (entry, ([i, j, l, n], _)) in q.iter_mut().zip(&ORDER4) {
                *entry += k * d[*i] * d[*j] * d[*l] * d[*n];
            }
        }
        // Frobenius norms: each unique entry counted as often as its index permutations.
        let (c_norm, q_norm) = (frobenius(&c, &ORDER3), frobenius(&q, &ORDER4));
        let m_norm = m.as_flattened().iter().map(|v| v * v).sum::<f64>().sqrt();
        let (g2, g3) = (g * g, g * g * g);
        DerivativeBounds {
            third: 8.0 * g3 * c_norm + 12.0 * g2 * norm(&s),
            fourth: 16.0 * g3 * g * q_norm + 48.0 * g3 * m_norm + 12.0 * g2 * a.abs(),
        }
    }
}

/// Frobenius norm of a symmetric tensor from its unique entries, each counted as often as
/// its index permutations (`table`: index tuple and multiplicity per entry).
fn frobenius<I>(unique: &[f64], table: &[(I, f64)]) -> f64 {
    unique
        .iter()
        .zip(table)
        .map(|(v, (_, n))| n * v * v)
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BoundaryClassifier, DecisionFunction, SvmHyperparams};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The multiplicities are the numbers of index tuples each unique entry stands for.
    #[test]
    fn tensor_multiplicities_count_every_index_tuple() {
        let mut counts3 = [0.0; ORDER3.len()];
        let mut counts4 = [0.0; ORDER4.len()];
        for t in 0..81usize {
            let mut idx = [t % 3, t / 3 % 3, t / 9 % 3, t / 27];
            if t < 27 {
                let mut i3 = [idx[0], idx[1], idx[2]];
                i3.sort();
                let at = ORDER3.iter().position(|(e, _)| *e == i3).unwrap();
                counts3[at] += 1.0;
            }
            idx.sort();
            let at = ORDER4.iter().position(|(e, _)| *e == idx).unwrap();
            counts4[at] += 1.0;
        }
        for (count, (_, n)) in counts3.iter().zip(&ORDER3) {
            assert_eq!(count, n);
        }
        for (count, (_, n)) in counts4.iter().zip(&ORDER4) {
            assert_eq!(count, n);
        }
    }

    /// The remainder constants bound sup |H_n(y) exp(-y^2)| (scanned densely), and barely: the
    /// n-th derivative of exp(-y^2) is (-1)^n H_n(y) exp(-y^2), checked by differences too.
    #[test]
    fn hermite_constants_bound_the_gaussian_derivatives() {
        let hermite = [
            |y: f64| 8.0 * y.powi(3) - 12.0 * y,
            |y: f64| 16.0 * y.powi(4) - 48.0 * y * y + 12.0,
            |y: f64| 32.0 * y.powi(5) - 160.0 * y.powi(3) + 120.0 * y,
        ];
        let gauss = |y: f64| (-y * y).exp();
        for (n, (h, bound)) in hermite.iter().zip(HERMITE_SUP).enumerate() {
            let order = n as i32 + 3;
            let sup = (0..=200_000)
                .map(|i| -10.0 + 1e-4 * f64::from(i))
                .map(|y| (h(y) * gauss(y)).abs())
                .fold(0.0, f64::max);
            assert!(
                sup <= bound && bound <= 1.003 * sup,
                "n {order}: {sup} vs {bound}"
            );
            // Central differences of order `order` at a few points.
            let step = 1e-2;
            for y in [-1.3, -0.4, 0.2, 0.9, 2.1] {
                let fd: f64 = (0..=order)
                    .map(|k| {
                        let binom =
                            (0..k).fold(1.0, |b, j| b * f64::from(order - j) / f64::from(j + 1));
                        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                        sign * binom * gauss(y + step * (f64::from(order) / 2.0 - f64::from(k)))
                    })
                    .sum::<f64>()
                    / step.powi(order);
                let exact = if order % 2 == 0 { 1.0 } else { -1.0 } * h(y) * gauss(y);
                assert!(
                    (fd - exact).abs() < 1e-2 * (1.0 + exact.abs()),
                    "n {order} at {y}: {fd} vs {exact}"
                );
            }
        }
    }

    /// The derivative bounds hold: central differences of f along random directions stay
    /// within them.
    #[test]
    fn derivative_bounds_cover_the_directional_derivatives() {
        let (svm, mut rng) = slab_svm();
        let mut kernels = Vec::new();
        let h = 1e-2;
        for _ in 0..300 {
            let p = random_point(&mut rng, [0.5, 0.8, 0.8]);
            svm.value_gradient_and_kernels(&p, &mut kernels);
            let bounds = svm.derivative_bounds(&p, &kernels);
            let u = random_unit(&mut rng);
            let f = |s: f64| svm.value(&[p[0] + s * u[0], p[1] + s * u[1], p[2] + s * u[2]]);
            let d3 = (f(2.0 * h) - 2.0 * f(h) + 2.0 * f(-h) - f(-2.0 * h)) / (2.0 * h.powi(3));
            let d4 =
                (f(2.0 * h) - 4.0 * f(h) + 6.0 * f(0.0) - 4.0 * f(-h) + f(-2.0 * h)) / h.powi(4);
            // The differences carry O(h^2) truncation error of the next derivatives' size.
            assert!(
                d3.abs() <= 1.01 * bounds.third + 1.0,
                "{d3} vs {}",
                bounds.third
            );
            assert!(
                d4.abs() <= 1.01 * bounds.fourth + 10.0,
                "{d4} vs {}",
                bounds.fourth
            );
        }
    }

    /// Wide kernels with large, cancelling weights (the learner's usual fit on overlapping
    /// labels: C = 1000, gamma 2): wherever the ball test claims f > 0 on a ball, no point of
    /// the ball, sampled densely on its sphere and inside it, has f <= 0; it proves most points
    /// that are at least twice the radius deep by the first-order bound, and at the largest
    /// radius the higher orders prove far more than the third order alone.
    #[test]
    fn ball_proof_is_rigorous_and_proves_most_deep_points() {
        let (svm, mut rng) = slab_svm();
        let abs_weights: f64 = svm.weights.iter().map(|w| w.abs()).sum();
        eprintln!(
            "{} support vectors, sum |w| {abs_weights:.0}",
            svm.weights.len()
        );
        assert!(abs_weights > 1e4, "sum |w| {abs_weights}");
        let mut kernels = Vec::new();
        let (mut proven, mut deep) = (0, 0);
        for radius in [0.005, 0.02, 0.06] {
            let (mut proven_here, mut third_order_here) = (0, 0);
            for _ in 0..3000 {
                let p = random_point(&mut rng, [0.5, 0.8, 0.8]);
                let (f, g) = svm.value_gradient_and_kernels(&p, &mut kernels);
                assert_eq!((f, g), svm.value_and_gradient(&p));
                let is_deep = f - 2.0 * norm(&g) * radius > 0.0;
                deep += usize::from(is_deep);
                third_order_here += usize::from(third_order_proves(&svm, &p, radius, &kernels));
                if !svm.positive_on_ball(&p, radius, f, &g, &kernels) {
                    continue;
                }
                proven += usize::from(is_deep);
                proven_here += 1;
                for _ in 0..200 {
                    let u = random_unit(&mut rng);
                    let s = radius
                        * if rng.gen_bool(0.5) {
                            1.0
                        } else {
                            rng.gen_range(0.0..1.0)
                        };
                    let q = [p[0] + s * u[0], p[1] + s * u[1], p[2] + s * u[2]];
                    assert!(
                        svm.value(&q) > 0.0,
                        "proven at {p:?} (R {radius}), f <= 0 at {q:?}"
                    );
                }
            }
            eprintln!("R {radius}: {proven_here} proven, {third_order_here} by the third order");
            if radius == 0.06 {
                assert!(
                    proven_here >= 2 * third_order_here,
                    "{proven_here} vs {third_order_here}"
                );
            }
        }
        assert!(
            proven as f64 >= 0.8 * deep as f64,
            "{proven} of {deep} deep points proven"
        );
    }

    /// What the proof gave with its third-order bound alone (before the higher orders).
    fn third_order_proves(
        svm: &SvmBoundary,
        p: &ScaledPoint,
        radius: f64,
        kernels: &[KernelTerm],
    ) -> bool {
        let (f, grad) = svm.value_and_gradient(p);
        let g = svm.hyperparams.gamma;
        let abs_weights: f64 = svm.weights.iter().map(|w| w.abs()).sum();
        let third = HERMITE_SUP[0] * g.powf(1.5) * abs_weights * radius.powi(3) / 6.0;
        f > 0.0
            && f - norm(&grad) * radius
                + svm.hessian_lambda_min_bound(p, kernels).min(0.0) * 0.5 * radius * radius
                - third
                > 0.0
    }

    /// An SVM on a slanted thin slab with 5% of the labels flipped, like overlapping rollout
    /// labels, and the generator that drew it.
    fn slab_svm() -> (SvmBoundary, ChaCha8Rng) {
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let pts: Vec<ScaledPoint> = (0..300)
            .map(|_| random_point(&mut rng, [1.0, 1.0, 1.0]))
            .collect();
        let labels: Vec<bool> = pts
            .iter()
            .map(|p| {
                let inside =
                    (p[0] - 0.3 * p[2]).powi(2) / 0.04 + p[1] * p[1] / 0.3 + p[2] * p[2] < 1.0;
                inside != rng.gen_bool(0.05)
            })
            .collect();
        let h = SvmHyperparams {
            gamma: 2.0,
            c: 1000.0,
        };
        let BoundaryClassifier::Svm(svm) = BoundaryClassifier::fit(&pts, &labels, h, 1e-3).unwrap()
        else {
            panic!("both labels present")
        };
        (svm, rng)
    }

    fn random_point(rng: &mut ChaCha8Rng, half_widths: [f64; 3]) -> ScaledPoint {
        half_widths.map(|w| rng.gen_range(-w..w))
    }

    fn random_unit(rng: &mut ChaCha8Rng) -> [f64; 3] {
        let u = random_point(rng, [1.0, 1.0, 1.0]);
        let n = norm(&u);
        u.map(|v| v / n)
    }
}
