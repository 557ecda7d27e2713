//! Top-down picture of a plan: the base footprint along its path, the base and gripper (TCP)
//! paths, the grasp segment [T1, T2], the part, the table and other obstacles, start and goal;
//! the whole run on the left, the neighbourhood of the part on the right.

use std::path::Path;

use anyhow::{Context, Result};
use nalgebra::{Matrix3, Vector2, Vector3};
use plan::kinematics::Kinematics;
use plan::output::TrajectoryFile;
use plan::scenario::PartKind;
use plotters::prelude::*;
use robot::{CollisionModel, JointVector, RobotModel};

type Poly = Vec<(f64, f64)>;

/// The base footprint rectangle in the base frame (from the robot's `base_link` collision box).
fn base_footprint(kinematics: &Kinematics) -> Option<Poly> {
    let from = |c: &CollisionModel| {
        c.boxes().iter().find(|b| b.link == "base_link").map(|b| {
            let r: Matrix3<f64> = b.rotation_in_joint_frame;
            let h = b.half_extents_m;
            [
                (-1.0, -1.0),
                (1.0, -1.0),
                (1.0, 1.0),
                (-1.0, 1.0),
                (-1.0, -1.0),
            ]
            .iter()
            .map(|(sx, sy)| {
                let p = b.center_in_joint_frame + r * Vector3::new(sx * h.x, sy * h.y, 0.0);
                (p.x, p.y)
            })
            .collect::<Poly>()
        })
    };
    from(kinematics.collision()).or_else(|| from(&CollisionModel::builtin(kinematics.model())))
}

fn place(poly: &Poly, x: f64, y: f64, yaw: f64) -> Poly {
    let (s, c) = yaw.sin_cos();
    poly.iter()
        .map(|(px, py)| (x + c * px - s * py, y + s * px + c * py))
        .collect()
}

fn rectangle(hx: f64, hy: f64) -> Poly {
    vec![(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy), (-hx, -hy)]
}

/// The part's outline in its own frame.
fn part_outline(kind: PartKind) -> Vec<Poly> {
    match kind {
        PartKind::P1 => vec![rectangle(0.02, 0.02)],
        PartKind::P2 => vec![(0..=40)
            .map(|k| {
                let a = k as f64 / 40.0 * std::f64::consts::TAU;
                (0.025 * a.cos(), 0.025 * a.sin())
            })
            .collect()],
        PartKind::P3 => vec![rectangle(0.06, 0.04), rectangle(0.025, 0.025)],
    }
}

/// Draws the picture to `path` (PNG, written to a temporary file and renamed).
pub fn draw_topdown(path: &Path, file: &TrajectoryFile, title: &str) -> Result<()> {
    let scenario = &file.scenario;
    let kinematics = Kinematics::for_scenario(&scenario.robot).context("loading the robot")?;
    let model: &RobotModel = kinematics.model();
    let samples = &file.trajectory.samples;
    let metrics = file
        .summary
        .metrics
        .as_ref()
        .context("the plan has no metrics")?;
    let base: Poly = samples
        .iter()
        .map(|s| (s.position[0], s.position[1]))
        .collect();
    let tcp: Vec<(f64, f64, f64)> = samples
        .iter()
        .map(|s| {
            let p = model.tcp_pose(&JointVector::from_column_slice(&s.position));
            (s.t_s, p.translation.x, p.translation.y)
        })
        .collect();
    let gripper: Poly = tcp.iter().map(|(_, x, y)| (*x, *y)).collect();
    let grasp_segment: Poly = tcp
        .iter()
        .filter(|(t, _, _)| *t >= metrics.t1_s && *t <= metrics.t2_s)
        .map(|(_, x, y)| (*x, *y))
        .collect();
    let footprint = base_footprint(&kinematics);
    let footprints: Vec<(Poly, bool)> = footprint
        .map(|f| {
            let n = 10usize;
            let mut v: Vec<(Poly, bool)> = (0..=n)
                .map(|k| {
                    let s = &samples[(k * (samples.len() - 1)) / n];
                    (
                        place(&f, s.position[0], s.position[1], s.position[2]),
                        false,
                    )
                })
                .collect();
            if let Some(s) = samples.iter().find(|s| s.t_s >= metrics.t2_s) {
                v.push((place(&f, s.position[0], s.position[1], s.position[2]), true));
            }
            v
        })
        .unwrap_or_default();
    let part = &scenario.part;
    let parts: Vec<Poly> = part_outline(part.kind)
        .iter()
        .map(|p| place(p, part.xy_m[0], part.xy_m[1], part.yaw_rad))
        .collect();
    let obstacles: Vec<Poly> = scenario
        .obstacles
        .iter()
        .map(|o| {
            place(
                &rectangle(o.half_extents_m[0], o.half_extents_m[1]),
                o.center_m[0],
                o.center_m[1],
                o.yaw_rad,
            )
        })
        .collect();
    let goal = &scenario.goal;
    let goal_circle: Poly = (0..=60)
        .map(|k| {
            let a = k as f64 / 60.0 * std::f64::consts::TAU;
            (
                goal.base_xy_m[0] + goal.position_tolerance_m * a.cos(),
                goal.base_xy_m[1] + goal.position_tolerance_m * a.sin(),
            )
        })
        .collect();

    // The image crate picks the format from the extension, so the temporary name ends in .png.
    let tmp = path.with_extension("tmp.png");
    {
        let root = BitMapBackend::new(&tmp, (1500, 720)).into_drawing_area();
        root.fill(&WHITE)?;
        let (head, body) = root.split_vertically(36);
        head.draw_text(
            &format!(
                "{title}: T = {:.2} s, T1 = {:.2} s, T2 = {:.2} s, S_g = {:.3} m/s, S_c = {:.3} m/s, rho = {:.3}",
                metrics.duration_s, metrics.t1_s, metrics.t2_s, metrics.sg_mps, metrics.sc_mps, metrics.rho
            ),
            &TextStyle::from(("sans-serif", 18).into_font()),
            (10, 8),
        )?;
        let (left, right) = body.split_horizontally(900);
        let everything: Vec<(f64, f64)> = base
            .iter()
            .chain(&gripper)
            .chain(footprints.iter().flat_map(|(p, _)| p))
            .chain(obstacles.iter().flatten())
            .chain(&goal_circle)
            .copied()
            .collect();
        let centre = Vector2::new(part.xy_m[0], part.xy_m[1]);
        let zoom: Vec<(f64, f64)> = [(-0.9, -0.9), (0.9, 0.9)]
            .iter()
            .map(|(dx, dy)| (centre.x + dx, centre.y + dy))
            .collect();
        let layers = Layers {
            base: &base,
            gripper: &gripper,
            grasp_segment: &grasp_segment,
            footprints: &footprints,
            parts: &parts,
            obstacles: &obstacles,
            goal: &goal_circle,
            start: (scenario.start.base_xy_m[0], scenario.start.base_xy_m[1]),
        };
        panel(&left, "whole run (m)", &everything, 0.4, &layers, true)?;
        panel(&right, "around the part (m)", &zoom, 0.0, &layers, false)?;
        root.present()?;
    }
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))
}

struct Layers<'a> {
    base: &'a Poly,
    gripper: &'a Poly,
    grasp_segment: &'a Poly,
    footprints: &'a [(Poly, bool)],
    parts: &'a [Poly],
    obstacles: &'a [Poly],
    goal: &'a Poly,
    start: (f64, f64),
}

/// One panel with equal axis scales around `points` (plus `pad_m`).
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    points: &[(f64, f64)],
    pad_m: f64,
    l: &Layers,
    legend: bool,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (w, h) = area.dim_in_pixel();
    let (mut x0, mut x1, mut y0, mut y1) = points.iter().fold(
        (f64::MAX, f64::MIN, f64::MAX, f64::MIN),
        |(a, b, c, d), (x, y)| (a.min(*x), b.max(*x), c.min(*y), d.max(*y)),
    );
    x0 -= pad_m;
    x1 += pad_m;
    y0 -= pad_m;
    y1 += pad_m;
    // Equal scales: widen the narrower range to the plot area's aspect ratio.
    let plot_w = f64::from(w.saturating_sub(70).max(1));
    let plot_h = f64::from(h.saturating_sub(80).max(1));
    let (dx, dy) = (x1 - x0, y1 - y0);
    if dx / plot_w > dy / plot_h {
        let grow = dx * plot_h / plot_w - dy;
        y0 -= grow / 2.0;
        y1 += grow / 2.0;
    } else {
        let grow = dy * plot_w / plot_h - dx;
        x0 -= grow / 2.0;
        x1 += grow / 2.0;
    }
    let mut chart = ChartBuilder::on(area)
        .margin(10)
        .caption(caption, ("sans-serif", 16))
        .x_label_area_size(30)
        .y_label_area_size(40)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart.configure_mesh().x_desc("x").y_desc("y").draw()?;
    let grey = RGBColor(120, 120, 120);
    for o in l.obstacles {
        chart.draw_series(std::iter::once(Polygon::new(
            o.clone(),
            RGBColor(222, 200, 160).filled(),
        )))?;
    }
    chart.draw_series(std::iter::once(PathElement::new(
        l.goal.clone(),
        GREEN.stroke_width(2),
    )))?;
    for (f, at_grasp) in l.footprints {
        let style = if *at_grasp {
            RGBColor(200, 40, 40).stroke_width(2)
        } else {
            grey.stroke_width(1)
        };
        chart.draw_series(std::iter::once(PathElement::new(f.clone(), style)))?;
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            l.base.clone(),
            BLUE.stroke_width(2),
        )))?
        .label("base path")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series(std::iter::once(PathElement::new(
            l.gripper.clone(),
            MAGENTA.stroke_width(1),
        )))?
        .label("gripper (TCP) path")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MAGENTA.stroke_width(2)));
    chart
        .draw_series(std::iter::once(PathElement::new(
            l.grasp_segment.clone(),
            RED.stroke_width(4),
        )))?
        .label("grasp segment [T1, T2]")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(4)));
    for p in l.parts {
        chart.draw_series(std::iter::once(Polygon::new(p.clone(), BLACK.filled())))?;
    }
    chart.draw_series(std::iter::once(Circle::new(l.start, 5, BLUE.filled())))?;
    if legend {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
    }
    Ok(())
}
