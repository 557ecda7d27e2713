//! Builds the rapier world of one rollout: table, optional fixture, part, kinematic palm and two
//! force-limited fingers on prismatic joints.

use rapier3d::parry::query;
use rapier3d::parry::shape::{Cuboid, Shape};
use rapier3d::prelude::*;

use crate::gripper::{
    PAD_LENGTH_M, PAD_THICKNESS_M, PAD_WIDTH_M, PALM_GAP_M, PALM_SIZE_M, STROKE_M,
};
use crate::params::SimParams;
use crate::part::PartModel;

const STATIC_GROUP: Group = Group::GROUP_1;
const PART_GROUP: Group = Group::GROUP_2;
const GRIPPER_GROUP: Group = Group::GROUP_3;
/// The table slab: large and 50 mm thick.
const TABLE_HALF_EXTENTS_M: [f32; 3] = [1.0, 1.0, 0.025];

/// Handles into the world of one rollout.
pub(crate) struct Scene {
    pub world: PhysicsWorld,
    pub part: RigidBodyHandle,
    pub part_collider: ColliderHandle,
    pub supports: Vec<ColliderHandle>,
    pub palm: RigidBodyHandle,
    pub palm_collider: ColliderHandle,
    /// +y finger first.
    pub fingers: [RigidBodyHandle; 2],
    pub pads: [ColliderHandle; 2],
    pub joints: [ImpulseJointHandle; 2],
    /// Damping of the finger velocity motors: grip force at stall / finger speed.
    pub motor_damping: f32,
}

/// Direction of each finger's travel when opening, in G: +y finger first.
pub(crate) const FINGER_SIDES: [f32; 2] = [1.0, -1.0];

pub(crate) fn integration_parameters(params: &SimParams) -> IntegrationParameters {
    let mut ip = IntegrationParameters {
        dt: params.dt_s as f32,
        num_solver_iterations: params.solver_iterations,
        length_unit: params.length_unit_m as f32,
        // Recycled contact points stay put while bodies slide up to 5 length units: a moving
        // gripper then pushes on stale points and knocks parts it should grasp.
        contact_recycling: false,
        ..IntegrationParameters::default()
    };
    ip.contact_softness.natural_frequency = params.contact_frequency_hz as f32;
    ip.static_contact_softness.natural_frequency = params.static_contact_frequency_hz as f32;
    ip
}

/// The part and its supports in a world of their own (no gripper).
pub(crate) fn part_world(part: &PartModel, part_pose: Pose, params: &SimParams) -> Scene {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, 0.0, -9.81);
    world.integration_parameters = integration_parameters(params);
    let static_groups = InteractionGroups::new(
        STATIC_GROUP,
        PART_GROUP | GRIPPER_GROUP,
        InteractionTestMode::And,
    );
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let table_top = -part.support_height_m() as f32;
    let [hx, hy, hz] = TABLE_HALF_EXTENTS_M;
    let table = world.insert_collider(
        ColliderBuilder::cuboid(hx, hy, hz)
            .translation(Vector::new(0.0, 0.0, table_top - hz))
            .collision_groups(static_groups),
        Some(ground),
    );
    let mut supports = vec![table];
    if let Some(h) = part.fixture_half_extents_m {
        let pose = part_pose * Pose::translation(0.0, 0.0, -h[2] as f32);
        supports.push(
            world.insert_collider(
                ColliderBuilder::cuboid(h[0] as f32, h[1] as f32, h[2] as f32)
                    .position(pose)
                    .collision_groups(static_groups),
                Some(ground),
            ),
        );
    }
    let part_body = world.insert_body(RigidBodyBuilder::dynamic().pose(part_pose).can_sleep(false));
    let part_collider = world.insert_collider(
        ColliderBuilder::new(part.shape.clone())
            .position(part.shape_pose_p)
            .mass(part.mass_kg as f32)
            .friction(part.friction as f32)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .collision_groups(InteractionGroups::new(
                PART_GROUP,
                Group::ALL,
                InteractionTestMode::And,
            )),
        Some(part_body),
    );
    Scene {
        world,
        part: part_body,
        part_collider,
        supports,
        palm: RigidBodyHandle::invalid(),
        palm_collider: ColliderHandle::invalid(),
        fingers: [RigidBodyHandle::invalid(); 2],
        pads: [ColliderHandle::invalid(); 2],
        joints: [ImpulseJointHandle::invalid(); 2],
        motor_damping: 0.0,
    }
}

/// Palm collider shape and its pose in G.
pub(crate) fn palm_shape() -> (Cuboid, Pose) {
    let [x, y, z] = PALM_SIZE_M.map(|v| v as f32 / 2.0);
    let centre_z = -(PAD_LENGTH_M / 2.0 + PALM_GAP_M) as f32 - z;
    (
        Cuboid::new(Vector::new(x, y, z)),
        Pose::translation(0.0, 0.0, centre_z),
    )
}

/// Distance from the TCP to the farthest point of the gripper (m): the palm's far corner.
pub(crate) fn gripper_reach_m() -> f32 {
    let (palm, pose) = palm_shape();
    (pose.translation.abs() + palm.half_extents).length()
}

/// Pad collider shape and its pose in its finger's frame (origin at the inner face centre).
pub(crate) fn pad_shape(side: f32) -> (Cuboid, Pose) {
    let half = Vector::new(
        PAD_WIDTH_M as f32 / 2.0,
        PAD_THICKNESS_M as f32 / 2.0,
        PAD_LENGTH_M as f32 / 2.0,
    );
    (
        Cuboid::new(half),
        Pose::translation(0.0, side * half.y, 0.0),
    )
}

/// Pose of a finger frame in G for a given opening.
pub(crate) fn finger_in_tcp(side: f32, opening_m: f32) -> Pose {
    Pose::translation(0.0, side * opening_m / 2.0, 0.0)
}

/// Adds the gripper: the palm at `tcp_pose` moving at `tcp_velocity`, fingers at `opening_m`
/// opening at `opening_rate_mps`.
pub(crate) fn add_gripper(
    scene: &mut Scene,
    tcp_pose: Pose,
    tcp_velocity: Vector,
    opening_m: f32,
    opening_rate_mps: f32,
    closing_speed_mps: f32,
    params: &SimParams,
) {
    let world = &mut scene.world;
    let groups = InteractionGroups::new(
        GRIPPER_GROUP,
        STATIC_GROUP | PART_GROUP,
        InteractionTestMode::And,
    );
    let palm = world.insert_body(
        RigidBodyBuilder::kinematic_position_based()
            .pose(tcp_pose)
            .linvel(tcp_velocity),
    );
    let (palm_cuboid, palm_pose) = palm_shape();
    let palm_collider = world.insert_collider(
        ColliderBuilder::new(SharedShape::new(palm_cuboid))
            .position(palm_pose)
            .collision_groups(groups),
        Some(palm),
    );
    // A force-based velocity motor with damping F / v_finger pushes with exactly F at stall and
    // yields when a finger strikes the part; a stiff motor would saturate both fingers and let
    // the pair drift sideways.
    let finger_speed = closing_speed_mps / 2.0;
    let damping = params.grip_force_n as f32 / finger_speed;
    let mut fingers = [RigidBodyHandle::invalid(); 2];
    let mut pads = [ColliderHandle::invalid(); 2];
    let mut joints = [ImpulseJointHandle::invalid(); 2];
    for (i, side) in FINGER_SIDES.into_iter().enumerate() {
        let axis = tcp_pose.rotation * Vector::Y * side;
        let finger = world.insert_body(
            RigidBodyBuilder::dynamic()
                .pose(tcp_pose * finger_in_tcp(side, opening_m))
                .linvel(tcp_velocity + axis * (opening_rate_mps / 2.0))
                .gravity_scale(0.0)
                .can_sleep(false),
        );
        let (pad_cuboid, pad_pose) = pad_shape(side);
        pads[i] = world.insert_collider(
            ColliderBuilder::new(SharedShape::new(pad_cuboid))
                .position(pad_pose)
                .mass(params.finger_mass_kg as f32)
                .friction(params.pad_friction as f32)
                .collision_groups(groups),
            Some(finger),
        );
        let joint = PrismaticJointBuilder::new(Vector::Y * side)
            .limits([0.0, STROKE_M as f32 / 2.0])
            .motor_model(MotorModel::ForceBased)
            .motor_velocity(opening_rate_mps / 2.0, damping)
            .motor_max_force(2.0 * params.grip_force_n as f32);
        joints[i] = world.insert_impulse_joint(palm, finger, joint);
        fingers[i] = finger;
    }
    scene.palm = palm;
    scene.palm_collider = palm_collider;
    scene.fingers = fingers;
    scene.pads = pads;
    scene.joints = joints;
    scene.motor_damping = damping;
}

/// Smallest distance between the gripper (palm and pads at `tcp_pose`, `opening_m`) and the part
/// with its fixture at `part_pose` (m); 0 when they overlap.
pub(crate) fn gripper_part_distance(
    part: &PartModel,
    part_pose: Pose,
    tcp_pose: Pose,
    opening_m: f32,
) -> f32 {
    let mut targets: Vec<(Pose, Box<dyn Shape>)> = vec![(
        part_pose * part.shape_pose_p,
        part.shape.as_ref().clone_dyn(),
    )];
    if let Some(h) = part.fixture_half_extents_m {
        targets.push((
            part_pose * Pose::translation(0.0, 0.0, -h[2] as f32),
            Box::new(Cuboid::new(Vector::new(
                h[0] as f32,
                h[1] as f32,
                h[2] as f32,
            ))),
        ));
    }
    let (palm_cuboid, palm_pose) = palm_shape();
    let mut gripper: Vec<(Pose, Cuboid)> = vec![(tcp_pose * palm_pose, palm_cuboid)];
    for side in FINGER_SIDES {
        let (pad, pad_pose) = pad_shape(side);
        gripper.push((tcp_pose * finger_in_tcp(side, opening_m) * pad_pose, pad));
    }
    let mut best = f32::INFINITY;
    for (gp, gs) in &gripper {
        for (tp, ts) in &targets {
            // An unsupported pair cannot be proven apart: treat it as touching.
            let d = query::distance(gp, gs, tp, ts.as_ref()).map_or(0.0, |s| s.distance);
            best = best.min(d);
        }
    }
    best
}
