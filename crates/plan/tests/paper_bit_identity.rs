//! The paper's polynomial parametrisation must give bit-identical NLP values, Jacobians,
//! sparsity, first seed and trajectory states whatever other parametrisation exists beside it.
//! The reference hashes below were recorded on main at `ee38f12`, before the parametrisation
//! became a choice (FNV-1a over the IEEE-754 bit patterns), so any change in a single bit of
//! any row, Jacobian entry or structural column fails this test.

use std::path::Path;
use std::sync::Arc;

use plan::kinematics::Kinematics;
use plan::nlp::NlpProblem;
use plan::parametrisation::{DecisionLayout, PolynomialTrajectory};
use plan::probability::LogisticStandIn;
use plan::trajectory::JointTrajectory;
use plan::{PlanningProblem, Scenario};

fn case(n: usize) -> PlanningProblem {
    let path = format!(
        "{}/../../assets/scenarios/case{n}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut s = Scenario::from_file(Path::new(&path)).expect("the shipped scenarios are valid");
    // The paper's formulation, as when the reference was recorded: neither the lead-in before
    // T1 nor the depart posture (departures from the paper) add their rows.
    s.limits.lead_s = Some(0.0);
    s.limits.lead_m = Some(0.0);
    s.refinement.depart_posture = false;
    let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
    let model = Arc::new(LogisticStandIn::for_uncertainty(&s.uncertainty));
    PlanningProblem::new(s, kinematics, model).expect("case builds")
}

#[derive(Default)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn floats(&mut self, v: &[f64]) {
        v.iter().for_each(|x| self.word(x.to_bits()));
    }
}

/// (what, hash) for case 1 at a fixed decision vector near its first seed.
fn fingerprints() -> Vec<(String, u64)> {
    let problem = case(1);
    let seed = problem.initial_seed().expect("case 1 seeds");
    let mut out = Vec::new();
    let mut h = Fnv::new();
    h.floats(&seed);
    out.push(("first seed".to_string(), h.0));
    // Off the seed in every coordinate, so no row sits at a special point.
    let x: Vec<f64> = seed
        .iter()
        .enumerate()
        .map(|(i, v)| v + 0.01 * (i as f64 * 0.7).sin())
        .collect();
    for group in problem.groups.all() {
        let m = group.num_rows();
        let n = x.len();
        let (mut values, mut jac) = (vec![0.0; m], vec![0.0; m * n]);
        group.evaluate(&x, &mut values, Some(&mut jac));
        let mut h = Fnv::new();
        h.word(m as u64);
        h.floats(&values);
        h.floats(&jac);
        for row in group.sparsity() {
            h.word(row.len() as u64);
            row.iter().for_each(|c| h.word(*c as u64));
        }
        out.push((group.name().to_string(), h.0));
    }
    let program = problem.program(problem.groups.all());
    let mut values = vec![0.0; program.num_constraints()];
    program.constraints(&x, &mut values);
    let structure = program.jacobian_structure();
    let mut jac = vec![0.0; structure.len()];
    program.jacobian_values(&x, &mut jac);
    let (mut lo, mut hi) = (vec![0.0; x.len()], vec![0.0; x.len()]);
    program.variable_bounds(&mut lo, &mut hi);
    let mut h = Fnv::new();
    h.floats(&values);
    h.floats(&jac);
    h.floats(&lo);
    h.floats(&hi);
    structure.iter().for_each(|(r, c)| {
        h.word(*r as u64);
        h.word(*c as u64)
    });
    out.push(("program".to_string(), h.0));
    let outcome_trajectory = problem_trajectory(&problem, &x);
    let mut h = Fnv::new();
    for k in 0..=1000 {
        let t = outcome_trajectory.duration_s() * k as f64 / 1000.0;
        let (q, qd) = outcome_trajectory.state(t);
        h.floats(&q);
        h.floats(&qd);
    }
    out.push(("trajectory states".to_string(), h.0));
    let report = problem.check(outcome_trajectory.as_ref());
    let mut h = Fnv::new();
    // The continuity and part clearance checks came after the reference; they must pass on
    // this trajectory.
    let later = [
        plan::check::CONTINUITY,
        plan::part_clearance::PART_CLEARANCE,
    ];
    report
        .groups
        .iter()
        .filter(|g| !later.contains(&g.group.as_str()) || !g.passed)
        .for_each(|g| h.word(g.max_violation.to_bits()));
    out.push(("check".to_string(), h.0));
    out
}

fn problem_trajectory(_problem: &PlanningProblem, x: &[f64]) -> Box<dyn JointTrajectory> {
    Box::new(PolynomialTrajectory::from_decision(
        &DecisionLayout::default(),
        x,
    ))
}

const REFERENCE: &[(&str, u64)] = &[
    ("first seed", 0xd2d31db1c6e9a8d4),
    ("timing", 0x7ea897ec985dcc05),
    ("nonholonomic", 0x6653333fbb786161),
    ("base_speed", 0x4d5f71614fb288aa),
    ("grasp_area", 0x8d3b666694f93641),
    ("start", 0x42c38a0922133653),
    ("goal", 0xd3dda98f629e9844),
    ("joint_limits", 0x0b75fa9113e1fa11),
    ("joint_rates", 0x0342283d9dbfc89a),
    ("grasp_pose", 0xedcb57d517ef0328),
    ("grasp_velocity", 0x996d61ae31d0ef2e),
    ("uncertainty", 0x9f74d894eddf84a3),
    ("collision", 0xa18232647eb49e89),
    ("program", 0xa0d7de55c0945ea5),
    ("trajectory states", 0x4937298e4ac1fe54),
    ("check", 0xd0d42888cda196ab),
];

#[test]
fn paper_parametrisation_is_bit_identical_to_main() {
    let got = fingerprints();
    let printed: Vec<String> = got
        .iter()
        .map(|(k, h)| format!("(\"{k}\", {h:#018x}),"))
        .collect();
    assert_eq!(
        got.len(),
        REFERENCE.len(),
        "fingerprints:\n{}",
        printed.join("\n")
    );
    for ((k, h), (rk, rh)) in got.iter().zip(REFERENCE) {
        assert_eq!(k, rk);
        assert_eq!(h, rh, "{k} differs from main's: got {h:#018x}");
    }
}
