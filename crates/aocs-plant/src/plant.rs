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
//! One step (zero-order hold of every input over `[t, t + dt]`):
//! 1. the actuators turn the commands into wheel motor torques, a body force and torque
//!    (thrusters, engine), a body magnetic dipole (torquers) and a propellant flow;
//! 2. the orbit (Cowell, from `orbit`) advances with the thrust force, rotated to inertial
//!    axes with the attitude at the start of the step;
//! 3. the attitude advances with RK4 (or Dormand-Prince), the environment torques being
//!    evaluated at every stage from the stage's attitude and the Hermite-interpolated orbit
//!    position: gravity gradient, magnetic `m x B`, solar radiation pressure and drag on
//!    the surfaces; thruster and engine torques are held;
//! 4. the propellant used lowers the mass and inertia ([`MassProperties`]).
//!
//! Noise: every sensor owns a [`NoiseStream`] derived from `PlantConfig::seed` and its
//! own stream id ([`stream_id`]), so `sense` needs no generator argument and the same seed
//! reproduces every sample bit for bit whatever the order or rate of the calls.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::dynamics::{MassProperties, MassPropertiesConfig, RigidBody, RigidBodyConfig, dcm_body_from_inertial};
use crate::eclipse::{ShadowModel, illumination};
use crate::environment::{
    Engine, EngineConfig, Surface, TiltedDipole, TiltedDipoleConfig, drag, gravity_gradient_torque, magnetic_torque,
    quasi_constant_field_orbit, solar_pressure,
};
use crate::ephemeris::{AU, moon_position, solar_flux, sun_position};
use crate::error::{PlantConfigError, finite3, positive};
use crate::integrator::hermite_position;
use crate::orbit::{Cowell, CowellConfig, OrbitState, ThrustInput, dcm_ref_from_inertial};
use crate::rng::{NoiseStream, StreamKind, stream_id};
use crate::sensors::{
    CoarseSunSensor, CoarseSunSensorConfig, EarthSensor, EarthSensorConfig, FineSunSensor, FineSunSensorConfig,
    HorizonAngles, Magnetometer, MagnetometerConfig, RateGyro, RateGyroConfig, RateIntegratingGyro,
    RateIntegratingGyroConfig, Reading, SensorTruth, StarTracker, StarTrackerConfig, SunAngles, WheelTachometer,
    WheelTachometerConfig,
};

/// Speed of light, for the solar momentum flux `P = F_e / c` (notes T14) [m/s].
const SPEED_OF_LIGHT: f64 = 299_792_458.0;
/// Earth rotation rate, for the co-rotating atmosphere [rad/s].
const EARTH_ROTATION_RATE: f64 = 7.292_115_9e-5;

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
        /// Phase from the equatorial to the geomagnetic ascending node, `eta_m` [rad].
        eta_m: f64,
        /// Inclination of the orbit to the geomagnetic equator, `xi_m` [rad].
        xi_m: f64,
    },
}

/// Exponential atmosphere `rho = rho_0 exp(-(h - h_0) / H)` co-rotating with the Earth (a
/// project assumption; Sidi Example 2.7.1 uses a constant density, i.e. a huge `H`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExponentialAtmosphere {
    /// Density at the reference altitude [kg/m^3].
    pub reference_density: f64,
    /// Reference altitude above the equatorial radius [m].
    pub reference_altitude: f64,
    /// Scale height [m].
    pub scale_height: f64,
}

impl ExponentialAtmosphere {
    /// Density at `altitude` [m] [kg/m^3].
    pub fn density(&self, altitude: f64) -> f64 {
        self.reference_density * (-(altitude - self.reference_altitude) / self.scale_height).exp()
    }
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
    /// Solar radiation pressure torque on the surfaces (App. C.3), pressure `F_e(t)/c`
    /// scaled by `(1 AU / d)^2` and by the illuminated fraction.
    pub solar_pressure: bool,
    /// Aerodynamic torque on the surfaces, when an atmosphere is given (Example 2.7.1).
    pub atmosphere: Option<ExponentialAtmosphere>,
    /// Earth shadow for the sun sensors and solar pressure.
    pub shadow: ShadowModel,
}

/// One body-fixed thruster (ideal: the commanded on-time is the firing time, clipped to
/// the step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrusterConfig {
    /// Position relative to the centre of mass, body axes [m].
    pub position_body: Vector3<f64>,
    /// Direction of the force on the spacecraft, body axes (normalised) [-].
    pub direction_body: Vector3<f64>,
    /// Thrust [N].
    pub force: f64,
    /// Specific impulse [s] (propellant `dm = F dt / (g0 Isp)`).
    pub isp: f64,
}

/// One magnetic torquer rod (ideal: the commanded dipole, clipped to the saturation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorquerConfig {
    /// Rod axis, body axes (normalised) [-].
    pub axis_body: Vector3<f64>,
    /// Largest dipole magnitude [A m^2].
    pub max_dipole: f64,
}

/// The apogee engine: geometry and misalignment ([`EngineConfig`]) and specific impulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantEngineConfig {
    /// Geometry, thrust and misalignment.
    pub engine: EngineConfig,
    /// Specific impulse [s].
    pub isp: f64,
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
    /// magnetometer sees the torquers too (Sidi L9576). Zero by default.
    pub torquer_field_coupling: Matrix3<f64>,
}

/// Everything the plant is built from.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantConfig {
    /// Attitude dynamics: inertia, wheels, flexible and slosh modes, initial attitude.
    pub body: RigidBodyConfig,
    /// Orbit: central body, perturbations, epoch, initial state and mass.
    pub orbit: CowellConfig,
    /// Mass properties that change with propellant use; when given, they replace
    /// `body.inertia` and `orbit.initial_mass` at construction.
    pub mass_properties: Option<MassPropertiesConfig>,
    /// Environment torques.
    pub environment: EnvironmentConfig,
    /// Thrusters, in the order of `ActuatorInputs::thruster_on_times`.
    pub thrusters: Vec<ThrusterConfig>,
    /// Magnetic torquers, in the order of `ActuatorInputs::torquer_dipoles`.
    pub torquers: Vec<TorquerConfig>,
    /// The apogee engine, if any.
    pub engine: Option<PlantEngineConfig>,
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
    /// Thruster on-time per thruster within this step [s] (clipped to [0, dt]).
    pub thruster_on_times: Vec<f64>,
    /// Commanded dipole per torquer, along its axis [A m^2].
    pub torquer_dipoles: Vec<f64>,
    /// Engine firing over this step.
    pub engine_on: bool,
}

/// One sample of every sensor (held readings for those not due).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensorOutputs {
    /// Truth time of the call [s].
    pub time: f64,
    /// Rate gyros, sensor axes [rad/s].
    pub rate_gyros: Vec<Reading<Vector3<f64>>>,
    /// Rate-integrating gyros: angle increments, sensor axes [rad].
    pub rate_integrating_gyros: Vec<Reading<Vector3<f64>>>,
    /// Coarse sun sensors [output units].
    pub coarse_sun_sensors: Vec<Reading<f64>>,
    /// Fine sun sensors: two angles [rad].
    pub fine_sun_sensors: Vec<Reading<SunAngles>>,
    /// Earth sensors: roll and pitch [rad].
    pub earth_sensors: Vec<Reading<HorizonAngles>>,
    /// Star trackers: attitude of the sensor frame relative to the inertial frame.
    pub star_trackers: Vec<Reading<UnitQuaternion<f64>>>,
    /// Magnetometers, sensor axes [T].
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
    /// Thrusters and engine [N m].
    pub propulsion: Vector3<f64>,
}

/// What the actuators deliver over one step.
#[derive(Debug, Clone, PartialEq, Default)]
struct Actuation {
    wheel_torques: Vec<f64>,
    force_body: Vector3<f64>,
    torque_body: Vector3<f64>,
    dipole_body: Vector3<f64>,
    propellant: f64,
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
            crate::error::non_negative("atmosphere.reference_density", a.reference_density)?;
            crate::error::finite("atmosphere.reference_altitude", a.reference_altitude)?;
            positive("atmosphere.scale_height", a.scale_height)?;
        }
        Ok(Self {
            gravity_gradient: config.gravity_gradient,
            field,
            surfaces: Surface::validate_all(&config.surfaces)?,
            solar_pressure: config.solar_pressure,
            atmosphere: config.atmosphere,
            shadow: config.shadow,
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
        (solar_flux(g.epoch) / SPEED_OF_LIGHT * (AU / distance).powi(2) * lit, sun)
    }

    /// Environment torques at one stage, body axes.
    fn torques(
        &self,
        g: &Geometry,
        dcm: &Matrix3<f64>,
        inertia: &Matrix3<f64>,
        dipole_body: &Vector3<f64>,
        body: (f64, f64),
    ) -> TorqueBreakdown {
        let (mu, earth_radius) = body;
        let mut t = TorqueBreakdown::default();
        if self.gravity_gradient {
            t.gravity_gradient = gravity_gradient_torque(mu, &(dcm * g.position), inertia);
        }
        if !matches!(self.field, Field::Off) && dipole_body.norm_squared() > 0.0 {
            t.magnetic = magnetic_torque(dipole_body, &(dcm * self.field_inertial(g)));
        }
        if self.solar_pressure && !self.surfaces.is_empty() {
            let (pressure, sun) = self.solar(g, earth_radius);
            if pressure > 0.0 {
                t.solar_pressure = solar_pressure(&self.surfaces, &(dcm * (sun - g.position)), pressure).torque;
            }
        }
        if let Some(atmosphere) = &self.atmosphere {
            let relative = g.velocity - Vector3::z().cross(&g.position) * EARTH_ROTATION_RATE;
            let density = atmosphere.density(g.position.norm() - earth_radius);
            t.drag = drag(&self.surfaces, density, &(dcm * relative)).torque;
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

/// The actuators.
#[derive(Debug, Clone)]
struct Actuators {
    thrusters: Vec<ThrusterConfig>,
    torquers: Vec<TorquerConfig>,
    engine: Option<(Engine, f64)>,
    standard_gravity: f64,
}

impl Actuators {
    fn try_new(config: &PlantConfig) -> Result<Self, PlantConfigError> {
        positive("standard_gravity", config.standard_gravity)?;
        let mut thrusters = Vec::with_capacity(config.thrusters.len());
        for (i, t) in config.thrusters.iter().enumerate() {
            let checked = (|| {
                finite3("position_body", &t.position_body)?;
                let direction_body = crate::error::unit3("direction_body", &t.direction_body)?;
                crate::error::non_negative("force", t.force)?;
                positive("isp", t.isp)?;
                Ok(ThrusterConfig { direction_body, ..*t })
            })();
            thrusters.push(checked.map_err(|e: PlantConfigError| e.at(i))?);
        }
        let mut torquers = Vec::with_capacity(config.torquers.len());
        for (i, t) in config.torquers.iter().enumerate() {
            let axis_body = crate::error::unit3("axis_body", &t.axis_body).map_err(|e| e.at(i))?;
            crate::error::non_negative("max_dipole", t.max_dipole).map_err(|e| e.at(i))?;
            torquers.push(TorquerConfig { axis_body, ..*t });
        }
        let engine = match &config.engine {
            Some(e) => Some((Engine::try_new(e.engine)?, positive("engine.isp", e.isp)?)),
            None => None,
        };
        Ok(Self { thrusters, torquers, engine, standard_gravity: config.standard_gravity })
    }

    /// What the commands deliver over a step `dt` [s] (averaged force and torque).
    fn apply(&self, inputs: &ActuatorInputs, dt: f64) -> Actuation {
        let mut a = Actuation { wheel_torques: inputs.wheel_torques.clone(), ..Default::default() };
        for (t, on) in self.thrusters.iter().zip(&inputs.thruster_on_times) {
            let on = if on.is_finite() { on.clamp(0.0, dt) } else { 0.0 };
            let force = t.direction_body * (t.force * on / dt);
            a.force_body += force;
            a.torque_body += t.position_body.cross(&force);
            a.propellant += t.force * on / (self.standard_gravity * t.isp);
        }
        for (t, m) in self.torquers.iter().zip(&inputs.torquer_dipoles) {
            let m = if m.is_finite() { m.clamp(-t.max_dipole, t.max_dipole) } else { 0.0 };
            a.dipole_body += t.axis_body * m;
        }
        if let (Some((engine, isp)), true) = (&self.engine, inputs.engine_on) {
            a.force_body += engine.force_body();
            a.torque_body += engine.torque_body();
            a.propellant += engine.force_body().norm() * dt / (self.standard_gravity * isp);
        }
        a
    }
}

/// The simulation plant.
#[derive(Debug, Clone)]
pub struct Plant {
    body: RigidBody,
    orbit: Cowell,
    mass: Option<MassProperties>,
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
    /// The first failing component check, naming the parameter (and the list index).
    pub fn try_new(config: PlantConfig) -> Result<Self, PlantConfigError> {
        let mass = config.mass_properties.map(MassProperties::try_new).transpose()?;
        let mut body_config = config.body.clone();
        let mut orbit_config = config.orbit;
        if let Some(m) = &mass {
            body_config.inertia = m.inertia();
            orbit_config.initial_mass = m.mass();
        }
        Ok(Self {
            body: RigidBody::try_new(body_config)?,
            orbit: Cowell::try_new(orbit_config)?,
            mass,
            environment: Environment::try_new(&config.environment)?,
            actuators: Actuators::try_new(&config)?,
            sensors: Sensors::try_new(&config.sensors, config.seed)?,
            torques: TorqueBreakdown::default(),
            dipole_body: Vector3::zeros(),
            rejected_steps: 0,
        })
    }

    /// Advances the whole plant by `dt` [s] with `inputs` held over the step. A
    /// non-finite or non-positive `dt` is counted in [`Plant::rejected_steps`] and ignored.
    pub fn step(&mut self, dt: f64, inputs: &ActuatorInputs) {
        if !(dt.is_finite() && dt > 0.0) {
            self.rejected_steps += 1;
            return;
        }
        let act = self.actuators.apply(inputs, dt);
        let start = self.orbit.state();
        let (t0, epoch0) = (self.orbit.time(), self.orbit.epoch_now());
        let dcm0 = self.body.dcm_body_from_inertial();
        let flow = act.propellant / dt;
        self.orbit.step(dt, &ThrustInput { force: dcm0.transpose() * act.force_body, mass_flow: flow });
        let end = self.orbit.state();
        let inertia = self.body.inertia();
        let constants = (self.orbit.config().body.mu, self.orbit.config().body.radius);
        let env = &self.environment;
        let propulsion = act.torque_body;
        let dipole = act.dipole_body;
        self.body.step_with(dt, &act.wheel_torques, |t, q, _| {
            let s = (t - t0) / dt;
            let g = Geometry {
                position: hermite_position(&start.position, &start.velocity, &end.position, &end.velocity, dt, s),
                velocity: start.velocity + (end.velocity - start.velocity) * s,
                epoch: epoch0 + (t - t0),
                time: t,
            };
            let tb = env.torques(&g, &dcm_body_from_inertial(q), &inertia, &dipole, constants);
            tb.gravity_gradient + tb.magnetic + tb.solar_pressure + tb.drag + propulsion
        });
        if let Some(m) = self.mass.as_mut() {
            m.consume(act.propellant);
            // The tank model keeps the inertia physical, so this cannot fail; a failure
            // would leave the previous inertia in place.
            let _ = self.body.set_inertia(&m.inertia());
        }
        self.dipole_body = dipole;
        let g = self.geometry();
        let mut tb = env_torques_at(&self.environment, &g, &self.body, &dipole, constants);
        tb.propulsion = propulsion;
        self.torques = tb;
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

    /// Simulation time [s].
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

    /// Orbit state, geocentric inertial.
    pub fn orbit(&self) -> OrbitState {
        self.orbit.state()
    }

    /// Total angular momentum (body, wheels, appendages), inertial axes [N m s].
    pub fn angular_momentum_inertial(&self) -> Vector3<f64> {
        self.body.angular_momentum_inertial()
    }

    /// Rotational kinetic energy of body, wheels and appendages [J].
    pub fn kinetic_energy(&self) -> f64 {
        self.body.kinetic_energy()
    }

    /// Spacecraft mass [kg].
    pub fn mass(&self) -> f64 {
        self.orbit.mass()
    }

    /// Propellant left, when mass properties are modelled [kg].
    pub fn propellant(&self) -> Option<f64> {
        self.mass.map(|m| m.propellant())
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

/// The environment torques at the body's current state (for telemetry).
fn env_torques_at(
    env: &Environment,
    g: &Geometry,
    body: &RigidBody,
    dipole: &Vector3<f64>,
    constants: (f64, f64),
) -> TorqueBreakdown {
    env.torques(g, &body.dcm_body_from_inertial(), &body.inertia(), dipole, constants)
}

impl PlantConfig {
    /// A minimal configuration: the given body on the given orbit, no environment
    /// torques, no actuators but the body's wheels, no sensors, seed 0, g0 = 9.81 m/s^2.
    pub fn new(body: RigidBodyConfig, orbit: CowellConfig) -> Self {
        Self {
            body,
            orbit,
            mass_properties: None,
            environment: EnvironmentConfig::default(),
            thrusters: Vec::new(),
            torquers: Vec::new(),
            engine: None,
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
