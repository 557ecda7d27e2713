//! STOMP (Kalakrishnan, Chitta, Theodorou, Pastor, Schaal, ICRA 2011) on the arm's motion over a
//! free segment of the plan: [0, T1] (approach) or [T2, T] (retreat).
//!
//! The polynomial plan may swing the arm needlessly where no grasp constraint holds it; STOMP
//! reshapes those segments by sampling, with no gradients needed. What the paper defines, and
//! this module does:
//! - the arm trajectory is discretised at `n` uniform timesteps;
//! - each iteration draws `K` noisy copies theta + eps_k, eps_k ~ N(0, R^-1) per joint, where
//!   R = A^T A and A is the finite-difference acceleration matrix, so the noise is smooth;
//! - each copy gets a cost per timestep, S(k, i);
//! - per timestep, P(k, i) = exp(-h (S(k, i) - min_k S) / (max_k S - min_k S)), normalised over k;
//! - the raw update dtheta~_i = sum_k P(k, i) eps_k,i is smoothed by M, which is R^-1 with each
//!   column scaled so its largest entry is 1/n, and added to theta;
//! - it stops when the total cost Q(theta) stops changing (relative change below a tolerance for
//!   `patience` iterations in a row) or at the iteration limit.
//!
//! Joint limits are kept as STOMP implementations do: every rollout and every update is
//! clamped to `joint_limits_rad` (the band before the limits is still penalised), since the
//! soft band alone let collision terms push the arm past a limit.
//!
//! Boundary states are kept exactly: the first two and the last two timesteps never move, so
//! positions and finite-difference velocities at both ends are bit for bit those of the input
//! (the grasp segment [T1, T2] that they join is untouched, and with it the probability
//! guarantee). The base is not changed. The returned trajectory is the lowest-cost one seen, so
//! STOMP never makes a segment worse by its own cost.

use nalgebra::{DMatrix, DVector, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use robot::{
    BoxObstacle, CollisionModel, JointVector, KinematicsData, PreparedObstacle, RobotModel,
    ARM_DOF, ARM_START,
};

/// Weights of the per-timestep cost terms. Units make each term comparable: a 1 cm
/// collision shortfall costs as much as 0.1 rad/s of rate excess squared times 10.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct StompWeights {
    /// Per metre of summed sphere-obstacle shortfall below the clearance margin. Default 1000.
    pub obstacle: f64,
    /// Per metre of summed self-collision shortfall below the clearance margin. Default 1000.
    pub self_collision: f64,
    /// Per metre of the open gripper's shortfall from its keep-out margin (the nearest of its
    /// points, at each timestep and between timesteps). Default 10000: at the obstacle weight
    /// (1000) STOMP kept that plan's pads within 0.5 mm of the part, paying the cost rather
    /// than bending the descent (verified 0.854).
    pub gripper: f64,
    /// Per rad^2 of squared distance into the last `joint_limit_band_rad` before a limit.
    /// Default 100.
    pub joint_limit: f64,
    /// Per (rad/s)^2 of squared joint-rate excess over the rate limit. Default 100.
    pub rate_excess: f64,
    /// Per (rad/s^2)^2 of squared joint acceleration (the smoothness term, i.e. the paper's
    /// control cost theta^T R theta spread over timesteps). Default 1e-3.
    pub smoothness: f64,
    /// Per (rad/s)^2 of squared joint rate: with fixed ends its minimum is the straight,
    /// constant-speed joint path, so it is what shortens needless swings. Default 10: at 0.1
    /// the collision terms outweighed it 100 to 1 and STOMP lengthened the joint path by 12%
    /// on the six cases (measured with `bench stomp`, crate README).
    pub velocity: f64,
}

impl Default for StompWeights {
    fn default() -> Self {
        Self {
            obstacle: 1000.0,
            self_collision: 1000.0,
            gripper: 10000.0,
            joint_limit: 100.0,
            rate_excess: 100.0,
            smoothness: 1e-3,
            velocity: 10.0,
        }
    }
}

/// Settings of [`refine`], with documented defaults.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct StompSettings {
    /// Noisy rollouts per iteration (K). Default 10.
    pub rollouts: usize,
    /// Iteration limit. Default 200.
    pub max_iterations: usize,
    /// Standard deviation of the exploration noise at its widest point (rad). Default 0.2.
    pub noise_stddev_rad: f64,
    /// Factor applied to the noise every iteration, so late iterations refine. Default 0.995.
    pub noise_decay: f64,
    /// Sensitivity h of the probability weighting. Default 10 (the paper's value).
    pub sensitivity: f64,
    /// Converged when |dQ| / Q stays below this for `patience` iterations. Default 1e-4.
    pub convergence_tolerance: f64,
    /// Default 8.
    pub patience: usize,
    /// Spheres closer than this to an obstacle are penalised (m). Default 0.05.
    pub clearance_margin_m: f64,
    /// The open gripper's points closer than this to the problem's
    /// [`StompProblem::gripper_keep_out`] box are penalised (m). Default 0.02: the pads of the
    /// shipped plans stay 40-123 mm from the part before the lead-in (so their STOMP results
    /// do not change), while one plan at raised degrees whose STOMP approach brought the pads
    /// within 0.3 mm of the part 1 s before T1 knocked it in 147 of 1000 rollouts (plan crate
    /// README, "STOMP on the approach and depart segments").
    pub gripper_clearance_margin_m: f64,
    /// Spheres of two bodies closer than this are penalised (m). Default 0: the sphere model
    /// of the UR5's compact wrist keeps some pairs within 1-2 cm in ordinary poses.
    pub self_clearance_margin_m: f64,
    /// Width of the band before each joint limit that is penalised (rad). Default 0.2.
    pub joint_limit_band_rad: f64,
    /// Also start from the straight joint path between the fixed ends (blended into the end
    /// rates) and keep whichever start costs less. Default true: the polynomial may swing the
    /// arm needlessly, and sampling alone seldom straightens a long swing.
    pub straight_start: bool,
    pub weights: StompWeights,
    pub seed: u64,
}

impl Default for StompSettings {
    fn default() -> Self {
        Self {
            rollouts: 10,
            max_iterations: 200,
            noise_stddev_rad: 0.2,
            noise_decay: 0.995,
            sensitivity: 10.0,
            convergence_tolerance: 1e-4,
            patience: 8,
            clearance_margin_m: 0.05,
            gripper_clearance_margin_m: 0.02,
            self_clearance_margin_m: 0.0,
            joint_limit_band_rad: 0.2,
            straight_start: true,
            weights: StompWeights::default(),
            seed: 0,
        }
    }
}

impl StompSettings {
    /// Checks every field, naming the one out of range.
    pub fn validate(&self) -> Result<(), StompError> {
        let checks: [(&'static str, f64, bool, &'static str); 15] = [
            (
                "rollouts",
                self.rollouts as f64,
                (2..=1000).contains(&self.rollouts),
                "2 to 1000",
            ),
            (
                "max_iterations",
                self.max_iterations as f64,
                self.max_iterations <= 100_000,
                "0 to 100000",
            ),
            (
                "noise_stddev_rad",
                self.noise_stddev_rad,
                self.noise_stddev_rad > 0.0 && self.noise_stddev_rad <= 1.0,
                "(0, 1]",
            ),
            (
                "noise_decay",
                self.noise_decay,
                self.noise_decay > 0.0 && self.noise_decay <= 1.0,
                "(0, 1]",
            ),
            (
                "sensitivity",
                self.sensitivity,
                self.sensitivity > 0.0 && self.sensitivity <= 100.0,
                "(0, 100]",
            ),
            (
                "convergence_tolerance",
                self.convergence_tolerance,
                self.convergence_tolerance >= 0.0,
                ">= 0",
            ),
            ("patience", self.patience as f64, self.patience >= 1, ">= 1"),
            (
                "clearance_margin_m",
                self.clearance_margin_m,
                self.clearance_margin_m >= 0.0,
                ">= 0",
            ),
            (
                "gripper_clearance_margin_m",
                self.gripper_clearance_margin_m,
                self.gripper_clearance_margin_m >= 0.0,
                ">= 0",
            ),
            (
                "self_clearance_margin_m",
                self.self_clearance_margin_m,
                self.self_clearance_margin_m >= 0.0,
                ">= 0",
            ),
            (
                "joint_limit_band_rad",
                self.joint_limit_band_rad,
                self.joint_limit_band_rad >= 0.0,
                ">= 0",
            ),
            (
                "weights.obstacle",
                self.weights.obstacle,
                self.weights.obstacle >= 0.0,
                ">= 0",
            ),
            (
                "weights.gripper",
                self.weights.gripper,
                self.weights.gripper >= 0.0,
                ">= 0",
            ),
            (
                "weights.rate_excess",
                self.weights.rate_excess,
                self.weights.rate_excess >= 0.0,
                ">= 0",
            ),
            (
                "weights.smoothness",
                self.weights.smoothness,
                self.weights.smoothness >= 0.0,
                ">= 0",
            ),
        ];
        let more = [
            ("weights.self_collision", self.weights.self_collision),
            ("weights.joint_limit", self.weights.joint_limit),
            ("weights.velocity", self.weights.velocity),
        ];
        for (field, value, ok, allowed) in checks {
            if !ok || !value.is_finite() {
                return Err(StompError::BadSetting {
                    field,
                    value,
                    allowed,
                });
            }
        }
        for (field, value) in more {
            if !(value.is_finite() && value >= 0.0) {
                return Err(StompError::BadSetting {
                    field,
                    value,
                    allowed: ">= 0",
                });
            }
        }
        Ok(())
    }
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StompError {
    #[error("STOMP setting {field} = {value} is out of range ({allowed})")]
    BadSetting {
        field: &'static str,
        value: f64,
        allowed: &'static str,
    },
    #[error("STOMP segment: {0}")]
    BadSegment(String),
}

/// A free segment of the plan at uniform timesteps: the base pose (fixed) and the arm's joint
/// values (to refine) at each.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmSegment {
    pub dt_s: f64,
    pub base: Vec<[f64; 3]>,
    pub arm: Vec<[f64; ARM_DOF]>,
}

/// What the segment must respect: robot, collision spheres, obstacles and rate limits.
pub struct StompProblem<'a> {
    pub model: &'a RobotModel,
    pub collision: &'a CollisionModel,
    pub obstacles: &'a [BoxObstacle],
    /// Joint-rate limit per arm joint (rad/s).
    pub rate_limits: [f64; ARM_DOF],
    /// Range per arm joint (rad) whose last `joint_limit_band_rad` is penalised: the model's
    /// limits, or the planner's tighter planning ranges.
    pub joint_limits_rad: [(f64, f64); ARM_DOF],
    /// A box the open gripper keeps `gripper_clearance_margin_m` from (the part, on the
    /// approach): the collision spheres do not cover the pads.
    pub gripper_keep_out: Option<GripperKeepOut<'a>>,
}

/// The open gripper against a box: points on its pads and palm in the TCP frame.
#[derive(Clone, Copy, Debug)]
pub struct GripperKeepOut<'a> {
    pub part: &'a BoxObstacle,
    pub points_tcp: &'a [Vector3<f64>],
}

impl<'a> StompProblem<'a> {
    /// The model's own joint limits.
    pub fn model_limits(model: &RobotModel) -> [(f64, f64); ARM_DOF] {
        let joints = model.joints();
        std::array::from_fn(|j| (joints[ARM_START + j].lower, joints[ARM_START + j].upper))
    }
}

/// Per-segment figures for the plan's report.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SegmentReport {
    pub cost_before: f64,
    pub cost_after: f64,
    pub path_length_before_rad: f64,
    pub path_length_after_rad: f64,
    pub peak_rate_before_rad_s: f64,
    pub peak_rate_after_rad_s: f64,
    /// Smallest sphere-obstacle distance over the segment's timesteps (m); infinite without
    /// obstacles.
    pub clearance_before_m: f64,
    pub clearance_after_m: f64,
    /// Smallest self-collision distance over the segment's timesteps (m).
    pub self_clearance_before_m: f64,
    pub self_clearance_after_m: f64,
    /// Where the iterations started: `polynomial` (the input) or `straight` (the straight
    /// joint path, when it cost less).
    pub start: StompStart,
    pub iterations: usize,
    pub converged: bool,
}

/// The start of STOMP's iterations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StompStart {
    Polynomial,
    Straight,
}

/// Timesteps held fixed at each end (positions and end velocities).
const FIXED: usize = 2;

/// STOMP on one segment. Deterministic for a given `settings.seed`.
pub fn refine(
    segment: &ArmSegment,
    problem: &StompProblem,
    settings: &StompSettings,
) -> Result<(ArmSegment, SegmentReport), StompError> {
    settings.validate()?;
    let n = segment.arm.len();
    check_segment(segment, problem)?;
    let free = n - 2 * FIXED;
    let mut scratch = Scratch::new(problem, segment, settings);
    let initial_cost = scratch.total_cost(segment, &segment.arm, settings);
    let before = summarize(segment, &segment.arm, problem, &mut scratch);
    if free == 0 {
        let report = report(
            before,
            before,
            initial_cost,
            initial_cost,
            StompStart::Polynomial,
            0,
            true,
        );
        return Ok((segment.clone(), report));
    }

    let smoothing = Smoothing::new(free);
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let (mut theta, mut start_cost, mut start) =
        (segment.arm.clone(), initial_cost, StompStart::Polynomial);
    if settings.straight_start {
        for fraction in STRAIGHT_BLEND_FRACTIONS {
            let mut straight = straight_path(&segment.arm, fraction);
            for point in &mut straight[FIXED..n - FIXED] {
                for (v, (lo, hi)) in point.iter_mut().zip(problem.joint_limits_rad) {
                    *v = v.clamp(lo, hi);
                }
            }
            let cost = scratch.total_cost(segment, &straight, settings);
            if cost < start_cost {
                (theta, start_cost, start) = (straight, cost, StompStart::Straight);
            }
        }
    }
    let (mut best, mut best_cost) = (theta.clone(), start_cost);
    let mut last_cost = start_cost;
    let mut calm = 0;
    let mut iterations = 0;
    let mut converged = false;
    let mut stddev = settings.noise_stddev_rad;
    let k_count = settings.rollouts;
    // noise[k][j] is the free-point noise of joint j in rollout k.
    let mut noise = vec![vec![DVector::zeros(free); ARM_DOF]; k_count];
    let mut costs = vec![vec![0.0; n]; k_count];
    let mut noisy = theta.clone();
    let mut z = DVector::zeros(free);
    let mut weights = vec![0.0; k_count];
    let mut raw = vec![DVector::zeros(free); ARM_DOF];
    let mut delta = DVector::zeros(free);
    while iterations < settings.max_iterations {
        iterations += 1;
        for k in 0..k_count {
            for j in 0..ARM_DOF {
                z.iter_mut()
                    .for_each(|v| *v = StandardNormal.sample(&mut rng));
                smoothing.correlate(&z, stddev, &mut noise[k][j]);
            }
            for (i, point) in noisy.iter_mut().enumerate().take(n - FIXED).skip(FIXED) {
                for j in 0..ARM_DOF {
                    let (lo, hi) = problem.joint_limits_rad[j];
                    point[j] = (theta[i][j] + noise[k][j][i - FIXED]).clamp(lo, hi);
                }
            }
            scratch.timestep_costs(segment, &noisy, settings, &mut costs[k]);
        }
        // Probability weighting per timestep, then the raw update per joint.
        for i in 0..free {
            let t = i + FIXED;
            let (lo, hi) = costs
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
                    (lo.min(c[t]), hi.max(c[t]))
                });
            if hi - lo > 1e-12 * hi.abs().max(1.0) {
                for (w, c) in weights.iter_mut().zip(&costs) {
                    *w = (-settings.sensitivity * (c[t] - lo) / (hi - lo)).exp();
                }
            } else {
                weights.fill(1.0);
            }
            let total: f64 = weights.iter().sum();
            for (j, raw_j) in raw.iter_mut().enumerate() {
                raw_j[i] = (0..k_count)
                    .map(|k| weights[k] / total * noise[k][j][i])
                    .sum();
            }
        }
        for (j, raw_j) in raw.iter().enumerate() {
            delta.gemv(1.0, &smoothing.m, raw_j, 0.0);
            let (lo, hi) = problem.joint_limits_rad[j];
            for i in 0..free {
                theta[i + FIXED][j] = (theta[i + FIXED][j] + delta[i]).clamp(lo, hi);
            }
        }
        let cost = scratch.total_cost(segment, &theta, settings);
        if cost < best_cost {
            best_cost = cost;
            best.clone_from(&theta);
        }
        let change = (last_cost - cost).abs() / last_cost.abs().max(1e-12);
        calm = if change < settings.convergence_tolerance {
            calm + 1
        } else {
            0
        };
        tracing::trace!(iterations, cost, best_cost, change, "STOMP iteration");
        last_cost = cost;
        stddev *= settings.noise_decay;
        if calm >= settings.patience {
            converged = true;
            break;
        }
    }
    let refined = ArmSegment {
        dt_s: segment.dt_s,
        base: segment.base.clone(),
        arm: best,
    };
    let after = summarize(segment, &refined.arm, problem, &mut scratch);
    let report = report(
        before,
        after,
        initial_cost,
        best_cost,
        start,
        iterations,
        converged,
    );
    Ok((refined, report))
}

fn check_segment(segment: &ArmSegment, problem: &StompProblem) -> Result<(), StompError> {
    let n = segment.arm.len();
    if n < 2 * FIXED + 1 {
        return Err(StompError::BadSegment(format!(
            "{n} timesteps; at least {} are needed (two fixed at each end)",
            2 * FIXED + 1
        )));
    }
    if segment.base.len() != n {
        return Err(StompError::BadSegment(format!(
            "{} base poses for {n} arm timesteps",
            segment.base.len()
        )));
    }
    if !(segment.dt_s.is_finite() && segment.dt_s > 0.0) {
        return Err(StompError::BadSegment(format!(
            "dt_s = {} must be positive",
            segment.dt_s
        )));
    }
    let finite = segment
        .arm
        .iter()
        .flatten()
        .chain(segment.base.iter().flatten())
        .all(|v| v.is_finite());
    if !finite {
        return Err(StompError::BadSegment("a joint value is not finite".into()));
    }
    if let Some((j, (lo, hi))) = problem
        .joint_limits_rad
        .iter()
        .enumerate()
        .find(|(_, (lo, hi))| !(lo.is_finite() && hi.is_finite() && lo <= hi))
    {
        return Err(StompError::BadSegment(format!(
            "joint limits of arm joint {j}: [{lo}, {hi}] is not a finite range"
        )));
    }
    if problem
        .rate_limits
        .iter()
        .any(|r| !(r.is_finite() && *r > 0.0))
    {
        return Err(StompError::BadSegment(format!(
            "rate limits {:?} must be positive",
            problem.rate_limits
        )));
    }
    Ok(())
}

/// The finite-difference smoothing of STOMP over the free timesteps.
struct Smoothing {
    /// Lower Cholesky factor of R^-1 scaled to unit largest variance: noise = factor * z.
    noise_factor: DMatrix<f64>,
    /// R^-1 with each column scaled so its largest entry is 1 / free.
    m: DMatrix<f64>,
}

impl Smoothing {
    fn new(free: usize) -> Self {
        // Accelerations x[i-1] - 2 x[i] + x[i+1] at every timestep that touches a free point;
        // the fixed points contribute constants, so only the free columns enter A.
        let rows = free + 2;
        let a = DMatrix::from_fn(rows, free, |r, c| {
            // Row r is the acceleration centred on free index r - 1.
            match r as i64 - 1 - c as i64 {
                0 => -2.0,
                1 | -1 => 1.0,
                _ => 0.0,
            }
        });
        let r = a.transpose() * &a;
        let r_inv = r
            .cholesky()
            .expect("A^T A of the second-difference matrix is positive definite")
            .inverse();
        let max_variance = r_inv.diagonal().max();
        let noise_factor = (&r_inv / max_variance)
            .cholesky()
            .expect("a scaled inverse of a positive definite matrix is positive definite")
            .l();
        let mut m = r_inv.clone();
        for mut column in m.column_iter_mut() {
            let peak = column.max();
            column /= peak * free as f64;
        }
        Self { noise_factor, m }
    }

    /// `out = stddev * noise_factor * z`, using that the factor is lower triangular.
    fn correlate(&self, z: &DVector<f64>, stddev: f64, out: &mut DVector<f64>) {
        let free = z.len();
        let out = out.as_mut_slice();
        out.fill(0.0);
        let factor = self.noise_factor.as_slice();
        for (c, zc) in z.iter().enumerate() {
            let zc = zc * stddev;
            let column = &factor[c * free + c..(c + 1) * free];
            for (o, l) in out[c..].iter_mut().zip(column) {
                *o += l * zc;
            }
        }
    }
}

/// The cost evaluation of one segment, with what does not change between rollouts computed
/// once: the obstacles' headings, the obstacle shortfall of the base's spheres at each
/// timestep (the base is fixed) and the collision cost of the fixed end timesteps.
struct Scratch<'a> {
    problem: &'a StompProblem<'a>,
    data: KinematicsData<f64>,
    limits: [(f64, f64); ARM_DOF],
    obstacles: Vec<PreparedObstacle>,
    /// The keep-out box, the gripper's points and the farthest of them from the TCP.
    keep_out: Option<(PreparedObstacle, &'a [Vector3<f64>], f64)>,
    centers: Vec<Vector3<f64>>,
    /// Weighted obstacle shortfall of the base's spheres per timestep.
    base_collision: Vec<f64>,
    /// Whole collision cost of the fixed timesteps (the others are NaN, never read).
    fixed_collision: Vec<f64>,
    /// TCP frame per timestep at the arm last costed there: [`Self::timestep_costs`] costs
    /// every free timestep of a rollout before the keep-out's intervals read these.
    tcp: Vec<robot::Frame<f64>>,
}

impl<'a> Scratch<'a> {
    fn new(problem: &'a StompProblem<'a>, segment: &ArmSegment, s: &StompSettings) -> Self {
        let n = segment.arm.len();
        let mut scratch = Self {
            problem,
            data: problem.model.data(),
            limits: problem.joint_limits_rad,
            obstacles: problem
                .obstacles
                .iter()
                .map(BoxObstacle::prepared)
                .collect(),
            keep_out: problem.gripper_keep_out.map(|k| {
                let reach = k.points_tcp.iter().map(|p| p.norm()).fold(0.0, f64::max);
                (k.part.prepared(), k.points_tcp, reach)
            }),
            centers: Vec::new(),
            base_collision: vec![0.0; n],
            fixed_collision: vec![f64::NAN; n],
            tcp: vec![robot::Frame::identity(); n],
        };
        for i in 0..n {
            let q = Self::configuration(&segment.base[i], &segment.arm[i]);
            problem.model.joint_frames(&q, &mut scratch.data);
            problem
                .collision
                .sphere_centers(&scratch.data, &mut scratch.centers);
            scratch.base_collision[i] = s.weights.obstacle
                * problem.collision.obstacle_shortfall(
                    &scratch.data,
                    &scratch.centers,
                    &scratch.obstacles,
                    s.clearance_margin_m,
                    0..ARM_START,
                );
        }
        for i in (0..FIXED.min(n)).chain(n.saturating_sub(FIXED)..n) {
            scratch.fixed_collision[i] = scratch.collision_cost(segment, i, &segment.arm[i], s);
        }
        scratch
    }

    fn configuration(base: &[f64; 3], arm: &[f64; ARM_DOF]) -> JointVector<f64> {
        let mut q = JointVector::zeros();
        q.fixed_rows_mut::<3>(0).copy_from_slice(base);
        q.fixed_rows_mut::<ARM_DOF>(ARM_START).copy_from_slice(arm);
        q
    }

    /// Weighted obstacle and self-collision shortfall of timestep `i` with the arm at `arm`.
    fn collision_cost(
        &mut self,
        segment: &ArmSegment,
        i: usize,
        arm: &[f64; ARM_DOF],
        s: &StompSettings,
    ) -> f64 {
        let (model, collision) = (self.problem.model, self.problem.collision);
        let q = Self::configuration(&segment.base[i], arm);
        model.joint_frames(&q, &mut self.data);
        collision.sphere_centers(&self.data, &mut self.centers);
        let arm_obstacle = collision.obstacle_shortfall(
            &self.data,
            &self.centers,
            &self.obstacles,
            s.clearance_margin_m,
            ARM_START..usize::MAX,
        );
        let own = collision.self_shortfall(&self.data, &self.centers, s.self_clearance_margin_m);
        self.tcp[i] = self.data.tcp;
        let margin = s.gripper_clearance_margin_m;
        let gripper = self.keep_out.as_ref().map_or(0.0, |(part, points, reach)| {
            gripper_shortfall(part, points, *reach, margin, &self.data.tcp)
        });
        self.base_collision[i]
            + s.weights.obstacle * arm_obstacle
            + s.weights.gripper * gripper
            + s.weights.self_collision * own
    }

    /// The gripper's largest shortfall from its keep-out margin between timesteps `i` and
    /// `i + 1`, on configurations interpolated linearly between them at most a margin of TCP
    /// travel apart (so a point between them stays at least half the margin clear). The base
    /// carries the gripper at up to 2 m/s, 0.1-0.2 m between timesteps, so the pads can pass
    /// through the part between two timesteps that both keep clear of it. Intervals whose
    /// ends' TCPs are both farther from the box than the gripper's reach, the margin and the
    /// travel are skipped, and so is the point set wherever the TCP itself is that far.
    fn gripper_shortfall_between(
        &mut self,
        segment: &ArmSegment,
        i: usize,
        arm: &[[f64; ARM_DOF]],
        s: &StompSettings,
    ) -> f64 {
        let Some((part, points, reach)) = self.keep_out.clone() else {
            return 0.0;
        };
        let margin = s.gripper_clearance_margin_m;
        let ends = [self.tcp[i], self.tcp[i + 1]];
        let travel = (ends[1].translation - ends[0].translation).norm();
        // Every configuration between the ends has its TCP within `travel` of one of them
        // (the joint interpolation bends the TCP's path little over one interval).
        let far = reach + margin + travel;
        if ends
            .iter()
            .all(|tcp| part.signed_distance(&tcp.translation) > far)
        {
            return 0.0;
        }
        let pieces = (travel / margin.max(1e-3)).ceil().clamp(1.0, 64.0) as usize;
        let (from, to) = (&segment.base[i], &segment.base[i + 1]);
        // The heading the short way round, should the samples' yaw wrap between them.
        let turn = (to[2] - from[2] + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        let mut worst = 0.0f64;
        for k in 1..pieces {
            let w = k as f64 / pieces as f64;
            let lerp = |a: f64, b: f64| a + w * (b - a);
            let base = [
                lerp(from[0], to[0]),
                lerp(from[1], to[1]),
                from[2] + w * turn,
            ];
            let q: [f64; ARM_DOF] = std::array::from_fn(|j| lerp(arm[i][j], arm[i + 1][j]));
            self.problem
                .model
                .joint_frames(&Self::configuration(&base, &q), &mut self.data);
            worst = worst.max(gripper_shortfall(
                &part,
                points,
                reach,
                margin,
                &self.data.tcp,
            ));
        }
        worst
    }

    /// Cost of every timestep of `arm` (the fixed ends included, for the total).
    fn timestep_costs(
        &mut self,
        segment: &ArmSegment,
        arm: &[[f64; ARM_DOF]],
        s: &StompSettings,
        out: &mut [f64],
    ) {
        let n = arm.len();
        let dt = segment.dt_s;
        let w = &s.weights;
        for i in 0..n {
            let mut cost = if i < FIXED || i + FIXED >= n {
                self.fixed_collision[i]
            } else {
                self.collision_cost(segment, i, &arm[i], s)
            };
            for j in 0..ARM_DOF {
                let (lo, hi) = self.limits[j];
                let into_band = (lo + s.joint_limit_band_rad - arm[i][j])
                    .max(arm[i][j] - (hi - s.joint_limit_band_rad))
                    .max(0.0);
                cost += w.joint_limit * into_band * into_band;
                let rate = joint_rate(arm, i, j, dt);
                let excess = (rate.abs() - self.problem.rate_limits[j]).max(0.0);
                cost += w.rate_excess * excess * excess + w.velocity * rate * rate;
                if i > 0 && i + 1 < n {
                    let acc = (arm[i - 1][j] - 2.0 * arm[i][j] + arm[i + 1][j]) / (dt * dt);
                    cost += w.smoothness * acc * acc;
                }
            }
            out[i] = cost;
        }
        // After every timestep's TCP is known.
        if self.keep_out.is_some() {
            for i in 0..n.saturating_sub(1) {
                out[i] += w.gripper * self.gripper_shortfall_between(segment, i, arm, s);
            }
        }
    }

    /// Q(theta): the summed timestep costs, times dt so it does not depend on the resolution.
    fn total_cost(
        &mut self,
        segment: &ArmSegment,
        arm: &[[f64; ARM_DOF]],
        s: &StompSettings,
    ) -> f64 {
        let mut costs = vec![0.0; arm.len()];
        self.timestep_costs(segment, arm, s, &mut costs);
        costs.iter().sum::<f64>() * segment.dt_s
    }
}

/// How far the nearest of the gripper's `points` (TCP frame, none farther than `reach` from
/// the TCP) at `tcp` is inside `margin` of `part` (0 when clear); the points are skipped when
/// the TCP itself is farther than `reach + margin`.
fn gripper_shortfall(
    part: &PreparedObstacle,
    points: &[Vector3<f64>],
    reach: f64,
    margin: f64,
    tcp: &robot::Frame<f64>,
) -> f64 {
    if part.signed_distance(&tcp.translation) > reach + margin {
        return 0.0;
    }
    let nearest = points
        .iter()
        .map(|p| part.signed_distance(&tcp.transform_point(p)))
        .fold(f64::INFINITY, f64::min);
    (margin - nearest).max(0.0)
}

/// Blend lengths of the straight start, as fractions of the free span: each is tried and the
/// cheapest kept (a short blend keeps the path straight, a long one the accelerations low).
const STRAIGHT_BLEND_FRACTIONS: [f64; 3] = [0.1, 0.25, 0.5];

/// The straight joint path between the innermost fixed timesteps, joined at each end to the
/// fixed timesteps' rate by a cubic Hermite blend over `blend_fraction` of the span: the
/// shortest joint path that keeps the boundary states (the fixed timesteps are copied bit
/// for bit).
fn straight_path(arm: &[[f64; ARM_DOF]], blend_fraction: f64) -> Vec<[f64; ARM_DOF]> {
    let n = arm.len();
    let (a, b) = (FIXED - 1, n - FIXED);
    let span = (b - a) as f64;
    let w = (blend_fraction * span).round().clamp(1.0, span / 2.0);
    let mut out = arm.to_vec();
    for (i, point) in out.iter_mut().enumerate().take(b).skip(a + 1) {
        let u = (i - a) as f64;
        for j in 0..ARM_DOF {
            // Per-timestep slopes: the line's, and the fixed ends' one-sided differences.
            let line_slope = (arm[b][j] - arm[a][j]) / span;
            let line = |u: f64| arm[a][j] + line_slope * u;
            point[j] = if u < w {
                hermite(
                    arm[a][j],
                    arm[a][j] - arm[a - 1][j],
                    line(w),
                    line_slope,
                    w,
                    u,
                )
            } else if u > span - w {
                let end_slope = arm[b + 1][j] - arm[b][j];
                hermite(
                    line(span - w),
                    line_slope,
                    arm[b][j],
                    end_slope,
                    w,
                    u - (span - w),
                )
            } else {
                line(u)
            };
        }
    }
    out
}

/// Cubic Hermite from (p0, slope m0) to (p1, slope m1) over `w` steps, at step `u`.
fn hermite(p0: f64, m0: f64, p1: f64, m1: f64, w: f64, u: f64) -> f64 {
    let s = u / w;
    let (s2, s3) = (s * s, s * s * s);
    (2.0 * s3 - 3.0 * s2 + 1.0) * p0
        + (s3 - 2.0 * s2 + s) * w * m0
        + (-2.0 * s3 + 3.0 * s2) * p1
        + (s3 - s2) * w * m1
}

/// Finite-difference rate of joint `j` at timestep `i`: central inside, one-sided at the ends.
fn joint_rate(arm: &[[f64; ARM_DOF]], i: usize, j: usize, dt: f64) -> f64 {
    let n = arm.len();
    if i == 0 {
        (arm[1][j] - arm[0][j]) / dt
    } else if i == n - 1 {
        (arm[n - 1][j] - arm[n - 2][j]) / dt
    } else {
        (arm[i + 1][j] - arm[i - 1][j]) / (2.0 * dt)
    }
}

#[derive(Clone, Copy)]
struct Summary {
    path_length_rad: f64,
    peak_rate_rad_s: f64,
    clearance_m: f64,
    self_clearance_m: f64,
}

fn summarize(
    segment: &ArmSegment,
    arm: &[[f64; ARM_DOF]],
    problem: &StompProblem,
    scratch: &mut Scratch,
) -> Summary {
    let path = arm
        .windows(2)
        .map(|w| {
            (0..ARM_DOF)
                .map(|j| (w[1][j] - w[0][j]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .sum();
    let peak = (0..arm.len())
        .flat_map(|i| (0..ARM_DOF).map(move |j| (i, j)))
        .map(|(i, j)| joint_rate(arm, i, j, segment.dt_s).abs())
        .fold(0.0, f64::max);
    let (clearance, self_clearance) = arm
        .iter()
        .zip(&segment.base)
        .map(|(a, b)| {
            let q = Scratch::configuration(b, a);
            let c = problem.collision.clearance(
                problem.model,
                &q,
                problem.obstacles,
                0.0,
                0.0,
                &mut scratch.data,
            );
            (c.min_obstacle_m, c.min_self_m)
        })
        .fold((f64::INFINITY, f64::INFINITY), |(o, s), (a, b)| {
            (o.min(a), s.min(b))
        });
    Summary {
        path_length_rad: path,
        peak_rate_rad_s: peak,
        clearance_m: clearance,
        self_clearance_m: self_clearance,
    }
}

fn report(
    before: Summary,
    after: Summary,
    cost_before: f64,
    cost_after: f64,
    start: StompStart,
    iterations: usize,
    converged: bool,
) -> SegmentReport {
    SegmentReport {
        cost_before,
        cost_after,
        path_length_before_rad: before.path_length_rad,
        path_length_after_rad: after.path_length_rad,
        peak_rate_before_rad_s: before.peak_rate_rad_s,
        peak_rate_after_rad_s: after.peak_rate_rad_s,
        clearance_before_m: before.clearance_m,
        clearance_after_m: after.clearance_m,
        self_clearance_before_m: before.self_clearance_m,
        self_clearance_after_m: after.self_clearance_m,
        start,
        iterations,
        converged,
    }
}
