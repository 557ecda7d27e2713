//! `movegrasp sampling`: rho from the active-learning model beside the "extensive sampling"
//! baseline (physics rollouts straight from N(0, sigma), Wilson 95% interval), per pair: the data
//! of the paper's Fig. 3, as a table or JSON and a PNG bar chart.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use learn::{
    extensive_sampling, split_seed, PhysicsLabeller, RhoSettings, SamplingEstimate, Sigma,
    SuccessModel,
};
use plotters::prelude::*;
use serde::Serialize;

use crate::learn_cmd::parse_axis;

#[derive(clap::Args)]
pub struct SamplingArgs {
    #[arg(long)]
    pub model: PathBuf,
    #[arg(long)]
    pub sigma_r_mm: f64,
    #[arg(long)]
    pub sigma_phi_deg: f64,
    /// Physics rollouts per pair for the baseline.
    #[arg(long, default_value_t = 2000)]
    pub rollouts: usize,
    /// Only these gripper speeds (START:STOP:STEP or one value); default every grid pair.
    #[arg(long)]
    pub sg: Option<String>,
    /// Only these closing speeds.
    #[arg(long)]
    pub sc: Option<String>,
    /// Bar chart (AL vs sampling per pair).
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Monte-Carlo offsets for rho_AL.
    #[arg(long, default_value_t = 100_000)]
    pub samples: usize,
    #[arg(long, default_value_t = 7)]
    pub seed: u64,
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
pub struct Row {
    pub sg: f64,
    pub sc: f64,
    pub rho_al: f64,
    pub sampling: SamplingEstimate,
    /// rho_al - sampling rho, in probability points (x100).
    pub difference_points: f64,
    pub above_upper_bound: bool,
}

#[derive(Serialize)]
pub struct Report {
    pub model: PathBuf,
    pub sigma_r_mm: f64,
    pub sigma_phi_deg: f64,
    pub rollouts_per_pair: usize,
    pub rows: Vec<Row>,
    pub max_abs_difference_points: f64,
    pub mean_difference_points: f64,
    pub pairs_above_upper_bound: usize,
}

fn selected(values: &[f64], filter: Option<&Vec<f64>>) -> Vec<f64> {
    match filter {
        None => values.to_vec(),
        Some(f) => values
            .iter()
            .copied()
            .filter(|v| f.iter().any(|x| (x - v).abs() < 1e-6))
            .collect(),
    }
}

pub fn run(args: SamplingArgs) -> Result<()> {
    let report = sampling_report(&args)?;
    print_report(&report, args.json)
}

/// rho_AL beside extensive sampling for the selected pairs, and the bar chart when `args.png`
/// is set.
pub fn sampling_report(args: &SamplingArgs) -> Result<Report> {
    let model = SuccessModel::load(&args.model)?;
    let labeller = PhysicsLabeller::from_info(&model.labeller)
        .map_err(anyhow::Error::msg)
        .with_context(|| format!("rebuilding the simulator of {}", args.model.display()))?;
    let sigma = Sigma::new(args.sigma_r_mm * 1e-3, args.sigma_phi_deg.to_radians())
        .context("--sigma-r-mm / --sigma-phi-deg")?;
    if args.rollouts == 0 {
        anyhow::bail!("invalid --rollouts = 0: allowed >= 1");
    }
    let settings = RhoSettings {
        samples: args.samples,
        seed: split_seed(args.seed, 1),
    };
    settings.validate()?;
    let sg_filter = args
        .sg
        .as_deref()
        .map(|s| parse_axis("sg", s))
        .transpose()?;
    let sc_filter = args
        .sc
        .as_deref()
        .map(|s| parse_axis("sc", s))
        .transpose()?;
    let sgs = selected(&model.grid.sg_mps, sg_filter.as_ref());
    let scs = selected(&model.grid.sc_mps, sc_filter.as_ref());
    let pairs: Vec<_> = sgs
        .iter()
        .flat_map(|&sg| scs.iter().map(move |&sc| (sg, sc)))
        .filter(|(sg, sc)| model.pair(*sg, *sc).is_some())
        .collect();
    if pairs.is_empty() {
        anyhow::bail!("no learned pair of the model matches --sg / --sc");
    }

    let bar = ProgressBar::new((pairs.len() * args.rollouts) as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} rollouts {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let mut rows = Vec::with_capacity(pairs.len());
    for (i, &(sg, sc)) in pairs.iter().enumerate() {
        bar.set_message(format!("S_g {sg:.2}, S_c {sc:.2}"));
        let rho_al = model.rho_with(&sigma, sg, sc, &settings)?;
        let sampling = extensive_sampling(
            &labeller,
            sg,
            sc,
            &sigma,
            args.rollouts,
            split_seed(args.seed, 100 + i as u64),
            &|n| bar.inc(n as u64),
        )?;
        rows.push(Row {
            sg,
            sc,
            rho_al,
            difference_points: 100.0 * (rho_al - sampling.rho),
            above_upper_bound: rho_al > sampling.upper_95,
            sampling,
        });
    }
    bar.finish_and_clear();
    let report = Report {
        model: args.model.clone(),
        sigma_r_mm: args.sigma_r_mm,
        sigma_phi_deg: args.sigma_phi_deg,
        rollouts_per_pair: args.rollouts,
        max_abs_difference_points: rows
            .iter()
            .map(|r| r.difference_points.abs())
            .fold(0.0, f64::max),
        mean_difference_points: rows.iter().map(|r| r.difference_points).sum::<f64>()
            / rows.len() as f64,
        pairs_above_upper_bound: rows.iter().filter(|r| r.above_upper_bound).count(),
        rows,
    };
    if let Some(png) = &args.png {
        bar_chart(png, &report, &scs).with_context(|| format!("drawing {}", png.display()))?;
    }
    Ok(report)
}

fn print_report(report: &Report, json: bool) -> Result<()> {
    if json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "{:>6} {:>6} {:>8} {:>9} {:>19} {:>7}",
            "S_g", "S_c", "rho_AL", "sampling", "95% interval", "diff"
        );
        for r in &report.rows {
            println!(
                "{:>6.2} {:>6.2} {:>8.4} {:>9.4} [{:.4}, {:.4}] {:>+7.2}{}",
                r.sg,
                r.sc,
                r.rho_al,
                r.sampling.rho,
                r.sampling.lower_95,
                r.sampling.upper_95,
                r.difference_points,
                if r.above_upper_bound {
                    "  above the interval"
                } else {
                    ""
                }
            );
        }
        println!(
            "sigma_r {} mm, sigma_phi {} deg: max |rho_AL - rho_sampling| = {:.2} points, mean {:+.2}, {} of {} pairs above the interval's upper bound",
            report.sigma_r_mm,
            report.sigma_phi_deg,
            report.max_abs_difference_points,
            report.mean_difference_points,
            report.pairs_above_upper_bound,
            report.rows.len()
        );
    }
    Ok(())
}

/// One panel per closing speed, S_g along x: extensive sampling (light, with its 95% interval)
/// beside active learning (dark), as in the paper's Fig. 3.
fn bar_chart(path: &Path, report: &Report, scs: &[f64]) -> Result<()> {
    let panels = scs.len().max(1);
    let root = BitMapBackend::new(path, (1200, 260 * panels as u32 + 40)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(40);
    title.draw_text(
        &format!(
            "P(success): active learning (dark) vs extensive sampling (light, 95% CI), sigma_r {} mm, sigma_phi {} deg",
            report.sigma_r_mm, report.sigma_phi_deg
        ),
        &TextStyle::from(("sans-serif", 18).into_font()),
        (10, 10),
    )?;
    let light = RGBColor(150, 215, 150);
    let dark = RGBColor(20, 110, 40);
    for (panel, &sc) in body.split_evenly((panels, 1)).iter().zip(scs) {
        let rows: Vec<&Row> = report
            .rows
            .iter()
            .filter(|r| (r.sc - sc).abs() < 1e-9)
            .collect();
        let n = rows.len().max(1);
        let mut chart = ChartBuilder::on(panel)
            .margin(8)
            .caption(format!("S_c = {sc:.2} m/s"), ("sans-serif", 16))
            .x_label_area_size(30)
            .y_label_area_size(45)
            .build_cartesian_2d(0f64..n as f64, 0f64..1.05f64)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(n)
            .x_label_formatter(&|x| {
                let i = x.floor() as usize;
                rows.get(i)
                    .map_or(String::new(), |r| format!("{:.1}", r.sg))
            })
            .x_desc("S_g (m/s)")
            .y_desc("rho")
            .draw()?;
        for (i, r) in rows.iter().enumerate() {
            let x = i as f64;
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x + 0.1, 0.0), (x + 0.48, r.sampling.rho)],
                light.filled(),
            )))?;
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x + 0.52, 0.0), (x + 0.9, r.rho_al)],
                dark.filled(),
            )))?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![
                    (x + 0.29, r.sampling.lower_95),
                    (x + 0.29, r.sampling.upper_95),
                ],
                BLACK.stroke_width(2),
            )))?;
        }
    }
    root.present()?;
    Ok(())
}
