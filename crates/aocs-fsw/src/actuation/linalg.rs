//! Small dense linear algebra for actuator allocation: a guarded 3x3 inverse and the
//! minimum-norm right pseudo-inverse `A⁺ = Aᵀ (A Aᵀ)⁻¹` of a 3 x N matrix
//! (Sidi Eqs. 7.3.19-7.3.26, Eq. 9.5.2).
//!
//! Computed once at construction, never inside a `step`.

use crate::Matrix3;
use nalgebra::SMatrix;

/// Smallest accepted `|det(M)| / (‖M‖_F / √3)³` for a 3x3 matrix to count as invertible
/// (dimensionless). Equals 1 for a multiple of the identity; a value of 1e-9 means a
/// condition number beyond about 1e9 is rejected as singular.
pub const SINGULARITY_TOLERANCE: f64 = 1e-9;

/// Inverse of a 3x3 matrix by its adjugate, or `None` when it is singular or
/// ill-conditioned relative to [`SINGULARITY_TOLERANCE`] or not finite.
pub fn inverse3(m: &Matrix3) -> Option<Matrix3> {
    let cof = Matrix3::new(
        m.m22 * m.m33 - m.m23 * m.m32,
        m.m23 * m.m31 - m.m21 * m.m33,
        m.m21 * m.m32 - m.m22 * m.m31,
        m.m13 * m.m32 - m.m12 * m.m33,
        m.m11 * m.m33 - m.m13 * m.m31,
        m.m12 * m.m31 - m.m11 * m.m32,
        m.m12 * m.m23 - m.m13 * m.m22,
        m.m13 * m.m21 - m.m11 * m.m23,
        m.m11 * m.m22 - m.m12 * m.m21,
    );
    let det = m.m11 * cof.m11 + m.m12 * cof.m12 + m.m13 * cof.m13;
    let scale = m.norm() / libm::sqrt(3.0);
    let well_conditioned = libm::fabs(det) > SINGULARITY_TOLERANCE * scale * scale * scale;
    (det.is_finite() && scale > 0.0 && well_conditioned).then(|| cof.transpose() / det)
}

/// Minimum-norm right pseudo-inverse `A⁺ = Aᵀ (A Aᵀ)⁻¹` of a 3 x N matrix
/// (Sidi Eq. 7.3.26 in general form): `x = A⁺ b` solves `A x = b` with the smallest
/// `‖x‖₂`. Zero columns (unused or failed actuators) give zero rows. `None` when
/// `A` does not have rank 3 (some body axis cannot be torqued).
pub fn right_pseudo_inverse<const N: usize>(a: &SMatrix<f64, 3, N>) -> Option<SMatrix<f64, N, 3>> {
    inverse3(&(a * a.transpose())).map(|g| a.transpose() * g)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse3_inverts_and_rejects_singular() {
        let m = Matrix3::new(2.0, 1.0, 0.0, -1.0, 3.0, 0.5, 0.2, 0.0, 1.5);
        let inv = inverse3(&m).unwrap();
        assert!((m * inv - Matrix3::identity()).abs().max() < 1e-14);
        let rank2 = Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0);
        assert!(inverse3(&rank2).is_none());
        assert!(inverse3(&Matrix3::zeros()).is_none());
        assert!(inverse3(&(Matrix3::identity() * f64::NAN)).is_none());
    }
}
