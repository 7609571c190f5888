//! The spinning mission closed loop: `FswConfig::example_spinner()` against the full
//! plant. I₁ = 1000, I₃ = 1250 kg·m² (I₃/I₁ = 1.25), 12 rev/day, spin axis 45° from
//! the memo's inertial Z (Reasenberg TM98-05): spin-up from rest, then 0.5° per
//! revolution for 10 revolutions by scheme-A kicks (ν = 90°). Simulated span about
//! 20 h 10 min, uncompressed.
//!
//! Plant: rigid body, the six 0.02 N jets of the FSW layout at 1 m arms (I_sp 70 s,
//! cold gas), a FOG-class rate gyro (0.001°/√h, constant 0.5°/h bias), a star tracker
//! (5" cross-boresight, sun exclusion 30°), no environment torques, far from the earth.
//! The memo's Z is a fixed inertial direction, given to the FSW as its sun direction
//! (the sun's own motion of 1°/day is left out of this test).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use aocs::fsw::attitude::Quaternion;
use aocs::fsw::fsw::{Fsw, FswConfig, Navigation, Reading, SensorFrame};
use aocs::fsw::modes::ModeId;
use aocs::plant::dynamics::{RigidBodyConfig, to_scalar_last};
use aocs::plant::orbit::{CentralBody, CowellConfig, OrbitState, Perturbations};
use aocs::plant::plant::{ActuatorInputs, EnvironmentConfig, SensorSuiteConfig, ThrusterConfig};
use aocs::plant::sensors::{RateGyroConfig, StarTrackerConfig};
use aocs::plant::{Plant, PlantConfig};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const ISP: f64 = 70.0;
const G0: f64 = 9.81;

/// The memo's inertial Z.
fn memo_z() -> Vector3<f64> {
    Vector3::new(0.3, -0.5, 0.8).normalize()
}

fn tangent_basis(z: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let e_phi = memo_z().cross(z).normalize();
    (e_phi.cross(z), e_phi)
}

/// Precession angle φ of the unit vector `z` about the memo's Z [rad].
fn phi(z: &Vector3<f64>) -> f64 {
    let x = memo_z().cross(&Vector3::x()).normalize();
    let y = memo_z().cross(&x);
    z.dot(&y).atan2(z.dot(&x))
}

fn plant(config: &FswConfig) -> Plant {
    // Spin axis 45° from Z, at rest.
    let z = (Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(memo_z().cross(&Vector3::x())), 45.0 * DEG)
        * memo_z())
    .normalize();
    let (e_theta, e_phi) = tangent_basis(&z);
    let attitude = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        -e_theta, -e_phi, z,
    ])));
    let set = config.thrusters.unwrap().set;
    let thrusters = set
        .thrusters
        .iter()
        .take(set.count)
        .map(|t| ThrusterConfig {
            position_body: Vector3::new(t.position.x, t.position.y, t.position.z),
            direction_body: Vector3::new(t.direction.x, t.direction.y, t.direction.z),
            force: t.force,
            isp: ISP,
        })
        .collect();
    let far = Vector3::new(1.5e9, 0.3e9, 0.0);
    Plant::try_new(PlantConfig {
        body: RigidBodyConfig {
            inertia: Matrix3::from_diagonal(&Vector3::new(config.inertia.x, config.inertia.y, config.inertia.z)),
            initial_attitude: attitude,
            ..RigidBodyConfig::default()
        },
        orbit: CowellConfig {
            body: CentralBody::SIDI,
            perturbations: Perturbations::default(),
            epoch: 0.0,
            initial: OrbitState::new(far, Vector3::zeros()),
            initial_mass: 400.0,
        },
        mass_properties: None,
        environment: EnvironmentConfig::default(),
        thrusters,
        torquers: vec![],
        engine: None,
        sensors: SensorSuiteConfig {
            rate_gyros: vec![RateGyroConfig {
                initial_bias: Vector3::new(0.5, -0.5, 0.3) * DEG / 3600.0,
                angle_random_walk: 0.001 * DEG / 60.0,
                rate_random_walk: 0.0,
                period: 0.1,
                ..RateGyroConfig::default()
            }],
            star_trackers: vec![StarTrackerConfig { sun_exclusion: 30.0 * DEG, ..StarTrackerConfig::default() }],
            ..SensorSuiteConfig::default()
        },
        seed: 11,
        standard_gravity: G0,
    })
    .unwrap()
}

fn frame(plant: &mut Plant, t: f64) -> SensorFrame {
    let s = plant.sense();
    let v = |x: Vector3<f64>| aocs::fsw::Vector3::new(x.x, x.y, x.z);
    let g = &s.rate_gyros[0];
    let st = &s.star_trackers[0];
    SensorFrame {
        time: t,
        gyro: Reading { valid: g.valid, value: v(g.value) },
        star_tracker: Reading { valid: st.valid, value: Quaternion { q: to_scalar_last(&st.value) } },
        navigation: Reading::valid(Navigation {
            position: v(plant.orbit().position),
            velocity: v(plant.orbit().velocity),
            sun_direction: v(memo_z()),
            magnetic_field: aocs::fsw::Vector3::zeros(),
        }),
        ..SensorFrame::default()
    }
}

#[test]
fn spin_up_then_precess_half_a_degree_per_revolution_for_ten_revolutions() {
    let config = FswConfig::example_spinner();
    let spin = config.spin.unwrap();
    let mut fsw = Fsw::try_new(config).unwrap();
    let mut plant = plant(&config);
    let dt = config.period;
    let mut t = 0.0;
    let step = |fsw: &mut Fsw, plant: &mut Plant, t: &mut f64| {
        let out = fsw.step(&frame(plant, *t), &[]);
        let c = &out.commands;
        let inputs =
            ActuatorInputs { thruster_on_times: c.thruster_on_time[..6].to_vec(), ..ActuatorInputs::default() };
        plant.step(dt, &inputs);
        *t += dt;
        out
    };
    while fsw.mode() == ModeId::SpinUp {
        step(&mut fsw, &mut plant, &mut t);
        assert!(t < 3600.0, "spin-up never finished");
    }
    assert_eq!(fsw.mode(), ModeId::SpinPrecession);
    let spun_at = t;
    let spin_error = (plant.body_rate().z - spin.spin_rate) / spin.spin_rate;
    let start_mass = plant.mass();
    let plan = *fsw.precession_plan().expect("no plan");
    let lead = spin.precession.unwrap().lead_time;
    // From the first kick to the last (the planned span), truth spin axis and rates.
    let first = spun_at + lead;
    let last = first + plan.kicks().last().unwrap().time;
    let mut smear: f64 = 0.0;
    let mut unwrapped = 0.0;
    let mut previous = 0.0;
    while fsw.mode() == ModeId::SpinPrecession {
        let out = step(&mut fsw, &mut plant, &mut t);
        let z = plant.body().dcm_body_from_inertial().row(2).transpose();
        let p = phi(&z);
        if (t - first).abs() < 0.5 * dt {
            previous = p;
        }
        if t > first && t <= last {
            unwrapped += aocs::fsw::attitude::wrap_pi(p - previous);
            previous = p;
            let firing = out.commands.thruster_on_time.iter().any(|x| *x > 0.0);
            let w = plant.body_rate();
            if !firing {
                smear = smear.max(w.x.hypot(w.y) / w.z);
            }
        }
        assert!(t < spun_at + 80_000.0, "the plan never completed");
    }
    let rate = unwrapped / (last - first);
    let gas = start_mass - plant.mass();
    let jets = spin.precession.unwrap();
    let planned_gas: f64 = plan
        .kicks()
        .iter()
        .flat_map(|k| k.on_times.iter().take(jets.planner.jet_count))
        .map(|on| on * 0.02 / (G0 * ISP))
        .sum();
    let per_rev = rate * 7200.0 / DEG;
    println!(
        "spinner: spun up in {spun_at:.0} s (rate error {:.3} %); precession {per_rev:.4} deg/rev (plan {:.4}), \
         smear {:.5} deg (M/(I1 wz) {:.5}), gas {:.4} g (planner {:.4} g), {} kicks",
        100.0 * spin_error,
        plan.mean_rate * 7200.0 / DEG,
        smear / DEG,
        plan.smear / DEG,
        gas * 1e3,
        planned_gas * 1e3,
        plan.kicks().len()
    );
    assert_eq!(fsw.mode(), ModeId::Standby);
    assert!((rate - plan.mean_rate).abs() < 0.02 * plan.mean_rate);
    assert!((per_rev - 0.5).abs() < 0.02 * 0.5);
    assert!((smear - plan.smear).abs() < 0.05 * plan.smear);
    assert!((gas - planned_gas).abs() < 0.02 * planned_gas);
}
