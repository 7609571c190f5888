//! `Fsw::step` under hostile input: 100,000 random sensor frames and
//! telecommand sequences in total, spread over every implemented mode, with NaN,
//! infinities, subnormals, huge and negative values, every validity-flag pattern, stale
//! and backward frame times and out-of-range telecommand arguments. Every output must
//! be finite and within the configured limits, and non-finite data flagged valid must
//! raise the `non_finite_input` fault.
//!
//! The seed is printed; replay a run with `PROPTEST_RNG_SEED=<seed>` (as `scripts/test`
//! does). Run in the optimised build: `cargo test --release -p aocs-fsw --test
//! fsw_hostile_input -- --nocapture`.
#![allow(clippy::unwrap_used, clippy::indexing_slicing, clippy::panic)] // tests may panic

mod support;
use aocs_fsw::Vector3;
use aocs_fsw::fsw::{Fsw, FswConfig, Reading, SensorFrame, StepOutput, Telecommand};
use aocs_fsw::modes::{Fault, ModeId};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::sync::atomic::{AtomicUsize, Ordering};
use support::configs;
use support::hostile::{Clock, Corruption, FLAGS, Truth, clock, corruption, frame, scalars, telecommand, truth};

/// Cases and steps per case: 500 x 200 = 100,000 `Fsw::step` calls.
const CASES: u32 = 500;
const STEPS: usize = 200;

fn telecommands() -> impl Strategy<Value = Vec<Telecommand>> {
    prop_oneof![16 => Just(Vec::new()), 3 => vec(telecommand(), 1..3), 1 => vec(telecommand(), 3..12)]
}

fn flags(f: &mut SensorFrame) -> Vec<&mut bool> {
    let mut out = vec![
        &mut f.gyro.valid,
        &mut f.star_tracker.valid,
        &mut f.sun.valid,
        &mut f.coarse_sun.valid,
        &mut f.earth.valid,
        &mut f.magnetometer.valid,
        &mut f.navigation.valid,
    ];
    out.extend(f.wheel_speed.iter_mut().take(FLAGS - 7).map(|w| &mut w.valid));
    out
}

/// Where a step's frame comes from: random readings, or the coherent truth with a few
/// corruptions.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // one per step, generated and consumed in place
enum Source {
    Random(SensorFrame),
    Corrupted(Vec<Corruption>),
}

type Steps = Vec<(Clock, Source, Vec<Telecommand>)>;

/// The steps of a case: all random frames, or all coherent ones with corruptions.
fn steps() -> impl Strategy<Value = Steps> {
    let random = frame().prop_map(Source::Random).boxed();
    let corruptions = prop_oneof![3 => Just(Vec::new()), 1 => vec(corruption(), 1..4)];
    let corrupted = corruptions.prop_map(Source::Corrupted).boxed();
    prop_oneof![vec((clock(), random, telecommands()), STEPS), vec((clock(), corrupted, telecommands()), STEPS)]
}

/// One case: which of [`configs`], the truth of coherent frames, and the steps.
fn case() -> impl Strategy<Value = (usize, Truth, Steps)> {
    (0..configs().len(), truth(), steps())
}

fn finite(name: &str, xs: &[f64]) -> Result<(), TestCaseError> {
    prop_assert!(xs.iter().all(|x| x.is_finite()), "{name} not finite: {xs:?}");
    Ok(())
}

/// Every command within its configured limit, every telemetry value finite.
fn check_output(out: &StepOutput, c: &FswConfig) -> Result<(), TestCaseError> {
    let cmd = &out.commands;
    for (i, t) in cmd.wheel_torque.iter().enumerate() {
        let reaction = c.wheels.filter(|w| i < w.set.count).map(|w| w.set.max_torque[i]);
        let momentum = c.momentum_wheel.filter(|w| w.index == i).map(|w| w.max_torque);
        let max = reaction.or(momentum).unwrap_or(0.0);
        prop_assert!(t.is_finite() && t.abs() <= max, "wheel {i} torque {t} beyond {max}");
    }
    let max_dipole = c.max_dipole.unwrap_or(0.0);
    prop_assert!(cmd.dipole.iter().all(|m| m.is_finite() && m.abs() <= max_dipole), "dipole {:?}", cmd.dipole);
    prop_assert!(cmd.thruster_on_time.iter().all(|&t| (0.0..=c.period).contains(&t)), "{:?}", cmd.thruster_on_time);

    let tm = &out.telemetry;
    finite("time", &[tm.time, tm.time_in_mode, tm.error_angle])?;
    prop_assert!(tm.time_in_mode >= 0.0);
    for (name, q) in [("attitude", tm.attitude), ("target", tm.target), ("error quaternion", tm.error_quaternion)] {
        finite(name, &q.q)?;
        prop_assert!((q.norm() - 1.0).abs() < 1e-6, "{name} norm {}", q.norm());
    }
    for (name, v) in [
        ("rate", tm.rate),
        ("gyro_bias", tm.gyro_bias),
        ("attitude_sigma", tm.attitude_sigma),
        ("attitude_error", tm.attitude_error),
        ("torque_command", tm.torque_command),
        ("law.error", tm.law.error),
        ("law.relative_rate", tm.law.relative_rate),
        ("law.proportional", tm.law.proportional),
        ("law.derivative", tm.law.derivative),
        ("law.rate_feed_forward", tm.law.rate_feed_forward),
        ("law.acceleration_feed_forward", tm.law.acceleration_feed_forward),
        ("law.unsaturated", tm.law.unsaturated),
        ("law.torque", tm.law.torque),
    ] {
        finite(name, v.as_slice())?;
    }
    finite("law", &[tm.law.error_angle, tm.law.scale])?;
    finite("wheel_momentum", &tm.wheel_momentum)?;
    for e in tm.events.iter() {
        finite("event time", &[e.time])?;
    }
    Ok(())
}

/// Whether a reading flagged valid carries a non-finite value.
fn has_non_finite(f: &SensorFrame) -> bool {
    let v = |r: &Reading<Vector3>| r.valid && !r.value.iter().all(|x| x.is_finite());
    let nav = f.navigation.value;
    !f.time.is_finite()
        || v(&f.gyro)
        || v(&f.sun)
        || v(&f.coarse_sun)
        || v(&f.magnetometer)
        || (f.star_tracker.valid && !f.star_tracker.value.is_finite())
        || (f.earth.valid && !(f.earth.value.roll.is_finite() && f.earth.value.pitch.is_finite()))
        || f.wheel_speed.iter().any(|w| w.valid && !w.value.is_finite())
        || (f.navigation.valid
            && ![nav.position, nav.velocity, nav.sun_direction, nav.magnetic_field]
                .iter()
                .all(|x| x.iter().all(|c| c.is_finite())))
}

fn seed() -> u64 {
    std::env::var("PROPTEST_RNG_SEED").ok().and_then(|s| s.trim().parse().ok()).unwrap_or_else(|| {
        let now = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap_or_default();
        now.as_secs() ^ u64::from(now.subsec_nanos())
    })
}

#[test]
fn any_frame_and_telecommand_sequence_gives_finite_commands_within_limits() {
    let seed = seed();
    println!("PROPTEST_RNG_SEED={seed}");
    let configs = configs();
    let executed = AtomicUsize::new(0);
    let tracked = AtomicUsize::new(0);
    let with_tracker = AtomicUsize::new(0);
    let visits: [AtomicUsize; ModeId::COUNT] = core::array::from_fn(|_| AtomicUsize::new(0));
    let config =
        Config { cases: CASES, rng_seed: RngSeed::Fixed(seed), failure_persistence: None, ..Config::default() };
    let mut runner = TestRunner::new(config);
    let start = std::time::Instant::now();
    let result = runner.run(&case(), |(index, truth, steps)| {
        let c = configs[index];
        let mut fsw = Fsw::try_new(c).unwrap();
        let (mut t, mut stamp) = (0.0f64, 0.0f64);
        for (clock, source, tcs) in steps {
            t += match clock {
                Clock::Jitter(k) => k * c.period,
                _ => c.period,
            };
            stamp = match clock {
                Clock::Nominal | Clock::Jitter(_) => t,
                Clock::Stale => stamp,
                Clock::Back(d) => t - d,
                Clock::Set(x) => x,
            };
            let frame = match source {
                Source::Random(mut f) => {
                    f.time = stamp;
                    f
                }
                Source::Corrupted(corruptions) => {
                    let mut f = truth.frame(t);
                    f.time = stamp;
                    for c in corruptions {
                        match c {
                            Corruption::Value(i, x) => *scalars(&mut f)[i] = x,
                            Corruption::Flag(i, v) => *flags(&mut f)[i] = v,
                        }
                    }
                    f
                }
            };
            let out = fsw.step(&frame, &tcs);
            check_output(&out, &c)?;
            if has_non_finite(&frame) {
                prop_assert!(out.telemetry.faults.contains(Fault::NonFiniteInput), "{frame:?}");
            }
            visits[out.telemetry.mode.index()].fetch_add(1, Ordering::Relaxed);
            executed.fetch_add(1, Ordering::Relaxed);
            if c.fitted_sensors.star_tracker {
                with_tracker.fetch_add(1, Ordering::Relaxed);
            }
            if out.telemetry.updates.star_tracker {
                tracked.fetch_add(1, Ordering::Relaxed);
            }
        }
        Ok(())
    });
    let elapsed = start.elapsed().as_secs_f64();
    if let Err(e) = result {
        panic!("seed {seed}: {e}");
    }
    let steps = executed.load(Ordering::Relaxed);
    println!("{steps} steps in {elapsed:.1} s; steps per mode:");
    for m in ModeId::ALL {
        let n = visits[m.index()].load(Ordering::Relaxed);
        println!("  {:<24} {n}", m.name());
        assert!(n > 0, "{} never ran", m.name());
    }
    assert!(steps >= 100_000, "{steps} steps");
    // The coherent cases drive the estimator into tracking (not only the reject paths).
    let tracked = tracked.load(Ordering::Relaxed);
    println!("star-tracker updates accepted in {tracked} steps");
    let with_tracker = with_tracker.load(Ordering::Relaxed);
    assert!(tracked > with_tracker / 4, "{tracked} tracked of {with_tracker} steps with a star tracker");
}
