//! Euler angles and the six three-axis sequences of Sidi §A.3.

use super::{Dcm, wrap_pi};
use crate::Matrix3;

/// Roll φ about X_B, pitch θ about Y_B, yaw ψ about Z_B \[rad\] (Sidi §4.7.2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EulerAngles {
    /// Roll φ about X_B \[rad\].
    pub roll: f64,
    /// Pitch θ about Y_B \[rad\].
    pub pitch: f64,
    /// Yaw ψ about Z_B \[rad\].
    pub yaw: f64,
}

/// A three-distinct-axis rotation sequence, named by its axes in the order applied
/// (1 = X, 2 = Y, 3 = Z): `S321` is yaw, then pitch, then roll, `A_321 = A_φ A_θ A_ψ`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum EulerSequence {
    /// φ→θ→ψ, `A_123` (Eq. A.3.11).
    S123,
    /// φ→ψ→θ, `A_132` (Eq. A.3.10, with the (2,2) typo fixed).
    S132,
    /// θ→φ→ψ, `A_213` (Eq. A.3.9); the sequence of the §7.2.5 comparison.
    S213,
    /// θ→ψ→φ, `A_231` (Eq. A.3.8).
    S231,
    /// ψ→φ→θ, `A_312` (Eq. A.3.12).
    S312,
    /// ψ→θ→φ, `A_321` (Eqs. A.3.6-A.3.7).
    S321,
}

impl EulerSequence {
    /// All six sequences.
    pub const ALL: [EulerSequence; 6] = [Self::S123, Self::S132, Self::S213, Self::S231, Self::S312, Self::S321];

    /// The name: the axes in the order applied, `"321"` for [`Self::S321`].
    pub const fn name(self) -> &'static str {
        match self {
            Self::S123 => "123",
            Self::S132 => "132",
            Self::S213 => "213",
            Self::S231 => "231",
            Self::S312 => "312",
            Self::S321 => "321",
        }
    }

    /// The axes in the order applied (0 = X, 1 = Y, 2 = Z).
    pub const fn axes(self) -> [usize; 3] {
        match self {
            Self::S123 => [0, 1, 2],
            Self::S132 => [0, 2, 1],
            Self::S213 => [1, 0, 2],
            Self::S231 => [1, 2, 0],
            Self::S312 => [2, 0, 1],
            Self::S321 => [2, 1, 0],
        }
    }

    /// +1 for the cyclic sequences (123, 231, 312), -1 for the others.
    const fn parity(self) -> f64 {
        match self {
            Self::S123 | Self::S231 | Self::S312 => 1.0,
            Self::S132 | Self::S213 | Self::S321 => -1.0,
        }
    }
}

/// Elementary passive rotation about body axis `axis` (0 = X, 1 = Y, 2 = Z) by `angle`
/// [rad]: `A_φ`, `A_θ`, `A_ψ` of Eqs. A.3.2-A.3.4.
pub(crate) fn elementary(axis: usize, angle: f64) -> Matrix3 {
    let (s, c) = libm::sincos(angle);
    match axis {
        0 => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c),
        1 => Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c),
        _ => Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

impl EulerAngles {
    /// Builds the angles \[rad\].
    pub const fn new(roll: f64, pitch: f64, yaw: f64) -> Self {
        Self { roll, pitch, yaw }
    }

    /// `[roll, pitch, yaw]` indexed by body axis.
    const fn by_axis(&self) -> [f64; 3] {
        [self.roll, self.pitch, self.yaw]
    }

    /// The DCM of the sequence: the product of the elementary rotations, the first one
    /// applied on the right (Eqs. A.3.6-A.3.12).
    pub fn dcm(&self, sequence: EulerSequence) -> Dcm {
        let angles = self.by_axis();
        let m = sequence
            .axes()
            .iter()
            .fold(Matrix3::identity(), |acc, &axis| elementary(axis, angles.get(axis).copied().unwrap_or(0.0)) * acc);
        Dcm(m)
    }

    /// Angles of `sequence` that reproduce `dcm` (middle angle in [-π/2, π/2], the
    /// others in (-π, π]).
    ///
    /// At the singularity (middle angle ±90°, e.g. θ = ±90° for 3-2-1) only the sum or
    /// difference of the first and last angles is defined: the first angle is returned
    /// as 0 and the last carries the whole rotation, so `dcm()` of the result still
    /// reproduces the matrix.
    pub fn from_dcm(dcm: &Dcm, sequence: EulerSequence) -> Self {
        let [i, j, k] = sequence.axes();
        let e = sequence.parity();
        let a = |r: usize, c: usize| dcm.0.get((r, c)).copied().unwrap_or(0.0);
        // A = R_k(γ) R_j(β) R_i(α) with α applied first: a_ki = e sin β,
        // a_kj = -e sin α cos β, a_kk = cos α cos β, a_ji = -e sin γ cos β, a_ii = cos γ cos β.
        let sin_mid = (e * a(k, i)).clamp(-1.0, 1.0);
        let mid = libm::asin(sin_mid);
        let cos_mid = libm::sqrt(libm::fmax(1.0 - sin_mid * sin_mid, 0.0));
        let (first, last) = if cos_mid > 1e-12 {
            (libm::atan2(-e * a(k, j), a(k, k)), libm::atan2(-e * a(j, i), a(i, i)))
        } else {
            (0.0, libm::atan2(e * a(i, j), a(j, j)))
        };
        let mut angles = [0.0; 3];
        for (slot, value) in [(i, first), (j, mid), (k, last)] {
            if let Some(x) = angles.get_mut(slot) {
                *x = wrap_pi(value);
            }
        }
        let [roll, pitch, yaw] = angles;
        Self { roll, pitch, yaw }
    }
}
