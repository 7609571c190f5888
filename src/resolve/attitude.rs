//! The spacecraft's initial attitude, from whichever key gives it: the quaternion
//! `spacecraft.initial_attitude_q` or the Euler angles `initial_attitude_euler_deg` in
//! `initial_attitude_euler_sequence` (never both); and the unit-norm rule of a
//! quaternion key ([`unit_quaternion`]).

use aocs_plant::dynamics::from_scalar_last;
use nalgebra::UnitQuaternion;

use super::consistency::Failure;
use super::fsw_config::euler_sequence;
use super::units::{deg, quaternion_euler};
use crate::scenario::KeyPath;
use crate::scenario::edge::{ScenarioFile, Spacecraft};

/// Norm error a quaternion is taken with as unit without a word \[-\]: a copy to
/// 7 decimals is within it.
pub const UNIT_NORM_TOLERANCE: f64 = 1e-6;

/// Largest norm error normalised away, with a note \[-\]: each of 4 components rounded
/// to 4 decimals is off by 5e-5 at most, so its norm by 1e-4 at most.
pub const NORMALISED_TOLERANCE: f64 = 1e-3;

/// Checks the initial attitude keys of `s`: at most one of the quaternion and the Euler
/// angles, and the quaternion's norm.
///
/// # Errors
/// Both keys given (at the Euler angles), or a quaternion norm off by more than
/// [`NORMALISED_TOLERANCE`].
///
/// Returns the notes of the run: a quaternion normalised.
pub fn check(s: &ScenarioFile) -> Result<Vec<String>, Failure> {
    let sc = &s.spacecraft;
    let key = KeyPath::root().key("spacecraft");
    match (sc.initial_attitude_q, sc.initial_attitude_euler_deg) {
        (Some(_), Some(_)) => Err((
            key.key("initial_attitude_euler_deg"),
            "is given with spacecraft.initial_attitude_q: give the initial attitude once".to_owned(),
        )),
        (Some(q), None) => Ok(unit_quaternion(&key.key("initial_attitude_q"), q)?.into_iter().collect()),
        (None, _) => Ok(Vec::new()),
    }
}

/// Whether `q`, the value at `key`, is a unit quaternion after normalising: `None` when
/// its norm is within [`UNIT_NORM_TOLERANCE`] of 1, the note of its normalisation when
/// within [`NORMALISED_TOLERANCE`].
///
/// # Errors
/// A norm further from 1, shown in the message.
pub fn unit_quaternion(key: &KeyPath, q: [f64; 4]) -> Result<Option<String>, Failure> {
    let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let off = (norm - 1.0).abs();
    if off <= UNIT_NORM_TOLERANCE {
        Ok(None)
    } else if off <= NORMALISED_TOLERANCE {
        Ok(Some(format!("{key} had norm {norm} and was normalised")))
    } else {
        Err((
            key.clone(),
            format!("must have unit norm (within {NORMALISED_TOLERANCE}, then normalised), got norm {norm}"),
        ))
    }
}

/// The initial attitude of `sc`, body from reference: its quaternion normalised, the
/// quaternion of its Euler angles, or the identity.
pub fn initial_attitude(sc: &Spacecraft) -> UnitQuaternion<f64> {
    match (sc.initial_attitude_q, sc.initial_attitude_euler_deg) {
        (Some(q), _) => from_scalar_last(q),
        (None, Some(angles)) => {
            from_scalar_last(quaternion_euler(angles.map(deg), euler_sequence(sc.initial_attitude_euler_sequence)).q)
        }
        (None, None) => UnitQuaternion::identity(),
    }
}
