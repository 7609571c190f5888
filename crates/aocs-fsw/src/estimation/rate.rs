//! Body-rate estimation without rate sensors from successive attitude measurements,
//! Sidi §7.2.6 (Eqs. 7.2.16-7.2.20), through a noise filter of configured bandwidth.

use crate::Vector3;
use crate::attitude::{Quaternion, body_rate_from_derivative};
use crate::error::{ConfigError, positive};

/// Configuration of a [`RateEstimator`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RateEstimatorConfig {
    /// Filter bandwidth ω_f [rad/s], > 0: the differentiated rate passes two cascaded
    /// first-order low-pass stages with corner ω_f (a critically damped second-order
    /// filter of natural frequency ω_f). Choose it to suit the attitude loops (Sidi
    /// §7.2.6, after Eq. 7.2.20).
    pub bandwidth: f64,
    /// Longest accepted interval between measurements \[s\], > 0; a longer gap restarts.
    pub max_gap: f64,
}

/// State of the estimate (explicit discriminants for telemetry).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(u8)]
pub enum RateStatus {
    /// The filtered rate is valid.
    Valid = 0,
    /// First measurement after construction or a restart: no rate yet (zero output).
    #[default]
    Initialising = 1,
    /// `dt <= 0` or `dt > max_gap`: the filter restarted from this measurement (the last
    /// rate is held).
    Restarted = 2,
    /// The measurement or `dt` was not finite (or the quaternion zero): the last output
    /// is held and the state kept.
    HeldNonFinite = 3,
}

/// One estimate, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RateEstimate {
    /// Filtered body rate relative to the frame the quaternion is referred to [rad/s].
    pub rate: Vector3,
    /// Unfiltered rate of Eq. 7.2.20 from the last two measurements [rad/s].
    pub raw: Vector3,
    /// Estimate status.
    pub status: RateStatus,
}

/// Rate from successive quaternions: `ω = 2 [Q(q)]ᵀ q̇` (Eq. 7.2.20) with
/// `q̇ = (q_k − q_{k−1})/dt` at the normalised mid-point `q`, then low-pass filtered.
/// Measurements are normalised and made sign-continuous first (a sign flip would
/// otherwise be a rate spike).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateEstimator {
    config: RateEstimatorConfig,
    previous: Option<Quaternion>,
    /// Outputs of the two filter stages; `None` until the first raw rate.
    stages: Option<(Vector3, Vector3)>,
    last: RateEstimate,
}

impl RateEstimator {
    /// Builds the estimator.
    ///
    /// # Errors
    /// `bandwidth` or `max_gap` not finite and > 0.
    pub fn try_new(config: RateEstimatorConfig) -> Result<Self, ConfigError> {
        positive("bandwidth", config.bandwidth)?;
        positive("max_gap", config.max_gap)?;
        Ok(Self { config, previous: None, stages: None, last: RateEstimate::default() })
    }

    /// The configuration.
    pub const fn config(&self) -> &RateEstimatorConfig {
        &self.config
    }

    /// Forgets the measurement history; the next step initialises.
    pub fn reset(&mut self) {
        self.previous = None;
        self.stages = None;
        self.last = RateEstimate::default();
    }

    /// Starts the noise filter from `rate` [rad/s] (known from another estimate) if it
    /// has no state, so that a hand-over to this estimate does not begin with the
    /// transient of a single raw difference: the next valid step filters from `rate`.
    pub fn seed(&mut self, rate: &Vector3) {
        if self.stages.is_none() && rate.iter().all(|x| x.is_finite()) {
            self.stages = Some((*rate, *rate));
        }
    }

    /// Processes the measured quaternion `measured` taken `dt` \[s\] after the previous one.
    pub fn step(&mut self, measured: &Quaternion, dt: f64) -> RateEstimate {
        let q = match measured.try_normalize() {
            Some(q) if dt.is_finite() => q,
            _ => {
                self.last.status = RateStatus::HeldNonFinite;
                return self.last;
            }
        };
        let Some(previous) = self.previous else {
            self.previous = Some(q);
            self.last.status = RateStatus::Initialising;
            return self.last;
        };
        let q = q.continuous_with(&previous);
        self.previous = Some(q);
        if !(dt > 0.0 && dt <= self.config.max_gap) {
            self.stages = None;
            self.last.status = RateStatus::Restarted;
            return self.last;
        }
        let raw = raw_rate(&previous, &q, dt);
        let alpha = 1.0 - libm::exp(-self.config.bandwidth * dt);
        let (s1, s2) = match self.stages {
            Some((s1, s2)) => {
                let s1 = s1 + (raw - s1) * alpha;
                (s1, s2 + (s1 - s2) * alpha)
            }
            None => (raw, raw),
        };
        if !s2.iter().all(|x| x.is_finite()) {
            self.last.status = RateStatus::HeldNonFinite;
            return self.last;
        }
        self.stages = Some((s1, s2));
        self.last = RateEstimate { rate: s2, raw, status: RateStatus::Valid };
        self.last
    }
}

/// Eq. 7.2.20 between two unit quaternions `dt` [s] apart (sign-continuous) [rad/s].
fn raw_rate(previous: &Quaternion, current: &Quaternion, dt: f64) -> Vector3 {
    let mut sum = [0.0; 4];
    let mut derivative = [0.0; 4];
    for (((s, d), a), b) in sum.iter_mut().zip(derivative.iter_mut()).zip(current.q.iter()).zip(previous.q.iter()) {
        *s = a + b;
        *d = (a - b) / dt;
    }
    let mid = Quaternion { q: sum }.try_normalize().unwrap_or(*current);
    body_rate_from_derivative(&mid, &Quaternion { q: derivative })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::propagate;
    use crate::estimation::test_noise::Gauss;
    use std::vec::Vec;

    fn config() -> RateEstimatorConfig {
        RateEstimatorConfig { bandwidth: 0.5, max_gap: 1.0 }
    }

    #[test]
    fn constant_rate_from_noisy_attitude_at_10_hz() {
        // 0.01 rad/s body rate, 1e-4 rad (per axis) attitude noise, 10 Hz, 0.5 rad/s filter.
        let seed = std::env::var("AOCS_TEST_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x5eed_7216u64);
        std::println!("AOCS_TEST_SEED={seed}");
        let mut rng = Gauss(seed | 1);
        let mut est = RateEstimator::try_new(config()).unwrap();
        let omega = Vector3::new(0.01, 0.01, 0.01).normalize() * 0.01;
        let dt = 0.1;
        let mut q = Quaternion::from_axis_angle(&Vector3::new(1.0, -2.0, 0.3), 0.7);
        let mut errors: Vec<Vector3> = Vec::new();
        for k in 0..1100 {
            let noise = Vector3::new(rng.normal(), rng.normal(), rng.normal()) * 1e-4;
            let measured = q * Quaternion::from_axis_angle(&noise, noise.norm());
            // Flip the sign of every other measurement: it must not matter.
            let measured = if k % 2 == 0 { measured } else { -measured };
            let out = est.step(&measured, dt);
            if k as f64 * dt >= 10.0 {
                assert_eq!(out.status, RateStatus::Valid);
                errors.push(out.rate - omega);
            }
            q = propagate(&q, &omega, dt);
        }
        let n = errors.len() as f64;
        for i in 0..3 {
            let rms = (errors.iter().map(|e| e[i] * e[i]).sum::<f64>() / n).sqrt();
            let mean = errors.iter().map(|e| e[i]).sum::<f64>() / n;
            std::println!("axis {i}: rms {rms:.3e} rad/s, mean {mean:.3e} rad/s");
            assert!(rms < 1e-4, "axis {i}: rms {rms:e}");
            assert!(mean.abs() < 1e-5, "axis {i}: mean {mean:e}");
        }
    }

    #[test]
    fn noiseless_rate_is_exact_and_follows_a_step_at_the_bandwidth() {
        let mut est = RateEstimator::try_new(config()).unwrap();
        let mut q = Quaternion::IDENTITY;
        let w = Vector3::new(0.05, -0.02, 0.1);
        assert_eq!(est.step(&q, 0.1).status, RateStatus::Initialising);
        // The mid-point difference gives 2 sin(θ/2)/cos(θ/4)/dt for θ = |ω| dt: a
        // relative error of θ²/96.
        let theta = w.norm() * 0.1;
        let tol = w.norm() * theta * theta / 96.0 * 1.01 + 1e-15;
        for _ in 0..50 {
            q = propagate(&q, &w, 0.1);
            let out = est.step(&q, 0.1);
            assert!((out.raw - w).norm() < tol && (out.rate - w).norm() < tol, "{}", out.raw - w);
        }
        // A rate step: after 1/ω_f the critically damped filter has covered 1 - 2/e.
        let w2 = w + Vector3::new(0.01, 0.0, 0.0);
        let mut out = RateEstimate::default();
        for _ in 0..20 {
            q = propagate(&q, &w2, 0.1);
            out = est.step(&q, 0.1);
        }
        let fraction = (out.rate.x - w.x) / 0.01;
        let expected = 1.0 - 2.0 * (-1.0f64).exp();
        assert!((fraction - expected).abs() < 0.03, "step fraction {fraction} vs {expected}");
    }

    #[test]
    fn gaps_restart_and_non_finite_input_holds() {
        let mut est = RateEstimator::try_new(config()).unwrap();
        let w = Vector3::new(0.0, 0.02, 0.0);
        let mut q = Quaternion::IDENTITY;
        est.step(&q, 0.1);
        q = propagate(&q, &w, 0.1);
        let good = est.step(&q, 0.1);
        for dt in [0.0, -0.1, 5.0] {
            let out = est.step(&q, dt);
            assert_eq!((out.status, out.rate), (RateStatus::Restarted, good.rate));
        }
        for (m, dt) in [
            (Quaternion::new(f64::NAN, 0.0, 0.0, 1.0), 0.1),
            (q, f64::INFINITY),
            (Quaternion::new(0.0, 0.0, 0.0, 0.0), 0.1),
        ] {
            let out = est.step(&m, dt);
            assert_eq!((out.status, out.rate), (RateStatus::HeldNonFinite, good.rate));
        }
        // Extreme finite timing stays finite.
        let out = est.step(&-q, 1e-300);
        assert!(out.rate.iter().all(|x| x.is_finite()));
        est.reset();
        assert_eq!(est.step(&q, 0.1).status, RateStatus::Initialising);
    }

    #[test]
    fn constructor_names_the_bad_parameter() {
        let bad = RateEstimatorConfig { bandwidth: 0.0, ..config() };
        assert_eq!(RateEstimator::try_new(bad).unwrap_err().parameter, "bandwidth");
        let bad = RateEstimatorConfig { max_gap: f64::NAN, ..config() };
        assert_eq!(RateEstimator::try_new(bad).unwrap_err().parameter, "max_gap");
    }
}
