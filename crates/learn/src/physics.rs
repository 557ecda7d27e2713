//! The real labeller: grasp rollouts in the physics simulator.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};
use sim::{
    BuiltinPart, GraspSimulator, GraspStrategy, PartFile, PartModel, PartOffset, SimError,
    SimParams,
};

use crate::{LabelError, Labeller, LabellerInfo, Offset};

/// Where the part and its grasp strategy come from: recorded in the model file so that the same
/// simulator can be rebuilt from it (the extensive-sampling baseline needs it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PartSource {
    /// A built-in part with its built-in side grasp (SPEC section 5).
    Builtin(BuiltinPart),
    /// A part file (mesh, mass, friction, grasp strategy) as the sim crate reads it.
    File(PathBuf),
}

/// Everything in `LabellerInfo::parameters` of a physics labeller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct PhysicsParameters {
    source: PartSource,
    strategy: GraspStrategy,
    sim_params: SimParams,
}

/// Labels offsets by simulating the grasp; success is the simulator's own verdict (held between
/// the pads, lifted, no slip past the threshold).
pub struct PhysicsLabeller {
    simulator: GraspSimulator,
    parameters: PhysicsParameters,
}

impl PhysicsLabeller {
    pub fn new(source: PartSource, sim_params: SimParams) -> Result<Self, SimError> {
        let (part, strategy): (PartModel, GraspStrategy) = match &source {
            PartSource::Builtin(p) => (PartModel::builtin(*p), GraspStrategy::builtin(*p)),
            PartSource::File(path) => PartFile::load(path)?,
        };
        Ok(Self {
            simulator: GraspSimulator::new(part, strategy, sim_params)?,
            parameters: PhysicsParameters {
                source,
                strategy,
                sim_params,
            },
        })
    }

    /// Rebuilds the labeller a model was built with, from the model's metadata.
    pub fn from_info(info: &LabellerInfo) -> Result<Self, String> {
        let p = recorded_parameters(info)?.ok_or_else(|| {
            format!(
                "the model was labelled by `{}`, not the physics simulator",
                info.kind
            )
        })?;
        Self::new(p.source, p.sim_params).map_err(|e| e.to_string())
    }

    pub fn simulator(&self) -> &GraspSimulator {
        &self.simulator
    }

    /// The grasp strategy a model's rollouts used, as its metadata recorded it (not rebuilt from
    /// the part: a built-in strategy may have changed since). `None` for another labeller.
    pub fn recorded_strategy(info: &LabellerInfo) -> Result<Option<GraspStrategy>, String> {
        Ok(recorded_parameters(info)?.map(|p| p.strategy))
    }
}

/// A model's physics-labeller parameters; `None` when another labeller made it.
fn recorded_parameters(info: &LabellerInfo) -> Result<Option<PhysicsParameters>, String> {
    if info.kind != "physics" {
        return Ok(None);
    }
    serde_json::from_value(info.parameters.clone())
        .map(Some)
        .map_err(|e| format!("physics labeller parameters: {e}"))
}

impl Labeller for PhysicsLabeller {
    fn label_batch(
        &self,
        sg_mps: f64,
        sc_mps: f64,
        offsets: &[Offset],
    ) -> Result<Vec<bool>, LabelError> {
        let part_offsets: Vec<PartOffset> = offsets
            .iter()
            .map(|o| PartOffset::new(o.dx_m, o.dy_m, o.dphi_rad))
            .collect();
        let outcomes = self
            .simulator
            .rollout_batch(sg_mps, sc_mps, &part_offsets)
            .map_err(|e| LabelError {
                sg_mps,
                sc_mps,
                count: offsets.len(),
                message: e.to_string(),
            })?;
        Ok(outcomes.iter().map(|o| o.success).collect())
    }

    fn describe(&self) -> LabellerInfo {
        LabellerInfo {
            kind: "physics".into(),
            part: self.simulator.part().name().to_string(),
            strategy: match self.parameters.source {
                PartSource::Builtin(_) => "built-in side grasp".into(),
                PartSource::File(_) => "part file grasp".into(),
            },
            parameters: serde_json::to_value(&self.parameters).unwrap_or_default(),
        }
    }
}
