//! The MEKF's 6x6 covariance of (δθ, δb) worked on as its 3x3 blocks: the attitude
//! block `P₁₁`, the cross block `P₁₂` (`P₂₁ = P₁₂ᵀ`) and the bias block `P₂₂`. The state
//! transition `Φ = [[A, −Δt I], [0, I]]` and measurements that see the attitude error
//! only (`H = [H_θ, 0]`) make most of the generic 6x6 products multiplications by zero
//! or by the identity; the block forms below are the same products without them.

use crate::Matrix3;
use nalgebra::SMatrix;

/// The full covariance [rad², rad²/s, rad²/s²].
pub type Mat6 = SMatrix<f64, 6, 6>;

/// The three distinct blocks of a symmetric 6x6 covariance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blocks {
    /// Attitude-error block [rad²].
    pub p11: Matrix3,
    /// Attitude-bias cross block [rad²/s].
    pub p12: Matrix3,
    /// Bias-error block [rad²/s²].
    pub p22: Matrix3,
}

/// `(M + Mᵀ) / 2`.
fn symmetric(m: &Matrix3) -> Matrix3 {
    (m + m.transpose()) * 0.5
}

impl Blocks {
    /// The blocks of `p` (its lower-left block is taken as the transpose of the
    /// upper-right one).
    pub fn of(p: &Mat6) -> Self {
        Self {
            p11: p.fixed_view::<3, 3>(0, 0).into_owned(),
            p12: p.fixed_view::<3, 3>(0, 3).into_owned(),
            p22: p.fixed_view::<3, 3>(3, 3).into_owned(),
        }
    }

    /// The symmetric 6x6 matrix of the blocks, the diagonal blocks symmetrised.
    pub fn matrix(&self) -> Mat6 {
        let mut p = Mat6::zeros();
        p.fixed_view_mut::<3, 3>(0, 0).copy_from(&symmetric(&self.p11));
        p.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.p12);
        p.fixed_view_mut::<3, 3>(3, 0).copy_from(&self.p12.transpose());
        p.fixed_view_mut::<3, 3>(3, 3).copy_from(&symmetric(&self.p22));
        p
    }

    /// `Φ P Φᵀ + Q` with `Φ = [[a, −dt I], [0, I]]` and `Q = [[q11, q12], [q12, q22]]`
    /// (`q12` symmetric): with `M₁ = A P₁₁ − Δt P₁₂ᵀ` and `M₂ = A P₁₂ − Δt P₂₂`,
    /// `P₁₁' = M₁ Aᵀ − Δt M₂ᵀ + Q₁₁`, `P₁₂' = M₂ + Q₁₂`, `P₂₂' = P₂₂ + Q₂₂`.
    pub fn propagate(&self, a: &Matrix3, dt: f64, q: &Blocks) -> Self {
        let m1 = a * self.p11 - self.p12.transpose() * dt;
        let m2 = a * self.p12 - self.p22 * dt;
        Self { p11: m1 * a.transpose() - m2.transpose() * dt + q.p11, p12: m2 + q.p12, p22: self.p22 + q.p22 }
    }

    /// `P Hᵀ` for `H = [h, 0]`: the attitude and bias rows `(P₁₁ hᵀ, P₁₂ᵀ hᵀ)`.
    pub fn times_h_transpose(&self, h: &Matrix3) -> (Matrix3, Matrix3) {
        let ht = h.transpose();
        (self.p11 * ht, self.p12.transpose() * ht)
    }

    /// The Joseph form `(I − K H) P (I − K H)ᵀ + K R Kᵀ` for `H = [h, 0]`, the gain
    /// rows `k1` (attitude) and `k2` (bias) and `R = r I`: with `G₁ = I − K₁ h` and
    /// `G₂ = −K₂ h`, `I − K H = [[G₁, 0], [G₂, I]]`, so
    /// `P₁₁' = G₁ P₁₁ G₁ᵀ + r K₁K₁ᵀ`, `P₁₂' = G₁ (P₁₁ G₂ᵀ + P₁₂) + r K₁K₂ᵀ` and
    /// `P₂₂' = (G₂ P₁₁ + P₁₂ᵀ) G₂ᵀ + G₂ P₁₂ + P₂₂ + r K₂K₂ᵀ`.
    pub fn joseph(&self, h: &Matrix3, k1: &Matrix3, k2: &Matrix3, r: f64) -> Self {
        let g1 = Matrix3::identity() - k1 * h;
        let g2 = -(k2 * h);
        let g2t = g2.transpose();
        let p11_g2t = self.p11 * g2t;
        Self {
            p11: g1 * self.p11 * g1.transpose() + k1 * k1.transpose() * r,
            p12: g1 * (p11_g2t + self.p12) + k1 * k2.transpose() * r,
            p22: g2 * p11_g2t + self.p12.transpose() * g2t + g2 * self.p12 + self.p22 + k2 * k2.transpose() * r,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SMatrix;

    /// A symmetric positive-definite 6x6 matrix with every block populated.
    fn covariance() -> Mat6 {
        let l = Mat6::from_fn(|r, c| if c <= r { 0.1 + 0.03 * (r * 6 + c) as f64 } else { 0.0 });
        l * l.transpose() + Mat6::identity() * 0.01
    }

    fn m3(seed: f64) -> Matrix3 {
        Matrix3::from_fn(|r, c| libm::sin(seed + (r * 3 + c) as f64))
    }

    #[test]
    fn block_propagation_equals_the_full_product() {
        let (p, a, dt) = (covariance(), Matrix3::identity() + m3(1.0) * 0.01, 0.1);
        let q = Blocks {
            p11: Matrix3::identity() * 1e-6,
            p12: Matrix3::identity() * -1e-8,
            p22: Matrix3::identity() * 1e-9,
        };
        let mut phi = Mat6::identity();
        phi.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        phi.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-Matrix3::identity() * dt));
        let full = phi * p * phi.transpose() + q.matrix();
        let blocks = Blocks::of(&p).propagate(&a, dt, &q).matrix();
        assert!((full - blocks).amax() < 1e-14 * full.amax(), "{}", (full - blocks).amax());
    }

    #[test]
    fn block_joseph_form_equals_the_full_product() {
        let (p, h, r) = (covariance(), m3(2.0), 0.3);
        let mut h6 = SMatrix::<f64, 3, 6>::zeros();
        h6.fixed_view_mut::<3, 3>(0, 0).copy_from(&h);
        // Any gain: the Joseph form holds for a suboptimal one too.
        let (k1, k2) = (m3(3.0) * 0.2, m3(4.0) * 0.1);
        let mut k = SMatrix::<f64, 6, 3>::zeros();
        k.fixed_view_mut::<3, 3>(0, 0).copy_from(&k1);
        k.fixed_view_mut::<3, 3>(3, 0).copy_from(&k2);
        let ikh = Mat6::identity() - k * h6;
        let full = ikh * p * ikh.transpose() + k * k.transpose() * r;
        let blocks = Blocks::of(&p).joseph(&h, &k1, &k2, r).matrix();
        assert!((full - blocks).amax() < 1e-13 * full.amax(), "{}", (full - blocks).amax());
        let (u1, u2) = Blocks::of(&p).times_h_transpose(&h);
        let pht = p * h6.transpose();
        assert!(
            (pht.fixed_view::<3, 3>(0, 0) - u1).amax() < 1e-14 && (pht.fixed_view::<3, 3>(3, 0) - u2).amax() < 1e-14
        );
    }
}
