//! Physics rollouts of a parallel-jaw grasp with a moving gripper (SPEC section 1, paper Sec. IV),
//! on rapier3d.
//!
//! A rollout: the Robotiq 2F-85 moves along the approach vector n_g at constant speed S_g with a
//! fixed orientation; its fingers start closing at T1 so that, for a part at its nominal pose, the
//! pads reach it exactly when the TCP reaches the grasp pose at T2; it keeps moving, then lifts.
//! The label says whether the part ended up held (success) or how it failed.
//!
//! ```no_run
//! use sim::{BuiltinPart, GraspSimulator, PartOffset, SimParams};
//! let sim = GraspSimulator::builtin(BuiltinPart::P1, SimParams::default())?;
//! let outcome = sim.rollout(0.5, 0.1, PartOffset::new(0.0, 0.005, 0.0))?;
//! println!("{:?}", outcome.outcome);
//! # Ok::<(), sim::SimError>(())
//! ```

pub mod cases;
mod error;
pub mod gripper;
mod mesh;
mod motion;
mod outcome;
mod params;
mod part;
mod scene;
mod simulator;
mod strategy;

/// The rigid-motion types of the API (rapier3d 0.36's glam-based `Pose`, `Rotation`, `Vector`).
pub mod math {
    pub use rapier3d::math::{Pose, Rotation, Vector};
}

pub use error::SimError;
pub use gripper::ClosingProfile;
pub use motion::PalmMotion;
pub use outcome::{OutcomeKind, PartOffset, PoseRecord, RolloutOutcome, Trace, TraceFrame};
pub use params::SimParams;
pub use part::{BuiltinPart, Decomposition, MeshPartSpec, PartFile, PartFingerprint, PartModel};
pub use simulator::{GraspSimulator, APPROACH_SPEED_RANGE_MPS, MAX_OFFSET_M};
pub use strategy::GraspStrategy;
