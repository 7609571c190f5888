//! The top-level flight software [`Fsw`] and the bus frames it reads and writes.

mod actuators;
mod attitude_determination;
mod bias_modes;
mod burn;
mod commands;
mod config;
#[cfg(any(test, feature = "examples"))]
mod example_config;
#[cfg(any(test, feature = "examples"))]
mod example_geo;
mod executive;
mod fault_response;
mod input_check;
mod mission_config;
mod mode_laws;
mod sensor_frame;
mod spin_modes;
mod telecommand;
mod telemetry;
mod thruster_chain;

pub use attitude_determination::UpdatesUsed;
pub use burn::BurnStatus;
pub use commands::{Commands, ThrusterBranch};
pub use config::{
    EngineConfig, EstimatorConfig, FswConfig, MomentumWheelConfig, PointingConfig, PrecessionSetup, ProfileParameters,
    RateDampingConfig, SlewLimits, SpinConfig, SunPointingConfig, ThrustersConfig, UnloadingConfig, WheelsConfig,
};
#[cfg(any(test, feature = "examples"))]
pub use example_geo::six_thruster_set;
pub use executive::{ActiveParameters, Fsw, MAX_TELECOMMANDS_PER_STEP};
pub use input_check::InputLimits;
pub use sensor_frame::{EarthAngles, Navigation, Reading, SensorFrame};
pub use telecommand::{ParameterTable, Telecommand};
pub use telemetry::{StepOutput, Telemetry};

pub(crate) use actuators::Actuators;
pub(crate) use attitude_determination::AttitudeDetermination;
pub(crate) use input_check::{CheckedFrame, check_frame};
pub(crate) use thruster_chain::ThrusterChain;
