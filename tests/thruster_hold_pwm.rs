//! `configs/thruster_hold_pwm.toml`: the PWM loop of Sidi §9.4 (Fig. 9.4.1) against the
//! plant. The sampled attitude error goes through the PD and noise-filter network of
//! Eq. 9.4.5 (`law = "filtered_pd"`, optionally times the integrator of Example 9.4.1)
//! and the pulse-width modulator (Eq. 9.4.6, or Eq. 9.4.4) to six 10 N thrusters at 1 m
//! arms, against a constant D = 1 N·m about Y_B; J = 500 kg·m².
//!
//! Analytic values (exact, the book's slips corrected): `K = ω_n² J`,
//! `K_d = 2ξω_n J`; the steady-state error `D/K` (Eq. 9.4.8: 1/45 rad = 1.273° for
//! Example 9.4.2's ω_n = 0.3 rad/s, not the text's 1.21°; 1/125 rad = 0.458°
//! for Example 9.4.1's ω_n = 0.5 rad/s, whatever T_sam), `D T_sam/K` with the
//! unit-impulse PWM (Eq. 9.4.2, 0.1146° at T_sam = 0.25 s), the exact-Tustin integrator
//! `(40.25 z − 39.75)/(40 (z − 1))` (in the law's unit tests) and the
//! noise-free fuel rate `D/(Δ g I_sp)`.
//!
//! Simulated values are compared with a single-axis model written here (the double
//! integrator propagated exactly through each pulse and coast, the difference equation of
//! Eq. 9.4.5, the PWM with its minimum pulse): what separates the closed loop from it is
//! the quaternion error `2 q₄ q_v` in place of the angle (relative 1e-5 at 1°) and the
//! plant's integration, so the sampled steady state must agree to 1% (the tolerance
//! for θ_ss), the peaks and fuel to 1%. With Example 9.4.2's 0.3° RMS noise the mean error
//! must stay within 0.12° of D/K: the attitude's noise response has an RMS below the
//! sensor's 0.3° and a correlation time of about 1/(ξω_n) = 4.8 s, so the mean over a
//! window of W = 540 s has a standard error below 0.3°·√(2·4.8/540) = 0.040°; 0.12° is
//! three of them.

mod closed_loop_support;

use aocs::scenario::Scenario;
use aocs::scenario::edge_mission::PwmLaw;
use closed_loop_support::{run, shipped};

const J: f64 = 500.0;
const XI: f64 = 0.7;
const D: f64 = 1.0;
/// One thruster's force [N] and arm [m].
const FORCE: f64 = 10.0;
const ARM: f64 = 1.0;
const ISP: f64 = 204.0;
const G0: f64 = 9.80665;
const MIN_ON: f64 = 0.01;

/// A loop: natural frequency [rad/s], filter time constant [s], sample time [s],
/// integrator zero [rad/s], PWM law.
#[derive(Clone, Copy)]
struct Loop {
    wn: f64,
    tau: f64,
    t_sam: f64,
    zero: Option<f64>,
    law: PwmLaw,
}

const EXAMPLE_9_4_2: Loop = Loop { wn: 0.3, tau: 0.7, t_sam: 0.5, zero: None, law: PwmLaw::MomentumMatched };
const EXAMPLE_9_4_1: Loop = Loop { wn: 0.5, tau: 0.3, t_sam: 0.25, zero: None, law: PwmLaw::MomentumMatched };

impl Loop {
    fn k(&self) -> f64 {
        self.wn * self.wn * J
    }
    fn kd(&self) -> f64 {
        2.0 * XI * self.wn * J
    }
    /// Eq. 9.4.8 (momentum-matched) or Eq. 9.4.2 (unit impulse) [rad].
    fn steady_state(&self) -> f64 {
        match self.law {
            PwmLaw::MomentumMatched => D / self.k(),
            PwmLaw::UnitImpulse => D * self.t_sam / self.k(),
        }
    }
}

/// What a flight shows: samples `(t, θ)` of the attitude about Y [rad] (truth, every
/// dynamics step), the error the FSW sampled at each cycle [rad], the propellant [kg].
struct Flight {
    truth: Vec<(f64, f64)>,
    sampled: Vec<(f64, f64)>,
    propellant: Vec<(f64, f64)>,
    /// That of the ±Y pair (thrusters 2 and 3) alone, the book's single axis [kg].
    propellant_y: Vec<(f64, f64)>,
}

impl Flight {
    fn peak(&self) -> f64 {
        self.truth.iter().fold(0.0, |m, (_, x)| m.max(x.abs()))
    }
    fn mean(x: &[(f64, f64)], from: f64) -> f64 {
        let w: Vec<f64> = x.iter().filter(|(t, _)| *t >= from).map(|(_, v)| *v).collect();
        w.iter().sum::<f64>() / w.len() as f64
    }
    /// Propellant rate between `from` and the end [kg/s].
    fn fuel_rate(&self, from: f64) -> f64 {
        Self::rate(&self.propellant, from)
    }
    fn rate(x: &[(f64, f64)], from: f64) -> f64 {
        let start = x.iter().find(|(t, _)| *t >= from).copied().unwrap();
        let end = *x.last().unwrap();
        (end.1 - start.1) / (end.0 - start.0)
    }
}

fn scenario(l: Loop, noise: bool) -> Scenario {
    let mut s = shipped("thruster_hold_pwm");
    let e = &mut s.edge;
    e.sim.fsw_rate_hz = 1.0 / l.t_sam;
    e.fsw.pointing.natural_frequency_rad_s = l.wn;
    e.fsw.filtered_pd.filter_time_constant_s = l.tau;
    e.fsw.filtered_pd.integrator_zero_rad_s = l.zero;
    e.fsw.thrusters.as_mut().unwrap().pwm.law = l.law;
    if !noise {
        e.spacecraft.sensors.star_tracker.as_mut().unwrap().noise_arcsec = 0.0;
    }
    s
}

fn fly(s: &Scenario, duration: f64) -> Flight {
    let mut f =
        Flight { truth: Vec::new(), sampled: Vec::new(), propellant: vec![(0.0, 0.0)], propellant_y: vec![(0.0, 0.0)] };
    let dt = s.edge.sim.dt_s;
    let (mut burnt, mut burnt_y) = (0.0, 0.0);
    run(s, duration, |h, t, cycle| {
        // θ about Y: the error is command minus state.
        f.truth.push((t + dt, -h.truth_error().y));
        // The plant's inputs of each dynamics step hold the part of each pulse in it.
        let on = &h.plant_inputs().thruster_on_times;
        burnt += on.iter().sum::<f64>() * FORCE / (G0 * ISP);
        burnt_y += on.iter().skip(2).take(2).sum::<f64>() * FORCE / (G0 * ISP);
        f.propellant.push((t + dt, burnt));
        f.propellant_y.push((t + dt, burnt_y));
        if cycle {
            f.sampled.push((t, -h.last_output().telemetry.law.error.y));
        }
    });
    f
}

/// The single-axis loop of Fig. 9.4.1.a written out: peak |θ| [rad] over fine sub-steps,
/// θ at the sample instants, propellant rate over the last half [kg/s].
fn reference(l: Loop, duration: f64) -> (f64, Vec<(f64, f64)>, f64) {
    let (k, kd, t) = (l.k(), l.kd(), l.t_sam);
    let level = FORCE * ARM;
    let period = if l.law == PwmLaw::MomentumMatched { t } else { 1.0 };
    let (mut theta, mut rate, mut peak) = (0.0_f64, 0.0_f64, 0.0_f64);
    let (mut e_prev, mut u_prev, mut integral) = (0.0, 0.0, 0.0);
    let (mut samples, mut fuel_late) = (Vec::new(), 0.0);
    let n = (duration / t).round() as usize;
    for i in 0..n {
        samples.push((i as f64 * t, theta));
        let e = -theta;
        let u = ((k * t + 2.0 * kd) * e + (k * t - 2.0 * kd) * e_prev - (t - 2.0 * l.tau) * u_prev) / (t + 2.0 * l.tau);
        integral = (integral + l.zero.unwrap_or(0.0) * t / 2.0 * (u + u_prev)).clamp(-level, level);
        (e_prev, u_prev) = (e, u);
        let tor = (u + integral).clamp(-level, level);
        let width = (tor.abs() * period / level).min(t);
        let width = if width < MIN_ON { 0.0 } else { width };
        if i >= n / 2 {
            fuel_late += width * FORCE / (G0 * ISP);
        }
        let pulse = (D + level * tor.signum()) / J;
        for (accel, span) in [(pulse, width), (D / J, t - width)] {
            let steps = 50;
            let h = span / steps as f64;
            for _ in 0..steps {
                theta += rate * h + 0.5 * accel * h * h;
                rate += accel * h;
                peak = peak.max(theta.abs());
            }
        }
    }
    (peak, samples, fuel_late / (duration - (n / 2) as f64 * t))
}

#[test]
fn analytic_values_as_the_notes_correct_them() {
    assert_eq!((EXAMPLE_9_4_2.k(), EXAMPLE_9_4_2.kd()), (45.0, 210.0));
    assert_eq!((EXAMPLE_9_4_1.k(), EXAMPLE_9_4_1.kd()), (125.0, 350.0));
    // Eq. 9.4.8: 1/45 rad = 1.2732°, the text's 1.21° is a slip (A21); 1/125 rad = 0.4584°.
    assert!((EXAMPLE_9_4_2.steady_state().to_degrees() - 1.27324).abs() < 1e-5);
    assert!((EXAMPLE_9_4_1.steady_state().to_degrees() - 0.45837).abs() < 1e-5);
    // Eq. 9.4.2 with the unit-impulse PWM at T_sam = 0.25 s: 0.1146° (Table 9.4.1).
    let unit = Loop { law: PwmLaw::UnitImpulse, ..EXAMPLE_9_4_1 };
    assert!((unit.steady_state().to_degrees() - 0.11459).abs() < 1e-5);
    // Fuel without noise: D/(Δ g I_sp) = 0.49986 g/s (the table's 0.5 g/s).
    assert!((D / (ARM * G0 * ISP) * 1e3 - 0.49986).abs() < 1e-5);
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Flies `l` without noise for `duration` s and checks the sampled steady state against
/// `expected` [rad] and the model's peak and fuel (1%); returns the flight.
fn check_against_model(l: Loop, duration: f64, expected: f64) -> Flight {
    let f = fly(&scenario(l, false), duration);
    let (peak, _, fuel) = reference(l, duration);
    let steady = Flight::mean(&f.sampled, duration / 2.0);
    let rate = f.fuel_rate(duration / 2.0);
    println!(
        "wn {} tau {} T {} zero {:?} {:?}: steady {:.5} deg (analytic {:.5}), peak {:.5} deg (model {:.5}), \
         fuel {:.5} g/s (model {:.5})",
        l.wn,
        l.tau,
        l.t_sam,
        l.zero,
        l.law,
        steady.to_degrees(),
        expected.to_degrees(),
        f.peak().to_degrees(),
        peak.to_degrees(),
        rate * 1e3,
        fuel * 1e3
    );
    assert!((steady - expected).abs() <= 0.01 * l.steady_state(), "steady {steady} vs {expected}");
    assert!(rel(f.peak(), peak) < 0.01, "peak {} vs model {peak}", f.peak());
    assert!(rel(rate, fuel) < 0.01, "fuel {rate} vs model {fuel}");
    f
}

#[test]
fn example_9_4_1_steady_state_is_d_over_k_whatever_the_sample_time() {
    for t_sam in [0.25, 1.0] {
        check_against_model(Loop { t_sam, ..EXAMPLE_9_4_1 }, 200.0, D / 125.0);
    }
    // Eq. 9.4.4's unit-impulse PWM: D T_sam / K.
    let unit = Loop { law: PwmLaw::UnitImpulse, ..EXAMPLE_9_4_1 };
    check_against_model(unit, 200.0, unit.steady_state());
}

#[test]
fn example_9_4_1_integrator_removes_the_steady_state_error() {
    let l = Loop { zero: Some(0.05), ..EXAMPLE_9_4_1 };
    let f = fly(&scenario(l, false), 300.0);
    let (peak, model, _) = reference(l, 300.0);
    // The error is large only for the first ~1/ω_z = 20 s; after 7.5 of those the slow
    // mode has decayed to e^-7.5 = 0.06% of its start.
    let late = f.sampled.iter().filter(|(t, _)| *t >= 150.0).fold(0.0_f64, |m, (_, x)| m.max(x.abs()));
    let at = |x: &[(f64, f64)], when: f64| x.iter().find(|(t, _)| *t >= when).unwrap().1;
    println!(
        "integrator: peak {:.5} deg (model {:.5}); error at 20 s {:.5} deg (model {:.5}); largest after 150 s {:.2e} deg",
        f.peak().to_degrees(),
        peak.to_degrees(),
        at(&f.sampled, 20.0).to_degrees(),
        at(&model, 20.0).to_degrees(),
        late.to_degrees()
    );
    assert!(rel(f.peak(), peak) < 0.01);
    assert!((at(&f.sampled, 20.0) - at(&model, 20.0)).abs() < 0.01 * l.k().recip());
    assert!(late < 1e-3 * D / l.k(), "{late}");
}

#[test]
fn example_9_4_2_without_noise() {
    check_against_model(EXAMPLE_9_4_2, 300.0, D / 45.0);
}

#[test]
fn example_9_4_2_with_the_texts_noise() {
    let duration = 600.0;
    let f = fly(&shipped("thruster_hold_pwm"), duration);
    let mean = Flight::mean(&f.truth, 60.0);
    let rate = f.fuel_rate(60.0) * 1e3;
    let rate_y = Flight::rate(&f.propellant_y, 60.0) * 1e3;
    let noise_free = D / (ARM * G0 * ISP) * 1e3;
    println!(
        "Example 9.4.2, 0.3 deg noise: mean error {:.4} deg (D/K {:.4}), peak {:.3} deg (book 1.7), \
         fuel {rate:.3} g/s on three noisy axes, {rate_y:.3} g/s on the Y pair (book 0.7, text 0.75; \
         noise-free {noise_free:.3})",
        mean.to_degrees(),
        (D / 45.0).to_degrees(),
        f.peak().to_degrees()
    );
    assert!((mean - D / 45.0).abs() < 0.12_f64.to_radians(), "{}", mean.to_degrees());
    // The noise fires both thrusters of the pair: more fuel than D/(Δ g I_sp), and the
    // peak above the noise-free one.
    assert!(rate_y > noise_free && rate > rate_y);
    // Against the book's simulated values [S] (Table 9.4.2, Fig. 9.4.12: 1.7°, 0.7 g/s),
    // which depend on the noise realisation: 10% on the peak, 15% on the fuel.
    assert!(rel(f.peak().to_degrees(), 1.7) < 0.10);
    assert!(rel(rate_y, 0.7) < 0.15);
    assert!(f.peak() > D / 45.0);
}
