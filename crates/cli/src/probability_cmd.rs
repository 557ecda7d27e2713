//! `movegrasp probability`: rho_sigma(S_g, S_c) from a model file, for any sigma, without new
//! rollouts: the conservative surface's value and gradient, and the grid value where one exists.

use std::path::PathBuf;

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use learn::{RhoSettings, Sigma, SuccessModel, SuccessSurface};
use serde::Serialize;

#[derive(clap::Args)]
pub struct ProbabilityArgs {
    #[arg(long)]
    pub model: PathBuf,
    #[arg(long)]
    pub sigma_r_mm: f64,
    #[arg(long)]
    pub sigma_phi_deg: f64,
    /// Gripper speed (m/s).
    #[arg(long)]
    pub sg: f64,
    /// Closing speed (m/s).
    #[arg(long)]
    pub sc: f64,
    /// Monte-Carlo offsets per grid pair (>= 1e5 for reported numbers).
    #[arg(long, default_value_t = 100_000)]
    pub samples: usize,
    #[arg(long, default_value_t = RhoSettings::default().seed)]
    pub seed: u64,
    /// Also write the fitted surface (the planner's input) to this file.
    #[arg(long)]
    pub surface_out: Option<PathBuf>,
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct Answer {
    sigma_r_mm: f64,
    sigma_phi_deg: f64,
    sg: f64,
    sc: f64,
    /// rho_sigma(S_g, S_c) from the conservative surface.
    rho: f64,
    d_rho_d_sg: f64,
    d_rho_d_sc: f64,
    /// The pair lies inside the grid's box (outside, the surface is extrapolated).
    in_domain: bool,
    /// rho at this pair by Monte Carlo through its classifier, when it is a grid pair.
    grid_rho: Option<f64>,
}

/// Grid values for `sigma` with a progress bar, then the surface.
pub fn fit_surface(
    model: &SuccessModel,
    sigma: &Sigma,
    settings: &RhoSettings,
) -> Result<SuccessSurface> {
    let bar = ProgressBar::new_spinner();
    bar.set_style(ProgressStyle::with_template("{spinner} {elapsed} {msg}").expect("template"));
    bar.set_message(format!(
        "rho at {} grid pairs ({} offsets each)",
        model.pairs.len(),
        settings.samples
    ));
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let surface = model.surface_with(sigma, settings)?;
    bar.finish_and_clear();
    Ok(surface)
}

pub fn run(args: ProbabilityArgs) -> Result<()> {
    let model = SuccessModel::load(&args.model)?;
    let sigma = Sigma::new(args.sigma_r_mm * 1e-3, args.sigma_phi_deg.to_radians())
        .context("--sigma-r-mm / --sigma-phi-deg")?;
    for (field, v) in [("sg", args.sg), ("sc", args.sc)] {
        if !(v.is_finite() && v > 0.0) {
            anyhow::bail!("invalid --{field} = {v}: allowed a speed > 0 m/s");
        }
    }
    let settings = RhoSettings {
        samples: args.samples,
        seed: args.seed,
    };
    settings.validate()?;
    let surface = fit_surface(&model, &sigma, &settings)?;
    if let Some(path) = &args.surface_out {
        let text = serde_json::to_string_pretty(&surface)?;
        learn::write_atomic(path, text.as_bytes())?;
    }
    let (rho, grad) = surface.value_and_gradient(args.sg, args.sc);
    let (g, c) = surface.domain();
    let in_domain = (g[0]..=g[1]).contains(&args.sg) && (c[0]..=c[1]).contains(&args.sc);
    let grid_rho = surface
        .grid
        .iter()
        .find(|v| (v.sg_mps - args.sg).abs() < 1e-6 && (v.sc_mps - args.sc).abs() < 1e-6)
        .map(|v| v.rho);
    let answer = Answer {
        sigma_r_mm: args.sigma_r_mm,
        sigma_phi_deg: args.sigma_phi_deg,
        sg: args.sg,
        sc: args.sc,
        rho,
        d_rho_d_sg: grad[0],
        d_rho_d_sc: grad[1],
        in_domain,
        grid_rho,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&answer)?);
    } else {
        println!(
            "rho = {:.4} at S_g {} m/s, S_c {} m/s (sigma_r {} mm, sigma_phi {} deg){}",
            rho,
            args.sg,
            args.sc,
            args.sigma_r_mm,
            args.sigma_phi_deg,
            if in_domain {
                ""
            } else {
                " [outside the grid: extrapolated]"
            }
        );
        println!(
            "d rho / d S_g = {:.4} s/m, d rho / d S_c = {:.4} s/m",
            grad[0], grad[1]
        );
        if let Some(v) = grid_rho {
            println!("grid value (Monte Carlo through the classifier): {v:.4}");
        }
    }
    Ok(())
}
