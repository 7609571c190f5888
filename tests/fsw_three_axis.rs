//! Closed loop: the example three-axis configuration of `Fsw` against the plant's rigid
//! body with four wheels in a 700 km sun-synchronous orbit, from a 5°/s tumble through
//! rate damping, sun acquisition and fine pointing, then a 90° slew.
//!
//! Sensors here are the truth with white noise (gyro 1e-5 rad/√s with a 5°/h bias,
//! star tracker 5 arcsec, sun and magnetometer directions): the full sensor models are
//! the runner's. The orbit is two-body; the field is the plant's tilted dipole.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests may panic

use aocs::fsw::attitude::Quaternion;
use aocs::fsw::fsw::{Fsw, FswConfig, Navigation, Reading, SensorFrame, StepOutput, Telecommand};
use aocs::fsw::modes::ModeId;
use aocs::plant::dynamics::{RigidBody, RigidBodyConfig, WheelConfig, to_scalar_last};
use aocs::plant::environment::{TiltedDipole, TiltedDipoleConfig, magnetic_torque};
use aocs::plant::ephemeris;
use aocs::plant::orbit::{CentralBody, Elements, OrbitState, propagate_two_body};
use aocs::plant::rng::NoiseStream;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

const DEG: f64 = std::f64::consts::PI / 180.0;
const ARCSEC: f64 = DEG / 3600.0;

struct Sim {
    body: RigidBody,
    orbit: OrbitState,
    field: TiltedDipole,
    fsw: Fsw,
    noise: NoiseStream,
    bias: Vector3<f64>,
    t: f64,
    dt: f64,
}

impl Sim {
    fn new(config: FswConfig, initial_rate: Vector3<f64>) -> Self {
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
            initial_attitude: UnitQuaternion::from_euler_angles(0.4, -1.2, 2.0),
            initial_rate,
            ..RigidBodyConfig::default()
        })
        .unwrap();
        let mu = CentralBody::SIDI.mu;
        let elements = Elements {
            semi_major_axis: 7.078e6,
            eccentricity: 0.0,
            inclination: 98.2 * DEG,
            raan: 30.0 * DEG,
            arg_perigee: 0.0,
            mean_anomaly: 0.0,
        };
        let orbit = Elements::try_new(elements).unwrap().to_state(mu);
        let field = TiltedDipole::try_new(TiltedDipoleConfig::default()).unwrap();
        Self {
            body,
            orbit,
            field,
            fsw: Fsw::try_new(config).unwrap(),
            noise: NoiseStream::new(42, 0),
            bias: Vector3::new(5.0, -3.0, 4.0) * DEG / 3600.0,
            t: 0.0,
            dt: 0.1,
        }
    }

    fn frame(&mut self) -> SensorFrame {
        let a = self.body.dcm_body_from_inertial();
        let q_true = Quaternion { q: to_scalar_last(&self.body.attitude()) };
        let sun_i = ephemeris::sun_direction(self.t);
        let b_i = self.field.field_inertial(&self.orbit.position, self.t);
        let st_noise = Quaternion::from_parts(&aocs::fsw::Vector3::from(self.noise.normal3(5.0 * ARCSEC) * 0.5), 1.0);
        let gyro = self.body.body_rate() + self.bias + self.noise.normal3(1e-5 / self.dt.sqrt());
        let mut frame = SensorFrame {
            time: self.t,
            gyro: Reading::valid(gyro),
            star_tracker: Reading::valid(q_true * st_noise),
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

    fn step(&mut self, tcs: &[Telecommand]) -> StepOutput {
        let frame = self.frame();
        let out = self.fsw.step(&frame, tcs);
        let b_body = self.body.dcm_body_from_inertial() * self.field.field_inertial(&self.orbit.position, self.t);
        let torque = magnetic_torque(&out.commands.dipole, &b_body);
        self.body.step(self.dt, &out.commands.wheel_torque[..4], &torque);
        self.orbit = propagate_two_body(&self.orbit, self.dt, CentralBody::SIDI.mu).unwrap();
        self.t += self.dt;
        out
    }

    /// Pointing error of the truth against the FSW's target, per axis [rad].
    fn truth_error(&self, out: &StepOutput) -> Vector3<f64> {
        let q_true = Quaternion { q: to_scalar_last(&self.body.attitude()) };
        q_true.error_to(&out.telemetry.target).vector() * 2.0
    }
}

#[test]
fn detumble_acquire_sun_point_and_slew() {
    let orbit_period = 2.0 * std::f64::consts::PI * (7.078e6f64.powi(3) / CentralBody::SIDI.mu).sqrt();
    let mut sim = Sim::new(FswConfig::example_three_axis(), Vector3::repeat(5.0 * DEG));
    let mut modes = vec![ModeId::RateDamping];
    let mut damped_at = None;
    let mut fine_at = None;
    while sim.t < 3.0 * orbit_period && fine_at.is_none() {
        let out = sim.step(&[]);
        if damped_at.is_none() && sim.body.body_rate().amax() < 0.05 * DEG {
            damped_at = Some(sim.t);
        }
        if *modes.last().unwrap() != out.telemetry.mode {
            modes.push(out.telemetry.mode);
        }
        if out.telemetry.mode == ModeId::FinePointing {
            fine_at = Some(sim.t);
        }
    }
    let damped_at = damped_at.expect("rates never fell below 0.05 deg/s");
    let fine_at = fine_at.expect("fine pointing never reached");
    println!("rate below 0.05 deg/s at {damped_at:.0} s, fine pointing at {fine_at:.0} s, modes {modes:?}");
    assert!(damped_at < 3.0 * orbit_period);
    assert_eq!(modes, vec![ModeId::RateDamping, ModeId::SunAcquisition, ModeId::FinePointing]);

    // Fine pointing over one orbit after 1500 s of settling (the first fine-pointing
    // target is a large rotation from the sun-pointing attitude): truth error per axis,
    // 3-sigma below 0.01 deg; the estimate's own error is reported beside it.
    let settle = 15_000;
    let window = (orbit_period / sim.dt) as usize;
    let (mut sq, mut sq_est, mut n) = (Vector3::zeros(), Vector3::zeros(), 0.0);
    for k in 0..settle + window {
        let out = sim.step(&[]);
        if k >= settle {
            let e = sim.truth_error(&out);
            sq += e.component_mul(&e);
            let q_true = Quaternion { q: to_scalar_last(&sim.body.attitude()) };
            let k_err = q_true.error_to(&out.telemetry.attitude).vector() * 2.0;
            sq_est += k_err.component_mul(&k_err);
            n += 1.0;
        }
    }
    let sigma = (sq / n).map(f64::sqrt);
    let knowledge = (sq_est / n).map(f64::sqrt);
    println!(
        "fine pointing 1-sigma per axis {:.2?} arcsec, knowledge {:.2?} arcsec",
        sigma / ARCSEC,
        knowledge / ARCSEC
    );
    assert!(3.0 * sigma.amax() < 0.01 * DEG);

    // A 90 deg slew about X_B: done within 1.2x the rest-to-rest time of Eq. 7.7.5,
    // t = sqrt(4 I theta / T), with the 0.2 N m law torque limit and I_x = 120 kg m^2.
    let start = sim.fsw.config().initial_target;
    let target = start * Quaternion::from_axis_angle(&aocs::fsw::Vector3::x(), 90.0 * DEG);
    sim.step(&[Telecommand::PointAt(target), Telecommand::GoToMode(ModeId::Slew)]);
    let t0 = sim.t;
    let t_775 = (4.0 * 120.0 * (90.0 * DEG) / 0.2).sqrt();
    let mut done_at = None;
    while sim.t - t0 < 3.0 * t_775 {
        let out = sim.step(&[]);
        let e = Quaternion { q: to_scalar_last(&sim.body.attitude()) }.error_to(&target).angle();
        if done_at.is_none() && e < 0.05 * DEG {
            done_at = Some(sim.t - t0);
        }
        assert!(out.telemetry.mode == ModeId::Slew || out.telemetry.mode == ModeId::FinePointing);
    }
    let done = done_at.expect("slew never reached the target");
    println!("90 deg slew done in {done:.1} s (Eq. 7.7.5: {t_775:.1} s)");
    assert!(done <= 1.2 * t_775, "{done} s > 1.2 x {t_775} s");
    assert_eq!(sim.fsw.mode(), ModeId::FinePointing);
}
