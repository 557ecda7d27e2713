//! The command-line settings that `plan` and `tradeoff` share: the scenario file, the
//! probability model and the planner overrides, applied and validated in one place so both
//! commands plan a scenario the same way.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result};
use plan::probability::{LogisticStandIn, SuccessProbability};
use plan::scenario::{
    ArmCollisionScope, DegreeChoice, FirstSequence, ParametrisationKind, ParametrisationSpec,
    SolverBackend,
};
use plan::Scenario;

use crate::success_model::{surface_cache_file, LearnedSurface};

#[derive(clap::Args)]
pub struct ScenarioArgs {
    /// Scenario file (TOML, see assets/scenarios/).
    #[arg(long)]
    pub scenario: PathBuf,
    /// Learned probability model of the scenario's part (from `movegrasp learn`); without it the
    /// planner uses an analytic stand-in for rho_sigma, named as such in every summary.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Directory that keeps the rho_sigma surface fitted from `--model` (10-45 CPU-s per
    /// model and sigma), reused by later runs with the same model content, sigma and binary:
    /// the reused surface is the fitted one byte for byte. Created if missing.
    #[arg(long, requires = "model")]
    pub surface_cache: Option<PathBuf>,
    /// Override the scenario's solver backend.
    #[arg(long, value_parser = SolverBackend::NAMES)]
    pub backend: Option<String>,
    /// Disable the retry of a failed stage with the other backend.
    #[arg(long)]
    pub no_fallback: bool,
    /// Skip the STOMP refinement of the arm's approach and depart motion after the five stages
    /// (the output is then the polynomial alone).
    #[arg(long)]
    pub no_stomp: bool,
    /// Scope of the arm's collision rows in stage 5 (overrides the scenario's
    /// refinement.stage5_arm_collisions).
    #[arg(long, value_parser = ArmCollisionScope::NAMES)]
    pub stage5_arm_collisions: Option<String>,
    /// Trajectory parametrisation (overrides the scenario's parametrisation.kind): the paper's
    /// polynomials or the differentially flat base with B-spline arm.
    #[arg(long, value_parser = ["paper", "flat"])]
    pub parametrisation: Option<String>,
    /// B-spline control points per DOF for the flat parametrisation (overrides the scenario's
    /// parametrisation.control_points; validated with the scenario).
    #[arg(long)]
    pub control_points: Option<usize>,
    #[command(flatten)]
    pub degrees: DegreeArgs,
    /// The arm's carry posture at T (overrides the scenario's refinement.depart_posture).
    #[arg(long, value_parser = ["on", "off"])]
    pub depart_posture: Option<String>,
    /// Arm joints the depart posture holds, comma-separated 1..=6 (overrides
    /// refinement.depart_posture_joints; validated with the scenario).
    #[arg(long, value_delimiter = ',')]
    pub depart_posture_joints: Option<Vec<usize>>,
    /// Band of the depart posture in rad (overrides refinement.depart_posture_band_rad).
    #[arg(long)]
    pub depart_posture_band_rad: Option<f64>,
    /// Those joints also at rest at T (overrides refinement.depart_at_rest).
    #[arg(long, value_parser = ["on", "off"])]
    pub depart_at_rest: Option<String>,
    /// The depart posture's rows in stage 5 and the check too (overrides
    /// refinement.depart_posture_stage5).
    #[arg(long, value_parser = ["on", "off"])]
    pub depart_posture_stage5: Option<String>,
    /// The base's clearance to the obstacles in stages 1-4 too (overrides
    /// refinement.base_clearance_early; default on with the flat parametrisation, off with
    /// the paper's).
    #[arg(long, value_parser = ["on", "off"])]
    pub base_clearance_early: Option<String>,
    /// Which sequence follows stage 1 first (overrides refinement.first_sequence): the
    /// paper's, or the one with the arm re-seeded by IK after stage 1.
    #[arg(long, value_parser = ["paper", "arm_reseeded"])]
    pub first_sequence: Option<String>,
}

/// The paper parametrisation's degree layouts on the command line (`plan`, `tradeoff`,
/// `reproduce`): the layout, the layouts tried when it gives no plan, and how the plan is
/// chosen among them.
#[derive(clap::Args)]
pub struct DegreeArgs {
    /// Polynomial degrees of the paper's parametrisation, nine comma-separated (x, y, phi,
    /// theta_1..theta_6; overrides parametrisation.degrees; validated with the scenario).
    #[arg(long, value_delimiter = ',')]
    pub degrees: Option<Vec<usize>>,
    /// A degree layout to plan with, from its own first seed, when the degrees give no plan:
    /// nine comma-separated as for --degrees; repeat the option for more, tried in order
    /// (overrides parametrisation.fallback_degrees; sequential method only).
    #[arg(long, value_name = "D_X,..,D_6")]
    pub fallback_degrees: Vec<String>,
    /// With --fallback-degrees: the first layout that plans gives the plan, or every layout is
    /// planned and the shortest T kept (overrides parametrisation.degree_choice).
    #[arg(long, value_parser = ["first_plan", "shortest"])]
    pub degree_choice: Option<String>,
}

/// What [`DegreeArgs`] asked for, parsed: the overrides of `parametrisation.degrees`,
/// `fallback_degrees` and `degree_choice` (each absent or empty: the scenario's own).
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct DegreeLayouts {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degrees: Option<[usize; plan::parametrisation::DOF]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub fallback_degrees: Vec<[usize; plan::parametrisation::DOF]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degree_choice: Option<DegreeChoice>,
}

impl DegreeArgs {
    /// The options as given (for a worker process that plans with them).
    pub fn options(&self) -> Vec<String> {
        let mut v = Vec::new();
        if let Some(d) = &self.degrees {
            let d: Vec<String> = d.iter().map(usize::to_string).collect();
            v.extend(["--degrees".to_string(), d.join(",")]);
        }
        for text in &self.fallback_degrees {
            v.extend(["--fallback-degrees".to_string(), text.clone()]);
        }
        if let Some(c) = &self.degree_choice {
            v.extend(["--degree-choice".to_string(), c.clone()]);
        }
        v
    }

    /// The options parsed; a wrong count or a value that is not a whole number is named here,
    /// the ranges with the scenario.
    pub fn layouts(&self) -> Result<DegreeLayouts> {
        Ok(DegreeLayouts {
            degrees: self
                .degrees
                .as_ref()
                .map(|d| degree_layout("--degrees", d))
                .transpose()?,
            fallback_degrees: self
                .fallback_degrees
                .iter()
                .map(|text| parse_degrees(text))
                .collect::<Result<_>>()?,
            degree_choice: self.degree_choice.as_ref().map(|c| {
                if c == "shortest" {
                    DegreeChoice::Shortest
                } else {
                    DegreeChoice::FirstPlan
                }
            }),
        })
    }
}

impl DegreeLayouts {
    /// These overrides on `spec` (not validated here: the scenario's validation names them).
    pub fn apply(&self, spec: &mut ParametrisationSpec) {
        if let Some(d) = self.degrees {
            spec.degrees = Some(d);
        }
        if !self.fallback_degrees.is_empty() {
            spec.fallback_degrees = self.fallback_degrees.clone();
        }
        if let Some(choice) = self.degree_choice {
            spec.degree_choice = choice;
        }
    }

    /// What names these layouts in file names and table cells: `-d<degrees>` when the degrees
    /// are given, `-f<degrees>` per fallback layout, `-shortest` with that choice (each degree
    /// one digit: at most 9), or nothing.
    pub fn suffix(&self) -> String {
        let digits = |d: &[usize]| d.iter().map(usize::to_string).collect::<String>();
        let mut s = String::new();
        if let Some(d) = &self.degrees {
            s.push_str(&format!("-d{}", digits(d)));
        }
        for d in &self.fallback_degrees {
            s.push_str(&format!("-f{}", digits(d)));
        }
        if self.degree_choice == Some(DegreeChoice::Shortest) {
            s.push_str("-shortest");
        }
        s
    }

    /// The same layout without the fallback (for the methods that plan one layout).
    pub fn first_only(&self) -> Self {
        Self {
            degrees: self.degrees,
            ..Self::default()
        }
    }
}

impl ScenarioArgs {
    /// The scenario file with the command-line overrides applied, validated.
    pub fn load(&self) -> Result<Scenario> {
        let mut scenario = Scenario::from_file(&self.scenario)
            .with_context(|| format!("loading scenario {}", self.scenario.display()))?;
        if let Some(b) = &self.backend {
            scenario.solver.backend = SolverBackend::from_name(b);
        }
        if self.no_fallback {
            scenario.solver.fallback = false;
        }
        if self.no_stomp {
            scenario.refinement.stomp = false;
        }
        if let Some(scope) = &self.stage5_arm_collisions {
            scenario.refinement.stage5_arm_collisions = ArmCollisionScope::from_name(scope);
        }
        if let Some(p) = &self.parametrisation {
            scenario.parametrisation.kind = if p == "flat" {
                ParametrisationKind::Flat
            } else {
                ParametrisationKind::Paper
            };
        }
        if let Some(n) = self.control_points {
            scenario.parametrisation.control_points = n;
        }
        self.degrees.layouts()?.apply(&mut scenario.parametrisation);
        let r = &mut scenario.refinement;
        if let Some(v) = &self.depart_posture {
            r.depart_posture = v == "on";
        }
        if let Some(j) = &self.depart_posture_joints {
            r.depart_posture_joints = j.clone();
        }
        if let Some(b) = self.depart_posture_band_rad {
            r.depart_posture_band_rad = b;
        }
        if let Some(v) = &self.depart_at_rest {
            r.depart_at_rest = v == "on";
        }
        if let Some(v) = &self.depart_posture_stage5 {
            r.depart_posture_stage5 = v == "on";
        }
        if let Some(v) = &self.base_clearance_early {
            r.base_clearance_early = Some(v == "on");
        }
        if let Some(v) = &self.first_sequence {
            r.first_sequence = if v == "paper" {
                FirstSequence::Paper
            } else {
                FirstSequence::ArmReseeded
            };
        }
        scenario
            .validate()
            .context("the scenario with the command-line overrides")?;
        Ok(scenario)
    }

    /// rho_sigma at the scenario's sigma: the learned surface of `--model` (from
    /// `--surface-cache` when it holds it), else the stand-in.
    pub fn probability(&self, scenario: &Scenario) -> Result<Arc<dyn SuccessProbability>> {
        let u = &scenario.uncertainty;
        let Some(path) = &self.model else {
            return Ok(Arc::new(LogisticStandIn::for_uncertainty(u)));
        };
        let cache = match &self.surface_cache {
            Some(dir) => Some(surface_cache_file(dir, path, u.sigma_r_m, u.sigma_phi_rad)?),
            None => None,
        };
        Ok(Arc::new(LearnedSurface::load_cached(
            path,
            scenario.part.kind,
            u.sigma_r_m,
            u.sigma_phi_rad,
            cache.as_deref(),
        )?))
    }
}

/// One --fallback-degrees value: nine comma-separated degrees.
fn parse_degrees(text: &str) -> Result<[usize; plan::parametrisation::DOF]> {
    let values = text
        .split(',')
        .map(|v| {
            v.trim().parse::<usize>().map_err(|_| {
                anyhow::anyhow!("--fallback-degrees {text}: `{v}` is not a degree (a whole number)")
            })
        })
        .collect::<Result<Vec<_>>>()?;
    degree_layout(&format!("--fallback-degrees {text}"), &values)
}

/// The nine degrees an option gave (x, y, phi, theta_1..theta_6), or an error naming `option`
/// and the count; their ranges are checked with the scenario.
pub fn degree_layout(
    option: &str,
    values: &[usize],
) -> Result<[usize; plan::parametrisation::DOF]> {
    <[usize; plan::parametrisation::DOF]>::try_from(values).map_err(|_| {
        anyhow::anyhow!(
            "{option}: {} values given, 9 needed (x, y, phi, theta_1..theta_6)",
            values.len()
        )
    })
}

/// Commands that plan one layout refuse a scenario with fallback degrees rather than ignore
/// them: the sequential method of `movegrasp plan`, `demo` and `reproduce` runs the fallback.
pub fn refuse_fallback_degrees(scenario: &Scenario, command: &str) -> Result<()> {
    if scenario.parametrisation.fallback_degrees.is_empty() {
        return Ok(());
    }
    anyhow::bail!(
        "parametrisation.fallback_degrees (--fallback-degrees) is planned by the sequential method \
         of `movegrasp plan`, `reproduce` and `tradeoff`; `{command}` plans \
         parametrisation.degrees alone: remove the fallback layouts"
    )
}
