//! The flight software `aocs.Fsw.from_scenario` builds (`aocs::resolve::resolve(..).fsw`,
//! the constructor `crates/aocs-py/src/fsw.rs` calls) is the runner's: stepped on the
//! harness's own sensor frames and timeline telecommands for the first 1,000 FSW cycles
//! of every shipped scenario, its outputs equal the harness FSW's bit for bit.

use aocs::closed_loop::Harness;
use aocs::closed_loop::events::What;
use aocs::fsw::fsw::Telecommand;
use aocs::fsw::modes::ModeId;
use aocs::resolve::{Overrides, resolve};

/// FSW cycles compared per scenario.
const CYCLES: usize = 1_000;

/// Steps a second, separately resolved FSW beside the harness of `name` (with `extra`
/// telecommands on its timeline); returns the cycles compared (fewer than [`CYCLES`]
/// only for a run that ends first) and the telecommands passed to both.
fn compare(name: &str, overrides: &Overrides, extra: &[(f64, Telecommand)]) -> (usize, usize) {
    let scenario = aocs::shipped::find(std::path::Path::new(name)).unwrap().load_with(&[]).unwrap();
    let mut standalone = resolve(&scenario, overrides).unwrap().fsw;
    let mut harness = Harness::new(resolve(&scenario, overrides).unwrap()).unwrap();
    for (time, command) in extra {
        harness.send_at(*time, *command);
    }
    let (mut cycles, mut telecommands) = (0, 0);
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
            telecommands += sent.len();
            let out = standalone.step(harness.frame(), &sent);
            // Debug text of f64 is its shortest round trip: equal text is equal bits
            // (and tells -0.0 from 0.0 and shows NaN, unlike `==`).
            let (ours, runner) = (format!("{:?}", out), format!("{:?}", harness.last_output()));
            assert!(ours == runner, "{name} cycle {cycles}: {ours}\n!=\n{runner}");
            cycles += 1;
        }
        harness.end_step().unwrap();
    }
    (cycles, telecommands)
}

#[test]
fn every_shipped_scenario_flies_the_runners_flight_software() {
    for e in aocs::shipped::EMBEDDED {
        let (cycles, _) = compare(e.name, &Overrides::default(), &[]);
        assert_eq!(cycles, CYCLES, "{} ended before {CYCLES} FSW cycles", e.name);
    }
}

#[test]
fn the_ci_variants_fly_the_runners_flight_software() {
    for e in aocs::shipped::EMBEDDED {
        let scenario = aocs::shipped::find(std::path::Path::new(e.name)).unwrap().load_with(&[]).unwrap();
        if scenario.edge.ci.is_some() {
            let (cycles, _) = compare(e.name, &Overrides { ci: true, ..Overrides::default() }, &[]);
            assert!(cycles > 0, "{}", e.name);
        }
    }
}

/// The shipped timelines send nothing in the first 1,000 cycles: a command to safe mode
/// at 50 s checks that telecommands reach both alike.
#[test]
fn a_telecommand_reaches_both_alike() {
    let to_safe = (50.0, Telecommand::GoToMode(ModeId::Safe));
    assert_eq!(compare("leo_rw_slew", &Overrides::default(), &[to_safe]), (CYCLES, 1));
}
