//! Active learning against an analytic ellipsoid: true accuracy, and the advantage over uniform
//! random sampling at the same budget.

mod common;

use learn::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Exact accuracy on many uniform points, labelled by the oracle itself.
fn exact_accuracy(classifier: &BoundaryClassifier, seed: u64) -> f64 {
    let oracle = common::ellipsoid();
    let b = common::bounds();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = 20_000;
    let correct = (0..n)
        .filter(|_| {
            let p = [
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
                rng.gen_range(-1.0..1.0),
            ];
            classifier.predict(&p) == oracle.is_success(0.3, 0.1, &b.unscale(&p))
        })
        .count();
    correct as f64 / n as f64
}

#[test]
fn active_learning_reaches_96_percent_true_accuracy() {
    let oracle = common::ellipsoid();
    for seed in 0..3 {
        let pair = learn_pair(
            &oracle,
            0.3,
            0.1,
            &common::bounds(),
            &PairSettings::default(),
            seed,
        )
        .unwrap();
        assert_eq!(pair.stop, StopReason::AccuracyReached, "seed {seed}");
        assert!(pair.samples <= 500);
        assert!(
            pair.holdout.accuracy >= 0.96,
            "seed {seed}: {:?}",
            pair.holdout
        );
        let exact = exact_accuracy(&pair.classifier, 100 + seed);
        assert!(exact >= 0.96, "seed {seed}: exact accuracy {exact}");
        // The record is complete and consistent: the boundary phase stopped on its accuracy,
        // the refinement phase followed with its own batches.
        let defaults = PairSettings::default().active_learning;
        let last = pair.history.last().unwrap();
        assert_eq!(last.samples, pair.samples);
        let stop = pair
            .history
            .iter()
            .rev()
            .find(|r| r.phase == Phase::Boundary)
            .unwrap();
        assert!(stop.prediction_accuracy.unwrap() >= 0.96);
        assert_eq!(pair.samples, stop.samples + defaults.refinement_samples);
        for r in &pair.history {
            assert!((0.0..=1.0).contains(&r.exploration_weight));
            let batch = match r.phase {
                Phase::Boundary => defaults.batch_size,
                Phase::Refinement => defaults.refinement_batch_size,
            };
            assert_eq!(r.explored + r.exploited, batch);
        }
    }
}

#[test]
fn active_learning_beats_uniform_random_at_equal_budget() {
    let oracle = common::ellipsoid();
    let b = common::bounds();
    let budget = 100;
    // Spend the whole budget: compare the two samplers, not the stopping rule.
    let settings = common::full_budget(budget);
    let (mut al_sum, mut random_sum, mut al_wins) = (0.0, 0.0, 0);
    let seeds = 5;
    for seed in 0..seeds {
        let al = learn_boundary(&oracle, 0.3, 0.1, &b, &settings, seed, None).unwrap();
        assert_eq!(al.points.len(), budget);
        let mut rng = ChaCha8Rng::seed_from_u64(500 + seed);
        let points: Vec<ScaledPoint> = (0..budget)
            .map(|_| {
                [
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                    rng.gen_range(-1.0..1.0),
                ]
            })
            .collect();
        let labels: Vec<bool> = points
            .iter()
            .map(|p| oracle.is_success(0.3, 0.1, &b.unscale(p)))
            .collect();
        let h = settings.hyperparams.select(&points, &labels, seed).unwrap();
        let random = BoundaryClassifier::fit(&points, &labels, h, 1e-3).unwrap();
        let (a, r) = (
            exact_accuracy(&al.classifier, 7),
            exact_accuracy(&random, 7),
        );
        eprintln!("seed {seed}: active {a:.4} random {r:.4}");
        al_sum += a;
        random_sum += r;
        al_wins += usize::from(a > r);
    }
    assert!(
        al_sum > random_sum,
        "mean active {} <= mean random {}",
        al_sum / 5.0,
        random_sum / 5.0
    );
    assert!(
        al_wins >= 4,
        "active learning won only {al_wins} of {seeds} seeds"
    );
}

#[test]
fn same_seed_same_boundary() {
    let oracle = common::ellipsoid();
    let a = learn_pair(
        &oracle,
        0.3,
        0.1,
        &common::bounds(),
        &PairSettings::default(),
        9,
    )
    .unwrap();
    let b = learn_pair(
        &oracle,
        0.3,
        0.1,
        &common::bounds(),
        &PairSettings::default(),
        9,
    )
    .unwrap();
    assert_eq!(a, b);
}
