//! The planner's view of the robot crate: TCP pose and geometric Jacobian, collision distances
//! with joint gradients, arm IK for seeds. Scratch buffers are pooled so the NLP's inner loops
//! reuse them (Pinocchio's model/data split, one data per thread in flight).

use std::sync::{Arc, Mutex};

use nalgebra::{Isometry3, SMatrix};
use robot::{
    BoxObstacle, CollisionModel, DistanceBuffers, DistanceValue, JointVector, KinematicsData,
    NearDistances, RobotModel, SignedDistance,
};

use crate::parametrisation::DOF;

/// TCP pose in the world and the 6x9 geometric Jacobian (linear rows first).
pub struct TcpJacobian {
    pub pose: Isometry3<f64>,
    pub jacobian: SMatrix<f64, 6, DOF>,
}

#[derive(Clone)]
pub struct Kinematics {
    model: Arc<RobotModel>,
    collision: Arc<CollisionModel>,
    pool: Arc<Mutex<Vec<Scratch>>>,
}

/// One thread's scratch: kinematics data and the distance buffers.
struct Scratch {
    data: KinematicsData<f64>,
    distances: DistanceBuffers,
    near: NearDistances,
}

impl Kinematics {
    pub fn new(model: RobotModel, collision: CollisionModel) -> Self {
        Self {
            model: Arc::new(model),
            collision: Arc::new(collision),
            pool: Arc::default(),
        }
    }

    /// The built-in mobile UR5 with its built-in collision spheres.
    pub fn builtin() -> Self {
        let model = RobotModel::builtin();
        let collision = CollisionModel::builtin(&model);
        Self::new(model, collision)
    }

    /// The robot and collision files a scenario names (built-ins where it names none).
    pub fn for_scenario(robot: &crate::scenario::RobotSource) -> Result<Self, crate::PlanError> {
        let err = |e: robot::RobotError| crate::PlanError::Robot(e.to_string());
        let model = match &robot.urdf {
            None => RobotModel::builtin(),
            Some(p) => RobotModel::from_urdf_file(p).map_err(err)?,
        };
        let collision = match &robot.collision {
            None => CollisionModel::builtin(&model),
            Some(p) => CollisionModel::from_file(p, &model).map_err(err)?,
        };
        Ok(Self::new(model, collision))
    }

    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    pub fn collision(&self) -> &CollisionModel {
        &self.collision
    }

    fn with_scratch<R>(&self, f: impl FnOnce(&mut Scratch) -> R) -> R {
        let taken = self.pool.lock().ok().and_then(|mut p| p.pop());
        let mut scratch = taken.unwrap_or_else(|| Scratch {
            data: self.model.data::<f64>(),
            distances: DistanceBuffers::default(),
            near: NearDistances::default(),
        });
        let r = f(&mut scratch);
        if let Ok(mut p) = self.pool.lock() {
            p.push(scratch);
        }
        r
    }

    fn with_data<R>(&self, f: impl FnOnce(&mut KinematicsData<f64>) -> R) -> R {
        self.with_scratch(|s| f(&mut s.data))
    }

    pub fn tcp_pose_and_jacobian(&self, q: &[f64; DOF]) -> TcpJacobian {
        let qv = JointVector::from_column_slice(q);
        self.with_data(|data| {
            self.model.tcp_pose_and_jacobian(&qv, data);
            TcpJacobian {
                pose: data.tcp.to_isometry(),
                jacobian: data.jacobian,
            }
        })
    }

    pub fn tcp_pose(&self, q: &[f64; DOF]) -> Isometry3<f64> {
        self.tcp_pose_and_jacobian(q).pose
    }

    /// Sphere-to-obstacle and sphere-to-sphere signed distances with joint gradients.
    pub fn distances(
        &self,
        q: &[f64; DOF],
        obstacles: &[BoxObstacle],
        obstacle_out: &mut Vec<SignedDistance>,
        self_out: &mut Vec<SignedDistance>,
    ) {
        let qv = JointVector::from_column_slice(q);
        self.with_data(|data| {
            obstacle_out.clear();
            self_out.clear();
            self.collision
                .obstacle_distances(&self.model, &qv, obstacles, data, obstacle_out);
            self.collision
                .self_distances(&self.model, &qv, data, self_out);
        })
    }

    /// The collision distances at `q` that may be below `threshold_m`, and counts of those
    /// proven at or above it ([`CollisionModel::near_distances`]), handed to `f`.
    pub fn with_near_distances<R>(
        &self,
        q: &[f64; DOF],
        obstacles: &[BoxObstacle],
        threshold_m: f64,
        f: impl FnOnce(&NearDistances) -> R,
    ) -> R {
        let qv = JointVector::from_column_slice(q);
        self.with_scratch(|s| {
            self.collision.near_distances(
                &self.model,
                &qv,
                obstacles,
                threshold_m,
                &mut s.data,
                &mut s.near,
            );
            f(&s.near)
        })
    }

    /// Every collision distance at `q`, values only (one kinematics call), handed to `f`
    /// together with a function that gives the joint gradient of any of them: the collision
    /// values need no gradients, and the rows' partials form each sphere's point Jacobian once.
    /// With `self_pairs` false only the sphere-obstacle distances are computed.
    pub fn with_distance_values<R>(
        &self,
        q: &[f64; DOF],
        obstacles: &[BoxObstacle],
        self_pairs: bool,
        f: impl FnOnce(&DistanceBuffers, &dyn Fn(&DistanceValue) -> [f64; DOF]) -> R,
    ) -> R {
        let qv = JointVector::from_column_slice(q);
        self.with_scratch(|s| {
            let (model, data, buffers) = (&self.model, &mut s.data, &mut s.distances);
            if self_pairs {
                self.collision
                    .distance_values(model, &qv, obstacles, data, buffers);
            } else {
                self.collision
                    .obstacle_distance_values(model, &qv, obstacles, data, buffers);
            }
            let (data, buffers) = (&s.data, &s.distances);
            let gradient = |d: &DistanceValue| -> [f64; DOF] {
                self.collision
                    .distance_gradient(&self.model, data, buffers, d)
                    .into()
            };
            f(&s.distances, &gradient)
        })
    }
}
