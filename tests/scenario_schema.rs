//! The scenario's JSON Schema, its key reference (`aocs schema`), its range checks and
//! the parser (the edge types) cannot drift apart: a document with every key of the
//! schema parses with nothing ignored, every table of the parser lists exactly the
//! schema's keys, defaults agree, every bound rejects the value just outside it at its
//! key and accepts the one just inside, and `schema/scenario.schema.json` is the
//! generated schema (regenerate it with `AOCS_RECORD_SCHEMA=1 cargo test --release
//! --test scenario_schema`, or `aocs schema --json > schema/scenario.schema.json`).

use std::path::Path;

use aocs::scenario::path::Segment;
use aocs::scenario::schema::{self, Bounds, Key, Presence, json_schema, keys, resolve};
use aocs::scenario::{self, KeyPath, ScenarioFile};
use serde_json::Value;

/// A valid value of `schema`, every key of every table present: the default, the
/// first choice, the lower bound, one element per array of tables, `minItems` elements
/// per array.
fn example(schema: &Value) -> toml::Value {
    let s = resolve(schema);
    if let Some(c) = s.get("const") {
        return json_to_toml(c);
    }
    let alternatives = s.get("oneOf").or_else(|| s.get("anyOf")).and_then(Value::as_array);
    // A switch or a table (`orbit.solar_pressure`): the table, so that its keys are in.
    let mut tables = alternatives.into_iter().flatten().filter(|a| resolve(a).get("properties").is_some());
    if let (Some(table), None) = (tables.next(), tables.next()) {
        return example(table);
    }
    let defined = schema.get("default").filter(|d| !d.is_object() && d.as_array().is_none_or(|a| !a.is_empty()));
    if let Some(d) = defined {
        return json_to_toml(d);
    }
    if let Some(first) = schema::choices(s).first() {
        return toml::Value::String(first.clone());
    }
    if let Some(alts) = alternatives {
        return example(&alts[0]);
    }
    match s.get("type").and_then(Value::as_str) {
        Some("object") => {
            let mut t = toml::Table::new();
            for (k, v) in s.get("properties").and_then(Value::as_object).into_iter().flatten() {
                t.insert(k.clone(), example(v));
            }
            toml::Value::Table(t)
        }
        Some("array") => {
            let items = &s["items"];
            let n = s.get("minItems").and_then(Value::as_u64).unwrap_or(1);
            toml::Value::Array((0..n).map(|_| example(items)).collect())
        }
        Some("number") => toml::Value::Float(inside(Bounds::of(s))),
        #[allow(clippy::cast_possible_truncation)]
        Some("integer") => toml::Value::Integer(inside(Bounds::of(s)).ceil() as i64),
        Some("string") => toml::Value::String("x".to_owned()),
        Some("boolean") => toml::Value::Boolean(false),
        other => panic!("no example for type {other:?}: {s}"),
    }
}

/// A value the bounds accept: the lower bound when it is accepted.
fn inside(b: Bounds) -> f64 {
    match (b.lower, b.upper) {
        (Some((lo, true)), _) => lo,
        (Some((lo, false)), Some((hi, _))) => (lo + hi) / 2.0,
        (Some((lo, false)), None) => lo + 1.0,
        (None, Some((hi, _))) => hi - 1.0,
        (None, None) => 0.0,
    }
}

fn json_to_toml(v: &Value) -> toml::Value {
    match v {
        Value::Bool(b) => toml::Value::Boolean(*b),
        Value::Number(n) if n.is_i64() || n.is_u64() => toml::Value::Integer(n.as_i64().unwrap()),
        Value::Number(n) => toml::Value::Float(n.as_f64().unwrap()),
        Value::String(s) => toml::Value::String(s.clone()),
        Value::Array(a) => toml::Value::Array(a.iter().map(json_to_toml).collect()),
        Value::Object(o) => toml::Value::Table(o.iter().map(|(k, v)| (k.clone(), json_to_toml(v))).collect()),
        Value::Null => panic!("null has no TOML form"),
    }
}

/// The document with every key of the schema.
fn full_document() -> toml::Table {
    match example(json_schema()) {
        toml::Value::Table(t) => t,
        _ => unreachable!(),
    }
}

fn text(doc: &toml::Table) -> String {
    toml::to_string(doc).unwrap()
}

/// The table at a key pattern (`a.b[].c`, the first element of arrays) of `doc`.
fn table_at<'a>(doc: &'a mut toml::Table, pattern: &str) -> &'a mut toml::Table {
    let mut t = doc;
    for part in pattern.split('.').filter(|p| !p.is_empty()) {
        let (name, array) = part.strip_suffix("[]").map_or((part, false), |n| (n, true));
        let value = t.get_mut(name).unwrap_or_else(|| panic!("{pattern}: no {name}"));
        t = match value {
            toml::Value::Array(a) if array => a[0].as_table_mut().unwrap(),
            toml::Value::Table(tt) => tt,
            _ => panic!("{pattern}: {name} is not a table"),
        };
    }
    t
}

/// Splits `a.b[].c` into the parent table's pattern and the key.
fn parent_and_name(pattern: &str) -> (&str, &str) {
    pattern.rsplit_once('.').unwrap_or(("", pattern))
}

/// The concrete path of a pattern in [`full_document`]: every array of tables at 0.
fn concrete(pattern: &str) -> KeyPath {
    KeyPath::parse(&pattern.replace("[]", "[0]"))
}

fn parse(doc: &toml::Table) -> Result<scenario::Scenario, scenario::ScenarioError> {
    scenario::parse("x.toml", &text(doc))
}

#[test]
fn every_key_of_the_schema_is_accepted_by_the_parser_and_none_is_ignored() {
    let doc = full_document();
    let mut ignored = Vec::new();
    let edge: ScenarioFile =
        serde_ignored::deserialize(toml::Value::Table(doc.clone()), |p| ignored.push(p.to_string()))
            .unwrap_or_else(|e| panic!("{e}\n{}", text(&doc)));
    assert!(ignored.is_empty(), "ignored: {ignored:?}");
    // Nothing dropped on the way in either: every key of the schema comes back out.
    let back = toml::Value::try_from(&edge).unwrap();
    for k in keys().iter().filter(|k| !k.path.starts_with("dispersions.")) {
        let mut v = &back;
        for part in k.path.split('.') {
            let (name, array) = part.strip_suffix("[]").map_or((part, false), |n| (n, true));
            v = v.get(name).unwrap_or_else(|| panic!("{} lost", k.path));
            if array {
                v = v.get(0).unwrap_or_else(|| panic!("{} empty", k.path));
            }
        }
    }
    // And the range checks accept the schema's own example.
    parse(&doc).unwrap_or_else(|e| panic!("{e}"));
}

/// The keys serde accepts in a table: the "expected one of" list of the error an
/// unknown key provokes.
fn accepted_keys(table: &str) -> Vec<String> {
    let mut doc = full_document();
    table_at(&mut doc, table).insert("zz_probe".into(), toml::Value::Integer(0));
    let message = parse(&doc).expect_err("unknown key").to_string();
    assert!(message.contains("zz_probe is not a known key"), "{table}: {message}");
    let expected = message.split("(expected ").nth(1).unwrap().trim_end_matches(')');
    let mut keys: Vec<String> =
        expected.replace("one of ", "").replace(" or ", ", ").split(", ").map(|s| s.trim().to_owned()).collect();
    keys.sort();
    keys
}

#[test]
fn every_key_the_parser_accepts_is_in_the_schema() {
    let tables: Vec<&Key> = keys().iter().filter(|k| k.kind == "table" || k.kind == "array of tables").collect();
    assert!(tables.len() > 30, "{}", tables.len());
    for table in std::iter::once("").chain(tables.iter().map(|k| k.path.as_str())) {
        let pattern = match keys().iter().find(|k| k.path == table) {
            Some(k) if k.kind == "array of tables" => format!("{table}[]"),
            _ => table.to_owned(),
        };
        let prefix = if pattern.is_empty() { String::new() } else { format!("{pattern}.") };
        let mut listed: Vec<String> = keys()
            .iter()
            .filter_map(|k| k.path.strip_prefix(prefix.as_str()))
            .filter(|rest| !rest.contains('.'))
            .map(str::to_owned)
            .collect();
        listed.sort();
        assert_eq!(accepted_keys(&pattern), listed, "table `{table}`");
    }
}

/// Every schema object under `v`, with its JSON pointer.
fn objects<'a>(v: &'a Value, at: String, out: &mut Vec<(String, &'a Value)>) {
    match v {
        Value::Object(o) => {
            if o.contains_key("properties") {
                out.push((at.clone(), v));
            }
            for (k, child) in o {
                if k != "default" && k != "const" {
                    objects(child, format!("{at}/{k}"), out);
                }
            }
        }
        Value::Array(a) => a.iter().enumerate().for_each(|(i, c)| objects(c, format!("{at}/{i}"), out)),
        _ => {}
    }
}

#[test]
fn every_object_of_the_schema_rejects_unknown_keys() {
    let mut found = Vec::new();
    objects(json_schema(), String::new(), &mut found);
    assert!(found.len() > 40, "{}", found.len());
    for (at, o) in found {
        assert_eq!(o.get("additionalProperties"), Some(&Value::Bool(false)), "{at}");
    }
}

/// Whether the schema of a key holds a number (its own, its elements', a spread's).
fn holds_numbers(schema: &Value) -> bool {
    let s = resolve(schema);
    if let Some(alts) = s.get("oneOf").or_else(|| s.get("anyOf")).and_then(Value::as_array) {
        return alts.iter().any(holds_numbers);
    }
    match s.get("type").and_then(Value::as_str) {
        Some("number" | "integer") => true,
        Some("array") => holds_numbers(&s["items"]),
        Some("object") if s.get("properties").and_then(Value::as_object).is_some_and(|p| p.len() == 1) => {
            s["properties"].as_object().unwrap().values().any(holds_numbers)
        }
        _ => false,
    }
}

#[test]
fn every_key_has_a_description_and_every_number_a_unit() {
    assert!(keys().len() > 180, "{}", keys().len());
    for k in keys() {
        assert!(!k.doc.is_empty(), "{} has no description", k.path);
        if holds_numbers(k.schema) && !matches!(k.kind.as_str(), "table" | "array of tables") {
            let unit = k.unit.as_deref().unwrap_or_else(|| panic!("{} has no x-unit", k.path));
            // The unit the doc comment names in brackets is the key's unit.
            let prose: String = k.doc.split('`').step_by(2).collect();
            let named: Vec<&str> = prose.split('[').skip(1).filter_map(|r| r.split(']').next()).collect();
            let named: Vec<&str> = named.into_iter().filter(|n| !n.contains(',')).collect();
            assert!(!named.is_empty() || unit == "-", "{}: the doc names no unit [{unit}]: {}", k.path, k.doc);
            for n in named {
                assert!(unit.contains(n), "{}: doc names [{n}], x-unit is {unit}", k.path);
            }
        } else {
            assert!(k.unit.is_none(), "{} holds no number but has x-unit", k.path);
        }
    }
}

/// A TOML value written inline, parsed back.
fn toml_value(inline: &str) -> toml::Value {
    toml::from_str::<toml::Table>(&format!("v = {inline}")).unwrap()["v"].clone()
}

#[test]
fn declared_defaults_are_the_parser_defaults() {
    let parsed = |doc: &toml::Table| toml::Value::try_from(&parse(doc).unwrap_or_else(|e| panic!("{e}")).edge).unwrap();
    let mut checked = 0;
    for k in keys() {
        let Presence::Value(default) = &k.default else { continue };
        let (parent, name) = parent_and_name(&k.path);
        let mut without = full_document();
        table_at(&mut without, parent).remove(name);
        let mut with = full_document();
        table_at(&mut with, parent).insert(name.to_owned(), toml_value(default));
        assert_eq!(parsed(&without), parsed(&with), "default of {}: {default}", k.path);
        checked += 1;
    }
    assert!(checked > 90, "only {checked} defaults checked");
}

/// Unescaped `|` of a Markdown row.
fn separators(row: &str) -> usize {
    let bytes = row.as_bytes();
    (0..bytes.len()).filter(|&i| bytes[i] == b'|' && (i == 0 || bytes[i - 1] != b'\\')).count()
}

#[test]
fn key_reference_rows_are_well_formed_and_list_every_key_with_its_unit_and_choices() {
    let text = schema::reference();
    let rows: Vec<&str> = text.lines().filter(|l| l.starts_with('|')).collect();
    assert_eq!(rows.len(), keys().len() + 2, "header, rule and one row per key");
    for row in &rows {
        assert_eq!(separators(row), 7, "{row}");
    }
    for k in keys() {
        let row = rows.iter().find(|r| r.starts_with(&format!("| `{}` |", k.path))).expect(&k.path);
        let cells: Vec<&str> = row.split(" | ").collect();
        assert_eq!(cells[2], k.unit.as_deref().unwrap_or("-"), "{row}");
        for choice in &k.choices {
            assert!(cells[1].contains(choice.as_str()), "{} does not list {choice}: {row}", k.path);
        }
    }
    let enums = keys().iter().filter(|k| !k.choices.is_empty()).count();
    assert!(enums >= 10, "{enums} enumerated keys");
    assert!(text.contains("| `spacecraft.wheels[].max_torque_nm` | float | N·m | required | > 0 |"));
    assert!(text.contains("| `fsw.spin.anc.axes` | one of x \\| y \\| both | - | `\"both\"` | - |"), "{text}");
}

/// The choices of a resolved schema: its `enum`, or a `oneOf` of `const`s.
fn enum_of(s: &Value) -> Vec<String> {
    if let Some(e) = s.get("enum").and_then(Value::as_array) {
        return e.iter().map(|v| v.as_str().unwrap().to_owned()).collect();
    }
    let alts = s.get("oneOf").and_then(Value::as_array).into_iter().flatten();
    let consts: Option<Vec<String>> =
        alts.map(|a| resolve(a).get("const").and_then(Value::as_str).map(str::to_owned)).collect();
    consts.unwrap_or_default()
}

/// Every key pattern whose value (or whose elements) the JSON Schema enumerates, with its
/// choices, found by walking the schema's properties (not through `schema::keys`).
fn enumerated(schema: &Value, prefix: &str, out: &mut Vec<(String, Vec<String>)>) {
    for (name, property) in resolve(schema).get("properties").and_then(Value::as_object).into_iter().flatten() {
        let path = format!("{prefix}{name}");
        let s = resolve(property);
        let items = s.get("items").map(resolve);
        let choices = match enum_of(s) {
            c if c.is_empty() => items.map(enum_of).unwrap_or_default(),
            c => c,
        };
        if !choices.is_empty() {
            out.push((path.clone(), choices));
        }
        let alternatives = s.get("anyOf").and_then(Value::as_array).into_iter().flatten().map(resolve);
        let tables = std::iter::once(s).chain(alternatives).filter(|t| t.get("properties").is_some());
        for t in tables {
            enumerated(t, &format!("{path}."), out);
        }
        if let Some(items) = items.filter(|i| i.get("properties").is_some()) {
            enumerated(items, &format!("{path}[]."), out);
        }
    }
}

/// The cells of a Markdown row, split at its unescaped `|`.
fn cells(row: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut chars = row.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' if chars.peek() == Some(&'|') => out.last_mut().unwrap().push(chars.next().unwrap()),
            '|' => out.push(String::new()),
            c => out.last_mut().unwrap().push(c),
        }
    }
    out.iter().map(|c| c.trim().to_owned()).collect()
}

#[test]
fn every_enumerated_key_of_the_json_schema_lists_all_its_choices_in_the_reference() {
    let mut found = Vec::new();
    enumerated(json_schema(), "", &mut found);
    let text = schema::reference();
    for (path, choices) in &found {
        let row =
            text.lines().find(|r| r.starts_with(&format!("| `{path}` |"))).unwrap_or_else(|| panic!("no row {path}"));
        let kind = &cells(row)[2];
        let listed: Vec<&str> =
            kind.trim_start_matches('[').trim_end_matches(']').trim_start_matches("one of ").split(" | ").collect();
        assert_eq!(listed, *choices, "{path}: {row}");
    }
    // The names the flight software defines, not only serde enums: every mode, fault and
    // sensor name a key takes.
    let of = |p: &str| &found.iter().find(|(k, _)| k == p).unwrap_or_else(|| panic!("{p} lists no choices")).1;
    let modes: Vec<&str> = aocs_fsw::modes::ModeId::ALL.iter().map(|m| m.name()).collect();
    let faults: Vec<&str> = aocs_fsw::modes::Fault::ALL.iter().map(|f| f.name()).collect();
    for key in [
        "fsw.initial_mode",
        "fsw.modes[].mode",
        "fsw.modes[].timeout_to",
        "fsw.modes[].transitions[].to",
        "timeline[].mode",
        "pass.final_mode",
        "pass.mode_sequence",
        "ci.pass.final_mode",
        "ci.pass.mode_sequence",
    ] {
        assert_eq!(of(key), &modes, "{key}");
    }
    assert_eq!(of("fsw.modes[].safe_on"), &faults);
    assert_eq!(of("fsw.modes[].transitions[].sensor"), of("faults[].sensor"));
    // The walk found every key the reference marks as enumerated.
    assert_eq!(found.len(), keys().iter().filter(|k| !k.choices.is_empty()).count());
    assert!(found.len() >= 25, "{} enumerated keys", found.len());
}

#[test]
fn an_unknown_name_is_rejected_at_its_key_with_the_choices() {
    for (key, value) in [("fsw.initial_mode", "fine_pointin"), ("fsw.modes[0].safe_on[0]", "sun_lots")] {
        let e = parse(&with_value(&KeyPath::parse(key), toml::Value::String(value.into()), false)).expect_err(key);
        assert_eq!(e.key, key, "{e}");
        let first = if key.contains("safe_on") { "non_finite_input" } else { "standby" };
        assert!(e.message.starts_with(&format!("must be one of \"{first}\", ")), "{e}");
        assert!(e.message.ends_with(&format!(", got \"{value}\"")), "{e}");
    }
}

/// A bounded number of [`full_document`].
struct Bounded {
    path: KeyPath,
    bounds: Bounds,
    integer: bool,
    /// The number is the one key of a spread's alternative (`{ normal = sigma }`).
    alternative: bool,
}

/// Every number schema of a key with a bound, at its path in [`full_document`].
fn bounded_numbers() -> Vec<Bounded> {
    let mut out = Vec::new();
    for k in keys() {
        let at = concrete(&k.path);
        let key = at.clone();
        let s = resolve(k.schema);
        let mut push = |path: KeyPath, s: &Value| {
            let bounds = Bounds::of(s);
            if bounds != Bounds::default() {
                let integer = s.get("type").and_then(Value::as_str) == Some("integer");
                let alternative = !matches!(path.0.last(), Some(Segment::Index(_))) && path != key;
                out.push(Bounded { path, bounds, integer, alternative });
            }
        };
        match s.get("type").and_then(Value::as_str) {
            Some("number" | "integer") => push(at, s),
            Some("array") => {
                let items = resolve(&s["items"]);
                match items.get("type").and_then(Value::as_str) {
                    Some("array") => push(at.index(0).index(0), resolve(&items["items"])),
                    _ => push(at.index(0), items),
                }
            }
            _ => {
                // A spread: each one-key alternative.
                for alt in s.get("oneOf").and_then(Value::as_array).into_iter().flatten() {
                    for (name, v) in alt.get("properties").and_then(Value::as_object).into_iter().flatten() {
                        push(at.key(name), resolve(v));
                    }
                }
            }
        }
    }
    out
}

/// [`full_document`] with the value at `path` set; `alone` empties its table first (a
/// spread holds one alternative).
fn with_value(path: &KeyPath, value: toml::Value, alone: bool) -> toml::Table {
    let mut doc = toml::Value::Table(full_document());
    let (last, parents) = path.0.split_last().unwrap();
    let mut cur = &mut doc;
    for seg in parents {
        cur = match (seg, cur) {
            (Segment::Key(k), toml::Value::Table(t)) => t.get_mut(k).unwrap(),
            (Segment::Index(i), toml::Value::Array(a)) => &mut a[*i],
            (s, v) => panic!("{path}: {s:?} in {v}"),
        };
    }
    match (last, cur) {
        (Segment::Key(k), toml::Value::Table(t)) => {
            if alone {
                t.clear();
            }
            t.insert(k.clone(), value);
        }
        (Segment::Index(i), toml::Value::Array(a)) => a[*i] = value,
        (s, v) => panic!("{path}: {s:?} in {v}"),
    }
    match doc {
        toml::Value::Table(t) => t,
        _ => unreachable!(),
    }
}

#[allow(clippy::cast_possible_truncation)]
fn number(v: f64, integer: bool) -> toml::Value {
    if integer { toml::Value::Integer(v as i64) } else { toml::Value::Float(v) }
}

#[test]
fn every_bound_rejects_the_value_just_outside_at_its_key_and_accepts_the_one_inside() {
    let found = bounded_numbers();
    assert!(found.len() > 120, "{} bounded numbers", found.len());
    for Bounded { path, bounds, integer, alternative } in found {
        let ends = [bounds.lower.map(|(v, incl)| (v, incl, -1.0)), bounds.upper.map(|(v, incl)| (v, incl, 1.0))];
        for (bound, inclusive, side) in ends.into_iter().flatten() {
            let step = if integer { 1.0 } else { 1e-9 * bound.abs().max(1.0) };
            let outside = if inclusive { bound + side * step } else { bound };
            let inside = if inclusive { bound } else { bound - side * step };
            let rejected = parse(&with_value(&path, number(outside, integer), alternative))
                .expect_err(&format!("{path} = {outside}"));
            assert_eq!(rejected.key, path.to_string(), "{rejected}");
            if !(integer && outside < 0.0) {
                // (A negative count is the parser's type error, not a range error.)
                assert_eq!(rejected.message, format!("{}, got {}", bounds.describe(), outside), "{rejected}");
            }
            parse(&with_value(&path, number(inside, integer), alternative))
                .unwrap_or_else(|e| panic!("{path} = {inside} must be accepted: {e}"));
        }
    }
}

#[test]
fn non_finite_numbers_are_rejected_at_their_key() {
    for (key, value) in [("spacecraft.initial_rate_deg_s[1]", "inf"), ("spacecraft.mass_kg", "nan")] {
        let path = KeyPath::parse(key);
        let e = parse(&with_value(&path, toml_value(value), false)).expect_err(key);
        assert_eq!(e.key, key);
        assert!(e.message.ends_with(&format!(", got {}", toml_value(value).as_float().unwrap())), "{e}");
    }
    let e =
        parse(&with_value(&KeyPath::parse("spacecraft.initial_rate_deg_s[1]"), toml_value("-inf"), false)).unwrap_err();
    assert_eq!(e.message, "must be finite, got -inf");
}

#[test]
fn the_shipped_json_schema_is_the_generated_one() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("schema/scenario.schema.json");
    let generated = schema::json_text();
    if std::env::var_os("AOCS_RECORD_SCHEMA").is_some() {
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(&file, &generated).unwrap();
    }
    let shipped = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        shipped == generated,
        "schema/scenario.schema.json is stale: regenerate it with \
         `AOCS_RECORD_SCHEMA=1 cargo test --release --test scenario_schema`"
    );
    let v: Value = serde_json::from_str(&shipped).unwrap();
    assert_eq!(v["$schema"], "https://json-schema.org/draft/2020-12/schema");
}

#[test]
fn the_broken_scenarios_fail_at_the_stage_their_manifest_names() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/broken_scenarios");
    let manifest = std::fs::read_to_string(dir.join("stages.txt")).unwrap();
    let mut listed: Vec<String> = Vec::new();
    for line in manifest.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
        let (stage, file) = line.split_once(' ').unwrap();
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        let syntax = toml::from_str::<toml::Table>(&text).is_err();
        let parsed = scenario::parse(file, &text);
        let got = match &parsed {
            _ if syntax => "syntax",
            Err(_) => "schema",
            Ok(s) => {
                aocs::resolve::check(s).expect_err(file);
                "consistency"
            }
        };
        assert_eq!(stage, got, "{file}: {:?}", parsed.err().map(|e| e.to_string()));
        listed.push(file.to_owned());
    }
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    files.sort();
    listed.sort();
    assert_eq!(listed, files, "stages.txt lists every corpus file once");
}
