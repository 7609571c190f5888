//! Attitude determination as the modes use it: the MEKF, initialised from the star
//! tracker or a TRIAD fix (sun and magnetometer, or sun and earth sensor), propagated
//! on the gyros and updated with whatever attitude sensors are valid this cycle.

use super::{CheckedFrame, EstimatorConfig};
use crate::Vector3;
use crate::attitude::Quaternion;
use crate::error::ConfigError;
use crate::estimation::{Mekf, Update, nadir_from_angles, triad};

/// Which sensors were used this cycle (for telemetry).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct UpdatesUsed {
    /// Star tracker update accepted.
    pub star_tracker: bool,
    /// A sun-sensor update accepted.
    pub sun: bool,
    /// Earth-sensor update accepted.
    pub earth: bool,
    /// Magnetometer update accepted.
    pub magnetometer: bool,
    /// Updates rejected by the innovation gate.
    pub gated: u8,
}

/// The estimator state of the flight software.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeDetermination {
    config: EstimatorConfig,
    filter: Mekf,
    initialised: bool,
    rate: Vector3,
}

impl AttitudeDetermination {
    /// Builds the filter.
    ///
    /// # Errors
    /// See [`Mekf::try_new`].
    pub fn try_new(config: EstimatorConfig) -> Result<Self, ConfigError> {
        Ok(Self { filter: Mekf::try_new(config.mekf)?, config, initialised: false, rate: Vector3::zeros() })
    }

    /// Whether an absolute attitude fix has initialised the filter.
    pub const fn initialised(&self) -> bool {
        self.initialised
    }

    /// Estimated attitude, inertial -> body.
    pub const fn attitude(&self) -> Quaternion {
        self.filter.attitude()
    }

    /// Bias-corrected inertial body rate [rad/s] (the last good gyro sample).
    pub const fn rate(&self) -> Vector3 {
        self.rate
    }

    /// The filter (bias, covariance).
    pub const fn filter(&self) -> &Mekf {
        &self.filter
    }

    /// One cycle: propagate over `checked.dt`, initialise if possible, then update.
    pub fn step(&mut self, checked: &CheckedFrame) -> UpdatesUsed {
        let f = &checked.frame;
        if f.gyro.valid {
            self.rate = self.filter.corrected_rate(&f.gyro.value);
        }
        // Without a gyro the last rate is held for propagation (a short outage).
        self.filter.propagate(&(self.rate + self.filter.bias()), checked.dt);
        if !self.initialised {
            self.initialise(checked);
            return UpdatesUsed::default();
        }
        self.update(checked)
    }

    fn initialise(&mut self, checked: &CheckedFrame) {
        let f = &checked.frame;
        let fix = if f.star_tracker.valid {
            Some(f.star_tracker.value)
        } else {
            let nav = f.navigation.value;
            let sun = if f.sun.valid { Some(f.sun.value) } else { f.coarse_sun.valid.then_some(f.coarse_sun.value) };
            let earth = f.earth.valid.then(|| nadir_from_angles(&f.earth.value)).flatten();
            let nadir = (-nav.position).try_normalize(1.0);
            match (sun, f.navigation.valid, f.magnetometer.valid, earth.zip(nadir)) {
                (Some(s), true, true, _) => triad(&s, &f.magnetometer.value, &nav.sun_direction, &nav.magnetic_field),
                // Sun and earth (the GEO missions, Sidi §1.2: no magnetometer or star tracker).
                (Some(s), true, false, Some((e, n))) => triad(&s, &e, &nav.sun_direction, &n),
                _ => None,
            }
        };
        if let Some(q) = fix {
            self.filter.reset(q, self.filter.bias());
            self.initialised = true;
        }
    }

    fn update(&mut self, checked: &CheckedFrame) -> UpdatesUsed {
        let f = &checked.frame;
        let cfg = self.config;
        let mut used = UpdatesUsed::default();
        let mut count = |u: Update, flag: &mut bool| match u {
            Update::Accepted => *flag = true,
            Update::Gated => used.gated = used.gated.saturating_add(1),
            Update::Invalid => {}
        };
        let mut flags = [false; 4];
        if f.star_tracker.valid {
            let [st, ..] = &mut flags;
            count(self.filter.update_quaternion(&f.star_tracker.value, cfg.star_tracker_sigma), st);
        }
        if f.navigation.valid {
            let nav = f.navigation.value;
            let [_, sun, earth, mag] = &mut flags;
            if f.sun.valid {
                count(self.filter.update_direction(&f.sun.value, &nav.sun_direction, cfg.sun_sigma), sun);
            } else if f.coarse_sun.valid {
                count(self.filter.update_direction(&f.coarse_sun.value, &nav.sun_direction, cfg.coarse_sun_sigma), sun);
            }
            if let (true, Some(body_nadir), Some(nadir)) =
                (f.earth.valid, nadir_from_angles(&f.earth.value), (-nav.position).try_normalize(1.0))
            {
                count(self.filter.update_direction(&body_nadir, &nadir, cfg.earth_sigma), earth);
            }
            if f.magnetometer.valid && !f.star_tracker.valid {
                count(
                    self.filter.update_direction(&f.magnetometer.value, &nav.magnetic_field, cfg.magnetometer_sigma),
                    mag,
                );
            }
        }
        let [star_tracker, sun, earth, magnetometer] = flags;
        UpdatesUsed { star_tracker, sun, earth, magnetometer, gated: used.gated }
    }
}
