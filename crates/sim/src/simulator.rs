//! `GraspSimulator`: runs rollouts of one part and grasp strategy at given speeds and offsets.

use rapier3d::math::{Pose, Rotation, Vector};
use rapier3d::parry::query;
use rapier3d::prelude::*;
use rayon::prelude::*;

use crate::error::{check_range, SimError};
use crate::gripper::{ClosingProfile, CLOSING_SPEED_RANGE_MPS, STROKE_M};
use crate::motion::PalmMotion;
use crate::outcome::{OutcomeKind, PartOffset, PoseRecord, RolloutOutcome, Trace, TraceFrame};
use crate::params::SimParams;
use crate::part::{BuiltinPart, PartModel};
use crate::scene::{self, Scene};
use crate::strategy::GraspStrategy;

/// Allowed gripper speeds along n_g (m/s).
pub const APPROACH_SPEED_RANGE_MPS: (f64, f64) = (0.001, 2.0);
/// Allowed offsets: |dx|, |dy| up to this (m) and |dphi| up to pi.
pub const MAX_OFFSET_M: f64 = 0.2;

/// Rollouts of one part and grasp strategy. Immutable and `Sync`: every rollout builds its own
/// world, so batches run in parallel and give bit-identical results to serial runs.
#[derive(Debug, Clone)]
pub struct GraspSimulator {
    part: PartModel,
    strategy: GraspStrategy,
    params: SimParams,
}

impl GraspSimulator {
    /// Validates the strategy and parameters.
    pub fn new(
        part: PartModel,
        strategy: GraspStrategy,
        params: SimParams,
    ) -> Result<Self, SimError> {
        strategy.validate()?;
        params.validate()?;
        Ok(Self {
            part,
            strategy,
            params,
        })
    }

    /// A built-in part with its built-in strategy.
    pub fn builtin(part: BuiltinPart, params: SimParams) -> Result<Self, SimError> {
        Self::new(
            PartModel::builtin(part),
            GraspStrategy::builtin(part),
            params,
        )
    }

    /// The parameters in use.
    pub fn params(&self) -> &SimParams {
        &self.params
    }

    /// The part.
    pub fn part(&self) -> &PartModel {
        &self.part
    }

    /// One rollout (SPEC section 1) at gripper speed `sg_mps` and closing speed `sc_mps`.
    pub fn rollout(
        &self,
        sg_mps: f64,
        sc_mps: f64,
        offset: PartOffset,
    ) -> Result<RolloutOutcome, SimError> {
        let (motion, closing) = self.constant_approach(sg_mps, sc_mps)?;
        self.run(&motion, &closing, offset, None)
    }

    /// One rollout with its per-step trace.
    pub fn rollout_traced(
        &self,
        sg_mps: f64,
        sc_mps: f64,
        offset: PartOffset,
    ) -> Result<Trace, SimError> {
        let (motion, closing) = self.constant_approach(sg_mps, sc_mps)?;
        let mut frames = Vec::new();
        let outcome = self.run(&motion, &closing, offset, Some(&mut frames))?;
        Ok(Trace {
            version: 1,
            part: self.part.name.clone(),
            dt_s: self.params.dt_s,
            frames,
            outcome,
        })
    }

    /// One rollout of any palm motion and closing profile (times relative to T2), e.g. a planned
    /// gripper motion replayed against an offset part. The grasp is judged at T2 + settle and
    /// the rollout ends at the motion's end; `sg_mps` in the outcome is the TCP's speed arriving
    /// at T2.
    pub fn rollout_motion(
        &self,
        motion: &PalmMotion,
        closing: &ClosingProfile,
        offset: PartOffset,
    ) -> Result<RolloutOutcome, SimError> {
        let (lo, hi) = CLOSING_SPEED_RANGE_MPS;
        check_range(
            "closing_speed_mps",
            closing.closing_speed_mps,
            lo,
            hi,
            "0.02 to 0.15 m/s (Robotiq 2F-85)",
        )?;
        check_range("t1_s", closing.t1_s, -100.0, 100.0, "-100 to 100 s")?;
        if motion.end_s() < self.params.grasp_settle_s + self.params.dt_s {
            return Err(SimError::Invalid {
                field: "times_s",
                reason: format!(
                    "the motion must run past the grasp time (T2 + {} s); it ends at {} s",
                    self.params.grasp_settle_s,
                    motion.end_s()
                ),
            });
        }
        self.run(motion, closing, offset, None)
    }

    /// Rollouts of many offsets at one speed pair, in parallel (one world each), in input order.
    pub fn rollout_batch(
        &self,
        sg_mps: f64,
        sc_mps: f64,
        offsets: &[PartOffset],
    ) -> Result<Vec<RolloutOutcome>, SimError> {
        offsets
            .par_iter()
            .map(|o| self.rollout(sg_mps, sc_mps, *o))
            .collect()
    }

    /// Largest displacement of a part-fixed point (bounding-box corner) when the part lies alone
    /// on its support for `duration_s` (m): how still the resting contact is.
    pub fn rest_drift_m(&self, duration_s: f64) -> Result<f64, SimError> {
        check_range("duration_s", duration_s, 0.0, 60.0, "0 to 60 s")?;
        let mut scene = scene::part_world(&self.part, Pose::IDENTITY, &self.params);
        let corners = self.part.bounding_corners_p();
        let steps = (duration_s / self.params.dt_s).ceil() as usize;
        let mut drift = 0.0f32;
        for _ in 0..steps {
            scene.world.step();
            let pose = *scene.world.bodies[scene.part].position();
            for c in &corners {
                drift = drift.max((pose * *c - *c).length());
            }
        }
        Ok(f64::from(drift))
    }

    /// The SPEC section 1 motion and closing profile for a speed pair.
    fn constant_approach(
        &self,
        sg_mps: f64,
        sc_mps: f64,
    ) -> Result<(PalmMotion, ClosingProfile), SimError> {
        let (lo, hi) = APPROACH_SPEED_RANGE_MPS;
        check_range("sg_mps", sg_mps, lo, hi, "0.001 to 2 m/s")?;
        let (lo, hi) = CLOSING_SPEED_RANGE_MPS;
        check_range("sc_mps", sc_mps, lo, hi, "0.02 to 0.15 m/s (Robotiq 2F-85)")?;
        let p = &self.params;
        let motion = PalmMotion::ConstantApproach {
            grasp_pose: self.strategy.tcp_pose_p(),
            approach: self.strategy.approach(),
            speed_mps: sg_mps as f32,
            hold_advance_m: self.strategy.hold_advance_m.map(|d| d as f32),
            lift_speed_mps: p.lift_speed_mps as f32,
            lift_duration_s: p.lift_duration_s as f32,
        };
        let closing = ClosingProfile::timed_for_contact_at(0.0, self.part.width_at_grasp_m, sc_mps);
        Ok((motion, closing))
    }

    fn check_offset(&self, offset: PartOffset) -> Result<(), SimError> {
        check_range(
            "dx_m",
            offset.dx_m,
            -MAX_OFFSET_M,
            MAX_OFFSET_M,
            "-0.2 to 0.2 m",
        )?;
        check_range(
            "dy_m",
            offset.dy_m,
            -MAX_OFFSET_M,
            MAX_OFFSET_M,
            "-0.2 to 0.2 m",
        )?;
        let pi = std::f64::consts::PI;
        check_range("dphi_rad", offset.dphi_rad, -pi, pi, "-pi to pi rad")
    }

    /// Pose of the actual part in the nominal part frame.
    fn part_pose(&self, offset: PartOffset) -> Pose {
        let n = self.strategy.approach();
        let along = Vector::new(n.x, n.y, 0.0).normalize();
        let left = Vector::Z.cross(along);
        let shift = along * offset.dx_m as f32 + left * offset.dy_m as f32;
        Pose::from_parts(shift, Rotation::from_rotation_z(offset.dphi_rad as f32))
    }

    /// First time (relative to T2) at which the gripper comes within the start clearance of the
    /// part, by conservative advancement: the distance changes no faster than the fastest
    /// gripper point moves, so a step of (d - c/2) / v_max cannot skip past a closer approach
    /// than c/2. Nothing touches the part before the returned time.
    fn start_time(&self, motion: &PalmMotion, closing: &ClosingProfile, part_pose: Pose) -> f64 {
        let clearance = self.params.start_clearance_m as f32;
        let v_max = motion.speed_bound_mps(scene::gripper_reach_m())
            + closing.closing_speed_mps as f32 / 2.0;
        // The constant approach starts 2 m back: farther than any part (1 m) plus the gripper.
        let mut t = motion.search_from_s();
        if matches!(motion, PalmMotion::ConstantApproach { .. }) {
            t = t.min(closing.t1_s - 0.1);
        }
        while t < 0.0 {
            let d = scene::gripper_part_distance(
                &self.part,
                part_pose,
                motion.tcp_pose(t),
                closing.opening_m(t) as f32,
            );
            if d < clearance {
                return t;
            }
            t += f64::from((d - clearance / 2.0) / v_max);
        }
        0.0
    }

    fn run(
        &self,
        motion: &PalmMotion,
        closing: &ClosingProfile,
        offset: PartOffset,
        mut trace: Option<&mut Vec<TraceFrame>>,
    ) -> Result<RolloutOutcome, SimError> {
        self.check_offset(offset)?;
        let p = &self.params;
        let dt = p.dt_s;
        let sc_mps = closing.closing_speed_mps;
        let part_pose = self.part_pose(offset);
        let start_s = self.start_time(motion, closing, part_pose);

        let mut scene = scene::part_world(&self.part, part_pose, p);
        let tcp0 = motion.tcp_pose(start_s);
        let tcp_velocity =
            (motion.tcp_pose(start_s + dt).translation - tcp0.translation) / dt as f32;
        scene::add_gripper(
            &mut scene,
            tcp0,
            tcp_velocity,
            closing.opening_m(start_s) as f32,
            closing.opening_rate_mps(start_s) as f32,
            sc_mps as f32,
            p,
        );

        let grasp_time_s = p.grasp_settle_s;
        let end_s = motion.end_s();
        let corners = self.part.bounding_corners_p();
        let start_pose = part_pose;
        let mut grasp_state: Option<GraspState> = None;
        let mut slip = 0.0f32;
        let mut steps = 0u32;
        let mut t = start_s;
        let mut stopped_early = false;
        let mut struck = false;
        let mut last_rate = closing.opening_rate_mps(start_s);
        loop {
            let t_next = start_s + f64::from(steps + 1) * dt;
            let rate = closing.opening_rate_mps(t);
            if rate != last_rate {
                for j in scene.joints {
                    if let Some(joint) = scene.world.impulse_joints.get_mut(j, true) {
                        joint.data.set_motor_velocity(
                            JointAxis::LinX,
                            rate as f32 / 2.0,
                            scene.motor_damping,
                        );
                    }
                }
                last_rate = rate;
            }
            scene.world.bodies[scene.palm].set_next_kinematic_position(motion.tcp_pose(t_next));
            scene.world.step();
            steps += 1;
            t = t_next;
            let probe = Probe::read(&scene, dt, p.min_contact_force_n);
            if let Some(frames) = trace.as_deref_mut() {
                frames.push(probe.frame(&scene, t));
            }
            if probe.struck_support && !struck {
                struck = true;
                if p.early_stop {
                    stopped_early = true;
                    break;
                }
            }
            match &grasp_state {
                None if t >= grasp_time_s - 1e-9 => {
                    let state = GraspState {
                        grasped: probe
                            .pad_forces_n
                            .iter()
                            .all(|f| *f > p.min_contact_force_n),
                        displacement_m: (probe.part_pose.translation - start_pose.translation)
                            .length(),
                        tilt_rad: tilt(&probe.part_pose),
                        corners_in_palm: corners
                            .map(|c| probe.palm_pose.inverse() * (probe.part_pose * c)),
                    };
                    let stop = !state.grasped && p.early_stop;
                    grasp_state = Some(state);
                    if stop {
                        stopped_early = true;
                        break;
                    }
                }
                Some(state) => {
                    let inv = probe.palm_pose.inverse();
                    for (c, c0) in corners.iter().zip(&state.corners_in_palm) {
                        slip = slip.max((inv * (probe.part_pose * *c) - *c0).length());
                    }
                }
                None => {}
            }
            if t >= end_s - 1e-9 {
                break;
            }
        }

        let last = Probe::read(&scene, dt, p.min_contact_force_n);
        // A strike before the grasp time leaves no grasp state: judge the part where it is now.
        let state = grasp_state.unwrap_or_else(|| GraspState {
            grasped: false,
            displacement_m: (last.part_pose.translation - start_pose.translation).length(),
            tilt_rad: tilt(&last.part_pose),
            corners_in_palm: [Vector::ZERO; 8],
        });
        let held = last.pad_forces_n.iter().all(|f| *f > p.min_contact_force_n);
        let lift = f64::from(last.part_pose.translation.z - start_pose.translation.z);
        let lifted = lift >= p.min_lift_m && last.support_force_n <= p.min_contact_force_n;
        let slip_m = f64::from(slip);
        let outcome = if struck {
            OutcomeKind::Knocked
        } else if state.grasped && held && lifted && !stopped_early {
            if slip_m <= p.slip_threshold_m {
                OutcomeKind::Success
            } else {
                OutcomeKind::Slipped
            }
        } else if state.grasped {
            OutcomeKind::Dropped
        } else if f64::from(state.displacement_m) > p.knock_distance_m
            || f64::from(state.tilt_rad) > p.knock_tilt_rad
        {
            OutcomeKind::Knocked
        } else {
            OutcomeKind::Missed
        };
        Ok(RolloutOutcome {
            success: outcome == OutcomeKind::Success,
            outcome,
            sg_mps: motion.speed_at_t2_mps(),
            sc_mps,
            offset,
            grasped: state.grasped,
            struck_support: struck,
            part_displacement_m: f64::from(state.displacement_m),
            part_tilt_rad: f64::from(state.tilt_rad),
            slip_m,
            lift_m: lift,
            final_gap_m: f64::from(last.opening_m),
            grip_force_n: (last.pad_forces_n[0] + last.pad_forces_n[1]) / 2.0,
            t1_s: closing.t1_s,
            full_closure_s: STROKE_M / sc_mps,
            start_s,
            end_s: t,
            steps,
            stopped_early,
        })
    }
}

fn tilt(pose: &Pose) -> f32 {
    (pose.rotation * Vector::Z)
        .dot(Vector::Z)
        .clamp(-1.0, 1.0)
        .acos()
}

/// The part's state when the grasp is judged (T2 + settle).
struct GraspState {
    grasped: bool,
    displacement_m: f32,
    tilt_rad: f32,
    corners_in_palm: [Vector; 8],
}

/// What is measured after each step.
struct Probe {
    part_pose: Pose,
    palm_pose: Pose,
    opening_m: f32,
    pad_forces_n: [f64; 2],
    support_force_n: f64,
    /// A pad pushes on the table or fixture, or the palm overlaps one.
    struck_support: bool,
}

impl Probe {
    fn read(scene: &Scene, dt: f64, min_force_n: f64) -> Self {
        let np = &scene.world.narrow_phase;
        // Speculative contacts exist well before touching; only an impulse means a push.
        let force = |a: ColliderHandle, b: ColliderHandle| {
            np.contact_pair(a, b)
                .map_or(0.0, |pair| f64::from(pair.total_impulse_magnitude()) / dt)
        };
        let bodies = &scene.world.bodies;
        let colliders = &scene.world.colliders;
        let palm_pose = *bodies[scene.palm].position();
        // A kinematic palm gets no contacts with fixed bodies: test its overlap directly.
        let palm = &colliders[scene.palm_collider];
        let struck_support = scene.supports.iter().any(|s| {
            let support = &colliders[*s];
            scene.pads.iter().any(|pad| force(*pad, *s) > min_force_n)
                || query::intersection_test(
                    palm.position(),
                    palm.shape(),
                    support.position(),
                    support.shape(),
                )
                .is_ok_and(|i| i.intersecting)
        });
        let inv = palm_pose.inverse();
        let y = |h: RigidBodyHandle| (inv * bodies[h].position().translation).y;
        Self {
            part_pose: *bodies[scene.part].position(),
            palm_pose,
            opening_m: y(scene.fingers[0]) - y(scene.fingers[1]),
            pad_forces_n: scene.pads.map(|pad| force(pad, scene.part_collider)),
            support_force_n: scene
                .supports
                .iter()
                .map(|s| force(*s, scene.part_collider))
                .sum(),
            struck_support,
        }
    }

    fn frame(&self, scene: &Scene, t_s: f64) -> TraceFrame {
        let bodies = &scene.world.bodies;
        TraceFrame {
            t_s,
            part: PoseRecord::from(&self.part_pose),
            palm: PoseRecord::from(&self.palm_pose),
            fingers: scene
                .fingers
                .map(|f| PoseRecord::from(bodies[f].position())),
            opening_m: f64::from(self.opening_m),
            pad_forces_n: self.pad_forces_n,
        }
    }
}
