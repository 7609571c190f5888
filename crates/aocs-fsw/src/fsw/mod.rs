//! The top-level flight software [`Fsw`] and the bus frames it reads and writes.

mod actuators;
mod attitude_determination;
mod commands;
mod config;
mod example_config;
mod executive;
mod fault_response;
mod input_check;
mod sensor_frame;
mod telecommand;
mod telemetry;

pub use actuators::Actuators;
pub use attitude_determination::{AttitudeDetermination, UpdatesUsed};
pub use commands::Commands;
pub use config::{
    EstimatorConfig, FswConfig, PointingConfig, RateDampingConfig, SlewLimits, SunPointingConfig, UnloadingConfig,
    WheelsConfig,
};
pub use executive::{ActiveParameters, Fsw, MAX_TELECOMMANDS_PER_STEP};
pub use input_check::{CheckedFrame, InputLimits, check_frame};
pub use sensor_frame::{EarthAngles, Navigation, Reading, SensorFrame};
pub use telecommand::{ParameterTable, Telecommand};
pub use telemetry::{StepOutput, Telemetry};
