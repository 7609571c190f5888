//! Attitude determination as the modes use it: the MEKF, initialised from the star
//! tracker or a TRIAD fix (sun and magnetometer, or sun and earth sensor), propagated
//! on the gyros and updated with whatever attitude sensors are valid this cycle; and
//! the sensor-only sources a mode may fly instead ([`AttitudeSource`]): the star
//! tracker with the rate of Sidi §7.2.6 (and, while it cannot track, the rate from the
//! magnetometer's and the sun's directions, [`VectorRateEstimator`]), or the star
//! tracker and gyro as they come.

use super::{CheckedFrame, EstimatorConfig};
use crate::Vector3;
use crate::attitude::{Quaternion, propagate, rate_between};
use crate::error::ConfigError;
use crate::estimation::{
    Direction, MAX_DIRECTIONS, Mekf, Momentum, RateEstimator, RateEstimatorConfig, RateStatus, Update,
    VectorRateConfig, VectorRateEstimator, nadir_from_angles, triad,
};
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
    /// The §7.2.6 filter has a valid rate since it last (re)started.
    tracker_rate: bool,
    /// The rate from the measured directions, when a mode flies
    /// [`AttitudeSource::Gyroless`]: its rate while the star tracker does not track.
    vector_rate: Option<VectorRateEstimator>,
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
    /// source), and the rate estimators built when `gyroless` is given (some mode flies
    /// [`AttitudeSource::Gyroless`]): the §7.2.6 filter and the rate from directions.
    ///
    /// # Errors
    /// See [`Mekf::try_new`], [`RateEstimator::try_new`] and
    /// [`VectorRateEstimator::try_new`].
    pub fn try_new(
        config: EstimatorConfig,
        sensed: bool,
        gyroless: Option<(RateEstimatorConfig, VectorRateConfig)>,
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
            rate_filter: gyroless.map(|(r, _)| RateEstimator::try_new(r)).transpose()?,
            tracker_rate: false,
            vector_rate: gyroless.map(|(_, v)| VectorRateEstimator::try_new(v)).transpose()?,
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
    /// sample), the differentiated star tracker (while it tracks; else the rate from the
    /// measured directions while that is valid), or the gyro as measured.
    pub fn rate(&self) -> Vector3 {
        let directions = self.vector_rate.as_ref().map(|v| v.estimate()).filter(|e| e.status == RateStatus::Valid);
        match (self.source, &self.sensed) {
            (AttitudeSource::Gyroless, Some(s)) if self.tracker_rate && !self.tracking_lost => s.differentiated,
            (AttitudeSource::Gyroless, _) if directions.is_some() => directions.map_or(Vector3::zeros(), |e| e.rate),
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
    /// `momentum` (inertia and this cycle's wheel momentum) propagates the rate from the
    /// directions.
    ///
    /// The rate is the bias-corrected gyro when valid; without a gyro it is the rate
    /// between the last two star-tracker attitudes (gyroless, [`rate_between`]), and
    /// without either the last rate is held (a short outage).
    pub fn step(&mut self, checked: &CheckedFrame, momentum: &Momentum) -> UpdatesUsed {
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
        if let Some(v) = self.vector_rate.as_mut() {
            v.step(&directions(checked, &self.config), attitude_fix(checked).as_ref(), momentum, checked.dt);
        }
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
    /// filter, which starts from the rate of the directions when that is valid (the
    /// hand-over). (A TRIAD fix is not used: its coarse-sensor noise, differentiated,
    /// would swamp the filter tuned for the star tracker.)
    fn sense(&mut self, checked: &CheckedFrame) {
        let f = &checked.frame;
        let fix = f.star_tracker.valid.then_some(f.star_tracker.value);
        let handover = self.vector_rate.as_ref().map(|v| *v.estimate()).filter(|e| e.status == RateStatus::Valid);
        let differentiated = match (self.rate_filter.as_mut(), fix) {
            (Some(r), Some(q)) => {
                let dt = self.fix_time.map_or(0.0, |t| f.time - t);
                let e = r.step(&q, dt);
                if let (Some(h), RateStatus::Initialising | RateStatus::Restarted) = (handover, e.status) {
                    r.seed(&h.rate);
                }
                Some(e)
            }
            _ => None,
        };
        match differentiated.map(|e| e.status) {
            Some(RateStatus::Valid) => self.tracker_rate = true,
            Some(RateStatus::Initialising | RateStatus::Restarted) => self.tracker_rate = false,
            _ => {}
        }
        if fix.is_some() {
            self.fix_time = Some(f.time);
        }
        // Past the filter's gap the differentiated rate is not known: the gyroless
        // source has no attitude to fly (rather than a stale rate to act on).
        self.tracking_lost = match (self.fix_time, self.rate_filter.as_ref()) {
            (Some(t), Some(r)) => f.time - t > r.config().max_gap,
            _ => false,
        };
        self.tracker_rate &= !self.tracking_lost;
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

/// This cycle's directions for [`VectorRateEstimator`] with their inertial references
/// (navigation valid): the magnetometer's field, and the fine sun sensor's or else the
/// coarse sun sensors' sun vector, each with its configured noise.
fn directions(checked: &CheckedFrame, config: &EstimatorConfig) -> [Option<Direction>; MAX_DIRECTIONS] {
    let f = &checked.frame;
    let nav = f.navigation.valid.then_some(&f.navigation.value);
    let field = nav.filter(|_| f.magnetometer.valid).map(|n| Direction {
        body: f.magnetometer.value,
        reference: n.magnetic_field,
        sigma: config.magnetometer_sigma,
    });
    let sun = match (f.sun.valid, f.coarse_sun.valid) {
        (true, _) => Some((f.sun.value, config.sun_sigma)),
        (false, true) => Some((f.coarse_sun.value, config.coarse_sun_sigma)),
        _ => None,
    };
    let sun = nav.zip(sun).map(|(n, (body, sigma))| Direction { body, reference: n.sun_direction, sigma });
    [field, sun]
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
