//! Compile-time capacities of the fixed-size flight-software state.

/// Maximum number of reaction or momentum wheels.
pub const MAX_WHEELS: usize = 6;
/// Maximum number of thrusters (Sidi §1.2.1: two independent sets of eight).
pub const MAX_THRUSTERS: usize = 16;
/// Maximum number of events raised in one `Fsw::step`.
pub const MAX_EVENTS_PER_STEP: usize = 8;
/// Maximum number of transitions out of one mode.
pub const MAX_TRANSITIONS_PER_MODE: usize = 4;
