//! # aocs-capi: the C API of the AOCS flight software
//!
//! A `staticlib` (and, on the host, a `cdylib`) over the flight software `aocs-fsw`,
//! for flight frameworks (cFS, F Prime) and C or C++ flight code, with the header
//! `include/aocs.h` that cbindgen writes from this crate's own types (`build.rs`;
//! `tests/header.rs` keeps the checked-in copy equal to it). The library is `no_std` and allocation-free: the
//! caller owns every byte, including the flight software's storage.
//!
//! ```c
//! static _Alignas(AOCS_FSW_STORAGE_ALIGN) unsigned char storage[AOCS_FSW_STORAGE_BYTES];
//! aocs_fsw_config cfg = aocs_fsw_config_example_three_axis();   /* then adapt */
//! aocs_error err;
//! aocs_fsw *fsw = aocs_fsw_init(storage, sizeof storage, &cfg, &err);
//! if (!fsw) { /* err.status, err.parameter, aocs_problem_text(err.problem) */ }
//! /* every cfg.period seconds: */
//! aocs_step_output out;
//! aocs_status s = aocs_fsw_step(fsw, &frame, telecommands, n, &out);
//! /* out.commands to the actuator drivers, out.telemetry (with its events) down */
//! ```
//!
//! Every function is total: pointers are checked (NULL, alignment, overlap with the
//! flight software's storage) and lengths bounded before use, and the answer is an
//! `AOCS_ERR_*` code, never a crash. Input structs hold only fixed-width integers and
//! `double`s, so any bytes a caller writes are a defined input: flags are true when
//! non-zero, unknown enumeration codes are rejected, bad numbers become fault flags.
//! No panic can cross the boundary: the library's own code has no panicking operation
//! (the lints below deny them), the flight software is panic-free, and the libraries are
//! built with `panic = "abort"` (the `capi` profile, and bare-metal targets' default).
//!
//! Units are SI throughout, as in the flight software; the doc comment of each field
//! gives its unit and, where it has one, its Sidi section or equation.
//!
//! `examples/c/embed.c` runs the loop of `crates/aocs-fsw/examples/embed.rs` in C, line
//! for line the same output; `tests/c/` holds the C tests (sizes, misuse, hostile
//! frames under AddressSanitizer and UndefinedBehaviorSanitizer); `scripts/c-api-check`
//! runs them all.
#![no_std]
// The C names are the API: `aocs_fsw_config`, `AOCS_MODE_SAFE`.
#![allow(non_camel_case_types)]
#![cfg_attr(
    test,
    allow(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::indexing_slicing,
        clippy::panic,
        clippy::arithmetic_side_effects
    )
)]

// Hosted targets (the host's cdylib, staticlib and tests) take the panic runtime from
// std; nothing else of std is used.
#[cfg(not(target_os = "none"))]
extern crate std;

mod abi;
mod api;
mod config;
mod convert;
mod frame;
mod ids;
mod mission;
mod output;
mod profile;
mod sequence;
mod status;

pub use abi::*;
pub use api::*;
pub use config::*;
pub use frame::*;
pub use ids::*;
pub use mission::*;
pub use output::*;
pub use profile::*;
pub use sequence::*;
pub use status::*;

/// Bare metal has no std: a panic (which no code path of the library reaches) stops
/// here, where the watchdog of the flight computer takes over.
#[cfg(target_os = "none")]
#[panic_handler]
fn halt(_: &core::panic::PanicInfo) -> ! {
    loop {
        core::hint::spin_loop();
    }
}
