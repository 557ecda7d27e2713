//! Everything learned for one (S_g, S_c) pair: the boundary, its held-out accuracy and D_FT.

use serde::{Deserialize, Serialize};

use crate::active::{learn_boundary, HeldOutSet, IterationRecord, StopReason};
use crate::depth::{is_deep_success, success_depth};
use crate::probability::rho_monte_carlo;
use crate::{
    ActiveLearningSettings, BoundaryClassifier, Labeller, LearnError, OffsetBounds, RhoSettings,
    Sigma,
};

/// Settings shared by every pair of a build.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairSettings {
    pub active_learning: ActiveLearningSettings,
    /// Held-out offsets per pair (uniform in the box, own seed, outside the budget): the true
    /// accuracy every report quotes.
    pub holdout_samples: usize,
    /// Calibration offsets per pair, drawn from N(0, `calibration_sigma`) (own seed, outside the
    /// budget, never used for training): D_FT is calibrated on them, where rho's probability
    /// mass lies. 0: calibrate on the uniform held-out set instead (what model files written
    /// before this field existed did, hence its serde default).
    #[serde(default)]
    pub calibration_samples: usize,
    /// The pose uncertainty the calibration offsets are drawn with. Default SPEC's high level
    /// (12 mm, 15 deg), the widest the planner is meant to face.
    #[serde(default = "high_sigma")]
    pub calibration_sigma: Sigma,
    /// Margin of the D_FT rule in standard deviations of the calibration set's error balance
    /// (see [`calibrate_d_ft`]). 0: the plain count balance (what model files written before
    /// this field existed used, hence its serde default).
    #[serde(default)]
    pub d_ft_margin_sd: f64,
}

fn high_sigma() -> Sigma {
    Sigma::HIGH
}

impl Default for PairSettings {
    fn default() -> Self {
        Self {
            active_learning: ActiveLearningSettings::default(),
            holdout_samples: 300,
            calibration_samples: 300,
            calibration_sigma: Sigma::HIGH,
            d_ft_margin_sd: 1.0,
        }
    }
}

impl PairSettings {
    pub fn validate(&self) -> Result<(), LearnError> {
        if self.holdout_samples < 50 {
            return Err(LearnError::InvalidParameter {
                field: "holdout_samples",
                value: self.holdout_samples.to_string(),
                allowed: ">= 50",
            });
        }
        if self.calibration_samples != 0 && self.calibration_samples < 50 {
            return Err(LearnError::InvalidParameter {
                field: "calibration_samples",
                value: self.calibration_samples.to_string(),
                allowed: "0 or >= 50",
            });
        }
        if !(self.d_ft_margin_sd.is_finite() && (0.0..=5.0).contains(&self.d_ft_margin_sd)) {
            return Err(LearnError::InvalidParameter {
                field: "d_ft_margin_sd",
                value: self.d_ft_margin_sd.to_string(),
                allowed: "[0, 5]",
            });
        }
        Sigma::new(
            self.calibration_sigma.sigma_r_m,
            self.calibration_sigma.sigma_phi_rad,
        )?;
        self.active_learning.validate()
    }
}

/// The calibration set of a pair and what the calibrated model says on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalibrationSummary {
    pub samples: usize,
    /// Simulated successes among them.
    pub successes: usize,
    /// Offsets among them that rho counts as successes (predicted, SD >= D_FT): by the D_FT
    /// rule not more than `successes`, up to the query-time depth test's rare disagreements
    /// with the exact SD.
    pub deep_successes: usize,
}

/// True accuracy of a pair's classifier on its held-out set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HoldoutSummary {
    pub samples: usize,
    pub accuracy: f64,
    /// Predicted success, simulated failure.
    pub false_positives: usize,
    /// Predicted failure, simulated success.
    pub false_negatives: usize,
    /// Simulated successes among the held-out offsets.
    pub successes: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairModel {
    pub sg_mps: f64,
    pub sc_mps: f64,
    pub classifier: BoundaryClassifier,
    /// Failure threshold distance, in scaled offset units: a query offset counts as a success only
    /// if predicted success with SD >= d_ft.
    pub d_ft: f64,
    /// Labelled offsets spent by active learning.
    pub samples: usize,
    pub stop: StopReason,
    pub holdout: HoldoutSummary,
    /// Absent in models calibrated on the uniform held-out set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub calibration: Option<CalibrationSummary>,
    pub history: Vec<IterationRecord>,
}

impl PairModel {
    /// rho(sigma) for this pair by Monte Carlo through the classifier.
    pub fn rho(
        &self,
        bounds: &OffsetBounds,
        sigma: &Sigma,
        settings: &RhoSettings,
    ) -> Result<f64, LearnError> {
        rho_monte_carlo(&self.classifier, self.d_ft, bounds, sigma, settings)
    }

    /// Labelled offsets at which the held-out accuracy first reached `target` (None if never).
    pub fn samples_to_holdout_accuracy(&self, target: f64) -> Option<usize> {
        self.history
            .iter()
            .find(|r| r.holdout_accuracy.is_some_and(|a| a >= target))
            .map(|r| r.samples)
    }
}

/// D_FT rule ("count-conservative"): the smallest depth d such that, on the held-out set, the
/// rule "predicted success and SD >= d" admits no more simulated failures than it turns away
/// simulated successes, i.e. it never over-counts successes on independent data.
///
/// The paper's literal D_FT (every held-out point with SD >= D_FT a success, i.e. the deepest false
/// positive) is hostage to the classifier's own error a few hundred samples leave: on an ellipsoid
/// learned to 98-99% it erodes rho by 5-30 points, far more than the boundary error it guards
/// against. Balancing the two error counts keeps rho a lower estimate without that erosion.
/// Zero when false negatives already outnumber false positives by the margin.
///
/// `holdout` is the calibration set when there is one: offsets drawn from the pose uncertainty
/// rho is asked about, so that "never over-counts" holds where rho's mass is. (Calibrated on
/// offsets uniform in the +-40 mm, +-50 deg box, most of which lie far from the nominal pose,
/// the rule balanced errors made out there against those near it.)
///
/// `margin_sd` asks for more than a balance on this one sample: with A simulated failures
/// admitted and R simulated successes turned away, the balance A - R is a sum of A + R errors of
/// +-1, so its standard deviation over calibration samples is about sqrt(A + R); D_FT is the
/// smallest d with A - R + margin_sd sqrt(A + R) <= 0, i.e. "no over-count" holds for the pair's
/// true error balance with one-sided confidence Phi(margin_sd), not only on these 300 offsets.
/// (With the balance alone, P1 at S_g 0.4, S_c 0.03 met it on a calibration set that happened to
/// hold few false positives, and rho came out 1.9 points above extensive sampling, above its
/// 95% interval.)
pub fn calibrate_d_ft(
    classifier: &BoundaryClassifier,
    holdout: &HeldOutSet,
    margin_sd: f64,
) -> f64 {
    let BoundaryClassifier::Svm(svm) = classifier else {
        return 0.0;
    };
    let failures: Vec<_> = svm
        .support_vectors
        .iter()
        .zip(&svm.weights)
        .filter(|(_, w)| **w < 0.0)
        .map(|(p, _)| *p)
        .collect();
    let mut fp_depths = Vec::new();
    let mut tp_depths = Vec::new();
    let mut false_negatives = 0usize;
    for (p, &label) in holdout.points.iter().zip(&holdout.labels) {
        match (classifier.predict(p), label) {
            (true, _) => {
                // No boundary crossing on any ray: deeper than anything in the box.
                let sd = success_depth(classifier, p, &failures).unwrap_or(f64::INFINITY);
                if label {
                    tp_depths.push(sd);
                } else {
                    fp_depths.push(sd);
                }
            }
            (false, true) => false_negatives += 1,
            (false, false) => {}
        }
    }
    let admitted = |d: f64| fp_depths.iter().filter(|&&s| s >= d).count() as f64;
    let rejected = |d: f64| (false_negatives + tp_depths.iter().filter(|&&s| s < d).count()) as f64;
    let balanced = |d: f64| {
        let (a, r) = (admitted(d), rejected(d));
        a - r + margin_sd * (a + r).sqrt() <= 0.0
    };
    let mut candidates: Vec<f64> = fp_depths
        .iter()
        .filter(|s| s.is_finite())
        .map(|s| s * (1.0 + 1e-9) + 1e-12)
        .collect();
    candidates.sort_by(f64::total_cmp);
    std::iter::once(0.0)
        .chain(candidates)
        .find(|&d| balanced(d))
        .unwrap_or(0.0)
}

/// Learns one pair: held-out set first (so its accuracy can be recorded per iteration), active
/// learning, then D_FT from the held-out set.
pub fn learn_pair(
    labeller: &dyn Labeller,
    sg_mps: f64,
    sc_mps: f64,
    bounds: &OffsetBounds,
    settings: &PairSettings,
    seed: u64,
) -> Result<PairModel, LearnError> {
    settings.validate()?;
    let holdout = HeldOutSet::draw(
        labeller,
        sg_mps,
        sc_mps,
        bounds,
        settings.holdout_samples,
        split_seed(seed, 1),
    )?;
    let learned = learn_boundary(
        labeller,
        sg_mps,
        sc_mps,
        bounds,
        &settings.active_learning,
        split_seed(seed, 0),
        Some(&holdout),
    )?;
    let (mut fp, mut fneg) = (0, 0);
    for (p, &l) in holdout.points.iter().zip(&holdout.labels) {
        match (learned.classifier.predict(p), l) {
            (true, false) => fp += 1,
            (false, true) => fneg += 1,
            _ => {}
        }
    }
    let n = holdout.points.len();
    let (d_ft, calibration) = if settings.calibration_samples > 0 {
        let set = HeldOutSet::draw_gaussian(
            labeller,
            sg_mps,
            sc_mps,
            bounds,
            &settings.calibration_sigma,
            settings.calibration_samples,
            split_seed(seed, 2),
        )?;
        let d_ft = calibrate_d_ft(&learned.classifier, &set, settings.d_ft_margin_sd);
        let deep_successes = set
            .points
            .iter()
            .filter(|p| is_deep_success(&learned.classifier, p, d_ft))
            .count();
        let summary = CalibrationSummary {
            samples: set.points.len(),
            successes: set.labels.iter().filter(|&&l| l).count(),
            deep_successes,
        };
        (d_ft, Some(summary))
    } else {
        (
            calibrate_d_ft(&learned.classifier, &holdout, settings.d_ft_margin_sd),
            None,
        )
    };
    Ok(PairModel {
        sg_mps,
        sc_mps,
        d_ft,
        samples: learned.points.len(),
        stop: learned.stop,
        holdout: HoldoutSummary {
            samples: n,
            accuracy: (n - fp - fneg) as f64 / n as f64,
            false_positives: fp,
            false_negatives: fneg,
            successes: holdout.labels.iter().filter(|&&l| l).count(),
        },
        calibration,
        history: learned.history,
        classifier: learned.classifier,
    })
}

/// Independent stream seeds from one seed (splitmix64 finaliser).
pub fn split_seed(seed: u64, stream: u64) -> u64 {
    let mut z = seed ^ stream.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}
