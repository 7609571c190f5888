//! Euler-angle error law, Sidi Eqs. 7.2.1-7.2.2, for a selectable Euler sequence.

use super::error_law::{ErrorGeometry, ErrorLaw};
use super::{ErrorLawConfig, LawOutput, RateInput, error_matrix, euler_axis_error};
use crate::Vector3;
use crate::attitude::{EulerAngles, EulerSequence, Quaternion, wrap_pi};
use crate::error::ConfigError;

/// Configuration of the Euler-angle law.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EulerAngleLawConfig {
    /// Gains, feed-forward and limits shared with the other laws.
    pub law: ErrorLawConfig,
    /// Sequence the measured and commanded angles are given in. The §7.2.5 comparison
    /// used θ→φ→ψ ([`EulerSequence::S213`], singular at φ = ±90°).
    pub sequence: EulerSequence,
}

/// Euler-angle law, Sidi Eq. 7.2.2 with the stabilising rate sign and body-rate damping:
/// `T = K ∘ (φ_E, θ_E, ψ_E) − K_d ∘ ω_BR` (+ feed-forward), each angle error wrapped into
/// (−π, π]. Valid for small angles only (§7.2.1); large commands make it oscillate
/// (§7.2.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerAngleLaw {
    core: ErrorLaw,
    sequence: EulerSequence,
}

impl EulerAngleLaw {
    /// Builds the law.
    ///
    /// # Errors
    /// See [`ErrorLawConfig::validate`].
    pub fn try_new(config: EulerAngleLawConfig) -> Result<Self, ConfigError> {
        Ok(Self { core: ErrorLaw::try_new(config.law)?, sequence: config.sequence })
    }

    /// The configuration shared with the other laws.
    pub fn config(&self) -> &ErrorLawConfig {
        self.core.config()
    }

    /// The Euler sequence of the angles.
    pub fn sequence(&self) -> EulerSequence {
        self.sequence
    }

    /// The angles of `q` (reference -> body) in this law's sequence.
    pub fn angles_of(&self, q: &Quaternion) -> EulerAngles {
        EulerAngles::from_dcm(&q.dcm(), self.sequence)
    }

    /// One step from the measured angles and the commanded angles (both in the law's
    /// sequence, from the same reference frame) \[rad\]. Non-finite input holds the last
    /// output.
    pub fn step(&mut self, state: &EulerAngles, command: &EulerAngles, rates: &RateInput) -> LawOutput {
        let error = Vector3::new(
            wrap_pi(command.roll - state.roll),
            wrap_pi(command.pitch - state.pitch),
            wrap_pi(command.yaw - state.yaw),
        );
        let (body, target) = (state.dcm(self.sequence), command.dcm(self.sequence));
        let m = error_matrix(&body, &target);
        let (_, angle) = euler_axis_error(&m);
        self.core.step(&ErrorGeometry { error, angle, body_from_ref: body.0, target_from_body: m }, rates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::laws::FeedForward;

    crate::laws::error_law::fixtures::shared_law_tests!(
        EulerAngleLaw,
        make(config) { EulerAngleLaw::try_new(EulerAngleLawConfig { law: config, sequence: EulerSequence::S213 }) },
        step_q(law, state, target, rates) { let (s, t) = (law.angles_of(state), law.angles_of(target)); law.step(&s, &t, rates) },
        non_finite(law) { law.step(&EulerAngles::new(0.0, f64::NAN, 0.0), &EulerAngles::default(), &RateInput::default()) }
    );

    #[test]
    fn angle_errors_wrap_the_short_way() {
        let law = EulerAngleLawConfig { law: fixtures::config(FeedForward::None, None), sequence: EulerSequence::S213 };
        let mut law = EulerAngleLaw::try_new(law).unwrap();
        let state = EulerAngles::new(0.0, 0.0, 179f64.to_radians());
        let command = EulerAngles::new(0.0, 0.0, -179f64.to_radians());
        let out = law.step(&state, &command, &RateInput::default());
        assert!((out.error.z - 2f64.to_radians()).abs() < 1e-12);
        assert!(out.torque.z > 0.0);
    }

    #[test]
    fn every_sequence_gives_the_same_small_angle_torque() {
        let command = EulerAngles::new(0.01, -0.02, 0.015);
        let torques = EulerSequence::ALL.map(|sequence| {
            let law = EulerAngleLawConfig { law: fixtures::config(FeedForward::None, None), sequence };
            EulerAngleLaw::try_new(law).unwrap().step(&EulerAngles::default(), &command, &RateInput::default()).torque
        });
        assert!(torques.iter().all(|t| (t - torques[0]).amax() < 1e-12));
        assert!((torques[0] - Vector3::new(10.0, -10.0, 10.5)).amax() < 1e-12);
    }
}
