//! Multiplicative extended Kalman filter: attitude and gyro bias from a rate gyro and
//! attitude sensors (star tracker quaternions, or direction vectors from sun and earth
//! sensors).
//!
//! The filter follows Lefferts, Markley and Shuster (1982): the state is the attitude
//! quaternion (reference -> body, the crate's convention) and the gyro bias; the
//! covariance is kept on the 6-vector (δθ, δb) of the small body-axes attitude error
//! `q_true = q_est δq(δθ)` and the bias error. Gyro propagation uses the kinematics of
//! Sidi Eq. 4.7.13 with the bias-corrected rate.

use super::covariance::{Blocks, Mat6, ProcessNoise, Sensitivity};
use crate::Vector3;
use crate::attitude::{Quaternion, propagate};
use crate::error::{ConfigError, positive};

/// Noise model and initial uncertainty of the filter.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct MekfConfig {
    /// Gyro angle random walk σ_v [rad/√s] (rate white-noise density).
    pub gyro_angle_random_walk: f64,
    /// Gyro rate (bias) random walk σ_u [rad/s^1.5].
    pub gyro_rate_random_walk: f64,
    /// Initial 1-σ attitude uncertainty per axis \[rad\].
    pub initial_attitude_sigma: f64,
    /// Initial 1-σ gyro-bias uncertainty per axis [rad/s].
    pub initial_bias_sigma: f64,
    /// Innovation gate: updates whose normalised innovation squared exceeds this
    /// chi-square value (3 degrees of freedom) are rejected (e.g. 16.3 for 99.9 %).
    pub innovation_gate: f64,
}

/// The outcome of a measurement update.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Update {
    /// The measurement was used.
    Accepted,
    /// The measurement failed the innovation gate and was ignored.
    Gated,
    /// The measurement or its geometry was invalid (non-finite, singular) and was ignored.
    Invalid,
}

/// Attitude and gyro-bias estimator (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mekf {
    config: MekfConfig,
    attitude: Quaternion,
    bias: Vector3,
    covariance: Blocks,
    last_nis: f64,
}

impl Mekf {
    /// Validates the configuration; the filter starts at the identity attitude with zero
    /// bias and the configured initial covariance (call [`Mekf::reset`] with a fix).
    ///
    /// # Errors
    /// A non-finite or non-positive noise, sigma or gate.
    pub fn try_new(config: MekfConfig) -> Result<Self, ConfigError> {
        positive("gyro_angle_random_walk", config.gyro_angle_random_walk)?;
        positive("gyro_rate_random_walk", config.gyro_rate_random_walk)?;
        positive("initial_attitude_sigma", config.initial_attitude_sigma)?;
        positive("initial_bias_sigma", config.initial_bias_sigma)?;
        positive("innovation_gate", config.innovation_gate)?;
        let mut filter = Self {
            config,
            attitude: Quaternion::IDENTITY,
            bias: Vector3::zeros(),
            covariance: Blocks::diagonal(0.0, 0.0),
            last_nis: 0.0,
        };
        filter.reset(Quaternion::IDENTITY, Vector3::zeros());
        Ok(filter)
    }

    /// Restarts from `attitude` (reference -> body) and `bias` [rad/s] with the initial
    /// covariance. Non-finite arguments leave the corresponding state unchanged.
    pub fn reset(&mut self, attitude: Quaternion, bias: Vector3) {
        if let Some(q) = attitude.try_normalize() {
            self.attitude = q.canonical();
        }
        if bias.iter().all(|x| x.is_finite()) {
            self.bias = bias;
        }
        let (sa, sb) = (self.config.initial_attitude_sigma, self.config.initial_bias_sigma);
        self.covariance = Blocks::diagonal(sa * sa, sb * sb);
    }

    /// Estimated attitude, reference -> body.
    pub const fn attitude(&self) -> Quaternion {
        self.attitude
    }

    /// Estimated gyro bias [rad/s].
    pub const fn bias(&self) -> Vector3 {
        self.bias
    }

    /// Error covariance of (δθ \[rad\], δb [rad/s]).
    pub fn covariance(&self) -> Mat6 {
        self.covariance.matrix()
    }

    /// 1-σ attitude uncertainty per body axis \[rad\].
    pub fn attitude_sigma(&self) -> Vector3 {
        self.covariance.p11.diagonal().map(|v| libm::sqrt(v.max(0.0)))
    }

    /// 1-σ of the gyro-bias estimate per axis [rad/s] (square roots of the bias block's
    /// diagonal).
    pub fn bias_sigma(&self) -> Vector3 {
        self.covariance.p22.diagonal().map(|v| libm::sqrt(v.max(0.0)))
    }

    /// Normalised innovation squared of the last update (dimensionless).
    pub const fn last_nis(&self) -> f64 {
        self.last_nis
    }

    /// Bias-corrected body rate [rad/s] for a gyro measurement [rad/s].
    pub fn corrected_rate(&self, gyro: &Vector3) -> Vector3 {
        gyro - self.bias
    }

    /// Propagates over `dt` \[s\] with the gyro measurement `gyro` [rad/s] (body rate
    /// relative to the reference frame of the attitude). Non-finite input or `dt <= 0`
    /// leaves the filter unchanged.
    pub fn propagate(&mut self, gyro: &Vector3, dt: f64) {
        if !(dt > 0.0 && dt.is_finite() && gyro.iter().all(|x| x.is_finite())) {
            return;
        }
        let omega = self.corrected_rate(gyro);
        self.attitude = propagate(&self.attitude, &omega, dt);
        // Φ = [[I − [ω×] Δt, −Δt I], [0, I]].
        let (sv, su) = (self.config.gyro_angle_random_walk, self.config.gyro_rate_random_walk);
        let (sv2, su2) = (sv * sv, su * su);
        let q = ProcessNoise { q11: sv2 * dt + su2 * dt * dt * dt / 3.0, q12: -su2 * dt * dt / 2.0, q22: su2 * dt };
        self.covariance.propagate(&(omega * dt), dt, &q);
    }

    /// Update with a measured attitude quaternion (star tracker, reference -> body) of
    /// 1-σ noise `sigma` \[rad\] per axis.
    pub fn update_quaternion(&mut self, measured: &Quaternion, sigma: f64) -> Update {
        let Some(m) = measured.try_normalize().filter(|_| sigma > 0.0 && sigma.is_finite()) else {
            return Update::Invalid;
        };
        let dq = self.attitude.error_to(&m);
        let z = 2.0 * dq.vector() / dq.scalar().max(1e-12);
        self.update(&z, &Sensitivity::Identity, sigma)
    }

    /// Update with a unit direction measured in body axes (`body`) whose reference-frame
    /// direction is known (`reference`), with 1-σ noise `sigma` \[rad\] per axis.
    pub fn update_direction(&mut self, body: &Vector3, reference: &Vector3, sigma: f64) -> Update {
        let (Some(b), Some(r)) = (body.try_normalize(1e-12), reference.try_normalize(1e-12)) else {
            return Update::Invalid;
        };
        if !(sigma > 0.0 && sigma.is_finite() && b.iter().chain(r.iter()).all(|x| x.is_finite())) {
            return Update::Invalid;
        }
        let predicted = self.attitude.ref_to_body(&r);
        self.update(&(b - predicted), &Sensitivity::Cross(predicted), sigma)
    }

    /// The Kalman update for a measurement of the attitude error only, `H = [h, 0]`,
    /// with `R = σ² I` (a unit-vector measurement has no component along itself: `R`
    /// keeps `S` positive definite). The covariance takes the optimal-gain form
    /// `P − K S Kᵀ`, equal to the Joseph form for this gain (see [`Blocks::update`]).
    fn update(&mut self, innovation: &Vector3, h: &Sensitivity, sigma: f64) -> Update {
        let Some(measurement) = self.covariance.measure(h, sigma * sigma) else { return Update::Invalid };
        let whitened = measurement.whiten(innovation);
        let nis = measurement.nis(&whitened);
        if !nis.is_finite() {
            return Update::Invalid;
        }
        self.last_nis = nis;
        if nis > self.config.innovation_gate {
            return Update::Gated;
        }
        let (dtheta, dbias) = measurement.correction(&whitened);
        let correction = Quaternion::from_parts(&(dtheta * 0.5), 1.0);
        self.attitude = (self.attitude * correction).try_normalize().unwrap_or(self.attitude).canonical();
        self.bias += dbias;
        self.covariance.update(&measurement);
        Update::Accepted
    }
}

#[cfg(test)]
mod tests {
    use super::super::covariance::joseph;
    use super::*;
    use crate::Matrix3;
    use crate::attitude::{EulerAngles, EulerSequence, skew};

    /// SplitMix64 + Box-Muller: a self-contained Gaussian source for the test.
    struct Gauss(u64);
    impl Gauss {
        fn uniform(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn normal(&mut self) -> f64 {
            let (u1, u2) = (self.uniform().max(1e-300), self.uniform());
            libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * core::f64::consts::PI * u2)
        }
        fn vec(&mut self, sigma: f64) -> Vector3 {
            Vector3::new(self.normal(), self.normal(), self.normal()) * sigma
        }
    }

    const ARCSEC: f64 = 4.848_136_811_095_36e-6;
    const DEG_PER_HOUR: f64 = 4.848_136_811_095_36e-6;

    fn config() -> MekfConfig {
        MekfConfig {
            gyro_angle_random_walk: 1e-6,
            gyro_rate_random_walk: 1e-9,
            initial_attitude_sigma: 0.01,
            initial_bias_sigma: 10.0 * DEG_PER_HOUR,
            innovation_gate: 1e6,
        }
    }

    /// Gyro at 10 Hz and star tracker (5 arcsec) at 1 Hz on a slowly tumbling body: the
    /// knowledge error settles below 10 arcsec (1-sigma per axis), the bias within
    /// 1 deg/h in 30 min, and the attitude NEES follows its chi-square(3) distribution.
    #[test]
    fn star_tracker_filter_converges_and_is_consistent() {
        let cfg = config();
        let mut rng = Gauss(7);
        let dt = 0.1;
        let omega = Vector3::new(0.001, -0.0005, 0.0008);
        let mut bias = Vector3::new(5.0, -3.0, 4.0) * DEG_PER_HOUR;
        let mut truth = EulerAngles::new(0.3, 0.2, -0.4).dcm(EulerSequence::S321).to_quaternion();
        let mut f = Mekf::try_new(cfg).unwrap();
        f.reset(truth * Quaternion::from_parts(&(rng.vec(0.005) * 0.5), 1.0), Vector3::zeros());
        let (mut sq, mut n, mut inside, mut nees_sum) = (Vector3::zeros(), 0usize, 0usize, 0.0);
        for k in 1..=54_000 {
            let t = k as f64 * dt;
            truth = propagate(&truth, &omega, dt);
            bias += rng.vec(cfg.gyro_rate_random_walk * libm::sqrt(dt));
            let gyro = omega + bias + rng.vec(cfg.gyro_angle_random_walk / libm::sqrt(dt));
            f.propagate(&gyro, dt);
            if k % 10 == 0 {
                let noise = Quaternion::from_parts(&(rng.vec(5.0 * ARCSEC) * 0.5), 1.0);
                assert_eq!(f.update_quaternion(&(truth * noise), 5.0 * ARCSEC), Update::Accepted);
                if t >= 1800.0 {
                    assert!((f.bias() - bias).amax() < 1.0 * DEG_PER_HOUR, "bias at {t}: {}", f.bias() - bias);
                    let e = 2.0 * f.attitude().error_to(&truth).vector();
                    sq += e.component_mul(&e);
                    n += 1;
                    let p: Matrix3 = f.covariance().fixed_view::<3, 3>(0, 0).into_owned();
                    let nees = (e.transpose() * p.try_inverse().unwrap() * e).x;
                    nees_sum += nees;
                    // Two-sided 95 % interval of chi-square with 3 degrees of freedom.
                    inside += usize::from((0.2158..=9.348).contains(&nees));
                }
            }
        }
        let rms = (sq / n as f64).map(f64::sqrt);
        assert!(rms.amax() < 10.0 * ARCSEC, "knowledge rms {} arcsec", rms / ARCSEC);
        let frac = inside as f64 / n as f64;
        let mean = nees_sum / n as f64;
        assert!(frac > 0.90 && (2.0..4.0).contains(&mean), "NEES inside {frac}, mean {mean}");
    }

    /// Sun and earth directions (0.02 and 0.03 deg) calibrate the gyro bias as in
    /// Table 1.1 events 9-10: the bias estimate is within 0.1 deg/h of truth after one hour.
    #[test]
    fn two_direction_sensors_calibrate_the_gyro_bias() {
        let cfg = MekfConfig { initial_attitude_sigma: 0.05, initial_bias_sigma: 0.1f64.to_radians(), ..config() };
        let mut rng = Gauss(11);
        let dt = 0.1;
        let omega = Vector3::new(0.0, -7.29e-5, 0.0);
        let bias = Vector3::new(0.05, -0.03, 0.02).map(f64::to_radians);
        let (sun, nadir) = (Vector3::new(0.6, 0.0, 0.8), Vector3::new(0.0, 0.0, 1.0));
        let mut truth = Quaternion::IDENTITY;
        let mut f = Mekf::try_new(cfg).unwrap();
        f.reset(Quaternion::from_axis_angle(&Vector3::new(1.0, 1.0, 0.0), 0.02), Vector3::zeros());
        for k in 1..=36_000 {
            truth = propagate(&truth, &omega, dt);
            let gyro = omega + bias + rng.vec(cfg.gyro_angle_random_walk / libm::sqrt(dt));
            f.propagate(&gyro, dt);
            if k % 5 == 0 {
                let s = truth.ref_to_body(&sun) + rng.vec(0.02f64.to_radians());
                let e = truth.ref_to_body(&nadir) + rng.vec(0.03f64.to_radians());
                // Inertially fixed references: the slow pitch rotation makes both observable.
                f.update_direction(&s, &sun, 0.02f64.to_radians());
                f.update_direction(&e, &nadir, 0.03f64.to_radians());
            }
        }
        assert!((f.bias() - bias).amax() < 0.1 * DEG_PER_HOUR, "bias error {} deg/h", (f.bias() - bias) / DEG_PER_HOUR);
        assert!(f.attitude().error_to(&truth).angle() < 0.01f64.to_radians());
    }

    /// A random covariance: a random correlation (`G Gᵀ + I/2`, every block populated)
    /// scaled by attitude and bias sigmas drawn log-uniformly over 10⁻⁵..10⁻² rad and
    /// 10⁻⁸..10⁻⁵ rad/s.
    fn random_covariance(rng: &mut Gauss) -> (Blocks, f64) {
        let g = Mat6::from_fn(|_, _| rng.normal());
        let c = g * g.transpose() + Mat6::identity() * 0.5;
        let (sa, sb) = (libm::pow(10.0, -5.0 + 3.0 * rng.uniform()), libm::pow(10.0, -8.0 + 3.0 * rng.uniform()));
        let d = Mat6::from_diagonal(&nalgebra::SVector::<f64, 6>::new(sa, sa, sa, sb, sb, sb));
        let p = d * c * d;
        let blocks = Blocks {
            p11: p.fixed_view::<3, 3>(0, 0).into_owned(),
            p12: p.fixed_view::<3, 3>(0, 3).into_owned(),
            p22: p.fixed_view::<3, 3>(3, 3).into_owned(),
        };
        (blocks, sa)
    }

    /// `|a − b|` relative to the largest element of `b`.
    fn relative(a: &[f64], b: &[f64]) -> f64 {
        let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
    }

    /// The block solve against the Joseph-form update with the inverse of `S` (the
    /// filter's earlier algorithm) on 2,000 random covariances, star-tracker (`h = I`)
    /// and direction (`h = [p×]`) measurements whose sigma is 0.1 to 10 times the prior
    /// attitude sigma: covariance, correction and NIS agree to 10⁻¹² relative (both are
    /// exact in exact arithmetic; their rounding differs), and the diagonal blocks are
    /// exactly symmetric.
    #[test]
    fn block_solve_equals_the_joseph_form_on_random_cases() {
        let mut rng = Gauss(3);
        for case in 0..2000 {
            let (p, sa) = random_covariance(&mut rng);
            let sigma = sa * libm::pow(10.0, 2.0 * rng.uniform() - 1.0);
            let (h, hm) = if case % 2 == 0 {
                (Sensitivity::Identity, Matrix3::identity())
            } else {
                let d = rng.vec(1.0).normalize();
                (Sensitivity::Cross(d), skew(&d))
            };
            let z = rng.vec(sa + sigma);
            let mut f = Mekf::try_new(config()).unwrap();
            f.covariance = p;
            assert_eq!(f.update(&z, &h, sigma), Update::Accepted);
            let (po, dtheta, dbias, nis) = joseph::update(&p, &hm, &z, sigma * sigma).unwrap();
            let dq = Quaternion::from_parts(&(dtheta * 0.5), 1.0).try_normalize().unwrap().canonical();
            let errors = [
                relative(f.covariance.p11.as_slice(), po.p11.as_slice()),
                relative(f.covariance.p12.as_slice(), po.p12.as_slice()),
                relative(f.covariance.p22.as_slice(), po.p22.as_slice()),
                relative(f.bias.as_slice(), dbias.as_slice()),
                relative(f.attitude.vector().as_slice(), dq.vector().as_slice()),
                relative(&[f.last_nis], &[nis]),
            ];
            assert!(errors.iter().all(|e| *e < 1e-12), "case {case}: {errors:?}");
            let (p11, p22) = (f.covariance.p11, f.covariance.p22);
            assert!(p11 == p11.transpose() && p22 == p22.transpose());
        }
    }

    /// The first star-tracker fix against a 1 rad prior (a variance ratio of 2·10⁹ for
    /// 5 arcsec): the attitude variance is `r P / (P + r)` per axis to the subtraction's
    /// rounding, 10⁻¹⁶ of `P`, that is 2·10⁻⁷ of the result, and the covariance stays
    /// positive definite.
    #[test]
    fn an_arcsecond_fix_on_a_radian_prior_stays_positive_definite() {
        let mut f = Mekf::try_new(MekfConfig { initial_attitude_sigma: 1.0, ..config() }).unwrap();
        let sigma = 5.0 * ARCSEC;
        let fix = Quaternion::from_axis_angle(&Vector3::new(1.0, -2.0, 0.5), 0.3);
        assert_eq!(f.update_quaternion(&fix, sigma), Update::Accepted);
        let r = sigma * sigma;
        let expected = r / (1.0 + r);
        for v in f.covariance.p11.diagonal().iter() {
            assert!((v - expected).abs() < 1e-6 * expected, "{v} against {expected}");
        }
        assert!(f.covariance().cholesky().is_some());
    }

    #[test]
    fn invalid_measurements_and_outliers_change_nothing() {
        let mut f = Mekf::try_new(MekfConfig { innovation_gate: 16.3, ..config() }).unwrap();
        let before = f;
        f.propagate(&Vector3::new(f64::NAN, 0.0, 0.0), 0.1);
        f.propagate(&Vector3::zeros(), -1.0);
        assert_eq!(f, before);
        assert_eq!(f.update_quaternion(&Quaternion::new(0.0, 0.0, 0.0, 0.0), 1e-4), Update::Invalid);
        assert_eq!(f.update_direction(&Vector3::zeros(), &Vector3::x(), 1e-3), Update::Invalid);
        assert_eq!(f.update_direction(&Vector3::x(), &Vector3::x(), f64::NAN), Update::Invalid);
        // A 90 degree outlier against a 0.01 rad prior fails the 16.3 gate.
        let outlier = Quaternion::from_axis_angle(&Vector3::z(), 1.5);
        assert_eq!(f.update_quaternion(&outlier, 1e-4), Update::Gated);
        assert_eq!(f.attitude(), before.attitude());
        assert!(Mekf::try_new(MekfConfig { gyro_angle_random_walk: -1.0, ..config() }).is_err());
    }
}
