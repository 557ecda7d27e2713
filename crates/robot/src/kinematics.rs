use nalgebra::{Isometry3, Matrix3, RealField, Vector3};

use crate::frame::Frame;
use crate::model::{JointAxis, RobotModel};
use crate::{JointVector, PointJacobian, TcpJacobian, DOF};

/// Scratch space and results of one kinematics evaluation in scalar `T`.
///
/// Model constants are converted to `T` once, here, so the hot path does no conversion and no
/// allocation. Results stay readable until the next call.
#[derive(Clone, Debug)]
pub struct KinematicsData<T: RealField + Copy> {
    origins: [Frame<T>; DOF],
    origin_kinds: [OriginKind; DOF],
    axes: [Option<Vector3<T>>; DOF],
    tcp_offset: Frame<T>,
    link_offsets: Vec<(Option<usize>, Frame<T>)>,
    /// Frame of each movable joint after its motion (the frame of its child link).
    pub joint_frames: [Frame<T>; DOF],
    /// Each joint's axis in the world frame.
    pub joint_axes: [Vector3<T>; DOF],
    /// TCP pose in the world frame.
    pub tcp: Frame<T>,
    /// Geometric TCP Jacobian (world frame, linear rows first); filled by
    /// [`RobotModel::tcp_pose_and_jacobian`].
    pub jacobian: TcpJacobian<T>,
    /// Pose of every link in [`RobotModel::links`] order; filled by
    /// [`RobotModel::forward_kinematics`].
    pub link_frames: Vec<Frame<T>>,
}

impl<T: RealField + Copy> KinematicsData<T> {
    pub(crate) fn new(model: &RobotModel) -> Self {
        let origins = std::array::from_fn(|i| Frame::from_f64(&model.chain[i].origin));
        let origin_kinds = std::array::from_fn(|i| {
            let o = &model.chain[i].origin;
            match (
                o.rotation == Matrix3::identity(),
                o.translation == Vector3::zeros(),
            ) {
                (true, true) => OriginKind::Identity,
                (true, false) => OriginKind::Translation,
                _ => OriginKind::General,
            }
        });
        let axes = std::array::from_fn(|i| match model.chain[i].axis {
            JointAxis::Z => None,
            JointAxis::General(a) => Some(a.map(nalgebra::convert)),
        });
        let link_offsets = model
            .links()
            .iter()
            .map(|l| (l.parent_joint, Frame::from_f64(&l.offset)))
            .collect::<Vec<_>>();
        Self {
            origins,
            origin_kinds,
            axes,
            tcp_offset: Frame::from_f64(&model.tcp_offset),
            link_frames: vec![Frame::identity(); link_offsets.len()],
            link_offsets,
            joint_frames: [Frame::identity(); DOF],
            joint_axes: [Vector3::zeros(); DOF],
            tcp: Frame::identity(),
            jacobian: TcpJacobian::zeros(),
        }
    }
}

/// Most joint origins of a DH chain are pure translations (or nothing): skipping the 3x3
/// products for them is a third of the cost of a call.
#[derive(Clone, Copy, Debug)]
enum OriginKind {
    Identity,
    Translation,
    General,
}

/// Rotation by `angle` about unit `axis` (Rodrigues).
fn axis_angle<T: RealField + Copy>(axis: &Vector3<T>, angle: T) -> Matrix3<T> {
    let (s, c) = angle.sin_cos();
    let k = axis.cross_matrix();
    Matrix3::identity() + k * s + k * k * (T::one() - c)
}

impl RobotModel {
    /// Joint frames and TCP pose only (no Jacobian, no link frames): what sphere distances
    /// need, cheaper than [`Self::forward_kinematics`].
    #[inline]
    pub fn joint_frames<T: RealField + Copy>(
        &self,
        q: &JointVector<T>,
        data: &mut KinematicsData<T>,
    ) {
        let mut parent = Frame::<T>::identity();
        for i in 0..DOF {
            let pre = match data.origin_kinds[i] {
                OriginKind::Identity => parent,
                OriginKind::Translation => Frame {
                    rotation: parent.rotation,
                    translation: parent.rotation * data.origins[i].translation + parent.translation,
                },
                OriginKind::General => parent.compose(&data.origins[i]),
            };
            let prismatic = self.chain[i].prismatic;
            let frame = match (&data.axes[i], prismatic) {
                (None, false) => {
                    let (s, c) = q[i].sin_cos();
                    let r = &pre.rotation;
                    let c0 = r.column(0) * c + r.column(1) * s;
                    let c1 = r.column(1) * c - r.column(0) * s;
                    data.joint_axes[i] = r.column(2).into_owned();
                    Frame {
                        rotation: Matrix3::from_columns(&[c0, c1, r.column(2).into_owned()]),
                        translation: pre.translation,
                    }
                }
                (None, true) => {
                    let axis = pre.rotation.column(2).into_owned();
                    data.joint_axes[i] = axis;
                    Frame {
                        rotation: pre.rotation,
                        translation: pre.translation + axis * q[i],
                    }
                }
                (Some(a), false) => {
                    data.joint_axes[i] = pre.rotation * a;
                    Frame {
                        rotation: pre.rotation * axis_angle(a, q[i]),
                        translation: pre.translation,
                    }
                }
                (Some(a), true) => {
                    let axis = pre.rotation * a;
                    data.joint_axes[i] = axis;
                    Frame {
                        rotation: pre.rotation,
                        translation: pre.translation + axis * q[i],
                    }
                }
            };
            data.joint_frames[i] = frame;
            parent = frame;
        }
        data.tcp = parent.compose(&data.tcp_offset);
    }

    /// TCP pose and the 6x9 geometric Jacobian, written into `data.tcp` and `data.jacobian`.
    pub fn tcp_pose_and_jacobian<T: RealField + Copy>(
        &self,
        q: &JointVector<T>,
        data: &mut KinematicsData<T>,
    ) {
        self.joint_frames(q, data);
        let p = data.tcp.translation;
        for i in 0..DOF {
            let z = data.joint_axes[i];
            let (lin, ang) = if self.chain[i].prismatic {
                (z, Vector3::zeros())
            } else {
                (z.cross(&(p - data.joint_frames[i].translation)), z)
            };
            data.jacobian.fixed_view_mut::<3, 1>(0, i).copy_from(&lin);
            data.jacobian.fixed_view_mut::<3, 1>(3, i).copy_from(&ang);
        }
    }

    /// Every link frame (and the TCP), written into `data.link_frames` and `data.tcp`.
    pub fn forward_kinematics<T: RealField + Copy>(
        &self,
        q: &JointVector<T>,
        data: &mut KinematicsData<T>,
    ) {
        self.joint_frames(q, data);
        for (out, (parent, offset)) in data.link_frames.iter_mut().zip(&data.link_offsets) {
            *out = match parent {
                Some(j) => data.joint_frames[*j].compose(offset),
                None => *offset,
            };
        }
    }

    /// Linear Jacobian of a world point rigidly attached to the frame of movable joint
    /// `joint`, from the joint frames of the last kinematics call on `data`.
    pub fn point_jacobian<T: RealField + Copy>(
        &self,
        data: &KinematicsData<T>,
        joint: usize,
        point_world: &Vector3<T>,
    ) -> PointJacobian<T> {
        let mut jac = PointJacobian::zeros();
        for i in 0..=joint {
            let z = data.joint_axes[i];
            let col = if self.chain[i].prismatic {
                z
            } else {
                z.cross(&(point_world - data.joint_frames[i].translation))
            };
            jac.fixed_view_mut::<3, 1>(0, i).copy_from(&col);
        }
        jac
    }

    /// TCP pose for `f64` joint values (allocates its scratch; use the data form in loops).
    pub fn tcp_pose(&self, q: &JointVector<f64>) -> Isometry3<f64> {
        let mut data = self.data::<f64>();
        self.joint_frames(q, &mut data);
        data.tcp.to_isometry()
    }
}
