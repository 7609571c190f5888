//! Arbitrary bytes into the scenario parser: an error naming the file, or a scenario,
//! never a panic. Seed the corpus with `tests/broken_scenarios/` and `configs/`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    match aocs::scenario::parse("fuzz.toml", &text) {
        Ok(_) => {}
        Err(e) => assert!(e.to_string().starts_with("fuzz.toml:"), "{e}"),
    }
});
