//! The dense check skips the instants where a bound proves the collision rows satisfied
//! (`PointConstraint::provably_satisfied`). It must report what evaluating every instant
//! reports, to the bit, and the proof must never hold where a row is violated.

use std::path::Path;
use std::sync::Arc;

use plan::groups::{bound_violation, CollisionAvoidance, PointConstraint, PointRows, SampledGroup};
use plan::kinematics::Kinematics;
use plan::parametrisation::{PolynomialTrajectory, ALL_INTERVALS, DOF};
use plan::probability::LogisticStandIn;
use plan::trajectory::JointTrajectory;
use plan::{PlanningProblem, Scenario};

/// The collision rows with the proof switched off: every instant is evaluated.
struct Unproven(CollisionAvoidance);

impl PointConstraint for Unproven {
    fn name(&self) -> &'static str {
        self.0.name()
    }
    fn rows(&self) -> usize {
        self.0.rows()
    }
    fn bounds(&self, lower: &mut [f64], upper: &mut [f64]) {
        self.0.bounds(lower, upper);
    }
    fn evaluate(&self, q: &[f64; DOF], qd: &[f64; DOF], sg: f64, out: &mut PointRows) {
        self.0.evaluate(q, qd, sg, out);
    }
    fn evaluate_values(&self, q: &[f64; DOF], qd: &[f64; DOF], sg: f64, out: &mut PointRows) {
        self.0.evaluate_values(q, qd, sg, out);
    }
    fn check_tolerance(&self) -> f64 {
        self.0.check_tolerance()
    }
}

fn case(n: usize) -> (PlanningProblem, Kinematics) {
    let path = format!(
        "{}/../../assets/scenarios/case{n}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let s = Scenario::from_file(Path::new(&path)).expect("the shipped scenarios are valid");
    let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
    let model = Arc::new(LogisticStandIn::for_uncertainty(&s.uncertainty));
    let problem = PlanningProblem::new(s, kinematics.clone(), model).expect("case builds");
    (problem, kinematics)
}

/// On the first seed of every paper case (which collides in places: the seed's arm swings
/// through the table and the base) and on that seed with the table raised into the arm's
/// path, the dense violation and the instants of its worst runs equal those of evaluating
/// every instant, and wherever the proof holds the evaluated rows are within their bounds.
#[test]
fn the_proven_instants_change_nothing_in_the_dense_check() {
    let (mut proven, mut instants) = (0usize, 0usize);
    for n in 1..=6 {
        let (problem, kinematics) = case(n);
        let seed = problem.initial_seed().expect("a first seed");
        let trajectory = PolynomialTrajectory::from_decision(problem.layout(), &seed);
        let margin = problem.scenario.limits.collision_margin_m;
        let mut raised = problem.scenario.obstacles.clone();
        for o in &mut raised {
            o.center_m[2] += 0.3;
        }
        for obstacles in [problem.scenario.obstacles.clone(), raised] {
            let rows = || CollisionAvoidance::new(obstacles.clone(), margin, kinematics.clone());
            let fast = SampledGroup::new(rows(), &ALL_INTERVALS, 5, *problem.layout());
            let slow = SampledGroup::new(Unproven(rows()), &ALL_INTERVALS, 5, *problem.layout());
            use plan::groups::ConstraintGroup;
            let (v_fast, v_slow) = (
                fast.dense_violation(&trajectory, 1000.0),
                slow.dense_violation(&trajectory, 1000.0),
            );
            assert_eq!(v_fast.to_bits(), v_slow.to_bits(), "case {n}");
            assert!(v_slow > 0.0, "case {n}: the seed collides somewhere");
            assert_eq!(
                fast.dense_violation_instants(&trajectory, 1000.0),
                slow.dense_violation_instants(&trajectory, 1000.0),
                "case {n}"
            );
            let c = rows();
            let (mut lo, mut hi) = (vec![0.0; c.rows()], vec![0.0; c.rows()]);
            c.bounds(&mut lo, &mut hi);
            let mut out = PointRows::new(c.rows());
            let steps = 2000;
            let duration = trajectory.duration_s();
            for k in 0..=steps {
                let (q, qd) = trajectory.state(duration * k as f64 / steps as f64);
                instants += 1;
                if c.provably_satisfied(&q, &qd, 0.1) {
                    proven += 1;
                    c.evaluate_values(&q, &qd, 0.1, &mut out);
                    assert_eq!(bound_violation(&out.values, &lo, &hi), 0.0, "case {n}");
                }
            }
        }
    }
    // The proof is worth having: it holds at over a third of the instants even of these
    // colliding seeds (36% measured; 8766 of 24012).
    assert!(proven * 3 > instants, "{proven} of {instants} proven");
}
