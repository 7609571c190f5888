//! Thruster geometry and selection tests (Sidi §9.2).

use super::*;
use proptest::prelude::*;

#[test]
fn sidi_fig_9_2_2_thruster_6_torque_arms() {
    let t = Thruster {
        position: Vector3::new(-1.0, -1.0, 0.5),
        direction: thrust_direction(20f64.to_radians(), 0.0),
        force: 1.0,
    };
    let arm = t.torque_arm();
    let book = Vector3::new(-0.1710, 0.4698, 0.5977);
    assert!((arm - book).amax() < 1e-4, "{arm}");
    // Eq. 9.2.3 written out, for a skewed azimuth as well.
    for beta in [0.0_f64, 0.5, -1.0] {
        let (a, r) = (20f64.to_radians(), t.position);
        let eq = Vector3::new(
            r.y * beta.sin() * a.cos() - r.z * a.sin(),
            r.z * a.cos() * beta.cos() - r.x * a.cos() * beta.sin(),
            r.x * a.sin() - r.y * a.cos() * beta.cos(),
        );
        let th = Thruster { direction: thrust_direction(a, beta), ..t };
        assert!((th.torque_arm() - eq).norm() < 1e-15);
    }
}

/// The six thrusters of Fig. 9.2.3 with equal arms 1 m and 10 N: Th1 -Y, Th2 +Y,
/// Th3 (+X, -Z), Th4 (-X, -Z), Th5 (+X, +Z), Th6 (-X, +Z).
fn fig_9_2_3(min_on_time: f64) -> ThrusterSelection {
    let mut thrusters = [Thruster::default(); MAX_THRUSTERS];
    // A thruster at r with direction d gives r × d; pick r, d to produce each torque pattern.
    let make = |torque: Vector3| {
        // r = d × τ / |d|² with d ⊥ τ gives r × d = τ.
        let d = if torque.x.abs() + torque.z.abs() > 0.0 { Vector3::y() } else { Vector3::x() };
        let d = (d - torque.normalize() * torque.normalize().dot(&d)).normalize();
        Thruster { position: d.cross(&torque), direction: d, force: 10.0 }
    };
    let patterns = [
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(1.0, 0.0, -1.0),
        Vector3::new(-1.0, 0.0, -1.0),
        Vector3::new(1.0, 0.0, 1.0),
        Vector3::new(-1.0, 0.0, 1.0),
    ];
    for (slot, p) in thrusters.iter_mut().zip(patterns) {
        *slot = make(p);
    }
    ThrusterSelection::try_new(ThrusterSetConfig { count: 6, thrusters, sample_time: 0.5, min_on_time }).unwrap()
}

#[test]
fn sidi_9_2_2_algorithm_check_cases() {
    let s = fig_9_2_3(0.0);
    let g = 10.0; // G_x = G_z = F Δ per axis [N·m]
    let t_sam = 0.5;
    // T̂x = 1, T̂z = 0 -> TT3 = TT5 = 1/2 (the on-fractions of Eq. 9.2.7 after netting).
    let c = s.step(&Vector3::new(g, 0.0, 0.0));
    let frac: [f64; 6] = core::array::from_fn(|i| c.on_time[i] / t_sam);
    for (i, expect) in [0.0, 0.0, 0.5, 0.0, 0.5, 0.0].iter().enumerate() {
        assert!((frac[i] - expect).abs() < 1e-12, "TT{} = {}", i + 1, frac[i]);
    }
    // T̂x = 0, T̂z = 1 -> TT5 = TT6 = 1/2; T̂x = T̂z = 1 -> TT5 = 1.
    let c = s.step(&Vector3::new(0.0, 0.0, g));
    assert!((c.on_time[4] / t_sam - 0.5).abs() < 1e-12 && (c.on_time[5] / t_sam - 0.5).abs() < 1e-12);
    let c = s.step(&Vector3::new(g, 0.0, g));
    assert!((c.on_time[4] / t_sam - 1.0).abs() < 1e-12);
    assert!(c.on_time.iter().enumerate().all(|(i, t)| i == 4 || t.abs() < 1e-12));
    // Pitch: T̂y < 0 fires Th1 only.
    let c = s.step(&Vector3::new(0.0, -0.3 * g, 0.0));
    assert!((c.on_time[0] / t_sam - 0.3).abs() < 1e-12 && c.on_time[1] == 0.0);
}

#[test]
fn saturation_scales_all_on_times_and_bad_input_switches_off() {
    let s = fig_9_2_3(0.0);
    let t = Vector3::new(30.0, -5.0, 10.0);
    let c = s.step(&t);
    assert!(c.saturated);
    assert!(c.on_time.iter().all(|x| *x <= 0.5 + 1e-15));
    let r = s.realised_torque(&c.on_time);
    assert!(r.normalize().cross(&t.normalize()).norm() < 1e-12);
    let bad = s.step(&Vector3::new(f64::NAN, 0.0, 0.0));
    assert!(bad.input_invalid && bad.on_time.iter().all(|x| *x == 0.0));
}

#[test]
fn unpaired_or_degenerate_sets_are_rejected() {
    let mut thrusters = [Thruster::default(); MAX_THRUSTERS];
    thrusters[0] = Thruster { position: Vector3::new(0.0, 1.0, 0.0), direction: Vector3::x(), force: 1.0 };
    thrusters[1] = Thruster { position: Vector3::new(0.0, 1.0, 0.0), direction: Vector3::z(), force: 1.0 };
    let cfg = ThrusterSetConfig { count: 2, thrusters, sample_time: 0.5, min_on_time: 0.0 };
    assert_eq!(ThrusterSelection::try_new(cfg).unwrap_err(), ConfigError::new("thrusters", Problem::Inconsistent));
    thrusters[1] = Thruster { position: Vector3::new(0.0, -1.0, 0.0), direction: Vector3::x(), force: 2.0 };
    let cfg = ThrusterSetConfig { count: 2, thrusters, sample_time: 0.5, min_on_time: 0.0 };
    assert_eq!(ThrusterSelection::try_new(cfg).unwrap_err(), ConfigError::new("thrusters", Problem::Singular));
    let cfg = ThrusterSetConfig { count: 2, thrusters, sample_time: 0.5, min_on_time: 0.6 };
    assert_eq!(ThrusterSelection::try_new(cfg).unwrap_err().parameter, "min_on_time");
}

proptest! {
    #[test]
    fn selection_reproduces_the_torque_up_to_min_on_time(
        t in prop::array::uniform3(-20.0f64..20.0),
        min_on in 0.0f64..0.05,
    ) {
        let s = fig_9_2_3(min_on);
        let t = Vector3::from(t);
        let c = s.step(&t);
        prop_assume!(!c.saturated);
        prop_assert!(c.on_time.iter().all(|x| (0.0..=0.5).contains(x)));
        for (a, b) in [(0, 1), (2, 5), (3, 4)] {
            prop_assert!(c.on_time[a] == 0.0 || c.on_time[b] == 0.0, "pair {a},{b} fired together");
        }
        // Each of the 3 firing thrusters can be off by half a minimum pulse: |F Δ| = 10√2 at most.
        let bound = 3.0 * 0.5 * min_on * 10.0 * 2f64.sqrt() / 0.5 + 1e-12;
        prop_assert!((s.realised_torque(&c.on_time) - t).norm() <= bound);
    }
}
