//! `configs/spin_transfer.toml`: the minor-axis spinner of Sidi Example 6.2.2 (I_x = I_y =
//! 500, I_z = 200 kg·m², spun to ω_s = 0.9 rad/s) with the passive damper wheel of §6.6.1
//! (I_w = 10 kg·m² on Y_B, D = 6 N·m·s/rad) flown through spin_up, spin_delta_v (400 N,
//! β = 0.8°, d_cm = 1 m, active nutation control on X_B), despin and denutation. The
//! nutation angle θ is the angle between +Z_B and the angular momentum of the rigid body,
//! `tan θ = h_xy/h_z` (Eq. 6.2.6); each transfer is checked against a bound from Ch. 6:
//!
//! - spin_up: a torque about Z alone keeps `h_xy` (Euler's equations with I_x = I_y), so a
//!   tip-off `ω_xy(0)` leaves `tan θ = I_x ω_xy(0)/(I_z ω_z)` (to the momentum `I_w ω_xy`
//!   the damper wheel can exchange), grown at most by the damper's
//!   nutation growth rate (the unstable root of Eq. 6.6.6', largest over the spin rates
//!   flown) over the spin-up;
//! - the burn: open loop, `θ = θ_max |sin(λt/2)|`, `θ_max = 2T_d/(ω_z² I_z |I_z/I_x − 1|)`
//!   (Eq. 6.2.7). The ANC's band-pass has a zero at s = 0 (§6.3), so it damps the
//!   oscillation and leaves the constant part `θ_f = θ_max/2`; in the burn's last nutation
//!   period θ stays within the relay's threshold angle `θ_on` of θ_f, where
//!   `tan θ_on = I_x ω_on/(G I_z ω_z)` (no pulse fires below ω_on; G = 1, the filter's gain
//!   at ω_nut = √(ω₁ω₂));
//! - spin_delta_v (after the burn): θ ≤ θ_on plus the angle of one relay pulse,
//!   `T_anc T_s/(I_z ω_z)`;
//! - despin: `|ω_z|` within the dead zone plus one sample's rate step, `h_xy` kept (Z torque
//!   only) within the momentum the damper wheel can exchange, and the time of Eq. 6.5.3;
//! - denutation: `|ω_x|, |ω_y|` within the dead zone plus one sample's step (Fig. 6.5.5).

mod closed_loop_support;

use aocs::fsw::modes::ModeId;
use aocs_fsw::spin::dampers::DamperSpinner;
use closed_loop_support::{run, shipped};
use nalgebra::{Matrix3, Vector3};

const IX: f64 = 500.0;
const IZ: f64 = 200.0;
const SPIN: f64 = 0.9;
/// Engine thrust [N], misalignment [rad], cm offset [m] (Example 6.2.2).
const THRUST: f64 = 400.0;
const BETA: f64 = 0.8 * std::f64::consts::PI / 180.0;
const D_CM: f64 = 1.0;
/// Damper wheel inertia [kg·m²] and viscous coefficient [N·m·s/rad].
const IW: f64 = 10.0;
const DAMPING: f64 = 6.0;
/// FSW period [s].
const TS: f64 = 0.1;
/// ANC relay torque [N·m], on threshold [rad/s].
const T_ANC: f64 = 1.0;
const W_ON: f64 = 0.15 * DEG;
/// Despin Z torque and transverse denutation torques [N·m]; dead zones [rad/s].
const T_DESPIN: f64 = 5.0;
const T_DENUT: f64 = 1.0;
const DZ_Z: f64 = 0.25 * DEG;
const DZ_XY: f64 = 0.02 * DEG;
/// Tip-off rate on X_B and Y_B [rad/s], spin-up guard [rad/s].
const TIP_OFF: f64 = 0.1 * DEG;
const SPIN_GUARD: f64 = 0.3 * DEG;
const DEG: f64 = std::f64::consts::PI / 180.0;

/// Largest real part of the roots of the passive damper's polynomial (Eq. 6.6.6') at
/// spin rate `w` [1/s]: the nutation growth rate of the minor-axis spinner.
fn damper_growth(w: f64) -> f64 {
    let spinner = DamperSpinner { transverse_inertia: IX, spin_inertia: IZ, spin_rate: w, wheel_inertia: IW };
    let [a3, a2, a1, a0] = spinner.passive_polynomial(DAMPING).unwrap();
    let companion = Matrix3::new(-a2 / a3, -a1 / a3, -a0 / a3, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    companion.complex_eigenvalues().iter().fold(f64::NEG_INFINITY, |m, r| m.max(r.re))
}

/// The largest growth rate over spin rates up to `SPIN` [1/s].
fn worst_growth() -> f64 {
    (1..=90).map(|k| damper_growth(SPIN * f64::from(k) / 90.0)).fold(0.0, f64::max)
}

/// Nutation angle of a body momentum `h` [rad] (Eq. 6.2.6).
fn nutation(h: &Vector3<f64>) -> f64 {
    h.x.hypot(h.y).atan2(h.z.abs())
}

/// The truth at one mode transfer.
#[derive(Debug, Clone, Copy)]
struct Transfer {
    from: ModeId,
    time: f64,
    entered: f64,
    rate: Vector3<f64>,
    momentum: Vector3<f64>,
}

#[test]
fn the_spinner_flies_spin_up_burn_despin_and_denutation_within_the_chapter_6_bounds() {
    let s = shipped("spin_transfer");
    let mut transfers: Vec<Transfer> = Vec::new();
    let (mut mode, mut entered) = (ModeId::SpinUp, 0.0);
    let mut burn_end = None;
    let mut burn: Vec<(f64, f64)> = Vec::new();
    run(&s, s.edge.sim.duration_s, |h, t, cycle| {
        let body = h.plant().body();
        let momentum = body.angular_momentum_body();
        let tm = &h.last_output().telemetry;
        if tm.mode == ModeId::SpinDeltaV && tm.burn.delivered < tm.burn.commanded {
            burn.push((t, nutation(&momentum)));
        } else if tm.mode == ModeId::SpinDeltaV && burn_end.is_none() {
            burn_end = Some(t);
        }
        if cycle && tm.mode != mode {
            transfers.push(Transfer { from: mode, time: t, entered, rate: body.body_rate(), momentum });
            (mode, entered) = (tm.mode, t);
        }
    });
    let order: Vec<ModeId> = transfers.iter().map(|t| t.from).chain([mode]).collect();
    assert_eq!(
        order,
        [ModeId::SpinUp, ModeId::SpinDeltaV, ModeId::Despin, ModeId::Denutation, ModeId::Standby],
        "mode order"
    );
    let [up, delta_v, despin, denutation] = [0, 1, 2, 3].map(|i| transfers[i]);

    // Spin-up: h_xy kept, grown at most by the damper.
    let growth = worst_growth();
    // The damper wheel may hold up to I_w ω_xy of the transverse momentum (ε = I_w/I_x).
    let kept = (1.0 + IW / IX) * IX * TIP_OFF * 2f64.sqrt();
    let theta_up = (kept / (IZ * (SPIN - SPIN_GUARD))).atan() * (growth * up.time).exp();
    let measured_up = nutation(&up.momentum);
    println!(
        "spin_up: nutation {:.4} deg at {:.1} s, bound {:.4} deg (damper growth time {:.0} s)",
        measured_up.to_degrees(),
        up.time,
        theta_up.to_degrees(),
        1.0 / growth
    );
    assert!(measured_up <= theta_up);

    // The burn: the ANC leaves the constant part θ_f = θ_max/2 of Eq. 6.2.7.
    let torque = THRUST * D_CM * BETA.sin();
    let theta_max = 2.0 * torque / (SPIN * SPIN * IZ * (IZ / IX - 1.0).abs());
    let theta_f = 0.5 * theta_max;
    let theta_on = (IX * W_ON / (IZ * SPIN)).atan();
    let lambda = SPIN * (IZ - IX) / IX;
    let end = burn_end.expect("the burn ended");
    let last_period = burn.iter().filter(|(t, _)| *t >= end - 2.0 * std::f64::consts::PI / lambda.abs());
    let (low, high) = last_period.fold((f64::INFINITY, 0.0_f64), |(l, h), (_, th)| (l.min(*th), h.max(*th)));
    println!(
        "burn: nutation {:.3}..{:.3} deg over the last nutation period, theta_f = {:.3} deg +- {:.3} deg \
         (open loop up to theta_max = {:.3} deg)",
        low.to_degrees(),
        high.to_degrees(),
        theta_f.to_degrees(),
        theta_on.to_degrees(),
        theta_max.to_degrees()
    );
    assert!((low - theta_f).abs() <= theta_on && (high - theta_f).abs() <= theta_on);

    // After the burn, the ANC's residual.
    let theta_anc = theta_on + T_ANC * TS / (IZ * SPIN);
    let measured_dv = nutation(&delta_v.momentum);
    println!(
        "spin_delta_v: nutation {:.4} deg at {:.1} s ({:.1} s after the burn), bound {:.4} deg",
        measured_dv.to_degrees(),
        delta_v.time,
        delta_v.time - end,
        theta_anc.to_degrees()
    );
    assert!(measured_dv <= theta_anc);

    // Despin (Eqs. 6.5.1-6.5.3): ω_z into the dead zone, h_xy kept.
    let t_despin = IZ * SPIN / T_DESPIN;
    let hxy = |h: &Vector3<f64>| h.x.hypot(h.y);
    let exchange = IW * (delta_v.rate.x.hypot(delta_v.rate.y) + despin.rate.x.hypot(despin.rate.y));
    println!(
        "despin: {:.1} s (Eq. 6.5.3: {t_despin:.1} s), omega_z {:.4} deg/s (dead zone {:.3}), h_xy {:.4} -> {:.4} N m s \
         (+- {exchange:.4}), nutation angle {:.2} deg",
        despin.time - despin.entered,
        despin.rate.z.to_degrees(),
        DZ_Z.to_degrees(),
        hxy(&delta_v.momentum),
        hxy(&despin.momentum),
        nutation(&despin.momentum).to_degrees()
    );
    assert!(despin.rate.z.abs() <= DZ_Z + T_DESPIN * TS / IZ);
    assert!((hxy(&despin.momentum) - hxy(&delta_v.momentum)).abs() <= exchange);
    // The guard holds 2 s; the exponential tail is one sample.
    assert!((despin.time - despin.entered - t_despin).abs() <= 2.0 + 2.0 * TS + 1.0);

    // Denutation (Eq. 6.5.5, Fig. 6.5.5): the transverse rates in the dead zone.
    let residual = DZ_XY + T_DENUT * TS / IX;
    println!(
        "denutation: omega_xy ({:.4}, {:.4}) deg/s, bound {:.4} deg/s",
        denutation.rate.x.to_degrees(),
        denutation.rate.y.to_degrees(),
        residual.to_degrees()
    );
    assert!(denutation.rate.x.abs() <= residual && denutation.rate.y.abs() <= residual);
}
