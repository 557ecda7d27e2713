//! `movegrasp simulate`: grasp rollouts from the command line. One offset prints its outcome;
//! a grid (`--grid-*`) or a CSV of offsets (`--offsets-csv`) runs a parallel batch into a CSV.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use sim::{
    BuiltinPart, GraspSimulator, PartFile, PartModel, PartOffset, RolloutOutcome, SimParams,
};

#[derive(clap::Args)]
pub struct SimulateArgs {
    /// Built-in part (P1, P2, P3) or a part file (.json: mesh, mass, friction, width, strategy).
    #[arg(long)]
    part: String,
    /// Gripper speed along the approach vector S_g (m/s).
    #[arg(long, allow_hyphen_values = true)]
    sg: f64,
    /// Closing speed S_c (m/s), 0.02-0.15.
    #[arg(long, allow_hyphen_values = true)]
    sc: f64,
    /// Offset along the approach vector (mm).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dx_mm: f64,
    /// Offset to the left of the approach vector (mm).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dy_mm: f64,
    /// Yaw offset, counter-clockwise from above (deg).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dphi_deg: f64,
    /// Print the single rollout's outcome as JSON.
    #[arg(long)]
    json: bool,
    /// Write the single rollout's per-step trace (JSON) to this file.
    #[arg(long)]
    trace: Option<PathBuf>,
    /// Simulation parameters (JSON object of `SimParams` fields; missing fields keep defaults).
    #[arg(long)]
    params: Option<PathBuf>,
    /// Batch: sweep dx over MIN:MAX:COUNT (mm); other axes keep their single value or sweep.
    #[arg(long, value_name = "MIN:MAX:COUNT", allow_hyphen_values = true)]
    grid_dx_mm: Option<String>,
    /// Batch: sweep dy over MIN:MAX:COUNT (mm).
    #[arg(long, value_name = "MIN:MAX:COUNT", allow_hyphen_values = true)]
    grid_dy_mm: Option<String>,
    /// Batch: sweep dphi over MIN:MAX:COUNT (deg).
    #[arg(long, value_name = "MIN:MAX:COUNT", allow_hyphen_values = true)]
    grid_dphi_deg: Option<String>,
    /// Batch: read offsets from a CSV with columns dx_mm, dy_mm, dphi_deg.
    #[arg(long, conflicts_with_all = ["grid_dx_mm", "grid_dy_mm", "grid_dphi_deg"])]
    offsets_csv: Option<PathBuf>,
    /// Batch output CSV (written atomically).
    #[arg(long)]
    out: Option<PathBuf>,
}

pub fn run(args: SimulateArgs) -> Result<()> {
    let params = read_sim_params(args.params.as_deref())?;
    let sim = load_simulator(&args.part, params)?;
    let batch = args.offsets_csv.is_some()
        || args.grid_dx_mm.is_some()
        || args.grid_dy_mm.is_some()
        || args.grid_dphi_deg.is_some();
    if !batch {
        if args.out.is_some() {
            bail!("--out is for batches: add --grid-dx-mm/--grid-dy-mm/--grid-dphi-deg or --offsets-csv");
        }
        let offset = PartOffset::new(
            args.dx_mm / 1e3,
            args.dy_mm / 1e3,
            args.dphi_deg.to_radians(),
        );
        let outcome = match &args.trace {
            Some(path) => {
                let trace = sim.rollout_traced(args.sg, args.sc, offset)?;
                write_atomically(path, serde_json::to_string(&trace)?.as_bytes())?;
                trace.outcome
            }
            None => sim.rollout(args.sg, args.sc, offset)?,
        };
        if args.json {
            println!("{}", serde_json::to_string_pretty(&outcome)?);
        } else {
            print_outcome(&outcome);
        }
        return Ok(());
    }
    if args.trace.is_some() || args.json {
        bail!("--trace and --json are for a single rollout; a batch writes --out");
    }
    let out = args.out.as_ref().context("a batch needs --out FILE.csv")?;
    let offsets = match &args.offsets_csv {
        Some(path) => read_offsets(path)?,
        None => grid_offsets(&args)?,
    };
    let outcomes = run_batch(&sim, args.sg, args.sc, &offsets)?;
    write_atomically(out, outcomes_csv(&outcomes)?.as_bytes())?;
    let successes = outcomes.iter().filter(|o| o.success).count();
    println!(
        "{} rollouts, {} successes ({:.1}%), written to {}",
        outcomes.len(),
        successes,
        100.0 * successes as f64 / outcomes.len().max(1) as f64,
        out.display()
    );
    Ok(())
}

/// `--params`: a JSON object of `SimParams` fields, validated; the defaults without it.
pub fn read_sim_params(path: Option<&Path>) -> Result<SimParams> {
    let Some(path) = path else {
        return Ok(SimParams::default());
    };
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read --params {}", path.display()))?;
    let params = serde_json::from_str::<SimParams>(&text)
        .with_context(|| format!("invalid --params {}", path.display()))?;
    params
        .validate()
        .with_context(|| format!("invalid --params {}", path.display()))?;
    Ok(params)
}

/// A built-in part by name, or a part file.
pub fn load_simulator(part: &str, params: SimParams) -> Result<GraspSimulator> {
    if part.to_ascii_lowercase().ends_with(".json") {
        let (model, strategy) = PartFile::load(Path::new(part))?;
        return Ok(GraspSimulator::new(model, strategy, params)?);
    }
    let builtin = BuiltinPart::parse(part)?;
    Ok(GraspSimulator::new(
        PartModel::builtin(builtin),
        sim::GraspStrategy::builtin(builtin),
        params,
    )?)
}

fn print_outcome(o: &RolloutOutcome) {
    println!("outcome            {:?}", o.outcome);
    println!("success            {}", o.success);
    println!("grasped            {}", o.grasped);
    println!("part displacement  {:.2} mm", o.part_displacement_m * 1e3);
    println!("part tilt          {:.2} deg", o.part_tilt_rad.to_degrees());
    println!("slip after grasp   {:.2} mm", o.slip_m * 1e3);
    println!("lift               {:.2} mm", o.lift_m * 1e3);
    println!("final finger gap   {:.2} mm", o.final_gap_m * 1e3);
    println!("grip force         {:.1} N", o.grip_force_n);
    println!(
        "T2 - T1            {:.3} s (full closure {:.3} s)",
        -o.t1_s, o.full_closure_s
    );
    println!(
        "simulated          {:.3} s to {:.3} s after T2, {} steps{}",
        o.start_s,
        o.end_s,
        o.steps,
        if o.stopped_early {
            ", stopped early"
        } else {
            ""
        }
    );
}

fn parse_range(name: &str, text: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').collect();
    let parsed = if parts.len() == 3 {
        match (
            parts[0].trim().parse::<f64>(),
            parts[1].trim().parse::<f64>(),
            parts[2].trim().parse::<usize>(),
        ) {
            (Ok(lo), Ok(hi), Ok(n)) if lo.is_finite() && hi.is_finite() && lo <= hi => {
                Some((lo, hi, n))
            }
            _ => None,
        }
    } else {
        None
    };
    let Some((lo, hi, n)) = parsed else {
        bail!("--{name} {text:?}: expected MIN:MAX:COUNT with MIN <= MAX and COUNT 1 to 1000");
    };
    if !(1..=1000).contains(&n) {
        bail!("--{name} {text:?}: COUNT = {n} is out of range 1 to 1000");
    }
    Ok((0..n)
        .map(|i| {
            if n == 1 {
                lo
            } else {
                lo + (hi - lo) * i as f64 / (n - 1) as f64
            }
        })
        .collect())
}

fn grid_offsets(args: &SimulateArgs) -> Result<Vec<PartOffset>> {
    let axis = |name: &str, grid: &Option<String>, single: f64| match grid {
        Some(text) => parse_range(name, text),
        None => Ok(vec![single]),
    };
    let dx = axis("grid-dx-mm", &args.grid_dx_mm, args.dx_mm)?;
    let dy = axis("grid-dy-mm", &args.grid_dy_mm, args.dy_mm)?;
    let dphi = axis("grid-dphi-deg", &args.grid_dphi_deg, args.dphi_deg)?;
    let mut offsets = Vec::with_capacity(dx.len() * dy.len() * dphi.len());
    for &x in &dx {
        for &y in &dy {
            for &p in &dphi {
                offsets.push(PartOffset::new(x / 1e3, y / 1e3, p.to_radians()));
            }
        }
    }
    if offsets.len() > 1_000_000 {
        bail!("the grid has {} offsets; at most 1000000", offsets.len());
    }
    Ok(offsets)
}

#[derive(serde::Deserialize)]
struct OffsetRow {
    dx_mm: f64,
    dy_mm: f64,
    dphi_deg: f64,
}

fn read_offsets(path: &Path) -> Result<Vec<PartOffset>> {
    let mut reader = csv::Reader::from_path(path)
        .with_context(|| format!("cannot read --offsets-csv {}", path.display()))?;
    let mut offsets = Vec::new();
    for (i, row) in reader.deserialize::<OffsetRow>().enumerate() {
        let row = row.with_context(|| {
            format!(
                "{} row {}: expected numeric columns dx_mm, dy_mm, dphi_deg",
                path.display(),
                i + 2
            )
        })?;
        offsets.push(PartOffset::new(
            row.dx_mm / 1e3,
            row.dy_mm / 1e3,
            row.dphi_deg.to_radians(),
        ));
    }
    if offsets.is_empty() {
        bail!("{} has no offsets", path.display());
    }
    Ok(offsets)
}

/// Runs the batch in parallel chunks so the progress bar moves; results stay in input order and
/// equal a serial run.
fn run_batch(
    sim: &GraspSimulator,
    sg: f64,
    sc: f64,
    offsets: &[PartOffset],
) -> Result<Vec<RolloutOutcome>> {
    let bar = indicatif::ProgressBar::new(offsets.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} rollouts {per_sec} eta {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut outcomes = Vec::with_capacity(offsets.len());
    for chunk in offsets.chunks(256) {
        outcomes.extend(sim.rollout_batch(sg, sc, chunk)?);
        bar.inc(chunk.len() as u64);
    }
    bar.finish_and_clear();
    Ok(outcomes)
}

fn outcomes_csv(outcomes: &[RolloutOutcome]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "dx_mm",
        "dy_mm",
        "dphi_deg",
        "sg_mps",
        "sc_mps",
        "success",
        "outcome",
        "grasped",
        "part_displacement_mm",
        "part_tilt_deg",
        "slip_mm",
        "lift_mm",
        "final_gap_mm",
        "grip_force_n",
    ])?;
    for o in outcomes {
        let kind = serde_json::to_value(o.outcome)?;
        w.write_record([
            format!("{}", o.offset.dx_m * 1e3),
            format!("{}", o.offset.dy_m * 1e3),
            format!("{}", o.offset.dphi_rad.to_degrees()),
            format!("{}", o.sg_mps),
            format!("{}", o.sc_mps),
            o.success.to_string(),
            kind.as_str().unwrap_or_default().to_string(),
            o.grasped.to_string(),
            format!("{:.3}", o.part_displacement_m * 1e3),
            format!("{:.3}", o.part_tilt_rad.to_degrees()),
            format!("{:.3}", o.slip_m * 1e3),
            format!("{:.3}", o.lift_m * 1e3),
            format!("{:.3}", o.final_gap_m * 1e3),
            format!("{:.2}", o.grip_force_n),
        ])?;
    }
    Ok(String::from_utf8(w.into_inner()?)?)
}

/// Writes to a temporary file beside `path`, then renames it over `path`.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let tmp = dir.join(format!(
        ".{}.tmp",
        path.file_name()
            .map(|n| n.to_string_lossy())
            .unwrap_or_default()
    ));
    let mut file =
        std::fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
    file.write_all(bytes)?;
    file.sync_all()?;
    std::fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        args: SimulateArgs,
    }

    fn parse(line: &[&str]) -> SimulateArgs {
        Cli::try_parse_from(std::iter::once("simulate").chain(line.iter().copied()))
            .expect("valid arguments")
            .args
    }

    #[test]
    fn ranges_parse_and_bad_ranges_name_the_flag() {
        assert_eq!(
            parse_range("grid-dy-mm", "-2:2:5").unwrap(),
            [-2.0, -1.0, 0.0, 1.0, 2.0]
        );
        assert_eq!(parse_range("grid-dy-mm", "3:3:1").unwrap(), [3.0]);
        for bad in ["2:-2:5", "0:1", "a:1:2", "0:1:0", "0:1:5000"] {
            let err = parse_range("grid-dy-mm", bad).unwrap_err().to_string();
            assert!(err.starts_with("--grid-dy-mm"), "{bad}: {err}");
        }
    }

    #[test]
    fn a_grid_batch_writes_one_row_per_offset() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("p1.csv");
        let out_text = out.to_str().unwrap();
        run(parse(&[
            "--part",
            "P1",
            "--sg",
            "0.1",
            "--sc",
            "0.1",
            "--grid-dy-mm=-30:30:3",
            "--out",
            out_text,
        ]))
        .unwrap();
        let mut reader = csv::Reader::from_path(&out).unwrap();
        let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
        assert_eq!(rows.len(), 3);
        // dy = -30 and +30 mm miss the block, the centred one is grasped.
        let success: Vec<&str> = rows.iter().map(|r| &r[5]).collect();
        assert_eq!(success, ["false", "true", "false"]);
        assert!(!dir.path().join(".p1.csv.tmp").exists());
    }

    #[test]
    fn batches_need_an_output_and_single_runs_refuse_one() {
        let err = run(parse(&[
            "--part",
            "P1",
            "--sg",
            "0.1",
            "--sc",
            "0.1",
            "--grid-dy-mm=0:1:2",
        ]))
        .unwrap_err();
        assert!(err.to_string().contains("--out"), "{err}");
        let err = run(parse(&[
            "--part", "P1", "--sg", "0.1", "--sc", "0.1", "--out", "x.csv",
        ]))
        .unwrap_err();
        assert!(err.to_string().contains("--out is for batches"), "{err}");
        let err = run(parse(&["--part", "P7", "--sg", "0.1", "--sc", "0.1"])).unwrap_err();
        assert!(err.to_string().contains("unknown part"), "{err}");
    }
}
