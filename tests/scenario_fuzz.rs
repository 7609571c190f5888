//! The scenario parser and the closed loop never panic on any file: the broken-scenario
//! corpus and the shipped scenarios, each mutated at random (bytes deleted, inserted or
//! replaced, numbers swapped for extreme or non-finite values, lines duplicated or
//! dropped). Every file is either rejected with a one-line `file[:line:col]: ...`
//! message, or accepted and then runs a few seconds closed loop without a panic.
//!
//! The seed is printed by proptest on failure; `PROPTEST_RNG_SEED` replays a run.

use std::path::{Path, PathBuf};

use aocs::interrupt::Interrupt;
use aocs::resolve::{Overrides, resolve};
use aocs::run::{self, RunOptions};
use aocs::scenario;
use proptest::prelude::*;

/// The `.toml` files of `dir` as (path, text).
fn files(dir: &str) -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut paths: Vec<PathBuf> = std::fs::read_dir(root.join(dir)).unwrap().map(|e| e.unwrap().path()).collect();
    paths.retain(|p| p.extension().is_some_and(|x| x == "toml"));
    paths.sort();
    paths.into_iter().map(|p| (p.display().to_string(), std::fs::read_to_string(&p).unwrap())).collect()
}

const EXTREMES: [&str; 10] = ["nan", "inf", "-inf", "-1.0", "0.0", "1e308", "-1e308", "1e-320", "99999999999", "\"x\""];

#[derive(Debug, Clone)]
enum Mutation {
    Delete { at: usize, len: usize },
    Insert { at: usize, bytes: Vec<u8> },
    Number { nth: usize, value: usize },
    DuplicateLine(usize),
    DropLine(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..40).prop_map(|(at, len)| Mutation::Delete { at, len }),
        (any::<usize>(), proptest::collection::vec(any::<u8>(), 1..12))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        (any::<usize>(), 0..EXTREMES.len()).prop_map(|(nth, value)| Mutation::Number { nth, value }),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        any::<usize>().prop_map(Mutation::DropLine),
    ]
}

/// Replaces the `nth` (mod count) number literal after an `=` with an extreme value.
fn swap_number(text: &str, nth: usize, value: &str) -> String {
    let spots: Vec<usize> = text.match_indices("= ").map(|(i, _)| i + 2).collect();
    let Some(&start) = spots.get(nth % spots.len().max(1)) else { return text.to_owned() };
    let end = text[start..].find(['\n', ',', ']']).map_or(text.len(), |e| start + e);
    format!("{}{value}{}", &text[..start], &text[end..])
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut bytes = text.as_bytes().to_vec();
    let lines: Vec<&str> = text.lines().collect();
    match m {
        Mutation::Delete { at, len } => {
            let at = at % bytes.len().max(1);
            bytes.drain(at..(at + len).min(bytes.len()));
        }
        Mutation::Insert { at, bytes: b } => {
            let at = at % (bytes.len() + 1);
            bytes.splice(at..at, b.iter().copied());
        }
        Mutation::Number { nth, value } => return swap_number(text, *nth, EXTREMES[*value]),
        Mutation::DuplicateLine(i) if !lines.is_empty() => {
            let i = i % lines.len();
            let mut l = lines.clone();
            l.insert(i, lines[i]);
            return l.join("\n");
        }
        Mutation::DropLine(i) if !lines.is_empty() => {
            let mut l = lines.clone();
            l.remove(i % lines.len());
            return l.join("\n");
        }
        _ => {}
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Parses `text`; an accepted file then runs 2 s closed loop into a temporary directory.
fn check(file: &str, text: &str) -> Result<(), TestCaseError> {
    match scenario::parse(file, text) {
        Err(e) => {
            let message = e.to_string();
            prop_assert!(message.starts_with(&format!("{file}:")), "{message}");
            prop_assert_eq!(message.lines().count(), 1, "{}", message);
        }
        Ok(s) => {
            let options = RunOptions { quiet: true, ..RunOptions::default() };
            let overrides = Overrides { duration: Some(2.0), ..Overrides::default() };
            match resolve(&s, &overrides) {
                Err(e) => {
                    let message = e.to_string();
                    prop_assert!(message.starts_with(&format!("{file}:")), "{message}");
                    prop_assert_eq!(message.lines().count(), 1, "{}", message);
                }
                Ok(r) => {
                    // A directory per test thread: the two tests run at once.
                    let thread =
                        format!("{:?}", std::thread::current().id()).replace(|c: char| !c.is_ascii_alphanumeric(), "");
                    let dir = std::env::temp_dir().join(format!("aocs-fuzz-{}-{thread}", std::process::id()));
                    run::prepare_dir(&dir, Some(Path::new(file)), true).unwrap();
                    let exit = run::execute(r, &options, &dir, &Interrupt::default());
                    prop_assert!(exit != run::Exit::BadInput, "a resolved scenario is never bad input");
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 6000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_scenarios_never_panic(index in any::<usize>(), mutations in proptest::collection::vec(mutation(), 1..4)) {
        // Half the cases mutate a shipped scenario, so that many stay valid and run.
        let corpus = files(if index % 2 == 0 { "configs" } else { "tests/broken_scenarios" });
        let (file, text) = &corpus[(index / 2) % corpus.len()];
        let mutated = mutations.iter().fold(text.clone(), |t, m| apply(&t, m));
        check(file, &mutated)?;
    }
}

#[test]
fn every_corpus_file_as_is_never_panics() {
    for (file, text) in files("tests/broken_scenarios").into_iter().chain(files("configs")) {
        check(&file, &text).unwrap();
    }
}
