//! Arbitrary bytes as a sequence of sensor frames and telecommands through `Fsw::step`
//! of one of the three example missions (the GEO one also with a redundant thruster
//! branch and the thruster check on): every output finite and within its limits,
//! never a panic. Bytes are read as little-endian f64 values and flag bytes in field
//! order; running out of bytes ends the case.
#![no_main]

use aocs_fsw::Vector3;
use aocs_fsw::attitude::Quaternion;
use aocs_fsw::fsw::{
    EarthAngles, Fsw, FswConfig, Navigation, ParameterTable, Reading, SensorFrame, StepOutput, Telecommand,
    ThrusterBranch,
};
use aocs_fsw::modes::ModeId;
use aocs_fsw::modes::fdir::MonitorConfig;
use libfuzzer_sys::fuzz_target;

struct Input<'a>(&'a [u8]);

impl Input<'_> {
    fn byte(&mut self) -> Option<u8> {
        let (first, rest) = self.0.split_first()?;
        self.0 = rest;
        Some(*first)
    }
    fn f64(&mut self) -> Option<f64> {
        let (bytes, rest) = self.0.split_first_chunk::<8>()?;
        self.0 = rest;
        Some(f64::from_le_bytes(*bytes))
    }
    fn vector(&mut self) -> Option<Vector3> {
        Some(Vector3::new(self.f64()?, self.f64()?, self.f64()?))
    }
    fn reading<T>(&mut self, value: impl FnOnce(&mut Self) -> Option<T>) -> Option<Reading<T>> {
        let valid = self.byte()? & 1 == 1;
        Some(Reading { valid, value: value(self)? })
    }
    fn frame(&mut self, time: f64) -> Option<SensorFrame> {
        let mut f = SensorFrame {
            time: if self.byte()? & 7 == 0 { self.f64()? } else { time },
            gyro: self.reading(Self::vector)?,
            star_tracker: self.reading(|s| Some(Quaternion::new(s.f64()?, s.f64()?, s.f64()?, s.f64()?)))?,
            sun: self.reading(Self::vector)?,
            coarse_sun: self.reading(Self::vector)?,
            earth: self.reading(|s| Some(EarthAngles { roll: s.f64()?, pitch: s.f64()? }))?,
            magnetometer: self.reading(Self::vector)?,
            navigation: self.reading(|s| {
                Some(Navigation {
                    position: s.vector()?,
                    velocity: s.vector()?,
                    sun_direction: s.vector()?,
                    magnetic_field: s.vector()?,
                })
            })?,
            ..SensorFrame::default()
        };
        for slot in &mut f.wheel_speed {
            *slot = self.reading(Self::f64)?;
        }
        Some(f)
    }
    fn telecommand(&mut self) -> Option<Telecommand> {
        Some(match self.byte()? % 6 {
            0 => Telecommand::GoToMode(ModeId::from_index(self.byte()? % ModeId::COUNT as u8)?),
            1 => Telecommand::PointAt(Quaternion::new(self.f64()?, self.f64()?, self.f64()?, self.f64()?)),
            2 => Telecommand::SetWheelHealth { wheel: self.byte()?, healthy: self.byte()? & 1 == 1 },
            3 => Telecommand::LoadParameters {
                activate_at: self.f64()?,
                table: ParameterTable::PointingBandwidth { natural_frequency: self.f64()?, damping: self.f64()? },
            },
            4 => Telecommand::SelectThrusterBranch(if self.byte()? & 1 == 1 {
                ThrusterBranch::Redundant
            } else {
                ThrusterBranch::Primary
            }),
            _ => Telecommand::LoadParameters {
                activate_at: self.f64()?,
                table: ParameterTable::SunSensorBias(self.vector()?),
            },
        })
    }
}

/// Every command finite and within its configured limit, the attitude telemetry finite.
fn check(out: &StepOutput, c: &FswConfig) {
    for (i, t) in out.commands.wheel_torque.iter().enumerate() {
        let reaction = c.wheels.filter(|w| i < w.set.count).map(|w| w.set.max_torque[i]);
        let momentum = c.momentum_wheel.filter(|w| w.index == i).map(|w| w.max_torque);
        let max = reaction.or(momentum).unwrap_or(0.0);
        assert!(t.is_finite() && t.abs() <= max, "wheel {i} torque {t} beyond {max}");
    }
    let max_dipole = c.max_dipole.unwrap_or(0.0);
    assert!(out.commands.dipole.iter().all(|m| m.is_finite() && m.abs() <= max_dipole));
    assert!(out.commands.thruster_on_time.iter().all(|t| (0.0..=c.period).contains(t)));
    let tm = &out.telemetry;
    assert!(tm.attitude.q.iter().chain(&tm.target.q).all(|x| x.is_finite()));
    assert!(tm.rate.iter().chain(&tm.torque_command).chain(&tm.attitude_error).all(|x| x.is_finite()));
}

/// `c` with a second thruster branch like its first and the thruster check on.
fn redundant_thrusters(mut c: FswConfig) -> FswConfig {
    if let Some(t) = c.thrusters.as_mut() {
        t.redundant = Some(t.set);
    }
    c.fdir.thruster_check = Some(MonitorConfig { threshold: 0.1, time_constant: 0.5, persistence: 1.0 });
    c
}

fuzz_target!(|data: &[u8]| {
    let mut input = Input(data);
    let Some(which) = input.byte() else { return };
    let config = match which % 4 {
        0 => FswConfig::example_three_axis(),
        1 => FswConfig::example_geo(),
        2 => redundant_thrusters(FswConfig::example_geo()),
        _ => FswConfig::example_spinner(),
    };
    let Ok(mut fsw) = Fsw::try_new(config) else { panic!("the example configurations are valid") };
    let mut t = 0.0;
    while let Some(frame) = input.frame(t) {
        let count = input.byte().map_or(0, |b| usize::from(b % 4).saturating_sub(1));
        let tcs: Vec<Telecommand> = (0..count).map_while(|_| input.telecommand()).collect();
        check(&fsw.step(&frame, &tcs), &config);
        t += config.period;
    }
});
