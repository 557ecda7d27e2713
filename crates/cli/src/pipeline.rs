//! Plan one scenario the way `movegrasp plan` does and keep what demo and reproduce need: the
//! summary, the trajectory file of a successful plan, or the reason it failed. A failure is a
//! value here, not an error, so that a report can show it as a failed row.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use plan::degree_fallback::{plan_with_fallback_degrees, DegreeAttempt};
use plan::kinematics::Kinematics;
use plan::output::{
    write_atomically, PlanSummary, SampledTrajectory, TrajectoryFile, TRAJECTORY_FILE_VERSION,
};
use plan::planner::StageRecord;
use plan::probability::SuccessProbability;
use plan::{PlanError, PlanOutcome, PlanningProblem, Scenario};

/// How one planning run ended.
pub enum Planned {
    /// Every stage converged and the independent check passed.
    Plan(Box<TrajectoryFile>),
    /// Refused, or a stage or the check failed: the summary when there is one, and why.
    Failed {
        summary: Option<Box<PlanSummary>>,
        reason: String,
    },
}

/// Which method to run.
#[derive(Clone, Copy, Debug)]
pub enum Method {
    Sequential,
    /// The no-sequencing baseline with this many random seeds; the fastest successful run is
    /// kept.
    NoSequencing(usize),
}

/// How many of the no-sequencing baseline's seeds gave a plan.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub struct SeedTally {
    pub seeds: usize,
    pub succeeded: usize,
}

/// One planning run of a scenario, as `plan_scenario` ends it.
pub struct ScenarioRun {
    pub planned: Planned,
    /// How many of the no-sequencing baseline's seeds planned (None for the sequential method).
    pub seeds: Option<SeedTally>,
    /// Each degree layout's attempt, when the scenario lists fallback layouts.
    pub degree_attempts: Option<Vec<DegreeAttempt>>,
}

/// Plans `scenario` with `probability`; `bar` (a spinner, or hidden) is cleared at the end.
/// The sequential method runs the scenario's fallback degree layouts as `movegrasp plan` does;
/// the no-sequencing baseline plans one layout and refuses a scenario with fallback layouts.
pub fn plan_scenario(
    scenario: Scenario,
    probability: Arc<dyn SuccessProbability>,
    method: Method,
    bar: &ProgressBar,
) -> Result<ScenarioRun> {
    if let Method::NoSequencing(_) = method {
        crate::planner_args::refuse_fallback_degrees(&scenario, "the no-sequencing baseline")?;
    }
    let kinematics = Kinematics::for_scenario(&scenario.robot)
        .context("loading the robot (scenario field robot)")?;
    let model_name = probability.describe();
    let name = scenario.name.clone();
    let width = scenario.part.kind.width_at_grasp_m();
    let control_rate = scenario.discretisation.control_rate_hz;
    let planned_scenario = scenario.clone();
    let (problem, outcome, seeds, degree_attempts) = match method {
        Method::Sequential => match solve_sequential(scenario, &kinematics, &probability) {
            Ok(run) => (run.problem, run.outcome, None, run.degree_attempts),
            Err(e) => return refused(e, bar),
        },
        Method::NoSequencing(seeds) => {
            let problem = match PlanningProblem::new(scenario, kinematics, probability) {
                Ok(p) => p,
                Err(e) => return refused(e, bar),
            };
            let runs = problem.solve_no_sequencing(seeds);
            let tally = SeedTally {
                seeds: runs.len(),
                succeeded: runs.iter().filter(|r| r.succeeded).count(),
            };
            (problem, best_run(&runs)?, Some(tally), None)
        }
    };
    bar.finish_and_clear();
    let summary = PlanSummary::from_outcome(&name, &outcome, &model_name);
    let planned = match (
        &outcome.trajectory,
        &outcome.final_trajectory,
        outcome.succeeded,
    ) {
        // As `movegrasp plan` writes it: the samples come from the trajectory the independent
        // check passed (STOMP-spliced when STOMP's result was kept).
        (Some(poly), Some(final_trajectory), true) => Planned::Plan(Box::new(TrajectoryFile {
            version: TRAJECTORY_FILE_VERSION,
            summary,
            scenario: embedded_scenario(planned_scenario, &problem),
            polynomial: poly.clone(),
            spliced: (final_trajectory.approach.is_some() || final_trajectory.depart.is_some())
                .then(|| final_trajectory.clone()),
            trajectory: SampledTrajectory::sample(final_trajectory, control_rate, width),
        })),
        _ => {
            let reason = failure_reason(&summary);
            Planned::Failed {
                summary: Some(Box::new(summary)),
                reason,
            }
        }
    };
    Ok(ScenarioRun {
        planned,
        seeds,
        degree_attempts,
    })
}

/// An infeasible scenario is a failed run (a row of a report); any other error is bad input
/// and ends the command.
fn refused(e: PlanError, bar: &ProgressBar) -> Result<ScenarioRun> {
    bar.finish_and_clear();
    match e {
        PlanError::Infeasible(_) => Ok(ScenarioRun {
            planned: Planned::Failed {
                summary: None,
                reason: format!("infeasible: {e}"),
            },
            seeds: None,
            degree_attempts: None,
        }),
        e => Err(e).context("planning"),
    }
}

/// The sequential method's result on a scenario.
pub struct SequentialRun {
    /// The problem of the layout that gave `outcome`.
    pub problem: PlanningProblem,
    pub outcome: PlanOutcome,
    /// Each degree layout's attempt, when the scenario lists fallback layouts.
    pub degree_attempts: Option<Vec<DegreeAttempt>>,
}

/// The sequential method on `scenario`, through its fallback degree layouts when it lists any
/// ([`plan::degree_fallback`]): `movegrasp plan` and the pipeline's commands plan alike.
pub fn solve_sequential(
    scenario: Scenario,
    kinematics: &Kinematics,
    probability: &Arc<dyn SuccessProbability>,
) -> Result<SequentialRun, PlanError> {
    let build = |s| PlanningProblem::new(s, kinematics.clone(), probability.clone());
    if scenario.parametrisation.fallback_degrees.is_empty() {
        let problem = build(scenario)?;
        let outcome = problem.solve_sequential()?;
        return Ok(SequentialRun {
            problem,
            outcome,
            degree_attempts: None,
        });
    }
    let ((problem, outcome), attempts) = plan_with_fallback_degrees(
        &scenario,
        |one| {
            let problem = build(one)?;
            let outcome = problem.solve_sequential()?;
            Ok((problem, outcome))
        },
        |degrees, (_, outcome)| DegreeAttempt::of(degrees, outcome),
    )?;
    Ok(SequentialRun {
        problem,
        outcome,
        degree_attempts: Some(attempts),
    })
}

/// `scenario` as a trajectory file embeds it once `problem` planned it: with fallback layouts,
/// the layout that gave the result as its degrees and no fallback list, so that planning from
/// the file again gives that plan directly.
pub fn embedded_scenario(mut scenario: Scenario, problem: &PlanningProblem) -> Scenario {
    if !scenario.parametrisation.fallback_degrees.is_empty() {
        scenario.parametrisation.degrees = problem.scenario.parametrisation.degrees;
        scenario.parametrisation.fallback_degrees.clear();
    }
    scenario
}

/// The fastest successful run of the no-sequencing baseline, else the first (`plan
/// --no-sequencing` and the pipeline keep the same one).
pub fn best_run(runs: &[PlanOutcome]) -> Result<PlanOutcome> {
    let duration = |r: &PlanOutcome| r.metrics.as_ref().map_or(f64::MAX, |m| m.duration_s);
    let best = runs
        .iter()
        .filter(|r| r.succeeded)
        .min_by(|a, b| duration(a).total_cmp(&duration(b)))
        .or(runs.first())
        .cloned();
    best.context("the no-sequencing baseline ran no seeds")
}

/// Why a plan failed, in a few words: the first stage that did not converge, or the groups the
/// independent check failed; and when sequences failed before the last one
/// (`retried_stages`), how each of them ended, in order.
pub fn failure_reason(summary: &PlanSummary) -> String {
    let last = sequence_failure(&summary.stages, &summary.failed_groups);
    let earlier: Vec<String> = sequences(&summary.retried_stages)
        .into_iter()
        .map(|stages| sequence_failure(stages, &[]))
        .collect();
    if earlier.is_empty() {
        last
    } else {
        format!("{last} (before it: {})", earlier.join("; "))
    }
}

/// How one sequence ended. `failed_groups` is known for the last sequence only (the summary's
/// check is the last one's).
fn sequence_failure(stages: &[StageRecord], failed_groups: &[String]) -> String {
    if let Some(stage) = stages.iter().find(|s| !s.converged) {
        let status = stage
            .attempts
            .last()
            .map_or("no attempt".to_string(), |a| format!("{:?}", a.status));
        return format!("stage {} ({}) failed: {status}", stage.stage, stage.name);
    }
    if !failed_groups.is_empty() {
        return format!("independent check failed for {}", failed_groups.join(", "));
    }
    if stages.is_empty() {
        "no plan".to_string()
    } else {
        "every stage converged, the independent check failed".to_string()
    }
}

/// The records of consecutive sequences, split where the stage number stops rising (each
/// sequence starts again at stage 1).
fn sequences(stages: &[StageRecord]) -> Vec<&[StageRecord]> {
    let mut out = Vec::new();
    let mut start = 0;
    for k in 1..=stages.len() {
        if k == stages.len() || stages[k].stage <= stages[k - 1].stage {
            out.push(&stages[start..k]);
            start = k;
        }
    }
    out
}

/// Writes the trajectory file and its CSV (same stem) atomically.
pub fn write_trajectory(path: &Path, file: &TrajectoryFile) -> Result<()> {
    write_atomically(path, serde_json::to_string_pretty(file)?.as_bytes())
        .with_context(|| format!("writing {}", path.display()))?;
    let csv = path.with_extension("csv");
    write_atomically(&csv, file.trajectory.to_csv().as_bytes())
        .with_context(|| format!("writing {}", csv.display()))
}

pub fn spinner(label: &str) -> ProgressBar {
    let bar = ProgressBar::new_spinner();
    bar.set_style(ProgressStyle::with_template("{spinner} {elapsed} {msg}").expect("template"));
    bar.set_message(label.to_string());
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    bar
}

/// FNV-1a hash of a run's inputs, as 16 hex digits: results are reused when it matches.
pub fn content_hash(bytes: impl AsRef<[u8]>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes.as_ref() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// Content hash of the running `movegrasp` binary, computed once. Plan results are reused only
/// by the binary that made them: a rebuilt planner must not inherit an older planner's runs.
pub fn binary_fingerprint() -> &'static str {
    static FINGERPRINT: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    FINGERPRINT.get_or_init(|| {
        std::env::current_exe()
            .and_then(std::fs::read)
            .map(content_hash)
            // Unreadable (unusual): nothing is reused, as if every run were new.
            .unwrap_or_else(|e| {
                format!("unreadable binary: {e}, {:?}", std::time::SystemTime::now())
            })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stage record as a summary file holds it: `stage`, whether it converged and the status
    /// of its last attempt.
    fn record(stage: usize, converged: bool, status: &str) -> StageRecord {
        serde_json::from_value(serde_json::json!({
            "stage": stage,
            "name": format!("S{stage}"),
            "groups": [],
            "converged": converged,
            "attempts": [{"backend": "ipopt", "status": status, "iterations": 500,
                          "solve_time_s": 1.0, "T_s": 10.0, "max_violation": 0.1}],
            "group_violations": [],
            "solve_time_s": 1.0,
        }))
        .unwrap()
    }

    #[test]
    fn the_reason_names_every_failed_sequence_in_order() {
        let converged = |n| (1..=n).map(|k| record(k, true, "converged"));
        // First sequence: stage 5 at Ipopt's limit; second: all five converged (its check
        // failed); last: stage 3 at its limit.
        let mut retried: Vec<_> = converged(4).collect();
        retried.push(record(5, false, "iteration_limit"));
        retried.extend(converged(5));
        let mut last: Vec<_> = converged(2).collect();
        last.push(record(3, false, "iteration_limit"));
        assert_eq!(sequences(&retried).len(), 2);
        assert_eq!(
            sequence_failure(&last, &[]),
            "stage 3 (S3) failed: IterationLimit"
        );
        let earlier: Vec<_> = sequences(&retried)
            .into_iter()
            .map(|s| sequence_failure(s, &[]))
            .collect();
        assert_eq!(
            earlier,
            [
                "stage 5 (S5) failed: IterationLimit",
                "every stage converged, the independent check failed"
            ]
        );
        let checked: Vec<_> = converged(5).collect();
        assert_eq!(
            sequence_failure(&checked, &["collision".to_string()]),
            "independent check failed for collision"
        );
        assert!(sequences(&[]).is_empty());
    }
}
