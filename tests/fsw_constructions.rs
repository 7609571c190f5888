//! One run constructs its flight software once: `aocs run` on a shipped scenario makes
//! exactly one `Fsw::try_new` call (the counter of `aocs::resolve`, alone in this test
//! binary so no other test shares it).

use aocs::interrupt::Interrupt;
use aocs::resolve::{Overrides, fsw_constructions, resolve};
use aocs::run::{self, Exit, RunOptions};

#[test]
fn a_run_constructs_the_flight_software_once() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/leo_rw_slew.toml");
    let dir = std::env::temp_dir().join(format!("aocs-fsw-constructions-{}", std::process::id()));
    let before = fsw_constructions();
    let scenario = aocs::scenario::load(&path).unwrap();
    let resolved = resolve(&scenario, &Overrides { ci: true, ..Overrides::default() }).unwrap();
    run::prepare_dir(&dir, Some(&path), true).unwrap();
    let options = RunOptions { quiet: true, ..RunOptions::default() };
    assert_eq!(run::execute(resolved, &options, &dir, &Interrupt::default()), Exit::Pass);
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(fsw_constructions() - before, 1);
}
