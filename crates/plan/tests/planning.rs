//! The planner on the paper's scenarios: validation, infeasibility reports, the stages in
//! order with each stage's groups satisfied, and the independent dense check.

use std::path::Path;
use std::sync::Arc;

use plan::check::check_trajectory;
use plan::kinematics::Kinematics;
use plan::nlp::SolveStatus;
use plan::probability::{HoldSpeed, LogisticStandIn, SuccessProbability, TrustedRanges};
use plan::scenario::{ArmCollisionScope, SolverBackend};
use plan::trajectory::JointTrajectory;
use plan::{PlanError, PlanningProblem, Scenario, Stage};

fn case(n: usize) -> Scenario {
    let path = format!(
        "{}/../../assets/scenarios/case{n}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    Scenario::from_file(Path::new(&path)).expect("the shipped scenarios are valid")
}

fn problem(s: Scenario) -> Result<PlanningProblem, PlanError> {
    let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
    let model = Arc::new(LogisticStandIn::for_uncertainty(&s.uncertainty));
    PlanningProblem::new(s, kinematics, model)
}

#[test]
fn every_case_file_parses_and_bad_fields_are_named() {
    for n in 1..=6 {
        let s = case(n);
        assert_eq!(s.name, format!("case{n}"));
        assert!((s.approach_vector().norm() - 1.0).abs() < 1e-12);
    }
    let text = case(1).to_toml_string();
    let bad = text.replace("gamma = 0.96", "gamma = 1.5");
    match Scenario::from_toml_str(&bad) {
        Err(PlanError::InvalidField { field, value, .. }) => {
            assert_eq!(field, "uncertainty.gamma");
            assert_eq!(value, "1.5");
        }
        other => panic!("expected an invalid-field error, got {other:?}"),
    }
    let bad = text.replace("strategy = \"side\"", "strategy = \"rolled_edge\"");
    assert!(
        matches!(Scenario::from_toml_str(&bad), Err(PlanError::InvalidField { field, .. }) if field == "grasp.strategy")
    );
    let bad = text.replace(
        "collision_samples_per_interval = 30",
        "collision_samples_per_interval = 1",
    );
    assert!(
        matches!(Scenario::from_toml_str(&bad), Err(PlanError::InvalidField { field, value, .. }) if field == "discretisation.collision_samples_per_interval" && value == "1")
    );
    // SLSQP first on flat stage 4 unless the scenario says otherwise.
    let mut s = case(1);
    assert!(s.slsqp_first_stages().is_empty());
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    assert_eq!(s.slsqp_first_stages(), &[4]);
    s.solver.slsqp_first_stages = Some(vec![]);
    assert!(s.slsqp_first_stages().is_empty());
    // Ipopt's extended augmented system with the flat parametrisation, Sherman-Morrison with
    // the paper's, unless the scenario says otherwise.
    use plan::nlp::LowRankSolve;
    assert_eq!(s.ipopt_limited_memory_aug_solver(), LowRankSolve::Extended);
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Paper;
    assert_eq!(
        s.ipopt_limited_memory_aug_solver(),
        LowRankSolve::ShermanMorrison
    );
    let with = |value: &str| {
        text.replace(
            "[solver]\n",
            &format!("[solver]\nipopt_limited_memory_aug_solver = \"{value}\"\n"),
        )
    };
    let chosen = Scenario::from_toml_str(&with("extended")).unwrap();
    assert_eq!(
        chosen.ipopt_limited_memory_aug_solver(),
        LowRankSolve::Extended
    );
    assert!(
        matches!(Scenario::from_toml_str(&with("dense")), Err(PlanError::Parse { message }) if message.contains("dense") && message.contains("ipopt_limited_memory_aug_solver"))
    );
    let mut bad = case(1);
    bad.discretisation.grasp_samples = Some(2);
    assert!(
        matches!(bad.validate(), Err(PlanError::InvalidField { field, value, .. }) if field == "discretisation.grasp_samples" && value == "2")
    );
    // The infeasible stall rule: 150 iterations unless the scenario says otherwise (0: off).
    assert_eq!(case(1).solver.infeasible_stall_iterations, 150);
    let mut bad = case(1);
    bad.solver.infeasible_stall_iterations = 100_001;
    assert!(
        matches!(bad.validate(), Err(PlanError::InvalidField { field, value, .. }) if field == "solver.infeasible_stall_iterations" && value == "100001")
    );
    for (stages, value) in [(vec![4, 6], "6"), (vec![0], "0")] {
        let mut bad = case(1);
        bad.solver.slsqp_first_stages = Some(stages);
        assert!(
            matches!(bad.validate(), Err(PlanError::InvalidField { field, value: v, .. }) if field == "solver.slsqp_first_stages" && v == value),
            "{value}"
        );
    }
    for (line, field, value) in [
        (
            "base_acceleration_mps2 = -1.0",
            "limits.base_acceleration_mps2",
            "-1",
        ),
        (
            "yaw_acceleration_radps2 = 0.0",
            "limits.yaw_acceleration_radps2",
            "0",
        ),
        (
            "joint_acceleration_radps2 = 1000.0",
            "limits.joint_acceleration_radps2",
            "1000",
        ),
        ("hold_s = 6.0", "limits.hold_s", "6"),
        ("lead_m = -0.01", "limits.lead_m", "-0.01"),
        ("lead_m = 0.6", "limits.lead_m", "0.6"),
    ] {
        let bad = text.replace("[limits]", &format!("[limits]\n{line}"));
        match Scenario::from_toml_str(&bad) {
            Err(PlanError::InvalidField {
                field: f,
                value: v,
                allowed,
            }) => {
                assert_eq!((f.as_str(), v.as_str()), (field, value));
                assert!(allowed.starts_with('['), "{allowed}");
            }
            other => panic!("{line}: expected an invalid-field error, got {other:?}"),
        }
    }
    // Absent: no acceleration rows with either parametrisation; the simulator's hold with the
    // flat one only, and 0 turns it off.
    let s = case(1);
    assert!(!s.acceleration_bounds().any());
    assert_eq!(s.hold_s(), 0.0);
    let mut flat = s.clone();
    flat.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    assert_eq!(flat.hold_s(), plan::scenario::DEFAULT_HOLD_S);
    flat.limits.hold_s = Some(0.0);
    assert_eq!(flat.hold_s(), 0.0);
    // The lead-in: max(0.5 s, 40 mm / S_g) by default; both parts set, or off with both 0.
    let lead = s.lead_window();
    assert_eq!((lead.min_s, lead.distance_m), (0.5, 0.04));
    let (slow_s, d_slow) = lead.length_s(0.02);
    assert!((slow_s - 2.0).abs() < 1e-12 && (d_slow + 100.0).abs() < 1e-9);
    assert_eq!(lead.length_s(0.2), (0.5, 0.0));
    let with = text.replace(
        "[limits]",
        "[limits]\njoint_acceleration_radps2 = 4.0\nhold_s = 0.2\nlead_s = 0.0\nlead_m = 0.0",
    );
    let s = Scenario::from_toml_str(&with).expect("valid limits");
    assert_eq!(s.limits.joint_acceleration_radps2, Some(4.0));
    assert_eq!(s.hold_s(), 0.2);
    assert!(s.lead_window().is_off());
    assert_eq!(s.lead_window().length_s(0.1), (0.0, 0.0));
    for (joints, value) in [
        (vec![0, 2], "[0, 2]"),
        (vec![3, 3], "[3, 3]"),
        (vec![], "[]"),
    ] {
        let mut bad = case(1);
        bad.refinement.depart_posture = true;
        bad.refinement.depart_posture_joints = joints;
        assert!(
            matches!(bad.validate(), Err(PlanError::InvalidField { field, value: v, .. }) if field == "refinement.depart_posture_joints" && v == value),
            "{value}"
        );
    }
    let mut bad = case(1);
    bad.refinement.depart_posture_band_rad = 4.0;
    assert!(
        matches!(bad.validate(), Err(PlanError::InvalidField { field, value, .. }) if field == "refinement.depart_posture_band_rad" && value == "4")
    );
    let bad = text.replace("[part]", "[part]\ncolour = \"red\"");
    assert!(
        matches!(Scenario::from_toml_str(&bad), Err(PlanError::Parse { message }) if message.contains("colour"))
    );
}

#[test]
fn gamma_above_the_best_probability_is_infeasible() {
    let mut s = case(1);
    let model = LogisticStandIn::for_uncertainty(&s.uncertainty);
    let best = plan::probability::SuccessProbability::best_probability(
        &model,
        s.limits.sg_range_mps,
        s.limits.sc_range_mps,
    );
    s.uncertainty.gamma = best + 1e-3;
    match problem(s) {
        Err(PlanError::Infeasible(reason)) => assert!(reason.contains("gamma"), "{reason}"),
        Err(e) => panic!("wrong error {e}"),
        Ok(_) => panic!("gamma above {best} accepted"),
    }
    // Just below the best probability the problem is built.
    let mut s = case(1);
    s.uncertainty.gamma = best - 1e-3;
    assert!(problem(s).is_ok());
}

/// A probability backed by data on part of the speeds only, as a learned grid is.
struct Gridded {
    inner: LogisticStandIn,
    trusted: TrustedRanges,
}

impl SuccessProbability for Gridded {
    fn evaluate(&self, sg_mps: f64, sc_mps: f64) -> (f64, [f64; 2]) {
        self.inner.evaluate(sg_mps, sc_mps)
    }
    fn describe(&self) -> String {
        "gridded stand-in".into()
    }
    fn trusted_ranges_mps(&self) -> Option<TrustedRanges> {
        Some(self.trusted)
    }
}

/// The stand-in with a gripper that stops after T2, as the learned P3 model's does.
struct Stopping(LogisticStandIn);

impl SuccessProbability for Stopping {
    fn evaluate(&self, sg_mps: f64, sc_mps: f64) -> (f64, [f64; 2]) {
        self.0.evaluate(sg_mps, sc_mps)
    }
    fn describe(&self) -> String {
        "stand-in stopping within 4 mm".into()
    }
    fn hold_speed(&self) -> HoldSpeed {
        HoldSpeed::StopWithin { advance_m: 0.004 }
    }
}

/// With a model whose gripper stops within 4 mm after T2 and the hold on (flat, 0.15 s), the
/// seed's S_g is the speed whose stop over the hold the band absorbs: S_g^2 0.15 s / 8 mm =
/// 0.02 m/s; the same model keeping S_g, or the hold off, seed the gamma speed, faster.
#[test]
fn a_model_that_stops_after_t2_seeds_a_slow_gripper() {
    let mut s = case(3);
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    let seed_sg = |s: &Scenario, stopping: bool| {
        let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
        let inner = LogisticStandIn::for_uncertainty(&s.uncertainty);
        let model: Arc<dyn SuccessProbability> = if stopping {
            Arc::new(Stopping(inner))
        } else {
            Arc::new(inner)
        };
        let p = PlanningProblem::new(s.clone(), kinematics, model).expect("case 3 builds");
        p.initial_seed().expect("case 3 seeds")[p.layout().sg()]
    };
    let expected = (2.0 * 0.004 * 0.02 / 0.15f64).sqrt();
    let slow = seed_sg(&s, true);
    assert!((slow - expected).abs() < 1e-12, "{slow} vs {expected}");
    let keep = seed_sg(&s, false);
    assert!(keep > 3.0 * slow, "{keep}");
    s.limits.hold_s = Some(0.0);
    assert_eq!(seed_sg(&s, true), keep);
}

/// S_g and S_c stay where the model has data: the variable bound, the closing-time range and
/// the seed all follow the narrowed ranges, and a scenario with no trusted speed is refused.
#[test]
fn speeds_stay_inside_the_models_trusted_ranges() {
    let s = case(1);
    let build = |s: Scenario, sg: [f64; 2], sc: [f64; 2]| {
        let kinematics = Kinematics::for_scenario(&s.robot).expect("robot files load");
        let model = Gridded {
            inner: LogisticStandIn::for_uncertainty(&s.uncertainty),
            trusted: TrustedRanges {
                sg_mps: sg,
                sc_mps: sc,
            },
        };
        PlanningProblem::new(s, kinematics, Arc::new(model))
    };
    let p = build(s.clone(), [0.0, 0.25], [0.03, 0.15]).expect("case 1 builds");
    assert_eq!(p.scenario.limits.sg_range_mps, [0.02, 0.25]);
    assert_eq!(p.scenario.limits.sc_range_mps, [0.03, 0.15]);
    assert_eq!(p.bounds.sg_mps, [0.02, 0.25]);
    let closing = 0.085 - s.part.kind.width_at_grasp_m();
    let [_, longest] = p.scenario.grasp_duration_range_s();
    assert!((longest - closing / 0.03).abs() < 1e-12, "{longest}");
    let seed = p.initial_seed().expect("case 1 seeds");
    let sg_seed = seed[p.layout().sg()];
    assert!((0.02..=0.25).contains(&sg_seed), "seed S_g {sg_seed}");
    // The best reachable rho only counts trusted speeds: the stand-in is best at the slowest
    // S_g, which stays inside.
    match build(s, [1.6, 2.0], [0.03, 0.15]) {
        Err(PlanError::Infeasible(reason)) => assert!(reason.contains("S_g range"), "{reason}"),
        other => panic!("no trusted S_g accepted: {:?}", other.err()),
    }
}

#[test]
fn a_part_out_of_reach_is_infeasible() {
    let mut s = case(1);
    // A 2.5 m table: the grasp pose is above anything the UR5 on the base can reach.
    s.part.table_top_m = 2.0;
    for o in &mut s.obstacles {
        o.center_m[2] = 1.0;
        o.half_extents_m[2] = 1.0;
    }
    // The grasping area (robot crate) finds no reachable mount position, or failing that the
    // seed search finds no base pose: either way the report says why.
    match problem(s).and_then(|p| p.initial_seed()) {
        Err(PlanError::Infeasible(reason)) => assert!(reason.contains("out of reach"), "{reason}"),
        other => panic!("expected out of reach, got {other:?}"),
    }
}

/// A bound on T below the least time of the shortest route through the grasping area is
/// refused before any solve, naming the field and the route's time; one just above it is
/// accepted (the bound is a lower bound, not a plan).
#[test]
fn a_duration_limit_below_the_route_bound_is_infeasible() {
    let bound = plan::lower_bound::for_problem(&problem(case(2)).unwrap()).duration_s;
    assert!(bound > 4.0 && bound < 5.0, "{bound}");
    let mut s = case(2);
    s.limits.max_duration_s = 0.99 * bound;
    match problem(s) {
        Err(PlanError::Infeasible(reason)) => {
            assert!(
                reason.contains("limits.max_duration_s")
                    && reason.contains(&format!("{bound:.3} s")),
                "{reason}"
            )
        }
        Err(e) => panic!("expected infeasible, got {e}"),
        Ok(_) => panic!("expected infeasible, got a problem"),
    }
    let mut s = case(2);
    s.limits.max_duration_s = 1.01 * bound;
    assert!(problem(s).is_ok());
}

/// Stages 1-4 of case 1 in the paper's order: each converges, each result satisfies that
/// stage's groups at the samples and on the independent 1 kHz grid, and the grasp pose holds
/// once it has been added.
#[test]
fn stages_run_in_order_and_each_satisfies_its_groups() {
    // The paper's stages: with the depart posture (the default) case 1's first sequence
    // fails at stage 2 (measured, crate README "The depart posture").
    // Stage 4 starts with SLSQP from stage 3's point (`solver.slsqp_first_stages`, the flat
    // default), the others with the scenario's backend.
    let mut s = case(1);
    s.refinement.depart_posture = false;
    s.solver.slsqp_first_stages = Some(vec![4]);
    s.solver.backend = Some(SolverBackend::Ipopt);
    let p = problem(s).unwrap();
    let outcome = p.solve_sequential_until(Stage::Uncertainty).unwrap();
    let order: Vec<usize> = outcome.stages.iter().map(|s| s.stage).collect();
    assert_eq!(order, vec![1, 2, 3, 4]);
    let first: Vec<&str> = outcome
        .stages
        .iter()
        .map(|s| s.attempts[0].backend.as_str())
        .collect();
    assert_eq!(first, vec!["ipopt", "ipopt", "ipopt", "slsqp"]);
    let tolerance = p.scenario.solver.constraint_tolerance;
    for (record, stage) in outcome.stages.iter().zip(Stage::SEQUENCE) {
        assert!(
            record.converged,
            "stage {} did not converge: {:?}",
            record.stage, record.attempts
        );
        let names: Vec<String> = p
            .groups
            .stage(stage)
            .iter()
            .map(|g| g.name().to_string())
            .collect();
        assert_eq!(record.groups, names);
        for (group, v) in &record.group_violations {
            assert!(
                *v <= tolerance,
                "stage {} group {group}: violation {v:e}",
                record.stage
            );
        }
        let trajectory = record.trajectory.as_ref().unwrap();
        let report = check_trajectory(&p.groups.stage(stage), trajectory, 1000.0);
        assert!(
            report.passed,
            "stage {}: dense check failed: {:?}",
            record.stage,
            report
                .groups
                .iter()
                .filter(|g| !g.passed)
                .collect::<Vec<_>>()
        );
        if stage.number() >= 2 {
            let (dp, dr) = p.groups.grasp_pose.pose_error(trajectory);
            assert!(
                dp < 1e-4 && dr < 1e-4,
                "stage {}: pose error {dp} m {dr} rad",
                record.stage
            );
        }
        if stage == Stage::Uncertainty {
            let m = p.metrics(trajectory);
            assert!(
                m.rho >= p.scenario.uncertainty.gamma - tolerance,
                "rho {}",
                m.rho
            );
            // Within the gripper range up to the timing rows' feasibility tolerance.
            assert!(
                m.sc_mps >= 0.02 * (1.0 - 1e-4) && m.sc_mps <= 0.15 * (1.0 + 1e-4),
                "S_c {}",
                m.sc_mps
            );
        }
    }
}

/// The full five-stage plan of case 1 passing the independent check, re-checked here group by
/// group on the 1 kHz grid, with the grasp happening at the part and rho above gamma.
#[test]
fn case1_plan_passes_the_independent_check() {
    // Without the depart posture: with it (the default) both posture sequences fail on case 1
    // and the planner solves exactly this problem next, so the plan is the same.
    let mut s = case(1);
    s.refinement.depart_posture = false;
    let p = problem(s).unwrap();
    let outcome = p.solve_sequential().unwrap();
    assert_eq!(outcome.stages.len(), 5);
    assert!(outcome.stages.iter().all(|s| s.converged));
    assert!(
        outcome.succeeded,
        "{:?}",
        outcome.check.map(|c| c.failed_groups().join(","))
    );
    // With the default dense method stage 5 tries the grasp window first, and it plans case 1
    // (no failed window attempt kept, no all-intervals stage run).
    assert_eq!(p.scenario.refinement.stage5_arm_collisions, None);
    assert_eq!(
        p.scenario.stage5_arm_collisions(),
        ArmCollisionScope::GraspWindowFirst
    );
    assert_eq!(
        outcome.stage5_arm_collisions,
        ArmCollisionScope::GraspWindow
    );
    assert!(outcome.grasp_window.is_none());
    assert!(outcome.all_intervals_stage.is_none());
    // The emitted trajectory is the spliced one (STOMP on the free segments): it is what
    // passes the check, and it keeps the polynomial's states at 0, T1, T2 and T and on the
    // whole grasp segment.
    let polynomial = outcome.trajectory.as_ref().unwrap();
    let trajectory = outcome.final_trajectory.as_ref().unwrap();
    let t = polynomial.timing;
    for k in 0..=50 {
        let at = t.t1_s + (t.t2_s - t.t1_s) * k as f64 / 50.0;
        assert_eq!(JointTrajectory::state(trajectory, at), polynomial.state(at));
    }
    assert_eq!(
        JointTrajectory::state(trajectory, 0.0),
        polynomial.state(0.0)
    );
    // At T the base is the polynomial's; so is the arm, or STOMP ended the depart in the
    // start's arm posture at rest (when the polynomial's arm collides at T, or its other
    // attempts failed).
    let (end, polynomial_end) = (
        JointTrajectory::state(trajectory, t.duration_s),
        polynomial.state(t.duration_s),
    );
    assert_eq!(end.0[..3], polynomial_end.0[..3]);
    assert_eq!(end.1[..3], polynomial_end.1[..3]);
    if end != polynomial_end {
        assert_eq!(end.0[3..], p.start[3..], "{:?}", outcome.stomp);
        assert!(end.1[3..].iter().all(|v| *v == 0.0), "{:?}", end.1);
    }
    let report = check_trajectory(&p.groups.all(), trajectory, 1000.0);
    for g in &report.groups {
        assert!(
            g.max_violation <= g.tolerance,
            "{}: {} > {}",
            g.group,
            g.max_violation,
            g.tolerance
        );
    }
    let m = outcome.metrics.unwrap();
    assert!(m.pose_error_mm < 1.0, "pose error {} mm", m.pose_error_mm);
    assert!(
        m.rho >= p.scenario.uncertainty.gamma - 1e-6,
        "rho {}",
        m.rho
    );
    assert!(m.duration_s > m.t2_s && m.t2_s > m.t1_s && m.t1_s > 0.0);
    // The default lead-in: max(0.5 s, 40 mm / S_g), the straight approach up to T2 at least
    // 40 mm plus the grasp segment.
    assert!((m.lead_in_s - (0.04 / m.sg_mps).max(0.5)).abs() < 1e-12);
    let segment_m = m.sg_mps * (m.t2_s - m.t1_s);
    assert!((m.straight_approach_m - (m.sg_mps * m.lead_in_s + segment_m)).abs() < 1e-12);
    assert!(m.straight_approach_m >= 0.04 + segment_m - 1e-12);
}

/// The depart posture (default on): stage 1 of case 4 ends with the shoulder lift, elbow and
/// wrist 1 within the band of the start's posture at T, which the independent check measures
/// on the trajectory's final state; and the sequence names it.
#[test]
fn depart_posture_holds_the_arm_at_t_from_stage_one() {
    let mut s = case(4);
    s.refinement.depart_posture = true;
    let band = s.refinement.depart_posture_band_rad;
    let joints = s.refinement.depart_posture_joints.clone();
    let start = s.start.arm_rad;
    let p = problem(s).unwrap();
    let posture = p
        .groups
        .depart_posture
        .clone()
        .expect("the posture group is built");
    assert!(p
        .groups
        .stage(Stage::BasePath)
        .iter()
        .any(|g| Arc::ptr_eq(g, &posture)));
    let outcome = p.solve_sequential_until(Stage::BasePath).unwrap();
    assert_eq!(outcome.method, "sequential_depart_posture");
    assert!(
        outcome.stages[0].converged,
        "{:?}",
        outcome.stages[0].attempts
    );
    let trajectory = outcome.trajectory.as_ref().unwrap();
    let (q, _) = trajectory.state(trajectory.timing.duration_s);
    for j in joints {
        let off = (q[2 + j] - start[j - 1]).abs();
        assert!(off <= band + 1e-5, "joint {j}: {off} rad from the posture");
    }
    assert!(posture.dense_violation(trajectory, 1000.0) <= posture.check_tolerance());
}

/// A start with the upper arm below the shoulder's horizontal plane is outside the planning
/// range of the shoulder lift and is refused naming the field, before any solve.
#[test]
fn a_start_outside_the_planning_ranges_is_refused() {
    let mut s = case(1);
    s.start.arm_rad[1] = 0.5;
    match problem(s) {
        Err(PlanError::InvalidField {
            field,
            value,
            allowed,
        }) => {
            assert_eq!(field, "start.arm_rad[1]");
            assert_eq!(value, "0.5");
            assert!(allowed.contains("shoulder lift"), "{allowed}");
        }
        Err(e) => panic!("expected an invalid-field error, got {e:?}"),
        Ok(_) => panic!("expected an invalid-field error, got a problem"),
    }
}

#[test]
fn parametrisation_fields_are_validated_and_named() {
    let text = case(1).to_toml_string();
    let flat = |extra: &str| {
        format!("{text}\n[parametrisation]\nkind = \"flat\"\n{extra}").replace(
            "[parametrisation]\nkind = \"paper\"\ncontrol_points = 14\n",
            "",
        )
    };
    let ok = Scenario::from_toml_str(&flat("control_points = 12")).expect("valid flat scenario");
    assert!(matches!(
        ok.parametrisation(),
        plan::parametrisation::Parametrisation::Flat(f) if f.control_points == 12
            && f.start_yaw_rad == ok.start.base_yaw_rad
    ));
    for bad in [3, 7, 41] {
        match Scenario::from_toml_str(&flat(&format!("control_points = {bad}"))) {
            Err(PlanError::InvalidField {
                field,
                value,
                allowed,
            }) => {
                assert_eq!(field, "parametrisation.control_points");
                assert_eq!(value, bad.to_string());
                assert!(allowed.contains("8..=40"), "{allowed}");
            }
            other => {
                panic!("control_points = {bad}: expected an invalid-field error, got {other:?}")
            }
        }
    }
    let at_rest = flat("").replace("at_rest = false", "at_rest = true");
    assert!(
        matches!(Scenario::from_toml_str(&at_rest), Err(PlanError::InvalidField { field, .. }) if field == "goal.at_rest")
    );
    let unknown = flat("").replace("kind = \"flat\"", "kind = \"spline\"");
    assert!(
        matches!(Scenario::from_toml_str(&unknown), Err(PlanError::Parse { message }) if message.contains("spline"))
    );
}

/// Raised polynomial degrees are named when out of their range (below the shipped degree of a
/// DOF, above the maximum, or given with the flat parametrisation).
#[test]
fn paper_degrees_are_validated_and_named() {
    use plan::parametrisation::{Parametrisation, DEGREES, MAX_DEGREE};
    let mut s = case(4);
    s.parametrisation.degrees = Some([7, 7, 7, 7, 7, 7, 5, 5, 5]);
    s.validate().expect("raised degrees are valid");
    assert!(
        matches!(s.parametrisation(), Parametrisation::Paper(p) if p.degrees[0] == 7 && p.degrees[8] == 5)
    );
    let named = |s: &Scenario| match s.validate() {
        Err(PlanError::InvalidField { field, value, .. }) => (field, value),
        other => panic!("expected an invalid-field error, got {other:?}"),
    };
    let mut low = s.clone();
    low.parametrisation.degrees = Some([7, 7, 7, 7, 7, 7, 5, DEGREES[7] - 1, 5]);
    assert_eq!(
        named(&low),
        ("parametrisation.degrees[7]".to_string(), "2".to_string())
    );
    let mut high = s.clone();
    high.parametrisation.degrees = Some([MAX_DEGREE + 1, 7, 7, 7, 7, 7, 5, 5, 5]);
    assert_eq!(named(&high).0, "parametrisation.degrees[0]");
    let mut flat = s.clone();
    flat.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    assert_eq!(named(&flat).0, "parametrisation.degrees");
    // The fallback layouts: each checked as `degrees` is, named by its place in the list.
    let mut fallback = s.clone();
    fallback.parametrisation.fallback_degrees = vec![
        [8, 8, 8, 8, 8, 8, 5, 5, 5],
        [8, 8, 8, MAX_DEGREE + 1, 8, 8, 5, 5, 5],
    ];
    assert_eq!(
        named(&fallback),
        (
            "parametrisation.fallback_degrees[1][3]".to_string(),
            (MAX_DEGREE + 1).to_string()
        )
    );
    fallback.parametrisation.fallback_degrees.pop();
    fallback.validate().expect("one valid fallback layout");
    let mut flat = fallback.clone();
    flat.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    flat.parametrisation.degrees = None;
    assert_eq!(named(&flat).0, "parametrisation.fallback_degrees[0]");
    // Read from a file as a list of layouts; absent, none.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/scenarios/case4.toml"
    ))
    .unwrap();
    let base = Scenario::from_toml_str(&text).unwrap();
    assert!(base.parametrisation.fallback_degrees.is_empty());
    let with = Scenario::from_toml_str(&format!(
        "{text}\n[parametrisation]\nkind = \"paper\"\nfallback_degrees = [[8, 8, 8, 8, 8, 8, 5, 5, 5]]\n"
    ))
    .unwrap();
    assert_eq!(
        with.parametrisation.fallback_degrees,
        vec![[8, 8, 8, 8, 8, 8, 5, 5, 5]]
    );
    assert_eq!(
        with.parametrisation.degree_choice,
        plan::scenario::DegreeChoice::FirstPlan,
        "the first layout that plans, unless the file says otherwise"
    );
    let shortest = Scenario::from_toml_str(&format!(
        "{text}\n[parametrisation]\nkind = \"paper\"\ndegree_choice = \"shortest\"\n"
    ))
    .unwrap();
    assert_eq!(
        shortest.parametrisation.degree_choice,
        plan::scenario::DegreeChoice::Shortest
    );
    let unknown = format!("{text}\n[parametrisation]\ndegree_choice = \"fastest\"\n");
    assert!(
        matches!(Scenario::from_toml_str(&unknown), Err(PlanError::Parse { message }) if message.contains("fastest"))
    );
}

/// With raised degrees the planner starts from the seed of the shipped degrees (the same
/// trajectory, zero top coefficients), samples its path rows (d / 5)^2 times as densely, and
/// stage 1 converges from there. (Its 1 kHz check is not asserted: at degree 7 stage 1 of
/// case 4 still leaves 0.037 m/s of slip between its 20 samples per interval against the
/// check's 0.01, which the later stages remove on this case; crate README, "Higher degrees".)
#[test]
fn raised_degree_stage_one_starts_from_the_shipped_seed() {
    use plan::parametrisation::PolynomialTrajectory;
    let shipped = problem(case(4)).unwrap();
    let mut s = case(4);
    s.parametrisation.degrees = Some([7, 7, 7, 7, 7, 7, 5, 5, 5]);
    let raised = problem(s).unwrap();
    let a = PolynomialTrajectory::from_decision(shipped.layout(), &shipped.initial_seed().unwrap());
    let b = PolynomialTrajectory::from_decision(raised.layout(), &raised.initial_seed().unwrap());
    assert_eq!(a.timing, b.timing);
    for k in 0..=100 {
        let t = a.timing.duration_s * k as f64 / 100.0;
        assert_eq!(a.state(t), b.state(t), "t = {t}");
    }
    assert_eq!(shipped.layout().samples_per_interval(10), 10);
    assert_eq!(raised.layout().samples_per_interval(10), 20);
    let outcome = raised.solve_sequential_until(Stage::BasePath).unwrap();
    let record = &outcome.stages[0];
    assert!(record.converged, "{:?}", record.attempts);
}

/// Stage 1 of case 1 with the flat parametrisation (the stage that shapes the base path, T
/// near the speed limit): it converges, and the base's lateral velocity on the 1 kHz grid of
/// its trajectory is at rounding level while the base moves at up to its speed limit.
#[test]
fn flat_stages_keep_the_base_non_holonomic_on_a_dense_grid() {
    let mut s = case(1);
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    let p = problem(s).unwrap();
    let outcome = p.solve_sequential_until(Stage::BasePath).unwrap();
    assert_eq!(outcome.stages.len(), 1);
    for record in &outcome.stages {
        assert!(
            record.converged,
            "stage {}: {:?}",
            record.stage, record.attempts
        );
        let trajectory = record.trajectory.as_ref().unwrap();
        let big_t = trajectory.duration_s();
        let steps = (big_t * 1000.0).ceil() as usize;
        let (mut worst, mut fastest) = (0.0f64, 0.0f64);
        for k in 0..=steps {
            let t = big_t * k as f64 / steps as f64;
            let (q, qd) = trajectory.state(t);
            let (sn, cs) = q[2].sin_cos();
            worst = worst.max((qd[0] * sn - qd[1] * cs).abs());
            fastest = fastest.max(qd[0].hypot(qd[1]));
        }
        assert!(fastest > 1.0, "the base drives ({fastest} m/s)");
        assert!(
            worst <= 1e-9,
            "stage {}: lateral velocity {worst:e} m/s",
            record.stage
        );
        let report = check_trajectory(&p.groups.stage(Stage::BasePath), trajectory, 1000.0);
        let nonholonomic = report.groups.iter().find(|g| g.group == "nonholonomic");
        assert!(
            nonholonomic.is_some_and(|g| g.max_violation == 0.0),
            "{report:?}"
        );
    }
}

/// `discretisation.grasp_samples` sets the samples of the grasp twist, lead-in and hold rows
/// (six rows each, plus the window's row for the lead-in and hold); absent, the paper's
/// parametrisation gives them `samples_per_interval` and the flat one two per control point up
/// to 20, while its other intervals keep two per control point.
#[test]
fn grasp_samples_set_the_grasp_windows_rows() {
    let mut s = case(1);
    let paper = problem(s.clone()).unwrap();
    assert_eq!(
        paper.groups.grasp_velocity.num_rows(),
        6 * s.discretisation.samples_per_interval
    );
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    let rows = |s: &Scenario| {
        let p = problem(s.clone()).unwrap();
        let g = &p.groups;
        [
            g.grasp_velocity.num_rows(),
            g.lead_in.as_ref().unwrap().num_rows(),
            g.hold.as_ref().unwrap().num_rows(),
            g.joint_rates.num_rows(),
        ]
    };
    assert_eq!(s.parametrisation.control_points, 14);
    let every = rows(&s);
    let m = plan::parametrisation::FLAT_GRASP_SAMPLES;
    assert_eq!(every[..3], [6 * m, 6 * m + 1, 6 * m + 1]);
    s.parametrisation.control_points = 8;
    assert_eq!(rows(&s)[..3], [6 * 16, 6 * 16 + 1, 6 * 16 + 1]);
    s.parametrisation.control_points = 14;
    s.discretisation.grasp_samples = Some(12);
    let fewer = rows(&s);
    assert_eq!(fewer[..3], [6 * 12, 6 * 12 + 1, 6 * 12 + 1]);
    assert_eq!(fewer[3], every[3], "the other intervals keep their samples");
}

/// The flat base's speed is held on its velocity control points in stage 5 and in the check
/// (every instant), at the samples in stages 1-4; the paper's polynomials keep the samples
/// throughout.
#[test]
fn flat_stage_five_bounds_the_base_speed_on_its_control_points() {
    let paper = problem(case(1)).unwrap();
    assert!(paper.groups.base_speed_hull.is_none());
    let mut s = case(1);
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    let p = problem(s).unwrap();
    let hull = p.groups.base_speed_hull.clone().expect("a flat hull group");
    let holds = |stage: Stage, group: &std::sync::Arc<dyn plan::groups::ConstraintGroup>| {
        p.groups
            .stage(stage)
            .iter()
            .any(|g| std::sync::Arc::ptr_eq(g, group))
    };
    for stage in [Stage::BasePath, Stage::GraspPose, Stage::Uncertainty] {
        assert!(holds(stage, &p.groups.base_speed) && !holds(stage, &hull));
    }
    assert!(holds(Stage::Collision, &hull) && !holds(Stage::Collision, &p.groups.base_speed));
    let speed_groups = p
        .groups
        .all()
        .iter()
        .filter(|g| g.name() == "base_speed")
        .count();
    assert_eq!(speed_groups, 1);
}

/// Stage 1 of flat case 1 with acceleration limits, with and without the depart posture: it
/// converges, the 1 kHz check (which differentiates the trajectory's velocities itself) finds
/// the accelerations within their limits, and the limits cost time: T is longer than stage 1's
/// without them.
#[test]
fn flat_stage_one_meets_acceleration_limits() {
    for depart_posture in [false, true] {
        let mut s = case(1);
        s.refinement.depart_posture = depart_posture;
        s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
        let free = problem(s.clone()).unwrap();
        s.limits.base_acceleration_mps2 = Some(0.5);
        s.limits.yaw_acceleration_radps2 = Some(1.0);
        s.limits.joint_acceleration_radps2 = Some(2.0);
        let limited = problem(s).unwrap();
        let duration = |p: &PlanningProblem| {
            let outcome = p.solve_sequential_until(Stage::BasePath).unwrap();
            let record = &outcome.stages[0];
            assert!(
                record.converged,
                "posture {depart_posture}: {:?}",
                record.attempts
            );
            let trajectory = record.trajectory.clone().unwrap();
            let report = check_trajectory(&p.groups.stage(Stage::BasePath), &trajectory, 1000.0);
            (trajectory.duration_s(), report)
        };
        let (t_free, _) = duration(&free);
        let (t_limited, report) = duration(&limited);
        let acc = report
            .groups
            .iter()
            .find(|g| g.group == "acceleration_limits")
            .expect("the limits are a stage-1 group");
        assert!(acc.passed, "posture {depart_posture}: {report:?}");
        assert!(
            t_limited > t_free,
            "posture {depart_posture}: T {t_limited} with the limits, {t_free} without"
        );
    }
}

/// The collision runs stage 5 records at its seed: a base driven straight through the table
/// gives one table run, on the interval and around the instant where the base crosses it, with
/// a penetration deeper than the base's half width; the same drive 3 m to the side gives none.
#[test]
fn collision_runs_find_a_drive_through_the_table_where_it_happens() {
    use plan::collision_runs::collision_runs;
    use plan::parametrisation::{DecisionLayout, Interval, PolynomialTrajectory};
    let s = case(1);
    let kinematics = Kinematics::for_scenario(&s.robot).unwrap();
    let table = s.obstacles[0].clone();
    let layout = DecisionLayout::default();
    let drive = |offset_y_m: f64| {
        let mut x = vec![0.0; layout.len()];
        // x(tau) = 6 tau m, y = the table's centre line (+ offset), heading 0, arm at the start.
        x[layout.coefficients(0).start + 1] = 6.0;
        x[layout.coefficients(1).start] = table.center_m[1] + offset_y_m;
        for (j, q) in s.start.arm_rad.iter().enumerate() {
            x[layout.coefficients(3 + j).start] = *q;
        }
        x[layout.duration()] = 10.0;
        x[layout.t1()] = 3.0;
        x[layout.t2()] = 4.0;
        x[layout.sg()] = 0.1;
        PolynomialTrajectory::from_decision(&layout, &x)
    };
    let runs = collision_runs(&kinematics, &s.obstacles, 0.01, &drive(0.0), 1000.0);
    let through: Vec<_> = runs.iter().filter(|r| r.kind == table.name).collect();
    assert_eq!(through.len(), 1, "{runs:?}");
    let run = through[0];
    assert_eq!(run.interval, Interval::Depart);
    // The base centre crosses the table centre at x = 3.27 m, i.e. t = 5.45 s: the run is
    // centred there (the base is symmetric front to back) and holds its worst instant.
    assert!(
        (0.5 * (run.start_s + run.end_s) - 5.45).abs() < 0.1,
        "{run:?}"
    );
    assert!(
        run.start_s <= run.worst_s && run.worst_s <= run.end_s,
        "{run:?}"
    );
    assert!(run.worst_distance_m < -0.2, "{run:?}");
    assert!((run.shortfall_m - (0.01 - run.worst_distance_m)).abs() < 1e-12);
    assert!(run.pair.ends_with(&table.name), "{}", run.pair);
    let beside = collision_runs(&kinematics, &s.obstacles, 0.01, &drive(3.0), 1000.0);
    assert!(beside.iter().all(|r| r.kind != table.name), "{beside:?}");
}

/// Flat stages 1-4 carry the base's clearance to the obstacles by default, the paper's stages
/// and every stage 5 (whose collision rows hold all spheres) do not, and the scenario can turn
/// it on or off; flat stage 1 of case 4 with the rows keeps the base out of the table on the
/// 1 kHz grid, measured independently of the rows by the collision runs.
#[test]
fn flat_stages_keep_the_base_clear_of_the_table_from_stage_one() {
    use plan::collision_runs::collision_runs;
    let has_rows = |p: &PlanningProblem, stage: Stage| {
        p.groups
            .stage(stage)
            .iter()
            .any(|g| g.name() == "base_clearance")
    };
    let mut s = case(4);
    let paper = problem(s.clone()).unwrap();
    s.refinement.base_clearance_early = Some(true);
    let paper_on = problem(s.clone()).unwrap();
    s.refinement.base_clearance_early = None;
    s.parametrisation.kind = plan::scenario::ParametrisationKind::Flat;
    let flat = problem(s.clone()).unwrap();
    s.refinement.base_clearance_early = Some(false);
    let flat_off = problem(s.clone()).unwrap();
    for stage in Stage::SEQUENCE {
        let early = stage != Stage::Collision;
        assert!(!has_rows(&paper, stage), "{stage:?}");
        assert_eq!(has_rows(&paper_on, stage), early, "{stage:?}");
        assert_eq!(has_rows(&flat, stage), early, "{stage:?}");
        assert!(!has_rows(&flat_off, stage), "{stage:?}");
    }
    let outcome = flat.solve_sequential_until(Stage::BasePath).unwrap();
    let record = &outcome.stages[0];
    assert!(record.converged, "{:?}", record.attempts);
    let trajectory = record.trajectory.clone().unwrap();
    let kinematics = Kinematics::for_scenario(&s.robot).unwrap();
    let margin = s.limits.collision_margin_m;
    let base_runs: Vec<_> = collision_runs(&kinematics, &s.obstacles, margin, &trajectory, 1000.0)
        .into_iter()
        .filter(|r| r.kind != "self" && r.pair.starts_with("base_link"))
        .collect();
    assert!(base_runs.is_empty(), "{base_runs:?}");
}

/// A stage 1 that cannot be met in practice: paper case 2 with T at most 5 s, just above the
/// route's lower bound (4.6-4.8 s). Ipopt drives T to that bound and stays far from
/// feasible from every seed. With the rule each Ipopt solve stops well before its iteration
/// limit; the fallback then starts SLSQP from the stage's seed as it does after the limit, so
/// every SLSQP attempt and the stage's end point are the same to the last bit.
#[test]
fn the_infeasible_stall_rule_cuts_hopeless_ipopt_solves_and_changes_nothing_else() {
    let stage_one = |iterations: usize| {
        let mut s = case(2);
        s.limits.max_duration_s = 5.0;
        s.solver.infeasible_stall_iterations = iterations;
        // The rule under test is Ipopt's (the dense method's own use of it: nlp tests).
        s.solver.backend = Some(SolverBackend::Ipopt);
        let outcome = problem(s)
            .unwrap()
            .solve_sequential_until(Stage::BasePath)
            .unwrap();
        // No plan, and the outcome still carries the independent check that says why.
        assert!(!outcome.succeeded);
        assert!(outcome.check.as_ref().is_some_and(|c| !c.passed));
        outcome.stages[0].clone()
    };
    let with_rule = stage_one(150);
    let without = stage_one(0);
    assert!(!with_rule.converged && !without.converged);
    let limit = case(2).solver.max_iterations;
    assert_eq!(with_rule.attempts.len(), without.attempts.len());
    let mut cut = 0;
    for (a, b) in with_rule.attempts.iter().zip(&without.attempts) {
        assert_eq!(a.backend, b.backend);
        if a.backend == "ipopt" {
            assert_eq!(b.status, SolveStatus::IterationLimit);
            assert_eq!(b.iterations, limit);
            assert!(b.max_violation > 1e-3, "{}", b.max_violation);
            assert_eq!(a.status, SolveStatus::NoFeasibleProgress);
            assert!(
                a.iterations >= 150 && a.iterations < limit,
                "{}",
                a.iterations
            );
            cut += 1;
        } else {
            assert_eq!((&a.status, a.iterations), (&b.status, b.iterations));
            assert_eq!(a.duration_s, b.duration_s);
            assert_eq!(a.max_violation, b.max_violation);
        }
    }
    assert!(cut >= 1);
    let (a, b) = (
        with_rule.trajectory.as_ref().unwrap(),
        without.trajectory.as_ref().unwrap(),
    );
    assert_eq!(a.coefficients, b.coefficients);
}
