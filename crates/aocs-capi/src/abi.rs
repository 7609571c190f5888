//! The ABI version, the scalar type, the capacities of the fixed-size arrays and the
//! sizes of the structs, which the C side checks with `static_assert`
//! (`tests/c/api.c`) and the Rust side with the `const` assertions below.

use aocs_fsw::capacity;
use aocs_fsw::fsw::MAX_TELECOMMANDS_PER_STEP;
use aocs_fsw::spin::precession::MAX_JETS;
use core::mem::{align_of, size_of};

/// The floating-point type of every quantity of the API: `double` (IEEE 754
/// binary64), in SI units (m, s, kg, N, N·m, N·m·s, rad, rad/s, A·m², T).
pub type aocs_real = f64;

/// Version of the binary interface: raised whenever a struct layout, a constant or a
/// function signature changes. Compare it with `aocs_abi_version()` at start-up.
pub const AOCS_ABI_VERSION: u32 = 3;
/// Width of `aocs_real` in bits (64: `double`).
pub const AOCS_REAL_BITS: u32 = 64;

/// Wheel slots (reaction wheels and the momentum wheel).
pub const AOCS_MAX_WHEELS: usize = 6;
/// Thruster slots (Sidi §1.2.1: two independent sets of eight).
pub const AOCS_MAX_THRUSTERS: usize = 16;
/// Events one step can record; more are counted in `events_dropped`.
pub const AOCS_MAX_EVENTS_PER_STEP: usize = 8;
/// Transitions out of one mode.
pub const AOCS_MAX_TRANSITIONS_PER_MODE: usize = 4;
/// Jets of the precession planner (Reasenberg TM98-05).
pub const AOCS_MAX_JETS: usize = 8;
/// Number of modes (`aocs_mode` values 0 ..= 18).
pub const AOCS_MODE_COUNT: usize = 19;
/// Telecommands one step processes; the rest of a longer list are rejected with
/// `AOCS_REJECTION_TOO_MANY` events.
pub const AOCS_MAX_TELECOMMANDS_PER_STEP: usize = 8;
/// Bytes of `aocs_error.parameter`, the terminating NUL included.
pub const AOCS_PARAMETER_NAME_LEN: usize = 64;

/// Storage that holds the flight software on every supported target (at least
/// `aocs_fsw_size()` bytes), for a static buffer:
/// `static _Alignas(AOCS_FSW_STORAGE_ALIGN) unsigned char storage[AOCS_FSW_STORAGE_BYTES];`
pub const AOCS_FSW_STORAGE_BYTES: usize = 36864;
/// Alignment that suffices for the flight software's storage on every supported
/// target (at least `aocs_fsw_align()`).
pub const AOCS_FSW_STORAGE_ALIGN: usize = 8;

/// `sizeof(aocs_fsw_config)` on every target (only fixed-width integers and `double`).
pub const AOCS_SIZEOF_FSW_CONFIG: usize = 9824;
/// `sizeof(aocs_sensor_frame)`.
pub const AOCS_SIZEOF_SENSOR_FRAME: usize = 400;
/// `sizeof(aocs_telecommand)`.
pub const AOCS_SIZEOF_TELECOMMAND: usize = 112;
/// `sizeof(aocs_step_output)`.
pub const AOCS_SIZEOF_STEP_OUTPUT: usize = 1048;
/// `sizeof(aocs_telemetry)`.
pub const AOCS_SIZEOF_TELEMETRY: usize = 840;
/// `sizeof(aocs_event)`.
pub const AOCS_SIZEOF_EVENT: usize = 32;
/// `sizeof(aocs_error)`.
pub const AOCS_SIZEOF_ERROR: usize = 72;

const _: () = {
    assert!(AOCS_MAX_WHEELS == capacity::MAX_WHEELS);
    assert!(AOCS_MAX_THRUSTERS == capacity::MAX_THRUSTERS);
    assert!(AOCS_MAX_EVENTS_PER_STEP == capacity::MAX_EVENTS_PER_STEP);
    assert!(AOCS_MAX_TRANSITIONS_PER_MODE == capacity::MAX_TRANSITIONS_PER_MODE);
    assert!(AOCS_MAX_JETS == MAX_JETS);
    assert!(AOCS_MODE_COUNT == aocs_fsw::ModeId::COUNT);
    assert!(AOCS_MAX_TELECOMMANDS_PER_STEP == MAX_TELECOMMANDS_PER_STEP);
    assert!(size_of::<aocs_real>() * 8 == AOCS_REAL_BITS as usize);
    assert!(size_of::<crate::aocs_fsw_config>() == AOCS_SIZEOF_FSW_CONFIG);
    assert!(size_of::<crate::aocs_sensor_frame>() == AOCS_SIZEOF_SENSOR_FRAME);
    assert!(size_of::<crate::aocs_telecommand>() == AOCS_SIZEOF_TELECOMMAND);
    assert!(size_of::<crate::aocs_step_output>() == AOCS_SIZEOF_STEP_OUTPUT);
    assert!(size_of::<crate::aocs_telemetry>() == AOCS_SIZEOF_TELEMETRY);
    assert!(size_of::<crate::aocs_event>() == AOCS_SIZEOF_EVENT);
    assert!(size_of::<crate::aocs_error>() == AOCS_SIZEOF_ERROR);
    assert!(size_of::<crate::aocs_fsw>() <= AOCS_FSW_STORAGE_BYTES);
    assert!(align_of::<crate::aocs_fsw>() <= AOCS_FSW_STORAGE_ALIGN);
};
