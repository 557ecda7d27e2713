//! rho_sigma(S_g, S_c): a smooth, monotone, conservative surface over the grid of pairs for one
//! sigma (paper Sec. IV-B), which the planner's uncertainty constraint evaluates with its gradient.
//!
//! Form: rho = logistic(g(S_g, S_c)) - EPS, with g a tensor-product clamped cubic B-spline. The
//! logistic keeps the surface in [-EPS, 1) and lets g fit the steep drop of rho with few
//! coefficients. Monotonicity (non-increasing in S_g, non-decreasing in S_c) is imposed on the
//! coefficients, which makes the spline itself monotone. Conservativeness (rho <= every grid value)
//! is imposed as g(grid point) <= logit(min(value + EPS, 1 - EPS)). The coefficients are the
//! least-squares fit of logit(values) (plus a small second-difference smoothing) under those linear
//! inequalities: a small QP solved by accelerated projected gradient on its dual, then made exactly
//! feasible (monotone sweeps and a final downward shift).
//!
//! Outside the grid's box the spline is continued linearly from the edge (C^1, still monotone);
//! there it is an extrapolation and no longer bounded by data.

use serde::{Deserialize, Serialize};

use crate::{LearnError, Sigma};

/// Clip of probabilities before the logit; also the surface's downward offset.
pub const EPS: f64 = 1e-4;
const MAX_BASIS_SG: usize = 8;
const MAX_BASIS_SC: usize = 5;
const SMOOTHING: f64 = 1e-3;

pub const SURFACE_VERSION: u32 = 1;

/// One grid value the surface is fitted to.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GridValue {
    pub sg_mps: f64,
    pub sc_mps: f64,
    pub rho: f64,
}

/// One axis of the tensor-product spline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct SplineAxis {
    min: f64,
    max: f64,
    degree: usize,
    /// Clamped knot vector on [0, 1].
    knots: Vec<f64>,
}

impl SplineAxis {
    fn new(values: &[f64], max_basis: usize) -> Self {
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let distinct = {
            let mut v = values.to_vec();
            v.sort_by(f64::total_cmp);
            v.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
            v.len()
        };
        let n_basis = distinct.clamp(1, max_basis);
        let degree = (n_basis - 1).min(3);
        let interior = n_basis - degree - 1;
        let mut knots = vec![0.0; degree + 1];
        knots.extend((1..=interior).map(|i| i as f64 / (interior + 1) as f64));
        knots.extend(std::iter::repeat_n(1.0, degree + 1));
        Self {
            min,
            max,
            degree,
            knots,
        }
    }

    fn n_basis(&self) -> usize {
        self.knots.len() - self.degree - 1
    }

    fn span(&self) -> f64 {
        self.max - self.min
    }

    /// Basis values and their derivatives w.r.t. the physical coordinate at `x`, clamped to the
    /// axis range (the caller extends linearly outside it).
    fn basis(&self, x: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.n_basis();
        if n == 1 || self.span() <= 0.0 {
            return (vec![1.0], vec![0.0]);
        }
        let u = ((x - self.min) / self.span()).clamp(0.0, 1.0);
        let p = self.degree;
        let t = &self.knots;
        // Degree-0 functions on the knot spans; u = 1 belongs to the last non-empty span.
        let m = t.len() - 1;
        let mut nb: Vec<f64> = (0..m)
            .map(|i| {
                let inside = t[i] <= u && u < t[i + 1];
                let last = u >= 1.0 && t[i] < t[i + 1] && t[i + 1] >= 1.0;
                if inside || last {
                    1.0
                } else {
                    0.0
                }
            })
            .collect();
        let mut lower = nb.clone();
        for k in 1..=p {
            lower = nb.clone();
            nb = (0..m - k)
                .map(|i| {
                    let a = if t[i + k] > t[i] {
                        (u - t[i]) / (t[i + k] - t[i]) * lower[i]
                    } else {
                        0.0
                    };
                    let b = if t[i + k + 1] > t[i + 1] {
                        (t[i + k + 1] - u) / (t[i + k + 1] - t[i + 1]) * lower[i + 1]
                    } else {
                        0.0
                    };
                    a + b
                })
                .collect();
        }
        // d N_{i,p} / du = p (N_{i,p-1} / (t_{i+p} - t_i) - N_{i+1,p-1} / (t_{i+p+1} - t_{i+1})).
        let d: Vec<f64> = (0..n)
            .map(|i| {
                let pf = p as f64;
                let a = if t[i + p] > t[i] {
                    pf * lower[i] / (t[i + p] - t[i])
                } else {
                    0.0
                };
                let b = if t[i + p + 1] > t[i + 1] {
                    pf * lower[i + 1] / (t[i + p + 1] - t[i + 1])
                } else {
                    0.0
                };
                (a - b) / self.span()
            })
            .collect();
        (nb[..n].to_vec(), d)
    }
}

/// The conservative success-probability surface for one sigma.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuccessSurface {
    pub version: u32,
    pub sigma: Sigma,
    sg_axis: SplineAxis,
    sc_axis: SplineAxis,
    /// Row-major: coefficient (i, j) at i * n_sc + j, i along S_g, j along S_c.
    coefficients: Vec<f64>,
    /// The grid values it was fitted to (and lies below).
    pub grid: Vec<GridValue>,
}

fn logistic(g: f64) -> f64 {
    1.0 / (1.0 + (-g).exp())
}

fn logit(p: f64) -> f64 {
    (p / (1.0 - p)).ln()
}

impl SuccessSurface {
    /// Fits the surface to grid values (each rho in [0, 1]).
    pub fn fit(sigma: Sigma, grid: &[GridValue]) -> Result<Self, LearnError> {
        if grid.is_empty() {
            return Err(LearnError::InvalidParameter {
                field: "grid",
                value: "[]".into(),
                allowed: "at least one (S_g, S_c, rho) value",
            });
        }
        for v in grid {
            if !(v.rho.is_finite() && (0.0..=1.0).contains(&v.rho)) {
                return Err(LearnError::InvalidParameter {
                    field: "rho",
                    value: v.rho.to_string(),
                    allowed: "[0, 1]",
                });
            }
        }
        let sg: Vec<f64> = grid.iter().map(|v| v.sg_mps).collect();
        let sc: Vec<f64> = grid.iter().map(|v| v.sc_mps).collect();
        let sg_axis = SplineAxis::new(&sg, MAX_BASIS_SG);
        let sc_axis = SplineAxis::new(&sc, MAX_BASIS_SC);
        let (ng, nc) = (sg_axis.n_basis(), sc_axis.n_basis());
        let n = ng * nc;
        let idx = |i: usize, j: usize| i * nc + j;

        // Design matrix rows (tensor basis at each grid point), targets and upper bounds.
        let rows: Vec<Vec<f64>> = grid
            .iter()
            .map(|v| {
                let (bg, _) = sg_axis.basis(v.sg_mps);
                let (bc, _) = sc_axis.basis(v.sc_mps);
                let mut r = vec![0.0; n];
                for i in 0..ng {
                    for j in 0..nc {
                        r[idx(i, j)] = bg[i] * bc[j];
                    }
                }
                r
            })
            .collect();
        let target: Vec<f64> = grid
            .iter()
            .map(|v| logit(v.rho.clamp(EPS, 1.0 - EPS)))
            .collect();
        let upper: Vec<f64> = grid
            .iter()
            .map(|v| logit((v.rho + EPS).min(1.0 - EPS)))
            .collect();

        // Q = A^T A + smoothing D^T D + ridge, b = A^T t.
        let mut q = vec![0.0; n * n];
        let mut b = vec![0.0; n];
        for (r, t) in rows.iter().zip(&target) {
            for a in 0..n {
                b[a] += r[a] * t;
                for c in 0..n {
                    q[a * n + c] += r[a] * r[c];
                }
            }
        }
        let mut diffs: Vec<Vec<(usize, f64)>> = Vec::new();
        for j in 0..nc {
            for i in 1..ng.saturating_sub(1) {
                diffs.push(vec![
                    (idx(i - 1, j), 1.0),
                    (idx(i, j), -2.0),
                    (idx(i + 1, j), 1.0),
                ]);
            }
        }
        for i in 0..ng {
            for j in 1..nc.saturating_sub(1) {
                diffs.push(vec![
                    (idx(i, j - 1), 1.0),
                    (idx(i, j), -2.0),
                    (idx(i, j + 1), 1.0),
                ]);
            }
        }
        for d in &diffs {
            for &(a, va) in d {
                for &(c, vc) in d {
                    q[a * n + c] += SMOOTHING * va * vc;
                }
            }
        }
        for a in 0..n {
            q[a * n + a] += 1e-9 * (1.0 + q[a * n + a]);
        }

        // Inequalities G c <= h: conservative at grid points, monotone coefficients.
        let mut g_rows: Vec<Vec<(usize, f64)>> = Vec::new();
        let mut h: Vec<f64> = Vec::new();
        for (r, u) in rows.iter().zip(&upper) {
            g_rows.push(
                r.iter()
                    .enumerate()
                    .filter(|(_, v)| **v != 0.0)
                    .map(|(a, v)| (a, *v))
                    .collect(),
            );
            h.push(*u);
        }
        for j in 0..nc {
            for i in 0..ng.saturating_sub(1) {
                g_rows.push(vec![(idx(i + 1, j), 1.0), (idx(i, j), -1.0)]);
                h.push(0.0);
            }
        }
        for i in 0..ng {
            for j in 0..nc.saturating_sub(1) {
                g_rows.push(vec![(idx(i, j), 1.0), (idx(i, j + 1), -1.0)]);
                h.push(0.0);
            }
        }
        let mut coefficients = solve_qp(&q, &b, &g_rows, &h, n)?;

        // Exact feasibility: monotone sweeps (running min along S_g, then running max along S_c,
        // which keeps the first), then shift down until every grid point is below its bound.
        for j in 0..nc {
            for i in 1..ng {
                coefficients[idx(i, j)] = coefficients[idx(i, j)].min(coefficients[idx(i - 1, j)]);
            }
        }
        for i in 0..ng {
            for j in 1..nc {
                coefficients[idx(i, j)] = coefficients[idx(i, j)].max(coefficients[idx(i, j - 1)]);
            }
        }
        let excess = rows
            .iter()
            .zip(&upper)
            .map(|(r, u)| r.iter().zip(&coefficients).map(|(a, c)| a * c).sum::<f64>() - u)
            .fold(0.0, f64::max);
        // B-splines sum to one: a constant shift of the coefficients shifts g by the same amount.
        for c in &mut coefficients {
            *c -= excess + 1e-12;
        }
        Ok(Self {
            version: SURFACE_VERSION,
            sigma,
            sg_axis,
            sc_axis,
            coefficients,
            grid: grid.to_vec(),
        })
    }

    /// The (S_g, S_c) box spanned by the grid: inside it the surface is bounded by data.
    pub fn domain(&self) -> ([f64; 2], [f64; 2]) {
        (
            [self.sg_axis.min, self.sg_axis.max],
            [self.sc_axis.min, self.sc_axis.max],
        )
    }

    fn spline(&self, sg: f64, sc: f64) -> (f64, [f64; 2]) {
        let nc = self.sc_axis.n_basis();
        let (bg, dg) = self.sg_axis.basis(sg);
        let (bc, dc) = self.sc_axis.basis(sc);
        let mut v = 0.0;
        let mut grad = [0.0; 2];
        for (i, (bgi, dgi)) in bg.iter().zip(&dg).enumerate() {
            for (j, (bcj, dcj)) in bc.iter().zip(&dc).enumerate() {
                let c = self.coefficients[i * nc + j];
                v += c * bgi * bcj;
                grad[0] += c * dgi * bcj;
                grad[1] += c * bgi * dcj;
            }
        }
        (v, grad)
    }

    /// rho_sigma(S_g, S_c) and its gradient (d/dS_g, d/dS_c), per m/s.
    pub fn value_and_gradient(&self, sg_mps: f64, sc_mps: f64) -> (f64, [f64; 2]) {
        let cg = sg_mps.clamp(self.sg_axis.min, self.sg_axis.max);
        let cc = sc_mps.clamp(self.sc_axis.min, self.sc_axis.max);
        let (g_edge, grad) = self.spline(cg, cc);
        let g = g_edge + grad[0] * (sg_mps - cg) + grad[1] * (sc_mps - cc);
        let s = logistic(g);
        let ds = s * (1.0 - s);
        (s - EPS, [ds * grad[0], ds * grad[1]])
    }

    pub fn value(&self, sg_mps: f64, sc_mps: f64) -> f64 {
        self.value_and_gradient(sg_mps, sc_mps).0
    }

    pub fn validate(&self) -> Result<(), String> {
        if self.version != SURFACE_VERSION {
            return Err(format!(
                "surface version {} (this build reads {SURFACE_VERSION})",
                self.version
            ));
        }
        if self.coefficients.len() != self.sg_axis.n_basis() * self.sc_axis.n_basis() {
            return Err("coefficient count does not match the spline axes".into());
        }
        if self.coefficients.iter().any(|c| !c.is_finite()) {
            return Err("non-finite coefficient".into());
        }
        Ok(())
    }
}

/// min 1/2 c^T Q c - b^T c  s.t.  G c <= h, by FISTA on the dual (mu >= 0):
/// c(mu) = Q^-1 (b - G^T mu).
fn solve_qp(
    q: &[f64],
    b: &[f64],
    g_rows: &[Vec<(usize, f64)>],
    h: &[f64],
    n: usize,
) -> Result<Vec<f64>, LearnError> {
    let q_inv = invert(q, n).ok_or_else(|| LearnError::Training("singular surface fit".into()))?;
    let m = g_rows.len();
    // Dense G Q^-1 (m x n).
    let gq: Vec<Vec<f64>> = g_rows
        .iter()
        .map(|row| {
            (0..n)
                .map(|c| row.iter().map(|&(a, v)| v * q_inv[a * n + c]).sum())
                .collect()
        })
        .collect();
    let c0: Vec<f64> = (0..n)
        .map(|a| (0..n).map(|c| q_inv[a * n + c] * b[c]).sum())
        .collect();
    // M = G Q^-1 G^T, r = G c0 - h: dual gradient is r - M mu.
    let mm: Vec<f64> = (0..m)
        .flat_map(|k| {
            let gq = &gq[k];
            g_rows
                .iter()
                .map(move |row| row.iter().map(|&(a, v)| v * gq[a]).sum::<f64>())
        })
        .collect();
    let r: Vec<f64> = g_rows
        .iter()
        .zip(h)
        .map(|(row, hk)| row.iter().map(|&(a, v)| v * c0[a]).sum::<f64>() - hk)
        .collect();
    // Lipschitz constant of the dual gradient: largest eigenvalue of M by power iteration.
    let mut v = vec![1.0; m];
    let mut lip = 1.0;
    for _ in 0..200 {
        let w: Vec<f64> = (0..m)
            .map(|k| (0..m).map(|l| mm[k * m + l] * v[l]).sum())
            .collect();
        let norm = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm == 0.0 {
            break;
        }
        lip = norm / v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v = w.iter().map(|x| x / norm).collect();
    }
    let step = 1.0 / (lip * 1.01).max(1e-12);
    let mut mu = vec![0.0; m];
    let mut y = mu.clone();
    let mut t = 1.0f64;
    for it in 0..20_000 {
        let grad: Vec<f64> = (0..m)
            .map(|k| r[k] - (0..m).map(|l| mm[k * m + l] * y[l]).sum::<f64>())
            .collect();
        let next: Vec<f64> = (0..m).map(|k| (y[k] + step * grad[k]).max(0.0)).collect();
        let t_next = 0.5 * (1.0 + (1.0 + 4.0 * t * t).sqrt());
        let beta = (t - 1.0) / t_next;
        y = (0..m).map(|k| next[k] + beta * (next[k] - mu[k])).collect();
        let change = next
            .iter()
            .zip(&mu)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        mu = next;
        t = t_next;
        if it > 10 && change < 1e-11 {
            break;
        }
    }
    Ok((0..n)
        .map(|a| {
            c0[a]
                - g_rows
                    .iter()
                    .zip(&mu)
                    .map(|(row, mk)| {
                        mk * row.iter().map(|&(c, v)| q_inv[a * n + c] * v).sum::<f64>()
                    })
                    .sum::<f64>()
        })
        .collect())
}

/// Gauss-Jordan inverse with partial pivoting of a small dense matrix.
fn invert(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut m = a.to_vec();
    let mut inv = vec![0.0; n * n];
    for i in 0..n {
        inv[i * n + i] = 1.0;
    }
    for col in 0..n {
        let pivot =
            (col..n).max_by(|&x, &y| m[x * n + col].abs().total_cmp(&m[y * n + col].abs()))?;
        if m[pivot * n + col].abs() < 1e-300 {
            return None;
        }
        for k in 0..n {
            m.swap(col * n + k, pivot * n + k);
            inv.swap(col * n + k, pivot * n + k);
        }
        let d = m[col * n + col];
        for k in 0..n {
            m[col * n + k] /= d;
            inv[col * n + k] /= d;
        }
        for row in 0..n {
            if row != col {
                let f = m[row * n + col];
                if f != 0.0 {
                    for k in 0..n {
                        m[row * n + k] -= f * m[col * n + k];
                        inv[row * n + k] -= f * inv[col * n + k];
                    }
                }
            }
        }
    }
    Some(inv)
}
