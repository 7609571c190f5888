//! Body rate without rate sensors from the body-frame derivatives of measured reference
//! directions (the magnetometer's field and the sun vector): the rate of the acquisition
//! modes while the star tracker cannot track.
//!
//! Sidi §7.2.6 estimates the rate from attitude measurements "with adequate noise filters
//! that are compatible with the bandwidth of the automatic control loops"; App. B.5
//! notes that rates can be obtained by differentiating the outputs of attitude sensors.
//! Here the sensors' directions are differentiated themselves, so no attitude is needed.
//! A unit vector `b = A r` measured in body axes, with inertial reference `r`, moves by
//! the transport theorem (Eq. 4.2.1)
//!
//! `ḃ = −ω × b + A ṙ = b × (ω − ω_r)`,  `ω_r = A (r × ṙ)`,
//!
//! `ω_r` being the reference direction's own inertial rotation in body axes (the field
//! turns at about twice the orbit rate along a polar orbit; the sun is nearly fixed).
//! One vector gives the two rate components across it, `(I − b bᵀ) ω = ḃ × b + (I − b bᵀ) ω_r`;
//! two non-parallel vectors give all three by weighted least squares:
//!
//! `N ω = y`,  `N = Σ w (I − b bᵀ)`,  `y = Σ w (ḃ × b + (I − b bᵀ) ω_r)`,  `w = 1/σ²`.
//!
//! The noise filter is two cascaded first-order stages of corner ω_f (a critically
//! damped pair, as [`super::RateEstimator`]): the first on the normal equations `(N, y)`,
//! so that directions seen at other times add information, the second on the solved
//! rate. Between cycles both stages are propagated by Euler's equations with the wheels'
//! momentum (Eqs. 4.8.1-4.8.2 with the external torque neglected):
//! `I Δω = −Δh_w − Δt ω × (I ω + h_w)`. Once the wheels hold a tumble's momentum the
//! body rate turns in body axes at about `|h_w|/I` (0.15 rad/s for 15 N·m·s on
//! 100 kg·m²), faster than a filter quiet enough for a 0.05°/s guard could follow: the
//! prediction carries that turn, the filter only the noise. Differentiated white direction noise σ [rad] sampled every Δt through that
//! pair has, per axis, the variance `σ_ω² = σ² Δt ω_f³ / 4` (the integral of
//! `ω² σ² Δt / (1 + ω²/ω_f²)²` over all frequencies, divided by 2π).

use crate::Vector3;
use crate::attitude::{Quaternion, propagate};
use crate::error::{ConfigError, positive};
use crate::estimation::RateStatus;
use nalgebra::{Matrix3, SymmetricEigen};

/// How many directions the estimator takes each cycle (the magnetometer and the sun).
pub const MAX_DIRECTIONS: usize = 2;

/// An axis of the normal equations counts as observed when its information is at least
/// this fraction of the best axis' (its rate noise then at most √(1/κ) ≈ 32 times the
/// best axis'). Information from noise alone along a single vector, `σ²` relative
/// (3e-6 for a 0.1° magnetometer direction), stays far below it.
const OBSERVED_FRACTION: f64 = 1e-3;

/// Configuration of a [`VectorRateEstimator`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VectorRateConfig {
    /// Corner ω_f of the two filter stages [rad/s], > 0.
    pub bandwidth: f64,
    /// Longest interval without a differentiable direction \[s\], > 0; a longer gap
    /// restarts the estimate.
    pub max_gap: f64,
}

impl Default for VectorRateConfig {
    /// ω_f = 0.1 rad/s (a 10 s time constant per stage), restarting after 1 s without a
    /// direction. From the noise: a 1° coarse sun vector at 10 Hz, the one that alone
    /// gives the rate along the field, has `σ_ω = √(σ² Δt ω_f³ / 4)` = 8.7e-5 rad/s
    /// (0.005°/s) per axis, a tenth of a 0.05°/s rate guard; a 50 nT magnetometer on
    /// 30 µT (σ = 1.7e-3 rad) 8.3e-6 rad/s across the field. The filter's 2/ω_f = 20 s
    /// delay is below the 20 s of a wheel rate loop `I/K_d` of 120 kg·m² on 6 N·m·s.
    fn default() -> Self {
        Self { bandwidth: 0.1, max_gap: 1.0 }
    }
}

/// What the prediction between cycles needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Momentum {
    /// Principal moments of inertia [kg·m²].
    pub inertia: Vector3,
    /// Wheel momentum in body axes this cycle [N·m·s].
    pub wheels: Vector3,
}

/// One measured direction and its inertial reference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Direction {
    /// The measured direction in body axes (any length > 0).
    pub body: Vector3,
    /// The same direction in inertial axes (any length > 0).
    pub reference: Vector3,
    /// 1-σ noise of the measured direction per axis \[rad\], > 0.
    pub sigma: f64,
}

/// One estimate, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VectorRateEstimate {
    /// Filtered inertial body rate [rad/s]; zero along axes not observed.
    pub rate: Vector3,
    /// How many axes the filtered normal equations observe (0 to 3).
    pub observed: u8,
    /// Estimate status.
    pub status: RateStatus,
}

/// A direction as stored between cycles: unit body and reference vectors and weight.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sample {
    body: Vector3,
    reference: Vector3,
    weight: f64,
}

/// The filter state: first stage on the normal equations, second on the rate.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Stages {
    normal: Matrix3<f64>,
    rhs: Vector3,
    rate: Vector3,
}

/// Rate from the body-frame derivatives of up to [`MAX_DIRECTIONS`] directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VectorRateEstimator {
    config: VectorRateConfig,
    previous: [Option<Sample>; MAX_DIRECTIONS],
    /// The attitude that nets out the references' rotation: the last fix, propagated on
    /// the estimate.
    attitude: Option<Quaternion>,
    stages: Option<Stages>,
    /// Time since the last differentiated direction \[s\].
    since: f64,
    /// The wheel momentum of the previous cycle [N·m·s].
    wheels: Option<Vector3>,
    last: VectorRateEstimate,
}

impl VectorRateEstimator {
    /// Builds the estimator.
    ///
    /// # Errors
    /// `bandwidth` or `max_gap` not finite and > 0.
    pub fn try_new(config: VectorRateConfig) -> Result<Self, ConfigError> {
        positive("bandwidth", config.bandwidth)?;
        positive("max_gap", config.max_gap)?;
        Ok(Self {
            config,
            previous: [None; MAX_DIRECTIONS],
            attitude: None,
            stages: None,
            since: 0.0,
            wheels: None,
            last: VectorRateEstimate::default(),
        })
    }

    /// The last estimate.
    pub const fn estimate(&self) -> &VectorRateEstimate {
        &self.last
    }

    /// Takes this cycle's directions (slot by slot: a slot keeps its sensor), `dt` \[s\]
    /// after the previous cycle, and `fix`, an attitude (inertial -> body) measured this
    /// cycle if any, which with the references nets out their inertial rotation, and
    /// the `momentum` that propagates the filter. A direction not finite or of zero
    /// length is rejected (its slot starts again); a non-finite `dt` holds the last
    /// estimate.
    pub fn step(
        &mut self,
        directions: &[Option<Direction>; MAX_DIRECTIONS],
        fix: Option<&Quaternion>,
        momentum: &Momentum,
        dt: f64,
    ) -> VectorRateEstimate {
        if !dt.is_finite() {
            self.last.status = RateStatus::HeldNonFinite;
            return self.last;
        }
        let current = directions.map(|d| d.and_then(|d| sample(&d)));
        let previous = core::mem::replace(&mut self.previous, current);
        if !(dt > 0.0 && dt <= self.config.max_gap) {
            self.restart(RateStatus::Restarted);
            return self.last;
        }
        self.predict(momentum, dt);
        self.attitude = match (fix.and_then(Quaternion::try_normalize), self.attitude) {
            (Some(q), _) => Some(q),
            (None, q) => q.map(|q| propagate(&q, &self.last.rate, dt)),
        };
        let Some((normal, rhs)) = self.normal_equations(&previous, &current, dt) else {
            self.since += dt;
            if self.since > self.config.max_gap {
                self.restart(RateStatus::Initialising);
            }
            return self.last;
        };
        self.since = 0.0;
        self.filter(normal, rhs, dt);
        self.last
    }

    /// Propagates both stages over `dt` by `I Δω = −Δh_w − Δt ω × (I ω + h_w)` (the first
    /// stage's `y ≈ N ω` by `N Δω`); a non-finite result leaves them unchanged.
    fn predict(&mut self, momentum: &Momentum, dt: f64) {
        let wheels = momentum.wheels;
        let previous = self.wheels.replace(wheels);
        let (Some(s), Some(h0)) = (self.stages.as_mut(), previous) else { return };
        let w = s.rate;
        let total = momentum.inertia.component_mul(&w) + wheels;
        let change = (-(wheels - h0) - w.cross(&total) * dt).component_div(&momentum.inertia);
        if !change.iter().all(|x| x.is_finite()) {
            return;
        }
        s.rate += change;
        s.rhs += s.normal * change;
        if self.last.status == RateStatus::Valid {
            self.last.rate = s.rate;
        }
    }

    /// Forgets the filter and the estimate; `status` tells why.
    fn restart(&mut self, status: RateStatus) {
        self.stages = None;
        self.attitude = None;
        self.since = 0.0;
        self.last = VectorRateEstimate { status, ..VectorRateEstimate::default() };
    }

    /// `(N, y)` of this cycle over the slots seen now and last cycle, if any.
    fn normal_equations(
        &self,
        previous: &[Option<Sample>; MAX_DIRECTIONS],
        current: &[Option<Sample>; MAX_DIRECTIONS],
        dt: f64,
    ) -> Option<(Matrix3<f64>, Vector3)> {
        let mut sums: Option<(Matrix3<f64>, Vector3)> = None;
        for (p, c) in previous.iter().zip(current.iter()) {
            let (Some(p), Some(c)) = (p, c) else { continue };
            let Some(b) = (p.body + c.body).try_normalize(0.0) else { continue };
            let Some(r) = (p.reference + c.reference).try_normalize(0.0) else { continue };
            let b_dot = (c.body - p.body) / dt;
            let r_dot = (c.reference - p.reference) / dt;
            let reference_rate = self.attitude.map_or(Vector3::zeros(), |q| q.ref_to_body(&r.cross(&r_dot)));
            let across = Matrix3::identity() - b * b.transpose();
            let (n, y) = sums.get_or_insert((Matrix3::zeros(), Vector3::zeros()));
            *n += across * c.weight;
            *y += (b_dot.cross(&b) + across * reference_rate) * c.weight;
        }
        sums
    }

    /// The two filter stages and the least-squares solve between them.
    fn filter(&mut self, normal: Matrix3<f64>, rhs: Vector3, dt: f64) {
        let alpha = 1.0 - libm::exp(-self.config.bandwidth * dt);
        let (normal, rhs) = match self.stages {
            Some(s) => (s.normal + (normal - s.normal) * alpha, s.rhs + (rhs - s.rhs) * alpha),
            None => (normal, rhs),
        };
        let Some((solved, observed)) = solve(&normal, &rhs) else {
            self.last.status = RateStatus::HeldNonFinite;
            return;
        };
        let rate = match self.stages {
            Some(s) => s.rate + (solved - s.rate) * alpha,
            None => solved,
        };
        if !rate.iter().all(|x| x.is_finite()) {
            self.last.status = RateStatus::HeldNonFinite;
            return;
        }
        self.stages = Some(Stages { normal, rhs, rate });
        self.last = VectorRateEstimate { rate, observed, status: RateStatus::Valid };
    }
}

/// A direction as unit vectors and weight `1/σ²`, if finite and of non-zero length.
fn sample(d: &Direction) -> Option<Sample> {
    let body = d.body.try_normalize(0.0).filter(|v| v.iter().all(|x| x.is_finite()))?;
    let reference = d.reference.try_normalize(0.0).filter(|v| v.iter().all(|x| x.is_finite()))?;
    let weight = 1.0 / (d.sigma * d.sigma);
    (d.sigma > 0.0 && weight.is_finite()).then_some(Sample { body, reference, weight })
}

/// The least-squares rate of `N ω = y` on the observed axes (eigenvalues of the
/// symmetric `N` at least [`OBSERVED_FRACTION`] of the largest), zero along the others,
/// and how many axes are observed; `None` if `N` or `y` is not finite.
fn solve(normal: &Matrix3<f64>, rhs: &Vector3) -> Option<(Vector3, u8)> {
    if !(normal.iter().all(|x| x.is_finite()) && rhs.iter().all(|x| x.is_finite())) {
        return None;
    }
    let eigen = SymmetricEigen::try_new(*normal, 1e-15, 100)?;
    let largest = eigen.eigenvalues.iter().copied().fold(0.0, f64::max);
    let mut rate = Vector3::zeros();
    let mut observed = 0;
    for (lambda, axis) in eigen.eigenvalues.iter().zip(eigen.eigenvectors.column_iter()) {
        if largest > 0.0 && *lambda >= OBSERVED_FRACTION * largest {
            rate += axis * (axis.dot(rhs) / lambda);
            observed += 1;
        }
    }
    Some((rate, observed))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::estimation::test_noise::Gauss;
    use crate::estimation::triad;
    use std::vec::Vec;

    fn gauss_vector(rng: &mut Gauss, sigma: f64) -> Vector3 {
        Vector3::new(rng.normal(), rng.normal(), rng.normal()) * sigma
    }

    const DT: f64 = 0.1;
    /// A spacecraft of equal moments, no wheels: a constant rate stays constant.
    const AT_REST: Momentum =
        Momentum { inertia: Vector3::new(100.0, 100.0, 100.0), wheels: Vector3::new(0.0, 0.0, 0.0) };
    /// A field turning at twice the orbit rate of a 700 km orbit about inertial X, and a
    /// fixed sun (inertial).
    const FIELD_RATE: f64 = 2.0 * 1.05e-3;

    fn field(t: f64) -> Vector3 {
        let (s, c) = libm::sincos(FIELD_RATE * t);
        Vector3::new(0.3, c, s) * 3e-5
    }

    fn sun() -> Vector3 {
        Vector3::new(0.2, -0.6, 0.77)
    }

    /// The 1-σ direction noise of a 50 nT magnetometer on 30 µT [rad].
    const SIGMA_M: f64 = 50e-9 / 3e-5;

    /// The directions of the field and of the sun (of 1-σ `sigma_s`, if given) at
    /// attitude `q`, with their noise times `noise` (0 for exact directions).
    fn directions(
        q: &Quaternion,
        t: f64,
        rng: &mut Gauss,
        noise: f64,
        sigma_s: Option<f64>,
    ) -> [Option<Direction>; MAX_DIRECTIONS] {
        let b = field(t);
        let m = q.ref_to_body(&b.normalize()) + gauss_vector(rng, SIGMA_M * noise);
        let mag = Direction { body: m, reference: b, sigma: SIGMA_M };
        let sun = sigma_s.map(|s| Direction {
            body: q.ref_to_body(&sun()) + gauss_vector(rng, s * noise),
            reference: sun(),
            sigma: s,
        });
        [Some(mag), sun]
    }

    #[test]
    fn a_constant_rate_is_recovered_from_two_noisy_rotating_vectors() {
        // 0.5°/s about a skew axis; a 50 nT magnetometer on 30 µT and a 1° coarse sun
        // vector at 10 Hz; the attitude that nets out the field's rotation is TRIAD on
        // the same noisy directions (as the flight software's fix).
        let seed = std::env::var("AOCS_TEST_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x7e57_0726u64);
        std::println!("AOCS_TEST_SEED={seed}");
        let mut rng = Gauss(seed | 1);
        let config = VectorRateConfig::default();
        let mut est = VectorRateEstimator::try_new(config).unwrap();
        let omega = Vector3::new(1.0, -0.5, 0.7).normalize() * 0.5f64.to_radians();
        let sigma_s = 1f64.to_radians();
        let mut q = Quaternion::from_axis_angle(&Vector3::new(0.3, 1.0, -0.2), 1.1);
        let mut errors: Vec<Vector3> = Vec::new();
        for k in 0..3000 {
            let t = f64::from(k) * DT;
            let d = directions(&q, t, &mut rng, 1.0, Some(sigma_s));
            let [Some(m), Some(s)] = d else { unreachable!() };
            let fix = triad(&s.body, &m.body, &s.reference, &m.reference);
            let out = est.step(&d, fix.as_ref(), &AT_REST, DT);
            // After ten time constants of the 0.1 rad/s filter.
            if t >= 100.0 {
                assert_eq!((out.status, out.observed), (RateStatus::Valid, 3));
                errors.push(out.rate - omega);
            }
            q = propagate(&q, &omega, DT);
        }
        let n = errors.len() as f64;
        // The sun alone sets the noise along the field: σ_ω = √(σ_s² Δt ω_f³ / 4) =
        // 8.7e-5 rad/s, bounded on every axis (the field's noise is ten times smaller);
        // three times that on the RMS of a correlated 200 s record, and no more than σ_ω
        // of bias (the references' rotation, 2.1e-3 rad/s, is netted out).
        let sigma = (sigma_s * sigma_s * DT * config.bandwidth.powi(3) / 4.0).sqrt();
        for i in 0..3 {
            let rms = (errors.iter().map(|e| e[i] * e[i]).sum::<f64>() / n).sqrt();
            let mean = errors.iter().map(|e| e[i]).sum::<f64>() / n;
            std::println!("axis {i}: rms {rms:.3e} rad/s, mean {mean:.3e} rad/s, sigma {sigma:.3e}");
            assert!(rms < 3.0 * sigma, "axis {i}: rms {rms:e}");
            assert!(mean.abs() < sigma, "axis {i}: mean {mean:e}");
        }
    }

    #[test]
    fn one_vector_gives_only_the_rate_across_it() {
        // Noise-free field only: the rate along it is not observed (zero), the rate across
        // it is exact to the differencing error (|ω| dt)² relative, and the field's own
        // inertial rotation is netted out with the attitude given.
        let mut est = VectorRateEstimator::try_new(VectorRateConfig::default()).unwrap();
        let mut q = Quaternion::from_axis_angle(&Vector3::new(0.3, 1.0, -0.2), 1.1);
        let b0 = q.ref_to_body(&field(0.0).normalize());
        let omega = b0 * 0.02 + b0.cross(&Vector3::new(0.1, 0.9, 0.3)).normalize() * 0.01;
        let across = omega - b0 * b0.dot(&omega);
        let mut rng = Gauss(1);
        for k in 0..4 {
            let t = f64::from(k) * DT;
            let out = est.step(&directions(&q, t, &mut rng, 0.0, None), Some(&q), &AT_REST, DT);
            if k > 0 {
                let b = q.ref_to_body(&field(t).normalize());
                assert_eq!((out.status, out.observed), (RateStatus::Valid, 2));
                assert!(out.rate.dot(&b).abs() < 1e-3 * across.norm(), "along {}", out.rate.dot(&b));
                assert!((out.rate - across).norm() < 2e-3 * across.norm(), "{}", out.rate - across);
            }
            q = propagate(&q, &omega, DT);
        }
    }

    #[test]
    fn the_field_rotation_is_netted_out_only_with_an_attitude() {
        // At rest, the field alone, turning at 2.1e-3 rad/s about inertial X (0.958 of it
        // across the field direction, 0.3 of which lies along X): with the attitude the
        // rate is zero; without, the field's rotation reads as a body rate across it.
        let q = Quaternion::from_axis_angle(&Vector3::new(0.3, 1.0, -0.2), 1.1);
        let across = FIELD_RATE / (1.0f64 + 0.09).sqrt();
        let mut rng = Gauss(1);
        for (fix, expected) in [(Some(&q), 0.0), (None, across)] {
            let mut est = VectorRateEstimator::try_new(VectorRateConfig::default()).unwrap();
            let mut out = VectorRateEstimate::default();
            for k in 0..3 {
                out = est.step(&directions(&q, f64::from(k) * DT, &mut rng, 0.0, None), fix, &AT_REST, DT);
            }
            assert!((out.rate.norm() - expected).abs() < 1e-3 * FIELD_RATE, "{fix:?}: {}", out.rate.norm());
        }
    }

    #[test]
    fn non_finite_input_is_rejected_and_gaps_restart() {
        let q = Quaternion::IDENTITY;
        let mut rng = Gauss(1);
        let mut est = VectorRateEstimator::try_new(VectorRateConfig::default()).unwrap();
        let good = directions(&q, 0.0, &mut rng, 0.0, Some(0.01));
        assert_eq!(est.step(&good, Some(&q), &AT_REST, DT).status, RateStatus::Initialising);
        let valid = est.step(&good, None, &AT_REST, DT);
        assert_eq!((valid.status, valid.observed), (RateStatus::Valid, 3));
        assert_eq!(
            est.step(&good, None, &AT_REST, f64::NAN),
            VectorRateEstimate { status: RateStatus::HeldNonFinite, ..valid }
        );
        // A non-finite or zero direction is rejected: the other still serves, the rate
        // stays finite.
        let bad =
            [f64::NAN, f64::INFINITY, 0.0].map(|x| Direction { body: Vector3::new(x, 0.0, 0.0), ..good[0].unwrap() });
        for b in bad {
            let out = est.step(&[Some(b), good[1]], None, &AT_REST, DT);
            assert!(out.rate.iter().all(|x| x.is_finite()) && out.status == RateStatus::Valid, "{out:?}");
            let sigma = Direction { sigma: f64::NAN, ..good[0].unwrap() };
            assert!(est.step(&[Some(sigma), None], None, &AT_REST, DT).rate.iter().all(|x| x.is_finite()));
        }
        for dt in [0.0, -0.1, 5.0] {
            assert_eq!(est.step(&good, None, &AT_REST, dt).status, RateStatus::Restarted);
        }
        // Nothing to differentiate for longer than max_gap: the estimate restarts.
        for _ in 0..11 {
            est.step(&[None, None], None, &AT_REST, DT);
        }
        assert_eq!(*est.estimate(), VectorRateEstimate { status: RateStatus::Initialising, ..Default::default() });
        let bad = VectorRateConfig { bandwidth: f64::NAN, ..VectorRateConfig::default() };
        assert_eq!(VectorRateEstimator::try_new(bad).unwrap_err().parameter, "bandwidth");
    }
}
