//! `movegrasp bench plan`: planning time of the sequential method per case, on one core.
//!
//! Each repetition plans the case from scratch (first seed, five stages, the retries the
//! planner's policy runs, the independent 1 kHz check), inside a one-thread rayon pool, and the
//! median wall time over the repetitions is the figure. The per-stage times, iterations and
//! attempts are those of the last repetition (the planner is deterministic: every repetition
//! runs the same iterations).

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use plan::kinematics::Kinematics;
use plan::planner::StageRecord;
use plan::probability::{LogisticStandIn, SuccessProbability};
use plan::scenario::{ArmCollisionScope, ParametrisationKind, SolverBackend};
use plan::{PlanningProblem, Scenario};
use serde::Serialize;

use crate::bench_stomp::thread_cpu_time_s;
use crate::planner_args::degree_layout;
use crate::success_model::{surface_cache_file, LearnedSurface};

#[derive(clap::Args)]
pub struct PlanBenchArgs {
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Paper cases to plan (assets/scenarios/case<N>.toml), comma separated.
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,4,5,6")]
    cases: Vec<u32>,
    /// Repetitions per case; the median planning time is reported.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=50))]
    repeats: u32,
    /// Folder of the case files.
    #[arg(long, default_value = "assets/scenarios")]
    scenarios: PathBuf,
    /// Primary backend (default: the scenario's).
    #[arg(long, value_parser = SolverBackend::NAMES)]
    backend: Option<String>,
    /// Trajectory parametrisation (default: the scenario's).
    #[arg(long, value_parser = ["paper", "flat"])]
    parametrisation: Option<String>,
    /// Scope of the arm's collision rows in stage 5 (default: the scenario's
    /// refinement.stage5_arm_collisions).
    #[arg(long, value_parser = ArmCollisionScope::NAMES)]
    stage5_arm_collisions: Option<String>,
    /// Polynomial degrees of the paper's parametrisation, nine comma-separated as for `plan
    /// --degrees` (default: the scenario's; validated with it).
    #[arg(long, value_delimiter = ',')]
    degrees: Option<Vec<usize>>,
    /// Folder of learned models named by part (`P1.json`, `P2.json`, `P3.json`, from
    /// `movegrasp learn`); each case plans with its part's (default: the analytic stand-in).
    #[arg(long)]
    models: Option<PathBuf>,
    /// Directory that keeps the rho_sigma surfaces fitted from `--models` (as `plan
    /// --surface-cache`).
    #[arg(long, requires = "models")]
    surface_cache: Option<PathBuf>,
    /// Also plan every case with this primary backend, right after the case's own runs in
    /// the same process, and report the ratio of the planning CPU times.
    #[arg(long, value_parser = SolverBackend::NAMES)]
    baseline_backend: Option<String>,
}

#[derive(Serialize)]
struct StageFigures {
    stage: usize,
    name: String,
    converged: bool,
    solve_time_s: f64,
    /// Summed over the stage's attempts (Ipopt iterations, SLSQP evaluations).
    iterations: usize,
    attempts: Vec<String>,
    refined_samples: usize,
}

#[derive(Serialize)]
struct CaseFigures {
    case: u32,
    planned: bool,
    method: String,
    #[serde(rename = "T_s")]
    duration_s: Option<f64>,
    check_passed: bool,
    /// Median wall time of `solve_sequential` over the repetitions (seed, stages, retries, check).
    planning_time_s: f64,
    planning_time_runs_s: Vec<f64>,
    /// Median CPU time of the planning thread over the repetitions (the figure of the one-core
    /// target; wall time depends on the machine's load).
    planning_cpu_s: f64,
    planning_cpu_runs_s: Vec<f64>,
    /// Sum of the stage records' solve times (both sequences when the retry ran, and the
    /// grasp-window stage 5 that fell back).
    stages_time_s: f64,
    /// STOMP's wall time in the runs the outcome records: the final plan's and the last round
    /// of the grasp-window attempt that fell back (earlier rounds' runs count as other time).
    stomp_time_s: f64,
    /// Planning time outside the recorded NLP solves and STOMP runs: first seed, collision
    /// sample refinement scans, the independent checks, the first sequence's grasp-window
    /// attempt when the arm re-seeded retry ran.
    other_time_s: f64,
    iterations: usize,
    stages: Vec<StageFigures>,
    /// Stages of the first sequence when the arm re-seeded retry ran.
    retried_stages: Vec<StageFigures>,
    /// The grasp-window stage 5 that was tried and did not give the plan.
    grasp_window_stage: Option<StageFigures>,
    /// Which stage 5 gave the result (`all_intervals` or `grasp_window`).
    stage5_arm_collisions: ArmCollisionScope,
    /// The all-intervals stage 5 tried first when the grasp window then gave the plan.
    all_intervals_stage: Option<StageFigures>,
    /// The same case with `--baseline-backend`.
    baseline: Option<Box<CaseFigures>>,
    /// The baseline's median planning CPU time over this one's.
    baseline_cpu_ratio: Option<f64>,
}

#[derive(Serialize)]
struct PlanBenchReport {
    threads: usize,
    repeats: u32,
    cases: Vec<CaseFigures>,
    /// Median over the cases of their median planning time.
    median_planning_time_s: f64,
    /// Median over the cases of their median planning CPU time.
    median_planning_cpu_s: f64,
    /// The same medians with `--baseline-backend`.
    baseline_median_planning_cpu_s: Option<f64>,
}

fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn stage_figures(records: &[StageRecord]) -> Vec<StageFigures> {
    records
        .iter()
        .map(|r| StageFigures {
            stage: r.stage,
            name: r.name.clone(),
            converged: r.converged,
            solve_time_s: r.solve_time_s,
            iterations: r.attempts.iter().map(|a| a.iterations).sum(),
            attempts: r
                .attempts
                .iter()
                .map(|a| format!("{}:{:?}:{}", a.backend, a.status, a.iterations))
                .collect(),
            refined_samples: r.refined_samples,
        })
        .collect()
}

/// The case with `backend` (else `--backend`, else the scenario's), and with
/// `--baseline-backend` after it when that is given.
fn bench_case_with_baseline(args: &PlanBenchArgs, case: u32) -> Result<CaseFigures> {
    let mut figures = bench_case(args, case, args.backend.as_deref())?;
    if let Some(baseline) = &args.baseline_backend {
        let base = bench_case(args, case, Some(baseline))?;
        figures.baseline_cpu_ratio = Some(base.planning_cpu_s / figures.planning_cpu_s);
        figures.baseline = Some(Box::new(base));
    }
    Ok(figures)
}

fn bench_case(args: &PlanBenchArgs, case: u32, backend: Option<&str>) -> Result<CaseFigures> {
    let path = args.scenarios.join(format!("case{case}.toml"));
    let mut scenario =
        Scenario::from_file(&path).with_context(|| format!("loading {}", path.display()))?;
    if let Some(b) = backend {
        scenario.solver.backend = SolverBackend::from_name(b);
    }
    if let Some(p) = &args.parametrisation {
        scenario.parametrisation.kind = if p == "flat" {
            ParametrisationKind::Flat
        } else {
            ParametrisationKind::Paper
        };
    }
    if let Some(scope) = &args.stage5_arm_collisions {
        scenario.refinement.stage5_arm_collisions = ArmCollisionScope::from_name(scope);
    }
    if let Some(d) = &args.degrees {
        scenario.parametrisation.degrees = Some(degree_layout("--degrees", d)?);
    }
    let kinematics = Kinematics::for_scenario(&scenario.robot)
        .context("loading the robot (scenario field robot)")?;
    let u = &scenario.uncertainty;
    let probability: Arc<dyn SuccessProbability> = match &args.models {
        None => Arc::new(LogisticStandIn::for_uncertainty(u)),
        Some(dir) => {
            let model = dir.join(format!("{:?}.json", scenario.part.kind));
            let cache = match &args.surface_cache {
                Some(cache) => Some(surface_cache_file(
                    cache,
                    &model,
                    u.sigma_r_m,
                    u.sigma_phi_rad,
                )?),
                None => None,
            };
            Arc::new(
                LearnedSurface::load_cached(
                    &model,
                    scenario.part.kind,
                    u.sigma_r_m,
                    u.sigma_phi_rad,
                    cache.as_deref(),
                )
                .with_context(|| format!("case {case}: model {}", model.display()))?,
            )
        }
    };
    let problem = PlanningProblem::new(scenario, kinematics, probability)
        .with_context(|| format!("case {case}: building the planning problem"))?;
    let mut runs = Vec::new();
    let mut cpu_runs = Vec::new();
    let mut last = None;
    for _ in 0..args.repeats {
        let t = Instant::now();
        let cpu = thread_cpu_time_s();
        let outcome = problem
            .solve_sequential()
            .with_context(|| format!("case {case}: planning"))?;
        cpu_runs.push(thread_cpu_time_s() - cpu);
        runs.push(t.elapsed().as_secs_f64());
        last = Some(outcome);
    }
    let outcome = last.context("no repetition")?;
    let window = outcome.grasp_window.as_ref();
    let records = || {
        outcome
            .stages
            .iter()
            .chain(&outcome.retried_stages)
            .chain(window.map(|w| &w.stage))
            .chain(&outcome.all_intervals_stage)
    };
    let stages_time_s: f64 = records().map(|s| s.solve_time_s).sum();
    let iterations = records()
        .flat_map(|s| &s.attempts)
        .map(|a| a.iterations)
        .sum();
    let stomp_time_s: f64 = outcome
        .stomp
        .iter()
        .chain(window.and_then(|w| w.stomp.as_ref()))
        .map(|r| r.time_s)
        .sum();
    let planning_time_s = median(&runs);
    Ok(CaseFigures {
        case,
        planned: outcome.succeeded,
        method: outcome.method.clone(),
        duration_s: outcome.metrics.as_ref().map(|m| m.duration_s),
        check_passed: outcome.check.as_ref().is_some_and(|c| c.passed),
        planning_time_s,
        planning_time_runs_s: runs,
        planning_cpu_s: median(&cpu_runs),
        planning_cpu_runs_s: cpu_runs,
        stages_time_s,
        stomp_time_s,
        other_time_s: planning_time_s - stages_time_s - stomp_time_s,
        iterations,
        stages: stage_figures(&outcome.stages),
        retried_stages: stage_figures(&outcome.retried_stages),
        grasp_window_stage: window
            .and_then(|w| stage_figures(std::slice::from_ref(&w.stage)).pop()),
        stage5_arm_collisions: outcome.stage5_arm_collisions,
        all_intervals_stage: stage_figures(outcome.all_intervals_stage.as_slice()).pop(),
        baseline: None,
        baseline_cpu_ratio: None,
    })
}

pub fn run(args: PlanBenchArgs) -> Result<()> {
    if args.cases.is_empty() {
        bail!("--cases is empty: allowed a comma-separated list of 1..=6");
    }
    if let Some(bad) = args.cases.iter().find(|c| !(1..=6).contains(*c)) {
        bail!("--cases contains {bad}: allowed 1..=6 (the paper's cases)");
    }
    // One core: the planner's own parallelism (if any) runs on this single-thread pool.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .context("building the one-thread pool")?;
    let cases = pool.install(|| {
        args.cases
            .iter()
            .map(|&c| bench_case_with_baseline(&args, c))
            .collect::<Result<Vec<_>>>()
    })?;
    let report = PlanBenchReport {
        threads: 1,
        repeats: args.repeats,
        median_planning_time_s: median(
            &cases.iter().map(|c| c.planning_time_s).collect::<Vec<_>>(),
        ),
        median_planning_cpu_s: median(&cases.iter().map(|c| c.planning_cpu_s).collect::<Vec<_>>()),
        baseline_median_planning_cpu_s: args.baseline_backend.as_ref().map(|_| {
            median(
                &cases
                    .iter()
                    .filter_map(|c| c.baseline.as_ref().map(|b| b.planning_cpu_s))
                    .collect::<Vec<_>>(),
            )
        }),
        cases,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "sequential planning on {} thread, median of {} repetitions",
        report.threads, report.repeats
    );
    println!(
        "{:>4} {:>7} {:>9} {:>6} {:>10} {:>8} {:>8} {:>8} {:>8} {:>6}  stage times (s)",
        "case",
        "planned",
        "T (s)",
        "check",
        "time (s)",
        "CPU (s)",
        "NLP (s)",
        "STOMP",
        "other",
        "iters"
    );
    for c in &report.cases {
        let stages: Vec<String> = c
            .retried_stages
            .iter()
            .chain(&c.stages)
            .map(|s| format!("{:.2}", s.solve_time_s))
            .collect();
        println!(
            "{:>4} {:>7} {:>9} {:>6} {:>10.3} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>6}  {}{}",
            c.case,
            c.planned,
            c.duration_s.map_or("-".into(), |t| format!("{t:.2}")),
            c.check_passed,
            c.planning_time_s,
            c.planning_cpu_s,
            c.stages_time_s,
            c.stomp_time_s,
            c.other_time_s,
            c.iterations,
            if c.retried_stages.is_empty() {
                ""
            } else {
                "(retry) "
            },
            stages.join(" ")
        );
    }
    println!(
        "median planning time over the cases: {:.3} s wall, {:.3} s CPU",
        report.median_planning_time_s, report.median_planning_cpu_s
    );
    if let Some(base) = report.baseline_median_planning_cpu_s {
        for c in &report.cases {
            if let (Some(b), Some(ratio)) = (&c.baseline, c.baseline_cpu_ratio) {
                println!(
                    "case {}: baseline T {} s, {:.3} s CPU ({ratio:.2} x)",
                    c.case,
                    b.duration_s.map_or("-".into(), |t| format!("{t:.2}")),
                    b.planning_cpu_s
                );
            }
        }
        println!("baseline median planning CPU time: {base:.3} s");
    }
    Ok(())
}
