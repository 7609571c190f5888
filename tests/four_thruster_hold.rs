//! `configs/four_thruster_hold.toml`: three-axis hold on four tetrahedral thrusters
//! (Sidi §9.5), the torque command made by the three whose region holds it (Eq. 9.5.3).
//!
//! Limit cycle, from the minimum impulse (Eqs. 9.4.12-9.4.15) with this geometry: each
//! thruster gives `F Δ = 1 N·m` along `(±1, ±1, ±1)/√3`, so a command `τ` about body axis
//! `i` is made by two thrusters of axis component `F Δ/√3` firing `√3 τ T/(2 F Δ)` each.
//! On-times below half the minimum `tp_min` are dropped, so the smallest command that
//! fires is `tor_min = F Δ tp_min/(√3 T_sam)` (the Eq. 9.4.14 of this set) and the error
//! dwells within `e_min = tor_min/K_i` (Eq. 9.4.15) of the target, `K_i = I_i ω_n²`.
//! Beyond that edge the error can run for at most one sample at the limit-cycle rate,
//! which is at most the rate step of one raised pulse pair, `Δθ̇ = 2 tp_min F Δ/(√3 I_i)`
//! (Eq. 9.4.12), plus the star tracker's error (5" noise, 3" bias: 3σ + bias = 18" =
//! 0.005°). The bound checked per axis is `e_min + Δθ̇ T_sam + 0.005°`.

mod closed_loop_support;

use closed_loop_support::{run, shipped};

const F_DELTA: f64 = 1.0;
const MIN_ON: f64 = 0.01;
const T_SAM: f64 = 0.1;
const WN: f64 = 1.0;
const INERTIA: [f64; 3] = [100.0, 120.0, 80.0];
const FORCE: f64 = 1.0;
const ISP: f64 = 220.0;
const G0: f64 = 9.80665;

/// `e_min` about each axis [rad].
fn dead_band() -> [f64; 3] {
    let tor_min = F_DELTA * MIN_ON / (3f64.sqrt() * T_SAM);
    INERTIA.map(|i| tor_min / (i * WN * WN))
}

#[test]
fn the_dead_band_of_the_tetrahedral_set() {
    let e = dead_band().map(f64::to_degrees);
    assert!(
        (e[0] - 0.033080).abs() < 1e-6 && (e[1] - 0.027567).abs() < 1e-6 && (e[2] - 0.041350).abs() < 1e-6,
        "{e:?}"
    );
}

#[test]
fn four_thrusters_hold_the_attitude_within_the_minimum_impulse_limit_cycle() {
    let s = shipped("four_thruster_hold");
    let duration = 1800.0;
    let settle = 60.0;
    let mut peak = [0.0_f64; 3];
    let (mut burnt, mut fired) = (0.0, 0usize);
    run(&s, duration, |h, t, cycle| {
        if t >= settle {
            let e = h.truth_error();
            for (p, x) in peak.iter_mut().zip(e.iter()) {
                *p = p.max(x.abs());
            }
            // The plant's inputs of each dynamics step hold the part of each pulse in it.
            let on = &h.plant_inputs().thruster_on_times;
            burnt += on.iter().sum::<f64>() * FORCE / (G0 * ISP);
            if cycle {
                fired += on.iter().filter(|x| **x > 0.0).count();
            }
        }
    });
    let per_hour = burnt / (duration - settle) * 3600.0;
    let bound: Vec<f64> = dead_band()
        .iter()
        .zip(INERTIA)
        .map(|(e, i)| e + 2.0 * MIN_ON * F_DELTA / (3f64.sqrt() * i) * T_SAM + 0.005_f64.to_radians())
        .collect();
    println!(
        "four thrusters: peak error after {settle} s {:?} deg, e_min {:?} deg, bound {:?} deg; \
         {fired} pulses, propellant {:.3} g/h",
        peak.map(f64::to_degrees),
        dead_band().map(f64::to_degrees),
        bound.iter().map(|x| x.to_degrees()).collect::<Vec<_>>(),
        per_hour * 1e3
    );
    for (p, b) in peak.iter().zip(&bound) {
        assert!(p <= b, "{} > {} deg", p.to_degrees(), b.to_degrees());
    }
    assert!(fired > 0 && per_hour > 0.0);
}

/// The load-time checks of the `thrusters` choice, each at its key.
#[test]
fn thruster_modulations_are_checked_at_load() {
    use aocs::resolve::{Overrides, resolve};
    use aocs::scenario::edge_fsw::{Actuation, ThrusterModulation};
    let message = |s: &aocs::scenario::Scenario| match resolve(s, &Overrides::default()) {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    };
    // The paired selection needs opposing pairs.
    let mut s = shipped("four_thruster_hold");
    s.edge.fsw.modes[0].thrusters = ThrusterModulation::Pwm;
    let m = message(&s);
    assert!(m.contains("fsw.modes[0].thrusters") && m.contains("opposing thruster pairs"), "{m}");
    // Four thrusters exactly.
    let mut s = shipped("thruster_hold_pwm");
    s.edge.fsw.modes[0].thrusters = ThrusterModulation::FourThruster;
    let m = message(&s);
    assert!(m.contains("fsw.modes[0].thrusters") && m.contains("exactly four"), "{m}");
    // A pwm mode needs thrusters flying its torque.
    let mut s = shipped("thruster_hold_pwm");
    s.edge.fsw.modes[0].actuation = Actuation::Wheels;
    s.edge.fsw.modes[0].law = aocs::scenario::edge_fsw::Law::Quaternion;
    let m = message(&s);
    assert!(m.contains("fsw.modes[0]"), "{m}");
    let mut s = shipped("thruster_hold_pwm");
    s.edge.fsw.thrusters = None;
    s.edge.fsw.modes[0].actuation = Actuation::Auto;
    let m = message(&s);
    assert!(m.contains("fsw.modes[0].thrusters") && m.contains("needs thrusters"), "{m}");
}
