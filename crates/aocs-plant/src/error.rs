//! Construction-time errors of the plant and the parameter checks that produce them.
//!
//! Every plant component is built from a `Config` by a `try_new` that checks it once; a
//! failed check returns a [`PlantConfigError`] naming the parameter (and, for lists such
//! as wheels, the index of the offending item). `step` functions then have no error path.

use std::fmt;

use nalgebra::Vector3;

/// What was wrong with a configuration parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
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
    /// The value contradicts another parameter or a physical law (e.g. the triangle
    /// inequality of the principal moments of inertia).
    Inconsistent,
    /// A matrix or a direction is singular or zero.
    Singular,
    /// A list has the wrong length.
    WrongLength,
}

impl Problem {
    /// A short human-readable description.
    pub const fn describe(self) -> &'static str {
        match self {
            Problem::NotFinite => "must be finite",
            Problem::NotPositive => "must be > 0",
            Problem::Negative => "must be >= 0",
            Problem::OutOfRange => "is out of range",
            Problem::Inconsistent => "is inconsistent",
            Problem::Singular => "is singular",
            Problem::WrongLength => "has the wrong length",
        }
    }
}

/// A configuration parameter of the plant that failed its construction-time check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PlantConfigError {
    /// Name of the offending parameter, as spelled in the `Config` struct.
    pub parameter: &'static str,
    /// Index of the offending item when the parameter belongs to a list (e.g. a wheel).
    pub index: Option<usize>,
    /// What was wrong with it.
    pub problem: Problem,
}

impl PlantConfigError {
    /// Builds an error for `parameter`.
    pub const fn new(parameter: &'static str, problem: Problem) -> Self {
        Self { parameter, index: None, problem }
    }

    /// The same error, attributed to item `index` of a list.
    pub const fn at(self, index: usize) -> Self {
        Self { index: Some(index), ..self }
    }
}

impl fmt::Display for PlantConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.index {
            Some(i) => write!(f, "{}[{}] {}", self.parameter, i, self.problem.describe()),
            None => write!(f, "{} {}", self.parameter, self.problem.describe()),
        }
    }
}

impl std::error::Error for PlantConfigError {}

/// Checks that `value` is finite.
///
/// # Errors
/// [`Problem::NotFinite`] for NaN or infinity.
pub fn finite(parameter: &'static str, value: f64) -> Result<f64, PlantConfigError> {
    if value.is_finite() { Ok(value) } else { Err(PlantConfigError::new(parameter, Problem::NotFinite)) }
}

/// Checks that `value` is finite and strictly positive.
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::NotPositive`].
pub fn positive(parameter: &'static str, value: f64) -> Result<f64, PlantConfigError> {
    if finite(parameter, value)? > 0.0 {
        Ok(value)
    } else {
        Err(PlantConfigError::new(parameter, Problem::NotPositive))
    }
}

/// Checks that `value` is finite and not negative.
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::Negative`].
pub fn non_negative(parameter: &'static str, value: f64) -> Result<f64, PlantConfigError> {
    if finite(parameter, value)? >= 0.0 { Ok(value) } else { Err(PlantConfigError::new(parameter, Problem::Negative)) }
}

/// Checks that `value` is finite and inside `[low, high]`.
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::OutOfRange`].
pub fn in_range(parameter: &'static str, value: f64, low: f64, high: f64) -> Result<f64, PlantConfigError> {
    if (low..=high).contains(&finite(parameter, value)?) {
        Ok(value)
    } else {
        Err(PlantConfigError::new(parameter, Problem::OutOfRange))
    }
}

/// Checks that every component of a 3-vector is finite.
///
/// # Errors
/// [`Problem::NotFinite`] for the first non-finite component.
pub fn finite3(parameter: &'static str, v: &Vector3<f64>) -> Result<Vector3<f64>, PlantConfigError> {
    v.iter().try_for_each(|&x| finite(parameter, x).map(|_| ()))?;
    Ok(*v)
}

/// Checks that a 3-vector is finite and not zero, and returns it normalised to unit length.
///
/// # Errors
/// [`Problem::NotFinite`], or [`Problem::Singular`] for a zero (or near-zero) vector.
pub fn unit3(parameter: &'static str, v: &Vector3<f64>) -> Result<Vector3<f64>, PlantConfigError> {
    finite3(parameter, v)?.try_normalize(1e-12).ok_or(PlantConfigError::new(parameter, Problem::Singular))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_parameter_and_the_problem() {
        assert_eq!(positive("inertia", 1.0), Ok(1.0));
        assert_eq!(positive("inertia", 0.0), Err(PlantConfigError::new("inertia", Problem::NotPositive)));
        assert_eq!(non_negative("k", -1e-9), Err(PlantConfigError::new("k", Problem::Negative)));
        assert_eq!(in_range("zeta", 2.5, 0.0, 2.0), Err(PlantConfigError::new("zeta", Problem::OutOfRange)));
        assert_eq!(finite("x", f64::NAN), Err(PlantConfigError::new("x", Problem::NotFinite)));
        assert_eq!(unit3("axis", &Vector3::zeros()), Err(PlantConfigError::new("axis", Problem::Singular)));
        assert_eq!(unit3("axis", &Vector3::new(0.0, 2.0, 0.0)), Ok(Vector3::y()));
        let e = PlantConfigError::new("axis_body", Problem::Singular).at(2);
        assert_eq!(e.to_string(), "axis_body[2] is singular");
    }
}
