use nalgebra::{Isometry3, SMatrix};
pub struct TcpJacobian {
    pub pose: Isometry3<f64>,
    pub jacobian: SMatrix<f64, 6, 9>,
}
#[derive(Clone)]
pub struct Kinematics;
impl Kinematics {
    pub fn tcp_pose_and_jacobian(&self, _q: &[f64; 9]) -> TcpJacobian {
        TcpJacobian {
            pose: Isometry3::identity(),
            jacobian: SMatrix::zeros(),
        }
    }
    pub fn tcp_pose(&self, _q: &[f64; 9]) -> Isometry3<f64> {
        Isometry3::identity()
    }
}
