//! `movegrasp verify`: replay a planned trajectory in the physics simulator against part
//! offsets drawn from the plan's sigma, and report the measured success rate beside rho.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use plan::output::TrajectoryFile;
use verify::{HoldMotion, ReplaySettings, VerificationReport, VerifySettings};

#[derive(clap::Args)]
pub struct VerifyArgs {
    /// Trajectory file written by `movegrasp plan --out` (version 2).
    #[arg(long)]
    trajectory: PathBuf,
    /// Physics rollouts (one drawn part offset each).
    #[arg(long, default_value_t = 1000)]
    rollouts: usize,
    /// Seed of the offset draws.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// After T2: the planned motion plus the simulator's lift (`planned-with-lift`), or the
    /// planned motion alone (`planned`).
    #[arg(long, value_parser = ["planned-with-lift", "planned"], default_value = "planned-with-lift")]
    hold: String,
    /// Replay from at least this long before T1 (s).
    #[arg(long, default_value_t = 2.0)]
    approach_lead_s: f64,
    /// Replay from before the first instant the gripper comes within reach of a part offset
    /// by up to this many sigma_r, if that is earlier (0 to 10).
    #[arg(long, default_value_t = 4.0)]
    offset_sigmas: f64,
    /// Simulator settings as a JSON object of `SimParams` fields (defaults otherwise; models are
    /// learned with the defaults).
    #[arg(long)]
    params: Option<PathBuf>,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(args: VerifyArgs) -> Result<()> {
    let sim = crate::simulate_cmd::read_sim_params(args.params.as_deref())?;
    if args.rollouts == 0 {
        bail!("--rollouts = 0 is out of range: allowed >= 1");
    }
    let settings = VerifySettings {
        rollouts: args.rollouts,
        seed: args.seed,
        replay: ReplaySettings {
            approach_lead_s: args.approach_lead_s,
            offset_sigmas: args.offset_sigmas,
            hold: if args.hold == "planned" {
                HoldMotion::Planned
            } else {
                HoldMotion::PlannedWithLift
            },
            ..ReplaySettings::default()
        },
        sim,
    };
    let report = verify_path(&args.trajectory, &settings)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_human(&report);
    }
    Ok(())
}

/// Loads and verifies one trajectory file with a progress bar.
pub fn verify_path(path: &Path, settings: &VerifySettings) -> Result<VerificationReport> {
    let file = verify::load_trajectory_file(path)?;
    verify_loaded(&file, path, settings)
}

/// Verifies a trajectory already in memory (`path` names it in errors) with a progress bar.
pub fn verify_loaded(
    file: &TrajectoryFile,
    path: &Path,
    settings: &VerifySettings,
) -> Result<VerificationReport> {
    let bar = ProgressBar::new(settings.rollouts as u64);
    bar.set_style(
        ProgressStyle::with_template("verify {bar:40} {pos}/{len} rollouts {per_sec} eta {eta}")
            .expect("template"),
    );
    let report = verify::verify_file(file, path, settings, &|| bar.inc(1))
        .with_context(|| format!("verifying {}", path.display()))?;
    bar.finish_and_clear();
    Ok(report)
}

pub fn print_human(r: &VerificationReport) {
    println!(
        "verification of {} ({}), {} rollouts, sigma_r {:.1} mm, sigma_phi {:.1} deg, seed {}",
        r.scenario,
        r.part,
        r.rollouts,
        r.sigma_r_m * 1e3,
        r.sigma_phi_rad.to_degrees(),
        r.seed
    );
    println!(
        "  success rate {:.3} (95% interval {:.3}-{:.3}); rho {:.3} {}; gamma {:.3} {}",
        r.success_rate,
        r.ci_low,
        r.ci_high,
        r.rho,
        if r.rho_consistent {
            "(not above the interval)"
        } else {
            "(ABOVE the interval: the measured rate contradicts rho)"
        },
        r.gamma,
        if r.gamma_met {
            "(met)"
        } else if r.gamma_within_interval {
            "(not met, within the interval)"
        } else {
            "(NOT met)"
        }
    );
    let counts: Vec<String> = r.outcomes.iter().map(|(k, v)| format!("{k} {v}")).collect();
    println!("  outcomes: {}", counts.join(", "));
    println!(
        "  replayed t = {:.3}-{:.3} s (T1 {:.3}, T2 {:.3}), TCP speed at T2 {:.4} m/s (plan S_g {:.4}), S_c {:.4} m/s, hold {:?}, {:.1} s",
        r.replay_from_s,
        r.replay_to_s,
        r.t1_s,
        r.t2_s,
        r.replayed_tcp_speed_at_t2_mps,
        r.sg_mps,
        r.sc_mps,
        r.hold,
        r.elapsed_s
    );
}
