//! Attitude determination as the modes use it: the MEKF, initialised from the star
//! tracker or a TRIAD fix (sun and magnetometer, or sun and earth sensor), propagated
//! on the gyros and updated with whatever attitude sensors are valid this cycle; and
//! the sensor-only sources a mode may fly instead ([`AttitudeSource`]): the star
//! tracker with the rate of Sidi §7.2.6, or the star tracker and gyro as they come.

use super::{CheckedFrame, EstimatorConfig};
use crate::Vector3;
use crate::attitude::{Quaternion, propagate, rate_between};
use crate::error::ConfigError;
use crate::estimation::{Mekf, RateEstimator, RateEstimatorConfig, RateStatus, Update, nadir_from_angles, triad};
use crate::modes::AttitudeSource;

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
    /// The star-tracker update was rejected by the innovation gate.
    pub star_tracker_gated: bool,
}

/// The estimator state of the flight software.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeDetermination {
    config: EstimatorConfig,
    filter: Mekf,
    initialised: bool,
    rate: Vector3,
    last_star_tracker: Option<Quaternion>,
    /// The source the current mode flies.
    source: AttitudeSource,
    /// Whether the sensor-only state is kept.
    keeps_sensed: bool,
    /// The sensor-only estimate (attitude fixes propagated between them).
    sensed: Option<SensedState>,
    /// Time of the last star-tracker sample \[s\].
    fix_time: Option<f64>,
    /// No star-tracker sample for longer than the rate filter's gap.
    tracking_lost: bool,
    /// The §7.2.6 rate filter, when a mode flies [`AttitudeSource::Gyroless`].
    rate_filter: Option<RateEstimator>,
}

/// Attitude and rate straight from the sensors.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SensedState {
    attitude: Quaternion,
    /// The gyro's rate as measured [rad/s].
    gyro: Vector3,
    /// The rate differentiated from the star tracker (Sidi Eq. 7.2.20, filtered) [rad/s].
    differentiated: Vector3,
}

impl AttitudeDetermination {
    /// Builds the filter.
    ///
    /// # Errors
    /// See [`Mekf::try_new`].
    /// The sensor-only state is kept when `sensed` (some mode flies a sensor-only
    /// source), and the rate filter built when `rate_filter` is given (some mode flies
    /// [`AttitudeSource::Gyroless`]).
    ///
    /// # Errors
    /// See [`Mekf::try_new`] and [`RateEstimator::try_new`].
    pub fn try_new(
        config: EstimatorConfig,
        sensed: bool,
        rate_filter: Option<RateEstimatorConfig>,
    ) -> Result<Self, ConfigError> {
        Ok(Self {
            filter: Mekf::try_new(config.mekf)?,
            config,
            initialised: false,
            rate: Vector3::zeros(),
            last_star_tracker: None,
            source: AttitudeSource::Mekf,
            keeps_sensed: sensed,
            sensed: None,
            fix_time: None,
            tracking_lost: false,
            rate_filter: rate_filter.map(RateEstimator::try_new).transpose()?,
        })
    }

    /// Selects the source the mode entered flies.
    pub fn select(&mut self, source: AttitudeSource) {
        self.source = source;
    }

    /// Whether the source has an absolute attitude (the filter initialised by a fix, or
    /// a star-tracker sample seen).
    pub const fn initialised(&self) -> bool {
        match self.source {
            AttitudeSource::Mekf => self.initialised,
            AttitudeSource::Gyroless => self.sensed.is_some() && !self.tracking_lost,
            AttitudeSource::Direct => self.sensed.is_some(),
        }
    }

    /// Estimated attitude, inertial -> body.
    pub fn attitude(&self) -> Quaternion {
        match (self.source, &self.sensed) {
            (AttitudeSource::Gyroless | AttitudeSource::Direct, Some(s)) => s.attitude,
            _ => self.filter.attitude(),
        }
    }

    /// Inertial body rate [rad/s]: the filter's bias-corrected gyro (the last good
    /// sample), the differentiated star tracker, or the gyro as measured.
    pub fn rate(&self) -> Vector3 {
        match (self.source, &self.sensed) {
            (AttitudeSource::Gyroless, Some(_)) if self.tracking_lost => Vector3::zeros(),
            (AttitudeSource::Gyroless, Some(s)) => s.differentiated,
            (AttitudeSource::Direct, Some(s)) => s.gyro,
            _ => self.rate,
        }
    }

    /// The filter (bias, covariance).
    pub const fn filter(&self) -> &Mekf {
        &self.filter
    }

    /// Re-initialises the filter from `attitude` (a star-tracker fix) with the bias
    /// corrected by `bias_error` [rad/s] (the estimate of bias minus true bias is
    /// `-bias_error`): the recovery of a gyro bias jump or a diverged estimate.
    pub fn reinitialise(&mut self, attitude: Quaternion, bias_error: Vector3) {
        self.filter.reset(attitude, self.filter.bias() + bias_error);
        self.rate -= bias_error;
        self.initialised = true;
    }

    /// One cycle: propagate over `checked.dt`, initialise if possible, then update.
    ///
    /// The rate is the bias-corrected gyro when valid; without a gyro it is the rate
    /// between the last two star-tracker attitudes (gyroless, [`rate_between`]), and
    /// without either the last rate is held (a short outage).
    pub fn step(&mut self, checked: &CheckedFrame) -> UpdatesUsed {
        let f = &checked.frame;
        let tracker = f.star_tracker.valid.then_some(f.star_tracker.value);
        if f.gyro.valid {
            self.rate = self.filter.corrected_rate(&f.gyro.value);
        } else if let Some(w) = self.last_star_tracker.zip(tracker).and_then(|(a, b)| rate_between(&a, &b, checked.dt))
        {
            self.rate = w;
        }
        self.last_star_tracker = tracker;
        self.filter.propagate(&(self.rate + self.filter.bias()), checked.dt);
        if self.keeps_sensed {
            self.sense(checked);
        }
        if !self.initialised {
            self.initialise(checked);
            return UpdatesUsed::default();
        }
        self.update(checked)
    }

    /// The sensor-only state: a star-tracker sample replaces the attitude, which is
    /// otherwise propagated on the source's rate; the samples pass the §7.2.6 rate
    /// filter. (A TRIAD fix is not used: its coarse-sensor noise, differentiated, would
    /// swamp the filter tuned for the star tracker.)
    fn sense(&mut self, checked: &CheckedFrame) {
        let f = &checked.frame;
        let fix = f.star_tracker.valid.then_some(f.star_tracker.value);
        let differentiated = match (self.rate_filter.as_mut(), fix) {
            (Some(r), Some(q)) => {
                let dt = self.fix_time.map_or(0.0, |t| f.time - t);
                Some(r.step(&q, dt))
            }
            _ => None,
        };
        if fix.is_some() {
            self.fix_time = Some(f.time);
        }
        // Past the filter's gap the differentiated rate is not known: the gyroless
        // source has no attitude to fly (rather than a stale rate to act on).
        self.tracking_lost = match (self.fix_time, self.rate_filter.as_ref()) {
            (Some(t), Some(r)) => f.time - t > r.config().max_gap,
            _ => false,
        };
        let gyro = f.gyro.valid.then_some(f.gyro.value);
        let Some(s) = self.sensed.as_mut() else {
            self.sensed = fix.map(|attitude| SensedState {
                attitude,
                gyro: gyro.unwrap_or_default(),
                differentiated: Vector3::zeros(),
            });
            return;
        };
        if let Some(g) = gyro {
            s.gyro = g;
        }
        if let Some(e) = differentiated.filter(|e| e.status == RateStatus::Valid) {
            s.differentiated = e.rate;
        }
        s.attitude = match fix {
            Some(q) => q,
            None => {
                let rate = if self.source == AttitudeSource::Direct { s.gyro } else { s.differentiated };
                propagate(&s.attitude, &rate, checked.dt)
            }
        };
    }

    fn initialise(&mut self, checked: &CheckedFrame) {
        if let Some(q) = attitude_fix(checked) {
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
        let mut star_tracker_gated = false;
        if f.star_tracker.valid {
            let [st, ..] = &mut flags;
            let u = self.filter.update_quaternion(&f.star_tracker.value, cfg.star_tracker_sigma);
            star_tracker_gated = u == Update::Gated;
            count(u, st);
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
        UpdatesUsed { star_tracker, sun, earth, magnetometer, gated: used.gated, star_tracker_gated }
    }
}

/// An absolute attitude from this cycle's sensors: the star tracker, else TRIAD on the
/// sun and the magnetometer, or on the sun and the earth sensor (the GEO missions,
/// Sidi §1.2: no magnetometer or star tracker).
fn attitude_fix(checked: &CheckedFrame) -> Option<Quaternion> {
    let f = &checked.frame;
    if f.star_tracker.valid {
        return Some(f.star_tracker.value);
    }
    let nav = f.navigation.value;
    let sun = if f.sun.valid { Some(f.sun.value) } else { f.coarse_sun.valid.then_some(f.coarse_sun.value) };
    let earth = f.earth.valid.then(|| nadir_from_angles(&f.earth.value)).flatten();
    let nadir = (-nav.position).try_normalize(1.0);
    match (sun, f.navigation.valid, f.magnetometer.valid, earth.zip(nadir)) {
        (Some(s), true, true, _) => triad(&s, &f.magnetometer.value, &nav.sun_direction, &nav.magnetic_field),
        (Some(s), true, false, Some((e, n))) => triad(&s, &e, &nav.sun_direction, &n),
        _ => None,
    }
}
