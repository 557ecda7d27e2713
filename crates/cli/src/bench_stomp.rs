//! `movegrasp bench stomp`: STOMP on the approach [0, T1] and depart [T2, T] segments of the
//! six cases, timed on one core (STOMP itself is single-threaded), with the cost and
//! joint-space path-length reductions it achieves.
//!
//! The segments come from the polynomial STOMP would refine: by default each case's stage-4
//! result (the five-stage sequence without the collision stage, so the free segments still hold
//! whatever the polynomial does there, collisions included), or the `polynomial` of trajectory
//! files written by `movegrasp plan --out` (`--plan`), the stage-5 result of an emitted plan.
//! Producing the stage-4 results is not timed.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use plan::free_segments::{refine_free_segments, SegmentRecord};
use plan::kinematics::Kinematics;
use plan::output::TrajectoryFile;
use plan::parametrisation::PolynomialTrajectory;
use plan::probability::LogisticStandIn;
use plan::{PlanningProblem, Scenario, Stage};
use serde::Serialize;

use crate::bench_cmd::median;

/// The one-core target for both segments of a case (issue #6).
const TARGET_TIME_S: f64 = 0.3;

#[derive(clap::Args)]
pub struct StompBenchArgs {
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Timed runs per case (the median is reported; the result itself is deterministic).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    repeats: u32,
    /// Cases to run from `--scenarios` (caseN.toml), comma separated.
    #[arg(long, value_delimiter = ',', default_values_t = [1u32, 2, 3, 4, 5, 6])]
    cases: Vec<u32>,
    /// Directory of the case files.
    #[arg(long, default_value = "assets/scenarios")]
    scenarios: PathBuf,
    /// Trajectory files of `movegrasp plan --out` to take the segments from instead of the
    /// stage-4 results (their embedded scenario and polynomial).
    #[arg(long, num_args = 1..)]
    plan: Vec<PathBuf>,
    /// JSON file of the cases' stage-4 polynomials: read when it holds a case, written (with
    /// the cases computed) when it does not, so repeated STOMP runs skip stages 1-4. The
    /// scenario and its STOMP settings are always read from `--scenarios`; delete the file
    /// when the scenarios or the stages change.
    #[arg(long)]
    stage4_cache: Option<PathBuf>,
}

/// The `--stage4-cache` file: stage-4 polynomials by case number.
#[derive(Serialize, serde::Deserialize, Default)]
struct Stage4Cache {
    polynomials: std::collections::BTreeMap<u32, PolynomialTrajectory>,
}

impl Stage4Cache {
    fn read(path: &std::path::Path) -> Result<Self> {
        if !path.exists() {
            return Ok(Self::default());
        }
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading --stage4-cache {}", path.display()))?;
        serde_json::from_str(&text).with_context(|| {
            format!(
                "--stage4-cache {} is not a stage-4 cache of bench stomp (delete it)",
                path.display()
            )
        })
    }
}

#[derive(Serialize)]
struct CaseReport {
    case: String,
    /// `stage4` or the trajectory file's path.
    source: String,
    duration_s: f64,
    t1_s: f64,
    t2_s: f64,
    segments: Vec<SegmentRecord>,
    /// Median wall time of STOMP on both segments (s), one thread.
    time_s: f64,
    time_s_runs: Vec<f64>,
    /// Median CPU time of that thread (s): the on-core cost, less sensitive than the wall time
    /// to the other jobs of a shared machine.
    cpu_time_s: f64,
    cpu_time_s_runs: Vec<f64>,
    /// 1 - (cost after / cost before), both segments summed.
    cost_reduction: f64,
    /// 1 - (joint-space path length after / before), both segments summed.
    path_length_reduction: f64,
}

#[derive(Serialize)]
struct StompBenchReport {
    repeats: u32,
    target_time_s: f64,
    /// Largest per-case median wall time (s).
    max_time_s: f64,
    /// Largest per-case median CPU time (s).
    max_cpu_time_s: f64,
    /// Mean over the cases of the per-case reductions.
    mean_cost_reduction: f64,
    mean_path_length_reduction: f64,
    /// /proc/loadavg when the benchmark finished (the machine is shared).
    load_average: String,
    cases: Vec<CaseReport>,
}

/// The scenario and the polynomial whose free segments STOMP refines.
struct Source {
    case: String,
    source: String,
    scenario: Scenario,
    polynomial: PolynomialTrajectory,
}

fn problem_for(scenario: Scenario) -> Result<PlanningProblem> {
    let kinematics = Kinematics::for_scenario(&scenario.robot)
        .context("loading the robot (scenario field robot)")?;
    let probability = Arc::new(LogisticStandIn::for_uncertainty(&scenario.uncertainty));
    PlanningProblem::new(scenario, kinematics, probability).context("building the planning problem")
}

/// Stage 4 of the sequence (plain, then with the arm re-seeded after stage 1, as the planner's
/// retry does).
fn stage4_source(n: u32, dir: &std::path::Path, cache: &Stage4Cache) -> Result<Source> {
    let path = dir.join(format!("case{n}.toml"));
    let scenario = Scenario::from_file(&path)
        .with_context(|| format!("loading scenario {}", path.display()))?;
    if let Some(polynomial) = cache.polynomials.get(&n) {
        return Ok(Source {
            case: scenario.name.clone(),
            source: "stage4 (cached)".into(),
            scenario,
            polynomial: polynomial.clone(),
        });
    }
    let problem = problem_for(scenario.clone())?;
    for reseed in [false, true] {
        let outcome = problem.solve_sequential_until_with(Stage::Uncertainty, reseed)?;
        let converged = outcome.stages.len() == 4 && outcome.stages.iter().all(|s| s.converged);
        if let (true, Some(polynomial)) = (converged, outcome.trajectory) {
            return Ok(Source {
                case: scenario.name.clone(),
                source: "stage4".into(),
                scenario,
                polynomial,
            });
        }
    }
    bail!("case {n}: stages 1-4 did not converge in either sequence, nothing to refine")
}

fn file_source(path: &PathBuf) -> Result<Source> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let file: TrajectoryFile = serde_json::from_str(&text).with_context(|| {
        format!(
            "{} is not a trajectory file of movegrasp plan",
            path.display()
        )
    })?;
    Ok(Source {
        case: file.scenario.name.clone(),
        source: path.display().to_string(),
        scenario: file.scenario,
        polynomial: file.polynomial,
    })
}

/// CPU time consumed by the calling thread (s).
pub(crate) fn thread_cpu_time_s() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer; the thread CPU clock
    // exists on Linux.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    if rc != 0 {
        return f64::NAN;
    }
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

fn reduction(
    records: &[SegmentRecord],
    before: fn(&SegmentRecord) -> f64,
    after: fn(&SegmentRecord) -> f64,
) -> f64 {
    let b: f64 = records.iter().map(before).sum();
    let a: f64 = records.iter().map(after).sum();
    if b > 0.0 {
        1.0 - a / b
    } else {
        0.0
    }
}

pub fn run(args: StompBenchArgs) -> Result<()> {
    let sources: Vec<Source> = if args.plan.is_empty() {
        if let Some(bad) = args.cases.iter().find(|n| !(1..=6).contains(*n)) {
            bail!("--cases: case {bad} is out of range (allowed 1 to 6)");
        }
        let mut cache = match &args.stage4_cache {
            Some(path) => Stage4Cache::read(path)?,
            None => Stage4Cache::default(),
        };
        let bar = indicatif::ProgressBar::new_spinner();
        let mut out = Vec::new();
        let mut computed = false;
        for &n in &args.cases {
            bar.set_message(format!("stages 1-4 of case {n} (not timed)"));
            bar.enable_steady_tick(std::time::Duration::from_millis(200));
            let source = stage4_source(n, &args.scenarios, &cache)?;
            if let std::collections::btree_map::Entry::Vacant(e) = cache.polynomials.entry(n) {
                e.insert(source.polynomial.clone());
                computed = true;
            }
            out.push(source);
        }
        bar.finish_and_clear();
        if let (Some(path), true) = (&args.stage4_cache, computed) {
            plan::output::write_atomically(path, serde_json::to_string(&cache)?.as_bytes())
                .with_context(|| format!("writing --stage4-cache {}", path.display()))?;
        }
        out
    } else {
        args.plan.iter().map(file_source).collect::<Result<_>>()?
    };
    let mut cases = Vec::new();
    for src in sources {
        let problem = problem_for(src.scenario.clone())?;
        let stomp = problem.stomp_problem();
        let mut times = Vec::new();
        let mut cpu_times = Vec::new();
        let mut records = Vec::new();
        for _ in 0..args.repeats {
            let (started, cpu_started) = (Instant::now(), thread_cpu_time_s());
            let (_, r) = refine_free_segments(
                &src.polynomial,
                &stomp,
                &src.scenario.part_obstacle(),
                &src.scenario.refinement,
                src.scenario
                    .lead_window()
                    .length_s(src.polynomial.timing.sg_mps)
                    .0,
                problem.depart_after_t2_s(&src.polynomial.timing),
                None,
            )
            .with_context(|| format!("STOMP on {}", src.case))?;
            times.push(started.elapsed().as_secs_f64());
            cpu_times.push(thread_cpu_time_s() - cpu_started);
            records = r;
        }
        let timing = src.polynomial.timing;
        cases.push(CaseReport {
            case: src.case,
            source: src.source,
            duration_s: timing.duration_s,
            t1_s: timing.t1_s,
            t2_s: timing.t2_s,
            cost_reduction: reduction(&records, |r| r.report.cost_before, |r| r.report.cost_after),
            path_length_reduction: reduction(
                &records,
                |r| r.report.path_length_before_rad,
                |r| r.report.path_length_after_rad,
            ),
            segments: records,
            time_s: median(&times),
            time_s_runs: times,
            cpu_time_s: median(&cpu_times),
            cpu_time_s_runs: cpu_times,
        });
    }
    let count = cases.len().max(1) as f64;
    let report = StompBenchReport {
        repeats: args.repeats,
        target_time_s: TARGET_TIME_S,
        max_time_s: cases.iter().map(|c| c.time_s).fold(0.0, f64::max),
        max_cpu_time_s: cases.iter().map(|c| c.cpu_time_s).fold(0.0, f64::max),
        mean_cost_reduction: cases.iter().map(|c| c.cost_reduction).sum::<f64>() / count,
        mean_path_length_reduction: cases.iter().map(|c| c.path_length_reduction).sum::<f64>()
            / count,
        load_average: std::fs::read_to_string("/proc/loadavg")
            .map(|s| s.trim().to_string())
            .unwrap_or_default(),
        cases,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "STOMP, both free segments per case, one core, median of {} runs (target <= {} s)",
        report.repeats, report.target_time_s
    );
    for c in &report.cases {
        println!(
            "{} ({}, T {:.2} s): {:.3} s wall, {:.3} s CPU, cost -{:.1}%, path length -{:.1}%",
            c.case,
            c.source,
            c.duration_s,
            c.time_s,
            c.cpu_time_s,
            100.0 * c.cost_reduction,
            100.0 * c.path_length_reduction
        );
        for s in &c.segments {
            let r = &s.report;
            println!(
                "  {:?} [{:.2}, {:.2}] s, {} nodes, {} iterations: cost {:.4} -> {:.4}, path {:.3} -> {:.3} rad, \
                 peak rate {:.3} -> {:.3} rad/s, clearance {:.4} -> {:.4} m",
                s.segment, s.start_s, s.end_s, s.nodes, r.iterations, r.cost_before, r.cost_after,
                r.path_length_before_rad, r.path_length_after_rad, r.peak_rate_before_rad_s,
                r.peak_rate_after_rad_s, r.clearance_before_m, r.clearance_after_m
            );
        }
    }
    println!(
        "max {:.3} s wall, {:.3} s CPU; mean cost reduction {:.1}%, mean path-length reduction \
         {:.1}%; load {}",
        report.max_time_s,
        report.max_cpu_time_s,
        100.0 * report.mean_cost_reduction,
        100.0 * report.mean_path_length_reduction,
        report.load_average
    );
    Ok(())
}
