//! Physics verification of a planned pick-up (SPEC section 6): the planned gripper motion
//! relative to the part, computed by forward kinematics from the plan's joint samples, is
//! replayed in the grasp simulator against part offsets drawn from the plan's sigma; the
//! measured success rate, with its Wilson 95% interval, stands beside the planner's rho.
//!
//! This crate is where the planner's output and the simulator meet: `plan` never imports
//! `sim`, and the check is independent of the learned model that gave rho.
//!
//! ```no_run
//! use verify::{load_trajectory_file, verify_file, VerifySettings};
//! let path = std::path::Path::new("traj.json");
//! let file = load_trajectory_file(path)?;
//! let report = verify_file(&file, path, &VerifySettings::default(), &|| {})?;
//! println!("{} of {} (rho {})", report.successes, report.rollouts, report.rho);
//! # Ok::<(), verify::VerifyError>(())
//! ```

mod error;
mod input;
mod offsets;
mod replay;
mod report;

use std::path::Path;
use std::time::Instant;

use plan::output::TrajectoryFile;
use plan::probability::HoldSpeed;
use plan::scenario::PartKind;
use rayon::prelude::*;
use robot::RobotModel;
use serde::{Deserialize, Serialize};
use sim::{BuiltinPart, GraspSimulator, GraspStrategy, PartOffset, SimParams, MAX_OFFSET_M};

pub use error::VerifyError;
pub use input::{load_trajectory_file, PlannedGrasp};
pub use offsets::draw_offsets;
pub use replay::{build_replay, joint_positions_at, HoldMotion, Replay, ReplaySettings};
pub use report::{
    kind_name, outcome_counts, success_interval, VerificationReport, OUTSIDE_SIM_RANGE,
    REPORT_VERSION,
};

use error::invalid;

/// Everything a verification depends on besides the plan.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VerifySettings {
    /// Physics rollouts, one offset each. Default 1000.
    pub rollouts: usize,
    /// Seed of the offset draws. Default 1.
    pub seed: u64,
    pub replay: ReplaySettings,
    /// Simulator settings and labelling thresholds (the defaults are those the models are
    /// learned with).
    pub sim: SimParams,
}

impl Default for VerifySettings {
    fn default() -> Self {
        Self {
            rollouts: 1000,
            seed: 1,
            replay: ReplaySettings::default(),
            sim: SimParams::default(),
        }
    }
}

/// The simulator's built-in part for a scenario's part.
pub fn builtin_part(kind: PartKind) -> BuiltinPart {
    match kind {
        PartKind::P1 => BuiltinPart::P1,
        PartKind::P2 => BuiltinPart::P2,
        PartKind::P3 => BuiltinPart::P3,
    }
}

/// The planner's hold speed for a grasp strategy: the hold rows then move the gripper along n_g
/// after T2 as the simulator's palm moves (test `the_planners_hold_follows_the_simulated_palm`).
pub fn hold_speed(strategy: &GraspStrategy) -> HoldSpeed {
    match strategy.hold_advance_m {
        Some(advance_m) => HoldSpeed::StopWithin { advance_m },
        None => HoldSpeed::KeepSg,
    }
}

/// The robot model a scenario names (the built-in mobile UR5 when it names none).
pub fn robot_for(grasp: &PlannedGrasp) -> Result<RobotModel, VerifyError> {
    match &grasp.scenario.robot.urdf {
        None => Ok(RobotModel::builtin()),
        Some(path) => RobotModel::from_urdf_file(path)
            .map_err(|e| VerifyError::Robot(format!("{}: {e}", path.display()))),
    }
}

/// Verifies the plan in a trajectory file (`path` names it in errors). `progress` is called
/// once per finished rollout, from any thread.
pub fn verify_file(
    file: &TrajectoryFile,
    path: &Path,
    settings: &VerifySettings,
    progress: &(dyn Fn() + Sync),
) -> Result<VerificationReport, VerifyError> {
    let grasp = PlannedGrasp::from_file(file, path)?;
    let robot = robot_for(&grasp)?;
    verify_grasp(&grasp, &robot, settings, progress)
}

/// Replays `grasp` against `settings.rollouts` offsets drawn from its sigma, in parallel.
/// Deterministic: the offsets come from the seed and every rollout is independent.
pub fn verify_grasp(
    grasp: &PlannedGrasp,
    robot: &RobotModel,
    settings: &VerifySettings,
    progress: &(dyn Fn() + Sync),
) -> Result<VerificationReport, VerifyError> {
    let started = Instant::now();
    if settings.rollouts == 0 || settings.rollouts > 10_000_000 {
        return Err(invalid("rollouts", settings.rollouts, "1 to 10 000 000"));
    }
    grasp.validate()?;
    let simulator = GraspSimulator::builtin(builtin_part(grasp.scenario.part.kind), settings.sim)?;
    let replay = build_replay(grasp, robot, &settings.replay, &settings.sim)?;
    let u = &grasp.scenario.uncertainty;
    let offsets = draw_offsets(
        u.sigma_r_m,
        u.sigma_phi_rad,
        settings.rollouts,
        settings.seed,
    );
    let kinds = offsets
        .par_iter()
        .map(|offset| {
            let kind = rollout_kind(&simulator, &replay, *offset);
            progress();
            kind
        })
        .collect::<Result<Vec<_>, VerifyError>>()?;
    let outcomes = outcome_counts(&kinds);
    let successes = outcomes["success"];
    let (success_rate, ci_low, ci_high) = success_interval(successes, settings.rollouts);
    let gamma = u.gamma;
    Ok(VerificationReport {
        version: REPORT_VERSION,
        scenario: grasp.name.clone(),
        part: format!("{:?}", grasp.scenario.part.kind),
        rollouts: settings.rollouts,
        successes,
        success_rate,
        ci_low,
        ci_high,
        rho: grasp.rho,
        gamma,
        rho_consistent: grasp.rho <= ci_high,
        gamma_met: success_rate >= gamma,
        gamma_within_interval: gamma <= ci_high,
        outcomes,
        sigma_r_m: u.sigma_r_m,
        sigma_phi_rad: u.sigma_phi_rad,
        seed: settings.seed,
        hold: settings.replay.hold,
        t1_s: grasp.t1_s,
        t2_s: grasp.t2_s,
        sg_mps: grasp.sg_mps,
        sc_mps: grasp.sc_mps,
        replayed_tcp_speed_at_t2_mps: replay.tcp_speed_at_t2_mps,
        replay_from_s: replay.from_s,
        replay_to_s: replay.to_s,
        elapsed_s: started.elapsed().as_secs_f64(),
    })
}

fn rollout_kind(
    simulator: &GraspSimulator,
    replay: &Replay,
    offset: PartOffset,
) -> Result<Result<sim::OutcomeKind, &'static str>, VerifyError> {
    if offset.dx_m.abs() > MAX_OFFSET_M || offset.dy_m.abs() > MAX_OFFSET_M {
        return Ok(Err(OUTSIDE_SIM_RANGE));
    }
    let outcome = simulator.rollout_motion(&replay.motion, &replay.closing, offset)?;
    Ok(Ok(outcome.outcome))
}
