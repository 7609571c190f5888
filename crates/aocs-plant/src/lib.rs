//! # aocs-plant: the simulation plant (truth model)
//!
//! Independent of `aocs-fsw` by design: its own types, its own conventions.
