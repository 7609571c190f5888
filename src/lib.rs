//! # aocs: scenario runner for the AOCS flight software and plant
//!
//! Runs mission scenarios closed loop between [`aocs_fsw`] and [`aocs_plant`].
#![deny(missing_docs)]

pub use aocs_fsw as fsw;
pub use aocs_plant as plant;
