//! `movegrasp tradeoff`: trajectory time against the required success probability gamma, the
//! curve a user reads to choose gamma. Each gamma is one full plan of the scenario (the five
//! stages, STOMP and the independent check); each finished gamma is a file of its own, so an
//! interrupted sweep resumes where it stopped.
//!
//! A plan whose rho exceeds the gamma it was asked for also serves every gamma up to its rho, so
//! besides each gamma's own plan the report gives the envelope T*(gamma) = min T over the plans
//! with rho >= gamma: monotone by construction, and the time a user can actually have at that
//! gamma from this sweep. The raw per-gamma times need not be monotone: each is a local optimum
//! of a non-convex programme.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use plan::kinematics::Kinematics;
use plan::output::write_atomically;
use plan::{PlanningProblem, Scenario};
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use crate::learn_cmd::parse_axis;
use crate::pipeline::{
    binary_fingerprint, content_hash, plan_scenario, write_trajectory, Method, Planned,
};
use crate::planner_args::ScenarioArgs;

#[derive(clap::Args)]
pub struct TradeoffArgs {
    #[command(flatten)]
    scenario: ScenarioArgs,
    /// Required success probabilities: START:STOP:STEP (inclusive) or one value, each in (0, 1).
    #[arg(long, default_value = "0.80:0.99:0.01")]
    gammas: String,
    /// Output directory (created): points/ holds one file per finished gamma (a rerun with the
    /// same inputs reuses them), trajectories/ the plans, tradeoff.{csv,png,json} the curve.
    #[arg(long)]
    out: PathBuf,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
}

/// How the plan for one gamma ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    /// Every stage converged and the independent check passed.
    Planned,
    /// Refused before any solve: gamma is above the best rho any admissible speeds give.
    Infeasible,
    /// A stage did not converge or the independent check failed.
    Failed,
}

/// One gamma of the sweep, as `points/gamma-<gamma>.json` holds it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TradeoffPoint {
    /// Hash of the scenario at this gamma, the model file's bytes and the binary: a rerun with
    /// the same hash reuses this point.
    pub input_hash: String,
    pub gamma: f64,
    pub status: PointStatus,
    /// Why there is no plan.
    pub reason: Option<String>,
    pub duration_s: Option<f64>,
    pub t1_s: Option<f64>,
    pub t2_s: Option<f64>,
    pub sg_mps: Option<f64>,
    pub sc_mps: Option<f64>,
    pub rho: Option<f64>,
    /// Planner CPU time of the solves (the summary's `solve_time_s`; with fallback degree
    /// layouts, the sum over the layouts planned).
    pub solve_time_s: Option<f64>,
    /// Each degree layout's attempt at this gamma, when the scenario lists fallback layouts
    /// (`parametrisation.fallback_degrees`): the plan comes from the layout that
    /// `parametrisation.degree_choice` picks, as with `movegrasp plan`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degree_attempts: Option<Vec<plan::degree_fallback::DegreeAttempt>>,
    /// Wall time of this point, planning and writing.
    pub elapsed_s: f64,
    /// The plan's trajectory file, relative to the output directory.
    pub trajectory: Option<PathBuf>,
}

/// The envelope at one gamma: the fastest plan of the sweep whose rho reaches it.
#[derive(Clone, Debug, Serialize)]
pub struct EnvelopePoint {
    pub gamma: f64,
    pub duration_s: f64,
    /// The gamma whose plan gives this time.
    pub from_gamma: f64,
}

#[derive(Serialize)]
struct Report<'a> {
    scenario: &'a str,
    parametrisation: &'a str,
    probability_model: String,
    /// The best rho any admissible (S_g, S_c) reaches: gammas above it are infeasible.
    best_probability: f64,
    /// The least time to drive the base's shortest route through the grasping area within
    /// its speed (and acceleration) limit (s; `plan::lower_bound`).
    lower_bound_s: Option<f64>,
    points: &'a [TradeoffPoint],
    envelope: &'a [EnvelopePoint],
    /// Pairs (lower gamma, higher gamma) whose own plans are faster at the higher gamma.
    non_monotone: Vec<(f64, f64)>,
    elapsed_s: f64,
}

pub fn run(args: TradeoffArgs) -> Result<()> {
    let started = Instant::now();
    let scenario = args.scenario.load()?;
    let gammas = parse_gammas(&args.gammas)?;
    let probability = args.scenario.probability(&scenario)?;
    let model_hash = match &args.scenario.model {
        Some(path) => content_hash(
            std::fs::read(path).with_context(|| format!("reading model {}", path.display()))?,
        ),
        None => "stand-in".to_string(),
    };
    let best_probability = PlanningProblem::best_reachable_rho(&scenario, probability.as_ref());
    let lower_bound_s = lower_bound(&scenario, &probability, best_probability)?;
    for dir in ["points", "trajectories"] {
        std::fs::create_dir_all(args.out.join(dir))
            .with_context(|| format!("creating {}", args.out.join(dir).display()))?;
    }

    let bar = ProgressBar::new(gammas.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} gammas {msg}")
            .expect("template"),
    );
    let mut points = Vec::with_capacity(gammas.len());
    for &gamma in &gammas {
        bar.set_message(format!("planning gamma {gamma:.3}"));
        let mut at_gamma = scenario.clone();
        at_gamma.uncertainty.gamma = gamma;
        let point = plan_point(at_gamma, &model_hash, &probability, &args.out)?;
        bar.set_message(match point.duration_s {
            Some(t) => format!("gamma {gamma:.3}: T {t:.2} s"),
            None => format!("gamma {gamma:.3}: {:?}", point.status),
        });
        points.push(point);
        bar.inc(1);
    }
    bar.finish_and_clear();

    let envelope = envelope(&points);
    let parametrisation = match scenario.parametrisation.kind {
        plan::scenario::ParametrisationKind::Paper => "paper",
        plan::scenario::ParametrisationKind::Flat => "flat",
    };
    let report = Report {
        scenario: &scenario.name,
        parametrisation,
        probability_model: probability.describe(),
        best_probability,
        lower_bound_s,
        points: &points,
        envelope: &envelope,
        non_monotone: non_monotone(&points),
        elapsed_s: started.elapsed().as_secs_f64(),
    };
    write_atomically(
        &args.out.join("tradeoff.csv"),
        to_csv(&points, &envelope).as_bytes(),
    )?;
    draw(
        &args.out.join("tradeoff.png"),
        &report,
        &format!("{} ({parametrisation})", scenario.name),
    )?;
    let json = serde_json::to_string_pretty(&report)?;
    write_atomically(&args.out.join("tradeoff.json"), json.as_bytes())?;
    if args.json {
        println!("{json}");
    } else {
        print_human(&report, &args.out);
    }
    if points.iter().all(|p| p.status != PointStatus::Planned) {
        bail!("no gamma of the sweep gave a plan");
    }
    Ok(())
}

/// The gammas of `--gammas`, each validated to lie in (0, 1), with distinct file names.
fn parse_gammas(text: &str) -> Result<Vec<f64>> {
    let gammas = parse_axis("gammas", text)?;
    for &g in &gammas {
        if !(g > 0.0 && g < 1.0) {
            bail!("--gammas {text}: gamma = {g} is out of range: allowed 0 < gamma < 1");
        }
    }
    let names: std::collections::BTreeSet<String> = gammas.iter().map(|&g| point_name(g)).collect();
    if names.len() != gammas.len() {
        bail!("--gammas {text}: gammas closer than 0.001 (the point files' resolution)");
    }
    Ok(gammas)
}

fn point_name(gamma: f64) -> String {
    format!("gamma-{gamma:.3}")
}

/// The physical lower bound on T (independent of gamma), from the problem at a feasible gamma.
fn lower_bound(
    scenario: &Scenario,
    probability: &std::sync::Arc<dyn plan::probability::SuccessProbability>,
    best_probability: f64,
) -> Result<Option<f64>> {
    let mut s = scenario.clone();
    s.uncertainty.gamma = best_probability.min(s.uncertainty.gamma);
    let kinematics =
        Kinematics::for_scenario(&s.robot).context("loading the robot (scenario field robot)")?;
    let Ok(problem) = PlanningProblem::new(s, kinematics, probability.clone()) else {
        return Ok(None);
    };
    let bound = plan::lower_bound::for_problem(&problem);
    Ok(Some(bound.duration_s))
}

/// Plans one gamma, or reuses its point file when the inputs are the same.
fn plan_point(
    scenario: Scenario,
    model_hash: &str,
    probability: &std::sync::Arc<dyn plan::probability::SuccessProbability>,
    out: &Path,
) -> Result<TradeoffPoint> {
    let started = Instant::now();
    let gamma = scenario.uncertainty.gamma;
    let input_hash = content_hash(format!(
        "{}\n{model_hash}\n{}",
        scenario.to_toml_string(),
        binary_fingerprint()
    ));
    let name = point_name(gamma);
    let point_path = out.join("points").join(format!("{name}.json"));
    if let Ok(text) = std::fs::read_to_string(&point_path) {
        if let Ok(old) = serde_json::from_str::<TradeoffPoint>(&text) {
            if old.input_hash == input_hash {
                return Ok(old);
            }
        }
    }
    let run = plan_scenario(
        scenario,
        probability.clone(),
        Method::Sequential,
        &ProgressBar::hidden(),
    )
    .with_context(|| format!("planning at gamma {gamma}"))?;
    let layouts_solve_time_s = run
        .degree_attempts
        .as_ref()
        .map(|attempts| attempts.iter().map(|a| a.solve_time_s).sum::<f64>());
    let mut point = TradeoffPoint {
        input_hash,
        gamma,
        status: PointStatus::Failed,
        reason: None,
        duration_s: None,
        t1_s: None,
        t2_s: None,
        sg_mps: None,
        sc_mps: None,
        rho: None,
        solve_time_s: None,
        degree_attempts: run.degree_attempts,
        elapsed_s: 0.0,
        trajectory: None,
    };
    match run.planned {
        Planned::Plan(file) => {
            let rel = PathBuf::from("trajectories").join(format!("{name}.traj.json"));
            write_trajectory(&out.join(&rel), &file)?;
            let m = file
                .summary
                .metrics
                .as_ref()
                .context("a plan without metrics")?;
            point.status = PointStatus::Planned;
            point.duration_s = Some(m.duration_s);
            point.t1_s = Some(m.t1_s);
            point.t2_s = Some(m.t2_s);
            point.sg_mps = Some(m.sg_mps);
            point.sc_mps = Some(m.sc_mps);
            point.rho = Some(m.rho);
            point.solve_time_s = Some(layouts_solve_time_s.unwrap_or(file.summary.solve_time_s));
            point.trajectory = Some(rel);
        }
        Planned::Failed { summary, reason } => {
            point.status = if summary.is_none() && reason.starts_with("infeasible") {
                PointStatus::Infeasible
            } else {
                PointStatus::Failed
            };
            point.solve_time_s = layouts_solve_time_s.or(summary.as_ref().map(|s| s.solve_time_s));
            point.reason = Some(reason);
        }
    }
    point.elapsed_s = started.elapsed().as_secs_f64();
    write_atomically(
        &point_path,
        serde_json::to_string_pretty(&point)?.as_bytes(),
    )
    .with_context(|| format!("writing {}", point_path.display()))?;
    Ok(point)
}

/// How far below gamma a plan's rho may sit and still count as reaching it: the solvers meet the
/// row rho >= gamma to their tolerance (measured: 0.96 - 1.0e-8), not to the last bit.
const RHO_TOLERANCE: f64 = 1e-6;

/// T*(gamma) at every swept gamma that some plan reaches.
pub fn envelope(points: &[TradeoffPoint]) -> Vec<EnvelopePoint> {
    let planned: Vec<(f64, f64, f64)> = points
        .iter()
        .filter_map(|p| Some((p.rho?, p.duration_s?, p.gamma)))
        .collect();
    points
        .iter()
        .filter_map(|p| {
            planned
                .iter()
                .filter(|(rho, _, _)| *rho >= p.gamma - RHO_TOLERANCE)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|&(_, t, from)| EnvelopePoint {
                    gamma: p.gamma,
                    duration_s: t,
                    from_gamma: from,
                })
        })
        .collect()
}

/// Pairs of planned gammas where the higher gamma's own plan is faster (by more than 1 ms).
fn non_monotone(points: &[TradeoffPoint]) -> Vec<(f64, f64)> {
    let planned: Vec<(f64, f64)> = points
        .iter()
        .filter_map(|p| Some((p.gamma, p.duration_s?)))
        .collect();
    let mut pairs = Vec::new();
    for (i, &(g_lo, t_lo)) in planned.iter().enumerate() {
        for &(g_hi, t_hi) in &planned[i + 1..] {
            if g_hi > g_lo && t_hi < t_lo - 1e-3 {
                pairs.push((g_lo, g_hi));
            }
        }
    }
    pairs
}

fn to_csv(points: &[TradeoffPoint], envelope: &[EnvelopePoint]) -> String {
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6}"));
    let mut out = String::from(
        "gamma,status,T_s,envelope_T_s,envelope_from_gamma,T1_s,T2_s,sg_mps,sc_mps,rho,solve_time_s,reason\n",
    );
    for p in points {
        let env = envelope.iter().find(|e| e.gamma == p.gamma);
        let reason = p
            .reason
            .as_deref()
            .unwrap_or("")
            .replace('"', "'")
            .replace('\n', " ");
        out.push_str(&format!(
            "{:.3},{},{},{},{},{},{},{},{},{},{},\"{reason}\"\n",
            p.gamma,
            serde_json::to_value(p.status)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_default(),
            opt(p.duration_s),
            opt(env.map(|e| e.duration_s)),
            env.map_or(String::new(), |e| format!("{:.3}", e.from_gamma)),
            opt(p.t1_s),
            opt(p.t2_s),
            opt(p.sg_mps),
            opt(p.sc_mps),
            opt(p.rho),
            opt(p.solve_time_s),
        ));
    }
    out
}

/// T against gamma: each gamma's own plan (dots), the envelope (line), failed gammas (crosses
/// on the axis), the infeasible range above the best rho (shaded) and the lower bound.
fn draw(path: &Path, report: &Report, title: &str) -> Result<()> {
    let tmp = path.with_extension("tmp.png");
    {
        let root = BitMapBackend::new(&tmp, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let g_min = report.points.iter().map(|p| p.gamma).fold(1.0, f64::min);
        let g_max = report.points.iter().map(|p| p.gamma).fold(0.0, f64::max);
        let pad = ((g_max - g_min) * 0.05).max(0.005);
        let (x0, x1) = (g_min - pad, g_max + pad);
        let t_max = report
            .points
            .iter()
            .filter_map(|p| p.duration_s)
            .chain(report.lower_bound_s)
            .fold(1.0, f64::max)
            // Headroom above the highest point for the legend.
            * 1.45;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(x0..x1, 0.0..t_max)?;
        chart
            .configure_mesh()
            .x_desc("required success probability gamma")
            .y_desc("trajectory time T (s)")
            .draw()?;
        if report.best_probability < x1 {
            let from = report.best_probability.max(x0);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(from, 0.0), (x1, t_max)],
                    RGBColor(230, 230, 230).filled(),
                )))?
                .label(format!(
                    "infeasible: gamma > best rho {:.3}",
                    report.best_probability
                ))
                .legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 5), (x + 15, y + 5)],
                        RGBColor(230, 230, 230).filled(),
                    )
                });
        }
        if let Some(bound) = report.lower_bound_s {
            chart
                .draw_series(LineSeries::new(
                    [(x0, bound), (x1, bound)],
                    BLACK.stroke_width(1),
                ))?
                .label(format!(
                    "lower bound {bound:.2} s (base route within its speed and acceleration limits)"
                ))
                .legend(|(x, y)| PathElement::new([(x, y), (x + 15, y)], BLACK));
        }
        chart
            .draw_series(LineSeries::new(
                report.envelope.iter().map(|e| (e.gamma, e.duration_s)),
                BLUE.stroke_width(2),
            ))?
            .label("envelope: fastest plan with rho >= gamma")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 15, y)], BLUE.stroke_width(2)));
        chart.draw_series(
            report
                .envelope
                .iter()
                .map(|e| Circle::new((e.gamma, e.duration_s), 2, BLUE.filled())),
        )?;
        chart
            .draw_series(report.points.iter().filter_map(|p| {
                p.duration_s
                    .map(|t| Circle::new((p.gamma, t), 4, RGBColor(200, 100, 0).filled()))
            }))?
            .label("plan at this gamma")
            .legend(|(x, y)| Circle::new((x + 7, y), 4, RGBColor(200, 100, 0).filled()));
        chart
            .draw_series(
                report
                    .points
                    .iter()
                    .filter(|p| p.status == PointStatus::Failed)
                    .map(|p| Cross::new((p.gamma, t_max * 0.02), 6, RED.stroke_width(2))),
            )?
            .label("no plan (stage or check failed)")
            .legend(|(x, y)| Cross::new((x + 7, y), 5, RED.stroke_width(2)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))
}

fn print_human(r: &Report, out: &Path) {
    println!(
        "{} ({}), {}: best reachable rho {:.4}",
        r.scenario, r.parametrisation, r.probability_model, r.best_probability
    );
    if let Some(b) = r.lower_bound_s {
        println!("  lower bound on T: {b:.3} s");
    }
    for p in r.points {
        let env = r.envelope.iter().find(|e| e.gamma == p.gamma);
        match (p.duration_s, p.rho) {
            (Some(t), Some(rho)) => println!(
                "  gamma {:.3}: T {t:.3} s (rho {rho:.4}), envelope {}",
                p.gamma,
                env.map_or("-".into(), |e| format!(
                    "{:.3} s from gamma {:.3}",
                    e.duration_s, e.from_gamma
                ))
            ),
            _ => println!(
                "  gamma {:.3}: {:?}: {}",
                p.gamma,
                p.status,
                p.reason.as_deref().unwrap_or("")
            ),
        }
    }
    if !r.non_monotone.is_empty() {
        println!(
            "  own plans faster at the higher gamma (local optima; the envelope covers them): {:?}",
            r.non_monotone
        );
    }
    println!(
        "  {:.1} s; {}/tradeoff.{{csv,png,json}}",
        r.elapsed_s,
        out.display()
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(gamma: f64, planned: Option<(f64, f64)>) -> TradeoffPoint {
        TradeoffPoint {
            input_hash: String::new(),
            gamma,
            status: if planned.is_some() {
                PointStatus::Planned
            } else {
                PointStatus::Failed
            },
            reason: None,
            duration_s: planned.map(|p| p.0),
            t1_s: None,
            t2_s: None,
            sg_mps: None,
            sc_mps: None,
            rho: planned.map(|p| p.1),
            solve_time_s: None,
            degree_attempts: None,
            elapsed_s: 0.0,
            trajectory: None,
        }
    }

    #[test]
    fn the_envelope_takes_the_fastest_plan_whose_rho_reaches_each_gamma() {
        // gamma 0.90 planned slower than gamma 0.92, whose rho 0.93 also covers 0.90 and 0.92;
        // 0.94 failed; 0.96's plan meets its row to the solver's tolerance (as measured) and
        // covers 0.94 and 0.96.
        let points = [
            point(0.90, Some((30.0, 0.90))),
            point(0.92, Some((25.0, 0.93))),
            point(0.94, None),
            point(0.96, Some((40.0, 0.96 - 1e-8))),
        ];
        let env = envelope(&points);
        let at = |g: f64| env.iter().find(|e| e.gamma == g).map(|e| e.duration_s);
        assert_eq!(at(0.90), Some(25.0));
        assert_eq!(at(0.92), Some(25.0));
        assert_eq!(at(0.94), Some(40.0));
        assert_eq!(at(0.96), Some(40.0));
        for w in env.windows(2) {
            assert!(w[0].duration_s <= w[1].duration_s, "envelope not monotone");
        }
        assert_eq!(non_monotone(&points), vec![(0.90, 0.92)]);
    }

    #[test]
    fn gammas_outside_the_open_unit_interval_are_refused_by_name() {
        let e = parse_gammas("0.9:1.0:0.05").unwrap_err().to_string();
        assert!(
            e.contains("gamma = 1") && e.contains("0 < gamma < 1"),
            "{e}"
        );
        assert!(parse_gammas("0.5:0.5005:0.0001").is_err());
        assert_eq!(parse_gammas("0.80:0.99:0.01").unwrap().len(), 20);
    }
}
