//! Time-optimal pick-up-on-the-move trajectories for a mobile manipulator (paper Sec. V).

pub mod error;
pub mod groups;
pub mod kinematics;
pub mod nlp;
pub mod parametrisation;
pub mod probability;
pub mod scenario;

pub use error::PlanError;
