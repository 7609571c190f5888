//! Momentum management: keeping the wheels' momentum in bounds.
//!
//! Null-space redistribution among redundant wheels (§7.3.5), magnetic unloading (§7.5),
//! thruster-pulse dumping (§8.7.4) and the hysteresis trigger that starts and stops
//! unloading.

pub mod magnetic_unloading;
pub mod null_space;
pub mod thruster_dumping;
pub mod trigger;

pub use magnetic_unloading::{MagneticUnloading, MagneticUnloadingConfig, UnloadingCommand};
pub use null_space::{NullSpaceCommand, NullSpaceConfig, NullSpaceManager, NullSpaceTarget};
pub use thruster_dumping::{DumpCommand, ThrusterDumping, ThrusterDumpingConfig};
pub use trigger::{UnloadTrigger, UnloadTriggerConfig};
