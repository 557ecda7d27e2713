//! Part offsets drawn from the plan's uncertainty (SPEC section 3): dx, dy ~ N(0, sigma_r^2),
//! dphi ~ N(0, sigma_phi^2), in the approach frame.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use sim::PartOffset;

/// `n` offsets from one ChaCha8 stream seeded by `seed`, drawn in order (dx, dy, dphi per
/// offset), so the set depends only on the seed and not on how the rollouts are scheduled.
/// dphi is wrapped into (-pi, pi]: a yaw and the same yaw plus a full turn are one pose.
pub fn draw_offsets(sigma_r_m: f64, sigma_phi_rad: f64, n: usize, seed: u64) -> Vec<PartOffset> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let z: [f64; 3] = std::array::from_fn(|_| StandardNormal.sample(&mut rng));
            PartOffset::new(
                sigma_r_m * z[0],
                sigma_r_m * z[1],
                wrap_angle(sigma_phi_rad * z[2]),
            )
        })
        .collect()
}

fn wrap_angle(a: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let w = (a + pi).rem_euclid(2.0 * pi) - pi;
    if w == -pi {
        pi
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_have_the_requested_spread_and_repeat_with_the_seed() {
        let n = 20_000;
        let a = draw_offsets(0.007, 0.1745, n, 3);
        assert_eq!(a, draw_offsets(0.007, 0.1745, n, 3));
        assert_ne!(a[0], draw_offsets(0.007, 0.1745, 1, 4)[0]);
        let sd = |f: &dyn Fn(&PartOffset) -> f64| {
            let mean = a.iter().map(f).sum::<f64>() / n as f64;
            assert!(
                mean.abs() < 0.03 * (a.iter().map(|o| f(o).powi(2)).sum::<f64>() / n as f64).sqrt()
            );
            (a.iter().map(|o| (f(o) - mean).powi(2)).sum::<f64>() / n as f64).sqrt()
        };
        // Standard error of a standard deviation from 20 000 draws is 0.5%: allow 2%.
        assert!((sd(&|o| o.dx_m) / 0.007 - 1.0).abs() < 0.02);
        assert!((sd(&|o| o.dy_m) / 0.007 - 1.0).abs() < 0.02);
        assert!((sd(&|o| o.dphi_rad) / 0.1745 - 1.0).abs() < 0.02);
    }

    #[test]
    fn yaw_wraps_into_one_turn() {
        let pi = std::f64::consts::PI;
        assert!((wrap_angle(3.0 * pi / 2.0) + pi / 2.0).abs() < 1e-12);
        assert!((wrap_angle(-3.0 * pi / 2.0) - pi / 2.0).abs() < 1e-12);
        assert_eq!(wrap_angle(0.25), 0.25);
        assert_eq!(wrap_angle(-pi), pi);
    }
}
