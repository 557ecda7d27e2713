//! The reproduction's pictures besides the top-down view: the paper's Fig. 5 (base and gripper
//! speed over time under two joint-rate limits) and heat maps of rho_sigma(S_g, S_c).

use std::path::Path;

use anyhow::{Context, Result};
use plan::output::TrajectoryFile;
use plan::probability::SuccessProbability;
use plotters::prelude::*;
use robot::{JointVector, RobotModel};

/// Speeds over time of one plan: base |(xdot, ydot)| from the joint velocities and gripper
/// (TCP) speed by central differences of the FK positions of the samples.
pub struct SpeedProfile {
    pub label: String,
    /// (t_s, base_mps, gripper_mps)
    pub samples: Vec<(f64, f64, f64)>,
    pub t1_s: f64,
    pub t2_s: f64,
}

impl SpeedProfile {
    pub fn from_trajectory(label: &str, file: &TrajectoryFile, robot: &RobotModel) -> Self {
        let s = &file.trajectory.samples;
        let tcp: Vec<nalgebra::Vector3<f64>> = s
            .iter()
            .map(|x| {
                robot
                    .tcp_pose(&JointVector::from_column_slice(&x.position))
                    .translation
                    .vector
            })
            .collect();
        let samples = (0..s.len())
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(s.len() - 1));
                let dt = s[b].t_s - s[a].t_s;
                let gripper = if dt > 0.0 {
                    (tcp[b] - tcp[a]).norm() / dt
                } else {
                    0.0
                };
                let v = &s[i].velocity;
                (s[i].t_s, v[0].hypot(v[1]), gripper)
            })
            .collect();
        let (t1_s, t2_s) = file
            .summary
            .metrics
            .as_ref()
            .map_or((f64::NAN, f64::NAN), |m| (m.t1_s, m.t2_s));
        Self {
            label: label.to_string(),
            samples,
            t1_s,
            t2_s,
        }
    }

    pub fn to_csv(&self) -> String {
        let mut out = String::from("t_s,base_speed_mps,gripper_speed_mps\n");
        for (t, b, g) in &self.samples {
            out.push_str(&format!("{t:.3},{b:.6},{g:.6}\n"));
        }
        out
    }
}

/// Fig. 5: one panel per profile, base and gripper speed against time, the grasp segment
/// shaded.
pub fn draw_speed_profiles(path: &Path, profiles: &[SpeedProfile]) -> Result<()> {
    let tmp = path.with_extension("tmp.png");
    {
        let n = profiles.len().max(1) as u32;
        let root = BitMapBackend::new(&tmp, (1100, 330 * n)).into_drawing_area();
        root.fill(&WHITE)?;
        for (area, p) in root.split_evenly((n as usize, 1)).iter().zip(profiles) {
            let t_max = p.samples.last().map_or(1.0, |s| s.0).max(1e-3);
            let v_max = p
                .samples
                .iter()
                .map(|s| s.1.max(s.2))
                .fold(0.0, f64::max)
                .max(0.1)
                * 1.1;
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .caption(&p.label, ("sans-serif", 18))
                .x_label_area_size(35)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..t_max, 0.0..v_max)?;
            chart
                .configure_mesh()
                .x_desc("t (s)")
                .y_desc("speed (m/s)")
                .draw()?;
            if p.t2_s > p.t1_s {
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(p.t1_s, 0.0), (p.t2_s, v_max)],
                    RGBColor(255, 200, 200).filled(),
                )))?;
            }
            chart
                .draw_series(LineSeries::new(
                    p.samples.iter().map(|s| (s.0, s.1)),
                    BLUE.stroke_width(2),
                ))?
                .label("mobile base")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
            chart
                .draw_series(LineSeries::new(
                    p.samples.iter().map(|s| (s.0, s.2)),
                    RED.stroke_width(2),
                ))?
                .label("gripper (TCP)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
        }
        root.present()?;
    }
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))
}

/// Colour of a probability: red at 0 through yellow at 0.5 to green at 1.
fn colour(rho: f64) -> RGBColor {
    let u = rho.clamp(0.0, 1.0);
    let (r, g) = if u < 0.5 {
        (1.0, 2.0 * u)
    } else {
        (2.0 * (1.0 - u), 1.0)
    };
    RGBColor((r * 220.0) as u8, (g * 200.0) as u8, 40)
}

/// Heat map of rho_sigma over (S_g, S_c) in the given box; cells at or above `gamma` are
/// outlined, and `marks` (S_g, S_c) are drawn as crosses (the plans' speeds).
pub fn draw_surface(
    path: &Path,
    title: &str,
    surface: &dyn SuccessProbability,
    sg_range: (f64, f64),
    sc_range: (f64, f64),
    gamma: f64,
    marks: &[(f64, f64)],
) -> Result<()> {
    let (nx, ny) = (56usize, 30usize);
    let dx = (sg_range.1 - sg_range.0) / nx as f64;
    let dy = (sc_range.1 - sc_range.0) / ny as f64;
    let tmp = path.with_extension("tmp.png");
    {
        let root = BitMapBackend::new(&tmp, (900, 590)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(12)
            .caption(title, ("sans-serif", 18))
            .x_label_area_size(65)
            .y_label_area_size(55)
            .build_cartesian_2d(sg_range.0..sg_range.1, sc_range.0..sc_range.1)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("S_g (m/s)")
            .y_desc("S_c (m/s)")
            .draw()?;
        let mut cells = Vec::with_capacity(nx * ny);
        for i in 0..nx {
            for j in 0..ny {
                let (x0, y0) = (sg_range.0 + i as f64 * dx, sc_range.0 + j as f64 * dy);
                let (rho, _) = surface.evaluate(x0 + dx / 2.0, y0 + dy / 2.0);
                cells.push(((x0, y0), rho));
            }
        }
        chart.draw_series(cells.iter().map(|((x0, y0), rho)| {
            Rectangle::new([(*x0, *y0), (x0 + dx, y0 + dy)], colour(*rho).filled())
        }))?;
        chart.draw_series(
            cells
                .iter()
                .filter(|(_, rho)| *rho >= gamma)
                .map(|((x0, y0), _)| {
                    Rectangle::new([(*x0, *y0), (x0 + dx, y0 + dy)], BLACK.mix(0.35))
                }),
        )?;
        chart.draw_series(
            marks
                .iter()
                .map(|&(sg, sc)| Cross::new((sg, sc), 8, BLUE.stroke_width(3))),
        )?;
        root.draw_text(
            &format!("colour: rho 0 (red), 0.5 (yellow), 1 (green); outlined: rho >= gamma = {gamma}; crosses: planned (S_g, S_c)"),
            &TextStyle::from(("sans-serif", 13).into_font()),
            (70, 568),
        )?;
        root.present()?;
    }
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))
}
