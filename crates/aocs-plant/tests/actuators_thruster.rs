//! Thrusters, magnetic torquers and the apogee boost motor (Sidi App. C).

use aocs_plant::actuators::{
    ApogeeMotor, ApogeeMotorConfig, MagneticTorquer, MagneticTorquerConfig, MotorKind, Thruster, ThrusterConfig,
    ThrusterFailure,
};
use aocs_plant::orbit::rocket_delta_v;
use nalgebra::Vector3;

#[test]
fn on_time_below_the_minimum_gives_no_impulse() {
    let mut t = Thruster::try_new(ThrusterConfig { min_on_time: 0.02, ..Default::default() }).unwrap();
    let p = t.fire(0.0199, 0.1);
    assert_eq!(p.on_time, 0.0);
    assert_eq!(p.impulse, Vector3::zeros());
    assert_eq!(p.propellant, 0.0);
    assert_eq!(t.pulses(), 0);
    let p = t.fire(0.02, 0.1);
    assert!((p.on_time - 0.02).abs() < 1e-15);
    assert!((p.impulse.norm() - 0.2).abs() < 1e-12);
    assert_eq!(t.pulses(), 1);
}

#[test]
fn on_time_is_quantised_and_clipped_to_the_step() {
    let mut t =
        Thruster::try_new(ThrusterConfig { on_time_quantum: 0.005, min_on_time: 0.01, ..Default::default() }).unwrap();
    assert!((t.actual_on_time(0.0237, 0.1) - 0.020).abs() < 1e-15);
    assert!((t.actual_on_time(0.025, 0.1) - 0.025).abs() < 1e-15);
    assert_eq!(t.actual_on_time(0.5, 0.1), 0.1);
    assert_eq!(t.actual_on_time(-1.0, 0.1), 0.0);
    assert_eq!(t.actual_on_time(f64::NAN, 0.1), 0.0);
    let p = t.fire(0.05, 0.1);
    assert!((p.force.norm() - 10.0 * 0.05 / 0.1).abs() < 1e-12, "mean force over the step");
}

#[test]
fn propellant_follows_isp_and_torque_is_r_cross_f() {
    let cfg = ThrusterConfig {
        position: Vector3::new(1.0, 0.5, -0.2),
        direction: Vector3::new(0.0, 2.0, 0.0),
        force: 22.0,
        isp: 300.0,
        g0: 9.81,
        ..Default::default()
    };
    let mut t = Thruster::try_new(cfg).unwrap();
    let p = t.fire(1.0, 1.0);
    assert!((p.propellant - 22.0 / (9.81 * 300.0)).abs() < 1e-15, "dm = F t/(g Isp)");
    let cm = Vector3::new(0.0, 0.0, 0.1);
    let expected = (cfg.position - cm).cross(&Vector3::new(0.0, 22.0, 0.0));
    assert!((p.torque_about(&cm) - expected).norm() < 1e-12);
}

#[test]
fn sidi_appendix_c_800000_ns_of_chemical_impulse_needs_286_kg_at_285_s() {
    // L9268-9276: 800,000 N s total impulse at Isp 285 s needs 286 kg of propellant.
    let mut t = Thruster::try_new(ThrusterConfig { force: 400.0, isp: 285.0, g0: 9.81, ..Default::default() }).unwrap();
    for _ in 0..2000 {
        t.fire(1.0, 1.0);
    }
    assert!((t.total_impulse() - 800_000.0).abs() < 1e-6);
    assert!((t.total_propellant() - 286.1).abs() < 0.05, "{}", t.total_propellant());
}

#[test]
fn misalignment_tilts_the_thrust_direction() {
    let tilt = 0.01;
    let t =
        Thruster::try_new(ThrusterConfig { misalignment: Vector3::new(0.0, 0.0, tilt), ..Default::default() }).unwrap();
    assert!((t.direction().angle(&Vector3::x()) - tilt).abs() < 1e-12);
    assert!((t.direction().norm() - 1.0).abs() < 1e-15);
}

#[test]
fn stuck_on_and_stuck_off() {
    let mut t = Thruster::try_new(ThrusterConfig { failure: ThrusterFailure::StuckOn, ..Default::default() }).unwrap();
    assert_eq!(t.fire(0.0, 0.1).on_time, 0.1);
    t.set_failure(ThrusterFailure::StuckOff);
    assert_eq!(t.fire(0.1, 0.1).on_time, 0.0);
    t.set_failure(ThrusterFailure::Nominal);
    assert!((t.fire(0.05, 0.1).on_time - 0.05).abs() < 1e-15);
    assert!(Thruster::try_new(ThrusterConfig { direction: Vector3::zeros(), ..Default::default() }).is_err());
}

#[test]
fn torquer_is_linear_then_saturates_smoothly_with_its_residual() {
    let rod = MagneticTorquer::try_new(MagneticTorquerConfig::default()).unwrap();
    assert_eq!(rod.rod_dipole(50.0), 50.0);
    assert_eq!(rod.rod_dipole(-110.0), -110.0);
    let mut last = 0.0;
    for k in 0..=1000 {
        let m = rod.rod_dipole(k as f64);
        assert!(m >= last && m <= 130.0, "monotonic and not above saturation");
        last = m;
    }
    assert!((rod.rod_dipole(110.0 + 1e-6) - (110.0 + 1e-6)).abs() < 1e-9, "slope 1 at the linear limit");
    assert!(rod.rod_dipole(1e4) > 129.9);
    assert_eq!(rod.dipole(0.0), Vector3::x(), "residual dipole 1 A m^2 (TR100CFR)");
    assert_eq!(rod.rod_dipole(f64::NAN), 0.0);
}

#[test]
fn sidi_appendix_c_100_am2_torquer_gives_2_56e_3_nm_at_400_km() {
    // L9576: 100 A m^2 perpendicular to B = m/R^3 (m = 7.96e15 Wb m) at 400 km.
    let rod =
        MagneticTorquer::try_new(MagneticTorquerConfig { residual_dipole: Vector3::zeros(), ..Default::default() })
            .unwrap();
    let field = |r: f64| Vector3::new(0.0, 7.96e15 / r.powi(3), 0.0);
    let torque = rod.dipole(100.0).cross(&field(6_378.14e3 + 400e3));
    assert!((torque.norm() - 2.56e-3).abs() / 2.56e-3 < 0.005, "{}", torque.norm());
    // GEO: 10.62e-6 N m at 42,164 km (the printed 10.46e-6 uses R = 42,378 km, notes T52).
    let geo = rod.dipole(100.0).cross(&field(42_164e3)).norm();
    assert!((geo - 10.62e-6).abs() / 10.62e-6 < 0.005, "{geo}");
}

#[test]
fn solid_apogee_motor_burns_to_depletion_and_delivers_the_rocket_equation_dv() {
    // Ex. 3.4.1 Kourou combined burn: 2,000 kg, Isp 300 s (g = 9.81), 799.4 kg of propellant
    // give 1,501.85 m/s.
    let (m0, propellant) = (2000.0, 799.383);
    let mut motor = ApogeeMotor::try_new(ApogeeMotorConfig {
        thrust: 30_000.0,
        isp: 300.0,
        g0: 9.81,
        propellant,
        kind: MotorKind::Solid,
    })
    .unwrap();
    let (dt, mut mass, mut dv, mut burn) = (0.01, m0, 0.0, 0.0);
    for k in 0..20_000 {
        let out = motor.step(k == 0, dt);
        // Midpoint rule over the step's burn.
        dv += out.impulse / (mass - 0.5 * out.propellant);
        mass -= out.propellant;
        burn += out.burn_time;
    }
    let expected_burn = propellant * 9.81 * 300.0 / 30_000.0;
    assert!((burn - expected_burn).abs() < 1e-9, "burn time {burn} vs {expected_burn}");
    assert!(motor.remaining_propellant().abs() < 1e-9);
    assert!((dv - rocket_delta_v(m0, m0 - propellant, 300.0, 9.81)).abs() < 0.01);
    assert!((dv - 1_501.85).abs() / 1_501.85 < 0.005, "{dv}");
}

#[test]
fn liquid_apogee_engine_fires_only_while_commanded() {
    let mut motor = ApogeeMotor::try_new(ApogeeMotorConfig {
        thrust: 490.0,
        isp: 320.0,
        g0: 9.80665,
        propellant: 10.0,
        kind: MotorKind::Liquid,
    })
    .unwrap();
    let on = motor.step(true, 1.0);
    assert!((on.impulse - 490.0).abs() < 1e-12);
    assert_eq!(motor.step(false, 1.0).impulse, 0.0);
    let mut solid = ApogeeMotor::try_new(ApogeeMotorConfig {
        thrust: 490.0,
        isp: 290.0,
        g0: 9.80665,
        propellant: 10.0,
        kind: MotorKind::Solid,
    })
    .unwrap();
    solid.step(true, 1.0);
    assert!(solid.step(false, 1.0).impulse > 0.0, "a solid motor cannot be stopped");
}
