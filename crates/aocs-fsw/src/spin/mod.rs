//! Spin stabilisation: ΔV-stage spin sizing, nutation control, despin and denutation,
//! nutation dampers, dual-spin stability (Sidi Ch. 6) and precession of a spinning
//! spacecraft by gas-jet kicks (Reasenberg TM98-05).

pub mod anc;
pub mod dampers;
pub mod delta_v;
pub mod despin;
pub mod dual_spin;
pub mod fuel;
pub mod precession;
