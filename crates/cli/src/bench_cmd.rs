//! `movegrasp bench <what>`: benchmarks that print their figures (JSON with `--json`).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use serde::Serialize;
use sim::cases::{agreement_grid, bench_mix, learning_box_grid, run_cases, RolloutCase};
use sim::SimParams;

#[derive(clap::Args)]
pub struct BenchArgs {
    #[command(subcommand)]
    what: BenchWhat,
}

#[derive(clap::Subcommand)]
enum BenchWhat {
    /// Grasp rollouts on the fixed mix of `sim::cases::bench_mix` (540 rollouts).
    Sim(SimBenchArgs),
    /// STOMP on the approach and depart segments of the six cases, on one core.
    Stomp(crate::bench_stomp::StompBenchArgs),
    /// Planning time of the sequential method per paper case, on one core.
    Plan(crate::bench_plan_cmd::PlanBenchArgs),
}

#[derive(clap::Args)]
struct SimBenchArgs {
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// How many times to time the mix (the spread is reported).
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    repeats: u32,
    /// Also run the mix without the shortcuts (approach from 1 m, no early stop) as an in-process
    /// baseline, and compare labels.
    #[arg(long)]
    baseline: bool,
    /// Also compute the labels' agreement with a 4x finer timestep on `agreement_grid` (378
    /// cells, dense at the strike boundary) and on `learning_box_grid` (1350 cells).
    #[arg(long)]
    agreement: bool,
    /// Simulation parameters (JSON object of `SimParams` fields; missing fields keep defaults),
    /// to measure other settings on the same mix and grids.
    #[arg(long)]
    params: Option<PathBuf>,
}

#[derive(Serialize)]
struct SimBenchReport {
    rollouts: usize,
    threads: usize,
    dt_s: f64,
    /// Median over repeats, all cores.
    rollouts_per_s: f64,
    rollouts_per_s_runs: Vec<f64>,
    /// Median over repeats, one core.
    ms_per_rollout: f64,
    ms_per_rollout_runs: Vec<f64>,
    success_fraction: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    baseline: Option<BaselineReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    agreement: Option<AgreementReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    agreement_box: Option<AgreementReport>,
}

#[derive(Serialize)]
struct BaselineReport {
    rollouts_per_s: f64,
    speedup: f64,
    labels_agreeing: usize,
}

#[derive(Serialize)]
struct AgreementReport {
    cells: usize,
    fine_dt_s: f64,
    agreeing: usize,
    fraction: f64,
    disagreeing: Vec<String>,
}

pub(crate) fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

pub fn run(args: BenchArgs) -> Result<()> {
    match args.what {
        BenchWhat::Sim(a) => bench_sim(a),
        BenchWhat::Stomp(a) => crate::bench_stomp::run(a),
        BenchWhat::Plan(a) => crate::bench_plan_cmd::run(a),
    }
}

/// Labels of `cells` at `params` vs a 4x finer timestep.
fn agreement(cells: &[RolloutCase], params: SimParams) -> Result<AgreementReport> {
    let fine = SimParams {
        dt_s: params.dt_s / 4.0,
        ..params
    };
    let coarse_out = run_cases(cells, params, true)?;
    let fine_out = run_cases(cells, fine, true).context("fine-timestep run")?;
    let disagreeing: Vec<String> = cells
        .iter()
        .zip(coarse_out.iter().zip(&fine_out))
        .filter(|(_, (a, b))| a.success != b.success)
        .map(|(c, (a, b))| {
            format!(
                "{} sg {} sc {} dx {:.0} mm dy {:.0} mm dphi {:.0} deg: {:?} vs {:?}",
                c.part.name(),
                c.sg_mps,
                c.sc_mps,
                c.offset.dx_m * 1e3,
                c.offset.dy_m * 1e3,
                c.offset.dphi_rad.to_degrees(),
                a.outcome,
                b.outcome
            )
        })
        .collect();
    let agreeing = cells.len() - disagreeing.len();
    Ok(AgreementReport {
        cells: cells.len(),
        fine_dt_s: fine.dt_s,
        agreeing,
        fraction: agreeing as f64 / cells.len() as f64,
        disagreeing,
    })
}

fn bench_sim(args: SimBenchArgs) -> Result<()> {
    let params = crate::simulate_cmd::read_sim_params(args.params.as_deref())?;
    let mix = bench_mix();
    let mut per_s = Vec::new();
    let mut ms = Vec::new();
    let mut labels = Vec::new();
    for _ in 0..args.repeats {
        let t = Instant::now();
        let outcomes = run_cases(&mix, params, true)?;
        per_s.push(mix.len() as f64 / t.elapsed().as_secs_f64());
        let t = Instant::now();
        let serial = run_cases(&mix, params, false)?;
        ms.push(t.elapsed().as_secs_f64() * 1e3 / mix.len() as f64);
        if serial != outcomes {
            anyhow::bail!("parallel and serial rollouts differ: determinism is broken");
        }
        labels = outcomes.iter().map(|o| o.outcome).collect();
    }
    let success_fraction = labels
        .iter()
        .filter(|k| **k == sim::OutcomeKind::Success)
        .count() as f64
        / labels.len() as f64;
    let rollouts_per_s = median(&per_s);
    let baseline = if args.baseline {
        let slow = SimParams {
            start_clearance_m: 1.0,
            early_stop: false,
            ..params
        };
        let t = Instant::now();
        let outcomes = run_cases(&mix, slow, true)?;
        let rate = mix.len() as f64 / t.elapsed().as_secs_f64();
        Some(BaselineReport {
            rollouts_per_s: rate,
            speedup: rollouts_per_s / rate,
            labels_agreeing: outcomes
                .iter()
                .zip(&labels)
                .filter(|(o, k)| o.outcome == **k)
                .count(),
        })
    } else {
        None
    };
    let (agreement, agreement_box) = if args.agreement {
        (
            Some(agreement(&agreement_grid(), params)?),
            Some(agreement(&learning_box_grid(), params)?),
        )
    } else {
        (None, None)
    };
    let report = SimBenchReport {
        rollouts: mix.len(),
        threads: rayon::current_num_threads(),
        dt_s: params.dt_s,
        rollouts_per_s,
        rollouts_per_s_runs: per_s,
        ms_per_rollout: median(&ms),
        ms_per_rollout_runs: ms,
        success_fraction,
        baseline,
        agreement,
        agreement_box,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "{} rollouts on {} threads at dt {:.5} s",
            report.rollouts, report.threads, report.dt_s
        );
        println!(
            "rollouts_per_s  {:.0} (runs {:?})",
            report.rollouts_per_s,
            report
                .rollouts_per_s_runs
                .iter()
                .map(|v| v.round())
                .collect::<Vec<_>>()
        );
        println!(
            "ms_per_rollout  {:.3} (one core; runs {:?})",
            report.ms_per_rollout,
            report
                .ms_per_rollout_runs
                .iter()
                .map(|v| (v * 1e3).round() / 1e3)
                .collect::<Vec<_>>()
        );
        println!("success fraction {:.3}", report.success_fraction);
        if let Some(b) = &report.baseline {
            println!(
                "baseline (approach from 1 m, no early stop): {:.0} rollouts/s, speedup {:.2}x, \
                 labels agreeing {}/{}",
                b.rollouts_per_s, b.speedup, b.labels_agreeing, report.rollouts
            );
        }
        for (name, a) in [
            ("agreement grid", &report.agreement),
            ("learning box", &report.agreement_box),
        ] {
            if let Some(a) = a {
                println!(
                    "timestep agreement, {name}, vs dt {:.5} s: {}/{} = {:.4}",
                    a.fine_dt_s, a.agreeing, a.cells, a.fraction
                );
                for d in &a.disagreeing {
                    println!("  differs: {d}");
                }
            }
        }
    }
    Ok(())
}
