//! The MEKF's 6x6 covariance of (δθ, δb) kept as its three distinct 3x3 blocks: the
//! attitude block `P₁₁`, the cross block `P₁₂` (`P₂₁ = P₁₂ᵀ`) and the bias block `P₂₂`.
//! The state transition `Φ = [[A, −Δt I], [0, I]]` with `A = I − [w×]` (`w = ω Δt`) and
//! measurements that see the attitude error only (`H = [h, 0]`, `h = I` or `[p×]`) make
//! most of the generic 6x6 products multiplications by zero or by the identity; the
//! forms below are the same products without them.
//!
//! `P₁₁` and `P₂₂` are symmetric by construction: their upper triangles are computed and
//! mirrored, so no step can make them drift apart.

use crate::{Matrix3, Vector3};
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

/// The process noise `Q = [[q11 I, q12 I], [q12 I, q22 I]]` of one propagation step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProcessNoise {
    /// Attitude variance added per axis [rad²].
    pub q11: f64,
    /// Attitude-bias covariance added per axis [rad²/s].
    pub q12: f64,
    /// Bias variance added per axis [rad²/s²].
    pub q22: f64,
}

/// The attitude columns `h` of a measurement matrix `H = [h, 0]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sensitivity {
    /// `h = I`: the attitude error itself (a star-tracker quaternion).
    Identity,
    /// `h = [p×]`: a unit direction predicted at `p` in body axes.
    Cross(Vector3),
}

impl Sensitivity {
    /// `h M`.
    fn times(&self, m: &Matrix3) -> Matrix3 {
        match self {
            Self::Identity => *m,
            Self::Cross(p) => cross_columns(p, m),
        }
    }
}

/// `[v×] M`, column by column (18 multiplications instead of 27).
fn cross_columns(v: &Vector3, m: &Matrix3) -> Matrix3 {
    let [c0, c1, c2] = m.data.0.map(Vector3::from);
    Matrix3::from_columns(&[v.cross(&c0), v.cross(&c1), v.cross(&c2)])
}

/// The symmetric matrix with the upper triangle of `m`.
fn symmetric_from_upper(m: &Matrix3) -> Matrix3 {
    Matrix3::new(m.m11, m.m12, m.m13, m.m12, m.m22, m.m23, m.m13, m.m23, m.m33)
}

/// `Bᵀ E` for a product known to be symmetric (`E = D⁻¹ B`): the upper triangle, mirrored.
fn symmetric_product(b: &Matrix3, e: &Matrix3) -> Matrix3 {
    let [b0, b1, b2] = b.data.0.map(Vector3::from);
    let [e0, e1, e2] = e.data.0.map(Vector3::from);
    let (d01, d02, d12) = (b0.dot(&e1), b0.dot(&e2), b1.dot(&e2));
    Matrix3::new(b0.dot(&e0), d01, d02, d01, b1.dot(&e1), d12, d02, d12, b2.dot(&e2))
}

/// `S = L D Lᵀ` of a symmetric positive-definite 3x3 matrix, `L` unit lower triangular:
/// the solve of the innovation covariance without an inverse or a square root (each
/// square root is a soft-float call on the single-precision flight target).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ldl {
    l10: f64,
    l20: f64,
    l21: f64,
    /// `D⁻¹`.
    d_inv: Vector3,
}

impl Ldl {
    /// Factors the lower triangle of `s`; `None` unless every pivot is positive and
    /// finite (`s` positive definite).
    fn of(s: &Matrix3) -> Option<Self> {
        let pivot = |d: f64| (d > 0.0 && d.is_finite()).then(|| 1.0 / d);
        let i0 = pivot(s.m11)?;
        let (l10, l20) = (s.m21 * i0, s.m31 * i0);
        let i1 = pivot(s.m22 - l10 * s.m21)?;
        let t21 = s.m32 - l20 * s.m21;
        let l21 = t21 * i1;
        let i2 = pivot(s.m33 - l20 * s.m31 - l21 * t21)?;
        Some(Self { l10, l20, l21, d_inv: Vector3::new(i0, i1, i2) })
    }

    /// `L⁻¹ v` (forward substitution).
    fn forward(&self, v: &Vector3) -> Vector3 {
        let y1 = v.y - self.l10 * v.x;
        Vector3::new(v.x, y1, v.z - self.l20 * v.x - self.l21 * y1)
    }

    /// `L⁻¹ M`, column by column.
    fn forward_columns(&self, m: &Matrix3) -> Matrix3 {
        let [c0, c1, c2] = m.data.0.map(Vector3::from);
        Matrix3::from_columns(&[self.forward(&c0), self.forward(&c1), self.forward(&c2)])
    }

    /// `D⁻¹ M`: the rows of `m` scaled (each column times `D⁻¹` element by element).
    fn scale_rows(&self, m: &Matrix3) -> Matrix3 {
        let d = self.d_inv;
        Matrix3::from_columns(&[d, d, d]).component_mul(m)
    }
}

/// A measurement `H = [h, 0]`, `R = r I` set against the covariance: with
/// `S = h P₁₁ hᵀ + R = L D Lᵀ`, `B₁ = L⁻¹ h P₁₁` and `B₂ = L⁻¹ h P₁₂`, the gain is
/// `K = P Hᵀ S⁻¹ = [B₁ᵀ; B₂ᵀ] D⁻¹ L⁻¹` and `K S Kᵀ = [B₁ᵀ; B₂ᵀ] D⁻¹ [B₁, B₂]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    factor: Ldl,
    b1: Matrix3,
    b2: Matrix3,
}

impl Measurement {
    /// The whitened innovation `y = L⁻¹ z` of the innovation `z`.
    pub fn whiten(&self, innovation: &Vector3) -> Vector3 {
        self.factor.forward(innovation)
    }

    /// The normalised innovation squared `zᵀ S⁻¹ z = yᵀ D⁻¹ y` of a whitened innovation.
    pub fn nis(&self, whitened: &Vector3) -> f64 {
        whitened.component_mul(whitened).dot(&self.factor.d_inv)
    }

    /// The state correction `K z = [B₁ᵀ; B₂ᵀ] D⁻¹ y` (attitude \[rad\], bias [rad/s]).
    pub fn correction(&self, whitened: &Vector3) -> (Vector3, Vector3) {
        let w = whitened.component_mul(&self.factor.d_inv);
        (self.b1.tr_mul(&w), self.b2.tr_mul(&w))
    }
}

impl Blocks {
    /// `diag(a I, b I)`: uncorrelated attitude variance `a` and bias variance `b`.
    pub fn diagonal(a: f64, b: f64) -> Self {
        Self { p11: Matrix3::from_diagonal_element(a), p12: Matrix3::zeros(), p22: Matrix3::from_diagonal_element(b) }
    }

    /// The symmetric 6x6 matrix of the blocks.
    pub fn matrix(&self) -> Mat6 {
        let mut p = Mat6::zeros();
        p.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.p11);
        p.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.p12);
        p.fixed_view_mut::<3, 3>(3, 0).copy_from(&self.p12.transpose());
        p.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.p22);
        p
    }

    /// `P ← Φ P Φᵀ + Q` with `Φ = [[A, −Δt I], [0, I]]`, `A = I − [w×]` for the rotation
    /// `w = ω Δt` \[rad\] of the step: with `M₁ = A P₁₁ − Δt P₁₂ᵀ` and
    /// `M₂ = A P₁₂ − Δt P₂₂`, `P₁₁' = M₁ Aᵀ − Δt M₂ + Q₁₁`, `P₁₂' = M₂ + Q₁₂`,
    /// `P₂₂' = P₂₂ + Q₂₂`. `A M = M − [w×] M` costs 18 multiplications.
    pub fn propagate(&mut self, w: &Vector3, dt: f64, q: &ProcessNoise) {
        let a_times = |m: &Matrix3| m - cross_columns(w, m);
        let m1 = a_times(&self.p11) - self.p12.transpose() * dt;
        let m2 = a_times(&self.p12) - self.p22 * dt;
        // M₁ Aᵀ = (A M₁ᵀ)ᵀ.
        let p11 = a_times(&m1.transpose()).transpose() - m2 * dt;
        self.p11 = symmetric_from_upper(&p11) + Matrix3::from_diagonal_element(q.q11);
        self.p12 = m2 + Matrix3::from_diagonal_element(q.q12);
        self.p22 += Matrix3::from_diagonal_element(q.q22);
    }

    /// Sets the measurement `H = [h, 0]`, `R = r I` against the covariance; `None` when
    /// the innovation covariance is not positive definite (a non-finite covariance).
    pub fn measure(&self, h: &Sensitivity, r: f64) -> Option<Measurement> {
        let (a1, a2) = (h.times(&self.p11), h.times(&self.p12));
        // h P₁₁ hᵀ = h (h P₁₁)ᵀ (P₁₁ symmetric); only its lower triangle is read.
        let s = h.times(&a1.transpose()) + Matrix3::from_diagonal_element(r);
        let factor = Ldl::of(&s)?;
        Some(Measurement { factor, b1: factor.forward_columns(&a1), b2: factor.forward_columns(&a2) })
    }

    /// The update with the optimal gain of `m`, `P ← P − K S Kᵀ`:
    /// `P₁₁ −= B₁ᵀ D⁻¹ B₁`, `P₁₂ −= B₁ᵀ D⁻¹ B₂`, `P₂₂ −= B₂ᵀ D⁻¹ B₂`.
    ///
    /// With the optimal gain `K = P Hᵀ S⁻¹` this equals the Joseph form
    /// `(I − K H) P (I − K H)ᵀ + K R Kᵀ` exactly, and the exact result is the Schur
    /// complement of `S` in the joint covariance of (δx, z), positive definite for a
    /// positive-definite `P` and `R`. The diagonal blocks are symmetric by
    /// construction; the subtraction's rounding is relative to `P`, so the result stays
    /// positive definite while the update shrinks no variance by more than about 10¹²
    /// (a 5 arcsec star tracker against a prior of 1 rad shrinks it by 2·10⁹).
    pub fn update(&mut self, m: &Measurement) {
        let (e1, e2) = (m.factor.scale_rows(&m.b1), m.factor.scale_rows(&m.b2));
        self.p11 -= symmetric_product(&m.b1, &e1);
        self.p12 -= m.b1.tr_mul(&e2);
        self.p22 -= symmetric_product(&m.b2, &e2);
    }
}

/// The filter's update before the block solve, kept as the oracle of the tests: the
/// gain through the 3x3 inverse of `S` and the Joseph form of the covariance.
#[cfg(test)]
pub mod joseph {
    use super::{Blocks, Matrix3, Vector3};

    /// The Joseph-form update for `H = [h, 0]`, `R = r I` and the innovation `z`:
    /// the covariance, the correction (attitude, bias) and the NIS, or `None` for a
    /// singular `S`.
    pub fn update(p: &Blocks, h: &Matrix3, z: &Vector3, r: f64) -> Option<(Blocks, Vector3, Vector3, f64)> {
        let (u1, u2) = times_h_transpose(p, h);
        let s_inv = (h * u1 + Matrix3::identity() * r).try_inverse()?;
        let nis = (z.transpose() * s_inv * z).x;
        let (k1, k2) = (u1 * s_inv, u2 * s_inv);
        Some((joseph(p, h, &k1, &k2, r), k1 * z, k2 * z, nis))
    }

    /// `P Hᵀ` for `H = [h, 0]`: the attitude and bias rows `(P₁₁ hᵀ, P₁₂ᵀ hᵀ)`.
    pub fn times_h_transpose(p: &Blocks, h: &Matrix3) -> (Matrix3, Matrix3) {
        let ht = h.transpose();
        (p.p11 * ht, p.p12.transpose() * ht)
    }

    /// The Joseph form `(I − K H) P (I − K H)ᵀ + K R Kᵀ` for `H = [h, 0]`, the gain
    /// rows `k1` (attitude) and `k2` (bias) and `R = r I`: with `G₁ = I − K₁ h` and
    /// `G₂ = −K₂ h`, `I − K H = [[G₁, 0], [G₂, I]]`, so
    /// `P₁₁' = G₁ P₁₁ G₁ᵀ + r K₁K₁ᵀ`, `P₁₂' = G₁ (P₁₁ G₂ᵀ + P₁₂) + r K₁K₂ᵀ` and
    /// `P₂₂' = (G₂ P₁₁ + P₁₂ᵀ) G₂ᵀ + G₂ P₁₂ + P₂₂ + r K₂K₂ᵀ` (diagonal blocks symmetrised).
    pub fn joseph(p: &Blocks, h: &Matrix3, k1: &Matrix3, k2: &Matrix3, r: f64) -> Blocks {
        let g1 = Matrix3::identity() - k1 * h;
        let g2 = -(k2 * h);
        let g2t = g2.transpose();
        let p11_g2t = p.p11 * g2t;
        let p11 = g1 * p.p11 * g1.transpose() + k1 * k1.transpose() * r;
        let p22 = g2 * p11_g2t + p.p12.transpose() * g2t + g2 * p.p12 + p.p22 + k2 * k2.transpose() * r;
        Blocks {
            p11: (p11 + p11.transpose()) * 0.5,
            p12: g1 * (p11_g2t + p.p12) + k1 * k2.transpose() * r,
            p22: (p22 + p22.transpose()) * 0.5,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::skew;
    use nalgebra::SMatrix;

    /// A symmetric positive-definite 6x6 matrix with every block populated.
    fn covariance() -> Mat6 {
        let l = Mat6::from_fn(|r, c| if c <= r { 0.1 + 0.03 * (r * 6 + c) as f64 } else { 0.0 });
        l * l.transpose() + Mat6::identity() * 0.01
    }

    fn blocks(p: &Mat6) -> Blocks {
        Blocks {
            p11: p.fixed_view::<3, 3>(0, 0).into_owned(),
            p12: p.fixed_view::<3, 3>(0, 3).into_owned(),
            p22: p.fixed_view::<3, 3>(3, 3).into_owned(),
        }
    }

    fn m3(seed: f64) -> Matrix3 {
        Matrix3::from_fn(|r, c| libm::sin(seed + (r * 3 + c) as f64))
    }

    #[test]
    fn block_propagation_equals_the_full_product() {
        let (p, w, dt) = (covariance(), Vector3::new(0.01, -0.02, 0.005), 0.1);
        let q = ProcessNoise { q11: 1e-6, q12: -1e-8, q22: 1e-9 };
        let mut phi = Mat6::identity();
        phi.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() - skew(&w)));
        phi.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-Matrix3::identity() * dt));
        let mut q6 = Mat6::from_diagonal(&SVector6::new(q.q11, q.q11, q.q11, q.q22, q.q22, q.q22));
        q6.fixed_view_mut::<3, 3>(0, 3).fill_diagonal(q.q12);
        q6.fixed_view_mut::<3, 3>(3, 0).fill_diagonal(q.q12);
        let full = phi * p * phi.transpose() + q6;
        let mut b = blocks(&p);
        b.propagate(&w, dt, &q);
        let m = b.matrix();
        assert!((full - m).amax() < 1e-14 * full.amax(), "{}", (full - m).amax());
        assert_eq!(m, m.transpose());
    }

    type SVector6 = nalgebra::SVector<f64, 6>;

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
        let b = joseph::joseph(&blocks(&p), &h, &k1, &k2, r).matrix();
        assert!((full - b).amax() < 1e-13 * full.amax(), "{}", (full - b).amax());
        let (u1, u2) = joseph::times_h_transpose(&blocks(&p), &h);
        let pht = p * h6.transpose();
        assert!(
            (pht.fixed_view::<3, 3>(0, 0) - u1).amax() < 1e-14 && (pht.fixed_view::<3, 3>(3, 0) - u2).amax() < 1e-14
        );
    }

    #[test]
    fn ldl_solves_and_rejects_indefinite_matrices() {
        let s = Matrix3::new(4.0, 1.0, 0.5, 1.0, 3.0, -0.2, 0.5, -0.2, 2.0);
        let f = Ldl::of(&s).unwrap();
        let z = Vector3::new(0.3, -1.0, 2.0);
        let y = f.forward(&z);
        let nis = y.component_mul(&y).dot(&f.d_inv);
        let exact = (z.transpose() * s.try_inverse().unwrap() * z).x;
        assert!((nis - exact).abs() < 1e-15 * exact);
        assert!(Ldl::of(&Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0)).is_none());
        assert!(Ldl::of(&(Matrix3::identity() * f64::NAN)).is_none());
    }
}
