//! What a mode does is read in one place: `modes/` (`ModeBehaviour::of` and the mode
//! rules). Outside it no flight code branches on a mode: no `match` arm, comparison or
//! `matches!` on a `ModeId` variant (the example missions, which are data, and test
//! code may name modes).

#![allow(clippy::unwrap_used, clippy::panic)]

use std::path::{Path, PathBuf};

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The lines of `text` before its unit-test module.
fn flight_code(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines().enumerate().take_while(|(_, l)| !l.starts_with("#[cfg(test)]")).map(|(i, l)| (i + 1, l))
}

/// Whether `line` branches on a mode: `ModeId::X =>`, `ModeId::X |`, `== ModeId::X`,
/// `!= ModeId::X` or `matches!(…, ModeId::X…)`.
fn branches_on_a_mode(line: &str) -> bool {
    let code = line.split("//").next().unwrap_or("");
    let after = |i: usize| code[i + "ModeId::".len()..].trim_start_matches(|c: char| c.is_alphanumeric()).trim_start();
    code.match_indices("ModeId::").any(|(i, _)| {
        let before = code[..i].trim_end();
        let rest = after(i);
        rest.starts_with("=>")
            || (rest.starts_with('|') && !rest.starts_with("||"))
            || before.ends_with("==")
            || before.ends_with("!=")
            || before.contains("matches!(")
    })
}

#[test]
fn no_flight_code_outside_modes_branches_on_a_mode() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    assert!(files.len() > 50, "found only {} source files", files.len());
    let mut found = Vec::new();
    for file in files {
        let rel = file.strip_prefix(&src).unwrap().to_string_lossy().into_owned();
        let name = file.file_name().unwrap().to_string_lossy();
        if rel.starts_with("modes") || name.starts_with("example_") || name == "tests.rs" || rel.contains("/tests/") {
            continue;
        }
        let text = std::fs::read_to_string(&file).unwrap();
        found.extend(flight_code(&text).filter(|(_, l)| branches_on_a_mode(l)).map(|(n, l)| format!("{rel}:{n}: {l}")));
    }
    assert!(found.is_empty(), "mode branches outside modes/:\n{}", found.join("\n"));
}

#[test]
fn the_check_sees_each_form_of_branch() {
    for line in [
        "            ModeId::Standby => Control::idle(),",
        "            ModeId::ApogeeBoost | ModeId::SpinDeltaV => true,",
        "        if mode == ModeId::Standby {",
        "        if mode != ModeId::Slew {",
        "        let sun = matches!(mode, ModeId::SunAcquisition | ModeId::Safe);",
    ] {
        assert!(branches_on_a_mode(line), "{line}");
    }
    for line in ["    for m in ModeId::ALL {", "    rules_mut(ModeId::Safe)", "    // ModeId::Standby => x"] {
        assert!(!branches_on_a_mode(line), "{line}");
    }
}
