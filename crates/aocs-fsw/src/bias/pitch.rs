//! Pitch control by the momentum wheel in torque mode and the wheel's momentum
//! management by thruster pulses (Sidi §8.7.4, §8.8.6, Eq. 8.8.10).
//!
//! The command is the wheel momentum rate `T_cy = ḣ_wy = K_y θ + k_yd θ̇` (Eq. 8.8.10,
//! plus signs because the body feels −ḣ_wy). The nutation-damping term of
//! [`super::nutation_damping`] adds to it. Momentum management watches the wheel
//! momentum `h_wy` (nominal −h) and asks for one thruster pulse about Y_B whenever it
//! leaves the band `h (1 ± band)`; the pitch loop then moves the wheel back as it absorbs
//! the pulse.

use super::filter::LagPairDifferentiator;
use super::roll_yaw::MeasurementStatus;
use crate::error::{ConfigError, finite, in_range, positive};

/// Sign of a requested momentum-dumping torque about Y_B.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[repr(i8)]
pub enum DumpDirection {
    /// External torque along +Y_B (raises h_wy, slows a −Y wheel).
    PlusY = 1,
    /// External torque along −Y_B.
    MinusY = -1,
}

/// Configuration of the pitch loop and its momentum management.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PitchConfig {
    /// Proportional gain K_y [N·m/rad] (`I_y ω_ny²` for bandwidth ω_ny).
    pub proportional: f64,
    /// Derivative gain k_yd [N·m·s/rad] (`2ξ ω_ny I_y`).
    pub derivative: f64,
    /// Corner of the earth-sensor pitch filter [rad/s].
    pub filter_corner: f64,
    /// Nominal bias magnitude h (wheel momentum −h along Y_B) [N·m·s].
    pub nominal_momentum: f64,
    /// Allowed relative deviation of |h_wy| before dumping (0.03 in §8.7.4) [-].
    pub dump_band: f64,
    /// Shortest time between two dump pulses [s].
    pub dump_spacing: f64,
}

/// Output of one [`PitchController::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchCommand {
    /// Wheel momentum-rate command ḣ_wy [N·m] (the body feels −ḣ_wy).
    pub wheel_torque: f64,
    /// Momentum-dumping pulse requested at this step.
    pub dump: Option<DumpDirection>,
    /// Input validity.
    pub status: MeasurementStatus,
}

/// Pitch PD on the wheel with momentum dumping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchController {
    config: PitchConfig,
    filter: LagPairDifferentiator,
    since_dump: f64,
    last_torque: f64,
}

impl PitchController {
    /// Validates the configuration.
    ///
    /// # Errors
    /// Non-positive gains, corner, momentum or spacing; `dump_band` outside (0, 1).
    pub fn try_new(config: PitchConfig) -> Result<Self, ConfigError> {
        positive("proportional", config.proportional)?;
        positive("derivative", config.derivative)?;
        positive("nominal_momentum", config.nominal_momentum)?;
        positive("dump_band", in_range("dump_band", config.dump_band, 0.0, 1.0)?)?;
        positive("dump_spacing", config.dump_spacing)?;
        let filter = LagPairDifferentiator::try_new(config.filter_corner)?;
        Ok(Self { config, filter, since_dump: f64::INFINITY, last_torque: 0.0 })
    }

    /// One step from the measured pitch [rad] and wheel momentum h_wy [N·m·s] over `dt`
    /// [s]. A non-finite pitch holds the last torque; a non-finite momentum requests
    /// no dump.
    pub fn step(&mut self, pitch: f64, wheel_momentum: f64, dt: f64) -> PitchCommand {
        if dt.is_finite() && dt > 0.0 {
            self.since_dump += dt;
        }
        let dump = self.dump(wheel_momentum);
        if !(pitch.is_finite() && dt.is_finite()) {
            return PitchCommand { wheel_torque: self.last_torque, dump, status: MeasurementStatus::Rejected };
        }
        let f = self.filter.step(pitch, dt);
        self.last_torque = self.config.proportional * f.angle + self.config.derivative * f.rate;
        PitchCommand { wheel_torque: self.last_torque, dump, status: MeasurementStatus::Valid }
    }

    /// Dump decision (§8.7.4): one pulse when |h_wy| leaves h (1 ± band), spaced.
    fn dump(&mut self, wheel_momentum: f64) -> Option<DumpDirection> {
        let c = &self.config;
        let error = finite("wheel_momentum", wheel_momentum).ok()? + c.nominal_momentum;
        if libm::fabs(error) <= c.dump_band * c.nominal_momentum || self.since_dump < c.dump_spacing {
            return None;
        }
        self.since_dump = 0.0;
        // h_wy below −h(1+band) (too fast): push +Y so the loop lets the wheel slow.
        Some(if error < 0.0 { DumpDirection::PlusY } else { DumpDirection::MinusY })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> PitchConfig {
        // I_y = 900 kg·m², ω_ny = 0.1 rad/s, ξ = 0.7.
        PitchConfig {
            proportional: 900.0 * 0.01,
            derivative: 2.0 * 0.7 * 0.1 * 900.0,
            filter_corner: 1.0,
            nominal_momentum: 20.0,
            dump_band: 0.03,
            dump_spacing: 100.0,
        }
    }

    #[test]
    fn pitch_loop_on_the_wheel_settles_and_dumping_keeps_the_wheel_in_band() {
        let mut c = PitchController::try_new(config()).unwrap();
        let (iy, dt) = (900.0, 0.1);
        // Body: I_y θ̈ = T_dy + T_dump − ḣ_wy; wheel h_wy integrates ḣ_wy.
        let (mut theta, mut rate, mut h_wy) = (0.01, 0.0, -20.0);
        let torque = 2e-4; // a large secular pitch disturbance [N·m]
        let (mut dumps, mut worst): (u32, f64) = (0, 0.0);
        for _ in 0..200_000 {
            let cmd = c.step(theta, h_wy, dt);
            let mut external = torque;
            if let Some(d) = cmd.dump {
                dumps += 1;
                // 0.2 N·m·s pulse delivered within this step.
                external += f64::from(d as i8) * 0.2 / dt;
            }
            rate += (external - cmd.wheel_torque) / iy * dt;
            theta += rate * dt;
            h_wy += cmd.wheel_torque * dt;
            worst = worst.max((h_wy.abs() - 20.0).abs() / 20.0);
        }
        // 20,000 s of 2e-4 N·m is 4 N·m·s: without dumping 20 % of h.
        assert!(dumps >= 15, "{dumps}");
        assert!(worst < 0.035, "{worst}");
        assert!(theta.abs() < 1e-3, "{theta}");
    }

    #[test]
    fn rejects_bad_band_and_holds_on_nan() {
        let mut bad = config();
        bad.dump_band = 1.5;
        assert_eq!(PitchController::try_new(bad).unwrap_err().parameter, "dump_band");
        let mut c = PitchController::try_new(config()).unwrap();
        let a = c.step(0.01, -20.0, 0.1);
        let b = c.step(f64::NAN, -20.0, 0.1);
        assert_eq!(b.status, MeasurementStatus::Rejected);
        assert_eq!(a.wheel_torque, b.wheel_torque);
        assert_eq!(c.step(0.0, -25.0, 0.1).dump, Some(DumpDirection::PlusY));
    }
}
