//! Attitude and rate determination from sensors.

mod covariance;
mod earth_sensor;
mod mekf;
mod rate;
#[cfg(test)]
mod test_noise;
mod triad;
mod vector_rate;

pub use earth_sensor::{angles_from_nadir, nadir_from_angles};
pub use mekf::{Mekf, MekfConfig, Update};
pub use rate::{RateEstimate, RateEstimator, RateEstimatorConfig, RateStatus};
pub use triad::triad;
pub use vector_rate::{Direction, MAX_DIRECTIONS, Momentum, VectorRateConfig, VectorRateEstimate, VectorRateEstimator};
