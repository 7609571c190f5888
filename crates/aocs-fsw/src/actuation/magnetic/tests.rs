//! Magnetic control tests (Sidi §7.4).

use super::*;
use crate::error::Problem;

/// Earth dipole strength of the 1975 model [Wb·m] (Sidi §7.4.2).
const EARTH_DIPOLE: f64 = 7.96e15;
const EARTH_RADIUS: f64 = 6378.0e3;

fn control(axis: WheelAxis) -> MagneticControl {
    MagneticControl::try_new(MagneticControlConfig {
        wheel_axis: axis,
        max_dipole: 1e9,
        max_wheel_torque: 1e9,
        min_field: 1e-9,
    })
    .unwrap()
}

fn realised(cmd: &MagneticCommand, field: &Vector3, axis: WheelAxis) -> Vector3 {
    dipole_torque(&cmd.dipole, field) - axis.unit() * cmd.wheel_momentum_rate
}

#[test]
fn sidi_7_4_2_torque_of_100_am2_at_400_km_with_30_deg_field_angle() {
    // Equatorial dipole field |B| = m/R³ (Eq. 7.4.8 at λ = 0), at 30° from the dipole.
    let r = EARTH_RADIUS + 400.0e3;
    let b = EARTH_DIPOLE / (r * r * r);
    let angle = 30.0_f64.to_radians();
    let field = Vector3::new(b * angle.cos(), b * angle.sin(), 0.0);
    let torque = dipole_torque(&Vector3::new(100.0, 0.0, 0.0), &field);
    assert!((torque.norm() - 1.28e-3).abs() / 1.28e-3 < 0.01, "{}", torque.norm());
    assert!(torque.z > 0.0, "X dipole in a field with +Y component torques about +Z (M × B)");
}

#[test]
fn dipole_for_torque_loses_the_component_along_the_field() {
    let field = Vector3::new(2e-5, -1e-5, 3e-5);
    let t = Vector3::new(1e-3, 2e-3, -5e-4);
    let m = dipole_for_torque(&t, &field).unwrap();
    let along = field.normalize() * field.normalize().dot(&t);
    assert!((dipole_torque(&m, &field) - (t - along)).norm() < 1e-15);
    assert!(m.dot(&field).abs() < 1e-12 * m.norm() * field.norm());
    assert!(dipole_for_torque(&t, &Vector3::zeros()).is_none());
}

#[test]
fn sidi_eq_7_4_5_y_wheel_and_eq_7_4_6_z_wheel() {
    let b = Vector3::new(1.2e-5, -2.1e-5, 0.7e-5);
    let t = Vector3::new(2e-3, -1e-3, 3e-3);
    let cmd = control(WheelAxis::Y).step(&t, &b);
    // Eq. 7.4.5 as printed, the wheel term being the torque on the body.
    assert!((cmd.dipole.x - t.z / b.y).abs() < 1e-9);
    assert!((cmd.dipole.z + t.x / b.y).abs() < 1e-9);
    assert_eq!(cmd.dipole.y, 0.0);
    assert!((-cmd.wheel_momentum_rate - b.dot(&t) / b.y).abs() < 1e-15);
    assert!((realised(&cmd, &b, WheelAxis::Y) - t).norm() < 1e-15);
    let cmd = control(WheelAxis::Z).step(&t, &b);
    assert!((cmd.dipole.x + t.y / b.z).abs() < 1e-9);
    assert!((cmd.dipole.y - t.x / b.z).abs() < 1e-9);
    assert!(cmd.dipole.z.abs() < 1e-9);
    assert!((-cmd.wheel_momentum_rate - b.dot(&t) / b.z).abs() < 1e-15);
    let cmd = control(WheelAxis::X).step(&t, &b);
    assert!(cmd.dipole.x.abs() < 1e-9);
    assert!((realised(&cmd, &b, WheelAxis::X) - t).norm() < 1e-15);
}

#[test]
fn saturation_scales_all_channels_by_one_factor() {
    let mut c = MagneticControl::try_new(MagneticControlConfig {
        wheel_axis: WheelAxis::Y,
        max_dipole: 150.0,
        max_wheel_torque: 0.2,
        min_field: 1e-7,
    })
    .unwrap();
    let b = Vector3::new(1e-5, -2e-5, 0.5e-5);
    let t = Vector3::new(15e-3, -0.1, 3e-3);
    let unscaled = control(WheelAxis::Y).step(&t, &b);
    let cmd = c.step(&t, &b);
    assert!(cmd.scale < 1.0);
    assert!((cmd.dipole.amax() - 150.0).abs() < 1e-9);
    assert!((cmd.dipole - unscaled.dipole * cmd.scale).norm() < 1e-9);
    assert!((cmd.wheel_momentum_rate - unscaled.wheel_momentum_rate * cmd.scale).abs() < 1e-15);
    let r = realised(&cmd, &b, WheelAxis::Y);
    assert!(r.normalize().cross(&t.normalize()).norm() < 1e-12, "the rotation axis is kept");
}

#[test]
fn weak_field_switches_the_rods_off_and_bad_input_holds() {
    let mut c = control(WheelAxis::Y);
    let cmd = c.step(&Vector3::new(1e-3, 1e-3, 1e-3), &Vector3::new(1e-5, 1e-12, 0.0));
    assert!(cmd.field_too_weak && cmd.dipole == Vector3::zeros());
    assert_eq!(cmd.wheel_momentum_rate, -1e-3);
    let held = c.step(&Vector3::new(f64::NAN, 0.0, 0.0), &Vector3::new(1e-5, 2e-5, 0.0));
    assert!(held.input_invalid);
    assert_eq!(held.dipole, cmd.dipole);
    let bad =
        MagneticControlConfig { wheel_axis: WheelAxis::Y, max_dipole: -1.0, max_wheel_torque: 0.2, min_field: 1e-7 };
    assert_eq!(MagneticControl::try_new(bad).unwrap_err(), ConfigError::new("max_dipole", Problem::NotPositive));
}

#[test]
fn scale_to_limit_keeps_the_direction() {
    let (v, s) = scale_to_limit(&Vector3::new(300.0, -150.0, 30.0), 100.0);
    assert_eq!(s, 1.0 / 3.0);
    assert!((v - Vector3::new(100.0, -50.0, 10.0)).norm() < 1e-12);
    assert_eq!(scale_to_limit(&Vector3::new(1.0, 2.0, 3.0), 100.0).1, 1.0);
}
