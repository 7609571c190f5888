//! # aocs-plant: the simulation plant (truth model)
//!
//! Independent of `aocs-fsw` by design: its own types, its own conventions.

pub mod actuators;
pub mod eclipse;
pub mod ephemeris;
pub mod error;
pub mod orbit;
pub mod rng;
pub mod sensors;
