//! Seeded, reproducible random numbers for the plant's noise models.
//!
//! Every noise source is a [`NoiseStream`]: a `rand_chacha::ChaCha8Rng` (a stream cipher
//! whose output is fixed by its algorithm, so it does not change across crate versions)
//! keyed by the run seed and positioned on its own stream id with `set_stream`. Each
//! sensor and actuator owns one stream, so adding a sensor, or sampling one at another
//! rate, does not change the noise any other component sees. The same `(seed, stream)`
//! gives the same numbers bit for bit.
//!
//! Gaussian samples come from the Box-Muller transform of our own (no `rand_distr`), so
//! the sequence depends only on the ChaCha8 output and on `libm`-free std `f64` math.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{Rng, SeedableRng};

/// Stream ids of the plant's noise sources, one per component kind, so that streams
/// derived for different components never coincide. A component instance adds its own
/// index: `stream_id(StreamKind::Gyro, 2)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u64)]
pub enum StreamKind {
    /// Rate gyros and rate-integrating gyros.
    Gyro = 1,
    /// Coarse and fine sun sensors.
    SunSensor = 2,
    /// Infrared earth (horizon) sensors.
    EarthSensor = 3,
    /// Star trackers.
    StarTracker = 4,
    /// Magnetometers.
    Magnetometer = 5,
    /// Wheel tachometers.
    Tachometer = 6,
    /// Reaction/momentum wheel torque noise.
    Wheel = 7,
    /// Thruster force noise.
    Thruster = 8,
    /// Anything else a scenario needs (dispersions, fault timing).
    Scenario = 9,
}

/// The stream id of instance `index` of a component of kind `kind` [-]:
/// `kind << 32 | index`.
pub const fn stream_id(kind: StreamKind, index: u32) -> u64 {
    ((kind as u64) << 32) | index as u64
}

/// A reproducible source of uniform and Gaussian random numbers.
#[derive(Debug, Clone)]
pub struct NoiseStream {
    rng: ChaCha8Rng,
    spare: Option<f64>,
}

impl NoiseStream {
    /// The stream `stream` of the run seeded with `seed`.
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { rng, spare: None }
    }

    /// A uniform sample in [0, 1) with 53 random bits [-].
    pub fn uniform(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A standard normal sample N(0, 1) [-], by the Box-Muller transform (two uniforms
    /// give two independent normals; the second is kept for the next call).
    pub fn gaussian(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        // 1 - u is in (0, 1], so the logarithm is finite.
        let radius = (-2.0 * (1.0 - self.uniform()).ln()).sqrt();
        let angle = 2.0 * core::f64::consts::PI * self.uniform();
        self.spare = Some(radius * angle.sin());
        radius * angle.cos()
    }

    /// A normal sample with standard deviation `sigma` [same unit as sigma].
    pub fn normal(&mut self, sigma: f64) -> f64 {
        if sigma == 0.0 { 0.0 } else { sigma * self.gaussian() }
    }

    /// A 3-vector of independent normal samples, each with standard deviation `sigma`.
    pub fn normal3(&mut self, sigma: f64) -> nalgebra::Vector3<f64> {
        nalgebra::Vector3::new(self.normal(sigma), self.normal(sigma), self.normal(sigma))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_and_stream_repeat_bit_for_bit() {
        let mut a = NoiseStream::new(42, stream_id(StreamKind::Gyro, 0));
        let mut b = NoiseStream::new(42, stream_id(StreamKind::Gyro, 0));
        for _ in 0..1000 {
            assert_eq!(a.gaussian().to_bits(), b.gaussian().to_bits());
        }
    }

    #[test]
    fn streams_and_seeds_differ() {
        let mut a = NoiseStream::new(42, stream_id(StreamKind::Gyro, 0));
        let mut b = NoiseStream::new(42, stream_id(StreamKind::Gyro, 1));
        let mut c = NoiseStream::new(43, stream_id(StreamKind::Gyro, 0));
        let (x, y, z) = (a.uniform(), b.uniform(), c.uniform());
        assert_ne!(x, y);
        assert_ne!(x, z);
    }

    #[test]
    fn gaussian_moments_over_1e5_samples() {
        let mut s = NoiseStream::new(7, 0);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| s.gaussian()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let kurt = xs.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n as f64 / (var * var);
        // Standard errors: mean 1/sqrt(n) = 0.0032, variance sqrt(2/n) = 0.0045, kurtosis sqrt(24/n) = 0.015.
        assert!(mean.abs() < 0.015, "mean {mean}");
        assert!((var - 1.0).abs() < 0.02, "variance {var}");
        assert!((kurt - 3.0).abs() < 0.08, "kurtosis {kurt}");
    }

    #[test]
    fn uniform_is_in_unit_interval_with_flat_moments() {
        let mut s = NoiseStream::new(11, 3);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| s.uniform()).collect();
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 0.005);
        assert!((var - 1.0 / 12.0).abs() < 0.002);
    }
}
