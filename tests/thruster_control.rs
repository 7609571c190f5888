//! Three-axis thruster control closed loop: quaternion law, the §9.2.2 selection on the
//! six-thruster set of Fig. 9.2.3, on-times applied to the plant's rigid body as they
//! fire (each sample split at the pulse ends).
//!
//! The minimum on-time leaves a dead band: pulses below half of it are dropped, so the
//! attitude settles within about `e_min = tp_min F Δ / (T_sam K)` (Eq. 9.4.15) per axis.

use aocs_fsw::Vector3;
use aocs_fsw::actuation::{MAX_THRUSTERS, Thruster, ThrusterSelection, ThrusterSetConfig};
use aocs_fsw::attitude::{EulerAngles, EulerSequence, Quaternion};
use aocs_fsw::laws::{ErrorLawConfig, FeedForward, LoopShape, PdGains, QuaternionLaw, RateInput};
use aocs_plant::dynamics::{RigidBody, RigidBodyConfig};
use nalgebra::{Matrix3, Vector3 as V3};

const SAMPLE: f64 = 0.5;
const MIN_ON: f64 = 0.02;
const FORCE: f64 = 2.0;

/// Fig. 9.2.3's pattern: Th1 -Y, Th2 +Y, Th3 (+X, -Z), Th4 (-X, -Z), Th5 (+X, +Z),
/// Th6 (-X, +Z), 1 m arms; positions and directions chosen so that `r × û` gives it.
fn fig_9_2_3() -> [Thruster; MAX_THRUSTERS] {
    let place = |position: V3<f64>, direction: V3<f64>| Thruster {
        position: Vector3::new(position.x, position.y, position.z),
        direction: Vector3::new(direction.x, direction.y, direction.z),
        force: FORCE,
    };
    let s = 0.5f64.sqrt();
    let mut set = [Thruster::default(); MAX_THRUSTERS];
    let thrusters = [
        place(V3::new(0.0, 0.0, 1.0), V3::new(-1.0, 0.0, 0.0)),
        place(V3::new(0.0, 0.0, 1.0), V3::new(1.0, 0.0, 0.0)),
        place(V3::new(s, 0.0, s), V3::new(0.0, -1.0, 0.0)),
        place(V3::new(s, 0.0, -s), V3::new(0.0, -1.0, 0.0)),
        place(V3::new(-s, 0.0, s), V3::new(0.0, -1.0, 0.0)),
        place(V3::new(-s, 0.0, -s), V3::new(0.0, -1.0, 0.0)),
    ];
    set.iter_mut().zip(thrusters).for_each(|(slot, t)| *slot = t);
    set
}

#[test]
fn fig_9_2_3_set_has_the_book_torque_pattern() {
    let set = fig_9_2_3();
    let sign = |v: f64| {
        if v.abs() < 1e-12 {
            0
        } else if v > 0.0 {
            1
        } else {
            -1
        }
    };
    let pattern: Vec<[i32; 3]> =
        set.iter().take(6).map(|t| t.torque_arm()).map(|a| [sign(a.x), sign(a.y), sign(a.z)]).collect();
    assert_eq!(pattern, vec![[0, -1, 0], [0, 1, 0], [1, 0, -1], [-1, 0, -1], [1, 0, 1], [-1, 0, 1]]);
}

#[test]
fn thruster_selection_holds_a_small_slew_within_the_minimum_impulse_dead_band() {
    let selection = ThrusterSelection::try_new(ThrusterSetConfig {
        count: 6,
        thrusters: fig_9_2_3(),
        sample_time: SAMPLE,
        min_on_time: MIN_ON,
    })
    .unwrap();
    let inertia = Vector3::new(1000.0, 500.0, 700.0);
    let gains = PdGains::design(&inertia, &LoopShape::uniform(0.2, 0.7)).unwrap();
    let mut law =
        QuaternionLaw::try_new(ErrorLawConfig { gains, inertia, feed_forward: FeedForward::None, torque_limit: None })
            .unwrap();
    let mut body = RigidBody::try_new(RigidBodyConfig {
        inertia: Matrix3::from_diagonal(&V3::new(1000.0, 500.0, 700.0)),
        ..RigidBodyConfig::default()
    })
    .unwrap();
    let d = 1f64.to_radians();
    let target = EulerAngles::new(2.0 * d, -1.5 * d, 1.0 * d).dcm(EulerSequence::S321).to_quaternion();
    let torques: Vec<V3<f64>> =
        fig_9_2_3().iter().take(6).map(|t| t.torque()).map(|v| V3::new(v.x, v.y, v.z)).collect();
    let mut fired = 0.0;
    for _ in 0..(300.0 / SAMPLE) as usize {
        let q = Quaternion { q: body.quaternion() };
        let w = body.body_rate();
        let torque = law.step(&q, &target, &RateInput::inertial(Vector3::new(w.x, w.y, w.z))).torque;
        let on = selection.step(&torque).on_time;
        // Split the sample at each pulse end; between ends the firing set is constant.
        let mut ends: Vec<f64> = on.iter().take(6).copied().filter(|t| *t > 0.0).chain([SAMPLE]).collect();
        ends.sort_by(f64::total_cmp);
        let mut t = 0.0;
        for end in ends {
            if end > t {
                let applied =
                    torques.iter().zip(on.iter()).filter(|(_, o)| **o > t).fold(V3::zeros(), |a, (tq, _)| a + tq);
                body.step(end - t, &[], &applied);
                t = end;
            }
        }
        fired += on.iter().sum::<f64>();
    }
    let q = Quaternion { q: body.quaternion() };
    let error = q.error_to(&target).angle();
    // Dead band per axis from the dropped pulses (< tp_min / 2) on the weakest axis (K_y = 20 N·m/rad).
    let e_min = 0.5 * MIN_ON * FORCE / (SAMPLE * gains.k.min());
    println!(
        "thrusters: final error {:.4} deg (dead band ≈ {:.4} deg per axis), total on-time {fired:.1} s",
        error.to_degrees(),
        e_min.to_degrees()
    );
    assert!(error < 3.0 * e_min, "{} rad", error);
    assert!(body.body_rate().norm() < 1e-3);
}
