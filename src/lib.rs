//! # aocs: scenario runner for the AOCS flight software and plant
//!
//! Runs mission scenarios closed loop between [`aocs_fsw`] and [`aocs_plant`]:
//! [`scenario`] reads and validates the TOML scenario files, [`run`] drives a run and
//! owns its outputs, [`telemetry`] writes the MCAP log, [`summary`] the summary JSON,
//! [`plots`] the SVG plots,
//! and [`cli`] is the `aocs` command line.
#![deny(missing_docs)]

pub use aocs_fsw as fsw;
pub use aocs_plant as plant;

pub mod cli;
pub mod closed_loop;
pub mod interrupt;
pub mod monte_carlo;
pub mod plots;
pub mod progress;
pub mod record;
pub mod run;
pub mod scenario;
pub mod summary;
pub mod telemetry;
pub mod timing;
