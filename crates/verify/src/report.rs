//! The verification report: measured success rate with its Wilson 95% interval beside the
//! plan's rho and gamma, and the outcome counts by failure kind.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use sim::OutcomeKind;

use crate::replay::HoldMotion;

pub const REPORT_VERSION: u32 = 1;

/// Normal quantile of a two-sided 95% interval.
const Z_95: f64 = 1.959_963_984_540_054;

/// Offsets outside what the simulator accepts (|dx|, |dy| > 0.2 m) are counted as failures
/// under this name, never simulated.
pub const OUTSIDE_SIM_RANGE: &str = "outside_sim_range";

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct VerificationReport {
    pub version: u32,
    pub scenario: String,
    pub part: String,
    pub rollouts: usize,
    pub successes: usize,
    pub success_rate: f64,
    /// Wilson score 95% interval of the success rate.
    pub ci_low: f64,
    pub ci_high: f64,
    /// The planner's rho_sigma(S_g, S_c).
    pub rho: f64,
    /// The required success probability.
    pub gamma: f64,
    /// rho is not above the interval's upper end: the measured rate does not contradict rho as
    /// a (conservative) success probability.
    pub rho_consistent: bool,
    /// The measured rate is at least gamma.
    pub gamma_met: bool,
    /// gamma is within or below the interval (the rate does not contradict gamma).
    pub gamma_within_interval: bool,
    /// Rollouts per outcome: success, knocked, missed, slipped, dropped (and
    /// `outside_sim_range` when an offset was too large to simulate).
    pub outcomes: BTreeMap<String, usize>,
    pub sigma_r_m: f64,
    pub sigma_phi_rad: f64,
    pub seed: u64,
    pub hold: HoldMotion,
    /// Planned times (s) and speeds (m/s).
    #[serde(rename = "T1_s")]
    pub t1_s: f64,
    #[serde(rename = "T2_s")]
    pub t2_s: f64,
    pub sg_mps: f64,
    pub sc_mps: f64,
    /// TCP speed at T2 on the replayed FK poses (m/s).
    pub replayed_tcp_speed_at_t2_mps: f64,
    /// The replayed window in trajectory time (s).
    pub replay_from_s: f64,
    pub replay_to_s: f64,
    pub elapsed_s: f64,
}

/// Counts of outcomes, with every kind present (zero when it never happened).
pub fn outcome_counts(kinds: &[Result<OutcomeKind, &'static str>]) -> BTreeMap<String, usize> {
    let mut counts: BTreeMap<String, usize> = [
        OutcomeKind::Success,
        OutcomeKind::Knocked,
        OutcomeKind::Missed,
        OutcomeKind::Slipped,
        OutcomeKind::Dropped,
    ]
    .into_iter()
    .map(|k| (kind_name(k).to_string(), 0))
    .collect();
    for k in kinds {
        let name = match k {
            Ok(kind) => kind_name(*kind),
            Err(other) => other,
        };
        *counts.entry(name.to_string()).or_default() += 1;
    }
    counts
}

pub fn kind_name(kind: OutcomeKind) -> &'static str {
    match kind {
        OutcomeKind::Success => "success",
        OutcomeKind::Knocked => "knocked",
        OutcomeKind::Missed => "missed",
        OutcomeKind::Slipped => "slipped",
        OutcomeKind::Dropped => "dropped",
    }
}

/// Rate and Wilson 95% interval of `successes` out of `n`.
pub fn success_interval(successes: usize, n: usize) -> (f64, f64, f64) {
    let (low, high) = learn::wilson_interval(successes, n, Z_95);
    let rate = if n == 0 {
        0.0
    } else {
        successes as f64 / n as f64
    };
    (rate, low, high)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_matches_reference_values() {
        // Reference values from the closed form (e.g. R's prop.test without continuity
        // correction): 960/1000 -> [0.94599, 0.97049]; 50/100 -> [0.40383, 0.59617];
        // 0/20 -> [0, 0.16113]; 20/20 -> [0.83887, 1].
        let cases = [
            (960, 1000, 0.945_990, 0.970_489),
            (50, 100, 0.403_832, 0.596_168),
            (0, 20, 0.0, 0.161_125),
            (20, 20, 0.838_875, 1.0),
        ];
        for (k, n, lo, hi) in cases {
            let (rate, l, h) = success_interval(k, n);
            assert!((rate - k as f64 / n as f64).abs() < 1e-15);
            assert!(
                (l - lo).abs() < 2e-6 && (h - hi).abs() < 2e-6,
                "{k}/{n}: [{l}, {h}]"
            );
        }
    }

    #[test]
    fn every_outcome_kind_is_counted() {
        let counts = outcome_counts(&[
            Ok(OutcomeKind::Success),
            Ok(OutcomeKind::Success),
            Ok(OutcomeKind::Knocked),
            Err(OUTSIDE_SIM_RANGE),
        ]);
        assert_eq!(counts["success"], 2);
        assert_eq!(counts["knocked"], 1);
        assert_eq!(counts["missed"], 0);
        assert_eq!(counts[OUTSIDE_SIM_RANGE], 1);
        assert_eq!(counts.values().sum::<usize>(), 4);
    }
}
