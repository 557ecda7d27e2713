//! The success-probability surface rho_sigma(S_g, S_c) as the planner sees it: a smooth function
//! with a gradient. The learned meta-model (crate `learn`) is adapted to this trait by the CLI;
//! the planner itself only knows the trait.

use crate::scenario::UncertaintySpec;

/// rho_sigma(S_g, S_c) for one part, grasp strategy and uncertainty level sigma.
pub trait SuccessProbability: Send + Sync {
    /// rho and its gradient (d rho / d S_g, d rho / d S_c).
    fn evaluate(&self, sg_mps: f64, sc_mps: f64) -> (f64, [f64; 2]);

    /// The best probability reachable with speeds in the given ranges. Used to declare a gamma
    /// unattainable before any solve. The default scans a 201 x 201 grid, which is exact to the
    /// grid for the monotone surfaces the meta-model produces.
    fn best_probability(&self, sg_range_mps: [f64; 2], sc_range_mps: [f64; 2]) -> f64 {
        let n = 200;
        let mut best = f64::NEG_INFINITY;
        for i in 0..=n {
            let sg = sg_range_mps[0] + (sg_range_mps[1] - sg_range_mps[0]) * i as f64 / n as f64;
            for j in 0..=n {
                let sc =
                    sc_range_mps[0] + (sc_range_mps[1] - sc_range_mps[0]) * j as f64 / n as f64;
                best = best.max(self.evaluate(sg, sc).0);
            }
        }
        best
    }

    /// One line naming the model and its origin, for reports.
    fn describe(&self) -> String;

    /// The (S_g, S_c) ranges in which rho is backed by data, when it is not everywhere: a learned
    /// surface beyond its grid is an extrapolation, so the planner keeps both speeds inside these
    /// ranges. `None` (the default): defined for every admissible speed (an analytic model).
    fn trusted_ranges_mps(&self) -> Option<TrustedRanges> {
        None
    }

    /// How the gripper moves along n_g after T2 in the rollouts rho was learned from: rho holds
    /// for a plan that moves the same way through its hold. Default: it keeps S_g.
    fn hold_speed(&self) -> HoldSpeed {
        HoldSpeed::KeepSg
    }
}

/// The gripper's speed along n_g after T2 that a success model assumes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum HoldSpeed {
    /// S_g throughout (the side grasps of P1 and P2: nothing stands ahead of the fingers).
    #[default]
    KeepSg,
    /// A uniform deceleration from S_g to rest over `advance_m`, then at rest (P3: its fixture
    /// stands 24 mm ahead of the lower finger, and the simulator stops within 4 mm).
    StopWithin { advance_m: f64 },
}

impl HoldSpeed {
    /// The speed along n_g `after_s` after T2 and its derivative with respect to S_g, as the
    /// simulator's palm moves: v = S_g - S_g^2 t / (2 d) until it reaches rest at t = 2 d / S_g.
    pub fn target_mps(self, sg_mps: f64, after_s: f64) -> (f64, f64) {
        match self {
            HoldSpeed::KeepSg => (sg_mps, 1.0),
            HoldSpeed::StopWithin { advance_m } => {
                if sg_mps > 0.0 && sg_mps * after_s < 2.0 * advance_m {
                    (
                        sg_mps - sg_mps * sg_mps * after_s / (2.0 * advance_m),
                        1.0 - sg_mps * after_s / advance_m,
                    )
                } else {
                    (0.0, 0.0)
                }
            }
        }
    }
}

/// Where a [`SuccessProbability`] may be used: S_g in `sg_mps`, S_c in `sc_mps` (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrustedRanges {
    pub sg_mps: [f64; 2],
    pub sc_mps: [f64; 2],
}

/// An analytic, smooth **stand-in** for the learned rho_sigma, used until a model file from the
/// `learn` crate is supplied. It is not fitted to simulations; it only has the qualitative shape
/// the paper reports: rho falls with the gripper speed S_g, rises with the closing rate S_c, and
/// both its ceiling and its speed scale shrink as sigma grows.
///
/// rho = M(sigma) / (1 + exp((S_g - s50) / w)), s50 = k_c S_c / D(sigma),
/// M = 1 - (sigma_r / 0.05 m)^2 / 2 - (sigma_phi / 1 rad)^2 / 2, D = 1 + sigma_r / 0.01 m + sigma_phi / 0.3 rad.
/// With medium sigma (7 mm, 10 deg): rho(0.26, 0.13) = 0.962, close to the paper's Table I/III.
#[derive(Debug, Clone, PartialEq)]
pub struct LogisticStandIn {
    pub ceiling: f64,
    pub speed_scale: f64,
    pub closing_gain: f64,
    pub width_mps: f64,
}

impl LogisticStandIn {
    pub fn for_uncertainty(u: &UncertaintySpec) -> Self {
        let ceiling =
            1.0 - 0.5 * (u.sigma_r_m / 0.05).powi(2) - 0.5 * (u.sigma_phi_rad / 1.0).powi(2);
        let speed_scale = 1.0 + u.sigma_r_m / 0.01 + u.sigma_phi_rad / 0.3;
        Self {
            ceiling: ceiling.max(0.0),
            speed_scale,
            closing_gain: 9.1,
            width_mps: 0.06,
        }
    }
}

impl SuccessProbability for LogisticStandIn {
    fn evaluate(&self, sg_mps: f64, sc_mps: f64) -> (f64, [f64; 2]) {
        let s50 = self.closing_gain * sc_mps / self.speed_scale;
        let z = (s50 - sg_mps) / self.width_mps;
        let s = 1.0 / (1.0 + (-z).exp());
        let rho = self.ceiling * s;
        let ds = self.ceiling * s * (1.0 - s) / self.width_mps;
        (rho, [-ds, ds * self.closing_gain / self.speed_scale])
    }

    fn best_probability(&self, sg_range_mps: [f64; 2], sc_range_mps: [f64; 2]) -> f64 {
        // Monotone: decreasing in S_g, increasing in S_c.
        self.evaluate(sg_range_mps[0], sc_range_mps[1]).0
    }

    fn describe(&self) -> String {
        format!(
            "analytic logistic stand-in (not learned): ceiling {:.4}, s50 = {:.3} S_c, width {:.3} m/s",
            self.ceiling,
            self.closing_gain / self.speed_scale,
            self.width_mps
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn medium() -> LogisticStandIn {
        LogisticStandIn::for_uncertainty(&UncertaintySpec {
            sigma_r_m: 0.007,
            sigma_phi_rad: 10f64.to_radians(),
            gamma: 0.96,
        })
    }

    /// The stopping hold runs as the simulator's palm: S_g at T2, rest after 2 d / S_g, d
    /// travelled in all, and the S_g derivative the rows use matches differences.
    #[test]
    fn stopping_hold_travels_its_advance_and_rests() {
        let speed = HoldSpeed::StopWithin { advance_m: 0.004 };
        for sg in [0.05, 0.19, 0.8] {
            assert_eq!(speed.target_mps(sg, 0.0).0, sg);
            let stop_s = 2.0 * 0.004 / sg;
            assert_eq!(speed.target_mps(sg, stop_s * 1.001), (0.0, 0.0));
            let n = 100_000;
            let dt = 2.0 * stop_s / n as f64;
            let travelled: f64 = (0..n)
                .map(|k| speed.target_mps(sg, (k as f64 + 0.5) * dt).0 * dt)
                .sum();
            assert!((travelled - 0.004).abs() < 1e-9, "S_g {sg}: {travelled} m");
            let (t, h) = (0.4 * stop_s, 1e-7);
            let fd = (speed.target_mps(sg + h, t).0 - speed.target_mps(sg - h, t).0) / (2.0 * h);
            assert!((speed.target_mps(sg, t).1 - fd).abs() < 1e-6, "S_g {sg}");
        }
        assert_eq!(HoldSpeed::KeepSg.target_mps(0.3, 0.1), (0.3, 1.0));
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let m = medium();
        for &(sg, sc) in &[(0.1, 0.05), (0.26, 0.13), (0.5, 0.15), (1.2, 0.02)] {
            let (_, g) = m.evaluate(sg, sc);
            let h = 1e-6;
            let dsg = (m.evaluate(sg + h, sc).0 - m.evaluate(sg - h, sc).0) / (2.0 * h);
            let dsc = (m.evaluate(sg, sc + h).0 - m.evaluate(sg, sc - h).0) / (2.0 * h);
            assert!((g[0] - dsg).abs() < 1e-6 * (1.0 + dsg.abs()));
            assert!((g[1] - dsc).abs() < 1e-6 * (1.0 + dsc.abs()));
        }
    }

    #[test]
    fn monotone_in_speeds_and_uncertainty() {
        let m = medium();
        assert!(m.evaluate(0.2, 0.1).0 > m.evaluate(0.3, 0.1).0);
        assert!(m.evaluate(0.3, 0.15).0 > m.evaluate(0.3, 0.1).0);
        let high = LogisticStandIn::for_uncertainty(&UncertaintySpec {
            sigma_r_m: 0.012,
            sigma_phi_rad: 15f64.to_radians(),
            gamma: 0.9,
        });
        assert!(high.evaluate(0.3, 0.1).0 < m.evaluate(0.3, 0.1).0);
        let rho = m.evaluate(0.26, 0.13).0;
        assert!((rho - 0.962).abs() < 2e-3, "rho = {rho}");
    }

    #[test]
    fn best_probability_matches_grid_scan() {
        struct Plain(LogisticStandIn);
        impl SuccessProbability for Plain {
            fn evaluate(&self, sg: f64, sc: f64) -> (f64, [f64; 2]) {
                self.0.evaluate(sg, sc)
            }
            fn describe(&self) -> String {
                String::new()
            }
        }
        let m = medium();
        let exact = m.best_probability([0.02, 1.5], [0.02, 0.15]);
        let scanned = Plain(m).best_probability([0.02, 1.5], [0.02, 0.15]);
        assert!((exact - scanned).abs() < 1e-12);
    }
}
