use nalgebra::{Isometry3, Matrix3, RealField, Rotation3, Translation3, UnitQuaternion, Vector3};

/// A rigid transform as rotation matrix and translation. Matrices rather than quaternions because
/// the chain composes and reads axes far more often than it interpolates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame<T: RealField + Copy> {
    pub rotation: Matrix3<T>,
    pub translation: Vector3<T>,
}

impl<T: RealField + Copy> Frame<T> {
    pub fn identity() -> Self {
        Self {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// `self * other`: `other` expressed in `self`'s parent.
    #[inline]
    pub fn compose(&self, other: &Frame<T>) -> Frame<T> {
        Frame {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    #[inline]
    pub fn transform_point(&self, p: &Vector3<T>) -> Vector3<T> {
        self.rotation * p + self.translation
    }

    /// Converts an `f64` frame into this scalar (dual numbers get zero derivative parts).
    pub fn from_f64(f: &Frame<f64>) -> Self {
        Frame {
            rotation: f.rotation.map(nalgebra::convert),
            translation: f.translation.map(nalgebra::convert),
        }
    }
}

impl Frame<f64> {
    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        Frame {
            rotation: *iso.rotation.to_rotation_matrix().matrix(),
            translation: iso.translation.vector,
        }
    }

    pub fn to_isometry(&self) -> Isometry3<f64> {
        let rotation =
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(self.rotation));
        Isometry3::from_parts(Translation3::from(self.translation), rotation)
    }
}
