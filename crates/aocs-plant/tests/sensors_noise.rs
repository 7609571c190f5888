//! Sensor noise statistics over 1e5 samples against the configured densities (5 %),
//! and bit-reproducibility for the same seed.

use aocs_plant::rng::{NoiseStream, StreamKind, stream_id};
use aocs_plant::sensors::{
    ChannelConfig, CoarseSunSensor, CoarseSunSensorConfig, EarthSensor, EarthSensorConfig, FineSunSensor,
    FineSunSensorConfig, Magnetometer, MagnetometerConfig, RateGyro, RateGyroConfig, RateIntegratingGyro,
    RateIntegratingGyroConfig, SensorTruth, StarTracker, StarTrackerConfig, WheelTachometer, WheelTachometerConfig,
};
use nalgebra::{UnitQuaternion, Vector3};

const N: usize = 100_000;

fn std_dev(xs: &[f64]) -> f64 {
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (xs.len() - 1) as f64).sqrt()
}

fn assert_within_5_percent(name: &str, measured: f64, configured: f64) {
    println!("{name}: sample {measured:e} configured {configured:e} ({:+.2} %)", 100.0 * (measured / configured - 1.0));
    assert!((measured / configured - 1.0).abs() < 0.05, "{name}: {measured:e} vs {configured:e}");
}

fn stream(kind: StreamKind) -> NoiseStream {
    NoiseStream::new(2026, stream_id(kind, 0))
}

/// Truth at sample k with period dt: a fixed, slightly rotating attitude.
fn truth(k: usize, dt: f64) -> SensorTruth {
    SensorTruth {
        time: k as f64 * dt,
        attitude: UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3),
        body_rate: Vector3::new(0.01, -0.02, 0.005),
        position: Vector3::new(0.0, 0.0, 7.0e6),
        magnetic_field: Vector3::new(2e-5, -1e-5, 3e-5),
        wheel_speeds: vec![150.0],
        ..SensorTruth::default()
    }
}

#[test]
fn rate_gyro_angle_random_walk_and_rate_random_walk() {
    let dt = 0.1;
    let arw = 1e-4;
    let cfg =
        RateGyroConfig { angle_random_walk: arw, rate_random_walk: 0.0, range: 0.0, period: dt, ..Default::default() };
    let mut g = RateGyro::try_new(cfg, stream(StreamKind::Gyro)).unwrap();
    let errs: Vec<f64> = (0..N)
        .map(|k| {
            let t = truth(k, dt);
            g.measure(&t).value.x - t.body_rate.x
        })
        .collect();
    assert_within_5_percent("gyro ARW white rate noise", std_dev(&errs), arw / dt.sqrt());

    let rrw = 1e-6;
    let cfg =
        RateGyroConfig { angle_random_walk: 0.0, rate_random_walk: rrw, range: 0.0, period: dt, ..Default::default() };
    let mut g = RateGyro::try_new(cfg, stream(StreamKind::Gyro)).unwrap();
    let out: Vec<f64> = (0..=N).map(|k| g.measure(&truth(k, dt)).value.y).collect();
    let steps: Vec<f64> = out.windows(2).map(|w| w[1] - w[0]).collect();
    assert_within_5_percent("gyro RRW bias steps", std_dev(&steps), rrw * dt.sqrt());
}

#[test]
fn rate_integrating_gyro_angle_and_rate_random_walk() {
    let dt = 0.04;
    let arw = 2e-5;
    let cfg = RateIntegratingGyroConfig {
        angle_random_walk: arw,
        rate_random_walk: 0.0,
        pulse_weight: 0.0,
        period: dt,
        ..Default::default()
    };
    let mut g = RateIntegratingGyro::try_new(cfg, stream(StreamKind::Gyro)).unwrap();
    let angles: Vec<f64> = (0..=N).map(|k| g.measure(&truth(k, dt)).value.z).collect();
    let errs: Vec<f64> = angles.windows(2).map(|w| w[1] - w[0] - 0.005 * dt).collect();
    assert_within_5_percent("RIG angle random walk", std_dev(&errs), arw * dt.sqrt());

    let rrw = 1e-6;
    let cfg = RateIntegratingGyroConfig {
        angle_random_walk: 0.0,
        rate_random_walk: rrw,
        pulse_weight: 0.0,
        period: dt,
        ..Default::default()
    };
    let mut g = RateIntegratingGyro::try_new(cfg, stream(StreamKind::Gyro)).unwrap();
    let angles: Vec<f64> = (0..=N + 1).map(|k| g.measure(&truth(k, dt)).value.x).collect();
    let increments: Vec<f64> = angles.windows(2).map(|w| w[1] - w[0]).collect();
    let bias_steps: Vec<f64> = increments.windows(2).map(|w| (w[1] - w[0]) / dt).collect();
    assert_within_5_percent("RIG rate random walk", std_dev(&bias_steps), rrw * dt.sqrt());
}

#[test]
fn rate_integrating_gyro_pulses_lose_no_angle() {
    let w = 1e-5;
    let cfg = RateIntegratingGyroConfig {
        angle_random_walk: 0.0,
        rate_random_walk: 0.0,
        pulse_weight: w,
        period: 0.04,
        ..Default::default()
    };
    let mut g = RateIntegratingGyro::try_new(cfg, stream(StreamKind::Gyro)).unwrap();
    let mut last = Vector3::zeros();
    for k in 0..10_000 {
        last = g.measure(&truth(k, 0.04)).value;
        assert!((last.x / w - (last.x / w).round()).abs() < 1e-6, "whole pulses");
    }
    let expected = 0.01 * 9_999.0 * 0.04;
    assert!((last.x - expected).abs() <= w * 1.0001, "{} vs {expected}", last.x);
}

#[test]
fn star_tracker_cross_and_about_boresight_noise() {
    let (cross, about) = (5e-5, 2e-4);
    let cfg = StarTrackerConfig {
        cross_boresight_noise: cross,
        about_boresight_noise: about,
        bias: Vector3::zeros(),
        period: 0.1,
        ..Default::default()
    };
    let mut st = StarTracker::try_new(cfg, stream(StreamKind::StarTracker)).unwrap();
    let mut truth = truth(0, 0.1);
    truth.body_rate = Vector3::zeros();
    // Boresight +Z_B toward the orbit normal side, away from sun, earth and moon.
    truth.position = Vector3::new(7.0e6, 0.0, 0.0);
    truth.sun_position = Vector3::new(-1.5e11, 0.0, 0.0);
    truth.moon_position = Vector3::new(0.0, -3.8e8, 0.0);
    truth.attitude = UnitQuaternion::identity();
    let (mut x, mut z) = (Vec::new(), Vec::new());
    for k in 0..N {
        truth.time = k as f64 * 0.1;
        let r = st.measure(&truth);
        assert!(r.valid);
        let err = (truth.attitude.inverse() * r.value).scaled_axis();
        x.push(err.x);
        z.push(err.z);
    }
    assert_within_5_percent("star tracker cross-boresight", std_dev(&x), cross);
    assert_within_5_percent("star tracker about-boresight", std_dev(&z), about);
}

#[test]
fn channel_noise_of_magnetometer_sun_earth_sensors_and_tachometer() {
    let sigma = 1e-3;
    let noisy = ChannelConfig { noise: sigma, ..ChannelConfig::IDEAL };

    let mut mag = Magnetometer::try_new(
        MagnetometerConfig { axes: [ChannelConfig { noise: 1e-8, ..ChannelConfig::IDEAL }; 3], ..Default::default() },
        stream(StreamKind::Magnetometer),
    )
    .unwrap();
    let t0 = truth(0, 0.1);
    let b_body = t0.to_body(&t0.magnetic_field);
    let errs: Vec<f64> = (0..N).map(|k| mag.measure(&truth(k, 0.1)).value.y - b_body.y).collect();
    assert_within_5_percent("magnetometer", std_dev(&errs), 1e-8);

    let sunlit = |k: usize| {
        let mut t = truth(k, 0.1);
        t.attitude = UnitQuaternion::identity();
        t.position = Vector3::new(7.0e6, 0.0, 0.0);
        t.sun_position = Vector3::new(0.0, 0.0, 1.5e11);
        t
    };
    let mut fss = FineSunSensor::try_new(
        FineSunSensorConfig { channel: noisy, ..Default::default() },
        stream(StreamKind::SunSensor),
    )
    .unwrap();
    let errs: Vec<f64> = (0..N).map(|k| fss.measure(&sunlit(k)).value.alpha).collect();
    assert_within_5_percent("fine sun sensor", std_dev(&errs), sigma);

    let mut css = CoarseSunSensor::try_new(
        CoarseSunSensorConfig { channel: noisy, ..Default::default() },
        stream(StreamKind::SunSensor),
    )
    .unwrap();
    let errs: Vec<f64> = (0..N).map(|k| css.measure(&sunlit(k)).value - 1.0).collect();
    assert_within_5_percent("coarse sun sensor", std_dev(&errs), sigma);

    let nadir = |k: usize| {
        let mut t = sunlit(k);
        t.position = Vector3::new(0.0, 0.0, -7.0e6);
        t.sun_position = Vector3::new(1.5e11, 0.0, 0.0);
        t
    };
    let mut es = EarthSensor::try_new(
        EarthSensorConfig { roll: noisy, pitch: noisy, period: 0.1, ..Default::default() },
        stream(StreamKind::EarthSensor),
    )
    .unwrap();
    let errs: Vec<f64> = (0..N).map(|k| es.measure(&nadir(k)).value.pitch).collect();
    assert_within_5_percent("earth sensor", std_dev(&errs), sigma);

    let mut tach = WheelTachometer::try_new(
        WheelTachometerConfig { channel: noisy, ..Default::default() },
        stream(StreamKind::Tachometer),
    )
    .unwrap();
    let errs: Vec<f64> = (0..N).map(|k| tach.measure(&truth(k, 0.1)).value - 150.0).collect();
    assert_within_5_percent("tachometer", std_dev(&errs), sigma);
}

#[test]
fn same_seed_is_bit_reproducible_and_another_seed_is_not() {
    let run = |seed: u64| -> Vec<u64> {
        let mut gyro =
            RateGyro::try_new(RateGyroConfig::default(), NoiseStream::new(seed, stream_id(StreamKind::Gyro, 0)))
                .unwrap();
        let mut st = StarTracker::try_new(
            StarTrackerConfig::default(),
            NoiseStream::new(seed, stream_id(StreamKind::StarTracker, 0)),
        )
        .unwrap();
        let mut out = Vec::new();
        for k in 0..1000 {
            let mut t = truth(k, 0.04);
            t.body_rate *= 0.1;
            t.position = Vector3::new(7.0e6, 0.0, 0.0);
            t.sun_position = Vector3::new(-1.5e11, 0.0, 0.0);
            t.moon_position = Vector3::new(0.0, -3.8e8, 0.0);
            t.attitude = UnitQuaternion::identity();
            out.extend(gyro.measure(&t).value.iter().map(|x| x.to_bits()));
            out.extend(st.measure(&t).value.coords.iter().map(|x| x.to_bits()));
        }
        out
    };
    assert_eq!(run(7), run(7));
    assert_ne!(run(7), run(8));
}
