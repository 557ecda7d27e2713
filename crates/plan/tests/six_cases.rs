//! Every shipped case plans with both parametrisations (the analytic stand-in rho), and each
//! plan passes the independent check again here, on the 1 kHz grid: the paper's
//! polynomials and the flat B-spline base alike (issue #8: "both parametrisations pass the
//! independent check on all six cases"). The flat base is non-holonomic to rounding on that
//! grid, and no plan is faster than the base's shortest route through the grasping area.
//!
//! Twelve full plans (about 5 CPU-minutes in the test profile), two at a time.

use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use plan::kinematics::Kinematics;
use plan::probability::LogisticStandIn;
use plan::scenario::ParametrisationKind;
use plan::trajectory::JointTrajectory;
use plan::{PlanningProblem, Scenario};

fn case(n: usize, kind: ParametrisationKind) -> PlanningProblem {
    let path = format!(
        "{}/../../assets/scenarios/case{n}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut s = Scenario::from_file(Path::new(&path)).expect("the shipped scenarios are valid");
    s.parametrisation.kind = kind;
    let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
    let model = Arc::new(LogisticStandIn::for_uncertainty(&s.uncertainty));
    PlanningProblem::new(s, kinematics, model).expect("case builds")
}

/// What went wrong with one (case, parametrisation), or `None` when it planned and every
/// re-check held.
fn plan_and_recheck(n: usize, kind: ParametrisationKind) -> Option<String> {
    let p = case(n, kind);
    let outcome = p.solve_sequential().expect("solvable input");
    let name = format!("case {n} {kind:?}");
    if !outcome.succeeded {
        let failed = outcome.check.map(|c| c.failed_groups().join(", "));
        return Some(format!("{name}: no plan ({failed:?})"));
    }
    let trajectory = outcome
        .final_trajectory
        .as_ref()
        .expect("a plan's trajectory");
    let mut problems = Vec::new();
    // The check the planner ran, evaluated again on the emitted trajectory: every constraint
    // group on the 1 kHz grid, the continuity of the samples and the part clearance.
    for g in &p.check(trajectory).groups {
        if g.max_violation > g.tolerance {
            problems.push(format!(
                "{}: {} > {}",
                g.group, g.max_violation, g.tolerance
            ));
        }
    }
    let big_t = trajectory.duration_s();
    let bound = plan::lower_bound::for_problem(&p).duration_s;
    if big_t < bound {
        problems.push(format!("T {big_t} s below the route bound {bound} s"));
    }
    if kind == ParametrisationKind::Flat {
        // The base's velocity across its heading, on a 1 kHz grid of the emitted trajectory.
        let steps = (big_t * 1000.0).ceil() as usize;
        let lateral = (0..=steps)
            .map(|k| {
                let (q, qd) = trajectory.state(big_t * k as f64 / steps as f64);
                let (sn, cs) = q[2].sin_cos();
                (qd[0] * sn - qd[1] * cs).abs()
            })
            .fold(0.0, f64::max);
        if lateral > 1e-9 {
            problems.push(format!("lateral base velocity {lateral:e} m/s"));
        }
        let slip = outcome.metrics.as_ref().map(|m| m.nonholonomic_violation_m);
        if slip.is_none_or(|s| s > 1e-9) {
            problems.push(format!("non-holonomic violation {slip:?} m"));
        }
    }
    (!problems.is_empty()).then(|| format!("{name}: {}", problems.join("; ")))
}

#[test]
fn every_case_plans_and_passes_the_check_with_both_parametrisations() {
    let jobs: Vec<(usize, ParametrisationKind)> = (1..=6)
        .flat_map(|n| [ParametrisationKind::Paper, ParametrisationKind::Flat].map(|k| (n, k)))
        .collect();
    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                while let Some(&(n, kind)) = jobs.get(next.fetch_add(1, Ordering::SeqCst)) {
                    if let Some(failure) = plan_and_recheck(n, kind) {
                        failures.lock().unwrap().push(failure);
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    assert!(failures.is_empty(), "{failures:#?}");
}
