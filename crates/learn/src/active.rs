//! Active learning of one pair's grasping success boundary (SPEC section 2, paper Sec. IV-A).
//!
//! A small space-filling initial design (the nominal pose plus a Latin hypercube), then batches
//! that mix exploration (a few random candidates, keeping the one farthest from every labelled
//! offset, so sparsely sampled regions are filled first) and exploitation (for pairs of nearby
//! opposite-label support vectors, the point between them on the current boundary, plus short
//! random slides along the boundary from there, spread by farthest-point selection). The
//! exploitation weight starts at one half and rises by a step when the prediction accuracy rose
//! after the last batch, falls when it fell.
//!
//! Prediction accuracy is the share of labels the current classifier predicted correctly *before*
//! the offsets were simulated, over the last `accuracy_window` exploration offsets. Exploitation
//! offsets sit on the boundary by construction, where a prediction is a coin toss; counting them
//! would measure how sharp the boundary is rather than how often the classifier is right.

use std::collections::VecDeque;

use rand::Rng;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::classifier::{
    BoundaryClassifier, DecisionFunction, HyperparamSelection, SvmBoundary, SvmHyperparams,
};
use crate::offset::dist2;
use crate::{Labeller, LearnError, OffsetBounds, ScaledPoint, Sigma};

/// Opposite-label partners per support vector whose midpoints are exploitation candidates.
const EXPLOITATION_PARTNERS: usize = 3;
/// Tangential moves tried from each pair point, and their largest length (scaled units).
const SLIDES_PER_CANDIDATE: usize = 2;
const MAX_SLIDE: f64 = 0.15;
/// Draws from the pose uncertainty scored per refinement batch; the batch's exploitation offsets
/// are those nearest the boundary.
const REFINEMENT_CANDIDATES: usize = 400;
/// Refinement offsets near the boundary closer than this (scaled units, 2 mm / 2.5 deg) to a
/// labelled offset are skipped: a label there adds little.
const REFINEMENT_SEPARATION: f64 = 0.05;
/// Share of a refinement batch picked near the boundary; the rest explores the same mass.
const REFINEMENT_EXPLOITATION_WEIGHT: f64 = 0.5;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActiveLearningSettings {
    /// Size of the initial design (the nominal pose plus a Latin hypercube).
    pub initial_samples: usize,
    pub batch_size: usize,
    /// Sample budget, initial design included (SPEC default 500).
    pub budget: usize,
    /// Stop when the prediction accuracy reaches this (SPEC default 0.96).
    pub target_accuracy: f64,
    /// Number of most recent exploration offsets the prediction accuracy is measured over (100: a
    /// standard error of 2 points at 96%).
    pub accuracy_window: usize,
    /// Random candidates drawn per exploration pick (the one farthest from the labelled offsets
    /// is kept). Few candidates keep the bias mild, so that the exploration offsets stay close to
    /// uniform and their prediction accuracy is an honest estimate of the true accuracy; many
    /// candidates push every pick to the box's empty corners, where everything is predicted right
    /// and the loop stops with a coarse boundary.
    pub exploration_candidates: usize,
    /// Change of the exploitation weight per iteration.
    pub weight_step: f64,
    /// Bounds of the exploitation weight.
    pub min_exploitation_weight: f64,
    pub max_exploitation_weight: f64,
    /// Exploitation midpoints closer than this (scaled units) to a labelled offset are skipped.
    pub min_separation: f64,
    /// Cross-validation is re-run when the labelled set has grown by this factor since the last
    /// one; in between, refits reuse the chosen (gamma, C).
    pub reselect_growth: f64,
    pub hyperparams: HyperparamSelection,
    /// Labelled offsets added after the stop, inside the pose uncertainty's probability mass
    /// (see [`learn_boundary`]'s refinement phase), within the budget. 0: none (what model files
    /// written before this field existed did, hence its serde default).
    #[serde(default)]
    pub refinement_samples: usize,
    /// Offsets per refinement batch (one refit each). Larger than `batch_size`: the refinement
    /// adds labels where they overlap most, so the C = 1000 fits there take ~0.1 s each, and the
    /// boundary moves little between two batches of the same region.
    #[serde(default = "refinement_batch_default")]
    pub refinement_batch_size: usize,
    /// The pose uncertainty whose mass the refinement samples: SPEC's high level by default, the
    /// widest the planner is meant to face (its core contains the lower levels' cores).
    #[serde(default = "high_sigma")]
    pub refinement_sigma: Sigma,
}

fn high_sigma() -> Sigma {
    Sigma::HIGH
}

fn refinement_batch_default() -> usize {
    25
}

impl Default for ActiveLearningSettings {
    fn default() -> Self {
        Self {
            initial_samples: 20,
            batch_size: 10,
            budget: 500,
            target_accuracy: 0.96,
            accuracy_window: 100,
            exploration_candidates: 4,
            weight_step: 0.1,
            min_exploitation_weight: 0.2,
            max_exploitation_weight: 0.8,
            min_separation: 0.01,
            reselect_growth: 1.25,
            hyperparams: HyperparamSelection::default(),
            refinement_samples: 100,
            refinement_batch_size: refinement_batch_default(),
            refinement_sigma: Sigma::HIGH,
        }
    }
}

impl ActiveLearningSettings {
    pub fn validate(&self) -> Result<(), LearnError> {
        let check = |ok: bool, field: &'static str, value: String, allowed: &'static str| {
            if ok {
                Ok(())
            } else {
                Err(LearnError::InvalidParameter {
                    field,
                    value,
                    allowed,
                })
            }
        };
        check(
            self.initial_samples >= 2,
            "initial_samples",
            self.initial_samples.to_string(),
            ">= 2",
        )?;
        check(
            self.batch_size >= 1,
            "batch_size",
            self.batch_size.to_string(),
            ">= 1",
        )?;
        check(
            self.budget >= self.initial_samples,
            "budget",
            self.budget.to_string(),
            ">= initial_samples",
        )?;
        check(
            self.target_accuracy > 0.0 && self.target_accuracy <= 1.0,
            "target_accuracy",
            self.target_accuracy.to_string(),
            "(0, 1]",
        )?;
        check(
            self.accuracy_window >= 1,
            "accuracy_window",
            self.accuracy_window.to_string(),
            ">= 1",
        )?;
        check(
            self.exploration_candidates >= 1,
            "exploration_candidates",
            self.exploration_candidates.to_string(),
            ">= 1",
        )?;
        check(
            (0.0..=1.0).contains(&self.min_exploitation_weight)
                && self.min_exploitation_weight <= self.max_exploitation_weight
                && self.max_exploitation_weight <= 1.0,
            "min_exploitation_weight / max_exploitation_weight",
            format!(
                "{} / {}",
                self.min_exploitation_weight, self.max_exploitation_weight
            ),
            "0 <= min <= max <= 1",
        )?;
        check(
            self.weight_step >= 0.0 && self.weight_step.is_finite(),
            "weight_step",
            self.weight_step.to_string(),
            ">= 0",
        )?;
        check(
            self.reselect_growth >= 1.0,
            "reselect_growth",
            self.reselect_growth.to_string(),
            ">= 1",
        )?;
        check(
            self.refinement_batch_size >= 1,
            "refinement_batch_size",
            self.refinement_batch_size.to_string(),
            ">= 1",
        )?;
        Sigma::new(
            self.refinement_sigma.sigma_r_m,
            self.refinement_sigma.sigma_phi_rad,
        )?;
        self.hyperparams.validate()
    }
}

/// Why the loop ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    AccuracyReached,
    BudgetSpent,
}

/// Which part of the loop a batch belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// SPEC section 2's loop over the whole sampling box, up to its stop.
    #[default]
    Boundary,
    /// After the stop: offsets inside the pose uncertainty's probability mass.
    Refinement,
}

/// One iteration of the loop, recorded after its batch was labelled and the classifier refitted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IterationRecord {
    /// Labelled offsets so far (initial design included).
    pub samples: usize,
    #[serde(default)]
    pub phase: Phase,
    /// Boundary phase: windowed prediction accuracy, `None` until the window has filled.
    /// Refinement phase: the share predicted right among all its exploration offsets so far
    /// (drawn from the pose uncertainty, so an estimate of the accuracy where rho's mass is).
    pub prediction_accuracy: Option<f64>,
    /// Share of the batch drawn by exploration (1 - exploitation weight).
    pub exploration_weight: f64,
    /// Exploration / exploitation offsets actually in the batch.
    pub explored: usize,
    pub exploited: usize,
    /// Accuracy of the refitted classifier on the held-out set, when one was given; recorded for
    /// reporting only, never used by the loop.
    pub holdout_accuracy: Option<f64>,
}

/// Result of one pair's active learning.
#[derive(Debug, Clone, PartialEq)]
pub struct LearnedBoundary {
    pub classifier: BoundaryClassifier,
    pub points: Vec<ScaledPoint>,
    pub labels: Vec<bool>,
    pub history: Vec<IterationRecord>,
    pub stop: StopReason,
}

/// Labelled offsets, not counted in the budget, for true accuracy.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldOutSet {
    pub points: Vec<ScaledPoint>,
    pub labels: Vec<bool>,
}

impl HeldOutSet {
    /// `n` offsets uniform in the sampling box, labelled by `labeller`.
    pub fn draw(
        labeller: &dyn Labeller,
        sg_mps: f64,
        sc_mps: f64,
        bounds: &OffsetBounds,
        n: usize,
        seed: u64,
    ) -> Result<Self, LearnError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let points: Vec<ScaledPoint> = (0..n).map(|_| uniform_point(&mut rng)).collect();
        let labels = label(labeller, sg_mps, sc_mps, bounds, &points)?;
        Ok(Self { points, labels })
    }

    /// `n` offsets drawn from N(0, sigma) and kept only inside the sampling box (rho counts the
    /// few outside as failures without asking the classifier), labelled by `labeller`.
    pub fn draw_gaussian(
        labeller: &dyn Labeller,
        sg_mps: f64,
        sc_mps: f64,
        bounds: &OffsetBounds,
        sigma: &Sigma,
        n: usize,
        seed: u64,
    ) -> Result<Self, LearnError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut points = Vec::with_capacity(n);
        while points.len() < n {
            let p = bounds.scale(&sigma.draw(&mut rng));
            if crate::offset::in_box(&p) {
                points.push(p);
            }
        }
        let labels = label(labeller, sg_mps, sc_mps, bounds, &points)?;
        Ok(Self { points, labels })
    }

    pub fn accuracy(&self, classifier: &BoundaryClassifier) -> f64 {
        if self.points.is_empty() {
            return f64::NAN;
        }
        let correct = self
            .points
            .iter()
            .zip(&self.labels)
            .filter(|(p, l)| classifier.predict(p) == **l)
            .count();
        correct as f64 / self.points.len() as f64
    }
}

pub(crate) fn uniform_point(rng: &mut ChaCha8Rng) -> ScaledPoint {
    [
        rng.gen_range(-1.0..=1.0),
        rng.gen_range(-1.0..=1.0),
        rng.gen_range(-1.0..=1.0),
    ]
}

fn label(
    labeller: &dyn Labeller,
    sg_mps: f64,
    sc_mps: f64,
    bounds: &OffsetBounds,
    points: &[ScaledPoint],
) -> Result<Vec<bool>, LearnError> {
    let offsets: Vec<_> = points.iter().map(|p| bounds.unscale(p)).collect();
    let labels = labeller.label_batch(sg_mps, sc_mps, &offsets)?;
    if labels.len() != offsets.len() {
        return Err(LearnError::Labeller(crate::LabelError {
            sg_mps,
            sc_mps,
            count: offsets.len(),
            message: format!("returned {} labels", labels.len()),
        }));
    }
    Ok(labels)
}

/// Latin hypercube of `n` points in [-1, 1]^3.
fn latin_hypercube(n: usize, rng: &mut ChaCha8Rng) -> Vec<ScaledPoint> {
    use rand::seq::SliceRandom;
    let mut axes: Vec<Vec<usize>> = (0..3).map(|_| (0..n).collect()).collect();
    for a in &mut axes {
        a.shuffle(rng);
    }
    (0..n)
        .map(|i| {
            let mut p = [0.0; 3];
            for (j, a) in axes.iter().enumerate() {
                let u = (a[i] as f64 + rng.gen::<f64>()) / n as f64;
                p[j] = 2.0 * u - 1.0;
            }
            p
        })
        .collect()
}

/// The "midpoint" of an opposite-label support-vector pair, taken where the segment between them
/// crosses the current boundary f = 0: the input-space counterpart of the midpoint in feature space
/// (where the two margins' midpoint lies on the separating hyperplane). The plain midpoint when
/// the segment does not change sign.
fn boundary_point_between(svm: &SvmBoundary, a: &ScaledPoint, b: &ScaledPoint) -> ScaledPoint {
    let at = |t: f64| {
        [
            a[0] + t * (b[0] - a[0]),
            a[1] + t * (b[1] - a[1]),
            a[2] + t * (b[2] - a[2]),
        ]
    };
    let (fa, fb) = (svm.value(a), svm.value(b));
    if fa.signum() == fb.signum() {
        return at(0.5);
    }
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if (svm.value(&at(mid)) >= 0.0) == (fa >= 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    at(0.5 * (lo + hi))
}

/// A random step of up to MAX_SLIDE in the tangent plane of the boundary at `c`, pulled back onto
/// f = 0 by Newton steps along the gradient; `None` if that leaves the box or does not converge.
fn slide_along_boundary(
    svm: &SvmBoundary,
    c: &ScaledPoint,
    rng: &mut ChaCha8Rng,
) -> Option<ScaledPoint> {
    let (_, g) = svm.value_and_gradient(c);
    let gn = crate::offset::norm(&g);
    if gn == 0.0 {
        return None;
    }
    let n = [g[0] / gn, g[1] / gn, g[2] / gn];
    let r = uniform_point(rng);
    let along = r[0] * n[0] + r[1] * n[1] + r[2] * n[2];
    let t = [
        r[0] - along * n[0],
        r[1] - along * n[1],
        r[2] - along * n[2],
    ];
    let tn = crate::offset::norm(&t);
    if tn < 1e-9 {
        return None;
    }
    let len = rng.gen_range(0.0..MAX_SLIDE);
    let mut x = [
        c[0] + len * t[0] / tn,
        c[1] + len * t[1] / tn,
        c[2] + len * t[2] / tn,
    ];
    for _ in 0..10 {
        let (f, g) = svm.value_and_gradient(&x);
        let g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if g2 < 1e-24 {
            return None;
        }
        for j in 0..3 {
            x[j] -= f / g2 * g[j];
        }
    }
    (svm.value(&x).abs() < 1e-6 * (1.0 + svm.bias.abs()) && crate::offset::in_box(&x)).then_some(x)
}

/// Incremental learner state: the labelled set, the classifier and the (gamma, C) in use.
struct Learner<'a> {
    settings: &'a ActiveLearningSettings,
    points: Vec<ScaledPoint>,
    labels: Vec<bool>,
    classifier: BoundaryClassifier,
    hyperparams: Option<SvmHyperparams>,
    selected_at: usize,
    /// No new cross-validation at refits (the refinement phase reuses the boundary phase's
    /// choice).
    hyperparams_frozen: bool,
    seed: u64,
}

impl Learner<'_> {
    fn refit(&mut self) -> Result<(), LearnError> {
        let both = self.labels.iter().any(|&l| l) && self.labels.iter().any(|&l| !l);
        if !both {
            self.classifier = BoundaryClassifier::Constant {
                success: self.labels[0],
            };
            return Ok(());
        }
        let n = self.points.len();
        let stale = match self.hyperparams {
            None => true,
            Some(_) if self.hyperparams_frozen => false,
            Some(_) => n as f64 >= self.selected_at as f64 * self.settings.reselect_growth,
        };
        // Cross-validation needs a few labels of each class in every fold.
        let minority = self
            .labels
            .iter()
            .filter(|&&l| l)
            .count()
            .min(self.labels.iter().filter(|&&l| !l).count());
        if stale && minority >= self.settings.hyperparams.folds {
            self.hyperparams = Some(self.settings.hyperparams.select(
                &self.points,
                &self.labels,
                self.seed ^ n as u64,
            )?);
            self.selected_at = n;
        }
        let h = self.hyperparams.unwrap_or(SvmHyperparams {
            gamma: self.settings.hyperparams.gammas[0],
            c: *self
                .settings
                .hyperparams
                .cs
                .last()
                .expect("validated non-empty"),
        });
        self.classifier = BoundaryClassifier::fit(
            &self.points,
            &self.labels,
            h,
            self.settings.hyperparams.solver_eps,
        )?;
        Ok(())
    }

    fn nearest_sample_dist2(&self, p: &ScaledPoint, extra: &[ScaledPoint]) -> f64 {
        self.points
            .iter()
            .chain(extra)
            .map(|q| dist2(p, q))
            .fold(f64::INFINITY, f64::min)
    }

    /// Boundary points between each support vector and its few nearest opposite-label support
    /// vectors, spread out by farthest-point selection.
    fn exploitation_points(&self, count: usize, rng: &mut ChaCha8Rng) -> Vec<ScaledPoint> {
        let BoundaryClassifier::Svm(svm) = &self.classifier else {
            return Vec::new();
        };
        let sv = &svm.support_vectors;
        let w = &svm.weights;
        let mut candidates: Vec<ScaledPoint> = Vec::new();
        for i in 0..sv.len() {
            let mut opposite: Vec<usize> = (0..sv.len())
                .filter(|&j| (w[j] > 0.0) != (w[i] > 0.0))
                .collect();
            opposite.sort_by(|&a, &b| dist2(&sv[i], &sv[a]).total_cmp(&dist2(&sv[i], &sv[b])));
            for &j in opposite.iter().take(EXPLOITATION_PARTNERS) {
                candidates.push(boundary_point_between(svm, &sv[i], &sv[j]));
            }
        }
        // Pair points repeat once the support vectors settle; slid along the boundary they fill
        // its gaps, which the farthest-point selection then prefers.
        let slid: Vec<ScaledPoint> = candidates
            .iter()
            .flat_map(|c| {
                (0..SLIDES_PER_CANDIDATE)
                    .filter_map(|_| slide_along_boundary(svm, c, rng))
                    .collect::<Vec<_>>()
            })
            .collect();
        candidates.extend(slid);
        self.farthest_points(&candidates, count, &[])
    }

    fn exploration_points(
        &self,
        count: usize,
        already: &[ScaledPoint],
        rng: &mut ChaCha8Rng,
    ) -> Vec<ScaledPoint> {
        let mut picked: Vec<ScaledPoint> = already.to_vec();
        let mut out = Vec::with_capacity(count);
        for _ in 0..count {
            let best = (0..self.settings.exploration_candidates)
                .map(|_| uniform_point(rng))
                .map(|c| (self.nearest_sample_dist2(&c, &picked), c))
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, c)| c)
                .expect("at least one candidate");
            picked.push(best);
            out.push(best);
        }
        out
    }

    /// Offsets drawn from N(0, sigma) that fall inside the box (rho counts the rest as failures
    /// without asking the classifier).
    fn mass_draws(
        count: usize,
        sigma: &Sigma,
        bounds: &OffsetBounds,
        rng: &mut ChaCha8Rng,
    ) -> Vec<ScaledPoint> {
        let mut out = Vec::with_capacity(count);
        while out.len() < count {
            let p = bounds.scale(&sigma.draw(rng));
            if crate::offset::in_box(&p) {
                out.push(p);
            }
        }
        out
    }

    /// Refinement exploitation: of REFINEMENT_CANDIDATES draws from the pose uncertainty, the
    /// ones closest to the current boundary (first-order distance |f| / |grad f|), skipping any
    /// within REFINEMENT_SEPARATION of a labelled or picked offset. These are the offsets whose
    /// label the classifier is least sure of, in proportion to how much they weigh in rho (a
    /// farthest-point spread would push them to the Gaussian's tails).
    fn uncertain_points_in_mass(
        &self,
        count: usize,
        sigma: &Sigma,
        bounds: &OffsetBounds,
        rng: &mut ChaCha8Rng,
    ) -> Vec<ScaledPoint> {
        let BoundaryClassifier::Svm(svm) = &self.classifier else {
            return Vec::new();
        };
        let mut scored: Vec<(f64, ScaledPoint)> =
            Self::mass_draws(REFINEMENT_CANDIDATES, sigma, bounds, rng)
                .into_iter()
                .map(|p| {
                    let (f, g) = svm.value_and_gradient(&p);
                    let gn = crate::offset::norm(&g);
                    let d = if gn > 0.0 {
                        f.abs() / gn
                    } else {
                        f64::INFINITY
                    };
                    (d, p)
                })
                .collect();
        scored.sort_by(|a, b| a.0.total_cmp(&b.0));
        let sep2 = REFINEMENT_SEPARATION * REFINEMENT_SEPARATION;
        let mut picked: Vec<ScaledPoint> = Vec::with_capacity(count);
        for (_, p) in scored {
            if picked.len() == count {
                break;
            }
            if self.nearest_sample_dist2(&p, &picked) > sep2 {
                picked.push(p);
            }
        }
        picked
    }

    /// Refinement exploration: plain draws from the pose uncertainty (no bias toward empty
    /// regions: within the Gaussian that would mean its tails), so that their prediction
    /// accuracy estimates the classifier's accuracy where rho's mass is.
    fn exploration_in_mass(
        count: usize,
        sigma: &Sigma,
        bounds: &OffsetBounds,
        rng: &mut ChaCha8Rng,
    ) -> Vec<ScaledPoint> {
        Self::mass_draws(count, sigma, bounds, rng)
    }

    /// Up to `count` of `candidates`, each the farthest from the labelled offsets and the ones
    /// already picked, skipping any closer than `min_separation`.
    fn farthest_points(
        &self,
        candidates: &[ScaledPoint],
        count: usize,
        already: &[ScaledPoint],
    ) -> Vec<ScaledPoint> {
        let min_sep2 = self.settings.min_separation.powi(2);
        let mut picked: Vec<ScaledPoint> = already.to_vec();
        let mut out = Vec::with_capacity(count);
        while out.len() < count {
            let best = candidates
                .iter()
                .map(|c| (self.nearest_sample_dist2(c, &picked), c))
                .filter(|(d2, _)| *d2 > min_sep2)
                .max_by(|a, b| a.0.total_cmp(&b.0));
            match best {
                Some((_, c)) => {
                    picked.push(*c);
                    out.push(*c);
                }
                None => break,
            }
        }
        out
    }
}

/// Runs active learning for one pair. `holdout`, when given, is only scored after each refit.
pub fn learn_boundary(
    labeller: &dyn Labeller,
    sg_mps: f64,
    sc_mps: f64,
    bounds: &OffsetBounds,
    settings: &ActiveLearningSettings,
    seed: u64,
    holdout: Option<&HeldOutSet>,
) -> Result<LearnedBoundary, LearnError> {
    settings.validate()?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut initial = vec![[0.0; 3]];
    initial.extend(latin_hypercube(settings.initial_samples - 1, &mut rng));
    let labels = label(labeller, sg_mps, sc_mps, bounds, &initial)?;
    let mut learner = Learner {
        settings,
        points: initial,
        labels,
        classifier: BoundaryClassifier::Constant { success: false },
        hyperparams: None,
        selected_at: 0,
        hyperparams_frozen: false,
        seed,
    };
    learner.refit()?;

    let mut exploitation_weight = 0.5;
    let mut window: VecDeque<bool> = VecDeque::with_capacity(settings.accuracy_window);
    let mut last_accuracy: Option<f64> = None;
    let mut history = Vec::new();
    let mut stop = StopReason::BudgetSpent;
    while learner.points.len() < settings.budget {
        let batch = settings
            .batch_size
            .min(settings.budget - learner.points.len());
        let wanted = (exploitation_weight * batch as f64).round() as usize;
        let exploit = learner.exploitation_points(wanted, &mut rng);
        let explore = learner.exploration_points(batch - exploit.len(), &exploit, &mut rng);
        let new_points: Vec<ScaledPoint> = exploit.iter().chain(&explore).copied().collect();
        let predicted: Vec<bool> = new_points
            .iter()
            .map(|p| learner.classifier.predict(p))
            .collect();
        let new_labels = label(labeller, sg_mps, sc_mps, bounds, &new_points)?;
        for i in exploit.len()..new_points.len() {
            if window.len() == settings.accuracy_window {
                window.pop_front();
            }
            window.push_back(predicted[i] == new_labels[i]);
        }
        learner.points.extend(new_points);
        learner.labels.extend(new_labels);
        learner.refit()?;

        let accuracy = (window.len() == settings.accuracy_window)
            .then(|| window.iter().filter(|&&c| c).count() as f64 / window.len() as f64);
        if let (Some(now), Some(before)) = (accuracy, last_accuracy) {
            if now > before {
                exploitation_weight += settings.weight_step;
            } else if now < before {
                exploitation_weight -= settings.weight_step;
            }
            exploitation_weight = exploitation_weight.clamp(
                settings.min_exploitation_weight,
                settings.max_exploitation_weight,
            );
        }
        history.push(IterationRecord {
            samples: learner.points.len(),
            phase: Phase::Boundary,
            prediction_accuracy: accuracy,
            exploration_weight: 1.0 - exploitation_weight,
            explored: explore.len(),
            exploited: exploit.len(),
            holdout_accuracy: holdout.map(|h| h.accuracy(&learner.classifier)),
        });
        tracing::debug!(
            sg_mps,
            sc_mps,
            samples = learner.points.len(),
            ?accuracy,
            exploitation_weight,
            "active-learning iteration"
        );
        last_accuracy = accuracy.or(last_accuracy);
        if accuracy.is_some_and(|a| a >= settings.target_accuracy) {
            stop = StopReason::AccuracyReached;
            break;
        }
    }
    refine_in_mass(
        &mut learner,
        labeller,
        sg_mps,
        sc_mps,
        bounds,
        &mut rng,
        holdout,
        &mut history,
    )?;
    Ok(LearnedBoundary {
        classifier: learner.classifier,
        points: learner.points,
        labels: learner.labels,
        history,
        stop,
    })
}

/// The refinement phase: `refinement_samples` more labelled offsets (within the budget), all drawn
/// from the pose uncertainty N(0, `refinement_sigma`), half picked near the current boundary
/// (the draws it is least sure of), half exploring the same mass.
///
/// Why: rho integrates the success indicator against that Gaussian, so a boundary error costs rho
/// in proportion to the Gaussian's density where it is made. The boundary phase samples the whole
/// box, of which the high uncertainty's 1-sigma ellipsoid is about 1.4%: on P1 it stopped with
/// 10-30 of ~220 labelled offsets there, and the classifier was right on only 86-94% of fresh
/// rollouts from that Gaussian on the pairs where rho_AL fell more than 5 points below extensive
/// sampling (false negatives and false positives in the core; D_FT was 0 on four of the five,
/// so neither D_FT nor the probability estimate was at fault).
#[allow(clippy::too_many_arguments)]
fn refine_in_mass(
    learner: &mut Learner<'_>,
    labeller: &dyn Labeller,
    sg_mps: f64,
    sc_mps: f64,
    bounds: &OffsetBounds,
    rng: &mut ChaCha8Rng,
    holdout: Option<&HeldOutSet>,
    history: &mut Vec<IterationRecord>,
) -> Result<(), LearnError> {
    let settings = learner.settings;
    let sigma = settings.refinement_sigma;
    let until = (learner.points.len() + settings.refinement_samples).min(settings.budget);
    // The boundary phase's cross-validated (gamma, C) is kept: a selection over ~300 labels,
    // many of them overlapping near the boundary, costs ~1 s of C = 1000 fits, and on P1 the
    // refinement's results did not change with re-selection.
    learner.hyperparams_frozen = true;
    let (mut explored_total, mut correct_total) = (0usize, 0usize);
    while learner.points.len() < until {
        let batch = settings
            .refinement_batch_size
            .min(until - learner.points.len());
        let wanted = (REFINEMENT_EXPLOITATION_WEIGHT * batch as f64).round() as usize;
        let exploit = learner.uncertain_points_in_mass(wanted, &sigma, bounds, rng);
        let explore = Learner::exploration_in_mass(batch - exploit.len(), &sigma, bounds, rng);
        let new_points: Vec<ScaledPoint> = exploit.iter().chain(&explore).copied().collect();
        let new_labels = label(labeller, sg_mps, sc_mps, bounds, &new_points)?;
        for (p, l) in explore.iter().zip(&new_labels[exploit.len()..]) {
            explored_total += 1;
            correct_total += usize::from(learner.classifier.predict(p) == *l);
        }
        learner.points.extend(new_points);
        learner.labels.extend(new_labels);
        learner.refit()?;
        history.push(IterationRecord {
            samples: learner.points.len(),
            phase: Phase::Refinement,
            prediction_accuracy: (explored_total > 0)
                .then(|| correct_total as f64 / explored_total as f64),
            exploration_weight: 1.0 - REFINEMENT_EXPLOITATION_WEIGHT,
            explored: explore.len(),
            exploited: exploit.len(),
            holdout_accuracy: holdout.map(|h| h.accuracy(&learner.classifier)),
        });
    }
    Ok(())
}
