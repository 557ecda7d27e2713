//! The planning problem of one scenario, the paper's five-stage successive refinement, and the
//! no-sequencing baseline.
//!
//! Stages (paper Sec. V-B), each minimising T from the previous stage's solution:
//! 1. C_mbpath (non-holonomic band, base speed, base in A_g on [T1,T2]), C_i,f (start, goal),
//!    C_joints (joint limits and rates), plus the ordering 0 <= T1 < T2 <= T with the
//!    closing-time rule, which every stage carries because S_c is defined by it;
//! 2. + C_gT2 (grasp pose at T2); 3. + C_jacobian (TCP twist (S_g n_g, 0) on [T1,T2]);
//! 4. + C_uncertainty (gamma <= rho_sigma(S_g, S_c)); 5. + C_coll (self and external).
//!
//! A stage that does not converge with the scenario's backend is retried with the other backend
//! when `solver.fallback` is set: from the failed attempt's point when that is nearly feasible
//! (violation <= 1e-3, a polish), else from the stage's seed (SLSQP then with one function
//! evaluation per allowed iteration instead of three: a second try, not a polish); an Ipopt
//! attempt that ends nearly feasible without passing its optimality test is then polished by
//! SLSQP. The stages of `Scenario::slsqp_first_stages` (flat stage 4 by default) start with
//! SLSQP and fall back to Ipopt. Every attempt is recorded in the stage record and counted in
//! the benchmark figures.

use std::sync::Arc;
use std::time::Instant;

use nalgebra::{DMatrix, DVector, Matrix6, SVector, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::base_clearance::BaseClearance;
use crate::check::{check_trajectory, continuity_check, CheckReport};
use crate::collision_runs::{collision_runs, CollisionRun};
use crate::error::PlanError;
use crate::free_segments::{refine_free_segments, SegmentRecord};
use crate::groups::*;
use crate::kinematics::Kinematics;
use crate::nlp::{
    DenseIpmSolver, InfeasibleStallRule, IpoptSolver, NlpProblem, NlpSolver, SlsqpSolver,
    SolveStatus, SolverSettings, StallRule,
};
use crate::output::{base_motion_metrics, PlanMetrics};
use crate::parametrisation::{
    DecisionLayout, Interval, LeadWindow, Parametrisation, PolynomialTrajectory, SampleTime,
    Timing, ALL_INTERVALS, DEGREES, DOF,
};
use crate::part_clearance::part_clearance_check;
use crate::probability::{HoldSpeed, SuccessProbability};
use crate::program::{Objective, TrajectoryProgram, VariableBounds};
use crate::scenario::{
    ArmCollisionScope, FirstSequence, Limits, Scenario, SolverBackend, GRIPPER_FULL_OPENING_M,
};
use crate::stomp::StompProblem;
use crate::trajectory::{JointTrajectory, SplicedTrajectory};

/// One refinement stage of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage {
    BasePath,
    GraspPose,
    GraspVelocity,
    Uncertainty,
    Collision,
}

impl Stage {
    pub const SEQUENCE: [Stage; 5] = [
        Stage::BasePath,
        Stage::GraspPose,
        Stage::GraspVelocity,
        Stage::Uncertainty,
        Stage::Collision,
    ];

    pub fn number(self) -> usize {
        Self::SEQUENCE.iter().position(|s| *s == self).unwrap_or(0) + 1
    }
}

/// Rows of the robot's spheres against the obstacles on every interval, at the collision rows'
/// own density (`discretisation.collision_samples_per_interval`).
fn on_collision_samples<C: PointConstraint>(
    constraint: C,
    scenario: &Scenario,
    layout: DecisionLayout,
) -> SampledGroup<C> {
    SampledGroup::new(
        constraint,
        &ALL_INTERVALS,
        scenario.discretisation.collision_samples_per_interval,
        layout,
    )
}

/// Every group of the formulation, built once per scenario and shared by the stages.
pub struct GroupCatalogue {
    pub timing: Arc<dyn ConstraintGroup>,
    pub start: Arc<dyn ConstraintGroup>,
    pub goal: Arc<dyn ConstraintGroup>,
    pub nonholonomic: Arc<dyn ConstraintGroup>,
    pub base_speed: Arc<dyn ConstraintGroup>,
    /// The flat base's speed on its velocity control points, which replaces `base_speed` in
    /// stage 5 (and so in the check, whose dense rows are the same). Stages 1-4 keep the
    /// sampled rows: the hull from stage 1 on changed their iterates and lost flat plans
    /// (crate README, "Flat parametrisation", "Base speed on the control points").
    pub base_speed_hull: Option<Arc<dyn ConstraintGroup>>,
    /// The flat base never reverses (every stage: a stage that may reverse hands its cusp on).
    pub forward_motion: Option<Arc<dyn ConstraintGroup>>,
    pub grasp_area: Arc<dyn ConstraintGroup>,
    pub joint_limits: Arc<dyn ConstraintGroup>,
    pub joint_rates: Arc<dyn ConstraintGroup>,
    pub grasp_pose: Arc<GraspPose>,
    pub grasp_velocity: Arc<dyn ConstraintGroup>,
    pub uncertainty: Arc<dyn ConstraintGroup>,
    pub collision: Arc<SampledGroup<CollisionAvoidance>>,
    /// The optional acceleration limits (stage 1 on, beside the rates).
    pub acceleration: Option<Arc<dyn ConstraintGroup>>,
    /// The hold after T2 (stage 3 on, beside the grasp twist it extends).
    pub hold: Option<Arc<dyn ConstraintGroup>>,
    /// The lead-in before T1 (stage 3 on, likewise).
    pub lead_in: Option<Arc<dyn ConstraintGroup>>,
    /// The arm's carry posture at T (`refinement.depart_posture`): stages 1-4, and stage 5
    /// and the check with `refinement.depart_posture_stage5`.
    pub depart_posture: Option<Arc<dyn ConstraintGroup>>,
    pub depart_posture_stage5: bool,
    /// The base spheres' clearance in stages 1-4 ([`Scenario::base_clearance_early`]).
    pub base_clearance: Option<Arc<dyn ConstraintGroup>>,
}

impl GroupCatalogue {
    /// The groups of one stage, in a fixed order.
    pub fn stage(&self, stage: Stage) -> Vec<Arc<dyn ConstraintGroup>> {
        let n = stage.number();
        let base_speed = match &self.base_speed_hull {
            Some(hull) if n >= 5 => hull.clone(),
            _ => self.base_speed.clone(),
        };
        let mut g: Vec<Arc<dyn ConstraintGroup>> = vec![
            self.timing.clone(),
            self.nonholonomic.clone(),
            base_speed,
            self.grasp_area.clone(),
            self.start.clone(),
            self.goal.clone(),
            self.joint_limits.clone(),
            self.joint_rates.clone(),
        ];
        g.extend(self.forward_motion.clone());
        g.extend(self.acceleration.clone());
        if n <= 4 || self.depart_posture_stage5 {
            g.extend(self.depart_posture.clone());
        }
        if n <= 4 {
            g.extend(self.base_clearance.clone());
        }
        if n >= 2 {
            g.push(self.grasp_pose.clone());
        }
        if n >= 3 {
            g.push(self.grasp_velocity.clone());
            g.extend(self.lead_in.clone());
            g.extend(self.hold.clone());
        }
        if n >= 4 {
            g.push(self.uncertainty.clone());
        }
        if n >= 5 {
            g.push(self.collision.clone());
        }
        g
    }

    pub fn all(&self) -> Vec<Arc<dyn ConstraintGroup>> {
        self.stage(Stage::Collision)
    }

    /// Stage 5's groups but its collision rows (which the stage builds for its scope).
    fn collision_stage_base(&self) -> Vec<Arc<dyn ConstraintGroup>> {
        let collision: Arc<dyn ConstraintGroup> = self.collision.clone();
        let mut g = self.stage(Stage::Collision);
        g.retain(|x| !Arc::ptr_eq(x, &collision));
        g
    }
}

/// One solver call of a stage.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Attempt {
    pub backend: String,
    pub status: SolveStatus,
    pub iterations: usize,
    pub solve_time_s: f64,
    #[serde(rename = "T_s")]
    pub duration_s: f64,
    pub max_violation: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StageRecord {
    /// 1..=5 in the sequential method; 0 for the no-sequencing baseline's single solve.
    pub stage: usize,
    pub name: String,
    pub groups: Vec<String>,
    pub converged: bool,
    pub attempts: Vec<Attempt>,
    /// Collision instants added by sample refinement (stage 5 only; see
    /// [`PlanningProblem::solve_sequential_until`]).
    #[serde(default)]
    pub refined_samples: usize,
    /// Stage 5 only: where the stage's seed (stage 4's result) collides, on the check's grid;
    /// what the collision rows ask of the stage before it starts.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub seed_collisions: Vec<CollisionRun>,
    /// Stage 1 only: the seed its result came from when the first seed failed (see
    /// [`Stage1Retry`]); the attempts of every try are in `attempts`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed_retry: Option<Stage1Retry>,
    /// Largest row violation of each of this stage's groups at the stage's result.
    pub group_violations: Vec<(String, f64)>,
    pub solve_time_s: f64,
    /// The stage's result (not serialised: the summary carries the final one).
    #[serde(skip)]
    pub trajectory: Option<PolynomialTrajectory>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlanOutcome {
    pub method: String,
    pub stages: Vec<StageRecord>,
    /// The last stage's result (present even when it failed, for diagnosis).
    pub trajectory: Option<PolynomialTrajectory>,
    pub check: Option<CheckReport>,
    pub metrics: Option<PlanMetrics>,
    pub solve_time_s: f64,
    /// Every stage converged and the independent check passed.
    pub succeeded: bool,
    /// The stages of the first sequence when it failed and the other one produced this
    /// outcome (see [`PlanningProblem::solve_sequential`]).
    #[serde(default)]
    pub retried_stages: Vec<StageRecord>,
    /// What the check and the output judge: the polynomial with the STOMP-refined free
    /// segments spliced in (or the polynomial alone). Not serialised: the trajectory file
    /// carries it.
    #[serde(skip)]
    pub final_trajectory: Option<SplicedTrajectory>,
    /// STOMP on the free segments, when it ran.
    #[serde(default)]
    pub stomp: Option<StompRun>,
    /// The scope of the arm's collision rows in the stage 5 that produced this outcome.
    pub stage5_arm_collisions: ArmCollisionScope,
    /// With `grasp_window`: that stage 5 and the check of its spliced result, when they did
    /// not give the plan and stage 5 was solved again with every collision row.
    #[serde(default)]
    pub grasp_window: Option<GraspWindowAttempt>,
    /// With `grasp_window_fallback`: the all-intervals stage 5 that was tried first and did
    /// not give the plan, when the grasp window then did.
    #[serde(default)]
    pub all_intervals_stage: Option<StageRecord>,
}

/// A grasp-window stage 5 that did not give the plan: why, so the fallback is explained.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GraspWindowAttempt {
    pub stage: StageRecord,
    /// T of its polynomial (s), when it converged.
    pub duration_s: Option<f64>,
    /// STOMP on its free segments, when it converged.
    pub stomp: Option<StompRun>,
    /// The groups the independent check found violated on its spliced trajectory, with the
    /// worst violation of each.
    pub failed_groups: Vec<(String, f64)>,
    /// Rounds in which instants where STOMP left the arm colliding became arm collision
    /// samples of the window stage 5 (at most [`MAX_STOMP_ROUNDS`]).
    pub stomp_rounds: usize,
}

/// What STOMP's refinement returns: the trajectory to emit, its record, and the independent
/// check of that trajectory when the refinement computed it (a spliced one that passed), so it
/// is not computed twice.
pub struct Refined {
    pub trajectory: SplicedTrajectory,
    pub run: Option<StompRun>,
    pub check: Option<CheckReport>,
}

impl Refined {
    fn unchecked(trajectory: SplicedTrajectory, run: Option<StompRun>) -> Self {
        Self {
            trajectory,
            run,
            check: None,
        }
    }
}

/// STOMP after the five stages.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StompRun {
    pub segments: Vec<SegmentRecord>,
    /// Wall time of STOMP on both segments (s).
    pub time_s: f64,
    /// Whether the refined segments are in the final trajectory.
    pub accepted: bool,
    /// STOMP runs (the first at the scenario's timestep density, then denser).
    pub attempts: usize,
    /// Why not, when they are not.
    pub note: Option<String>,
}

pub struct PlanningProblem {
    pub scenario: Scenario,
    pub kinematics: Kinematics,
    pub probability: Arc<dyn SuccessProbability>,
    pub grasp_area: Arc<robot::GraspingArea>,
    /// The least T of any trajectory (`lower_bound`): every plan's T is compared with it.
    pub route_bound: crate::lower_bound::RouteBound,
    pub groups: GroupCatalogue,
    pub bounds: VariableBounds,
    pub start: [f64; DOF],
    /// Arm joint ranges the plan keeps to: the model's limits, with the shoulder lift in
    /// [-pi, 0] and the elbow in [-pi, pi] (see [`PlanningProblem::new`]).
    pub arm_planning_limits_rad: [(f64, f64); 6],
    layout: DecisionLayout,
}

/// Rounds of collision sample refinement after stage 5 converges (see
/// [`PlanningProblem::solve_sequential_until`]).
const MAX_SAMPLE_REFINEMENTS: usize = 4;

/// Rounds of the grasp-window stage 5 that move the instants where STOMP left the arm
/// colliding into the arm's collision rows.
pub const MAX_STOMP_ROUNDS: usize = 1;

/// One STOMP attempt on the free segments: at doubled timestep density (and tripled
/// iteration limit) or not, and with the depart ending at rest in the start's arm posture or
/// at the polynomial's end.
#[derive(Debug, Clone, Copy)]
struct StompAttempt {
    denser: bool,
    depart_to_start_posture: bool,
}

impl StompAttempt {
    /// The attempts in the order they are tried until a spliced trajectory passes the check.
    /// STOMP keeps its end timestep, so when the polynomial's arm collides at T only attempts
    /// that end the depart elsewhere can pass (paper cases 1, 3 and 6: the two that did not
    /// cost ~3 s each there, measured).
    fn schedule(collides_at_end: bool) -> &'static [StompAttempt] {
        const fn a(denser: bool, depart_to_start_posture: bool) -> StompAttempt {
            StompAttempt {
                denser,
                depart_to_start_posture,
            }
        }
        const AFTER_END_COLLISION: [StompAttempt; 2] = [a(false, true), a(true, true)];
        const OTHERWISE: [StompAttempt; 3] = [a(false, false), a(true, false), a(true, true)];
        if collides_at_end {
            &AFTER_END_COLLISION
        } else {
            &OTHERWISE
        }
    }
}

/// Factors by which stage 1 stretches T, T1 and T2 of its seed (the path, in normalised time,
/// unchanged; T2 - T1 kept) when it fails from the seed itself. Stage 1 costs seconds, and its
/// failures were Ipopt running T to its bound from a seed whose timing it could not repair
/// (measured on case 6 with the learned P1 model once the speed ranges had narrowed to the
/// model's grid: iteration limit at T = 120 s, then SLSQP `Failure`).
pub const STAGE1_SEED_STRETCH: [f64; 2] = [1.5, 2.5];

/// The last stage-1 retry rebuilds the first seed with S_g at most this. The seed's arm
/// carries the twist (S_g n_g, 0) at the grasp, and where rho clears gamma up to the grid's
/// fastest speed the seed took S_g = 1.2 m/s, whose arm rates stage 1 could not repair
/// (measured: case 4 at low sigma, `slsqp: Failure` after Ipopt at T = 120 s, also from the
/// stretched seeds). 0.3 m/s is about the paper's S_g at medium sigma (0.26-0.42).
pub const STAGE1_SEED_SG_CAP_MPS: f64 = 0.3;

/// A seed stage 1 retries from when the first seed fails.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage1Retry {
    /// The first seed stretched in time by this factor ([`STAGE1_SEED_STRETCH`]).
    Stretched(f64),
    /// The first seed rebuilt with S_g at most this (m/s; [`STAGE1_SEED_SG_CAP_MPS`]).
    SlowerGrasp(f64),
}

/// Grid rate (Hz) of the collision scan that ranks arm seeds.
const SEED_SCAN_RATE_HZ: f64 = 20.0;

/// Row violation below which a failed attempt's point seeds the other backend (a polish)
/// instead of the stage's seed.
const NEAR_FEASIBLE: f64 = 1e-3;

/// `second`, the outcome of a refinement run again after `failed` gave no plan, carrying every
/// stage `failed` tried (its own retried ones first) ahead of its own retried stages, and the
/// time of both since `started`.
fn after_failed(failed: PlanOutcome, mut second: PlanOutcome, started: Instant) -> PlanOutcome {
    let mut stages = failed.retried_stages;
    stages.extend(failed.stages);
    stages.append(&mut second.retried_stages);
    second.retried_stages = stages;
    second.solve_time_s = started.elapsed().as_secs_f64();
    second
}

/// Whether a refinement without a plan runs again with Ipopt first: when the backend is the
/// parametrisation's default dense method (not one the scenario names) and the scenario allows
/// fallbacks.
fn retries_with_ipopt(scenario: &Scenario) -> bool {
    scenario.solver.backend.is_none()
        && scenario.solver.fallback
        && scenario.solver_backend() == SolverBackend::DenseIpm
}

fn solver_for(backend: SolverBackend) -> Box<dyn NlpSolver> {
    match backend {
        SolverBackend::Ipopt => Box::new(IpoptSolver),
        SolverBackend::Slsqp => Box::new(SlsqpSolver),
        SolverBackend::DenseIpm => Box::new(DenseIpmSolver),
    }
}

fn other(backend: SolverBackend) -> SolverBackend {
    match backend {
        SolverBackend::Ipopt | SolverBackend::DenseIpm => SolverBackend::Slsqp,
        SolverBackend::Slsqp => SolverBackend::Ipopt,
    }
}

/// The scenario's S_g and S_c ranges narrowed to where the probability is backed by data;
/// `Err` names the speed whose range has nothing left.
fn trusted_speed_ranges(
    limits: &Limits,
    probability: &dyn SuccessProbability,
) -> Result<([f64; 2], [f64; 2]), PlanError> {
    let (sg, sc) = (limits.sg_range_mps, limits.sc_range_mps);
    let Some(trusted) = probability.trusted_ranges_mps() else {
        return Ok((sg, sc));
    };
    let narrow = |name: &str, range: [f64; 2], data: [f64; 2]| {
        let narrowed = [range[0].max(data[0]), range[1].min(data[1])];
        if narrowed[0] < narrowed[1] {
            Ok(narrowed)
        } else {
            Err(PlanError::Infeasible(format!(
                "the scenario's {name} range {range:?} m/s lies outside {data:?} m/s, where {} is backed by data",
                probability.describe()
            )))
        }
    };
    Ok((
        narrow("S_g", sg, trusted.sg_mps)?,
        narrow("S_c", sc, trusted.sc_mps)?,
    ))
}

/// The scenario with its speed ranges narrowed by [`trusted_speed_ranges`]: every later use,
/// from the seed to the variable bounds and the closing-time range, reads them from it.
fn within_trusted_ranges(
    mut scenario: Scenario,
    probability: &dyn SuccessProbability,
) -> Result<Scenario, PlanError> {
    let (sg, sc) = trusted_speed_ranges(&scenario.limits, probability)?;
    let limits = &mut scenario.limits;
    if (sg, sc) != (limits.sg_range_mps, limits.sc_range_mps) {
        tracing::info!(
            "speed ranges narrowed to where the probability model is learned: S_g {:?} -> {sg:?}, S_c {:?} -> {sc:?} m/s",
            limits.sg_range_mps,
            limits.sc_range_mps
        );
        limits.sg_range_mps = sg;
        limits.sc_range_mps = sc;
    }
    Ok(scenario)
}

impl PlanningProblem {
    /// The best rho any admissible (S_g, S_c) of the scenario gives: a gamma above it is
    /// infeasible. Only speeds where the probability is backed by data count
    /// (`NEG_INFINITY` when there are none).
    pub fn best_reachable_rho(scenario: &Scenario, probability: &dyn SuccessProbability) -> f64 {
        trusted_speed_ranges(&scenario.limits, probability).map_or(f64::NEG_INFINITY, |(sg, sc)| {
            probability.best_probability(sg, sc)
        })
    }

    /// Build every group and refuse, with a reason, a scenario that no trajectory can satisfy:
    /// gamma above the best probability any admissible (S_g, S_c) gives.
    pub fn new(
        scenario: Scenario,
        kinematics: Kinematics,
        probability: Arc<dyn SuccessProbability>,
    ) -> Result<Self, PlanError> {
        scenario.validate()?;
        robot::validate_obstacles(&scenario.obstacles).map_err(PlanError::Robot)?;
        let scenario = within_trusted_ranges(scenario, probability.as_ref())?;
        let limits = &scenario.limits;
        let best = Self::best_reachable_rho(&scenario, probability.as_ref());
        let gamma = scenario.uncertainty.gamma;
        if gamma > best {
            return Err(PlanError::Infeasible(format!(
                "gamma = {gamma} is above the best success probability {best:.4} that any S_g in {:?} m/s and S_c in {:?} m/s reach ({})",
                limits.sg_range_mps,
                limits.sc_range_mps,
                probability.describe()
            )));
        }
        let joints = kinematics.model().joints();
        let mut limits_rad = [(0.0, 0.0); 6];
        for (k, l) in limits_rad.iter_mut().enumerate() {
            let j = &joints[robot::ARM_START + k];
            *l = (j.lower, j.upper);
        }
        // Planning ranges (crate README, "Formulation"): the shoulder lift in [-pi, 0] keeps the
        // upper arm above the shoulder's horizontal plane, clear of the base; the elbow in
        // [-pi, pi] rules out the forearm folded back onto the base. Measured on case 1: with
        // the full +-2 pi ranges stages 1-4 swung the upper arm through the base and stage 5
        // could not recover.
        let (lo, hi) = limits_rad[1];
        limits_rad[1] = (lo.max(-std::f64::consts::PI), hi.min(0.0));
        let (lo, hi) = limits_rad[2];
        limits_rad[2] = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
        let s = &scenario.start;
        let mut start = [0.0; DOF];
        start[0] = s.base_xy_m[0];
        start[1] = s.base_xy_m[1];
        start[2] = s.base_yaw_rad;
        start[3..].copy_from_slice(&s.arm_rad);
        for (k, (lo, hi)) in limits_rad.iter().enumerate() {
            if s.arm_rad[k] < *lo || s.arm_rad[k] > *hi {
                return Err(PlanError::InvalidField {
                    field: format!("start.arm_rad[{k}]"),
                    value: s.arm_rad[k].to_string(),
                    allowed: format!(
                        "[{lo}, {hi}] (the model's joint limits, shoulder lift within [-pi, 0] and elbow within [-pi, pi] for planning)"
                    ),
                });
            }
        }
        let layout = DecisionLayout::new(scenario.parametrisation());
        let m = layout.samples_per_interval(scenario.discretisation.samples_per_interval);
        let grasp_m = scenario
            .discretisation
            .grasp_samples
            .unwrap_or_else(|| layout.grasp_samples(scenario.discretisation.samples_per_interval));
        let tol = &scenario.tolerances;
        let grasp_pose_world = scenario.grasp_pose_world();
        let grasp_area = match robot::GraspingArea::compute(
            kinematics.model(),
            &grasp_pose_world,
            &robot::GraspingAreaSettings::default(),
        ) {
            Ok(area) => Arc::new(area),
            Err(e @ robot::GraspingAreaError::Unreachable { .. }) => {
                return Err(PlanError::Infeasible(format!("part out of reach: {e}")))
            }
            Err(e) => return Err(PlanError::Robot(e.to_string())),
        };
        // A T bound below the least time of any route is infeasible whatever the solver does.
        let route = crate::lower_bound::for_scenario(&scenario, &grasp_area);
        if route.duration_s > limits.max_duration_s {
            return Err(PlanError::Infeasible(format!(
                "limits.max_duration_s = {} s is below the least time the base needs to pass through the grasping area and reach the goal: {:.3} s for the shortest route of {:.3} m at base_speed_mps = {}",
                limits.max_duration_s, route.duration_s, route.length_m, limits.base_speed_mps
            )));
        }
        let closing = scenario.closing_distance_m();
        let g = &scenario.goal;
        // The grasp twist rows of [T1, T2]; the hold after T2 imposes the same rows with the
        // speed along n_g the success model's gripper has there.
        let grasp_twist = GraspVelocity::new(
            scenario.approach_vector(),
            tol.grasp_linear_band_mps,
            tol.grasp_angular_band_radps,
            tol.check_slack,
            kinematics.clone(),
        );
        // The grasp twist extended over the windows beside [T1, T2]; none for a zero window.
        let hold_s = scenario.hold_s();
        let hold = (hold_s > 0.0).then(|| {
            Arc::new(
                GraspHold::hold(grasp_twist.clone(), hold_s, grasp_m, layout)
                    .with_speed(probability.hold_speed()),
            ) as Arc<dyn ConstraintGroup>
        });
        let lead = scenario.lead_window();
        let lead_in = (!lead.is_off()).then(|| {
            Arc::new(GraspHold::lead_in(
                grasp_twist.clone(),
                lead,
                grasp_m,
                layout,
            )) as Arc<dyn ConstraintGroup>
        });
        let groups = GroupCatalogue {
            timing: Arc::new(TimingOrder::new(scenario.grasp_duration_range_s(), layout)),
            start: Arc::new(StartState::new(start, layout)),
            goal: Arc::new(GoalRegionGroup::new(
                g.base_xy_m,
                g.base_yaw_rad,
                g.position_tolerance_m,
                g.yaw_tolerance_rad,
                g.at_rest,
                layout,
            )),
            nonholonomic: Arc::new(SampledGroup::new(
                NonHolonomic {
                    band_mps: tol.nonholonomic_band_mps,
                    check_slack: tol.check_slack,
                },
                &ALL_INTERVALS,
                m,
                layout,
            )),
            base_speed: Arc::new(SampledGroup::new(
                BaseSpeed {
                    limit_mps: limits.base_speed_mps,
                },
                &ALL_INTERVALS,
                m,
                layout,
            )),
            base_speed_hull: ControlPointBaseSpeed::new(limits.base_speed_mps, layout)
                .map(|hull| Arc::new(hull) as Arc<dyn ConstraintGroup>),
            forward_motion: ForwardMotion::new(layout)
                .map(|group| Arc::new(group) as Arc<dyn ConstraintGroup>),
            grasp_area: Arc::new(SampledGroup::new(
                GraspAreaMembership {
                    region: grasp_area.clone(),
                },
                &[Interval::Grasp],
                m,
                layout,
            )),
            // With the hold on, the flat arm's limits on its control points (convex hull:
            // every instant); otherwise at the samples, 0.02 rad inside (what planned flat
            // cases 1, 2, 5, 6 without the hold; the control points are not measured there).
            joint_limits: match layout.parametrisation() {
                Parametrisation::Flat(_) if scenario.hold_s() > 0.0 => {
                    Arc::new(ControlPointLimits::new(limits_rad, layout))
                }
                _ => Arc::new(SampledGroup::new(
                    JointLimits {
                        limits_rad,
                        sampling_margin_rad: 0.02,
                    },
                    &ALL_INTERVALS,
                    m,
                    layout,
                )),
            },
            joint_rates: Arc::new(SampledGroup::new(
                JointRates {
                    limit_radps: limits.joint_rate_radps,
                    sampling_margin_radps: layout
                        .rate_sampling_margin_radps(limits.joint_rate_radps),
                },
                &ALL_INTERVALS,
                m,
                layout,
            )),
            grasp_pose: Arc::new(GraspPose::new(grasp_pose_world, kinematics.clone(), layout)),
            grasp_velocity: Arc::new(SampledGroup::new(
                grasp_twist.clone(),
                &[Interval::Grasp],
                grasp_m,
                layout,
            )),
            uncertainty: Arc::new(UncertaintyThreshold::new(
                gamma,
                closing,
                probability.clone(),
                layout,
            )),
            collision: Arc::new(on_collision_samples(
                CollisionAvoidance::new(
                    scenario.obstacles.clone(),
                    limits.collision_margin_m,
                    kinematics.clone(),
                ),
                &scenario,
                layout,
            )),
            acceleration: scenario.acceleration_bounds().any().then(|| {
                // B-splines: 20% inside the limits at the samples. Measured on flat case 1's
                // stage 1 (m = 20, limits 0.5 m/s^2, 1 rad/s^2, 2 rad/s^2): with the rates' 8%
                // the heading acceleration, which turns with the path's curvature, reached
                // 1.08 x its limit between samples (17% above the sampled bound); twice the
                // samples instead let the solver pass a near-stop between them (heading
                // acceleration 4e4 x the limit there).
                let margin = match layout.parametrisation() {
                    Parametrisation::Flat(_) => 0.2,
                    Parametrisation::Paper(_) => 0.0,
                };
                Arc::new(AccelerationLimits::new(
                    scenario.acceleration_bounds(),
                    m,
                    margin,
                    layout,
                )) as Arc<dyn ConstraintGroup>
            }),
            hold,
            lead_in,
            depart_posture: scenario.refinement.depart_posture.then(|| {
                let r = &scenario.refinement;
                Arc::new(DepartPosture::new(
                    scenario.start.arm_rad,
                    r.depart_posture_joints.iter().map(|j| j - 1).collect(),
                    r.depart_posture_band_rad,
                    r.depart_at_rest,
                    layout,
                )) as Arc<dyn ConstraintGroup>
            }),
            depart_posture_stage5: scenario.refinement.depart_posture_stage5,
            base_clearance: scenario.base_clearance_early().then(|| {
                Arc::new(on_collision_samples(
                    BaseClearance::new(
                        scenario.obstacles.clone(),
                        limits.collision_margin_m,
                        kinematics.clone(),
                    ),
                    &scenario,
                    layout,
                )) as Arc<dyn ConstraintGroup>
            }),
        };
        let sg_mps = if scenario.hold_s() > 0.0 {
            [
                limits.sg_range_mps[0],
                attainable_sg_max(
                    &*probability,
                    limits.sg_range_mps,
                    limits.sc_range_mps,
                    gamma,
                ),
            ]
        } else {
            limits.sg_range_mps
        };
        let bounds = VariableBounds {
            coefficient_abs: 200.0,
            duration_s: [0.5, limits.max_duration_s],
            sg_mps,
        };
        Ok(Self {
            scenario,
            kinematics,
            probability,
            grasp_area,
            route_bound: route,
            groups,
            bounds,
            start,
            arm_planning_limits_rad: limits_rad,
            layout,
        })
    }

    /// How long after T2 the arm stays the polynomial's before STOMP's depart segment starts:
    /// the hold (`limits.hold_s`), and at least until the fingers, which touch the part at T2,
    /// have closed fully. The simulator that labelled the model keeps the gripper on its
    /// approach through that time; a depart bent by STOMP from T2 on (towards the carry
    /// posture, say) could pull it sideways with the part not yet held.
    pub fn depart_after_t2_s(&self, timing: &Timing) -> f64 {
        let grasp_s = timing.t2_s - timing.t1_s;
        let closing_m = self.scenario.closing_distance_m();
        let closing_after_t2_s = grasp_s * (GRIPPER_FULL_OPENING_M / closing_m - 1.0);
        self.scenario.hold_s().max(closing_after_t2_s)
    }

    /// `x` with T and T2 stretched by `factor` and T1 moved with T2 (the closing time kept):
    /// the same path in normalised time, travelled `factor` times slower.
    fn stretched(&self, x: &[f64], factor: f64) -> Vec<f64> {
        let l = &self.layout;
        let mut y = x.to_vec();
        let grasp_s = x[l.t2()] - x[l.t1()];
        y[l.duration()] = (x[l.duration()] * factor).min(self.bounds.duration_s[1]);
        y[l.t2()] = x[l.t2()] * y[l.duration()] / x[l.duration()];
        y[l.t1()] = y[l.t2()] - grasp_s;
        y
    }

    /// Where T, T1, T2, S_g and each DOF's coefficients sit in the decision vector.
    pub fn layout(&self) -> &DecisionLayout {
        &self.layout
    }

    pub fn program(&self, groups: Vec<Arc<dyn ConstraintGroup>>) -> TrajectoryProgram {
        TrajectoryProgram::new(self.layout, groups, self.bounds.clone())
    }

    fn settings(&self) -> SolverSettings {
        let s = &self.scenario.solver;
        SolverSettings {
            max_iterations: s.max_iterations,
            constraint_tolerance: s.constraint_tolerance,
            objective_tolerance: 1e-8,
            max_time_s: s.max_time_per_stage_s,
            stall: (s.stall_iterations > 0).then_some(StallRule {
                iterations: s.stall_iterations,
            }),
            // Above the polish threshold: what the rule cuts short usually would have gone to
            // the fallback from the stage's seed anyway (paper case 6's stage 5 is the measured
            // exception, and ends shorter for it).
            infeasible_stall: (s.infeasible_stall_iterations > 0).then_some(InfeasibleStallRule {
                iterations: s.infeasible_stall_iterations,
                above_violation: NEAR_FEASIBLE,
            }),
            max_evaluations: None,
            low_rank_solve: self.scenario.ipopt_limited_memory_aug_solver(),
        }
    }

    /// One NLP with the scenario's backend, retried with the other on failure if allowed.
    fn solve_groups(
        &self,
        stage: usize,
        name: &str,
        groups: Vec<Arc<dyn ConstraintGroup>>,
        x0: &[f64],
    ) -> (StageRecord, Vec<f64>) {
        self.solve_groups_with(self.primary_backend(stage), stage, name, groups, x0)
    }

    /// The backend a stage's first solve uses: SLSQP for the stages of
    /// [`Scenario::slsqp_first_stages`], else the scenario's.
    fn primary_backend(&self, stage: usize) -> SolverBackend {
        if self.scenario.slsqp_first_stages().contains(&stage) {
            SolverBackend::Slsqp
        } else {
            self.scenario.solver_backend()
        }
    }

    fn solve_groups_with(
        &self,
        primary: SolverBackend,
        stage: usize,
        name: &str,
        groups: Vec<Arc<dyn ConstraintGroup>>,
        x0: &[f64],
    ) -> (StageRecord, Vec<f64>) {
        let program = self.program(groups);
        self.solve_program_with(primary, stage, name, program, x0)
    }

    /// As [`PlanningProblem::solve_groups_with`] on a built program (another objective or
    /// bounds).
    fn solve_program_with(
        &self,
        primary: SolverBackend,
        stage: usize,
        name: &str,
        program: TrajectoryProgram,
        x0: &[f64],
    ) -> (StageRecord, Vec<f64>) {
        let started = Instant::now();
        let settings = self.settings();
        let duration = self.layout.duration();
        let mut attempts = Vec::new();
        let run = |backend: SolverBackend,
                   start: &[f64],
                   settings: &SolverSettings,
                   attempts: &mut Vec<Attempt>| {
            let solver = solver_for(backend);
            let sol = solver.solve(&program, start, settings);
            tracing::debug!(
                stage,
                backend = solver.name(),
                status = ?sol.status,
                t = sol.objective,
                iterations = sol.iterations,
                solve_time_s = sol.solve_time_s,
                rows = program.num_constraints(),
                variables = program.num_variables(),
                "stage solve"
            );
            attempts.push(Attempt {
                backend: solver.name().to_string(),
                status: sol.status.clone(),
                iterations: sol.iterations,
                solve_time_s: sol.solve_time_s,
                duration_s: sol.x[duration],
                max_violation: sol.max_violation,
            });
            sol
        };
        let mut sol = run(primary, x0, &settings, &mut attempts);
        // A dense stage 5 that ends far from feasible is not tried again by SLSQP from stage
        // 4's point: the other stage-5 variant or sequence follows. Of five such second tries
        // on the paper cases four failed (1.8-2.3 s each) and one planned case 4 at T = 37.56
        // s, where the grasp window then plans it at 29.71 s (crate README, "Planning time",
        // session 24).
        let hopeless = primary == SolverBackend::DenseIpm
            && stage == Stage::Collision.number()
            && sol.max_violation > NEAR_FEASIBLE;
        if !sol.converged() && self.scenario.solver.fallback && !hopeless {
            // The other backend: from this result when it is nearly feasible (a polish), else
            // from the stage's seed. SLSQP from the seed gets one evaluation per iteration of
            // the budget instead of three: such second tries converged within 454 evaluations
            // or not at all in the runs measured (crate README, "Planning time", session 15),
            // and the failed ones ran to 500-1500 evaluations, at up to 0.6 s each.
            let near = sol.max_violation <= NEAR_FEASIBLE;
            let start = if near { sol.x.clone() } else { x0.to_vec() };
            let second_settings = SolverSettings {
                max_evaluations: (!near).then_some(settings.max_iterations),
                ..settings.clone()
            };
            let second_backend = other(primary);
            let second = run(second_backend, &start, &second_settings, &mut attempts);
            let second_near = second.max_violation <= NEAR_FEASIBLE;
            sol = second;
            if !sol.converged() && !second_near && primary == SolverBackend::DenseIpm && stage == 1
            {
                // Neither the dense method nor SLSQP came near the first stage: Ipopt, with its
                // restoration phase, from the seed (the dense method has none; paper cases 1
                // and 3 start 1.5e4 outside the rows). Not later: from stage 5's seeds such
                // third tries ended far from feasible in all four runs measured, 2.6-3.0 s each.
                sol = run(SolverBackend::Ipopt, x0, &settings, &mut attempts);
            }
            let last = attempts.last().map(|a| a.backend.as_str());
            if !sol.converged() && last == Some("ipopt") && sol.max_violation <= NEAR_FEASIBLE {
                // Ipopt reached the feasible region but not its optimality test: SLSQP polishes.
                let start = sol.x.clone();
                sol = run(SolverBackend::Slsqp, &start, &settings, &mut attempts);
            }
        }
        let converged = sol.converged();
        let best = sol.x;
        let record = StageRecord {
            stage,
            name: name.to_string(),
            groups: program.group_names(),
            converged,
            attempts,
            refined_samples: 0,
            seed_collisions: Vec::new(),
            seed_retry: None,
            group_violations: program.group_violations(&best),
            solve_time_s: started.elapsed().as_secs_f64(),
            trajectory: Some(PolynomialTrajectory::from_decision(&self.layout, &best)),
        };
        (record, best)
    }

    /// The paper's successive refinement from the IK-based first seed, in two variants after
    /// stage 1: every stage seeded by the previous one (the paper's), and the arm re-seeded
    /// by IK after stage 1 (see [`PlanningProblem::solve_sequential_until_with`]).
    /// `refinement.first_sequence` says which runs first; the other runs when it ends without
    /// a plan, and the outcome then carries the first one's stages in `retried_stages` and
    /// its solve time includes both. Neither variant plans every case (measured: the README).
    ///
    /// With `refinement.depart_posture` these sequences carry the depart posture's rows, and
    /// when they give no plan both run again without them (a problem built from the same
    /// scenario with the posture off); the outcome then carries every failed sequence's stages
    /// in `retried_stages`, in order. The posture lowered T where it planned but lost plans
    /// elsewhere (crate README, "The depart posture").
    ///
    /// When the backend is the paper parametrisation's default dense method and all of that
    /// gives no plan, everything runs again with Ipopt first
    /// ([`retries_with_ipopt`]); the failed stages are again in
    /// `retried_stages`.
    pub fn solve_sequential(&self) -> Result<PlanOutcome, PlanError> {
        let started = Instant::now();
        let outcome = self.solve_sequential_postures()?;
        if outcome.succeeded || !retries_with_ipopt(&self.scenario) {
            return Ok(outcome);
        }
        // The dense method first (the paper parametrisation's default) gave no plan: the
        // whole refinement again with Ipopt first, whose restoration phase reaches feasible
        // points the dense method cannot (at raised degrees, `--degrees 9,9,9,9,9,9,5,5,5`,
        // it planned cases 1, 3 and 6 and not 2, 4 and 5, which Ipopt first plans: crate
        // README, "Planning time", session 24).
        let mut scenario = self.scenario.clone();
        scenario.solver.backend = Some(SolverBackend::Ipopt);
        let with_ipopt =
            PlanningProblem::new(scenario, self.kinematics.clone(), self.probability.clone())?;
        let second = with_ipopt.solve_sequential_postures()?;
        Ok(after_failed(outcome, second, started))
    }

    /// [`PlanningProblem::solve_sequential`] with the scenario's backend: the two sequences,
    /// and again without the depart posture when they give no plan.
    fn solve_sequential_postures(&self) -> Result<PlanOutcome, PlanError> {
        let started = Instant::now();
        let outcome = self.solve_sequential_once()?;
        if outcome.succeeded || !self.scenario.refinement.depart_posture {
            return Ok(self.with_check(outcome));
        }
        let mut scenario = self.scenario.clone();
        scenario.refinement.depart_posture = false;
        let without =
            PlanningProblem::new(scenario, self.kinematics.clone(), self.probability.clone())?;
        let second = without.solve_sequential_once()?;
        Ok(after_failed(outcome, without.with_check(second), started))
    }

    /// The two sequences in the order of `refinement.first_sequence`, the second only when the
    /// first gives no plan. In the paper's order the plain sequence comes first and only the
    /// arm re-seeded one tries the grasp window with `grasp_window_fallback` (with the depart
    /// posture too: flat case 3 planned only there, crate README "The depart posture"); with
    /// the re-seeded one first both may try it.
    ///
    /// Both sequences start with the same stage 1 from the same seed (the re-seed comes after
    /// it), so it is solved once and the second reuses its record and result.
    fn solve_sequential_once(&self) -> Result<PlanOutcome, PlanError> {
        let started = Instant::now();
        let stage1 = self.base_path_stage()?;
        // The re-seeded sequence may try the window wherever it runs; the paper's only last.
        let first_reseeds = self.scenario.refinement.first_sequence == FirstSequence::ArmReseeded;
        let first = self.sequence(
            Stage::Collision,
            first_reseeds,
            first_reseeds,
            stage1.clone(),
            started,
        )?;
        if first.succeeded {
            return Ok(first);
        }
        let mut second = self.sequence(Stage::Collision, !first_reseeds, true, stage1, started)?;
        second.retried_stages = first.stages;
        second.solve_time_s = started.elapsed().as_secs_f64();
        Ok(second)
    }

    /// The refinement up to and including `last` (a plan needs all five; fewer for diagnosis
    /// and tests).
    ///
    /// Stage 5 refines its samples: the clearance changes much faster along the trajectory
    /// than the other path quantities, so a solution that meets the collision rows at every
    /// sample can still penetrate between them. When stage 5 converges but the independent
    /// check's grid finds the collision rows violated beyond the check's tolerance, the instant
    /// of worst violation of each such run of grid points is added as a sample, and stage 5 is solved again from its own
    /// result, up to [`MAX_SAMPLE_REFINEMENTS`] times. The attempts of every round are kept in
    /// the stage's record.
    pub fn solve_sequential_until(&self, last: Stage) -> Result<PlanOutcome, PlanError> {
        self.solve_sequential_until_with(last, false)
    }

    /// As [`PlanningProblem::solve_sequential_until`]; with `reseed_arm` the arm is seeded
    /// again after stage 1 by IK at the grasp pose from stage 1's base pose at T2
    /// ([`PlanningProblem::reseed_arm`]), a departure from the paper, which seeds every stage
    /// with the previous stage's solution unchanged.
    pub fn solve_sequential_until_with(
        &self,
        last: Stage,
        reseed_arm: bool,
    ) -> Result<PlanOutcome, PlanError> {
        let started = Instant::now();
        let stage1 = self.base_path_stage()?;
        let outcome = self.sequence(last, reseed_arm, true, stage1, started)?;
        Ok(self.with_check(outcome))
    }

    /// Stage 1 from the first seed, with its retries from other seeds when it fails
    /// ([`Stage1Retry`]): the stage's record and its result.
    fn base_path_stage(&self) -> Result<(StageRecord, Vec<f64>), PlanError> {
        let x = self.initial_seed()?;
        let stage = Stage::BasePath;
        let name = format!("{stage:?}");
        let (mut record, mut next) =
            self.solve_groups(stage.number(), &name, self.groups.stage(stage), &x);
        let retries = STAGE1_SEED_STRETCH
            .map(Stage1Retry::Stretched)
            .into_iter()
            .chain([Stage1Retry::SlowerGrasp(STAGE1_SEED_SG_CAP_MPS)]);
        for retry_seed in retries {
            if record.converged {
                break;
            }
            let seed = match retry_seed {
                Stage1Retry::Stretched(factor) => self.stretched(&x, factor),
                Stage1Retry::SlowerGrasp(cap) => self.initial_seed_with(Some(cap))?,
            };
            let (retry, result) =
                self.solve_groups(stage.number(), &name, self.groups.stage(stage), &seed);
            let mut attempts = std::mem::take(&mut record.attempts);
            attempts.extend(retry.attempts.iter().cloned());
            let solve_time_s = record.solve_time_s + retry.solve_time_s;
            record = StageRecord {
                attempts,
                solve_time_s,
                seed_retry: Some(retry_seed),
                ..retry
            };
            next = result;
        }
        Ok((record, next))
    }

    /// One sequence from stage 1's record and result (`stage1`, [`Self::base_path_stage`]);
    /// `window_fallback` says whether a `grasp_window_fallback` stage 5 may try the window when
    /// all intervals give no plan ([`Self::solve_sequential_once`] decides). `started` times
    /// the whole solve.
    fn sequence(
        &self,
        last: Stage,
        reseed_arm: bool,
        window_fallback: bool,
        stage1: (StageRecord, Vec<f64>),
        started: Instant,
    ) -> Result<PlanOutcome, PlanError> {
        let method = match (reseed_arm, self.groups.depart_posture.is_some()) {
            (false, false) => "sequential",
            (true, false) => "sequential_arm_reseeded",
            (false, true) => "sequential_depart_posture",
            (true, true) => "sequential_arm_reseeded_depart_posture",
        };
        let (record, mut x) = stage1;
        let ok = record.converged;
        let mut stages = vec![record];
        if reseed_arm {
            if let Some(reseeded) = self.reseed_arm(&x) {
                x = reseeded;
            }
        }
        if !ok {
            return Ok(self.finish(method, stages, &x, None, started));
        }
        for stage in Stage::SEQUENCE
            .into_iter()
            .take(last.number().min(4))
            .skip(1)
        {
            let name = format!("{stage:?}");
            let (record, next) =
                self.solve_groups(stage.number(), &name, self.groups.stage(stage), &x);
            let ok = record.converged;
            stages.push(record);
            x = next;
            if !ok {
                return Ok(self.finish(method, stages, &x, None, started));
            }
        }
        if last != Stage::Collision {
            return Ok(self.finish(method, stages, &x, None, started));
        }
        let refinement = &self.scenario.refinement;
        // Without STOMP nothing would clear the free segments, so the window needs it.
        let window = refinement.stomp;
        match self.scenario.stage5_arm_collisions() {
            ArmCollisionScope::GraspWindowFirst if window => {
                let attempt = match self.grasp_window_stage(method, &stages, &x, started, 0) {
                    Ok(planned) => return Ok(planned),
                    Err(attempt) => attempt,
                };
                let mut outcome = self.all_intervals_stage(method, stages.clone(), &x, started);
                // Rounds need a converged window stage (a T) to start from.
                if outcome.succeeded || attempt.duration_s.is_none() {
                    outcome.grasp_window = Some(*attempt);
                    return Ok(outcome);
                }
                // The window's stage 5 and STOMP again (the same solve, to the bit), then its
                // rounds.
                Ok(self.window_after_all_intervals(method, &stages, &x, started, outcome))
            }
            ArmCollisionScope::GraspWindow if window => {
                let attempt =
                    match self.grasp_window_stage(method, &stages, &x, started, MAX_STOMP_ROUNDS) {
                        Ok(planned) => return Ok(planned),
                        Err(attempt) => attempt,
                    };
                let mut outcome = self.all_intervals_stage(method, stages, &x, started);
                outcome.grasp_window = Some(*attempt);
                Ok(outcome)
            }
            ArmCollisionScope::GraspWindowFallback if window && window_fallback => {
                let outcome = self.all_intervals_stage(method, stages.clone(), &x, started);
                if outcome.succeeded {
                    return Ok(outcome);
                }
                Ok(self.window_after_all_intervals(method, &stages, &x, started, outcome))
            }
            _ => Ok(self.all_intervals_stage(method, stages, &x, started)),
        }
    }

    /// The grasp window with its rounds after `all_intervals` (an all-intervals outcome without
    /// a plan): the window's plan, which keeps that stage 5 as `all_intervals_stage`, or
    /// `all_intervals` with the failed window attempt.
    fn window_after_all_intervals(
        &self,
        method: &str,
        stages: &[StageRecord],
        x4: &[f64],
        started: Instant,
        mut all_intervals: PlanOutcome,
    ) -> PlanOutcome {
        match self.grasp_window_stage(method, stages, x4, started, MAX_STOMP_ROUNDS) {
            Ok(mut planned) => {
                planned.all_intervals_stage = all_intervals.stages.last().cloned();
                planned
            }
            Err(attempt) => {
                all_intervals.grasp_window = Some(*attempt);
                all_intervals
            }
        }
    }

    /// Stage 5 with every arm collision row from stage 4's result `x4`, then STOMP on its
    /// free segments (kept when the spliced trajectory passes the check).
    fn all_intervals_stage(
        &self,
        method: &str,
        mut stages: Vec<StageRecord>,
        x4: &[f64],
        started: Instant,
    ) -> PlanOutcome {
        let (record, x5, _) =
            self.solve_collision_stage(ArmCollisionScope::AllIntervals, x4, &[], None);
        stages.push(record);
        let converged = stages.last().is_some_and(|r| r.converged);
        let refined = converged.then(|| {
            let polynomial = PolynomialTrajectory::from_decision(&self.layout, &x5);
            self.refine_after_stages(&polynomial)
        });
        let stomp = refined.as_ref().and_then(|r| r.run.clone());
        let mut outcome = self.finish(method, stages, &x5, refined, started);
        outcome.stomp = stomp;
        outcome.stage5_arm_collisions = ArmCollisionScope::AllIntervals;
        outcome
    }

    /// Stage 5 with the arm's collision rows on the grasp window from stage 4's result `x4`,
    /// STOMP on the free segments, and up to `max_rounds` rounds that move the instants where
    /// STOMP left the arm colliding into the arm rows. `Ok` is a plan that passed the check;
    /// `Err` says why the window gave none.
    fn grasp_window_stage(
        &self,
        method: &str,
        stages: &[StageRecord],
        x4: &[f64],
        started: Instant,
        max_rounds: usize,
    ) -> Result<PlanOutcome, Box<GraspWindowAttempt>> {
        let (mut record, mut x5, mut arm_extra) =
            self.solve_collision_stage(ArmCollisionScope::GraspWindow, x4, &[], None);
        let mut round = 0;
        loop {
            if !record.converged {
                return Err(Box::new(GraspWindowAttempt {
                    stage: record,
                    duration_s: None,
                    stomp: None,
                    failed_groups: Vec::new(),
                    stomp_rounds: round,
                }));
            }
            let polynomial = PolynomialTrajectory::from_decision(&self.layout, &x5);
            let refined = self.refine_after_stages(&polynomial);
            let stomp = refined.run.clone();
            let mut with_window = stages.to_vec();
            with_window.push(record.clone());
            let mut outcome = self.finish(method, with_window, &x5, Some(refined), started);
            outcome.stomp = stomp;
            outcome.stage5_arm_collisions = ArmCollisionScope::GraspWindow;
            if outcome.succeeded {
                return Ok(outcome);
            }
            // Where STOMP left the arm colliding on the free segments, the arm rows take
            // over: those instants become collision samples and stage 5 is solved again
            // from its own result (SLSQP first, as in the sample refinement).
            let instants = if round < max_rounds {
                self.free_segment_collision_instants(&polynomial)
            } else {
                Vec::new()
            };
            if !instants.is_empty() {
                round += 1;
                arm_extra.extend(instants);
                let (next_record, next_x, used) = self.solve_collision_stage(
                    ArmCollisionScope::GraspWindow,
                    &x5,
                    &arm_extra,
                    Some(SolverBackend::Slsqp),
                );
                let mut merged = next_record;
                let mut attempts = std::mem::take(&mut record.attempts);
                attempts.append(&mut merged.attempts);
                merged.attempts = attempts;
                merged.solve_time_s += record.solve_time_s;
                record = merged;
                x5 = next_x;
                arm_extra = used;
                continue;
            }
            let failed_groups = outcome
                .check
                .as_ref()
                .map(|c| {
                    c.groups
                        .iter()
                        .filter(|g| !g.passed)
                        .map(|g| (g.group.clone(), g.max_violation))
                        .collect()
                })
                .unwrap_or_default();
            return Err(Box::new(GraspWindowAttempt {
                stage: record,
                duration_s: Some(polynomial.timing.duration_s),
                stomp: outcome.stomp.take(),
                failed_groups,
                stomp_rounds: round,
            }));
        }
    }

    /// Stage 5 with the arm's collision rows on `scope`, with sample refinement: the clearance
    /// changes much faster along the trajectory than the other path quantities, so a solution
    /// that meets the collision rows at every sample can still penetrate between them. When
    /// stage 5 converges but the dense grid finds collision rows violated beyond the check's
    /// tolerance, the instant of worst violation of each such run of grid points is added as a
    /// sample, and stage 5 is solved again from its own result, up to
    /// [`MAX_SAMPLE_REFINEMENTS`] times. The attempts of every round are kept in the record.
    /// `arm_extra` are collision instants the arm rows carry from the start, `primary` the
    /// backend of the first solve (the scenario's when `None`). Returns the record, the result
    /// and every arm instant used.
    fn solve_collision_stage(
        &self,
        scope: ArmCollisionScope,
        x4: &[f64],
        arm_extra: &[SampleTime],
        primary: Option<SolverBackend>,
    ) -> (StageRecord, Vec<f64>, Vec<SampleTime>) {
        let stage = Stage::Collision;
        let name = match scope {
            ArmCollisionScope::AllIntervals => "Collision".to_string(),
            ArmCollisionScope::GraspWindow
            | ArmCollisionScope::GraspWindowFallback
            | ArmCollisionScope::GraspWindowFirst => "Collision(grasp_window)".to_string(),
        };
        let rate = self.scenario.discretisation.check_rate_hz;
        let (mut arm_extra, mut base_extra) = (arm_extra.to_vec(), Vec::new());
        let groups_for = |arm_extra: &[SampleTime], base_extra: &[SampleTime]| {
            let (arm, base) = self.collision_groups(scope, arm_extra, base_extra);
            let mut groups = self.groups.collision_stage_base();
            groups.push(arm.clone());
            if let Some(b) = &base {
                groups.push(b.clone());
            }
            (groups, arm, base)
        };
        let (groups, mut arm, mut base) = groups_for(&arm_extra, &base_extra);
        let primary = primary.unwrap_or(self.primary_backend(stage.number()));
        let feasibility = self
            .scenario
            .refinement
            .stage5_feasibility
            .then(|| self.feasibility_phase(stage.number(), &name, groups.clone(), x4));
        let (mut record, mut next) = match feasibility {
            Some((found, x)) if found.converged => {
                let (mut record, next) =
                    self.solve_groups_with(primary, stage.number(), &name, groups, &x);
                let mut attempts = found.attempts;
                attempts.append(&mut record.attempts);
                record.attempts = attempts;
                record.solve_time_s += found.solve_time_s;
                (record, next)
            }
            Some((failed, _)) => {
                let (mut record, next) =
                    self.solve_groups_with(primary, stage.number(), &name, groups, x4);
                let mut attempts = failed.attempts;
                attempts.append(&mut record.attempts);
                record.attempts = attempts;
                record.solve_time_s += failed.solve_time_s;
                (record, next)
            }
            None => self.solve_groups_with(primary, stage.number(), &name, groups, x4),
        };
        record.seed_collisions = collision_runs(
            &self.kinematics,
            &self.scenario.obstacles,
            self.scenario.limits.collision_margin_m,
            &PolynomialTrajectory::from_decision(&self.layout, x4),
            rate,
        );
        for _ in 0..MAX_SAMPLE_REFINEMENTS {
            if !record.converged {
                break;
            }
            let trajectory = PolynomialTrajectory::from_decision(&self.layout, &next);
            let arm_instants = arm.dense_violation_instants(&trajectory, rate);
            let base_instants = base
                .as_ref()
                .map(|b| b.dense_violation_instants(&trajectory, rate))
                .unwrap_or_default();
            if arm_instants.is_empty() && base_instants.is_empty() {
                break;
            }
            arm_extra.extend(arm_instants);
            base_extra.extend(base_instants);
            let (groups, a, b) = groups_for(&arm_extra, &base_extra);
            (arm, base) = (a, b);
            // From a converged point with a few rows added SLSQP needs a handful of
            // iterations, where Ipopt's barrier restart wanders (measured on cases 1 and 4:
            // Ipopt at its iteration limit, SLSQP converged in 3-300).
            let (round, after) =
                self.solve_groups_with(SolverBackend::Slsqp, stage.number(), &name, groups, &next);
            record.attempts.extend(round.attempts);
            record.converged = round.converged;
            record.group_violations = round.group_violations;
            record.solve_time_s += round.solve_time_s;
            record.trajectory = round.trajectory;
            record.refined_samples = arm_extra.len() + base_extra.len();
            next = after;
        }
        (record, next, arm_extra)
    }

    /// Stage 5's feasibility phase: the point nearest `x4` (stage 4's result) in the weighted
    /// norm of [`Objective::Proximal`] that meets every row of stage 5, with T at most
    /// `refinement.feasibility_duration_factor` x stage 4's. Minimising T from an infeasible
    /// point lets the solver trade clearance against T at once; from the feasible point T is
    /// then minimised by the usual stage 5 (crate README, "Stage 5 from a feasible point").
    fn feasibility_phase(
        &self,
        stage: usize,
        name: &str,
        groups: Vec<Arc<dyn ConstraintGroup>>,
        x4: &[f64],
    ) -> (StageRecord, Vec<f64>) {
        let l = &self.layout;
        let t4 = x4[l.duration()];
        let mut weights = vec![1.0; l.len()];
        for c in l.time_columns() {
            weights[c] = 1.0 / (t4 * t4);
        }
        weights[l.sg()] = 1.0 / (x4[l.sg()] * x4[l.sg()]);
        let mut bounds = self.bounds.clone();
        let factor = self.scenario.refinement.feasibility_duration_factor;
        bounds.duration_s[1] = (factor * t4).min(bounds.duration_s[1]);
        let program = TrajectoryProgram::new(self.layout, groups, bounds).with_objective(
            Objective::Proximal {
                target: x4.to_vec(),
                weights,
            },
        );
        self.solve_program_with(
            self.scenario.solver_backend(),
            stage,
            &format!("{name}(feasibility)"),
            program,
            x4,
        )
    }

    /// The arm's collision rows on `scope` with `arm_extra` refined instants, and with
    /// `GraspWindow` the base's own clearance on the whole trajectory with `base_extra`.
    fn collision_groups(
        &self,
        scope: ArmCollisionScope,
        arm_extra: &[SampleTime],
        base_extra: &[SampleTime],
    ) -> (
        Arc<SampledGroup<CollisionAvoidance>>,
        Option<Arc<SampledGroup<BaseClearance>>>,
    ) {
        let n = self.scenario.discretisation.collision_samples_per_interval;
        let limits = &self.scenario.limits;
        let arm = CollisionAvoidance::new(
            self.scenario.obstacles.clone(),
            limits.collision_margin_m,
            self.kinematics.clone(),
        );
        match scope {
            ArmCollisionScope::AllIntervals => (
                Arc::new(SampledGroup::with_extra_samples(
                    arm,
                    &ALL_INTERVALS,
                    n,
                    arm_extra,
                    self.layout,
                )),
                None,
            ),
            ArmCollisionScope::GraspWindow
            | ArmCollisionScope::GraspWindowFallback
            | ArmCollisionScope::GraspWindowFirst => {
                // The window: the last fraction f of [0, T1] and the first f of [T2, T], at
                // the collision rows' density.
                let f = self.scenario.refinement.grasp_window_fraction;
                let k = ((n as f64 * f).ceil() as usize).max(2);
                let mut samples: Vec<SampleTime> = Vec::new();
                if f > 0.0 {
                    for j in 0..k {
                        let s = f * j as f64 / k as f64;
                        samples.push(SampleTime::fraction(Interval::Approach, 1.0 - f + s));
                        samples.push(SampleTime::fraction(Interval::Depart, f - s));
                    }
                }
                samples.extend_from_slice(arm_extra);
                let base = BaseClearance::new(
                    self.scenario.obstacles.clone(),
                    limits.collision_margin_m,
                    self.kinematics.clone(),
                );
                (
                    Arc::new(SampledGroup::with_extra_samples(
                        arm,
                        &[Interval::Grasp],
                        n,
                        &samples,
                        self.layout,
                    )),
                    Some(Arc::new(SampledGroup::with_extra_samples(
                        base,
                        &ALL_INTERVALS,
                        n,
                        base_extra,
                        self.layout,
                    ))),
                )
            }
        }
    }

    /// STOMP on the free segments of a stage-5 result, when the scenario asks for it. STOMP
    /// judges the arm at its timesteps only, so the spliced trajectory must pass the
    /// independent check to be kept; when it does not, STOMP runs once more at twice the
    /// timestep density with three times the iteration limit (deep self-collisions left by
    /// the polynomial need more than 200 iterations, measured on case 1), and then once more
    /// so with the depart ending at rest in the start's arm posture (the polynomial's arm at T
    /// can be folded into the base, and STOMP never moves its end timesteps); when the arm
    /// collides at T, the depart ends in that posture from the first attempt
    /// ([`StompAttempt::schedule`]). A spliced trajectory that never passes is replaced by the
    /// polynomial alone, and the STOMP record says so.
    pub fn refine_after_stages(&self, polynomial: &PolynomialTrajectory) -> Refined {
        let plain = SplicedTrajectory::plain(polynomial.clone());
        let spec = &self.scenario.refinement;
        if !spec.stomp {
            return Refined::unchecked(plain, None);
        }
        let started = Instant::now();
        let problem = self.stomp_problem();
        let base_spec = spec;
        let mut notes = Vec::new();
        let carry: [f64; 6] = std::array::from_fn(|j| self.start[3 + j]);
        let collides_at_end = self.collides_at_end(polynomial);
        if collides_at_end {
            notes.push("the polynomial's arm collides at T".to_string());
        }
        let schedule = StompAttempt::schedule(collides_at_end);
        let mut last_segments = Vec::new();
        for (index, attempt) in schedule.iter().enumerate() {
            let mut spec = base_spec.clone();
            if attempt.denser {
                spec.stomp_nodes_per_s *= 2.0;
                spec.stomp_nodes_range = spec.stomp_nodes_range.map(|n| 2 * n);
                spec.stomp_settings.max_iterations *= 3;
            }
            let depart_end = attempt.depart_to_start_posture.then_some(carry);
            match refine_free_segments(
                polynomial,
                &problem,
                &self.scenario.part_obstacle(),
                &spec,
                self.scenario
                    .lead_window()
                    .length_s(polynomial.timing.sg_mps)
                    .0,
                self.depart_after_t2_s(&polynomial.timing),
                depart_end,
            ) {
                Ok((spliced, segments)) => {
                    let check = self.check(&spliced);
                    if check.passed {
                        let checked = Some(check);
                        let run = StompRun {
                            segments,
                            time_s: started.elapsed().as_secs_f64(),
                            accepted: true,
                            attempts: index + 1,
                            note: (!notes.is_empty()).then(|| notes.join("; ")),
                        };
                        return Refined {
                            trajectory: spliced,
                            run: Some(run),
                            check: checked,
                        };
                    }
                    notes.push(format!(
                        "at {} timesteps/s and {} iterations{} the spliced trajectory failed \
                         the independent check ({})",
                        spec.stomp_nodes_per_s,
                        spec.stomp_settings.max_iterations,
                        if depart_end.is_some() {
                            ", the depart ending in the start's arm posture,"
                        } else {
                            ""
                        },
                        check
                            .groups
                            .iter()
                            .filter(|g| !g.passed)
                            .map(|g| format!("{} {:.4}", g.group, g.max_violation))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ));
                    last_segments = segments;
                }
                Err(e) => {
                    let run = StompRun {
                        segments: Vec::new(),
                        time_s: started.elapsed().as_secs_f64(),
                        accepted: false,
                        attempts: index + 1,
                        note: Some(e.to_string()),
                    };
                    return Refined::unchecked(plain, Some(run));
                }
            }
        }
        notes.push("the polynomial is kept".into());
        let run = StompRun {
            segments: last_segments,
            time_s: started.elapsed().as_secs_f64(),
            accepted: false,
            attempts: schedule.len(),
            note: Some(notes.join("; ")),
        };
        Refined::unchecked(plain, Some(run))
    }

    /// Whether the polynomial's configuration at T violates the collision rows as the
    /// independent check judges them.
    fn collides_at_end(&self, polynomial: &PolynomialTrajectory) -> bool {
        let group = self.arm_collision_group(&[Interval::Depart], 1);
        group.violation_at(polynomial, polynomial.timing.duration_s) > group.check_tolerance()
    }

    /// The arm's collision rows (self and obstacles) on `intervals`, `m` samples each.
    fn arm_collision_group(
        &self,
        intervals: &[Interval],
        m: usize,
    ) -> SampledGroup<CollisionAvoidance> {
        SampledGroup::new(
            CollisionAvoidance::new(
                self.scenario.obstacles.clone(),
                self.scenario.limits.collision_margin_m,
                self.kinematics.clone(),
            ),
            intervals,
            m,
            self.layout,
        )
    }

    /// Instants on [0, T1] and [T2, T] where the polynomial's arm collides (the window stage
    /// leaves those segments to STOMP): one instant of worst violation per run of violating
    /// points of the check's grid. Rows there make the next polynomial clear where STOMP
    /// could not clear it.
    fn free_segment_collision_instants(
        &self,
        polynomial: &PolynomialTrajectory,
    ) -> Vec<SampleTime> {
        let group = self.arm_collision_group(
            &[Interval::Approach, Interval::Depart],
            self.scenario.discretisation.collision_samples_per_interval,
        );
        group.dense_violation_instants(polynomial, self.scenario.discretisation.check_rate_hz)
    }

    /// What STOMP respects: the scenario's robot and obstacles, the joint-rate limit, and the
    /// planning ranges narrowed by the joint-limit rows' sampling margin.
    pub fn stomp_problem(&self) -> StompProblem<'_> {
        StompProblem {
            model: self.kinematics.model(),
            collision: self.kinematics.collision(),
            obstacles: &self.scenario.obstacles,
            rate_limits: [self.scenario.limits.joint_rate_radps; 6],
            joint_limits_rad: self
                .arm_planning_limits_rad
                .map(|(lo, hi)| (lo + 0.02, hi - 0.02)),
            gripper_keep_out: None,
        }
    }

    /// Every group at once from `x0` (the no-sequencing baseline's single solve).
    pub fn solve_all_at_once(&self, x0: &[f64]) -> PlanOutcome {
        let started = Instant::now();
        let (record, x) = self.solve_groups(0, "all_at_once", self.groups.all(), x0);
        let outcome = self.finish("no_sequencing", vec![record], &x, None, started);
        self.with_check(outcome)
    }

    /// The outcome of a sequence: `final_trajectory` (the spliced one, when STOMP ran) is what
    /// the check and the metrics judge; without it the last stage's polynomial.
    fn finish(
        &self,
        method: &str,
        stages: Vec<StageRecord>,
        x: &[f64],
        refined: Option<Refined>,
        started: Instant,
    ) -> PlanOutcome {
        let all_converged = stages.len()
            == if method.starts_with("sequential") {
                5
            } else {
                1
            }
            && stages.iter().all(|s| s.converged);
        let trajectory = PolynomialTrajectory::from_decision(&self.layout, x);
        let (final_trajectory, known_check) = match refined {
            Some(r) => (r.trajectory, r.check),
            None => (SplicedTrajectory::plain(trajectory.clone()), None),
        };
        // An outcome whose stages did not all converge is no plan, and most are replaced by a
        // later sequence or stage-5 variant: its check (0.3-0.5 s at 1 kHz) waits until it is
        // returned ([`PlanningProblem::with_check`]).
        let (check, metrics) = if all_converged {
            match known_check {
                // The refinement checked this very trajectory.
                Some(check) => (Some(check), Some(self.metrics(&final_trajectory))),
                None => self.check_and_metrics(&trajectory, &final_trajectory),
            }
        } else {
            (None, None)
        };
        let succeeded = all_converged && check.as_ref().is_some_and(|c| c.passed);
        if let (true, Some(c)) = (all_converged, &check) {
            if !c.passed {
                // A later sequence may replace this outcome; the log keeps why this one failed.
                tracing::info!(
                    method,
                    t = trajectory.timing.duration_s,
                    failed = ?c.failed_groups(),
                    "every stage converged but the independent check failed"
                );
            }
        }
        PlanOutcome {
            method: method.to_string(),
            stages,
            trajectory: Some(trajectory),
            final_trajectory: Some(final_trajectory),
            check,
            metrics,
            solve_time_s: started.elapsed().as_secs_f64(),
            succeeded,
            retried_stages: Vec::new(),
            stomp: None,
            stage5_arm_collisions: self.scenario.stage5_arm_collisions(),
            grasp_window: None,
            all_intervals_stage: None,
        }
    }

    /// The independent check and the metrics of a trajectory whose timing is usable.
    fn check_and_metrics(
        &self,
        polynomial: &PolynomialTrajectory,
        trajectory: &SplicedTrajectory,
    ) -> (Option<CheckReport>, Option<PlanMetrics>) {
        let t = &polynomial.timing;
        let usable = t.duration_s > 0.0
            && [t.duration_s, t.t1_s, t.t2_s, t.sg_mps]
                .iter()
                .chain(polynomial.coefficients.iter().flatten())
                .all(|v| v.is_finite());
        if usable {
            (Some(self.check(trajectory)), Some(self.metrics(trajectory)))
        } else {
            (None, None)
        }
    }

    /// `outcome` with its check and metrics, computed now if [`PlanningProblem::finish`] left
    /// them for later.
    fn with_check(&self, mut outcome: PlanOutcome) -> PlanOutcome {
        if outcome.check.is_none() {
            if let (Some(polynomial), Some(trajectory)) =
                (&outcome.trajectory, &outcome.final_trajectory)
            {
                (outcome.check, outcome.metrics) = self.check_and_metrics(polynomial, trajectory);
            }
        }
        outcome
    }

    /// The independent dense check of every group, of the positions' continuity
    /// ([`continuity_check`]) with the allowance the rate rows have between samples, and of
    /// the gripper's clearance to the part before the lead-in ([`part_clearance_check`]).
    pub fn check(&self, trajectory: &dyn JointTrajectory) -> CheckReport {
        let rate_hz = self.scenario.discretisation.check_rate_hz;
        let limits = &self.scenario.limits;
        let rates = JointRates {
            limit_radps: limits.joint_rate_radps,
            sampling_margin_radps: self
                .layout
                .rate_sampling_margin_radps(limits.joint_rate_radps),
        };
        let allowance = rates.check_tolerance() / limits.joint_rate_radps;
        let part = self.scenario.part_obstacle();
        check_trajectory(&self.groups.all(), trajectory, rate_hz)
            .with(continuity_check(
                trajectory,
                rate_hz,
                limits.base_speed_mps,
                limits.joint_rate_radps,
                allowance,
            ))
            .with(part_clearance_check(
                trajectory,
                rate_hz,
                &self.kinematics,
                &part,
                self.part_clearance_window(),
            ))
    }

    /// Where the part clearance check ends, T1 minus this window: the lead-in, or with the
    /// lead-in off (the paper's formulation) the default one, since the pads need that much
    /// straight approach whether or not rows hold it.
    fn part_clearance_window(&self) -> LeadWindow {
        let lead = self.scenario.lead_window();
        if lead.is_off() {
            LeadWindow {
                min_s: crate::scenario::DEFAULT_LEAD_S,
                distance_m: crate::scenario::DEFAULT_LEAD_M,
            }
        } else {
            lead
        }
    }

    pub fn metrics(&self, trajectory: &dyn JointTrajectory) -> PlanMetrics {
        let t = &trajectory.timing();
        let closing = self.scenario.closing_distance_m();
        let grasp_time = t.t2_s - t.t1_s;
        let sc = if grasp_time > 0.0 {
            closing / grasp_time
        } else {
            f64::INFINITY
        };
        let (avg, slip, mean, worst) =
            base_motion_metrics(trajectory, self.scenario.discretisation.check_rate_hz);
        let (dp, dr) = self.groups.grasp_pose.pose_error(trajectory);
        // 0 when the lead-in is off (both its parts 0).
        let lead_in_s = self.scenario.lead_window().length_s(t.sg_mps).0;
        PlanMetrics {
            duration_s: t.duration_s,
            t1_s: t.t1_s,
            t2_s: t.t2_s,
            grasp_time_s: grasp_time,
            full_closure_time_s: GRIPPER_FULL_OPENING_M / sc,
            avg_base_speed_mps: avg,
            sg_mps: t.sg_mps,
            sc_mps: sc,
            rho: self.probability.evaluate(t.sg_mps, sc).0,
            pose_error_mm: dp * 1e3,
            orientation_error_rad: dr,
            nonholonomic_violation_m: slip,
            nonholonomic_mean_mps: mean,
            nonholonomic_max_mps: worst,
            lead_in_s,
            straight_approach_m: t.sg_mps * (lead_in_s + grasp_time),
        }
    }

    /// The first seed: base on a cubic path from the start through a base pose of A_g (at T2)
    /// to the goal, arm from IK at the grasp pose with the joint rates that give the TCP twist
    /// (S_g n_g, 0) there, times from the speed limits. Fails with `Infeasible` when no base
    /// pose around the part lets IK reach the grasp pose collision-free.
    pub fn initial_seed(&self) -> Result<Vec<f64>, PlanError> {
        self.initial_seed_with(None)
    }

    /// [`Self::initial_seed`] with the seed's S_g at most `sg_cap_mps`.
    fn initial_seed_with(&self, sg_cap_mps: Option<f64>) -> Result<Vec<f64>, PlanError> {
        let sc = &self.scenario;
        let start_xy = sc.start.base_xy_m;
        let goal_xy = sc.goal.base_xy_m;
        let grasp = sc.grasp_pose_world();
        let gp = grasp.translation.vector;
        let ik_settings = robot::IkSettings {
            restarts: 8,
            ..Default::default()
        };
        let mut candidates = Vec::new();
        for ri in 0..5 {
            let radius = 0.45 + 0.1 * ri as f64;
            for ai in 0..36 {
                let a = std::f64::consts::TAU * ai as f64 / 36.0;
                let b = [gp.x + radius * a.cos(), gp.y + radius * a.sin()];
                let detour = dist(start_xy, b) + dist(b, goal_xy);
                candidates.push((detour, b));
            }
        }
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut obstacle = Vec::new();
        let mut own = Vec::new();
        let margin = sc.limits.collision_margin_m;
        for (_, b) in candidates {
            let tau_g = dist(start_xy, b) / (dist(start_xy, b) + dist(b, goal_xy));
            let base = self.seed_base_path(b, tau_g);
            let heading = base_heading(&base, tau_g);
            let base_pose = [b[0], b[1], heading];
            let mut area = [0.0; 2];
            let mut grads = [[0.0; 3]; 2];
            crate::groups::BaseRegion::evaluate(
                &*self.grasp_area,
                base_pose,
                &mut area,
                &mut grads,
            );
            if area.iter().any(|v| *v > 0.0) {
                continue;
            }
            let Ok(q) = self.kinematics.model().solve_arm_ik(
                base_pose,
                &grasp,
                &sc.start.arm_rad,
                &ik_settings,
            ) else {
                continue;
            };
            let mut qa = [0.0; DOF];
            qa.copy_from_slice(q.as_slice());
            self.kinematics
                .distances(&qa, &sc.obstacles, &mut obstacle, &mut own);
            if obstacle.iter().chain(&own).any(|d| d.value_m < margin) {
                continue;
            }
            // Ranking the IK branches here by the seed's collision shortfall, as the arm
            // re-seed does, was measured to break case 1 with the stand-in (stage 2 failed,
            // then stage 5): this seed stays the first collision-free solution.
            // With the depart posture the arm returns to the start's posture at T, which
            // meets those rows.
            let end = if sc.refinement.depart_posture {
                self.start
            } else {
                qa
            };
            return Ok(self
                .layout
                .from_paper(&self.assemble_seed(base, tau_g, &qa, &end, sg_cap_mps)));
        }
        Err(PlanError::Infeasible(format!(
            "part out of reach: no base pose 0.45-0.85 m around the grasp point {:.3?} lets the arm reach the grasp pose inside the grasping area without collision",
            [gp.x, gp.y, gp.z]
        )))
    }

    /// Move each arm joint of `q` by a multiple of 2 pi into the planning range (closest to the
    /// start), 0.02 rad inside it as the joint-limit rows sample it; false when one cannot be.
    fn wrap_into_planning_ranges(&self, q: &mut [f64; DOF]) -> bool {
        let tau = std::f64::consts::TAU;
        for (k, (lo, hi)) in self.arm_planning_limits_rad.iter().enumerate() {
            let (lo, hi) = (lo + 0.02, hi - 0.02);
            let start = self.start[3 + k];
            let best = (-2..=2)
                .map(|n| q[3 + k] + n as f64 * tau)
                .filter(|v| (lo..=hi).contains(v))
                .min_by(|a, b| (a - start).abs().total_cmp(&(b - start).abs()));
            match best {
                Some(v) => q[3 + k] = v,
                None => return false,
            }
        }
        true
    }

    /// Base path x(tau), y(tau), at rest at the start, by weighted least squares: through `b`
    /// at tau_g and the goal at tau = 1, leaving along the start heading and arriving along the
    /// goal heading, with a small penalty on the coefficients to make it unique.
    fn seed_base_path(&self, b: [f64; 2], tau_g: f64) -> BasePath {
        let s = self.scenario.start.base_xy_m;
        let g = self.scenario.goal.base_xy_m;
        let deg = DEGREES[0];
        let u = deg - 1; // unknowns per coordinate: c_2..c_deg
        let (phi0, phig) = (
            self.scenario.start.base_yaw_rad,
            self.scenario.goal.base_yaw_rad,
        );
        let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
        let pow = |tau: f64, k: usize| tau.powi(k as i32);
        let dpow = |tau: f64, k: usize| k as f64 * tau.powi(k as i32 - 1);
        for (tau, target, w) in [(tau_g, b, 100.0), (1.0, g, 100.0)] {
            for c in 0..2 {
                let mut a = vec![0.0; 2 * u];
                for k in 2..=deg {
                    a[c * u + k - 2] = w * pow(tau, k);
                }
                rows.push((a, w * (target[c] - s[c])));
            }
        }
        // Direction conditions on the velocity (in tau units) at tau: lateral part zero with
        // weight `wl`, forward part equal to `forward` with weight `wf`.
        let length = dist(s, b) + dist(b, g);
        let mut direction = |tau: f64, heading: f64, forward: f64, wl: f64, wf: f64| {
            let (sn, cs) = heading.sin_cos();
            let d = |k: usize| {
                if tau == 0.0 {
                    if k == 2 {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    dpow(tau, k)
                }
            };
            let mut lat = vec![0.0; 2 * u];
            let mut fwd = vec![0.0; 2 * u];
            for k in 2..=deg {
                lat[k - 2] = -wl * sn * d(k);
                lat[u + k - 2] = wl * cs * d(k);
                fwd[k - 2] = wf * cs * d(k);
                fwd[u + k - 2] = wf * sn * d(k);
            }
            rows.push((lat, 0.0));
            rows.push((fwd, wf * forward));
        };
        // At tau -> 0 only c_2 acts: leave along the start heading.
        direction(0.0, phi0, 0.5 * length, 100.0, 1.0);
        let to_b = (b[1] - s[1]).atan2(b[0] - s[0]);
        let from_b = (g[1] - b[1]).atan2(g[0] - b[0]);
        let bisector = to_b + 0.5 * wrap_pi(from_b - to_b);
        direction(tau_g, bisector, length, 100.0, 10.0);
        direction(1.0, phig, length, 10.0, 1.0);
        for k in 0..2 * u {
            let mut a = vec![0.0; 2 * u];
            a[k] = 0.01;
            rows.push((a, 0.0));
        }
        let m = DMatrix::from_fn(rows.len(), 2 * u, |r, c| rows[r].0[c]);
        let rhs = DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
        let sol = m
            .svd(true, true)
            .solve(&rhs, 1e-12)
            .unwrap_or_else(|_| DVector::zeros(2 * u));
        let mut out = [vec![0.0; deg + 1], vec![0.0; deg + 1]];
        for c in 0..2 {
            out[c][0] = s[c];
            for k in 2..=deg {
                out[c][k] = sol[c * u + k - 2];
            }
        }
        out
    }

    /// The seed of [`Self::initial_seed`] for one base path and grasp configuration, the arm
    /// arriving at `arm_end` (at rest) at T.
    fn assemble_seed(
        &self,
        base: BasePath,
        tau_g: f64,
        q_grasp: &[f64; DOF],
        arm_end: &[f64; DOF],
        sg_cap_mps: Option<f64>,
    ) -> Vec<f64> {
        // Seeds are built as the paper's polynomials; `initial_seed` converts them.
        let l = &DecisionLayout::default();
        let sc = &self.scenario;
        let mut x = vec![0.0; l.len()];
        x[l.coefficients(0)].copy_from_slice(&base[0]);
        x[l.coefficients(1)].copy_from_slice(&base[1]);
        // Heading: least-squares cubic (at rest at the start) through the path's headings.
        let mut headings = Vec::new();
        let mut prev = sc.start.base_yaw_rad;
        for k in 1..=40 {
            let tau = k as f64 / 40.0;
            let mut h = base_heading(&base, tau);
            h = prev + wrap_pi(h - prev);
            prev = h;
            headings.push((tau, 0, h, 1.0));
        }
        headings.push((tau_g, 0, q_grasp[2], 20.0));
        let phi = fit_polynomial(DEGREES[2], sc.start.base_yaw_rad, &headings);
        x[l.coefficients(2)].copy_from_slice(&phi);

        // Timing: the base at 60% of its speed limit at its fastest.
        let mut max_speed_tau: f64 = 0.0;
        for k in 0..=100 {
            let tau = k as f64 / 100.0;
            max_speed_tau =
                max_speed_tau.max(derivative(&base[0], tau).hypot(derivative(&base[1], tau)));
        }
        let mut big_t = (max_speed_tau / (0.6 * sc.limits.base_speed_mps)).max(2.0);
        let [dmin, dmax] = sc.grasp_duration_range_s();
        let grasp_duration = 0.5 * (dmin + dmax).min(2.0 * dmin);
        let closing = sc.closing_distance_m();
        let sg = self
            .seed_gripper_speed(closing / grasp_duration)
            .min(sg_cap_mps.unwrap_or(f64::INFINITY))
            .min(self.hold_stop_sg_mps().unwrap_or(f64::INFINITY));

        // Arm: the joint rates at the grasp that give the TCP twist (S_g n_g, 0).
        let state_at = |big_t: f64| {
            let mut qd_base = [0.0; DOF];
            for k in 0..2 {
                qd_base[k] = derivative(&base[k], tau_g) / big_t;
            }
            qd_base[2] = derivative(&phi, tau_g) / big_t;
            qd_base
        };
        let mut arm_rates = [0.0; 6];
        for _ in 0..3 {
            let qd_base = state_at(big_t);
            arm_rates = self.arm_rates_for_twist(q_grasp, &qd_base, sg);
            let worst = arm_rates.iter().fold(0.0f64, |w, v| w.max(v.abs()));
            if worst > 0.6 * sc.limits.joint_rate_radps {
                big_t *= worst / (0.6 * sc.limits.joint_rate_radps);
            } else {
                break;
            }
        }
        let t2 = tau_g * big_t;
        x[l.duration()] = big_t;
        x[l.t2()] = t2.max(grasp_duration + 1e-3);
        x[l.t1()] = x[l.t2()] - grasp_duration;
        x[l.sg()] = sg;
        self.fit_arm(l, &mut x, tau_g, q_grasp, Some(&arm_rates), arm_end);
        x
    }

    /// Arm polynomials through the grasp configuration at tau_g with `arm_rates` (rad/s) there,
    /// at rest at the start and towards `end` (at rest) at T; T from `x`, written in layout `l`
    /// (fitted by B-splines for the flat parametrisation).
    fn fit_arm(
        &self,
        l: &DecisionLayout,
        x: &mut [f64],
        tau_g: f64,
        q_grasp: &[f64; DOF],
        arm_rates: Option<&[f64; 6]>,
        end: &[f64; DOF],
    ) {
        let big_t = x[l.duration()];
        for j in 0..6 {
            let dof = 3 + j;
            // Quintic joints also match the rate at the grasp; a cubic cannot without swinging
            // far after it, so it only holds the grasp configuration to the end.
            let (rate, rate_weight) = match arm_rates {
                Some(r) if DEGREES[dof] >= 5 => (r[j], 10.0),
                _ => (0.0, 0.0),
            };
            let conditions = [
                (tau_g, 0, q_grasp[dof], 100.0),
                (tau_g, 1, rate * big_t, rate_weight),
                (1.0, 0, end[dof], 10.0),
                (1.0, 1, 0.0, 1.0),
            ];
            let c = fit_polynomial(DEGREES[dof], self.start[dof], &conditions);
            l.set_joint_polynomial(x, j, &c);
        }
    }

    /// Stage 1 shapes the base path and the timing; the arm is only held to its limits and
    /// rates there, so its configuration at T2 is arbitrary. Before stage 2 the arm is seeded
    /// again, by IK at the grasp pose from stage 1's base pose at T2: every IK branch
    /// ([`robot::ARM_IK_STARTS`] and the start configuration as IK starts), each moved by 2 pi
    /// into the planning ranges, and the arm polynomials fitted through it, either holding it
    /// to the end or returning to the start configuration at T. The candidate whose trajectory
    /// collides least (summed shortfall below the margin, [`Self::collision_shortfall`]) is
    /// the seed: stages 2-4 carry no collision rows and keep the arm near its seed, so a seed
    /// in collision hands stage 5 a point it cannot leave (crate README, "Stage 5 and its
    /// seed"). None when IK does not reach.
    fn reseed_arm(&self, x: &[f64]) -> Option<Vec<f64>> {
        let l = &self.layout;
        let trajectory = PolynomialTrajectory::from_decision(l, x);
        let t2 = trajectory.timing.t2_s;
        let (q, _) = trajectory.state(t2);
        let mut best: Option<(f64, Vec<f64>)> = None;
        for q_grasp in self.grasp_configurations([q[0], q[1], q[2]]) {
            // The depart posture's rows ask for the start's posture at T: only that end.
            let ends: &[bool] = if self.scenario.refinement.depart_posture {
                &[true]
            } else {
                &[false, true]
            };
            for &return_to_start in ends {
                let mut out = x.to_vec();
                let end = if return_to_start { self.start } else { q_grasp };
                self.fit_arm(l, &mut out, t2 / x[l.duration()], &q_grasp, None, &end);
                let shortfall = self.collision_shortfall(
                    &PolynomialTrajectory::from_decision(l, &out),
                    SEED_SCAN_RATE_HZ,
                );
                if best.as_ref().is_none_or(|(b, _)| shortfall < *b) {
                    best = Some((shortfall, out));
                }
            }
        }
        best.map(|(_, x)| x)
    }

    /// The arm configurations of every IK branch that reach the grasp pose from `base_pose`,
    /// moved into the planning ranges (duplicates within 1 mrad dropped).
    fn grasp_configurations(&self, base_pose: [f64; 3]) -> Vec<[f64; DOF]> {
        let sc = &self.scenario;
        let grasp = sc.grasp_pose_world();
        let settings = robot::IkSettings {
            restarts: 0,
            ..Default::default()
        };
        let mut out: Vec<[f64; DOF]> = Vec::new();
        for start in std::iter::once(sc.start.arm_rad).chain(robot::ARM_IK_STARTS) {
            let Ok(ik) = self
                .kinematics
                .model()
                .solve_arm_ik(base_pose, &grasp, &start, &settings)
            else {
                continue;
            };
            let mut q = [0.0; DOF];
            q.copy_from_slice(ik.as_slice());
            if !self.wrap_into_planning_ranges(&mut q) {
                continue;
            }
            let known = out.iter().any(|o| {
                o.iter()
                    .zip(&q)
                    .all(|(a, b): (&f64, &f64)| (a - b).abs() < 1e-3)
            });
            if !known {
                out.push(q);
            }
        }
        out
    }

    /// Integral over the trajectory (grid at `rate_hz`) of the summed shortfall of every
    /// sphere-obstacle and self distance below the collision margin (m s): how much a seed
    /// collides.
    pub fn collision_shortfall(&self, trajectory: &dyn JointTrajectory, rate_hz: f64) -> f64 {
        let margin = self.scenario.limits.collision_margin_m;
        let duration = trajectory.duration_s();
        let steps = ((duration * rate_hz).ceil() as usize).max(1);
        let dt = duration / steps as f64;
        (0..=steps)
            .map(|k| {
                let (q, _) = trajectory.state(duration * k as f64 / steps as f64);
                self.kinematics
                    .with_distance_values(&q, &self.scenario.obstacles, true, |d, _| {
                        d.obstacle
                            .iter()
                            .chain(&d.own)
                            .map(|v| (margin - v.value_m).max(0.0))
                            .sum::<f64>()
                    })
            })
            .sum::<f64>()
            * dt
    }

    /// Arm joint rates that, with the base moving at `qd_base`, give the TCP twist
    /// (S_g n_g, 0): a least-squares solve on the 6x6 arm Jacobian.
    fn arm_rates_for_twist(&self, q: &[f64; DOF], qd_base: &[f64; DOF], sg: f64) -> [f64; 6] {
        let tj = self.kinematics.tcp_pose_and_jacobian(q);
        let n = self.scenario.approach_vector() * sg;
        let target = Vector6::new(n.x, n.y, n.z, 0.0, 0.0, 0.0);
        let base_part = tj.jacobian * SVector::<f64, DOF>::from_column_slice(qd_base);
        let arm: Matrix6<f64> = tj.jacobian.fixed_columns::<6>(3).into_owned();
        let rhs = target - base_part;
        let svd = arm.svd(true, true);
        let sol = svd.solve(&rhs, 1e-6).unwrap_or_else(|_| Vector6::zeros());
        [sol[0], sol[1], sol[2], sol[3], sol[4], sol[5]]
    }

    /// The fastest S_g whose probability clears gamma by 0.005 at the seed's S_c (bisection on
    /// the monotone surface), or the slowest admissible speed when none does.
    fn seed_gripper_speed(&self, sc_mps: f64) -> f64 {
        let [lo, hi] = self.scenario.limits.sg_range_mps;
        let target = self.scenario.uncertainty.gamma + 0.005;
        let rho = |s: f64| self.probability.evaluate(s, sc_mps).0;
        if rho(lo) < target {
            return lo;
        }
        if rho(hi) >= target {
            return hi;
        }
        let (mut a, mut b) = (lo, hi);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if rho(m) >= target {
                a = m;
            } else {
                b = m;
            }
        }
        a
    }

    /// With the hold on and a success model whose gripper stops after T2
    /// ([`HoldSpeed::StopWithin`]): the fastest S_g whose stop over the hold the twist band
    /// along n_g (2 x `grasp_linear_band_mps` wide) absorbs, so that a gripper at one speed
    /// meets the hold rows. A seed that fast or slower: the splines cannot stop the gripper
    /// within the hold (P3, 4 mm: 0.08 s at 0.1 m/s), and from the gamma seed (0.61 m/s for P3)
    /// flat case 3's stage 5 ended at its iteration limit (10 control points).
    fn hold_stop_sg_mps(&self) -> Option<f64> {
        let hold_s = self.scenario.hold_s();
        let HoldSpeed::StopWithin { advance_m } = self.probability.hold_speed() else {
            return None;
        };
        if hold_s <= 0.0 {
            return None;
        }
        let drop_mps = 2.0 * self.scenario.tolerances.grasp_linear_band_mps;
        // Still decelerating at the hold's end: S_g - target = S_g^2 t_hold / (2 d).
        let sg = (2.0 * advance_m * drop_mps / hold_s).sqrt();
        Some(if sg * hold_s < 2.0 * advance_m {
            sg
        } else {
            drop_mps
        })
    }

    /// A random seed for the no-sequencing baseline: start coefficients from the start state
    /// (c_0 = start, c_1 = 0), every other coefficient uniform (+-10 m for x, y; +-1 rad for
    /// the angles), T uniform in [5, 40] s, then T1 < T2 <= T uniform within the closing-time
    /// range, S_g uniform in its range.
    pub fn random_seed(&self, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let l = &DecisionLayout::default();
        let mut x = vec![0.0; l.len()];
        for dof in 0..DOF {
            let range = l.coefficients(dof);
            let scale = if dof < 2 { 10.0 } else { 1.0 };
            for (k, col) in range.enumerate() {
                x[col] = match k {
                    0 => self.start[dof],
                    1 => 0.0,
                    _ => rng.gen_range(-scale..scale),
                };
            }
        }
        let big_t = rng.gen_range(5.0..40.0);
        let [dmin, dmax] = self.scenario.grasp_duration_range_s();
        let d = rng.gen_range(dmin..dmax.min(0.5 * big_t));
        let t1 = rng.gen_range(0.0..big_t - d);
        x[l.duration()] = big_t;
        x[l.t1()] = t1;
        x[l.t2()] = t1 + d;
        let [slo, shi] = self.scenario.limits.sg_range_mps;
        x[l.sg()] = rng.gen_range(slo..shi);
        self.layout.from_paper(&x)
    }

    /// The no-sequencing baseline over `seeds` random seeds (seed k uses ChaCha8 seeded with
    /// solver.seed + k), run in parallel; the result is independent of the thread count.
    pub fn solve_no_sequencing(&self, seeds: usize) -> Vec<PlanOutcome> {
        use rayon::prelude::*;
        let base = self.scenario.solver.seed;
        (0..seeds as u64)
            .into_par_iter()
            .map(|k| {
                let mut rng = ChaCha8Rng::seed_from_u64(base.wrapping_add(k));
                let x0 = self.random_seed(&mut rng);
                self.solve_all_at_once(&x0)
            })
            .collect()
    }
}

/// The largest S_g (on a 201-point grid of its range, rounded up to the next grid point) at
/// which some S_c in its range reaches rho >= gamma: an S_g above it can never meet stage 4's
/// threshold row, so bounding S_g by it from stage 1 on excludes nothing feasible. Used when
/// the hold rows are on: they tie S_g to the depart motion, and stage 3 (no rho yet) then
/// drives S_g to where the base motion wants it (measured on flat case 2 with the stand-in:
/// S_g 1.5 m/s, the top of its range, after stage 3, and stage 4 could not bring rho from 3e-7
/// up to 0.96).
fn attainable_sg_max(
    probability: &dyn SuccessProbability,
    sg_range_mps: [f64; 2],
    sc_range_mps: [f64; 2],
    gamma: f64,
) -> f64 {
    let n = 200;
    let grid = |r: [f64; 2], i: usize| r[0] + (r[1] - r[0]) * i as f64 / n as f64;
    (0..=n)
        .rev()
        .find(|&i| {
            (0..=n).any(|j| {
                probability
                    .evaluate(grid(sg_range_mps, i), grid(sc_range_mps, j))
                    .0
                    >= gamma
            })
        })
        .map_or(sg_range_mps[1], |i| grid(sg_range_mps, (i + 1).min(n)))
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn wrap_pi(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    a - t * ((a + std::f64::consts::PI) / t).floor()
}

/// Coefficients in tau of the base x and y polynomials of a seed.
type BasePath = [Vec<f64>; 2];

/// d/dtau of a polynomial in tau.
fn derivative(c: &[f64], tau: f64) -> f64 {
    c.iter()
        .enumerate()
        .skip(1)
        .map(|(k, ck)| k as f64 * ck * tau.powi(k as i32 - 1))
        .sum()
}

/// Direction of travel of the seed's base path at tau.
fn base_heading(base: &BasePath, tau: f64) -> f64 {
    derivative(&base[1], tau).atan2(derivative(&base[0], tau))
}

/// Coefficients (in tau) of a polynomial of `degree` with c_0 = `value_at_0`, c_1 = 0 (at
/// rest), and the rest by weighted least squares on conditions (tau, derivative order 0 or 1,
/// value, weight).
fn fit_polynomial(
    degree: usize,
    value_at_0: f64,
    conditions: &[(f64, usize, f64, f64)],
) -> Vec<f64> {
    let unknowns = degree - 1;
    let mut a = DMatrix::zeros(conditions.len(), unknowns);
    let mut b = DVector::zeros(conditions.len());
    for (r, &(tau, order, value, weight)) in conditions.iter().enumerate() {
        for u in 0..unknowns {
            let k = u + 2;
            a[(r, u)] = weight
                * if order == 0 {
                    tau.powi(k as i32)
                } else {
                    k as f64 * tau.powi(k as i32 - 1)
                };
        }
        b[r] = weight * (value - if order == 0 { value_at_0 } else { 0.0 });
    }
    let sol = a
        .svd(true, true)
        .solve(&b, 1e-12)
        .unwrap_or_else(|_| DVector::zeros(unknowns));
    let mut c = vec![0.0; degree + 1];
    c[0] = value_at_0;
    for u in 0..unknowns {
        c[u + 2] = sol[u];
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::probability::LogisticStandIn;
    use crate::scenario::UncertaintySpec;

    /// Stage 1's stretched seed is the same path travelled `factor` times slower, with the
    /// closing time T2 - T1 kept.
    #[test]
    fn a_stretched_seed_keeps_the_path_and_the_closing_time() {
        let problem = case1_problem();
        let x = problem.initial_seed().unwrap();
        let factor = 1.5;
        let y = problem.stretched(&x, factor);
        let (a, b) = (
            PolynomialTrajectory::from_decision(problem.layout(), &x),
            PolynomialTrajectory::from_decision(problem.layout(), &y),
        );
        let (ta, tb) = (a.timing, b.timing);
        assert!((tb.duration_s - factor * ta.duration_s).abs() < 1e-12);
        assert!((tb.t2_s - factor * ta.t2_s).abs() < 1e-12);
        assert!(((tb.t2_s - tb.t1_s) - (ta.t2_s - ta.t1_s)).abs() < 1e-12);
        for k in 0..=20 {
            let t = ta.duration_s * k as f64 / 20.0;
            let ((qa, qda), (qb, qdb)) = (a.state(t), b.state(factor * t));
            for i in 0..DOF {
                assert!((qa[i] - qb[i]).abs() < 1e-9, "DOF {i} at {t} s");
                assert!(
                    (qda[i] - factor * qdb[i]).abs() < 1e-9,
                    "rate of DOF {i} at {t} s"
                );
            }
        }
    }

    /// The arm joints moving linearly in time from `from` to `to` over 10 s, the base still.
    fn arm_sweep(problem: &PlanningProblem, from: [f64; 6], to: [f64; 6]) -> PolynomialTrajectory {
        let layout = problem.layout();
        let mut x = vec![0.0; layout.len()];
        for j in 0..6 {
            let c = layout.coefficients(3 + j);
            x[c.start] = from[j];
            x[c.start + 1] = to[j] - from[j];
        }
        x[layout.duration()] = 10.0;
        x[layout.t1()] = 4.0;
        x[layout.t2()] = 5.0;
        x[layout.sg()] = 0.1;
        PolynomialTrajectory::from_decision(layout, &x)
    }

    fn case1_problem() -> PlanningProblem {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/scenarios/case1.toml"
        );
        let scenario = Scenario::from_file(std::path::Path::new(path)).unwrap();
        let kinematics = Kinematics::for_scenario(&scenario.robot).unwrap();
        let model = Arc::new(LogisticStandIn::for_uncertainty(&scenario.uncertainty));
        PlanningProblem::new(scenario, kinematics, model).unwrap()
    }

    /// The shipped paper cases plan with the dense method first and retry with Ipopt; a
    /// backend the scenario names, the flat parametrisation (Ipopt first already) or a
    /// scenario without fallbacks do not retry.
    #[test]
    fn only_the_default_dense_method_retries_with_ipopt() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/scenarios/case1.toml"
        );
        let shipped = Scenario::from_file(std::path::Path::new(path)).unwrap();
        assert_eq!(shipped.solver_backend(), SolverBackend::DenseIpm);
        assert!(retries_with_ipopt(&shipped));
        let mut named = shipped.clone();
        named.solver.backend = Some(SolverBackend::DenseIpm);
        assert!(!retries_with_ipopt(&named));
        let mut flat = shipped.clone();
        flat.parametrisation.kind = crate::scenario::ParametrisationKind::Flat;
        assert_eq!(flat.solver_backend(), SolverBackend::Ipopt);
        assert!(!retries_with_ipopt(&flat));
        let mut strict = shipped;
        strict.solver.fallback = false;
        assert!(!retries_with_ipopt(&strict));
    }

    /// STOMP's schedule hinges on the configuration at T alone: an arm that ends folded into
    /// the base collides at the end, the same sweep run backwards does not.
    #[test]
    fn an_arm_folded_at_t_collides_at_the_end_and_only_then() {
        let problem = case1_problem();
        let collision = problem.arm_collision_group(&[Interval::Depart], 1);
        let upright = [0.0, -1.2, 1.6, -0.4, std::f64::consts::FRAC_PI_2, 0.0];
        let folded = [0.0, 0.9, 2.6, -0.4, std::f64::consts::FRAC_PI_2, 0.0];
        let folding = arm_sweep(&problem, upright, folded);
        let unfolding = arm_sweep(&problem, folded, upright);
        assert_eq!(collision.violation_at(&folding, 0.0), 0.0);
        assert!(collision.violation_at(&folding, 10.0) > 0.1);
        assert!(problem.collides_at_end(&folding));
        assert!(collision.violation_at(&unfolding, 0.0) > 0.1);
        assert!(!problem.collides_at_end(&unfolding));
    }

    /// With the arm colliding at T, STOMP's first attempt already ends the depart in the
    /// start's posture (the sweep fails the check elsewhere, so every attempt is recorded).
    #[test]
    fn stomp_ends_the_depart_in_the_start_posture_first_when_the_arm_collides_at_t() {
        let problem = case1_problem();
        let upright = [0.0, -1.2, 1.6, -0.4, std::f64::consts::FRAC_PI_2, 0.0];
        let folded = [0.0, 0.9, 2.6, -0.4, std::f64::consts::FRAC_PI_2, 0.0];
        let run = problem
            .refine_after_stages(&arm_sweep(&problem, upright, folded))
            .run;
        let run = run.expect("case 1 runs STOMP");
        let note = run.note.unwrap_or_default();
        assert!(!run.accepted, "{note}");
        assert_eq!(run.attempts, 2, "{note}");
        let failures: Vec<&str> = note.split("; ").collect();
        assert_eq!(failures[0], "the polynomial's arm collides at T", "{note}");
        assert!(
            failures[1..3]
                .iter()
                .all(|f| f.contains("the depart ending in the start's arm posture")),
            "{note}"
        );
    }

    /// The S_g bound excludes only speeds where no S_c reaches gamma, and keeps the best one
    /// that does (the stand-in falls monotonically with S_g).
    #[test]
    fn attainable_sg_max_bounds_the_speeds_that_can_meet_gamma() {
        let model = LogisticStandIn::for_uncertainty(&UncertaintySpec {
            sigma_r_m: 0.007,
            sigma_phi_rad: 0.1745,
            gamma: 0.96,
        });
        let (sg, sc) = ([0.02, 1.5], [0.02, 0.15]);
        let bound = attainable_sg_max(&model, sg, sc, 0.96);
        let best_at = |s: f64| model.best_probability([s, s], sc);
        let step = (sg[1] - sg[0]) / 200.0;
        assert!(bound > sg[0] && bound < sg[1], "{bound}");
        assert!(best_at(bound - step) >= 0.96);
        assert!(best_at(bound + 1e-9) < 0.96);
        // Unreachable gamma: nothing excluded (the planner refuses such a scenario earlier).
        assert_eq!(attainable_sg_max(&model, sg, sc, 1.1), sg[1]);
    }
}
