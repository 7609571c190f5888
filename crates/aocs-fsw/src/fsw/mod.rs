//! The top-level flight software: the bus frames it reads and writes.

mod commands;
mod input_check;
mod sensor_frame;
mod telecommand;

pub use commands::Commands;
pub use input_check::{CheckedFrame, InputLimits, check_frame};
pub use sensor_frame::{EarthAngles, Navigation, Reading, SensorFrame};
pub use telecommand::{ParameterTable, Telecommand};
