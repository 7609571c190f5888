//! From a body-torque request to thruster on-times, by the modulation of the mode's
//! profile ([`ThrusterModulation`]):
//!
//! - `pwpf`: an optional PWPF modulator per body axis (Sidi §9.3.2, Eqs. 9.3.1-9.3.10)
//!   followed by the paired-set selection (§9.2.2, Eqs. 9.2.4-9.2.7);
//! - `pwm`: one pulse per axis and sample from the pulse-width modulator (§9.4, Eq.
//!   9.4.6 or 9.4.4) followed by the same selection;
//! - `four_thruster`: the selection by region of a set of four (§9.5, Eqs. 9.5.1-9.5.3).
//!
//! A modulator's signed firing time `t_on` in the sample `T` stands for the axis torque
//! `u_max t_on / T`; the selection turns the three axis torques into the on-times of the
//! set. With `u_max` equal to the axis torque of a firing pair, the thruster fires for
//! the modulator's time.
//!
//! With a redundant branch configured (Sidi §1.2.1), the chain flies one branch at a
//! time: the primary set's on-times occupy the first slots of the command, the
//! redundant set's the slots after them. A primary set of four without opposing pairs
//! flies every modulation through the four-thruster selection.

use super::{ThrusterBranch, ThrustersConfig};
use crate::Vector3;
use crate::actuation::{
    FourThrusterConfig, FourThrusterControl, Pwm, PwmConfig, PwmLaw, Pwpf, PwpfConfig, ThrusterSelection,
    ThrusterSetConfig,
};
use crate::capacity::MAX_THRUSTERS;
use crate::error::{ConfigError, Problem};
use crate::modes::ThrusterModulation;

/// Which modulator shapes the torque request.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Modulation {
    /// Straight to the selection: the on-time of each sample delivers the mean torque.
    Direct,
    /// The three-axis modulation the mode's profile chooses (`pwpf`: the PWPF of the
    /// thruster configuration, direct when not configured).
    Attitude(ThrusterModulation),
    /// The integrating modulators of the momentum-bias loops.
    Bias,
}

/// Three single-axis modulators (reset to rest on each mode entry).
#[derive(Debug, Clone)]
struct AxisModulators {
    active: [Pwpf; 3],
    u_max: [f64; 3],
}

impl AxisModulators {
    fn try_new(configs: &[PwpfConfig; 3]) -> Result<Self, ConfigError> {
        let [x, y, z] = configs;
        let active = [Pwpf::try_new(*x)?, Pwpf::try_new(*y)?, Pwpf::try_new(*z)?];
        Ok(Self { active, u_max: [x.u_max, y.u_max, z.u_max] })
    }

    /// The mean axis torques [N·m] of the pulses the modulators fire over `dt` [s] for
    /// the request `torque` [N·m].
    fn step(&mut self, torque: &Vector3, dt: f64) -> Vector3 {
        let mut out = Vector3::zeros();
        for ((m, (o, u)), t) in self.active.iter_mut().zip(out.iter_mut().zip(self.u_max)).zip(torque.iter()) {
            let pulse = m.step(*t, dt);
            *o = if pulse.invalid || dt <= 0.0 { 0.0 } else { u * pulse.on_time / dt };
        }
        out
    }
}

/// The pulse-width modulator of each body axis (Sidi §9.4) at the torque level of one
/// thruster about that axis.
#[derive(Debug, Clone)]
struct AxisPwm {
    pwm: [Pwm; 3],
    level: [f64; 3],
}

impl AxisPwm {
    fn try_new(set: &ThrusterSetConfig, law: PwmLaw) -> Result<Self, ConfigError> {
        let level = axis_torque_levels(set);
        let make = |torque_level: f64| {
            Pwm::try_new(PwmConfig { torque_level, sample_time: set.sample_time, min_pulse: set.min_on_time, law })
        };
        let [x, y, z] = level;
        Ok(Self { pwm: [make(x)?, make(y)?, make(z)?], level })
    }

    /// The mean axis torques [N·m] of this sample's pulses for the command `torque`
    /// [N·m] over the sample `dt` \[s\].
    fn step(&self, torque: &Vector3, dt: f64) -> Vector3 {
        let mut out = Vector3::zeros();
        for ((p, (o, u)), t) in self.pwm.iter().zip(out.iter_mut().zip(self.level)).zip(torque.iter()) {
            let pulse = p.step(*t);
            *o = if pulse.input_invalid || dt <= 0.0 { 0.0 } else { u * pulse.width / dt };
        }
        out
    }
}

/// The largest torque one thruster of `set` gives about each body axis [N·m] (the PWM
/// torque level `F Δ`, Eq. 9.4.6).
fn axis_torque_levels(set: &ThrusterSetConfig) -> [f64; 3] {
    let mut out = [0.0_f64; 3];
    for t in set.thrusters.iter().take(set.count) {
        for (o, x) in out.iter_mut().zip(t.torque().iter()) {
            *o = o.max(libm::fabs(*x));
        }
    }
    out
}

/// The four-thruster selection of a set of exactly four thrusters, their torques `F Δ`
/// taken from the geometry (Sidi §9.5).
///
/// # Errors
/// A set of another size ([`Problem::Unsupported`]) and those of
/// [`FourThrusterControl::try_new`].
pub(crate) fn four_thruster_control(set: &ThrusterSetConfig) -> Result<FourThrusterControl, ConfigError> {
    if set.count != 4 {
        return Err(ConfigError::new("thrusters.set.count", Problem::Unsupported));
    }
    let torque = |i: usize| set.thrusters.get(i).map(|t| t.torque()).unwrap_or_default();
    FourThrusterControl::try_new(FourThrusterConfig {
        torques: [torque(0), torque(1), torque(2), torque(3)],
        sample_time: set.sample_time,
        min_on_time: set.min_on_time,
    })
}

/// The thruster actuation of the flight software.
#[derive(Debug, Clone)]
pub struct ThrusterChain {
    set: ThrusterSetConfig,
    /// The paired-set selection of the primary set, if it pairs up.
    selection: Option<ThrusterSelection>,
    /// The four-thruster selection, for a primary set of four that spans.
    four: Option<FourThrusterControl>,
    redundant: Option<ThrusterSelection>,
    branch: ThrusterBranch,
    attitude: Option<AxisModulators>,
    pwm: Option<AxisPwm>,
    bias: Option<AxisModulators>,
}

impl ThrusterChain {
    /// Builds the selections (pseudo-inverses and the four-thruster inverses computed
    /// once) and the modulators (the PWM at the law `pwm`).
    ///
    /// # Errors
    /// From [`ThrusterSelection::try_new`] when the primary set is not a set of four that
    /// [`four_thruster_control`] accepts either, [`Pwpf::try_new`] and [`Pwm::try_new`].
    pub fn try_new(config: &ThrustersConfig, bias: Option<&[PwpfConfig; 3]>, pwm: PwmLaw) -> Result<Self, ConfigError> {
        let four = four_thruster_control(&config.set).ok();
        let selection = match (ThrusterSelection::try_new(config.set), &four) {
            (Ok(s), _) => Some(s),
            (Err(_), Some(_)) => None,
            (Err(e), None) => return Err(e),
        };
        Ok(Self {
            set: config.set,
            pwm: selection.as_ref().map(|_| AxisPwm::try_new(&config.set, pwm)).transpose()?,
            selection,
            four,
            redundant: config.redundant.map(ThrusterSelection::try_new).transpose()?,
            branch: ThrusterBranch::Primary,
            attitude: config.pwpf.as_ref().map(AxisModulators::try_new).transpose()?,
            bias: bias.map(AxisModulators::try_new).transpose()?,
        })
    }

    /// Restores every modulator to rest (mode entry).
    pub fn reset(&mut self) {
        for m in [&mut self.attitude, &mut self.bias].into_iter().flatten() {
            m.active.iter_mut().for_each(Pwpf::reset);
        }
    }

    /// On-times \[s\] that deliver the body torque `torque` [N·m] over the sample `dt` \[s\]
    /// through the modulation `modulation`.
    pub fn on_times(&mut self, torque: &Vector3, modulation: Modulation, dt: f64) -> [f64; MAX_THRUSTERS] {
        let four_thruster = modulation == Modulation::Attitude(ThrusterModulation::FourThruster);
        if let (Some(four), true) = (&self.four, four_thruster || self.paired_selection().is_none()) {
            return four.step(torque).on_time;
        }
        let request = match modulation {
            Modulation::Direct | Modulation::Attitude(ThrusterModulation::FourThruster) => *torque,
            Modulation::Attitude(ThrusterModulation::Pwpf) => match self.attitude.as_mut() {
                Some(m) => m.step(torque, dt),
                None => *torque,
            },
            Modulation::Attitude(ThrusterModulation::Pwm) => self.pwm.as_ref().map_or(*torque, |p| p.step(torque, dt)),
            Modulation::Bias => self.bias.as_mut().map_or(*torque, |m| m.step(torque, dt)),
        };
        let mut out = [0.0; MAX_THRUSTERS];
        if let Some((selection, offset)) = self.active() {
            let branch = selection.step(&request).on_time;
            for (o, t) in out.iter_mut().skip(offset).zip(branch) {
                *o = t;
            }
        }
        out
    }

    /// Mean torque [N·m] of the active branch's on-times in `on_time` \[s\] over one sample.
    pub fn realised_torque(&self, on_time: &[f64; MAX_THRUSTERS]) -> Vector3 {
        let Some((selection, offset)) = self.active() else {
            return self.four.as_ref().map_or(Vector3::zeros(), |f| f.realised_torque(on_time));
        };
        let mut branch = [0.0; MAX_THRUSTERS];
        for (b, t) in branch.iter_mut().zip(on_time.iter().skip(offset)) {
            *b = *t;
        }
        selection.realised_torque(&branch)
    }

    /// The branch flown.
    pub const fn branch(&self) -> ThrusterBranch {
        self.branch
    }

    /// Flies `branch`, with the modulators at rest when it changes; `false` (nothing
    /// changes) for a redundant branch that is not configured.
    pub fn select(&mut self, branch: ThrusterBranch) -> bool {
        if branch == ThrusterBranch::Redundant && self.redundant.is_none() {
            return false;
        }
        if branch != self.branch {
            self.branch = branch;
            self.reset();
        }
        true
    }

    /// The paired selection of the branch flown and the index of its first on-time
    /// slot (`None` for a primary set without pairs).
    fn active(&self) -> Option<(&ThrusterSelection, usize)> {
        match (&self.redundant, self.branch) {
            (Some(r), ThrusterBranch::Redundant) => Some((r, self.set.count)),
            _ => self.selection.as_ref().map(|s| (s, 0)),
        }
    }

    /// The paired selection of the branch flown, if any.
    fn paired_selection(&self) -> Option<&ThrusterSelection> {
        self.active().map(|(s, _)| s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuation::ThrusterSetConfig;
    use crate::fsw::example_geo::six_thruster_set;

    fn config(pwpf: Option<[PwpfConfig; 3]>) -> ThrustersConfig {
        let thrusters = six_thruster_set(10.0);
        let set = ThrusterSetConfig { count: 6, thrusters, sample_time: 0.1, min_on_time: 0.002 };
        ThrustersConfig { set, pwpf, redundant: Some(set) }
    }

    #[test]
    fn direct_selection_delivers_the_mean_torque() {
        let mut chain = ThrusterChain::try_new(&config(None), None, PwmLaw::MomentumMatched).unwrap();
        let torque = Vector3::new(1.0, -2.0, 0.5);
        let on = chain.on_times(&torque, Modulation::Attitude(ThrusterModulation::Pwpf), 0.1);
        assert!((chain.realised_torque(&on) - torque).amax() < 1e-12);
    }

    #[test]
    fn the_redundant_branch_fires_from_the_slots_after_the_primary_set() {
        let mut chain = ThrusterChain::try_new(&config(None), None, PwmLaw::MomentumMatched).unwrap();
        let torque = Vector3::new(1.0, -2.0, 0.5);
        let primary = chain.on_times(&torque, Modulation::Direct, 0.1);
        assert!(chain.select(ThrusterBranch::Redundant) && chain.select(ThrusterBranch::Redundant));
        assert_eq!(chain.branch(), ThrusterBranch::Redundant);
        let redundant = chain.on_times(&torque, Modulation::Direct, 0.1);
        assert!(redundant.iter().take(6).all(|t| *t == 0.0));
        assert_eq!(redundant.get(6..12), primary.get(..6));
        assert!((chain.realised_torque(&redundant) - torque).amax() < 1e-12);
        // The primary slots no longer count as delivered torque.
        assert!(chain.realised_torque(&primary).amax() < 1e-12);
    }

    #[test]
    fn integrating_modulator_fires_the_commanded_impulse_in_bits() {
        // K/τ = 1 /s: V integrates the impulse error; one 2 ms, 10 N·m bit = 0.02 N·m·s.
        let bit = PwpfConfig { gain: 1.0e6, time_constant: 1.0e6, u_on: 0.02, u_off: 0.0, u_max: 10.0 };
        let mut chain = ThrusterChain::try_new(&config(None), Some(&[bit; 3]), PwmLaw::MomentumMatched).unwrap();
        let torque = Vector3::new(1e-3, 0.0, -2e-4);
        let (mut impulse, mut pulses) = (Vector3::zeros(), 0);
        for _ in 0..20_000 {
            let on = chain.on_times(&torque, Modulation::Bias, 0.1);
            pulses += on.iter().filter(|t| **t > 0.0).count();
            impulse += chain.realised_torque(&on) * 0.1;
        }
        // 2,000 s: 2 N·m·s about X (100 bits) and -0.4 N·m·s about Z (20 bits), to one bit.
        let expected = torque * 2000.0;
        assert!((impulse - expected).amax() <= 0.02 + 1e-9, "{impulse:?}");
        assert!((115..=125).contains(&pulses), "{pulses}");
    }

    #[test]
    fn pwm_fires_one_momentum_matched_pulse_per_axis() {
        // Six 10 N thrusters at 1 m (six_thruster_set): F Δ = 10 N·m about X.
        let mut chain = ThrusterChain::try_new(&config(None), None, PwmLaw::MomentumMatched).unwrap();
        let torque = Vector3::new(2.0, 0.0, 0.0);
        let on = chain.on_times(&torque, Modulation::Attitude(ThrusterModulation::Pwm), 0.1);
        // Eq. 9.4.6: tp = T tor / (F Δ) = 0.1 · 2 / 10 = 20 ms, the momentum of the request.
        assert!((chain.realised_torque(&on) - torque).amax() < 1e-12);
        let levels = axis_torque_levels(&config(None).set);
        assert!(on.iter().filter(|t| **t > 0.0).all(|t| (t * levels[0] - 0.2).abs() < 1e-12), "{on:?}");
        // Below the minimum pulse (2 ms, i.e. 0.2 N·m) nothing fires.
        let small = chain.on_times(&Vector3::new(0.1, 0.0, 0.0), Modulation::Attitude(ThrusterModulation::Pwm), 0.1);
        assert!(small.iter().all(|t| *t == 0.0));
    }

    #[test]
    fn a_tetrahedral_set_flies_the_four_thruster_selection() {
        use crate::actuation::Thruster;
        // Four 1 N thrusters at the corners of a cube, each thrusting tangentially so that
        // their torques point along the tetrahedron's axes (Sidi §9.5).
        let corners = [
            Vector3::new(1.0, 1.0, 1.0),
            Vector3::new(1.0, -1.0, -1.0),
            Vector3::new(-1.0, 1.0, -1.0),
            Vector3::new(-1.0, -1.0, 1.0),
        ];
        let mut thrusters = [Thruster::default(); MAX_THRUSTERS];
        for (t, a) in thrusters.iter_mut().zip(corners) {
            let r = a.cross(&Vector3::x()).try_normalize(0.0).unwrap_or(Vector3::y());
            *t = Thruster { position: r, direction: r.cross(&a).normalize(), force: 1.0 };
        }
        let set = ThrusterSetConfig { count: 4, thrusters, sample_time: 0.1, min_on_time: 0.0 };
        let mut chain = ThrusterChain::try_new(
            &ThrustersConfig { set, pwpf: None, redundant: None },
            None,
            PwmLaw::MomentumMatched,
        )
        .unwrap();
        let torque = Vector3::new(0.1, -0.2, 0.05);
        for m in [Modulation::Attitude(ThrusterModulation::FourThruster), Modulation::Direct] {
            let on = chain.on_times(&torque, m, 0.1);
            assert!((chain.realised_torque(&on) - torque).amax() < 1e-12, "{on:?}");
            assert!(on.iter().all(|t| *t >= 0.0) && on.iter().skip(4).all(|t| *t == 0.0));
        }
    }
}
