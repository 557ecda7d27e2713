//! The learned meta-model (crate `learn`) behind the planner's `SuccessProbability` trait: the
//! planner never imports `learn`, the CLI joins them here.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use learn::{PhysicsLabeller, RhoSettings, Sigma, SuccessModel, SuccessSurface};
use plan::output::write_atomically;
use plan::probability::{HoldSpeed, SuccessProbability, TrustedRanges};
use plan::scenario::PartKind;

use crate::pipeline::{binary_fingerprint, content_hash};
use crate::probability_cmd::fit_surface;

/// rho_sigma(S_g, S_c) of a learned model file, fitted for one sigma.
pub struct LearnedSurface {
    surface: SuccessSurface,
    /// Slowest learned gripper speed: below it rho is held at its value there.
    sg_min_mps: f64,
    /// The model's gripper after T2, from the strategy its rollouts recorded.
    hold_speed: HoldSpeed,
    description: String,
}

impl LearnedSurface {
    /// Loads `path`, checks that it was learned for `part`, and fits the conservative surface at
    /// (sigma_r, sigma_phi) from the model's boundaries (no rollouts).
    pub fn load(path: &Path, part: PartKind, sigma_r_m: f64, sigma_phi_rad: f64) -> Result<Self> {
        Self::load_cached(path, part, sigma_r_m, sigma_phi_rad, None)
    }

    /// As [`Self::load`], with the fitted surface kept in the file `cache`: read from it when
    /// it holds a valid surface for this sigma, else fitted and written there (atomically).
    /// The caller names the file after the model and the binary that fits it.
    pub fn load_cached(
        path: &Path,
        part: PartKind,
        sigma_r_m: f64,
        sigma_phi_rad: f64,
        cache: Option<&Path>,
    ) -> Result<Self> {
        let model = SuccessModel::load(path)
            .with_context(|| format!("loading the probability model {}", path.display()))?;
        let expected = format!("{part:?}");
        if model.labeller.part != expected {
            bail!(
                "--model {} was learned for part `{}`, but the scenario's part is `{expected}`",
                path.display(),
                model.labeller.part
            );
        }
        if !model.is_complete() {
            bail!(
                "--model {} is incomplete ({} pairs learned); finish it with `movegrasp learn`",
                path.display(),
                model.pairs.len()
            );
        }
        let strategy = PhysicsLabeller::recorded_strategy(&model.labeller)
            .map_err(anyhow::Error::msg)
            .with_context(|| format!("reading the grasp strategy of {}", path.display()))?;
        let hold_speed = strategy
            .as_ref()
            .map_or(HoldSpeed::KeepSg, verify::hold_speed);
        let sigma = Sigma::new(sigma_r_m, sigma_phi_rad)?;
        let cached = cache
            .and_then(|c| std::fs::read_to_string(c).ok())
            .and_then(|text| serde_json::from_str::<SuccessSurface>(&text).ok())
            .filter(|s| s.sigma == sigma && s.validate().is_ok());
        let surface = match cached {
            Some(s) => s,
            None => {
                let s = fit_surface(&model, &sigma, &RhoSettings::default())
                    .with_context(|| format!("fitting rho_sigma from {}", path.display()))?;
                if let Some(c) = cache {
                    write_atomically(c, serde_json::to_string(&s)?.as_bytes())
                        .with_context(|| format!("writing {}", c.display()))?;
                }
                s
            }
        };
        let description = format!(
            "learned model {} (part {}, sigma_r {:.1} mm, sigma_phi {:.1} deg, {} pairs)",
            path.display(),
            model.labeller.part,
            sigma_r_m * 1e3,
            sigma_phi_rad.to_degrees(),
            model.pairs.len()
        );
        let sg_min_mps = surface.domain().0[0];
        Ok(Self {
            surface,
            sg_min_mps,
            hold_speed,
            description,
        })
    }
}

/// Where a surface cache in `dir` keeps the surface of `model` at (sigma_r, sigma_phi):
/// `dir/<model stem>-<hash>.json`, the hash over the model file's bytes, sigma and the running
/// binary, so a relearned model under the same name, another sigma or a rebuilt fitter each
/// get a file of their own. Creates `dir`.
pub fn surface_cache_file(
    dir: &Path,
    model: &Path,
    sigma_r_m: f64,
    sigma_phi_rad: f64,
) -> Result<PathBuf> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("creating the surface cache {}", dir.display()))?;
    let mut key = std::fs::read(model)
        .with_context(|| format!("reading the probability model {}", model.display()))?;
    key.extend_from_slice(
        format!("|{sigma_r_m:e}|{sigma_phi_rad:e}|{}", binary_fingerprint()).as_bytes(),
    );
    let stem = model
        .file_stem()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    Ok(dir.join(format!("{stem}-{}.json", content_hash(key))))
}

impl SuccessProbability for LearnedSurface {
    /// Below the slowest learned S_g the surface's own continuation would rise without data;
    /// rho is held at its value at the slowest learned speed instead, which is conservative
    /// because success does not become less likely as the gripper slows.
    fn evaluate(&self, sg_mps: f64, sc_mps: f64) -> (f64, [f64; 2]) {
        if sg_mps < self.sg_min_mps {
            let (rho, [_, d_sc]) = self.surface.value_and_gradient(self.sg_min_mps, sc_mps);
            return (rho, [0.0, d_sc]);
        }
        self.surface.value_and_gradient(sg_mps, sc_mps)
    }

    fn describe(&self) -> String {
        self.description.clone()
    }

    fn hold_speed(&self) -> HoldSpeed {
        self.hold_speed
    }

    /// Every S_g up to the grid's fastest (below its slowest, `evaluate` holds rho, which is
    /// conservative) and the grid's S_c range: beyond them the surface would extrapolate.
    fn trusted_ranges_mps(&self) -> Option<TrustedRanges> {
        let (sg, sc) = self.surface.domain();
        Some(TrustedRanges {
            sg_mps: [0.0, sg[1]],
            sc_mps: sc,
        })
    }
}
