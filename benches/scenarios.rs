//! Whole scenarios end to end, as `aocs run` executes them (plant and flight software
//! construction, the step loop, the MCAP file, the summary), with every channel group
//! logged at 1 Hz, at 10 Hz, and "without logging": every group at 0 Hz, logged only at
//! the start and the end (the runner always writes a valid file; this is its floor).
//! Targets: 10 Hz logging costs at most 15 % over the run without it, 1 Hz at most 5 %.

mod support;

use std::path::Path;

use aocs::interrupt::Interrupt;
use aocs::resolve::{Overrides, planned_duration, resolve};
use aocs::run::{self, Exit, RunOptions};
use aocs::scenario::Scenario;
use aocs::scenario::edge::LogRates;
use criterion::{Criterion, criterion_group, criterion_main};

/// Log rate of every channel group in each variant \[Hz\] (0: the start and the end only).
const LOGGING: [(&str, f64); 3] = [("no_log", 0.0), ("log_1hz", 1.0), ("log_10hz", 10.0)];

fn run_once(scenario: &Scenario, overrides: &Overrides, options: &RunOptions, dir: &Path) {
    // As `aocs run --force`: the previous iteration's outputs go first.
    run::prepare_dir(dir, Some(Path::new(&scenario.file)), true).unwrap();
    let exit = run::execute(resolve(scenario, overrides).unwrap(), options, dir, &Interrupt::default());
    assert!(matches!(exit, Exit::Pass | Exit::Fail), "{exit:?}");
}

fn bench_scenario(c: &mut Criterion, file: &str, overrides: Overrides) {
    let base = support::load(file);
    let dir = std::env::temp_dir().join(format!("aocs-bench-{}-{}", base.edge.name, std::process::id()));
    let options = RunOptions { out_dir: Some(dir.clone()), force: true, quiet: true, ..RunOptions::default() };
    let duration = planned_duration(&base.edge, &overrides);
    let mut group = c.benchmark_group(format!("scenario/{}_{duration}s", base.edge.name));
    group.sample_size(10);
    for (label, rate) in LOGGING {
        let mut scenario = base.clone();
        let every = Some(rate);
        scenario.edge.sim.log =
            LogRates { truth_hz: every, sensors_hz: every, estimate_hz: every, commands_hz: every, wheels_hz: every };
        std::fs::create_dir_all(&dir).unwrap();
        group.bench_function(label, |b| b.iter(|| run_once(&scenario, &overrides, &options, &dir)));
    }
    group.finish();
    std::fs::remove_dir_all(&dir).ok();
}

/// One hour of GEO normal mode at 0.1 s on the GEO tests' loop (the harness: plant,
/// bus, FSW; no log). Target: a full day with 1 Hz MCAP under 1 s, so this hour should
/// take under 42 ms.
fn geo_normal_hour(c: &mut Criterion) {
    let mut group = c.benchmark_group("scenario/geo_normal_3600s");
    group.sample_size(10);
    group.bench_function("loop_no_log", |b| {
        b.iter_batched_ref(
            support::geo::normal_loop,
            |sim| {
                while sim.t() < 3600.0 {
                    let _ = sim.step(&[]);
                }
            },
            criterion::BatchSize::LargeInput,
        );
    });
    group.finish();
}

fn scenarios(c: &mut Criterion) {
    bench_scenario(c, "leo_rw_slew.toml", Overrides::default());
    geo_normal_hour(c);
}

criterion_group!(benches, scenarios);
criterion_main!(benches);
