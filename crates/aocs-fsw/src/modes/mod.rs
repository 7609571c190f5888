//! Mode management and fault handling: which control configuration is in charge.
//!
//! Modes are a fixed set ([`ModeId`]); which transitions exist, their guards (pure
//! functions of estimated state and time, held for a time), the timeouts and the fault
//! fallbacks to `safe` come from a [`SequenceConfig`] validated at construction
//! (Sidi §1.2, Table 1.1 for the geostationary mission).

mod faults;
pub mod fdir;
mod guard;
mod manager;
mod mode_id;
mod profile;
mod sequence;

pub use faults::{Fault, FaultFlags};
pub use guard::{Guard, GuardInputs, Sensor, SensorStatus};
pub use manager::ModeManager;
pub use mode_id::ModeId;
pub use profile::{
    Actuation, AttitudeSource, Completion, Controller, LawChoice, ModeBehaviour, ModeProfile, SpinLaw, SubState,
    Target, ThrusterModulation,
};
pub use sequence::{ModeRules, SequenceConfig, Timeout, Transition};

#[cfg(test)]
mod tests;
