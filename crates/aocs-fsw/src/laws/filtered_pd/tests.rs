//! Example 9.4.1's network: the coefficients of Eq. 9.4.5 and of the exact-Tustin
//! integrator (`2/ω_z`, where the book prints `1/ω_z`), and the steady state of a sampled loop against a
//! constant disturbance (Eq. 9.4.8: `D/K`; zero with the integrator).

use super::*;
use crate::laws::{FeedForward, LoopShape, PdGains};

const J: f64 = 500.0;

fn law(t: f64, network: FilteredPdConfig) -> FilteredPdLaw {
    let inertia = Vector3::repeat(J);
    let gains = PdGains::design(&inertia, &LoopShape::uniform(0.5, 0.7)).unwrap();
    let config =
        ErrorLawConfig { gains, inertia, feed_forward: FeedForward::None, torque_limit: Some(Vector3::repeat(10.0)) };
    FilteredPdLaw::try_new(config, network, t).unwrap()
}

#[test]
fn example_9_4_1_coefficients() {
    // K = 125, K_d = 350, T = 0.25, τ = 0.3: (31.25 + 700)/0.85, (31.25 - 700)/0.85, -0.35/0.85.
    let c = law(0.25, FilteredPdConfig { filter_time_constant: 0.3, integrator_zero: Some(0.05) }).coefficients();
    assert!((c.b0 - 731.25 / 0.85).abs() < 1e-12);
    assert!((c.b1 + 668.75 / 0.85).abs() < 1e-12);
    assert!((c.a1 + 0.35 / 0.85).abs() < 1e-15);
    // G₁ = (40.25 z − 39.75)/(40 (z − 1)): zero at z = 39.75/40.25, s = ω_z = 0.05 rad/s.
    assert!(((1.0 + c.integrator) * 40.0 - 40.25).abs() < 1e-12);
    assert!(((1.0 - c.integrator) * 40.0 - 39.75).abs() < 1e-12);
    let z0: f64 = 39.75 / 40.25;
    let s0 = 2.0 / 0.25 * (z0 - 1.0) / (z0 + 1.0);
    assert!((s0 + 0.05).abs() < 1e-12, "{s0}");
}

/// `J θ̈ = D + tor` with `tor` held over each sample (the momentum of the Eq. 9.4.6
/// PWM); returns the attitude error `θ_com − θ` at the end [rad].
fn hold_against(d: f64, t: f64, network: FilteredPdConfig, duration: f64) -> f64 {
    let mut l = law(t, network);
    let (mut theta, mut rate) = (0.0_f64, 0.0_f64);
    for _ in 0..(duration / t).round() as usize {
        let state = Quaternion::from_axis_angle(&Vector3::x(), theta);
        let tor = l.step(&state, &Quaternion::IDENTITY, &RateInput::inertial(Vector3::x() * rate)).torque.x;
        let accel = (d + tor) / J;
        theta += rate * t + 0.5 * accel * t * t;
        rate += accel * t;
    }
    -theta
}

#[test]
fn steady_state_error_is_d_over_k_and_the_integrator_removes_it() {
    let pd = FilteredPdConfig { filter_time_constant: 0.3, integrator_zero: None };
    // Eq. 9.4.8: D/K = 1/125 rad whatever the sample time; the error is θ_com − θ < 0,
    // and the law's error signal `2 q₄ q_v` about one axis is sin θ.
    for t in [0.25, 0.5, 1.0] {
        let e = hold_against(1.0, t, pd, 200.0);
        assert!(((-e).sin() - 1.0 / 125.0).abs() < 1e-12, "T = {t}: {e}");
    }
    let pid = FilteredPdConfig { integrator_zero: Some(0.05), ..pd };
    let e = hold_against(1.0, 0.25, pid, 300.0);
    assert!(e.abs() < 1e-4 / 125.0, "{e}");
}

#[test]
fn bad_parameters_are_rejected() {
    let inertia = Vector3::repeat(J);
    let gains = PdGains::design(&inertia, &LoopShape::uniform(0.5, 0.7)).unwrap();
    let c = ErrorLawConfig { gains, inertia, feed_forward: FeedForward::None, torque_limit: None };
    let bad = |n: FilteredPdConfig, t: f64| FilteredPdLaw::try_new(c, n, t).unwrap_err().parameter;
    let ok = FilteredPdConfig::default();
    assert_eq!(bad(ok, 0.0), "sample_time");
    assert_eq!(bad(FilteredPdConfig { filter_time_constant: -1.0, ..ok }, 0.5), "filtered_pd.filter_time_constant");
    assert_eq!(bad(FilteredPdConfig { integrator_zero: Some(0.0), ..ok }, 0.5), "filtered_pd.integrator_zero");
}
