//! # aocs: scenario runner for the AOCS flight software and plant
//!
//! Runs mission scenarios closed loop between [`aocs_fsw`] and [`aocs_plant`], in
//! stages that hand data one way:
//!
//! 1. [`scenario`]: the TOML file into typed edge structs, with spans for errors;
//! 2. [`resolve`]: the edge structs and the command line's overrides into one checked
//!    [`resolve::Resolved`] value (flight-software and plant configurations, timeline,
//!    faults, pass criteria); every cross-check happens here;
//! 3. [`closed_loop`]: the [`closed_loop::Harness`] that steps the plant and the flight
//!    software through the bus, the only closed-loop driver;
//! 4. [`telemetry`]: the MCAP log;
//! 5. [`report`]: the summary statistics, `summary.json` and the plots.
//!
//! [`run`] drives one run and owns its output directory (written through [`output`]),
//! [`monte_carlo`] campaigns of runs, and [`cli`] is the `aocs` command line.
#![deny(missing_docs)]

pub use aocs_fsw as fsw;
pub use aocs_plant as plant;

pub mod cli;
pub mod closed_loop;
pub mod console;
pub mod interrupt;
pub mod monte_carlo;
pub mod output;
pub mod progress;
pub mod report;
pub mod resolve;
pub mod run;
pub mod scenario;
pub mod shipped;
pub mod telemetry;
pub mod timing;
