//! Probability models built on demand and reused by the content hash of everything they are
//! learned from (part with its geometry and grasp strategy, simulator settings, offset box, speed
//! grid, active-learning settings, seed): a changed input gets a new file, an interrupted build
//! resumes its own file.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use learn::{
    build_model, BuildSpec, OffsetBounds, PairDone, PairSettings, PartSource, PhysicsLabeller,
    SpeedGrid,
};
use serde::Serialize;
use sim::{BuiltinPart, GraspStrategy, PartFingerprint, PartModel, SimParams};

/// What one model is learned from.
#[derive(Debug, Clone, Serialize)]
pub struct ModelRecipe {
    pub part: BuiltinPart,
    /// What the built-in part is in this version (hashed with the rest).
    pub geometry: PartFingerprint,
    pub strategy: GraspStrategy,
    pub spec: BuildSpec,
    pub sim: SimParams,
}

impl ModelRecipe {
    /// The settings `movegrasp learn --part <part>` uses by default (SPEC sections 2-3): S_g
    /// 0.1-1.2 m/s by 0.1, S_c 0.03-0.15 m/s by 0.03, offsets within 40 mm, 40 mm, 50 deg,
    /// 500 samples per pair, 300 held out, seed 1.
    pub fn standard(part: BuiltinPart) -> Result<Self> {
        Self::with_budget(part, 500, 300)
    }

    /// For `--quick`: the same per-pair budgets on the slow corner of the grid only, S_g
    /// 0.1-0.4 m/s by 0.1 and S_c 0.09-0.15 m/s by 0.03 (12 pairs instead of 60), where the
    /// plans at medium sigma land. Smaller per-pair budgets make the conservative surface too
    /// low to reach gamma = 0.96 at all.
    pub fn quick(part: BuiltinPart) -> Result<Self> {
        let mut r = Self::standard(part)?;
        r.spec.grid = SpeedGrid::new(learn::axis(0.1, 0.4, 0.1)?, learn::axis(0.09, 0.15, 0.03)?)?;
        Ok(r)
    }

    /// The largest learned gripper speed (m/s): plans must not use the surface beyond it.
    pub fn sg_max_mps(&self) -> f64 {
        self.spec
            .grid
            .sg_mps
            .iter()
            .copied()
            .fold(f64::MIN, f64::max)
    }

    fn with_budget(part: BuiltinPart, budget: usize, holdout: usize) -> Result<Self> {
        let grid = SpeedGrid::new(learn::axis(0.1, 1.2, 0.1)?, learn::axis(0.03, 0.15, 0.03)?)?;
        let bounds = OffsetBounds::new(0.040, 0.040, 50f64.to_radians())?;
        let mut settings = PairSettings {
            holdout_samples: holdout,
            ..Default::default()
        };
        settings.active_learning.budget = budget;
        settings.validate()?;
        Ok(Self {
            part,
            geometry: PartModel::builtin(part).fingerprint(),
            strategy: GraspStrategy::builtin(part),
            spec: BuildSpec {
                bounds,
                grid,
                settings,
                seed: 1,
            },
            sim: SimParams::default(),
        })
    }

    /// FNV-1a 64 of the recipe's JSON, in hex: stable across runs and machines.
    pub fn content_hash(&self) -> String {
        crate::pipeline::content_hash(serde_json::to_string(self).expect("a recipe serialises"))
    }

    /// `dir/<part>-<hash>.json`.
    pub fn path_in(&self, dir: &Path) -> PathBuf {
        dir.join(format!("{}-{}.json", self.part.name(), self.content_hash()))
    }

    /// The model file in `dir`, learned (or finished) now if it is not complete, with a
    /// progress bar over the pairs.
    pub fn ensure(&self, dir: &Path) -> Result<PathBuf> {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("creating the model directory {}", dir.display()))?;
        let path = self.path_in(dir);
        let labeller = PhysicsLabeller::new(PartSource::Builtin(self.part), self.sim)?;
        let bar = ProgressBar::new(self.spec.grid.len() as u64);
        bar.set_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} pairs of the {msg} model",
            )
            .expect("valid template")
            .progress_chars("=> "),
        );
        bar.set_message(self.part.name());
        let on_pair = |done: PairDone<'_>| bar.set_position(done.finished as u64);
        build_model(&labeller, &self.spec, Some(&path), &on_pair)
            .with_context(|| format!("building {}", path.display()))?;
        bar.finish_and_clear();
        Ok(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model learned on one version of a built-in part is not reused for another: the name
    /// stays, the file name does not.
    #[test]
    fn the_recipe_hash_follows_the_part_geometry_and_strategy() {
        let recipe = ModelRecipe::standard(BuiltinPart::P3).unwrap();
        let mut wider_fixture = recipe.clone();
        wider_fixture.geometry.fixture_half_extents_m = Some([0.025, 0.025, 0.05]);
        let mut deeper_grasp = recipe.clone();
        deeper_grasp.strategy.tcp_position_p_m[0] -= 0.005;
        let dir = Path::new("models");
        assert_ne!(recipe.path_in(dir), wider_fixture.path_in(dir));
        assert_ne!(recipe.path_in(dir), deeper_grasp.path_in(dir));
        assert_eq!(
            recipe.path_in(dir),
            ModelRecipe::standard(BuiltinPart::P3).unwrap().path_in(dir)
        );
        assert!(recipe
            .path_in(dir)
            .to_string_lossy()
            .starts_with("models/P3-"));
    }
}
