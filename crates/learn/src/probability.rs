//! Success probability rho(sigma, S_g, S_c) from a learned boundary (no new rollouts), and the
//! "extensive sampling" baseline straight from the labeller with its Wilson 95% interval.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::depth::is_deep_success;
use crate::{BoundaryClassifier, Labeller, LearnError, Offset, OffsetBounds};

/// Standard deviations of the part-pose error: sigma_r on dx and dy, sigma_phi on dphi.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sigma {
    pub sigma_r_m: f64,
    pub sigma_phi_rad: f64,
}

impl Sigma {
    /// SPEC section 3 levels.
    pub const LOW: Sigma = Sigma {
        sigma_r_m: 0.002,
        sigma_phi_rad: 5.0 * std::f64::consts::PI / 180.0,
    };
    pub const MEDIUM: Sigma = Sigma {
        sigma_r_m: 0.007,
        sigma_phi_rad: 10.0 * std::f64::consts::PI / 180.0,
    };
    pub const HIGH: Sigma = Sigma {
        sigma_r_m: 0.012,
        sigma_phi_rad: 15.0 * std::f64::consts::PI / 180.0,
    };

    /// Validated: both finite and >= 0, sigma_r <= 0.5 m, sigma_phi <= pi.
    pub fn new(sigma_r_m: f64, sigma_phi_rad: f64) -> Result<Self, LearnError> {
        if !(sigma_r_m.is_finite() && (0.0..=0.5).contains(&sigma_r_m)) {
            return Err(LearnError::InvalidParameter {
                field: "sigma_r_m",
                value: sigma_r_m.to_string(),
                allowed: "[0, 0.5] m",
            });
        }
        if !(sigma_phi_rad.is_finite() && (0.0..=std::f64::consts::PI).contains(&sigma_phi_rad)) {
            return Err(LearnError::InvalidParameter {
                field: "sigma_phi_rad",
                value: sigma_phi_rad.to_string(),
                allowed: "[0, pi] rad",
            });
        }
        Ok(Self {
            sigma_r_m,
            sigma_phi_rad,
        })
    }

    /// One offset drawn from N(0, diag(sigma_r^2, sigma_r^2, sigma_phi^2)).
    pub fn draw(&self, rng: &mut ChaCha8Rng) -> Offset {
        let z: [f64; 3] = [
            StandardNormal.sample(rng),
            StandardNormal.sample(rng),
            StandardNormal.sample(rng),
        ];
        Offset {
            dx_m: self.sigma_r_m * z[0],
            dy_m: self.sigma_r_m * z[1],
            dphi_rad: self.sigma_phi_rad * z[2],
        }
    }
}

/// Monte-Carlo settings of rho. The same seed draws the same offsets for every pair (common random
/// numbers), so differences between pairs are not sampling noise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RhoSettings {
    pub samples: usize,
    pub seed: u64,
}

impl Default for RhoSettings {
    fn default() -> Self {
        Self {
            samples: 100_000,
            seed: 0x005e_ed0f_e140,
        }
    }
}

impl RhoSettings {
    pub fn validate(&self) -> Result<(), LearnError> {
        if self.samples < 1000 {
            return Err(LearnError::InvalidParameter {
                field: "samples",
                value: self.samples.to_string(),
                allowed: ">= 1000",
            });
        }
        Ok(())
    }
}

const CHUNK: usize = 4096;

/// Share of offsets from N(0, sigma) that are predicted successes with SD >= d_ft. Offsets outside
/// the sampling box count as failures (the box is chosen to contain the success region).
pub fn rho_monte_carlo(
    classifier: &BoundaryClassifier,
    d_ft: f64,
    bounds: &OffsetBounds,
    sigma: &Sigma,
    settings: &RhoSettings,
) -> Result<f64, LearnError> {
    settings.validate()?;
    let chunks = settings.samples.div_ceil(CHUNK);
    let successes: usize = (0..chunks)
        .into_par_iter()
        .map(|c| {
            let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
            rng.set_stream(c as u64);
            let n = CHUNK.min(settings.samples - c * CHUNK);
            (0..n)
                .filter(|_| {
                    let p = bounds.scale(&sigma.draw(&mut rng));
                    crate::offset::in_box(&p) && is_deep_success(classifier, &p, d_ft)
                })
                .count()
        })
        .sum();
    Ok(successes as f64 / settings.samples as f64)
}

/// A success share measured by rollouts, with its Wilson score 95% interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SamplingEstimate {
    pub rollouts: usize,
    pub successes: usize,
    pub rho: f64,
    pub lower_95: f64,
    pub upper_95: f64,
}

impl SamplingEstimate {
    pub fn from_counts(successes: usize, rollouts: usize) -> Self {
        let (lower_95, upper_95) = wilson_interval(successes, rollouts, 1.959_963_984_540_054);
        Self {
            rollouts,
            successes,
            rho: successes as f64 / rollouts as f64,
            lower_95,
            upper_95,
        }
    }
}

/// Wilson score interval for a binomial proportion at normal quantile `z`.
pub fn wilson_interval(successes: usize, n: usize, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let n_f = n as f64;
    let p = successes as f64 / n_f;
    let z2 = z * z;
    let denom = 1.0 + z2 / n_f;
    let centre = (p + z2 / (2.0 * n_f)) / denom;
    let half = z * (p * (1.0 - p) / n_f + z2 / (4.0 * n_f * n_f)).sqrt() / denom;
    // At p = 0 or 1 the interval's end is exactly 0 or 1; rounding must not move it inside.
    let lower = if successes == 0 {
        0.0
    } else {
        (centre - half).max(0.0)
    };
    let upper = if successes == n {
        1.0
    } else {
        (centre + half).min(1.0)
    };
    (lower, upper)
}

/// The extensive-sampling baseline: `rollouts` offsets from N(0, sigma), each labelled by the
/// labeller (physics), in batches of `batch` so a caller can report progress via `on_batch`.
pub fn extensive_sampling(
    labeller: &dyn Labeller,
    sg_mps: f64,
    sc_mps: f64,
    sigma: &Sigma,
    rollouts: usize,
    seed: u64,
    on_batch: &(dyn Fn(usize) + Sync),
) -> Result<SamplingEstimate, LearnError> {
    if rollouts == 0 {
        return Err(LearnError::InvalidParameter {
            field: "rollouts",
            value: "0".into(),
            allowed: ">= 1",
        });
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let offsets: Vec<Offset> = (0..rollouts).map(|_| sigma.draw(&mut rng)).collect();
    let mut successes = 0;
    for batch in offsets.chunks(256) {
        let labels = labeller.label_batch(sg_mps, sc_mps, batch)?;
        successes += labels.iter().filter(|&&l| l).count();
        on_batch(batch.len());
    }
    Ok(SamplingEstimate::from_counts(successes, rollouts))
}
