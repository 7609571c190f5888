//! Reaction wheel motor model: torque and speed limits, friction, noise, failures.

use aocs_plant::actuators::{ReactionWheel, ReactionWheelConfig, WheelFailure};
use aocs_plant::rng::{NoiseStream, StreamKind, stream_id};

fn wheel(config: ReactionWheelConfig) -> ReactionWheel {
    ReactionWheel::try_new(config, NoiseStream::new(5, stream_id(StreamKind::Wheel, 0))).unwrap()
}

/// Integrates the rotor alone, J dω/dt = axial torque, for `seconds` with `command`.
fn spin(w: &mut ReactionWheel, j: f64, mut speed: f64, command: f64, seconds: f64, dt: f64) -> (f64, f64) {
    let mut max_speed = speed.abs();
    for _ in 0..(seconds / dt).round() as usize {
        speed += w.torque(command, speed).axial / j * dt;
        max_speed = max_speed.max(speed.abs());
    }
    (speed, max_speed)
}

#[test]
fn wheel_saturates_at_its_torque_limit() {
    let mut w = wheel(ReactionWheelConfig { coulomb_friction: 0.0, viscous_friction: 0.0, ..Default::default() });
    for command in [0.5, -3.0, 0.2000001] {
        let t = w.torque(command, 100.0);
        assert_eq!(t.motor, 0.2f64.copysign(command));
        assert!(t.saturated);
    }
    let t = w.torque(0.15, 100.0);
    assert_eq!(t.motor, 0.15);
    assert!(!t.saturated);
}

#[test]
fn wheel_saturates_at_its_speed_limit() {
    let cfg = ReactionWheelConfig::default();
    let mut w = wheel(cfg);
    let dt = 0.1;
    // From rest at full torque: 0.2 N m on 0.08 kg m^2 reaches 628 rad/s in about 250 s.
    let (speed, max_speed) = spin(&mut w, cfg.spin_inertia, 0.0, 1.0, 600.0, dt);
    let step = cfg.max_torque / cfg.spin_inertia * dt;
    assert!(max_speed <= cfg.max_speed + step, "{max_speed} vs {}", cfg.max_speed);
    assert!(speed > cfg.max_speed - step, "held at the limit: {speed}");
    assert!(w.torque(1.0, cfg.max_speed).saturated);
    // The limit blocks only further acceleration: braking works.
    let t = w.torque(-0.2, cfg.max_speed);
    assert_eq!(t.motor, -0.2);
    let (speed, _) = spin(&mut w, cfg.spin_inertia, -cfg.max_speed - 1.0, -1.0, 10.0, dt);
    assert!(speed >= -cfg.max_speed - 1.0, "negative direction too: {speed}");
}

#[test]
fn friction_is_viscous_plus_coulomb_and_off_wheel_coasts_down() {
    let cfg = ReactionWheelConfig::default();
    let mut w = wheel(cfg);
    let f = w.torque(0.0, 500.0);
    assert!((f.friction - (cfg.viscous_friction * 500.0 + cfg.coulomb_friction)).abs() < 1e-12);
    assert_eq!(f.axial, -f.friction);
    assert!(w.friction(0.0).abs() < 1e-18 && (w.friction(-500.0) + f.friction).abs() < 1e-15);
    w.set_failure(WheelFailure::Off);
    let t = w.torque(0.2, 300.0);
    assert_eq!(t.motor, 0.0);
    // Coast-down: dω/dt = -(Bω + T_C)/J, so the speed decays below its start.
    let (speed, _) = spin(&mut w, cfg.spin_inertia, 300.0, 0.2, 100.0, 0.1);
    let tau = cfg.spin_inertia / cfg.viscous_friction;
    let expected = (300.0 + cfg.coulomb_friction / cfg.viscous_friction) * (-100.0 / tau).exp()
        - cfg.coulomb_friction / cfg.viscous_friction;
    assert!((speed - expected).abs() < 0.05, "{speed} vs {expected}");
}

#[test]
fn stuck_wheel_stops_relative_to_the_body() {
    let cfg = ReactionWheelConfig { failure: WheelFailure::Stuck, ..Default::default() };
    let mut w = wheel(cfg);
    assert_eq!(w.failure(), WheelFailure::Stuck);
    let (speed, _) = spin(&mut w, cfg.spin_inertia, 400.0, 0.2, 10.0, 0.01);
    assert!(speed.abs() < 400.0 * (-9.0f64).exp(), "{speed}");
}

#[test]
fn torque_noise_statistics_over_1e5_samples() {
    let sigma = 1e-3;
    let mut w = wheel(ReactionWheelConfig {
        torque_noise: sigma,
        coulomb_friction: 0.0,
        viscous_friction: 0.0,
        ..Default::default()
    });
    let xs: Vec<f64> = (0..100_000).map(|_| w.torque(0.05, 10.0).motor - 0.05).collect();
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (xs.len() - 1) as f64).sqrt();
    println!("wheel torque noise: sample {sd:e} configured {sigma:e}");
    assert!((sd / sigma - 1.0).abs() < 0.05);
    assert!(mean.abs() < 5.0 * sigma / (xs.len() as f64).sqrt());
}

#[test]
fn wheel_is_reproducible_and_holds_on_non_finite_input() {
    let cfg = ReactionWheelConfig { torque_noise: 1e-3, ..Default::default() };
    let run = || {
        let mut w = wheel(cfg);
        (0..100).map(|k| w.torque(0.01 * k as f64, 10.0).axial.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(run(), run());
    let mut w = wheel(cfg);
    let good = w.torque(0.1, 10.0);
    let bad = w.torque(f64::NAN, 10.0);
    assert_eq!(bad.axial, good.axial);
    assert!(bad.saturated);
    assert!(
        ReactionWheel::try_new(
            ReactionWheelConfig { coulomb_friction: 0.3, ..Default::default() },
            NoiseStream::new(0, 0)
        )
        .is_err()
    );
}
