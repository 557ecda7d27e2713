//! Success depth SD(p): the distance, in the scaled offset space, from a predicted success p to the
//! grasping success boundary {f = 0} (paper Sec. IV-B).
//!
//! The distance is a global minimum over a curved surface, so it is found from several starts:
//! boundary crossings along rays (down the gradient, along the six axes and toward the nearest known
//! failures), each refined to the closest boundary point by tangent-plane projection steps. The
//! smallest refined distance is SD.

use crate::classifier::{BoundaryClassifier, DecisionFunction, SvmBoundary};
use crate::offset::{dist2, norm};
use crate::ScaledPoint;

const BISECTION_TOLERANCE: f64 = 1e-9;
const MAX_STEP: f64 = 0.08;
const MIN_STEP: f64 = 0.004;
/// Rays that never cross the boundary are followed this far (the box diagonal, 2 sqrt(3)).
const MAX_RAY_LENGTH: f64 = 3.5;
/// Known failures whose direction is tried as a ray.
const FAILURE_RAYS: usize = 4;

/// SD(p) for a predicted success (`None` when f(p) < 0). `failures` are points known to lie on the
/// failure side (e.g. the failure-side support vectors); rays toward the nearest ones catch
/// boundary sheets that the local rays miss. `None` is also returned when no ray meets the
/// boundary (the success region reaches past every ray).
pub fn success_depth<F: DecisionFunction + ?Sized>(
    f: &F,
    p: &ScaledPoint,
    failures: &[ScaledPoint],
) -> Option<f64> {
    let (f0, g0) = f.value_and_gradient(p);
    if f0 < 0.0 {
        return None;
    }
    if f0 == 0.0 {
        return Some(0.0);
    }
    let mut rays: Vec<([f64; 3], f64)> = Vec::with_capacity(7 + FAILURE_RAYS);
    let gn = norm(&g0);
    if gn > 0.0 {
        rays.push(([-g0[0] / gn, -g0[1] / gn, -g0[2] / gn], MAX_RAY_LENGTH));
    }
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            let mut d = [0.0; 3];
            d[axis] = sign;
            rays.push((d, MAX_RAY_LENGTH));
        }
    }
    let mut nearest: Vec<(f64, &ScaledPoint)> = failures.iter().map(|q| (dist2(p, q), q)).collect();
    nearest.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (d2, q) in nearest.into_iter().take(FAILURE_RAYS) {
        let len = d2.sqrt();
        if len > 0.0 {
            let d = [
                (q[0] - p[0]) / len,
                (q[1] - p[1]) / len,
                (q[2] - p[2]) / len,
            ];
            rays.push((d, len * 1.05));
        }
    }
    let mut best = f64::INFINITY;
    for (dir, len) in rays {
        if let Some(q) = first_crossing(f, p, &dir, len.min(MAX_RAY_LENGTH)) {
            let q = refine_closest(f, p, q);
            best = best.min(dist2(p, &q).sqrt());
        }
    }
    best.is_finite().then_some(best)
}

/// First point of f = 0 along p + t dir, t in (0, max_len], by marching (steps from the linear
/// estimate f / |df/dt|, clamped) and bisection.
fn first_crossing<F: DecisionFunction + ?Sized>(
    f: &F,
    p: &ScaledPoint,
    dir: &[f64; 3],
    max_len: f64,
) -> Option<ScaledPoint> {
    let at = |t: f64| [p[0] + t * dir[0], p[1] + t * dir[1], p[2] + t * dir[2]];
    let mut t = 0.0;
    loop {
        let (fv, g) = f.value_and_gradient(&at(t));
        let slope = g[0] * dir[0] + g[1] * dir[1] + g[2] * dir[2];
        let step = if slope < 0.0 {
            (fv / -slope).clamp(MIN_STEP, MAX_STEP)
        } else {
            MAX_STEP
        };
        let t_next = (t + step).min(max_len);
        if f.value(&at(t_next)) < 0.0 {
            let (mut lo, mut hi) = (t, t_next);
            while hi - lo > BISECTION_TOLERANCE {
                let mid = 0.5 * (lo + hi);
                if f.value(&at(mid)) < 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(at(0.5 * (lo + hi)));
        }
        if t_next >= max_len {
            return None;
        }
        t = t_next;
    }
}

/// Newton steps along the gradient onto f = 0.
fn onto_boundary<F: DecisionFunction + ?Sized>(f: &F, mut x: ScaledPoint) -> Option<ScaledPoint> {
    for _ in 0..20 {
        let (fv, g) = f.value_and_gradient(&x);
        let g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if g2 < 1e-24 {
            return None;
        }
        let s = fv / g2;
        for j in 0..3 {
            x[j] -= s * g[j];
        }
        if (s * g2.sqrt()).abs() < 1e-12 {
            return Some(x);
        }
    }
    let fv = f.value(&x);
    (fv.abs() < 1e-8).then_some(x)
}

/// From a boundary point q, move to the boundary point closest to p: project p onto the tangent
/// plane at q, pull that back onto the boundary, accept while the distance shrinks (with step
/// halving), until the move is below tolerance.
fn refine_closest<F: DecisionFunction + ?Sized>(
    f: &F,
    p: &ScaledPoint,
    mut q: ScaledPoint,
) -> ScaledPoint {
    let mut d2 = dist2(p, &q);
    for _ in 0..100 {
        let (_, g) = f.value_and_gradient(&q);
        let gn = norm(&g);
        if gn == 0.0 {
            break;
        }
        let n = [g[0] / gn, g[1] / gn, g[2] / gn];
        let along = (p[0] - q[0]) * n[0] + (p[1] - q[1]) * n[1] + (p[2] - q[2]) * n[2];
        let target = [
            p[0] - along * n[0],
            p[1] - along * n[1],
            p[2] - along * n[2],
        ];
        let mut scale = 1.0;
        let mut moved = false;
        for _ in 0..8 {
            let trial = [
                q[0] + scale * (target[0] - q[0]),
                q[1] + scale * (target[1] - q[1]),
                q[2] + scale * (target[2] - q[2]),
            ];
            if let Some(next) = onto_boundary(f, trial) {
                let nd2 = dist2(p, &next);
                if nd2 < d2 {
                    let step2 = dist2(&q, &next);
                    q = next;
                    d2 = nd2;
                    moved = step2 > 1e-16;
                    break;
                }
            }
            scale *= 0.5;
        }
        if !moved {
            break;
        }
    }
    q
}

/// The query-time test "predicted success and SD(p) >= d_ft", i.e. f > 0 on the whole ball of
/// radius d_ft around p. Proven cheaply for deep points by a Hessian bound; otherwise the minimum
/// of f on the ball's sphere is sought by projected descent from the directions down the gradient
/// and toward the nearest failure-side support vector.
pub fn is_deep_success(classifier: &BoundaryClassifier, p: &ScaledPoint, d_ft: f64) -> bool {
    match classifier {
        BoundaryClassifier::Constant { success } => *success,
        BoundaryClassifier::Svm(svm) => svm_deep_success(svm, p, d_ft),
    }
}

fn svm_deep_success(svm: &SvmBoundary, p: &ScaledPoint, d_ft: f64) -> bool {
    let mut kernels = Vec::with_capacity(svm.support_vectors.len());
    let (f0, g0) = svm.value_gradient_and_kernels(p, &mut kernels);
    if f0 < 0.0 {
        return false;
    }
    if d_ft <= 0.0 {
        return true;
    }
    if svm.positive_on_ball(p, d_ft, f0, &g0, &kernels) {
        return true;
    }
    let mut starts: Vec<[f64; 3]> = Vec::with_capacity(2);
    let gn = norm(&g0);
    if gn > 0.0 {
        starts.push([-g0[0] / gn, -g0[1] / gn, -g0[2] / gn]);
    }
    if let Some(q) = svm
        .support_vectors
        .iter()
        .zip(&svm.weights)
        .filter(|(_, w)| **w < 0.0)
        .map(|(q, _)| q)
        .min_by(|a, b| dist2(p, a).total_cmp(&dist2(p, b)))
    {
        let d = dist2(p, q).sqrt();
        if d > 0.0 {
            starts.push([(q[0] - p[0]) / d, (q[1] - p[1]) / d, (q[2] - p[2]) / d]);
        }
    }
    starts
        .iter()
        .all(|dir| sphere_minimum(svm, p, d_ft, dir) >= 0.0)
}

/// Local minimum of f on the sphere |x - p| = r by Riemannian gradient descent from p + r dir;
/// returns early with a negative value as soon as one is found.
fn sphere_minimum(svm: &SvmBoundary, p: &ScaledPoint, r: f64, dir: &[f64; 3]) -> f64 {
    let mut u = *dir;
    let point = |u: &[f64; 3]| [p[0] + r * u[0], p[1] + r * u[1], p[2] + r * u[2]];
    let (mut fv, mut g) = svm.value_and_gradient(&point(&u));
    // Angular step, in radians.
    let mut step: f64 = 0.5;
    for _ in 0..30 {
        if fv < 0.0 {
            return fv;
        }
        let radial = g[0] * u[0] + g[1] * u[1] + g[2] * u[2];
        let t = [
            g[0] - radial * u[0],
            g[1] - radial * u[1],
            g[2] - radial * u[2],
        ];
        let tn = norm(&t);
        if tn * r < 1e-12 {
            break;
        }
        let mut improved = false;
        while step > 1e-4 {
            let c = step.cos();
            let s = step.sin();
            let cand = [
                c * u[0] - s * t[0] / tn,
                c * u[1] - s * t[1] / tn,
                c * u[2] - s * t[2] / tn,
            ];
            let (cf, cg) = svm.value_and_gradient(&point(&cand));
            if cf < fv {
                u = cand;
                fv = cf;
                g = cg;
                improved = true;
                step = (step * 1.5).min(1.0);
                break;
            }
            step *= 0.5;
        }
        if !improved {
            break;
        }
    }
    fv
}
