//! The closed loop between the plant and the flight software.
//!
//! Waiting for the top-level `aocs_plant::Plant` and `aocs_fsw::fsw::Fsw`: until they
//! are in this build, [`ClosedLoop::try_new`] reports that a run cannot start.

use crate::run::{Outputs, RunError, Simulation};
use crate::scenario::Scenario;
use crate::scenario::si::{Overrides, Rates};

/// The plant and the flight software, stepped together at fixed rates.
#[derive(Debug)]
pub struct ClosedLoop {
    mode: String,
}

impl ClosedLoop {
    /// Builds the plant and the flight software of `scenario`.
    ///
    /// # Errors
    /// A configuration the plant or the flight software rejects.
    pub fn try_new(_scenario: &Scenario, _overrides: &Overrides) -> Result<Self, String> {
        Err("this build has no closed loop yet (plant and flight software top levels not integrated)".to_owned())
    }
}

impl Simulation for ClosedLoop {
    fn step(&mut self, _step: u64, _rates: &Rates, _out: &mut Outputs<'_>) -> Result<(), RunError> {
        Err(RunError::Simulation("no closed loop".to_owned()))
    }

    fn mode(&self) -> &str {
        &self.mode
    }
}
