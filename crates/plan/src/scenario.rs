//! The planning scenario: one versioned TOML file that fixes everything a plan depends on
//! (robot, start and goal, part and grasp strategy, uncertainty, limits, obstacles, sampling,
//! solver). Validation happens once, here, so the planner can trust every number it reads.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

use crate::error::PlanError;
use crate::nlp::LowRankSolve;
use crate::parametrisation::LeadWindow;

/// The only scenario file version this crate reads.
pub const SCENARIO_VERSION: u32 = 1;

/// Robotiq 2F-85 stroke: the fingers are fully open (85 mm) when closing starts at T1.
pub const GRIPPER_FULL_OPENING_M: f64 = 0.085;

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub version: u32,
    /// Free text shown in reports.
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub robot: RobotSource,
    pub start: StartState,
    pub goal: GoalRegion,
    pub part: PartPlacement,
    pub grasp: GraspSpec,
    pub uncertainty: UncertaintySpec,
    #[serde(default)]
    pub limits: Limits,
    /// Boxes the robot must clear (the table, a fixture), in the robot crate's format.
    #[serde(default)]
    pub obstacles: Vec<robot::BoxObstacle>,
    #[serde(default)]
    pub discretisation: Discretisation,
    #[serde(default)]
    pub tolerances: Tolerances,
    #[serde(default)]
    pub solver: SolverSpec,
    /// What follows and shapes stage 5: the scope of the arm's collision rows and the STOMP
    /// refinement of the free segments.
    #[serde(default)]
    pub refinement: RefinementSpec,
    /// How the trajectory is parametrised: the paper's polynomials or the flat B-splines.
    #[serde(default)]
    pub parametrisation: ParametrisationSpec,
}

/// The trajectory parametrisation (`[parametrisation]`).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum ParametrisationKind {
    /// One polynomial per DOF (paper Sec. V, with the crate README's degree changes).
    #[default]
    Paper,
    /// Differentially flat base and B-spline arm ([`crate::flat`]).
    Flat,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields, default)]
pub struct ParametrisationSpec {
    pub kind: ParametrisationKind,
    /// B-spline control points per DOF (`flat` only), within
    /// [`crate::flat::CONTROL_POINTS_RANGE`].
    pub control_points: usize,
    /// Polynomial degree per DOF (x, y, phi, theta_1..theta_6; `paper` only), each from the
    /// shipped [`crate::parametrisation::DEGREES`] up to
    /// [`crate::parametrisation::MAX_DEGREE`]. Absent: the shipped degrees.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub degrees: Option<[usize; crate::parametrisation::DOF]>,
    /// Degree layouts tried in order, each from its own first seed, when `degrees` gives no
    /// plan (`paper` only; each within the same ranges as `degrees`; [`crate::degree_fallback`]).
    /// Empty: none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub fallback_degrees: Vec<[usize; crate::parametrisation::DOF]>,
    /// Which plan the layouts give when `fallback_degrees` is not empty.
    #[serde(skip_serializing_if = "DegreeChoice::is_first_plan")]
    pub degree_choice: DegreeChoice,
}

/// How `degrees` and `fallback_degrees` choose the plan ([`crate::degree_fallback`]).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum DegreeChoice {
    /// The first layout that plans gives the plan; the layouts after it are not planned.
    #[default]
    FirstPlan,
    /// Every layout is planned and the plan with the shortest T is kept (the earlier layout
    /// on a tie): the failed and the slower layouts' planning time buys the shorter T.
    Shortest,
}

impl DegreeChoice {
    fn is_first_plan(&self) -> bool {
        *self == Self::FirstPlan
    }
}

impl Default for ParametrisationSpec {
    fn default() -> Self {
        Self {
            kind: ParametrisationKind::Paper,
            // With the learned models (session 12, hold on): 14 puts every case at 0.24-0.51 x
            // the paper's T in 146-462 s of planning, each plan verified consistent with its
            // rho; 10 gave 0.37-0.81 x (case 3's stage 3 stretched T to 20.8 s) in 45-170 s, 12
            // failed case 5 (session 11). With 16 cases 1 and 4 hit the 900 s time-out before
            // stage 5 finished (session 8).
            control_points: 14,
            degrees: None,
            fallback_degrees: Vec::new(),
            degree_choice: DegreeChoice::FirstPlan,
        }
    }
}

/// Which URDF describes the robot. Relative paths are resolved against the scenario file.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct RobotSource {
    /// `None`: the robot crate's built-in mobile UR5.
    #[serde(default)]
    pub urdf: Option<PathBuf>,
    /// Collision spheres in the robot crate's format; `None`: the robot crate's built-in file.
    #[serde(default)]
    pub collision: Option<PathBuf>,
}

/// The robot is at rest at t = 0 in this configuration.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StartState {
    pub base_xy_m: [f64; 2],
    pub base_yaw_rad: f64,
    /// UR5 joints theta_1..theta_6.
    pub arm_rad: [f64; 6],
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GoalRegion {
    pub base_xy_m: [f64; 2],
    pub base_yaw_rad: f64,
    /// Allowed distance of the base position from `base_xy_m` at T.
    pub position_tolerance_m: f64,
    /// Allowed |yaw(T) - base_yaw_rad|.
    pub yaw_tolerance_rad: f64,
    /// Also require the whole robot at rest at T (the paper does not; default false).
    #[serde(default)]
    pub at_rest: bool,
}

/// The three built-in parts of the conventions file.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
pub enum PartKind {
    P1,
    P2,
    P3,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PartPlacement {
    pub kind: PartKind,
    /// Nominal position of the part frame origin in the world.
    pub xy_m: [f64; 2],
    /// Nominal part yaw; n_g is the part's x axis rotated by it.
    pub yaw_rad: f64,
    /// Height of the table top above the floor.
    pub table_top_m: f64,
}

/// Grasp strategy Gamma_g = (n_g, G pose in P). Only the strategies the built-in parts define.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum GraspStrategy {
    /// Fingers close horizontally around an upright part (P1, P2).
    Side,
    /// Gripper rolled 90 deg, fingers close across a plate's thickness at its overhanging edge (P3).
    RolledEdge,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GraspSpec {
    pub strategy: GraspStrategy,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct UncertaintySpec {
    /// Standard deviation of the part position error (x and y).
    pub sigma_r_m: f64,
    /// Standard deviation of the part yaw error.
    pub sigma_phi_rad: f64,
    /// Required grasp success probability.
    pub gamma: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Limits {
    pub base_speed_mps: f64,
    /// Rate limit for the base yaw and the six arm joints (the paper: pi rad/s).
    pub joint_rate_radps: f64,
    /// Range of the gripper speed S_g along n_g.
    pub sg_range_mps: [f64; 2],
    /// Range of the finger closing rate S_c (Robotiq 2F-85 datasheet: 0.02-0.15 m/s).
    pub sc_range_mps: [f64; 2],
    /// Required clearance between collision spheres and obstacles / other links.
    pub collision_margin_m: f64,
    /// Upper bound on the trajectory time T (keeps the NLP bounded).
    pub max_duration_s: f64,
    /// Optional acceleration limits (absent: off, as in the paper; every shipped case file).
    /// The base's linear acceleration |(xddot, yddot)|: forward and centripetal together.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base_acceleration_mps2: Option<f64>,
    /// |phiddot| of the base heading.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub yaw_acceleration_radps2: Option<f64>,
    /// |thetaddot| of each arm joint.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint_acceleration_radps2: Option<f64>,
    /// t_hold: how long after T2 the gripper keeps the grasp twist (S_g n_g, 0) within the
    /// grasp-velocity bands, the simulator's hold period (`lift_duration_s`) that the learned
    /// success model assumes ([`DEFAULT_HOLD_S`]). 0: off. Absent: [`DEFAULT_HOLD_S`] with the
    /// flat parametrisation, off with the paper's (whose results it would change; its plans,
    /// slow after T2, verify without it). With the flat base fast after T2 the model's
    /// assumption fails without it: flat cases 3 and 5 (learned P3 model, session 11)
    /// verified 0.867 and 0.770 against rho 0.991, the gripper drifting sideways at 4 cm/s and
    /// turning at 0.09 rad/s before the narrow part was held; with it 0.992 and 0.993. With it
    /// on, the planner also bounds S_g by gamma from stage 1 and, for the flat
    /// parametrisation, puts the joint limits on the arm's control points (the formulation
    /// measured together; crate README).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hold_s: Option<f64>,
    /// t_lead: how long before T1 the gripper already moves with the grasp twist, so that it
    /// arrives on the straight line along n_g at S_g that the learned success model assumes
    /// (the simulator's gripper comes from afar on that line). Absent: [`DEFAULT_LEAD_S`].
    /// The lead-in lasts max(`lead_s`, `lead_m` / S_g); both 0: off (the paper's formulation).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lead_s: Option<f64>,
    /// d_lead: the least distance the gripper covers on that line before T1, which sets the
    /// lead-in at slow grasps (below S_g = `lead_m` / `lead_s`). Absent: [`DEFAULT_LEAD_M`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lead_m: Option<f64>,
}

/// The simulator's default hold period after T2 (`sim::SimParams::lift_duration_s`), the t_hold
/// to set for plans verified with it (`plan` does not depend on `sim`, so the value is repeated).
pub const DEFAULT_HOLD_S: f64 = 0.15;

/// The lead-in before T1 when a scenario leaves `limits.lead_s` out. Measured on the demo (case 1,
/// learned P1 model, 1000 physics rollouts at medium sigma): without it 0.945 (95% 0.929-0.958)
/// against rho 0.960, 55 parts knocked; with 0.5 s 0.964 (0.951-0.974) against 0.960, 33
/// knocked, and T 36.88 s instead of 43.54; with 1 s 0.975 against 0.966, T 50.79 s.
pub const DEFAULT_LEAD_S: f64 = 0.5;

/// The lead-in's least distance when a scenario leaves `limits.lead_m` out. Why a distance:
/// flat cases 1 and 6 held to S_g <= 0.03 m/s had 15 mm of straight approach with the 0.5 s
/// alone and verified 0.153 and 0.837 against rho 0.969 (1000 rollouts at medium sigma, the
/// failures knocked parts); with 40 mm case 6 verified 0.996 (case 1 then found no plan), and
/// lead-ins of 29 mm and more had verified consistent with rho (P1, P3). Why 40 mm: P1's
/// pads (22 mm long, centred on the TCP) reach the part's near face when the TCP is 31 mm
/// before its centre, and the part may sit 21 mm (3 sigma_r at medium sigma) nearer; the
/// grasp segment S_g (T2 - T1) adds its own straight travel to the 40 mm.
pub const DEFAULT_LEAD_M: f64 = 0.04;

impl Default for Limits {
    fn default() -> Self {
        Self {
            base_speed_mps: 2.0,
            joint_rate_radps: std::f64::consts::PI,
            sg_range_mps: [0.02, 1.5],
            sc_range_mps: [0.02, 0.15],
            collision_margin_m: 0.01,
            max_duration_s: 120.0,
            base_acceleration_mps2: None,
            yaw_acceleration_radps2: None,
            joint_acceleration_radps2: None,
            hold_s: None,
            lead_s: None,
            lead_m: None,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Discretisation {
    /// m: samples in each of [0,T1], [T1,T2], [T2,T] (endpoints included).
    pub samples_per_interval: usize,
    /// Samples per interval of the collision rows only. Collision distance changes much faster
    /// along the trajectory than the other path quantities (the arm sweeps past the base and the
    /// table), and with m = 10 a stage-5 solution of case 1 that met every sample still
    /// penetrated by 0.13 m between samples on the dense check (measured; see the README).
    pub collision_samples_per_interval: usize,
    /// Samples of the grasp twist rows on [T1, T2] and of the lead-in and hold windows beside
    /// it. Absent: `samples_per_interval` for the paper, two per control point up to 20 (and
    /// at least `samples_per_interval`) for the flat parametrisation
    /// ([`crate::parametrisation::DecisionLayout::grasp_samples`]). Fewer make flat planning
    /// faster but leave the twist freer between samples.
    pub grasp_samples: Option<usize>,
    /// Rate of the independent dense check (>= 1000 Hz).
    pub check_rate_hz: f64,
    /// Rate of the emitted trajectory.
    pub control_rate_hz: f64,
}

impl Default for Discretisation {
    fn default() -> Self {
        Self {
            samples_per_interval: 10,
            collision_samples_per_interval: 30,
            grasp_samples: None,
            check_rate_hz: 1000.0,
            control_rate_hz: 100.0,
        }
    }
}

/// Half-widths of the tolerance bands replacing equality rows that the polynomial base cannot
/// meet exactly at every sample (see the crate README), and the slack the dense check allows.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Tolerances {
    /// |xdot sin(phi) - ydot cos(phi)| <= this at every sample.
    pub nonholonomic_band_mps: f64,
    /// |J(Theta) Thetadot - S_g n_g| per axis on [T1, T2].
    pub grasp_linear_band_mps: f64,
    /// |angular part of J(Theta) Thetadot| per axis on [T1, T2].
    pub grasp_angular_band_radps: f64,
    /// Dense check: a group passes when its worst violation is at most this multiple of its
    /// band or, for plain bounds, this fraction of the bound's scale (see `check`).
    pub check_slack: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            nonholonomic_band_mps: 0.02,
            grasp_linear_band_mps: 0.01,
            grasp_angular_band_radps: 0.02,
            check_slack: 1.5,
        }
    }
}

#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SolverBackend {
    Ipopt,
    Slsqp,
    /// The dense interior-point method of `nlp::dense_ipm`.
    DenseIpm,
}

impl SolverBackend {
    /// The names the CLI and the scenario files use.
    pub const NAMES: [&'static str; 3] = ["ipopt", "slsqp", "dense_ipm"];

    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "ipopt" => Some(Self::Ipopt),
            "slsqp" => Some(Self::Slsqp),
            "dense_ipm" => Some(Self::DenseIpm),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct SolverSpec {
    /// The backend of every stage's first solve. Absent: the parametrisation's default,
    /// [`Scenario::solver_backend`].
    pub backend: Option<SolverBackend>,
    /// Retry a failed stage with the other backend (counted in the per-stage records).
    pub fallback: bool,
    /// The budget of every solve (Ipopt iterations; SLSQP gets 3x this many evaluations):
    /// what makes a plan independent of machine load.
    pub max_iterations: usize,
    /// Constraint violation accepted as feasible (in each row's own units).
    pub constraint_tolerance: f64,
    /// A safety net only (Ipopt CPU time, SLSQP wall time), far above what the iteration
    /// budget takes: a solve stopped by it depends on the machine's load, and its record says
    /// `time_limit`.
    pub max_time_per_stage_s: f64,
    /// Ipopt (or dense-method) iterations in which no feasible iterate lowers T, after which a
    /// solve ends as stalled at its best feasible iterate and the fallback polishes that with
    /// SLSQP (0: off, run to `max_iterations`). Ipopt with L-BFGS often wanders near the
    /// optimum until its limit (crate README, "Planning time").
    pub stall_iterations: usize,
    /// Ipopt (or dense-method) iterations in which a solve outside the polish threshold
    /// (violation 1e-3) does not halve its violation, counted from its first iterate or from
    /// the one where it last left the threshold, after which it ends as `no_feasible_progress`
    /// and the fallback goes on as after the iteration limit: SLSQP polishes the best
    /// feasible iterate if the solve met one, else starts from the stage's seed (0: off). Ipopt sometimes runs T to its bound
    /// and then spends its budget with the violation at 1-10. 150: of the solves of the twelve
    /// shipped runs that reached the feasible region, all but one spent at most 105 iterations
    /// without halving their violation before they did (crate README, "Planning time",
    /// session 22).
    pub infeasible_stall_iterations: usize,
    /// Stages (1-5) whose first solve is SLSQP's whatever `backend` says (`backend` is then the
    /// fallback). Absent: the parametrisation's default, [`Scenario::slsqp_first_stages`].
    pub slsqp_first_stages: Option<Vec<usize>>,
    /// How Ipopt solves its augmented system with the L-BFGS Hessian (Ipopt's
    /// `limited_memory_aug_solver`). Absent: the parametrisation's default,
    /// [`Scenario::ipopt_limited_memory_aug_solver`].
    pub ipopt_limited_memory_aug_solver: Option<LowRankSolve>,
    /// Seed for every random choice (no-sequencing seeds, seed perturbations).
    pub seed: u64,
}

impl Default for SolverSpec {
    fn default() -> Self {
        Self {
            backend: None,
            fallback: true,
            max_iterations: 1000,
            constraint_tolerance: 1e-6,
            max_time_per_stage_s: 600.0,
            stall_iterations: 50,
            infeasible_stall_iterations: 150,
            slsqp_first_stages: None,
            ipopt_limited_memory_aug_solver: None,
            seed: 0,
        }
    }
}

/// Where stage 5 carries the arm's collision rows.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ArmCollisionScope {
    /// On [0, T1], [T1, T2] and [T2, T]: the polynomial alone is collision-free.
    AllIntervals,
    /// Only on [T1, T2] and a window around it; the base's own clearance everywhere. STOMP must
    /// then make the free arm segments collision-free, and the independent check on the spliced
    /// trajectory decides; when it fails, stage 5 is solved again with `all_intervals`.
    GraspWindow,
    /// The same two stage-5 attempts in the other order: `all_intervals` first, and the grasp
    /// window only when that gives no plan (crate README, "Planning time").
    GraspWindowFallback,
    /// The grasp window first, without the rounds that move STOMP's remaining collisions
    /// into the arm rows; when STOMP leaves the window's plan colliding, `all_intervals`; when
    /// that gives no plan either, the window again with its rounds.
    GraspWindowFirst,
}

impl ArmCollisionScope {
    /// The names the CLI and the scenario files use.
    pub const NAMES: [&'static str; 4] = [
        "all_intervals",
        "grasp_window",
        "grasp_window_fallback",
        "grasp_window_first",
    ];

    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "all_intervals" => Some(Self::AllIntervals),
            "grasp_window" => Some(Self::GraspWindow),
            "grasp_window_fallback" => Some(Self::GraspWindowFallback),
            "grasp_window_first" => Some(Self::GraspWindowFirst),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct RefinementSpec {
    /// Run STOMP on the arm's motion over [0, T1] and [T2, T] after the five stages.
    pub stomp: bool,
    /// Absent: the backend's default, [`Scenario::stage5_arm_collisions`].
    pub stage5_arm_collisions: Option<ArmCollisionScope>,
    /// With `grasp_window`: the fraction of [0, T1] before T1 and of [T2, T] after T2 where the
    /// arm's collision rows still hold (the gripper is close to the part and the table there).
    pub grasp_window_fraction: f64,
    /// STOMP timesteps per second of segment (clamped to `stomp_nodes_range`).
    pub stomp_nodes_per_s: f64,
    pub stomp_nodes_range: [usize; 2],
    pub stomp_settings: crate::stomp::StompSettings,
    /// Stage 5 first looks for the collision-free point nearest stage 4's result (objective
    /// a weighted distance, not T), then minimises T from there (crate README).
    pub stage5_feasibility: bool,
    /// Largest T of that feasibility phase, as a multiple of stage 4's T.
    pub feasibility_duration_factor: f64,
    /// Hold the arm joints `depart_posture_joints` at T within `depart_posture_band_rad` of
    /// the start's arm posture, in every stage (a departure from the paper; crate README,
    /// "Stage 5 and its seed").
    pub depart_posture: bool,
    /// Arm joints (1 = shoulder pan .. 6 = wrist 3) the depart posture holds.
    pub depart_posture_joints: Vec<usize>,
    pub depart_posture_band_rad: f64,
    /// With the depart posture: those joints also at rest at T.
    pub depart_at_rest: bool,
    /// The depart posture's rows in stage 5 (and so in the independent check) too; without,
    /// they only shape stages 1-4, i.e. stage 5's seed.
    pub depart_posture_stage5: bool,
    /// The base's own clearance to the obstacles (the `base_clearance` rows stage 5 uses with
    /// the grasp window) in stages 1-4 too, so that stage 5 starts from a base path that
    /// already keeps out of the table (a departure from the paper, whose stages 1-4 carry no
    /// collision rows). Absent: on with the flat parametrisation, off with the paper's
    /// ([`Scenario::base_clearance_early`]; crate README, "Planning time", session 17).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base_clearance_early: Option<bool>,
    /// Which of the two sequences after stage 1 runs first; the other runs only when it gives
    /// no plan.
    pub first_sequence: FirstSequence,
}

/// The order of the two sequences that follow stage 1 ([`RefinementSpec::first_sequence`]).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum FirstSequence {
    /// The paper's: every stage seeded by the previous stage's result; the arm re-seeded
    /// by IK after stage 1 only when that gives no plan (and the grasp window only there).
    Paper,
    /// The arm re-seeded by IK at the grasp pose after stage 1 first, the paper's sequence
    /// when that gives no plan, each with the grasp-window fallback. With the learned models
    /// the paper's sequence gave no plan in 11 of 11 reproduction runs, and where it did plan
    /// its T was 1.26 and 1.48 x the re-seeded one's (crate README, "Planning time").
    ArmReseeded,
}

impl Default for RefinementSpec {
    fn default() -> Self {
        Self {
            stomp: true,
            stage5_arm_collisions: None,
            grasp_window_fraction: 0.1,
            stomp_nodes_per_s: 5.0,
            stomp_nodes_range: [12, 60],
            // The independent check holds self-collision pairs to the collision margin
            // (0.01 m by default), so STOMP penalises them from 0.015 m; pairs the check leaves
            // out (constant distance) cost the same in every rollout, which the probability
            // weighting cancels. From 0.02 m, pairs that sit at 1-2 cm in ordinary poses made
            // STOMP detour the arm (crate README, "STOMP on the approach and depart segments").
            stomp_settings: crate::stomp::StompSettings {
                self_clearance_margin_m: 0.015,
                ..crate::stomp::StompSettings::default()
            },
            stage5_feasibility: false,
            feasibility_duration_factor: 1.5,
            first_sequence: FirstSequence::ArmReseeded,
            // Opt-in (crate README, "The depart posture"): paper case 4 plans at T = 22.1 s
            // instead of 50.5 s with it, but wherever it gives no plan the fallback doubles the
            // planning time, and it was measured without the lead-in that is now on.
            depart_posture: false,
            depart_posture_joints: vec![2, 3, 4],
            depart_posture_band_rad: 0.5,
            depart_at_rest: false,
            depart_posture_stage5: true,
            base_clearance_early: None,
        }
    }
}

impl PartKind {
    /// Opening of the fingers once they touch the part at the grasp (conventions file).
    pub fn width_at_grasp_m(self) -> f64 {
        match self {
            PartKind::P1 => 0.040,
            PartKind::P2 => 0.050,
            PartKind::P3 => 0.008,
        }
    }

    /// Height of the part frame origin above the table top (P3 rests on a 0.10 m fixture).
    pub fn surface_above_table_m(self) -> f64 {
        match self {
            PartKind::P1 | PartKind::P2 => 0.0,
            PartKind::P3 => 0.10,
        }
    }

    /// The part's bounding box in its frame P, (centre, half extents): the simulator's
    /// collider (`sim::PartModel::builtin`; P2's 32-sided prism with faces 25 mm from its axis,
    /// P3's plate without the fixture under it). A test in the `verify` crate holds
    /// them to the simulator's.
    pub fn bounding_box_in_part_m(self) -> ([f64; 3], [f64; 3]) {
        match self {
            PartKind::P1 => ([0.0, 0.0, 0.040], [0.020, 0.020, 0.040]),
            PartKind::P2 => ([0.0, 0.0, 0.050], [0.025, 0.025, 0.050]),
            PartKind::P3 => ([0.0, 0.0, 0.004], [0.060, 0.040, 0.004]),
        }
    }

    /// The grasp strategy the built-in part is defined with.
    pub fn grasp_strategy(self) -> GraspStrategy {
        match self {
            PartKind::P1 | PartKind::P2 => GraspStrategy::Side,
            PartKind::P3 => GraspStrategy::RolledEdge,
        }
    }

    /// Pose of the gripper TCP frame G in the part frame P (conventions file).
    pub fn tcp_in_part(self) -> Isometry3<f64> {
        let (origin, x_g, y_g, z_g) = match self {
            PartKind::P1 => (
                Vector3::new(0.0, 0.0, 0.040),
                -Vector3::z(),
                Vector3::y(),
                Vector3::x(),
            ),
            PartKind::P2 => (
                Vector3::new(0.0, 0.0, 0.050),
                -Vector3::z(),
                Vector3::y(),
                Vector3::x(),
            ),
            PartKind::P3 => (
                Vector3::new(-0.045, 0.0, 0.004),
                Vector3::y(),
                Vector3::z(),
                Vector3::x(),
            ),
        };
        let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x_g, y_g, z_g]));
        Isometry3::from_parts(
            Translation3::from(origin),
            UnitQuaternion::from_rotation_matrix(&rotation),
        )
    }
}

impl Scenario {
    /// Read, parse and validate a scenario file.
    pub fn from_file(path: &Path) -> Result<Self, PlanError> {
        let text = std::fs::read_to_string(path).map_err(|e| PlanError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        let mut scenario = Self::from_toml_str(&text)?;
        let base = path.parent().unwrap_or(Path::new("."));
        for file in [&mut scenario.robot.urdf, &mut scenario.robot.collision]
            .into_iter()
            .flatten()
        {
            if file.is_relative() {
                *file = base.join(&*file);
            }
        }
        Ok(scenario)
    }

    pub fn from_toml_str(text: &str) -> Result<Self, PlanError> {
        let scenario: Scenario = toml::from_str(text).map_err(|e| PlanError::Parse {
            message: e.to_string(),
        })?;
        scenario.validate()?;
        Ok(scenario)
    }

    pub fn to_toml_string(&self) -> String {
        toml::to_string_pretty(self).expect("a scenario always serialises")
    }

    /// The backend of every stage's first solve: `solver.backend`, else the dense
    /// interior-point method with the paper's polynomials and Ipopt with the flat
    /// parametrisation. On the six paper cases the dense method planned every case at the same
    /// or a shorter T than Ipopt first (cases 4 and 5: 37.56 and 33.01 s against 37.66 and
    /// 37.17) in 0.6 x the planner time (median 6.5 s against 10.8); on the flat cases it lost
    /// cases 3 and 5 and took longer (crate README, "Planning time", session 24).
    pub fn solver_backend(&self) -> SolverBackend {
        match (self.solver.backend, self.parametrisation.kind) {
            (Some(backend), _) => backend,
            (None, ParametrisationKind::Paper) => SolverBackend::DenseIpm,
            (None, ParametrisationKind::Flat) => SolverBackend::Ipopt,
        }
    }

    /// Where stage 5 carries the arm's collision rows: `refinement.stage5_arm_collisions`,
    /// else the grasp window first with the dense method and all intervals first with Ipopt
    /// or SLSQP. With the dense method the window gave the plan on all six paper cases (five
    /// of them the plan all intervals first gave, after an all-intervals attempt that failed
    /// in 0.6-1.0 s; case 2 after all intervals), the median planning time 2.7 instead of
    /// 3.3 CPU-s; with Ipopt on the flat cases all intervals planned every case and the
    /// window first took longer (median 13.5 against 11.0 CPU-s), and with Ipopt on the
    /// paper's polynomials the window first rarely gave the plan and a failed attempt cost
    /// 10-60 CPU-s (crate README, "Planning time": "Stage-5 attempt order", 2026-12-16, and
    /// session 25).
    pub fn stage5_arm_collisions(&self) -> ArmCollisionScope {
        match (self.refinement.stage5_arm_collisions, self.solver_backend()) {
            (Some(scope), _) => scope,
            (None, SolverBackend::DenseIpm) => ArmCollisionScope::GraspWindowFirst,
            (None, _) => ArmCollisionScope::GraspWindowFallback,
        }
    }

    /// The stages whose first solve is SLSQP's: `solver.slsqp_first_stages`, else stage 4 with
    /// the flat parametrisation and none with the paper's. Flat stage 4 adds one row to stage
    /// 3's converged point, which an active-set method keeps, where Ipopt's barrier first moves
    /// the iterate off its active bounds: on all six cases it stalled (50-399 iterations) and
    /// SLSQP needed 3-201 more to come back, against 3-30 from stage 3's point; with the
    /// paper's polynomials Ipopt converged there on four of six cases and SLSQP first ended
    /// paper case 4 at a longer T (crate README, "Planning time").
    pub fn slsqp_first_stages(&self) -> &[usize] {
        match (&self.solver.slsqp_first_stages, self.parametrisation.kind) {
            (Some(stages), _) => stages,
            (None, ParametrisationKind::Flat) => &[4],
            (None, ParametrisationKind::Paper) => &[],
        }
    }

    /// How Ipopt solves its L-BFGS augmented system: `solver.ipopt_limited_memory_aug_solver`,
    /// else the extended system with the flat parametrisation and Sherman-Morrison with the
    /// paper's. On the six flat cases the extended system took about a third less time per
    /// Ipopt iteration (no low-rank back-solves), and the planner 1.62 x less time over the six
    /// with every plan within 0.03 s of its T and verified; on the paper's polynomials it lengthened
    /// T on cases 1 and 2 and left case 3 without a plan (crate README, "Planning time",
    /// session 21).
    pub fn ipopt_limited_memory_aug_solver(&self) -> LowRankSolve {
        match (
            self.solver.ipopt_limited_memory_aug_solver,
            self.parametrisation.kind,
        ) {
            (Some(solve), _) => solve,
            (None, ParametrisationKind::Flat) => LowRankSolve::Extended,
            (None, ParametrisationKind::Paper) => LowRankSolve::ShermanMorrison,
        }
    }

    /// World pose of the part frame P.
    pub fn part_pose_world(&self) -> Isometry3<f64> {
        let p = &self.part;
        Isometry3::from_parts(
            Translation3::new(
                p.xy_m[0],
                p.xy_m[1],
                p.table_top_m + p.kind.surface_above_table_m(),
            ),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), p.yaw_rad),
        )
    }

    /// The part's bounding box at its nominal pose: what the gripper keeps out of before the
    /// lead-in ([`crate::part_clearance`]) and STOMP's approach segment keeps the robot's
    /// spheres off ([`crate::free_segments`]).
    pub fn part_obstacle(&self) -> robot::BoxObstacle {
        let (centre, half_extents_m) = self.part.kind.bounding_box_in_part_m();
        let centre = self.part_pose_world() * nalgebra::Point3::from(centre);
        robot::BoxObstacle {
            name: "part".to_string(),
            center_m: centre.coords.into(),
            yaw_rad: self.part.yaw_rad,
            half_extents_m,
        }
    }

    /// World pose the TCP must have at T2.
    pub fn grasp_pose_world(&self) -> Isometry3<f64> {
        self.part_pose_world() * self.part.kind.tcp_in_part()
    }

    /// Approach vector n_g in the world (= in B).
    pub fn approach_vector(&self) -> Vector3<f64> {
        Vector3::new(self.part.yaw_rad.cos(), self.part.yaw_rad.sin(), 0.0)
    }

    /// How far the fingers close from fully open to the part's width at the grasp, 0.085 - w
    /// (m): S_c = that / (T2 - T1).
    pub fn closing_distance_m(&self) -> f64 {
        GRIPPER_FULL_OPENING_M - self.part.kind.width_at_grasp_m()
    }

    /// The admissible grasp duration T2 - T1 = (0.085 - w) / S_c over the S_c range.
    pub fn grasp_duration_range_s(&self) -> [f64; 2] {
        let closing = self.closing_distance_m();
        [
            closing / self.limits.sc_range_mps[1],
            closing / self.limits.sc_range_mps[0],
        ]
    }

    /// t_hold in seconds (0: no hold rows); see [`Limits::hold_s`].
    pub fn hold_s(&self) -> f64 {
        self.limits
            .hold_s
            .unwrap_or(match self.parametrisation.kind {
                ParametrisationKind::Flat => DEFAULT_HOLD_S,
                ParametrisationKind::Paper => 0.0,
            })
    }

    /// Whether stages 1-4 carry the base's clearance rows; see
    /// [`RefinementSpec::base_clearance_early`].
    pub fn base_clearance_early(&self) -> bool {
        self.refinement
            .base_clearance_early
            .unwrap_or(self.parametrisation.kind == ParametrisationKind::Flat)
    }

    /// The lead-in before T1: max(t_lead, d_lead / S_g); see [`Limits::lead_s`].
    pub fn lead_window(&self) -> LeadWindow {
        LeadWindow {
            min_s: self.limits.lead_s.unwrap_or(DEFAULT_LEAD_S),
            distance_m: self.limits.lead_m.unwrap_or(DEFAULT_LEAD_M),
        }
    }

    /// The acceleration limits the scenario asks for.
    pub fn acceleration_bounds(&self) -> crate::groups::AccelerationBounds {
        crate::groups::AccelerationBounds {
            base_linear_mps2: self.limits.base_acceleration_mps2,
            heading_radps2: self.limits.yaw_acceleration_radps2,
            joint_radps2: self.limits.joint_acceleration_radps2,
        }
    }

    /// Every field checked; the first problem found is reported with its name, value and range.
    /// The parametrisation the planner uses, with the start pose the flat base is built on.
    pub fn parametrisation(&self) -> crate::parametrisation::Parametrisation {
        use crate::parametrisation::{FlatSpline, PaperPolynomials, Parametrisation};
        match self.parametrisation.kind {
            ParametrisationKind::Paper => Parametrisation::Paper(
                self.parametrisation
                    .degrees
                    .map(|degrees| PaperPolynomials { degrees })
                    .unwrap_or_default(),
            ),
            ParametrisationKind::Flat => Parametrisation::Flat(FlatSpline {
                control_points: self.parametrisation.control_points,
                start_xy_m: self.start.base_xy_m,
                start_yaw_rad: self.start.base_yaw_rad,
            }),
        }
    }

    pub fn validate(&self) -> Result<(), PlanError> {
        if self.version != SCENARIO_VERSION {
            return Err(invalid(
                "version",
                self.version,
                format!("exactly {SCENARIO_VERSION}"),
            ));
        }
        finite_all("start.base_xy_m", &self.start.base_xy_m)?;
        finite("start.base_yaw_rad", self.start.base_yaw_rad)?;
        finite_all("start.arm_rad", &self.start.arm_rad)?;
        finite_all("goal.base_xy_m", &self.goal.base_xy_m)?;
        finite("goal.base_yaw_rad", self.goal.base_yaw_rad)?;
        positive("goal.position_tolerance_m", self.goal.position_tolerance_m)?;
        in_range(
            "goal.yaw_tolerance_rad",
            self.goal.yaw_tolerance_rad,
            1e-6,
            std::f64::consts::PI,
        )?;
        finite_all("part.xy_m", &self.part.xy_m)?;
        finite("part.yaw_rad", self.part.yaw_rad)?;
        in_range("part.table_top_m", self.part.table_top_m, 0.0, 2.0)?;
        if self.grasp.strategy != self.part.kind.grasp_strategy() {
            return Err(invalid(
                "grasp.strategy",
                format!("{:?}", self.grasp.strategy),
                format!(
                    "{:?} (the strategy part {:?} defines)",
                    self.part.kind.grasp_strategy(),
                    self.part.kind
                ),
            ));
        }
        in_range(
            "uncertainty.sigma_r_m",
            self.uncertainty.sigma_r_m,
            0.0,
            0.1,
        )?;
        in_range(
            "uncertainty.sigma_phi_rad",
            self.uncertainty.sigma_phi_rad,
            0.0,
            1.0,
        )?;
        in_range("uncertainty.gamma", self.uncertainty.gamma, 0.0, 1.0)?;
        let l = &self.limits;
        in_range("limits.base_speed_mps", l.base_speed_mps, 1e-3, 10.0)?;
        in_range("limits.joint_rate_radps", l.joint_rate_radps, 1e-3, 20.0)?;
        ordered_range("limits.sg_range_mps", l.sg_range_mps, 1e-4, 5.0)?;
        ordered_range("limits.sc_range_mps", l.sc_range_mps, 1e-4, 1.0)?;
        in_range("limits.collision_margin_m", l.collision_margin_m, 0.0, 0.5)?;
        in_range("limits.max_duration_s", l.max_duration_s, 0.1, 3600.0)?;
        let optional = [
            (
                "limits.base_acceleration_mps2",
                l.base_acceleration_mps2,
                0.01,
                50.0,
            ),
            (
                "limits.yaw_acceleration_radps2",
                l.yaw_acceleration_radps2,
                0.01,
                100.0,
            ),
            (
                "limits.joint_acceleration_radps2",
                l.joint_acceleration_radps2,
                0.01,
                100.0,
            ),
            ("limits.hold_s", l.hold_s, 0.0, 5.0),
            ("limits.lead_s", l.lead_s, 0.0, 5.0),
            ("limits.lead_m", l.lead_m, 0.0, 0.5),
        ];
        for (field, value, lo, hi) in optional {
            if let Some(v) = value {
                in_range(field, v, lo, hi)?;
            }
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            finite_all(&format!("obstacles[{i}].center_m"), &o.center_m)?;
            finite(&format!("obstacles[{i}].yaw_rad"), o.yaw_rad)?;
            for (k, h) in o.half_extents_m.iter().enumerate() {
                in_range(
                    &format!("obstacles[{i}].half_extents_m[{k}]"),
                    *h,
                    1e-4,
                    100.0,
                )?;
            }
        }
        let d = &self.discretisation;
        if !(3..=100).contains(&d.samples_per_interval) {
            return Err(invalid(
                "discretisation.samples_per_interval",
                d.samples_per_interval,
                "3..=100",
            ));
        }
        if !(3..=200).contains(&d.collision_samples_per_interval) {
            return Err(invalid(
                "discretisation.collision_samples_per_interval",
                d.collision_samples_per_interval,
                "3..=200",
            ));
        }
        if let Some(n) = d.grasp_samples.filter(|n| !(3..=100).contains(n)) {
            return Err(invalid("discretisation.grasp_samples", n, "3..=100"));
        }
        in_range(
            "discretisation.check_rate_hz",
            d.check_rate_hz,
            1000.0,
            100_000.0,
        )?;
        in_range(
            "discretisation.control_rate_hz",
            d.control_rate_hz,
            1.0,
            10_000.0,
        )?;
        let r = &self.refinement;
        in_range(
            "refinement.grasp_window_fraction",
            r.grasp_window_fraction,
            0.0,
            1.0,
        )?;
        in_range(
            "refinement.feasibility_duration_factor",
            r.feasibility_duration_factor,
            1.0,
            100.0,
        )?;
        in_range(
            "refinement.stomp_nodes_per_s",
            r.stomp_nodes_per_s,
            0.1,
            1000.0,
        )?;
        let [lo, hi] = r.stomp_nodes_range;
        if !(5 <= lo && lo <= hi && hi <= 2000) {
            return Err(invalid(
                "refinement.stomp_nodes_range",
                format!("[{lo}, {hi}]"),
                "[lo, hi] with 5 <= lo <= hi <= 2000",
            ));
        }
        in_range(
            "refinement.depart_posture_band_rad",
            r.depart_posture_band_rad,
            0.0,
            std::f64::consts::PI,
        )?;
        let joints = &r.depart_posture_joints;
        let distinct = joints
            .iter()
            .enumerate()
            .all(|(i, j)| !joints[..i].contains(j));
        if (r.depart_posture && joints.is_empty())
            || !distinct
            || joints.iter().any(|j| !(1..=6).contains(j))
        {
            return Err(invalid(
                "refinement.depart_posture_joints",
                format!("{joints:?}"),
                "distinct arm joint numbers 1..=6 (1 = shoulder pan, 6 = wrist 3), at least one with depart_posture on",
            ));
        }
        r.stomp_settings.validate().map_err(|e| match e {
            crate::stomp::StompError::BadSetting {
                field,
                value,
                allowed,
            } => invalid(
                &format!("refinement.stomp_settings.{field}"),
                value,
                allowed,
            ),
            other => invalid("refinement.stomp_settings", other, "valid STOMP settings"),
        })?;
        let t = &self.tolerances;
        in_range(
            "tolerances.nonholonomic_band_mps",
            t.nonholonomic_band_mps,
            1e-6,
            1.0,
        )?;
        in_range(
            "tolerances.grasp_linear_band_mps",
            t.grasp_linear_band_mps,
            1e-6,
            1.0,
        )?;
        in_range(
            "tolerances.grasp_angular_band_radps",
            t.grasp_angular_band_radps,
            1e-6,
            1.0,
        )?;
        in_range("tolerances.check_slack", t.check_slack, 1.0, 100.0)?;
        let s = &self.solver;
        if !(1..=100_000).contains(&s.max_iterations) {
            return Err(invalid(
                "solver.max_iterations",
                s.max_iterations,
                "1..=100000",
            ));
        }
        in_range(
            "solver.constraint_tolerance",
            s.constraint_tolerance,
            1e-12,
            1e-2,
        )?;
        in_range(
            "solver.max_time_per_stage_s",
            s.max_time_per_stage_s,
            0.01,
            3600.0,
        )?;
        if s.stall_iterations > 100_000 {
            return Err(invalid(
                "solver.stall_iterations",
                s.stall_iterations,
                "0..=100000 (0: off)",
            ));
        }
        if s.infeasible_stall_iterations > 100_000 {
            return Err(invalid(
                "solver.infeasible_stall_iterations",
                s.infeasible_stall_iterations,
                "0..=100000 (0: off)",
            ));
        }
        if let Some(&k) = self
            .slsqp_first_stages()
            .iter()
            .find(|k| !(1..=5).contains(*k))
        {
            return Err(invalid(
                "solver.slsqp_first_stages",
                k,
                "stage numbers 1..=5",
            ));
        }
        let layouts = self
            .parametrisation
            .degrees
            .iter()
            .map(|d| ("parametrisation.degrees".to_string(), d))
            .chain(
                self.parametrisation
                    .fallback_degrees
                    .iter()
                    .enumerate()
                    .map(|(i, d)| (format!("parametrisation.fallback_degrees[{i}]"), d)),
            );
        for (field, degrees) in layouts {
            use crate::parametrisation::{DEGREES, MAX_DEGREE};
            if self.parametrisation.kind != ParametrisationKind::Paper {
                return Err(invalid(
                    &field,
                    format!("{degrees:?}"),
                    "absent with parametrisation.kind = \"flat\" (the degrees are the paper polynomials')",
                ));
            }
            for (dof, (&d, &lo)) in degrees.iter().zip(DEGREES.iter()).enumerate() {
                if !(lo..=MAX_DEGREE).contains(&d) {
                    return Err(invalid(
                        &format!("{field}[{dof}]"),
                        d,
                        format!("{lo}..={MAX_DEGREE} (the shipped degree of this DOF up to {MAX_DEGREE})"),
                    ));
                }
            }
        }
        if self.parametrisation.kind == ParametrisationKind::Flat {
            let [lo, hi] = crate::flat::CONTROL_POINTS_RANGE;
            let n = self.parametrisation.control_points;
            if !(lo..=hi).contains(&n) {
                return Err(invalid(
                    "parametrisation.control_points",
                    n,
                    format!("{lo}..={hi} (B-spline control points per DOF)"),
                ));
            }
            if self.goal.at_rest {
                return Err(invalid(
                    "goal.at_rest",
                    true,
                    "false with parametrisation.kind = \"flat\" (the heading at a stop is not defined by the base velocity)",
                ));
            }
        }
        Ok(())
    }
}

fn invalid(field: &str, value: impl std::fmt::Display, allowed: impl Into<String>) -> PlanError {
    PlanError::InvalidField {
        field: field.to_string(),
        value: value.to_string(),
        allowed: allowed.into(),
    }
}

fn finite(field: &str, v: f64) -> Result<(), PlanError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(field, v, "a finite number"))
    }
}

fn finite_all(field: &str, v: &[f64]) -> Result<(), PlanError> {
    for (i, x) in v.iter().enumerate() {
        finite(&format!("{field}[{i}]"), *x)?;
    }
    Ok(())
}

fn positive(field: &str, v: f64) -> Result<(), PlanError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, v, "> 0"))
    }
}

fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), PlanError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(invalid(field, v, format!("[{lo}, {hi}]")))
    }
}

fn ordered_range(field: &str, v: [f64; 2], lo: f64, hi: f64) -> Result<(), PlanError> {
    in_range(&format!("{field}[0]"), v[0], lo, hi)?;
    in_range(&format!("{field}[1]"), v[1], lo, hi)?;
    if v[0] < v[1] {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("{v:?}"),
            "[low, high] with low < high",
        ))
    }
}
