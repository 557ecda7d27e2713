//! `movegrasp reproduce --quick` on case 1 into a temporary directory: every table has all its
//! rows, every plan passed the independent check, every figure is a PNG, every verified
//! success rate is consistent with its rho, and a second invocation reuses every run.

use std::path::Path;
use std::process::Command;

fn reproduce(out: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_movegrasp"))
        .args(["reproduce", "--quick", "--cases", "1", "--out"])
        .arg(out)
        .status()
        .expect("the binary runs");
    assert!(status.success(), "reproduce --quick failed");
}

fn csv_rows(path: &Path) -> Vec<csv::StringRecord> {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    r.records().map(|x| x.unwrap()).collect()
}

#[test]
fn quick_reproduction_has_every_table_row_figure_and_consistent_verification() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    reproduce(out);

    for (table, rows) in [("table1", 6), ("table2", 6), ("table3", 6), ("table4", 3)] {
        let rows_read = csv_rows(&out.join(format!("{table}.csv")));
        assert_eq!(rows_read.len(), rows, "{table}");
        for (i, r) in rows_read.iter().enumerate() {
            assert_eq!(
                &r[0],
                (if table == "table4" {
                    [1, 4, 6][i]
                } else {
                    i + 1
                })
                .to_string()
            );
            assert_eq!(
                &r[1], "paper",
                "{table} row {i}: the parametrisation column"
            );
            // The paper's value stands beside ours in every pair of columns.
            for k in (3..r.len()).step_by(2) {
                assert!(
                    r[k].parse::<f64>().is_ok(),
                    "{table} row {i} paper column {k}"
                );
            }
        }
        // Case 1 ran: its cells are numbers or "failed", the other cases "not run".
        let first = &rows_read[0];
        assert!((2..first.len())
            .step_by(2)
            .all(|k| first[k].parse::<f64>().is_ok() || &first[k] == "failed"));
        if table != "table4" {
            assert_eq!(&rows_read[1][2], "not run");
        }
    }

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let runs = summary["runs"].as_array().unwrap();
    // Case 1: medium sequential and no sequencing, low and high sigma, two joint-rate limits.
    assert_eq!(runs.len(), 6);
    assert_eq!(csv_rows(&out.join("verification.csv")).len(), runs.len());
    // Planning under wall-clock stage limits may fail on a loaded machine (a failed row, with
    // its reason); at least one plan must come through for the verification checks to mean
    // anything.
    assert!(
        runs.iter().any(|r| r["planned"] == true),
        "no run of case 1 planned: {runs:?}"
    );
    for r in runs {
        if r["planned"] == true {
            assert_eq!(r["check_passed"], true, "{r}");
            let v = &r["verification"];
            let (rho, low, high, rate) = (
                v["rho"].as_f64().unwrap(),
                v["ci_low"].as_f64().unwrap(),
                v["ci_high"].as_f64().unwrap(),
                v["success_rate"].as_f64().unwrap(),
            );
            assert!(low <= rate && rate <= high, "{v}");
            assert!(rho <= high, "rho above the interval's upper end: {v}");
            assert!(v["rollouts"].as_u64().unwrap() >= 200);
        } else {
            assert!(!r["reason"].as_str().unwrap().is_empty(), "{r}");
        }
    }

    let figures = summary["figures"].as_array().unwrap();
    for name in ["surface_P1_medium.png", "fig3_low.png", "fig3_high.png"] {
        assert!(
            figures.iter().any(|f| f == name),
            "{name} missing from {figures:?}"
        );
    }
    let planned = |id: &str| runs.iter().any(|r| r["id"] == id && r["planned"] == true);
    if planned("case1-medium-seq") {
        assert!(figures.iter().any(|f| f == "case1_topdown.png"));
    }
    if planned("case1-medium-seq-rate9.42") || planned("case1-medium-seq-rate1.57") {
        assert!(figures.iter().any(|f| f == "fig5.png"));
    }
    for f in figures {
        let bytes = std::fs::read(out.join(f.as_str().unwrap())).unwrap();
        assert!(
            bytes.len() > 1000 && bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
            "{f}"
        );
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for needle in [
        "Table I:",
        "Table II:",
        "Table III:",
        "Table IV:",
        "Verification in physics",
    ] {
        assert!(report.contains(needle), "{needle}");
    }

    // Resumed: the second invocation reuses every run's result file unchanged.
    let read_runs = || -> Vec<(std::path::PathBuf, Vec<u8>)> {
        let mut v: Vec<_> = std::fs::read_dir(out.join("runs"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .map(|p| (p.clone(), std::fs::read(&p).unwrap()))
            .collect();
        v.sort();
        v
    };
    let before = read_runs();
    reproduce(out);
    assert_eq!(before, read_runs());
}
