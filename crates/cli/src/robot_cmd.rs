//! `movegrasp robot info|fk`: the robot model as the planner sees it.

use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use robot::{JointVector, RobotModel, DOF};
use serde::Serialize;

#[derive(Args)]
pub struct RobotArgs {
    /// URDF of the robot (default: the built-in assets/robots/mobile_ur5.urdf).
    #[arg(long, global = true)]
    urdf: Option<PathBuf>,
    #[command(subcommand)]
    command: RobotCommand,
}

#[derive(Subcommand)]
enum RobotCommand {
    /// Degrees of freedom, joint names and limits.
    Info {
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// TCP pose and the 6x9 world-frame Jacobian (linear rows first) at a configuration.
    Fk {
        /// Joint values x_m,y_m,yaw_rad,q1,..,q6 (rad), comma-separated.
        #[arg(long, allow_hyphen_values = true, value_name = "X,Y,YAW,Q1,..,Q6")]
        q: String,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
}

#[derive(Serialize)]
struct Info<'a> {
    name: &'a str,
    dof: usize,
    joints: &'a [robot::JointInfo],
}

#[derive(Serialize)]
struct Fk {
    q: Vec<f64>,
    position_m: [f64; 3],
    quaternion_wxyz: [f64; 4],
    jacobian: Vec<[f64; DOF]>,
}

pub fn run(args: RobotArgs) -> Result<()> {
    let model = match &args.urdf {
        Some(path) => RobotModel::from_urdf_file(path)
            .with_context(|| format!("loading robot model {}", path.display()))?,
        None => RobotModel::builtin(),
    };
    match args.command {
        RobotCommand::Info { json } => info(&model, json),
        RobotCommand::Fk { q, json } => fk(&model, &parse_q(&q, &model)?, json),
    }
}

fn info(model: &RobotModel, json: bool) -> Result<()> {
    if json {
        let info = Info {
            name: model.name(),
            dof: model.joints().len(),
            joints: model.joints(),
        };
        println!("{}", serde_json::to_string_pretty(&info)?);
        return Ok(());
    }
    println!(
        "{}: {} degrees of freedom",
        model.name(),
        model.joints().len()
    );
    println!(
        "{:<4} {:<22} {:<11} {:>12} {:>12} {:>12}",
        "#", "joint", "kind", "lower", "upper", "rate limit"
    );
    for (i, j) in model.joints().iter().enumerate() {
        let unit = if j.kind == robot::JointKind::Prismatic {
            "m"
        } else {
            "rad"
        };
        println!(
            "{:<4} {:<22} {:<11} {:>12} {:>12} {:>8.4} {unit}/s",
            i,
            j.name,
            format!("{:?}", j.kind).to_lowercase(),
            format_limit(j.lower),
            format_limit(j.upper),
            j.velocity_limit
        );
    }
    Ok(())
}

fn format_limit(v: f64) -> String {
    if v.is_infinite() {
        "none".into()
    } else {
        format!("{v:.4}")
    }
}

/// `--q`: nine finite numbers within the joint limits.
fn parse_q(text: &str, model: &RobotModel) -> Result<JointVector<f64>> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != DOF {
        bail!(
            "--q needs {DOF} comma-separated values (x_m, y_m, yaw_rad, q1..q6 in rad), got {}",
            parts.len()
        );
    }
    let mut q = JointVector::zeros();
    for (i, (part, joint)) in parts.iter().zip(model.joints()).enumerate() {
        let v: f64 = part.parse().with_context(|| {
            format!(
                "--q value {} (`{}`) is not a number: `{part}`",
                i + 1,
                joint.name
            )
        })?;
        if !v.is_finite() {
            bail!(
                "--q value {} (`{}`) is {v}; it must be finite",
                i + 1,
                joint.name
            );
        }
        if v < joint.lower || v > joint.upper {
            bail!(
                "--q value {} (`{}`) = {v} is outside the joint limits [{}, {}]",
                i + 1,
                joint.name,
                joint.lower,
                joint.upper
            );
        }
        q[i] = v;
    }
    Ok(q)
}

fn fk(model: &RobotModel, q: &JointVector<f64>, json: bool) -> Result<()> {
    let mut data = model.data::<f64>();
    model.tcp_pose_and_jacobian(q, &mut data);
    let pose = data.tcp.to_isometry();
    let quat = pose.rotation;
    let out = Fk {
        q: q.iter().copied().collect(),
        position_m: pose.translation.vector.into(),
        quaternion_wxyz: [quat.w, quat.i, quat.j, quat.k],
        jacobian: (0..6)
            .map(|r| std::array::from_fn(|c| data.jacobian[(r, c)]))
            .collect(),
    };
    if json {
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    let [x, y, z] = out.position_m;
    let [w, i, j, k] = out.quaternion_wxyz;
    println!("TCP position (m):        {x:>10.6} {y:>10.6} {z:>10.6}");
    println!("TCP quaternion (w x y z): {w:>9.6} {i:>10.6} {j:>10.6} {k:>10.6}");
    println!("Jacobian (world frame; rows vx vy vz wx wy wz; columns x y yaw q1..q6):");
    for (row, name) in out
        .jacobian
        .iter()
        .zip(["vx", "vy", "vz", "wx", "wy", "wz"])
    {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:>8.4}")).collect();
        println!("  {name} {}", cells.join(" "));
    }
    Ok(())
}
