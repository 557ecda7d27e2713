//! Sphere model of the robot's bodies: signed distances to box obstacles and between
//! non-adjacent bodies, with exact gradients w.r.t. the nine joint values.
//!
//! Spheres keep every distance and gradient smooth and cheap (a point Jacobian per sphere), which
//! is what an NLP with collision rows at every time sample needs.

use std::path::Path;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::{JointVector, KinematicsData, RobotError, RobotModel};

const BUILTIN_COLLISION: &str = include_str!("../../../assets/robots/mobile_ur5.collision.toml");
const FORMAT_VERSION: u32 = 1;

/// The collision file (`assets/robots/*.collision.toml`).
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct CollisionFile {
    version: u32,
    #[serde(default)]
    ignore_pairs: Vec<[String; 2]>,
    spheres: Vec<SphereEntry>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct SphereEntry {
    link: String,
    center_m: [f64; 3],
    radius_m: f64,
}

/// A sphere fixed to a link, stored in the frame of the movable joint that carries the link.
#[derive(Clone, Debug)]
pub struct CollisionSphere {
    pub link: String,
    pub joint: usize,
    pub center_in_joint_frame: Vector3<f64>,
    pub radius_m: f64,
}

/// A box obstacle with vertical z, e.g. a table: centre, heading and half extents.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BoxObstacle {
    pub name: String,
    pub center_m: [f64; 3],
    #[serde(default)]
    pub yaw_rad: f64,
    pub half_extents_m: [f64; 3],
}

/// One signed distance (negative = penetration) and its gradient w.r.t. the joint values.
#[derive(Clone, Debug)]
pub struct SignedDistance {
    pub value_m: f64,
    pub gradient: JointVector<f64>,
    /// Index of the robot sphere.
    pub sphere: usize,
    /// Index of the obstacle, or of the second sphere for self-collision.
    pub other: usize,
}

#[derive(Clone, Debug)]
pub struct CollisionModel {
    spheres: Vec<CollisionSphere>,
    self_pairs: Vec<(usize, usize)>,
}

impl BoxObstacle {
    /// Signed distance from a world point to the box and its unit gradient (world frame).
    pub fn signed_distance(&self, p: &Vector3<f64>) -> (f64, Vector3<f64>) {
        let (s, c) = self.yaw_rad.sin_cos();
        let d = p - Vector3::from(self.center_m);
        // World to box frame: rotate by -yaw about z.
        let local = Vector3::new(c * d.x + s * d.y, -s * d.x + c * d.y, d.z);
        let h = Vector3::from(self.half_extents_m);
        let q = local.abs() - h;
        let outside = q.map(|v| v.max(0.0));
        let (dist, grad_local) = if outside.norm() > 0.0 {
            let n = outside.norm();
            (n, outside.component_mul(&local.map(f64::signum)) / n)
        } else {
            let k = (0..3).max_by(|&i, &j| q[i].total_cmp(&q[j])).unwrap_or(0);
            let mut g = Vector3::zeros();
            g[k] = local[k].signum();
            (q[k], g)
        };
        let grad = Vector3::new(
            c * grad_local.x - s * grad_local.y,
            s * grad_local.x + c * grad_local.y,
            grad_local.z,
        );
        (dist, grad)
    }

    fn validate(&self) -> Result<(), String> {
        let finite = self
            .center_m
            .iter()
            .chain(&self.half_extents_m)
            .all(|v| v.is_finite())
            && self.yaw_rad.is_finite();
        if !finite || self.half_extents_m.iter().any(|&h| h <= 0.0) {
            return Err(format!(
                "obstacle `{}`: half_extents_m {:?} must be positive and every value finite",
                self.name, self.half_extents_m
            ));
        }
        Ok(())
    }
}

impl CollisionModel {
    /// The spheres of the built-in robot (`assets/robots/mobile_ur5.collision.toml`).
    pub fn builtin(model: &RobotModel) -> Self {
        Self::from_toml_str(BUILTIN_COLLISION, "<builtin>", model)
            .expect("the built-in collision file is valid (tested)")
    }

    pub fn from_file(path: &Path, model: &RobotModel) -> Result<Self, RobotError> {
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::from_toml_str(&text, &path.display().to_string(), model)
    }

    pub fn from_toml_str(text: &str, origin: &str, model: &RobotModel) -> Result<Self, RobotError> {
        let err = |message: String| RobotError::CollisionFile {
            path: origin.into(),
            message,
        };
        let file: CollisionFile = toml::from_str(text).map_err(|e| err(e.to_string()))?;
        if file.version != FORMAT_VERSION {
            return Err(err(format!(
                "version = {} is not supported (expected {FORMAT_VERSION})",
                file.version
            )));
        }
        let mut spheres = Vec::with_capacity(file.spheres.len());
        for (i, s) in file.spheres.iter().enumerate() {
            let link = model.link(&s.link).ok_or_else(|| {
                err(format!(
                    "spheres[{i}].link = `{}` is not a link of the URDF",
                    s.link
                ))
            })?;
            let joint = link.parent_joint.ok_or_else(|| {
                err(format!(
                    "spheres[{i}].link = `{}` does not move with the robot",
                    s.link
                ))
            })?;
            if !(s.radius_m.is_finite() && s.radius_m > 0.0)
                || s.center_m.iter().any(|v| !v.is_finite())
            {
                return Err(err(format!(
                    "spheres[{i}]: radius_m = {} must be positive and center_m finite",
                    s.radius_m
                )));
            }
            spheres.push(CollisionSphere {
                link: s.link.clone(),
                joint,
                center_in_joint_frame: link.offset.transform_point(&Vector3::from(s.center_m)),
                radius_m: s.radius_m,
            });
        }
        for (i, [a, b]) in file.ignore_pairs.iter().enumerate() {
            for l in [a, b] {
                if model.link(l).is_none() {
                    return Err(err(format!(
                        "ignore_pairs[{i}]: `{l}` is not a link of the URDF"
                    )));
                }
            }
        }
        let ignored = |a: &str, b: &str| {
            file.ignore_pairs
                .iter()
                .any(|[x, y]| (x == a && y == b) || (x == b && y == a))
        };
        let mut self_pairs = Vec::new();
        for i in 0..spheres.len() {
            for j in i + 1..spheres.len() {
                let (a, b) = (&spheres[i], &spheres[j]);
                if a.joint.abs_diff(b.joint) > 1 && !ignored(&a.link, &b.link) {
                    self_pairs.push((i, j));
                }
            }
        }
        Ok(Self {
            spheres,
            self_pairs,
        })
    }

    pub fn spheres(&self) -> &[CollisionSphere] {
        &self.spheres
    }

    /// Pairs of sphere indices checked for self-collision.
    pub fn self_pairs(&self) -> &[(usize, usize)] {
        &self.self_pairs
    }

    /// World centre of sphere `i` from the joint frames of the last kinematics call on `data`.
    pub fn sphere_center(&self, data: &KinematicsData<f64>, i: usize) -> Vector3<f64> {
        let s = &self.spheres[i];
        data.joint_frames[s.joint].transform_point(&s.center_in_joint_frame)
    }

    /// Signed distance of every sphere to every obstacle, appended to `out`.
    pub fn obstacle_distances(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: &[BoxObstacle],
        data: &mut KinematicsData<f64>,
        out: &mut Vec<SignedDistance>,
    ) {
        model.tcp_pose_and_jacobian(q, data);
        for (i, s) in self.spheres.iter().enumerate() {
            let c = self.sphere_center(data, i);
            let jac = model.point_jacobian(data, s.joint, &c);
            for (k, obstacle) in obstacles.iter().enumerate() {
                let (d, n) = obstacle.signed_distance(&c);
                out.push(SignedDistance {
                    value_m: d - s.radius_m,
                    gradient: jac.transpose() * n,
                    sphere: i,
                    other: k,
                });
            }
        }
    }

    /// Signed distance between the spheres of non-adjacent bodies, appended to `out`.
    pub fn self_distances(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        data: &mut KinematicsData<f64>,
        out: &mut Vec<SignedDistance>,
    ) {
        model.tcp_pose_and_jacobian(q, data);
        for &(i, j) in &self.self_pairs {
            let (a, b) = (&self.spheres[i], &self.spheres[j]);
            let (ca, cb) = (self.sphere_center(data, i), self.sphere_center(data, j));
            let d = ca - cb;
            let norm = d.norm();
            // Coincident centres have no direction; any unit vector is a valid subgradient.
            let u = if norm > 0.0 { d / norm } else { Vector3::z() };
            let ja = model.point_jacobian(data, a.joint, &ca);
            let jb = model.point_jacobian(data, b.joint, &cb);
            out.push(SignedDistance {
                value_m: norm - a.radius_m - b.radius_m,
                gradient: (ja - jb).transpose() * u,
                sphere: i,
                other: j,
            });
        }
    }
}

/// Checks obstacles given by a user (scenario files) with an error naming the obstacle.
pub fn validate_obstacles(obstacles: &[BoxObstacle]) -> Result<(), String> {
    obstacles.iter().try_for_each(BoxObstacle::validate)
}
