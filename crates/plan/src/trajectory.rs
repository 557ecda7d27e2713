//! What the independent check and the output consume: a 9-DOF trajectory with its timing,
//! evaluated at any instant. The NLP's polynomial is one implementation; the spliced
//! trajectory (polynomial base and grasp segment, STOMP-refined arm on the free segments) is
//! another. A different parametrisation (e.g. B-splines) implements the same trait and gets
//! the check and the output for free.

use serde::{Deserialize, Serialize};

use crate::parametrisation::{Parametrisation, PolynomialTrajectory, Timing, DEGREES, DOF};

/// A trajectory of the 9 DOF (x, y, phi, theta_1..6) on [0, T] with the grasp interval
/// [T1, T2] and the gripper speed S_g.
pub trait JointTrajectory: Send + Sync {
    /// T, T1, T2 and S_g.
    fn timing(&self) -> Timing;
    /// Positions and velocities at `t_s` in [0, T].
    fn state(&self, t_s: f64) -> ([f64; DOF], [f64; DOF]);
    fn duration_s(&self) -> f64 {
        self.timing().duration_s
    }
}

impl JointTrajectory for PolynomialTrajectory {
    fn timing(&self) -> Timing {
        self.timing
    }
    fn state(&self, t_s: f64) -> ([f64; DOF], [f64; DOF]) {
        PolynomialTrajectory::state(self, t_s)
    }
}

/// The first-order polynomial through `trajectory`'s state at `t_s` (value and rate there
/// exact), with the trajectory's timing. Groups written on the decision vector of the
/// polynomial parametrisation whose rows depend only on the state at one instant and on the
/// timing (grasp pose at T2, ordering, probability threshold) evaluate any trajectory through it.
pub fn tangent_polynomial(trajectory: &dyn JointTrajectory, t_s: f64) -> PolynomialTrajectory {
    let timing = trajectory.timing();
    let (q, qd) = trajectory.state(t_s);
    let big_t = timing.duration_s;
    let coefficients = (0..DOF)
        .map(|i| {
            let mut c = vec![0.0; DEGREES[i] + 1];
            // q(tau) = c0 + c1 tau with tau = t / T: value q and rate qd at t_s.
            c[0] = q[i] - qd[i] * t_s;
            c[1] = qd[i] * big_t;
            c
        })
        .collect();
    PolynomialTrajectory {
        coefficients,
        timing,
        parametrisation: Parametrisation::default(),
    }
}

/// Arm joint values (theta_1..6) at uniform nodes on [start_s, end_s], interpolated by
/// quintic Hermite pieces: C2 everywhere, exact at the nodes, and with the end nodes' positions,
/// velocities and accelerations as given (those of the trajectory it joins).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArmNodes {
    pub start_s: f64,
    pub end_s: f64,
    /// Node positions (rad); at least 2.
    pub positions: Vec<[f64; 6]>,
    /// Node rates (rad/s): the exact ones at the two ends, central differences inside.
    pub velocities: Vec<[f64; 6]>,
    /// Node accelerations (rad/s^2): exact at the ends, second differences inside.
    pub accelerations: Vec<[f64; 6]>,
}

impl ArmNodes {
    /// Nodes through `positions` (uniform on [start_s, end_s]) with the end states given
    /// exactly; inside, rates and accelerations by central differences.
    pub fn through(
        start_s: f64,
        end_s: f64,
        positions: Vec<[f64; 6]>,
        end_velocities: [[f64; 6]; 2],
        end_accelerations: [[f64; 6]; 2],
    ) -> Self {
        let n = positions.len();
        assert!(n >= 2, "ArmNodes needs at least two nodes");
        let dt = (end_s - start_s) / (n - 1) as f64;
        let mut velocities = vec![[0.0; 6]; n];
        let mut accelerations = vec![[0.0; 6]; n];
        for i in 1..n - 1 {
            for j in 0..6 {
                let (a, b, c) = (positions[i - 1][j], positions[i][j], positions[i + 1][j]);
                velocities[i][j] = (c - a) / (2.0 * dt);
                accelerations[i][j] = (a - 2.0 * b + c) / (dt * dt);
            }
        }
        velocities[0] = end_velocities[0];
        velocities[n - 1] = end_velocities[1];
        accelerations[0] = end_accelerations[0];
        accelerations[n - 1] = end_accelerations[1];
        Self {
            start_s,
            end_s,
            positions,
            velocities,
            accelerations,
        }
    }

    pub fn dt_s(&self) -> f64 {
        (self.end_s - self.start_s) / (self.positions.len() - 1) as f64
    }

    /// Arm positions and rates at `t_s`, clamped to [start_s, end_s]; the node states
    /// themselves (bit for bit) at node instants.
    pub fn state(&self, t_s: f64) -> ([f64; 6], [f64; 6]) {
        let n = self.positions.len();
        if t_s <= self.start_s {
            return (self.positions[0], self.velocities[0]);
        }
        if t_s >= self.end_s {
            return (self.positions[n - 1], self.velocities[n - 1]);
        }
        let h = self.dt_s();
        let u = (t_s - self.start_s) / h;
        let i = (u.floor() as usize).min(n - 2);
        let s = u - i as f64;
        if s == 0.0 {
            return (self.positions[i], self.velocities[i]);
        }
        let (s2, s3) = (s * s, s * s * s);
        let (s4, s5) = (s3 * s, s3 * s2);
        // Quintic Hermite basis and its derivative in s.
        let h0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
        let h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
        let h2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5;
        let h3 = 0.5 * s3 - s4 + 0.5 * s5;
        let h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
        let h5 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
        let d0 = -30.0 * s2 + 60.0 * s3 - 30.0 * s4;
        let d1 = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4;
        let d2 = s - 4.5 * s2 + 6.0 * s3 - 2.5 * s4;
        let d3 = 1.5 * s2 - 4.0 * s3 + 2.5 * s4;
        let d4 = -12.0 * s2 + 28.0 * s3 - 15.0 * s4;
        let d5 = -d0;
        let (p0, v0, a0) = (
            &self.positions[i],
            &self.velocities[i],
            &self.accelerations[i],
        );
        let (p1, v1, a1) = (
            &self.positions[i + 1],
            &self.velocities[i + 1],
            &self.accelerations[i + 1],
        );
        let mut q = [0.0; 6];
        let mut qd = [0.0; 6];
        for j in 0..6 {
            q[j] = h0 * p0[j]
                + h1 * h * v0[j]
                + h2 * h * h * a0[j]
                + h3 * h * h * a1[j]
                + h4 * h * v1[j]
                + h5 * p1[j];
            qd[j] = (d0 * p0[j]
                + d1 * h * v0[j]
                + d2 * h * h * a0[j]
                + d3 * h * h * a1[j]
                + d4 * h * v1[j]
                + d5 * p1[j])
                / h;
        }
        (q, qd)
    }
}

/// The plan after STOMP: the polynomial everywhere except the arm on the free segments
/// [0, T1] (approach) and [T2 + t_after, T] (depart; t_after covers the hold and the fingers'
/// closing), where refined nodes replace it. The base, the whole grasp interval [T1, T2], the
/// time after it and the states at 0, T1 and T2 are the polynomial's, so the grasp, the
/// probability guarantee and the start are untouched; the arm's state at T is too, unless the
/// depart ends at rest in a carry posture, which the goal's rows (base pose, zero rates) allow.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SplicedTrajectory {
    pub polynomial: PolynomialTrajectory,
    /// Arm on [0, T1], when refined.
    pub approach: Option<ArmNodes>,
    /// Arm on [T2, T], when refined.
    pub depart: Option<ArmNodes>,
}

impl SplicedTrajectory {
    /// The polynomial alone (nothing refined).
    pub fn plain(polynomial: PolynomialTrajectory) -> Self {
        Self {
            polynomial,
            approach: None,
            depart: None,
        }
    }

    /// The arm of `polynomial` on [start_s, end_s] at `n` uniform nodes (the last exactly at
    /// end_s), as STOMP takes it: base poses and arm values.
    pub fn sample_segment(
        polynomial: &PolynomialTrajectory,
        start_s: f64,
        end_s: f64,
        n: usize,
    ) -> (Vec<[f64; 3]>, Vec<[f64; 6]>) {
        let dt = (end_s - start_s) / (n - 1) as f64;
        (0..n)
            .map(|i| {
                let t = if i == n - 1 {
                    end_s
                } else {
                    start_s + i as f64 * dt
                };
                let (q, _) = polynomial.state(t);
                ([q[0], q[1], q[2]], std::array::from_fn(|j| q[3 + j]))
            })
            .unzip()
    }

    /// Nodes on [start_s, end_s] through `positions`, ending in the polynomial's exact arm
    /// states (position, rate, acceleration) at both ends.
    pub fn nodes_joining(
        polynomial: &PolynomialTrajectory,
        start_s: f64,
        end_s: f64,
        positions: Vec<[f64; 6]>,
    ) -> ArmNodes {
        let ends = [start_s, end_s].map(|t| arm_state_and_acceleration(polynomial, t));
        Self::nodes_between(ends, start_s, end_s, positions)
    }

    /// Nodes on [start_s, end_s] through `positions` from the polynomial's exact arm state at
    /// start_s to rest in `end` at end_s.
    pub fn nodes_joining_to_rest(
        polynomial: &PolynomialTrajectory,
        start_s: f64,
        end_s: f64,
        positions: Vec<[f64; 6]>,
        end: [f64; 6],
    ) -> ArmNodes {
        let ends = [
            arm_state_and_acceleration(polynomial, start_s),
            (end, [0.0; 6], [0.0; 6]),
        ];
        Self::nodes_between(ends, start_s, end_s, positions)
    }

    fn nodes_between(
        ends: [([f64; 6], [f64; 6], [f64; 6]); 2],
        start_s: f64,
        end_s: f64,
        mut positions: Vec<[f64; 6]>,
    ) -> ArmNodes {
        let n = positions.len();
        positions[0] = ends[0].0;
        positions[n - 1] = ends[1].0;
        ArmNodes::through(
            start_s,
            end_s,
            positions,
            [ends[0].1, ends[1].1],
            [ends[0].2, ends[1].2],
        )
    }
}

/// Arm position, rate and acceleration of the polynomial at t.
fn arm_state_and_acceleration(
    polynomial: &PolynomialTrajectory,
    t_s: f64,
) -> ([f64; 6], [f64; 6], [f64; 6]) {
    let (q, qd) = polynomial.state(t_s);
    (
        std::array::from_fn(|j| q[3 + j]),
        std::array::from_fn(|j| qd[3 + j]),
        polynomial.arm_acceleration(t_s),
    )
}

impl JointTrajectory for SplicedTrajectory {
    fn timing(&self) -> Timing {
        self.polynomial.timing
    }

    fn state(&self, t_s: f64) -> ([f64; DOF], [f64; DOF]) {
        let timing = &self.polynomial.timing;
        let (mut q, mut qd) = self.polynomial.state(t_s);
        // The approach nodes end at T1, or at the start of the lead-in when the plan has one;
        // the depart nodes start at T2, or at the end of the hold.
        let segment = if t_s < timing.t1_s {
            self.approach.as_ref().filter(|nodes| t_s < nodes.end_s)
        } else {
            self.depart.as_ref().filter(|nodes| t_s > nodes.start_s)
        };
        if let Some(nodes) = segment {
            let (a, ad) = nodes.state(t_s);
            q[3..].copy_from_slice(&a);
            qd[3..].copy_from_slice(&ad);
        }
        (q, qd)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A polynomial with every coefficient non-zero, so every DOF moves and accelerates.
    fn polynomial() -> PolynomialTrajectory {
        let coefficients = (0..DOF)
            .map(|i| {
                (0..=DEGREES[i])
                    .map(|k| 0.3 * ((i * 7 + k * 3) as f64).sin() + 0.05 * k as f64)
                    .collect()
            })
            .collect();
        PolynomialTrajectory {
            coefficients,
            timing: Timing {
                duration_s: 12.0,
                t1_s: 5.0,
                t2_s: 6.5,
                sg_mps: 0.2,
            },
            parametrisation: Parametrisation::default(),
        }
    }

    /// The polynomial's arm on [a, b] at `n` nodes with the interior moved away from it.
    fn perturbed_nodes(p: &PolynomialTrajectory, a: f64, b: f64, n: usize) -> ArmNodes {
        let (_, mut arm) = SplicedTrajectory::sample_segment(p, a, b, n);
        for (i, node) in arm.iter_mut().enumerate().take(n - 1).skip(1) {
            for (j, v) in node.iter_mut().enumerate() {
                *v += 0.2 * ((i + j) as f64).cos();
            }
        }
        SplicedTrajectory::nodes_joining(p, a, b, arm)
    }

    fn spliced() -> SplicedTrajectory {
        let p = polynomial();
        let t = p.timing;
        SplicedTrajectory {
            approach: Some(perturbed_nodes(&p, 0.0, t.t1_s, 15)),
            depart: Some(perturbed_nodes(&p, t.t2_s, t.duration_s, 12)),
            polynomial: p,
        }
    }

    #[test]
    fn boundary_states_and_the_grasp_interval_are_the_polynomials_bit_for_bit() {
        let s = spliced();
        let p = &s.polynomial;
        let t = p.timing;
        for k in 0..=100 {
            let time = t.t1_s + (t.t2_s - t.t1_s) * k as f64 / 100.0;
            assert_eq!(JointTrajectory::state(&s, time), p.state(time));
        }
        for time in [0.0, t.t1_s, t.t2_s, t.duration_s] {
            assert_eq!(
                JointTrajectory::state(&s, time),
                p.state(time),
                "at {time} s"
            );
        }
        // The base is never changed, the arm is inside the free segments.
        let (q, _) = JointTrajectory::state(&s, 2.3);
        let (qp, _) = p.state(2.3);
        assert_eq!(q[..3], qp[..3]);
        assert!((3..DOF).any(|i| (q[i] - qp[i]).abs() > 1e-3));
    }

    #[test]
    fn a_depart_after_the_hold_leaves_the_hold_period_to_the_polynomial() {
        let p = polynomial();
        let t = p.timing;
        let hold_end = t.t2_s + 0.15;
        let s = SplicedTrajectory {
            approach: None,
            depart: Some(perturbed_nodes(&p, hold_end, t.duration_s, 12)),
            polynomial: p.clone(),
        };
        for k in 0..=30 {
            let time = t.t2_s + (hold_end - t.t2_s) * k as f64 / 30.0;
            assert_eq!(
                JointTrajectory::state(&s, time),
                p.state(time),
                "at {time} s"
            );
        }
        let (q, _) = JointTrajectory::state(&s, 0.5 * (hold_end + t.duration_s));
        let (qp, _) = p.state(0.5 * (hold_end + t.duration_s));
        assert!(
            (3..DOF).any(|i| (q[i] - qp[i]).abs() > 1e-3),
            "refined after the hold"
        );
    }

    /// A depart sent to a carry posture: the polynomial's state at T2 bit for bit, continuous
    /// after it, and at rest exactly in the posture at T; the base untouched.
    #[test]
    fn a_depart_to_rest_ends_in_its_posture_and_joins_at_t2() {
        let p = polynomial();
        let t = p.timing;
        let carry = [0.1, -1.2, 1.6, -0.4, 1.57, 0.0];
        let (_, arm) = SplicedTrajectory::sample_segment(&p, t.t2_s, t.duration_s, 12);
        let s = SplicedTrajectory {
            approach: None,
            depart: Some(SplicedTrajectory::nodes_joining_to_rest(
                &p,
                t.t2_s,
                t.duration_s,
                arm,
                carry,
            )),
            polynomial: p.clone(),
        };
        assert_eq!(JointTrajectory::state(&s, t.t2_s), p.state(t.t2_s));
        let (q, qd) = JointTrajectory::state(&s, t.duration_s);
        let (qp, _) = p.state(t.duration_s);
        assert_eq!(q[..3], qp[..3]);
        for j in 0..6 {
            assert!(
                (q[3 + j] - carry[j]).abs() < 1e-12,
                "joint {j}: {}",
                q[3 + j]
            );
            assert!(qd[3 + j].abs() < 1e-12, "rate of joint {j}: {}", qd[3 + j]);
        }
        let (q, qd) = JointTrajectory::state(&s, t.t2_s + 1e-7);
        let (qb, qdb) = p.state(t.t2_s);
        for i in 3..DOF {
            assert!((q[i] - qb[i]).abs() < 1e-6, "position of DOF {i}");
            assert!((qd[i] - qdb[i]).abs() < 1e-5, "rate of DOF {i}");
        }
    }

    #[test]
    fn the_splice_is_continuous_in_position_and_rate_at_t1_and_t2() {
        let s = spliced();
        let t = s.polynomial.timing;
        for (inside, boundary) in [(t.t1_s - 1e-7, t.t1_s), (t.t2_s + 1e-7, t.t2_s)] {
            let (q, qd) = JointTrajectory::state(&s, inside);
            let (qb, qdb) = JointTrajectory::state(&s, boundary);
            for i in 3..DOF {
                assert!((q[i] - qb[i]).abs() < 1e-6, "position of DOF {i}");
                assert!((qd[i] - qdb[i]).abs() < 1e-5, "rate of DOF {i}");
            }
        }
    }

    #[test]
    fn node_rates_are_the_derivative_of_node_positions() {
        let s = spliced();
        let nodes = s.approach.as_ref().unwrap();
        let h = 1e-6;
        for k in 1..200 {
            let time = nodes.start_s + (nodes.end_s - nodes.start_s) * k as f64 / 200.0;
            let (_, qd) = nodes.state(time);
            let (qp, _) = nodes.state(time + h);
            let (qm, _) = nodes.state(time - h);
            for j in 0..6 {
                let fd = (qp[j] - qm[j]) / (2.0 * h);
                assert!(
                    (fd - qd[j]).abs() < 1e-5 * (1.0 + qd[j].abs()),
                    "joint {j} at {time}"
                );
            }
        }
    }
}
