//! Sidi §7.3.5 closed loop: four skewed wheels (Fig. 7.3.5, β = 30°), quaternion law,
//! null-space momentum management, against the plant's rigid body with wheels.
//!
//! Set-up of the issue (the book gives neither β nor ωn): I = diag(1000, 500, 700) kg·m²,
//! wheel inertia 0.1 kg·m², plant wheels clipping at 0.5 N·m each, ωn = 1 rad/s, ξ = 1,
//! steps (φ, θ, ψ) = (-5°, 2°, 1°) (3-2-1 sequence) from rest in an inertial reference.

use aocs_fsw::Vector3;
use aocs_fsw::actuation::{MAX_WHEELS, WheelDistribution, WheelSaturation, WheelSetConfig};
use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_fsw::laws::{ErrorLawConfig, FeedForward, LoopShape, PdGains, QuaternionLaw, RateInput};
use aocs_fsw::momentum::{NullSpaceConfig, NullSpaceManager, NullSpaceTarget};
use aocs_plant::dynamics::{RigidBody, RigidBodyConfig, WheelConfig};
use nalgebra::{Matrix3, Vector3 as V3};

const WHEEL_INERTIA: f64 = 0.1;
const WHEEL_LIMIT: f64 = 0.5;
/// FSW and plant step [s].
const DT: f64 = 0.05;
/// Simulated span [s].
const DURATION: f64 = 150.0;
/// Book gain K of Eqs. 7.3.30-7.3.31 (momentum feedback): decay rate g = 4K.
const BOOK_K: f64 = 0.2;

struct Outcome {
    /// ‖P h‖ at 60 s [N·m·s].
    null_at_60: f64,
    /// ‖P h‖ at the end [N·m·s].
    null_final: f64,
    /// Largest ‖P h‖ seen [N·m·s].
    null_max: f64,
    final_attitude: Quaternion,
    target: Quaternion,
}

fn run(saturation: WheelSaturation, managed: bool) -> Outcome {
    let mut set = WheelSetConfig::pyramid(30f64.to_radians(), WHEEL_LIMIT);
    set.saturation = saturation;
    let mut wheels = WheelDistribution::try_new(set).unwrap();
    let manager = NullSpaceManager::try_new(
        NullSpaceConfig {
            gain: 4.0 * BOOK_K,
            wheel_inertia: [WHEEL_INERTIA; MAX_WHEELS],
            target: NullSpaceTarget::Zero,
        },
        &wheels,
    )
    .unwrap();
    let inertia = Vector3::new(1000.0, 500.0, 700.0);
    let gains = PdGains::design(&inertia, &LoopShape::uniform(1.0, 1.0)).unwrap();
    let mut law =
        QuaternionLaw::try_new(ErrorLawConfig { gains, inertia, feed_forward: FeedForward::None, torque_limit: None })
            .unwrap();
    let plant_wheels = set.axes.iter().take(4).map(|a| WheelConfig {
        axis_body: V3::new(a.x, a.y, a.z),
        spin_inertia: WHEEL_INERTIA,
        initial_speed: 0.0,
        max_motor_torque: Some(WHEEL_LIMIT),
    });
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia: Matrix3::from_diagonal(&V3::new(1000.0, 500.0, 700.0)),
        wheels: plant_wheels.collect(),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let d = 1f64.to_radians();
    let target = EulerAngles::new(-5.0 * d, 2.0 * d, 1.0 * d).dcm(EulerSequence::S321).to_quaternion();
    let (mut null_at_60, mut null_max) = (f64::NAN, 0.0_f64);
    let steps = (DURATION / DT).round() as usize;
    for k in 0..steps {
        let speeds: [f64; MAX_WHEELS] = core::array::from_fn(|i| body.wheel_speeds().get(i).copied().unwrap_or(0.0));
        let momenta = speeds.map(|w| WHEEL_INERTIA * w);
        let null = wheels.null_space_component(&momenta).iter().map(|x| x * x).sum::<f64>().sqrt();
        null_max = null_max.max(null);
        if k == (60.0 / DT).round() as usize {
            null_at_60 = null;
        }
        let q = Quaternion { q: body.quaternion() };
        let rate = body.body_rate();
        let torque = law.step(&q, &target, &RateInput::inertial(Vector3::new(rate.x, rate.y, rate.z))).torque;
        let extra = if managed { manager.step(&wheels, &speeds).momentum_rate } else { [0.0; MAX_WHEELS] };
        let command = wheels.step_managed(&torque, &extra);
        body.step(DT, command.momentum_rate.get(..4).unwrap(), &V3::zeros());
    }
    let momenta: [f64; MAX_WHEELS] =
        core::array::from_fn(|i| WHEEL_INERTIA * body.wheel_speeds().get(i).copied().unwrap_or(0.0));
    let null_final = wheels.null_space_component(&momenta).iter().map(|x| x * x).sum::<f64>().sqrt();
    Outcome { null_at_60, null_final, null_max, final_attitude: Quaternion { q: body.quaternion() }, target }
}

#[test]
fn sidi_7_3_5_per_wheel_clipping_loads_the_null_space() {
    let clipped = run(WheelSaturation::ClipEach, false);
    println!(
        "clipped, unmanaged: ‖P h‖ = {:.4} N·m·s (book Δh_w = n·h = 1.93, i.e. ‖P h‖ = 0.965)",
        clipped.null_final
    );
    assert!(clipped.null_final > 0.5, "{}", clipped.null_final);
    assert!(clipped.final_attitude.error_to(&clipped.target).angle() < 1e-6);
}

#[test]
fn sidi_7_3_5_whole_vector_scaling_keeps_the_null_space_empty() {
    let scaled = run(WheelSaturation::ScaleVector, false);
    println!("scaled: max ‖P h‖ = {:.3e} N·m·s", scaled.null_max);
    assert!(scaled.null_max < 1e-9, "{}", scaled.null_max);
    assert!(scaled.final_attitude.error_to(&scaled.target).angle() < 1e-6);
}

#[test]
fn sidi_7_3_5_null_space_management_empties_it_without_disturbing_the_attitude() {
    let unmanaged = run(WheelSaturation::ClipEach, false);
    let managed = run(WheelSaturation::ClipEach, true);
    println!(
        "managed (K = {BOOK_K}): ‖P h‖ at 60 s = {:.3e}, final {:.3e}; unmanaged final {:.4} N·m·s",
        managed.null_at_60, managed.null_final, unmanaged.null_final
    );
    assert!(managed.null_at_60 < 0.01 * unmanaged.null_final, "{} vs {}", managed.null_at_60, unmanaged.null_final);
    let difference = managed.final_attitude.error_to(&unmanaged.final_attitude).angle();
    println!("final attitude difference managed vs unmanaged: {difference:.3e} rad");
    assert!(difference < 1e-6);
}
