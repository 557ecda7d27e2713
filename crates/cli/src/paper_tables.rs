//! The paper's Tables I-IV (Thakar et al., ICRA 2019, Sec. VI) and ours beside them: every
//! table is a header and rows of text cells, written as CSV and as Markdown.

use std::path::Path;

use anyhow::{Context, Result};
use plan::output::{write_atomically, PlanMetrics};

/// One table: a title, a header, rows of cells.
pub struct Table {
    pub name: &'static str,
    pub title: &'static str,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(&self.header)?;
        for r in &self.rows {
            w.write_record(r)?;
        }
        let bytes = w.into_inner().context("writing CSV")?;
        write_atomically(path, &bytes).with_context(|| format!("writing {}", path.display()))
    }

    pub fn markdown(&self) -> String {
        let mut out = format!("**{}**\n\n| {} |\n", self.title, self.header.join(" | "));
        out.push_str(&format!("|{}\n", "---|".repeat(self.header.len())));
        for r in &self.rows {
            out.push_str(&format!("| {} |\n", r.join(" | ")));
        }
        out
    }
}

/// The paper's Table I per case: S_mb, S_g, S_c (m/s), each (sequential, no sequencing).
pub const PAPER_TABLE_I: [[(f64, f64); 3]; 6] = [
    [(0.82, 0.28), (0.26, 0.28), (0.13, 0.15)],
    [(0.71, 0.27), (0.42, 0.48), (0.12, 0.15)],
    [(0.22, 0.19), (0.21, 0.3), (0.15, 0.15)],
    [(0.87, 0.2), (0.27, 0.22), (0.11, 0.15)],
    [(0.94, 0.13), (0.29, 0.21), (0.14, 0.15)],
    [(0.38, 0.07), (0.38, 0.09), (0.14, 0.15)],
];

/// Table II per case: grasp pose error position and orientation, sequential then no
/// sequencing, then the average non-holonomic violation (m), sequential and no sequencing.
pub const PAPER_TABLE_II: [[f64; 6]; 6] = [
    [2.00e-4, 3.10e-5, 2.80e-3, 3.30e-3, 1.70e-3, 9.08e-2],
    [6.30e-4, 2.40e-5, 6.00e-3, 7.40e-4, 2.10e-3, 7.30e-2],
    [4.10e-4, 2.10e-4, 1.70e-3, 1.60e-3, 1.38e-2, 7.10e-2],
    [2.40e-4, 1.01e-4, 8.70e-3, 1.40e-4, 1.43e-3, 7.00e-3],
    [3.00e-4, 8.00e-4, 1.34e-3, 9.80e-3, 6.70e-3, 5.50e-3],
    [2.50e-4, 2.90e-3, 7.65e-3, 1.20e-3, 7.10e-3, 8.60e-3],
];

/// Table III per case: time for grasping T2 - T1 (s), trajectory time T (s), probability of
/// success, each (sequential, no sequencing).
pub const PAPER_TABLE_III: [[(f64, f64); 3]; 6] = [
    [(0.65, 0.57), (17.24, 30.14), (0.9680, 0.9601)],
    [(0.71, 0.57), (26.71, 29.71), (0.9636, 0.9601)],
    [(0.57, 0.57), (29.69, 30.17), (0.9620, 0.9684)],
    [(0.77, 0.57), (13.00, 13.54), (0.9630, 0.9697)],
    [(0.61, 0.56), (17.54, 19.54), (0.9616, 0.9544)],
    [(0.61, 0.57), (24.04, 25.12), (0.9648, 0.9691)],
];

/// Table IV, cases 1, 4, 6: avg S_mb, S_g (m/s), probability of success, each (low, high).
pub const PAPER_TABLE_IV: [(u8, [(f64, f64); 3]); 3] = [
    (1, [(1.32, 0.24), (1.05, 0.26), (0.9897, 0.8620)]),
    (4, [(1.21, 0.45), (0.87, 0.27), (0.9815, 0.8715)]),
    (6, [(1.18, 0.31), (0.76, 0.17), (0.9810, 0.8415)]),
];

/// What a table cell shows for one of our runs: the metrics of a plan, or why there is none.
pub enum Ours<'a> {
    Planned(&'a PlanMetrics),
    Failed,
    NotRun,
}

impl Ours<'_> {
    pub fn cell(&self, f: impl Fn(&PlanMetrics) -> f64, digits: usize) -> String {
        match self {
            Ours::Planned(m) => format!("{:.*}", digits, f(m)),
            Ours::Failed => "failed".into(),
            Ours::NotRun => "not run".into(),
        }
    }

    pub fn cell_sci(&self, f: impl Fn(&PlanMetrics) -> f64) -> String {
        match self {
            Ours::Planned(m) => format!("{:.2e}", f(m)),
            _ => self.cell(f, 0),
        }
    }
}

fn header(cols: &[&str]) -> Vec<String> {
    cols.iter().map(|c| c.to_string()).collect()
}

/// Tables I-III from our (sequential, no-sequencing) runs per case 1-6, each row naming the
/// trajectory parametrisation of our runs.
pub fn tables_i_to_iii(ours: &[(Ours, Ours); 6], parametrisation: &str) -> [Table; 3] {
    let mut t1 = Vec::new();
    let mut t2 = Vec::new();
    let mut t3 = Vec::new();
    for (i, (seq, noseq)) in ours.iter().enumerate() {
        let case = (i + 1).to_string();
        let p1 = PAPER_TABLE_I[i];
        let p2 = PAPER_TABLE_II[i];
        let p3 = PAPER_TABLE_III[i];
        let pair = |o: &Ours, f: fn(&PlanMetrics) -> f64, d: usize, paper: f64| {
            [o.cell(f, d), format!("{paper:.*}", d)]
        };
        let mut row = vec![case.clone(), parametrisation.to_string()];
        for (k, f) in [
            (|m: &PlanMetrics| m.avg_base_speed_mps) as fn(&PlanMetrics) -> f64,
            |m| m.sg_mps,
            |m| m.sc_mps,
        ]
        .into_iter()
        .enumerate()
        {
            row.extend(pair(seq, f, 2, p1[k].0));
            row.extend(pair(noseq, f, 2, p1[k].1));
        }
        t1.push(row);
        let mut row = vec![case.clone(), parametrisation.to_string()];
        for (o, (pos, ori)) in [(seq, (p2[0], p2[1])), (noseq, (p2[2], p2[3]))] {
            row.extend([o.cell_sci(|m| m.pose_error_mm), format!("{pos:.2e}")]);
            row.extend([
                o.cell_sci(|m| m.orientation_error_rad),
                format!("{ori:.2e}"),
            ]);
        }
        for (o, paper) in [(seq, p2[4]), (noseq, p2[5])] {
            row.extend([
                o.cell_sci(|m| m.nonholonomic_violation_m),
                format!("{paper:.2e}"),
            ]);
        }
        t2.push(row);
        let mut row = vec![case, parametrisation.to_string()];
        for (k, (f, d)) in [
            (
                (|m: &PlanMetrics| m.grasp_time_s) as fn(&PlanMetrics) -> f64,
                2,
            ),
            (|m| m.duration_s, 2),
            (|m| m.rho, 4),
        ]
        .into_iter()
        .enumerate()
        {
            row.extend(pair(seq, f, d, p3[k].0));
            row.extend(pair(noseq, f, d, p3[k].1));
        }
        t3.push(row);
    }
    let sides = |names: &[&str]| -> Vec<String> {
        let mut h = vec!["case".to_string(), "parametrisation".to_string()];
        for n in names {
            for method in ["seq", "no-seq"] {
                h.push(format!("{n} {method}"));
                h.push(format!("{n} {method} (paper)"));
            }
        }
        h
    };
    [
        Table {
            name: "table1",
            title: "Table I: average base speed S_mb, gripper speed S_g, closing speed S_c (m/s), medium sigma",
            header: sides(&["S_mb", "S_g", "S_c"]),
            rows: t1,
        },
        Table {
            name: "table2",
            title: "Table II: grasp pose error (position mm; orientation: ours rad, paper as printed) and non-holonomic violation (m), medium sigma",
            header: header(&[
                "case",
                "parametrisation",
                "position seq",
                "position seq (paper)",
                "orientation seq",
                "orientation seq (paper)",
                "position no-seq",
                "position no-seq (paper)",
                "orientation no-seq",
                "orientation no-seq (paper)",
                "non-holonomic seq",
                "non-holonomic seq (paper)",
                "non-holonomic no-seq",
                "non-holonomic no-seq (paper)",
            ]),
            rows: t2,
        },
        Table {
            name: "table3",
            title: "Table III: time for grasping T2 - T1 (s), trajectory time T (s), probability of success rho, medium sigma",
            header: sides(&["T2-T1", "T", "rho"]),
            rows: t3,
        },
    ]
}

/// Table IV from our (low, high) sigma sequential runs of cases 1, 4, 6.
pub fn table_iv(ours: &[(Ours, Ours); 3], parametrisation: &str) -> Table {
    let mut rows = Vec::new();
    for ((case, paper), (low, high)) in PAPER_TABLE_IV.iter().zip(ours) {
        let mut row = vec![case.to_string(), parametrisation.to_string()];
        for (k, (f, d)) in [
            (
                (|m: &PlanMetrics| m.avg_base_speed_mps) as fn(&PlanMetrics) -> f64,
                2,
            ),
            (|m| m.sg_mps, 2),
            (|m| m.rho, 4),
        ]
        .into_iter()
        .enumerate()
        {
            row.extend([low.cell(f, d), format!("{:.*}", d, paper[k].0)]);
            row.extend([high.cell(f, d), format!("{:.*}", d, paper[k].1)]);
        }
        rows.push(row);
    }
    let mut h = vec!["case".to_string(), "parametrisation".to_string()];
    for n in ["S_mb", "S_g", "rho"] {
        for level in ["low", "high"] {
            h.push(format!("{n} {level}"));
            h.push(format!("{n} {level} (paper)"));
        }
    }
    Table {
        name: "table4",
        title: "Table IV: low (2 mm, 5 deg) and high (12 mm, 15 deg) sigma, sequential: average base speed, S_g (m/s), rho",
        header: h,
        rows,
    }
}
