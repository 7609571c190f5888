//! Magnetic attitude control (Sidi Example 7.4.1) and magnetic wheel unloading
//! (Example 7.5.1), closed loop against the plant's rigid body with wheels, in the
//! book's quasi-constant orbit-frame field of Eq. 7.4.7 (the plant's
//! `quasi_constant_field_orbit`, with its sign fix of the printed equation).
//!
//! The reference is the orbit frame R of §4.7.2 (Z_R nadir, Y_R = -orbit normal), which
//! turns at `ω_RI = (0, -ω_o, 0)`: the plant integrates the body in inertial space, the
//! flight software works on `q_BR` and removes the orbit rate from the gyro rate (the
//! law's `RateInput::reference_rate`). Gravity gradient is left out, as in the book.

use aocs_fsw::Vector3;
use aocs_fsw::actuation::{
    Bdot, BdotConfig, MAX_WHEELS, MagneticControl, MagneticControlConfig, WheelAxis, WheelDistribution, WheelSetConfig,
};
use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_fsw::laws::{ErrorLawConfig, FeedForward, LoopShape, PdGains, QuaternionLaw, RateInput};
use aocs_fsw::momentum::{MagneticUnloading, MagneticUnloadingConfig};
use aocs_plant::dynamics::{RigidBody, RigidBodyConfig, WheelConfig};
use aocs_plant::environment::{magnetic_torque, quasi_constant_field_orbit};
use aocs_plant::orbit::CentralBody;
use nalgebra::{Matrix3, Vector3 as V3};

/// Earth dipole strength, 1975 [Wb·m] (§7.4.2).
const EARTH_DIPOLE: f64 = 7.96e15;

fn fsw(v: &V3<f64>) -> Vector3 {
    Vector3::new(v.x, v.y, v.z)
}

fn plant(v: &Vector3) -> V3<f64> {
    V3::new(v.x, v.y, v.z)
}

/// Circular orbit at `altitude` [m] with the field of Eq. 7.4.7 at inclination `xi_m` to
/// the geomagnetic equator (η_m = 0, argument of latitude 0 at t = 0).
struct Orbit {
    radius: f64,
    rate: f64,
    xi_m: f64,
}

impl Orbit {
    fn new(altitude: f64, xi_m: f64) -> Self {
        let body = CentralBody::SIDI;
        let radius = body.radius + altitude;
        Self { radius, rate: (body.mu / radius.powi(3)).sqrt(), xi_m }
    }

    fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.rate
    }

    /// Orbit frame relative to inertial: a turn of -ω_o t about Y (ω_RI = -ω_o Y_R).
    fn q_ref(&self, t: f64) -> Quaternion {
        Quaternion::from_axis_angle(&Vector3::y(), -self.rate * t)
    }

    /// Field in orbit-frame axes [T].
    fn field_ref(&self, t: f64) -> Vector3 {
        fsw(&quasi_constant_field_orbit(EARTH_DIPOLE, self.radius, self.rate * t, 0.0, self.xi_m))
    }

    /// Attitude relative to the orbit frame from the inertial one.
    fn q_body_ref(&self, body: &RigidBody, t: f64) -> Quaternion {
        self.q_ref(t).error_to(&Quaternion { q: body.quaternion() })
    }

    fn rates(&self, body: &RigidBody) -> RateInput {
        RateInput {
            body_rate: fsw(&body.body_rate()),
            reference_rate: Vector3::new(0.0, -self.rate, 0.0),
            ..RateInput::default()
        }
    }
}

fn quaternion_law(inertia: Vector3, shape: LoopShape) -> QuaternionLaw {
    let gains = PdGains::design(&inertia, &shape).unwrap();
    QuaternionLaw::try_new(ErrorLawConfig { gains, inertia, feed_forward: FeedForward::None, torque_limit: None })
        .unwrap()
}

fn body(inertia: Vector3, wheels: Vec<WheelConfig>, orbit: &Orbit) -> RigidBody {
    RigidBody::try_new(RigidBodyConfig {
        inertia: Matrix3::from_diagonal(&plant(&inertia)),
        wheels,
        initial_rate: V3::new(0.0, -orbit.rate, 0.0),
        ..RigidBodyConfig::default()
    })
    .unwrap()
}

#[test]
fn sidi_example_7_4_1_rods_on_x_and_z_with_a_y_wheel() {
    // The book gives no inclination: an equatorial orbit, ξ_m = 17° (the dipole tilt, §7.4.2).
    let orbit = Orbit::new(800.0e3, 17f64.to_radians());
    let inertia = Vector3::new(30.0, 40.0, 20.0);
    let mut law = quaternion_law(inertia, LoopShape { wn: Vector3::new(0.1, 0.3, 0.1), zeta: Vector3::repeat(1.0) });
    let config =
        MagneticControlConfig { wheel_axis: WheelAxis::Y, max_dipole: 150.0, max_wheel_torque: 0.2, min_field: 1e-7 };
    let mut control = MagneticControl::try_new(config).unwrap();
    let mut unlimited =
        MagneticControl::try_new(MagneticControlConfig { max_dipole: 1e9, max_wheel_torque: 1e9, ..config }).unwrap();
    let wheel = WheelConfig { axis_body: V3::y(), spin_inertia: 0.05, initial_speed: 0.0, max_motor_torque: Some(0.2) };
    let mut sc = body(inertia, vec![wheel], &orbit);
    let d = 1f64.to_radians();
    let target = EulerAngles::new(3.0 * d, -4.0 * d, 1.0 * d).dcm(EulerSequence::S321).to_quaternion();
    let dt = 0.1;
    let mut first = None;
    let mut t = 0.0;
    while t < 1500.0 {
        let q = orbit.q_body_ref(&sc, t);
        let field = q.dcm().0 * orbit.field_ref(t);
        let torque = law.step(&q, &target, &orbit.rates(&sc)).torque;
        let cmd = control.step(&torque, &field);
        if first.is_none() {
            first = Some((torque, cmd, unlimited.step(&torque, &field), field));
        }
        let external = magnetic_torque(&plant(&cmd.dipole), &plant(&field));
        sc.step(dt, &[cmd.wheel_momentum_rate], &external);
        t += dt;
    }
    let (torque, cmd, free, field) = first.unwrap();
    let x_torque = aocs_fsw::actuation::dipole_torque(&cmd.dipole, &field).x;
    println!(
        "Example 7.4.1 first step: T_c = {:?} N·m, unscaled M = {:?} A·m², scale {:.3}, M_x = {:.1} A·m², M_z = {:.1} A·m², X torque {:.3e} N·m, wheel {:.4} N·m",
        torque.as_slice(),
        free.dipole.as_slice(),
        cmd.scale,
        cmd.dipole.x,
        cmd.dipole.z,
        x_torque,
        cmd.wheel_momentum_rate
    );
    assert!(torque.x > 10e-3, "the commanded X torque exceeds what the rods can give");
    assert!((cmd.dipole.z.abs() - 150.0).abs() < 1e-9, "the Z rod saturates");
    assert!((cmd.dipole.x - free.dipole.x * cmd.scale).abs() < 1e-9, "X dipole scaled by the same factor");
    assert!((cmd.wheel_momentum_rate - free.wheel_momentum_rate * cmd.scale).abs() < 1e-12, "so is the wheel");
    assert!((cmd.dipole.x.abs() - 40.0).abs() < 0.2 * 40.0, "M_x {} against the book's 40", cmd.dipole.x);
    assert!((x_torque.abs() - 3.0e-3).abs() < 0.2 * 3.0e-3, "X torque {x_torque} against 3.0 mN·m");
    let error = orbit.q_body_ref(&sc, t).error_to(&target).angle().to_degrees();
    println!("Example 7.4.1 final error {error:.4} deg after {t:.0} s");
    assert!(error < 0.1, "{error}");
}

/// Example 7.5.1 run: returns (time, wheel momentum in body axes) once per `sample` s.
fn unloading_run(gain: f64, orbits: f64) -> (Orbit, Vec<(f64, Vector3)>) {
    let orbit = Orbit::new(400.0e3, 40f64.to_radians());
    let inertia = Vector3::new(1000.0, 500.0, 700.0);
    let mut law = quaternion_law(inertia, LoopShape::uniform(0.1, 1.0));
    let unloading = MagneticUnloading::try_new(MagneticUnloadingConfig {
        gain,
        nominal_momentum: Vector3::zeros(),
        max_dipole: 100.0,
        min_field: 1e-7,
    })
    .unwrap();
    let z = Vector3::zeros();
    let mut wheels = WheelDistribution::try_new(WheelSetConfig {
        count: 3,
        axes: [Vector3::x(), Vector3::y(), Vector3::z(), z, z, z],
        max_torque: [1.0, 1.0, 1.0, 0.0, 0.0, 0.0],
        saturation: Default::default(),
    })
    .unwrap();
    let j = 0.1;
    let plant_wheels = [V3::x(), V3::y(), V3::z()].map(|a| WheelConfig {
        axis_body: a,
        spin_inertia: j,
        initial_speed: 0.0,
        max_motor_torque: None,
    });
    let mut sc = body(inertia, plant_wheels.to_vec(), &orbit);
    let disturbance = V3::new(0.0, 1e-3, 0.0);
    let target = Quaternion::IDENTITY;
    let dt = 1.0;
    let steps = (orbits * orbit.period() / dt).round() as usize;
    let mut log = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * dt;
        let q = orbit.q_body_ref(&sc, t);
        let field = q.dcm().0 * orbit.field_ref(t);
        let speeds: [f64; MAX_WHEELS] = core::array::from_fn(|i| sc.wheel_speeds().get(i).copied().unwrap_or(0.0));
        let h = wheels.body_momentum(&speeds.map(|w| j * w));
        log.push((t, h));
        let dump = unloading.step(&h, &field);
        let torque = law.step(&q, &target, &orbit.rates(&sc)).torque;
        let cmd = wheels.step(&torque);
        let external = magnetic_torque(&plant(&dump.dipole), &plant(&field)) + disturbance;
        sc.step(dt, cmd.momentum_rate.get(..3).unwrap(), &external);
    }
    (orbit, log)
}

#[test]
fn sidi_example_7_5_1_magnetic_unloading_bounds_the_momentum() {
    let (orbit, log) = unloading_run(0.001, 10.0);
    let period = orbit.period();
    let after_first = log.iter().filter(|(t, _)| *t >= period);
    let peak_y = after_first.map(|(_, h)| h.y.abs()).fold(0.0_f64, f64::max);
    println!("Example 7.5.1, k = 0.001: peak |h_y| after the first orbit {peak_y:.3} N·m·s (book < 2)");
    assert!(peak_y < 2.0, "{peak_y}");
    for n in 0..10 {
        let (lo, hi) = (n as f64 * period, (n + 1) as f64 * period);
        let orbit_samples: Vec<_> = log.iter().filter(|(t, _)| *t >= lo && *t < hi).map(|(_, h)| h).collect();
        let mean = orbit_samples.iter().fold(Vector3::zeros(), |a, h| a + *h) / orbit_samples.len() as f64;
        println!("orbit {}: mean h = ({:+.4}, {:+.4}, {:+.4}) N·m·s", n + 1, mean.x, mean.y, mean.z);
        assert!(mean.x.abs() < 0.1 && mean.z.abs() < 0.1, "orbit {}: {mean}", n + 1);
    }
}

#[test]
fn sidi_example_7_5_1_without_unloading_the_y_momentum_grows_as_the_disturbance() {
    let (_, log) = unloading_run(0.0, 2.0);
    for (t, h) in log.iter().filter(|(t, _)| *t > 1000.0).step_by(500) {
        assert!((h.y - 1e-3 * t).abs() < 0.01 * 1e-3 * t, "t {t}: h_y {} against {}", h.y, 1e-3 * t);
    }
    let (t, h) = log.last().unwrap();
    println!("k = 0: h_y = {:.3} N·m·s at {t:.0} s (1e-3 t = {:.3})", h.y, 1e-3 * t);
}

#[test]
fn bdot_detumbles_in_the_orbit_field() {
    // Example 7.4.1's spacecraft tumbling at 0.07 rad/s, 800 km at ξ_m = 40°, 20 A·m² rods.
    let orbit = Orbit::new(800.0e3, 40f64.to_radians());
    let inertia = Vector3::new(30.0, 40.0, 20.0);
    let mut sc = RigidBody::try_new(RigidBodyConfig {
        inertia: Matrix3::from_diagonal(&plant(&inertia)),
        initial_rate: V3::new(0.05, -0.03, 0.04),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let mut bdot = Bdot::try_new(BdotConfig { gain: 5e7, max_dipole: 20.0 }).unwrap();
    let initial = sc.body_rate().norm();
    let energy0 = sc.kinetic_energy();
    let dt = 0.5;
    let steps = (3.0 * orbit.period() / dt).round() as usize;
    let mut peak_energy = energy0;
    for k in 0..steps {
        let t = k as f64 * dt;
        // The field is fixed to the orbit frame: inertial components, then body ones.
        let field_inertial = orbit.q_ref(t).dcm().0.transpose() * orbit.field_ref(t);
        let field = Quaternion { q: sc.quaternion() }.dcm().0 * field_inertial;
        let cmd = bdot.step(&field, dt);
        sc.step(dt, &[], &magnetic_torque(&plant(&cmd.dipole), &plant(&field)));
        peak_energy = peak_energy.max(sc.kinetic_energy());
    }
    let last = sc.body_rate().norm();
    println!("B-dot: |ω| {initial:.4} -> {last:.5} rad/s in 3 orbits (2 ω_o = {:.5})", 2.0 * orbit.rate);
    assert!(last < 0.1 * initial, "{last}");
    assert!(peak_energy <= energy0 * (1.0 + 1e-9), "B-dot never adds energy");
}
