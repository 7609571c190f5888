//! Momentum-bias attitude control of an earth-pointing satellite (Sidi Ch. 8).
//!
//! # Conventions (shared by every file of this module)
//!
//! - Orbit frame: Z_R to the earth's centre, Y_R along the negative orbit normal, X_R
//!   along the velocity; roll φ about X_B, pitch θ about Y_B, yaw ψ about Z_B (§4.7.2).
//! - The momentum bias points along **−Y_B**: the wheel momentum is `h_wy = −h` with the
//!   magnitude `h > 0` that every `Config` here takes (Eqs. 8.3.7, 8.3.19).
//! - Wheel torque: a pitch command `T_cy` is the wheel momentum rate `ḣ_wy`; the torque
//!   on the body is `−ḣ_wy` (Eq. 4.8.14). Roll/yaw commands `T_cx`, `T_cz` are external
//!   torques on the body (thrusters, magnetic torquers, solar torques).
//! - The linear roll/yaw model (Eq. 8.2.1 without the small inertia terms, h_wy = −h) is
//!   `I_x φ̈ + ω_o h φ + h ψ̇ = T_x`, `I_z ψ̈ + ω_o h ψ − h φ̇ = T_z`.

pub mod analysis;
pub mod filter;
pub mod roll_yaw;
pub mod thruster_pulses;
pub mod whecon;
