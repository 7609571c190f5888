//! `Fsw`: the estimators, guidance, laws and actuator logic, with the mode manager
//! deciding each cycle which of them is in charge.

use super::bias_modes::BiasLoops;
use super::burn::BurnMonitor;
use super::fault_response::{FaultResponse, Recovery};
use super::spin_modes::SpinControl;
use super::thruster_chain::{Modulation, ThrusterChain};
use super::{
    Actuators, AttitudeDetermination, CheckedFrame, Commands, FswConfig, ParameterTable, SensorFrame, StepOutput,
    Telecommand, Telemetry, check_frame,
};
use crate::Vector3;
use crate::actuation::Bdot;
use crate::attitude::Quaternion;
use crate::capacity::{MAX_THRUSTERS, MAX_WHEELS};
use crate::error::{ConfigError, Problem, in_range, positive};
use crate::estimation::Momentum;
use crate::events::{Event, EventKind, EventList, Rejection};
use crate::guidance::{Guidance, GuidanceConfig, PointingTarget, Reference};
use crate::laws::{AttitudeLaw, ErrorLawConfig, FeedForward, LawChoice, LawOutput, LawParameters, LoopShape, PdGains};
use crate::modes::{
    AttitudeSource, Completion, Controller, Fault, FaultFlags, ModeBehaviour, ModeId, ModeManager, ModeProfile,
    SpinLaw, SubState, Target,
};
use crate::slew::ThreeAxisTimeOptimal;

/// Telecommands processed per cycle; more are rejected with [`Rejection::TooMany`].
pub const MAX_TELECOMMANDS_PER_STEP: usize = 8;

/// Parameters loaded from the ground and currently active (reported in telemetry).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ActiveParameters {
    /// Sun-sensor bias removed from the measured sun direction \[rad\] (small rotation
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
    pub(super) config: FswConfig,
    pub(super) manager: ModeManager,
    pub(super) estimator: AttitudeDetermination,
    pub(super) guidance: Guidance,
    /// The attitude law of the mode's profile, built on entry.
    pub(super) law: AttitudeLaw,
    pub(super) bdot: Option<Bdot>,
    /// The per-axis time-optimal slew law, when the `slew` mode flies it (Sidi §7.6).
    pub(super) time_optimal: Option<ThreeAxisTimeOptimal>,
    pub(super) actuators: Actuators,
    pub(super) target: Quaternion,
    parameters: ActiveParameters,
    pending: Option<(f64, ParameterTable)>,
    clock: Option<f64>,
    faults: FaultFlags,
    pub(super) guided_mode: Option<ModeId>,
    pub(super) thrusters: Option<ThrusterChain>,
    pub(super) bias: Option<BiasLoops>,
    pub(super) burn: Option<BurnMonitor>,
    pub(super) spin: Option<SpinControl>,
    /// The mode whose controllers were last initialised.
    entered: Option<ModeId>,
    /// The profile of that mode.
    pub(super) profile: ModeProfile,
    /// The sun modes fly the direct sun-sensor law: entered without an attitude fix.
    pub(super) sun_direct: bool,
    /// Earth acquisition searches by rolling about the sun line until the earth sensor
    /// sees the earth: entered with the earth out of view, the attitude about the sun
    /// line is not known (Sidi §1.2, Table 1.1 event 11).
    pub(super) earth_search: bool,
    fault_response: FaultResponse,
}

/// Which actuators realise a control torque.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Route {
    /// The reaction wheels.
    Wheels,
    /// The thrusters, through the given modulation.
    Thrusters(Modulation),
    /// Nothing (or explicit jet on-times).
    None,
}

/// The control decision of one cycle before the actuator chain.
pub(super) struct Control {
    pub(super) torque: Vector3,
    pub(super) dipole: Vector3,
    pub(super) law: LawOutput,
    pub(super) reference: Option<Reference>,
    pub(super) route: Route,
    /// Momentum-wheel motor torque [N·m], when the mode drives the wheel.
    pub(super) wheel_torque: Option<f64>,
    pub(super) engine_on: bool,
    /// Explicit thruster on-times [s] (precession kicks).
    pub(super) jets: Option<[f64; MAX_THRUSTERS]>,
    /// What the controller is doing within the mode.
    pub(super) sub_state: SubState,
}

impl Control {
    /// No torque, no actuator.
    pub(super) fn idle() -> Self {
        Self::torque(Vector3::zeros(), LawOutput::default(), Route::None)
    }

    /// A torque request through `route`, with the law terms `law` for telemetry.
    pub(super) fn torque(torque: Vector3, law: LawOutput, route: Route) -> Self {
        Self {
            torque,
            dipole: Vector3::zeros(),
            law,
            reference: None,
            route,
            wheel_torque: None,
            engine_on: false,
            jets: None,
            sub_state: SubState::Nominal,
        }
    }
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
        let law = pointing_law(&config, LawChoice::Quaternion, p.natural_frequency, p.damping)?;
        let bdot = config.rate_damping.bdot.map(Bdot::try_new).transpose()?;
        let time_optimal = config.slew.time_optimal.map(ThreeAxisTimeOptimal::try_new).transpose()?;
        let target = config.initial_target.try_normalize().unwrap_or(Quaternion::IDENTITY);
        let guidance = Guidance::try_new(GuidanceConfig { target: PointingTarget::Inertial { attitude: target } })?;
        let bias_modulator = config.momentum_wheel.as_ref().map(|w| &w.modulator);
        let thrusters = config
            .thrusters
            .as_ref()
            .map(|t| ThrusterChain::try_new(t, bias_modulator, config.profile_parameters.pwm))
            .transpose()?;
        let bias = config.momentum_wheel.map(BiasLoops::try_new).transpose()?;
        let spin = config.spin.map(|s| SpinControl::try_new(s, config.inertia.z)).transpose()?;
        Ok(Self {
            manager: ModeManager::try_new(config.sequence)?,
            estimator: AttitudeDetermination::try_new(
                config.estimator,
                flies_source(&config, |s| s != AttitudeSource::Mekf),
                flies_source(&config, |s| s == AttitudeSource::Gyroless)
                    .then_some((config.profile_parameters.rate_filter, config.profile_parameters.vector_rate)),
            )?,
            guidance,
            law,
            bdot,
            time_optimal,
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
            thrusters,
            bias,
            burn: config.engine.map(BurnMonitor::new),
            spin,
            entered: None,
            profile: ModeProfile::default(),
            sun_direct: false,
            earth_search: false,
            fault_response: FaultResponse::default(),
            config,
        })
    }

    /// The precession plan being flown by `spin_precession` (made on entry), if any.
    pub fn precession_plan(&self) -> Option<&crate::spin::precession::PrecessionPlan> {
        self.spin.as_ref().and_then(SpinControl::plan)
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
        let count = self.config.wheels.map_or(0, |w| w.set.count);
        let momentum_wheel = self.config.momentum_wheel.map(|w| w.index);
        let (speeds, wheel_fault) = wheel_speeds(&checked, |i| i < count || momentum_wheel == Some(i));
        let h_wheels = self.actuators.wheel_body_momentum(&speeds) + self.momentum_wheel_body(&speeds);
        let updates = self.estimator.step(&checked, &Momentum { inertia: self.config.inertia, wheels: h_wheels });
        let mut faults = self.mask_faults(checked.faults);
        faults.set(Fault::WheelInvalid, wheel_fault);
        let recovery = Recovery {
            estimator: &mut self.estimator,
            actuators: &mut self.actuators,
            thrusters: self.thrusters.as_mut(),
            wheel_momentum: h_wheels,
        };
        let detected =
            self.fault_response.step(&self.config, &checked, updates, recovery, now, self.faults, &mut events);
        faults.0 |= detected.0;
        // An eclipse is not a sun loss.
        if self.fault_response.in_eclipse() {
            faults.set(Fault::SunLost, false);
        }
        self.record_fault_edges(faults, now, &mut events);

        let before = self.manager.mode();
        if self.entered != Some(before) {
            self.enter(before, &checked);
        }
        let mut control = self.control(before, &checked, checked.dt, &h_wheels);
        let inputs = self.guard_inputs(now, &control, &checked, faults, &speeds);
        let mode = self.manager.step(&inputs, &mut events);
        if mode != before {
            self.enter(mode, &checked);
            control = self.control(mode, &checked, 0.0, &h_wheels);
        }
        let field = checked.frame.magnetometer.valid.then_some(&checked.frame.magnetometer.value);
        let commands = self.command(mode, &control, &speeds, field);
        self.fault_response.commanded(&commands.wheel_torque, self.thruster_only_torque(&control, &commands));
        if let (Some(b), true) = (self.burn.as_mut(), commands.engine_on) {
            b.fire(self.config.period);
        }
        let telemetry = self.telemetry(now, &control, updates, self.wheel_momentum(&speeds), faults, events);
        StepOutput { commands, telemetry }
    }

    /// Initialises the controllers of `mode` on entry: its profile's source and law,
    /// the modulators, and what its behaviour starts (a burn, a precession plan).
    fn enter(&mut self, mode: ModeId, checked: &CheckedFrame) {
        let behaviour = ModeBehaviour::of(mode);
        self.entered = Some(mode);
        self.profile = self.config.sequence.rules(mode).profile;
        self.estimator.select(self.profile.source);
        self.rebuild_law();
        self.sun_direct = !self.estimator.initialised();
        self.earth_search = behaviour.earth_search && self.config.fitted_sensors.earth && !checked.frame.earth.valid;
        if let Some(t) = self.thrusters.as_mut() {
            t.reset();
        }
        if let Some(b) = self.bias.as_mut() {
            b.reset();
        }
        if let (Some(b), Completion::Burn) = (self.burn.as_mut(), behaviour.completion) {
            b.start();
        }
        if let Some(s) = self.spin.as_mut() {
            s.reset();
            if behaviour.controller == Controller::Precession {
                s.start_precession(&self.estimator.attitude(), &checked.frame.navigation.value.sun_direction);
            }
        }
    }

    /// The profile's law at the active loop shape (validated for every enabled mode at
    /// construction; a failure keeps the previous law).
    fn rebuild_law(&mut self) {
        let p = self.parameters;
        if let Ok(law) = pointing_law(&self.config, self.profile.law, p.natural_frequency, p.damping) {
            self.law = law;
        }
    }

    /// The actuator commands of `control` in `mode`.
    fn command(
        &mut self,
        mode: ModeId,
        control: &Control,
        speeds: &[f64; MAX_WHEELS],
        field: Option<&Vector3>,
    ) -> Commands {
        let thruster_branch = self.thrusters.as_ref().map(ThrusterChain::branch).unwrap_or_default();
        if ModeBehaviour::of(mode).controller == Controller::Idle {
            return Commands { thruster_branch, ..Commands::default() };
        }
        let wheel_request = if control.route == Route::Wheels { control.torque } else { Vector3::zeros() };
        let mut out = self.actuators.command(&wheel_request, &control.dipole, speeds, field);
        if let (Route::Thrusters(m), Some(t)) = (control.route, self.thrusters.as_mut()) {
            out.thruster_on_time = t.on_times(&control.torque, m, self.config.period);
        }
        if let Some(jets) = control.jets {
            out.thruster_on_time = jets;
        }
        // On-times come from pulse timing that can round one ulp past the cycle; the bus
        // contract is [0, period].
        let period = self.config.period;
        out.thruster_on_time = out.thruster_on_time.map(|t| if t.is_finite() { t.clamp(0.0, period) } else { 0.0 });
        if let (Some(w), Some(t)) = (&self.config.momentum_wheel, control.wheel_torque)
            && let Some(slot) = out.wheel_torque.get_mut(w.index)
        {
            *slot = if t.is_finite() { t.clamp(-w.max_torque, w.max_torque) } else { 0.0 };
        }
        out.engine_on = control.engine_on;
        out.thruster_branch = thruster_branch;
        out
    }

    /// The mean torque [N·m] of this cycle's thruster on-times when the thruster chain
    /// alone torques the body (no wheel torque, no engine, no explicit jets): what the
    /// thruster check compares with the next cycle's measured acceleration.
    fn thruster_only_torque(&self, control: &Control, commands: &Commands) -> Option<Vector3> {
        let chain = self.thrusters.as_ref()?;
        let alone = matches!(control.route, Route::Thrusters(_))
            && control.jets.is_none()
            && !commands.engine_on
            && commands.wheel_torque.iter().all(|t| *t == 0.0);
        alone.then(|| chain.realised_torque(&commands.thruster_on_time))
    }

    /// Momentum-wheel momentum in body axes [N·m·s] (zero without one).
    fn momentum_wheel_body(&self, speeds: &[f64; MAX_WHEELS]) -> Vector3 {
        match (&self.bias, &self.config.momentum_wheel) {
            (Some(b), Some(w)) => b.body_momentum(speeds.get(w.index).copied().unwrap_or(0.0)),
            _ => Vector3::zeros(),
        }
    }

    /// Momentum of each wheel slot [N·m·s]: reaction wheels and the momentum wheel.
    fn wheel_momentum(&self, speeds: &[f64; MAX_WHEELS]) -> [f64; MAX_WHEELS] {
        let mut h = self.actuators.wheel_momentum(speeds);
        if let (Some(b), Some(w)) = (&self.bias, &self.config.momentum_wheel)
            && let (Some(slot), Some(speed)) = (h.get_mut(w.index), speeds.get(w.index))
        {
            *slot = b.momentum(*speed);
        }
        h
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
                self.entered = None;
                Ok(())
            }
            Telecommand::PointAt(q) => {
                self.target = q.try_normalize().ok_or(Rejection::InvalidArgument)?;
                // A mode holding the inertial target takes the new one at once.
                if self.guided_mode.is_some_and(|m| ModeBehaviour::of(m).target == Target::Inertial) {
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
            Telecommand::SelectThrusterBranch(branch) => {
                let chain = self.thrusters.as_mut().ok_or(Rejection::InvalidArgument)?;
                if !chain.select(branch) {
                    return Err(Rejection::InvalidArgument);
                }
                self.fault_response.thruster_branch_declared(branch);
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
            ParameterTable::ApogeeBurn { delta_v, max_duration } => {
                // Validated at load (an engine is fitted); a failure changes nothing.
                if let Some(b) = self.burn.as_mut() {
                    let _ = b.load(delta_v, max_duration);
                }
            }
            ParameterTable::PointingBandwidth { natural_frequency, damping } => {
                // Validated at load; a failure here leaves the old law in place.
                if let Ok(law) = pointing_law(&self.config, self.profile.law, natural_frequency, damping) {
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
            profile: self.profile,
            sub_state: control.sub_state,
            estimator_initialised: self.estimator.initialised(),
            attitude,
            rate: self.estimator.rate(),
            gyro_bias: self.estimator.filter().bias(),
            attitude_sigma: self.estimator.filter().attitude_sigma(),
            gyro_bias_sigma: self.estimator.filter().bias_sigma(),
            updates,
            target,
            error_quaternion,
            attitude_error: error_quaternion.vector() * 2.0,
            error_angle: control.law.error_angle,
            law: control.law,
            torque_command: control.torque,
            wheels_saturated: self.actuators.wheels_saturated(),
            wheel_momentum,
            burn: self.burn.map(|b| b.status()).unwrap_or_default(),
            faults,
            events,
        }
    }

    /// Whether the orbit predicts an eclipse (the last cycle's navigation data).
    pub const fn in_eclipse(&self) -> bool {
        self.fault_response.in_eclipse()
    }

    /// The parameters loaded from the ground that are active.
    pub const fn parameters(&self) -> &ActiveParameters {
        &self.parameters
    }
}

/// The law `choice` for the spacecraft inertia and the given loop shape (Eq. 7.6.7).
pub(super) fn pointing_law(
    config: &FswConfig,
    choice: LawChoice,
    wn: f64,
    zeta: f64,
) -> Result<AttitudeLaw, ConfigError> {
    let gains = PdGains::design(&config.inertia, &LoopShape::uniform(wn, zeta))?;
    let law = ErrorLawConfig {
        gains,
        inertia: config.inertia,
        feed_forward: FeedForward::RateAndAcceleration,
        torque_limit: Some(config.pointing.torque_limit),
    };
    let pp = &config.profile_parameters;
    let parameters = LawParameters { integral: pp.integral, filtered_pd: pp.filtered_pd, sample_time: config.period };
    AttitudeLaw::try_new(choice, law, &parameters)
}

/// Whether an enabled mode flies a source that `pick` selects.
fn flies_source(config: &FswConfig, pick: impl Fn(AttitudeSource) -> bool) -> bool {
    let seq = &config.sequence;
    ModeId::ALL.iter().any(|&m| seq.is_enabled(m) && pick(seq.rules(m).profile.source))
}

fn validate_table(config: &FswConfig, table: &ParameterTable) -> Result<(), ConfigError> {
    match *table {
        ParameterTable::SunSensorBias(b) => {
            b.iter().try_for_each(|&x| in_range("sun_sensor_bias", x, -0.1, 0.1).map(|_| ()))
        }
        ParameterTable::ApogeeBurn { delta_v, max_duration } => {
            if config.engine.is_none() {
                return Err(ConfigError::new("engine", Problem::Unsupported));
            }
            positive("delta_v", delta_v)?;
            positive("max_duration", max_duration).map(|_| ())
        }
        ParameterTable::PointingBandwidth { natural_frequency, damping } => {
            positive("natural_frequency", natural_frequency)?;
            in_range("damping", damping, 0.05, 5.0)?;
            pointing_law(config, LawChoice::Quaternion, natural_frequency, damping).map(|_| ())
        }
    }
}

/// Every enabled mode must have the actuators and sections its behaviour needs
/// (three-axis control wheels or thrusters; burns an engine and thrusters; the bias
/// modes a momentum wheel and thrusters; the spin modes their section and thrusters)
/// and what its profile chooses.
fn check_modes_supported(config: &FswConfig, actuators: &Actuators) -> Result<(), ConfigError> {
    for mode in ModeId::ALL.iter().copied().filter(|&m| config.sequence.is_enabled(m)) {
        if !behaviour_supported(config, actuators, ModeBehaviour::of(mode)) {
            return Err(ConfigError::new(mode.name(), Problem::Unsupported));
        }
        config.check_profile(mode)?;
    }
    Ok(())
}

fn behaviour_supported(config: &FswConfig, actuators: &Actuators, behaviour: ModeBehaviour) -> bool {
    let thrusters = config.thrusters.is_some();
    let engine = config.engine.is_some() && thrusters;
    let spin = config.spin.is_some() && thrusters;
    let attitude = actuators.has_wheels() || thrusters;
    let rd = config.rate_damping;
    match behaviour.controller {
        Controller::Idle => true,
        Controller::RateDamping => rd.bdot.is_some() || (rd.wheel_gain.is_some() && attitude),
        Controller::ThreeAxis if behaviour.engine => engine,
        Controller::ThreeAxis => attitude,
        Controller::WheelRunUp | Controller::MomentumBias => config.momentum_wheel.is_some() && thrusters,
        Controller::Spin(SpinLaw::DeltaV) => spin && engine,
        Controller::Spin(_) => spin,
        Controller::Precession => spin && config.spin.is_some_and(|s| s.precession.is_some()),
    }
}

/// Measured wheel speeds [rad/s] (0 where invalid) and whether a fitted wheel's
/// tachometer was invalid.
/// `fitted` marks the slots in use.
fn wheel_speeds(checked: &CheckedFrame, fitted: impl Fn(usize) -> bool) -> ([f64; MAX_WHEELS], bool) {
    let r = &checked.frame.wheel_speed;
    let speeds = core::array::from_fn(|i| r.get(i).filter(|w| w.valid).map_or(0.0, |w| w.value));
    (speeds, r.iter().enumerate().any(|(i, w)| fitted(i) && !w.valid))
}
