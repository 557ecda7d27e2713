use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Matrix3, RealField, Rotation3, Vector3};

use crate::frame::Frame;
use crate::kinematics::KinematicsData;
use crate::{RobotError, DOF};

/// The built-in robot, shipped as an editable file in `assets/robots/`.
const BUILTIN_URDF: &str = include_str!("../../../assets/robots/mobile_ur5.urdf");
/// Name the TCP link must have in any URDF given to movegrasp.
pub const TCP_LINK: &str = "gripper_tcp";

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    Prismatic,
    Revolute,
    /// A revolute joint without position limits (the base heading).
    Continuous,
}

/// What a user of the model needs to know about one degree of freedom.
#[derive(Clone, Debug, serde::Serialize)]
pub struct JointInfo {
    pub name: String,
    pub kind: JointKind,
    /// Lower position limit (m or rad); `-inf` for a continuous joint.
    pub lower: f64,
    /// Upper position limit (m or rad); `+inf` for a continuous joint.
    pub upper: f64,
    /// Rate limit (m/s or rad/s).
    pub velocity_limit: f64,
}

/// A link and where it sits: rigidly attached to the frame of movable joint `parent_joint`
/// (`None`: fixed to the world) at `offset`.
#[derive(Clone, Debug)]
pub struct LinkInfo {
    pub name: String,
    pub parent_joint: Option<usize>,
    pub offset: Frame<f64>,
}

/// Which way a joint moves, with a fast path for the z axis that every revolute joint here uses.
#[derive(Clone, Copy, Debug)]
pub(crate) enum JointAxis {
    Z,
    General(Vector3<f64>),
}

/// One movable joint of the serial chain: the fixed transform from the previous movable joint's
/// frame (fixed joints in between are folded in), then motion along or about `axis`.
#[derive(Clone, Debug)]
pub(crate) struct ChainJoint {
    pub origin: Frame<f64>,
    pub axis: JointAxis,
    pub prismatic: bool,
}

/// The immutable kinematic model: a serial chain of exactly [`DOF`] movable joints from the world
/// to the TCP, plus every link's attachment for collision geometry.
#[derive(Clone, Debug)]
pub struct RobotModel {
    name: String,
    joints: Vec<JointInfo>,
    pub(crate) chain: Vec<ChainJoint>,
    pub(crate) tcp_offset: Frame<f64>,
    links: Vec<LinkInfo>,
}

fn urdf_frame(pose: &urdf_rs::Pose) -> Frame<f64> {
    let [r, p, y] = pose.rpy.0;
    Frame {
        rotation: *Rotation3::from_euler_angles(r, p, y).matrix(),
        translation: Vector3::from(pose.xyz.0),
    }
}

impl RobotModel {
    /// The built-in mobile UR5 (`assets/robots/mobile_ur5.urdf`).
    pub fn builtin() -> Self {
        Self::from_urdf_str(BUILTIN_URDF).expect("the built-in URDF is valid (tested)")
    }

    pub fn from_urdf_file(path: &Path) -> Result<Self, RobotError> {
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::from_urdf_str(&text)
    }

    pub fn from_urdf_str(xml: &str) -> Result<Self, RobotError> {
        let urdf = urdf_rs::read_from_string(xml).map_err(|e| RobotError::Urdf(e.to_string()))?;
        Self::from_urdf(&urdf)
    }

    fn from_urdf(urdf: &urdf_rs::Robot) -> Result<Self, RobotError> {
        let declared: HashMap<&str, ()> =
            urdf.links.iter().map(|l| (l.name.as_str(), ())).collect();
        // child link -> joint index
        let mut parent_of: HashMap<&str, usize> = HashMap::new();
        for (i, j) in urdf.joints.iter().enumerate() {
            for link in [&j.parent.link, &j.child.link] {
                if !declared.contains_key(link.as_str()) {
                    return Err(RobotError::MissingLink {
                        joint: j.name.clone(),
                        link: link.clone(),
                    });
                }
            }
            if let Some(&first) = parent_of.get(j.child.link.as_str()) {
                return Err(RobotError::TwoParents {
                    link: j.child.link.clone(),
                    first: urdf.joints[first].name.clone(),
                    second: j.name.clone(),
                });
            }
            parent_of.insert(j.child.link.as_str(), i);
        }
        if !declared.contains_key(TCP_LINK) {
            return Err(RobotError::NoTcpLink(TCP_LINK.into()));
        }

        // Walk from the TCP up to the root: the joints on the way, root first.
        let mut path = Vec::new();
        let mut link = TCP_LINK;
        while let Some(&j) = parent_of.get(link) {
            if path.len() > urdf.joints.len() {
                return Err(RobotError::Urdf(format!(
                    "joint cycle through link `{link}`"
                )));
            }
            path.push(j);
            link = urdf.joints[j].parent.link.as_str();
        }
        let root = link.to_owned();
        path.reverse();
        let on_path: Vec<bool> = {
            let mut v = vec![false; urdf.joints.len()];
            path.iter().for_each(|&j| v[j] = true);
            v
        };
        for (i, j) in urdf.joints.iter().enumerate() {
            if !on_path[i] && j.joint_type != urdf_rs::JointType::Fixed {
                return Err(RobotError::BranchJoint {
                    joint: j.name.clone(),
                });
            }
        }

        let mut joints = Vec::new();
        let mut chain = Vec::new();
        let mut pending = Frame::identity();
        // link name -> (parent movable joint, offset from that joint's frame)
        let mut placed: HashMap<String, (Option<usize>, Frame<f64>)> = HashMap::new();
        placed.insert(root.clone(), (None, Frame::identity()));
        for &ji in &path {
            let j = &urdf.joints[ji];
            let origin = urdf_frame(&j.origin);
            match j.joint_type {
                urdf_rs::JointType::Fixed => {
                    pending = pending.compose(&origin);
                    placed.insert(j.child.link.clone(), (chain.len().checked_sub(1), pending));
                }
                urdf_rs::JointType::Revolute
                | urdf_rs::JointType::Continuous
                | urdf_rs::JointType::Prismatic => {
                    let info = joint_info(j)?;
                    let axis = Vector3::from(j.axis.xyz.0);
                    let axis = axis / axis.norm();
                    let axis = if (axis - Vector3::z()).norm() < 1e-12 && !j.joint_type.eq(&urdf_rs::JointType::Prismatic) {
                        JointAxis::Z
                    } else {
                        JointAxis::General(axis)
                    };
                    chain.push(ChainJoint {
                        origin: pending.compose(&origin),
                        axis,
                        prismatic: info.kind == JointKind::Prismatic,
                    });
                    joints.push(info);
                    pending = Frame::identity();
                    placed.insert(j.child.link.clone(), (Some(chain.len() - 1), Frame::identity()));
                }
                ref other => {
                    return Err(RobotError::BadJoint {
                        joint: j.name.clone(),
                        problem: format!("type {other:?} is not supported (revolute, continuous, prismatic or fixed)"),
                    })
                }
            }
        }
        if joints.len() != DOF {
            return Err(RobotError::WrongDof {
                root,
                tcp: TCP_LINK.into(),
                found: joints.len(),
                names: joints
                    .iter()
                    .map(|j| j.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        check_planar_base(&chain, &joints)?;

        // Links off the path hang from fixed joints; place them once their parent is placed.
        let mut remaining: Vec<usize> = (0..urdf.joints.len()).filter(|&i| !on_path[i]).collect();
        while !remaining.is_empty() {
            let before = remaining.len();
            remaining.retain(|&i| {
                let j = &urdf.joints[i];
                match placed.get(&j.parent.link).copied() {
                    Some((parent, offset)) => {
                        placed.insert(
                            j.child.link.clone(),
                            (parent, offset.compose(&urdf_frame(&j.origin))),
                        );
                        false
                    }
                    None => true,
                }
            });
            if remaining.len() == before {
                let j = &urdf.joints[remaining[0]];
                return Err(RobotError::Urdf(format!(
                    "link `{}` (joint `{}`) is not connected to the root `{root}`",
                    j.child.link, j.name
                )));
            }
        }
        let links = urdf
            .links
            .iter()
            .filter_map(|l| {
                placed.get(&l.name).map(|&(parent_joint, offset)| LinkInfo {
                    name: l.name.clone(),
                    parent_joint,
                    offset,
                })
            })
            .collect::<Vec<_>>();
        let tcp_offset = pending;
        Ok(Self {
            name: urdf.name.clone(),
            joints,
            chain,
            tcp_offset,
            links,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The nine degrees of freedom in [`crate::JointVector`] order.
    pub fn joints(&self) -> &[JointInfo] {
        &self.joints
    }

    /// Every link of the URDF that is connected to the chain.
    pub fn links(&self) -> &[LinkInfo] {
        &self.links
    }

    pub fn link(&self, name: &str) -> Option<&LinkInfo> {
        self.links.iter().find(|l| l.name == name)
    }

    /// Pose of the arm's base (`arm_base_link`) in the base frame; the grasping area is a region
    /// of this point's positions.
    pub fn arm_mount(&self) -> Frame<f64> {
        // The first arm joint's origin holds the fixed transform from base_link (folded in).
        self.chain[crate::ARM_START].origin
    }

    /// Fresh scratch space for kinematics in scalar `T`; reuse it across calls.
    pub fn data<T: RealField + Copy>(&self) -> KinematicsData<T> {
        KinematicsData::new(self)
    }
}

fn joint_info(j: &urdf_rs::Joint) -> Result<JointInfo, RobotError> {
    let bad = |problem: String| RobotError::BadJoint {
        joint: j.name.clone(),
        problem,
    };
    let axis = j.axis.xyz.0;
    let norm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    if !norm.is_finite() || norm < 1e-9 {
        return Err(bad(format!("<axis xyz> {axis:?} is not a direction")));
    }
    let lim = &j.limit;
    if !(lim.velocity.is_finite() && lim.velocity > 0.0) {
        return Err(bad(format!(
            "<limit velocity> is {} but must be a positive rate",
            lim.velocity
        )));
    }
    let (kind, lower, upper) = match j.joint_type {
        urdf_rs::JointType::Continuous => (JointKind::Continuous, f64::NEG_INFINITY, f64::INFINITY),
        urdf_rs::JointType::Revolute => (JointKind::Revolute, lim.lower, lim.upper),
        _ => (JointKind::Prismatic, lim.lower, lim.upper),
    };
    if kind != JointKind::Continuous && !(lower.is_finite() && upper.is_finite() && lower < upper) {
        return Err(bad(format!(
            "<limit lower upper> = ({lower}, {upper}) must be finite with lower < upper"
        )));
    }
    Ok(JointInfo {
        name: j.name.clone(),
        kind,
        lower,
        upper,
        velocity_limit: lim.velocity,
    })
}

/// The planner's non-holonomic base model needs joints 0-2 to be world x, world y and the heading.
fn check_planar_base(chain: &[ChainJoint], joints: &[JointInfo]) -> Result<(), RobotError> {
    let expect = [
        (true, Vector3::x(), "a prismatic joint along world x"),
        (true, Vector3::y(), "a prismatic joint along world y"),
        (
            false,
            Vector3::z(),
            "a revolute or continuous joint about world z",
        ),
    ];
    let mut rotation = Matrix3::identity();
    for (i, (prismatic, axis, what)) in expect.iter().enumerate() {
        let cj = &chain[i];
        rotation *= cj.origin.rotation;
        let world_axis = rotation
            * match cj.axis {
                JointAxis::Z => Vector3::z(),
                JointAxis::General(a) => a,
            };
        let origin_ok = i == 0 || cj.origin.translation.norm() < 1e-12;
        if cj.prismatic != *prismatic || (world_axis - axis).norm() > 1e-9 || !origin_ok {
            return Err(RobotError::BadJoint {
                joint: joints[i].name.clone(),
                problem: format!("movable joint {i} of the chain must be {what} (the mobile base)"),
            });
        }
    }
    Ok(())
}
