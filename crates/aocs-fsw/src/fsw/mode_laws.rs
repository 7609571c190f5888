//! The control configuration of each mode: which estimate, target, law and actuators
//! are in charge (Sidi §1.2, Table 1.1 for the geostationary sequence; Ch. 6 for the
//! spinning modes; Ch. 7 for the three-axis modes).

use super::executive::{Control, Route};
use super::thruster_chain::Modulation;
use super::{CheckedFrame, Fsw};
use crate::Vector3;
use crate::capacity::MAX_WHEELS;
use crate::guidance::{GuidanceInput, PointingTarget, Reference, SlewProfile, SlewProfileConfig, orbit_frame};
use crate::laws::{LawOutput, LawStatus, gyroscopic_torque, sun_error, sun_vector_law};
use crate::modes::{
    Actuation, Completion, Controller, FaultFlags, GuardInputs, LawChoice, ModeBehaviour, ModeId, SpinLaw, SubState,
    Target,
};
use crate::slew::rotation_error;

impl Fsw {
    /// The control of the mode entered last (`mode`) this cycle (`dt` [s] advances
    /// guidance clocks and filters; `h_wheels` is the wheel momentum in body axes
    /// [N·m·s]), as its behaviour ([`ModeBehaviour::of`]) and profile say.
    pub(super) fn control(&mut self, mode: ModeId, checked: &CheckedFrame, dt: f64, h_wheels: &Vector3) -> Control {
        let behaviour = ModeBehaviour::of(mode);
        if checked.frame.earth.valid {
            self.earth_search = false;
        }
        let searching =
            (behaviour.earth_search_until_fix && !self.estimator.initialised() && self.config.fitted_sensors.earth)
                || (behaviour.earth_search && self.earth_search);
        let sun_law = (behaviour.sun_law_without_fix && self.sun_direct) || searching;
        let mut c = match behaviour.controller {
            Controller::Idle => Control::idle(),
            Controller::RateDamping => self.rate_damping(checked),
            _ if sun_law => self.sun_vector(behaviour.target, searching, checked),
            Controller::ThreeAxis => self.three_axis(mode, checked, dt, h_wheels),
            Controller::WheelRunUp => {
                let mut c = self.three_axis(mode, checked, dt, h_wheels);
                c.wheel_torque = self
                    .momentum_wheel_speed(checked)
                    .zip(self.bias.as_ref())
                    .map(|(w, b)| b.run_up(w, self.config.period));
                c
            }
            Controller::MomentumBias => self.bias_control(checked, dt),
            Controller::Spin(law) => self.spin_control(law),
            Controller::Precession => self.precession(checked),
        };
        c.engine_on = behaviour.engine && self.burn.is_some_and(|b| !b.complete());
        c
    }

    /// The route of a three-axis torque by the profile: with [`Actuation::Auto`] the
    /// reaction wheels if fitted, else the thrusters through the profile's modulation.
    fn attitude_route(&self) -> Route {
        let thrusters = Route::Thrusters(Modulation::Attitude(self.profile.thrusters));
        match self.profile.actuation {
            Actuation::Wheels => Route::Wheels,
            Actuation::Thrusters => thrusters,
            Actuation::Auto if self.actuators.has_wheels() || self.thrusters.is_none() => Route::Wheels,
            Actuation::Auto => thrusters,
        }
    }

    /// Rate damping: B-dot with the torquers, and `T = -K_d ω` by the wheels or, without
    /// them, the thrusters.
    fn rate_damping(&mut self, checked: &CheckedFrame) -> Control {
        let f = &checked.frame;
        let rate = self.estimator.rate();
        let dipole = match (&mut self.bdot, f.magnetometer.valid) {
            (Some(b), true) => b.step(&f.magnetometer.value, checked.dt).dipole,
            _ => Vector3::zeros(),
        };
        let torque = self.config.rate_damping.wheel_gain.map_or(Vector3::zeros(), |k| -k.component_mul(&rate));
        let law = LawOutput { relative_rate: rate, derivative: torque, torque, scale: 1.0, ..Default::default() };
        let mut c = Control::torque(torque, law, self.attitude_route());
        c.dipole = dipole;
        c
    }

    /// Guidance and the profile's law with gyroscopic decoupling, on the attitude route.
    fn three_axis(&mut self, mode: ModeId, checked: &CheckedFrame, dt: f64, h_wheels: &Vector3) -> Control {
        let mut c = self.pointing(mode, checked, dt);
        c.torque += self.gyroscopic_torque(h_wheels);
        c.route = self.attitude_route();
        c
    }

    /// The per-axis quasi-time-optimal law (Sidi §7.6) to `reference`: each body axis
    /// of the rotation error `α e` (with its rate `−ω_BR`) through its own switching
    /// curve; `None` without the law's parameters.
    fn time_optimal(&mut self, reference: &Reference) -> Option<LawOutput> {
        let attitude = self.estimator.attitude();
        let qe = attitude.error_to(&reference.attitude);
        let relative_rate = self.estimator.rate() - qe.dcm().0.transpose() * reference.rate;
        let error = rotation_error(&attitude, &reference.attitude);
        let out = self.time_optimal.as_mut()?.step(&error, &-relative_rate);
        Some(LawOutput {
            error,
            error_angle: qe.angle(),
            relative_rate,
            unsaturated: out.axes.map(|a| a.unclamped).into(),
            torque: out.torque,
            scale: 1.0,
            ..LawOutput::default()
        })
    }

    /// Gyroscopic decoupling on the estimated rate (Eq. 4.8.14, [`gyroscopic_torque`]).
    fn gyroscopic_torque(&self, h_wheels: &Vector3) -> Vector3 {
        gyroscopic_torque(&self.config.inertia, &self.estimator.rate(), h_wheels)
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
        let time_optimal = match self.profile.law {
            LawChoice::TimeOptimal if self.estimator.initialised() => self.time_optimal(&reference),
            _ => None,
        };
        let law = if let Some(law) = time_optimal {
            law
        } else if self.estimator.initialised() {
            let rates = reference.rate_input(self.estimator.rate());
            self.law.step(&self.estimator.attitude(), &reference.attitude, &rates, self.config.period)
        } else {
            // No absolute attitude yet: damp the rates only.
            let kd = self.law.gains().kd;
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
        let mut c = Control::torque(law.torque, law, Route::Wheels);
        c.reference = Some(reference);
        c
    }

    /// Sets the guidance target of `mode` on entry.
    fn enter_guidance(&mut self, mode: ModeId) {
        let sp = self.config.sun_pointing;
        let target = match ModeBehaviour::of(mode).target {
            Target::SunAcquisition => PointingTarget::SunPointing { body_axis: sp.body_axis, roll_rate: 0.0 },
            // Gyro calibration against the earth and sun sensors (Table 1.1 events 9-10):
            // the earth on +Z_B (the earth sensor's boresight) and the sun as near its
            // axis as the geometry allows.
            Target::Calibration if self.config.fitted_sensors.earth => {
                PointingTarget::NadirAndSun { nadir_axis: Vector3::z(), sun_axis: sp.body_axis }
            }
            Target::SunPointing | Target::Calibration => {
                PointingTarget::SunPointing { body_axis: sp.body_axis, roll_rate: sp.roll_rate }
            }
            Target::SunSafe => match sp.search_rate.try_normalize(1e-12) {
                Some(axis) => PointingTarget::SunSafe {
                    sun_axis: sp.body_axis,
                    search_axis: axis,
                    search_rate: sp.search_rate.norm(),
                },
                None => PointingTarget::SunPointing { body_axis: sp.body_axis, roll_rate: 0.0 },
            },
            // The apogee-boost attitude is the earth-acquisition one (+Z_B to the earth,
            // Table 1.1 event 11); GEO acquisition and the wheel run-up hold the orbit frame.
            Target::Nadir => PointingTarget::Nadir,
            // The time-optimal law turns to the target itself (Sidi §7.6).
            Target::Slew if self.profile.law != LawChoice::TimeOptimal => {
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
            Target::Slew | Target::Inertial => PointingTarget::Inertial { attitude: self.target },
        };
        // Every target above is built from validated configuration; on the impossible
        // failure the previous target stays.
        let _ = self.guidance.set_target(target);
        self.guided_mode = Some(mode);
    }

    /// Sun acquisition on the sun sensor alone, before any attitude fix ([`sun_vector_law`]
    /// to the configured body axis, rate-limited at the slew rate limit): the reference
    /// rate is the roll about the sun line of `sun_pointing` and of the earth search of
    /// gyro calibration, or the search rate while the sun is not seen (zero in a
    /// predicted eclipse).
    fn sun_vector(&mut self, target: Target, earth_search: bool, checked: &CheckedFrame) -> Control {
        let f = &checked.frame;
        let sp = self.config.sun_pointing;
        let sun = if f.sun.valid { Some(f.sun.value) } else { f.coarse_sun.valid.then_some(f.coarse_sun.value) };
        let b = sp.body_axis.try_normalize(0.0).unwrap_or(-Vector3::x());
        let (error, angle, reference_rate) = match sun {
            Some(s) => {
                let (error, angle) = sun_error(&b, &s);
                let roll = if target == Target::SunAcquisition { 0.0 } else { sp.roll_rate };
                (error, angle, s * roll)
            }
            // In a predicted eclipse there is nothing to find: hold the rate at zero.
            None if self.in_eclipse() => (Vector3::zeros(), core::f64::consts::PI, Vector3::zeros()),
            None => (Vector3::zeros(), core::f64::consts::PI, sp.search_rate),
        };
        let relative_rate = self.estimator.rate() - reference_rate;
        let limit = self.config.pointing.torque_limit;
        let law = sun_vector_law(self.law.gains(), &error, angle, &relative_rate, self.config.slew.max_rate, &limit);
        let mut c = Control::torque(law.torque, law, self.attitude_route());
        c.sub_state = match sun {
            _ if earth_search => SubState::EarthSearch,
            Some(_) => SubState::SunHold,
            None => SubState::SunSearch,
        };
        c
    }

    /// The measured momentum-wheel speed [rad/s], if the wheel and its tachometer are valid.
    fn momentum_wheel_speed(&self, checked: &CheckedFrame) -> Option<f64> {
        let w = self.config.momentum_wheel.as_ref()?;
        checked.frame.wheel_speed.get(w.index).filter(|r| r.valid).map(|r| r.value)
    }

    /// `station_keeping` and `normal`: pitch by the wheel, roll/yaw by WHECON and the
    /// dumping pulses through the integrating modulators. The guards see the filtered
    /// earth-sensor roll and pitch (held during an outage) and the rate relative to the
    /// orbit frame.
    fn bias_control(&mut self, checked: &CheckedFrame, dt: f64) -> Control {
        let f = &checked.frame;
        let speed = self.momentum_wheel_speed(checked).unwrap_or(0.0);
        let earth = f.earth.valid.then_some(&f.earth.value);
        let command = self.bias.as_mut().map(|b| b.step(earth, speed, dt)).unwrap_or_default();
        let angles = command.filtered;
        let orbit =
            orbit_frame(&f.navigation.value.position, &f.navigation.value.velocity).filter(|_| f.navigation.valid);
        let orbit_rate = orbit.map_or(Vector3::zeros(), |r| r.rate);
        let law = LawOutput {
            error: Vector3::new(angles.roll, angles.pitch, 0.0),
            error_angle: libm::hypot(angles.roll, angles.pitch),
            relative_rate: self.estimator.rate() - orbit_rate,
            torque: command.thruster_torque,
            unsaturated: command.thruster_torque,
            scale: 1.0,
            ..Default::default()
        };
        let mut c = Control::torque(command.thruster_torque, law, Route::Thrusters(Modulation::Bias));
        // The reference of the bias modes is the orbit frame (roll, pitch, yaw errors in
        // telemetry are those of Ch. 8), though only roll and pitch are measured.
        c.reference = orbit;
        c.wheel_torque = Some(command.wheel_torque);
        c
    }

    /// The spin-up, spinning burn, despin and denutation laws through the thrusters.
    fn spin_control(&mut self, spin_law: SpinLaw) -> Control {
        let rate = self.estimator.rate();
        let Some(s) = self.spin.as_mut() else { return Control::idle() };
        let command = match spin_law {
            SpinLaw::SpinUp => s.spin_up(&rate),
            SpinLaw::DeltaV => s.delta_v(&rate),
            SpinLaw::Despin => s.despin(&rate),
            SpinLaw::Denutation => s.denutate(&rate),
        };
        let law = LawOutput {
            relative_rate: command.relative_rate,
            torque: command.torque,
            unsaturated: command.torque,
            scale: 1.0,
            ..Default::default()
        };
        Control::torque(command.torque, law, Route::Thrusters(Modulation::Direct))
    }

    /// The precession kicks of the plan made on entry.
    fn precession(&mut self, checked: &CheckedFrame) -> Control {
        let attitude = self.estimator.attitude();
        let sun = checked.frame.navigation.value.sun_direction;
        let rate = self.estimator.rate();
        let Some(s) = self.spin.as_mut() else { return Control::idle() };
        let jets = s.precession_step(&attitude, &sun, self.config.period);
        let spin_rate = self.config.spin.map_or(0.0, |c| c.spin_rate);
        let law = LawOutput {
            relative_rate: Vector3::new(rate.x, rate.y, rate.z - spin_rate),
            scale: 1.0,
            ..Default::default()
        };
        let mut c = Control::torque(Vector3::zeros(), law, Route::None);
        c.jets = Some(jets);
        c
    }

    pub(super) fn guard_inputs(
        &self,
        now: f64,
        control: &Control,
        checked: &CheckedFrame,
        faults: FaultFlags,
        speeds: &[f64; MAX_WHEELS],
    ) -> GuardInputs {
        let behaviour = ModeBehaviour::of(self.manager.mode());
        let rate =
            if behaviour.inertial_rate_guard { self.estimator.rate().norm() } else { control.law.relative_rate.norm() };
        // A slew is judged against its end attitude, not the moving profile reference.
        let attitude_error = if behaviour.final_target_guard {
            self.estimator.attitude().error_to(&self.target).angle()
        } else {
            control.law.error_angle
        };
        let wheel_momentum_fraction = match (&self.bias, &self.config.momentum_wheel) {
            (Some(b), Some(w)) => b.fraction(speeds.get(w.index).copied().unwrap_or(0.0)),
            _ => 0.0,
        };
        let burn_complete = match behaviour.completion {
            Completion::Burn => self.burn.is_some_and(|b| b.complete()),
            Completion::Precession => self.spin.is_some_and(|s| s.precession_complete()),
            Completion::None => false,
        };
        GuardInputs {
            time: now,
            attitude_error,
            rate,
            sensors: checked.status(),
            wheel_momentum_fraction,
            burn_complete,
            faults,
        }
    }
}
