#![allow(dead_code)]
use learn::oracle::EllipsoidOracle;
use learn::{Offset, OffsetBounds};

pub fn bounds() -> OffsetBounds {
    OffsetBounds::new(0.04, 0.04, 0.8).unwrap()
}

/// An off-centre ellipsoid filling ~8% of the box: semi-axes 0.5, 0.625, 0.5 in scaled units.
pub fn ellipsoid() -> EllipsoidOracle {
    EllipsoidOracle {
        center: Offset {
            dx_m: 0.003,
            dy_m: -0.004,
            dphi_rad: 0.05,
        },
        semi_axes: Offset {
            dx_m: 0.02,
            dy_m: 0.025,
            dphi_rad: 0.4,
        },
        ratio_scale: None,
    }
}

/// Settings that spend the whole budget (the accuracy window never fills), to study the sampler
/// rather than the stopping rule.
pub fn full_budget(budget: usize) -> learn::ActiveLearningSettings {
    learn::ActiveLearningSettings {
        budget,
        accuracy_window: budget + 1,
        ..Default::default()
    }
}
