//! `learn`: the grasping success boundary of each (S_g, S_c) pair by active learning of an RBF SVM,
//! and the success-probability meta-model built on it (SPEC sections 2-3, paper Sec. IV).
//!
//! Data flow: a [`Labeller`] (the physics simulator, or an analytic oracle in tests) labels part
//! offsets; [`learn_pair`] runs active learning, scores the boundary on a held-out set and
//! calibrates D_FT; [`build_model`] does this for a grid of pairs into a resumable
//! [`SuccessModel`] file; [`SuccessModel::rho`] answers rho(sigma, S_g, S_c) for any sigma by
//! Monte Carlo through the classifier; [`SuccessSurface`] is the smooth conservative
//! rho_sigma(S_g, S_c) the planner constrains.

mod active;
mod ball_proof;
mod classifier;
mod depth;
mod error;
mod labeller;
mod model;
mod offset;
pub mod oracle;
mod pair;
mod physics;
mod probability;
mod surface;

pub use active::{
    learn_boundary, ActiveLearningSettings, HeldOutSet, IterationRecord, LearnedBoundary, Phase,
    StopReason,
};
pub use classifier::{
    BoundaryClassifier, CvScore, DecisionFunction, HyperparamSelection, SvmBoundary, SvmHyperparams,
};
pub use depth::{is_deep_success, success_depth};
pub use error::{LearnError, ModelFileError};
pub use labeller::{LabelError, Labeller, LabellerInfo};
pub use model::{
    axis, build_model, write_atomic, BuildSpec, PairDone, SpeedGrid, SuccessModel, MODEL_VERSION,
    SC_RANGE_MPS, SG_RANGE_MPS,
};
pub use offset::{in_box, Offset, OffsetBounds, ScaledPoint};
pub use pair::{
    calibrate_d_ft, learn_pair, split_seed, CalibrationSummary, HoldoutSummary, PairModel,
    PairSettings,
};
pub use physics::{PartSource, PhysicsLabeller};
pub use probability::{
    extensive_sampling, rho_monte_carlo, wilson_interval, RhoSettings, SamplingEstimate, Sigma,
};
pub use surface::{GridValue, SuccessSurface, SURFACE_VERSION};
