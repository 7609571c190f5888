//! Reaction-wheel failure: the commanded motor torque against the measured change of
//! wheel speed. A wheel's spin obeys `J (Ω̇ + aᵀω̇) = T_m` (Sidi Eq. 7.3.2, the body
//! term being negligible at pointing accelerations), so over one cycle the residual
//!
//! `r_i = J_i (Ω_i,k − Ω_i,k−1) / Δt − T_cmd,i,k−1`  [N·m]
//!
//! is zero for a healthy wheel and `−T_cmd` for a wheel whose motor delivers nothing
//! (a stuck or seized wheel gives a residual of the same size or larger). Recovery:
//! the wheel is marked failed and the torque re-distributed over the remaining wheels
//! (Sidi §7.3.4).
//!
//! Which failure: a wheel whose drive failed coasts on at its speed (friction alone
//! slows it), a locked one reads zero speed, its momentum having gone to the body (the
//! residual's jump `−J Ω/Δt` opposes the momentum it had). The check calls a wheel
//! stuck when, found failed, its momentum `J |Ω|` is below what the threshold torque
//! changes in one cycle, `T_th Δt`: the resolution of the check itself.

use super::{Monitor, MonitorConfig};
use crate::capacity::MAX_WHEELS;

/// The per-wheel torque consistency check.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelCheck {
    monitors: [Monitor<1>; MAX_WHEELS],
    last_speed: [Option<f64>; MAX_WHEELS],
}

/// What the check compares in one cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelSample<'a> {
    /// Measured wheel speeds [rad/s] (`None` when invalid).
    pub speed: &'a [Option<f64>; MAX_WHEELS],
    /// Motor torques commanded at the previous cycle and applied since [N·m].
    pub commanded: &'a [f64; MAX_WHEELS],
    /// Spin inertias [kg·m²].
    pub inertia: &'a [f64; MAX_WHEELS],
}

/// A wheel found failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelFailure {
    /// Wheel index (0-based).
    pub wheel: usize,
    /// Filtered torque residual [N·m].
    pub residual: f64,
    /// Locked (zero speed), not coasting.
    pub stuck: bool,
}

impl WheelCheck {
    /// One cycle over `dt` \[s\] at on-board time `now` \[s\]; `skip(i)` excludes wheels
    /// already isolated. Returns the first wheel whose check trips this cycle.
    pub fn step(
        &mut self,
        config: &MonitorConfig,
        sample: &WheelSample<'_>,
        dt: f64,
        now: f64,
        skip: impl Fn(usize) -> bool,
    ) -> Option<WheelFailure> {
        let WheelSample { speed, commanded, inertia } = *sample;
        let mut failed = None;
        for (i, (((m, last), (w, t)), j)) in self
            .monitors
            .iter_mut()
            .zip(self.last_speed.iter_mut())
            .zip(speed.iter().zip(commanded.iter()))
            .zip(inertia.iter())
            .enumerate()
        {
            let residual = match (*last, *w) {
                (Some(w0), Some(w1)) if !skip(i) => Some(j * (w1 - w0) / dt - t),
                _ => None,
            };
            *last = *w;
            match residual {
                Some(r) if m.update(config, &[r], dt, now) => {
                    let stuck = w.is_some_and(|w| j * libm::fabs(w) < config.threshold * dt);
                    failed = failed.or(Some(WheelFailure { wheel: i, residual: m.magnitude(), stuck }));
                }
                Some(_) => {}
                None => m.hold(),
            }
        }
        if let Some(f) = failed
            && let Some(m) = self.monitors.get_mut(f.wheel)
        {
            m.reset();
        }
        failed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Wheel 2 stops responding at 1 s while commanded 0.1 N·m: flagged within
    /// τ ln(0.1/(0.1 − 0.02)) + persistence (+ one cycle); the responding wheels never are.
    #[test]
    fn a_wheel_that_ignores_its_command_is_flagged_within_the_bound() {
        let cfg = MonitorConfig { threshold: 0.02, time_constant: 0.5, persistence: 1.0 };
        let (dt, j) = (0.1, [0.05; MAX_WHEELS]);
        let cmd = [0.1, -0.05, 0.1, 0.2, 0.0, 0.0];
        let mut speed = [0.0; MAX_WHEELS];
        let mut check = WheelCheck::default();
        let mut found = None;
        for k in 1..100 {
            let now = f64::from(k) * dt;
            for (i, w) in speed.iter_mut().enumerate() {
                if !(i == 2 && now > 1.0 + 1e-9) {
                    *w += cmd[i] / j[i] * dt;
                }
            }
            let measured = speed.map(Some);
            let sample = WheelSample { speed: &measured, commanded: &cmd, inertia: &j };
            if let Some(f) = check.step(&cfg, &sample, dt, now, |_| false) {
                found.get_or_insert((now, f));
            }
        }
        let (at, f) = found.unwrap();
        let bound = cfg.time_constant * libm::log(0.1 / (0.1 - 0.02)) + cfg.persistence + dt;
        assert_eq!(f.wheel, 2);
        assert!(!f.stuck, "a wheel coasting at {} rad/s is not stuck", speed[2]);
        assert!(at - 1.0 <= bound + 1e-9 && at - 1.0 >= cfg.persistence, "{at}");
    }

    /// Wheel 1 locks at 1 s spinning at 50 rad/s: its speed reads zero from then on,
    /// and the check calls it stuck.
    #[test]
    fn a_locked_wheel_is_found_stuck() {
        let cfg = MonitorConfig { threshold: 0.02, time_constant: 0.5, persistence: 1.0 };
        let (dt, j) = (0.1, [0.05; MAX_WHEELS]);
        let cmd = [0.0, 0.1, 0.0, 0.0, 0.0, 0.0];
        let mut check = WheelCheck::default();
        let mut found = None;
        for k in 1..100 {
            let now = f64::from(k) * dt;
            let w1 = if now > 1.0 + 1e-9 { 0.0 } else { 50.0 + 2.0 * now };
            let measured = [Some(0.0), Some(w1), Some(0.0), Some(0.0), None, None];
            let sample = WheelSample { speed: &measured, commanded: &cmd, inertia: &j };
            if let Some(f) = check.step(&cfg, &sample, dt, now, |_| false) {
                found.get_or_insert(f);
            }
        }
        let f = found.unwrap();
        assert_eq!(f.wheel, 1);
        assert!(f.stuck);
    }
}
