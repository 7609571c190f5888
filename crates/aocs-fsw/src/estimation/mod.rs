//! Attitude and rate determination from sensors.

mod earth_sensor;
mod mekf;
mod triad;

pub use earth_sensor::{angles_from_nadir, nadir_from_angles};
pub use mekf::{Mekf, MekfConfig, Update};
pub use triad::triad;
