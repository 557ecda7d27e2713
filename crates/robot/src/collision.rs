//! Sphere model of the robot's bodies: signed distances to box obstacles and between
//! non-adjacent bodies, with exact gradients w.r.t. the nine joint values.
//!
//! Spheres keep every distance and gradient smooth and cheap (a point Jacobian per sphere), which
//! is what an NLP with collision rows at every time sample needs.

use std::cell::OnceCell;
use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::{JointVector, KinematicsData, PointJacobian, RobotError, RobotModel};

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
    #[serde(default)]
    boxes: Vec<BoxEntry>,
}

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct SphereEntry {
    link: String,
    center_m: [f64; 3],
    radius_m: f64,
    /// Whether the sphere takes part in self-collision (bodies with a box use the box instead).
    #[serde(default = "default_true")]
    self_collision: bool,
}

fn default_true() -> bool {
    true
}

/// A box fixed to a link (axes along the link frame's), used for self-collision against the
/// spheres of other bodies: exact where the body really is a box, like the base.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct BoxEntry {
    link: String,
    center_m: [f64; 3],
    half_extents_m: [f64; 3],
}

/// A sphere fixed to a link, stored in the frame of the movable joint that carries the link.
#[derive(Clone, Debug)]
pub struct CollisionSphere {
    pub link: String,
    pub joint: usize,
    pub center_in_joint_frame: Vector3<f64>,
    pub radius_m: f64,
    pub self_collision: bool,
}

/// A box fixed to a link, stored in the frame of the movable joint that carries the link.
#[derive(Clone, Debug)]
pub struct CollisionBox {
    pub link: String,
    pub joint: usize,
    pub rotation_in_joint_frame: Matrix3<f64>,
    pub center_in_joint_frame: Vector3<f64>,
    pub half_extents_m: Vector3<f64>,
}

/// What a robot sphere's distance is measured to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Partner {
    /// `other` indexes the obstacles.
    Obstacle,
    /// `other` indexes [`CollisionModel::spheres`].
    Sphere,
    /// `other` indexes [`CollisionModel::boxes`].
    Box,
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
    /// Index of the obstacle, second sphere or box, as `partner` says.
    pub other: usize,
    pub partner: Partner,
}

/// A signed distance without its gradient: the value and the unit direction along which it
/// grows, from which [`CollisionModel::distance_gradient`] builds the gradient on demand: the
/// constraint values of an NLP and a dense check need no gradients at all.
#[derive(Clone, Copy, Debug)]
pub struct DistanceValue {
    pub value_m: f64,
    /// Index of the robot sphere.
    pub sphere: usize,
    /// Index of the obstacle, second sphere or box, as `partner` says.
    pub other: usize,
    pub partner: Partner,
    /// World unit vector: the obstacle's outward normal at the sphere centre, the direction
    /// from the second sphere to the first, or the box's outward normal at the sphere centre.
    pub normal: Vector3<f64>,
}

/// Reusable buffers of [`CollisionModel::distance_values`] (one per thread in flight): sphere
/// centres, the distances of the last call and, once a gradient is asked for, the point
/// Jacobian of every sphere at that configuration.
#[derive(Clone, Debug, Default)]
pub struct DistanceBuffers {
    centers: Vec<Vector3<f64>>,
    /// The obstacles of the last call with their headings' sines and cosines.
    prepared: Vec<PreparedObstacle>,
    jacobians: OnceCell<Vec<PointJacobian<f64>>>,
    /// Sphere-obstacle distances, sphere-major (sphere i, obstacle k at i * obstacles + k).
    pub obstacle: Vec<DistanceValue>,
    /// Self pairs, then (box, sphere) pairs, in the order of [`CollisionModel::self_pairs`].
    pub own: Vec<DistanceValue>,
}

/// One distance of [`CollisionModel::near_distances`] and the pair it belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearDistance {
    pub value_m: f64,
    /// Index of the robot sphere (of a self pair: the smaller index).
    pub sphere: usize,
    /// Index of the obstacle, second sphere or box, as `partner` says.
    pub other: usize,
    pub partner: Partner,
}

/// The distances of one configuration that may lie below a threshold, each computed as
/// [`CollisionModel::distance_values`] computes it (the same bits), and how many more a
/// bounding volume proves at or above the threshold without computing them. A dense check
/// or a collision report needs the small distances only, and most pairs are far apart.
#[derive(Clone, Debug, Default)]
pub struct NearDistances {
    centers: Vec<Vector3<f64>>,
    prepared: Vec<PreparedObstacle>,
    /// Sphere-obstacle distances; those of one obstacle come in sphere order.
    pub obstacle: Vec<NearDistance>,
    /// Per obstacle, how many spheres were left out as at or beyond the threshold.
    pub obstacle_far: Vec<usize>,
    /// Self pairs in the order of [`CollisionModel::self_pairs`], then every (box, sphere)
    /// pair (never left out).
    pub own: Vec<NearDistance>,
    /// How many self pairs were left out as at or beyond the threshold.
    pub own_far: usize,
}

#[derive(Clone, Debug)]
pub struct CollisionModel {
    spheres: Vec<CollisionSphere>,
    boxes: Vec<CollisionBox>,
    self_pairs: Vec<(usize, usize)>,
    /// (box, sphere) pairs checked for self-collision.
    box_pairs: Vec<(usize, usize)>,
    /// Self pairs grouped by body, for pruning: (first body, spheres of the second body).
    body_pairs: Vec<(usize, Vec<usize>)>,
    bodies: Vec<Body>,
    /// Runs of consecutive spheres on one joint with a sphere bounding them all, so that
    /// [`Self::obstacle_shortfall`] skips a run an obstacle cannot reach within the margin.
    runs: Vec<SphereRun>,
}

/// Consecutive spheres `first..end` carried by one joint, bounded by one sphere (its centre in
/// the joint frame, its radius covering every member sphere whole).
#[derive(Clone, Debug)]
struct SphereRun {
    joint: usize,
    first: usize,
    end: usize,
    center_in_joint_frame: Vector3<f64>,
    radius_m: f64,
}

/// A box obstacle with its heading's sine and cosine computed once, for loops that measure
/// many points against it ([`CollisionModel::obstacle_shortfall`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PreparedObstacle {
    center_m: Vector3<f64>,
    sin_yaw: f64,
    cos_yaw: f64,
    half_extents_m: Vector3<f64>,
}

impl PreparedObstacle {
    /// Signed distance from a world point to the box (no gradient); the same value as
    /// [`BoxObstacle::signed_distance`].
    pub fn signed_distance(&self, p: &Vector3<f64>) -> f64 {
        let (s, c) = (self.sin_yaw, self.cos_yaw);
        let d = p - self.center_m;
        let local = Vector3::new(c * d.x + s * d.y, -s * d.x + c * d.y, d.z);
        box_distance_value(&local, &self.half_extents_m)
    }

    /// Signed distance and unit gradient (world frame): [`BoxObstacle::signed_distance`]
    /// without computing the heading's sine and cosine again.
    pub fn signed_distance_and_normal(&self, p: &Vector3<f64>) -> (f64, Vector3<f64>) {
        let (s, c) = (self.sin_yaw, self.cos_yaw);
        let d = p - self.center_m;
        // World to box frame: rotate by -yaw about z.
        let local = Vector3::new(c * d.x + s * d.y, -s * d.x + c * d.y, d.z);
        let (dist, grad_local) = box_distance_local(&local, &self.half_extents_m);
        let grad = Vector3::new(
            c * grad_local.x - s * grad_local.y,
            s * grad_local.x + c * grad_local.y,
            grad_local.z,
        );
        (dist, grad)
    }
}

/// The spheres of one link and their bounding box in the frame of the joint that carries them.
#[derive(Clone, Debug)]
struct Body {
    joint: usize,
    spheres: Vec<usize>,
    box_min: Vector3<f64>,
    box_max: Vector3<f64>,
}

/// Signed distance from a point to an axis-aligned box centred at the origin (box frame): the
/// value of [`box_distance_local`] without its gradient.
fn box_distance_value(local: &Vector3<f64>, half: &Vector3<f64>) -> f64 {
    let q = local.abs() - half;
    let outside = q.map(|v| v.max(0.0)).norm();
    if outside > 0.0 {
        outside
    } else {
        q.max()
    }
}

/// Signed distance from a point to an axis-aligned box centred at the origin, and its unit
/// gradient, both in the box frame.
fn box_distance_local(local: &Vector3<f64>, half: &Vector3<f64>) -> (f64, Vector3<f64>) {
    let q = local.abs() - half;
    let outside = q.map(|v| v.max(0.0));
    if outside.norm() > 0.0 {
        let n = outside.norm();
        (n, outside.component_mul(&local.map(f64::signum)) / n)
    } else {
        let k = (0..3).max_by(|&i, &j| q[i].total_cmp(&q[j])).unwrap_or(0);
        let mut g = Vector3::zeros();
        g[k] = local[k].signum();
        (q[k], g)
    }
}

impl BoxObstacle {
    /// The box with its heading's sine and cosine computed once.
    pub fn prepared(&self) -> PreparedObstacle {
        let (sin_yaw, cos_yaw) = self.yaw_rad.sin_cos();
        PreparedObstacle {
            center_m: Vector3::from(self.center_m),
            sin_yaw,
            cos_yaw,
            half_extents_m: Vector3::from(self.half_extents_m),
        }
    }

    /// Signed distance from a world point to the box and its unit gradient (world frame).
    pub fn signed_distance(&self, p: &Vector3<f64>) -> (f64, Vector3<f64>) {
        self.prepared().signed_distance_and_normal(p)
    }

    /// Checks a user-given obstacle (scenario files) with an error naming it.
    pub fn validate(&self) -> Result<(), String> {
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
        // The link an entry is fixed to, and the movable joint that carries it.
        let attach = |entry: String, name: &str| {
            let link = model
                .link(name)
                .ok_or_else(|| err(format!("{entry}.link = `{name}` is not a link of the URDF")))?;
            let joint = link.parent_joint.ok_or_else(|| {
                err(format!(
                    "{entry}.link = `{name}` does not move with the robot"
                ))
            })?;
            Ok::<_, RobotError>((link, joint))
        };
        let mut spheres = Vec::with_capacity(file.spheres.len());
        for (i, s) in file.spheres.iter().enumerate() {
            let (link, joint) = attach(format!("spheres[{i}]"), &s.link)?;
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
                self_collision: s.self_collision,
            });
        }
        let mut boxes = Vec::with_capacity(file.boxes.len());
        for (i, b) in file.boxes.iter().enumerate() {
            let (link, joint) = attach(format!("boxes[{i}]"), &b.link)?;
            let finite = b
                .center_m
                .iter()
                .chain(&b.half_extents_m)
                .all(|v| v.is_finite());
            if !finite || b.half_extents_m.iter().any(|&h| h <= 0.0) {
                return Err(err(format!(
                    "boxes[{i}]: half_extents_m = {:?} must be positive and center_m finite",
                    b.half_extents_m
                )));
            }
            boxes.push(CollisionBox {
                link: b.link.clone(),
                joint,
                rotation_in_joint_frame: link.offset.rotation,
                center_in_joint_frame: link.offset.transform_point(&Vector3::from(b.center_m)),
                half_extents_m: Vector3::from(b.half_extents_m),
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
        let checked = |a: &CollisionSphere, joint: usize, link: &str| {
            a.self_collision && a.joint.abs_diff(joint) > 1 && !ignored(&a.link, link)
        };
        let mut self_pairs = Vec::new();
        for i in 0..spheres.len() {
            for j in i + 1..spheres.len() {
                let (a, b) = (&spheres[i], &spheres[j]);
                if b.self_collision && checked(a, b.joint, &b.link) {
                    self_pairs.push((i, j));
                }
            }
        }
        let box_pairs = (0..boxes.len())
            .flat_map(|b| (0..spheres.len()).map(move |s| (b, s)))
            .filter(|&(b, s)| checked(&spheres[s], boxes[b].joint, &boxes[b].link))
            .collect();
        // The same rule per body: (body, every sphere of a later body it is checked against).
        let bodies = group_bodies(&spheres);
        let mut body_pairs: Vec<(usize, Vec<usize>)> = Vec::new();
        for (a, body_a) in bodies.iter().enumerate() {
            let link_a = &spheres[body_a.spheres[0]].link;
            let others: Vec<usize> = bodies[a + 1..]
                .iter()
                .filter(|b| {
                    b.joint.abs_diff(body_a.joint) > 1
                        && !ignored(link_a, &spheres[b.spheres[0]].link)
                })
                .flat_map(|b| b.spheres.iter().copied())
                .collect();
            if !others.is_empty() {
                body_pairs.push((a, others));
            }
        }
        let runs = sphere_runs(&spheres);
        Ok(Self {
            spheres,
            boxes,
            self_pairs,
            box_pairs,
            body_pairs,
            bodies,
            runs,
        })
    }

    pub fn spheres(&self) -> &[CollisionSphere] {
        &self.spheres
    }

    pub fn boxes(&self) -> &[CollisionBox] {
        &self.boxes
    }

    /// Signed distance from a world point to box `b` and its unit gradient (world frame).
    fn box_distance(
        &self,
        data: &KinematicsData<f64>,
        b: usize,
        p: &Vector3<f64>,
    ) -> (f64, Vector3<f64>) {
        let bx = &self.boxes[b];
        let frame = &data.joint_frames[bx.joint];
        let rotation = frame.rotation * bx.rotation_in_joint_frame;
        let center = frame.transform_point(&bx.center_in_joint_frame);
        let local = rotation.transpose() * (p - center);
        let (d, g) = box_distance_local(&local, &bx.half_extents_m);
        (d, rotation * g)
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
        self.distances_with_gradients(model, q, Some(obstacles), data, out);
    }

    /// Signed distance between the spheres of non-adjacent bodies, appended to `out`.
    pub fn self_distances(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        data: &mut KinematicsData<f64>,
        out: &mut Vec<SignedDistance>,
    ) {
        self.distances_with_gradients(model, q, None, data, out);
    }

    /// The obstacle distances (`Some`) or the self distances (`None`) with their gradients.
    fn distances_with_gradients(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: Option<&[BoxObstacle]>,
        data: &mut KinematicsData<f64>,
        out: &mut Vec<SignedDistance>,
    ) {
        model.tcp_pose_and_jacobian(q, data);
        let mut buffers = DistanceBuffers::default();
        self.fill_centers(data, &mut buffers);
        let values = match obstacles {
            Some(obstacles) => {
                self.obstacle_values(obstacles, &mut buffers);
                &buffers.obstacle
            }
            None => {
                self.self_values(data, &mut buffers);
                &buffers.own
            }
        };
        out.extend(
            values
                .iter()
                .map(|v| self.with_gradient(model, data, &buffers, v)),
        );
    }

    /// Every sphere-obstacle and self-collision distance at `q`, without gradients, into
    /// `buffers` (one kinematics call, each sphere centre computed once). The same values as
    /// [`Self::obstacle_distances`] and [`Self::self_distances`], in the same order;
    /// [`Self::distance_gradient`] gives the gradient of any of them until the next call on
    /// `data` and `buffers`.
    pub fn distance_values(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: &[BoxObstacle],
        data: &mut KinematicsData<f64>,
        buffers: &mut DistanceBuffers,
    ) {
        self.obstacle_distance_values(model, q, obstacles, data, buffers);
        self.self_values(data, buffers);
    }

    /// As [`Self::distance_values`] with the sphere-obstacle distances only (`buffers.own`
    /// left empty): for rows that need no self-collision pairs.
    pub fn obstacle_distance_values(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: &[BoxObstacle],
        data: &mut KinematicsData<f64>,
        buffers: &mut DistanceBuffers,
    ) {
        model.tcp_pose_and_jacobian(q, data);
        self.fill_centers(data, buffers);
        self.obstacle_values(obstacles, buffers);
        buffers.own.clear();
    }

    /// Sphere-obstacle distances, sphere-major, into `buffers.obstacle` (centres already
    /// filled).
    fn obstacle_values(&self, obstacles: &[BoxObstacle], buffers: &mut DistanceBuffers) {
        buffers.obstacle.clear();
        buffers.prepared.clear();
        buffers
            .prepared
            .extend(obstacles.iter().map(BoxObstacle::prepared));
        for (i, s) in self.spheres.iter().enumerate() {
            let c = buffers.centers[i];
            for (k, obstacle) in buffers.prepared.iter().enumerate() {
                let (d, n) = obstacle.signed_distance_and_normal(&c);
                buffers.obstacle.push(DistanceValue {
                    value_m: d - s.radius_m,
                    sphere: i,
                    other: k,
                    partner: Partner::Obstacle,
                    normal: n,
                });
            }
        }
    }

    /// Gradient w.r.t. the joint values of a distance from the last [`Self::distance_values`]
    /// call on `data` and `buffers`. The point Jacobian of each sphere is formed once per call
    /// (on the first gradient asked for), not once per pair; the arithmetic is that of
    /// [`Self::obstacle_distances`] and [`Self::self_distances`] term for term, so the
    /// gradients are the same to the bit and a solver run gives the same iterates.
    pub fn distance_gradient(
        &self,
        model: &RobotModel,
        data: &KinematicsData<f64>,
        buffers: &DistanceBuffers,
        d: &DistanceValue,
    ) -> JointVector<f64> {
        let jacobians = buffers.jacobians.get_or_init(|| {
            (0..self.spheres.len())
                .map(|i| model.point_jacobian(data, self.spheres[i].joint, &buffers.centers[i]))
                .collect()
        });
        let js = &jacobians[d.sphere];
        match d.partner {
            Partner::Obstacle => js.transpose() * d.normal,
            Partner::Sphere => (js - jacobians[d.other]).transpose() * d.normal,
            // The distance changes with the sphere's velocity relative to the box-fixed point at c.
            Partner::Box => {
                let c = &buffers.centers[d.sphere];
                let jb = model.point_jacobian(data, self.boxes[d.other].joint, c);
                (js - jb).transpose() * d.normal
            }
        }
    }

    fn with_gradient(
        &self,
        model: &RobotModel,
        data: &KinematicsData<f64>,
        buffers: &DistanceBuffers,
        d: &DistanceValue,
    ) -> SignedDistance {
        SignedDistance {
            value_m: d.value_m,
            gradient: self.distance_gradient(model, data, buffers, d),
            sphere: d.sphere,
            other: d.other,
            partner: d.partner,
        }
    }

    /// Sphere centres of the last kinematics call on `data`; forgets the point Jacobians of
    /// the previous configuration.
    fn fill_centers(&self, data: &KinematicsData<f64>, buffers: &mut DistanceBuffers) {
        buffers.jacobians.take();
        let centers = &mut buffers.centers;
        centers.clear();
        centers.extend((0..self.spheres.len()).map(|i| self.sphere_center(data, i)));
    }

    /// The distances at `q` that may be below `threshold_m` (m), into `out`. Spheres are
    /// left out per obstacle by the bounding sphere of their run (a box's signed distance
    /// changes by at most the distance moved) and self pairs per body by the body's bounding
    /// box; what is left out is at or above the threshold up to rounding (1e-15 m), so a
    /// caller that needs certainty keeps a margin above it.
    pub fn near_distances(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: &[BoxObstacle],
        threshold_m: f64,
        data: &mut KinematicsData<f64>,
        out: &mut NearDistances,
    ) {
        model.joint_frames(q, data);
        let centers = &mut out.centers;
        centers.clear();
        centers.extend((0..self.spheres.len()).map(|i| self.sphere_center(data, i)));
        out.prepared.clear();
        out.prepared
            .extend(obstacles.iter().map(BoxObstacle::prepared));
        out.obstacle.clear();
        out.obstacle_far.clear();
        out.obstacle_far.resize(obstacles.len(), 0);
        for run in &self.runs {
            let bound = data.joint_frames[run.joint].transform_point(&run.center_in_joint_frame);
            for (k, o) in out.prepared.iter().enumerate() {
                if o.signed_distance(&bound) - run.radius_m >= threshold_m {
                    out.obstacle_far[k] += run.end - run.first;
                    continue;
                }
                for i in run.first..run.end {
                    out.obstacle.push(NearDistance {
                        value_m: o.signed_distance_and_normal(&out.centers[i]).0
                            - self.spheres[i].radius_m,
                        sphere: i,
                        other: k,
                        partner: Partner::Obstacle,
                    });
                }
            }
        }
        out.own.clear();
        out.own_far = 0;
        for (a, others) in &self.body_pairs {
            let body = &self.bodies[*a];
            let frame = &data.joint_frames[body.joint];
            for &j in others {
                let c = out.centers[j];
                let local = frame.rotation.transpose() * (c - frame.translation);
                let outside = (body.box_min - local)
                    .sup(&(local - body.box_max))
                    .sup(&Vector3::zeros());
                if outside.norm() - self.spheres[j].radius_m >= threshold_m {
                    out.own_far += body.spheres.len();
                    continue;
                }
                for &i in &body.spheres {
                    let (i, j) = (i.min(j), i.max(j));
                    out.own.push(NearDistance {
                        value_m: (out.centers[i] - out.centers[j]).norm()
                            - self.spheres[i].radius_m
                            - self.spheres[j].radius_m,
                        sphere: i,
                        other: j,
                        partner: Partner::Sphere,
                    });
                }
            }
        }
        out.own.sort_unstable_by_key(|d| (d.sphere, d.other));
        for &(b, i) in &self.box_pairs {
            out.own.push(NearDistance {
                value_m: self.box_distance(data, b, &out.centers[i]).0 - self.spheres[i].radius_m,
                sphere: i,
                other: b,
                partner: Partner::Box,
            });
        }
    }

    /// Self pairs, then box pairs, into `buffers.own` (centres already filled).
    fn self_values(&self, data: &KinematicsData<f64>, buffers: &mut DistanceBuffers) {
        buffers.own.clear();
        for &(i, j) in &self.self_pairs {
            let (a, b) = (&self.spheres[i], &self.spheres[j]);
            let d = buffers.centers[i] - buffers.centers[j];
            let norm = d.norm();
            // Coincident centres have no direction; any unit vector is a valid subgradient.
            let u = if norm > 0.0 { d / norm } else { Vector3::z() };
            buffers.own.push(DistanceValue {
                value_m: norm - a.radius_m - b.radius_m,
                sphere: i,
                other: j,
                partner: Partner::Sphere,
                normal: u,
            });
        }
        for &(b, i) in &self.box_pairs {
            let (d, n) = self.box_distance(data, b, &buffers.centers[i]);
            buffers.own.push(DistanceValue {
                value_m: d - self.spheres[i].radius_m,
                sphere: i,
                other: b,
                partner: Partner::Box,
                normal: n,
            });
        }
    }
}

/// Clearance summary of one configuration: the smallest signed distances and the summed
/// shortfall below margins, which sampling-based optimisers (STOMP) use as a cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clearance {
    pub min_obstacle_m: f64,
    pub min_self_m: f64,
    /// Sum over sphere-obstacle rows of max(0, obstacle margin - distance) (m).
    pub obstacle_shortfall_m: f64,
    /// Sum over self-collision pairs of max(0, self margin - distance) (m).
    pub self_shortfall_m: f64,
}

impl CollisionModel {
    /// Summed shortfalls below the margins only (the cost a sampling optimiser needs), skipping
    /// sphere pairs that a bounding box (self pairs) or a bounding sphere (obstacles) proves
    /// farther apart than the margin. Equal to the shortfall fields of [`Self::clearance`].
    pub fn shortfall(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: &[BoxObstacle],
        obstacle_margin_m: f64,
        self_margin_m: f64,
        data: &mut KinematicsData<f64>,
    ) -> (f64, f64) {
        model.joint_frames(q, data);
        let prepared: Vec<PreparedObstacle> = obstacles.iter().map(BoxObstacle::prepared).collect();
        let mut centers = Vec::new();
        self.sphere_centers(data, &mut centers);
        let obstacle =
            self.obstacle_shortfall(data, &centers, &prepared, obstacle_margin_m, 0..usize::MAX);
        (obstacle, self.self_shortfall(data, &centers, self_margin_m))
    }

    /// Every sphere's world centre into `centers` (cleared first), from the joint frames of the
    /// last kinematics call on `data`: the input of [`Self::obstacle_shortfall`] and
    /// [`Self::self_shortfall`], which a loop over configurations calls with one buffer.
    pub fn sphere_centers(&self, data: &KinematicsData<f64>, centers: &mut Vec<Vector3<f64>>) {
        centers.clear();
        centers.extend((0..self.spheres.len()).map(|i| self.sphere_center(data, i)));
    }

    /// Sum over the spheres carried by the movable joints in `joints` and over `obstacles` of
    /// max(0, margin - distance) (m), at the `centers` of [`Self::sphere_centers`]. A run of
    /// spheres whose bounding sphere is farther than the margin from an obstacle adds nothing
    /// and is skipped (the box's signed distance changes by at most the distance moved). With
    /// `joints` = the base joints and the base fixed, the sum is a constant a sampling optimiser
    /// of the arm computes once.
    pub fn obstacle_shortfall(
        &self,
        data: &KinematicsData<f64>,
        centers: &[Vector3<f64>],
        obstacles: &[PreparedObstacle],
        margin_m: f64,
        joints: std::ops::Range<usize>,
    ) -> f64 {
        let mut sum = 0.0;
        for run in self.runs.iter().filter(|r| joints.contains(&r.joint)) {
            let bound = data.joint_frames[run.joint].transform_point(&run.center_in_joint_frame);
            for o in obstacles {
                if o.signed_distance(&bound) - run.radius_m > margin_m {
                    continue;
                }
                for (c, s) in centers[run.first..run.end]
                    .iter()
                    .zip(&self.spheres[run.first..run.end])
                {
                    sum += (margin_m - (o.signed_distance(c) - s.radius_m)).max(0.0);
                }
            }
        }
        sum
    }

    /// Sum over the self-collision pairs of max(0, margin - distance) (m), at the `centers` of
    /// [`Self::sphere_centers`], skipping the spheres that a body's bounding box proves farther
    /// than the margin from it.
    pub fn self_shortfall(
        &self,
        data: &KinematicsData<f64>,
        centers: &[Vector3<f64>],
        margin_m: f64,
    ) -> f64 {
        let mut own = 0.0;
        for (a, others) in &self.body_pairs {
            let body = &self.bodies[*a];
            let frame = &data.joint_frames[body.joint];
            for &j in others {
                let c = centers[j];
                let local = frame.rotation.transpose() * (c - frame.translation);
                let outside = (body.box_min - local)
                    .sup(&(local - body.box_max))
                    .sup(&Vector3::zeros());
                if outside.norm() - self.spheres[j].radius_m > margin_m {
                    continue;
                }
                for &i in &body.spheres {
                    let d = (centers[i] - c).norm()
                        - self.spheres[i].radius_m
                        - self.spheres[j].radius_m;
                    own += (margin_m - d).max(0.0);
                }
            }
        }
        // The (box, sphere) pairs come box by box: each box's world frame once.
        let mut boxes_sum = 0.0;
        let mut current = None;
        let (mut to_local, mut center) = (Matrix3::identity(), Vector3::zeros());
        for &(b, i) in &self.box_pairs {
            let bx = &self.boxes[b];
            if current != Some(b) {
                let frame = &data.joint_frames[bx.joint];
                to_local = (frame.rotation * bx.rotation_in_joint_frame).transpose();
                center = frame.transform_point(&bx.center_in_joint_frame);
                current = Some(b);
            }
            let local = to_local * (centers[i] - center);
            let d = box_distance_value(&local, &bx.half_extents_m) - self.spheres[i].radius_m;
            boxes_sum += (margin_m - d).max(0.0);
        }
        own + boxes_sum
    }

    /// Signed distance of every (box, sphere) self-collision pair, from the last kinematics call.
    fn box_pair_distances<'a>(
        &'a self,
        data: &'a KinematicsData<f64>,
    ) -> impl Iterator<Item = f64> + 'a {
        self.box_pairs.iter().map(move |&(b, i)| {
            let c = self.sphere_center(data, i);
            self.box_distance(data, b, &c).0 - self.spheres[i].radius_m
        })
    }

    /// Distances only (no gradients) at `q`: cheaper than the row functions.
    pub fn clearance(
        &self,
        model: &RobotModel,
        q: &JointVector<f64>,
        obstacles: &[BoxObstacle],
        obstacle_margin_m: f64,
        self_margin_m: f64,
        data: &mut KinematicsData<f64>,
    ) -> Clearance {
        model.forward_kinematics(q, data);
        let mut out = Clearance {
            min_obstacle_m: f64::INFINITY,
            min_self_m: f64::INFINITY,
            obstacle_shortfall_m: 0.0,
            self_shortfall_m: 0.0,
        };
        for (i, s) in self.spheres.iter().enumerate() {
            let c = self.sphere_center(data, i);
            for obstacle in obstacles {
                let d = obstacle.signed_distance(&c).0 - s.radius_m;
                out.min_obstacle_m = out.min_obstacle_m.min(d);
                out.obstacle_shortfall_m += (obstacle_margin_m - d).max(0.0);
            }
        }
        for &(i, j) in &self.self_pairs {
            let d = (self.sphere_center(data, i) - self.sphere_center(data, j)).norm()
                - self.spheres[i].radius_m
                - self.spheres[j].radius_m;
            out.min_self_m = out.min_self_m.min(d);
            out.self_shortfall_m += (self_margin_m - d).max(0.0);
        }
        for d in self.box_pair_distances(data) {
            out.min_self_m = out.min_self_m.min(d);
            out.self_shortfall_m += (self_margin_m - d).max(0.0);
        }
        out
    }
}

/// Runs of consecutive spheres on one joint, each bounded by a sphere about the mean of its
/// members' centres.
fn sphere_runs(spheres: &[CollisionSphere]) -> Vec<SphereRun> {
    let mut runs: Vec<SphereRun> = Vec::new();
    let mut first = 0;
    while first < spheres.len() {
        let joint = spheres[first].joint;
        let end = (first..spheres.len())
            .find(|&i| spheres[i].joint != joint)
            .unwrap_or(spheres.len());
        let members = &spheres[first..end];
        let center = members
            .iter()
            .map(|s| s.center_in_joint_frame)
            .sum::<Vector3<f64>>()
            / members.len() as f64;
        let radius_m = members
            .iter()
            .map(|s| (s.center_in_joint_frame - center).norm() + s.radius_m)
            .fold(0.0, f64::max);
        runs.push(SphereRun {
            joint,
            first,
            end,
            center_in_joint_frame: center,
            radius_m,
        });
        first = end;
    }
    runs
}

/// Groups spheres by link and bounds each group by a box in its joint frame.
fn group_bodies(spheres: &[CollisionSphere]) -> Vec<Body> {
    let mut bodies: Vec<(String, Body)> = Vec::new();
    for (i, s) in spheres.iter().enumerate().filter(|(_, s)| s.self_collision) {
        let lo = s.center_in_joint_frame.add_scalar(-s.radius_m);
        let hi = s.center_in_joint_frame.add_scalar(s.radius_m);
        match bodies.iter_mut().find(|(link, _)| *link == s.link) {
            Some((_, b)) => {
                b.spheres.push(i);
                b.box_min = b.box_min.inf(&lo);
                b.box_max = b.box_max.sup(&hi);
            }
            None => bodies.push((
                s.link.clone(),
                Body {
                    joint: s.joint,
                    spheres: vec![i],
                    box_min: lo,
                    box_max: hi,
                },
            )),
        }
    }
    bodies.into_iter().map(|(_, b)| b).collect()
}

/// Checks obstacles given by a user (scenario files) with an error naming the obstacle.
pub fn validate_obstacles(obstacles: &[BoxObstacle]) -> Result<(), String> {
    obstacles.iter().try_for_each(BoxObstacle::validate)
}
