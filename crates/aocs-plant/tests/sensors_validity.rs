//! Sensor validity: eclipse, field of view, exclusion angles, range, update period and
//! non-finite truth; the geometry of the noise-free outputs.

use aocs_plant::eclipse::{ShadowModel, illumination};
use aocs_plant::ephemeris::{AU, SUN_RADIUS};
use aocs_plant::orbit::{OrbitState, propagate_two_body};
use aocs_plant::rng::NoiseStream;
use aocs_plant::sensors::{
    ChannelConfig, CoarseSunSensor, CoarseSunSensorConfig, EarthSensor, EarthSensorConfig, FineSunSensor,
    FineSunSensorConfig, Magnetometer, MagnetometerConfig, RateGyro, RateGyroConfig, SensorTruth, StarTracker,
    StarTrackerConfig, WheelTachometer, WheelTachometerConfig,
};
use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use std::f64::consts::{FRAC_PI_2, PI};

const MU: f64 = 3.986e14;
const RE: f64 = 6_378_137.0;

fn noise() -> NoiseStream {
    NoiseStream::new(1, 1)
}

fn ideal_fss(period: f64) -> FineSunSensor {
    FineSunSensor::try_new(FineSunSensorConfig { channel: ChannelConfig::IDEAL, period, ..Default::default() }, noise())
        .unwrap()
}

/// First time [s] the sun sensor reports invalid on a circular orbit of radius r with the
/// sun at beta from the orbit plane, starting at the point nearest the sun.
fn first_invalid(model: ShadowModel, r: f64, beta: f64, dt: f64) -> f64 {
    let sun = Vector3::new(AU, 0.0, 0.0);
    let p = Vector3::new(beta.cos(), 0.0, beta.sin());
    let start = OrbitState::new(r * p, (MU / r).sqrt() * Vector3::y());
    // Body +Z toward the sun (inertial +X): a +90 deg turn about Y.
    let attitude = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2);
    let mut css = CoarseSunSensor::try_new(
        CoarseSunSensorConfig { channel: ChannelConfig::IDEAL, ..Default::default() },
        noise(),
    )
    .unwrap();
    let mut fss = ideal_fss(0.0);
    for k in 0..20_000 {
        let t = k as f64 * dt;
        let s = propagate_two_body(&start, t, MU).unwrap();
        let truth = SensorTruth {
            time: t,
            attitude,
            position: s.position,
            sun_position: sun,
            illumination: illumination(model, &s.position, &sun, RE),
            earth_radius: RE,
            ..SensorTruth::default()
        };
        let (fine, coarse) = (fss.measure(&truth), css.measure(&truth));
        assert_eq!(fine.valid, coarse.valid, "both sun sensors agree at t = {t}");
        if !fine.valid {
            assert_eq!(coarse.value, 0.0, "a coarse sensor in eclipse sees nothing");
            return t;
        }
    }
    panic!("no eclipse");
}

#[test]
fn sun_sensors_go_invalid_at_the_geometric_eclipse_entry_of_a_circular_leo() {
    let (r, dt): (f64, f64) = (7_000e3, 1.0);
    let n = (MU / r.powi(3)).sqrt();
    for beta_deg in [0.0f64, 30.0, 55.0] {
        let beta = beta_deg.to_radians();
        // Cylinder: entry where cos u = -sqrt(1 - (R/r)^2)/cos(beta).
        let u = (-(1.0 - (RE / r).powi(2)).sqrt() / beta.cos()).acos();
        let predicted = u / n;
        let t = first_invalid(ShadowModel::Cylindrical, r, beta, dt);
        println!("beta {beta_deg}: cylindrical entry {t} s, predicted {predicted} s");
        assert!(t >= predicted && t < predicted + dt, "beta {beta_deg}: {t} vs {predicted}");

        // Cone: the half-lit instant lies between penumbra entry (discs touching,
        // c = a + b) and umbra entry (c = b - a), c = acos(-cos u cos beta).
        let (a, b) = ((SUN_RADIUS / AU).asin(), (RE / r).asin());
        let u_pen = (-(a + b).cos() / beta.cos()).acos();
        let u_umb = (-(b - a).cos() / beta.cos()).acos();
        let t = first_invalid(ShadowModel::Conical, r, beta, dt);
        println!("beta {beta_deg}: conical half-lit {t} s within [{}, {}] s", u_pen / n, u_umb / n);
        assert!(t >= u_pen / n && t < u_umb / n + dt);
    }
}

#[test]
fn fine_sun_sensor_angles_and_field_of_view() {
    let mut fss = ideal_fss(0.0);
    let (alpha, beta) = (0.3f64, -0.2f64);
    // Sun direction with tan(alpha) = s_x/s_z and tan(beta) = s_y/s_z.
    let s = Vector3::new(alpha.tan(), beta.tan(), 1.0).normalize();
    let truth = SensorTruth { position: Vector3::zeros(), sun_position: s * AU, ..SensorTruth::default() };
    let r = fss.measure(&truth);
    assert!(r.valid);
    assert!((r.value.alpha - alpha).abs() < 1e-12 && (r.value.beta - beta).abs() < 1e-12);
    let outside = Vector3::new(40f64.to_radians().tan(), 0.0, 1.0).normalize();
    let t2 =
        SensorTruth { time: 1.0, sun_position: outside * AU, position: Vector3::zeros(), ..SensorTruth::default() };
    let r2 = fss.measure(&t2);
    assert!(!r2.valid, "outside the 32 deg field");
    assert_eq!(r2.value, r.value, "holds the last angles");
    let behind = SensorTruth { time: 2.0, sun_position: -s * AU, position: Vector3::zeros(), ..SensorTruth::default() };
    assert!(!fss.measure(&behind).valid);
}

#[test]
fn coarse_sun_sensor_follows_the_cosine_law() {
    let mut css = CoarseSunSensor::try_new(
        CoarseSunSensorConfig { channel: ChannelConfig::IDEAL, ..Default::default() },
        noise(),
    )
    .unwrap();
    for (k, deg) in [0.0f64, 30.0, 60.0, 84.0].into_iter().enumerate() {
        let a = deg.to_radians();
        let truth = SensorTruth {
            time: k as f64,
            position: Vector3::zeros(),
            sun_position: AU * Vector3::new(a.sin(), 0.0, a.cos()),
            illumination: 0.8,
            ..SensorTruth::default()
        };
        let r = css.measure(&truth);
        assert!(r.valid);
        assert!((r.value - 0.8 * a.cos()).abs() < 1e-12, "Eq. B.3.1 at {deg} deg");
    }
    let truth = SensorTruth {
        time: 9.0,
        position: Vector3::zeros(),
        sun_position: AU * Vector3::x(),
        ..SensorTruth::default()
    };
    assert!(!css.measure(&truth).valid, "90 deg is outside the 85 deg field");
}

/// Attitude of B relative to I for 3-2-1 angles (yaw, pitch, roll) relative to the orbit
/// frame R of a spacecraft on the +X_I axis moving along +Y_I: Z_R = -X_I (nadir),
/// X_R = +Y_I, Y_R = -Z_I.
fn attitude_from_orbit_angles(yaw: f64, pitch: f64, roll: f64) -> UnitQuaternion<f64> {
    let inertial_from_ref: Rotation3<f64> =
        Rotation3::from_basis_unchecked(&[Vector3::y(), -Vector3::z(), -Vector3::x()]);
    assert!((inertial_from_ref.matrix().determinant() - 1.0).abs() < 1e-15);
    // A_321 = A_roll A_pitch A_yaw maps R to B, so B relative to R is its transpose.
    let ref_from_body = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), pitch)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), roll);
    UnitQuaternion::from_rotation_matrix(&(inertial_from_ref * ref_from_body))
}

#[test]
fn earth_sensor_reads_roll_and_pitch_for_any_yaw_and_flags_blinding() {
    let cfg = EarthSensorConfig {
        roll: ChannelConfig::IDEAL,
        pitch: ChannelConfig::IDEAL,
        period: 0.0,
        ..Default::default()
    };
    let mut es = EarthSensor::try_new(cfg, noise()).unwrap();
    let base = SensorTruth {
        position: Vector3::new(7.0e6, 0.0, 0.0),
        sun_position: Vector3::new(0.0, 0.0, AU),
        moon_position: Vector3::new(0.0, 0.0, -3.8e8),
        ..SensorTruth::default()
    };
    for (k, (yaw, pitch, roll)) in [(0.0, 0.05, -0.03), (1.2, -0.1, 0.08), (-2.5, 0.2, 0.15)].into_iter().enumerate() {
        let truth =
            SensorTruth { time: k as f64, attitude: attitude_from_orbit_angles(yaw, pitch, roll), ..base.clone() };
        let r = es.measure(&truth);
        assert!(r.valid);
        assert!((r.value.roll - roll).abs() < 1e-12, "roll {} vs {roll}", r.value.roll);
        assert!((r.value.pitch - pitch).abs() < 1e-12, "pitch {} vs {pitch}", r.value.pitch);
    }
    let tilted = SensorTruth { time: 10.0, attitude: attitude_from_orbit_angles(0.0, 0.0, 0.4), ..base.clone() };
    assert!(!es.measure(&tilted).valid, "roll beyond 15 deg");
    // Sun on the limb: 65.7 deg from nadir at 7,000 km (earth radius asin(R/r)).
    let limb = (RE / 7.0e6).asin();
    let sun = Vector3::new(-limb.cos(), limb.sin(), 0.0) * AU;
    let blinded =
        SensorTruth { time: 11.0, attitude: attitude_from_orbit_angles(0.0, 0.0, 0.0), sun_position: sun, ..base };
    assert!(!es.measure(&blinded).valid, "sun on the horizon");
}

#[test]
fn star_tracker_exclusion_by_sun_earth_moon_and_rate() {
    let mut st = StarTracker::try_new(StarTrackerConfig::default(), noise()).unwrap();
    let clear = SensorTruth {
        position: Vector3::new(7.0e6, 0.0, 0.0),
        sun_position: Vector3::new(0.0, -AU, 0.0),
        moon_position: Vector3::new(0.0, 3.8e8, -3.8e8),
        ..SensorTruth::default()
    };
    // Boresight +Z_B = +Z_I: 90 deg from nadir, 25.7 deg beyond the limb at 7,000 km.
    let r = st.measure(&clear);
    assert!(r.valid);
    assert!(r.value.angle_to(&clear.attitude) < 1e-3);
    let cases = [
        ("sun", SensorTruth { sun_position: AU * Vector3::new(0.0, 0.6, 0.8), ..clear.clone() }),
        ("moon", SensorTruth { moon_position: 3.8e8 * Vector3::new(0.1, 0.0, 1.0), ..clear.clone() }),
        ("earth limb", SensorTruth { position: Vector3::new(4.0e6, 0.0, -4.0e6), ..clear.clone() }),
        ("rate", SensorTruth { body_rate: Vector3::new(0.0, 0.03, 0.0), ..clear.clone() }),
    ];
    for (k, (name, mut truth)) in cases.into_iter().enumerate() {
        truth.time = 1.0 + k as f64;
        let r = st.measure(&truth);
        assert!(!r.valid, "{name} should exclude");
    }
}

#[test]
fn sensors_hold_between_samples_and_on_non_finite_truth() {
    let mut gyro = RateGyro::try_new(RateGyroConfig { period: 0.1, ..Default::default() }, noise()).unwrap();
    let mut truth = SensorTruth { body_rate: Vector3::new(0.01, 0.0, 0.0), ..SensorTruth::default() };
    let first = gyro.measure(&truth);
    truth.time = 0.05;
    truth.body_rate.x = 0.02;
    assert_eq!(gyro.measure(&truth), first, "held inside the period");
    truth.time = 0.1;
    let second = gyro.measure(&truth);
    assert!((second.value.x - 0.02).abs() < 1e-3 && second.time == 0.1);
    truth.time = 0.2;
    truth.body_rate.y = f64::NAN;
    let bad = gyro.measure(&truth);
    assert!(!bad.valid && bad.value == second.value && bad.time == 0.2);
    truth.time = 0.3;
    truth.body_rate.y = 1.0;
    assert!(!gyro.measure(&truth).valid, "beyond the 15 deg/s range");

    let mut mag = Magnetometer::try_new(MagnetometerConfig::default(), noise()).unwrap();
    let field = SensorTruth { magnetic_field: Vector3::new(1e-4, 0.0, 0.0), ..SensorTruth::default() };
    let r = mag.measure(&field);
    assert!(!r.valid && (r.value.x - 65e-6).abs() < 1e-15, "magnetometer clips at its range");

    let mut tach = WheelTachometer::try_new(WheelTachometerConfig { wheel: 2, ..Default::default() }, noise()).unwrap();
    let wheels = SensorTruth { wheel_speeds: vec![1.0, 2.0], ..SensorTruth::default() };
    assert!(!tach.measure(&wheels).valid, "no wheel 2");
    let wheels = SensorTruth { time: 1.0, wheel_speeds: vec![1.0, 2.0, 100.0], ..SensorTruth::default() };
    let r = tach.measure(&wheels);
    let lsb = 2.0 * PI / 6.4;
    assert!(r.valid && (r.value / lsb - (r.value / lsb).round()).abs() < 1e-9 && (r.value - 100.0).abs() <= lsb / 2.0);
}

#[test]
fn sensor_configs_are_validated() {
    let bad = RateGyroConfig { period: 0.0, ..Default::default() };
    assert_eq!(RateGyro::try_new(bad, noise()).unwrap_err().parameter, "period");
    let bad = FineSunSensorConfig { field_of_view: 2.0, ..Default::default() };
    assert_eq!(FineSunSensor::try_new(bad, noise()).unwrap_err().parameter, "field_of_view");
    let bad = CoarseSunSensorConfig { normal: Vector3::zeros(), ..Default::default() };
    assert_eq!(CoarseSunSensor::try_new(bad, noise()).unwrap_err().parameter, "normal");
    let bad = StarTrackerConfig { cross_boresight_noise: -1.0, ..Default::default() };
    assert_eq!(StarTracker::try_new(bad, noise()).unwrap_err().parameter, "cross_boresight_noise");
    let bad = MagnetometerConfig {
        axes: [ChannelConfig { noise: f64::NAN, ..ChannelConfig::IDEAL }; 3],
        ..Default::default()
    };
    assert_eq!(Magnetometer::try_new(bad, noise()).unwrap_err().parameter, "noise");
}
