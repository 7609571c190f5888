//! The flight software `aocs.Fsw.from_scenario` builds (`aocs::resolve::resolve(..).fsw`,
//! the constructor `crates/aocs-py/src/fsw.rs` calls) is the runner's: stepped on the
//! harness's own sensor frames and timeline telecommands for the first 1,000 FSW cycles
//! of every shipped scenario, its outputs equal the harness FSW's bit for bit.

use aocs::closed_loop::Harness;
use aocs::closed_loop::events::What;
use aocs::fsw::fsw::Telecommand;
use aocs::resolve::{Overrides, resolve};

/// FSW cycles compared per scenario.
const CYCLES: usize = 1_000;

/// Steps a second, separately resolved FSW beside the harness of `name`; returns the
/// cycles compared (fewer than [`CYCLES`] only for a run that ends first).
fn compare(name: &str, overrides: &Overrides) -> usize {
    let scenario = aocs::shipped::find(std::path::Path::new(name)).unwrap().load_with(&[]).unwrap();
    let mut standalone = resolve(&scenario, overrides).unwrap().fsw;
    let mut harness = Harness::new(resolve(&scenario, overrides).unwrap()).unwrap();
    let mut cycles = 0;
    while cycles < CYCLES && !harness.finished() {
        if harness.begin_step(&[]) {
            let sent: Vec<Telecommand> = harness
                .events()
                .iter()
                .filter_map(|e| match e.what {
                    What::Telecommand { command, .. } => Some(command),
                    _ => None,
                })
                .collect();
            let out = standalone.step(harness.frame(), &sent);
            // Debug text of f64 is its shortest round trip: equal text is equal bits
            // (and tells -0.0 from 0.0 and shows NaN, unlike `==`).
            let (ours, runner) = (format!("{:?}", out), format!("{:?}", harness.last_output()));
            assert!(ours == runner, "{name} cycle {cycles}: {ours}\n!=\n{runner}");
            cycles += 1;
        }
        harness.end_step().unwrap();
    }
    cycles
}

#[test]
fn every_shipped_scenario_flies_the_runners_flight_software() {
    for e in aocs::shipped::EMBEDDED {
        assert_eq!(compare(e.name, &Overrides::default()), CYCLES, "{} ended before {CYCLES} FSW cycles", e.name);
    }
}

#[test]
fn the_ci_variants_fly_the_runners_flight_software() {
    for e in aocs::shipped::EMBEDDED {
        let scenario = aocs::shipped::find(std::path::Path::new(e.name)).unwrap().load_with(&[]).unwrap();
        if scenario.edge.ci.is_some() {
            assert!(compare(e.name, &Overrides { ci: true, ..Overrides::default() }) > 0, "{}", e.name);
        }
    }
}
