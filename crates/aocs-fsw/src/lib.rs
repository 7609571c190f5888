//! # aocs-fsw: attitude and orbit control flight software
//!
//! A `no_std`, allocation-free, panic-free library of the attitude control laws,
//! actuator logic and mode management of M. J. Sidi, *Spacecraft Dynamics and Control*
//! (Cambridge, 1997), for embedding in flight code. Every component is a validated
//! `Config` plus a `step` that cannot fail: construction checks parameters once and
//! returns a [`ConfigError`]; bad sensor data at run time becomes a status flag.
//!
//! Units are SI throughout (m, s, kg, N, N·m, N·m·s, rad, rad/s, A·m²). The attitude
//! convention (scalar-last quaternion, `A(q)` mapping reference-frame components into
//! body-frame components) is stated once, in [`attitude`].
#![no_std]
#![cfg_attr(test, allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic))]

#[cfg(test)]
extern crate std;

pub mod actuation;
pub mod attitude;
pub mod bias;
pub mod capacity;
pub mod error;
pub mod estimation;
pub mod events;
pub mod fsw;
pub mod guidance;
pub mod laws;
pub mod modes;
pub mod momentum;
pub mod slew;
pub mod spin;

pub use error::{ConfigError, Problem};

/// A 3-vector of `f64` (nalgebra), used for every body-frame quantity.
pub type Vector3 = nalgebra::Vector3<f64>;
/// A 3x3 matrix of `f64` (nalgebra).
pub type Matrix3 = nalgebra::Matrix3<f64>;
