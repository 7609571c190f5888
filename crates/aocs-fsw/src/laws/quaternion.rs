//! Quaternion error law, Sidi Eqs. 7.2.13-7.2.15.

use super::attitude_law::quaternion_geometry;
use super::error_law::ErrorLaw;
use super::{ErrorLawConfig, LawOutput, RateInput};
use crate::attitude::Quaternion;
use crate::error::ConfigError;

/// Quaternion error law, Sidi Eq. 7.2.15 with the stabilising rate sign:
/// `T_i = 2 K_i q_iE q_4E − K_di ω_i` (+ feed-forward), with `q_E = q_S⁻¹ q_T`
/// (Eq. 7.2.13). `2 q_vec q4 = e sin α` is the same for `q_E` and `−q_E`, so the law
/// does not unwind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuaternionLaw {
    core: ErrorLaw,
}

impl QuaternionLaw {
    /// Builds the law.
    ///
    /// # Errors
    /// See [`ErrorLawConfig::validate`].
    pub fn try_new(config: ErrorLawConfig) -> Result<Self, ConfigError> {
        Ok(Self { core: ErrorLaw::try_new(config)? })
    }

    /// The configuration.
    pub fn config(&self) -> &ErrorLawConfig {
        self.core.config()
    }

    /// One step from the spacecraft quaternion `q_S` and the target quaternion `q_T`
    /// (both from the same reference frame; normalised here). A zero or non-finite
    /// quaternion or rate holds the last output.
    pub fn step(&mut self, state: &Quaternion, target: &Quaternion, rates: &RateInput) -> LawOutput {
        let Some(geometry) = quaternion_geometry(state, target) else {
            return self.core.hold();
        };
        self.core.step(&geometry, rates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vector3;
    use crate::attitude::propagate;
    use crate::laws::{FeedForward, LawStatus};

    crate::laws::error_law::fixtures::shared_law_tests!(
        QuaternionLaw,
        make(config) { QuaternionLaw::try_new(config) },
        step_q(law, state, target, rates) { law.step(state, target, rates) },
        non_finite(law) { law.step(&Quaternion::new(f64::NAN, 0.0, 0.0, 1.0), &Quaternion::IDENTITY, &RateInput::default()) }
    );

    #[test]
    fn zero_quaternion_is_held() {
        let mut law = QuaternionLaw::try_new(fixtures::config(FeedForward::None, None)).unwrap();
        let out = law.step(&Quaternion::new(0.0, 0.0, 0.0, 0.0), &Quaternion::IDENTITY, &RateInput::default());
        assert_eq!(out.status, LawStatus::HeldNonFinite);
    }

    /// Closed loop on a decoupled rigid body (I ω̇ = T), a 170 deg slew; with the state
    /// quaternion's sign flipped every step the torques must be identical.
    #[test]
    fn quaternion_law_does_not_unwind_with_the_state_sign_flipped_every_step() {
        let inertia = Vector3::new(1000.0, 500.0, 700.0);
        let target = Quaternion::from_axis_angle(&Vector3::new(1.0, 2.0, -0.5), 170f64.to_radians());
        let run = |flip: bool| {
            let mut law = QuaternionLaw::try_new(fixtures::config(FeedForward::None, None)).unwrap();
            let (mut q, mut w) = (Quaternion::IDENTITY, Vector3::zeros());
            let mut torques = std::vec::Vec::new();
            for k in 0..2000 {
                let shown = if flip && k % 2 == 1 { -q } else { q };
                let t = law.step(&shown, &target, &RateInput::inertial(w)).torque;
                torques.push(t);
                q = propagate(&q, &w, 0.01);
                w += t.component_div(&inertia) * 0.01;
            }
            (torques, q)
        };
        let (plain, q_end) = run(false);
        let (flipped, _) = run(true);
        let worst = plain.iter().zip(&flipped).map(|(a, b)| (a - b).amax()).fold(0.0, f64::max);
        assert!(worst < 1e-9, "torques differ by {worst}");
        assert!(q_end.error_to(&target).angle() < 1e-3, "the slew converged the short way");
    }
}
