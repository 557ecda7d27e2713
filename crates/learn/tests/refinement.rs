//! The refinement phase after the stop: offsets inside the pose uncertainty's mass, and what they
//! buy where rho is measured. The oracle is a thin slab through the nominal pose (+-6 mm in dy,
//! like P1's success band), the shape on which the box-wide boundary was coarsest.

mod common;

use learn::oracle::EllipsoidOracle;
use learn::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn slab() -> EllipsoidOracle {
    EllipsoidOracle {
        center: Offset {
            dx_m: -0.004,
            dy_m: 0.001,
            dphi_rad: 0.0,
        },
        semi_axes: Offset {
            dx_m: 0.03,
            dy_m: 0.006,
            dphi_rad: 0.6,
        },
        ratio_scale: None,
    }
}

fn settings(refinement_samples: usize) -> PairSettings {
    let mut s = PairSettings::default();
    s.active_learning.refinement_samples = refinement_samples;
    s
}

/// rho of the oracle itself at `sigma`, on the offsets rho_monte_carlo draws (same seed, same
/// chunking), so the comparison is free of Monte-Carlo noise.
fn exact_rho(oracle: &EllipsoidOracle, sigma: &Sigma, settings: &RhoSettings) -> f64 {
    let b = common::bounds();
    let mut hits = 0;
    let chunks = settings.samples.div_ceil(4096);
    for c in 0..chunks {
        let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
        rng.set_stream(c as u64);
        for _ in 0..4096.min(settings.samples - c * 4096) {
            let o = sigma.draw(&mut rng);
            if in_box(&b.scale(&o)) && oracle.is_success(0.3, 0.1, &o) {
                hits += 1;
            }
        }
    }
    hits as f64 / settings.samples as f64
}

#[test]
fn refinement_samples_the_gaussian_mass_after_the_stop() {
    let oracle = slab();
    let b = common::bounds();
    let s = settings(100);
    let plain =
        learn_boundary(&oracle, 0.3, 0.1, &b, &settings(0).active_learning, 3, None).unwrap();
    let refined = learn_boundary(&oracle, 0.3, 0.1, &b, &s.active_learning, 3, None).unwrap();
    // The boundary phase is the same; the refinement adds exactly its samples after it.
    let n0 = plain.points.len();
    assert_eq!(plain.stop, StopReason::AccuracyReached);
    assert_eq!(refined.points[..n0], plain.points[..]);
    assert_eq!(refined.points.len(), n0 + 100);
    let phases: Vec<Phase> = refined.history.iter().map(|r| r.phase).collect();
    let first_refinement = phases.iter().position(|p| *p == Phase::Refinement).unwrap();
    assert!(phases[first_refinement..]
        .iter()
        .all(|p| *p == Phase::Refinement));
    assert_eq!(
        refined.history[first_refinement..]
            .iter()
            .map(|r| r.explored + r.exploited)
            .sum::<usize>(),
        100
    );
    // Inside the high uncertainty's mass: within 2 sigma (Mahalanobis) lie 74% of its draws and
    // 12% of the box; the boundary-side picks lean a little outward, so ask for half, and more
    // than the boundary phase's share (whose boundary points already crowd there on a slab
    // through the nominal pose).
    let sigma = Sigma::HIGH;
    let sr = [
        sigma.sigma_r_m / b.dx_max_m,
        sigma.sigma_r_m / b.dy_max_m,
        sigma.sigma_phi_rad / b.dphi_max_rad,
    ];
    let within_two_sigma = refined.points[n0..]
        .iter()
        .filter(|p| (0..3).map(|j| (p[j] / sr[j]).powi(2)).sum::<f64>() <= 4.0)
        .count();
    assert!(within_two_sigma >= 50, "{within_two_sigma} of 100");
    let before = plain.points[..n0]
        .iter()
        .filter(|p| (0..3).map(|j| (p[j] / sr[j]).powi(2)).sum::<f64>() <= 4.0)
        .count();
    assert!(
        within_two_sigma as f64 / 100.0 > before as f64 / n0 as f64 + 0.1,
        "refinement {within_two_sigma} of 100 there, the boundary phase {before} of {n0}"
    );
}

#[test]
fn refinement_brings_rho_closer_to_the_exact_probability() {
    let oracle = slab();
    let b = common::bounds();
    let rho_settings = RhoSettings::default();
    let exact = exact_rho(&oracle, &Sigma::HIGH, &rho_settings);
    assert!((0.2..0.6).contains(&exact), "slab mass {exact}");
    let (mut err_plain, mut err_refined) = (0.0, 0.0);
    let seeds = 4;
    for seed in 0..seeds {
        let plain = learn_pair(&oracle, 0.3, 0.1, &b, &settings(0), seed).unwrap();
        let refined = learn_pair(&oracle, 0.3, 0.1, &b, &settings(100), seed).unwrap();
        let rp = plain.rho(&b, &Sigma::HIGH, &rho_settings).unwrap();
        let rr = refined.rho(&b, &Sigma::HIGH, &rho_settings).unwrap();
        eprintln!("seed {seed}: exact {exact:.4} plain {rp:.4} refined {rr:.4}");
        err_plain += (rp - exact).abs();
        err_refined += (rr - exact).abs();
    }
    err_plain /= seeds as f64;
    err_refined /= seeds as f64;
    eprintln!("mean |error|: plain {err_plain:.4}, refined {err_refined:.4}");
    assert!(err_refined < err_plain, "{err_refined} vs {err_plain}");
    assert!(err_refined < 0.03, "{err_refined}");
}
