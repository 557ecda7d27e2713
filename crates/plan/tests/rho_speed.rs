//! The guarantee imposed where the executed gripper may be: with `uncertainty.rho_at =
//! "band_edge"` rho is taken at S_g plus the largest speed excess the grasp-velocity band
//! admits, and a gamma only the nominal speed could reach is refused before any solve.

use std::path::Path;
use std::sync::Arc;

use plan::kinematics::Kinematics;
use plan::parametrisation::DecisionLayout;
use plan::probability::{LogisticStandIn, SuccessProbability};
use plan::scenario::{RhoSpeed, GRIPPER_FULL_OPENING_M};
use plan::{PlanError, PlanningProblem, Scenario};

/// Case 1 with rho at the band edge.
fn case1() -> Scenario {
    let path = format!(
        "{}/../../assets/scenarios/case1.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut s = Scenario::from_file(Path::new(&path)).expect("the shipped scenarios are valid");
    assert_eq!(
        s.uncertainty.rho_at,
        RhoSpeed::PlannedSpeed,
        "the paper's default"
    );
    s.uncertainty.rho_at = RhoSpeed::BandEdge;
    s
}

fn problem(s: Scenario) -> Result<PlanningProblem, PlanError> {
    let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
    let model = Arc::new(LogisticStandIn::for_uncertainty(&s.uncertainty));
    PlanningProblem::new(s, kinematics, model)
}

#[test]
fn band_edge_takes_rho_at_the_fastest_speed_the_grasp_band_admits() {
    let s = case1();
    let margin = s.rho_speed_margin_mps();
    // The band bounds each linear component of the gripper twist by grasp_linear_band_mps.
    assert!((margin - 3f64.sqrt() * s.tolerances.grasp_linear_band_mps).abs() < 1e-15);
    let model = LogisticStandIn::for_uncertainty(&s.uncertainty);
    let closing_m = GRIPPER_FULL_OPENING_M - s.part.kind.width_at_grasp_m();
    let p = problem(s).expect("case 1 builds");
    // Case 1 uses the paper's parametrisation.
    let l = DecisionLayout::default();
    let mut x = p.initial_seed().expect("case 1 seeds");
    x[l.sg()] = 0.3;
    x[l.t1()] = 3.0;
    x[l.t2()] = 3.5;
    let mut value = [0.0];
    p.groups.uncertainty.evaluate(&x, &mut value, None);
    let sc = closing_m / 0.5;
    assert_eq!(value[0], model.evaluate(0.3 + margin, sc).0);
    // rho falls with S_g, so the band-edge row is the stricter one.
    assert!(value[0] < model.evaluate(0.3, sc).0);
}

#[test]
fn a_gamma_only_the_nominal_speed_reaches_is_refused() {
    let mut s = case1();
    let model = LogisticStandIn::for_uncertainty(&s.uncertainty);
    let [sg_lo, sg_hi] = s.limits.sg_range_mps;
    let margin = s.rho_speed_margin_mps();
    let nominal = model.best_probability([sg_lo, sg_hi], s.limits.sc_range_mps);
    let at_edge = model.best_probability([sg_lo + margin, sg_hi + margin], s.limits.sc_range_mps);
    assert!(at_edge < nominal, "{at_edge} vs {nominal}");
    s.uncertainty.gamma = 0.5 * (at_edge + nominal);
    let mut paper = s.clone();
    paper.uncertainty.rho_at = RhoSpeed::PlannedSpeed;
    assert!(problem(paper).is_ok(), "the paper's row accepts it");
    match problem(s) {
        Err(PlanError::Infeasible(why)) => assert!(why.contains("uncertainty.rho_at"), "{why}"),
        Err(e) => panic!("wrong error: {e}"),
        Ok(_) => panic!("accepted a gamma the band edge cannot reach"),
    }
}
