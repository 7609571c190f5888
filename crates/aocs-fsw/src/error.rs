//! Construction-time errors and the parameter checks that produce them.
//!
//! Every flight-software component is built from a `Config` by a `try_new` that checks
//! it once; a failed check returns a [`ConfigError`] naming the parameter. `step`
//! functions have no error path: bad sensor data becomes a status flag instead.

use core::fmt;

/// What was wrong with a configuration parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum Problem {
    /// The value is NaN or infinite.
    NotFinite,
    /// The value must be strictly positive.
    NotPositive,
    /// The value must be zero or positive.
    Negative,
    /// The value is outside its documented range.
    OutOfRange,
    /// The value contradicts another parameter (e.g. a low threshold above a high one).
    Inconsistent,
    /// A matrix or geometry is singular (e.g. wheels that cannot torque about an axis).
    Singular,
    /// More items than the compile-time capacity allows.
    TooMany,
    /// Fewer items than the component needs.
    TooFew,
    /// A valid request that this build of the flight software does not implement
    /// (e.g. a mode without the actuators it needs).
    Unsupported,
}

impl Problem {
    /// A short human-readable description.
    pub const fn describe(self) -> &'static str {
        match self {
            Problem::NotFinite => "must be finite",
            Problem::NotPositive => "must be > 0",
            Problem::Negative => "must be >= 0",
            Problem::OutOfRange => "is out of range",
            Problem::Inconsistent => "is inconsistent with another parameter",
            Problem::Singular => "is singular",
            Problem::TooMany => "has more items than the capacity",
            Problem::TooFew => "has too few items",
            Problem::Unsupported => "is not supported by this configuration",
        }
    }
}

/// A configuration parameter that failed its construction-time check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ConfigError {
    /// Name of the offending parameter, as spelled in the `Config` struct.
    pub parameter: &'static str,
    /// What was wrong with it.
    pub problem: Problem,
}

impl ConfigError {
    /// Builds an error for `parameter`.
    pub const fn new(parameter: &'static str, problem: Problem) -> Self {
        Self { parameter, problem }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.parameter, self.problem.describe())
    }
}

impl core::error::Error for ConfigError {}

/// Checks that `value` is finite.
///
/// # Errors
/// [`Problem::NotFinite`] for NaN or infinity.
pub fn finite(parameter: &'static str, value: f64) -> Result<f64, ConfigError> {
    if value.is_finite() { Ok(value) } else { Err(ConfigError::new(parameter, Problem::NotFinite)) }
}

/// Checks that `value` is finite and strictly positive.
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::NotPositive`].
pub fn positive(parameter: &'static str, value: f64) -> Result<f64, ConfigError> {
    if finite(parameter, value)? > 0.0 { Ok(value) } else { Err(ConfigError::new(parameter, Problem::NotPositive)) }
}

/// Checks that `value` is finite and not negative.
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::Negative`].
pub fn non_negative(parameter: &'static str, value: f64) -> Result<f64, ConfigError> {
    if finite(parameter, value)? >= 0.0 { Ok(value) } else { Err(ConfigError::new(parameter, Problem::Negative)) }
}

/// Checks that `value` is finite and inside `[low, high]`.
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::OutOfRange`].
pub fn in_range(parameter: &'static str, value: f64, low: f64, high: f64) -> Result<f64, ConfigError> {
    if (low..=high).contains(&finite(parameter, value)?) {
        Ok(value)
    } else {
        Err(ConfigError::new(parameter, Problem::OutOfRange))
    }
}

/// Checks that every component of a 3-vector is finite and strictly positive.
///
/// # Errors
/// As [`positive`], for the first failing component.
pub fn positive3(parameter: &'static str, v: &crate::Vector3) -> Result<(), ConfigError> {
    v.iter().try_for_each(|&x| positive(parameter, x).map(|_| ()))
}

/// Checks that every component of a 3-vector is finite and not negative.
///
/// # Errors
/// As [`non_negative`], for the first failing component.
pub fn non_negative3(parameter: &'static str, v: &crate::Vector3) -> Result<(), ConfigError> {
    v.iter().try_for_each(|&x| non_negative(parameter, x).map(|_| ()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_parameter_and_the_problem() {
        assert_eq!(positive("kp", 1.0), Ok(1.0));
        assert_eq!(positive("kp", 0.0), Err(ConfigError::new("kp", Problem::NotPositive)));
        assert_eq!(positive("kp", f64::NAN), Err(ConfigError::new("kp", Problem::NotFinite)));
        assert_eq!(non_negative("ki", -1e-9), Err(ConfigError::new("ki", Problem::Negative)));
        assert_eq!(non_negative("ki", 0.0), Ok(0.0));
        assert_eq!(in_range("zeta", 2.5, 0.0, 2.0), Err(ConfigError::new("zeta", Problem::OutOfRange)));
        assert_eq!(finite("x", f64::INFINITY), Err(ConfigError::new("x", Problem::NotFinite)));
        let e = ConfigError::new("wheel_axes", Problem::Singular);
        let mut buf = [0u8; 64];
        let mut w = Cursor { buf: &mut buf, len: 0 };
        core::fmt::write(&mut w, format_args!("{e}")).ok();
        assert_eq!(core::str::from_utf8(w.buf.get(..w.len).unwrap_or(&[])), Ok("wheel_axes is singular"));
    }

    struct Cursor<'a> {
        buf: &'a mut [u8],
        len: usize,
    }

    impl core::fmt::Write for Cursor<'_> {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            let end = self.len + s.len();
            let dst = self.buf.get_mut(self.len..end).ok_or(core::fmt::Error)?;
            dst.copy_from_slice(s.as_bytes());
            self.len = end;
            Ok(())
        }
    }
}
