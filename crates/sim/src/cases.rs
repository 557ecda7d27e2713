//! Fixed sets of rollouts shared by the benchmark and the timestep-agreement check, so that the
//! figures in the README always refer to the same work.

use rayon::prelude::*;

use crate::error::SimError;
use crate::outcome::{PartOffset, RolloutOutcome};
use crate::params::SimParams;
use crate::part::BuiltinPart;
use crate::simulator::GraspSimulator;

/// One rollout to run: a built-in part, a speed pair and an offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RolloutCase {
    /// The part (with its built-in strategy).
    pub part: BuiltinPart,
    /// S_g (m/s).
    pub sg_mps: f64,
    /// S_c (m/s).
    pub sc_mps: f64,
    /// The offset.
    pub offset: PartOffset,
}

fn grid(speeds: &[(f64, f64)], dx_mm: &[f64], dy_mm: &[f64], dphi_deg: &[f64]) -> Vec<RolloutCase> {
    let mut cases = Vec::new();
    for part in BuiltinPart::ALL {
        for &(sg_mps, sc_mps) in speeds {
            for &dx in dx_mm {
                for &dy in dy_mm {
                    for &dphi in dphi_deg {
                        cases.push(RolloutCase {
                            part,
                            sg_mps,
                            sc_mps,
                            offset: PartOffset::new(dx / 1e3, dy / 1e3, dphi.to_radians()),
                        });
                    }
                }
            }
        }
    }
    cases
}

/// The benchmark mix: P1, P2, P3 x (S_g, S_c) in {(0.1, 0.1), (0.3, 0.1), (0.5, 0.05),
/// (0.2, 0.15)} m/s x dx in {-10, 0, 10} mm x dy in {-15, -5, 0, 5, 15} mm x dphi in {-10, 0, 10}
/// deg: 540 rollouts, successes and every kind of failure.
pub fn bench_mix() -> Vec<RolloutCase> {
    grid(
        &[(0.1, 0.1), (0.3, 0.1), (0.5, 0.05), (0.2, 0.15)],
        &[-10.0, 0.0, 10.0],
        &[-15.0, -5.0, 0.0, 5.0, 15.0],
        &[-10.0, 0.0, 10.0],
    )
}

/// The timestep-agreement grid: P1, P2, P3 x (S_g, S_c) in {(0.1, 0.1), (0.4, 0.1)} m/s x dx in
/// {-10, 0, 10} mm x dy in {-20, -12, -6, 0, 6, 12, 20} mm x dphi in {-15, 0, 15} deg: 378 cells.
pub fn agreement_grid() -> Vec<RolloutCase> {
    grid(
        &[(0.1, 0.1), (0.4, 0.1)],
        &[-10.0, 0.0, 10.0],
        &[-20.0, -12.0, -6.0, 0.0, 6.0, 12.0, 20.0],
        &[-15.0, 0.0, 15.0],
    )
}

/// The learning box (the offsets the active learner samples, `learn::OffsetBounds` default):
/// P1, P2, P3 x (S_g, S_c) in {(0.3, 0.12), (0.8, 0.06)} m/s x dx in -40:40 mm (5 values) x dy in
/// -40:40 mm (9) x dphi in -50:50 deg (5): 1350 cells, mostly far from the boundary.
pub fn learning_box_grid() -> Vec<RolloutCase> {
    grid(
        &[(0.3, 0.12), (0.8, 0.06)],
        &[-40.0, -20.0, 0.0, 20.0, 40.0],
        &[-40.0, -30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0],
        &[-50.0, -25.0, 0.0, 25.0, 50.0],
    )
}

/// Runs `cases` with `params`, in parallel when `parallel`, results in input order.
pub fn run_cases(
    cases: &[RolloutCase],
    params: SimParams,
    parallel: bool,
) -> Result<Vec<RolloutOutcome>, SimError> {
    let sims = BuiltinPart::ALL
        .into_iter()
        .map(|p| GraspSimulator::builtin(p, params))
        .collect::<Result<Vec<_>, _>>()?;
    let run = |c: &RolloutCase| {
        let sim = &sims[BuiltinPart::ALL
            .iter()
            .position(|p| *p == c.part)
            .unwrap_or(0)];
        sim.rollout(c.sg_mps, c.sc_mps, c.offset)
    };
    if parallel {
        cases.par_iter().map(run).collect()
    } else {
        cases.iter().map(run).collect()
    }
}
