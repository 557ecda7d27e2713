//! The flat parametrisation: clamped uniform B-splines in the normalised time tau = t/T for the
//! base position (x, y) and the six arm joints, with the heading derived from the base velocity,
//! phi = atan2(ydot, xdot). A differential-drive base is differentially flat in (x, y): with the
//! heading along the velocity the lateral velocity xdot sin(phi) - ydot cos(phi) vanishes by
//! construction, so the non-holonomic rows hold to rounding at every instant, not only at the
//! samples.
//!
//! **Degree 4** (quartic): the velocity is C2 and the acceleration C1, so the heading rate
//! phidot = (xdot yddot - ydot xddot) / (xdot^2 + ydot^2), which needs the acceleration, is C1
//! (a continuous yaw acceleration); a cubic would leave phidot with kinks at every knot. The
//! third derivative, needed only for the derivative of phidot with respect to T, T1 and T2, is
//! continuous too (C^(p-1) = C3 at simple knots).
//!
//! **Start at rest with a heading.** At t = 0 the base is at rest with heading phi_0 (pi/6 in the
//! paper's cases), where atan2(0, 0) says nothing. The first four base control points are built
//! on the start ray: P0 = P1 = start (at rest: the velocity of a clamped spline at 0 is
//! proportional to P1 - P0), P2 = start + d2 h, P3 = start + d3 h with h = (cos phi_0, sin phi_0)
//! and d2, d3 >= [`MIN_RAY_M`] decision variables. Near 0 the velocity is then
//! N2'(tau) d2 h + O(tau^2) h + O(tau^3) (P4 - start): its direction tends to h, so
//! phi(t) -> phi_0 (with an error O(t^2)), and the acceleration and the jerk at 0 are both along
//! h, so phidot(t) -> cross(a0, j0) / (2 |a0|^2) = 0: the base leaves at rest, along its heading,
//! without turning on the spot. At t = 0 itself the heading is that limit, phi_0, and its rate 0.
//!
//! **Reversing.** The heading is the direction of travel, so the base always drives forwards; a
//! path that stops and turns in the interior needs an unbounded yaw rate near the stop, which the
//! yaw-rate rows (joint rates, phi included) exclude at the samples and the dense check measures
//! between them. The heading is unwrapped relative to phi_0: headings within (phi_0 - pi,
//! phi_0 + pi] are represented, enough for a drive past a table to a goal ahead (a path that
//! turns further would see a 2 pi jump, which the dense check's yaw-rate and goal rows report).
//! A goal at rest (`goal.at_rest`) is not supported (the heading there would need the same limit
//! at tau = 1); the scenario validation refuses it with this parametrisation.
//!
//! Decision blocks: x: (d2, d3, x_4..x_{n-1}); y: (y_4..y_{n-1}); phi: none; each arm joint:
//! its n control points (the start rows fix P0 and P1 = P0).

use nalgebra::{DMatrix, DVector};

/// B-spline degree of every DOF (see the module documentation for why 4).
pub const DEGREE: usize = 4;

/// Control points per DOF the scenario may ask for: at least 8 (four are taken by the start ray
/// of the base), at most 40.
pub const CONTROL_POINTS_RANGE: [usize; 2] = [8, 40];

/// Smallest distance of P2 and P3 along the start ray (m): the base must leave forwards.
pub const MIN_RAY_M: f64 = 0.01;

/// The flat parametrisation's fixed data: the number of control points per DOF and the start
/// pose the base's first four control points are built on.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FlatSpline {
    pub control_points: usize,
    pub start_xy_m: [f64; 2],
    pub start_yaw_rad: f64,
}

/// The i-th knot of the clamped uniform knot vector of `n` control points.
fn knot(n: usize, i: usize) -> f64 {
    if i <= DEGREE {
        0.0
    } else if i >= n {
        1.0
    } else {
        (i - DEGREE) as f64 / (n - DEGREE) as f64
    }
}

/// The knot span (index of the first knot) containing tau, in [DEGREE, n - 1].
fn find_span(n: usize, tau: f64) -> usize {
    let spans = n - DEGREE;
    if tau >= 1.0 {
        return n - 1;
    }
    let k = (tau.max(0.0) * spans as f64).floor() as usize;
    (DEGREE + k).min(n - 1)
}

/// Derivative orders [`basis_derivatives`] returns: 0..=4 (the fourth, piecewise constant, is
/// needed only by the heading acceleration's partials with respect to T, T1 and T2).
const ORDERS: usize = 5;

/// ders[k][j]: the k-th derivative in tau (k = 0..=4) of N_{span - DEGREE + j} at tau
/// (The NURBS Book, algorithm A2.3).
fn basis_derivatives(n: usize, span: usize, tau: f64) -> [[f64; DEGREE + 1]; ORDERS] {
    const P: usize = DEGREE;
    let mut ndu = [[0.0; P + 1]; P + 1];
    let mut left = [0.0; P + 1];
    let mut right = [0.0; P + 1];
    ndu[0][0] = 1.0;
    for j in 1..=P {
        left[j] = tau - knot(n, span + 1 - j);
        right[j] = knot(n, span + j) - tau;
        let mut saved = 0.0;
        for r in 0..j {
            ndu[j][r] = right[r + 1] + left[j - r];
            let temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    let mut ders = [[0.0; P + 1]; ORDERS];
    for j in 0..=P {
        ders[0][j] = ndu[j][P];
    }
    for r in 0..=P as isize {
        let mut a = [[0.0; P + 1]; 2];
        let (mut s1, mut s2) = (0usize, 1usize);
        a[0][0] = 1.0;
        for k in 1..ORDERS as isize {
            let mut d = 0.0;
            let rk = r - k;
            let pk = P as isize - k;
            if r >= k {
                a[s2][0] = a[s1][0] / ndu[(pk + 1) as usize][rk as usize];
                d = a[s2][0] * ndu[rk as usize][pk as usize];
            }
            let j1 = if rk >= -1 { 1 } else { -rk };
            let j2 = if r - 1 <= pk { k - 1 } else { P as isize - r };
            for j in j1..=j2 {
                let (ju, rkj) = (j as usize, (rk + j) as usize);
                a[s2][ju] = (a[s1][ju] - a[s1][ju - 1]) / ndu[(pk + 1) as usize][rkj];
                d += a[s2][ju] * ndu[rkj][pk as usize];
            }
            if r <= pk {
                a[s2][k as usize] = -a[s1][(k - 1) as usize] / ndu[(pk + 1) as usize][r as usize];
                d += a[s2][k as usize] * ndu[r as usize][pk as usize];
            }
            ders[k as usize][r as usize] = d;
            std::mem::swap(&mut s1, &mut s2);
        }
    }
    let mut factor = P as f64;
    for (k, row) in ders.iter_mut().enumerate().skip(1) {
        row.iter_mut().for_each(|v| *v *= factor);
        factor *= (P - k) as f64;
    }
    ders
}

/// One DOF's value and derivatives in tau (orders 0..=4) with the decision columns they depend
/// on: `terms` lists (column, multiplier, local basis index j) so that d s^(k) / d column =
/// multiplier * ders[k][j].
struct Curve {
    s: [f64; ORDERS],
    terms: Vec<(usize, f64, usize)>,
}

/// Column of base coordinate `c` (0 = x, 1 = y) of control point i >= 4, given the offsets of
/// the x and y blocks.
fn base_column(offsets: [usize; 2], c: usize, i: usize) -> usize {
    if c == 0 {
        offsets[0] + 2 + (i - 4)
    } else {
        offsets[1] + (i - 4)
    }
}

/// One velocity control point of the base ([`FlatSpline::base_velocity_control_points`]).
pub(crate) struct VelocityControlPoint {
    /// d(x, y)/d tau (m per unit tau; divide by T for m/s).
    pub(crate) value_per_tau: [f64; 2],
    /// (column, d value_per_tau / d column).
    pub(crate) partials: Vec<(usize, [f64; 2])>,
}

impl FlatSpline {
    /// Block sizes per DOF in the decision vector.
    pub fn block_sizes(&self) -> [usize; 9] {
        let n = self.control_points;
        [n - 2, n - 4, 0, n, n, n, n, n, n]
    }

    fn heading_unit(&self) -> [f64; 2] {
        let (s, c) = self.start_yaw_rad.sin_cos();
        [c, s]
    }

    /// Control point i of base coordinate c as a constant plus (column, multiplier) terms.
    fn base_point(
        &self,
        x: &[f64],
        offsets: [usize; 2],
        c: usize,
        i: usize,
    ) -> (f64, Option<(usize, f64)>) {
        let s = self.start_xy_m[c];
        let h = self.heading_unit()[c];
        match i {
            0 | 1 => (s, None),
            2 | 3 => {
                let col = offsets[0] + (i - 2);
                (s + x[col] * h, Some((col, h)))
            }
            _ => {
                let col = base_column(offsets, c, i);
                (x[col], Some((col, 1.0)))
            }
        }
    }

    /// The base's velocity control points in tau, V_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})
    /// for i = 1..n-2 (V_0 = 0: the start at rest), each with its partials as (column,
    /// [d V_x, d V_y] / d column). The velocity in tau is the B-spline of degree p - 1 on these
    /// points, so at every instant it lies in their convex hull.
    pub(crate) fn base_velocity_control_points(
        &self,
        x: &[f64],
        offsets: [usize; 2],
    ) -> Vec<VelocityControlPoint> {
        let n = self.control_points;
        (1..n - 1)
            .map(|i| {
                let scale = DEGREE as f64 / (knot(n, i + DEGREE + 1) - knot(n, i + 1));
                let mut point = VelocityControlPoint {
                    value_per_tau: [0.0; 2],
                    partials: Vec::with_capacity(4),
                };
                for (index, sign) in [(i + 1, scale), (i, -scale)] {
                    for c in 0..2 {
                        let (value, term) = self.base_point(x, offsets, c, index);
                        point.value_per_tau[c] += sign * value;
                        if let Some((col, m)) = term {
                            match point.partials.iter_mut().find(|(k, _)| *k == col) {
                                Some((_, d)) => d[c] += sign * m,
                                None => {
                                    let mut d = [0.0; 2];
                                    d[c] = sign * m;
                                    point.partials.push((col, d));
                                }
                            }
                        }
                    }
                }
                point
            })
            .collect()
    }

    /// Base coordinate c at tau (orders 0..=4) with its terms.
    fn base_curve(
        &self,
        x: &[f64],
        offsets: [usize; 2],
        c: usize,
        span: usize,
        ders: &[[f64; DEGREE + 1]; ORDERS],
    ) -> Curve {
        let mut s = [0.0; ORDERS];
        let mut terms = Vec::with_capacity(DEGREE + 1);
        for j in 0..=DEGREE {
            let i = span - DEGREE + j;
            let (value, term) = self.base_point(x, offsets, c, i);
            for k in 0..ORDERS {
                s[k] += ders[k][j] * value;
            }
            if let Some((col, m)) = term {
                terms.push((col, m, j));
            }
        }
        Curve { s, terms }
    }

    /// The curves of the eight DOF that are splines themselves: base x, base y, then the six
    /// joints (the heading is derived from the base's).
    fn linear_curves(
        &self,
        x: &[f64],
        offsets: &[usize],
        span: usize,
        ders: &[[f64; DEGREE + 1]; ORDERS],
    ) -> [Curve; 8] {
        let base_offsets = [offsets[0], offsets[1]];
        std::array::from_fn(|k| match k {
            0 | 1 => self.base_curve(x, base_offsets, k, span, ders),
            _ => Self::joint_curve(x, offsets[1 + k], span, ders),
        })
    }

    /// Arm joint whose n control points start at column `offset`.
    fn joint_curve(
        x: &[f64],
        offset: usize,
        span: usize,
        ders: &[[f64; DEGREE + 1]; ORDERS],
    ) -> Curve {
        let mut s = [0.0; ORDERS];
        let mut terms = Vec::with_capacity(DEGREE + 1);
        for j in 0..=DEGREE {
            let col = offset + span - DEGREE + j;
            for k in 0..ORDERS {
                s[k] += ders[k][j] * x[col];
            }
            terms.push((col, 1.0, j));
        }
        Curve { s, terms }
    }

    /// The state of the nine DOF at tau with its exact partials. `offsets` are the first
    /// columns of the nine blocks, `dtau` = d tau / d(T1, T2, T), `big_t` = T.
    /// Without `with_partials` only `q` and `qd` are filled (the dense check's path).
    pub(crate) fn evaluate(
        &self,
        x: &[f64],
        offsets: &[usize],
        tau: f64,
        big_t: f64,
        dtau: [f64; 3],
        with_partials: bool,
    ) -> FlatState {
        let n = self.control_points;
        let span = find_span(n, tau);
        let ders = basis_derivatives(n, span, tau);
        let mut out = FlatState::default();
        let set_linear = |dof: usize, curve: &Curve, out: &mut FlatState| {
            out.q[dof] = curve.s[0];
            out.qd[dof] = curve.s[1] / big_t;
            if !with_partials {
                return;
            }
            out.terms[dof] = curve
                .terms
                .iter()
                .map(|&(col, m, j)| (col, m * ders[0][j], m * ders[1][j] / big_t))
                .collect();
            for k in 0..3 {
                out.dq_dtime[dof][k] = curve.s[1] * dtau[k];
                out.dqd_dtime[dof][k] = curve.s[2] * dtau[k] / big_t;
            }
            out.dqd_dtime[dof][2] -= curve.s[1] / (big_t * big_t);
        };
        let [bx, by, joints @ ..] = self.linear_curves(x, offsets, span, &ders);
        set_linear(0, &bx, &mut out);
        set_linear(1, &by, &mut out);
        for (joint, c) in joints.iter().enumerate() {
            set_linear(3 + joint, c, &mut out);
        }
        // Heading from the velocity (see the module documentation for tau = 0).
        if tau <= 0.0 {
            out.q[2] = self.start_yaw_rad;
            return out;
        }
        let (vx, vy) = (bx.s[1], by.s[1]);
        let (ax, ay) = (bx.s[2], by.s[2]);
        let (jx, jy) = (bx.s[3], by.s[3]);
        // A floor so that a base at rest inside the trajectory gives finite (if meaningless)
        // partials instead of NaN; the yaw-rate rows keep the solver away from it.
        let r2 = (vx * vx + vy * vy).max(1e-300);
        let raw = vy.atan2(vx);
        out.q[2] = self.start_yaw_rad + wrap_pi(raw - self.start_yaw_rad);
        // w = dphi/dtau.
        let w = (vx * ay - vy * ax) / r2;
        out.qd[2] = w / big_t;
        if !with_partials {
            return out;
        }
        let dphi_dv = [-vy / r2, vx / r2];
        let dw_dv = [ay / r2 - 2.0 * vx * w / r2, -ax / r2 - 2.0 * vy * w / r2];
        let dw_da = [-vy / r2, vx / r2];
        let mut terms = Vec::with_capacity(2 * (DEGREE + 1));
        for (c, curve) in [(0usize, &bx), (1, &by)] {
            for &(col, m, j) in &curve.terms {
                let dv = m * ders[1][j];
                let da = m * ders[2][j];
                terms.push((
                    col,
                    dphi_dv[c] * dv,
                    (dw_dv[c] * dv + dw_da[c] * da) / big_t,
                ));
            }
        }
        out.terms[2] = terms;
        let dw_dtau = dw_dv[0] * ax + dw_dv[1] * ay + dw_da[0] * jx + dw_da[1] * jy;
        for k in 0..3 {
            out.dq_dtime[2][k] = w * dtau[k];
            out.dqd_dtime[2][k] = dw_dtau * dtau[k] / big_t;
        }
        out.dqd_dtime[2][2] -= w / (big_t * big_t);
        out
    }

    /// Second time derivatives of the nine DOF at tau with their exact partials (the
    /// acceleration-limit rows): qdd = s''(tau) / T^2 for x, y and the arm; for the heading
    /// phidd = w'(tau) / T^2 with w = (v x a) / |v|^2 the heading rate in tau and
    /// w' = ((v x j) - 2 w (v . a)) / |v|^2 (v, a, j the first three tau-derivatives of the base
    /// path). At tau = 0 the heading's acceleration is the limit of that expression (|v| = 0),
    /// see `start_heading_acceleration`.
    pub(crate) fn evaluate_acceleration(
        &self,
        x: &[f64],
        offsets: &[usize],
        tau: f64,
        big_t: f64,
        dtau: [f64; 3],
    ) -> FlatAcceleration {
        let n = self.control_points;
        let span = find_span(n, tau);
        let ders = basis_derivatives(n, span, tau);
        let t2 = big_t * big_t;
        let t3 = t2 * big_t;
        let mut out = FlatAcceleration::default();
        let set_linear = |dof: usize, curve: &Curve, out: &mut FlatAcceleration| {
            out.qdd[dof] = curve.s[2] / t2;
            out.terms[dof] = curve
                .terms
                .iter()
                .map(|&(col, m, j)| (col, m * ders[2][j] / t2))
                .collect();
            for k in 0..3 {
                out.dqdd_dtime[dof][k] = curve.s[3] * dtau[k] / t2;
            }
            out.dqdd_dtime[dof][2] -= 2.0 * curve.s[2] / t3;
        };
        let [bx, by, joints @ ..] = self.linear_curves(x, offsets, span, &ders);
        set_linear(0, &bx, &mut out);
        set_linear(1, &by, &mut out);
        for (joint, c) in joints.iter().enumerate() {
            set_linear(3 + joint, c, &mut out);
        }
        if tau <= 0.0 {
            self.start_heading_acceleration(&bx, &by, &ders, t2, t3, &mut out);
            return out;
        }
        let v = [bx.s[1], by.s[1]];
        let a = [bx.s[2], by.s[2]];
        let j = [bx.s[3], by.s[3]];
        let snap = [bx.s[4], by.s[4]];
        let r2 = (v[0] * v[0] + v[1] * v[1]).max(1e-300);
        let w = (v[0] * a[1] - v[1] * a[0]) / r2;
        let d = v[0] * a[0] + v[1] * a[1];
        let cj = v[0] * j[1] - v[1] * j[0];
        let wp = (cj - 2.0 * w * d) / r2;
        out.qdd[2] = wp / t2;
        let dw_dv = [
            a[1] / r2 - 2.0 * v[0] * w / r2,
            -a[0] / r2 - 2.0 * v[1] * w / r2,
        ];
        let dw_da = [-v[1] / r2, v[0] / r2];
        // d w' / d(v, a, j), per base coordinate.
        let dwp_dv = [
            (j[1] - 2.0 * d * dw_dv[0] - 2.0 * w * a[0]) / r2 - 2.0 * wp * v[0] / r2,
            (-j[0] - 2.0 * d * dw_dv[1] - 2.0 * w * a[1]) / r2 - 2.0 * wp * v[1] / r2,
        ];
        let dwp_da = [
            (-2.0 * d * dw_da[0] - 2.0 * w * v[0]) / r2,
            (-2.0 * d * dw_da[1] - 2.0 * w * v[1]) / r2,
        ];
        let dwp_dj = [-v[1] / r2, v[0] / r2];
        let mut terms = Vec::with_capacity(2 * (DEGREE + 1));
        for (c, curve) in [(0usize, &bx), (1, &by)] {
            for &(col, m, jj) in &curve.terms {
                let (dv, da, dj) = (m * ders[1][jj], m * ders[2][jj], m * ders[3][jj]);
                terms.push((col, (dwp_dv[c] * dv + dwp_da[c] * da + dwp_dj[c] * dj) / t2));
            }
        }
        out.terms[2] = terms;
        let dwp_dtau: f64 = (0..2)
            .map(|c| dwp_dv[c] * a[c] + dwp_da[c] * j[c] + dwp_dj[c] * snap[c])
            .sum();
        for k in 0..3 {
            out.dqdd_dtime[2][k] = dwp_dtau * dtau[k] / t2;
        }
        out.dqdd_dtime[2][2] -= 2.0 * wp / t3;
        out
    }

    /// The heading acceleration at tau = 0, where the base is at rest and w' is a limit: with
    /// v = a0 tau + j0 tau^2/2 + s0 tau^3/6 (a0 and j0 along the start heading by the start
    /// ray), v x v' = (a0 x s0) tau^3 / 3 + O(tau^4) and |v|^2 = |a0|^2 tau^2 + O(tau^3), so
    /// w = (a0 x s0) tau / (3 |a0|^2) + O(tau^2) and w'(0) = (a0 x s0) / (3 |a0|^2)
    /// (|a0| > 0: d2 >= [`MIN_RAY_M`]). Its partials in (T1, T2) are left at 0: the start
    /// sample's tau does not depend on them unless T1 = 0.
    fn start_heading_acceleration(
        &self,
        bx: &Curve,
        by: &Curve,
        ders: &[[f64; DEGREE + 1]; ORDERS],
        t2: f64,
        t3: f64,
        out: &mut FlatAcceleration,
    ) {
        let a = [bx.s[2], by.s[2]];
        let snap = [bx.s[4], by.s[4]];
        let a2 = (a[0] * a[0] + a[1] * a[1]).max(1e-300);
        let w0 = (a[0] * snap[1] - a[1] * snap[0]) / (3.0 * a2);
        out.qdd[2] = w0 / t2;
        let dw_da = [
            snap[1] / (3.0 * a2) - 2.0 * w0 * a[0] / a2,
            -snap[0] / (3.0 * a2) - 2.0 * w0 * a[1] / a2,
        ];
        let dw_ds = [-a[1] / (3.0 * a2), a[0] / (3.0 * a2)];
        let mut terms = Vec::with_capacity(2 * (DEGREE + 1));
        for (c, curve) in [(0usize, bx), (1, by)] {
            for &(col, m, jj) in &curve.terms {
                let (da, ds) = (m * ders[2][jj], m * ders[4][jj]);
                terms.push((col, (dw_da[c] * da + dw_ds[c] * ds) / t2));
            }
        }
        out.terms[2] = terms;
        out.dqdd_dtime[2] = [0.0, 0.0, -2.0 * w0 / t3];
    }

    /// Control-point indices whose basis functions are non-zero somewhere on [lo, hi].
    fn support(&self, lo: f64, hi: f64) -> std::ops::RangeInclusive<usize> {
        let n = self.control_points;
        find_span(n, lo) - DEGREE..=find_span(n, hi)
    }

    /// Non-time columns of DOF `dof` anywhere on tau in [lo, hi].
    pub(crate) fn columns(&self, offsets: &[usize], dof: usize, lo: f64, hi: f64) -> Vec<usize> {
        let base_offsets = [offsets[0], offsets[1]];
        let base = |c: usize, out: &mut Vec<usize>| {
            for i in self.support(lo, hi) {
                match i {
                    0 | 1 => {}
                    2 | 3 => out.push(offsets[0] + i - 2),
                    _ => out.push(base_column(base_offsets, c, i)),
                }
            }
        };
        let mut out = Vec::new();
        match dof {
            0 | 1 => base(dof, &mut out),
            2 => {
                base(0, &mut out);
                base(1, &mut out);
            }
            _ => out.extend(self.support(lo, hi).map(|i| offsets[dof] + i)),
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Acceleration (per s^2) of the arm joints at tau.
    pub(crate) fn arm_acceleration(
        &self,
        x: &[f64],
        offsets: &[usize],
        tau: f64,
        big_t: f64,
    ) -> [f64; 6] {
        let n = self.control_points;
        let span = find_span(n, tau);
        let ders = basis_derivatives(n, span, tau);
        std::array::from_fn(|joint| {
            Self::joint_curve(x, offsets[3 + joint], span, &ders).s[2] / (big_t * big_t)
        })
    }

    /// Sample instants and basis values of the least-squares fits.
    fn fit_samples(&self) -> Vec<(f64, usize, [f64; DEGREE + 1])> {
        let n = self.control_points;
        let m = 10 * n;
        (0..m)
            .map(|k| {
                let t = k as f64 / (m - 1) as f64;
                let span = find_span(n, t);
                (t, span, basis_derivatives(n, span, t)[0])
            })
            .collect()
    }

    /// Least-squares fit of arm DOF `dof`'s control points to `path(tau)`, at rest at the
    /// start: P0 = P1 = path(0).
    pub(crate) fn fit_joint(
        &self,
        offsets: &[usize],
        dof: usize,
        path: &dyn Fn(f64) -> f64,
        x: &mut [f64],
    ) {
        let n = self.control_points;
        let samples = self.fit_samples();
        let p0 = path(0.0);
        let u = n - 2;
        let mut a = DMatrix::zeros(samples.len(), u);
        let mut b = DVector::zeros(samples.len());
        for (r, (tau, span, nb)) in samples.iter().enumerate() {
            let mut rhs = path(*tau);
            for j in 0..=DEGREE {
                let i = span - DEGREE + j;
                if i < 2 {
                    rhs -= nb[j] * p0;
                } else {
                    a[(r, i - 2)] += nb[j];
                }
            }
            b[r] = rhs;
        }
        let sol = solve_least_squares(a, b);
        let off = offsets[dof];
        x[off] = p0;
        x[off + 1] = p0;
        for k in 0..u {
            x[off + 2 + k] = sol[k];
        }
    }

    /// Least-squares fit of the base blocks to the path `path(tau)` = (x, y), keeping the start
    /// ray with d2, d3 >= [`MIN_RAY_M`] (the path's own start is ignored: the spline's is the
    /// start pose).
    pub(crate) fn fit_base(
        &self,
        offsets: &[usize],
        path: &dyn Fn(f64) -> [f64; 2],
        x: &mut [f64],
    ) {
        let n = self.control_points;
        let samples = self.fit_samples();
        let h = self.heading_unit();
        let u = 2 + 2 * (n - 4);
        let mut a = DMatrix::zeros(2 * samples.len(), u);
        let mut b = DVector::zeros(2 * samples.len());
        for (r, (tau, span, nb)) in samples.iter().enumerate() {
            let target = path(*tau);
            for c in 0..2 {
                let row = 2 * r + c;
                let mut rhs = target[c];
                for j in 0..=DEGREE {
                    let i = span - DEGREE + j;
                    match i {
                        0 | 1 => rhs -= nb[j] * self.start_xy_m[c],
                        2 | 3 => {
                            rhs -= nb[j] * self.start_xy_m[c];
                            a[(row, i - 2)] += nb[j] * h[c];
                        }
                        _ => a[(row, 2 + c * (n - 4) + i - 4)] += nb[j],
                    }
                }
                b[row] = rhs;
            }
        }
        let sol = solve_least_squares(a, b);
        x[offsets[0]] = sol[0].max(MIN_RAY_M);
        x[offsets[0] + 1] = sol[1].max(MIN_RAY_M);
        for c in 0..2 {
            for i in 4..n {
                x[base_column([offsets[0], offsets[1]], c, i)] = sol[2 + c * (n - 4) + i - 4];
            }
        }
    }
}

fn solve_least_squares(a: DMatrix<f64>, b: DVector<f64>) -> DVector<f64> {
    let cols = a.ncols();
    a.svd(true, true)
        .solve(&b, 1e-12)
        .unwrap_or_else(|_| DVector::zeros(cols))
}

/// Angle wrapped into (-pi, pi].
fn wrap_pi(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let w = a - t * ((a + std::f64::consts::PI) / t).floor();
    if w == -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        w
    }
}

/// The flat parametrisation's state at one instant with its partials: per DOF the
/// (column, dq/dcolumn, dqd/dcolumn) terms and the partials with respect to (T1, T2, T).
#[derive(Debug, Clone, Default)]
pub(crate) struct FlatState {
    pub q: [f64; 9],
    pub qd: [f64; 9],
    pub terms: [Vec<(usize, f64, f64)>; 9],
    pub dq_dtime: [[f64; 3]; 9],
    pub dqd_dtime: [[f64; 3]; 9],
}

/// The flat parametrisation's second time derivatives at one instant: per DOF the
/// (column, dqdd/dcolumn) terms and the partials with respect to (T1, T2, T).
#[derive(Debug, Clone, Default)]
pub(crate) struct FlatAcceleration {
    pub qdd: [f64; 9],
    pub terms: [Vec<(usize, f64)>; 9],
    pub dqdd_dtime: [[f64; 3]; 9],
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_is_a_partition_of_unity_and_its_derivatives_match_differences() {
        for n in [8, 13] {
            for k in 0..=200 {
                let tau = k as f64 / 200.0;
                let span = find_span(n, tau);
                let d = basis_derivatives(n, span, tau);
                let sum: f64 = d[0].iter().sum();
                assert!((sum - 1.0).abs() < 1e-13, "n {n} tau {tau}: sum {sum}");
                for order in 1..ORDERS {
                    let s: f64 = d[order].iter().sum();
                    assert!(s.abs() < 1e-9 * (1.0 + d[order].iter().map(|v| v.abs()).sum::<f64>()));
                }
                // Derivatives of the full basis (all n functions) against central differences.
                let full = |t: f64, order: usize| -> Vec<f64> {
                    let sp = find_span(n, t);
                    let dd = basis_derivatives(n, sp, t);
                    let mut v = vec![0.0; n];
                    for j in 0..=DEGREE {
                        v[sp - DEGREE + j] = dd[order][j];
                    }
                    v
                };
                // Off the knots (k / (n - 4)), where the 4th derivative jumps and a central
                // difference of the 3rd is only O(h) accurate.
                let h = 1e-6;
                let tau = tau + 0.0037;
                if tau < 1.0 - 2.0 * h {
                    for order in 0..ORDERS - 1 {
                        let (p, m, c) = (
                            full(tau + h, order),
                            full(tau - h, order),
                            full(tau, order + 1),
                        );
                        for i in 0..n {
                            let fd = (p[i] - m[i]) / (2.0 * h);
                            assert!(
                                (fd - c[i]).abs() < 2e-4 * (1.0 + c[i].abs()),
                                "n {n} tau {tau} order {} basis {i}: {} vs {fd}",
                                order + 1,
                                c[i]
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn clamped_ends_interpolate_the_end_control_points() {
        let n = 10;
        let d0 = basis_derivatives(n, find_span(n, 0.0), 0.0);
        assert_eq!(d0[0][0], 1.0);
        let d1 = basis_derivatives(n, find_span(n, 1.0), 1.0);
        assert!((d1[0][DEGREE] - 1.0).abs() < 1e-15);
        // The velocity at 0 is p / u_{p+1} (P1 - P0).
        let u = knot(n, DEGREE + 1);
        assert!((d0[1][0] + DEGREE as f64 / u).abs() < 1e-9);
        assert!((d0[1][1] - DEGREE as f64 / u).abs() < 1e-9);
    }
}
