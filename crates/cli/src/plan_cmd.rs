//! `movegrasp plan`: time-optimal pick-up trajectory for a scenario file.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use plan::kinematics::Kinematics;
use plan::output::{
    write_atomically, PlanSummary, SampledTrajectory, TrajectoryFile, TRAJECTORY_FILE_VERSION,
};
use plan::{PlanError, PlanningProblem};

use crate::pipeline::{best_run, embedded_scenario, solve_sequential};
use crate::planner_args::ScenarioArgs;

#[derive(clap::Args)]
pub struct PlanArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Run the no-sequencing baseline (all constraint groups at once from random seeds).
    #[arg(long)]
    no_sequencing: bool,
    /// Random seeds for --no-sequencing.
    #[arg(long, default_value_t = 20)]
    seeds: usize,
    /// Trajectory output (JSON); a CSV with the same stem is written beside it.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(args: PlanArgs) -> Result<()> {
    let scenario = args.scenario.load()?;
    if args.no_sequencing && args.seeds == 0 {
        bail!("--seeds = 0 is out of range: allowed >= 1");
    }
    let kinematics = Kinematics::for_scenario(&scenario.robot)
        .context("loading the robot (scenario field robot)")?;
    let probability = args.scenario.probability(&scenario)?;
    let model_name = probability.describe();
    let name = scenario.name.clone();
    let width = scenario.part.kind.width_at_grasp_m();
    let control_rate = scenario.discretisation.control_rate_hz;
    if args.no_sequencing && !scenario.parametrisation.fallback_degrees.is_empty() {
        bail!(
            "parametrisation.fallback_degrees (--fallback-degrees) applies to the sequential method; \
             --no-sequencing plans with parametrisation.degrees only"
        );
    }
    let planned_scenario = scenario.clone();
    let planned = if args.no_sequencing {
        PlanningProblem::new(scenario, kinematics, probability).map(|p| (p, None, None))
    } else {
        solve_sequential(scenario, &kinematics, &probability)
            .map(|run| (run.problem, Some(run.outcome), run.degree_attempts))
    };
    let (problem, sequential, attempts) = match planned {
        Ok(p) => p,
        Err(e @ PlanError::Infeasible(_)) => return report_infeasible(&name, &e, args.json),
        Err(e) => return Err(e).context("planning"),
    };
    let embedded_scenario = embedded_scenario(planned_scenario, &problem);

    let bound = plan::lower_bound::for_problem(&problem);
    let (outcome, baseline) = match sequential {
        Some(o) => (o, None),
        None => {
            let runs = problem.solve_no_sequencing(args.seeds);
            (best_run(&runs)?, Some(baseline_stats(&runs)))
        }
    };

    let summary = PlanSummary::from_outcome(&name, &outcome, &model_name);
    if let (Some(out), Some(poly), Some(final_trajectory)) =
        (&args.out, &outcome.trajectory, &outcome.final_trajectory)
    {
        if outcome.succeeded {
            // The samples come from the trajectory the independent check passed.
            let sampled = SampledTrajectory::sample(final_trajectory, control_rate, width);
            let spliced = (final_trajectory.approach.is_some()
                || final_trajectory.depart.is_some())
            .then(|| final_trajectory.clone());
            let file = TrajectoryFile {
                version: TRAJECTORY_FILE_VERSION,
                summary: summary.clone(),
                scenario: embedded_scenario,
                polynomial: poly.clone(),
                spliced,
                trajectory: sampled.clone(),
            };
            write_atomically(out, serde_json::to_string_pretty(&file)?.as_bytes())?;
            write_atomically(&out.with_extension("csv"), sampled.to_csv().as_bytes())?;
        }
    }
    if args.json {
        let mut v = serde_json::to_value(&summary)?;
        v["lower_bound"] = serde_json::to_value(bound)?;
        if let Some(b) = baseline {
            v["no_sequencing"] = b;
        }
        if let Some(a) = &attempts {
            v["degree_attempts"] = serde_json::to_value(a)?;
            v["degree_attempts_solve_time_s"] =
                serde_json::to_value(a.iter().map(|a| a.solve_time_s).sum::<f64>())?;
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print_human(&summary);
        println!(
            "  lower bound on T: {:.3} s (shortest base route through the grasping area, {:.3} m, within the speed and acceleration limits)",
            bound.duration_s, bound.length_m
        );
        if let Some(b) = baseline {
            println!("no-sequencing baseline: {}", serde_json::to_string(&b)?);
        }
        for a in attempts.iter().flatten() {
            println!(
                "  degrees {:?}: {} (T {}, {:.1} s of planning)",
                a.degrees,
                if a.succeeded { "planned" } else { "no plan" },
                a.duration_s
                    .map_or("-".to_string(), |t| format!("{t:.3} s")),
                a.solve_time_s
            );
        }
    }
    if !outcome.succeeded {
        bail!("no plan: {}", crate::pipeline::failure_reason(&summary));
    }
    Ok(())
}

fn report_infeasible(name: &str, e: &PlanError, json: bool) -> Result<()> {
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({"scenario": name, "status": "infeasible", "reason": e.to_string()})
            )?
        );
    }
    bail!("{e}")
}

/// Success rate and distributions of the baseline runs.
fn baseline_stats(runs: &[plan::PlanOutcome]) -> serde_json::Value {
    let ok: Vec<&plan::PlanOutcome> = runs.iter().filter(|r| r.succeeded).collect();
    let pick = |f: &dyn Fn(&plan::output::PlanMetrics) -> f64| -> Vec<f64> {
        let mut v: Vec<f64> = ok
            .iter()
            .filter_map(|r| r.metrics.as_ref().map(f))
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let worst: Vec<f64> = runs
        .iter()
        .map(|r| {
            r.check
                .as_ref()
                .map(|c| c.groups.iter().map(|g| g.max_violation).fold(0.0, f64::max))
                .unwrap_or(f64::INFINITY)
        })
        .collect();
    let times: Vec<f64> = runs.iter().map(|r| r.solve_time_s).collect();
    serde_json::json!({
        "seeds": runs.len(),
        "succeeded": ok.len(),
        "success_rate": ok.len() as f64 / runs.len().max(1) as f64,
        "T_s": pick(&|m| m.duration_s),
        "pose_error_mm": pick(&|m| m.pose_error_mm),
        "nonholonomic_violation_m": pick(&|m| m.nonholonomic_violation_m),
        "worst_check_violation_per_run": worst,
        "solve_time_s_per_run": times,
    })
}

pub fn print_human(s: &PlanSummary) {
    let parametrisation = match &s.parametrisation {
        plan::parametrisation::Parametrisation::Paper(p) => {
            if p.degrees == plan::parametrisation::DEGREES {
                "paper".to_string()
            } else {
                format!("paper, degrees {:?}", p.degrees)
            }
        }
        plan::parametrisation::Parametrisation::Flat(f) => {
            format!("flat, {} control points per DOF", f.control_points)
        }
    };
    println!(
        "scenario {} ({}, parametrisation {}): {}",
        s.scenario, s.method, parametrisation, s.status
    );
    for st in &s.stages {
        let last = st.attempts.last();
        println!(
            "  stage {} {:<14} {:<10} {} attempt(s), last {} {:?}, {:.3} s",
            st.stage,
            st.name,
            if st.converged { "converged" } else { "FAILED" },
            st.attempts.len(),
            last.map(|a| a.backend.as_str()).unwrap_or("-"),
            last.map(|a| a.status.clone()),
            st.solve_time_s
        );
        for run in &st.seed_collisions {
            println!(
                "    seed collides ({}, {:?}) {:.2}-{:.2} s: worst {:.4} m at {:.2} s ({})",
                run.kind,
                run.interval,
                run.start_s,
                run.end_s,
                run.worst_distance_m,
                run.worst_s,
                run.pair
            );
        }
    }
    if let Some(m) = &s.metrics {
        println!(
            "  T = {:.3} s, T1 = {:.3} s, T2 = {:.3} s, S_g = {:.3} m/s, S_c = {:.3} m/s, rho = {:.4}",
            m.duration_s, m.t1_s, m.t2_s, m.sg_mps, m.sc_mps, m.rho
        );
        println!(
            "  avg base speed {:.3} m/s, pose error {:.2e} mm / {:.2e} rad, non-holonomic slip {:.3e} m (max {:.3e} m/s)",
            m.avg_base_speed_mps, m.pose_error_mm, m.orientation_error_rad, m.nonholonomic_violation_m, m.nonholonomic_max_mps
        );
        println!(
            "  lead-in {:.3} s before T1: straight approach along n_g {:.1} mm up to T2",
            m.lead_in_s,
            m.straight_approach_m * 1e3
        );
    }
    if let Some(run) = &s.stomp {
        println!(
            "  STOMP ({}, {:.3} s){}",
            if run.accepted { "kept" } else { "not kept" },
            run.time_s,
            run.note
                .as_deref()
                .map(|n| format!(": {n}"))
                .unwrap_or_default()
        );
        for seg in &run.segments {
            let r = &seg.report;
            println!(
                "    {:?} [{:.2}, {:.2}] s: cost {:.4} -> {:.4}, path {:.3} -> {:.3} rad, peak rate {:.3} -> {:.3} rad/s, clearance {:.4} -> {:.4} m, {} iterations, {:.3} s",
                seg.segment, seg.start_s, seg.end_s, r.cost_before, r.cost_after,
                r.path_length_before_rad, r.path_length_after_rad, r.peak_rate_before_rad_s,
                r.peak_rate_after_rad_s, r.clearance_before_m, r.clearance_after_m, r.iterations, seg.time_s
            );
        }
    }
    println!(
        "  independent check: {}",
        if s.check_passed { "passed" } else { "FAILED" }
    );
    for (g, v) in &s.max_violation {
        println!("    {g:<16} worst violation {v:.3e}");
    }
    println!("  probability model: {}", s.probability_model);
    println!("  solve time {:.3} s", s.solve_time_s);
}
