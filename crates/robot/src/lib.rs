//! The 9-DOF mobile manipulator of movegrasp: a differential-drive base carrying a UR5 and a
//! Robotiq 2F-85, loaded from URDF.
//!
//! The layout follows Pinocchio's model/data split: [`RobotModel`] is immutable and shared,
//! [`KinematicsData`] holds the scratch one evaluation needs, so the planner's inner loops allocate
//! nothing. Kinematics is generic over the scalar (`T: RealField + Copy`) so that dual numbers from
//! `num-dual` pass through for exact derivatives.

mod collision;
mod error;
mod frame;
mod grasping_area;
mod ik;
mod kinematics;
mod model;

pub use collision::{
    validate_obstacles, BoxObstacle, Clearance, CollisionBox, CollisionModel, CollisionSphere,
    DistanceBuffers, DistanceValue, NearDistance, NearDistances, Partner, PreparedObstacle,
    SignedDistance,
};
pub use error::RobotError;
pub use frame::Frame;
pub use grasping_area::{AreaRow, GraspingArea, GraspingAreaError, GraspingAreaSettings};
pub use ik::{IkError, IkSettings, ARM_IK_STARTS};

pub use kinematics::KinematicsData;
pub use model::{JointInfo, JointKind, LinkInfo, RobotModel};

/// Degrees of freedom: base x, y, yaw and the six UR5 joints.
pub const DOF: usize = 9;
/// Index of the first arm joint in a [`JointVector`].
pub const ARM_START: usize = 3;
/// Number of arm joints.
pub const ARM_DOF: usize = 6;

/// Joint values `(x_m, y_m, yaw_rad, theta_1..theta_6)` in the order of the model's joints.
pub type JointVector<T> = nalgebra::SVector<T, DOF>;
/// Geometric Jacobian of the TCP in the world frame, linear velocity rows first.
pub type TcpJacobian<T> = nalgebra::SMatrix<T, 6, DOF>;
/// Jacobian of a point attached to the robot (linear velocity only), world frame.
pub type PointJacobian<T> = nalgebra::SMatrix<T, 3, DOF>;
