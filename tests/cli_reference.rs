//! The reference the command line gives about itself and the scenario keys: `aocs
//! schema` (a well-formed Markdown table), `aocs schema KEY` (one key, or exit 2 with
//! the closest keys), `aocs completions SHELL` and `aocs man`.

use std::process::{Command, Output};

fn aocs(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aocs")).args(args).output().unwrap()
}

fn stdout(out: &Output) -> String {
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// Unescaped `|` of a Markdown row.
fn separators(row: &str) -> usize {
    let bytes = row.as_bytes();
    (0..bytes.len()).filter(|&i| bytes[i] == b'|' && (i == 0 || bytes[i - 1] != b'\\')).count()
}

/// Every subcommand a user types.
const SUBCOMMANDS: [&str; 7] = ["run", "mc", "check", "list", "schema", "completions", "man"];

#[test]
fn every_row_of_the_printed_table_has_the_header_s_separators() {
    let text = stdout(&aocs(&["schema"]));
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with('|')).collect();
    assert!(rows.len() > 180, "{} rows", rows.len());
    let header = separators(rows[0]);
    assert_eq!(header, 7, "{}", rows[0]);
    for row in &rows {
        assert_eq!(separators(row), header, "{row}");
    }
}

#[test]
fn schema_key_prints_that_key_as_its_row_of_the_table_does() {
    let table = stdout(&aocs(&["schema"]));
    let row = table.lines().find(|l| l.starts_with("| `fsw.pointing.damping` |")).unwrap();
    let cells: Vec<&str> = row.split(" | ").collect();
    let one = stdout(&aocs(&["schema", "fsw.pointing.damping"]));
    let lines: Vec<&str> = one.lines().collect();
    assert_eq!(lines[0], "fsw.pointing.damping");
    assert_eq!(lines[1], format!("  type:    {}", cells[1]));
    assert_eq!(lines[3], format!("  default: {}", cells[3]));
    assert_eq!(lines[4], format!("  range:   {}", cells[4]));
    // An element index or no `[]` names the same key of an array of tables.
    for spelling in ["faults[].kind", "faults[0].kind", "faults.kind"] {
        let text = stdout(&aocs(&["schema", spelling]));
        assert!(text.starts_with("faults[].kind\n"), "{spelling}: {text}");
        let choices = ["wheel_failure", "wheel_stuck", "sensor_bias_jump", "sensor_dropout", "thruster_stuck_on"];
        assert!(text.contains(&format!("  choices: {}, thruster_stuck_off\n", choices.join(", "))), "{text}");
    }
}

#[test]
fn an_unknown_key_is_exit_2_with_the_closest_keys() {
    let out = aocs(&["schema", "fsw.pointing.dampin"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err, "aocs: fsw.pointing.dampin is not a scenario key; did you mean fsw.pointing.damping?\n");
    // A bare name: every key ending in it.
    let err = String::from_utf8(aocs(&["schema", "damping"]).stderr).unwrap();
    assert!(err.contains("fsw.pointing.damping") && err.contains("fsw.momentum_wheel.whecon.damping"), "{err}");
    let out = aocs(&["schema", "no_such_thing_at_all"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr).unwrap().contains("`aocs schema` lists them"));
}

#[test]
fn completions_of_each_shell_name_every_subcommand() {
    for shell in ["bash", "zsh", "fish"] {
        let script = stdout(&aocs(&["completions", shell]));
        assert!(script.len() > 1000, "{shell}: {} bytes", script.len());
        for sub in SUBCOMMANDS {
            assert!(script.contains(sub), "{shell} script does not mention {sub}");
        }
        // The options of a subcommand too.
        assert!(script.contains("max-output"), "{shell}");
    }
    assert_eq!(aocs(&["completions", "tcsh"]).status.code(), Some(2));
}

#[test]
fn the_man_page_is_the_help_in_roff() {
    let page = stdout(&aocs(&["man"]));
    assert!(page.contains(".TH aocs 1"), "{page}");
    for sub in SUBCOMMANDS {
        assert!(page.contains(&format!("aocs\\-{sub}(1)")), "no {sub}: {page}");
    }
    let dir = std::env::temp_dir().join(format!("aocs-man-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    assert!(stdout(&aocs(&["man", "--dir", dir.to_str().unwrap()])).is_empty());
    let schema_page = std::fs::read_to_string(dir.join("aocs-schema.1")).unwrap();
    // The subcommand's page carries its `--help` text.
    let help = stdout(&aocs(&["schema", "--help"]));
    assert!(help.contains("Print the scenario's JSON Schema"), "{help}");
    assert!(schema_page.contains("Print the scenario\\*(Aqs JSON Schema"), "{schema_page}");
    for sub in SUBCOMMANDS {
        assert!(dir.join(format!("aocs-{sub}.1")).is_file(), "{sub}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
