//! The momentum-bias loops of `station_keeping` and `normal` (Sidi §1.2 normal-mode
//! tasks): pitch by the momentum wheel in torque mode (§8.7.4, Eq. 8.8.10), roll/yaw by
//! WHECON on the earth-sensor roll (§8.3.2, Eqs. 8.3.13-8.3.14'), and momentum
//! management by thruster pulses (§8.7.4); and the wheel run-up of `wheel_run_up`
//! (Table 1.1 events 33-34).
//!
//! WHECON's earth-sensor filter starts at rest on its first sample (mode entry), which
//! makes that one sample's noise `n₀` a step the filter must then unlearn: the rate path
//! `k_xd s/(1 + s/ω_c)²` integrates it into a roll impulse `k_xd n₀` [N·m·s] (and
//! `−a_ψ k_xd n₀` on yaw, Eq. 8.3.14'), which excites the slow WHECON pole pair of
//! Eq. 8.3.19 for hours. The loops therefore let the filter settle on the measurements
//! for [`SETTLING_CORNERS`]`/ω_c` before its torque reaches the thrusters: by then the
//! start-up error has decayed by `(1 + ω_c t) e^(−ω_c t)` and the filter carries only
//! the stationary noise of the §8.3.2 analysis.
//!
//! Conventions of [`crate::bias`]: the bias points along −Y_B; the wheel command is the
//! momentum rate ḣ_wy (the body feels −ḣ_wy); the roll/yaw torques are external torques
//! on the body, here from the thrusters.

use super::{EarthAngles, MomentumWheelConfig};
use crate::Vector3;
use crate::bias::filter::LagPairDifferentiator;
use crate::bias::pitch::PitchController;
use crate::bias::whecon::Whecon;
use crate::error::{ConfigError, Problem};
use crate::momentum::ThrusterDumping;

/// Settling time of the WHECON filter after a start, in units of `1/ω_c` [-]: the
/// start-up error left, `(1 + 10) e^(−10) = 5·10⁻⁴` of the first sample's noise, gives a
/// roll impulse far below one modulator bit.
pub const SETTLING_CORNERS: f64 = 10.0;

/// The commands of one cycle of the bias loops.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BiasCommand {
    /// Wheel motor torque about its axis [N·m].
    pub wheel_torque: f64,
    /// External torque requested from the thrusters (WHECON roll/yaw and momentum
    /// dumping), body axes [N·m].
    pub thruster_torque: Vector3,
    /// Earth-sensor roll and pitch through the loops' two-pole filters \[rad\] (what the
    /// guards compare with their limits; the raw angles carry the sensor noise).
    pub filtered: EarthAngles,
}

/// The momentum wheel's loops.
#[derive(Debug, Clone)]
pub struct BiasLoops {
    config: MomentumWheelConfig,
    fresh: (PitchController, Whecon),
    pitch: PitchController,
    whecon: Whecon,
    dumping_fresh: ThrusterDumping,
    dumping: ThrusterDumping,
    /// Roll and pitch filters for the guards, at the WHECON and pitch-loop corners.
    guard_filters: [LagPairDifferentiator; 2],
    /// Time left before the WHECON torque is applied \[s\] (see the module doc).
    settling: f64,
}

impl BiasLoops {
    /// Builds the loops.
    ///
    /// # Errors
    /// An axis not along ±Y_B (the loops of Sidi Ch. 8 assume it), and the checks of the
    /// pitch, WHECON and dumping components.
    pub fn try_new(config: MomentumWheelConfig) -> Result<Self, ConfigError> {
        if libm::fabs(config.unit_axis().y) < 0.99 {
            return Err(ConfigError::new("momentum_wheel.axis", Problem::Unsupported));
        }
        let pitch = PitchController::try_new(config.pitch)?;
        let whecon = Whecon::try_new(config.whecon)?;
        let dumping = ThrusterDumping::try_new(config.dumping)?;
        let guard_filters = [
            LagPairDifferentiator::try_new(config.whecon.filter_corner)?,
            LagPairDifferentiator::try_new(config.pitch.filter_corner)?,
        ];
        Ok(Self {
            config,
            fresh: (pitch, whecon),
            pitch,
            whecon,
            dumping_fresh: dumping.clone(),
            dumping,
            guard_filters,
            settling: Self::settling_time(&config),
        })
    }

    /// Time the WHECON filter settles after a start before its torque is applied,
    /// [`SETTLING_CORNERS`]`/ω_c` \[s\].
    fn settling_time(config: &MomentumWheelConfig) -> f64 {
        SETTLING_CORNERS / config.whecon.filter_corner
    }

    /// Restarts the filters (mode entry): the next step starts at rest on its input.
    pub fn reset(&mut self) {
        (self.pitch, self.whecon) = self.fresh;
        self.dumping = self.dumping_fresh.clone();
        self.guard_filters.iter_mut().for_each(LagPairDifferentiator::reset);
        self.settling = Self::settling_time(&self.config);
    }

    /// Wheel momentum along its axis [N·m·s] from its speed [rad/s].
    pub fn momentum(&self, speed: f64) -> f64 {
        self.config.inertia * speed
    }

    /// Wheel momentum in body axes [N·m·s] from its speed [rad/s].
    pub fn body_momentum(&self, speed: f64) -> Vector3 {
        self.config.unit_axis() * self.momentum(speed)
    }

    /// Momentum as a fraction of the nominal bias (the `WheelAtSpeed` guard input).
    pub fn fraction(&self, speed: f64) -> f64 {
        self.momentum(speed) / self.config.nominal_momentum
    }

    /// Run-up torque [N·m] over `dt` \[s\]: the configured rate toward the nominal
    /// momentum, ending on it.
    pub fn run_up(&self, speed: f64, dt: f64) -> f64 {
        let missing = self.config.nominal_momentum - self.momentum(speed);
        let step = if dt > 0.0 { libm::fabs(missing) / dt } else { 0.0 };
        libm::copysign(self.config.run_up_torque.min(step), missing)
    }

    /// One cycle of the normal-mode loops over `dt` \[s\] from the earth-sensor angles
    /// (`None` when invalid: the loops hold no torque) and the wheel speed [rad/s].
    pub fn step(&mut self, earth: Option<&EarthAngles>, speed: f64, dt: f64) -> BiasCommand {
        let axis = self.config.unit_axis();
        let dump = self.dumping.step(&self.body_momentum(speed)).torque;
        let [fr, fp] = &self.guard_filters;
        let held = EarthAngles { roll: fr.output().angle, pitch: fp.output().angle };
        let Some(e) = earth else {
            return BiasCommand { wheel_torque: 0.0, thruster_torque: dump, filtered: held };
        };
        let [fr, fp] = &mut self.guard_filters;
        let filtered = EarthAngles { roll: fr.step(e.roll, dt).angle, pitch: fp.step(e.pitch, dt).angle };
        // The pitch command is ḣ_wy; along an axis of sign s the motor torque is s ḣ_wy.
        let h_dot_y = self.pitch.step(e.pitch, dt).wheel_torque;
        let roll_yaw = self.whecon.step(e.roll, dt);
        let settled = self.settling <= 0.0;
        self.settling = (self.settling - dt).max(0.0);
        let whecon = if settled { Vector3::new(roll_yaw.torque_x, 0.0, roll_yaw.torque_z) } else { Vector3::zeros() };
        let limit = self.config.max_torque;
        BiasCommand {
            wheel_torque: (h_dot_y * libm::copysign(1.0, axis.y)).clamp(-limit, limit),
            thruster_torque: whecon + dump,
            filtered,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fsw::FswConfig;

    #[test]
    fn whecon_torque_waits_for_the_filter_to_settle_after_each_start() {
        let config = FswConfig::example_geo().momentum_wheel.unwrap();
        let mut loops = BiasLoops::try_new(config).unwrap();
        let settle = SETTLING_CORNERS / config.whecon.filter_corner;
        let earth = EarthAngles { roll: 1e-3, pitch: 0.0 };
        let speed = config.nominal_momentum / config.inertia;
        let dt = 0.1;
        for _ in 0..2 {
            let steps = (settle / dt).round() as usize;
            for _ in 0..steps {
                let c = loops.step(Some(&earth), speed, dt);
                assert_eq!((c.thruster_torque.x, c.thruster_torque.z), (0.0, 0.0));
            }
            // Settled on a constant roll: T_cx = −k_x φ (Eq. 8.3.13), T_cz = −a_ψ T_cx.
            let c = loops.step(Some(&earth), speed, dt);
            let gains = config.whecon.gains;
            assert!((c.thruster_torque.x + gains.kx * 1e-3).abs() < 1e-3 * gains.kx * 1e-3);
            assert!((c.thruster_torque.z + gains.a_psi * c.thruster_torque.x).abs() < 1e-15);
            loops.reset();
        }
    }
}
