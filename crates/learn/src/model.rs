//! The model file: everything needed to answer rho for any sigma (boundaries, scaling, D_FT, grid,
//! metadata), and the build that fills it pair by pair, checkpointing after each one.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::pair::{learn_pair, split_seed, PairModel, PairSettings};
use crate::surface::{GridValue, SuccessSurface};
use crate::{Labeller, LabellerInfo, LearnError, ModelFileError, OffsetBounds, RhoSettings, Sigma};

pub const MODEL_VERSION: u32 = 1;

/// Gripper closing speeds the Robotiq 2F-85 can do (SPEC section 1).
pub const SC_RANGE_MPS: (f64, f64) = (0.02, 0.15);
/// Gripper speeds accepted on the grid (the base speed limit is 2 m/s).
pub const SG_RANGE_MPS: (f64, f64) = (0.0, 2.0);
/// Grid points closer than this are the same pair.
const SPEED_TOLERANCE_MPS: f64 = 1e-6;

/// The (S_g, S_c) pairs a model is built for: the product of two axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedGrid {
    pub sg_mps: Vec<f64>,
    pub sc_mps: Vec<f64>,
}

impl SpeedGrid {
    /// Validated grid: each axis non-empty, strictly increasing, S_g in (0, 2], S_c in
    /// [0.02, 0.15] m/s.
    pub fn new(sg_mps: Vec<f64>, sc_mps: Vec<f64>) -> Result<Self, LearnError> {
        check_axis(
            "sg_mps",
            &sg_mps,
            SG_RANGE_MPS,
            "(0, 2] m/s, strictly increasing",
        )?;
        check_axis(
            "sc_mps",
            &sc_mps,
            SC_RANGE_MPS,
            "[0.02, 0.15] m/s, strictly increasing",
        )?;
        if sg_mps[0] <= 0.0 {
            return Err(LearnError::InvalidParameter {
                field: "sg_mps",
                value: sg_mps[0].to_string(),
                allowed: "(0, 2] m/s",
            });
        }
        Ok(Self { sg_mps, sc_mps })
    }

    /// SPEC default: S_g 0.1 to 1.2 step 0.1, S_c 0.03 to 0.15 step 0.03 (60 pairs).
    pub fn paper_default() -> Self {
        Self {
            sg_mps: axis(0.1, 1.2, 0.1).expect("valid default axis"),
            sc_mps: axis(0.03, 0.15, 0.03).expect("valid default axis"),
        }
    }

    /// Pairs in S_g-major order.
    pub fn pairs(&self) -> Vec<(f64, f64)> {
        self.sg_mps
            .iter()
            .flat_map(|&sg| self.sc_mps.iter().map(move |&sc| (sg, sc)))
            .collect()
    }

    pub fn len(&self) -> usize {
        self.sg_mps.len() * self.sc_mps.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn validate(&self) -> Result<(), LearnError> {
        Self::new(self.sg_mps.clone(), self.sc_mps.clone()).map(|_| ())
    }
}

fn check_axis(
    field: &'static str,
    values: &[f64],
    range: (f64, f64),
    allowed: &'static str,
) -> Result<(), LearnError> {
    let bad = |value: String| LearnError::InvalidParameter {
        field,
        value,
        allowed,
    };
    if values.is_empty() {
        return Err(bad("[]".into()));
    }
    for w in values.windows(2) {
        if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
            return Err(bad(format!("{:?}", values)));
        }
    }
    for &v in values {
        if !(v.is_finite() && v >= range.0 - 1e-12 && v <= range.1 + 1e-12) {
            return Err(bad(v.to_string()));
        }
    }
    Ok(())
}

/// START..=STOP by STEP, rounded to 1e-9 so that 0.1 + 0.1 + 0.1 prints as 0.3.
pub fn axis(start: f64, stop: f64, step: f64) -> Result<Vec<f64>, LearnError> {
    if !(start.is_finite() && stop.is_finite() && step.is_finite()) || step <= 0.0 || stop < start {
        return Err(LearnError::InvalidParameter {
            field: "grid axis",
            value: format!("{start}:{stop}:{step}"),
            allowed: "START <= STOP, STEP > 0",
        });
    }
    let n = ((stop - start) / step + 1e-9).floor() as usize;
    if n > 10_000 {
        return Err(LearnError::InvalidParameter {
            field: "grid axis",
            value: format!("{start}:{stop}:{step}"),
            allowed: "at most 10000 points",
        });
    }
    Ok((0..=n)
        .map(|k| ((start + k as f64 * step) * 1e9).round() / 1e9)
        .collect())
}

/// What a build is asked for.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BuildSpec {
    pub bounds: OffsetBounds,
    pub grid: SpeedGrid,
    pub settings: PairSettings,
    pub seed: u64,
}

/// The model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuccessModel {
    pub version: u32,
    pub labeller: LabellerInfo,
    pub bounds: OffsetBounds,
    pub grid: SpeedGrid,
    pub settings: PairSettings,
    pub seed: u64,
    /// Finished pairs, in grid order (a partial build holds a prefix-free subset).
    pub pairs: Vec<PairModel>,
}

fn same_speed(a: f64, b: f64) -> bool {
    (a - b).abs() <= SPEED_TOLERANCE_MPS
}

impl SuccessModel {
    pub fn is_complete(&self) -> bool {
        self.pairs.len() == self.grid.len()
    }

    pub fn pair(&self, sg_mps: f64, sc_mps: f64) -> Option<&PairModel> {
        self.pairs
            .iter()
            .find(|p| same_speed(p.sg_mps, sg_mps) && same_speed(p.sc_mps, sc_mps))
    }

    fn no_such_pair(&self, sg_mps: f64, sc_mps: f64) -> LearnError {
        LearnError::NoSuchPair {
            sg_mps,
            sc_mps,
            grid: format!("S_g {:?}, S_c {:?}", self.grid.sg_mps, self.grid.sc_mps),
        }
    }

    /// rho(sigma, S_g, S_c) at a grid pair, with the default Monte-Carlo settings (1e5 offsets).
    pub fn rho(
        &self,
        sigma_r_m: f64,
        sigma_phi_rad: f64,
        sg_mps: f64,
        sc_mps: f64,
    ) -> Result<f64, LearnError> {
        let sigma = Sigma::new(sigma_r_m, sigma_phi_rad)?;
        self.rho_with(&sigma, sg_mps, sc_mps, &RhoSettings::default())
    }

    pub fn rho_with(
        &self,
        sigma: &Sigma,
        sg_mps: f64,
        sc_mps: f64,
        settings: &RhoSettings,
    ) -> Result<f64, LearnError> {
        let pair = self
            .pair(sg_mps, sc_mps)
            .ok_or_else(|| self.no_such_pair(sg_mps, sc_mps))?;
        pair.rho(&self.bounds, sigma, settings)
    }

    /// rho at every finished pair.
    pub fn grid_values(
        &self,
        sigma: &Sigma,
        settings: &RhoSettings,
    ) -> Result<Vec<GridValue>, LearnError> {
        self.pairs
            .par_iter()
            .map(|p| {
                Ok(GridValue {
                    sg_mps: p.sg_mps,
                    sc_mps: p.sc_mps,
                    rho: p.rho(&self.bounds, sigma, settings)?,
                })
            })
            .collect()
    }

    /// The conservative surface rho_sigma(S_g, S_c) for one sigma, with the default settings.
    pub fn surface(
        &self,
        sigma_r_m: f64,
        sigma_phi_rad: f64,
    ) -> Result<SuccessSurface, LearnError> {
        let sigma = Sigma::new(sigma_r_m, sigma_phi_rad)?;
        self.surface_with(&sigma, &RhoSettings::default())
    }

    pub fn surface_with(
        &self,
        sigma: &Sigma,
        settings: &RhoSettings,
    ) -> Result<SuccessSurface, LearnError> {
        if self.pairs.is_empty() {
            return Err(LearnError::InvalidParameter {
                field: "pairs",
                value: "0 finished pairs".into(),
                allowed: "a model with at least one learned pair",
            });
        }
        SuccessSurface::fit(*sigma, &self.grid_values(sigma, settings)?)
    }

    /// Reads and checks a model file.
    pub fn load(path: &Path) -> Result<Self, ModelFileError> {
        let text = std::fs::read_to_string(path).map_err(|source| ModelFileError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json(&text, path)
    }

    fn from_json(text: &str, path: &Path) -> Result<Self, ModelFileError> {
        let corrupt = |message: String| ModelFileError::Corrupt {
            path: path.to_path_buf(),
            message,
        };
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| {
            if e.is_eof() {
                ModelFileError::Truncated {
                    path: path.to_path_buf(),
                    line: e.line(),
                    column: e.column(),
                }
            } else {
                corrupt(e.to_string())
            }
        })?;
        let version = value
            .get("version")
            .ok_or_else(|| corrupt("no `version` field".into()))?
            .as_u64()
            .ok_or_else(|| corrupt("`version` is not a non-negative integer".into()))?;
        if version != MODEL_VERSION as u64 {
            return Err(ModelFileError::WrongVersion {
                path: path.to_path_buf(),
                found: version,
                expected: MODEL_VERSION,
            });
        }
        let model: SuccessModel =
            serde_json::from_value(value).map_err(|e| corrupt(e.to_string()))?;
        model.check().map_err(corrupt)?;
        Ok(model)
    }

    /// Internal consistency of a deserialised model.
    fn check(&self) -> Result<(), String> {
        self.bounds.validate().map_err(|e| e.to_string())?;
        self.grid.validate().map_err(|e| e.to_string())?;
        for p in &self.pairs {
            let on_grid = self.grid.sg_mps.iter().any(|&s| same_speed(s, p.sg_mps))
                && self.grid.sc_mps.iter().any(|&s| same_speed(s, p.sc_mps));
            if !on_grid {
                return Err(format!(
                    "pair S_g = {}, S_c = {} is not on the grid",
                    p.sg_mps, p.sc_mps
                ));
            }
            if !(p.d_ft.is_finite() && p.d_ft >= 0.0) {
                return Err(format!(
                    "pair S_g = {}, S_c = {}: d_ft = {}",
                    p.sg_mps, p.sc_mps, p.d_ft
                ));
            }
            p.classifier
                .validate()
                .map_err(|e| format!("pair S_g = {}, S_c = {}: {e}", p.sg_mps, p.sc_mps))?;
        }
        Ok(())
    }

    /// Atomic write: a temporary file in the same directory, flushed, then renamed over `path`.
    pub fn save(&self, path: &Path) -> Result<(), ModelFileError> {
        let text = serde_json::to_string(self).map_err(|e| ModelFileError::Corrupt {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        write_atomic(path, text.as_bytes())
    }
}

/// Writes `bytes` to `path` through a temporary sibling and a rename, so a reader never sees a
/// half-written file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ModelFileError> {
    use std::io::Write;
    let err = |source| ModelFileError::Write {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "model".into());
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let mut file = std::fs::File::create(&tmp).map_err(err)?;
    file.write_all(bytes).map_err(err)?;
    file.sync_all().map_err(err)?;
    drop(file);
    std::fs::rename(&tmp, path).map_err(err)
}

/// Progress of a build, reported after each finished pair.
pub struct PairDone<'a> {
    pub pair: &'a PairModel,
    pub finished: usize,
    pub total: usize,
}

/// Builds (or resumes) a model: every grid pair not yet in `out` is learned, in parallel, and the
/// file is rewritten atomically after each finished pair. Each pair's seed derives from the build
/// seed and the pair's grid index, so the result does not depend on the order pairs finish in.
pub fn build_model(
    labeller: &dyn Labeller,
    spec: &BuildSpec,
    out: Option<&Path>,
    on_pair: &(dyn Fn(PairDone<'_>) + Sync),
) -> Result<SuccessModel, LearnError> {
    spec.bounds.validate()?;
    spec.grid.validate()?;
    spec.settings.validate()?;
    let fresh = SuccessModel {
        version: MODEL_VERSION,
        labeller: labeller.describe(),
        bounds: spec.bounds,
        grid: spec.grid.clone(),
        settings: spec.settings.clone(),
        seed: spec.seed,
        pairs: Vec::new(),
    };
    let model = match out {
        Some(path) if path.exists() => {
            let existing = SuccessModel::load(path)?;
            check_resumable(&existing, &fresh, path)?;
            existing
        }
        _ => fresh,
    };
    let all = spec.grid.pairs();
    let todo: Vec<(usize, f64, f64)> = all
        .iter()
        .enumerate()
        .filter(|(_, (sg, sc))| model.pair(*sg, *sc).is_none())
        .map(|(i, (sg, sc))| (i, *sg, *sc))
        .collect();
    tracing::info!(
        done = model.pairs.len(),
        todo = todo.len(),
        "building success model"
    );
    let total = all.len();
    let order = |p: &PairModel| {
        all.iter()
            .position(|(sg, sc)| same_speed(*sg, p.sg_mps) && same_speed(*sc, p.sc_mps))
            .unwrap_or(usize::MAX)
    };
    let shared = Mutex::new(model);
    todo.par_iter().try_for_each(|&(index, sg, sc)| {
        let pair = learn_pair(
            labeller,
            sg,
            sc,
            &spec.bounds,
            &spec.settings,
            split_seed(spec.seed, 1000 + index as u64),
        )?;
        let mut model = shared.lock().unwrap_or_else(|e| e.into_inner());
        model.pairs.push(pair.clone());
        model.pairs.sort_by_key(order);
        if let Some(path) = out {
            model.save(path)?;
        }
        on_pair(PairDone {
            pair: &pair,
            finished: model.pairs.len(),
            total,
        });
        Ok::<(), LearnError>(())
    })?;
    Ok(shared.into_inner().unwrap_or_else(|e| e.into_inner()))
}

fn check_resumable(
    existing: &SuccessModel,
    wanted: &SuccessModel,
    path: &Path,
) -> Result<(), ModelFileError> {
    let differs = |field: &'static str, found: String, want: String| {
        Err(ModelFileError::Incompatible {
            path: path.to_path_buf(),
            field,
            found,
            wanted: want,
        })
    };
    let json = |v: &dyn erased::Json| v.json();
    if existing.labeller != wanted.labeller {
        return differs("labeller", json(&existing.labeller), json(&wanted.labeller));
    }
    if existing.bounds != wanted.bounds {
        return differs("bounds", json(&existing.bounds), json(&wanted.bounds));
    }
    if existing.grid != wanted.grid {
        return differs("grid", json(&existing.grid), json(&wanted.grid));
    }
    if existing.settings != wanted.settings {
        return differs("settings", json(&existing.settings), json(&wanted.settings));
    }
    if existing.seed != wanted.seed {
        return differs("seed", existing.seed.to_string(), wanted.seed.to_string());
    }
    Ok(())
}

mod erased {
    /// Compact JSON of any serialisable value, for error messages.
    pub trait Json {
        fn json(&self) -> String;
    }
    impl<T: serde::Serialize> Json for T {
        fn json(&self) -> String {
            serde_json::to_string(self).unwrap_or_default()
        }
    }
}
