//! Whole scenarios end to end, as `aocs run` executes them (plant and flight software
//! construction, the step loop, the MCAP file, the summary), with the MCAP log at the
//! scenario's 1 Hz, at 10 Hz, and "without logging": one log sample at t = 0 only (the
//! runner always writes a valid file; this is its floor). Issue 10 target: 10 Hz
//! logging costs at most 15 % over the run without it.

mod support;

use std::path::Path;

use aocs::closed_loop::ClosedLoop;
use aocs::interrupt::Interrupt;
use aocs::run::{self, Exit, RunOptions};
use aocs::scenario::Scenario;
use aocs::scenario::si::Overrides;
use criterion::{Criterion, criterion_group, criterion_main};

/// Log rates of the variants [Hz]; `None` means one sample in the whole run.
const LOGGING: [(&str, Option<f64>); 3] = [("no_log", None), ("log_1hz", Some(1.0)), ("log_10hz", Some(10.0))];

fn run_once(scenario: &Scenario, options: &RunOptions, dir: &Path) {
    let mut sim = ClosedLoop::try_new(scenario, &options.overrides).unwrap();
    let exit = run::execute(scenario, options, dir, &mut sim, &Interrupt::default());
    assert!(matches!(exit, Exit::Pass | Exit::Fail), "{exit:?}");
}

fn bench_scenario(c: &mut Criterion, file: &str, overrides: Overrides) {
    let base = support::load(file);
    let dir = std::env::temp_dir().join(format!("aocs-bench-{}-{}", base.edge.name, std::process::id()));
    let options =
        RunOptions { out_dir: Some(dir.clone()), overrides, force: true, quiet: true, ..RunOptions::default() };
    let duration = base.duration(&overrides);
    let mut group = c.benchmark_group(format!("scenario/{}_{duration}s", base.edge.name));
    group.sample_size(10);
    for (label, rate) in LOGGING {
        let mut scenario = base.clone();
        scenario.edge.sim.log_rate_hz = rate.unwrap_or(1.0 / duration);
        std::fs::create_dir_all(&dir).unwrap();
        group.bench_function(label, |b| b.iter(|| run_once(&scenario, &options, &dir)));
    }
    group.finish();
    std::fs::remove_dir_all(&dir).ok();
}

/// One hour of GEO normal mode at 0.1 s on the GEO tests' loop (plant, bus, FSW; no
/// runner, no log: the runner has no GEO scenario yet). Issue 10 target: a full day
/// with 1 Hz MCAP under 1 s, so this hour should take under 42 ms.
fn geo_normal_hour(c: &mut Criterion) {
    let mut group = c.benchmark_group("scenario/geo_normal_3600s");
    group.sample_size(10);
    group.bench_function("loop_no_log", |b| {
        b.iter_batched_ref(
            support::geo::normal_loop,
            |sim| {
                while sim.t < 3600.0 {
                    sim.step(&[]);
                }
            },
            criterion::BatchSize::LargeInput,
        );
    });
    group.finish();
}

fn scenarios(c: &mut Criterion) {
    bench_scenario(c, "leo_rw_slew.toml", Overrides { ci: true, ..Overrides::default() });
    geo_normal_hour(c);
}

criterion_group!(benches, scenarios);
criterion_main!(benches);
