//! `movegrasp reproduce`: the paper's experiments (SPEC section 5) and the verification of
//! every plan (SPEC section 6) into one directory: models, per-run results, Tables I-IV beside
//! the paper's, Fig. 3, Fig. 5, rho_sigma heat maps, a top-down view per case, report.md.
//!
//! Slow parts are resumable and parallel: models are files named by the content hash of
//! their inputs (an interrupted build resumes), the rho_sigma surfaces are fitted once into
//! `surfaces/`, each planning run writes its own result file keyed by a hash of its inputs (a
//! rerun skips it), and the runs go in worker processes, as many at once as there are cores:
//! inside one process the planner's lock serialises every Ipopt solve (Debian's sequential
//! MUMPS is not thread-safe), and Ipopt was most of the planning time.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use plan::degree_fallback::DegreeAttempt;
use plan::output::{write_atomically, PlanSummary};
use plan::probability::SuccessProbability;
use plan::scenario::{ParametrisationKind, PartKind};
use plan::Scenario;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use verify::{VerificationReport, VerifySettings};

use crate::figures::{draw_speed_profiles, draw_surface, SpeedProfile};
use crate::model_cache::ModelRecipe;
use crate::paper_tables::{table_iv, tables_i_to_iii, Ours, Table};
use crate::pipeline::{
    binary_fingerprint, content_hash, plan_scenario, write_trajectory, Method, Planned,
    ScenarioRun, SeedTally,
};
use crate::planner_args::{DegreeArgs, DegreeLayouts};
use crate::run_queue::run_costliest_first;
use crate::sampling_cmd::{sampling_report, SamplingArgs};
use crate::success_model::{surface_cache_file, LearnedSurface};
use crate::topdown_plot::draw_topdown;

/// The six scenario files of the paper's cases, shipped with the repository.
const SCENARIOS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/scenarios");

#[derive(clap::Args)]
pub struct ReproduceArgs {
    /// Output directory (created; an earlier run in it is resumed).
    #[arg(long)]
    out: PathBuf,
    /// A smoke test in minutes: models on the 12 slowest (S_g, S_c) pairs (plans limited to
    /// S_g <= 0.4 m/s), 2 no-sequencing seeds, 200 verification rollouts, Fig. 3 on 2 pairs
    /// with 200 rollouts each.
    #[arg(long)]
    quick: bool,
    /// Cases to run (comma-separated, 1-6); the rows of the others say "not run".
    #[arg(long, value_delimiter = ',', default_value = "1,2,3,4,5,6")]
    cases: Vec<u8>,
    /// Random seeds of the no-sequencing baseline (default 5; 2 with --quick).
    #[arg(long)]
    seeds: Option<usize>,
    /// Verification rollouts per plan (default 1000; 200 with --quick).
    #[arg(long)]
    rollouts: Option<usize>,
    /// Trajectory parametrisation of every run (the tables name it in a column): the paper's
    /// polynomials or the differentially flat base with B-spline arm.
    #[arg(long, value_parser = ["paper", "flat"], default_value = "paper")]
    parametrisation: String,
    /// The paper parametrisation's degree layouts: the no-sequencing baseline plans with
    /// `--degrees`, the sequential runs also fall back to `--fallback-degrees` as `movegrasp
    /// plan` does.
    #[command(flatten)]
    degrees: DegreeArgs,
    /// Internal: plan and verify only this run (its id) into `--out` and exit. The parent
    /// runs each planning run in a worker process of its own, so that the Ipopt solves of
    /// two runs can overlap (inside one process they are serialised) and a run that crashes
    /// becomes a failed row.
    #[arg(long, hide = true)]
    worker_run: Option<String>,
}

impl ReproduceArgs {
    /// Every option but `--out` as given, for the worker processes and the report.
    fn options(&self) -> Vec<String> {
        let cases: Vec<String> = self.cases.iter().map(u8::to_string).collect();
        let mut v = vec![
            "--cases".to_string(),
            cases.join(","),
            "--parametrisation".to_string(),
            self.parametrisation.clone(),
        ];
        if self.quick {
            v.push("--quick".into());
        }
        if let Some(n) = self.seeds {
            v.extend(["--seeds".to_string(), n.to_string()]);
        }
        if let Some(n) = self.rollouts {
            v.extend(["--rollouts".to_string(), n.to_string()]);
        }
        v.extend(self.degrees.options());
        v
    }

    /// This binary with these arguments, for the one run `id`.
    fn worker_command(&self, id: &str) -> Result<std::process::Command> {
        let exe = std::env::current_exe().context("locating the movegrasp binary")?;
        let mut cmd = std::process::Command::new(exe);
        cmd.arg("reproduce")
            .arg("--out")
            .arg(&self.out)
            .args(self.options())
            .arg("--worker-run")
            .arg(id);
        Ok(cmd)
    }

    fn parametrisation(&self) -> ParametrisationKind {
        if self.parametrisation == "flat" {
            ParametrisationKind::Flat
        } else {
            ParametrisationKind::Paper
        }
    }
}

/// The paper's three uncertainty levels (SPEC section 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SigmaLevel {
    Low,
    Medium,
    High,
}

impl SigmaLevel {
    /// (sigma_r m, sigma_phi rad).
    pub fn values(self) -> (f64, f64) {
        match self {
            Self::Low => (0.002, 5f64.to_radians()),
            Self::Medium => (0.007, 10f64.to_radians()),
            Self::High => (0.012, 15f64.to_radians()),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Self::Low => "low",
            Self::Medium => "medium",
            Self::High => "high",
        }
    }
}

/// One planning run of the reproduction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSpec {
    pub case: u8,
    pub sigma: SigmaLevel,
    /// None: sequential (successive refinement); Some(n): no sequencing with n seeds.
    pub no_sequencing_seeds: Option<usize>,
    pub joint_rate_radps: f64,
    /// Absent in run files written before the flat parametrisation: the paper's.
    #[serde(default)]
    pub parametrisation: ParametrisationKind,
    /// Degree layouts over the case file's (absent in run files written before them).
    #[serde(default, flatten)]
    pub layouts: DegreeLayouts,
}

const PI: f64 = std::f64::consts::PI;

impl RunSpec {
    fn sequential(
        case: u8,
        sigma: SigmaLevel,
        parametrisation: ParametrisationKind,
        layouts: &DegreeLayouts,
    ) -> Self {
        Self {
            case,
            sigma,
            no_sequencing_seeds: None,
            joint_rate_radps: PI,
            parametrisation,
            layouts: layouts.clone(),
        }
    }

    /// The no-sequencing baseline with `seeds` seeds beside the sequential run `self`: the
    /// same layout, without the fallback layouts (the baseline plans one layout).
    fn no_sequencing(&self, seeds: usize) -> Self {
        Self {
            no_sequencing_seeds: Some(seeds),
            layouts: self.layouts.first_only(),
            ..self.clone()
        }
    }

    /// File stem, e.g. `case1-medium-seq`, `case1-medium-noseq`, `case1-medium-seq-rate4.71`,
    /// `case1-medium-seq-flat`, `case1-medium-seq-d777777555-f888888555-shortest` (degrees,
    /// each fallback layout, the choice when it is `shortest`).
    pub fn id(&self) -> String {
        let method = if self.no_sequencing_seeds.is_some() {
            "noseq"
        } else {
            "seq"
        };
        let mut id = format!("case{}-{}-{method}", self.case, self.sigma.name());
        if (self.joint_rate_radps - PI).abs() > 1e-9 {
            write!(id, "-rate{:.2}", self.joint_rate_radps).expect("writing to a String");
        }
        if self.parametrisation == ParametrisationKind::Flat {
            id.push_str("-flat");
        }
        id.push_str(&self.layouts.suffix());
        id
    }

    /// The case's scenario at this run's sigma and joint-rate limit; with `sg_max_mps` the
    /// gripper-speed range is cut to what the models learned.
    fn scenario(&self, sg_max_mps: Option<f64>) -> Result<Scenario> {
        let path = Path::new(SCENARIOS).join(format!("case{}.toml", self.case));
        let mut s = Scenario::from_file(&path)
            .with_context(|| format!("loading scenario {}", path.display()))?;
        let (r, phi) = self.sigma.values();
        s.uncertainty.sigma_r_m = r;
        s.uncertainty.sigma_phi_rad = phi;
        s.limits.joint_rate_radps = self.joint_rate_radps;
        s.parametrisation.kind = self.parametrisation;
        self.layouts.apply(&mut s.parametrisation);
        if let Some(max) = sg_max_mps {
            s.limits.sg_range_mps[1] = s.limits.sg_range_mps[1].min(max);
        }
        s.validate()
            .with_context(|| format!("scenario of run {}", self.id()))?;
        Ok(s)
    }
}

/// What one run left in `runs/<id>.json`.
#[derive(Debug, Serialize, Deserialize)]
pub struct RunResult {
    /// Hash of the scenario, model file, method, verification settings and the binary: a rerun
    /// with the same hash reuses this result.
    pub input_hash: String,
    pub spec: RunSpec,
    pub planned: bool,
    /// Why there is no plan (infeasible, a stage that failed, the independent check), or why a
    /// plan has no verification.
    pub reason: Option<String>,
    pub summary: Option<PlanSummary>,
    pub seeds: Option<SeedTally>,
    pub verification: Option<VerificationReport>,
    /// The trajectory file, relative to the output directory.
    pub trajectory: Option<PathBuf>,
    /// Each degree layout's attempt, when the run has fallback layouts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degree_attempts: Option<Vec<DegreeAttempt>>,
    pub elapsed_s: f64,
}

struct Budgets {
    models: fn(sim::BuiltinPart) -> Result<ModelRecipe>,
    /// Upper S_g limit of the plans (the quick models' grid ends at 0.4 m/s).
    sg_max_mps: Option<f64>,
    seeds: usize,
    rollouts: usize,
    fig3_sg: &'static str,
    fig3_sc: &'static str,
    fig3_rollouts: usize,
}

/// The runs of the paper's experiments for `cases`: Tables I-III (medium sigma, both
/// methods), Table IV (low and high sigma, cases 1, 4, 6), Fig. 5 (case 1, joint rates 3 pi
/// and pi/2).
pub fn runs_for(
    cases: &[u8],
    seeds: usize,
    parametrisation: ParametrisationKind,
    layouts: &DegreeLayouts,
) -> Vec<RunSpec> {
    let seq = |c: u8, level| RunSpec::sequential(c, level, parametrisation, layouts);
    let mut runs = Vec::new();
    for &c in cases {
        runs.push(seq(c, SigmaLevel::Medium));
        runs.push(seq(c, SigmaLevel::Medium).no_sequencing(seeds));
    }
    for &c in cases.iter().filter(|c| [1, 4, 6].contains(*c)) {
        runs.push(seq(c, SigmaLevel::Low));
        runs.push(seq(c, SigmaLevel::High));
    }
    if cases.contains(&1) {
        for rate in [3.0 * PI, PI / 2.0] {
            runs.push(RunSpec {
                joint_rate_radps: rate,
                ..seq(1, SigmaLevel::Medium)
            });
        }
    }
    runs
}

fn part_of(case: u8) -> PartKind {
    match case {
        1 | 6 => PartKind::P1,
        2 | 4 => PartKind::P2,
        _ => PartKind::P3,
    }
}

pub fn run(args: ReproduceArgs) -> Result<()> {
    let started = Instant::now();
    let mut cases = args.cases.clone();
    cases.sort_unstable();
    cases.dedup();
    if let Some(bad) = cases.iter().find(|c| !(1..=6).contains(*c)) {
        bail!("--cases contains {bad}: allowed 1 to 6");
    }
    if args.seeds == Some(0) || args.rollouts == Some(0) {
        bail!("--seeds and --rollouts must be >= 1");
    }
    let budgets = if args.quick {
        Budgets {
            models: ModelRecipe::quick,
            sg_max_mps: Some(ModelRecipe::quick(sim::BuiltinPart::P1)?.sg_max_mps()),
            seeds: args.seeds.unwrap_or(2),
            rollouts: args.rollouts.unwrap_or(200),
            fig3_sg: "0.1:0.4:0.3",
            fig3_sc: "0.15",
            fig3_rollouts: 200,
        }
    } else {
        Budgets {
            models: ModelRecipe::standard,
            sg_max_mps: None,
            seeds: args.seeds.unwrap_or(5),
            rollouts: args.rollouts.unwrap_or(1000),
            fig3_sg: "0.1:1.2:0.1",
            fig3_sc: "0.09:0.15:0.06",
            fig3_rollouts: 1000,
        }
    };
    // Every run's scenario is validated before the models are built (minutes): a degree
    // layout out of range, or given with the flat parametrisation, is named at once.
    let layouts = args.degrees.layouts()?;
    let runs = runs_for(&cases, budgets.seeds, args.parametrisation(), &layouts);
    for spec in &runs {
        spec.scenario(budgets.sg_max_mps)?;
    }
    let out = &args.out;
    std::fs::create_dir_all(out.join("runs"))
        .with_context(|| format!("creating {}", out.join("runs").display()))?;

    // 1. Models of the parts the chosen cases need (and P1 for Fig. 3).
    let mut parts: Vec<PartKind> = cases.iter().map(|&c| part_of(c)).collect();
    parts.push(PartKind::P1);
    parts.sort_by_key(|p| format!("{p:?}"));
    parts.dedup();
    let mut models: BTreeMap<String, PathBuf> = BTreeMap::new();
    let mut grid_box = ((0.0, 0.0), (0.0, 0.0));
    for &part in &parts {
        let recipe = (budgets.models)(verify::builtin_part(part))?;
        let g = &recipe.spec.grid;
        let span = |v: &[f64]| (v[0], v[v.len() - 1]);
        grid_box = (span(&g.sg_mps), span(&g.sc_mps));
        models.insert(format!("{part:?}"), recipe.ensure(&out.join("models"))?);
    }
    let model_of = |part: PartKind| models[&format!("{part:?}")].clone();

    // 2. rho_sigma surfaces for every (part, sigma) a run needs.
    let mut needed: Vec<(PartKind, SigmaLevel)> =
        runs.iter().map(|r| (part_of(r.case), r.sigma)).collect();
    needed.sort_by_key(|(p, s)| (format!("{p:?}"), *s));
    needed.dedup();
    let verify_settings = VerifySettings {
        rollouts: budgets.rollouts,
        ..VerifySettings::default()
    };
    if let Some(id) = &args.worker_run {
        let Some(spec) = runs.iter().find(|r| r.id() == *id) else {
            bail!("--worker-run {id}: no such run among the chosen cases");
        };
        let part = part_of(spec.case);
        let surface = cached_surface(out, &model_of(part), part, spec.sigma)?;
        run_one(
            spec,
            budgets.sg_max_mps,
            Arc::new(surface),
            &model_of(part),
            &verify_settings,
            out,
        )?;
        return Ok(());
    }
    let surfaces: BTreeMap<(String, SigmaLevel), Arc<LearnedSurface>> = needed
        .par_iter()
        .map(|&(part, level)| {
            let s = cached_surface(out, &model_of(part), part, level)?;
            Ok(((format!("{part:?}"), level), Arc::new(s)))
        })
        .collect::<Result<_>>()?;

    // 3. The planning runs, each resumable, each in a worker process, one per core at a time.
    let bar = ProgressBar::new(runs.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} plans {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(500));
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    let results: Vec<RunResult> =
        run_costliest_first(&runs, workers, expected_cost, |spec| -> Result<RunResult> {
            let key = run_key(
                spec,
                budgets.sg_max_mps,
                &model_of(part_of(spec.case)),
                &verify_settings,
            )?;
            let r = match cached_run(out, spec, &key) {
                Some(r) => Ok(r),
                None => run_in_worker(&args, spec, &key, out),
            };
            bar.inc(1);
            bar.set_message(format!("(last: {})", spec.id()));
            r
        })
        .into_iter()
        .collect::<Result<_>>()?;
    bar.finish_and_clear();
    let by_id: BTreeMap<String, &RunResult> = results.iter().map(|r| (r.spec.id(), r)).collect();
    let ours = |spec: &RunSpec| -> Ours {
        match by_id.get(&spec.id()) {
            None => Ours::NotRun,
            Some(r) => match r.summary.as_ref().and_then(|s| s.metrics.as_ref()) {
                Some(m) if r.planned => Ours::Planned(m),
                _ => Ours::Failed,
            },
        }
    };

    // 4. Tables.
    let seq = |c: u8, level| RunSpec::sequential(c, level, args.parametrisation(), &layouts);
    let noseq = |c: u8| seq(c, SigmaLevel::Medium).no_sequencing(budgets.seeds);
    let medium: [(Ours, Ours); 6] = std::array::from_fn(|i| {
        let c = i as u8 + 1;
        (ours(&seq(c, SigmaLevel::Medium)), ours(&noseq(c)))
    });
    let iv: [(Ours, Ours); 3] = std::array::from_fn(|i| {
        let c = [1, 4, 6][i];
        (
            ours(&seq(c, SigmaLevel::Low)),
            ours(&seq(c, SigmaLevel::High)),
        )
    });
    // The tables' parametrisation column names the degree layouts too (`paper-d999999555`).
    let parametrisation = format!("{}{}", args.parametrisation, layouts.suffix());
    let mut tables: Vec<Table> = tables_i_to_iii(&medium, &parametrisation)
        .into_iter()
        .collect();
    tables.push(table_iv(&iv, &parametrisation));
    tables.push(verification_table(&runs, &by_id));
    for t in &tables {
        t.write_csv(&out.join(format!("{}.csv", t.name)))?;
    }

    // 5. Figures.
    let mut figures: Vec<(String, String)> = Vec::new();
    for &c in &cases {
        let spec = seq(c, SigmaLevel::Medium);
        if let Some(file) = trajectory_of(by_id.get(&spec.id()).copied(), out)? {
            let png = format!("case{c}_topdown.png");
            draw_topdown(
                &out.join(&png),
                &file,
                &format!("case {c}, medium sigma, sequential"),
            )?;
            figures.push((format!("Top-down view, case {c}"), png));
        }
    }
    if cases.contains(&1) {
        let robot = robot::RobotModel::builtin();
        let mut profiles = Vec::new();
        for (rate, label) in [(3.0 * PI, "3 pi"), (PI / 2.0, "pi/2")] {
            let spec = RunSpec {
                joint_rate_radps: rate,
                ..seq(1, SigmaLevel::Medium)
            };
            if let Some(file) = trajectory_of(by_id.get(&spec.id()).copied(), out)? {
                let p = SpeedProfile::from_trajectory(
                    &format!("case 1, joint rate limit {label} rad/s"),
                    &file,
                    &robot,
                );
                write_atomically(
                    &out.join(format!("fig5_{}.csv", spec.id())),
                    p.to_csv().as_bytes(),
                )?;
                profiles.push(p);
            }
        }
        if !profiles.is_empty() {
            draw_speed_profiles(&out.join("fig5.png"), &profiles)?;
            figures.push((
                "Fig. 5: base and gripper speed, case 1, joint rate limits 3 pi and pi/2 rad/s"
                    .into(),
                "fig5.png".into(),
            ));
        }
    }
    for ((part, level), surface) in &surfaces {
        let marks: Vec<(f64, f64)> = results
            .iter()
            .filter(|r| format!("{:?}", part_of(r.spec.case)) == *part && r.spec.sigma == *level)
            .filter_map(|r| r.summary.as_ref()?.metrics.as_ref())
            .map(|m| (m.sg_mps, m.sc_mps))
            .collect();
        let png = format!("surface_{part}_{}.png", level.name());
        let (r, phi) = level.values();
        draw_surface(
            &out.join(&png),
            &format!(
                "rho_sigma(S_g, S_c), part {part}, {} sigma ({:.0} mm, {:.0} deg)",
                level.name(),
                r * 1e3,
                phi.to_degrees()
            ),
            surface.as_ref(),
            grid_box.0,
            grid_box.1,
            0.96,
            &marks,
        )?;
        figures.push((format!("rho_sigma, {part}, {} sigma", level.name()), png));
    }
    let fig3 = fig3(out, &model_of(PartKind::P1), &budgets)?;
    for (level, png) in &fig3 {
        figures.push((
            format!("Fig. 3: active learning vs extensive sampling, P1, {level} sigma"),
            png.clone(),
        ));
    }

    // 6. Report.
    let elapsed_s = started.elapsed().as_secs_f64();
    let report = report_markdown(&args, &models, &tables, &results, &figures, elapsed_s);
    write_atomically(&out.join("report.md"), report.as_bytes())?;
    let summary = serde_json::json!({
        "quick": args.quick,
        "parametrisation": args.parametrisation,
        "cases": cases,
        "elapsed_s": elapsed_s,
        "models": models,
        "tables": tables.iter().map(|t| t.name).collect::<Vec<_>>(),
        "figures": figures.iter().map(|f| &f.1).collect::<Vec<_>>(),
        "runs": results.iter().map(|r| serde_json::json!({
            "id": r.spec.id(),
            "planned": r.planned,
            "reason": r.reason,
            "check_passed": r.summary.as_ref().map(|s| s.check_passed),
            "verification": r.verification,
        })).collect::<Vec<_>>(),
    });
    write_atomically(
        &out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    println!(
        "reproduced {} runs ({} planned) in {:.0} s; report {}",
        results.len(),
        results.iter().filter(|r| r.planned).count(),
        elapsed_s,
        out.join("report.md").display()
    );
    Ok(())
}

/// A run's scenario and the hash of everything its result depends on.
struct RunKey {
    scenario: Scenario,
    input_hash: String,
}

fn run_key(
    spec: &RunSpec,
    sg_max_mps: Option<f64>,
    model: &Path,
    settings: &VerifySettings,
) -> Result<RunKey> {
    let scenario = spec.scenario(sg_max_mps)?;
    let model_name = model
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let input_hash = content_hash(format!(
        "{}\n{model_name}\n{:?}\n{}\n{}",
        scenario.to_toml_string(),
        spec.no_sequencing_seeds,
        serde_json::to_string(settings)?,
        binary_fingerprint()
    ));
    Ok(RunKey {
        scenario,
        input_hash,
    })
}

/// What a run is expected to cost relative to the others, for the order the queue starts them
/// in: the no-sequencing runs (149-211 s each in the full run of session 9) before the
/// sequential ones (49-122 s), the high-sigma runs last (infeasible from their surfaces in
/// 0.1 s in every full run so far; a feasible one would only end the queue later).
fn expected_cost(spec: &RunSpec) -> f64 {
    match (spec.no_sequencing_seeds, spec.sigma) {
        (Some(seeds), _) => 1.0 + seeds as f64,
        (None, SigmaLevel::High) => 0.0,
        (None, _) => 1.0,
    }
}

fn result_path(out: &Path, spec: &RunSpec) -> PathBuf {
    out.join("runs").join(format!("{}.json", spec.id()))
}

/// The run's result file when it was written for the same inputs.
fn cached_run(out: &Path, spec: &RunSpec, key: &RunKey) -> Option<RunResult> {
    let text = std::fs::read_to_string(result_path(out, spec)).ok()?;
    serde_json::from_str::<RunResult>(&text)
        .ok()
        .filter(|old| old.input_hash == key.input_hash)
}

/// Runs `spec` in a worker process (log in `runs/<id>.log`) and reads the result it wrote. A
/// worker that fails or dies is a failed row, not written, so a rerun tries it again.
fn run_in_worker(
    args: &ReproduceArgs,
    spec: &RunSpec,
    key: &RunKey,
    out: &Path,
) -> Result<RunResult> {
    let started = Instant::now();
    let id = spec.id();
    let log_path = out.join("runs").join(format!("{id}.log"));
    let log = std::fs::File::create(&log_path)
        .with_context(|| format!("creating {}", log_path.display()))?;
    let status = args
        .worker_command(&id)?
        .stdin(std::process::Stdio::null())
        .stdout(log.try_clone().context("sharing the worker log")?)
        .stderr(log)
        .status()
        .with_context(|| format!("starting the worker of run {id}"))?;
    if let Some(r) = cached_run(out, spec, key).filter(|_| status.success()) {
        return Ok(r);
    }
    let tail = std::fs::read_to_string(&log_path).unwrap_or_default();
    let last = tail
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("");
    Ok(RunResult {
        input_hash: key.input_hash.clone(),
        spec: spec.clone(),
        planned: false,
        reason: Some(format!(
            "the worker process of the run ended with {status} without a result ({}: {last})",
            log_path.display()
        )),
        summary: None,
        seeds: None,
        verification: None,
        trajectory: None,
        degree_attempts: None,
        elapsed_s: started.elapsed().as_secs_f64(),
    })
}

/// Plans, verifies and records one run (in the worker process), or reuses its result file
/// when its inputs are unchanged.
fn run_one(
    spec: &RunSpec,
    sg_max_mps: Option<f64>,
    surface: Arc<dyn SuccessProbability>,
    model: &Path,
    settings: &VerifySettings,
    out: &Path,
) -> Result<RunResult> {
    let started = Instant::now();
    let key = run_key(spec, sg_max_mps, model, settings)?;
    if let Some(old) = cached_run(out, spec, &key) {
        return Ok(old);
    }
    let RunKey {
        scenario,
        input_hash,
    } = key;
    let id = spec.id();
    let result_path = result_path(out, spec);
    let method = match spec.no_sequencing_seeds {
        None => Method::Sequential,
        Some(n) => Method::NoSequencing(n),
    };
    let ScenarioRun {
        planned,
        seeds,
        degree_attempts,
    } = plan_scenario(scenario, surface, method, &ProgressBar::hidden())
        .with_context(|| format!("run {id}"))?;
    let result = match planned {
        Planned::Plan(file) => {
            let rel = PathBuf::from("runs").join(format!("{id}.traj.json"));
            let path = out.join(&rel);
            write_trajectory(&path, &file)?;
            // A plan whose replay cannot run (a validation the plan fails) is a row that says
            // so, not the end of the whole reproduction.
            let (verification, reason) = match verify::verify_file(&file, &path, settings, &|| {}) {
                Ok(v) => (Some(v), None),
                Err(e) => {
                    tracing::warn!("run {id}: verification failed: {e:#}");
                    (None, Some(format!("verification failed: {e:#}")))
                }
            };
            RunResult {
                input_hash,
                spec: spec.clone(),
                planned: true,
                reason,
                summary: Some(file.summary.clone()),
                seeds,
                verification,
                trajectory: Some(rel),
                degree_attempts,
                elapsed_s: started.elapsed().as_secs_f64(),
            }
        }
        Planned::Failed { summary, reason } => RunResult {
            input_hash,
            spec: spec.clone(),
            planned: false,
            reason: Some(reason),
            summary: summary.map(|s| *s),
            seeds,
            verification: None,
            trajectory: None,
            degree_attempts,
            elapsed_s: started.elapsed().as_secs_f64(),
        },
    };
    write_atomically(
        &result_path,
        serde_json::to_string_pretty(&result)?.as_bytes(),
    )
    .with_context(|| format!("writing {}", result_path.display()))?;
    Ok(result)
}

/// The rho_sigma surface of `model` at `level`, fitted once per model, sigma and binary and
/// kept in `surfaces/` for the worker processes and reruns.
fn cached_surface(
    out: &Path,
    model: &Path,
    part: PartKind,
    level: SigmaLevel,
) -> Result<LearnedSurface> {
    let (r, phi) = level.values();
    let file = surface_cache_file(&out.join("surfaces"), model, r, phi)?;
    LearnedSurface::load_cached(model, part, r, phi, Some(&file))
}

fn trajectory_of(
    r: Option<&RunResult>,
    out: &Path,
) -> Result<Option<plan::output::TrajectoryFile>> {
    match r.and_then(|r| r.trajectory.as_ref()) {
        None => Ok(None),
        Some(rel) => Ok(Some(verify::load_trajectory_file(&out.join(rel))?)),
    }
}

/// The verification of every run: measured success rate and its interval beside rho.
fn verification_table(runs: &[RunSpec], by_id: &BTreeMap<String, &RunResult>) -> Table {
    let rows = runs
        .iter()
        .map(|spec| {
            let id = spec.id();
            let r = by_id.get(&id);
            let v = r.and_then(|r| r.verification.as_ref());
            let mut row = vec![id.clone()];
            match (r, v) {
                (Some(_), Some(v)) => row.extend([
                    "planned".to_string(),
                    format!("{:.4}", v.rho),
                    format!("{:.3}", v.success_rate),
                    format!("{:.3}", v.ci_low),
                    format!("{:.3}", v.ci_high),
                    v.rollouts.to_string(),
                    v.rho_consistent.to_string(),
                    v.gamma_met.to_string(),
                    v.gamma_within_interval.to_string(),
                ]),
                (Some(r), None) => {
                    row.push(format!(
                        "failed: {}",
                        r.reason.clone().unwrap_or_default().replace('|', "/")
                    ));
                    row.extend(std::iter::repeat_n(String::new(), 8));
                }
                (None, _) => {
                    row.push("not run".into());
                    row.extend(std::iter::repeat_n(String::new(), 8));
                }
            }
            row
        })
        .collect();
    Table {
        name: "verification",
        title: "Verification in physics: measured success rate (Wilson 95% interval) beside rho",
        header: [
            "run",
            "status",
            "rho",
            "success rate",
            "ci low",
            "ci high",
            "rollouts",
            "rho not above interval",
            "rate >= gamma",
            "gamma within interval",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect(),
        rows,
    }
}

/// Fig. 3 for low and high sigma on P1 (resumed from its JSON when present).
fn fig3(out: &Path, model: &Path, b: &Budgets) -> Result<Vec<(String, String)>> {
    let mut pngs = Vec::new();
    for (level, (r_mm, phi_deg)) in [("low", (2.0, 5.0)), ("high", (12.0, 15.0))] {
        let png = format!("fig3_{level}.png");
        let json = out.join(format!("fig3_{level}.json"));
        let key = content_hash(format!(
            "{}|{}|{}|{}",
            model.display(),
            b.fig3_sg,
            b.fig3_sc,
            b.fig3_rollouts
        ));
        let done = std::fs::read_to_string(&json)
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .is_some_and(|v| v["input_hash"] == key.as_str())
            && out.join(&png).exists();
        if !done {
            let report = sampling_report(&SamplingArgs {
                model: model.to_path_buf(),
                sigma_r_mm: r_mm,
                sigma_phi_deg: phi_deg,
                rollouts: b.fig3_rollouts,
                sg: Some(b.fig3_sg.into()),
                sc: Some(b.fig3_sc.into()),
                png: Some(out.join(&png)),
                samples: 100_000,
                seed: 7,
                json: true,
            })?;
            let mut v = serde_json::to_value(&report)?;
            v["input_hash"] = key.into();
            write_atomically(&json, serde_json::to_string_pretty(&v)?.as_bytes())?;
        }
        pngs.push((level.to_string(), png));
    }
    Ok(pngs)
}

fn report_markdown(
    args: &ReproduceArgs,
    models: &BTreeMap<String, PathBuf>,
    tables: &[Table],
    results: &[RunResult],
    figures: &[(String, String)],
    elapsed_s: f64,
) -> String {
    let mut md = String::from("# Reproduction of Thakar et al. (ICRA 2019), Sec. VI\n\n");
    let _ = writeln!(
        md,
        "Command: `movegrasp reproduce --out {} {}`; {} runs, {} planned; this invocation took {:.0} s (runs reused from an earlier invocation keep their own times in `runs/`).\n",
        args.out.display(),
        args.options().join(" "),
        results.len(),
        results.iter().filter(|r| r.planned).count(),
        elapsed_s
    );
    if args.quick {
        md.push_str("**--quick**: models on 12 (S_g, S_c) pairs (S_g 0.1-0.4 m/s, S_c 0.09-0.15 m/s) instead of 60, plans limited to S_g <= 0.4 m/s, 2 no-sequencing seeds, 200 verification rollouts: a smoke test of the pipeline, not the reproduction.\n\n");
    }
    md.push_str("Models (content-hashed file names):\n\n");
    for (part, path) in models {
        let _ = writeln!(md, "- {part}: `{}`", path.display());
    }
    md.push('\n');
    for t in tables {
        md.push_str(&t.markdown());
        let _ = writeln!(md, "\n(CSV: `{}.csv`)\n", t.name);
    }
    let failed: Vec<&RunResult> = results
        .iter()
        .filter(|r| !r.planned || r.verification.is_none())
        .collect();
    if !failed.is_empty() {
        md.push_str("## Runs without a plan or without its verification\n\n");
        for r in failed {
            let _ = writeln!(
                md,
                "- {}: {}",
                r.spec.id(),
                r.reason.as_deref().unwrap_or("-")
            );
        }
        md.push('\n');
    }
    let with_layouts: Vec<(&RunResult, &Vec<DegreeAttempt>)> = results
        .iter()
        .filter_map(|r| Some((r, r.degree_attempts.as_ref()?)))
        .collect();
    if !with_layouts.is_empty() {
        md.push_str("## Degree layouts of the sequential runs\n\n");
        md.push_str("Each layout tried, in order (degrees of x, y, phi, theta_1..theta_6): T of its plan or no plan, and its planning time.\n\n");
        for (r, attempts) in with_layouts {
            let tried: Vec<String> = attempts
                .iter()
                .map(|a| {
                    let t = match (a.succeeded, a.duration_s) {
                        (true, Some(t)) => format!("T {t:.2} s"),
                        _ => "no plan".to_string(),
                    };
                    format!("{:?}: {t}, {:.0} s", a.degrees, a.solve_time_s)
                })
                .collect();
            let _ = writeln!(md, "- {}: {}", r.spec.id(), tried.join("; "));
        }
        md.push('\n');
    }
    md.push_str("## Figures\n\n");
    for (title, png) in figures {
        let _ = writeln!(md, "### {title}\n\n![{title}]({png})\n");
    }
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use plan::scenario::DegreeChoice;

    const RAISED: [usize; 9] = [7, 7, 7, 7, 7, 7, 5, 5, 5];
    const HIGHER: [usize; 9] = [8, 8, 8, 8, 8, 8, 5, 5, 5];

    fn layouts() -> DegreeLayouts {
        DegreeLayouts {
            degrees: Some(RAISED),
            fallback_degrees: vec![HIGHER],
            degree_choice: Some(DegreeChoice::Shortest),
        }
    }

    /// The sequential runs plan the layouts with their fallback; the no-sequencing baseline
    /// plans the first layout alone; each combination has a file name of its own.
    #[test]
    fn runs_carry_the_degree_layouts_into_their_scenarios() {
        let runs = runs_for(&[1, 2], 3, ParametrisationKind::Paper, &layouts());
        let mut ids: Vec<String> = runs.iter().map(RunSpec::id).collect();
        assert!(ids.contains(&"case1-medium-seq-d777777555-f888888555-shortest".to_string()));
        assert!(ids.contains(&"case2-medium-noseq-d777777555".to_string()));
        let n = ids.len();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), n, "run ids are unique");
        for spec in &runs {
            let p = spec.scenario(None).unwrap().parametrisation;
            assert_eq!(p.degrees, Some(RAISED));
            if spec.no_sequencing_seeds.is_some() {
                assert!(p.fallback_degrees.is_empty());
                assert_eq!(p.degree_choice, DegreeChoice::FirstPlan);
            } else {
                assert_eq!(p.fallback_degrees, vec![HIGHER]);
                assert_eq!(p.degree_choice, DegreeChoice::Shortest);
            }
        }
        let plain = RunSpec::sequential(
            1,
            SigmaLevel::Medium,
            ParametrisationKind::Paper,
            &DegreeLayouts::default(),
        );
        assert_eq!(plain.id(), "case1-medium-seq");
        assert_eq!(layouts().suffix(), "-d777777555-f888888555-shortest");
        assert_ne!(
            plain.scenario(None).unwrap().to_toml_string(),
            runs[0].scenario(None).unwrap().to_toml_string(),
            "the layouts change the run's input hash"
        );
    }

    /// Run files written before the layouts existed load as runs of the case file's degrees,
    /// and such a run is written back without layout fields.
    #[test]
    fn run_specs_without_layouts_round_trip() {
        let old = r#"{"case":4,"sigma":"high","no_sequencing_seeds":null,"joint_rate_radps":3.141592653589793,"parametrisation":"paper"}"#;
        let spec: RunSpec = serde_json::from_str(old).unwrap();
        assert_eq!(spec.layouts, DegreeLayouts::default());
        assert_eq!(spec.id(), "case4-high-seq");
        let back = serde_json::to_value(&spec).unwrap();
        assert_eq!(
            back,
            serde_json::from_str::<serde_json::Value>(old).unwrap()
        );
        let with = RunSpec::sequential(4, SigmaLevel::High, ParametrisationKind::Paper, &layouts());
        let text = serde_json::to_string(&with).unwrap();
        assert_eq!(serde_json::from_str::<RunSpec>(&text).unwrap(), with);
    }
}
