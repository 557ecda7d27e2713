//! Time-optimal pick-up-on-the-move trajectories for a mobile manipulator (paper Sec. V):
//! a polynomial per DOF (or, beside the paper, a differentially flat B-spline base and B-spline
//! arm: [`flat`]), constraint groups as objects with exact Jacobians, the five-stage
//! successive refinement and its no-sequencing baseline, two NLP backends behind one trait, an
//! independent dense check, and the sampled trajectory with the paper's metrics.

// Rows, DOFs and coefficients are indexed in parallel arrays throughout; index loops say which
// row goes with which DOF more plainly than zipped iterators.
#![allow(clippy::needless_range_loop)]

pub mod base_clearance;
pub mod check;
pub mod collision_runs;
pub mod degree_fallback;
pub mod error;
pub mod flat;
pub mod free_segments;
pub mod groups;
pub mod kinematics;
pub mod lower_bound;
pub mod nlp;
pub mod output;
pub mod parametrisation;
pub mod part_clearance;
pub mod planner;
pub mod probability;
pub mod program;
pub mod scenario;
pub mod stomp;
pub mod trajectory;

pub use error::PlanError;
pub use planner::{PlanOutcome, PlanningProblem, Stage};
pub use scenario::Scenario;
