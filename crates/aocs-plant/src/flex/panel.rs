//! Flexible solar panels as lumped masses on massless beams (Sidi §10.2.2-10.2.3).

use nalgebra::{DMatrix, DVector, Vector3};

use super::appendage::AppendageConfig;
use crate::error::{PlantConfigError, Problem, non_negative, positive, unit3};

/// Two symmetric panels, each a set of lumped masses `masses` [kg] at arms `arms` [m] from
/// the rotation axis, deflecting normal to the panel with the per-panel stiffness matrix
/// `stiffness` [N/m] and damping matrix `damping` [N s/m]; the deflections bend the panels
/// about the body axis `axis_body`. The generalised coordinate `u_k` is the (equal)
/// deflection of mass k on both panels, so with `m = diag(masses)` and `x = arms`
/// (Sidi Eqs. 10.2.14/15 and 10.2.24/26, in the sign convention of 10.2.15, notes T39):
/// `M = 2 m`, `K = 2 stiffness`, `D = 2 damping`, `C_body = C_mode = 2 axis (m x)^T`.
/// The rigid body's inertia about `axis_body` must include the panels' `2 sum m x^2`.
///
/// # Errors
/// Mismatched lengths, non-positive masses or arms, a zero axis.
pub fn panel_pair(
    masses: &[f64],
    arms: &[f64],
    stiffness: DMatrix<f64>,
    damping: DMatrix<f64>,
    axis_body: &Vector3<f64>,
) -> Result<AppendageConfig, PlantConfigError> {
    let n = masses.len();
    if arms.len() != n {
        return Err(PlantConfigError::new("arms", Problem::WrongLength));
    }
    for (i, (&m, &x)) in masses.iter().zip(arms).enumerate() {
        positive("masses", m).map_err(|e| e.at(i))?;
        positive("arms", x).map_err(|e| e.at(i))?;
    }
    let axis = unit3("axis_body", axis_body)?;
    let moments = DVector::from_iterator(n, masses.iter().zip(arms).map(|(m, x)| 2.0 * m * x));
    let coupling = DMatrix::from_fn(3, n, |r, c| axis[r] * moments[c]);
    Ok(AppendageConfig {
        mass: DMatrix::from_diagonal(&DVector::from_iterator(n, masses.iter().map(|m| 2.0 * m))),
        damping: damping * 2.0,
        stiffness: stiffness * 2.0,
        coupling_body: coupling.clone(),
        coupling_mode: coupling,
        stiffness_body: DMatrix::zeros(3, n),
        modal_force: DVector::zeros(n),
        initial_displacement: DVector::zeros(n),
        initial_velocity: DVector::zeros(n),
    })
}

/// The one-mass panel pair of Sidi §10.2.2: mass `m` [kg] per panel at arm `arm` [m],
/// spring `k` [N/m] and damper `kd` [N s/m] per panel, bending about `axis_body`.
///
/// # Errors
/// As [`panel_pair`], or a negative stiffness or damping.
pub fn one_mass_panel_pair(
    m: f64,
    arm: f64,
    k: f64,
    kd: f64,
    axis_body: &Vector3<f64>,
) -> Result<AppendageConfig, PlantConfigError> {
    non_negative("k", k)?;
    non_negative("kd", kd)?;
    panel_pair(&[m], &[arm], DMatrix::from_element(1, 1, k), DMatrix::from_element(1, 1, kd), axis_body)
}

/// Stiffness matrix of a massless cantilever of flexural rigidity `ei` [N m^2] and length
/// `length` [m] with masses at L/2 and L, Sidi Eq. 10.2.23:
/// `K = 48 EI / (7 L^3) [[16, -5], [-5, 2]]` (the inverse of the flexibility matrix 10.2.22).
pub fn cantilever_two_mass_stiffness(ei: f64, length: f64) -> DMatrix<f64> {
    DMatrix::from_row_slice(2, 2, &[16.0, -5.0, -5.0, 2.0]) * (48.0 * ei / (7.0 * length.powi(3)))
}

/// The one-mass panel's coupled (body-plus-panel) mode, Sidi Eq. 10.2.16: frequency
/// `sigma_S = sigma sqrt(J/J0)` [rad/s] and damping ratio `xi_S = xi sqrt(J/J0)`, for
/// panel mass `m` [kg], arm `arm` [m], spring `k` [N/m], damper `kd` [N s/m] and the
/// total inertia `j` [kg m^2] (`J0 = J - 2 m L^2`).
pub fn one_mass_panel_mode(m: f64, arm: f64, k: f64, kd: f64, j: f64) -> (f64, f64) {
    let j0 = j - 2.0 * m * arm * arm;
    let sigma = (k / m).sqrt();
    let xi = kd / (2.0 * (k * m).sqrt());
    let ratio = (j / j0).sqrt();
    (sigma * ratio, xi * ratio)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sidi_example_10_2_1_panel_mode_frequency_and_damping() {
        // m = 20 kg at L = sqrt(2) m (J_p = 40, J = 800, notes T38), sigma = 4 rad/s,
        // xi = 0.003: k = 320 N/m, K_d = 0.48 N s/m; sigma_S = 4.2164, xi_S = 0.0031623.
        let (m, l): (f64, f64) = (20.0, 2f64.sqrt());
        let k = m * 16.0;
        let kd = 2.0 * 0.003 * (k * m).sqrt();
        assert!((k - 320.0).abs() < 1e-12 && (kd - 0.48).abs() < 1e-12);
        let (sigma_s, xi_s) = one_mass_panel_mode(m, l, k, kd, 800.0);
        assert!((sigma_s / 4.2164 - 1.0).abs() < 1e-4, "{sigma_s}");
        assert!((xi_s / 0.0031623 - 1.0).abs() < 1e-4, "{xi_s}");
    }

    #[test]
    fn cantilever_stiffness_inverts_the_flexibility_matrix_of_eq_10_2_22() {
        let (ei, l): (f64, f64) = (350.0, 3.0);
        let y = DMatrix::from_row_slice(2, 2, &[2.0, 5.0, 5.0, 16.0]) * (l.powi(3) / (48.0 * ei));
        let product = cantilever_two_mass_stiffness(ei, l) * y;
        assert!((product - DMatrix::identity(2, 2)).amax() < 1e-12);
    }
}
