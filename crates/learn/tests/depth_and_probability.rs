//! Success depth against exact distances, and rho against closed-form Gaussian probabilities.

mod common;

use learn::oracle::EllipsoidOracle;
use learn::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// f = 1 - sum ((p - c) / a)^2 in the scaled space: positive inside an axis-aligned ellipsoid.
struct AnalyticEllipsoid {
    c: [f64; 3],
    a: [f64; 3],
}

impl DecisionFunction for AnalyticEllipsoid {
    fn value(&self, p: &ScaledPoint) -> f64 {
        1.0 - (0..3)
            .map(|j| ((p[j] - self.c[j]) / self.a[j]).powi(2))
            .sum::<f64>()
    }
    fn value_and_gradient(&self, p: &ScaledPoint) -> (f64, [f64; 3]) {
        let mut g = [0.0; 3];
        for j in 0..3 {
            g[j] = -2.0 * (p[j] - self.c[j]) / self.a[j].powi(2);
        }
        (self.value(p), g)
    }
}

/// Exact distance from an interior point to the ellipsoid surface: the closest point is
/// x_j = c_j + a_j^2 (p_j - c_j) / (a_j^2 - t) for the root t in (-inf, min a_j^2) of
/// sum (a_j (p_j - c_j) / (a_j^2 - t))^2 = 1, found by bisection (the sum increases with t).
fn exact_ellipsoid_distance(e: &AnalyticEllipsoid, p: &ScaledPoint) -> f64 {
    let q: Vec<f64> = (0..3).map(|j| p[j] - e.c[j]).collect();
    let h = |t: f64| {
        (0..3)
            .map(|j| (e.a[j] * q[j] / (e.a[j].powi(2) - t)).powi(2))
            .sum::<f64>()
            - 1.0
    };
    let amin2 = e.a.iter().map(|a| a * a).fold(f64::INFINITY, f64::min);
    let (mut lo, mut hi) = (-100.0, amin2 - 1e-15);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if h(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    (0..3)
        .map(|j| (q[j] - e.a[j].powi(2) * q[j] / (e.a[j].powi(2) - t)).powi(2))
        .sum::<f64>()
        .sqrt()
}

fn random_inside(e: &AnalyticEllipsoid, rng: &mut ChaCha8Rng) -> ScaledPoint {
    loop {
        let p = [
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
            rng.gen_range(-1.0..1.0),
        ];
        if e.value(&p) > 0.0 {
            return p;
        }
    }
}

#[test]
fn success_depth_is_exact_on_analytic_sphere_and_ellipsoid() {
    let shapes = [
        AnalyticEllipsoid {
            c: [0.1, -0.1, 0.05],
            a: [0.6, 0.6, 0.6],
        },
        AnalyticEllipsoid {
            c: [0.05, 0.0, -0.1],
            a: [0.3, 0.7, 0.5],
        },
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for e in &shapes {
        for _ in 0..300 {
            let p = random_inside(e, &mut rng);
            let exact = exact_ellipsoid_distance(e, &p);
            let sd = success_depth(e, &p, &[]).unwrap();
            assert!(
                (sd - exact).abs() <= 1e-6 + 1e-4 * exact,
                "p {p:?}: SD {sd} vs exact {exact}"
            );
        }
        // Outside: no depth.
        assert!(success_depth(e, &[0.99, 0.99, 0.99], &[]).is_none());
    }
}

/// The learned boundary's SD against the exact distance to the true boundary (a sphere in the
/// scaled space), for points at least a quarter of the radius deep (closer in, the boundary's own
/// error of ~0.01 dominates the ratio): within 5% on average and 10% for nine points in ten. The SD search itself
/// is exact on the learned boundary (previous test, and a brute-force check while developing); what
/// remains is the learned boundary's error after 400 samples.
#[test]
fn learned_success_depth_matches_exact_distance_within_5_percent() {
    let b = common::bounds();
    let radius = 0.7;
    let centre = Offset {
        dx_m: 0.002,
        dy_m: -0.002,
        dphi_rad: 0.04,
    };
    let oracle = EllipsoidOracle {
        center: centre,
        semi_axes: Offset {
            dx_m: radius * 0.04,
            dy_m: radius * 0.04,
            dphi_rad: radius * 0.8,
        },
        ratio_scale: None,
    };
    let settings = PairSettings {
        active_learning: common::full_budget(400),
        ..Default::default()
    };
    let pair = learn_pair(&oracle, 0.3, 0.1, &b, &settings, 4).unwrap();
    let exact_shape = AnalyticEllipsoid {
        c: b.scale(&centre),
        a: [radius; 3],
    };
    let BoundaryClassifier::Svm(svm) = &pair.classifier else {
        panic!("no boundary learned")
    };
    let failures: Vec<ScaledPoint> = svm
        .support_vectors
        .iter()
        .zip(&svm.weights)
        .filter(|(_, w)| **w < 0.0)
        .map(|(p, _)| *p)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut errors = Vec::new();
    let mut checked = 0;
    while checked < 200 {
        let p = random_inside(&exact_shape, &mut rng);
        let exact = exact_ellipsoid_distance(&exact_shape, &p);
        assert!((exact - (radius - dist(&p, &exact_shape.c))).abs() < 1e-9);
        if exact < 0.25 * radius {
            continue;
        }
        let sd =
            success_depth(&pair.classifier, &p, &failures).expect("deep point predicted success");
        errors.push((sd - exact).abs() / exact);
        checked += 1;
    }
    errors.sort_by(f64::total_cmp);
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    let p90 = errors[errors.len() * 9 / 10];
    eprintln!(
        "relative SD error: mean {mean:.4}, 90th percentile {p90:.4}, worst {:.4}",
        errors[errors.len() - 1]
    );
    assert!(mean <= 0.05, "mean relative SD error {mean}");
    assert!(p90 <= 0.10, "90th-percentile relative SD error {p90}");
}

fn dist(a: &ScaledPoint, b: &ScaledPoint) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The fast query-time test agrees with the SD definition.
#[test]
fn deep_success_test_agrees_with_success_depth() {
    let oracle = common::ellipsoid();
    let b = common::bounds();
    let pair = learn_pair(&oracle, 0.3, 0.1, &b, &PairSettings::default(), 5).unwrap();
    let BoundaryClassifier::Svm(svm) = &pair.classifier else {
        panic!()
    };
    let failures: Vec<ScaledPoint> = svm
        .support_vectors
        .iter()
        .zip(&svm.weights)
        .filter(|(_, w)| **w < 0.0)
        .map(|(p, _)| *p)
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let (mut agree, mut total) = (0, 0);
    for d_ft in [0.03, 0.1] {
        for _ in 0..2000 {
            let p = [
                rng.gen_range(-0.7..0.7),
                rng.gen_range(-0.7..0.7),
                rng.gen_range(-0.7..0.7),
            ];
            let by_depth =
                success_depth(&pair.classifier, &p, &failures).is_some_and(|sd| sd >= d_ft);
            agree += usize::from(by_depth == is_deep_success(&pair.classifier, &p, d_ft));
            total += 1;
        }
    }
    assert!(agree as f64 >= 0.995 * total as f64, "{agree} of {total}");
}

fn erf(x: f64) -> f64 {
    // Maclaurin series; converges for all x, accurate to ~1e-15 for |x| < 3.
    let mut term = x;
    let mut sum = x;
    for n in 1..200 {
        term *= -x * x / n as f64;
        sum += term / (2 * n + 1) as f64;
    }
    2.0 / std::f64::consts::PI.sqrt() * sum
}

/// P(chi^2 with 3 degrees of freedom <= k^2).
fn chi3_cdf_of_square(k: f64) -> f64 {
    erf(k / 2f64.sqrt()) - (2.0 / std::f64::consts::PI).sqrt() * k * (-k * k / 2.0).exp()
}

/// A success region that is the ellipsoid {sum (o_j / (k sigma_j))^2 <= 1} has probability
/// P(chi^2_3 <= k^2) under N(0, sigma); rho through the learned classifier must match it.
#[test]
fn rho_matches_closed_form_gaussian_probability_within_one_point() {
    let b = common::bounds();
    let sigma = Sigma::HIGH;
    for k in [1.5, 2.0] {
        let oracle = EllipsoidOracle {
            center: Offset {
                dx_m: 0.0,
                dy_m: 0.0,
                dphi_rad: 0.0,
            },
            semi_axes: Offset {
                dx_m: k * sigma.sigma_r_m,
                dy_m: k * sigma.sigma_r_m,
                dphi_rad: k * sigma.sigma_phi_rad,
            },
            ratio_scale: None,
        };
        let exact = chi3_cdf_of_square(k);
        let settings = PairSettings {
            active_learning: common::full_budget(500),
            ..Default::default()
        };
        let pair = learn_pair(&oracle, 0.3, 0.1, &b, &settings, 21).unwrap();
        let rho_boundary =
            rho_monte_carlo(&pair.classifier, 0.0, &b, &sigma, &RhoSettings::default()).unwrap();
        let rho = pair.rho(&b, &sigma, &RhoSettings::default()).unwrap();
        eprintln!(
            "k {k}: exact {exact:.4}, boundary {rho_boundary:.4}, with D_FT {rho:.4} (d_ft {:.4})",
            pair.d_ft
        );
        assert!(
            (rho_boundary - exact).abs() <= 0.01,
            "k {k}: {rho_boundary} vs {exact}"
        );
        assert!((rho - exact).abs() <= 0.01, "k {k}: {rho} vs {exact}");
        assert!(rho <= rho_boundary);
    }
}

#[test]
fn rho_is_deterministic_and_rejects_bad_settings() {
    let oracle = common::ellipsoid();
    let b = common::bounds();
    let pair = learn_pair(&oracle, 0.3, 0.1, &b, &PairSettings::default(), 2).unwrap();
    let s = RhoSettings::default();
    assert_eq!(
        pair.rho(&b, &Sigma::MEDIUM, &s).unwrap(),
        pair.rho(&b, &Sigma::MEDIUM, &s).unwrap()
    );
    assert!(pair
        .rho(
            &b,
            &Sigma::MEDIUM,
            &RhoSettings {
                samples: 10,
                seed: 1
            }
        )
        .is_err());
    assert!(Sigma::new(-0.001, 0.1).is_err());
    assert!(Sigma::new(0.001, f64::NAN).is_err());
    // Zero uncertainty: the nominal pose decides.
    let zero = Sigma::new(0.0, 0.0).unwrap();
    let nominal = pair.classifier.predict(&[0.0, 0.0, 0.0]);
    assert_eq!(
        pair.rho(&b, &zero, &s).unwrap(),
        if nominal { 1.0 } else { 0.0 }
    );
}

#[test]
fn wilson_interval_matches_reference_values() {
    // Reference: Wilson score interval, z = 1.96.
    let (lo, hi) = wilson_interval(50, 100, 1.959_963_984_540_054);
    assert!(
        (lo - 0.4038).abs() < 1e-4 && (hi - 0.5962).abs() < 1e-4,
        "{lo} {hi}"
    );
    let (lo, hi) = wilson_interval(0, 20, 1.959_963_984_540_054);
    assert!(lo == 0.0 && (hi - 0.1611).abs() < 1e-4, "{lo} {hi}");
    assert_eq!(wilson_interval(20, 20, 1.96).1, 1.0);
    let e = SamplingEstimate::from_counts(1900, 2000);
    assert!(e.lower_95 < 0.95 && 0.95 < e.upper_95);
}

#[test]
fn extensive_sampling_converges_to_closed_form() {
    let sigma = Sigma::MEDIUM;
    let k = 1.5;
    let oracle = EllipsoidOracle {
        center: Offset {
            dx_m: 0.0,
            dy_m: 0.0,
            dphi_rad: 0.0,
        },
        semi_axes: Offset {
            dx_m: k * sigma.sigma_r_m,
            dy_m: k * sigma.sigma_r_m,
            dphi_rad: k * sigma.sigma_phi_rad,
        },
        ratio_scale: None,
    };
    let e = extensive_sampling(&oracle, 0.3, 0.1, &sigma, 2000, 3, &|_| {}).unwrap();
    let exact = chi3_cdf_of_square(k);
    assert!(
        e.lower_95 <= exact && exact <= e.upper_95,
        "{e:?} vs {exact}"
    );
}

#[test]
fn d_ft_is_calibrated_on_gaussian_offsets_and_never_over_counts_them() {
    let oracle = common::ellipsoid();
    let b = common::bounds();
    let pair = learn_pair(&oracle, 0.3, 0.1, &b, &PairSettings::default(), 3).unwrap();
    let cal = pair.calibration.clone().expect("calibration set");
    assert_eq!(cal.samples, 300);
    // By the rule, rho's count on the calibration set does not exceed the simulated count (one
    // point of slack for the fast query-time depth test).
    assert!(cal.deep_successes <= cal.successes + 1, "{cal:?}");
    // N(0, 12 mm, 15 deg) in a +-40 mm, +-0.8 rad box around an ellipsoid containing the nominal
    // pose: about half succeed, against ~8% of uniform offsets.
    assert!(cal.successes > 100, "{cal:?}");
    let uniform = PairSettings {
        calibration_samples: 0,
        ..Default::default()
    };
    let old = learn_pair(&oracle, 0.3, 0.1, &b, &uniform, 3).unwrap();
    assert!(old.calibration.is_none());
    assert_eq!(old.classifier, pair.classifier);
    let bad = PairSettings {
        calibration_samples: 10,
        ..Default::default()
    };
    assert!(bad.validate().is_err());
}
