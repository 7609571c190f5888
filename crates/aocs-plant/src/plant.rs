//! The top-level simulation plant: attitude (rigid body, wheels, flexible and slosh modes),
//! orbit, environment, actuators and sensors, advanced together.
//!
//! ```text
//! Plant::try_new(PlantConfig) -> Plant
//! plant.step(dt, &ActuatorInputs)     advance the truth by dt, inputs held over the step
//! plant.sense() -> SensorOutputs      sample every sensor whose update period has elapsed
//! plant.attitude(), body_rate(), wheel_speeds(), orbit(), angular_momentum_inertial(), ...
//! ```
//!
//! The plant is assembled from its component models, one path for every user: every
//! wheel of `body.wheels` is driven through a [`ReactionWheel`] (motor torque limit,
//! back-EMF speed limit, friction, quantisation, failures), every thruster is a
//! [`Thruster`], every torquer a [`MagneticTorquer`], the engine an [`ApogeeMotor`] on the
//! engine geometry; the flexible appendages of `appendages` and the slosh modes of the
//! `tanks` are coupled to the rigid body, and the tanks set the mass, centre of mass and
//! inertia. The defaults of the model configurations are ideal (no friction, no
//! quantisation, no rise time, no misalignment), so a configuration that sets only the
//! geometry flies as the ideal actuators did, as long as its wheels stay below the
//! default 5,700 rpm where the 6,000 rpm speed limit starts to taper the torque.
//!
//! One step (zero-order hold of every command over `[t, t + dt]`):
//! 1. the actuators turn the commands into a latched motor torque per wheel, a body force
//!    and torque about the current centre of mass (thrusters, engine), a body magnetic
//!    dipole (torquers) and a propellant use, limited by what the tanks hold;
//! 2. the orbit (Cowell, from `orbit`) advances with the thrust force, rotated to inertial
//!    axes with the attitude at the start of the step; the slosh modes take the step's
//!    thrust along their axes (Sidi Eqs. 10.4.8/9);
//! 3. the attitude advances with RK4 (or Dormand-Prince), the environment torques being
//!    evaluated at every stage from the stage's attitude and the Hermite-interpolated orbit
//!    position: gravity gradient, magnetic `m x B`, solar radiation pressure and drag on
//!    the surfaces; the wheel torques from the stage's wheel speeds (friction, speed
//!    limit); thruster and engine torques are held;
//! 4. the propellant used lowers the mass and moves the inertia and the centre of mass
//!    ([`MassProperties`]).
//!
//! Failures are set at run time: [`Plant::set_wheel_failure`] (a `Stuck` wheel locks its
//! rotor, moving its momentum into the body), [`Plant::set_thruster_failure`] and
//! [`Plant::set_thruster_enabled`].
//!
//! Noise: every sensor owns a [`NoiseStream`] derived from `PlantConfig::seed` and its
//! own stream id ([`stream_id`]), so `sense` needs no generator argument and the same seed
//! reproduces every sample bit for bit whatever the order or rate of the calls.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::actuators::{
    ApogeeMotor, ApogeeMotorConfig, BurnOutput, MagneticTorquer, MotorKind, ReactionWheel, Thruster, ThrusterFailure,
    ThrusterModelConfig, ThrusterPulse, TorquerModelConfig, WheelDriveConfig, WheelFailure, WheelTorque,
};
pub use crate::actuators::{ThrusterConfig, TorquerConfig};
use crate::dynamics::{
    MassProperties, MassPropertiesConfig, RigidBody, RigidBodyConfig, TankConfig, dcm_body_from_inertial,
};
use crate::eclipse::{ShadowModel, illumination};
pub use crate::environment::ExponentialAtmosphere;
use crate::environment::{
    Engine, EngineConfig, Surface, TiltedDipole, TiltedDipoleConfig, drag, gravity_gradient_torque, magnetic_torque,
    quasi_constant_field_orbit, solar_pressure, velocity_relative_to_atmosphere,
};
use crate::ephemeris::{SOLAR_PRESSURE_1AU, inverse_square, moon_position, sun_position};
use crate::error::{PlantConfigError, Problem, positive};
use crate::flex::{Appendage, TankSloshConfig};
use crate::integrator::hermite_position;
use crate::orbit::{Cowell, CowellConfig, OrbitState, ThrustInput, dcm_ref_from_inertial};
use crate::rng::{NoiseStream, StreamKind, stream_id};
use crate::sensors::{
    CoarseSunSensor, CoarseSunSensorConfig, EarthSensor, EarthSensorConfig, FineSunSensor, FineSunSensorConfig,
    HorizonAngles, Magnetometer, MagnetometerConfig, RateGyro, RateGyroConfig, RateIntegratingGyro,
    RateIntegratingGyroConfig, Reading, SensorTruth, StarTracker, StarTrackerConfig, SunAngles, WheelTachometer,
    WheelTachometerConfig,
};

/// Geomagnetic field model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum MagneticFieldModel {
    /// No field (magnetic torque and magnetometer see zero).
    #[default]
    Off,
    /// Tilted dipole rotating with the Earth ([`TiltedDipole`]).
    TiltedDipole(TiltedDipoleConfig),
    /// Sidi Eq. 7.4.7 in the orbit frame with constant phase and inclination
    /// ([`quasi_constant_field_orbit`]).
    QuasiConstant {
        /// Dipole strength `m` [T m^3].
        strength: f64,
        /// Phase from the equatorial to the geomagnetic ascending node, `eta_m` \[rad\].
        eta_m: f64,
        /// Inclination of the orbit to the geomagnetic equator, `xi_m` \[rad\].
        xi_m: f64,
    },
}

/// Which environment torques act on the attitude.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EnvironmentConfig {
    /// Gravity-gradient torque (Sidi §4.8).
    pub gravity_gradient: bool,
    /// Geomagnetic field for the torquers and the magnetometer.
    pub magnetic_field: MagneticFieldModel,
    /// The spacecraft's surfaces for solar pressure and drag.
    pub surfaces: Vec<Surface>,
    /// Solar radiation pressure torque on the surfaces (App. C.3), pressure `F_e / c` at
    /// 1 AU ([`SOLAR_PRESSURE_1AU`], Sidi §2.8.4) scaled by `(1 AU / d)^2` for the
    /// spacecraft's distance `d` from the sun and by the illuminated fraction.
    pub solar_pressure: bool,
    /// Aerodynamic torque on the surfaces, when an atmosphere is given (Example 2.7.1).
    pub atmosphere: Option<ExponentialAtmosphere>,
    /// Earth shadow for the sun sensors and solar pressure.
    pub shadow: ShadowModel,
    /// A constant disturbance torque fixed in the body, body axes [N m] (the `D` of the
    /// Sidi §9.4 examples; zero by default).
    pub constant_torque: Vector3<f64>,
}

/// The apogee engine: geometry and misalignment ([`EngineConfig`]) and specific impulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantEngineConfig {
    /// Geometry, thrust and misalignment.
    pub engine: EngineConfig,
    /// Specific impulse \[s\].
    pub isp: f64,
}

/// The apogee engine's motor (Sidi §6.2, Table C.2.2). Plain data.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EngineMotorConfig {
    /// Solid (burns to depletion once ignited) or liquid (fires while commanded, the
    /// default).
    pub kind: MotorKind,
    /// Propellant loaded in the motor itself \[kg\] (a solid motor's grain); `None` (the
    /// default) for an engine fed from the tanks, limited only by what they hold.
    pub propellant: Option<f64>,
}

/// The sensor suite; each list may be empty.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensorSuiteConfig {
    /// Rate gyros (three-axis packages).
    pub rate_gyros: Vec<RateGyroConfig>,
    /// Rate-integrating gyros.
    pub rate_integrating_gyros: Vec<RateIntegratingGyroConfig>,
    /// Coarse (cosine) sun sensors.
    pub coarse_sun_sensors: Vec<CoarseSunSensorConfig>,
    /// Fine two-axis sun sensors.
    pub fine_sun_sensors: Vec<FineSunSensorConfig>,
    /// Infrared earth (horizon) sensors.
    pub earth_sensors: Vec<EarthSensorConfig>,
    /// Star trackers.
    pub star_trackers: Vec<StarTrackerConfig>,
    /// Magnetometers.
    pub magnetometers: Vec<MagnetometerConfig>,
    /// Wheel tachometers.
    pub tachometers: Vec<WheelTachometerConfig>,
    /// Field at the magnetometers per unit torquer dipole, body axes [T/(A m^2)]: the
    /// magnetometer sees the torquers too (Sidi §C.5.1). Zero by default.
    pub torquer_field_coupling: Matrix3<f64>,
}

/// Everything the plant is built from. Build it with [`PlantConfig::new`] and set the
/// fields a scenario gives, so that fields added later keep their defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantConfig {
    /// Attitude dynamics: inertia (as loaded, about the initial centre of mass, the
    /// slosh masses excluded), wheels, initial attitude and rate. Its `appendages` must
    /// be empty: the plant's are [`PlantConfig::appendages`].
    pub body: RigidBodyConfig,
    /// Orbit: central body, perturbations, epoch, initial state and mass (as loaded).
    pub orbit: CowellConfig,
    /// Mass properties in the older form (dry part given, one tank at the centre of
    /// mass); when given, they replace `body.inertia` and `orbit.initial_mass` at
    /// construction. Exclusive with `tanks`.
    pub mass_properties: Option<MassPropertiesConfig>,
    /// Environment torques.
    pub environment: EnvironmentConfig,
    /// Drive electronics and bearings of each wheel of `body.wheels`, in the same order;
    /// empty (the default) for [`WheelDriveConfig::default`] on every wheel. The motor
    /// torque limit is each wheel's `max_motor_torque`.
    pub wheel_drives: Vec<WheelDriveConfig>,
    /// Thrusters, in the order of `ActuatorInputs::thruster_on_times`.
    pub thrusters: Vec<ThrusterConfig>,
    /// Valve and thrust-profile model of each thruster, in the same order; empty (the
    /// default) for the ideal model on every thruster.
    pub thruster_models: Vec<ThrusterModelConfig>,
    /// Magnetic torquers, in the order of `ActuatorInputs::torquer_dipoles`.
    pub torquers: Vec<TorquerConfig>,
    /// Driver and core model of each torquer, in the same order; empty (the default) for
    /// the ideal rod (hard clip at `max_dipole`) on every torquer.
    pub torquer_models: Vec<TorquerModelConfig>,
    /// The apogee engine, if any.
    pub engine: Option<PlantEngineConfig>,
    /// The engine's motor: liquid and fed from the tanks by default.
    pub engine_motor: EngineMotorConfig,
    /// Flexible appendages coupled to the body (Sidi Ch. 10), in the order of their modal
    /// coordinates; empty by default. `body.inertia` includes them undeflected.
    pub appendages: Vec<Appendage>,
    /// Propellant tanks (empty by default): their load is part of `orbit.initial_mass`
    /// and `body.inertia`, the dry part is the rest; as propellant is used the mass,
    /// centre of mass and inertia follow ([`MassProperties::from_tanks`]). A tank's slosh
    /// mode is coupled to the body after the appendages.
    pub tanks: Vec<TankConfig>,
    /// Sensors.
    pub sensors: SensorSuiteConfig,
    /// Seed of every noise stream [-].
    pub seed: u64,
    /// Standard gravity for the rocket equation (Sidi uses 9.81) [m/s^2].
    pub standard_gravity: f64,
}

/// Commands held over one `step`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ActuatorInputs {
    /// Wheel motor torque per wheel, about its axis [N m].
    pub wheel_torques: Vec<f64>,
    /// Thruster on-time per thruster within this step \[s\] (clipped to [0, dt]).
    pub thruster_on_times: Vec<f64>,
    /// Commanded dipole per torquer, along its axis [A m^2].
    pub torquer_dipoles: Vec<f64>,
    /// Engine firing over this step.
    pub engine_on: bool,
}

/// One sample of every sensor (held readings for those not due).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensorOutputs {
    /// Truth time of the call \[s\].
    pub time: f64,
    /// Rate gyros, sensor axes [rad/s].
    pub rate_gyros: Vec<Reading<Vector3<f64>>>,
    /// Rate-integrating gyros: angle increments, sensor axes \[rad\].
    pub rate_integrating_gyros: Vec<Reading<Vector3<f64>>>,
    /// Coarse sun sensors [output units].
    pub coarse_sun_sensors: Vec<Reading<f64>>,
    /// Fine sun sensors: two angles \[rad\].
    pub fine_sun_sensors: Vec<Reading<SunAngles>>,
    /// Earth sensors: roll and pitch \[rad\].
    pub earth_sensors: Vec<Reading<HorizonAngles>>,
    /// Star trackers: attitude of the sensor frame relative to the inertial frame.
    pub star_trackers: Vec<Reading<UnitQuaternion<f64>>>,
    /// Magnetometers, sensor axes \[T\].
    pub magnetometers: Vec<Reading<Vector3<f64>>>,
    /// Wheel tachometers [rad/s].
    pub tachometers: Vec<Reading<f64>>,
}

/// The environment and actuator torques of the last step, body axes [N m], evaluated at
/// its end state (for telemetry).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TorqueBreakdown {
    /// Gravity gradient [N m].
    pub gravity_gradient: Vector3<f64>,
    /// Torquers `m x B` [N m].
    pub magnetic: Vector3<f64>,
    /// Solar radiation pressure [N m].
    pub solar_pressure: Vector3<f64>,
    /// Aerodynamic drag [N m].
    pub drag: Vector3<f64>,
    /// The constant body-fixed disturbance [N m].
    pub constant: Vector3<f64>,
    /// Thrusters and engine [N m].
    pub propulsion: Vector3<f64>,
}

/// What the thrusters, the engine and the torquers deliver over one step (the wheels'
/// torques depend on the wheel speeds and are evaluated by the integrator).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Actuation {
    force_body: Vector3<f64>,
    torque_body: Vector3<f64>,
    dipole_body: Vector3<f64>,
    propellant: f64,
}

impl Actuation {
    /// The same actuation with the thrust (force, torque and propellant) scaled by
    /// `fraction` (propellant running out).
    fn scaled(self, fraction: f64) -> Self {
        Self {
            force_body: self.force_body * fraction,
            torque_body: self.torque_body * fraction,
            propellant: self.propellant * fraction,
            ..self
        }
    }
}

/// Inertia about the centre of mass and the centre of mass, body axes, for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
struct MassState {
    inertia: Matrix3<f64>,
    centre: Vector3<f64>,
}

/// The sensors, built with their noise streams.
#[derive(Debug, Clone)]
struct Sensors {
    rate_gyros: Vec<RateGyro>,
    rate_integrating_gyros: Vec<RateIntegratingGyro>,
    coarse_sun_sensors: Vec<CoarseSunSensor>,
    fine_sun_sensors: Vec<FineSunSensor>,
    earth_sensors: Vec<EarthSensor>,
    star_trackers: Vec<StarTracker>,
    magnetometers: Vec<Magnetometer>,
    tachometers: Vec<WheelTachometer>,
    torquer_field_coupling: Matrix3<f64>,
}

/// Builds one sensor per configuration, each on its own stream `(seed, kind, index)`.
fn build<C: Clone, S>(
    configs: &[C],
    seed: u64,
    kind: StreamKind,
    offset: u32,
    make: impl Fn(C, NoiseStream) -> Result<S, PlantConfigError>,
) -> Result<Vec<S>, PlantConfigError> {
    configs
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let index = offset + i as u32;
            make(c.clone(), NoiseStream::new(seed, stream_id(kind, index))).map_err(|e| e.at(i))
        })
        .collect()
}

impl Sensors {
    fn try_new(config: &SensorSuiteConfig, seed: u64) -> Result<Self, PlantConfigError> {
        let n_rate = config.rate_gyros.len() as u32;
        let n_coarse = config.coarse_sun_sensors.len() as u32;
        config
            .torquer_field_coupling
            .iter()
            .try_for_each(|&v| crate::error::finite("torquer_field_coupling", v).map(|_| ()))?;
        Ok(Self {
            rate_gyros: build(&config.rate_gyros, seed, StreamKind::Gyro, 0, RateGyro::try_new)?,
            rate_integrating_gyros: build(
                &config.rate_integrating_gyros,
                seed,
                StreamKind::Gyro,
                n_rate,
                RateIntegratingGyro::try_new,
            )?,
            coarse_sun_sensors: build(
                &config.coarse_sun_sensors,
                seed,
                StreamKind::SunSensor,
                0,
                CoarseSunSensor::try_new,
            )?,
            fine_sun_sensors: build(
                &config.fine_sun_sensors,
                seed,
                StreamKind::SunSensor,
                n_coarse,
                FineSunSensor::try_new,
            )?,
            earth_sensors: build(&config.earth_sensors, seed, StreamKind::EarthSensor, 0, EarthSensor::try_new)?,
            star_trackers: build(&config.star_trackers, seed, StreamKind::StarTracker, 0, StarTracker::try_new)?,
            magnetometers: build(&config.magnetometers, seed, StreamKind::Magnetometer, 0, Magnetometer::try_new)?,
            tachometers: build(&config.tachometers, seed, StreamKind::Tachometer, 0, WheelTachometer::try_new)?,
            torquer_field_coupling: config.torquer_field_coupling,
        })
    }

    fn measure(&mut self, truth: &SensorTruth) -> SensorOutputs {
        SensorOutputs {
            time: truth.time,
            rate_gyros: self.rate_gyros.iter_mut().map(|s| s.measure(truth)).collect(),
            rate_integrating_gyros: self.rate_integrating_gyros.iter_mut().map(|s| s.measure(truth)).collect(),
            coarse_sun_sensors: self.coarse_sun_sensors.iter_mut().map(|s| s.measure(truth)).collect(),
            fine_sun_sensors: self.fine_sun_sensors.iter_mut().map(|s| s.measure(truth)).collect(),
            earth_sensors: self.earth_sensors.iter_mut().map(|s| s.measure(truth)).collect(),
            star_trackers: self.star_trackers.iter_mut().map(|s| s.measure(truth)).collect(),
            magnetometers: self.magnetometers.iter_mut().map(|s| s.measure(truth)).collect(),
            tachometers: self.tachometers.iter_mut().map(|s| s.measure(truth)).collect(),
        }
    }
}

/// The environment models, built from [`EnvironmentConfig`].
#[derive(Debug, Clone)]
struct Environment {
    gravity_gradient: bool,
    field: Field,
    surfaces: Vec<Surface>,
    solar_pressure: bool,
    atmosphere: Option<ExponentialAtmosphere>,
    shadow: ShadowModel,
    constant_torque: Vector3<f64>,
}

#[derive(Debug, Clone, Copy)]
enum Field {
    Off,
    Dipole(TiltedDipole),
    QuasiConstant { strength: f64, eta_m: f64, xi_m: f64 },
}

/// Where the spacecraft is at one integrator stage.
struct Geometry {
    position: Vector3<f64>,
    velocity: Vector3<f64>,
    epoch: f64,
    time: f64,
}

impl Environment {
    fn try_new(config: &EnvironmentConfig) -> Result<Self, PlantConfigError> {
        let field = match config.magnetic_field {
            MagneticFieldModel::Off => Field::Off,
            MagneticFieldModel::TiltedDipole(c) => Field::Dipole(TiltedDipole::try_new(c)?),
            MagneticFieldModel::QuasiConstant { strength, eta_m, xi_m } => {
                positive("magnetic_field.strength", strength)?;
                crate::error::finite("magnetic_field.eta_m", eta_m)?;
                crate::error::finite("magnetic_field.xi_m", xi_m)?;
                Field::QuasiConstant { strength, eta_m, xi_m }
            }
        };
        if let Some(a) = &config.atmosphere {
            a.validate()?;
        }
        crate::error::finite3("environment.constant_torque", &config.constant_torque)?;
        Ok(Self {
            gravity_gradient: config.gravity_gradient,
            field,
            surfaces: Surface::validate_all(&config.surfaces)?,
            solar_pressure: config.solar_pressure,
            atmosphere: config.atmosphere,
            shadow: config.shadow,
            constant_torque: config.constant_torque,
        })
    }

    /// Geomagnetic field at the geometry, inertial axes [T].
    fn field_inertial(&self, g: &Geometry) -> Vector3<f64> {
        match self.field {
            Field::Off => Vector3::zeros(),
            Field::Dipole(d) => d.field_inertial(&g.position, g.time),
            Field::QuasiConstant { strength, eta_m, xi_m } => {
                let state = OrbitState::new(g.position, g.velocity);
                let dcm = dcm_ref_from_inertial(&state);
                let alpha = argument_of_latitude(&state);
                dcm.transpose() * quasi_constant_field_orbit(strength, g.position.norm(), alpha, eta_m, xi_m)
            }
        }
    }

    /// Solar momentum flux at the spacecraft, shadow included [N/m^2], and the sun position.
    fn solar(&self, g: &Geometry, earth_radius: f64) -> (f64, Vector3<f64>) {
        let sun = sun_position(g.epoch);
        let lit = illumination(self.shadow, &g.position, &sun, earth_radius);
        let distance = (sun - g.position).norm();
        (inverse_square(SOLAR_PRESSURE_1AU, distance) * lit, sun)
    }

    /// Environment torques at one stage about the centre of mass `com` (body axes, from
    /// the body-frame origin where the surfaces are given \[m\]), body axes.
    fn torques(
        &self,
        g: &Geometry,
        dcm: &Matrix3<f64>,
        mass: &MassState,
        dipole_body: &Vector3<f64>,
        body: (f64, f64),
    ) -> TorqueBreakdown {
        let (mu, earth_radius) = body;
        let inertia = &mass.inertia;
        // Surface forces act at their centres; about a moved centre of mass their torque
        // loses c x F.
        let about_com = |ft: crate::environment::ForceTorque| {
            if mass.centre == Vector3::zeros() { ft.torque } else { ft.torque - mass.centre.cross(&ft.force) }
        };
        let mut t = TorqueBreakdown { constant: self.constant_torque, ..TorqueBreakdown::default() };
        if self.gravity_gradient {
            t.gravity_gradient = gravity_gradient_torque(mu, &(dcm * g.position), inertia);
        }
        if !matches!(self.field, Field::Off) && dipole_body.norm_squared() > 0.0 {
            t.magnetic = magnetic_torque(dipole_body, &(dcm * self.field_inertial(g)));
        }
        if self.solar_pressure && !self.surfaces.is_empty() {
            let (pressure, sun) = self.solar(g, earth_radius);
            if pressure > 0.0 {
                t.solar_pressure = about_com(solar_pressure(&self.surfaces, &(dcm * (sun - g.position)), pressure));
            }
        }
        if let Some(atmosphere) = &self.atmosphere {
            let relative = velocity_relative_to_atmosphere(&g.position, &g.velocity);
            let density = atmosphere.density(g.position.norm() - earth_radius);
            t.drag = about_com(drag(&self.surfaces, density, &(dcm * relative)));
        }
        t
    }
}

/// Argument of latitude `omega + theta` of the orbit state [rad] (from the ascending
/// node; from the inertial X axis for an equatorial orbit).
fn argument_of_latitude(state: &OrbitState) -> f64 {
    let normal = state.angular_momentum().normalize();
    let node = Vector3::z().cross(&normal).try_normalize(1e-12).unwrap_or_else(Vector3::x);
    let r = state.position;
    node.cross(&r).dot(&normal).atan2(node.dot(&r))
}

/// The actuators, built from their component models.
#[derive(Debug, Clone)]
struct Actuators {
    wheels: Vec<ReactionWheel>,
    /// Each wheel's torques at the start of the last step.
    wheel_torques: Vec<WheelTorque>,
    thrusters: Vec<Thruster>,
    /// What each thruster delivered over the last step.
    pulses: Vec<ThrusterPulse>,
    torquers: Vec<MagneticTorquer>,
    engine: Option<(Engine, ApogeeMotor)>,
    /// What the engine delivered over the last step.
    burn: BurnOutput,
}

/// The model configuration of item `i` of a list that is empty (the default for every
/// item) or as long as the items, else a [`Problem::WrongLength`] error for `name`.
fn model_for<C: Copy + Default>(name: &'static str, models: &[C], items: usize) -> Result<Vec<C>, PlantConfigError> {
    match models.len() {
        0 => Ok(vec![C::default(); items]),
        n if n == items => Ok(models.to_vec()),
        _ => Err(PlantConfigError::new(name, Problem::WrongLength)),
    }
}

impl Actuators {
    fn try_new(config: &PlantConfig) -> Result<Self, PlantConfigError> {
        positive("standard_gravity", config.standard_gravity)?;
        let g0 = config.standard_gravity;
        let wheels = &config.body.wheels;
        let drives = model_for("wheel_drives", &config.wheel_drives, wheels.len())?;
        let wheels = wheels
            .iter()
            .zip(drives)
            .enumerate()
            .map(|(i, (w, d))| {
                let noise = NoiseStream::new(config.seed, stream_id(StreamKind::Wheel, i as u32));
                ReactionWheel::try_new(d, w.max_motor_torque, noise).map_err(|e| e.at(i))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let models = model_for("thruster_models", &config.thruster_models, config.thrusters.len())?;
        let thrusters = config
            .thrusters
            .iter()
            .zip(models)
            .enumerate()
            .map(|(i, (t, m))| Thruster::try_new(*t, m, g0).map_err(|e| e.at(i)))
            .collect::<Result<Vec<_>, _>>()?;
        let models = model_for("torquer_models", &config.torquer_models, config.torquers.len())?;
        let torquers = config
            .torquers
            .iter()
            .zip(models)
            .enumerate()
            .map(|(i, (t, m))| MagneticTorquer::try_new(*t, m).map_err(|e| e.at(i)))
            .collect::<Result<Vec<_>, _>>()?;
        let engine = match &config.engine {
            Some(e) => {
                let engine = Engine::try_new(e.engine)?;
                let motor = ApogeeMotor::try_new(ApogeeMotorConfig {
                    // The thrust is the magnitude of the engine's (misaligned) force.
                    thrust: engine.force_body().norm(),
                    isp: positive("engine.isp", e.isp)?,
                    g0,
                    propellant: config.engine_motor.propellant,
                    kind: config.engine_motor.kind,
                })?;
                Some((engine, motor))
            }
            None => None,
        };
        Ok(Self {
            wheel_torques: vec![WheelTorque::default(); wheels.len()],
            wheels,
            pulses: vec![ThrusterPulse::default(); thrusters.len()],
            thrusters,
            torquers,
            engine,
            burn: BurnOutput::default(),
        })
    }

    /// Latches the wheel commands and fires the thrusters, torquers and engine for a step
    /// `dt` \[s\]; forces and torques are means over the step, torques about `centre` (the
    /// centre of mass, body axes \[m\]).
    fn apply(&mut self, inputs: &ActuatorInputs, dt: f64, centre: &Vector3<f64>) -> Actuation {
        for (i, w) in self.wheels.iter_mut().enumerate() {
            w.latch(inputs.wheel_torques.get(i).copied().unwrap_or(0.0));
        }
        let mut a = Actuation::default();
        for (i, (t, pulse)) in self.thrusters.iter_mut().zip(&mut self.pulses).enumerate() {
            *pulse = t.fire(inputs.thruster_on_times.get(i).copied().unwrap_or(0.0), dt);
            a.force_body += pulse.force;
            a.torque_body += pulse.torque_about(centre);
            a.propellant += pulse.propellant;
        }
        // Every rod, commanded or not, so a residual dipole is always there.
        for (i, t) in self.torquers.iter().enumerate() {
            a.dipole_body += t.dipole(inputs.torquer_dipoles.get(i).copied().unwrap_or(0.0));
        }
        self.burn = BurnOutput::default();
        if let Some((engine, motor)) = self.engine.as_mut() {
            self.burn = motor.step(inputs.engine_on, dt);
            if self.burn.burn_time > 0.0 {
                let (force, torque) = if self.burn.burn_time == dt {
                    (engine.force_body(), engine.torque_body())
                } else {
                    let f = self.burn.burn_time / dt;
                    (engine.force_body() * f, engine.torque_body() * f)
                };
                a.force_body += force;
                a.torque_body += if *centre == Vector3::zeros() { torque } else { torque - centre.cross(&force) };
                a.propellant += self.burn.propellant;
            }
        }
        a
    }
}

/// A tank's slosh mode coupled to the body.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Slosh {
    /// Index of the tank.
    tank: usize,
    /// Index of the mode among the body's appendages.
    appendage: usize,
    config: TankSloshConfig,
    thrust_axis: Vector3<f64>,
}

/// The simulation plant.
#[derive(Debug, Clone)]
pub struct Plant {
    body: RigidBody,
    orbit: Cowell,
    mass: Option<MassProperties>,
    slosh: Vec<Slosh>,
    /// Number of `PlantConfig::appendages` (the slosh modes follow them).
    appendages: usize,
    /// Number of `PlantConfig::tanks`.
    tanks: usize,
    environment: Environment,
    actuators: Actuators,
    sensors: Sensors,
    torques: TorqueBreakdown,
    dipole_body: Vector3<f64>,
    rejected_steps: u64,
}

impl Plant {
    /// Builds and checks every component.
    ///
    /// # Errors
    /// The first failing component check, naming the parameter (and the list index): for
    /// example a wheel drive list of another length than `body.wheels`
    /// (`wheel_drives`, [`Problem::WrongLength`]), both `mass_properties` and `tanks`, or
    /// appendages in `body.appendages` (`body.appendages`, [`Problem::Inconsistent`]).
    pub fn try_new(config: PlantConfig) -> Result<Self, PlantConfigError> {
        if !config.body.appendages.is_empty() {
            return Err(PlantConfigError::new("body.appendages", Problem::Inconsistent));
        }
        let mut body_config = config.body.clone();
        let mut orbit_config = config.orbit;
        let mass = match (&config.mass_properties, config.tanks.is_empty()) {
            (Some(_), false) => return Err(PlantConfigError::new("tanks", Problem::Inconsistent)),
            (Some(m), true) => {
                let m = MassProperties::try_new(*m)?;
                body_config.inertia = m.inertia();
                orbit_config.initial_mass = m.mass();
                Some(m)
            }
            (None, false) => {
                Some(MassProperties::from_tanks(orbit_config.initial_mass, &body_config.inertia, &config.tanks)?)
            }
            (None, true) => None,
        };
        for (i, a) in config.appendages.iter().enumerate() {
            body_config.appendages.push(a.modal().map_err(|e| e.at(i))?);
        }
        let mut slosh = Vec::new();
        for (tank, t) in config.tanks.iter().enumerate() {
            if let Some(s) = t.slosh {
                let thrust_axis = crate::error::unit3("tanks.slosh.thrust_axis_body", &s.thrust_axis_body)?;
                let mut mode = s.at(orbit_config.initial_mass - s.mass, 0.0).appendage().map_err(|e| e.at(tank))?;
                mode.initial_displacement[0] = s.initial_displacement;
                slosh.push(Slosh { tank, appendage: body_config.appendages.len(), config: s, thrust_axis });
                body_config.appendages.push(mode);
            }
        }
        let mut body = RigidBody::try_new(body_config)?;
        let orbit = Cowell::try_new(orbit_config)?;
        let environment = Environment::try_new(&config.environment)?;
        let actuators = Actuators::try_new(&config)?;
        for (i, w) in actuators.wheels.iter().enumerate() {
            if w.failure() == WheelFailure::Stuck {
                body.set_wheel_locked(i, true);
            }
        }
        Ok(Self {
            body,
            orbit,
            mass,
            slosh,
            appendages: config.appendages.len(),
            tanks: config.tanks.len(),
            environment,
            actuators,
            sensors: Sensors::try_new(&config.sensors, config.seed)?,
            torques: TorqueBreakdown::default(),
            dipole_body: Vector3::zeros(),
            rejected_steps: 0,
        })
    }

    /// Advances the whole plant by `dt` \[s\] with `inputs` held over the step. A
    /// non-finite or non-positive `dt` is counted in [`Plant::rejected_steps`] and ignored.
    pub fn step(&mut self, dt: f64, inputs: &ActuatorInputs) {
        if !(dt.is_finite() && dt > 0.0) {
            self.rejected_steps += 1;
            return;
        }
        let centre = self.centre_of_mass();
        let mut act = self.actuators.apply(inputs, dt, &centre);
        if let Some(m) = &self.mass
            && act.propellant > m.propellant()
        {
            // The tanks run dry within the step: the thrust lasts while there is propellant.
            act = act.scaled(m.propellant() / act.propellant);
        }
        let start = self.orbit.state();
        let (t0, epoch0) = (self.orbit.time(), self.orbit.epoch_now());
        let dcm0 = self.body.dcm_body_from_inertial();
        let flow = act.propellant / dt;
        self.orbit.step(dt, &ThrustInput { force: dcm0.transpose() * act.force_body, mass_flow: flow });
        let end = self.orbit.state();
        self.couple_slosh(&act.force_body);
        let mass = MassState { inertia: self.body.inertia(), centre };
        let constants = (self.orbit.config().body.mu, self.orbit.config().body.radius);
        let env = &self.environment;
        let propulsion = act.torque_body;
        let dipole = act.dipole_body;
        let speeds = self.body.wheel_speeds();
        for ((record, wheel), speed) in self.actuators.wheel_torques.iter_mut().zip(&self.actuators.wheels).zip(speeds)
        {
            *record = wheel.torque_at(*speed);
        }
        let wheels = &self.actuators.wheels;
        self.body.step_driven(
            dt,
            |t, q, _| {
                let s = (t - t0) / dt;
                let g = Geometry {
                    position: hermite_position(&start.position, &start.velocity, &end.position, &end.velocity, dt, s),
                    velocity: start.velocity + (end.velocity - start.velocity) * s,
                    epoch: epoch0 + (t - t0),
                    time: t,
                };
                let tb = env.torques(&g, &dcm_body_from_inertial(q), &mass, &dipole, constants);
                tb.gravity_gradient + tb.magnetic + tb.solar_pressure + tb.drag + tb.constant + propulsion
            },
            |speeds, torques| {
                for ((u, wheel), speed) in torques.iter_mut().zip(wheels).zip(speeds) {
                    *u = wheel.torque_at(*speed).axial;
                }
            },
        );
        if let Some(m) = self.mass.as_mut() {
            m.consume(act.propellant);
            // The tank model keeps the inertia physical, so this cannot fail; a failure
            // would leave the previous inertia in place.
            let _ = self.body.set_inertia(&m.inertia());
        }
        self.dipole_body = dipole;
        let g = self.geometry();
        let mass = MassState { inertia: self.body.inertia(), centre: self.centre_of_mass() };
        let mut tb = self.environment.torques(&g, &self.body.dcm_body_from_inertial(), &mass, &dipole, constants);
        tb.propulsion = propulsion;
        self.torques = tb;
    }

    /// Sets the tanks' slosh modes for the step's body force `force_body` \[N\]: the thrust
    /// along each tank's thrust axis and the rest of the mass (Sidi Eqs. 10.4.8/9).
    fn couple_slosh(&mut self, force_body: &Vector3<f64>) {
        let mass = self.orbit.mass();
        for s in &self.slosh {
            let thrust = force_body.dot(&s.thrust_axis);
            // Checked at construction; the rest of the mass stays positive while the tank
            // holds at least its slosh mass, and a failure keeps the previous loading.
            if let Ok(mode) = s.config.at(mass - s.config.mass, thrust).appendage() {
                let _ = self.body.update_appendage(s.appendage, &mode);
            }
        }
    }

    /// Sets the fault state of wheel `index` (at run time: the next step flies it); false
    /// when there is no such wheel. [`WheelFailure::Stuck`] locks the rotor at once
    /// (momentum into the body, [`RigidBody::set_wheel_locked`]); any other state frees it.
    pub fn set_wheel_failure(&mut self, index: usize, failure: WheelFailure) -> bool {
        let Some(wheel) = self.actuators.wheels.get_mut(index) else { return false };
        wheel.set_failure(failure);
        self.body.set_wheel_locked(index, failure == WheelFailure::Stuck)
    }

    /// The fault state of wheel `index`.
    pub fn wheel_failure(&self, index: usize) -> Option<WheelFailure> {
        self.actuators.wheels.get(index).map(ReactionWheel::failure)
    }

    /// The wheel drives, in wheel order.
    pub fn wheel_drives(&self) -> &[ReactionWheel] {
        &self.actuators.wheels
    }

    /// Each wheel's motor, friction and net axial torques at the start of the last step
    /// [N m].
    pub fn wheel_torques(&self) -> &[WheelTorque] {
        &self.actuators.wheel_torques
    }

    /// Sets the fault state of thruster `index`; false when there is no such thruster.
    pub fn set_thruster_failure(&mut self, index: usize, failure: ThrusterFailure) -> bool {
        self.actuators.thrusters.get_mut(index).map(|t| t.set_failure(failure)).is_some()
    }

    /// Enables or disables the valve driver of thruster `index`; false when there is no
    /// such thruster.
    pub fn set_thruster_enabled(&mut self, index: usize, enabled: bool) -> bool {
        self.actuators.thrusters.get_mut(index).map(|t| t.set_enabled(enabled)).is_some()
    }

    /// The thrusters, in thruster order.
    pub fn thrusters(&self) -> &[Thruster] {
        &self.actuators.thrusters
    }

    /// What each thruster delivered over the last step (before a propellant shortfall).
    pub fn thruster_pulses(&self) -> &[ThrusterPulse] {
        &self.actuators.pulses
    }

    /// What the engine delivered over the last step (before a propellant shortfall).
    pub fn engine_burn(&self) -> BurnOutput {
        self.actuators.burn
    }

    /// Samples the sensors at the current truth (each only when its update period has
    /// elapsed; the others hold their last reading).
    pub fn sense(&mut self) -> SensorOutputs {
        let truth = self.sensor_truth();
        self.sensors.measure(&truth)
    }

    /// The truth the sensors measure from.
    pub fn sensor_truth(&self) -> SensorTruth {
        let g = self.geometry();
        let radius = self.orbit.config().body.radius;
        let sun = sun_position(g.epoch);
        SensorTruth {
            time: g.time,
            attitude: self.body.attitude(),
            body_rate: self.body.body_rate(),
            position: g.position,
            sun_position: sun,
            moon_position: moon_position(g.epoch),
            illumination: illumination(self.environment.shadow, &g.position, &sun, radius),
            magnetic_field: self.environment.field_inertial(&g),
            spacecraft_field: self.sensors.torquer_field_coupling * self.dipole_body,
            wheel_speeds: self.body.wheel_speeds().to_vec(),
            earth_radius: radius,
        }
    }

    fn geometry(&self) -> Geometry {
        let s = self.orbit.state();
        Geometry { position: s.position, velocity: s.velocity, epoch: self.orbit.epoch_now(), time: self.orbit.time() }
    }

    /// Simulation time \[s\].
    pub fn time(&self) -> f64 {
        self.body.time()
    }

    /// Attitude of the body relative to the inertial frame (convention in
    /// [`crate::dynamics::attitude`]).
    pub fn attitude(&self) -> UnitQuaternion<f64> {
        self.body.attitude()
    }

    /// Body rate relative to the inertial frame, body axes [rad/s].
    pub fn body_rate(&self) -> Vector3<f64> {
        self.body.body_rate()
    }

    /// Wheel speeds relative to the body [rad/s].
    pub fn wheel_speeds(&self) -> &[f64] {
        self.body.wheel_speeds()
    }

    /// The torquers' dipole over the last step, every rod (a residual one too), body
    /// axes [A m^2].
    pub fn dipole(&self) -> Vector3<f64> {
        self.dipole_body
    }

    /// Orbit state, geocentric inertial.
    pub fn orbit(&self) -> OrbitState {
        self.orbit.state()
    }

    /// Total angular momentum (body, wheels, appendages), inertial axes [N m s].
    pub fn angular_momentum_inertial(&self) -> Vector3<f64> {
        self.body.angular_momentum_inertial()
    }

    /// Rotational kinetic energy of body, wheels and appendages \[J\].
    pub fn kinetic_energy(&self) -> f64 {
        self.body.kinetic_energy()
    }

    /// Spacecraft mass \[kg\].
    pub fn mass(&self) -> f64 {
        self.orbit.mass()
    }

    /// Inertia about the centre of mass, body axes, locked rotors included [kg m^2].
    pub fn inertia(&self) -> Matrix3<f64> {
        self.body.inertia()
    }

    /// Centre of mass relative to the body-frame origin (the initial centre of mass),
    /// body axes \[m\]; it moves only when tanks are modelled.
    pub fn centre_of_mass(&self) -> Vector3<f64> {
        self.mass.as_ref().map_or_else(Vector3::zeros, MassProperties::centre_of_mass)
    }

    /// Propellant left, when mass properties are modelled \[kg\].
    pub fn propellant(&self) -> Option<f64> {
        self.mass.as_ref().map(MassProperties::propellant)
    }

    /// Propellant left in tank `index` of `PlantConfig::tanks` \[kg\].
    pub fn tank_propellant(&self, index: usize) -> Option<f64> {
        if self.tanks == 0 {
            return None;
        }
        self.mass.as_ref().and_then(|m| m.tank_propellant(index))
    }

    /// The mass properties model, when modelled.
    pub fn mass_properties(&self) -> Option<&MassProperties> {
        self.mass.as_ref()
    }

    /// Modal displacements of every appendage and slosh mode, stacked: the appendages in
    /// configuration order, then the tanks' slosh modes \[m\].
    pub fn modal_displacements(&self) -> &[f64] {
        self.body.modal_displacements()
    }

    /// Modal velocities, stacked as [`Plant::modal_displacements`] [m/s].
    pub fn modal_velocities(&self) -> &[f64] {
        self.body.modal_velocities()
    }

    /// Modal displacements of appendage `index` of `PlantConfig::appendages` \[m\] (for a
    /// panel pair, the deflection `u` of Sidi Eq. 10.2.15).
    pub fn appendage_displacements(&self, index: usize) -> Option<&[f64]> {
        if index >= self.appendages {
            return None;
        }
        self.body.appendage_displacements(index)
    }

    /// Modal velocities of appendage `index` of `PlantConfig::appendages` [m/s].
    pub fn appendage_velocities(&self, index: usize) -> Option<&[f64]> {
        if index >= self.appendages {
            return None;
        }
        self.body.appendage_velocities(index)
    }

    /// Displacement `x` \[m\] and velocity [m/s] of the slosh mass of tank `index` of
    /// `PlantConfig::tanks` (Sidi Eq. 10.4.9), when it has a slosh mode.
    pub fn slosh_state(&self, index: usize) -> Option<(f64, f64)> {
        let s = self.slosh.iter().find(|s| s.tank == index)?;
        let x = self.body.appendage_displacements(s.appendage)?.first()?;
        let v = self.body.appendage_velocities(s.appendage)?.first()?;
        Some((*x, *v))
    }

    /// The environment and propulsion torques of the last step, body axes.
    pub fn torques(&self) -> TorqueBreakdown {
        self.torques
    }

    /// Steps ignored because `dt` was not finite and positive.
    pub fn rejected_steps(&self) -> u64 {
        self.rejected_steps
    }

    /// The attitude dynamics (read-only): modal states, wheel momenta, input flags.
    pub fn body(&self) -> &RigidBody {
        &self.body
    }

    /// The orbit propagator (read-only).
    pub fn orbit_propagator(&self) -> &Cowell {
        &self.orbit
    }
}

impl PlantConfig {
    /// A minimal configuration: the given body on the given orbit, no environment
    /// torques, no actuators but the body's wheels (default drives), no appendages, no
    /// tanks, no sensors, seed 0, g0 = 9.81 m/s^2.
    pub fn new(body: RigidBodyConfig, orbit: CowellConfig) -> Self {
        Self {
            body,
            orbit,
            mass_properties: None,
            environment: EnvironmentConfig::default(),
            wheel_drives: Vec::new(),
            thrusters: Vec::new(),
            thruster_models: Vec::new(),
            torquers: Vec::new(),
            torquer_models: Vec::new(),
            engine: None,
            engine_motor: EngineMotorConfig::default(),
            appendages: Vec::new(),
            tanks: Vec::new(),
            sensors: SensorSuiteConfig::default(),
            seed: 0,
            standard_gravity: 9.81,
        }
    }
}

impl ActuatorInputs {
    /// Zero commands for `wheels` wheels, `thrusters` thrusters and `torquers` torquers.
    pub fn zeros(wheels: usize, thrusters: usize, torquers: usize) -> Self {
        Self {
            wheel_torques: vec![0.0; wheels],
            thruster_on_times: vec![0.0; thrusters],
            torquer_dipoles: vec![0.0; torquers],
            engine_on: false,
        }
    }
}
