//! The top-level `Plant`: wiring of orbit, attitude, environment, actuators and sensors,
//! checked against Basilisk case C, conservation, the rocket equation and reproducibility.

mod common;

use aocs_plant::dynamics::{MassPropertiesConfig, RigidBodyConfig, WheelConfig};
use aocs_plant::environment::{EngineConfig, TiltedDipoleConfig, magnetic_torque};
use aocs_plant::orbit::{CentralBody, CowellConfig, OrbitState, Perturbations};
use aocs_plant::plant::{EnvironmentConfig, MagneticFieldModel, PlantEngineConfig, TorquerConfig};
use aocs_plant::sensors::RateGyroConfig;
use aocs_plant::{ActuatorInputs, Plant, PlantConfig};
use common::{Fixture, from_mrp, quaternion_difference};
use nalgebra::{Matrix3, Vector3};

const MU: f64 = 3.986004415e14;

fn orbit(position: Vector3<f64>, velocity: Vector3<f64>, mass: f64) -> CowellConfig {
    CowellConfig {
        body: CentralBody { mu: MU, radius: 6_378_136.3, j2: 0.0 },
        perturbations: Perturbations::default(),
        epoch: 0.0,
        initial: OrbitState::new(position, velocity),
        initial_mass: mass,
    }
}

fn leo() -> CowellConfig {
    let r = 7_000_000.0;
    orbit(Vector3::new(r, 0.0, 0.0), Vector3::new(0.0, (MU / r).sqrt(), 0.0), 750.0)
}

fn inertia() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(900.0, 800.0, 600.0))
}

#[test]
fn plant_reproduces_basilisk_case_c() {
    let fx = Fixture::load("case_C_gravity_gradient.csv");
    let body = RigidBodyConfig {
        inertia: inertia(),
        initial_attitude: from_mrp([0.2033341964217472, 0.05990259263642082, 0.13787170199922943]),
        initial_rate: Vector3::new(-3.7000676926581735e-05, 3.69781371139229e-05, 0.001058915300324678),
        ..Default::default()
    };
    let orbit = orbit(
        Vector3::new(6129845.847248793, 3539068.1499999994, 0.0),
        Vector3::new(-2653.1660628656605, 4595.418421800807, 5306.332125731321),
        750.0,
    );
    let mut config = PlantConfig::new(body, orbit);
    config.environment.gravity_gradient = true;
    let mut plant = Plant::try_new(config).unwrap();
    let inputs = ActuatorInputs::default();
    let (mut worst_q, mut worst_r) = (0.0f64, 0.0f64);
    let mut k = 0usize;
    for row in &fx.rows {
        while (k as f64) * 0.1 < row[0] - 0.05 {
            plant.step(0.1, &inputs);
            k += 1;
        }
        worst_q = worst_q.max(quaternion_difference(plant.body().quaternion(), fx.quaternion(row)));
        worst_r = worst_r.max((plant.orbit().position - fx.vec3(row, "r_N_", "_m")).amax());
    }
    println!("plant vs Basilisk C: q {worst_q:e}, r {worst_r:e} m");
    assert!(worst_q < 1e-10 && worst_r < 1e-5);
    let gg = plant.torques().gravity_gradient;
    let last = fx.rows.last().unwrap();
    assert!((gg - fx.vec3(last, "L_gg_B_", "_Nm")).norm() < 1e-6 * gg.norm());
}

fn wheel(axis: Vector3<f64>) -> WheelConfig {
    WheelConfig { axis_body: axis, spin_inertia: 0.08, initial_speed: 50.0, max_motor_torque: Some(0.2) }
}

#[test]
fn wheel_commands_exchange_momentum_without_changing_the_total() {
    let body = RigidBodyConfig {
        inertia: inertia(),
        wheels: vec![wheel(Vector3::x()), wheel(Vector3::y()), wheel(Vector3::z())],
        initial_rate: Vector3::new(0.01, -0.02, 0.005),
        ..Default::default()
    };
    let mut plant = Plant::try_new(PlantConfig::new(body, leo())).unwrap();
    let h0 = plant.angular_momentum_inertial();
    let inputs = ActuatorInputs { wheel_torques: vec![0.1, -0.05, 0.3], ..Default::default() };
    for _ in 0..1000 {
        plant.step(0.1, &inputs);
    }
    assert!((plant.angular_momentum_inertial() - h0).norm() < 1e-10 * h0.norm());
    assert_eq!(plant.body().applied_motor_torques(), &[0.1, -0.05, 0.2]);
    assert!(plant.wheel_speeds()[0] > 50.0 && plant.wheel_speeds()[1] < 50.0);
}

/// 400 N at Isp 300 s from a 750 kg spacecraft (250 kg propellant), the thrust line 1 m
/// behind the CoM along body Z, misaligned by `misalignment` [rad].
fn engine_plant(misalignment: f64) -> Plant {
    let mut config = PlantConfig::new(RigidBodyConfig { inertia: inertia(), ..Default::default() }, leo());
    config.mass_properties = Some(MassPropertiesConfig {
        dry_mass: 500.0,
        dry_inertia: inertia(),
        propellant_capacity: 300.0,
        initial_propellant: 250.0,
        full_propellant_inertia: Matrix3::from_diagonal(&Vector3::new(120.0, 120.0, 60.0)),
    });
    let engine = EngineConfig {
        thrust: 400.0,
        application_point_body: Vector3::new(0.0, 0.0, -1.0),
        nominal_direction_body: Vector3::z(),
        misalignment_angle: misalignment,
        misalignment_azimuth: 0.0,
    };
    config.engine = Some(PlantEngineConfig { engine, isp: 300.0 });
    Plant::try_new(config).unwrap()
}

/// Fires the engine for 100 s in 0.1 s steps.
fn burn_100_s(plant: &mut Plant) {
    let fire = ActuatorInputs { engine_on: true, ..Default::default() };
    for _ in 0..1000 {
        plant.step(0.1, &fire);
    }
}

#[test]
fn engine_burn_uses_propellant_by_the_rocket_equation_and_disturbs_the_attitude() {
    let (thrust, isp, g0) = (400.0, 300.0, 9.81);
    let used = thrust * 100.0 / (g0 * isp);
    // Misaligned 0.5 deg: the torque is F sin(0.5 deg) x 1 m and the body spins up.
    let mut plant = engine_plant(0.5f64.to_radians());
    assert_eq!(plant.mass(), 750.0);
    burn_100_s(&mut plant);
    assert!((plant.propellant().unwrap() - (250.0 - used)).abs() < 1e-9);
    assert!((plant.mass() - (750.0 - used)).abs() < 1e-6, "{}", plant.mass());
    let td = plant.torques().propulsion.norm();
    assert!((td - thrust * 0.5f64.to_radians().sin()).abs() < 1e-9);
    assert!(plant.body_rate().norm() > 0.0 && plant.body().inertia()[(0, 0)] < 900.0 + 120.0 * 250.0 / 300.0);
    // Aligned: the thrust keeps its inertial direction, so the velocity gain is the rocket
    // equation's, less the gravity change over 100 s, which the difference from a coasting
    // run removes.
    let mut aligned = engine_plant(0.0);
    burn_100_s(&mut aligned);
    assert!(aligned.body_rate().norm() < 1e-12, "{}", aligned.body_rate().norm());
    let mut coast =
        Plant::try_new(PlantConfig::new(RigidBodyConfig { inertia: inertia(), ..Default::default() }, leo())).unwrap();
    for _ in 0..1000 {
        coast.step(0.1, &ActuatorInputs::default());
    }
    let dv = (aligned.orbit().velocity - coast.orbit().velocity).norm();
    let rocket = isp * g0 * (750.0f64 / (750.0 - used)).ln();
    println!("burn: dv {dv} m/s, rocket equation {rocket} m/s");
    assert!((dv / rocket - 1.0).abs() < 2e-3, "{dv} vs {rocket}");
}

#[test]
fn torquer_dipole_torque_is_m_cross_b_of_the_dipole_field() {
    let mut config = PlantConfig::new(RigidBodyConfig { inertia: inertia(), ..Default::default() }, leo());
    config.environment = EnvironmentConfig {
        magnetic_field: MagneticFieldModel::TiltedDipole(TiltedDipoleConfig::default()),
        ..Default::default()
    };
    config.torquers = vec![
        TorquerConfig { axis_body: Vector3::x(), max_dipole: 50.0 },
        TorquerConfig { axis_body: Vector3::y(), max_dipole: 50.0 },
    ];
    let mut plant = Plant::try_new(config).unwrap();
    plant.step(0.1, &ActuatorInputs { torquer_dipoles: vec![80.0, -20.0], ..Default::default() });
    let truth = plant.sensor_truth();
    let b_body = truth.to_body(&truth.magnetic_field);
    let expected = magnetic_torque(&Vector3::new(50.0, -20.0, 0.0), &b_body);
    assert!(b_body.norm() > 1e-5 && b_body.norm() < 6e-5, "{}", b_body.norm());
    assert!((plant.torques().magnetic - expected).norm() < 1e-12 * expected.norm());
}

fn with_gyro(seed: u64) -> Plant {
    let body =
        RigidBodyConfig { inertia: inertia(), initial_rate: Vector3::new(0.01, 0.02, -0.03), ..Default::default() };
    let mut config = PlantConfig::new(body, leo());
    config.sensors.rate_gyros = vec![RateGyroConfig { period: 0.1, ..Default::default() }];
    config.seed = seed;
    Plant::try_new(config).unwrap()
}

#[test]
fn sensor_outputs_are_reproducible_for_a_seed() {
    let run = |seed| {
        let mut plant = with_gyro(seed);
        (0..50)
            .map(|_| {
                plant.step(0.1, &ActuatorInputs::default());
                plant.sense().rate_gyros[0].value
            })
            .collect::<Vec<_>>()
    };
    let (a, b, c) = (run(7), run(7), run(8));
    assert_eq!(a, b);
    assert_ne!(a, c);
    let mut plant = with_gyro(7);
    plant.step(0.1, &ActuatorInputs::default());
    let reading = plant.sense().rate_gyros[0];
    assert!(reading.valid && (reading.value - plant.body_rate()).norm() < 1e-4);
}

#[test]
fn bad_steps_are_rejected_and_bad_configs_name_the_parameter() {
    let mut plant = with_gyro(1);
    plant.step(f64::NAN, &ActuatorInputs::default());
    plant.step(-1.0, &ActuatorInputs::default());
    assert_eq!(plant.rejected_steps(), 2);
    assert_eq!(plant.time(), 0.0);
    let mut config = PlantConfig::new(RigidBodyConfig { inertia: inertia(), ..Default::default() }, leo());
    config.torquers = vec![TorquerConfig { axis_body: Vector3::zeros(), max_dipole: 1.0 }];
    let e = Plant::try_new(config).unwrap_err();
    assert_eq!((e.parameter, e.index), ("axis_body", Some(0)));
}

/// A plant with one sensor of every kind (default models) and a spinning wheel for the
/// tachometer, slowly rotating so that the direction sensors see changing inputs.
fn with_every_sensor(seed: u64) -> Plant {
    use aocs_plant::sensors::{
        CoarseSunSensorConfig, EarthSensorConfig, FineSunSensorConfig, MagnetometerConfig, RateIntegratingGyroConfig,
        StarTrackerConfig, WheelTachometerConfig,
    };
    let wheel =
        WheelConfig { axis_body: Vector3::z(), spin_inertia: 0.05, initial_speed: 100.0, max_motor_torque: None };
    let body = RigidBodyConfig {
        inertia: inertia(),
        wheels: vec![wheel],
        initial_rate: Vector3::new(0.001, 0.002, -0.003),
        ..Default::default()
    };
    let mut config = PlantConfig::new(body, leo());
    config.environment.magnetic_field = MagneticFieldModel::TiltedDipole(TiltedDipoleConfig::default());
    let s = &mut config.sensors;
    s.rate_gyros = vec![RateGyroConfig::default()];
    s.rate_integrating_gyros = vec![RateIntegratingGyroConfig::default()];
    s.coarse_sun_sensors = [Vector3::x(), -Vector3::x(), Vector3::y(), -Vector3::y(), Vector3::z(), -Vector3::z()]
        .into_iter()
        .map(|normal| CoarseSunSensorConfig { normal, ..Default::default() })
        .collect();
    // Boresights on the sun and on nadir at the start (body = inertial there).
    let toward = |d: Vector3<f64>| nalgebra::Rotation3::rotation_between(&d, &Vector3::z()).unwrap();
    let sun = aocs_plant::ephemeris::sun_direction(0.0);
    s.fine_sun_sensors = vec![FineSunSensorConfig { sensor_from_body: toward(sun), ..Default::default() }];
    s.earth_sensors =
        vec![EarthSensorConfig { sensor_from_body: toward(-Vector3::x()), period: 0.1, ..Default::default() }];
    s.star_trackers = vec![StarTrackerConfig::default()];
    s.magnetometers = vec![MagnetometerConfig::default()];
    let mut tachometer = WheelTachometerConfig::default();
    tachometer.channel.noise = 0.01;
    tachometer.channel.lsb = 0.0;
    s.tachometers = vec![tachometer];
    config.seed = seed;
    Plant::try_new(config).unwrap()
}

#[test]
fn every_sensor_is_bit_reproducible_for_a_seed_and_differs_for_another() {
    let run = |seed| {
        let mut plant = with_every_sensor(seed);
        (0..600)
            .map(|_| {
                plant.step(0.05, &ActuatorInputs::default());
                plant.sense()
            })
            .collect::<Vec<_>>()
    };
    let (a, b, c) = (run(11), run(11), run(12));
    assert_eq!(a, b, "the same seed must give the same samples, bit for bit");
    // Every sensor kind that produced a valid sample has noise that depends on the seed.
    type Kind = fn(&aocs_plant::SensorOutputs) -> (bool, String);
    let kinds: [(&str, Kind); 8] = [
        ("rate gyro", |o| (o.rate_gyros[0].valid, format!("{:?}", o.rate_gyros[0].value))),
        ("rate-integrating gyro", |o| {
            (o.rate_integrating_gyros[0].valid, format!("{:?}", o.rate_integrating_gyros[0].value))
        }),
        ("coarse sun", |o| (o.coarse_sun_sensors.iter().any(|r| r.valid), format!("{:?}", o.coarse_sun_sensors))),
        ("fine sun", |o| (o.fine_sun_sensors[0].valid, format!("{:?}", o.fine_sun_sensors[0].value))),
        ("earth", |o| (o.earth_sensors[0].valid, format!("{:?}", o.earth_sensors[0].value))),
        ("star tracker", |o| (o.star_trackers[0].valid, format!("{:?}", o.star_trackers[0].value))),
        ("magnetometer", |o| (o.magnetometers[0].valid, format!("{:?}", o.magnetometers[0].value))),
        ("tachometer", |o| (o.tachometers[0].valid, format!("{:?}", o.tachometers[0].value))),
    ];
    for (name, kind) in kinds {
        let valid = a.iter().filter(|o| kind(o).0).count();
        let differs = a.iter().zip(&c).any(|(x, y)| kind(x).0 && kind(x).1 != kind(y).1);
        println!("{name}: {valid} valid samples, seed-dependent: {differs}");
        if valid > 0 {
            assert!(differs, "{name} does not depend on the seed");
        }
    }
}

#[test]
fn constant_disturbance_torque_accelerates_the_body() {
    // Sidi §9.4's D = 1 N m about Y on an isotropic 500 kg m² body: no gyroscopic or
    // gravity-gradient coupling, so ω_y = D t / J exactly.
    let body = RigidBodyConfig { inertia: Matrix3::identity() * 500.0, ..Default::default() };
    let mut config = PlantConfig::new(body, leo());
    config.environment = EnvironmentConfig {
        gravity_gradient: false,
        constant_torque: Vector3::new(0.0, 1.0, 0.0),
        ..Default::default()
    };
    let mut plant = Plant::try_new(config).unwrap();
    for _ in 0..100 {
        plant.step(0.1, &ActuatorInputs::default());
    }
    assert!((plant.body_rate() - Vector3::new(0.0, 10.0 / 500.0, 0.0)).amax() < 1e-12, "{}", plant.body_rate());
    assert_eq!(plant.torques().constant, Vector3::new(0.0, 1.0, 0.0));
}
