//! The three-axis closed-loop harness shared by `fsw_three_axis.rs` and
//! `fsw_fault_injection.rs`: the example configuration of `Fsw` against the plant's
//! rigid body with four wheels in a 700 km sun-synchronous orbit. Sensors are the truth
//! with white noise (gyro 1e-5 rad/√s with a 5°/h bias, star tracker 5 arcsec, sun and
//! magnetometer directions): the full sensor models are the runner's. The orbit is
//! two-body; the field is the plant's tilted dipole. Faults are injected on the bus.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use aocs::fsw::attitude::Quaternion;
use aocs::fsw::fsw::{Fsw, FswConfig, Navigation, Reading, SensorFrame, StepOutput, Telecommand};
use aocs::plant::dynamics::{RigidBody, RigidBodyConfig, WheelConfig, to_scalar_last};
use aocs::plant::environment::{TiltedDipole, TiltedDipoleConfig, magnetic_torque};
use aocs::plant::ephemeris;
use aocs::plant::orbit::{CentralBody, Elements, OrbitState, propagate_two_body};
use aocs::plant::rng::NoiseStream;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

pub const DEG: f64 = std::f64::consts::PI / 180.0;
pub const ARCSEC: f64 = DEG / 3600.0;

/// The faults the harness can inject.
#[derive(Debug, Clone, Copy, Default)]
pub struct Injected {
    /// Added to the gyro output [rad/s].
    pub gyro_jump: Vector3<f64>,
    /// Gyro reports invalid.
    pub gyro_dead: bool,
    /// Star tracker reports invalid.
    pub tracker_dead: bool,
    /// This wheel's motor delivers no torque.
    pub wheel_dead: Option<usize>,
}

pub struct Sim {
    pub body: RigidBody,
    pub orbit: OrbitState,
    pub field: TiltedDipole,
    pub fsw: Fsw,
    pub noise: NoiseStream,
    pub bias: Vector3<f64>,
    pub fault: Injected,
    pub t: f64,
    pub dt: f64,
}

impl Sim {
    /// The example spacecraft (I = (120, 100, 80) kg·m², four 0.05 kg·m² wheels clipped
    /// at 0.2 N·m) at `attitude` and `rate` [rad/s] in a 700 km sun-synchronous orbit,
    /// with sensor noise from stream `seed`.
    pub fn new(config: FswConfig, attitude: UnitQuaternion<f64>, rate: Vector3<f64>, seed: u64) -> Self {
        let set = config.wheels.unwrap().set;
        let wheels = (0..set.count)
            .map(|i| WheelConfig {
                axis_body: Vector3::from(set.axes[i]),
                spin_inertia: 0.05,
                initial_speed: 0.0,
                max_motor_torque: Some(0.2),
            })
            .collect();
        let body = RigidBody::try_new(RigidBodyConfig {
            inertia: Matrix3::from_diagonal(&Vector3::new(120.0, 100.0, 80.0)),
            wheels,
            initial_attitude: attitude,
            initial_rate: rate,
            ..RigidBodyConfig::default()
        })
        .unwrap();
        let elements = Elements {
            semi_major_axis: 7.078e6,
            eccentricity: 0.0,
            inclination: 98.2 * DEG,
            raan: 30.0 * DEG,
            arg_perigee: 0.0,
            mean_anomaly: 0.0,
        };
        let orbit = Elements::try_new(elements).unwrap().to_state(CentralBody::SIDI.mu);
        Self {
            body,
            orbit,
            field: TiltedDipole::try_new(TiltedDipoleConfig::default()).unwrap(),
            fsw: Fsw::try_new(config).unwrap(),
            noise: NoiseStream::new(seed, 0),
            bias: Vector3::new(5.0, -3.0, 4.0) * DEG / 3600.0,
            fault: Injected::default(),
            t: 0.0,
            dt: config.period,
        }
    }

    pub fn frame(&mut self) -> SensorFrame {
        let a = self.body.dcm_body_from_inertial();
        let q_true = self.attitude();
        let sun_i = ephemeris::sun_direction(self.t);
        let b_i = self.field.field_inertial(&self.orbit.position, self.t);
        let st_noise = Quaternion::from_parts(&aocs::fsw::Vector3::from(self.noise.normal3(5.0 * ARCSEC) * 0.5), 1.0);
        let gyro = self.body.body_rate() + self.bias + self.fault.gyro_jump + self.noise.normal3(1e-5 / self.dt.sqrt());
        let mut frame = SensorFrame {
            time: self.t,
            gyro: Reading { valid: !self.fault.gyro_dead, value: gyro },
            star_tracker: Reading { valid: !self.fault.tracker_dead, value: q_true * st_noise },
            sun: Reading::valid(a * sun_i + self.noise.normal3(0.05 * DEG)),
            coarse_sun: Reading::valid(a * sun_i + self.noise.normal3(1.0 * DEG)),
            magnetometer: Reading::valid(a * b_i + self.noise.normal3(1e-7)),
            navigation: Reading::valid(Navigation {
                position: self.orbit.position,
                velocity: self.orbit.velocity,
                sun_direction: sun_i,
                magnetic_field: b_i,
            }),
            ..SensorFrame::default()
        };
        for (r, w) in frame.wheel_speed.iter_mut().zip(self.body.wheel_speeds()) {
            *r = Reading::valid(*w);
        }
        frame
    }

    pub fn step(&mut self, tcs: &[Telecommand]) -> StepOutput {
        let frame = self.frame();
        let out = self.fsw.step(&frame, tcs);
        let b_body = self.body.dcm_body_from_inertial() * self.field.field_inertial(&self.orbit.position, self.t);
        let torque = magnetic_torque(&out.commands.dipole, &b_body);
        let mut motor = out.commands.wheel_torque;
        if let Some(w) = self.fault.wheel_dead {
            motor[w] = 0.0;
        }
        self.body.step(self.dt, &motor[..4], &torque);
        self.orbit = propagate_two_body(&self.orbit, self.dt, CentralBody::SIDI.mu).unwrap();
        self.t += self.dt;
        out
    }

    pub fn attitude(&self) -> Quaternion {
        Quaternion { q: to_scalar_last(&self.body.attitude()) }
    }

    /// Euler-axis angle between the true attitude and the FSW's target [rad].
    pub fn pointing_error(&self, out: &StepOutput) -> f64 {
        self.attitude().error_to(&out.telemetry.target).angle()
    }

    /// Runs `duration` [s] with no telecommand, calling `each` on every output.
    pub fn run(&mut self, duration: f64, mut each: impl FnMut(&Self, &StepOutput)) -> StepOutput {
        let end = self.t + duration - 0.5 * self.dt;
        let mut out = self.step(&[]);
        each(self, &out);
        while self.t < end {
            out = self.step(&[]);
            each(self, &out);
        }
        out
    }
}
