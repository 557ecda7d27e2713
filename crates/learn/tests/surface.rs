//! The conservative surface rho_sigma(S_g, S_c): below every grid value, monotone, smooth, with an
//! exact gradient.

use learn::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn grid_from(mut f: impl FnMut(f64, f64) -> f64) -> Vec<GridValue> {
    let g = SpeedGrid::paper_default();
    g.pairs()
        .into_iter()
        .map(|(sg, sc)| GridValue {
            sg_mps: sg,
            sc_mps: sc,
            rho: f(sg, sc).clamp(0.0, 1.0),
        })
        .collect()
}

fn logistic(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

fn check(surface: &SuccessSurface, grid: &[GridValue]) {
    for v in grid {
        let s = surface.value(v.sg_mps, v.sc_mps);
        assert!(
            s <= v.rho,
            "surface {s} above grid value {} at {v:?}",
            v.rho
        );
    }
    let ((g0, g1), (c0, c1)) = {
        let (g, c) = surface.domain();
        ((g[0], g[1]), (c[0], c[1]))
    };
    let n = 60;
    for i in 0..=n {
        for j in 0..=n {
            let sg = g0 + (g1 - g0) * i as f64 / n as f64;
            let sc = c0 + (c1 - c0) * j as f64 / n as f64;
            let (v, grad) = surface.value_and_gradient(sg, sc);
            assert!(v.is_finite() && (-1e-3..=1.0).contains(&v));
            assert!(
                grad[0] <= 1e-12,
                "increasing in S_g at ({sg}, {sc}): {grad:?}"
            );
            assert!(
                grad[1] >= -1e-12,
                "decreasing in S_c at ({sg}, {sc}): {grad:?}"
            );
            if i < n {
                assert!(surface.value(sg + (g1 - g0) / n as f64, sc) <= v + 1e-12);
            }
            if j < n {
                assert!(surface.value(sg, sc + (c1 - c0) / n as f64) >= v - 1e-12);
            }
            // Gradient against central differences, inside the domain.
            let h = 1e-6;
            if sg - h >= g0 && sg + h <= g1 && sc - h >= c0 && sc + h <= c1 {
                let d_sg = (surface.value(sg + h, sc) - surface.value(sg - h, sc)) / (2.0 * h);
                let d_sc = (surface.value(sg, sc + h) - surface.value(sg, sc - h)) / (2.0 * h);
                assert!(
                    (d_sg - grad[0]).abs() <= 1e-5 * (1.0 + grad[0].abs()),
                    "{d_sg} vs {}",
                    grad[0]
                );
                assert!(
                    (d_sc - grad[1]).abs() <= 1e-5 * (1.0 + grad[1].abs()),
                    "{d_sc} vs {}",
                    grad[1]
                );
            }
        }
    }
}

#[test]
fn surface_is_conservative_monotone_and_close_on_smooth_data() {
    let grid = grid_from(|sg, sc| logistic(6.0 - 12.0 * sg + 60.0 * sc));
    let s = SuccessSurface::fit(Sigma::HIGH, &grid).unwrap();
    check(&s, &grid);
    // Smooth monotone data is followed closely.
    let worst = grid
        .iter()
        .map(|v| v.rho - s.value(v.sg_mps, v.sc_mps))
        .fold(0.0, f64::max);
    assert!(worst < 0.05, "surface is {worst} below the data somewhere");
}

#[test]
fn surface_stays_conservative_on_noisy_non_monotone_data_with_zeros_and_ones() {
    for seed in 0..5 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let grid = grid_from(|sg, sc| {
            let base = if sg / sc > 20.0 {
                0.0
            } else {
                logistic(4.0 - 0.4 * sg / sc) * 1.05
            };
            base + rng.gen_range(-0.03..0.03)
        });
        let s = SuccessSurface::fit(Sigma::LOW, &grid).unwrap();
        check(&s, &grid);
    }
}

#[test]
fn surface_outside_the_grid_is_a_monotone_c1_continuation() {
    let grid = grid_from(|sg, sc| logistic(6.0 - 12.0 * sg + 60.0 * sc));
    let s = SuccessSurface::fit(Sigma::HIGH, &grid).unwrap();
    let (v_in, g_in) = s.value_and_gradient(1.2, 0.1);
    let (v_out, g_out) = s.value_and_gradient(1.3, 0.1);
    assert!(v_out <= v_in);
    assert!(g_out[0] <= 0.0 && g_in[0] <= 0.0);
    let (_, g) = s.value_and_gradient(0.5, 0.02);
    assert!(g[1] >= 0.0);
}

#[test]
fn surface_rejects_bad_values_and_round_trips() {
    assert!(SuccessSurface::fit(Sigma::HIGH, &[]).is_err());
    let bad = [GridValue {
        sg_mps: 0.1,
        sc_mps: 0.03,
        rho: 1.5,
    }];
    assert!(SuccessSurface::fit(Sigma::HIGH, &bad).is_err());
    // A single pair gives a constant surface below its value.
    let one = [GridValue {
        sg_mps: 0.3,
        sc_mps: 0.09,
        rho: 0.8,
    }];
    let s = SuccessSurface::fit(Sigma::HIGH, &one).unwrap();
    assert!(s.value(0.3, 0.09) <= 0.8 && s.value(0.3, 0.09) > 0.79);
    let grid = grid_from(|sg, sc| logistic(6.0 - 12.0 * sg + 60.0 * sc));
    let s = SuccessSurface::fit(Sigma::HIGH, &grid).unwrap();
    let text = serde_json::to_string(&s).unwrap();
    let back: SuccessSurface = serde_json::from_str(&text).unwrap();
    back.validate().unwrap();
    assert_eq!(
        back.value_and_gradient(0.55, 0.07),
        s.value_and_gradient(0.55, 0.07)
    );
}
