//! `movegrasp demo`: the paper's case 1 end to end on the built-in defaults: learn (or reuse)
//! the P1 probability model, plan the pick-up, verify the plan in physics, and write the
//! trajectory and a top-down picture.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{bail, Context, Result};
use plan::Scenario;
use serde::Serialize;
use verify::{VerificationReport, VerifySettings};

use crate::model_cache::ModelRecipe;
use crate::pipeline::{plan_scenario, spinner, write_trajectory, Method, Planned};
use crate::success_model::LearnedSurface;
use crate::{plan_cmd, topdown_plot, verify_cmd};

/// Case 1 of the paper (SPEC section 5), shipped with the repository.
const CASE1: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../assets/scenarios/case1.toml"
);

#[derive(clap::Args)]
pub struct DemoArgs {
    /// Output directory: the model cache, the trajectory (JSON and CSV), the picture.
    #[arg(long, default_value = "demo")]
    out: PathBuf,
    /// Scenario file; the paper's case 1 by default.
    #[arg(long, default_value = CASE1)]
    scenario: PathBuf,
    /// A probability model of the scenario's part (from `movegrasp learn`) instead of the one
    /// the demo learns (and caches in OUT/models) with `movegrasp learn`'s default settings.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Physics rollouts of the verification.
    #[arg(long, default_value_t = 1000)]
    rollouts: usize,
    /// Seed of the verification's offset draws.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print a JSON summary (plan summary, verification, files) instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct DemoReport {
    model: PathBuf,
    plan: plan::output::PlanSummary,
    verification: VerificationReport,
    trajectory: PathBuf,
    topdown_png: PathBuf,
}

pub fn run(args: DemoArgs) -> Result<()> {
    if args.rollouts == 0 {
        bail!("--rollouts = 0 is out of range: allowed >= 1");
    }
    let scenario = Scenario::from_file(&args.scenario)
        .with_context(|| format!("loading scenario {}", args.scenario.display()))?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating the output directory {}", args.out.display()))?;
    let model = match &args.model {
        Some(path) => path.clone(),
        None => {
            let part = verify::builtin_part(scenario.part.kind);
            ModelRecipe::standard(part)?.ensure(&args.out.join("models"))?
        }
    };
    let u = &scenario.uncertainty;
    let surface = LearnedSurface::load(&model, scenario.part.kind, u.sigma_r_m, u.sigma_phi_rad)?;
    let name = scenario.name.clone();
    let bar = spinner(&format!("planning {name}"));
    let file = match plan_scenario(scenario, Arc::new(surface), Method::Sequential, &bar)?.planned {
        Planned::Plan(file) => file,
        Planned::Failed { summary, reason } => {
            if let Some(s) = summary {
                plan_cmd::print_human(&s);
            }
            bail!("no plan for {name}: {reason}");
        }
    };
    let trajectory = args.out.join(format!("{name}.json"));
    write_trajectory(&trajectory, &file)?;
    let settings = VerifySettings {
        rollouts: args.rollouts,
        seed: args.seed,
        ..VerifySettings::default()
    };
    let verification = verify_cmd::verify_loaded(&file, &trajectory, &settings)?;
    let topdown_png = args.out.join(format!("{name}_topdown.png"));
    topdown_plot::draw_topdown(&topdown_png, &file, &name)?;
    if args.json {
        let report = DemoReport {
            model,
            plan: file.summary.clone(),
            verification,
            trajectory,
            topdown_png,
        };
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        plan_cmd::print_human(&file.summary);
        verify_cmd::print_human(&verification);
        println!("model {}", model.display());
        println!(
            "wrote {} (and .csv), {}",
            trajectory.display(),
            topdown_png.display()
        );
    }
    Ok(())
}
