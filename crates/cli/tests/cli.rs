//! The binary as a user runs it: outputs, and clear errors with a non-zero exit.

use std::process::{Command, Output};

fn movegrasp(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_movegrasp"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout_json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

#[test]
fn robot_info_lists_nine_joints() {
    let v = stdout_json(&movegrasp(&["robot", "info", "--json"]));
    assert_eq!(v["dof"], 9);
    assert_eq!(v["joints"][3]["name"], "shoulder_pan_joint");
    assert_eq!(v["joints"][3]["velocity_limit"], std::f64::consts::PI);
}

#[test]
fn robot_fk_prints_pose_and_jacobian() {
    let v = stdout_json(&movegrasp(&[
        "robot",
        "fk",
        "--q",
        "1,-2,0,0,0,0,0,0,0",
        "--json",
    ]));
    let p: Vec<f64> = serde_json::from_value(v["position_m"].clone()).unwrap();
    // Mount (0.25, 0, 0.45) + DH flange at zero (-0.81725, -0.19145, -0.005491) + 0.15 m tool
    // along -y, shifted by the base position (1, -2).
    let expected = [
        1.0 + 0.25 - 0.81725,
        -2.0 - 0.19145 - 0.150,
        0.45 - 0.005491,
    ];
    for (a, b) in p.iter().zip(expected) {
        assert!((a - b).abs() < 1e-9, "{p:?}");
    }
    let jac: Vec<Vec<f64>> = serde_json::from_value(v["jacobian"].clone()).unwrap();
    assert_eq!((jac.len(), jac[0].len()), (6, 9));
    // Base x moves the TCP along world x one for one.
    assert_eq!(jac[0][0], 1.0);
    let q: Vec<f64> = serde_json::from_value(v["quaternion_wxyz"].clone()).unwrap();
    assert!((q.iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-12);
}

fn assert_fails_with(args: &[&str], needle: &str) {
    let out = movegrasp(args);
    assert!(!out.status.success(), "{args:?} should fail");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "stderr for {args:?}: {err}");
}

#[test]
fn bad_q_is_a_clear_error() {
    assert_fails_with(
        &["robot", "fk", "--q", "1,2,3"],
        "needs 9 comma-separated values",
    );
    assert_fails_with(&["robot", "fk", "--q", "0,0,0,0,x,0,0,0,0"], "`x`");
    assert_fails_with(
        &["robot", "fk", "--q", "0,0,0,0,NaN,0,0,0,0"],
        "must be finite",
    );
    assert_fails_with(
        &["robot", "fk", "--q", "0,0,0,0,0,0,0,0,7"],
        "outside the joint limits",
    );
    assert_fails_with(
        &["robot", "info", "--urdf", "/nonexistent.urdf"],
        "/nonexistent.urdf",
    );
}

/// A wrong count and a degree out of range, named by every command that takes `--degrees`.
fn assert_names_bad_degree_layouts(fails_with: &dyn Fn(&[&str], &str)) {
    fails_with(&["--degrees", "7,7,7"], "3 values given, 9 needed");
    fails_with(
        &["--degrees", "7,7,7,7,7,7,5,5,2"],
        "parametrisation.degrees[8]",
    );
}

/// `--degrees` and each `--fallback-degrees` need nine values, each within its DOF's range, and
/// the paper parametrisation (the fallback also the sequential method);
/// every mistake fails before any solve, naming what is wrong.
#[test]
fn plan_names_bad_degrees() {
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/scenarios/case1.toml"
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("traj.json");
    let out = out.to_str().unwrap();
    let fails_with = |extra: &[&str], needle: &str| {
        assert_fails_with(
            &[&["plan", "--scenario", scenario, "--out", out], extra].concat(),
            needle,
        )
    };
    assert_names_bad_degree_layouts(&fails_with);
    fails_with(
        &[
            "--degrees",
            "7,7,7,7,7,7,5,5,5",
            "--parametrisation",
            "flat",
        ],
        "parametrisation.degrees",
    );
    fails_with(&["--fallback-degrees", "8,8"], "2 values given, 9 needed");
    fails_with(&["--fallback-degrees", "8,8,8,8,x,8,5,5,5"], "`x`");
    fails_with(
        &[
            "--fallback-degrees",
            "8,8,8,8,8,8,5,5,5",
            "--fallback-degrees",
            "8,8,8,8,8,8,5,5,2",
        ],
        "parametrisation.fallback_degrees[1][8]",
    );
    fails_with(
        &["--fallback-degrees", "8,8,8,8,8,8,5,5,5", "--no-sequencing"],
        "applies to the sequential method",
    );
    assert!(!std::path::Path::new(out).exists());
    // `tradeoff` plans through the fallback layouts as `plan` does: it checks them as `plan`
    // does, and takes valid ones (here every gamma is above the stand-in's best rho, so the
    // sweep ends before any solve, with its own reason, not a refusal).
    let sweep = dir.path().join("tradeoff");
    let sweep = sweep.to_str().unwrap();
    let tradeoff = |fallback: &str, needle: &str| {
        assert_fails_with(
            &[
                "tradeoff",
                "--scenario",
                scenario,
                "--gammas",
                "0.99",
                "--fallback-degrees",
                fallback,
                "--out",
                sweep,
            ],
            needle,
        )
    };
    tradeoff(
        "8,8,8,8,8,8,5,5,12",
        "parametrisation.fallback_degrees[0][8]",
    );
    tradeoff("8,8,8,8,8,8,5,5,5", "no gamma of the sweep gave a plan");
}

/// `reproduce` checks its degree layouts on every run's scenario before it builds a model.
#[test]
fn reproduce_names_bad_degrees() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rep");
    let fails_with = |extra: &[&str], needle: &str| {
        assert_fails_with(
            &[
                &["reproduce", "--quick", "--out", out.to_str().unwrap()],
                extra,
            ]
            .concat(),
            needle,
        )
    };
    assert_names_bad_degree_layouts(&fails_with);
    fails_with(
        &["--fallback-degrees", "8,8,8,8,8,8,5,5,2"],
        "parametrisation.fallback_degrees[0][8]",
    );
    fails_with(
        &[
            "--parametrisation",
            "flat",
            "--fallback-degrees",
            "8,8,8,8,8,8,5,5,5",
        ],
        "parametrisation.fallback_degrees",
    );
    assert!(
        !out.exists(),
        "nothing is built before the layouts are checked"
    );
}

/// `bench plan --degrees` is checked as `plan --degrees` is, before any case is planned.
#[test]
fn bench_plan_names_bad_degrees() {
    let scenarios = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/scenarios");
    let fails_with = |degrees: &str, needle: &str| {
        assert_fails_with(
            &[
                "bench",
                "plan",
                "--scenarios",
                scenarios,
                "--cases",
                "1",
                "--repeats",
                "1",
                "--degrees",
                degrees,
            ],
            needle,
        );
    };
    fails_with("7,7,7", "--degrees: 3 values given, 9 needed");
    fails_with("7,7,7,7,7,7,5,5,2", "parametrisation.degrees[8]");
}

#[test]
fn plan_refuses_a_model_learned_for_another_part() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("p2.json");
    let model = model.to_str().unwrap();
    // One pair is enough to have a complete model file.
    let out = movegrasp(&[
        "learn", "--part", "P2", "--sg", "0.1", "--sc", "0.15", "--out", model,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/scenarios/case1.toml"
    );
    assert_fails_with(
        &["plan", "--scenario", scenario, "--model", model],
        "was learned for part `P2`, but the scenario's part is `P1`",
    );
    assert_fails_with(
        &[
            "plan",
            "--scenario",
            scenario,
            "--model",
            "/nonexistent/model.json",
        ],
        "/nonexistent/model.json",
    );
}

/// `--surface-cache` keeps the surface fitted from `--model`: the first run writes one file,
/// a rerun reads it (same best rho, file unchanged; a surface lowered in the file lowers it),
/// and a corrupt file is refitted and rewritten to the same bytes. The sweep's gammas are
/// above what one learned pair reaches, so no plan is solved (two pairs: one S_c would leave
/// no closing-speed range to plan in).
#[test]
fn surface_cache_is_written_once_and_reused() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("p1.json");
    let model = model.to_str().unwrap();
    let out = movegrasp(&[
        "learn",
        "--part",
        "P1",
        "--sg",
        "0.1",
        "--sc",
        "0.12:0.15:0.03",
        "--out",
        model,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cache = dir.path().join("surfaces");
    let sweep = dir.path().join("sweep");
    let mut args = tradeoff_args("0.995:0.999:0.004", sweep.to_str().unwrap());
    args.extend(["--model", model, "--surface-cache", cache.to_str().unwrap()]);
    // Non-zero exits (nothing planned), with the report on stdout.
    let best = |run: &Output| {
        let report: serde_json::Value = serde_json::from_slice(&run.stdout).expect("valid JSON");
        report["best_probability"].as_f64().unwrap()
    };
    let first = movegrasp(&args);
    let files: Vec<_> = std::fs::read_dir(&cache)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(files.len(), 1, "{files:?}");
    let fitted = std::fs::read(&files[0]).unwrap();
    let rho = best(&first);
    assert!(rho > 0.5 && rho < 0.995, "best rho {rho}");
    std::fs::remove_dir_all(&sweep).unwrap();
    assert_eq!(best(&movegrasp(&args)), rho);
    assert_eq!(std::fs::read(&files[0]).unwrap(), fitted);
    // The rerun reads the file: a valid surface lowered in it lowers the best rho.
    let mut lowered: serde_json::Value = serde_json::from_slice(&fitted).unwrap();
    for c in lowered["coefficients"].as_array_mut().unwrap() {
        *c = (c.as_f64().unwrap() - 1.0).into();
    }
    std::fs::write(&files[0], serde_json::to_vec(&lowered).unwrap()).unwrap();
    std::fs::remove_dir_all(&sweep).unwrap();
    assert!(best(&movegrasp(&args)) < rho - 0.01);
    std::fs::write(&files[0], b"{ not a surface").unwrap();
    std::fs::remove_dir_all(&sweep).unwrap();
    assert_eq!(best(&movegrasp(&args)), rho);
    assert_eq!(std::fs::read(&files[0]).unwrap(), fitted);
    assert_fails_with(
        &[
            "plan",
            "--scenario",
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../assets/scenarios/case1.toml"
            ),
            "--surface-cache",
            cache.to_str().unwrap(),
        ],
        "--model",
    );
}

#[test]
fn verify_rejects_bad_input_clearly() {
    let dir = tempfile::tempdir().unwrap();
    assert_fails_with(
        &["verify", "--trajectory", "/nonexistent/traj.json"],
        "/nonexistent/traj.json",
    );
    let old = dir.path().join("old.json");
    std::fs::write(&old, r#"{"version": 1}"#).unwrap();
    assert_fails_with(
        &["verify", "--trajectory", old.to_str().unwrap()],
        "version",
    );
    assert_fails_with(
        &[
            "verify",
            "--trajectory",
            old.to_str().unwrap(),
            "--rollouts",
            "0",
        ],
        "--rollouts = 0",
    );
}

/// The README's first command end to end: the P1 model learned with `movegrasp learn`'s
/// defaults, case 1 planned with it (the plan passes the independent check), and the plan
/// verified in physics. Ignored in CI: learning the model takes ~2 min and planning ~1 min in
/// a release build (`cargo test --release -p movegrasp --test cli -- --ignored demo`); the
/// crate README of `plan` records the measured figures.
#[test]
#[ignore = "learns a model and plans case 1: minutes"]
fn demo_plans_case1_and_verifies_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let report = stdout_json(&movegrasp(&[
        "demo",
        "--out",
        out,
        "--rollouts",
        "100",
        "--json",
    ]));
    let plan = &report["plan"];
    assert_eq!(plan["status"], "planned", "{plan}");
    assert_eq!(plan["check_passed"], true);
    let t = plan["T_s"].as_f64().unwrap();
    assert!(t > plan["T2_s"].as_f64().unwrap() && t < 120.0, "T {t}");
    let verification = &report["verification"];
    assert_eq!(verification["rollouts"], 100);
    // The gripper closes on the part in physics in most rollouts (measured 0.94 of 1000).
    assert!(
        verification["success_rate"].as_f64().unwrap() > 0.5,
        "{verification}"
    );
}

fn tradeoff_args<'a>(gammas: &'a str, out: &'a str) -> Vec<&'a str> {
    vec![
        "tradeoff",
        "--scenario",
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/scenarios/case1.toml"
        ),
        "--gammas",
        gammas,
        "--out",
        out,
        "--json",
    ]
}

/// Gammas above the best rho the stand-in reaches are refused before any solve; the sweep still
/// writes its point files, CSV and PNG, exits non-zero because nothing planned, and a rerun reuses
/// the points.
#[test]
fn tradeoff_refuses_unreachable_gammas_and_still_writes_its_curve() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    let args = tradeoff_args("0.98:0.99:0.01", out.to_str().unwrap());
    let run = movegrasp(&args);
    assert!(!run.status.success());
    assert!(String::from_utf8_lossy(&run.stderr).contains("no gamma of the sweep gave a plan"));
    let report: serde_json::Value = serde_json::from_slice(&run.stdout).expect("valid JSON");
    let best = report["best_probability"].as_f64().unwrap();
    assert!(best < 0.98, "stand-in best rho {best}");
    for p in report["points"].as_array().unwrap() {
        assert_eq!(p["status"], "infeasible", "{p}");
        assert!(p["reason"]
            .as_str()
            .unwrap()
            .contains("best success probability"));
    }
    assert!(report["lower_bound_s"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(out.join("tradeoff.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
    let png = std::fs::read(out.join("tradeoff.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(out.join("points/gamma-0.980.json").is_file());
    let again: serde_json::Value =
        serde_json::from_slice(&movegrasp(&args).stdout).expect("valid JSON");
    assert_eq!(again["points"], report["points"]);
    assert_fails_with(
        &tradeoff_args("0.9:1.0:0.05", out.to_str().unwrap()),
        "0 < gamma < 1",
    );
}

/// `tradeoff` on case 1 with the stand-in rho: every gamma below the best rho either plans and
/// meets its gamma or names the stage that failed (measured: 0.900 plans, 0.945 fails at stage
/// 5), the third is refused as infeasible, and a rerun reuses every point instead of planning
/// again. Ignored in CI (two plans, minutes): `cargo test --release -p movegrasp --test cli --
/// --ignored tradeoff_plans`.
#[test]
#[ignore = "plans case 1 twice: minutes"]
fn tradeoff_plans_each_gamma_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    let args = tradeoff_args("0.90:0.99:0.045", out.to_str().unwrap());
    let report = stdout_json(&movegrasp(&args));
    let points = report["points"].as_array().unwrap();
    assert_eq!(points.len(), 3, "{report}");
    let mut planned = 0;
    for p in &points[..2] {
        if p["status"] == "planned" {
            planned += 1;
            let (gamma, rho) = (p["gamma"].as_f64().unwrap(), p["rho"].as_f64().unwrap());
            assert!(rho >= gamma - 1e-6, "rho {rho} below gamma {gamma}");
            let t = p["duration_s"].as_f64().unwrap();
            assert!(t >= report["lower_bound_s"].as_f64().unwrap(), "{p}");
            assert!(out.join(p["trajectory"].as_str().unwrap()).is_file());
        } else {
            assert_eq!(p["status"], "failed", "{p}");
            assert!(p["reason"].as_str().unwrap().contains("stage"), "{p}");
        }
    }
    assert!(planned >= 1, "{report}");
    assert_eq!(points[2]["status"], "infeasible", "{}", points[2]);
    let envelope: Vec<f64> = report["envelope"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["duration_s"].as_f64().unwrap())
        .collect();
    assert!(envelope.windows(2).all(|w| w[0] <= w[1]), "{envelope:?}");
    let again = stdout_json(&movegrasp(&args));
    assert_eq!(again["points"], report["points"]);
}
