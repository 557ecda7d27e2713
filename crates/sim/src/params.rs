//! Physics settings and labelling thresholds of a rollout, all in one place with their defaults.

use serde::{Deserialize, Serialize};

use crate::error::{check_range, SimError};

/// Everything a rollout depends on besides the part, the grasp strategy, the speeds and the offset.
///
/// The defaults are the settings measured to make grasps behave in rapier3d 0.36 (see the crate
/// README): stiff contacts, no contact recycling, a 50 N grip.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimParams {
    /// Physics timestep (s). Default 1/240 s: its labels agree with a 4x finer step on 98% of the
    /// agreement grid, as finer steps do (README); 1/180 s does worse. Allowed 1/5000 to 1/60 s.
    pub dt_s: f64,
    /// Solver iterations per step (rapier's `num_solver_iterations`). Default 8: with 4 a plate held at
    /// its edge pivots in the pads.
    pub solver_iterations: usize,
    /// Natural frequency of contacts between moving bodies (Hz). Default 300: the 50 N pads sink
    /// 0.4 mm into the part (30 Hz, rapier's default, sinks through it); at 1000 Hz a plate held
    /// at its edge chatters in the pads at 1/240 s (its far corner swings by up to 6 mm, 0.1 mm at
    /// 1/960 s), which labels good grasps as slipped (README).
    pub contact_frequency_hz: f64,
    /// Natural frequency of contacts with fixed bodies (table, fixture) (Hz). Default 2000.
    pub static_contact_frequency_hz: f64,
    /// Length scale handed to rapier (`length_unit`, m): its contact slop and prediction distance
    /// scale with it. Default 0.1 m, the size of our parts.
    pub length_unit_m: f64,
    /// Squeezing force of each pad at stall (N). The Robotiq 2F-85 gives 20-235 N. Default 50.
    pub grip_force_n: f64,
    /// Mass of each finger (kg). Default 0.2 (the 2F-85 finger linkage); lighter fingers let a plate
    /// pivot.
    pub finger_mass_kg: f64,
    /// Friction coefficient of the pads. Contacts with the part use the smaller of this and the
    /// part's own friction. Default 1.0.
    pub pad_friction: f64,
    /// The simulation starts when some gripper collider comes within this distance of the part or
    /// its fixture (m). The start-time search guarantees at least half of it before the start,
    /// and it must be at least twice rapier's contact prediction distance (0.02 length units), so
    /// no contact, not even a speculative one, exists before the simulation starts. Default 0.005.
    pub start_clearance_m: f64,
    /// The grasp is judged this long after T2 (s): both pads must press on the part then, and
    /// slip is measured from then on. Default 0.05.
    pub grasp_settle_s: f64,
    /// Vertical speed of the lift, from T2 on (m/s). Default 0.12.
    pub lift_speed_mps: f64,
    /// Duration of the lift, which is the hold period (s). Default 0.15 (18 mm): holding 0.5 s
    /// instead changed none of the 918 labels of the bench mix and the agreement grid, 0.1 s
    /// changed one.
    pub lift_duration_s: f64,
    /// A part-fixed point (worst corner of the part's bounding box) may move at most this much
    /// relative to the gripper between the grasp and the end of the hold (m). Default 0.005.
    pub slip_threshold_m: f64,
    /// The part must have risen at least this much at the end of the hold, and must not touch the
    /// table or fixture (m). Default 0.01.
    pub min_lift_m: f64,
    /// A pad touches the part when its contact force exceeds this (N). Default 1.0.
    pub min_contact_force_n: f64,
    /// A part not grasped counts as knocked (not missed) if its origin moved more than this by the
    /// grasp time (m). Default 0.005.
    pub knock_distance_m: f64,
    /// ... or if it tilted more than this (rad). Default 0.1.
    pub knock_tilt_rad: f64,
    /// Stop a rollout as soon as its label is decided: when the gripper strikes the table or
    /// fixture, or when the part is not grasped at the grasp time (success requires both). The
    /// labels are the same either way; false runs every rollout to the end of the hold.
    pub early_stop: bool,
}

impl Default for SimParams {
    fn default() -> Self {
        Self {
            dt_s: 1.0 / 240.0,
            solver_iterations: 8,
            contact_frequency_hz: 300.0,
            static_contact_frequency_hz: 2000.0,
            length_unit_m: 0.1,
            grip_force_n: 50.0,
            finger_mass_kg: 0.2,
            pad_friction: 1.0,
            start_clearance_m: 0.005,
            grasp_settle_s: 0.05,
            lift_speed_mps: 0.12,
            lift_duration_s: 0.15,
            slip_threshold_m: 0.005,
            min_lift_m: 0.01,
            min_contact_force_n: 1.0,
            knock_distance_m: 0.005,
            knock_tilt_rad: 0.1,
            early_stop: true,
        }
    }
}

impl SimParams {
    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), SimError> {
        check_range(
            "dt_s",
            self.dt_s,
            1.0 / 5000.0,
            1.0 / 60.0,
            "1/5000 to 1/60 s",
        )?;
        check_range(
            "solver_iterations",
            self.solver_iterations as f64,
            1.0,
            100.0,
            "1 to 100",
        )?;
        check_range(
            "contact_frequency_hz",
            self.contact_frequency_hz,
            10.0,
            1.0e5,
            "10 to 1e5 Hz",
        )?;
        check_range(
            "static_contact_frequency_hz",
            self.static_contact_frequency_hz,
            10.0,
            1.0e5,
            "10 to 1e5 Hz",
        )?;
        check_range(
            "length_unit_m",
            self.length_unit_m,
            1e-3,
            10.0,
            "0.001 to 10 m",
        )?;
        check_range(
            "grip_force_n",
            self.grip_force_n,
            1.0,
            1000.0,
            "1 to 1000 N",
        )?;
        check_range(
            "finger_mass_kg",
            self.finger_mass_kg,
            1e-3,
            10.0,
            "0.001 to 10 kg",
        )?;
        check_range("pad_friction", self.pad_friction, 0.0, 10.0, "0 to 10")?;
        check_range(
            "start_clearance_m",
            self.start_clearance_m,
            1e-3,
            1.0,
            "0.001 to 1 m",
        )?;
        check_range("grasp_settle_s", self.grasp_settle_s, 0.0, 5.0, "0 to 5 s")?;
        check_range(
            "lift_speed_mps",
            self.lift_speed_mps,
            0.0,
            5.0,
            "0 to 5 m/s",
        )?;
        check_range(
            "lift_duration_s",
            self.lift_duration_s,
            0.0,
            10.0,
            "0 to 10 s",
        )?;
        check_range(
            "slip_threshold_m",
            self.slip_threshold_m,
            1e-5,
            1.0,
            "1e-5 to 1 m",
        )?;
        check_range("min_lift_m", self.min_lift_m, 0.0, 1.0, "0 to 1 m")?;
        check_range(
            "min_contact_force_n",
            self.min_contact_force_n,
            0.0,
            1000.0,
            "0 to 1000 N",
        )?;
        check_range(
            "knock_distance_m",
            self.knock_distance_m,
            0.0,
            1.0,
            "0 to 1 m",
        )?;
        check_range(
            "knock_tilt_rad",
            self.knock_tilt_rad,
            0.0,
            3.2,
            "0 to pi rad",
        )?;
        let prediction_m = f64::from(
            rapier3d::prelude::IntegrationParameters::default().normalized_prediction_distance,
        ) * self.length_unit_m;
        if self.start_clearance_m < 2.0 * prediction_m {
            return Err(SimError::Invalid {
                field: "start_clearance_m",
                reason: format!(
                    "{} m must be at least twice the contact prediction distance ({} m at \
                     length_unit_m = {})",
                    self.start_clearance_m, prediction_m, self.length_unit_m
                ),
            });
        }
        if self.grasp_settle_s >= self.lift_duration_s {
            return Err(SimError::Invalid {
                field: "grasp_settle_s",
                reason: format!(
                    "{} s must be shorter than lift_duration_s = {} s (the hold period)",
                    self.grasp_settle_s, self.lift_duration_s
                ),
            });
        }
        if self.lift_speed_mps * self.lift_duration_s < self.min_lift_m {
            return Err(SimError::Invalid {
                field: "min_lift_m",
                reason: format!(
                    "{} m cannot be reached by a lift of {} m/s for {} s",
                    self.min_lift_m, self.lift_speed_mps, self.lift_duration_s
                ),
            });
        }
        Ok(())
    }
}
