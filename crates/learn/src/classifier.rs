//! The grasping success boundary (GSB) of one (S_g, S_c) pair: an RBF-kernel SVM over the scaled
//! offset space, trained with linfa-svm and evaluated directly from its support vectors.
//!
//! linfa-svm has no decision-value method; its `alpha` (already label-signed) and `rho` give
//! f(p) = sum_i alpha_i exp(-gamma |x_i - p|^2) - rho, positive on the success side. Evaluating f
//! and its gradient from the support vectors ourselves is ~3x faster than `predict` and gives the
//! gradient the success depth needs.

use linfa::prelude::*;
use linfa_svm::Svm;
use ndarray::{Array1, Array2};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::ball_proof::KernelTerm;
use crate::offset::dist2;
use crate::{LearnError, ScaledPoint};

/// A scalar field over the scaled offset space whose positive side is the success region.
pub trait DecisionFunction: Sync {
    fn value(&self, p: &ScaledPoint) -> f64;
    fn value_and_gradient(&self, p: &ScaledPoint) -> (f64, [f64; 3]);
}

/// RBF width and box constraint of one SVM fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SvmHyperparams {
    /// K(a, b) = exp(-gamma |a - b|^2) in scaled units.
    pub gamma: f64,
    /// Box constraint C (same for both classes).
    pub c: f64,
}

/// How (gamma, C) is chosen at a refit: k-fold cross-validation over a small grid on the labelled
/// set, best `score`, ties to the smoother kernel (smaller gamma) then the smaller C.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HyperparamSelection {
    pub gammas: Vec<f64>,
    pub cs: Vec<f64>,
    pub folds: usize,
    /// SMO stopping tolerance (libsvm's default 1e-3; same support vectors as 1e-7, half the time).
    pub solver_eps: f64,
    /// What the cross-validation maximises. Absent in model files written before the field
    /// existed, which used plain accuracy.
    #[serde(default)]
    pub score: CvScore,
}

/// The cross-validation score of a (gamma, C) candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CvScore {
    /// Share of held-out folds' labels predicted right.
    #[default]
    Accuracy,
    /// Mean of the success and the failure recall. The labelled set's success share is an
    /// artefact of the sampler (a box mostly of failures, plus boundary points), not the share
    /// rho is asked about; plain accuracy then prefers a kernel that gives up a small success
    /// region altogether (on P1 at S_g 0.5, S_c 0.03: 26 successes of 320 labels, 5.5% of the
    /// high uncertainty's mass, and the most accurate candidate predicted none of them).
    /// Balanced accuracy does not depend on the class shares; the count-conservative D_FT then
    /// trims whatever over-prediction remains where rho's mass is.
    BalancedAccuracy,
}

impl Default for HyperparamSelection {
    fn default() -> Self {
        Self {
            gammas: vec![2.0, 5.0, 12.0, 30.0],
            cs: vec![10.0, 1000.0],
            folds: 4,
            solver_eps: 1e-3,
            score: CvScore::BalancedAccuracy,
        }
    }
}

impl HyperparamSelection {
    pub fn validate(&self) -> Result<(), LearnError> {
        let bad = |field, value: String, allowed| {
            Err(LearnError::InvalidParameter {
                field,
                value,
                allowed,
            })
        };
        if self.gammas.is_empty() || self.gammas.iter().any(|g| !(g.is_finite() && *g > 0.0)) {
            return bad(
                "gammas",
                format!("{:?}", self.gammas),
                "non-empty, each > 0",
            );
        }
        if self.cs.is_empty() || self.cs.iter().any(|c| !(c.is_finite() && *c > 0.0)) {
            return bad("cs", format!("{:?}", self.cs), "non-empty, each > 0");
        }
        if self.folds < 2 {
            return bad("folds", self.folds.to_string(), ">= 2");
        }
        if !(self.solver_eps.is_finite() && self.solver_eps > 0.0) {
            return bad("solver_eps", self.solver_eps.to_string(), "> 0");
        }
        Ok(())
    }

    /// Cross-validated choice of (gamma, C) for the labelled set. Needs both labels present.
    pub fn select(
        &self,
        points: &[ScaledPoint],
        labels: &[bool],
        seed: u64,
    ) -> Result<SvmHyperparams, LearnError> {
        let n = points.len();
        let mut order: Vec<usize> = (0..n).collect();
        order.shuffle(&mut ChaCha8Rng::seed_from_u64(seed));
        // Stratified: deal successes and failures round-robin so every fold holds both labels.
        let mut fold_of = vec![0usize; n];
        let (mut next_pos, mut next_neg) = (0usize, 0usize);
        for &i in &order {
            let k = if labels[i] {
                &mut next_pos
            } else {
                &mut next_neg
            };
            fold_of[i] = *k % self.folds;
            *k += 1;
        }
        let candidates: Vec<SvmHyperparams> = self
            .gammas
            .iter()
            .flat_map(|&gamma| self.cs.iter().map(move |&c| SvmHyperparams { gamma, c }))
            .collect();
        let positives = labels.iter().filter(|&&l| l).count();
        let negatives = n - positives;
        let score = self.score;
        let scores: Vec<Result<f64, LearnError>> = candidates
            .par_iter()
            .map(|h| {
                let (mut true_pos, mut true_neg) = (0usize, 0usize);
                for fold in 0..self.folds {
                    let (train, test): (Vec<usize>, Vec<usize>) =
                        (0..n).partition(|&i| fold_of[i] != fold);
                    let tp: Vec<_> = train.iter().map(|&i| points[i]).collect();
                    let tl: Vec<_> = train.iter().map(|&i| labels[i]).collect();
                    let model = BoundaryClassifier::fit(&tp, &tl, *h, self.solver_eps)?;
                    for &i in &test {
                        match (model.predict(&points[i]), labels[i]) {
                            (true, true) => true_pos += 1,
                            (false, false) => true_neg += 1,
                            _ => {}
                        }
                    }
                }
                Ok(match score {
                    CvScore::Accuracy => (true_pos + true_neg) as f64 / n as f64,
                    CvScore::BalancedAccuracy => {
                        let recall = |hit: usize, of: usize| {
                            if of == 0 {
                                1.0
                            } else {
                                hit as f64 / of as f64
                            }
                        };
                        0.5 * (recall(true_pos, positives) + recall(true_neg, negatives))
                    }
                })
            })
            .collect();
        let mut best: Option<(f64, SvmHyperparams)> = None;
        // Candidates are ordered by gamma then C, ascending: a strict improvement is needed to move
        // to a rougher kernel.
        for (h, score) in candidates.iter().zip(scores) {
            let score = score?;
            if best.is_none_or(|(s, _)| score > s) {
                best = Some((score, *h));
            }
        }
        Ok(best.map(|(_, h)| h).expect("non-empty candidate grid"))
    }
}

/// The GSB of one pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BoundaryClassifier {
    /// Every labelled offset had the same label: no boundary was found inside the sampling box.
    Constant {
        success: bool,
    },
    Svm(SvmBoundary),
}

/// f(p) = sum_i weights_i exp(-gamma |support_vectors_i - p|^2) - bias.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SvmBoundary {
    pub hyperparams: SvmHyperparams,
    pub support_vectors: Vec<ScaledPoint>,
    /// Label-signed dual coefficients (linfa's `alpha`) of the support vectors.
    pub weights: Vec<f64>,
    /// linfa's `rho`.
    pub bias: f64,
}

impl BoundaryClassifier {
    /// Trains the SVM (shrinking off: it crashes in linfa-svm 0.8.1). A single-label set gives the
    /// constant classifier.
    pub fn fit(
        points: &[ScaledPoint],
        labels: &[bool],
        hyperparams: SvmHyperparams,
        solver_eps: f64,
    ) -> Result<Self, LearnError> {
        assert_eq!(points.len(), labels.len());
        if points.is_empty() {
            return Err(LearnError::Training("no labelled offsets".into()));
        }
        if labels.iter().all(|&l| l == labels[0]) {
            return Ok(Self::Constant { success: labels[0] });
        }
        let records = Array2::from_shape_fn((points.len(), 3), |(i, j)| points[i][j]);
        let targets = Array1::from_vec(labels.to_vec());
        let dataset = Dataset::new(records, targets);
        let model: Svm<f64, bool> = Svm::<f64, bool>::params()
            .pos_neg_weights(hyperparams.c, hyperparams.c)
            .gaussian_kernel(1.0 / hyperparams.gamma)
            .eps(solver_eps)
            .shrinking(false)
            .fit(&dataset)
            .map_err(|e| LearnError::Training(e.to_string()))?;
        let threshold = 100.0 * f64::EPSILON;
        let (support_vectors, weights): (Vec<_>, Vec<_>) = points
            .iter()
            .zip(&model.alpha)
            .filter(|(_, a)| a.abs() > threshold)
            .map(|(p, a)| (*p, *a))
            .unzip();
        if !model.rho.is_finite() || weights.iter().any(|w| !w.is_finite()) {
            return Err(LearnError::Training(
                "SMO returned non-finite coefficients".into(),
            ));
        }
        Ok(Self::Svm(SvmBoundary {
            hyperparams,
            support_vectors,
            weights,
            bias: model.rho,
        }))
    }

    pub fn predict(&self, p: &ScaledPoint) -> bool {
        self.value(p) >= 0.0
    }

    pub fn support_vector_count(&self) -> usize {
        match self {
            Self::Constant { .. } => 0,
            Self::Svm(s) => s.support_vectors.len(),
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        match self {
            Self::Constant { .. } => Ok(()),
            Self::Svm(s) => {
                if s.support_vectors.len() != s.weights.len() {
                    return Err("support_vectors and weights differ in length".into());
                }
                if !(s.hyperparams.gamma > 0.0 && s.hyperparams.gamma.is_finite()) {
                    return Err(format!("gamma = {} must be > 0", s.hyperparams.gamma));
                }
                let finite = s.bias.is_finite()
                    && s.weights.iter().all(|w| w.is_finite())
                    && s.support_vectors.iter().flatten().all(|c| c.is_finite());
                if !finite {
                    return Err("non-finite SVM coefficient".into());
                }
                Ok(())
            }
        }
    }
}

/// Constant classifiers get +-1 so that the sign convention holds everywhere.
impl DecisionFunction for BoundaryClassifier {
    fn value(&self, p: &ScaledPoint) -> f64 {
        match self {
            Self::Constant { success } => {
                if *success {
                    1.0
                } else {
                    -1.0
                }
            }
            Self::Svm(s) => s.value(p),
        }
    }

    fn value_and_gradient(&self, p: &ScaledPoint) -> (f64, [f64; 3]) {
        match self {
            Self::Constant { .. } => (self.value(p), [0.0; 3]),
            Self::Svm(s) => s.value_and_gradient(p),
        }
    }
}

impl DecisionFunction for SvmBoundary {
    fn value(&self, p: &ScaledPoint) -> f64 {
        let g = self.hyperparams.gamma;
        self.support_vectors
            .iter()
            .zip(&self.weights)
            .map(|(x, w)| w * (-g * dist2(x, p)).exp())
            .sum::<f64>()
            - self.bias
    }

    fn value_and_gradient(&self, p: &ScaledPoint) -> (f64, [f64; 3]) {
        self.sum_kernels(p, |_, _| {})
    }
}

impl SvmBoundary {
    /// f(p) and its gradient, as [`DecisionFunction::value_and_gradient`] computes them (the same
    /// loop, so the same bits), and each support vector's distance to p with its unweighted
    /// kernel exp(-gamma |x_i - p|^2), which the ball proof (`ball_proof`) reuses instead of
    /// evaluating the exponential again.
    pub(crate) fn value_gradient_and_kernels(
        &self,
        p: &ScaledPoint,
        kernels: &mut Vec<KernelTerm>,
    ) -> (f64, [f64; 3]) {
        kernels.clear();
        self.sum_kernels(p, |d2, kernel| {
            kernels.push(KernelTerm {
                distance: d2.sqrt(),
                kernel,
            })
        })
    }

    /// f(p) and its gradient in one pass over the support vectors, handing each vector's squared
    /// distance to p and unweighted kernel to `on_term` (inlined: a no-op costs nothing).
    fn sum_kernels(&self, p: &ScaledPoint, mut on_term: impl FnMut(f64, f64)) -> (f64, [f64; 3]) {
        let g = self.hyperparams.gamma;
        let mut f = -self.bias;
        let mut grad = [0.0; 3];
        for (x, w) in self.support_vectors.iter().zip(&self.weights) {
            let d2 = dist2(x, p);
            let e = (-g * d2).exp();
            let k = w * e;
            f += k;
            // d/dp exp(-g |x - p|^2) = 2 g (x - p) exp(..)
            for j in 0..3 {
                grad[j] += 2.0 * g * (x[j] - p[j]) * k;
            }
            on_term(d2, e);
        }
        (f, grad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    /// A small success region among many failures: the balanced score keeps a kernel that
    /// predicts it.
    #[test]
    fn balanced_selection_keeps_a_rare_success_region() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let centre = [0.1, -0.05, 0.0];
        let inside = |p: &ScaledPoint| dist2(p, &centre) < 0.15 * 0.15;
        let mut pts: Vec<ScaledPoint> = (0..240)
            .map(|_| {
                [
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                ]
            })
            .collect();
        // A few labels inside the region, as boundary sampling would find them.
        pts.extend((0..14).map(|_| {
            [
                centre[0] + rng.gen_range(-0.1..0.1),
                centre[1] + rng.gen_range(-0.1..0.1),
                centre[2] + rng.gen_range(-0.1..0.1),
            ]
        }));
        let labels: Vec<bool> = pts.iter().map(inside).collect();
        let positives = labels.iter().filter(|&&l| l).count();
        assert!((8..=20).contains(&positives), "{positives}");
        let selection = HyperparamSelection::default();
        assert_eq!(selection.score, CvScore::BalancedAccuracy);
        let h = selection.select(&pts, &labels, 1).unwrap();
        let model = BoundaryClassifier::fit(&pts, &labels, h, selection.solver_eps).unwrap();
        assert!(model.predict(&centre), "{h:?} misses the region");
        let far = [-0.8, 0.7, 0.6];
        assert!(!model.predict(&far));
    }

    /// `n` points uniform in the scaled box [-1, 1]^3.
    fn uniform_points(rng: &mut ChaCha8Rng, n: usize) -> Vec<ScaledPoint> {
        (0..n)
            .map(|_| {
                [
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                ]
            })
            .collect()
    }

    /// Our support-vector evaluation must agree with linfa's own decision value.
    #[test]
    fn decision_value_matches_linfa() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let pts = uniform_points(&mut rng, 200);
        let labels: Vec<bool> = pts
            .iter()
            .map(|p| p[0] * p[0] + 2.0 * p[1] * p[1] + p[2] * p[2] < 0.4)
            .collect();
        let h = SvmHyperparams {
            gamma: 5.0,
            c: 100.0,
        };
        let records = Array2::from_shape_fn((pts.len(), 3), |(i, j)| pts[i][j]);
        let dataset = Dataset::new(records, Array1::from_vec(labels.clone()));
        let model: Svm<f64, bool> = Svm::<f64, bool>::params()
            .pos_neg_weights(h.c, h.c)
            .gaussian_kernel(1.0 / h.gamma)
            .eps(1e-3)
            .fit(&dataset)
            .unwrap();
        let ours = BoundaryClassifier::fit(&pts, &labels, h, 1e-3).unwrap();
        for _ in 0..500 {
            let q = [
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            ];
            let theirs = model.weighted_sum(&ndarray::arr1(&q)) - model.rho;
            let (v, g) = ours.value_and_gradient(&q);
            assert!((v - theirs).abs() < 1e-9, "{v} vs {theirs}");
            assert!((ours.value(&q) - v).abs() < 1e-12);
            // gradient vs central differences
            for j in 0..3 {
                let mut a = q;
                let mut b = q;
                a[j] += 1e-6;
                b[j] -= 1e-6;
                let fd = (ours.value(&a) - ours.value(&b)) / 2e-6;
                assert!(
                    (fd - g[j]).abs() < 1e-5 * (1.0 + g[j].abs()),
                    "{fd} vs {}",
                    g[j]
                );
            }
        }
    }
}
