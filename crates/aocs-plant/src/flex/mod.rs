//! Flexible appendages and propellant slosh coupled to the rigid body (Sidi Ch. 10):
//! one-mass and multi-mass panel models (§10.2.2-10.2.3), one-mass slosh (§10.4.3) and the
//! generic modal form they share (§10.5). Attach them with
//! `RigidBodyConfig::appendages`; each is switchable per scenario by including it or not.

pub mod appendage;
pub mod panel;
pub mod slosh;

pub use appendage::{AppendageConfig, ModalSystem};
pub use panel::{cantilever_two_mass_stiffness, one_mass_panel_mode, one_mass_panel_pair, panel_pair};
pub use slosh::SloshConfig;
