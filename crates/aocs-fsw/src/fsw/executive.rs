//! `Fsw`: the estimators, guidance, laws and actuator logic, with the mode manager
//! deciding each cycle which of them is in charge.

use super::fault_response::{FaultResponse, Recovery};
use super::{
    Actuators, AttitudeDetermination, CheckedFrame, Commands, FswConfig, ParameterTable, SensorFrame, StepOutput,
    Telecommand, Telemetry, check_frame,
};
use crate::Vector3;
use crate::actuation::Bdot;
use crate::attitude::Quaternion;
use crate::capacity::MAX_WHEELS;
use crate::error::{ConfigError, Problem, in_range, positive};
use crate::events::{Event, EventKind, EventList, Rejection};
use crate::guidance::{
    Guidance, GuidanceConfig, GuidanceInput, PointingTarget, Reference, SlewProfile, SlewProfileConfig,
};
use crate::laws::{ErrorLawConfig, FeedForward, LawOutput, LawStatus, LoopShape, PdGains, QuaternionLaw};
use crate::modes::{Fault, FaultFlags, GuardInputs, ModeId, ModeManager};

/// Telecommands processed per cycle; more are rejected with [`Rejection::TooMany`].
pub const MAX_TELECOMMANDS_PER_STEP: usize = 8;

/// The modes this build implements; a sequence that enables any other is rejected.
const IMPLEMENTED: [ModeId; 10] = [
    ModeId::Standby,
    ModeId::RateDamping,
    ModeId::SunAcquisition,
    ModeId::SunPointing,
    ModeId::EarthAcquisition,
    ModeId::GeoEarthAcquisition,
    ModeId::FinePointing,
    ModeId::Slew,
    ModeId::Safe,
    ModeId::GyroCalibration,
];

/// Parameters loaded from the ground and currently active (reported in telemetry).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ActiveParameters {
    /// Sun-sensor bias removed from the measured sun direction [rad] (small rotation
    /// from the true to the measured direction).
    pub sun_sensor_bias: Vector3,
    /// Natural frequency of the pointing law [rad/s].
    pub natural_frequency: f64,
    /// Damping ratio of the pointing law.
    pub damping: f64,
}

/// The flight software. Build once with [`Fsw::try_new`]; call [`Fsw::step`] every
/// `period` seconds. `step` does not allocate, does not panic and does bounded work.
#[derive(Debug, Clone)]
pub struct Fsw {
    config: FswConfig,
    manager: ModeManager,
    estimator: AttitudeDetermination,
    guidance: Guidance,
    law: QuaternionLaw,
    bdot: Option<Bdot>,
    actuators: Actuators,
    target: Quaternion,
    parameters: ActiveParameters,
    pending: Option<(f64, ParameterTable)>,
    clock: Option<f64>,
    faults: FaultFlags,
    guided_mode: Option<ModeId>,
    fault_response: FaultResponse,
}

/// The control decision of one cycle before the actuator chain.
struct Control {
    torque: Vector3,
    dipole: Vector3,
    law: LawOutput,
    reference: Option<Reference>,
}

impl Fsw {
    /// Validates `config` and builds every component.
    ///
    /// # Errors
    /// The first invalid parameter ([`FswConfig::validate`] and each component's own
    /// checks), or a sequence that enables a mode this build does not implement or whose
    /// actuators are missing ([`Problem::Unsupported`]).
    pub fn try_new(config: FswConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        let actuators = Actuators::try_new(&config)?;
        check_modes_supported(&config, &actuators)?;
        let p = config.pointing;
        let law = pointing_law(&config, p.natural_frequency, p.damping)?;
        let bdot = config.rate_damping.bdot.map(Bdot::try_new).transpose()?;
        let target = config.initial_target.try_normalize().unwrap_or(Quaternion::IDENTITY);
        let guidance = Guidance::try_new(GuidanceConfig { target: PointingTarget::Inertial { attitude: target } })?;
        Ok(Self {
            manager: ModeManager::try_new(config.sequence)?,
            estimator: AttitudeDetermination::try_new(config.estimator)?,
            guidance,
            law,
            bdot,
            actuators,
            target,
            parameters: ActiveParameters {
                natural_frequency: p.natural_frequency,
                damping: p.damping,
                ..Default::default()
            },
            pending: None,
            clock: None,
            faults: FaultFlags::default(),
            guided_mode: None,
            fault_response: FaultResponse::default(),
            config,
        })
    }

    /// The current mode.
    pub fn mode(&self) -> ModeId {
        self.manager.mode()
    }

    /// The configuration it was built from.
    pub const fn config(&self) -> &FswConfig {
        &self.config
    }

    /// One FSW cycle: check the inputs, apply telecommands, estimate, run the mode
    /// manager and the mode's controller, and command the actuators.
    pub fn step(&mut self, frame: &SensorFrame, telecommands: &[Telecommand]) -> StepOutput {
        let mut events = EventList::default();
        let mut checked = check_frame(frame, self.clock, self.config.period, &self.config.input_limits);
        let now = checked.frame.time;
        self.clock = Some(now);
        self.correct_sun_bias(&mut checked);
        self.apply_telecommands(telecommands, now, &mut events);
        self.activate_pending(now, &mut events);
        let updates = self.estimator.step(&checked);
        let (speeds, wheel_fault) = wheel_speeds(&checked, self.config.wheels.map_or(0, |w| w.set.count));
        let mut faults = self.mask_faults(checked.faults);
        faults.set(Fault::WheelInvalid, wheel_fault);
        let recovery = Recovery { estimator: &mut self.estimator, actuators: &mut self.actuators };
        let detected =
            self.fault_response.step(&self.config, &checked, updates, recovery, now, self.faults, &mut events);
        faults.0 |= detected.0;
        self.record_fault_edges(faults, now, &mut events);

        let before = self.manager.mode();
        let h_wheels = self.actuators.wheel_body_momentum(&speeds);
        let mut control = self.control(before, &checked, checked.dt, &h_wheels);
        let inputs = self.guard_inputs(now, &control, &checked, faults);
        let mode = self.manager.step(&inputs, &mut events);
        if mode != before {
            control = self.control(mode, &checked, 0.0, &h_wheels);
        }
        let field = checked.frame.magnetometer.valid.then_some(&checked.frame.magnetometer.value);
        let commands = if mode == ModeId::Standby {
            Commands::default()
        } else {
            self.actuators.command(&control.torque, &control.dipole, &speeds, field)
        };
        self.fault_response.commanded(&commands.wheel_torque);
        let telemetry = self.telemetry(now, &control, updates, self.actuators.wheel_momentum(&speeds), faults, events);
        StepOutput { commands, telemetry }
    }

    /// Removes the ground-loaded sun-sensor bias: `s_true ≈ s_meas + δ × s_meas`.
    fn correct_sun_bias(&self, checked: &mut CheckedFrame) {
        let d = self.parameters.sun_sensor_bias;
        for r in [&mut checked.frame.sun, &mut checked.frame.coarse_sun] {
            if r.valid {
                r.value = (r.value + d.cross(&r.value)).try_normalize(0.0).unwrap_or(r.value);
            }
        }
    }

    fn apply_telecommands(&mut self, telecommands: &[Telecommand], now: f64, events: &mut EventList) {
        for (i, tc) in telecommands.iter().enumerate() {
            let outcome = if i >= MAX_TELECOMMANDS_PER_STEP {
                Err(Rejection::TooMany)
            } else {
                self.telecommand(tc, now, events)
            };
            let kind = match outcome {
                Ok(()) => EventKind::TelecommandAccepted,
                Err(r) => EventKind::TelecommandRejected(r),
            };
            events.push(Event { time: now, kind });
        }
    }

    fn telecommand(&mut self, tc: &Telecommand, now: f64, events: &mut EventList) -> Result<(), Rejection> {
        match *tc {
            Telecommand::GoToMode(mode) => {
                self.manager.command(mode, now, events)?;
                self.guided_mode = None;
                Ok(())
            }
            Telecommand::PointAt(q) => {
                self.target = q.try_normalize().ok_or(Rejection::InvalidArgument)?;
                if self.guided_mode == Some(ModeId::FinePointing) {
                    self.guided_mode = None;
                }
                Ok(())
            }
            Telecommand::SetWheelHealth { wheel, healthy } => {
                self.actuators
                    .set_wheel_failed(usize::from(wheel), !healthy)
                    .map_err(|_| Rejection::InvalidArgument)?;
                self.fault_response.wheel_declared(usize::from(wheel));
                Ok(())
            }
            Telecommand::LoadParameters { activate_at, table } => {
                if !activate_at.is_finite() {
                    return Err(Rejection::InvalidArgument);
                }
                validate_table(&self.config, &table).map_err(|_| Rejection::InvalidTable)?;
                self.pending = Some((activate_at, table));
                Ok(())
            }
        }
    }

    fn activate_pending(&mut self, now: f64, events: &mut EventList) {
        let Some((_, table)) = self.pending.filter(|(at, _)| now >= *at) else { return };
        match table {
            ParameterTable::SunSensorBias(bias) => self.parameters.sun_sensor_bias = bias,
            ParameterTable::PointingBandwidth { natural_frequency, damping } => {
                // Validated at load; a failure here leaves the old law in place.
                if let Ok(law) = pointing_law(&self.config, natural_frequency, damping) {
                    self.law = law;
                    self.parameters.natural_frequency = natural_frequency;
                    self.parameters.damping = damping;
                }
            }
        }
        self.pending = None;
        events.push(Event { time: now, kind: EventKind::ParametersActivated });
    }

    /// Faults of sensors that are not fitted are not faults.
    fn mask_faults(&self, mut faults: FaultFlags) -> FaultFlags {
        let fitted = self.config.fitted_sensors;
        for (fault, is_fitted) in [
            (Fault::GyroInvalid, fitted.gyro),
            (Fault::StarTrackerInvalid, fitted.star_tracker),
            (Fault::SunLost, fitted.sun || fitted.coarse_sun),
            (Fault::EarthLost, fitted.earth),
            (Fault::MagnetometerInvalid, fitted.magnetometer),
        ] {
            if !is_fitted {
                faults.set(fault, false);
            }
        }
        faults
    }

    fn record_fault_edges(&mut self, faults: FaultFlags, now: f64, events: &mut EventList) {
        for f in Fault::ALL {
            match (self.faults.contains(f), faults.contains(f)) {
                (false, true) => events.push(Event { time: now, kind: EventKind::FaultRaised(f) }),
                (true, false) => events.push(Event { time: now, kind: EventKind::FaultCleared(f) }),
                _ => {}
            }
        }
        self.faults = faults;
    }

    /// The control of `mode` this cycle (`dt` [s] advances guidance clocks; `h_wheels`
    /// is the wheel momentum in body axes [N·m·s]).
    fn control(&mut self, mode: ModeId, checked: &CheckedFrame, dt: f64, h_wheels: &Vector3) -> Control {
        let rate = self.estimator.rate();
        let f = &checked.frame;
        match mode {
            ModeId::Standby => Control {
                torque: Vector3::zeros(),
                dipole: Vector3::zeros(),
                law: LawOutput::default(),
                reference: None,
            },
            ModeId::RateDamping => {
                let dipole = match (&mut self.bdot, f.magnetometer.valid) {
                    (Some(b), true) => b.step(&f.magnetometer.value, checked.dt).dipole,
                    _ => Vector3::zeros(),
                };
                let torque = self.config.rate_damping.wheel_gain.map_or(Vector3::zeros(), |k| -k.component_mul(&rate));
                let law =
                    LawOutput { relative_rate: rate, derivative: torque, torque, scale: 1.0, ..Default::default() };
                Control { torque, dipole, law, reference: None }
            }
            _ => {
                let mut c = self.pointing(mode, checked, dt);
                c.torque += self.gyroscopic_torque(h_wheels);
                c
            }
        }
    }

    /// Gyroscopic decoupling `ω × (I ω + h_w)` [N·m]: the coupling terms of Euler's
    /// equation with wheels (Sidi §4.8, Eq. 4.8.14), cancelled so that each axis of the
    /// law sees the double integrator it was designed for (large rates in slews, and
    /// the wheels' stored momentum).
    fn gyroscopic_torque(&self, h_wheels: &Vector3) -> Vector3 {
        let w = self.estimator.rate();
        let h = self.config.inertia.component_mul(&w) + h_wheels;
        let t = w.cross(&h);
        if t.iter().all(|x| x.is_finite()) { t } else { Vector3::zeros() }
    }

    /// Guidance for `mode` and the quaternion law (Sidi Eq. 7.2.15) to its reference.
    fn pointing(&mut self, mode: ModeId, checked: &CheckedFrame, dt: f64) -> Control {
        if self.guided_mode != Some(mode) {
            self.enter_guidance(mode);
        }
        let f = &checked.frame;
        let nav = f.navigation.value;
        let sun_seen = (f.sun.valid || f.coarse_sun.valid) && f.navigation.valid;
        let input = GuidanceInput {
            attitude: self.estimator.attitude(),
            position: nav.position,
            velocity: nav.velocity,
            sun: sun_seen.then_some(nav.sun_direction),
        };
        let reference = self.guidance.step(&input, dt).reference;
        let law = if self.estimator.initialised() {
            self.law.step(&self.estimator.attitude(), &reference.attitude, &reference.rate_input(self.estimator.rate()))
        } else {
            // No absolute attitude yet: damp the rates only.
            let kd = self.law.config().gains.kd;
            let torque = -kd.component_mul(&self.estimator.rate());
            LawOutput {
                error_angle: core::f64::consts::PI,
                relative_rate: self.estimator.rate(),
                derivative: torque,
                torque,
                scale: 1.0,
                status: LawStatus::Nominal,
                ..Default::default()
            }
        };
        Control { torque: law.torque, dipole: Vector3::zeros(), law, reference: Some(reference) }
    }

    /// Sets the guidance target of `mode` on entry.
    fn enter_guidance(&mut self, mode: ModeId) {
        let sp = self.config.sun_pointing;
        let target = match mode {
            ModeId::SunAcquisition => PointingTarget::SunPointing { body_axis: sp.body_axis, roll_rate: 0.0 },
            ModeId::SunPointing | ModeId::GyroCalibration => {
                PointingTarget::SunPointing { body_axis: sp.body_axis, roll_rate: sp.roll_rate }
            }
            ModeId::Safe => match sp.search_rate.try_normalize(1e-12) {
                Some(axis) => PointingTarget::SunSafe {
                    sun_axis: sp.body_axis,
                    search_axis: axis,
                    search_rate: sp.search_rate.norm(),
                },
                None => PointingTarget::SunPointing { body_axis: sp.body_axis, roll_rate: 0.0 },
            },
            ModeId::EarthAcquisition | ModeId::GeoEarthAcquisition => PointingTarget::Nadir,
            ModeId::Slew => {
                let limits = self.config.slew;
                let plan = SlewProfile::try_new(SlewProfileConfig {
                    start: self.estimator.attitude(),
                    end: self.target,
                    max_rate: limits.max_rate,
                    max_acceleration: limits.max_acceleration,
                });
                match plan {
                    Ok(p) => PointingTarget::Slew(p),
                    Err(_) => PointingTarget::Inertial { attitude: self.target },
                }
            }
            _ => PointingTarget::Inertial { attitude: self.target },
        };
        // Every target above is built from validated configuration; on the impossible
        // failure the previous target stays.
        let _ = self.guidance.set_target(target);
        self.guided_mode = Some(mode);
    }

    fn guard_inputs(&self, now: f64, control: &Control, checked: &CheckedFrame, faults: FaultFlags) -> GuardInputs {
        let rate = match control.reference {
            Some(_) => control.law.relative_rate.norm(),
            None => self.estimator.rate().norm(),
        };
        // A slew is judged against its end attitude, not the moving profile reference.
        let attitude_error = match self.manager.mode() {
            ModeId::Slew => self.estimator.attitude().error_to(&self.target).angle(),
            _ => control.law.error_angle,
        };
        GuardInputs {
            time: now,
            attitude_error,
            rate,
            sensors: checked.status(),
            wheel_momentum_fraction: 0.0,
            burn_complete: false,
            faults,
        }
    }

    fn telemetry(
        &self,
        now: f64,
        control: &Control,
        updates: super::UpdatesUsed,
        wheel_momentum: [f64; MAX_WHEELS],
        faults: FaultFlags,
        events: EventList,
    ) -> Telemetry {
        let attitude = self.estimator.attitude();
        let target = control.reference.map_or(attitude, |r| r.attitude);
        let error_quaternion = attitude.error_to(&target);
        Telemetry {
            time: now,
            mode: self.manager.mode(),
            time_in_mode: self.manager.time_in_mode(now),
            estimator_initialised: self.estimator.initialised(),
            attitude,
            rate: self.estimator.rate(),
            gyro_bias: self.estimator.filter().bias(),
            attitude_sigma: self.estimator.filter().attitude_sigma(),
            updates,
            target,
            error_quaternion,
            attitude_error: error_quaternion.vector() * 2.0,
            error_angle: control.law.error_angle,
            law: control.law,
            torque_command: control.torque,
            wheel_momentum,
            faults,
            events,
        }
    }

    /// The parameters loaded from the ground that are active.
    pub const fn parameters(&self) -> &ActiveParameters {
        &self.parameters
    }
}

/// The pointing law for the spacecraft inertia and the given loop shape (Eq. 7.6.7).
fn pointing_law(config: &FswConfig, wn: f64, zeta: f64) -> Result<QuaternionLaw, ConfigError> {
    let gains = PdGains::design(&config.inertia, &LoopShape::uniform(wn, zeta))?;
    QuaternionLaw::try_new(ErrorLawConfig {
        gains,
        inertia: config.inertia,
        feed_forward: FeedForward::RateAndAcceleration,
        torque_limit: Some(config.pointing.torque_limit),
    })
}

fn validate_table(config: &FswConfig, table: &ParameterTable) -> Result<(), ConfigError> {
    match *table {
        ParameterTable::SunSensorBias(b) => {
            b.iter().try_for_each(|&x| in_range("sun_sensor_bias", x, -0.1, 0.1).map(|_| ()))
        }
        ParameterTable::PointingBandwidth { natural_frequency, damping } => {
            positive("natural_frequency", natural_frequency)?;
            in_range("damping", damping, 0.05, 5.0)?;
            pointing_law(config, natural_frequency, damping).map(|_| ())
        }
    }
}

/// Every enabled mode must be implemented and have the actuators it needs.
fn check_modes_supported(config: &FswConfig, actuators: &Actuators) -> Result<(), ConfigError> {
    for mode in ModeId::ALL.iter().copied().filter(|&m| config.sequence.is_enabled(m)) {
        if !IMPLEMENTED.contains(&mode) {
            return Err(ConfigError::new(mode.name(), Problem::Unsupported));
        }
        let needs_wheels = !matches!(mode, ModeId::Standby | ModeId::RateDamping);
        let damping_ok =
            config.rate_damping.bdot.is_some() || (config.rate_damping.wheel_gain.is_some() && actuators.has_wheels());
        if (needs_wheels && !actuators.has_wheels()) || (mode == ModeId::RateDamping && !damping_ok) {
            return Err(ConfigError::new(mode.name(), Problem::Unsupported));
        }
    }
    Ok(())
}

/// Measured wheel speeds [rad/s] (0 where invalid) and whether a fitted wheel's
/// tachometer was invalid.
fn wheel_speeds(checked: &CheckedFrame, count: usize) -> ([f64; MAX_WHEELS], bool) {
    let r = &checked.frame.wheel_speed;
    let speeds = core::array::from_fn(|i| r.get(i).filter(|w| w.valid).map_or(0.0, |w| w.value));
    (speeds, r.iter().take(count).any(|w| !w.valid))
}
