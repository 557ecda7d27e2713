//! `movegrasp learn`: build (or resume) the success-probability model of one part over a grid of
//! (S_g, S_c) pairs, by active learning on the physics simulator.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use learn::{
    build_model, BuildSpec, OffsetBounds, PairDone, PairSettings, PartSource, PhysicsLabeller,
    SpeedGrid,
};
use serde::Serialize;
use sim::{BuiltinPart, SimParams};

#[derive(clap::Args)]
pub struct LearnArgs {
    /// Built-in part: P1, P2 or P3.
    #[arg(
        long,
        conflicts_with = "part_file",
        required_unless_present = "part_file"
    )]
    pub part: Option<String>,
    /// A part file (mesh, mass, friction, grasp strategy) instead of a built-in part.
    #[arg(long)]
    pub part_file: Option<PathBuf>,
    /// Gripper speeds S_g (m/s): START:STOP:STEP or one value.
    #[arg(long, default_value = "0.1:1.2:0.1")]
    pub sg: String,
    /// Closing speeds S_c (m/s): START:STOP:STEP or one value.
    #[arg(long, default_value = "0.03:0.15:0.03")]
    pub sc: String,
    /// Model file; an existing compatible file is resumed.
    #[arg(long)]
    pub out: PathBuf,
    /// Sampling box half-widths.
    #[arg(long, default_value_t = 40.0)]
    pub dx_max_mm: f64,
    #[arg(long, default_value_t = 40.0)]
    pub dy_max_mm: f64,
    #[arg(long, default_value_t = 50.0)]
    pub dphi_max_deg: f64,
    /// Sample budget per pair (SPEC default 500).
    #[arg(long, default_value_t = 500)]
    pub budget: usize,
    /// Prediction accuracy that stops a pair's active learning.
    #[arg(long, default_value_t = 0.96)]
    pub target_accuracy: f64,
    /// Held-out offsets per pair (not counted in the budget).
    #[arg(long, default_value_t = 300)]
    pub holdout: usize,
    /// Calibration offsets per pair, from N(0, 12 mm / 15 deg), on which D_FT is calibrated
    /// (not counted in the budget); 0 calibrates on the uniform held-out set.
    #[arg(long, default_value_t = 300)]
    pub calibration: usize,
    /// Offsets per pair added after the stop, drawn from N(0, 12 mm / 15 deg) (half nearest the
    /// boundary), within the budget; 0 skips the refinement.
    #[arg(long, default_value_t = 100)]
    pub refinement: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print a JSON summary instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `START:STOP:STEP` (inclusive) or a single value.
pub fn parse_axis(field: &str, text: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').collect();
    let num = |s: &str| -> Result<f64> {
        s.trim()
            .parse::<f64>()
            .with_context(|| format!("--{field} {text}: `{s}` is not a number"))
    };
    match parts.as_slice() {
        [v] => Ok(vec![num(v)?]),
        [a, b, c] => {
            Ok(learn::axis(num(a)?, num(b)?, num(c)?)
                .with_context(|| format!("--{field} {text}"))?)
        }
        _ => bail!("--{field} {text}: expected START:STOP:STEP or one value"),
    }
}

pub fn part_source(part: Option<&str>, part_file: Option<&Path>) -> Result<PartSource> {
    match (part, part_file) {
        (Some(name), None) => Ok(PartSource::Builtin(BuiltinPart::parse(name)?)),
        (None, Some(path)) => Ok(PartSource::File(path.to_path_buf())),
        _ => bail!("give exactly one of --part and --part-file"),
    }
}

#[derive(Serialize)]
struct PairRow {
    sg: f64,
    sc: f64,
    samples: usize,
    holdout_accuracy: f64,
    /// Labelled offsets at which the held-out accuracy first reached 96%.
    samples_to_96: Option<usize>,
    stop: learn::StopReason,
    d_ft: f64,
    /// Calibration set: simulated successes and rho's count of successes on it.
    #[serde(skip_serializing_if = "Option::is_none")]
    calibration: Option<learn::CalibrationSummary>,
    support_vectors: usize,
}

#[derive(Serialize)]
struct Summary {
    model: PathBuf,
    part: String,
    pairs: Vec<PairRow>,
    median_samples: f64,
    median_samples_to_96: Option<f64>,
    pairs_never_at_96: usize,
    median_holdout_accuracy: f64,
    elapsed_s: f64,
}

pub fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

pub fn run(args: LearnArgs) -> Result<()> {
    let start = Instant::now();
    let source = part_source(args.part.as_deref(), args.part_file.as_deref())?;
    let labeller = PhysicsLabeller::new(source, SimParams::default())?;
    let grid = SpeedGrid::new(parse_axis("sg", &args.sg)?, parse_axis("sc", &args.sc)?)?;
    let bounds = OffsetBounds::new(
        args.dx_max_mm * 1e-3,
        args.dy_max_mm * 1e-3,
        args.dphi_max_deg.to_radians(),
    )?;
    let mut settings = PairSettings {
        holdout_samples: args.holdout,
        calibration_samples: args.calibration,
        ..Default::default()
    };
    settings.active_learning.budget = args.budget;
    settings.active_learning.target_accuracy = args.target_accuracy;
    settings.active_learning.refinement_samples = args.refinement;
    settings.validate()?;
    let spec = BuildSpec {
        bounds,
        grid,
        settings,
        seed: args.seed,
    };
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating the output directory {}", dir.display()))?;
    }
    let bar = ProgressBar::new(spec.grid.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} pairs {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let on_pair = |done: PairDone<'_>| {
        bar.set_position(done.finished as u64);
        bar.set_message(format!(
            "(S_g {:.2}, S_c {:.2}: {} samples, held-out {:.1}%)",
            done.pair.sg_mps,
            done.pair.sc_mps,
            done.pair.samples,
            100.0 * done.pair.holdout.accuracy
        ));
    };
    let model = build_model(&labeller, &spec, Some(&args.out), &on_pair)
        .with_context(|| format!("building {}", args.out.display()))?;
    bar.finish_and_clear();

    let pairs: Vec<PairRow> = model
        .pairs
        .iter()
        .map(|p| PairRow {
            sg: p.sg_mps,
            sc: p.sc_mps,
            samples: p.samples,
            holdout_accuracy: p.holdout.accuracy,
            samples_to_96: p.samples_to_holdout_accuracy(0.96),
            stop: p.stop,
            d_ft: p.d_ft,
            calibration: p.calibration.clone(),
            support_vectors: p.classifier.support_vector_count(),
        })
        .collect();
    let summary = Summary {
        model: args.out.clone(),
        part: model.labeller.part.clone(),
        median_samples: median(pairs.iter().map(|p| p.samples as f64).collect()).unwrap_or(0.0),
        median_samples_to_96: median(
            pairs
                .iter()
                .filter_map(|p| p.samples_to_96.map(|s| s as f64))
                .collect(),
        ),
        pairs_never_at_96: pairs.iter().filter(|p| p.samples_to_96.is_none()).count(),
        median_holdout_accuracy: median(pairs.iter().map(|p| p.holdout_accuracy).collect())
            .unwrap_or(0.0),
        elapsed_s: start.elapsed().as_secs_f64(),
        pairs,
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        println!(
            "{:>6} {:>6} {:>8} {:>9} {:>8} {:>7} {:>5}",
            "S_g", "S_c", "samples", "held-out", "to 96%", "D_FT", "SVs"
        );
        for p in &summary.pairs {
            println!(
                "{:>6.2} {:>6.2} {:>8} {:>8.1}% {:>8} {:>7.3} {:>5}",
                p.sg,
                p.sc,
                p.samples,
                100.0 * p.holdout_accuracy,
                p.samples_to_96.map_or("never".into(), |s| s.to_string()),
                p.d_ft,
                p.support_vectors
            );
        }
        println!(
            "{}: {} pairs, median {} samples (median {} to 96% held-out, {} pairs never), median held-out accuracy {:.1}%, {:.1} s",
            summary.model.display(),
            summary.pairs.len(),
            summary.median_samples,
            summary
                .median_samples_to_96
                .map_or("-".into(), |m| m.to_string()),
            summary.pairs_never_at_96,
            100.0 * summary.median_holdout_accuracy,
            summary.elapsed_s
        );
    }
    Ok(())
}
