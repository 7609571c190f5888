//! # aocs: scenario runner for the AOCS flight software and plant
//!
//! Runs mission scenarios closed loop between [`aocs_fsw`] and [`aocs_plant`].
//! [`scenario`] reads and validates the TOML scenario files.
#![deny(missing_docs)]

pub use aocs_fsw as fsw;
pub use aocs_plant as plant;

pub mod record;
pub mod scenario;
pub mod summary;
pub mod telemetry;
