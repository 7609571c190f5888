//! The top-level flight software: the bus frames it reads and writes.

mod commands;
mod sensor_frame;

pub use commands::Commands;
pub use sensor_frame::{EarthAngles, Navigation, Reading, SensorFrame};
