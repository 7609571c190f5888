//! Earth-sensor low-pass filter with filtered differentiation (Sidi Fig. 8.3.2).
//!
//! The sensor angle passes through two equal real poles `1/(1 + s/ω_c)²`; the rate is
//! the derivative of that filtered angle, so the control network `(k + k_d s)/(1 + s/ω_c)²`
//! is realised without differentiating raw noise. Discretised exactly for a
//! zero-order-hold input.

use crate::error::{ConfigError, positive};

/// Output of one [`LagPairDifferentiator`] step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FilteredAngle {
    /// Filtered angle `y = u/(1 + s/ω_c)²` [rad].
    pub angle: f64,
    /// Filtered rate `s·u/(1 + s/ω_c)²` [rad/s].
    pub rate: f64,
}

/// Two cascaded first-order lags at `ω_c` with the rate taken from the second lag's
/// state equation, `ẏ₂ = ω_c (y₁ − y₂)` (Sidi Fig. 8.3.2 "LP filter").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LagPairDifferentiator {
    corner: f64,
    first: f64,
    second: f64,
    initialised: bool,
}

impl LagPairDifferentiator {
    /// Builds the filter with corner frequency `corner` [rad/s] (0.2 rad/s in §8.3.2).
    ///
    /// # Errors
    /// `corner` not finite or not positive.
    pub fn try_new(corner: f64) -> Result<Self, ConfigError> {
        positive("filter_corner", corner)?;
        Ok(Self { corner, first: 0.0, second: 0.0, initialised: false })
    }

    /// Clears the state; the next [`step`](Self::step) starts at rest on its input.
    pub fn reset(&mut self) {
        self.initialised = false;
    }

    /// The last output, without advancing.
    pub fn output(&self) -> FilteredAngle {
        FilteredAngle { angle: self.second, rate: self.corner * (self.first - self.second) }
    }

    /// Advances by `dt` [s] with the input `u` [rad] held over the step and returns the
    /// output at the end of the step. The first call, or `dt <= 0`, initialises the
    /// filter at rest on `u` (zero rate). A non-finite `u` or `dt` leaves the state
    /// unchanged.
    pub fn step(&mut self, u: f64, dt: f64) -> FilteredAngle {
        if !u.is_finite() || !dt.is_finite() {
            return self.output();
        }
        if !self.initialised || dt <= 0.0 {
            self.first = u;
            self.second = u;
            self.initialised = true;
            return self.output();
        }
        // Exact ZOH transition of x' = [[-w, 0], [w, -w]] x + [w, 0] u.
        let wdt = self.corner * dt;
        let e = libm::exp(-wdt);
        let first = e * self.first + (1.0 - e) * u;
        let second = wdt * e * self.first + e * self.second + (1.0 - e - wdt * e) * u;
        self.first = first;
        self.second = second;
        self.output()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_a_ramp_with_the_exact_rate_and_a_two_pole_lag() {
        // u = c t through 1/(1+s/w)^2: y = c (t - 2/w) + transients, rate -> c.
        let mut f = LagPairDifferentiator::try_new(0.2).unwrap();
        let c = 1e-3;
        let dt = 0.5;
        f.step(0.0, 0.0);
        let mut out = FilteredAngle::default();
        for k in 0..400 {
            // ZOH input held at its mid-step value reproduces the ramp to O(dt^2).
            out = f.step(c * (k as f64 + 0.5) * dt, dt);
        }
        let t = 400.0 * dt;
        assert!((out.rate - c).abs() < 1e-6 * c.max(1.0) + 1e-9);
        assert!((out.angle - c * (t - 2.0 / 0.2)).abs() < 1e-6);
    }

    #[test]
    fn rejects_bad_corner_and_holds_on_nan() {
        assert!(LagPairDifferentiator::try_new(0.0).is_err());
        let mut f = LagPairDifferentiator::try_new(1.0).unwrap();
        f.step(0.1, 0.0);
        let held = f.step(f64::NAN, 0.1);
        assert_eq!(held.angle, 0.1);
        assert_eq!(held.rate, 0.0);
    }
}
